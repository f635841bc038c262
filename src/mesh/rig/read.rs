//! Reading a founder GLB's rig: the skin of the node that holds the mesh
//! (joints, their parents, inverse bind matrices, `JOINTS_n`/`WEIGHTS_n`),
//! the mesh's morph targets (named by `mesh.extras.targetNames`) and the
//! animation clips on those joints and morph weights.
//!
//! Every accessor read here has been checked against the binary chunk
//! (`glb::read`), so reading cannot run past the file; what the values must
//! satisfy (weights non-negative and summing to 1, joints in range,
//! invertible bind matrices, finite deltas and keys) is checked here, with
//! the joint, target or clip named.

use std::collections::BTreeMap;
use std::ops::Range;

use glam::{Mat4, Vec3};

use super::{
    Animated, Channel, Clip, Delta, Influences, Interpolation, Joint, MAX_CLIPS, MAX_JOINTS,
    MAX_TARGETS, Rig, Skin, Target, WEIGHT_SUM_TOLERANCE,
};
use crate::mesh::glb::GlbError;
use crate::paths::shown;

fn invalid(message: String) -> GlbError {
    GlbError::Invalid(message)
}

/// Reads the rig of `mesh`, whose primitives hold the vertices `ranges`
/// (in the concatenation of all primitives), from a checked document.
pub(crate) fn read(
    document: &gltf::Document,
    mesh: &gltf::Mesh<'_>,
    ranges: &[Range<usize>],
    blob: &[u8],
) -> Result<Rig, GlbError> {
    let node = document
        .nodes()
        .find(|n| n.mesh().is_some_and(|m| m.index() == mesh.index()));
    let skin = match node.as_ref().and_then(|n| n.skin()) {
        Some(skin) => Some(read_skin(document, &skin, mesh, ranges, blob)?),
        None => None,
    };
    let targets = read_targets(mesh, ranges, blob)?;
    let clips = match &node {
        Some(node) => read_clips(document, node, targets.len(), blob)?,
        None => Vec::new(),
    };
    Ok(Rig {
        skin,
        targets,
        clips,
    })
}

/// The name a joint node is known by in messages and across founders.
fn joint_name(node: &gltf::Node<'_>) -> Result<String, GlbError> {
    match node.name() {
        Some(n) if !n.is_empty() => Ok(n.to_string()),
        _ => Err(invalid(format!(
            "joint node {} has no name; kindred matches the founders' joints by name (name every bone in Blender)",
            node.index()
        ))),
    }
}

fn read_skin(
    document: &gltf::Document,
    skin: &gltf::Skin<'_>,
    mesh: &gltf::Mesh<'_>,
    ranges: &[Range<usize>],
    blob: &[u8],
) -> Result<Skin, GlbError> {
    let nodes: Vec<gltf::Node<'_>> = skin.joints().collect();
    if nodes.is_empty() || nodes.len() > MAX_JOINTS {
        return Err(invalid(format!(
            "its skin has {} joints; kindred reads skins of 1 to {MAX_JOINTS} joints",
            nodes.len()
        )));
    }
    // The nearest ancestor of each joint that is a joint too.
    let mut parent_node: BTreeMap<usize, usize> = BTreeMap::new();
    for n in document.nodes() {
        for c in n.children() {
            parent_node.insert(c.index(), n.index());
        }
    }
    let slot: BTreeMap<usize, usize> = nodes
        .iter()
        .enumerate()
        .map(|(j, n)| (n.index(), j))
        .collect();
    if slot.len() != nodes.len() {
        return Err(invalid(
            "its skin lists a joint node twice; re-export the armature".into(),
        ));
    }
    let mut names: BTreeMap<String, usize> = BTreeMap::new();
    let mut joints = Vec::with_capacity(nodes.len());
    for (j, node) in nodes.iter().enumerate() {
        let name = joint_name(node)?;
        if let Some(first) = names.insert(name.clone(), j) {
            return Err(invalid(format!(
                "joints {first} and {j} are both named '{}'; joint names must be unique",
                shown(&name)
            )));
        }
        let mut up = parent_node.get(&node.index()).copied();
        let mut steps = 0;
        let parent = loop {
            match up {
                Some(p) if slot.contains_key(&p) => break Some(slot[&p] as u16),
                Some(p) if steps < document.nodes().len() => {
                    up = parent_node.get(&p).copied();
                    steps += 1;
                }
                _ => break None,
            }
        };
        joints.push(Joint { name, parent });
    }

    let reader = skin.reader(|b| (b.index() == 0).then_some(blob));
    let inverse: Vec<Mat4> = match reader.read_inverse_bind_matrices() {
        Some(m) => m.map(|c| Mat4::from_cols_array_2d(&c)).collect(),
        None => vec![Mat4::IDENTITY; joints.len()],
    };
    if inverse.len() != joints.len() {
        return Err(invalid(format!(
            "its skin has {} joints but {} inverse bind matrices",
            joints.len(),
            inverse.len()
        )));
    }
    let mut bind = Vec::with_capacity(joints.len());
    for (joint, m) in joints.iter().zip(&inverse) {
        let row = m.row(3);
        let affine = (row - glam::Vec4::W).abs().max_element() <= 1e-6;
        let det = m.determinant();
        if !m.is_finite() || !affine || det.abs().is_nan() || det.abs() <= 1e-12 {
            return Err(invalid(format!(
                "joint '{}' has an inverse bind matrix that is {} (last row {:?}, determinant {det:e}); re-export the armature with its bones at rest",
                shown(&joint.name),
                if !m.is_finite() || !affine {
                    "not affine"
                } else {
                    "singular"
                },
                row.to_array()
            )));
        }
        bind.push(Mat4::from(glam::Affine3A::from_mat4(*m).inverse()));
    }
    let influences = read_influences(mesh, ranges, joints.len(), blob)?;
    Ok(Skin {
        joints,
        bind,
        influences,
    })
}

