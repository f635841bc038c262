//! `kindred run`: build one lineage's output folder.

use std::path::{Path, PathBuf};

use crate::build::{BuildOptions, BuildReport, build_claimed};
use crate::claim::Claim;
use crate::config;
use crate::error::Result;
use crate::lineage::Lineage;
use crate::mesh::assets::{load_assets, mesh_error, model};

/// Loads, checks and builds the lineage at `path` into `options.out`.
pub fn run(path: &Path, options: &BuildOptions) -> Result<BuildReport> {
    run_lineage(&config::load(path)?, options)
}

/// Builds an already loaded lineage into `options.out`. The output folder
/// is claimed first: a folder kindred may not replace is refused, and a
/// build of the same folder in progress is waited for, before any work.
pub fn run_lineage(lineage: &Lineage, options: &BuildOptions) -> Result<BuildReport> {
    let claim = Claim::take(&options.out, lineage, &mut |m| eprintln!("{m}"))?;
    let assets = load_assets(lineage).map_err(mesh_error)?;
    let model = model(lineage, &assets)?;
    let mut report = build_claimed(lineage, &model, &claim, options)?;
    let mut warnings = assets.warnings;
    warnings.append(&mut report.warnings);
    Ok(BuildReport { warnings, ..report })
}

/// The default output folder of a lineage: `out/<name>` beside its file.
pub fn default_out(lineage: &Lineage) -> PathBuf {
    lineage
        .file
        .parent()
        .unwrap_or(Path::new(""))
        .join("out")
        .join(&lineage.name)
}
