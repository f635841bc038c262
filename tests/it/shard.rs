//! Shards: `run --shard K/N` writes disjoint parts; `merge` of all N is
//! byte-identical to the unsharded run (GLBs and packs); a shard killed
//! mid-way is refused by the merge until it is re-run alone; a mix of runs,
//! a missing or doubled shard and a bad `--shard` are refused clearly.

use std::path::Path;
use std::process::Stdio;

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
    let dir = tempfile::tempdir().expect("tempdir");
    let full = dir.path().join("full");
    let mut args = vec!["run", "examples/case1.toml", "-q", "--out", path(&full)];
    args.extend_from_slice(extra);
    run(&args);
    let mut shards = Vec::new();
    for k in 0..n {
        let out = dir.path().join(format!("shard{k}"));
        let spec = format!("{k}/{n}");
        let mut args = vec![
            "run",
            "examples/case1.toml",
            "-q",
            "--shard",
            &spec,
            "--out",
            path(&out),
        ];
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
        r.code, 2,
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
    let r = merge(&[path(&s("a0"))]);
    assert_eq!(r.code, 2);
    assert!(r.stderr.contains("shard 1/2 missing"), "{}", r.stderr);
    let r = merge(&[path(&s("a0")), path(&s("a0"))]);
    assert!(r.stderr.contains("are both shard 0/2"), "{}", r.stderr);
    let r = merge(&[path(&s("a0")), path(&s("b1"))]);
    assert!(
        r.stderr.contains("merge the shards of one run"),
        "{}",
        r.stderr
    );
    let r = merge(&[path(&s("a0")), path(&s("a1")), path(&s("nowhere"))]);
    assert!(r.stderr.contains("is not a complete shard"), "{}", r.stderr);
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
