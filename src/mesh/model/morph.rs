//! The expression model as morph targets: a base mesh plus targets whose
//! weighted sum is any individual's mesh (the crowd pack, [`crate::pack`]).
//!
//! [`Model::express`] is affine in the body (`rest`) gene's allele weights
//! `x` and, per zone, bilinear in `x` and the zone gene's allele weights `y`
//! (both sum to 1):
//!
//! `child = avg_f + [male](avg_m − avg_f) + Σ_b x_b D_b
//!          + Σ_zones Σ_b Σ_{a≠b} x_b y_a · w (F_b ℓ_a − F_b ℓ_b)`
//!
//! so the targets are one dense `male`, one dense target per body variant
//! `D_b`, and per zone one sparse target per `(body, allele)` pair with weight
//! `x_b y_a` (a zone whose alleles equal the body's is skipped, as `express`
//! skips it). In `landmark` expression a pair's target is the zone's spheres
//! moved by `F_b (f_a − f_b)`; the spheres lie on the child's sex average,
//! so those targets exist per sex. Without a `rest` gene a pair is just the
//! allele's feature with weight `y_a`. Only the keys that occur in a lineage
//! are built ([`Model::morphs`]): the target count is what the individuals'
//! `weights` arrays pay for.
//!
//! Positions are exact up to float rounding. Normals are exact (up to the
//! normalisation engines do anyway) for `normals = "blend"` in region mode,
//! where they are blended linearly too; where `express` recomputes normals
//! from the surface, a normal target is the change that target alone makes
//! to the recomputed normals of the base, an approximation measured in
//! docs/pack.md.

use std::collections::{BTreeMap, BTreeSet};

use glam::Vec3;

use super::{Model, slot};
use crate::genetics::expression::ShapeExpression;
use crate::genetics::{AlleleTable, GeneIndex, Sex};
use crate::lineage::{ExpressionModel, Lineage, NormalModel};
use crate::mesh::normals::unit_or;

/// What a morph target stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Key {
    /// The male average minus the female one.
    Male,
    /// A body variant's displacement from its own sex's average.
    Body(u32),
    /// Normals only (where normals are recomputed): how a body variant's
    /// recomputed normals differ on the male average from on the female one.
    BodyMale(u32),
    /// Normals only (where normals are recomputed): a founder's own normals
    /// (from its file) minus those recomputed on its mesh; weight 1 for the
    /// founders of the variant only.
    Founder(u32),
    /// In local zone `zone`, allele variant `allele`'s feature in place of
    /// body variant `body`'s (`None` without a `rest` gene), on the spheres
    /// of sex slot `sex` (`landmark` expression only).
    Swap {
        /// Index of the local zone.
        zone: u32,
        /// The body variant, if there is a `rest` gene.
        body: Option<u32>,
        /// The zone gene's allele variant.
        allele: u32,
        /// Sex slot (0 female, 1 male) of the spheres, in landmark mode.
        sex: Option<u8>,
    },
}

/// Per-vertex deltas, dense or sparse.
#[derive(Clone, Debug, PartialEq)]
pub struct Delta {
    /// Strictly increasing vertex indices, or `None` for every vertex.
    pub indices: Option<Vec<u32>>,
    /// One value per index (per vertex when dense).
    pub values: Vec<Vec3>,
}

impl Delta {
    /// Keeps a dense delta's non-zero entries as a sparse one when that is
    /// smaller (an index costs 4 bytes, a value 12).
    fn compact(values: Vec<Vec3>) -> Delta {
        let nonzero = values.iter().filter(|v| **v != Vec3::ZERO).count();
        if nonzero * 16 >= values.len() * 12 {
            return Delta {
                indices: None,
                values,
            };
        }
        let (indices, values) = values
            .into_iter()
            .enumerate()
            .filter(|(_, v)| *v != Vec3::ZERO)
            .map(|(i, v)| (i as u32, v))
            .unzip();
        Delta {
            indices: Some(indices),
            values,
        }
    }

    /// Adds `weight ×` the delta to `out`.
    fn add_to(&self, weight: f32, out: &mut [Vec3]) {
        match &self.indices {
            None => {
                for (o, d) in out.iter_mut().zip(&self.values) {
                    *o += *d * weight;
                }
            }
            Some(indices) => {
                for (&i, d) in indices.iter().zip(&self.values) {
                    out[i as usize] += *d * weight;
                }
            }
        }
    }
}

/// One morph target.
#[derive(Clone, Debug, PartialEq)]
pub struct Target {
    /// What it stands for.
    pub key: Key,
    /// Position deltas.
    pub positions: Delta,
    /// Normal deltas.
    pub normals: Delta,
}