/// One set's joints and weights of one primitive, as read.
type SetData = (Vec<[u16; 4]>, Vec<[f32; 4]>);

fn read_influences(
    mesh: &gltf::Mesh<'_>,
    ranges: &[Range<usize>],
    joint_count: usize,
    blob: &[u8],
) -> Result<Influences, GlbError> {
    let has = |p: &gltf::Primitive<'_>, set: u32| {
        p.get(&gltf::Semantic::Joints(set)).is_some()
            && p.get(&gltf::Semantic::Weights(set)).is_some()
    };
    let sets = if mesh.primitives().all(|p| has(&p, 1)) {
        2
    } else {
        1
    };
    let vertex_count = ranges.last().map_or(0, |r| r.end);
    let mut out = Influences {
        sets: (0..sets)
            .map(|_| super::InfluenceSet {
                joints: Vec::with_capacity(vertex_count),
                weights: Vec::with_capacity(vertex_count),
            })
            .collect(),
    };
    for (i, (p, range)) in mesh.primitives().zip(ranges).enumerate() {
        if !has(&p, 0) {
            return Err(invalid(format!(
                "primitive {i} has no JOINTS_0/WEIGHTS_0 although the mesh has a skin; weight every vertex to the armature (or remove the armature)"
            )));
        }
        let reader = p.reader(|b| (b.index() == 0).then_some(blob));
        let mut per_set: Vec<SetData> = Vec::new();
        for set in 0..sets as u32 {
            let j: Vec<[u16; 4]> = reader
                .read_joints(set)
                .map(|r| r.into_u16().collect())
                .unwrap_or_default();
            let w: Vec<[f32; 4]> = reader
                .read_weights(set)
                .map(|r| r.into_f32().collect())
                .unwrap_or_default();
            if j.len() != range.len() || w.len() != range.len() {
                return Err(invalid(format!(
                    "primitive {i} has JOINTS_{set}/WEIGHTS_{set} counts ({}, {}) that differ from its {} vertices",
                    j.len(),
                    w.len(),
                    range.len()
                )));
            }
            per_set.push((j, w));
        }
        for v in 0..range.len() {
            let mut sum = 0f32;
            for (set, (j, w)) in per_set.iter().enumerate() {
                for k in 0..4 {
                    let weight = w[v][k];
                    if !weight.is_finite() || weight < 0.0 {
                        return Err(invalid(format!(
                            "primitive {i} vertex {v} has the weight {weight} (WEIGHTS_{set}); skin weights must be non-negative numbers"
                        )));
                    }
                    if weight > 0.0 && usize::from(j[v][k]) >= joint_count {
                        return Err(invalid(format!(
                            "primitive {i} vertex {v} names joint {} (JOINTS_{set}) but the skin has {joint_count} joints",
                            j[v][k]
                        )));
                    }
                    sum += weight;
                }
            }
            if (sum - 1.0).abs() > WEIGHT_SUM_TOLERANCE {
                let advice = if sets == 1 {
                    "; normalise the weights in Blender (Weights > Normalize All), and if a vertex has more than 4 influences export them all (JOINTS_1/WEIGHTS_1) or limit them to 4 (Weights > Limit Total)"
                } else {
                    "; normalise the weights in Blender (Weights > Normalize All)"
                };
                return Err(invalid(format!(
                    "primitive {i} vertex {v} has skin weights summing to {sum} instead of 1{advice}"
                )));
            }
            // Canonical: a joint slot of zero weight names joint 0 (as the
            // validator expects of what kindred writes).
            for (set, (j, w)) in out.sets.iter_mut().zip(&per_set) {
                let joints = std::array::from_fn(|k| if w[v][k] > 0.0 { j[v][k] } else { 0 });
                set.joints.push(joints);
                set.weights.push(w[v].map(|x| x / sum));
            }
        }
    }
    // A joint that moves nothing is legal (a root or a helper): it follows
    // its parent (`fit`).
    Ok(out)
}

