//! Whose folder an output is, and one build at a time (issue 16, items 1 and
//! 2): kindred replaces only folders it owns (its marker, its files), never
//! one holding the lineage's own files, keeps a symlinked `--out` a symlink,
//! refuses read-only folders before any work, and concurrent runs of one
//! output take turns, so every end state is one complete run.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

use kindred::claim::MARKER;
use kindred::error::exit;

use crate::support::{Run, files as snapshot, kindred, kindred_command, root, scratch_beside};

/// A temporary project: `proj/good.toml` (the corpus's good lineage) with its
/// meshes, plus the user's notes.
fn project() -> (tempfile::TempDir, PathBuf) {
    let tmp = tempfile::tempdir().expect("tempdir");
    let proj = tmp.path().join("proj");
    fs::create_dir_all(proj.join("meshes")).expect("mkdir");
    for m in ["a_male.glb", "b_female.glb"] {
        fs::copy(
            root().join("tests/corpus/meshes").join(m),
            proj.join("meshes").join(m),
        )
        .expect("copy mesh");
    }
    fs::copy(
        root().join("tests/corpus/good.toml"),
        proj.join("good.toml"),
    )
    .expect("copy");
    fs::write(proj.join("notes.txt"), "my notes").expect("notes");
    (tmp, proj)
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 temp path")
}

#[test]
fn a_folder_with_a_manifest_json_of_its_own_is_not_replaced() {
    let (tmp, proj) = project();
    let web = tmp.path().join("web");
    fs::create_dir_all(&web).expect("mkdir");
    fs::write(web.join("manifest.json"), "{}").expect("write");
    fs::write(web.join("index.html"), "x").expect("write");
    let before = snapshot(&web);
    let lineage = proj.join("good.toml");
    let r = kindred(&["run", "-q", s(&lineage), "--out", s(&web)]);
    assert_eq!(r.code, i32::from(exit::USAGE), "{}", r.stderr);
    assert!(
        r.stderr
            .contains("is not a kindred output (it has no .kindred-output marker)")
            && r.stderr.contains("choose another --out"),
        "{}",
        r.stderr
    );
    assert!(snapshot(&web) == before, "the folder is untouched");
    assert!(
        scratch_beside(&web).is_empty(),
        "{:?}",
        scratch_beside(&web)
    );
}

#[test]
fn the_lineages_own_folder_is_never_the_output() {
    let (_tmp, proj) = project();
    // As in the issue: the project also holds a manifest.json (of a web
    // viewer, say), which once made it look like kindred's output.
    fs::write(
        proj.join("manifest.json"),
        "{\n  \"format\": \"kindred.manifest\"\n}\n",
    )
    .expect("manifest");
    let before = snapshot(&proj);
    let lineage = proj.join("good.toml");
    // --out the lineage's folder, and --out a folder above it.
    for out in [proj.clone(), proj.parent().expect("parent").to_path_buf()] {
        let r = kindred(&["run", "-q", s(&lineage), "--out", s(&out)]);
        assert_eq!(r.code, i32::from(exit::USAGE), "{}", r.stderr);
        assert!(
            r.stderr.contains("a file of the lineage"),
            "{}: {}",
            out.display(),
            r.stderr
        );
    }
    // Even when it looks like a kindred output (a marker put there by hand).
    fs::write(proj.join(MARKER), kindred::claim::marker("good")).expect("marker");
    let r = kindred(&["run", "-q", s(&lineage), "--out", s(&proj)]);
    assert_eq!(r.code, i32::from(exit::USAGE), "{}", r.stderr);
    fs::remove_file(proj.join(MARKER)).expect("rm marker");
    assert!(snapshot(&proj) == before, "nothing of the project was lost");
}

#[test]
fn out_dot_is_checked_before_any_work() {
    // The founders are broken: had the work started first, the error would
    // be about them (exit 4). `--out .` is refused first (exit 2).
    let (_tmp, proj) = project();
    fs::write(proj.join("meshes/a_male.glb"), "not a glb").expect("break");
    let o = kindred_command()
        .current_dir(&proj)
        .args(["run", "-q", "good.toml", "--out", "."])
        .output()
        .expect("runs");
    let r = Run {
        code: o.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&o.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&o.stderr).into_owned(),
    };
    assert_eq!(r.code, i32::from(exit::USAGE), "{}", r.stderr);
    assert!(r.stderr.contains("a file of the lineage"), "{}", r.stderr);
}

