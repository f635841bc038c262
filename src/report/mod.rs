//! The population summary: per generation and population, allele
//! frequencies per gene, the mean ancestry share from each founding
//! population and the mean colour class per trait (and, where populations
//! mutate, the new alleles and how many each gene has), as JSON
//! ([`summary_json`]) and as an SVG plot ([`svg::plot`]).
//!
//! The populations are simulated again here, cohort by cohort, keeping only
//! each cohort's summary: a summary takes memory for two generations, not
//! for everyone who ever lived ([`crate::genetics::population`]).

pub mod svg;

use serde_json::{Map, Value, json};

use crate::genetics::family::breed;
use crate::genetics::pedigree::Pedigree;
use crate::genetics::population::simulate;
use crate::genetics::population::summary::{CohortSummary, summarise};
use crate::genetics::{AlleleTable, GeneKind};
use crate::lineage::Lineage;

/// The value of the summary's `format` field.
pub const FORMAT: &str = "kindred.population-summary";
/// The summary's version.
pub const VERSION: u32 = 1;
/// The name of the last ancestry share: hand-written persons who joined.
pub const JOINED: &str = "joined";

/// Every cohort's summary, and the alleles they count.
#[derive(Clone, Debug)]
pub struct Summaries {
    /// Generation by generation, population by population within one.
    pub rows: Vec<CohortSummary>,
    /// The lineage's alleles with every mutant the run made.
    pub alleles: AlleleTable,
}

/// Every cohort's summary; no rows for a lineage without populations.
pub fn summaries(lineage: &Lineage) -> Summaries {
    let mut alleles = lineage.alleles.clone();
    let Some(plan) = &lineage.populations else {
        return Summaries {
            rows: Vec::new(),
            alleles,
        };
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
        return Summaries {
            rows: Vec::new(),
            alleles,
        };
    };
    let family = breed(&lineage.genome, &lineage.alleles, &hand, lineage.seed);
    let mut rows = Vec::new();
    simulate(
        &plan.world,
        &lineage.genome,
        &mut alleles,
        &family,
        lineage.seed,
        |cohort, table| rows.push(summarise(cohort, &lineage.genome, table)),
    );
    Summaries { rows, alleles }
}

/// Whether some population of the lineage mutates.
pub fn mutates(lineage: &Lineage) -> bool {
    lineage
        .populations
        .as_ref()
        .is_some_and(|p| p.world.populations.iter().any(|q| q.mutation.is_active()))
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
/// colour: {trait: mean class}}]}`. Where populations mutate, each cohort
/// also has `new_alleles` (made by mutation there) and `alleles_present`
/// (`{shape gene: distinct alleles}`), its `allele_frequencies` list a
/// mutant only where it is present, and `mutants` names each mutant's
/// parents: `{gene: {mutant: {of: {allele: share, allele: share}}}}`.
pub fn summary_json(lineage: &Lineage, summaries: &Summaries) -> Value {
    let names = components(lineage);
    let genome = &lineage.genome;
    let table = &summaries.alleles;
    let mutating = mutates(lineage);
    let cohorts: Vec<Value> = summaries
        .rows
        .iter()
        .map(|row| {
            let mut genes = Map::new();
            for (g, gene) in genome.genes.iter().enumerate() {
                if gene.kind == GeneKind::Sex {
                    continue;
                }
                let mut alleles = Map::new();
                for (id, allele) in table.iter().filter(|(_, a)| a.gene == g) {
                    if table.blend(id).is_some() && row.count(id) == 0 {
                        continue;
                    }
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
            let mut cohort = json!({
                "population": names[row.population],
                "generation": row.generation,
                "size": row.size,
                "males": row.males,
                "allele_frequencies": genes,
                "ancestry": ancestry,
                "colour": colour,
            });
            if mutating && let Value::Object(c) = &mut cohort {
                c.insert("new_alleles".into(), json!(row.mutations));
                if row.mutations_lost > 0 {
                    c.insert("mutations_lost".into(), json!(row.mutations_lost));
                }
                let present: Map<String, Value> = genome
                    .shape_genes()
                    .map(|g| (genome.genes[g].name.clone(), json!(row.alleles_present[g])))
                    .collect();
                c.insert("alleles_present".into(), Value::Object(present));
            }
            cohort
        })
        .collect();
    let mut out = json!({
        "format": FORMAT,
        "version": VERSION,
        "lineage": lineage.name,
        "seed": lineage.seed,
        "populations": names[..names.len() - 1],
        "ancestry_components": names,
        "cohorts": cohorts,
    });
    if mutating && let Value::Object(o) = &mut out {
        o.insert("mutants".into(), mutants_json(lineage, table));
    }
    out
}

/// `{gene: {mutant: {of: {allele: share, allele: share}}}}`, genes with
/// mutants only, mutants in the order they arose.
pub fn mutants_json(lineage: &Lineage, table: &AlleleTable) -> Value {
    let mut genes = Map::new();
    for (id, allele) in table.iter() {
        let Some(blend) = table.blend(id) else {
            continue;
        };
        let [a, b] = blend.parents;
        let of: Map<String, Value> = [(a, blend.share), (b, 1.0 - blend.share)]
            .into_iter()
            .map(|(p, x)| (table.label(p).to_string(), json!(round(x))))
            .collect();
        let entry = genes
            .entry(lineage.genome.genes[allele.gene].name.clone())
            .or_insert_with(|| Value::Object(Map::new()));
        if let Value::Object(m) = entry {
            m.insert(allele.label.clone(), json!({ "of": of }));
        }
    }
    Value::Object(genes)
}
