//! `kindred report`: the population summary of a lineage, as JSON and SVG.

use std::io::Write;
use std::path::Path;

use crate::config::{self, LoadOptions};
use crate::error::{Error, Result};
use crate::report::{summaries, summary_json, svg};

/// The summary's file name in the report folder.
pub const SUMMARY_JSON: &str = "population-summary.json";
/// The plot's file name in the report folder.
pub const SUMMARY_SVG: &str = "population-summary.svg";

/// Simulates the populations of the lineage at `path` (keeping only each
/// cohort's summary, so any size the limits of a population allow fits) and
/// writes [`SUMMARY_JSON`] and [`SUMMARY_SVG`] into `folder`.
pub fn report(path: &Path, load: &LoadOptions, folder: &Path, out: &mut dyn Write) -> Result<()> {
    let options = LoadOptions {
        plan_only: true,
        ..load.clone()
    };
    let lineage = config::load_with(path, &options)?;
    if lineage.populations.is_none() {
        return Err(Error::Usage(format!(
            "{}: the lineage has no [[population]]; there is nothing to summarise",
            path.display()
        )));
    }
    let summaries = summaries(&lineage);
    let json = summary_json(&lineage, &summaries);
    let rows = &summaries.rows;
    let mut text = serde_json::to_string_pretty(&json)
        .map_err(|e| Error::System(format!("cannot encode the summary: {e}")))?;
    text.push('\n');
    std::fs::create_dir_all(folder).map_err(|e| Error::io("create", folder, e))?;
    let (json_path, svg_path) = (folder.join(SUMMARY_JSON), folder.join(SUMMARY_SVG));
    std::fs::write(&json_path, text).map_err(|e| Error::io("write", &json_path, e))?;
    std::fs::write(&svg_path, svg::plot(&lineage, rows))
        .map_err(|e| Error::io("write", &svg_path, e))?;
    let people: u64 = rows.iter().map(|r| r.size).sum();
    writeln!(
        out,
        "{}: {} cohorts, {people} persons simulated; wrote {} and {}",
        path.display(),
        rows.len(),
        json_path.display(),
        svg_path.display()
    )
    .map_err(|e| Error::System(format!("cannot write the report line: {e}")))
}
