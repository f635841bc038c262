//! ARCHITECTURE.md's invariants that a reading of the source can check.

use crate::support::root;

/// Lines of the `.rs` files directly under `src/<dir>` that name one of
/// `forbidden` outside comments, as `path:line: name: line`. Asserts the
/// folder holds at least `min_files` files, so a moved folder fails loudly.
fn forbidden_uses(dir: &str, forbidden: &[&str], min_files: usize) -> Vec<String> {
    let dir = root().join("src").join(dir);
    let mut files = 0;
    let mut found = Vec::new();
    for entry in std::fs::read_dir(&dir).expect("source folder") {
        let path = entry.expect("entry").path();
        if path.extension().is_none_or(|e| e != "rs") {
            continue;
        }
        files += 1;
        let text = std::fs::read_to_string(&path).expect("source");
        for (n, line) in text.lines().enumerate() {
            // Doc and plain comments may name other layers.
            if line.trim_start().starts_with("//") {
                continue;
            }
            for f in forbidden.iter().filter(|f| line.contains(*f)) {
                found.push(format!(
                    "{}:{}: {f}: {}",
                    path.display(),
                    n + 1,
                    line.trim()
                ));
            }
        }
    }
    assert!(
        files >= min_files,
        "fixture: only {files} files under {}",
        dir.display()
    );
    found
}

/// "The genetics core does no I/O and cannot fail on valid data": nothing
/// under `src/genetics/` names the file system, the process or the
/// environment, nor reaches into the layers above it (config, meshes,
/// outputs).
#[test]
fn the_genetics_core_does_no_io_and_reaches_no_layer_above() {
    let found = forbidden_uses(
        "genetics",
        &[
            "std::fs",
            "std::io",
            "std::env",
            "std::net",
            "std::process",
            "crate::config",
            "crate::mesh",
            "crate::build",
            "crate::output",
            "crate::commands",
        ],
        5,
    );
    assert!(
        found.is_empty(),
        "the genetics core reaches out:\n{}",
        found.join("\n")
    );
}

/// Meshes are read and expressed from the validated [`kindred::lineage`],
/// never from the TOML layer, and know nothing of the frontends.
#[test]
fn the_mesh_layer_reads_no_config_and_no_frontend() {
    let found = forbidden_uses(
        "mesh",
        &["crate::config", "crate::build", "crate::commands"],
        8,
    );
    assert!(
        found.is_empty(),
        "the mesh layer reaches up:\n{}",
        found.join("\n")
    );
}
