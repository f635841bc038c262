//! What a cohort looks like as a whole: allele frequencies per gene, mean
//! ancestry from each founding population, mean colour class per trait,
//! how many alleles each gene has and how many mutation made.

use rayon::prelude::*;

use super::super::{AlleleId, AlleleTable, ColourRule, Genome, Sex};
use super::Cohort;

/// The summary of one cohort.
#[derive(Clone, Debug, PartialEq)]
pub struct CohortSummary {
    /// Population index.
    pub population: usize,
    /// Generation.
    pub generation: u32,
    /// Members.
    pub size: u64,
    /// Male members.
    pub males: u64,
    /// Copies of each allele, indexed by [`AlleleId`] (twice the size in
    /// all), for the alleles the table held then (later mutants: none).
    pub allele_counts: Vec<u64>,
    /// Per gene (genome order): how many distinct alleles are present.
    pub alleles_present: Vec<u32>,
    /// New alleles made by mutation in this cohort.
    pub mutations: u64,
    /// Mutations not made because the allele table was full.
    pub mutations_lost: u64,
    /// Mean ancestry share from each founding population (the last share:
    /// hand-written persons who joined).
    pub ancestry: Vec<f64>,
    /// Mean phenotype class (palette index) of each colour trait.
    pub colour: Vec<f64>,
}

impl CohortSummary {
    /// The frequency of an allele among its gene's copies (0 when extinct).
    pub fn frequency(&self, allele: AlleleId) -> f64 {
        if self.size == 0 {
            return 0.0;
        }
        self.count(allele) as f64 / (2 * self.size) as f64
    }

    /// Copies of an allele (0 for one made after this cohort).
    pub fn count(&self, allele: AlleleId) -> u64 {
        self.allele_counts
            .get(usize::from(allele))
            .copied()
            .unwrap_or(0)
    }
}

/// Ancestry shares are summed as multiples of 2^-32.
const FIXED: f64 = 4_294_967_296.0;

/// Members summed per rayon task: large enough to amortise the counters.
const CHUNK: usize = 4096;

/// Summarises a cohort.
pub fn summarise(cohort: &Cohort, genome: &Genome, table: &AlleleTable) -> CohortSummary {
    let genes = genome.len();
    let traits = genome.traits.len();
    let components = cohort.components;
    let width = 2 * genes;
    let blank = || {
        (
            vec![0u64; table.len()],
            vec![0u64; components],
            vec![0u64; traits],
        )
    };
    let (allele_counts, ancestry_sum, colour_sum) = cohort
        .all_alleles()
        .par_chunks(width * CHUNK)
        .zip(cohort.ancestry.par_chunks(components * CHUNK))
        .fold(
            blank,
            |(mut counts, mut ancestry, mut colour), (alleles, shares)| {
                for member in alleles.chunks(width) {
                    for &a in member {
                        counts[usize::from(a)] += 1;
                    }
                    for (t, colour_trait) in genome.traits.iter().enumerate() {
                        let dominant: u64 = colour_trait
                            .genes
                            .iter()
                            .map(|&g| {
                                u64::from(table.is_dominant(member[g]))
                                    + u64::from(table.is_dominant(member[genes + g]))
                            })
                            .sum();
                        colour[t] += match colour_trait.rule {
                            ColourRule::Additive => dominant,
                            ColourRule::AnyDominant => u64::from(dominant > 0),
                        };
                    }
                }
                for (k, &share) in shares.iter().enumerate() {
                    // Fixed point, so the sum is the same in any order (threads).
                    ancestry[k % components] += (f64::from(share) * FIXED).round() as u64;
                }
                (counts, ancestry, colour)
            },
        )
        .reduce(blank, |(mut a, mut b, mut c), (x, y, z)| {
            a.iter_mut().zip(x).for_each(|(a, x)| *a += x);
            b.iter_mut().zip(y).for_each(|(b, y)| *b += y);
            c.iter_mut().zip(z).for_each(|(c, z)| *c += z);
            (a, b, c)
        });
    let mut alleles_present = vec![0u32; genes];
    for (id, allele) in table.iter() {
        if allele_counts[usize::from(id)] > 0 {
            alleles_present[allele.gene] += 1;
        }
    }
    let size = cohort.len() as u64;
    let mean = |sum: f64| if size == 0 { 0.0 } else { sum / size as f64 };
    CohortSummary {
        population: cohort.population,
        generation: cohort.generation,
        size,
        males: cohort.sexes.iter().filter(|&&s| s == Sex::Male).count() as u64,
        allele_counts,
        alleles_present,
        mutations: cohort.mutants.len() as u64,
        mutations_lost: cohort.mutations_lost,
        ancestry: ancestry_sum
            .into_iter()
            .map(|a| mean(a as f64 / FIXED))
            .collect(),
        colour: colour_sum.into_iter().map(|c| mean(c as f64)).collect(),
    }
}
