//! Crowd packs: a lineage as a few GLBs holding one shared base mesh, the
//! morph targets its individuals use, and one node per individual with its
//! own morph `weights` (docs/pack.md).
//!
//! The decomposition of the expression model into targets is
//! [`crate::mesh::model::morph`]; the GLB is written by [`writer`]. A pack
//! is cut into parts (`pack/part-00000.glb`, ...) of at most a lineage's
//! `part_size` individuals ([`PART_SIZE`] unless it says otherwise): a GLB's
//! length is a 32-bit number, and a part's nodes are held in memory while it
//! is written, so memory stays bounded by a part whatever the number of
//! individuals. Individuals are grouped into parts by body class
//! ([`parts`]), and each part holds only the targets its individuals use,
//! so that a node's weights stay short; any part loads, and is written by a
//! shard, on its own.

pub mod build;
pub mod parts;
pub mod writer;

use std::collections::BTreeSet;

use rayon::prelude::*;

use crate::describe::express;
use crate::genetics::family::Family;
use crate::lineage::Lineage;
use crate::mesh::model::Model;
use crate::mesh::model::morph::{Key, Morphs};

pub use parts::{PartPlan, Plan};

/// The most individuals per pack GLB, and the default.
pub const PART_SIZE: usize = 50_000;

/// The shared data of a lineage's pack: base mesh, every target anyone
/// uses and their names, and how individuals are cut into parts.
pub struct Pack {
    /// Base mesh and every target of the lineage.
    pub morphs: Morphs,
    /// Target names, as written to `mesh.extras.targetNames`.
    pub names: Vec<String>,
    /// The parts and whom each holds (its targets: [`Pack::part`]).
    pub plan: Plan,
}

/// One part's share of a pack: the base and its targets, their names.
pub struct PartMorphs {
    /// Base mesh and the part's targets, in key order.
    pub morphs: Morphs,
    /// Their names.
    pub names: Vec<String>,
}

impl PartMorphs {
    /// The dense weights (one per target) of an individual of the part,
    /// from its [`terms`].
    pub fn weights(&self, terms: &[(Key, f32)]) -> Vec<f32> {
        // A part's targets are every key its members use (`Pack::share`).
        self.morphs.weights(terms).unwrap_or_default()
    }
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
    /// Finds who uses which targets, builds those targets and plans the
    /// parts of at most `part_size` individuals.
    pub fn new(lineage: &Lineage, model: &Model, family: &Family, part_size: usize) -> Pack {
        let (morphs, plan) = parts::plan(lineage, model, family, part_size);
        let names = morphs
            .targets
            .iter()
            .map(|t| model.morph_name(t.key, lineage))
            .collect();
        Pack {
            morphs,
            names,
            plan,
        }
    }

    /// The share of part `k`: the base and exactly the targets its
    /// individuals use (found from their [`terms`]).
    pub fn part(&self, lineage: &Lineage, model: &Model, family: &Family, k: usize) -> PartMorphs {
        let used: BTreeSet<Key> = self.plan.parts[k]
            .members
            .par_iter()
            .fold(BTreeSet::new, |mut used, &p| {
                let terms = terms(lineage, model, family, p as usize);
                used.extend(terms.into_iter().map(|(key, _)| key));
                used
            })
            .reduce(BTreeSet::new, |mut a, b| {
                a.extend(b);
                a
            });
        self.share(&used)
    }

    /// The base and the targets of the keys `used`, in key order.
    pub fn share(&self, used: &BTreeSet<Key>) -> PartMorphs {
        // Every key anyone uses has a target, in key order.
        let targets: Vec<usize> = (0..self.morphs.targets.len())
            .filter(|&t| used.contains(&self.morphs.targets[t].key))
            .collect();
        PartMorphs {
            morphs: self.morphs.subset(&targets),
            names: targets.iter().map(|&t| self.names[t].clone()).collect(),
        }
    }
}

/// Where part `k` goes, relative to the output folder.
pub fn part_path(k: usize) -> String {
    format!("pack/part-{k:05}.glb")
}