/// A base mesh and the targets spanning a set of individuals.
#[derive(Clone, Debug)]
pub struct Morphs {
    /// Base positions: the female average.
    pub base: Vec<Vec3>,
    /// Base normals.
    pub base_normals: Vec<Vec3>,
    /// The targets, in key order.
    pub targets: Vec<Target>,
}

impl Morphs {
    /// The dense weight vector (one per target) of sparse terms, or the first
    /// key that has no target.
    pub fn weights(&self, terms: &[(Key, f32)]) -> Result<Vec<f32>, Key> {
        let mut out = vec![0.0; self.targets.len()];
        for &(key, w) in terms {
            let i = self
                .targets
                .binary_search_by(|t| t.key.cmp(&key))
                .map_err(|_| key)?;
            out[i] += w;
        }
        Ok(out)
    }

    /// The same base with only the targets at `indices` (increasing): the
    /// share of a lineage's targets one pack part holds.
    pub fn subset(&self, indices: &[usize]) -> Morphs {
        Morphs {
            base: self.base.clone(),
            base_normals: self.base_normals.clone(),
            targets: indices.iter().map(|&i| self.targets[i].clone()).collect(),
        }
    }

    /// Evaluates a mesh as an engine does: `base + Σ weight × target`, and
    /// the normals likewise, normalised.
    pub fn evaluate(&self, weights: &[f32], positions: &mut Vec<Vec3>, normals: &mut Vec<Vec3>) {
        positions.clear();
        positions.extend_from_slice(&self.base);
        normals.clear();
        normals.extend_from_slice(&self.base_normals);
        for (t, &w) in self.targets.iter().zip(weights) {
            if w != 0.0 {
                t.positions.add_to(w, positions);
                t.normals.add_to(w, normals);
            }
        }
        for n in normals.iter_mut() {
            *n = unit_or(*n, Vec3::Y);
        }
    }
}

/// Adds `w` to `key`'s weight.
fn add(terms: &mut BTreeMap<Key, f32>, key: Key, w: f32) {
    *terms.entry(key).or_insert(0.0) += w;
}

impl Model {
    /// The morph weights of a child (non-zero, in key order): the same terms
    /// [`Model::express`] sums.
    pub fn morph_weights(
        &self,
        sex: Sex,
        shapes: &[(GeneIndex, ShapeExpression)],
        alleles: &AlleleTable,
    ) -> Vec<(Key, f32)> {
        let mut terms = BTreeMap::new();
        if sex == Sex::Male {
            add(&mut terms, Key::Male, 1.0);
        }
        let body = self
            .global
            .map(|g| self.mix(shapes, alleles, g))
            .unwrap_or_default();
        let recomputed = !self.linear_normals();
        for &(b, x) in &body {
            add(&mut terms, Key::Body(b as u32), x);
            if recomputed && sex == Sex::Male {
                add(&mut terms, Key::BodyMale(b as u32), x);
            }
        }
        let landmark = self.expression == ExpressionModel::Landmark;
        let sex_slot = landmark.then_some(slot(sex) as u8);
        for (z, zone) in self.zones.iter().enumerate() {
            if landmark && !self.landmarks.iter().any(|l| l.zone == z) {
                continue;
            }
            let mix = self.mix(shapes, alleles, zone.zone.gene);
            if mix == body {
                continue;
            }
            let swap = |body: Option<usize>, allele: usize| Key::Swap {
                zone: z as u32,
                body: body.map(|b| b as u32),
                allele: allele as u32,
                sex: sex_slot,
            };
            if body.is_empty() {
                for &(a, y) in &mix {
                    add(&mut terms, swap(None, a), y);
                }
            }
            for &(b, x) in &body {
                for &(a, y) in mix.iter().filter(|&&(a, _)| a != b) {
                    add(&mut terms, swap(Some(b), a), x * y);
                }
            }
        }
        terms.into_iter().filter(|&(_, w)| w != 0.0).collect()
    }

    /// A founder's morph weights: its own mesh is its sex average plus its
    /// variant's displacement.
    pub fn founder_morph_weights(&self, founder: usize, sex: Sex) -> Vec<(Key, f32)> {
        let mut terms = Vec::new();
        let b = self.variant[founder];
        if sex == Sex::Male {
            terms.push((Key::Male, 1.0));
        }
        terms.push((Key::Body(b), 1.0));
        if !self.linear_normals() {
            if sex == Sex::Male {
                terms.push((Key::BodyMale(b), 1.0));
            }
            terms.push((Key::Founder(b), 1.0));
        }
        terms.sort_by_key(|t| t.0);
        terms
    }