/// The mesh's `extras.targetNames`, if it lists one string per target.
fn target_names(mesh: &gltf::Mesh<'_>, count: usize) -> Result<Vec<String>, GlbError> {
    let listed: Option<Vec<String>> = mesh.extras().as_ref().and_then(|raw| {
        let value: serde_json::Value = serde_json::from_str(raw.get()).ok()?;
        let names = value.get("targetNames")?.as_array()?;
        names
            .iter()
            .map(|n| n.as_str().map(str::to_string))
            .collect()
    });
    match listed {
        Some(names) if names.len() == count => {
            let mut seen = std::collections::BTreeSet::new();
            if let Some(dup) = names.iter().find(|n| !seen.insert(n.as_str())) {
                return Err(invalid(format!(
                    "its morph target name '{}' is listed twice in mesh.extras.targetNames; shape key names must be unique",
                    shown(dup)
                )));
            }
            Ok(names)
        }
        Some(names) => Err(invalid(format!(
            "its mesh.extras.targetNames lists {} names for {count} morph targets",
            names.len()
        ))),
        None => Ok((0..count).map(|t| format!("target_{t}")).collect()),
    }
}

fn read_targets(
    mesh: &gltf::Mesh<'_>,
    ranges: &[Range<usize>],
    blob: &[u8],
) -> Result<Vec<Target>, GlbError> {
    let counts: Vec<usize> = mesh
        .primitives()
        .map(|p| p.morph_targets().count())
        .collect();
    let count = counts.first().copied().unwrap_or(0);
    if counts.iter().any(|&c| c != count) {
        return Err(invalid(format!(
            "its primitives have different numbers of morph targets ({counts:?}); every primitive needs the same shape keys"
        )));
    }
    if count == 0 {
        return Ok(Vec::new());
    }
    if count > MAX_TARGETS {
        return Err(invalid(format!(
            "it has {count} morph targets, over the limit of {MAX_TARGETS}"
        )));
    }
    let names = target_names(mesh, count)?;
    let mut indices: Vec<Vec<u32>> = vec![Vec::new(); count];
    let mut values: Vec<Vec<Vec3>> = vec![Vec::new(); count];
    for (i, (p, range)) in mesh.primitives().zip(ranges).enumerate() {
        let reader = p.reader(|b| (b.index() == 0).then_some(blob));
        for (t, (positions, _, _)) in reader.read_morph_targets().enumerate() {
            let Some(positions) = positions else {
                continue;
            };
            let mut n = 0;
            for (v, d) in positions.enumerate() {
                n += 1;
                let d = Vec3::from(d);
                if !d.is_finite() {
                    return Err(invalid(format!(
                        "morph target '{}' has a non-finite delta at vertex {v} of primitive {i}; fix or delete the shape key",
                        shown(&names[t])
                    )));
                }
                if d != Vec3::ZERO && v < range.len() {
                    indices[t].push((range.start + v) as u32);
                    values[t].push(d);
                }
            }
            if n != range.len() {
                return Err(invalid(format!(
                    "morph target '{}' of primitive {i} has {n} deltas for {} vertices",
                    shown(&names[t]),
                    range.len()
                )));
            }
        }
    }
    Ok(names
        .into_iter()
        .zip(indices.into_iter().zip(values))
        .map(|(name, (indices, values))| Target {
            name,
            delta: Delta {
                indices: Some(indices),
                values,
            },
        })
        .collect())
}

