//! Shards: `run --shard K/N` writes disjoint parts; `merge` of all N is
//! byte-identical to the unsharded run (GLBs and packs); a shard killed
//! mid-way is refused by the merge until it is re-run alone; a mix of runs,
//! a missing or doubled shard and a bad `--shard` are refused clearly; a
//! hostile or corrupt shard record (absolute or climbing paths, files listed
//! twice or shared, edited or symlinked GLBs, folders, a missing manifest,
//! shard and count out of bounds) is refused with exit 8, naming the shard,
//! before a byte is written anywhere.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Stdio;
use std::sync::OnceLock;

use kindred::error::exit;

use crate::support::{files, kindred};

fn run(args: &[&str]) {
    let r = kindred(args);
    assert_eq!(r.code, 0, "kindred {args:?}: {}", r.stderr);
}

fn path(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

/// Every file of the merge equals the unsharded run's, and no file is missing or extra.
fn assert_identical(full: &Path, merged: &Path) {
    let (a, b) = (files(full), files(merged));
    assert_eq!(
        a.keys().collect::<Vec<_>>(),
        b.keys().collect::<Vec<_>>(),
        "same files"
    );
    for (name, bytes) in &a {
        assert!(b[name] == *bytes, "{} differs", name.display());
    }
}

fn sharded(extra: &[&str], n: usize) {
    sharded_lineage("examples/case1.toml", extra, n);
}

/// Runs `lineage` whole and in `n` shards, merges them and compares.
fn sharded_lineage(lineage: &str, extra: &[&str], n: usize) {
    let dir = tempfile::tempdir().expect("tempdir");
    let full = dir.path().join("full");
    let mut args = vec!["run", lineage, "-q", "--out", path(&full)];
    args.extend_from_slice(extra);
    run(&args);
    let mut shards = Vec::new();
    for k in 0..n {
        let out = dir.path().join(format!("shard{k}"));
        let spec = format!("{k}/{n}");
        let mut args = vec!["run", lineage, "-q", "--shard", &spec, "--out", path(&out)];
        args.extend_from_slice(extra);
        run(&args);
        shards.push(out);
    }
    // Disjoint: every GLB in exactly one shard.
    let glbs: usize = shards
        .iter()
        .map(|s| {
            files(s)
                .keys()
                .filter(|k| k.extension().is_some_and(|e| e == "glb"))
                .count()
        })
        .sum();
    let expected = files(&full)
        .keys()
        .filter(|k| k.extension().is_some_and(|e| e == "glb"))
        .count();
    assert_eq!(glbs, expected, "the shards' GLBs partition the run's");

    let merged = dir.path().join("merged");
    let mut args = vec!["merge", "-q", "--out", path(&merged)];
    // Any order.
    args.extend(shards.iter().rev().map(|s| path(s)));
    run(&args);
    assert_identical(&full, &merged);
}

#[test]
fn merging_four_shards_of_glbs_equals_the_unsharded_run() {
    sharded(&[], 4);
}

#[test]
fn merging_three_shards_of_the_rigged_case3_equals_the_unsharded_run() {
    sharded_lineage("examples/case3.toml", &[], 3);
}

#[test]
fn merging_shards_of_a_pack_equals_the_unsharded_run() {
    sharded(&["--pack"], 2);
}

#[test]
fn merging_shards_of_a_pack_in_parts_of_4_equals_the_unsharded_run() {
    // case1's 19 individuals in 5 parts taken body class by body class,
    // so that the 3 shards share several parts.
    sharded(&["--pack", "--part-size", "4"], 3);
}

#[test]
fn a_killed_shard_is_refused_by_merge_until_it_is_re_run_alone() {
    let dir = tempfile::tempdir().expect("tempdir");
    let full = dir.path().join("full");
    run(&["run", "examples/case2.toml", "-q", "--out", path(&full)]);
    let shard = |k: usize| dir.path().join(format!("s{k}"));
    for k in [0, 2] {
        run(&[
            "run",
            "examples/case2.toml",
            "-q",
            "--shard",
            &format!("{k}/3"),
            "--out",
            path(&shard(k)),
        ]);
    }
    // Shard 1 is killed while it writes: a file-size limit below one GLB
    // makes the kernel kill it (SIGXFSZ) at its first GLB, every time, as
    // a timed kill could not (a release build finishes case2 in 0.1 s).
    let status = std::process::Command::new("sh")
        .args(["-c", "ulimit -f 256 && exec \"$0\" \"$@\""])
        .arg(env!("CARGO_BIN_EXE_kindred"))
        .args([
            "run",
            "examples/case2.toml",
            "-q",
            "--shard",
            "1/3",
            "--out",
            path(&shard(1)),
        ])
        .current_dir(crate::support::root())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .expect("sh starts kindred");
    assert_eq!(
        std::os::unix::process::ExitStatusExt::signal(&status),
        Some(25),
        "the shard must die of SIGXFSZ mid-way: {status:?}"
    );
    let merged = dir.path().join("merged");
    let all = [shard(0), shard(1), shard(2)];
    let mut args = vec!["merge", "--out", path(&merged)];
    args.extend(all.iter().map(|s| path(s)));
    let r = kindred(&args);
    assert_eq!(
        r.code,
        i32::from(exit::SHARD),
        "a merge with a killed shard is refused: {}",
        r.stderr
    );
    assert!(
        r.stderr.contains("is not a complete shard") || r.stderr.contains("missing"),
        "{}",
        r.stderr
    );
    assert!(!merged.exists(), "nothing written");
    // Re-run that shard alone, then the merge succeeds.
    run(&[
        "run",
        "examples/case2.toml",
        "-q",
        "--shard",
        "1/3",
        "--out",
        path(&shard(1)),
    ]);
    run(&args);
    assert_identical(&full, &merged);
}

#[test]
fn merge_refuses_missing_doubled_and_mixed_shards_and_bad_specs() {
    let dir = tempfile::tempdir().expect("tempdir");
    let s = |name: &str| dir.path().join(name);
    run(&[
        "run",
        "examples/case1.toml",
        "-q",
        "--shard",
        "0/2",
        "--out",
        path(&s("a0")),
    ]);
    run(&[
        "run",
        "examples/case1.toml",
        "-q",
        "--shard",
        "1/2",
        "--out",
        path(&s("a1")),
    ]);
    run(&[
        "run",
        "examples/case2.toml",
        "-q",
        "--shard",
        "1/2",
        "--out",
        path(&s("b1")),
    ]);
    let out = s("m");
    let merge = |dirs: &[&str]| {
        let mut args = vec!["merge", "--out", path(&out)];
        args.extend_from_slice(dirs);
        kindred(&args)
    };
    // Shard folders that do not make one run are not a usage error: exit 8.
    let shard = i32::from(exit::SHARD);
    merge(&[path(&s("a0"))]).refused(shard, "shard 1/2 missing");
    merge(&[path(&s("a0")), path(&s("a0"))]).refused(shard, "are both shard 0/2");
    merge(&[path(&s("a0")), path(&s("b1"))]).refused(shard, "merge the shards of one run");
    let r = merge(&[path(&s("a0")), path(&s("a1")), path(&s("nowhere"))]);
    r.refused(shard, "does not exist");
    assert!(r.stderr.contains(path(&s("nowhere"))), "{}", r.stderr);
    let r = merge(&[path(&s("a0")), path(&s("a1"))]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    // The merge's output may not be a shard folder.
    let (a0, a1) = (s("a0"), s("a1"));
    let r = kindred(&["merge", "--out", path(&a0), path(&a0), path(&a1)]);
    assert_eq!(r.code, 2);
    assert!(
        r.stderr.contains("is or holds the shard folder"),
        "{}",
        r.stderr
    );
    for bad in ["2/2", "1", "a/b", "0/0"] {
        let r = kindred(&[
            "run",
            "examples/case1.toml",
            "--shard",
            bad,
            "--out",
            path(&s("x")),
        ]);
        assert_eq!(r.code, 2, "--shard {bad}");
        assert!(r.stderr.contains("is not K/N"), "{}", r.stderr);
    }
}

// ------------------------------------------- a merge trusts no shard record

/// case1 in two shards, run once for every hostile-record test; each test
/// mutates a copy.
fn pristine() -> &'static (tempfile::TempDir, PathBuf, PathBuf) {
    static SHARDS: OnceLock<(tempfile::TempDir, PathBuf, PathBuf)> = OnceLock::new();
    SHARDS.get_or_init(|| {
        let dir = tempfile::tempdir().expect("tempdir");
        let (s0, s1) = (dir.path().join("s0"), dir.path().join("s1"));
        for (k, s) in [(0, &s0), (1, &s1)] {
            let spec = format!("{k}/2");
            run(&[
                "run",
                "examples/case1.toml",
                "-q",
                "--shard",
                &spec,
                "--out",
                path(s),
            ]);
        }
        (dir, s0, s1)
    })
}

/// What a path is, for a byte-for-byte comparison of a whole tree
/// (symlinks as links, not followed).
#[derive(Debug, PartialEq)]
enum Node {
    Dir,
    File(Vec<u8>),
    Link(PathBuf),
}

fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Node> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).expect("read_dir").flatten() {
            let p = e.path();
            let meta = std::fs::symlink_metadata(&p).expect("stat");
            let node = if meta.file_type().is_symlink() {
                Node::Link(std::fs::read_link(&p).expect("link"))
            } else if meta.is_dir() {
                stack.push(p.clone());
                Node::Dir
            } else {
                Node::File(std::fs::read(&p).expect("read"))
            };
            out.insert(p, node);
        }
    }
    out
}

