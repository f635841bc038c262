//! What a founder carries beyond its surface, and how a child inherits it:
//! a skeleton with skin weights, morph targets (facial blendshapes such as
//! the 52 ARKit face units) and animation clips (SPEC §3a).
//!
//! - [`read`]: a founder GLB's skin, targets and clips, checked and bounded;
//! - [`compare`]: the founders' rigs against each other (one skeleton, one
//!   set of target names), every difference named;
//! - [`fit`]: the joint regressor, each joint a fixed sparse linear function
//!   of the vertices that reproduces every founder's joint;
//! - [`pose`]: a clip sampled and the mesh skinned, as engines pose it (for
//!   measuring posed surfaces);
//! - [`inherit`]: the lineage's [`RigModel`], which gives any child its
//!   skeleton fitted to its own body, its body founder's skin weights, its
//!   blendshapes mixed like local features, and the clips retargeted to its
//!   rest pose.
//!
//! A rig is pure data: positions are in the mesh's own coordinates, joints
//! at their bind pose (the inverse of their inverse bind matrices), so a
//! child is written with its mesh node at the scene root, untransformed,
//! and its rest pose equal to its bind pose.

pub mod compare;
pub mod fit;
pub mod inherit;
pub mod pose;
pub mod read;

use glam::{Mat4, Quat, Vec3};

pub use crate::mesh::model::morph::Delta;
pub use inherit::{RigModel, RigPose};

/// The most joints a skin may have (JOINTS_n are written as `u8` up to 255,
/// `u16` beyond; no real rig comes close to this limit).
pub const MAX_JOINTS: usize = 1024;
/// The most morph targets a mesh may have.
pub const MAX_TARGETS: usize = 512;
/// The most animation clips kindred carries from a founder.
pub const MAX_CLIPS: usize = 256;
/// How far a vertex's weights may sum from 1 before the founder is refused
/// (exporters write 8-bit or 16-bit normalised weights whose sums are off by
/// a few thousandths; kindred writes them renormalised as floats).
pub const WEIGHT_SUM_TOLERANCE: f32 = 0.01;

/// One joint of a skeleton.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Joint {
    /// The joint node's name (unique in the skeleton).
    pub name: String,
    /// Its parent joint (an index into the skeleton), `None` for a root.
    pub parent: Option<u16>,
}

/// One set of up to four joint influences per vertex (`JOINTS_n`/`WEIGHTS_n`).
#[derive(Clone, Debug, PartialEq)]
pub struct InfluenceSet {
    /// Per vertex: joint indices.
    pub joints: Vec<[u16; 4]>,
    /// Per vertex: the matching weights.
    pub weights: Vec<[f32; 4]>,
}

/// Per vertex (concatenated over primitives), the joints that move it: one
/// set of four, or two (at most eight influences), weights summing to 1
/// over a vertex's sets.
#[derive(Clone, Debug, PartialEq)]
pub struct Influences {
    /// The sets, `JOINTS_0`/`WEIGHTS_0` first.
    pub sets: Vec<InfluenceSet>,
}

impl Influences {
    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.sets.first().map_or(0, |s| s.joints.len())
    }

    /// Each `(joint, weight)` of vertex `v` with a weight above zero.
    pub fn of(&self, v: usize) -> impl Iterator<Item = (u16, f32)> + '_ {
        self.sets
            .iter()
            .flat_map(move |s| {
                s.joints[v]
                    .iter()
                    .copied()
                    .zip(s.weights[v].iter().copied())
            })
            .filter(|&(_, w)| w > 0.0)
    }
}

/// A founder's skin: its skeleton, where each joint sat when the mesh was
/// bound, and the per-vertex influences.
#[derive(Clone, Debug, PartialEq)]
pub struct Skin {
    /// The joints, in the skin's order.
    pub joints: Vec<Joint>,
    /// Per joint: its bind-pose matrix in the mesh's coordinates (the
    /// inverse of its inverse bind matrix).
    pub bind: Vec<Mat4>,
    /// Per vertex (concatenated over primitives): the joints that move it.
    pub influences: Influences,
}

/// One morph target of a founder: a name and its position deltas (sparse,
/// over the concatenated vertices).
#[derive(Clone, Debug, PartialEq)]
pub struct Target {
    /// The target's name (`mesh.extras.targetNames`).
    pub name: String,
    /// Position deltas, sparse.
    pub delta: Delta,
}

/// What an animation channel moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Animated {
    /// A joint's translation.
    Translation(u16),
    /// A joint's rotation.
    Rotation(u16),
    /// A joint's scale.
    Scale(u16),
    /// The mesh's morph target weights.
    Weights,
}

/// How a channel interpolates between keys (glTF's three modes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolation {
    /// Linear (slerp for rotations).
    Linear,
    /// Step.
    Step,
    /// Cubic spline: each key has an in-tangent, a value and an out-tangent.
    CubicSpline,
}

/// One animation channel with its sampler's keys.
#[derive(Clone, Debug, PartialEq)]
pub struct Channel {
    /// What it moves.
    pub target: Animated,
    /// How it interpolates.
    pub interpolation: Interpolation,
    /// Key times in seconds, non-decreasing.
    pub times: Vec<f32>,
    /// Key values, flat: per key (times three for cubic splines) 3 floats for
    /// translations and scales, 4 for rotations (x, y, z, w), one per target
    /// for weights.
    pub values: Vec<f32>,
}

/// An animation clip on the founders' joints (and morph weights).
#[derive(Clone, Debug, PartialEq)]
pub struct Clip {
    /// The clip's name.
    pub name: String,
    /// Its channels, in file order.
    pub channels: Vec<Channel>,
}

/// Everything a founder carries beyond its surface. Empty for a plain mesh.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Rig {
    /// The skin, if the mesh node has one.
    pub skin: Option<Skin>,
    /// The morph targets, in file order.
    pub targets: Vec<Target>,
    /// The animation clips that move the skin's joints or the targets.
    pub clips: Vec<Clip>,
}

impl Rig {
    /// Whether there is anything to carry.
    pub fn is_empty(&self) -> bool {
        self.skin.is_none() && self.targets.is_empty() && self.clips.is_empty()
    }
}

/// A bind matrix as scale, rotation and translation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// Scale.
    pub scale: Vec3,
    /// Rotation.
    pub rotation: Quat,
    /// Translation.
    pub translation: Vec3,
}

impl Transform {
    /// Decomposes `m` (an affine matrix without shear).
    pub fn of(m: &Mat4) -> Self {
        let (scale, rotation, translation) = m.to_scale_rotation_translation();
        Transform {
            scale,
            rotation: rotation.normalize(),
            translation,
        }
    }

    /// The matrix.
    pub fn matrix(&self) -> Mat4 {
        Mat4::from_scale_rotation_translation(self.scale, self.rotation, self.translation)
    }
}

/// Every joint's rest transform relative to its parent (its glTF node's
/// TRS), from the bind matrices in the mesh's coordinates.
pub fn local_transforms(joints: &[Joint], bind: &[Mat4]) -> Vec<Transform> {
    joints
        .iter()
        .zip(bind)
        .map(|(j, b)| match j.parent {
            Some(p) => Transform::of(&(bind[p as usize].inverse() * *b)),
            None => Transform::of(b),
        })
        .collect()
}
