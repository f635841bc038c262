//! One crowd-pack GLB: the shared base mesh and morph targets, one glTF mesh
//! per colour class (all of them naming the same accessors), and one node
//! per individual with its own `weights` and kindred extras.
//!
//! Colours: a material belongs to a primitive, so individuals of different
//! skin or eye colours cannot share one glTF mesh. One mesh per *colour
//! class* (each distinct set of colour overrides in the part) costs a few
//! hundred bytes of JSON, as its primitives name the same accessors; engines
//! that cache geometry by accessor (three.js) upload the vertex data once.
//! `KHR_materials_variants` would not do: a variant is chosen for the whole
//! scene, not per node.
//!
//! Nodes are written as JSON text straight into one string as they come
//! ([`Part::add`]), so a part holds a few hundred bytes per individual, not
//! the whole glTF node structures.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use gltf_json as json;
use json::validation::Checked::Valid;
use serde_json::Value;

use crate::mesh::Topology;
use crate::mesh::glb::{
    ARRAY, Bin, ViewData, accessor, bounds, json_bounds, sparse_delta, untextured,
};
use crate::mesh::model::morph::{Delta, Morphs};

/// A material colour override: `(material index, rgba bits)`.
type Colours = Vec<(usize, [u32; 4])>;

/// The individuals of one pack GLB, as they are added.
#[derive(Default)]
pub struct Part {
    /// Colour classes in order of first appearance.
    classes: Vec<Colours>,
    class_of: BTreeMap<Colours, usize>,
    /// The nodes' JSON objects, comma-separated.
    nodes: String,
    count: usize,
}

impl Part {
    /// Number of individuals added.
    pub fn len(&self) -> usize {
        self.count
    }

    /// True when no individual was added.
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// Adds one individual's node: its material colours and the rest of
    /// its node from [`node`] (formatted apart, so callers can do that in
    /// parallel).
    pub fn add(&mut self, colours: &[(usize, [f32; 4])], node: &str) {
        let key: Colours = colours
            .iter()
            .map(|&(m, c)| (m, c.map(f32::to_bits)))
            .collect();
        let next = self.classes.len();
        let class = *self.class_of.entry(key.clone()).or_insert(next);
        if class == next {
            self.classes.push(key);
        }
        if self.count > 0 {
            self.nodes.push(',');
        }
        self.count += 1;
        let _ = write!(self.nodes, "{{\"mesh\":{class},{node}");
    }

    /// Encodes the part as a GLB into `out` (cleared first). `names` are the
    /// targets' names, in the order of `morphs.targets`.
    pub fn write(&self, topology: &Topology, morphs: &Morphs, names: &[String], out: &mut Vec<u8>) {
        let mut root = json::Root {
            asset: json::Asset {
                generator: Some(format!("kindred {}", env!("CARGO_PKG_VERSION"))),
                version: "2.0".into(),
                ..Default::default()
            },
            ..Default::default()
        };
        // Each target's sparse entries inside each primitive, as local
        // indices (owned here, borrowed by the binary chunk's views).
        let local = local_indices(topology, morphs);
        let mut bin = Bin::default();
        let mut primitives = Vec::new();
        for (p, prim) in topology.primitives.iter().enumerate() {
            let range = prim.vertices.clone();
            let count = range.len();
            let f32s = json::accessor::ComponentType::F32;
            let vec3 = json::accessor::Type::Vec3;
            let positions = &morphs.base[range.clone()];
            let view = bin.view(&mut root, ViewData::Vec3s(positions), Some(ARRAY));
            let pos = accessor(
                &mut root,
                Some(view),
                count,
                f32s,
                vec3,
                Some(json_bounds(bounds(positions))),
            );
            let view = bin.view(
                &mut root,
                ViewData::Vec3s(&morphs.base_normals[range.clone()]),
                Some(ARRAY),
            );
            let nor = accessor(&mut root, Some(view), count, f32s, vec3, None);
            let mut attributes = BTreeMap::new();
            attributes.insert(Valid(json::mesh::Semantic::Positions), pos);
            attributes.insert(Valid(json::mesh::Semantic::Normals), nor);
            if let Some(uvs) = &prim.uvs {
                let view = bin.view(&mut root, ViewData::Vec2s(uvs), Some(ARRAY));
                let tex = accessor(
                    &mut root,
                    Some(view),
                    uvs.len(),
                    f32s,
                    json::accessor::Type::Vec2,
                    None,
                );
                attributes.insert(Valid(json::mesh::Semantic::TexCoords(0)), tex);
            }
            let small = count <= usize::from(u16::MAX);
            let (data, component) = if small {
                (
                    ViewData::U16s(&prim.indices),
                    json::accessor::ComponentType::U16,
                )
            } else {
                (
                    ViewData::U32s(&prim.indices),
                    json::accessor::ComponentType::U32,
                )
            };
            let view = bin.view(
                &mut root,
                data,
                Some(json::buffer::Target::ElementArrayBuffer),
            );
            let indices = accessor(
                &mut root,
                Some(view),
                prim.indices.len(),
                component,
                json::accessor::Type::Scalar,
                None,
            );

            let mut zeros = None;
            let mut targets = Vec::new();
            for (t, target) in morphs.targets.iter().enumerate() {
                let [lp, ln] = &local[t][p];
                let positions = delta(
                    &mut root,
                    &mut bin,
                    &target.positions,
                    lp,
                    range.clone(),
                    true,
                    &mut zeros,
                );
                let normals = delta(
                    &mut root,
                    &mut bin,
                    &target.normals,
                    ln,
                    range.clone(),
                    false,
                    &mut zeros,
                );
                targets.push(json::mesh::MorphTarget {
                    positions: Some(positions),
                    normals: Some(normals),
                    tangents: None,
                });
            }
            primitives.push(json::mesh::Primitive {
                attributes,
                extensions: None,
                extras: Default::default(),
                indices: Some(indices),
                material: prim.material.map(|m| json::Index::new(m as u32)),
                mode: Valid(json::mesh::Mode::Triangles),
                targets: (!targets.is_empty()).then_some(targets),
            });
        }

        // The founders' materials, then one copy per class of each material
        // it recolours.
        root.materials = topology.materials.iter().map(untextured).collect();
        let target_names =
            serde_json::value::to_raw_value(&serde_json::json!({ "targetNames": names })).ok();
        for (c, class) in self.classes.iter().enumerate() {
            let mut material_of: BTreeMap<usize, u32> = BTreeMap::new();
            for &(m, rgba) in class {
                let Some(base) = topology.materials.get(m) else {
                    continue;
                };
                let mut material = untextured(base);
                material.pbr_metallic_roughness.base_color_factor =
                    json::material::PbrBaseColorFactor(rgba.map(f32::from_bits));
                material.name = Some(format!(
                    "{}#{c}",
                    base.name.as_deref().unwrap_or("material")
                ));
                material_of.insert(m, root.materials.len() as u32);
                root.materials.push(material);
            }
            let primitives = primitives
                .iter()
                .map(|p| {
                    let mut p = p.clone();
                    p.material = p.material.map(|m| {
                        json::Index::new(
                            material_of
                                .get(&m.value())
                                .copied()
                                .unwrap_or(m.value() as u32),
                        )
                    });
                    p
                })
                .collect();
            root.push(json::Mesh {
                extensions: None,
                extras: target_names.clone(),
                name: Some(format!("colour class {c}")),
                primitives,
                weights: Some(vec![0.0; morphs.targets.len()]),
            });
        }
        let json_bytes = bin.finish(&mut root);
        // The nodes and the scene, spliced in as text after the root's last
        // field (the root has no nodes or scenes of its own).
        let mut text = json_bytes;
        if text.last() == Some(&b'}') {
            text.pop();
        }
        text.extend_from_slice(b",\"nodes\":[");
        text.extend_from_slice(self.nodes.as_bytes());
        text.extend_from_slice(b"],\"scene\":0,\"scenes\":[{\"nodes\":[");
        let mut list = String::with_capacity(self.count * 7);
        for i in 0..self.count {
            if i > 0 {
                list.push(',');
            }
            let _ = write!(list, "{i}");
        }
        text.extend_from_slice(list.as_bytes());
        text.extend_from_slice(b"]}]}");
        bin.write(&text, out);
    }
}