/// A case: copies of both shards and a folder of outside files, all under
/// one folder whose whole tree is compared before and after the merge.
struct Case {
    _dir: tempfile::TempDir,
    root: PathBuf,
    s0: PathBuf,
    s1: PathBuf,
    outside: PathBuf,
    out: PathBuf,
}

impl Case {
    fn new() -> Case {
        let (_keep, s0, s1) = pristine();
        let dir = tempfile::tempdir().expect("tempdir");
        let root = dir.path().to_path_buf();
        for s in [s0, s1] {
            let status = std::process::Command::new("cp")
                .arg("-a")
                .arg(s)
                .arg(&root)
                .status()
                .expect("cp");
            assert!(status.success());
        }
        let outside = root.join("outside");
        std::fs::create_dir_all(outside.join("folder")).expect("mkdir");
        std::fs::write(outside.join("notes.txt"), "x".repeat(2500)).expect("write");
        std::fs::write(outside.join("folder/secret.txt"), "secret").expect("write");
        Case {
            s0: root.join("s0"),
            s1: root.join("s1"),
            out: root.join("merged"),
            outside,
            root,
            _dir: dir,
        }
    }

    /// Shard 0's record, edited by `f`.
    fn edit_record(&self, f: impl FnOnce(&mut serde_json::Value)) {
        let file = self.s0.join(".kindred-shard.json");
        let mut record: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&file).expect("record")).expect("json");
        f(&mut record);
        std::fs::write(&file, record.to_string()).expect("write record");
    }

    /// The first GLB shard 0's record lists.
    fn first_glb(&self) -> PathBuf {
        let text = std::fs::read_to_string(self.s0.join(".kindred-shard.json")).expect("record");
        let record: serde_json::Value = serde_json::from_str(&text).expect("json");
        self.s0
            .join(record["files"][0]["path"].as_str().expect("a path"))
    }

    /// Merges the two shards: refused with exit 8, a message naming shard 0
    /// and saying `says`, and not a byte changed or created anywhere under
    /// the case's folder (shards, outside files, output, its lock).
    #[track_caller]
    fn refused(&self, says: &str) {
        let before = snapshot(&self.root);
        let r = kindred(&[
            "merge",
            "--out",
            path(&self.out),
            path(&self.s0),
            path(&self.s1),
        ]);
        assert_eq!(r.code, i32::from(exit::SHARD), "{}", r.stderr);
        assert!(
            r.stderr.contains(path(&self.s0)),
            "names the shard: {}",
            r.stderr
        );
        assert!(r.stderr.contains(says), "says {says:?}: {}", r.stderr);
        assert!(!self.out.exists(), "the output was created");
        let after = snapshot(&self.root);
        assert!(
            before == after,
            "a file changed: {:?}",
            changed(&before, &after)
        );
    }
}

