//! The bad-input corpus (`tests/corpus/`): every case of SPEC §8, run
//! through `kindred run` and `kindred check`.
//!
//! Each case is `tests/corpus/<case>.toml` (sharing the small synthetic
//! founders in `tests/corpus/meshes/`) with its expected stderr in
//! `tests/corpus/expected/<case>.run.txt` and `<case>.check.txt`. For each
//! command the test checks the golden stderr, the documented exit code, that
//! an existing output folder is left byte-identical and that no staging
//! folder is left. Cases too big to commit (size limits) are generated here
//! in a temporary folder. `KINDRED_BLESS=1` rewrites the goldens and the
//! synthetic GLBs.

mod cases;
mod confine;
mod limits;
mod meshes;
mod regressions;

pub(crate) use cases::*;
pub(crate) use limits::*;
pub(crate) use meshes::*;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use glam::Vec3;
use kindred::error::exit;
use kindred::mesh::glb;
use kindred::mesh::{Primitive, Topology};

use crate::support::{files as snapshot, glb_bytes, golden_file, kindred, root};

const CORPUS: &str = "tests/corpus";
const LINEAGE: u8 = exit::LINEAGE;
const MESH: u8 = exit::MESH;

/// Compares with (or, blessing, rewrites) a file under `tests/corpus/`.
#[track_caller]
fn golden_at(relative: &str, actual: &[u8]) {
    golden_file(&root().join(CORPUS).join(relative), actual);
}
