//! A lineage file read raw, before validation: whether it is a lineage, its
//! name and the files it names. The watch daemon needs these for a file
//! that does not validate yet (so that fixing a file it names rebuilds it).

use std::path::{Path, PathBuf};

/// Whether a TOML file is a lineage: it has a `[lineage]` table.
pub fn is_lineage_file(path: &Path) -> bool {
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
    crate::input::read_text_limited(path, super::MAX_LINEAGE_BYTES)
        .ok()
        .flatten()
}

/// The `[lineage] name` of a lineage file, read raw.
pub fn raw_name(path: &Path) -> Option<String> {
    let table = raw_text(path)?.parse::<toml::Table>().ok()?;
    Some(table.get("lineage")?.get("name")?.as_str()?.to_string())
}

/// The files a lineage TOML names, read from its raw TOML (so they are known
/// even when it does not validate). `None` when it does not parse.
///
/// Keep it beside [`super::schema`]: every schema field that names a file
/// must be listed here, or the daemon will not rebuild when that file
/// changes.
pub fn raw_inputs(path: &Path) -> Option<Vec<PathBuf>> {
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
