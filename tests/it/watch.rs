//! `kindred watch` with a real watcher on a real temporary drop folder: the
//! real binary is spawned, files are changed under it, and the tests poll
//! the status file and the output (with timeouts; sleeps only pace edits).

use std::collections::BTreeMap;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant, SystemTime};

use rand::{Rng, SeedableRng};
use serde_json::Value;

use crate::support::root;

/// The founder meshes the test lineage names, and the averages.
const MESHES: [&str; 8] = [
    "big_nose_male",
    "long_face_female",
    "big_ears_male",
    "big_nose_female",
    "wide_chin_male",
    "asian_female",
    "caucasian_female",
    "caucasian_male",
];
/// Every individual of tests/lineages/watch/family.toml.
const EVERYONE: [&str; 20] = [
    "bruno", "lena", "otto", "greta", "wade", "rosa", "max", "ida", "finn", "ella", "tom", "liv",
    "ben", "amy", "ava", "eli", "ivy", "jon", "sam", "zoe",
];
/// Those who carry alleles of wade (founders/wide_chin_male.glb).
const WADE_LINE: [&str; 9] = [
    "wade", "tom", "liv", "ava", "eli", "ivy", "jon", "sam", "zoe",
];

const TIMEOUT: Duration = Duration::from_secs(20);

fn founder_bytes(name: &str) -> Vec<u8> {
    fs::read(root().join(format!("examples/founders/{name}.glb"))).expect("example founder")
}

/// A temporary drop folder with the test lineage (output inside it, at `out`).
struct DropFolder {
    dir: tempfile::TempDir,
}

impl DropFolder {
    fn empty() -> Self {
        DropFolder {
            dir: tempfile::tempdir().expect("temp dir"),
        }
    }

    fn new() -> Self {
        let d = Self::empty();
        d.fill();
        d
    }

    /// Drops the founders, then the regions, then the lineage.
    fn fill(&self) {
        fs::create_dir_all(self.path().join("founders")).unwrap();
        fs::create_dir_all(self.path().join("makehuman")).unwrap();
        for m in MESHES {
            fs::write(self.founder(m), founder_bytes(m)).unwrap();
        }
        fs::copy(
            root().join("examples/makehuman/regions.toml"),
            self.path().join("makehuman/regions.toml"),
        )
        .unwrap();
        fs::write(self.toml(), lineage_text()).unwrap();
    }

    fn path(&self) -> &Path {
        self.dir.path()
    }

    fn founder(&self, name: &str) -> PathBuf {
        self.path().join(format!("founders/{name}.glb"))
    }

    fn toml(&self) -> PathBuf {
        self.path().join("family.toml")
    }

    fn out(&self) -> PathBuf {
        self.path().join("out")
    }

    fn output(&self) -> PathBuf {
        self.out().join("family")
    }

    fn status(&self) -> Option<Value> {
        let text = fs::read_to_string(self.out().join("family.status.json")).ok()?;
        serde_json::from_str(&text).ok()
    }

    /// Waits for a status of a build after `after` that satisfies `pred`.
    #[track_caller]
    fn wait_status(&self, after: u64, what: &str, pred: impl Fn(&Value) -> bool) -> Value {
        wait_for(what, || {
            self.status()
                .filter(|s| s["build"].as_u64().unwrap_or(0) > after && pred(s))
        })
    }

    #[track_caller]
    fn wait_ok(&self, after: u64) -> Value {
        self.wait_status(after, "an ok status", |s| s["state"] == "ok")
    }

    #[track_caller]
    fn wait_error(&self, after: u64, needle: &str) -> Value {
        let s = self.wait_status(after, "an error status", |s| s["state"] != "ok");
        let message = s["message"].as_str().unwrap_or("");
        assert!(
            message.contains(needle),
            "the error should mention {needle:?}: {message}"
        );
        s
    }
}

fn lineage_text() -> String {
    fs::read_to_string(root().join("tests/lineages/watch/family.toml")).expect("fixture")
}

