//! `kindred watch` settling on whole exports, with a real watcher on a real
//! folder: an export of five founders written one by one (as
//! `export_founders.py` writes them: a `.kindred-export-*` folder, each GLB
//! moved into place, `founders.json` last) is one build, and `--tree` does
//! not run Blender again after a build that changed nothing.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use glam::Vec3;
use serde_json::{Value, json};

use crate::init::{blob, creature, creature_glb, write_glb};
use crate::support::kindred;

const TIMEOUT: Duration = Duration::from_secs(30);
const NAMES: [&str; 5] = [
    "ann_female",
    "bob_male",
    "cid_male",
    "dee_female",
    "eve_female",
];
const TOWARDS: [Vec3; 5] = [Vec3::X, Vec3::Y, Vec3::Z, Vec3::NEG_X, Vec3::NEG_Z];

/// Five founders of one creature, horns of `height` in five directions.
fn founders(rings: usize, segments: usize, height: f32) -> Vec<kindred::mesh::MeshFile> {
    let base = blob(rings, segments);
    TOWARDS
        .iter()
        .map(|&t| creature(&base, t, height, 1.0, [0.3, 0.3, 0.3]))
        .collect()
}

/// A drop folder with five founders and the lineage `kindred init` writes.
fn drop_folder() -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("tmp");
    for (name, mesh) in NAMES.iter().zip(founders(10, 16, 0.4)) {
        write_glb(&dir.path().join(format!("{name}.glb")), &mesh, Value::Null);
    }
    let init = kindred(&["init", dir.path().to_str().expect("UTF-8")]);
    assert_eq!(init.code, 0, "{}", init.stderr);
    dir
}

/// A running `kindred watch`, killed when dropped.
struct Watch {
    child: Child,
    log: PathBuf,
    out: PathBuf,
}

impl Watch {
    fn start(drop: &Path, extra: &[&str], env: &[(&str, &Path)]) -> Self {
        let log = drop.with_extension("log");
        let mut command = Command::new(env!("CARGO_BIN_EXE_kindred"));
        command
            .arg("watch")
            .arg(drop)
            .args(["--jobs", "1"])
            .args(extra)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(fs::File::create(&log).expect("log"));
        for (k, v) in env {
            command.env(k, v);
        }
        Watch {
            child: command.spawn().expect("kindred watch starts"),
            log,
            out: drop.join("out"),
        }
    }

    fn log(&self) -> String {
        fs::read_to_string(&self.log).unwrap_or_default()
    }

    fn status(&self) -> Option<Value> {
        serde_json::from_str(&fs::read_to_string(self.out.join("lineage.status.json")).ok()?).ok()
    }

    fn builds(&self) -> u64 {
        self.status().and_then(|s| s["build"].as_u64()).unwrap_or(0)
    }

    /// Waits until `f` holds, failing with the log after the timeout.
    #[track_caller]
    fn wait(&mut self, what: &str, f: impl Fn(&Self) -> bool) {
        let start = Instant::now();
        while !f(self) {
            assert!(
                self.child.try_wait().expect("wait").is_none(),
                "the daemon exited: {}",
                self.log()
            );
            assert!(
                start.elapsed() < TIMEOUT,
                "timed out waiting for {what}; log:\n{}",
                self.log()
            );
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    #[track_caller]
    fn wait_ok(&mut self, build: u64) {
        self.wait(&format!("build {build} ok"), |w| {
            w.status()
                .is_some_and(|s| s["build"] == build && s["state"] == "ok")
        });
    }
}

impl Drop for Watch {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
        let _ = fs::remove_file(&self.log);
    }
}

/// What export_founders.py does: each GLB written into a temporary folder in
/// the drop folder and moved into place, `gap` apart; `founders.json`
/// written last through a temporary file; the folder removed.
fn export(drop: &Path, meshes: &[kindred::mesh::MeshFile], gap: Duration) {
    let tmp = drop.join(".kindred-export-abc123");
    fs::create_dir(&tmp).expect("export folder");
    for (name, mesh) in NAMES.iter().zip(meshes) {
        let part = tmp.join(format!("{name}.glb"));
        fs::write(&part, creature_glb(mesh, &Value::Null)).expect("write part");
        std::thread::sleep(gap);
        fs::rename(&part, drop.join(format!("{name}.glb"))).expect("move into place");
        std::thread::sleep(gap);
    }
    let entries: Vec<Value> = NAMES
        .iter()
        .map(|n| json!({ "name": n, "mesh": format!("{n}.glb"), "sex": null }))
        .collect();
    let list = drop.join("founders.json.tmp");
    fs::write(&list, json!({ "founders": entries }).to_string()).expect("founders.json");
    fs::rename(&list, drop.join("founders.json")).expect("rename");
    fs::remove_dir(&tmp).expect("remove export folder");
}

#[test]
fn an_export_of_five_founders_is_one_build_without_topology_errors() {
    let dir = drop_folder();
    let mut watch = Watch::start(dir.path(), &[], &[]);
    watch.wait_ok(1);
    // A re-export from a finer mesh: another topology, so a build between
    // two GLBs would mix the two and fail.
    export(
        dir.path(),
        &founders(12, 20, 0.5),
        Duration::from_millis(150),
    );
    watch.wait_ok(2);
    // Nothing more comes.
    std::thread::sleep(Duration::from_millis(1500));
    assert_eq!(watch.builds(), 2, "one build per export:\n{}", watch.log());
    let log = watch.log();
    assert!(!log.contains("error"), "{log}");
    assert_eq!(
        log.matches("lineage: ok, 9 individuals").count(),
        2,
        "{log}"
    );
}

#[test]
fn a_build_that_changed_nothing_does_not_run_blender_again() {
    let dir = drop_folder();
    // A Blender that counts its calls and saves the .blend it is asked for.
    let bin = tempfile::tempdir().expect("tmp");
    let calls = bin.path().join("calls");
    let blender = bin.path().join("blender");
    fs::write(
        &blender,
        format!(
            "#!/bin/sh\necho call >> '{}'\nprev=''\nfor a in \"$@\"; do\n  [ \"$prev\" = --blend ] && echo blend > \"$a\"\n  prev=\"$a\"\ndone\n",
            calls.display()
        ),
    )
    .expect("script");
    use std::os::unix::fs::PermissionsExt;
    fs::set_permissions(&blender, fs::Permissions::from_mode(0o755)).expect("chmod");
    let count = || {
        fs::read_to_string(&calls)
            .map(|t| t.lines().count())
            .unwrap_or(0)
    };
    let mut watch = Watch::start(dir.path(), &["--tree"], &[("KINDRED_BLENDER", &blender)]);
    watch.wait_ok(1);
    watch.wait("the first tree", |w| w.log().contains("tree saved"));
    assert_eq!(count(), 1);

    // The same founder bytes saved again: a build that rewrites nothing.
    let founder = dir.path().join("bob_male.glb");
    let same = fs::read(&founder).expect("founder");
    fs::write(&founder, &same).expect("save again");
    watch.wait_ok(2);
    watch.wait("the skipped tree", |w| w.log().contains("tree unchanged"));
    assert!(
        watch.log().contains("(0 written, 9 unchanged)"),
        "{}",
        watch.log()
    );
    assert_eq!(count(), 1, "Blender ran again:\n{}", watch.log());

    // A real change runs it again.
    let changed = creature(&blob(10, 16), Vec3::Y, 0.9, 1.0, [0.3, 0.3, 0.3]);
    fs::write(&founder, creature_glb(&changed, &Value::Null)).expect("change");
    watch.wait_ok(3);
    watch.wait("the second tree", |_| count() == 2);
}
