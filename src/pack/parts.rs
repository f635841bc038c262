//! How a pack's individuals are cut into parts: by *body class*, so that a
//! part holds only the targets its own individuals use.
//!
//! An individual's node pays for every target of its part: its `weights`
//! array has one number per target, mostly `0,` (2 bytes). Most targets are
//! tied to one body variant (`body:<b>`, and each zone's swaps placed in
//! `b`'s frame), and an individual uses only those of the body variants it
//! expresses, its body class. A class's targets are therefore a small share
//! of the lineage's (in the generated million, about 250 of 1,316).
//!
//! Classes are taken in order (the sorted sets of body variants, so classes
//! sharing variants are neighbours) and cut into slices of at most
//! `part_size` individuals (in lineage order). Each slice joins the part
//! being filled when that makes the pack smaller than a part of its own
//! would: joining costs 2 bytes per individual and per target that one side
//! has and the other lacks; a part of its own costs a second copy of the
//! base mesh and of the targets both sides use. So a small lineage is one
//! part, as before, and a large one gets a part per class (see docs/pack.md
//! for the figures).

use std::collections::{BTreeMap, BTreeSet};

use rayon::prelude::*;

use super::terms;
use crate::genetics::family::Family;
use crate::lineage::Lineage;
use crate::mesh::Topology;
use crate::mesh::model::Model;
use crate::mesh::model::morph::{Delta, Key, Morphs, Target};

/// Individuals whose classes are found per parallel task.
const CHUNK: usize = 4096;

/// Bytes of a zero weight in a node (`0,`).
const ZERO_WEIGHT_BYTES: usize = 2;

/// JSON a target costs per primitive: its two accessors and its entry in
/// each mesh's `targets` (an estimate; it only steers where parts are cut).
const TARGET_JSON_BYTES: usize = 400;

/// The JSON of a part beyond its targets: asset, materials, meshes, buffer.
const PART_JSON_BYTES: usize = 16 * 1024;

/// The individuals using one set of body variants, and the keys they use.
#[derive(Default)]
struct Class {
    /// Person indices, increasing.
    members: Vec<u32>,
    keys: BTreeSet<Key>,
}

/// The body classes of a lineage, by their sets of body variants.
struct Classes(BTreeMap<Vec<u32>, Class>);

impl Classes {
    /// Every individual's class, found from its morph terms.
    fn of(lineage: &Lineage, model: &Model, family: &Family) -> Classes {
        let count = lineage.pedigree.persons.len();
        let chunks: Vec<BTreeMap<Vec<u32>, Class>> = (0..count)
            .step_by(CHUNK)
            .collect::<Vec<_>>()
            .into_par_iter()
            .map(|start| {
                let mut classes: BTreeMap<Vec<u32>, Class> = BTreeMap::new();
                for p in start..(start + CHUNK).min(count) {
                    let terms = terms(lineage, model, family, p);
                    // Terms come in key order, so the variants are sorted.
                    let body: Vec<u32> = terms
                        .iter()
                        .filter_map(|&(k, _)| match k {
                            Key::Body(b) => Some(b),
                            _ => None,
                        })
                        .collect();
                    let class = classes.entry(body).or_default();
                    class.members.push(p as u32);
                    class.keys.extend(terms.into_iter().map(|(k, _)| k));
                }
                classes
            })
            .collect();
        // Chunks in order keep every class's members increasing.
        let mut all: BTreeMap<Vec<u32>, Class> = BTreeMap::new();
        for chunk in chunks {
            for (body, class) in chunk {
                let into = all.entry(body).or_default();
                into.members.extend(class.members);
                into.keys.extend(class.keys);
            }
        }
        Classes(all)
    }

    /// Every key any individual uses.
    fn keys(&self) -> BTreeSet<Key> {
        self.0
            .values()
            .flat_map(|c| c.keys.iter().copied())
            .collect()
    }
}

/// One part: whom it holds.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PartPlan {
    /// Person indices, increasing: the part's nodes, in this order.
    pub members: Vec<u32>,
}

