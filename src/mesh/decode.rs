//! Decoding a founder GLB's mesh within bounds, and naming what kindred
//! drops from it.
//!
//! The file-size limit alone does not bound memory: primitives may share
//! accessors, so a 12 MB file of 256 primitives sharing one `u8` index
//! accessor would decode to gigabytes. The decoded size is therefore
//! estimated from the accessor counts (what each primitive will hold, shared
//! or not) and refused over [`MAX_DECODED_BYTES`] before anything is
//! allocated; each accessor is then decoded once and copied for the
//! primitives that share it.
//!
//! Vertex data kindred cannot use is refused: a primitive without vertices
//! (it would write accessors of count 0 with `null` bounds) and coordinates
//! beyond [`MAX_COORDINATE`] (sums of such positions overflow the averages
//! into NaN vertices). What kindred reads but does not carry into the
//! individuals (a transform on the mesh's node) is listed by `dropped` for
//! `check` and `run` to warn about; skins, morph targets and clips are read
//! by [`super::rig::read`].

use std::collections::BTreeMap;

use glam::Vec3;

use super::Primitive;
use super::glb::{GlbError, MAX_VERTICES};

/// The most bytes the decoded vertex data of one mesh may take (positions,
/// normals, UVs and indices over all primitives, shared accessors counted
/// once per primitive that uses them, as they are held).
pub const MAX_DECODED_BYTES: u64 = 256 * 1024 * 1024;
/// The largest absolute vertex coordinate (in the GLB's units).
pub const MAX_COORDINATE: f32 = 1.0e6;

/// The decoded vertex data of a mesh.
pub(super) struct Decoded {
    pub primitives: Vec<Primitive>,
    pub positions: Vec<Vec3>,
    pub normals: Option<Vec<Vec3>>,
}

fn invalid(message: String) -> GlbError {
    GlbError::Invalid(message)
}

/// What decoding `mesh` will hold, in bytes, from its accessor counts.
fn decoded_bytes(mesh: &gltf::Mesh<'_>) -> u64 {
    let count = |a: Option<gltf::Accessor<'_>>| a.map_or(0, |a| a.count() as u64);
    mesh.primitives()
        .map(|p| {
            let vertices = count(p.get(&gltf::Semantic::Positions));
            let normals = count(p.get(&gltf::Semantic::Normals));
            let uvs = count(p.get(&gltf::Semantic::TexCoords(0)));
            let indices = p.indices().map_or(vertices, |a| a.count() as u64);
            // Skin influences (two sets at most) and morph targets, as read.
            let skin = if p.get(&gltf::Semantic::Joints(0)).is_some() {
                vertices * 64
            } else {
                0
            };
            let targets = p.morph_targets().count() as u64 * vertices * 16;
            vertices * 12 + normals * 12 + uvs * 8 + indices * 4 + skin + targets
        })
        .sum()
}

