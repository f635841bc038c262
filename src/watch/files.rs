//! Which files of the drop folder matter: the event paths to ignore, the
//! top-level TOMLs that are lineages, and what a lineage file names when
//! read raw (so that it is known even when the file does not validate).

use std::path::{Path, PathBuf};

use crate::config;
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

/// Whether a TOML file is a lineage: it has a `[lineage]` table.
pub(super) fn is_lineage_file(path: &Path) -> bool {
    raw_text(path).is_some_and(|text| is_lineage_text(&text))
}

/// Whether a TOML text has a `[lineage]` table: a line `[lineage]`, or a
/// top-level `lineage` table once parsed.
fn is_lineage_text(text: &str) -> bool {
    let header = text.lines().any(|l| {
        let l = l.trim();
        l.strip_prefix("[lineage]")
            .is_some_and(|rest| rest.trim().is_empty() || rest.trim_start().starts_with('#'))
    });
    header
        || text
            .parse::<toml::Table>()
            .is_ok_and(|t| t.get("lineage").is_some_and(toml::Value::is_table))
}

/// A TOML file's text, read as the loader reads it (a regular file within
/// the size limit: a FIFO here must not hang the daemon).
fn raw_text(path: &Path) -> Option<String> {
    crate::input::read_text_limited(path, config::MAX_TOML_BYTES)
        .ok()
        .flatten()
}

/// The `[lineage] name` of a lineage file, read raw.
pub(super) fn raw_name(path: &Path) -> Option<String> {
    let table = raw_text(path)?.parse::<toml::Table>().ok()?;
    Some(table.get("lineage")?.get("name")?.as_str()?.to_string())
}

/// A name usable as a file name in the output folder.
///
/// The rule is that of `config`'s `check_id` (which reports a problem
/// rather than answering yes or no, so it cannot be called from here); keep
/// the two the same, or give `check_id` a pure predicate beside
/// [`crate::lineage::MAX_ID_LEN`] that both use.
pub(super) fn safe_name(name: &str) -> Option<String> {
    let ok = !name.is_empty()
        && name.len() <= crate::lineage::MAX_ID_LEN
        && !name.starts_with('.')
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'));
    ok.then(|| name.to_string())
}

/// The files a lineage TOML names, read from its raw TOML (so they are known
/// even when it does not validate). `None` when it does not parse.
///
/// This re-encodes which schema fields are paths; it belongs beside
/// `config`'s schema (issue 15), which is outside the watch module.
pub(super) fn raw_inputs(path: &Path) -> Option<Vec<PathBuf>> {
    let table = raw_text(path)?.parse::<toml::Table>().ok()?;
    let base = path.parent().unwrap_or(Path::new("")).to_path_buf();
    let mut out = Vec::new();
    let string = |v: Option<&toml::Value>| v.and_then(toml::Value::as_str).map(str::to_string);
    let lineage = table.get("lineage");
    if let Some(g) = string(lineage.and_then(|l| l.get("genome")))
        && g != "default"
    {
        out.push(base.join(g));
    }
    let mesh = table.get("mesh");
    for key in ["female_average", "male_average"] {
        if let Some(f) = string(mesh.and_then(|m| m.get(key))) {
            out.push(base.join(f));
        }
    }
    region_weights(&table, &base, &mut out);
    if let Some(r) = string(mesh.and_then(|m| m.get("regions"))) {
        let regions = base.join(r);
        if let Some(t) = raw_text(&regions).and_then(|s| s.parse::<toml::Table>().ok()) {
            let rbase = regions.parent().unwrap_or(Path::new("")).to_path_buf();
            region_weights(&t, &rbase, &mut out);
        }
        out.push(regions);
    }
    for f in table
        .get("founder")
        .and_then(toml::Value::as_array)
        .into_iter()
        .flatten()
    {
        if let Some(m) = string(f.get("mesh")) {
            out.push(base.join(m));
        }
    }
    Some(out)
}

fn region_weights(table: &toml::Table, base: &Path, out: &mut Vec<PathBuf>) {
    let regions = table.get("region").and_then(toml::Value::as_table);
    for r in regions.into_iter().flat_map(|t| t.values()) {
        if let Some(w) = r.get("weights").and_then(toml::Value::as_str) {
            out.push(base.join(w));
        }
    }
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

    #[test]
    fn lineage_files_have_a_lineage_table() {
        assert!(is_lineage_text("[lineage]\nname = \"a\"\n"));
        assert!(is_lineage_text("  [lineage]  # the header\n"));
        assert!(is_lineage_text("lineage = { name = \"a\" }\n"));
        // Half-saved: the header is enough.
        assert!(is_lineage_text("[lineage]\nname = \n"));
        assert!(!is_lineage_text("[gene.height]\n"));
        assert!(!is_lineage_text("[other.lineage]\nname = \"a\"\n"));
        assert!(!is_lineage_text("lineage = 3\n"));
    }

    #[test]
    fn raw_inputs_are_read_from_a_lineage_that_does_not_validate() {
        let dir = std::env::temp_dir().join(format!("kindred-raw-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("r")).unwrap();
        let file = dir.join("fam.toml");
        std::fs::write(
            &file,
            "[lineage]\nname = \"fam\"\ngenome = \"g.toml\"\nnot_a_field = 1\n\
             [mesh]\nmale_average = \"m.glb\"\nregions = \"r/regions.toml\"\n\
             [[founder]]\nmesh = \"f1.glb\"\n[[founder]]\nid = \"x\"\n",
        )
        .unwrap();
        std::fs::write(
            dir.join("r/regions.toml"),
            "[region.head]\nweights = \"w.png\"\n",
        )
        .unwrap();
        assert_eq!(raw_name(&file).as_deref(), Some("fam"));
        assert_eq!(
            raw_inputs(&file).unwrap(),
            [
                dir.join("g.toml"),
                dir.join("m.glb"),
                dir.join("r/w.png"),
                dir.join("r/regions.toml"),
                dir.join("f1.glb"),
            ]
        );
        std::fs::write(&file, "[lineage\n").unwrap();
        assert_eq!(raw_inputs(&file), None);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
