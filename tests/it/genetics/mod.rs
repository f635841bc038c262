//! Statistical and property tests of the genetics core, through the library.
//!
//! Every test uses fixed seeds, so a run is reproducible; statistics are on
//! at least 10,000 draws, chi-square at alpha = 0.001 and binomial bounds at
//! 3 standard errors, so a correct implementation fails about once in a
//! thousand seeds per test and a wrong one fails outright.

mod dominance;
mod inheritance;
mod mendel;
mod properties;
mod siblings;

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use kindred::describe::express;
use kindred::genetics::expression::express_shape;
use kindred::genetics::family::{Conception, child};
use kindred::genetics::meiosis::{GAMETES_PER_MEIOSIS, meiosis};
use kindred::genetics::{
    AlleleId, AlleleKind, DominanceMode, GametePool, Genome, Genotype, Homolog, Sex,
};
use kindred::lineage::Lineage;
use kindred::seed::rng_for;
use proptest::prelude::*;

use crate::support::{assert_binomial, assert_fits, lineage, lineage_str, person, read};

const N: usize = 10_000;

/// `n` children of two individuals of a lineage from fresh meioses.
fn fresh(l: &Lineage, father: &str, mother: &str, n: usize, stream: &str) -> Vec<Genotype> {
    let family = l.breed();
    let (f, m) = (person(l, father), person(l, mother));
    let mut rng = rng_for(l.seed, &["test", stream]);
    let mut scratch = Conception::new(&l.genome);
    let parents = (&family.genotypes[f], &family.genotypes[m]);
    (0..n)
        .map(|_| child(&l.genome, &l.alleles, parents, &mut rng, None, &mut scratch))
        .collect()
}

fn gene(l: &Lineage, name: &str) -> usize {
    l.genome
        .gene(name)
        .unwrap_or_else(|| panic!("no gene {name}"))
}

/// The labels of the alleles a shape gene expresses (weight > 0), sorted.
fn expressed(l: &Lineage, child: &Genotype, name: &str) -> Vec<String> {
    let g = gene(l, name);
    let p = express(l, child);
    let (_, e) = p.shapes.iter().find(|(i, _)| *i == g).expect("shape gene");
    let mut labels: Vec<String> = e
        .by_allele()
        .into_iter()
        .filter(|&(_, w)| w > 0.0)
        .map(|(a, _)| l.alleles.label(a).to_string())
        .collect();
    labels.sort();
    labels
}

/// Unordered genotype at a gene, e.g. `["short", "tall"]`.
fn unordered(l: &Lineage, child: &Genotype, name: &str) -> [String; 2] {
    let [a, b] = child.pair(gene(l, name));
    let mut pair = [
        l.alleles.label(a).to_string(),
        l.alleles.label(b).to_string(),
    ];
    pair.sort();
    pair
}

fn dominant_colour(l: &Lineage, child: &Genotype, name: &str) -> bool {
    child
        .pair(gene(l, name))
        .iter()
        .any(|&a| l.alleles.is_dominant(a))
}