/// How a lineage's pack is cut into parts.
#[derive(Clone, Debug)]
pub struct Plan {
    /// The parts, in the order they are numbered.
    pub parts: Vec<PartPlan>,
    /// Each person's part.
    part_of: Vec<u32>,
}

impl Plan {
    /// The part that holds `person`.
    pub fn part_of(&self, person: usize) -> usize {
        self.part_of[person] as usize
    }
}

/// The targets (built from every key anyone uses) and the plan of a pack.
pub(super) fn plan(
    lineage: &Lineage,
    model: &Model,
    family: &Family,
    part_size: usize,
) -> (Morphs, Plan) {
    let classes = Classes::of(lineage, model, family);
    let morphs = model.morphs(&classes.keys());
    let plan = cut(&classes, &morphs, &model.topology, part_size.max(1));
    (morphs, plan)
}

/// Fills parts with the classes' slices, in order (see the module docs).
fn cut(classes: &Classes, morphs: &Morphs, topology: &Topology, part_size: usize) -> Plan {
    let bytes: Vec<usize> = morphs
        .targets
        .iter()
        .map(|t| shared_bytes(t, topology))
        .collect();
    let base = base_bytes(topology);
    // Every key has a target (`plan` built them from these keys).
    let index = |key: &Key| morphs.targets.binary_search_by(|t| t.key.cmp(key)).ok();
    // Each part's members and the targets of its classes (the targets a part
    // holds are its members' own, found when it is written: `Pack::share`).
    let mut parts: Vec<(Vec<u32>, BTreeSet<usize>)> = Vec::new();
    for class in classes.0.values() {
        let targets: BTreeSet<usize> = class.keys.iter().filter_map(index).collect();
        for slice in class.members.chunks(part_size) {
            let join = parts.last().is_some_and(|(members, used)| {
                if members.len() + slice.len() > part_size {
                    return false;
                }
                let added = targets.difference(used).count();
                let unused = used.difference(&targets).count();
                let joining = ZERO_WEIGHT_BYTES * (members.len() * added + slice.len() * unused);
                let copied: usize = targets.intersection(used).map(|&t| bytes[t]).sum();
                joining <= base + copied
            });
            match parts.last_mut() {
                Some((members, used)) if join => {
                    members.extend_from_slice(slice);
                    used.extend(targets.iter().copied());
                }
                _ => parts.push((slice.to_vec(), targets.clone())),
            }
        }
    }
    let count = classes.0.values().map(|c| c.members.len()).sum();
    let mut part_of = vec![0u32; count];
    let parts = parts
        .into_iter()
        .enumerate()
        .map(|(k, (mut members, _))| {
            members.sort_unstable();
            for &p in &members {
                part_of[p as usize] = k as u32;
            }
            PartPlan { members }
        })
        .collect();
    Plan { parts, part_of }
}

/// What a part's shared data costs for one target: its deltas (a sparse
/// index takes 2 bytes in a primitive of at most 65,535 vertices, else 4,
/// as `writer` writes them) and JSON.
fn shared_bytes(target: &Target, topology: &Topology) -> usize {
    let delta = |d: &Delta| -> usize {
        let Some(indices) = &d.indices else {
            return d.values.len() * 12;
        };
        let index_bytes: usize = topology
            .primitives
            .iter()
            .map(|p| {
                let lo = indices.partition_point(|&i| (i as usize) < p.vertices.start);
                let hi = indices.partition_point(|&i| (i as usize) < p.vertices.end);
                let size = if p.vertices.len() <= usize::from(u16::MAX) {
                    2
                } else {
                    4
                };
                (hi - lo) * size
            })
            .sum();
        d.values.len() * 12 + index_bytes
    };
    delta(&target.positions)
        + delta(&target.normals)
        + TARGET_JSON_BYTES * topology.primitives.len()
}

