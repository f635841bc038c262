//! Reading TOML files: a text with its path and line index, parsing with
//! spans, and reading the files a lineage names within the size limit.

use std::ops::Range;
use std::path::Path;

use toml::Spanned;

use super::Validator;
use super::lines::LineIndex;
use crate::error::{Location, Problem};

/// A TOML text with its path and line index, for turning spans into locations.
pub(crate) struct Source<'a> {
    pub path: &'a Path,
    pub text: &'a str,
    lines: LineIndex,
}

impl<'a> Source<'a> {
    pub fn new(path: &'a Path, text: &'a str) -> Self {
        Source {
            path,
            text,
            lines: LineIndex::new(text),
        }
    }

    pub fn at(&self, span: Range<usize>) -> Location {
        Location {
            file: self.path.to_path_buf(),
            line_col: Some(self.lines.line_col(self.text, span.start)),
        }
    }

    pub fn problem(
        &self,
        span: Range<usize>,
        field: impl Into<String>,
        message: impl Into<String>,
    ) -> Problem {
        Problem::new(self.at(span), field, message)
    }

    /// Parses the text as `T`, turning a syntax or schema error into a problem.
    pub fn parse<T: serde::de::DeserializeOwned>(&self) -> std::result::Result<T, Problem> {
        toml::from_str(self.text).map_err(|e| {
            let location = match e.span() {
                Some(span) => self.at(span),
                None => Location::file(self.path),
            };
            let message = e.message().trim_end();
            // serde names an untagged enum's type, not what may be written.
            if let Some(shapes) = super::schema::untagged_shapes(message) {
                return Problem::new(location, "", format!("expected {shapes}"));
            }
            // A misspelt field is not a syntax error: say what to do about it.
            let advice = if message.starts_with("unknown field") {
                "check its spelling or remove it"
            } else {
                "fix the TOML syntax or field"
            };
            Problem::new(location, "", format!("{message} ({advice})"))
        })
    }
}

/// Reads a UTF-8 input file within the size limit, as a problem on failure.
pub(crate) fn read_text(path: &Path, what: &str) -> std::result::Result<String, Problem> {
    crate::input::read_text(path, what).map_err(|m| Problem::new(Location::file(path), "", m))
}

/// Reads a lineage file within [`super::MAX_LINEAGE_BYTES`].
pub(crate) fn read_lineage_text(path: &Path) -> std::result::Result<String, Problem> {
    crate::input::read_text_within(path, "the lineage file", super::MAX_LINEAGE_BYTES)
        .map_err(|m| Problem::new(Location::file(path), "", m))
}

impl Validator<'_> {
    /// Reads a file the lineage names at `name`; a failure is placed at that
    /// name, with the resolved path.
    pub(super) fn read_named(
        &mut self,
        name: &Spanned<String>,
        path: &Path,
        what: &str,
        field: &str,
    ) -> std::result::Result<String, Problem> {
        self.read.push(path.to_path_buf());
        read_text(path, what).map_err(|p| {
            self.source.problem(
                name.span(),
                field,
                format!("{} ({})", p.message, path.display()),
            )
        })
    }
}
