//! Helpers shared by the integration suites: fixtures, statistics, goldens.

#![allow(dead_code)]

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use kindred::lineage::Lineage;

/// The repository root (the binary runs there, so paths in outputs are relative).
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Loads a lineage fixture given relative to the repository root.
pub fn lineage(relative: &str) -> Lineage {
    let path = root().join(relative);
    kindred::config::load(&path).unwrap_or_else(|e| panic!("{relative} should load: {e}"))
}

/// Loads a lineage from text, anchored at `relative` (for genome paths).
pub fn lineage_str(relative: &str, text: &str) -> Lineage {
    let path = root().join(relative);
    kindred::config::load_str(&path, text).unwrap_or_else(|e| panic!("{relative} should load: {e}"))
}

/// The text of a fixture.
pub fn read(relative: &str) -> String {
    std::fs::read_to_string(root().join(relative)).expect("fixture readable")
}

/// Person index by id, panicking with the id when unknown.
pub fn person(lineage: &Lineage, id: &str) -> usize {
    lineage
        .person(id)
        .unwrap_or_else(|| panic!("no individual '{id}'"))
}

/// Critical values of the chi-square distribution at alpha = 0.001 (upper
/// tail), by degrees of freedom: the standard table values (e.g. NIST/SEMATECH
/// e-Handbook, table 1.3.6.7.4), so P(X > value) = 0.001.
pub const CHI2_CRITICAL_0_001: [f64; 5] = [
    f64::NAN, // df 0 is meaningless
    10.828,   // df 1
    13.816,   // df 2
    16.266,   // df 3
    18.467,   // df 4
];

/// Pearson's chi-square statistic of observed counts against expected ratios.
pub fn chi_square(observed: &[u64], ratios: &[f64]) -> f64 {
    assert_eq!(observed.len(), ratios.len());
    let n: u64 = observed.iter().sum();
    let total: f64 = ratios.iter().sum();
    observed
        .iter()
        .zip(ratios)
        .map(|(&o, &r)| {
            let e = n as f64 * r / total;
            (o as f64 - e).powi(2) / e
        })
        .sum()
}

/// Asserts a goodness of fit at alpha = 0.001 with `ratios.len() - 1` df.
#[track_caller]
pub fn assert_fits(what: &str, observed: &[u64], ratios: &[f64]) {
    let df = ratios.len() - 1;
    let x2 = chi_square(observed, ratios);
    let critical = CHI2_CRITICAL_0_001[df];
    assert!(
        x2 < critical,
        "{what}: observed {observed:?} does not fit {ratios:?}: chi-square {x2:.3} >= {critical} (df {df}, alpha 0.001)"
    );
}

/// Asserts that `hits` out of `n` is within 3 standard errors of probability `p`.
#[track_caller]
pub fn assert_binomial(what: &str, hits: u64, n: u64, p: f64) {
    let observed = hits as f64 / n as f64;
    let se = (p * (1.0 - p) / n as f64).sqrt();
    assert!(
        (observed - p).abs() <= 3.0 * se,
        "{what}: {hits}/{n} = {observed:.5}, expected {p:.5} +- {:.5} (3 standard errors)",
        3.0 * se
    );
}

/// Compares `actual` with the golden file `tests/golden/<name>`; with
/// `KINDRED_BLESS=1` rewrites it instead. Fails with a line diff.
#[track_caller]
pub fn golden(name: &str, actual: &str) {
    golden_file(&root().join("tests/golden").join(name), actual.as_bytes());
}

/// Whether this run blesses (`KINDRED_BLESS=1`): every golden, digest and
/// committed synthetic file is rewritten through [`golden_file`].
pub fn blessing() -> bool {
    std::env::var_os("KINDRED_BLESS").is_some_and(|v| v == "1")
}

/// Compares `actual` with the file at `path` (or, when [`blessing`],
/// writes it when it differs). Fails with a line diff. The one bless
/// routine of the test suite.
#[track_caller]
pub fn golden_file(path: &Path, actual: &[u8]) {
    if blessing() {
        if std::fs::read(path).is_ok_and(|old| old == actual) {
            return;
        }
        std::fs::create_dir_all(path.parent().expect("golden dir")).expect("create golden dir");
        std::fs::write(path, actual).expect("write golden");
        return;
    }
    let expected = std::fs::read(path).unwrap_or_else(|_| {
        panic!(
            "missing golden file {}; run with KINDRED_BLESS=1 to create it",
            path.display()
        )
    });
    if expected != actual {
        panic!(
            "output differs from {} (run with KINDRED_BLESS=1 to accept):\n{}",
            rel(path),
            diff(
                &String::from_utf8_lossy(&expected),
                &String::from_utf8_lossy(actual)
            )
        );
    }
}

