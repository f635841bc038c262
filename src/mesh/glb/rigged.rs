//! The parts of an individual's GLB beyond its surface: the skin (joint
//! nodes with their rest TRS, inverse bind matrices, `JOINTS_n`/`WEIGHTS_n`
//! per primitive), the morph targets (sparse position deltas, named in
//! `mesh.extras.targetNames`) and the animation clips.
//!
//! The skinned mesh node stays at the scene root without a transform (glTF
//! ignores it for skinned meshes); the joints are root nodes of their own,
//! in the mesh's coordinates, at their bind pose.

use std::collections::BTreeMap;
use std::ops::Range;

use glam::{Mat4, Vec3};
use gltf_json as json;
use json::validation::Checked::Valid;

use super::builder::{ARRAY, Bin, ViewData, accessor, data, sparse_delta};
use crate::mesh::Topology;
use crate::mesh::rig::{Animated, Clip, Influences, Interpolation, Joint, local_transforms};

/// A skin as written: the skeleton, each joint's bind matrix, the influences.
pub struct SkinContent<'a> {
    /// The joints (names and parents).
    pub joints: &'a [Joint],
    /// Per joint: its bind matrix in the mesh's coordinates.
    pub bind: &'a [Mat4],
    /// Per vertex: the joints that move it.
    pub influences: &'a Influences,
}

/// What an individual carries beyond its surface, as written.
pub struct RigContent<'a> {
    /// The skin, if the founders have one.
    pub skin: Option<SkinContent<'a>>,
    /// The morph targets' names.
    pub target_names: &'a [String],
    /// Per target: the vertices it moves (increasing, over the concatenated
    /// primitives) and its deltas there.
    pub targets: Vec<(&'a [u32], &'a [Vec3])>,
    /// The clips.
    pub clips: &'a [Clip],
}

/// What the binary chunk borrows that is computed for the file: the
/// targets' indices local to each primitive, and the inverse bind matrices.
pub(super) struct Prepared {
    /// Per target, per primitive: local indices and the range of the
    /// target's entries that fall in the primitive.
    local: Vec<Vec<(Vec<u32>, Range<usize>)>>,
    inverse: Vec<Mat4>,
}

/// Computes what [`Prepared`] holds.
pub(super) fn prepare(topology: &Topology, rig: &RigContent<'_>) -> Prepared {
    let local = rig
        .targets
        .iter()
        .map(|(indices, _)| {
            topology
                .primitives
                .iter()
                .map(|p| {
                    let lo = indices.partition_point(|&i| (i as usize) < p.vertices.start);
                    let hi = indices.partition_point(|&i| (i as usize) < p.vertices.end);
                    let local = indices[lo..hi]
                        .iter()
                        .map(|&i| i - p.vertices.start as u32)
                        .collect();
                    (local, lo..hi)
                })
                .collect()
        })
        .collect();
    let inverse = rig
        .skin
        .as_ref()
        // As affine maps, so the last row stays exactly 0 0 0 1 (a general
        // 4x4 inverse leaves 0.99999988 there, which glTF forbids).
        .map(|s| {
            s.bind
                .iter()
                .map(|b| Mat4::from(glam::Affine3A::from_mat4(*b).inverse()))
                .collect()
        })
        .unwrap_or_default();
    Prepared { local, inverse }
}

