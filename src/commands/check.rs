//! `kindred check`: validate a lineage and report every problem.

use std::io::Write;
use std::path::Path;

use crate::config;
use crate::error::{Error, Result};
use crate::mesh::assets::{load_assets, mesh_error, model};

/// Loads and checks the lineage at `path` and its meshes; on success writes
/// a summary, the warnings and how much founder variation no gene covers; on
/// failure returns every problem. `load` confines the lineage's paths.
pub fn check(path: &Path, load: &config::LoadOptions, out: &mut dyn Write) -> Result<()> {
    let lineage = config::load_with(path, load)?;
    let pedigree = &lineage.pedigree;
    let founders = pedigree.founders().count();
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
    if let Some(plan) = &lineage.populations {
        let people = |p: usize| plan.population_of.iter().filter(|&&q| q == Some(p)).count();
        let listed: Vec<String> = plan
            .world
            .populations
            .iter()
            .enumerate()
            .map(|(i, p)| {
                format!(
                    "{} ({} persons, {} generations)",
                    p.name,
                    people(i),
                    p.generations
                )
            })
            .collect();
        let expressed = (0..pedigree.persons.len())
            .filter(|&p| lineage.is_expressed(p))
            .count();
        text.push_str(&format!(
            "populations: {}; {} migration routes; {expressed} of {} individuals expressed as meshes\n",
            listed.join(", "),
            plan.world.migrations.len(),
            pedigree.persons.len()
        ));
    }
    for w in &lineage.warnings {
        text.push_str(&format!("warning: {w}\n"));
    }
    if lineage.meshes.iter().any(Option::is_some) {
        let assets = load_assets(&lineage).map_err(mesh_error)?;
        for w in &assets.warnings {
            text.push_str(&format!("warning: {w}\n"));
        }
        let model = model(&lineage, &assets)?;
        text.push_str(&format!(
            "meshes: {} founders share one topology ({} vertices in {} primitives); {:.1}% of the founders' variation lies where no gene's region reaches{}\n",
            assets.founder_mesh.len(),
            model.vertex_count(),
            model.topology.primitives.len(),
            100.0 * model.uncovered,
            if model.uncovered > 0.001 { " (add a `rest = true` region to inherit it)" } else { "" },
        ));
        if let Some(rig) = model.rig() {
            text.push_str(&format!("rig: {}\n", rig.summary()));
        }
        for w in &model.warnings {
            text.push_str(&format!("warning: {w}\n"));
        }
    }
    out.write_all(text.as_bytes())
        .map_err(|e| Error::io("write", Path::new("<stdout>"), e))
}
