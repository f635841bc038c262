//! Errors and problems, and the exit codes they map to.
//!
//! Input problems are collected, not thrown one at a time: a [`Problem`]
//! names the file, the position (line and column, for TOML), the field and
//! what is wrong, and an [`Error`] carries all of them.

use std::fmt;
use std::path::{Path, PathBuf};

/// Where in an input file a problem is.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Location {
    /// The file, as the user named it (or as derived from the lineage).
    pub file: PathBuf,
    /// 1-based line and column, when known.
    pub line_col: Option<(usize, usize)>,
}

impl Location {
    /// A location for a whole file.
    pub fn file(path: impl Into<PathBuf>) -> Self {
        Location {
            file: path.into(),
            line_col: None,
        }
    }

    /// A location at a byte offset of a text.
    pub fn at(path: impl Into<PathBuf>, text: &str, offset: usize) -> Self {
        Location {
            file: path.into(),
            line_col: Some(line_col(text, offset)),
        }
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if let Some((line, col)) = self.line_col {
            write!(f, ":{line}:{col}")?;
        }
        Ok(())
    }
}

/// 1-based line and column (in characters) of a byte offset.
pub fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = text.get(..offset).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

/// One thing wrong with the input.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct Problem {
    /// Where it is.
    pub location: Location,
    /// The field, as a path (`founder "ada".colour.skin_1`); empty for a whole file.
    pub field: String,
    /// What is wrong and what to do, as one sentence.
    pub message: String,
}

impl Problem {
    /// A new problem.
    pub fn new(location: Location, field: impl Into<String>, message: impl Into<String>) -> Self {
        Problem {
            location,
            field: field.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: ", self.location)?;
        if !self.field.is_empty() {
            write!(f, "{}: ", self.field)?;
        }
        f.write_str(&self.message)
    }
}

/// Everything kindred can fail with.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The lineage, genome or region files are invalid.
    #[error("{}", list(.0))]
    Lineage(Vec<Problem>),
    /// A founder mesh (or average mesh) is missing or unusable.
    #[error("{}", list(.0))]
    Mesh(Vec<Problem>),
    /// Reading or writing a file failed.
    #[error("cannot {action} {}", path.display())]
    Io {
        /// What was being done (`read`, `write`, `create`...).
        action: &'static str,
        /// The file or folder.
        path: PathBuf,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
    /// The command line asks for something the lineage cannot give.
    #[error("{0}")]
    Usage(String),
    /// An external tool (Blender) failed or is missing.
    #[error("{0}")]
    Tool(String),
    /// The system refused kindred something it needs at run time: worker
    /// threads, signal handlers, file notifications.
    #[error("{0}")]
    System(String),
    /// A shard folder given to `kindred merge` is invalid (its record or
    /// the files it lists), incomplete, or not of the same run as the others.
    #[error("{0}")]
    Shard(String),
}

/// The most problems printed for one error; the rest are counted.
pub const MAX_SHOWN_PROBLEMS: usize = 50;

fn list(problems: &[Problem]) -> String {
    let mut lines: Vec<String> = problems
        .iter()
        .take(MAX_SHOWN_PROBLEMS)
        .map(ToString::to_string)
        .collect();
    if problems.len() > MAX_SHOWN_PROBLEMS {
        lines.push(format!(
            "… and {} more problems (fix these first and check again)",
            problems.len() - MAX_SHOWN_PROBLEMS
        ));
    }
    lines.join("\n")
}

/// Documented exit codes (README, `kindred --help`).
pub mod exit {
    /// Success.
    pub const OK: u8 = 0;
    /// A bug in kindred (please report it).
    pub const INTERNAL: u8 = 1;
    /// Bad command-line usage (also clap's own code).
    pub const USAGE: u8 = 2;
    /// Invalid lineage, genome or region file.
    pub const LINEAGE: u8 = 3;
    /// A founder mesh is missing, broken or does not match the others.
    pub const MESH: u8 = 4;
    /// Reading or writing files failed (output folder, permissions, disk).
    pub const IO: u8 = 5;
    /// Blender (or another external tool) is missing or failed.
    pub const TOOL: u8 = 6;
    /// The system refused a resource (threads, signal handlers, file watching).
    pub const SYSTEM: u8 = 7;
    /// A shard folder given to `kindred merge` is invalid, incomplete or not
    /// of the same run as the others.
    pub const SHARD: u8 = 8;
}

impl Error {
    /// The process exit code for this error.
    pub fn exit_code(&self) -> u8 {
        match self {
            Error::Lineage(_) => exit::LINEAGE,
            Error::Mesh(_) => exit::MESH,
            Error::Io { .. } => exit::IO,
            Error::Usage(_) => exit::USAGE,
            Error::Tool(_) => exit::TOOL,
            Error::System(_) => exit::SYSTEM,
            Error::Shard(_) => exit::SHARD,
        }
    }

    /// An I/O error on a path.
    pub fn io(action: &'static str, path: &Path, source: std::io::Error) -> Self {
        Error::Io {
            action,
            path: path.to_path_buf(),
            source,
        }
    }

    /// Whether this is a write to a closed pipe (`kindred cross --json |
    /// head`): the reader has all it wants, which is not a failure.
    pub fn is_broken_pipe(&self) -> bool {
        matches!(self, Error::Io { source, .. } if source.kind() == std::io::ErrorKind::BrokenPipe)
    }

    /// The problems carried, if any.
    pub fn problems(&self) -> &[Problem] {
        match self {
            Error::Lineage(p) | Error::Mesh(p) => p,
            _ => &[],
        }
    }
}

/// kindred's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_and_column_are_one_based() {
        let text = "a = 1\nbb = [\n  x\n";
        assert_eq!(line_col(text, 0), (1, 1));
        assert_eq!(line_col(text, 6), (2, 1));
        assert_eq!(line_col(text, 11), (2, 6));
        assert_eq!(line_col(text, 999), (4, 1));
    }
}