/// Adds primitive `p`'s skin attributes (`JOINTS_n`, `WEIGHTS_n`).
pub(super) fn skin_attributes<'a>(
    bin: &mut Bin<'a>,
    root: &mut json::Root,
    rig: &RigContent<'a>,
    range: Range<usize>,
    attributes: &mut BTreeMap<
        json::validation::Checked<json::mesh::Semantic>,
        json::Index<json::Accessor>,
    >,
) {
    let Some(skin) = &rig.skin else {
        return;
    };
    let small = skin.joints.len() <= 256;
    for (s, set) in skin.influences.sets.iter().enumerate() {
        let joints = &set.joints[range.clone()];
        let joints = if small {
            ViewData::Joints8(joints)
        } else {
            ViewData::Joints16(joints)
        };
        let j = data(bin, root, joints, Some(ARRAY), None);
        let w = data(
            bin,
            root,
            ViewData::Vec4s(&set.weights[range.clone()]),
            Some(ARRAY),
            None,
        );
        attributes.insert(Valid(json::mesh::Semantic::Joints(s as u32)), j);
        attributes.insert(Valid(json::mesh::Semantic::Weights(s as u32)), w);
    }
}

/// Primitive `p`'s morph targets (sparse position deltas), if any.
pub(super) fn targets<'a>(
    bin: &mut Bin<'a>,
    root: &mut json::Root,
    rig: &RigContent<'a>,
    prepared: &'a Prepared,
    p: usize,
    count: usize,
) -> Option<Vec<json::mesh::MorphTarget>> {
    if rig.targets.is_empty() {
        return None;
    }
    let mut zeros = None;
    let targets = rig
        .targets
        .iter()
        .zip(&prepared.local)
        .map(|((_, values), local)| {
            let (indices, range) = &local[p];
            let positions = sparse_delta(
                root,
                bin,
                indices,
                &values[range.clone()],
                count,
                true,
                &mut zeros,
            );
            json::mesh::MorphTarget {
                positions: Some(positions),
                normals: None,
                tangents: None,
            }
        })
        .collect();
    Some(targets)
}

/// `mesh.extras` naming the targets, and the mesh's default weights.
pub(super) fn mesh_fields(rig: &RigContent<'_>) -> (json::Extras, Option<Vec<f32>>) {
    if rig.target_names.is_empty() {
        return (Default::default(), None);
    }
    let extras =
        serde_json::value::to_raw_value(&serde_json::json!({ "targetNames": rig.target_names }))
            .ok();
    (extras, Some(vec![0.0; rig.target_names.len()]))
}

/// Adds the joint nodes and the skin (the skinned mesh node is node
/// `mesh_node`, already pushed); returns the scene's root nodes beyond it.
pub(super) fn skeleton<'a>(
    bin: &mut Bin<'a>,
    root: &mut json::Root,
    rig: &RigContent<'a>,
    prepared: &'a Prepared,
) -> (
    Option<json::Index<json::Skin>>,
    Vec<json::Index<json::Node>>,
    u32,
) {
    let Some(skin) = &rig.skin else {
        return (None, Vec::new(), 0);
    };
    let first = root.nodes.len() as u32;
    let local = local_transforms(skin.joints, skin.bind);
    let mut children: Vec<Vec<json::Index<json::Node>>> = vec![Vec::new(); skin.joints.len()];
    let mut roots = Vec::new();
    for (j, joint) in skin.joints.iter().enumerate() {
        let index = json::Index::new(first + j as u32);
        match joint.parent {
            Some(p) => children[p as usize].push(index),
            None => roots.push(index),
        }
    }
    for ((joint, t), children) in skin.joints.iter().zip(&local).zip(children) {
        root.push(json::Node {
            name: Some(joint.name.clone()),
            translation: (t.translation != Vec3::ZERO).then(|| t.translation.to_array()),
            rotation: (t.rotation != glam::Quat::IDENTITY)
                .then(|| json::scene::UnitQuaternion(t.rotation.to_array())),
            scale: (t.scale != Vec3::ONE).then(|| t.scale.to_array()),
            children: (!children.is_empty()).then_some(children),
            ..Default::default()
        });
    }
    // Joints need a common root: several root joints get a plain parent.
    let (scene_roots, skeleton) = if roots.len() == 1 {
        (roots.clone(), Some(roots[0]))
    } else {
        let parent = root.push(json::Node {
            name: Some("skeleton".into()),
            children: Some(roots),
            ..Default::default()
        });
        (vec![parent], Some(parent))
    };
    let ibm = data(bin, root, ViewData::Mat4s(&prepared.inverse), None, None);
    let index = root.push(json::Skin {
        extensions: None,
        extras: Default::default(),
        inverse_bind_matrices: Some(ibm),
        joints: (0..skin.joints.len() as u32)
            .map(|j| json::Index::new(first + j))
            .collect(),
        name: None,
        skeleton,
    });
    (Some(index), scene_roots, first)
}