fn rel(path: &Path) -> String {
    path.strip_prefix(root())
        .unwrap_or(path)
        .display()
        .to_string()
}

/// A small line diff: `-` expected, `+` actual, around the first difference.
pub fn diff(expected: &str, actual: &str) -> String {
    let e: Vec<&str> = expected.lines().collect();
    let a: Vec<&str> = actual.lines().collect();
    let first = e
        .iter()
        .zip(&a)
        .position(|(x, y)| x != y)
        .unwrap_or(e.len().min(a.len()));
    let mut out = format!("first difference at line {}\n", first + 1);
    let from = first.saturating_sub(2);
    for line in &e[from..first] {
        out.push_str(&format!("  {line}\n"));
    }
    for line in e.iter().skip(first).take(12) {
        out.push_str(&format!("- {line}\n"));
    }
    for line in a.iter().skip(first).take(12) {
        out.push_str(&format!("+ {line}\n"));
    }
    if expected.ends_with('\n') != actual.ends_with('\n') {
        out.push_str("(trailing newline differs)\n");
    }
    out
}

/// The outcome of one run of the `kindred` binary.
pub struct Run {
    /// Exit code (-1 when killed by a signal).
    pub code: i32,
    /// Standard output.
    pub stdout: String,
    /// Standard error.
    pub stderr: String,
}

impl Run {
    /// Asserts that the run exited with `code` and said `text` on stderr.
    #[track_caller]
    pub fn refused(&self, code: i32, text: &str) {
        assert_eq!(self.code, code, "{}", self.stderr);
        assert!(self.stderr.contains(text), "{}", self.stderr);
    }
}

/// The real `kindred` binary as a command, run in the repository root.
pub fn kindred_command() -> std::process::Command {
    let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_kindred"));
    command.current_dir(root());
    command
}

/// Runs `kindred ARGS` in the repository root and collects its outcome.
pub fn kindred(args: &[&str]) -> Run {
    let output = kindred_command().args(args).output().expect("kindred runs");
    Run {
        code: output.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&output.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&output.stderr).into_owned(),
    }
}

/// `f` of every file under `dir` (the whole tree, hidden files too), by path
/// relative to `dir`.
pub fn files_with<T>(dir: &Path, f: impl Fn(&[u8]) -> T) -> BTreeMap<PathBuf, T> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else {
                let rel = p.strip_prefix(dir).expect("under dir").to_path_buf();
                out.insert(rel, f(&std::fs::read(&p).expect("readable")));
            }
        }
    }
    out
}

/// Every file under `dir` with its bytes.
pub fn files(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    files_with(dir, <[u8]>::to_vec)
}

/// Whether a name is one of kindred's scratch names (staging or swap
/// folders); the lock file beside an output stays by design and is not one.
pub fn is_leftover(name: &str) -> bool {
    name.contains(".kindred-") && !name.ends_with(".kindred-lock")
}

/// kindred's staging or swap folders left beside the output folder `out`.
pub fn scratch_beside(out: &Path) -> Vec<String> {
    let parent = out.parent().expect("an output folder has a parent");
    std::fs::read_dir(parent)
        .map(|entries| {
            entries
                .flatten()
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| is_leftover(n))
                .collect()
        })
        .unwrap_or_default()
}

// ------------------------------------------------ synthetic meshes and GLBs

/// A mesh of one primitive with UVs and one material: the shape every
/// synthetic founder of the tests (grids, blobs) is built on.
pub fn one_primitive(
    positions: Vec<glam::Vec3>,
    uvs: Vec<[f32; 2]>,
    indices: Vec<u32>,
    material: gltf_json::Material,
) -> kindred::mesh::MeshFile {
    kindred::mesh::MeshFile {
        topology: kindred::mesh::Topology {
            primitives: vec![kindred::mesh::Primitive {
                vertices: 0..positions.len(),
                indices,
                uvs: Some(uvs),
                material: Some(0),
            }],
            materials: vec![material],
        },
        positions,
        normals: None,
        rig: Default::default(),
        warnings: Vec::new(),
    }
}

/// The bytes of a GLB of a synthetic mesh, written as kindred writes an
/// individual (no colours): the one writer of the tests' GLBs.
pub fn glb_bytes(
    topology: &kindred::mesh::Topology,
    positions: &[glam::Vec3],
    normals: &[glam::Vec3],
    name: &str,
    extras: &serde_json::Value,
) -> Vec<u8> {
    let mut out = Vec::new();
    kindred::mesh::glb::write(
        &kindred::mesh::glb::GlbContent {
            topology,
            positions,
            normals,
            name,
            extras,
            colours: &[],
            rig: None,
        },
        &mut out,
    );
    out
}
