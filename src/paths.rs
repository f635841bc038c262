//! Path helpers shared by the config, output and watch modules.

use std::path::{Component, Path, PathBuf};

/// An absolute, lexically normalised path: `.` and `..` resolved without
/// touching the filesystem (symlinks are kept as they are).
pub fn absolute(path: &Path) -> PathBuf {
    let joined = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    let mut out = PathBuf::new();
    for c in joined.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out
}

/// The longest id or name echoed whole in a message; longer ones are cut.
pub const SHOWN_CHARS: usize = 64;

/// `text` for a message: cut to [`SHOWN_CHARS`] characters (with `…`), so
/// that a 10 KB id does not fill the terminal.
pub fn shown(text: &str) -> String {
    match text.char_indices().nth(SHOWN_CHARS) {
        Some((cut, _)) => format!("{}…", &text[..cut]),
        None => text.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_are_normalised() {
        assert_eq!(absolute(Path::new("/a/./b/../c")), PathBuf::from("/a/c"));
    }

    #[test]
    fn long_texts_are_cut() {
        assert_eq!(shown("abc"), "abc");
        let long = "é".repeat(100);
        assert_eq!(shown(&long).chars().count(), SHOWN_CHARS + 1);
        assert!(shown(&long).ends_with('…'));
    }
}