/// A node's JSON fields after its mesh, and its closing brace: name (the
/// individual's id), morph weights (one per target) and extras.
pub fn node(name: &str, weights: &[f32], extras: &Value) -> String {
    let mut text = String::with_capacity(64 + 4 * weights.len());
    let name = Value::from(name);
    let _ = write!(text, "\"name\":{name},\"weights\":[");
    for (i, w) in weights.iter().enumerate() {
        if i > 0 {
            text.push(',');
        }
        // Shortest text that reads back as the same f32 ("0", "0.25").
        let _ = write!(text, "{w}");
    }
    let _ = write!(text, "],\"extras\":{extras}}}");
    text
}

/// Per target, per primitive: the local indices of the position and the
/// normal deltas inside the primitive (empty for dense deltas).
fn local_indices(topology: &Topology, morphs: &Morphs) -> Vec<Vec<[Vec<u32>; 2]>> {
    let local = |d: &Delta, range: &std::ops::Range<usize>| -> Vec<u32> {
        let Some(indices) = &d.indices else {
            return Vec::new();
        };
        let (lo, hi) = span(indices, range);
        indices[lo..hi]
            .iter()
            .map(|&i| i - range.start as u32)
            .collect()
    };
    morphs
        .targets
        .iter()
        .map(|t| {
            topology
                .primitives
                .iter()
                .map(|p| {
                    [
                        local(&t.positions, &p.vertices),
                        local(&t.normals, &p.vertices),
                    ]
                })
                .collect()
        })
        .collect()
}

/// The entries of sorted `indices` that fall in `range`.
fn span(indices: &[u32], range: &std::ops::Range<usize>) -> (usize, usize) {
    let lo = indices.partition_point(|&i| (i as usize) < range.start);
    let hi = indices.partition_point(|&i| (i as usize) < range.end);
    (lo, hi)
}

/// The accessor of one target attribute on one primitive: dense, sparse
/// (no buffer view: zeros but at the listed vertices), or the primitive's
/// shared all-zero accessor when the target does not touch it.
#[allow(clippy::too_many_arguments)]
fn delta<'a>(
    root: &mut json::Root,
    bin: &mut Bin<'a>,
    d: &'a Delta,
    local: &'a [u32],
    range: std::ops::Range<usize>,
    position: bool,
    zeros: &mut Option<json::Index<json::Accessor>>,
) -> json::Index<json::Accessor> {
    let f32s = json::accessor::ComponentType::F32;
    let vec3 = json::accessor::Type::Vec3;
    let count = range.len();
    let Some(indices) = &d.indices else {
        let values = &d.values[range];
        let view = bin.view(root, ViewData::Vec3s(values), Some(ARRAY));
        return accessor(
            root,
            Some(view),
            count,
            f32s,
            vec3,
            position.then(|| json_bounds(bounds(values))),
        );
    };
    let (lo, hi) = span(indices, &range);
    sparse_delta(root, bin, local, &d.values[lo..hi], count, position, zeros)
}