fn build_of(status: &Value) -> u64 {
    status["build"].as_u64().expect("build counter")
}

/// Polls `f` every 10 ms until it gives a value or the timeout passes.
#[track_caller]
fn wait_for<T>(what: &str, mut f: impl FnMut() -> Option<T>) -> T {
    let start = Instant::now();
    loop {
        if let Some(v) = f() {
            return v;
        }
        assert!(start.elapsed() < TIMEOUT, "timed out waiting for {what}");
        std::thread::sleep(Duration::from_millis(10));
    }
}

/// A running `kindred watch`, killed if a test fails.
struct Daemon {
    child: Child,
    log: PathBuf,
}

impl Daemon {
    fn start(drop: &DropFolder, extra: &[&str]) -> Self {
        let log = drop.path().with_extension("watch.log");
        let child = Command::new(env!("CARGO_BIN_EXE_kindred"))
            .arg("watch")
            .arg(drop.path())
            .args(["--jobs", "2"])
            .args(extra)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(fs::File::create(&log).expect("log file"))
            .spawn()
            .expect("kindred starts");
        Daemon { child, log }
    }

    fn log(&self) -> String {
        fs::read_to_string(&self.log).unwrap_or_default()
    }

    fn alive(&mut self) -> bool {
        self.child.try_wait().expect("wait").is_none()
    }

    fn signal(&self, name: &str) {
        let ok = Command::new("kill")
            .args([format!("-{name}"), self.child.id().to_string()])
            .status()
            .expect("kill runs")
            .success();
        assert!(ok, "kill -{name} failed");
    }

    /// Sends SIGINT and waits for the exit code.
    fn interrupt(&mut self) -> i32 {
        self.signal("INT");
        let status = wait_for("the daemon to exit", || {
            self.child.try_wait().expect("wait")
        });
        status.code().unwrap_or(-1)
    }
}

impl Drop for Daemon {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
        let _ = fs::remove_file(&self.log);
    }
}

type Snapshot = BTreeMap<String, (Vec<u8>, SystemTime)>;

/// manifest.json and individuals/*.glb of an output folder: bytes and mtime.
#[track_caller]
fn snapshot(dir: &Path) -> Snapshot {
    try_snapshot(dir).unwrap_or_else(|| panic!("{} should be readable", dir.display()))
}

/// A snapshot, or `None` if the folder is missing or swapped while read.
fn try_snapshot(dir: &Path) -> Option<Snapshot> {
    let mut out = BTreeMap::new();
    let mut add = |path: PathBuf, key: String| -> Option<()> {
        let bytes = fs::read(&path).ok()?;
        let mtime = fs::metadata(&path).ok()?.modified().ok()?;
        out.insert(key, (bytes, mtime));
        Some(())
    };
    add(dir.join("manifest.json"), "manifest.json".into())?;
    for e in fs::read_dir(dir.join("individuals")).ok()? {
        let e = e.ok()?;
        add(e.path(), e.file_name().to_string_lossy().into_owned())?;
    }
    Some(out)
}

/// Asserts two snapshots are equal, naming the files that differ.
#[track_caller]
fn assert_same<V: PartialEq>(a: &BTreeMap<String, V>, b: &BTreeMap<String, V>, what: &str) {
    let differ: Vec<&String> = a
        .keys()
        .chain(b.keys())
        .filter(|k| a.get(*k) != b.get(*k))
        .collect();
    assert!(differ.is_empty(), "{what}: these differ: {differ:?}");
}

fn bytes_only(s: &Snapshot) -> BTreeMap<String, Vec<u8>> {
    s.iter().map(|(k, (b, _))| (k.clone(), b.clone())).collect()
}

/// The output of a one-shot `kindred run` of the drop folder's lineage.
fn one_shot(drop: &DropFolder) -> BTreeMap<String, Vec<u8>> {
    let out = tempfile::tempdir().unwrap();
    let target = out.path().join("family");
    let run = Command::new(env!("CARGO_BIN_EXE_kindred"))
        .args(["run", "--quiet", "--out"])
        .arg(&target)
        .arg(drop.toml())
        .output()
        .expect("kindred run");
    assert!(
        run.status.success(),
        "one-shot run failed: {}",
        String::from_utf8_lossy(&run.stderr)
    );
    bytes_only(&snapshot(&target))
}

