//! `kindred check`: validate a lineage and report every problem.

use std::io::Write;
use std::path::Path;

use crate::config;
use crate::error::{Error, Result};

/// Loads and checks the lineage at `path`; on success writes a summary and
/// the warnings, on failure returns every problem.
pub fn check(path: &Path, out: &mut dyn Write) -> Result<()> {
    let lineage = config::load(path)?;
    let pedigree = &lineage.pedigree;
    let founders = (0..pedigree.persons.len())
        .filter(|&p| pedigree.is_founder(p))
        .count();
    let generations = pedigree.generation.iter().max().map_or(0, |g| g + 1);
    let mut text = format!(
        "{}: lineage '{}' is valid: {} founders, {} children, {} couples, {generations} generation{}; genome of {} genes on {} chromosomes ({} crossover)\n",
        path.display(),
        lineage.name,
        founders,
        pedigree.persons.len() - founders,
        pedigree.couples.len(),
        if generations == 1 { "" } else { "s" },
        lineage.genome.len(),
        lineage.genome.chromosomes.len(),
        match lineage.genome.crossover {
            crate::genetics::CrossoverModel::Uniform => "uniform",
            crate::genetics::CrossoverModel::Map => "map",
        },
    );
    for w in &lineage.warnings {
        text.push_str(&format!("warning: {w}\n"));
    }
    out.write_all(text.as_bytes())
        .map_err(|e| Error::io("write", Path::new("<stdout>"), e))
}
