//! `kindred tree`: finding and calling Blender for the family-tree step.

use std::path::PathBuf;

use crate::support::kindred_command as kindred;

/// A temporary folder holding case1's output in `case1/`.
fn case1_output() -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = dir.path().join("case1");
    let run = kindred()
        .args(["run", "examples/case1.toml", "-q", "--out"])
        .arg(&out)
        .output()
        .expect("run");
    assert!(
        run.status.success(),
        "run failed: {}",
        String::from_utf8_lossy(&run.stderr)
    );
    (dir, out)
}

#[test]
fn tree_builds_a_blend_with_the_real_blender() {
    let (dir, out) = case1_output();
    let tree = kindred().arg("tree").arg(&out).output().expect("tree");
    assert!(
        tree.status.success(),
        "kindred tree failed (is Debian's blender installed? run scripts/setup.sh): {}",
        String::from_utf8_lossy(&tree.stderr)
    );
    // Beside the output folder, not in it: the next run replaces the folder.
    let blend = dir.path().join("case1.blend");
    let bytes = std::fs::read(&blend).expect("case1.blend written beside the output");
    assert!(
        bytes.starts_with(b"BLENDER"),
        "not a .blend file: {:?}",
        &bytes[..bytes.len().min(12)]
    );
}

#[test]
fn tree_says_clearly_when_blender_is_missing() {
    let (dir, out) = case1_output();

    let missing = kindred()
        .arg("tree")
        .arg(&out)
        .env("PATH", dir.path())
        .env_remove("KINDRED_BLENDER")
        .output()
        .expect("tree");
    assert_eq!(
        missing.status.code(),
        Some(6),
        "exit code 6 = Blender missing"
    );
    let stderr = String::from_utf8_lossy(&missing.stderr);
    assert!(
        stderr.contains("Blender is not installed") && stderr.contains("--blender"),
        "{stderr}"
    );

    let wrong = kindred()
        .arg("tree")
        .arg(&out)
        .args(["--blender", "/no/such/blender"])
        .output()
        .expect("tree");
    assert_eq!(wrong.status.code(), Some(6));
    assert!(String::from_utf8_lossy(&wrong.stderr).contains("/no/such/blender"));
}

#[test]
fn tree_needs_a_run_first() {
    let dir = tempfile::tempdir().expect("temp dir");
    let empty = kindred()
        .arg("tree")
        .arg(dir.path())
        .output()
        .expect("tree");
    assert_eq!(empty.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&empty.stderr).contains("run `kindred run` first"));
}