#[test]
fn a_symlinked_out_stays_a_symlink_and_its_target_gets_the_new_output() {
    let (tmp, proj) = project();
    let real = tmp.path().join("real");
    let link = tmp.path().join("link");
    std::os::unix::fs::symlink(&real, &link).expect("ln");
    let lineage = proj.join("good.toml");
    fs::create_dir_all(&real).expect("mkdir");
    for seed in ["7", "8"] {
        let text = fs::read_to_string(&lineage).expect("read");
        fs::write(
            &lineage,
            text.replace("seed = 7", &format!("seed = {seed}")),
        )
        .expect("w");
        let r = kindred(&["run", "-q", s(&lineage), "--out", s(&link)]);
        assert_eq!(r.code, 0, "{}", r.stderr);
        assert!(
            fs::symlink_metadata(&link)
                .expect("link")
                .file_type()
                .is_symlink(),
            "--out stays a symlink"
        );
        let manifest: serde_json::Value =
            serde_json::from_slice(&fs::read(real.join("manifest.json")).expect("manifest"))
                .expect("json");
        assert_eq!(
            manifest["seed"].to_string(),
            seed,
            "the target has the new output"
        );
        fs::write(&lineage, text).expect("restore");
    }
}

#[test]
fn a_dangling_symlinked_out_is_refused() {
    let (tmp, proj) = project();
    let link = tmp.path().join("link");
    std::os::unix::fs::symlink(tmp.path().join("nowhere"), &link).expect("ln");
    let lineage = proj.join("good.toml");
    let r = kindred(&["run", "-q", s(&lineage), "--out", s(&link)]);
    assert_eq!(r.code, i32::from(exit::USAGE), "{}", r.stderr);
    assert!(r.stderr.contains("does not exist"), "{}", r.stderr);
    assert!(fs::symlink_metadata(&link).is_ok_and(|m| m.file_type().is_symlink()));
}

/// Makes a folder read-only for this process: `chattr +i` as root (root
/// ignores permission bits), `chmod 555` otherwise. Undone on drop.
struct ReadOnly(PathBuf, bool);

impl ReadOnly {
    fn new(dir: &Path) -> Self {
        use std::os::unix::fs::MetadataExt;
        let root = fs::metadata("/proc/self").is_ok_and(|m| m.uid() == 0);
        let ok = if root {
            std::process::Command::new("chattr")
                .arg("+i")
                .arg(dir)
                .status()
                .is_ok_and(|s| s.success())
        } else {
            std::process::Command::new("chmod")
                .arg("555")
                .arg(dir)
                .status()
                .is_ok_and(|s| s.success())
        };
        assert!(ok, "cannot make {} read-only", dir.display());
        ReadOnly(dir.to_path_buf(), root)
    }
}

impl Drop for ReadOnly {
    fn drop(&mut self) {
        let (cmd, arg) = if self.1 {
            ("chattr", "-i")
        } else {
            ("chmod", "755")
        };
        let _ = std::process::Command::new(cmd)
            .arg(arg)
            .arg(&self.0)
            .status();
    }
}