fn read_clips(
    document: &gltf::Document,
    mesh_node: &gltf::Node<'_>,
    target_count: usize,
    blob: &[u8],
) -> Result<Vec<Clip>, GlbError> {
    let joint_of: BTreeMap<usize, u16> = mesh_node
        .skin()
        .map(|s| {
            s.joints()
                .enumerate()
                .map(|(j, n)| (n.index(), j as u16))
                .collect()
        })
        .unwrap_or_default();
    let mut clips = Vec::new();
    for (a, animation) in document.animations().enumerate() {
        let name = animation
            .name()
            .filter(|n| !n.is_empty())
            .map_or_else(|| format!("clip_{a}"), str::to_string);
        let mut channels = Vec::new();
        for channel in animation.channels() {
            use gltf::animation::Property;
            let node = channel.target().node().index();
            let joint = joint_of.get(&node).copied();
            let target = match (channel.target().property(), joint) {
                (Property::Translation, Some(j)) => Animated::Translation(j),
                (Property::Rotation, Some(j)) => Animated::Rotation(j),
                (Property::Scale, Some(j)) => Animated::Scale(j),
                (Property::MorphTargetWeights, _) if node == mesh_node.index() => Animated::Weights,
                // Channels on other nodes (the armature object, cameras)
                // move nothing kindred writes.
                _ => continue,
            };
            let interpolation = match channel.sampler().interpolation() {
                gltf::animation::Interpolation::Linear => Interpolation::Linear,
                gltf::animation::Interpolation::Step => Interpolation::Step,
                gltf::animation::Interpolation::CubicSpline => Interpolation::CubicSpline,
            };
            let reader = channel.reader(|b| (b.index() == 0).then_some(blob));
            let times: Vec<f32> = reader
                .read_inputs()
                .map(|i| i.collect())
                .unwrap_or_default();
            use gltf::animation::util::ReadOutputs;
            let values: Vec<f32> = match reader.read_outputs() {
                Some(ReadOutputs::Translations(t)) => t.flatten().collect(),
                Some(ReadOutputs::Scales(s)) => s.flatten().collect(),
                Some(ReadOutputs::Rotations(r)) => r.into_f32().flatten().collect(),
                Some(ReadOutputs::MorphTargetWeights(w)) => w.into_f32().collect(),
                None => Vec::new(),
            };
            let width = match target {
                Animated::Translation(_) | Animated::Scale(_) => 3,
                Animated::Rotation(_) => 4,
                Animated::Weights => target_count,
            };
            let per_key = width
                * if interpolation == Interpolation::CubicSpline {
                    3
                } else {
                    1
                };
            let bad = |what: &str| {
                invalid(format!(
                    "animation '{}' has a channel with {what}; re-export the clip (bake it to keyframes in Blender)",
                    shown(&name)
                ))
            };
            if times.is_empty() || per_key == 0 || values.len() != times.len() * per_key {
                return Err(bad(&format!(
                    "{} key times and {} values (expected {} per key)",
                    times.len(),
                    values.len(),
                    per_key
                )));
            }
            if times.iter().chain(&values).any(|x| !x.is_finite()) {
                return Err(bad("non-finite key times or values"));
            }
            if times.windows(2).any(|w| w[1] < w[0]) {
                return Err(bad("key times that go backwards"));
            }
            channels.push(Channel {
                target,
                interpolation,
                times,
                values,
            });
        }
        if !channels.is_empty() {
            clips.push(Clip { name, channels });
        }
    }
    if clips.len() > MAX_CLIPS {
        return Err(invalid(format!(
            "it has {} animation clips, over the limit of {MAX_CLIPS}",
            clips.len()
        )));
    }
    Ok(clips)
}
