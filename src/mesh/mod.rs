//! The mesh side: founder GLBs in, expressed individuals out.
//!
//! - [`glb`]: reading and writing GLB files;
//! - [`decode`]: bounded decoding of a GLB's mesh, and what kindred drops;
//! - [`diagnostics`]: warnings about zones and founders that would break the surface;
//! - [`frames`]: similarity frames (where a part of a mesh sits);
//! - [`topology`]: the shared-topology check across founders;
//! - [`regions`]: influence zones of the shape genes (landmarks, weight maps);
//! - [`model`]: the expression model (sex averages, allele displacements) and
//!   the expression of one individual's mesh;
//! - [`normals`]: normal recomputation welded across UV seams;
//! - [`quality`]: surface measures of expressed meshes against the founders;
//! - [`rig`]: skeletons, skin weights, blendshapes and clips, and how a
//!   child inherits them.
//!
//! Every founder shares one [`Topology`]; a mesh is then just its positions
//! and normals, concatenated over primitives.

pub mod assets;
pub mod colours;
pub mod decode;
pub mod diagnostics;
pub mod frames;
pub mod glb;
pub mod model;
pub mod normals;
pub mod quality;
pub mod regions;
pub mod rig;
pub mod topology;

use std::ops::Range;

use glam::Vec3;

/// One glTF primitive of the shared topology.
#[derive(Clone, Debug, PartialEq)]
pub struct Primitive {
    /// Its vertices in the concatenation of all primitives.
    pub vertices: Range<usize>,
    /// Triangle indices, local to the primitive.
    pub indices: Vec<u32>,
    /// `TEXCOORD_0`, if any.
    pub uvs: Option<Vec<[f32; 2]>>,
    /// Material index, if any.
    pub material: Option<usize>,
}

/// What all founders share: primitives, indices, UVs and materials.
#[derive(Clone, Debug)]
pub struct Topology {
    /// The primitives, in file order.
    pub primitives: Vec<Primitive>,
    /// The materials, as in the first founder's file.
    pub materials: Vec<gltf_json::Material>,
}

impl Topology {
    /// Total number of vertices over all primitives.
    pub fn vertex_count(&self) -> usize {
        self.primitives.last().map_or(0, |p| p.vertices.end)
    }

    /// Material indices whose name is one of `names`.
    pub fn materials_named(&self, names: &[String]) -> Vec<usize> {
        self.materials
            .iter()
            .enumerate()
            .filter(|(_, m)| m.name.as_ref().is_some_and(|n| names.contains(n)))
            .map(|(i, _)| i)
            .collect()
    }
}

/// One GLB as read: its topology and its vertex data.
#[derive(Clone, Debug)]
pub struct MeshFile {
    /// Primitives, indices, UVs, materials.
    pub topology: Topology,
    /// Positions, concatenated over primitives.
    pub positions: Vec<Vec3>,
    /// Normals, when every primitive has them.
    pub normals: Option<Vec<Vec3>>,
    /// Its skin, morph targets and clips (empty for a plain mesh).
    pub rig: rig::Rig,
    /// What the file holds that kindred drops (node transforms), one
    /// sentence each.
    pub warnings: Vec<String>,
}