    /// A readable, unique name of a target: `male`, `body:<founder>`,
    /// `<gene>:<body founder>><allele founder>` (`:<allele founder>` without
    /// a `rest` gene), with `@female`/`@male` in landmark mode. A variant is
    /// named by its first founder.
    pub fn morph_name(&self, key: Key, lineage: &Lineage) -> String {
        let variant = |v: u32| -> &str {
            self.variant
                .iter()
                .position(|&x| x == v)
                .map_or("?", |f| lineage.pedigree.persons[f].id.as_str())
        };
        match key {
            Key::Male => "male".into(),
            Key::Body(b) => format!("body:{}", variant(b)),
            Key::BodyMale(b) => format!("body:{}@male normals", variant(b)),
            Key::Founder(b) => format!("founder:{} normals", variant(b)),
            Key::Swap {
                zone,
                body,
                allele,
                sex,
            } => {
                let gene = &lineage.genome.genes[self.zones[zone as usize].zone.gene].name;
                let body = body.map_or(String::new(), |b| variant(b).to_string());
                let sex = match sex {
                    Some(0) => "@female",
                    Some(_) => "@male",
                    None => "",
                };
                format!("{gene}:{body}>{}{sex}", variant(allele))
            }
        }
    }

    /// Whether normals are blended linearly (so normal targets are exact).
    fn linear_normals(&self) -> bool {
        self.expression == ExpressionModel::Region && self.normals == NormalModel::Blend
    }

    /// Builds the base and one target per key.
    pub fn morphs(&self, keys: &BTreeSet<Key>) -> Morphs {
        let base = self.averages[0].clone();
        let linear = self.linear_normals();
        let mut base_normals = Vec::new();
        if linear {
            base_normals.clone_from(&self.average_normals[0]);
        } else {
            self.faces.recompute(&base, &mut base_normals);
        }
        let mut scratch = Vec::new();
        let targets = keys
            .iter()
            .map(|&key| {
                let (positions, normals) = self.target(key);
                let normals = if linear {
                    normals
                } else {
                    self.recomputed_normals(key, &positions, &mut scratch)
                };
                Target {
                    key,
                    positions,
                    normals,
                }
            })
            .collect();
        Morphs {
            base,
            base_normals,
            targets,
        }
    }

    /// Recomputed normals of `positions`.
    fn normals_of(&self, positions: &[Vec3], out: &mut Vec<Vec3>) -> Vec<Vec3> {
        self.faces.recompute(positions, out);
        out.clone()
    }

    /// Where normals are recomputed, a target's normal delta is the change
    /// it makes to the recomputed normals of the mesh it mostly applies to:
    /// the averages for `male`, the body variant on each average for
    /// `body`, the body variant's own mesh (or the average without a `rest`
    /// gene) for a zone's swap. So a founder, and a child of one body
    /// founder, get exact normals where no zone is swapped, and a swap's
    /// normals are linearised around the right body.
    fn recomputed_normals(&self, key: Key, positions: &Delta, scratch: &mut Vec<Vec3>) -> Delta {
        let shifted = |p: &[Vec3], d: &[Vec3]| -> Vec<Vec3> {
            p.iter().zip(d).map(|(a, b)| *a + *b).collect()
        };
        let minus = |a: Vec<Vec3>, b: Vec<Vec3>| -> Vec<Vec3> {
            a.iter().zip(&b).map(|(a, b)| *a - *b).collect()
        };
        let on_average = |s: usize, b: usize, scratch: &mut Vec<Vec3>| -> Vec<Vec3> {
            let body = shifted(&self.averages[s], &self.displacements[b]);
            minus(
                self.normals_of(&body, scratch),
                self.normals_of(&self.averages[s], scratch),
            )
        };
        let values = match key {
            Key::Male => minus(
                self.normals_of(&self.averages[1], scratch),
                self.normals_of(&self.averages[0], scratch),
            ),
            Key::Body(b) => on_average(0, b as usize, scratch),
            Key::BodyMale(b) => minus(
                on_average(1, b as usize, scratch),
                on_average(0, b as usize, scratch),
            ),
            Key::Founder(b) => {
                let own = self.variant_mesh(b as usize);
                let s = self.variant_sex(b as usize);
                let body = shifted(&self.averages[s], &self.displacements[b as usize]);
                minus(own.1.clone(), self.normals_of(&body, scratch))
            }
            Key::Swap { body, sex, .. } => {
                let around: Vec<Vec3> = match (body, sex) {
                    (Some(b), None) => self.variant_mesh(b as usize).0.clone(),
                    (Some(b), Some(s)) => shifted(
                        &self.averages[usize::from(s)],
                        &self.displacements[b as usize],
                    ),
                    (None, s) => self.averages[usize::from(s.unwrap_or(0))].clone(),
                };
                let mut moved = around.clone();
                positions.add_to(1.0, &mut moved);
                minus(
                    self.normals_of(&moved, scratch),
                    self.normals_of(&around, scratch),
                )
            }
        };
        Delta::compact(values)
    }

