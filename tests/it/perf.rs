//! Parallelism must not change the output: a run with `--jobs 1` and one
//! with `--jobs 2` (and more workers than cores) write the same files, byte
//! for byte.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use kindred::build::{BuildOptions, build};
use kindred::mesh::assets::{load_assets, model};

use crate::support::lineage;

/// Every file under `dir` (relative path, bytes), hidden ones included.
fn files(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).expect("readable output") {
            let path = entry.expect("entry").path();
            if path.is_dir() {
                stack.push(path);
            } else {
                let bytes = std::fs::read(&path).expect("readable file");
                out.insert(path.strip_prefix(dir).expect("inside").to_path_buf(), bytes);
            }
        }
    }
    out
}

fn output_with_jobs(relative: &str, jobs: usize, scratch: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let lineage = lineage(relative);
    let assets = load_assets(&lineage).unwrap_or_else(|_| panic!("{relative}: founders load"));
    let model = model(&lineage, &assets).expect("model builds");
    let out = scratch.join(format!("jobs-{jobs}"));
    let options = BuildOptions {
        out: out.clone(),
        jobs: Some(jobs),
        progress: false,
        ..Default::default()
    };
    let report = build(&lineage, &model, &options).expect("build succeeds");
    assert_eq!(report.reused, 0, "a fresh folder reuses nothing");
    files(&out)
}

#[track_caller]
fn same_for_any_jobs(relative: &str) {
    let scratch = tempfile::tempdir().expect("temporary folder");
    let one = output_with_jobs(relative, 1, scratch.path());
    assert!(
        one.keys()
            .any(|p| p.extension().is_some_and(|e| e == "glb")),
        "{relative}: the output holds GLBs"
    );
    for jobs in [2, 5] {
        let many = output_with_jobs(relative, jobs, scratch.path());
        assert_eq!(
            one.keys().collect::<Vec<_>>(),
            many.keys().collect::<Vec<_>>(),
            "{relative}: --jobs 1 and --jobs {jobs} write different files"
        );
        for (path, bytes) in &one {
            assert!(
                many[path] == *bytes,
                "{relative}: {} differs between --jobs 1 and --jobs {jobs}",
                path.display()
            );
        }
    }
}

#[test]
fn case1_output_is_identical_for_any_number_of_jobs() {
    same_for_any_jobs("examples/case1.toml");
}

#[test]
fn case2_output_is_identical_for_any_number_of_jobs() {
    same_for_any_jobs("examples/case2.toml");
}
