//! Crowd packs: a lineage as a few GLBs holding one shared base mesh, the
//! morph targets spanning every individual, and one node per individual
//! with its own morph `weights` (docs/pack.md).
//!
//! The decomposition of the expression model into targets is
//! [`crate::mesh::model::morph`]; the GLB is written by [`writer`]. A pack
//! is cut into parts of [`PART_SIZE`] individuals in lineage order
//! (`pack/part-00000.glb`, ...): a GLB's length is a 32-bit number, and a
//! part's nodes are held in memory while it is written, so memory stays
//! bounded by a part whatever the number of individuals. Every part holds
//! the same shared mesh and targets (those of the whole lineage), so a part
//! can be loaded, and written by a shard, on its own.

pub mod build;
pub mod writer;

use std::collections::BTreeSet;
use std::ops::Range;

use rayon::prelude::*;

use crate::describe::express;
use crate::genetics::family::Family;
use crate::lineage::Lineage;
use crate::mesh::model::Model;
use crate::mesh::model::morph::{Key, Morphs};

/// Individuals per pack GLB.
pub const PART_SIZE: usize = 50_000;

/// The shared part of a lineage's pack: base mesh, targets and their names.
pub struct Pack {
    /// Base mesh and targets.
    pub morphs: Morphs,
    /// Target names, as written to `mesh.extras.targetNames`.
    pub names: Vec<String>,
}

/// An individual's morph terms (non-zero weights by key): a founder is its
/// own mesh, a child what [`Model::express`] makes of its phenotype.
pub fn terms(lineage: &Lineage, model: &Model, family: &Family, person: usize) -> Vec<(Key, f32)> {
    let sex = family.sexes[person];
    if lineage.pedigree.is_founder(person) {
        return model.founder_morph_weights(person, sex);
    }
    let phenotype = express(lineage, &family.genotypes[person]);
    model.morph_weights(phenotype.sex, &phenotype.shapes, &lineage.alleles)
}

impl Pack {
    /// Builds the targets every individual of the lineage needs (and no
    /// others), so that each part of the pack holds the same shared data.
    pub fn new(lineage: &Lineage, model: &Model, family: &Family) -> Pack {
        let everyone = 0..lineage.pedigree.persons.len();
        let keys: BTreeSet<Key> = everyone
            .into_par_iter()
            .fold(BTreeSet::new, |mut set, p| {
                set.extend(terms(lineage, model, family, p).into_iter().map(|(k, _)| k));
                set
            })
            .reduce(BTreeSet::new, |mut a, b| {
                a.extend(b);
                a
            });
        let morphs = model.morphs(&keys);
        let names = morphs
            .targets
            .iter()
            .map(|t| model.morph_name(t.key, lineage))
            .collect();
        Pack { morphs, names }
    }

    /// The dense weights of an individual (one per target).
    pub fn weights(
        &self,
        lineage: &Lineage,
        model: &Model,
        family: &Family,
        person: usize,
    ) -> Vec<f32> {
        let terms = terms(lineage, model, family, person);
        // Every key of everyone was built in `new`.
        self.morphs.weights(&terms).unwrap_or_default()
    }
}

/// How many parts a pack of `individuals` has.
pub fn part_count(individuals: usize) -> usize {
    individuals.div_ceil(PART_SIZE).max(1)
}

/// The individuals (person indices, in lineage order) of part `k`.
pub fn part_range(individuals: usize, k: usize) -> Range<usize> {
    let start = (k * PART_SIZE).min(individuals);
    start..(start + PART_SIZE).min(individuals)
}

/// Where part `k` goes, relative to the output folder.
pub fn part_path(k: usize) -> String {
    format!("pack/part-{k:05}.glb")
}