fn changed(a: &BTreeMap<PathBuf, Node>, b: &BTreeMap<PathBuf, Node>) -> Vec<PathBuf> {
    let mut keys: Vec<&PathBuf> = a.keys().chain(b.keys()).collect();
    keys.sort();
    keys.dedup();
    keys.into_iter()
        .filter(|k| a.get(*k) != b.get(*k))
        .cloned()
        .collect()
}

fn entry(path: &str, bytes: &[u8]) -> serde_json::Value {
    serde_json::json!({
        "path": path,
        "bytes": bytes.len(),
        "blake3": blake3::hash(bytes).to_hex().to_string(),
    })
}

fn push_file(record: &mut serde_json::Value, e: serde_json::Value) {
    record["files"].as_array_mut().expect("files").push(e);
}

#[test]
fn a_pristine_copy_of_the_shards_merges() {
    let case = Case::new();
    let r = kindred(&[
        "merge",
        "-q",
        "--out",
        path(&case.out),
        path(&case.s0),
        path(&case.s1),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(case.out.join("manifest.json").is_file());
}

#[test]
fn merge_refuses_an_absolute_path_in_a_record() {
    let case = Case::new();
    let notes = case.outside.join("notes.txt");
    let bytes = std::fs::read(&notes).expect("notes");
    case.edit_record(|r| push_file(r, entry(path(&notes), &bytes)));
    case.refused("is an absolute path");
}

#[test]
fn merge_refuses_a_path_that_climbs_out() {
    let case = Case::new();
    let glb = std::fs::read(case.first_glb()).expect("glb");
    std::fs::write(case.root.join("x.glb"), &glb).expect("write");
    case.edit_record(|r| push_file(r, entry("../x.glb", &glb)));
    case.refused("`..`");
    let case = Case::new();
    case.edit_record(|r| push_file(r, entry("individuals/../../outside/notes.txt", b"")));
    case.refused("`..`");
}

#[test]
fn merge_refuses_a_file_listed_twice() {
    let case = Case::new();
    case.edit_record(|r| {
        let first = r["files"][0].clone();
        push_file(r, first);
    });
    case.refused("twice");
}

#[test]
fn merge_refuses_a_file_listed_by_two_shards() {
    let case = Case::new();
    let glb = case.first_glb();
    let name = glb.strip_prefix(&case.s0).expect("in s0").to_path_buf();
    std::fs::copy(&glb, case.s1.join(&name)).expect("copy");
    let bytes = std::fs::read(&glb).expect("glb");
    let file = case.s1.join(".kindred-shard.json");
    let mut record: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&file).expect("record")).expect("json");
    push_file(&mut record, entry(path(&name), &bytes));
    std::fs::write(&file, record.to_string()).expect("write");
    case.refused("both list");
}

