//! The watch daemon against issue 16: hostile files dropped into it under a
//! 1 GiB address-space limit (it stays alive and answers SIGTERM), a drop
//! folder deleted and recreated, outputs that would never build, a renamed
//! lineage file, and a manual `run` during a daemon build (the shared lock).

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use kindred::error::exit;

use crate::hostile::{AMPLIFICATION_INDICES, ONE_GIB, amplification_glb};
use crate::support::{files as snapshot, kindred, root};

const TIMEOUT: Duration = Duration::from_secs(60);

/// A drop folder holding the corpus's good lineage as `good.toml` and its
/// meshes; the output outside it, in `out/`.
struct DropDir {
    tmp: tempfile::TempDir,
}

impl DropDir {
    fn new() -> Self {
        let d = DropDir {
            tmp: tempfile::tempdir().expect("tempdir"),
        };
        d.fill();
        d
    }

    fn fill(&self) {
        fs::create_dir_all(self.dir().join("meshes")).expect("mkdir");
        for m in ["a_male.glb", "b_female.glb"] {
            fs::copy(
                root().join("tests/corpus/meshes").join(m),
                self.dir().join("meshes").join(m),
            )
            .expect("copy");
        }
        fs::write(self.dir().join("good.toml"), good()).expect("lineage");
    }

    fn dir(&self) -> PathBuf {
        self.tmp.path().join("drop")
    }

    fn out(&self) -> PathBuf {
        self.tmp.path().join("out")
    }

    fn status(&self) -> Option<serde_json::Value> {
        let text = fs::read_to_string(self.out().join("good.status.json")).ok()?;
        serde_json::from_str(&text).ok()
    }

    /// Waits for a status of a build after `after` with `state`, whose
    /// message holds `needle`; returns it.
    #[track_caller]
    fn wait(&self, daemon: &mut Child, after: u64, state: &str, needle: &str) -> serde_json::Value {
        let start = Instant::now();
        loop {
            if let Some(s) = self.status().filter(|s| {
                s["build"].as_u64().unwrap_or(0) > after
                    && s["state"] == state
                    && s["message"].as_str().is_some_and(|m| m.contains(needle))
            }) {
                return s;
            }
            assert!(
                daemon.try_wait().expect("wait").is_none(),
                "the daemon exited waiting for {state} '{needle}'"
            );
            assert!(
                start.elapsed() < TIMEOUT,
                "no {state} status with '{needle}' after build {after}; last: {:?}",
                self.status()
            );
            std::thread::sleep(Duration::from_millis(20));
        }
    }
}

fn good() -> String {
    fs::read_to_string(root().join("tests/corpus/good.toml")).expect("good")
}

/// Starts `kindred watch DROP --out OUT` (under `prlimit --as` when given).
fn watch(drop: &DropDir, limit: Option<u64>, extra: &[&str]) -> Child {
    let bin = env!("CARGO_BIN_EXE_kindred");
    let mut command = match limit {
        Some(l) => {
            let mut c = Command::new("prlimit");
            c.arg(format!("--as={l}")).arg("--").arg(bin);
            c
        }
        None => Command::new(bin),
    };
    command
        .arg("watch")
        .arg(drop.dir())
        .arg("--out")
        .arg(drop.out())
        .args(["--jobs", "1", "--settle", "200"])
        .args(extra)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("kindred watch starts")
}