/// Adds the clips; joint `j` is node `first_joint + j`, the mesh node
/// `mesh_node`.
pub(super) fn clips<'a>(
    bin: &mut Bin<'a>,
    root: &mut json::Root,
    rig: &RigContent<'a>,
    mesh_node: json::Index<json::Node>,
    first_joint: u32,
) {
    use json::accessor::{ComponentType, Type};
    for clip in rig.clips {
        let mut samplers = Vec::new();
        let mut channels = Vec::new();
        // Channels keyed at the same times share one input accessor.
        let mut inputs: Vec<(&[f32], json::Index<json::Accessor>)> = Vec::new();
        for channel in &clip.channels {
            let (node, path, type_) = match channel.target {
                Animated::Translation(j) => (
                    first_joint + u32::from(j),
                    json::animation::Property::Translation,
                    Type::Vec3,
                ),
                Animated::Rotation(j) => (
                    first_joint + u32::from(j),
                    json::animation::Property::Rotation,
                    Type::Vec4,
                ),
                Animated::Scale(j) => (
                    first_joint + u32::from(j),
                    json::animation::Property::Scale,
                    Type::Vec3,
                ),
                Animated::Weights => (
                    mesh_node.value() as u32,
                    json::animation::Property::MorphTargetWeights,
                    Type::Scalar,
                ),
            };
            if rig.skin.is_none() && channel.target != Animated::Weights {
                continue;
            }
            let times: &[f32] = &channel.times;
            let input = match inputs.iter().find(|(t, _)| *t == times) {
                Some(&(_, a)) => a,
                None => {
                    let lo = times.iter().copied().fold(f32::INFINITY, f32::min);
                    let hi = times.iter().copied().fold(f32::NEG_INFINITY, f32::max);
                    let view = bin.view(root, ViewData::F32s(times), None);
                    let a = accessor(
                        root,
                        Some(view),
                        times.len(),
                        ComponentType::F32,
                        Type::Scalar,
                        Some((serde_json::json!([lo]), serde_json::json!([hi]))),
                    );
                    inputs.push((times, a));
                    a
                }
            };
            let width = match type_ {
                Type::Vec3 => 3,
                Type::Vec4 => 4,
                _ => 1,
            };
            let view = bin.view(root, ViewData::F32s(&channel.values), None);
            let output = accessor(
                root,
                Some(view),
                channel.values.len() / width,
                ComponentType::F32,
                type_,
                None,
            );
            let interpolation = match channel.interpolation {
                Interpolation::Linear => json::animation::Interpolation::Linear,
                Interpolation::Step => json::animation::Interpolation::Step,
                Interpolation::CubicSpline => json::animation::Interpolation::CubicSpline,
            };
            samplers.push(json::animation::Sampler {
                extensions: None,
                extras: Default::default(),
                input,
                interpolation: Valid(interpolation),
                output,
            });
            channels.push(json::animation::Channel {
                sampler: json::Index::new(samplers.len() as u32 - 1),
                target: json::animation::Target {
                    extensions: None,
                    extras: Default::default(),
                    node: json::Index::new(node),
                    path: Valid(path),
                },
                extensions: None,
                extras: Default::default(),
            });
        }
        if channels.is_empty() {
            continue;
        }
        root.push(json::Animation {
            extensions: None,
            extras: Default::default(),
            channels,
            name: Some(clip.name.clone()),
            samplers,
        });
    }
}
