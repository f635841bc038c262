//! Path confinement: every file a lineage names stays in its folder (or the
//! drop folder) unless `--allow-outside` is given.

use std::path::{Path, PathBuf};

use toml::Spanned;

use super::Validator;
use crate::lineage::FileRef;
use crate::paths::absolute;

/// The folder a lineage's files are confined to.
#[derive(Clone, Debug)]
pub(super) struct Root {
    /// As given, for messages.
    shown: PathBuf,
    /// Absolute and lexically normalised.
    lexical: PathBuf,
    /// With symlinks resolved (when the folder exists).
    real: Option<PathBuf>,
    /// A drop folder given by `watch` rather than the lineage's own folder.
    drop_folder: bool,
}

impl Root {
    pub(super) fn new(shown: PathBuf, drop_folder: bool) -> Self {
        let dir = if shown.as_os_str().is_empty() {
            Path::new(".")
        } else {
            shown.as_path()
        };
        Root {
            lexical: absolute(dir),
            real: std::fs::canonicalize(dir).ok(),
            shown,
            drop_folder,
        }
    }

    fn describe(&self) -> String {
        let shown = if self.shown.as_os_str().is_empty() {
            ".".to_string()
        } else {
            self.shown.display().to_string()
        };
        if self.drop_folder {
            format!("the drop folder {shown}")
        } else {
            format!("the lineage's folder {shown}")
        }
    }

    /// Why `written` (relative to `base`) leads out of the root, if it does.
    fn escape(&self, base: &Path, written: &str) -> Option<String> {
        let named = Path::new(written);
        if named.is_absolute() || named.has_root() {
            return Some(format!(
                "'{written}' is an absolute path; name it relative to {}",
                self.describe()
            ));
        }
        let joined = base.join(named);
        if !absolute(&joined).starts_with(&self.lexical) {
            return Some(format!(
                "'{written}' climbs out of {} with '..'",
                self.describe()
            ));
        }
        // Symlinks: resolve the deepest part of the path that exists.
        let real_root = self.real.as_ref()?;
        let mut existing = joined.as_path();
        loop {
            if let Ok(real) = std::fs::canonicalize(existing) {
                if !real.starts_with(real_root) {
                    return Some(format!(
                        "'{written}' leads through a symlink to {}, outside {}",
                        real.display(),
                        self.describe()
                    ));
                }
                return None;
            }
            existing = existing.parent()?;
        }
    }
}

impl Validator<'_> {
    pub(super) fn file_ref(&mut self, name: &Spanned<String>, field: &str) -> FileRef {
        self.confined(name, field);
        FileRef {
            path: self.base.join(name.get_ref()),
            written: name.get_ref().clone(),
            declared_at: self.source.at(name.span()),
        }
    }

    /// Reports a path that leads out of the root; returns whether it stays in.
    pub(super) fn confined(&mut self, name: &Spanned<String>, field: &str) -> bool {
        if name.get_ref().trim().is_empty() {
            self.report(
                name.span(),
                field,
                "the path is empty; name a file (relative to the lineage file)",
            );
            return false;
        }
        let Some(why) = self
            .root
            .as_ref()
            .and_then(|r| r.escape(&self.base, name.get_ref()))
        else {
            return true;
        };
        self.report(
            name.span(),
            field,
            format!("{why}; copy the file inside it, or pass --allow-outside to allow it"),
        );
        false
    }
}