/// Decodes every primitive of `mesh` from `blob` (accessors already checked
/// to lie within it).
pub(super) fn decode(mesh: &gltf::Mesh<'_>, blob: &[u8]) -> Result<Decoded, GlbError> {
    let total: usize = mesh
        .primitives()
        .map(|p| p.get(&gltf::Semantic::Positions).map_or(0, |a| a.count()))
        .sum();
    if total > MAX_VERTICES {
        return Err(invalid(format!(
            "it has {total} vertices, over the limit of {MAX_VERTICES}"
        )));
    }
    let bytes = decoded_bytes(mesh);
    if bytes > MAX_DECODED_BYTES {
        return Err(invalid(format!(
            "decoding it would take {} MiB (its {} primitives hold {} MiB of vertex data and indices, shared accessors counted for each primitive), over the {} MiB limit for one mesh; export the mesh without duplicated primitives",
            bytes >> 20,
            mesh.primitives().count(),
            bytes >> 20,
            MAX_DECODED_BYTES >> 20
        )));
    }

    // Each accessor decoded once: where its positions (and normals) went,
    // and its UVs and indices.
    let mut position_at: BTreeMap<usize, std::ops::Range<usize>> = BTreeMap::new();
    let mut uvs_of: BTreeMap<usize, Vec<[f32; 2]>> = BTreeMap::new();
    let mut indices_of: BTreeMap<usize, Vec<u32>> = BTreeMap::new();

    let mut primitives = Vec::new();
    let mut positions: Vec<Vec3> = Vec::with_capacity(total);
    let mut normals: Vec<Vec3> = Vec::with_capacity(total);
    let mut all_normals = true;
    for (i, p) in mesh.primitives().enumerate() {
        if p.mode() != gltf::mesh::Mode::Triangles {
            return Err(invalid(format!(
                "primitive {i} is {:?}, not triangles",
                p.mode()
            )));
        }
        let reader = p.reader(|b| (b.index() == 0).then_some(blob));
        let start = positions.len();
        let key = p.get(&gltf::Semantic::Positions).map(|a| a.index());
        match key.and_then(|k| position_at.get(&k)).cloned() {
            Some(range) => positions.extend_from_within(range),
            None => {
                let pos = reader
                    .read_positions()
                    .ok_or_else(|| invalid(format!("primitive {i} has no readable POSITION")))?;
                positions.extend(pos.map(Vec3::from));
                if let Some(k) = key {
                    position_at.insert(k, start..positions.len());
                }
            }
        }
        let count = positions.len() - start;
        if count == 0 {
            return Err(invalid(format!(
                "primitive {i} has no vertices; export the object with its geometry (and without empty material slots)"
            )));
        }
        match reader.read_normals() {
            Some(n) if all_normals => {
                let before = normals.len();
                normals.extend(n.map(Vec3::from));
                if normals.len() - before != count {
                    return Err(invalid(format!(
                        "primitive {i} has a NORMAL count that differs from POSITION"
                    )));
                }
            }
            _ => all_normals = false,
        }
        let uvs = match p.get(&gltf::Semantic::TexCoords(0)).map(|a| a.index()) {
            Some(k) if uvs_of.contains_key(&k) => uvs_of.get(&k).cloned(),
            k => {
                let uvs: Option<Vec<[f32; 2]>> =
                    reader.read_tex_coords(0).map(|t| t.into_f32().collect());
                if let (Some(k), Some(u)) = (k, &uvs) {
                    uvs_of.insert(k, u.clone());
                }
                uvs
            }
        };
        if uvs.as_ref().is_some_and(|u| u.len() != count) {
            return Err(invalid(format!(
                "primitive {i} has a TEXCOORD_0 count that differs from POSITION"
            )));
        }
        let indices: Vec<u32> = match p.indices().map(|a| a.index()) {
            Some(k) if indices_of.contains_key(&k) => indices_of[&k].clone(),
            Some(k) => {
                let ix: Vec<u32> = reader
                    .read_indices()
                    .map(|ix| ix.into_u32().collect())
                    .unwrap_or_default();
                indices_of.insert(k, ix.clone());
                ix
            }
            None => (0..count as u32).collect(),
        };
        if let Some(bad) = indices.iter().find(|&&x| x as usize >= count) {
            return Err(invalid(format!(
                "primitive {i} has index {bad} beyond its {count} vertices"
            )));
        }
        if !indices.len().is_multiple_of(3) {
            return Err(invalid(format!(
                "primitive {i} has {} indices, not a multiple of 3",
                indices.len()
            )));
        }
        if positions[start..].iter().any(|v| !v.is_finite()) {
            return Err(invalid(format!(
                "primitive {i} has non-finite vertex positions"
            )));
        }
        if let Some(v) = positions[start..]
            .iter()
            .find(|v| v.abs().max_element() > MAX_COORDINATE)
        {
            return Err(invalid(format!(
                "primitive {i} has a vertex at {:?}, beyond ±{MAX_COORDINATE:e} (averages of such positions overflow); apply a sensible scale in Blender before exporting",
                v.to_array()
            )));
        }
        primitives.push(Primitive {
            vertices: start..positions.len(),
            indices,
            uvs,
            material: p.material().index(),
        });
    }
    let normals = (all_normals && normals.iter().all(|n| n.is_finite())).then_some(normals);
    Ok(Decoded {
        primitives,
        positions,
        normals,
    })
}

/// What the file holds that kindred reads past and does not write into the
/// individuals, one sentence each (for warnings): a transform on the mesh's
/// node or its ancestors (joint nodes carry the skeleton's rest pose and are
/// read as such).
pub(super) fn dropped(document: &gltf::Document, mesh: &gltf::Mesh<'_>) -> Vec<String> {
    let mut out = Vec::new();
    let mut parent = std::collections::BTreeMap::new();
    for n in document.nodes() {
        for c in n.children() {
            parent.insert(c.index(), n.index());
        }
    }
    let holder = document
        .nodes()
        .find(|n| n.mesh().is_some_and(|m| m.index() == mesh.index()));
    let mut chain = Vec::new();
    let mut at = holder.map(|n| n.index());
    while let Some(i) = at {
        if chain.contains(&i) || chain.len() > document.nodes().len() {
            break;
        }
        chain.push(i);
        at = parent.get(&i).copied();
    }
    let nodes: Vec<gltf::Node<'_>> = document.nodes().collect();
    let transformed = chain.iter().map(|&i| &nodes[i]).find(|n| {
        let (t, r, s) = n.transform().decomposed();
        t != [0.0; 3] || r != [0.0, 0.0, 0.0, 1.0] || s != [1.0; 3]
    });
    if let Some(node) = transformed {
        let (t, r, s) = node.transform().decomposed();
        out.push(format!(
            "node {} has a transform (translation {t:?}, rotation {r:?}, scale {s:?}) that kindred does not apply: vertices are read in the mesh's own coordinates; apply the transform in Blender (Object > Apply > All Transforms) before exporting",
            node.name().map_or_else(|| node.index().to_string(), |n| format!("'{}'", crate::paths::shown(n)))
        ));
    }
    out
}
