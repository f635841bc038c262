//! Which files of the drop folder matter: the event paths to ignore and the
//! top-level TOMLs that are candidate lineages. What a lineage file names
//! when read raw is [`crate::config::raw`]'s.

use std::path::{Path, PathBuf};

pub(super) use crate::config::raw::{is_lineage_file, raw_inputs, raw_name};
use crate::output::is_scratch;

/// Whether an event path is to be ignored: under the output folder
/// `out_abs`, editor temporary files, kindred's scratch names.
pub(super) fn ignored(out_abs: &Path, path: &Path) -> bool {
    if path.starts_with(out_abs) {
        return true;
    }
    let Some(name) = path.file_name().and_then(|n| n.to_str()) else {
        return true;
    };
    is_scratch(path)
        || name.starts_with(".#")
        || name.starts_with('#')
        || name.ends_with('~')
        || name == "4913"
        || [
            ".swp",
            ".swo",
            ".swx",
            ".tmp",
            ".part",
            ".crdownload",
            ".kindred-tmp",
        ]
        .iter()
        .any(|s| name.ends_with(s))
}

/// Whether `path` is a top-level, not hidden `*.toml` of the drop folder
/// `drop_abs`: a candidate lineage file.
pub(super) fn is_top_level_toml(drop_abs: &Path, path: &Path) -> bool {
    path.parent() == Some(drop_abs)
        && path.extension().is_some_and(|x| x == "toml")
        && !path
            .file_name()
            .is_some_and(|n| n.to_string_lossy().starts_with('.'))
}

/// The top-level `*.toml` files of the drop folder, sorted.
pub(super) fn top_level_tomls(drop_abs: &Path) -> Vec<PathBuf> {
    let Ok(dir) = std::fs::read_dir(drop_abs) else {
        return Vec::new();
    };
    let mut out: Vec<PathBuf> = dir
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml") && p.is_file())
        .collect();
    out.sort();
    out
}

/// `name` if it is a valid lineage name ([`crate::lineage::is_valid_id`]).
pub(super) fn safe_name(name: &str) -> Option<String> {
    crate::lineage::is_valid_id(name).then(|| name.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_checked() {
        assert_eq!(safe_name("case2").as_deref(), Some("case2"));
        assert_eq!(safe_name("a.b-c_d").as_deref(), Some("a.b-c_d"));
        assert_eq!(safe_name("../x"), None);
        assert_eq!(safe_name(".hidden"), None);
        assert_eq!(safe_name(""), None);
        assert_eq!(safe_name(&"x".repeat(crate::lineage::MAX_ID_LEN + 1)), None);
    }

    #[test]
    fn output_and_temporary_files_are_ignored() {
        let out = Path::new("/d/out");
        for p in [
            "/d/out/fam/a.glb",
            "/d/out",
            "/d/.fam.toml.swp",
            "/d/fam.toml~",
            "/d/#fam.toml#",
            "/d/.#fam.toml",
            "/d/4913",
            "/d/f.glb.part",
            "/d/.fam.kindred-lock",
        ] {
            assert!(ignored(out, Path::new(p)), "{p}");
        }
        for p in ["/d/fam.toml", "/d/founders/f.glb", "/d/outside.glb"] {
            assert!(!ignored(out, Path::new(p)), "{p}");
        }
    }

    #[test]
    fn candidate_lineage_files_are_top_level_tomls() {
        let drop = Path::new("/d");
        assert!(is_top_level_toml(drop, Path::new("/d/fam.toml")));
        assert!(!is_top_level_toml(drop, Path::new("/d/.fam.toml")));
        assert!(!is_top_level_toml(drop, Path::new("/d/sub/fam.toml")));
        assert!(!is_top_level_toml(drop, Path::new("/d/fam.glb")));
    }
}