/// Kindred's scratch files left in the output folder.
fn scratch(out: &Path) -> Vec<String> {
    fs::read_dir(out)
        .map(|d| {
            d.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| crate::support::is_leftover(n))
                .collect()
        })
        .unwrap_or_default()
}

/// A copy of a GLB whose first triangle is wound the other way: it reads
/// fine but does not share the founders' topology.
fn mismatched(glb: &[u8]) -> Vec<u8> {
    let word = |at: usize| u32::from_le_bytes(glb[at..at + 4].try_into().unwrap()) as usize;
    let json_len = word(12);
    let json: Value = serde_json::from_slice(&glb[20..20 + json_len]).unwrap();
    let bin = 20 + json_len + 8;
    let accessor = &json["accessors"][json["meshes"][0]["primitives"][0]["indices"]
        .as_u64()
        .unwrap() as usize];
    let view = &json["bufferViews"][accessor["bufferView"].as_u64().unwrap() as usize];
    let start = bin
        + view["byteOffset"].as_u64().unwrap_or(0) as usize
        + accessor["byteOffset"].as_u64().unwrap_or(0) as usize;
    let size = match accessor["componentType"].as_u64().unwrap() {
        5121 => 1,
        5123 => 2,
        _ => 4,
    };
    let mut out = glb.to_vec();
    for k in 0..size {
        out.swap(start + size + k, start + 2 * size + k);
    }
    out
}

/// Rewrites a file in place, in `chunks` writes `gap` apart, as Blender does.
fn write_slowly(path: &Path, bytes: &[u8], chunks: usize, gap: Duration) {
    let mut f = fs::File::create(path).unwrap();
    for part in bytes.chunks(bytes.len().div_ceil(chunks)) {
        std::thread::sleep(gap);
        f.write_all(part).unwrap();
        f.flush().unwrap();
    }
}

#[test]
fn watch_builds_dropped_lineage_and_rewrites_only_carriers_of_an_edited_founder() {
    let drop = DropFolder::empty();
    let mut daemon = Daemon::start(&drop, &[]);
    wait_for("the daemon to watch", || {
        daemon.log().contains("watching").then_some(())
    });
    // A genome/regions TOML at the top is not a lineage: ignored quietly.
    fs::write(
        drop.path().join("notes.toml"),
        "[region.nose_width]\nrest = true\n",
    )
    .unwrap();
    drop.fill();
    let first = drop.wait_status(0, "the first full build", |s| {
        s["state"] == "ok" && s["individuals"] == 20
    });
    assert_eq!(first["lineage"], "family");
    let before = snapshot(&drop.output());
    assert_eq!(before.len(), 21, "20 GLBs and the manifest");

    fs::write(
        drop.founder("wide_chin_male"),
        founder_bytes("african_male"),
    )
    .unwrap();
    let second = drop.wait_ok(build_of(&first));
    assert_eq!(second["written"], 9, "{second}");
    assert_eq!(second["reused"], 11, "{second}");
    let after = snapshot(&drop.output());
    for id in EVERYONE {
        let key = format!("{id}.glb");
        if WADE_LINE.contains(&id) {
            assert_ne!(before[&key].0, after[&key].0, "{id} carries wade's alleles");
        } else {
            assert!(before[&key] == after[&key], "{id} should be untouched");
        }
    }
    assert_same(&bytes_only(&after), &one_shot(&drop), "watch vs run");
    let log = daemon.log();
    assert!(
        log.contains("[watch] family: ok, 20 individuals (9 written, 11 unchanged)"),
        "{log}"
    );
    assert!(!log.contains("notes"), "notes.toml is not a lineage: {log}");
    assert!(!log.contains("error"), "{log}");
    assert!(daemon.alive());
}

