//! Writing one individual's GLB: the shared topology with the individual's
//! positions, normals and material colours, one mesh and one node named by
//! its id, with kindred's extras, and exact POSITION bounds; and its rig
//! (skin, morph targets, clips: `rigged.rs`) when the founders carry one.

use glam::Vec3;
use gltf_json as json;
use json::validation::Checked::Valid;

use super::builder::{self, ARRAY, Bin, ViewData, data};
use super::rigged::{self, RigContent};
use crate::mesh::Topology;

/// What goes into one individual's GLB.
pub struct GlbContent<'a> {
    /// Topology and materials shared by every individual.
    pub topology: &'a Topology,
    /// Vertex positions, concatenated over primitives.
    pub positions: &'a [Vec3],
    /// Unit normals, concatenated over primitives.
    pub normals: &'a [Vec3],
    /// The node (and mesh) name: the individual's id.
    pub name: &'a str,
    /// Node extras, as a JSON value.
    pub extras: &'a serde_json::Value,
    /// Base colour overrides: `(material index, rgba)`.
    pub colours: &'a [(usize, [f32; 4])],
    /// The skin, morph targets and clips, if the founders carry them.
    pub rig: Option<&'a RigContent<'a>>,
}

/// Exact component-wise bounds of `positions`, as one sequential pass of
/// `min`/`max` gives them. Four independent chains hide the latency of
/// `min`/`max`; a non-zero, non-NaN extreme does not depend on the order, and
/// otherwise (where the sign of a zero could) the sequential pass decides.
pub(crate) fn bounds(positions: &[Vec3]) -> (Vec3, Vec3) {
    let sequential = || {
        let (mut lo, mut hi) = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
        for v in positions {
            lo = lo.min(*v);
            hi = hi.max(*v);
        }
        (lo, hi)
    };
    let mut lo = [Vec3::splat(f32::INFINITY); 4];
    let mut hi = [Vec3::splat(f32::NEG_INFINITY); 4];
    let chunks = positions.chunks_exact(4);
    let rest = chunks.remainder();
    for c in chunks {
        for k in 0..4 {
            lo[k] = lo[k].min(c[k]);
            hi[k] = hi[k].max(c[k]);
        }
    }
    let (mut l, mut h) = (
        lo[0].min(lo[1]).min(lo[2].min(lo[3])),
        hi[0].max(hi[1]).max(hi[2].max(hi[3])),
    );
    for v in rest {
        l = l.min(*v);
        h = h.max(*v);
    }
    let ambiguous = |b: Vec3| b.to_array().iter().any(|c| *c == 0.0 || c.is_nan());
    if ambiguous(l) || ambiguous(h) {
        return sequential();
    }
    (l, h)
}

/// Encodes one individual as a GLB into `out` (cleared first).
pub fn write(content: &GlbContent<'_>, out: &mut Vec<u8>) {
    let topology = content.topology;
    let prepared = content.rig.map(|rig| rigged::prepare(topology, rig));
    let mut root = builder::root();
    let mut bin = Bin::default();
    let mut primitives = Vec::new();
    for p in &topology.primitives {
        let range = p.vertices.clone();
        let positions = &content.positions[range.clone()];
        let (lo, hi) = bounds(positions);
        let bounds = (
            serde_json::json!(lo.to_array()),
            serde_json::json!(hi.to_array()),
        );
        let pos = data(
            &mut bin,
            &mut root,
            ViewData::Vec3s(positions),
            Some(ARRAY),
            Some(bounds),
        );
        let nor = data(
            &mut bin,
            &mut root,
            ViewData::Vec3s(&content.normals[range.clone()]),
            Some(ARRAY),
            None,
        );
        let mut attributes = std::collections::BTreeMap::new();
        attributes.insert(Valid(json::mesh::Semantic::Positions), pos);
        attributes.insert(Valid(json::mesh::Semantic::Normals), nor);
        if let Some(uvs) = &p.uvs {
            let tex = data(&mut bin, &mut root, ViewData::Vec2s(uvs), Some(ARRAY), None);
            attributes.insert(Valid(json::mesh::Semantic::TexCoords(0)), tex);
        }
        let mut targets = None;
        if let (Some(rig), Some(prepared)) = (content.rig, &prepared) {
            rigged::skin_attributes(&mut bin, &mut root, rig, range.clone(), &mut attributes);
            let count = range.len();
            targets = rigged::targets(&mut bin, &mut root, rig, prepared, primitives.len(), count);
        }
        let indices = if positions.len() <= usize::from(u16::MAX) {
            ViewData::U16s(&p.indices)
        } else {
            ViewData::U32s(&p.indices)
        };
        let indices = data(
            &mut bin,
            &mut root,
            indices,
            Some(json::buffer::Target::ElementArrayBuffer),
            None,
        );
        primitives.push(json::mesh::Primitive {
            attributes,
            extensions: None,
            extras: Default::default(),
            indices: Some(indices),
            material: p.material.map(|m| json::Index::new(m as u32)),
            mode: Valid(json::mesh::Mode::Triangles),
            targets,
        });
    }

    root.materials = topology.materials.iter().map(untextured).collect();
    for &(m, rgba) in content.colours {
        if let Some(material) = root.materials.get_mut(m) {
            material.pbr_metallic_roughness.base_color_factor =
                json::material::PbrBaseColorFactor(rgba);
        }
    }
    let (mesh_extras, weights) = content.rig.map(rigged::mesh_fields).unwrap_or_default();
    let mesh = root.push(json::Mesh {
        extensions: None,
        extras: mesh_extras,
        name: Some(content.name.to_string()),
        primitives,
        weights,
    });
    let extras = serde_json::value::to_raw_value(content.extras).ok();
    let node = root.push(json::Node {
        mesh: Some(mesh),
        name: Some(content.name.to_string()),
        extras,
        ..Default::default()
    });
    let mut nodes = vec![node];
    if let (Some(rig), Some(prepared)) = (content.rig, &prepared) {
        let (skin, roots, first_joint) = rigged::skeleton(&mut bin, &mut root, rig, prepared);
        root.nodes[node.value()].skin = skin;
        nodes.extend(roots);
        rigged::clips(&mut bin, &mut root, rig, node, first_joint);
    }
    let scene = root.push(json::Scene {
        extensions: None,
        extras: Default::default(),
        name: None,
        nodes,
    });
    root.scene = Some(scene);
    let json_bytes = bin.finish(&mut root);
    bin.write(&json_bytes, out);
}

/// A founder's material without textures (kindred writes no images) and
/// without extensions that would refer to them.
pub(crate) fn untextured(m: &json::Material) -> json::Material {
    let mut m = m.clone();
    m.pbr_metallic_roughness.base_color_texture = None;
    m.pbr_metallic_roughness.metallic_roughness_texture = None;
    m.pbr_metallic_roughness.extensions = None;
    m.normal_texture = None;
    m.occlusion_texture = None;
    m.emissive_texture = None;
    m.extensions = None;
    m
}
