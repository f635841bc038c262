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

/// Width and height from a PNG's IHDR chunk.
fn png_size(path: &std::path::Path) -> (u32, u32) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(
        bytes.starts_with(b"\x89PNG\r\n\x1a\n") && &bytes[12..16] == b"IHDR",
        "{}: not a PNG",
        path.display()
    );
    let word = |at: usize| u32::from_be_bytes(bytes[at..at + 4].try_into().expect("4 bytes"));
    (word(16), word(20))
}

#[test]
fn tree_renders_portraits_and_a_contact_sheet() {
    let (dir, out) = case1_output();
    let portraits = dir.path().join("faces.png");
    let sheet = dir.path().join("kofi_yui.png");
    let tree = kindred()
        .arg("tree")
        .arg(&out)
        .arg("--portraits")
        .arg(&portraits)
        .arg("--contact-sheet")
        .arg(&sheet)
        .args(["--couple", "kofi,yui", "--tile", "64"])
        .output()
        .expect("tree");
    assert!(
        tree.status.success(),
        "kindred tree --portraits failed: {}",
        String::from_utf8_lossy(&tree.stderr)
    );
    assert!(dir.path().join("case1.blend").is_file(), "no .blend saved");
    // docs/blender.md, "Portraits": tile T = 64 gives cells 2T + T/16 = 132 px
    // wide and T + T/4 = 80 px tall, 164 px per layout unit along a row, 112 px
    // per row, a margin of 16 px and a 16 px title strip. kofi and yui over their
    // three children: children at x = 0, 1, 2, two rows.
    assert_eq!(
        png_size(&sheet),
        (2 * 16 + 2 * 164 + 132, 2 * 16 + 16 + 112 + 80)
    );
    // case1's layout (src/layout) spans x 0..5 in four rows (generations 0..3).
    assert_eq!(
        png_size(&portraits),
        (2 * 16 + 5 * 164 + 132, 2 * 16 + 16 + 3 * 112 + 80)
    );
}

#[test]
fn tree_refuses_a_couple_that_is_not_one() {
    let (dir, out) = case1_output();
    let sheet = dir.path().join("sheet.png");
    let tree = kindred()
        .arg("tree")
        .arg(&out)
        .arg("--contact-sheet")
        .arg(&sheet)
        .args(["--couple", "kofi,mei"])
        .output()
        .expect("tree");
    assert_eq!(tree.status.code(), Some(6), "exit code 6 = Blender failed");
    let stderr = String::from_utf8_lossy(&tree.stderr);
    assert!(
        stderr.contains("kofi and mei are not a couple") && stderr.contains("manifest.json"),
        "{stderr}"
    );
    assert!(!sheet.exists() && !dir.path().join("case1.blend").exists());

    let alone = kindred()
        .arg("tree")
        .arg(&out)
        .args(["--couple", "kofi,yui"])
        .output()
        .expect("tree");
    assert_eq!(
        alone.status.code(),
        Some(2),
        "--couple needs --contact-sheet"
    );
    let bad = kindred()
        .arg("tree")
        .arg(&out)
        .arg("--contact-sheet")
        .arg(&sheet)
        .args(["--couple", "kofi"])
        .output()
        .expect("tree");
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("FATHER,MOTHER"));
}
