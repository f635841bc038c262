//! ARCHITECTURE.md's invariants that a reading of the source can check.

use crate::support::root;

/// "The genetics core does no I/O and cannot fail on valid data": nothing
/// under `src/genetics/` names the file system, the process or the
/// environment, nor reaches into the layers above it (config, meshes,
/// outputs).
#[test]
fn the_genetics_core_does_no_io_and_reaches_no_layer_above() {
    let forbidden = [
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
        "crate::watch",
    ];
    let dir = root().join("src/genetics");
    let mut files = 0;
    let mut found = Vec::new();
    for entry in std::fs::read_dir(&dir).expect("src/genetics") {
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
    assert!(files >= 5, "fixture: only {files} files under src/genetics");
    assert!(
        found.is_empty(),
        "the genetics core reaches out:\n{}",
        found.join("\n")
    );
}