/// SIGTERM, then the exit code (within the timeout).
fn terminate(mut daemon: Child) -> Option<i32> {
    let _ = Command::new("kill")
        .arg("-TERM")
        .arg(daemon.id().to_string())
        .status();
    let start = Instant::now();
    while start.elapsed() < TIMEOUT {
        if let Some(status) = daemon.try_wait().expect("wait") {
            return status.code();
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let _ = daemon.kill();
    let _ = daemon.wait();
    None
}

#[test]
fn hostile_files_in_a_watched_folder_under_1_gib_leave_the_daemon_serving() {
    let drop = DropDir::new();
    fs::write(
        drop.dir().join("meshes/amp.glb"),
        amplification_glb(AMPLIFICATION_INDICES),
    )
    .expect("amp");
    let status = Command::new("mkfifo")
        .arg(drop.dir().join("pipe.toml"))
        .status()
        .expect("mkfifo");
    assert!(status.success());
    let mut daemon = watch(&drop, Some(ONE_GIB), &[]);
    let lineage = drop.dir().join("good.toml");
    let mut build = drop.wait(&mut daemon, 0, "ok", "")["build"]
        .as_u64()
        .expect("n");
    let good_output = snapshot(&drop.out().join("good"));
    for (edit, needle) in [
        (
            good().replace("meshes/b_female.glb", "meshes/amp.glb"),
            "decoding it would take",
        ),
        (good() + "\n[mesh]\nregions = \"pipe.toml\"\n", "FIFO"),
    ] {
        fs::write(&lineage, edit).expect("edit");
        build = drop.wait(&mut daemon, build, "error", needle)["build"]
            .as_u64()
            .expect("n");
        assert!(snapshot(&drop.out().join("good")) == good_output);
    }
    fs::write(&lineage, good().replace("seed = 7", "seed = 8")).expect("edit");
    drop.wait(&mut daemon, build, "ok", "");
    assert_eq!(terminate(daemon), Some(0), "SIGTERM stops it cleanly");
}

#[test]
fn a_drop_folder_deleted_and_recreated_is_watched_again() {
    let drop = DropDir::new();
    let mut daemon = watch(&drop, None, &[]);
    let build = drop.wait(&mut daemon, 0, "ok", "")["build"]
        .as_u64()
        .expect("n");
    fs::remove_dir_all(drop.dir()).expect("rm");
    drop.wait(&mut daemon, build, "error", "was removed");
    // Give the daemon a moment to see the folder gone before it is back.
    std::thread::sleep(Duration::from_millis(300));
    drop.fill();
    // The status said "was removed": any ok status now is a new build (its
    // count starts again with the lineage's new entry).
    let build = drop.wait(&mut daemon, 0, "ok", "")["build"]
        .as_u64()
        .expect("n");
    // And it keeps following edits.
    fs::write(
        drop.dir().join("good.toml"),
        good().replace("seed = 7", "seed = 9"),
    )
    .expect("edit");
    drop.wait(&mut daemon, build, "ok", "");
    let manifest: serde_json::Value =
        serde_json::from_slice(&fs::read(drop.out().join("good/manifest.json")).expect("manifest"))
            .expect("json");
    assert_eq!(manifest["seed"], 9);
    assert_eq!(terminate(daemon), Some(0));
}

#[test]
fn an_output_that_is_or_holds_the_drop_folder_is_refused() {
    let drop = DropDir::new();
    let parent = drop.tmp.path().to_path_buf();
    for out in [drop.dir(), parent] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_kindred"))
            .arg("watch")
            .arg(drop.dir())
            .arg("--out")
            .arg(&out)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .expect("spawn");
        let start = Instant::now();
        let code = loop {
            if let Some(s) = child.try_wait().expect("wait") {
                break s.code();
            }
            if start.elapsed() > TIMEOUT {
                let _ = child.kill();
                break None;
            }
            std::thread::sleep(Duration::from_millis(20));
        };
        let stderr = child
            .wait_with_output()
            .map(|o| String::from_utf8_lossy(&o.stderr).into_owned())
            .unwrap_or_default();
        assert_eq!(
            code,
            Some(i32::from(exit::USAGE)),
            "{}: {stderr}",
            out.display()
        );
        assert!(stderr.contains("would never build"), "{stderr}");
    }
}

#[test]
fn a_lineage_file_renamed_to_an_earlier_name_keeps_an_ok_status() {
    let drop = DropDir::new();
    let mut daemon = watch(&drop, None, &[]);
    drop.wait(&mut daemon, 0, "ok", "");
    fs::rename(drop.dir().join("good.toml"), drop.dir().join("a_good.toml")).expect("mv");
    let start = Instant::now();
    loop {
        let s = drop.status().expect("status");
        if s["file"]
            .as_str()
            .is_some_and(|f| f.ends_with("a_good.toml"))
            && s["state"] == "ok"
        {
            break;
        }
        assert!(start.elapsed() < TIMEOUT, "status: {s}");
        std::thread::sleep(Duration::from_millis(20));
    }
    // Nothing overwrites it with "was removed" afterwards.
    std::thread::sleep(Duration::from_millis(1000));
    let s = drop.status().expect("status");
    assert_eq!(s["state"], "ok", "{s}");
    assert!(
        s["file"]
            .as_str()
            .is_some_and(|f| f.ends_with("a_good.toml")),
        "{s}"
    );
    assert_eq!(terminate(daemon), Some(0));
}

/// What a lineage gives when run alone into a fresh folder.
fn alone(lineage: &Path, dir: &Path) -> std::collections::BTreeMap<PathBuf, Vec<u8>> {
    let out = dir.join(format!(
        "alone-{}",
        lineage.file_stem().expect("stem").to_string_lossy()
    ));
    let r = kindred(&[
        "run",
        "-q",
        "--allow-outside",
        lineage.to_str().expect("utf-8"),
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    snapshot(&out)
}

#[test]
fn a_manual_run_during_a_daemon_build_waits_its_turn() {
    let drop = DropDir::new();
    // The manual run: the same lineage name and output, another seed.
    let manual = drop.tmp.path().join("manual.toml");
    fs::write(
        &manual,
        good()
            .replace("seed = 7", "seed = 11")
            .replace("meshes/", "drop/meshes/"),
    )
    .expect("manual");
    let expected = [
        alone(&drop.dir().join("good.toml"), drop.tmp.path()),
        alone(&manual, drop.tmp.path()),
    ];
    let mut daemon = watch(&drop, None, &[]);
    let mut build = drop.wait(&mut daemon, 0, "ok", "")["build"]
        .as_u64()
        .expect("n");
    let target = drop.out().join("good");
    let mut ends = [0usize; 2];
    let mut waited = 0;
    for round in 0..10 {
        // An edit the daemon rebuilds and a manual run of the same output at
        // about the same moment, in either order.
        let seed = if round % 2 == 0 {
            "seed = 7 "
        } else {
            "seed = 7"
        };
        let edit = || {
            fs::write(
                drop.dir().join("good.toml"),
                good().replace("seed = 7", seed),
            )
        };
        if round % 2 == 1 {
            edit().expect("edit");
            std::thread::sleep(Duration::from_millis(60));
        }
        let manual_run = Command::new(env!("CARGO_BIN_EXE_kindred"))
            .args(["run", "-q", "--allow-outside"])
            .arg(&manual)
            .arg("--out")
            .arg(&target)
            .stderr(Stdio::piped())
            .spawn()
            .expect("spawn");
        if round % 2 == 0 {
            edit().expect("edit");
        }
        let o = manual_run.wait_with_output().expect("wait");
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(0), "{stderr}");
        waited += usize::from(stderr.contains("waiting for another kindred build"));
        build = drop.wait(&mut daemon, build, "ok", "")["build"]
            .as_u64()
            .expect("n");
        let now = snapshot(&target);
        let which = expected
            .iter()
            .position(|e| *e == now)
            .unwrap_or_else(|| panic!("round {round}: not one complete run: {:?}", now.keys()));
        ends[which] += 1;
    }
    eprintln!(
        "manual run during daemon builds (10 rounds): {} ended as the daemon's, {} as the manual run's; the manual run waited for the daemon {waited} times",
        ends[0], ends[1]
    );
    assert_eq!(terminate(daemon), Some(0));
}