#[test]
fn a_read_only_output_folder_is_refused_up_front_and_leaves_nothing() {
    let (tmp, proj) = project();
    let out = tmp.path().join("out");
    let lineage = proj.join("good.toml");
    let r = kindred(&["run", "-q", s(&lineage), "--out", s(&out)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let before = snapshot(&out);
    {
        let _ro = ReadOnly::new(&out);
        let r = kindred(&["run", "-q", s(&lineage), "--out", s(&out)]);
        assert_eq!(r.code, i32::from(exit::IO), "{}", r.stderr);
        assert!(r.stderr.contains("is read-only"), "{}", r.stderr);
        assert!(
            scratch_beside(&out).is_empty(),
            "{:?}",
            scratch_beside(&out)
        );
    }
    assert!(snapshot(&out) == before);
    // And the next run works as usual.
    let r = kindred(&["run", "-q", s(&lineage), "--out", s(&out)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
}

#[test]
fn an_output_of_an_older_kindred_is_taken_over_and_a_foreign_file_in_it_is_not() {
    let (tmp, proj) = project();
    let out = tmp.path().join("out");
    let lineage = proj.join("good.toml");
    let r = kindred(&["run", "-q", s(&lineage), "--out", s(&out)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(out.join(MARKER).is_file(), "a run marks its output");
    // As an older kindred left it: no marker.
    fs::remove_file(out.join(MARKER)).expect("rm");
    let r = kindred(&["run", "-q", s(&lineage), "--out", s(&out)]);
    assert_eq!(r.code, 0, "an older output is kindred's: {}", r.stderr);
    assert!(out.join(MARKER).is_file());
    // A file the user put in it is never deleted.
    fs::write(out.join("individuals/sketch.png"), "mine").expect("w");
    let r = kindred(&["run", "-q", s(&lineage), "--out", s(&out)]);
    assert_eq!(r.code, i32::from(exit::USAGE), "{}", r.stderr);
    assert!(
        r.stderr
            .contains("holds individuals/sketch.png, which kindred did not write"),
        "{}",
        r.stderr
    );
    assert_eq!(
        fs::read(out.join("individuals/sketch.png")).expect("kept"),
        b"mine"
    );
}

/// One lineage variant (name and seed) in `dir`, sharing the corpus meshes.
fn variant(proj: &Path, name: &str, seed: u64) -> PathBuf {
    let text = fs::read_to_string(proj.join("good.toml")).expect("good");
    let path = proj.join(format!("{name}.toml"));
    fs::write(
        &path,
        text.replace("name = \"good\"", &format!("name = \"{name}\""))
            .replace("seed = 7", &format!("seed = {seed}")),
    )
    .expect("write");
    path
}

#[test]
fn twenty_concurrent_runs_of_one_output_end_as_one_complete_run() {
    let (tmp, proj) = project();
    let lineages = [variant(&proj, "left", 7), variant(&proj, "right", 8)];
    // What each run alone gives.
    let mut expected: Vec<BTreeMap<PathBuf, Vec<u8>>> = Vec::new();
    for (k, l) in lineages.iter().enumerate() {
        let alone = tmp.path().join(format!("alone{k}"));
        let r = kindred(&["run", "-q", s(l), "--out", s(&alone)]);
        assert_eq!(r.code, 0, "{}", r.stderr);
        expected.push(snapshot(&alone));
    }
    assert!(expected[0] != expected[1]);
    let out = tmp.path().join("shared");
    let mut ends = [0usize; 2];
    let (mut ok, mut refused, mut waited) = (0, 0, 0);
    for _round in 0..3 {
        let children: Vec<std::process::Child> = (0..20)
            .map(|i| {
                std::process::Command::new(env!("CARGO_BIN_EXE_kindred"))
                    .args(["run", "-q", "--jobs", "1"])
                    .arg(&lineages[i % 2])
                    .arg("--out")
                    .arg(&out)
                    .stdout(std::process::Stdio::null())
                    .stderr(std::process::Stdio::piped())
                    .spawn()
                    .expect("spawn")
            })
            .collect();
        for child in children {
            let o = child.wait_with_output().expect("wait");
            let stderr = String::from_utf8_lossy(&o.stderr);
            waited += usize::from(stderr.contains("waiting for another kindred build"));
            match o.status.code() {
                Some(0) => ok += 1,
                code => {
                    assert!(
                        stderr.starts_with("error: ") || stderr.contains("\nerror: "),
                        "a failure is a clear refusal ({code:?}): {stderr}"
                    );
                    refused += 1;
                }
            }
        }
        let now = snapshot(&out);
        let which = expected.iter().position(|e| *e == now);
        let which = which.unwrap_or_else(|| {
            panic!(
                "the output is not one complete run: {:?}",
                now.keys().collect::<Vec<_>>()
            )
        });
        ends[which] += 1;
        assert!(
            scratch_beside(&out).is_empty(),
            "{:?}",
            scratch_beside(&out)
        );
    }
    eprintln!(
        "20 concurrent runs x 3 rounds: {ok} exit 0, {refused} refused, {waited} waited; end states: {} left/seed 7, {} right/seed 8",
        ends[0], ends[1]
    );
    assert_eq!(ok + refused, 60);
}
