//! A whole `kindred run` (load, breed, express, encode, write, manifest, swap)
//! of generated MakeHuman lineages of 100 and 1,000 individuals, each next to
//! a raw baseline that writes the same files (same count and sizes) into a
//! fresh folder on the same disk (SPEC §9: a run within 1.5x of that).
//!
//! Every iteration writes into a fresh folder (a run into an existing output
//! would reuse unchanged files) and deletes it afterwards, outside the timing.
//! The lineages come from `scripts/make_lineage.py` (run here when missing);
//! 10,000 individuals are measured by `scripts/side_by_side.py` instead.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use kindred::build::BuildOptions;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// `target/bench-lineages/n<N>.toml`, generated if missing.
fn lineage(n: usize) -> PathBuf {
    let path = root().join(format!("target/bench-lineages/n{n}.toml"));
    if !path.is_file() {
        let status = Command::new("python3")
            .arg(root().join("scripts/make_lineage.py"))
            .arg(n.to_string())
            .arg(&path)
            .status()
            .expect("python3 runs scripts/make_lineage.py");
        assert!(status.success(), "make_lineage.py {n} failed");
    }
    path
}

/// A fresh output path on the repository's disk.
fn scratch(tag: &str) -> PathBuf {
    let dir = root().join("target/bench-run");
    std::fs::create_dir_all(&dir).expect("target/bench-run");
    let out = dir.join(tag);
    if out.exists() {
        std::fs::remove_dir_all(&out).expect("remove old bench output");
    }
    out
}

fn run_once(lineage: &Path, out: &Path) -> Duration {
    let options = BuildOptions {
        out: out.to_path_buf(),
        jobs: None,
        progress: false,
        ..Default::default()
    };
    let t = Instant::now();
    kindred::commands::run(lineage, &options).expect("run succeeds");
    t.elapsed()
}

/// Sizes of every file of an output folder (relative path, bytes).
fn files_of(out: &Path) -> Vec<(PathBuf, usize)> {
    let mut files = Vec::new();
    let mut stack = vec![out.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).expect("read output") {
            let entry = entry.expect("entry");
            let path = entry.path();
            if path.is_dir() {
                stack.push(path);
            } else {
                let len = entry.metadata().expect("metadata").len() as usize;
                files.push((path.strip_prefix(out).expect("inside").to_path_buf(), len));
            }
        }
    }
    files.sort();
    files
}

/// Writes the same files (count and sizes) into `out`, one thread, then
/// flushes the folders' entries as kindred's commit does.
fn raw_write(out: &Path, files: &[(PathBuf, usize)], payload: &[u8]) -> Duration {
    let t = Instant::now();
    std::fs::create_dir_all(out.join("individuals")).expect("mkdir");
    for (rel, len) in files {
        let mut f = std::fs::File::create(out.join(rel)).expect("create");
        f.write_all(&payload[..*len]).expect("write");
    }
    for dir in [out.join("individuals"), out.to_path_buf()] {
        if let Ok(f) = std::fs::File::open(dir) {
            let _ = f.sync_all();
        }
    }
    t.elapsed()
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("run");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(20));
    for n in [100usize, 1_000] {
        let lineage = lineage(n);
        // A reference run gives the files the raw baseline writes.
        let reference = scratch(&format!("reference-{n}"));
        run_once(&lineage, &reference);
        let files = files_of(&reference);
        let _ = std::fs::remove_dir_all(&reference);
        let biggest = files.iter().map(|f| f.1).max().unwrap_or(0);
        let payload: Vec<u8> = (0..biggest).map(|i| (i * 31 % 251) as u8).collect();
        let total: usize = files.iter().map(|f| f.1).sum();
        group.throughput(Throughput::Bytes(total as u64));

        group.bench_with_input(BenchmarkId::new("raw_write", n), &n, |b, _| {
            b.iter_custom(|iters| {
                let mut elapsed = Duration::ZERO;
                for _ in 0..iters {
                    let out = scratch(&format!("raw-{n}"));
                    elapsed += raw_write(&out, &files, &payload);
                    let _ = std::fs::remove_dir_all(&out);
                }
                elapsed
            })
        });
        group.bench_with_input(BenchmarkId::new("kindred", n), &n, |b, _| {
            b.iter_custom(|iters| {
                let mut elapsed = Duration::ZERO;
                for _ in 0..iters {
                    let out = scratch(&format!("kindred-{n}"));
                    elapsed += run_once(&lineage, &out);
                    let _ = std::fs::remove_dir_all(&out);
                }
                elapsed
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
