//! `kindred run`: build one lineage's output folder.

use std::path::Path;

use crate::build::{BuildOptions, BuildReport, build, load_assets, mesh_error, model};
use crate::config;
use crate::error::Result;

/// Loads, checks and builds the lineage at `path` into `options.out`.
pub fn run(path: &Path, options: &BuildOptions) -> Result<BuildReport> {
    run_with(path, &config::LoadOptions::default(), options)
}

/// [`run`], loading the lineage with `load` (path confinement).
pub fn run_with(
    path: &Path,
    load: &config::LoadOptions,
    options: &BuildOptions,
) -> Result<BuildReport> {
    let lineage = config::load_with(path, load)?;
    let assets = load_assets(&lineage).map_err(mesh_error)?;
    let model = model(&lineage, &assets)?;
    build(&lineage, &model, options)
}
