//! The population summary: per generation and population, allele
//! frequencies per gene, the mean ancestry share from each founding
//! population and the mean colour class per trait, as JSON
//! ([`summary_json`]) and as an SVG plot ([`svg::plot`]).
//!
//! The populations are simulated again here, cohort by cohort, keeping only
//! each cohort's summary: a summary takes memory for two generations, not
//! for everyone who ever lived ([`crate::genetics::population`]).

pub mod svg;

use serde_json::{Map, Value, json};

use crate::genetics::GeneKind;
use crate::genetics::family::breed;
use crate::genetics::pedigree::Pedigree;
use crate::genetics::population::simulate;
use crate::genetics::population::summary::{CohortSummary, summarise};
use crate::lineage::Lineage;

/// The value of the summary's `format` field.
pub const FORMAT: &str = "kindred.population-summary";
/// The summary's version.
pub const VERSION: u32 = 1;
/// The name of the last ancestry share: hand-written persons who joined.
pub const JOINED: &str = "joined";

/// Every cohort's summary, generation by generation, population by
/// population within one; empty for a lineage without populations.
pub fn summaries(lineage: &Lineage) -> Vec<CohortSummary> {
    let Some(plan) = &lineage.populations else {
        return Vec::new();
    };
    // The hand-written persons come first, as the simulation saw them.
    let hand = Pedigree::new(
        lineage.pedigree.persons[..plan.hand_written].to_vec(),
        lineage
            .pedigree
            .couples
            .iter()
            .filter(|c| c.children.iter().all(|&ch| ch < plan.hand_written))
            .cloned()
            .collect(),
    );
    let Ok(hand) = hand else {
        // A validated lineage's hand-written part is a pedigree of its own.
        return Vec::new();
    };
    let family = breed(&lineage.genome, &lineage.alleles, &hand, lineage.seed);
    let mut out = Vec::new();
    simulate(
        &plan.world,
        &lineage.genome,
        &lineage.alleles,
        &family,
        lineage.seed,
        |cohort| out.push(summarise(cohort, &lineage.genome, &lineage.alleles)),
    );
    out
}

/// Rounded to 6 decimals, so the file does not show float noise.
fn round(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

/// The names of the ancestry shares: each population, then [`JOINED`].
pub fn components(lineage: &Lineage) -> Vec<String> {
    let mut names: Vec<String> = lineage
        .populations
        .iter()
        .flat_map(|p| p.world.populations.iter().map(|q| q.name.clone()))
        .collect();
    names.push(JOINED.to_string());
    names
}

/// The summary as JSON: `{format, version, lineage, seed, populations,
/// ancestry_components, cohorts: [{population, generation, size, males,
/// allele_frequencies: {gene: {allele: f}}, ancestry: {population: share},
/// colour: {trait: mean class}}]}`.
pub fn summary_json(lineage: &Lineage, rows: &[CohortSummary]) -> Value {
    let names = components(lineage);
    let genome = &lineage.genome;
    let cohorts: Vec<Value> = rows
        .iter()
        .map(|row| {
            let mut genes = Map::new();
            for (g, gene) in genome.genes.iter().enumerate() {
                if gene.kind == GeneKind::Sex {
                    continue;
                }
                let mut alleles = Map::new();
                for (id, allele) in lineage.alleles.iter().filter(|(_, a)| a.gene == g) {
                    alleles.insert(allele.label.clone(), json!(round(row.frequency(id))));
                }
                genes.insert(gene.name.clone(), Value::Object(alleles));
            }
            let ancestry: Map<String, Value> = names
                .iter()
                .zip(&row.ancestry)
                .map(|(n, &a)| (n.clone(), json!(round(a))))
                .collect();
            let colour: Map<String, Value> = genome
                .traits
                .iter()
                .zip(&row.colour)
                .map(|(t, &c)| (t.name.clone(), json!(round(c))))
                .collect();
            json!({
                "population": names[row.population],
                "generation": row.generation,
                "size": row.size,
                "males": row.males,
                "allele_frequencies": genes,
                "ancestry": ancestry,
                "colour": colour,
            })
        })
        .collect();
    json!({
        "format": FORMAT,
        "version": VERSION,
        "lineage": lineage.name,
        "seed": lineage.seed,
        "populations": names[..names.len() - 1],
        "ancestry_components": names,
        "cohorts": cohorts,
    })
}