/// What a part's shared data costs before its targets: the base mesh.
fn base_bytes(topology: &Topology) -> usize {
    let per_primitive: usize = topology
        .primitives
        .iter()
        .map(|p| {
            let vertices = p.vertices.len();
            let index = if vertices <= usize::from(u16::MAX) {
                2
            } else {
                4
            };
            vertices * 24 + p.uvs.as_ref().map_or(0, |u| u.len() * 8) + p.indices.len() * index
        })
        .sum();
    per_primitive + PART_JSON_BYTES
}

#[cfg(test)]
mod tests {
    use glam::Vec3;

    use super::*;
    use crate::mesh::Primitive;

    /// A sparse target moving the first `vertices` vertices.
    fn target(key: Key, vertices: usize) -> Target {
        let sparse = |n: usize| Delta {
            indices: Some((0..n as u32).collect()),
            values: vec![Vec3::X; n],
        };
        Target {
            key,
            positions: sparse(vertices),
            normals: sparse(0),
        }
    }

    fn swap(zone: u32, body: u32, allele: u32) -> Key {
        Key::Swap {
            zone,
            body: Some(body),
            allele,
            sex: None,
        }
    }

    /// Body variant `b`'s keys: male, its body and 50 zone swaps.
    fn keys_of(b: u32) -> BTreeSet<Key> {
        let mut keys: BTreeSet<Key> = (0..50).map(|z| swap(z, b, 9)).collect();
        keys.extend([Key::Male, Key::Body(b)]);
        keys
    }

    /// Classes of body variants 0 and 1, members taken from `members`.
    fn two_classes(members: [Vec<u32>; 2]) -> (Classes, Morphs, Topology) {
        let [a, b] = members;
        let mut classes = BTreeMap::new();
        classes.insert(
            vec![0],
            Class {
                members: a,
                keys: keys_of(0),
            },
        );
        classes.insert(
            vec![1],
            Class {
                members: b,
                keys: keys_of(1),
            },
        );
        let classes = Classes(classes);
        let targets = classes.keys().into_iter().map(|k| target(k, 500)).collect();
        let vertices = 1000;
        let morphs = Morphs {
            base: vec![Vec3::ZERO; vertices],
            base_normals: vec![Vec3::Y; vertices],
            targets,
        };
        let topology = Topology {
            primitives: vec![Primitive {
                vertices: 0..vertices,
                indices: vec![0, 1, 2],
                uvs: None,
                material: None,
            }],
            materials: Vec::new(),
        };
        (classes, morphs, topology)
    }

    fn members(plan: &Plan) -> Vec<Vec<u32>> {
        plan.parts.iter().map(|p| p.members.clone()).collect()
    }

    #[test]
    fn a_few_individuals_share_one_part_in_lineage_order() {
        // Interleaved classes: the part lists its nodes in lineage order.
        let (classes, morphs, topology) = two_classes([vec![0, 2, 4], vec![1, 3, 5]]);
        let plan = cut(&classes, &morphs, &topology, 50_000);
        assert_eq!(members(&plan), vec![vec![0, 1, 2, 3, 4, 5]]);
        assert_eq!(plan.part_of(3), 0);
    }

    #[test]
    fn many_individuals_get_a_part_per_class() {
        // Joining would cost 2 bytes × 51 targets × 40,000 individuals,
        // far more than a second base mesh and `male`.
        let n = 20_000u32;
        let (classes, morphs, topology) = two_classes([(0..n).collect(), (n..2 * n).collect()]);
        let plan = cut(&classes, &morphs, &topology, 50_000);
        assert_eq!(
            members(&plan),
            vec![(0..n).collect::<Vec<_>>(), (n..2 * n).collect()]
        );
        assert_eq!(plan.part_of(n as usize - 1), 0);
        assert_eq!(plan.part_of(n as usize), 1);
    }

    #[test]
    fn a_class_larger_than_a_part_is_cut_in_lineage_order() {
        let (classes, morphs, topology) = two_classes([(0..10).collect(), vec![10]]);
        let plan = cut(&classes, &morphs, &topology, 4);
        assert_eq!(
            members(&plan),
            vec![vec![0, 1, 2, 3], vec![4, 5, 6, 7], vec![8, 9, 10]]
        );
    }
}
