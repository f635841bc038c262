//! `kindred pedigree OUT --trait GENE[=ALLELE] [--svg F]`: the pedigree
//! chart of an output folder (see [`crate::chart`]); the status table on
//! stdout, the SVG in a file.

use std::io::Write;
use std::path::Path;

use crate::chart::Chart;
use crate::error::{Error, Result};

/// Writes the status table to `out`, and the SVG to `svg` when given.
pub fn pedigree(output: &Path, spec: &str, svg: Option<&Path>, out: &mut dyn Write) -> Result<()> {
    let chart = Chart::open(output, spec)?;
    if let Some(path) = svg {
        std::fs::write(path, chart.svg()).map_err(|e| Error::io("write", path, e))?;
    }
    out.write_all(chart.table().as_bytes())
        .map_err(|e| Error::io("write", Path::new("<stdout>"), e))
}