    /// A variant's mesh (positions and normals as its founders have them).
    fn variant_mesh(&self, b: usize) -> &(Vec<Vec3>, Vec<Vec3>) {
        let f = self
            .variant
            .iter()
            .position(|&v| v as usize == b)
            .unwrap_or(0);
        &self.meshes[self.founder_mesh[f] as usize]
    }

    /// A variant's sex slot.
    fn variant_sex(&self, b: usize) -> usize {
        usize::from(self.variant_sex[b])
    }

    /// One target's position deltas and its linear normal deltas (used in
    /// blend mode only).
    fn target(&self, key: Key) -> (Delta, Delta) {
        let dense = |v: Vec<Vec3>| Delta {
            indices: None,
            values: v,
        };
        match key {
            Key::Male => {
                let d = |a: &[Vec3], b: &[Vec3]| a.iter().zip(b).map(|(a, b)| *a - *b).collect();
                (
                    dense(d(&self.averages[1], &self.averages[0])),
                    dense(d(&self.average_normals[1], &self.average_normals[0])),
                )
            }
            Key::Body(b) => (
                dense(self.displacements[b as usize].clone()),
                dense(self.normal_deltas[b as usize].clone()),
            ),
            // Normal-only targets: their normals come from
            // `recomputed_normals`.
            Key::BodyMale(_) | Key::Founder(_) => (
                Delta {
                    indices: Some(Vec::new()),
                    values: Vec::new(),
                },
                Delta {
                    indices: Some(Vec::new()),
                    values: Vec::new(),
                },
            ),
            Key::Swap {
                zone,
                body,
                allele,
                sex: None,
            } => {
                let zone = &self.zones[zone as usize];
                let a = allele as usize;
                let mut entries: Vec<(u32, Vec3, Vec3)> = zone
                    .zone
                    .weights
                    .iter()
                    .enumerate()
                    .map(|(k, &(v, w))| {
                        let (p, q) = match body {
                            None => (zone.features[a][k], zone.normal_features[a][k]),
                            Some(b) => {
                                let b = b as usize;
                                let place = zone.placements[b];
                                (
                                    place.linear * zone.features[a][k] - zone.placed[b][k],
                                    place.rotation * zone.normal_features[a][k]
                                        - zone.placed_normals[b][k],
                                )
                            }
                        };
                        (v, p * w, q * w)
                    })
                    .collect();
                entries.sort_by_key(|e| e.0);
                let indices: Vec<u32> = entries.iter().map(|e| e.0).collect();
                (
                    Delta {
                        indices: Some(indices.clone()),
                        values: entries.iter().map(|e| e.1).collect(),
                    },
                    Delta {
                        indices: Some(indices),
                        values: entries.iter().map(|e| e.2).collect(),
                    },
                )
            }
            Key::Swap {
                zone,
                body,
                allele,
                sex: Some(s),
            } => {
                let zone_index = zone as usize;
                let zone = &self.zones[zone_index];
                let mut moved: BTreeMap<u32, Vec3> = BTreeMap::new();
                for lz in self.landmarks.iter().filter(|l| l.zone == zone_index) {
                    let target = lz.features[allele as usize];
                    let shift = match body {
                        None => target,
                        Some(b) => {
                            let b = b as usize;
                            zone.placements[b].linear * (target - lz.features[b])
                        }
                    };
                    for &(v, falloff) in &lz.spheres[usize::from(s)] {
                        *moved.entry(v).or_insert(Vec3::ZERO) += shift * falloff;
                    }
                }
                let indices: Vec<u32> = moved.keys().copied().collect();
                (
                    Delta {
                        indices: Some(indices),
                        values: moved.into_values().collect(),
                    },
                    // Landmark expression always recomputes normals.
                    Delta {
                        indices: Some(Vec::new()),
                        values: Vec::new(),
                    },
                )
            }
        }
    }
}