#[test]
fn watch_reports_bad_inputs_and_keeps_the_last_good_output() {
    let drop = DropFolder::new();
    let mut daemon = Daemon::start(&drop, &["--settle", "800"]);
    let mut status = drop.wait_ok(0);
    let mut good = snapshot(&drop.output());
    let founder = drop.founder("big_ears_male");
    let original = founder_bytes("big_ears_male");

    type Edit = (
        &'static str,
        &'static str,
        Box<dyn Fn(&DropFolder)>,
        Box<dyn Fn(&DropFolder)>,
    );
    let original_toml = lineage_text();
    let (o1, o2, o3) = (original.clone(), original.clone(), original.clone());
    let t = original_toml.clone();
    let edits: Vec<Edit> = vec![
        (
            "a TOML syntax error",
            "family.toml:",
            Box::new(|d: &DropFolder| {
                let text = lineage_text().replace("seed = 11", "seed = = 11");
                fs::write(d.toml(), text).unwrap();
            }),
            Box::new(move |d: &DropFolder| fs::write(d.toml(), &t).unwrap()),
        ),
        (
            "a deleted founder",
            "big_ears_male.glb does not exist",
            Box::new(|d: &DropFolder| fs::remove_file(d.founder("big_ears_male")).unwrap()),
            Box::new(move |d: &DropFolder| fs::write(d.founder("big_ears_male"), &o1).unwrap()),
        ),
        (
            "a topology mismatch",
            "topology",
            Box::new(move |d: &DropFolder| {
                fs::write(d.founder("big_ears_male"), mismatched(&o2)).unwrap()
            }),
            Box::new(move |d: &DropFolder| fs::write(d.founder("big_ears_male"), &o3).unwrap()),
        ),
        (
            "a truncated GLB",
            "truncated",
            Box::new(move |d: &DropFolder| {
                let bytes = founder_bytes("big_ears_male");
                fs::write(d.founder("big_ears_male"), &bytes[..bytes.len() / 3]).unwrap()
            }),
            Box::new(move |d: &DropFolder| {
                fs::write(d.founder("big_ears_male"), founder_bytes("big_ears_male")).unwrap()
            }),
        ),
    ];
    for (what, needle, break_it, fix_it) in &edits {
        break_it(&drop);
        let failed = drop.wait_error(build_of(&status), needle);
        assert_same(
            &snapshot(&drop.output()),
            &good,
            &format!("{what}: the last good output should stay as it was"),
        );
        assert!(daemon.alive(), "{what}: the daemon should keep running");
        fix_it(&drop);
        status = drop.wait_ok(build_of(&failed));
        assert_eq!(
            status["written"], 0,
            "{what}: fixed inputs are the old ones"
        );
        // The same bytes again (the manifest is rewritten, so it is newer).
        let fixed = snapshot(&drop.output());
        assert_same(&bytes_only(&fixed), &bytes_only(&good), what);
        good = fixed;
    }
    assert!(founder.exists());
    let log = daemon.log();
    for line in log.lines().filter(|l| l.contains("error")) {
        assert!(line.starts_with("[watch] family: error: "), "{line}");
    }
    // One line per error (an editor's save could show two states).
    assert!(log.matches(": error: ").count() >= 4, "{log}");
    assert_eq!(daemon.interrupt(), 0);
}

#[test]
fn watch_waits_for_a_glb_written_slowly_and_builds_it_once() {
    let drop = DropFolder::new();
    let mut daemon = Daemon::start(&drop, &[]);
    let first = drop.wait_ok(0);
    // Over about 1.2 s, in 12 writes, in place.
    write_slowly(
        &drop.founder("wide_chin_male"),
        &founder_bytes("african_male"),
        12,
        Duration::from_millis(100),
    );
    let second = drop.wait_ok(build_of(&first));
    assert_eq!(
        build_of(&second),
        build_of(&first) + 1,
        "one build: {second}"
    );
    assert_eq!(second["written"], 9, "{second}");
    let log = daemon.log();
    assert!(!log.contains("error"), "nothing reported: {log}");
    assert_eq!(log.matches(": ok,").count(), 2, "{log}");
    assert_same(
        &bytes_only(&snapshot(&drop.output())),
        &one_shot(&drop),
        "watch vs run",
    );
    assert!(daemon.alive());
}

