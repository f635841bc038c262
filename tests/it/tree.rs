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

// ------------------------------------------ a user's Python environment

/// The small grid lineage's output in a temporary folder.
fn grid_output() -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = dir.path().join("grid");
    let run = kindred()
        .args(["run", "tests/lineages/mesh/good.toml", "-q", "--out"])
        .arg(&out)
        .output()
        .expect("run");
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    (dir, out)
}

/// A folder `site` holding a numpy that fails to import.
fn broken_numpy(dir: &std::path::Path) -> PathBuf {
    let site = dir.join("site");
    std::fs::create_dir_all(site.join("numpy")).expect("mkdir");
    std::fs::write(
        site.join("numpy/__init__.py"),
        "raise ImportError('this numpy is broken on purpose')\n",
    )
    .expect("write");
    site
}

fn executable(path: &std::path::Path, text: &str) {
    use std::os::unix::fs::PermissionsExt;
    std::fs::write(path, text).expect("write script");
    std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o755)).expect("chmod");
}

/// What breaks Debian's Blender (a system-Python build) for a user with pyenv or a
/// virtualenv: a `python3.11` of another installation first on PATH (Blender takes
/// its Python home from it: here one whose library has no `encodings`, so Python
/// cannot start), and PYTHONPATH / PYTHONHOME pointing elsewhere (here a numpy that
/// fails to import, which the glTF importer needs). `kindred tree` starts Blender
/// with a clean Python environment, so neither reaches it.
#[test]
fn tree_is_immune_to_the_users_python_environment() {
    let (dir, out) = grid_output();
    let fake = dir.path().join("pyenv");
    std::fs::create_dir_all(fake.join("bin")).expect("mkdir");
    std::fs::create_dir_all(fake.join("lib/python3.11")).expect("mkdir");
    std::fs::write(
        fake.join("lib/python3.11/os.py"),
        "# not the real os module\n",
    )
    .expect("os.py");
    for name in ["python3.11", "python3", "python"] {
        executable(&fake.join("bin").join(name), "#!/bin/sh\nexit 1\n");
    }
    let path = format!(
        "{}:{}",
        fake.join("bin").display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let site = broken_numpy(dir.path());
    for (what, env) in [
        (
            "a pyenv python3.11 first on PATH",
            vec![("PATH", path.clone())],
        ),
        (
            "PYTHONPATH with a broken numpy",
            vec![("PYTHONPATH", site.display().to_string())],
        ),
        (
            "PYTHONHOME of another Python",
            vec![("PYTHONHOME", fake.display().to_string())],
        ),
    ] {
        let blend = dir.path().join("grid.blend");
        let _ = std::fs::remove_file(&blend);
        let tree = kindred()
            .arg("tree")
            .arg(&out)
            .envs(env)
            .output()
            .expect("tree");
        assert!(
            tree.status.success(),
            "kindred tree with {what} failed: {}",
            String::from_utf8_lossy(&tree.stderr)
        );
        assert!(blend.is_file(), "{what}: no .blend");
    }
}

/// When Blender's Python fails, kindred shows the end of the traceback (the cause),
/// not only the script's one-line summary (`glTF import failed: … ops.py:113`).
#[test]
fn a_blender_python_failure_shows_the_traceback_cause() {
    let (dir, out) = grid_output();
    let site = broken_numpy(dir.path());
    // A Blender whose own start-up script breaks its numpy, after kindred cleaned the
    // environment: the failure kindred must explain.
    let wrapper = dir.path().join("blender-with-broken-numpy");
    executable(
        &wrapper,
        &format!(
            "#!/bin/sh\nPYTHONPATH='{}' exec blender \"$@\"\n",
            site.display()
        ),
    );
    let tree = kindred()
        .arg("tree")
        .arg(&out)
        .arg("--blender")
        .arg(&wrapper)
        .output()
        .expect("tree");
    assert_eq!(tree.status.code(), Some(6));
    let stderr = String::from_utf8_lossy(&tree.stderr);
    assert!(stderr.contains("glTF import failed"), "{stderr}");
    assert!(
        stderr.contains("Blender's Python traceback ended with:")
            && stderr.contains("import numpy as np")
            && stderr.contains("ImportError: this numpy is broken on purpose"),
        "{stderr}"
    );
}