#[test]
fn merge_refuses_a_shared_or_foreign_file_in_the_list() {
    let case = Case::new();
    let manifest = std::fs::read(case.s0.join("manifest.json")).expect("manifest");
    case.edit_record(|r| push_file(r, entry("manifest.json", &manifest)));
    case.refused("is a shared file");
    let case = Case::new();
    let notes = std::fs::read(case.outside.join("notes.txt")).expect("notes");
    std::fs::write(case.s0.join("notes.txt"), &notes).expect("write");
    case.edit_record(|r| push_file(r, entry("notes.txt", &notes)));
    case.refused("is not inside individuals/ or pack/");
}

#[test]
fn merge_refuses_a_glb_edited_in_place_with_the_same_size() {
    let case = Case::new();
    let glb = case.first_glb();
    let mut bytes = std::fs::read(&glb).expect("glb");
    let middle = bytes.len() / 2;
    bytes[middle] ^= 0x40;
    std::fs::write(&glb, &bytes).expect("write");
    case.refused("its BLAKE3 hash differs");
}

#[test]
fn merge_refuses_a_glb_replaced_by_a_symlink() {
    let case = Case::new();
    let glb = case.first_glb();
    // The same bytes outside: only the link itself is wrong.
    let outside = case.outside.join("same.glb");
    std::fs::copy(&glb, &outside).expect("copy");
    std::fs::remove_file(&glb).expect("remove");
    std::os::unix::fs::symlink(&outside, &glb).expect("symlink");
    case.refused("is a symlink");
}