#[test]
fn watch_exits_cleanly_on_sigint_during_a_build() {
    let drop = DropFolder::new();
    let mut daemon = Daemon::start(&drop, &[]);
    drop.wait_ok(0);
    let old = bytes_only(&snapshot(&drop.output()));
    fs::write(
        drop.founder("wide_chin_male"),
        founder_bytes("african_male"),
    )
    .unwrap();
    // Interrupt as soon as the build's staging folder shows (or after 3 s).
    let staging = || {
        fs::read_dir(drop.out()).is_ok_and(|d| {
            d.flatten().any(|e| {
                e.file_name()
                    .to_string_lossy()
                    .starts_with(".family.kindred-staging")
            })
        })
    };
    let start = Instant::now();
    while !staging() && start.elapsed() < Duration::from_secs(3) {
        std::thread::sleep(Duration::from_millis(1));
    }
    assert_eq!(daemon.interrupt(), 0, "{}", daemon.log());
    assert_eq!(
        scratch(&drop.out()),
        Vec::<String>::new(),
        "no staging left"
    );
    let now = bytes_only(&snapshot(&drop.output()));
    assert!(
        now == old || now == one_shot(&drop),
        "the output is the old one or the new one, never a mix"
    );
    assert!(daemon.log().contains("[watch] stopped"));
}

#[test]
fn watch_survives_a_soak_of_random_edits_and_ends_like_a_one_shot_run() {
    let drop = DropFolder::new();
    let mut daemon = Daemon::start(&drop, &["--settle", "300"]);
    drop.wait_ok(0);
    // The founders' meshes (the last two of MESHES are the averages).
    let founders = &MESHES[..6];
    let sources: Vec<Vec<u8>> = fs::read_dir(root().join("examples/founders"))
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "glb"))
        .map(|p| fs::read(p).unwrap())
        .collect();
    let text = lineage_text();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2024);
    for _ in 0..300 {
        let f = drop.founder(founders[rng.random_range(0..founders.len())]);
        let source = &sources[rng.random_range(0..sources.len())];
        match rng.random_range(0..10) {
            0..=3 => fs::write(&f, source).unwrap(),
            4 => fs::write(&f, &source[..rng.random_range(0..source.len())]).unwrap(),
            5 => fs::write(&f, mismatched(source)).unwrap(),
            6 => {
                let _ = fs::remove_file(&f);
            }
            7 => {
                let seed = rng.random_range(0..1000);
                fs::write(
                    drop.toml(),
                    text.replace("seed = 11", &format!("seed = {seed}")),
                )
                .unwrap();
            }
            8 => fs::write(drop.toml(), &text[..rng.random_range(0..text.len())]).unwrap(),
            _ => fs::write(drop.toml(), text.replace("[[couple]]", "[[couple]")).unwrap(),
        }
        let pause = if rng.random_bool(0.1) {
            rng.random_range(50..150)
        } else {
            rng.random_range(0..5)
        };
        std::thread::sleep(Duration::from_millis(pause));
    }
    // A valid final state.
    for f in founders {
        let source = &sources[rng.random_range(0..sources.len())];
        fs::write(drop.founder(f), source).unwrap();
    }
    fs::write(drop.toml(), text.replace("seed = 11", "seed = 99")).unwrap();
    let expected = one_shot(&drop);
    wait_for("the daemon's output to equal a one-shot run", || {
        let ok = drop.status().is_some_and(|s| s["state"] == "ok")
            && try_snapshot(&drop.output()).is_some_and(|s| bytes_only(&s) == expected);
        ok.then_some(())
    });
    assert!(daemon.alive(), "the daemon is still running");
    assert_eq!(scratch(&drop.out()), Vec::<String>::new());
    assert_eq!(daemon.interrupt(), 0);
}