#[test]
fn merge_refuses_a_units_folder_that_is_a_symlink() {
    let case = Case::new();
    let individuals = case.s0.join("individuals");
    let elsewhere = case.outside.join("individuals");
    std::fs::rename(&individuals, &elsewhere).expect("move");
    std::os::unix::fs::symlink(&elsewhere, &individuals).expect("symlink");
    case.refused("is a symlink");
}

#[test]
fn merge_refuses_a_listed_folder() {
    let case = Case::new();
    std::fs::create_dir(case.s0.join("individuals/folder.glb")).expect("mkdir");
    case.edit_record(|r| push_file(r, entry("individuals/folder.glb", b"")));
    case.refused("is a folder");
}

#[test]
fn merge_refuses_a_shard_without_its_manifest() {
    let case = Case::new();
    std::fs::remove_file(case.s0.join("manifest.json")).expect("remove");
    case.refused("\"manifest.json\" (listed in its .kindred-shard.json) is missing");
}

#[test]
fn merge_refuses_a_shard_index_or_count_out_of_bounds() {
    for (shard, of, says) in [
        (
            serde_json::json!(2),
            serde_json::json!(2),
            "shards count from 0 to 1",
        ),
        (
            serde_json::json!(5),
            serde_json::json!(2),
            "shards count from 0 to 1",
        ),
        (
            serde_json::json!(0),
            serde_json::json!(0),
            "a run has 1 to 2000000",
        ),
        (
            serde_json::json!(0),
            serde_json::json!(1_000_000_000_000u64),
            "a run has 1 to 2000000",
        ),
        (
            serde_json::json!(0),
            serde_json::json!(u64::MAX),
            "a run has 1 to 2000000",
        ),
    ] {
        let case = Case::new();
        case.edit_record(|r| {
            r["shard"] = shard.clone();
            r["of"] = of.clone();
        });
        case.refused(says);
    }
}

#[test]
fn merge_refuses_an_older_record_without_hashes() {
    let case = Case::new();
    case.edit_record(|r| {
        r["version"] = serde_json::json!(1);
    });
    case.refused("version-1");
}

#[test]
fn run_refuses_a_shard_count_beyond_the_individuals_limit() {
    let dir = tempfile::tempdir().expect("tempdir");
    for bad in ["0/1000000000000", "0/2000001", "0/18446744073709551615"] {
        let r = kindred(&[
            "run",
            "examples/case1.toml",
            "--shard",
            bad,
            "--out",
            path(&dir.path().join("x")),
        ]);
        r.refused(2, "is not K/N with 0 <= K < N <= 2000000");
    }
    assert!(!dir.path().join("x").exists());
}
