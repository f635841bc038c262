//! The expression model's side of the rig ([`crate::mesh::rig`]): the rig
//! model built from the founders' meshes with the model's variants and zone
//! frames, and a child's rig from its phenotype (the same body and zone
//! mixes as its surface).

use glam::Vec3;

use super::{LocalZone, Mix, Model};
use crate::genetics::expression::ShapeExpression;
use crate::genetics::{AlleleTable, GeneIndex};
use crate::mesh::MeshFile;
use crate::mesh::glb::{RigContent, SkinContent};
use crate::mesh::rig::inherit::ZoneFrames;
use crate::mesh::rig::{RigModel, RigPose};

/// The rig model of the founders' distinct `meshes`, `variants` their
/// `(mesh, sex slot)`, over the model's local zones.
pub(super) fn build(
    meshes: &[MeshFile],
    variants: &[(usize, usize)],
    zones: &[LocalZone],
) -> Option<RigModel> {
    let rigs: Vec<_> = meshes.iter().map(|m| &m.rig).collect();
    let positions: Vec<&[Vec3]> = meshes.iter().map(|m| m.positions.as_slice()).collect();
    let variant_mesh: Vec<usize> = variants.iter().map(|&(m, _)| m).collect();
    let frames: Vec<ZoneFrames<'_>> = zones
        .iter()
        .map(|z| ZoneFrames {
            weights: &z.zone.weights,
            linear: z.placements.iter().map(|p| p.linear).collect(),
        })
        .collect();
    RigModel::build(&rigs, &positions, &variant_mesh, &frames)
}

impl Model {
    /// The founders' rig model, if they carry a skeleton, blendshapes or
    /// clips.
    pub fn rig(&self) -> Option<&RigModel> {
        self.rig.as_ref()
    }

    /// What the GLB writer takes of a pose made by [`Model::founder_rig`] or
    /// [`Model::express_rig`] (`None` when the founders carry no rig).
    pub fn rig_content<'a>(&'a self, pose: &'a RigPose) -> Option<RigContent<'a>> {
        let rig = self.rig.as_ref()?;
        let skin = rig
            .joints()
            .zip(rig.influences(pose.influences))
            .map(|(joints, influences)| SkinContent {
                joints,
                bind: &pose.bind,
                influences,
            });
        Some(RigContent {
            skin,
            target_names: rig.target_names(),
            targets: rig
                .supports()
                .zip(&pose.targets)
                .map(|(s, v)| (s, v.as_slice()))
                .collect(),
            clips: &pose.clips,
        })
    }

    /// A founder's own rig into `out` (false when the founders carry none).
    pub fn founder_rig(&self, founder: usize, out: &mut RigPose) -> bool {
        let Some(rig) = &self.rig else {
            return false;
        };
        rig.founder(self.variant[founder] as usize, out);
        true
    }

    /// A child's rig into `out` from its shape genes and its expressed
    /// `positions` (false when the founders carry none): the body founders'
    /// mix (without a `rest` gene, every expressed shape allele's) and each
    /// zone's mix, as [`Model::express`] uses them.
    pub fn express_rig(
        &self,
        shapes: &[(GeneIndex, ShapeExpression)],
        alleles: &AlleleTable,
        positions: &[Vec3],
        out: &mut RigPose,
    ) -> bool {
        let Some(rig) = &self.rig else {
            return false;
        };
        let mut body = self
            .global
            .map(|g| self.mix(shapes, alleles, g))
            .unwrap_or_default();
        if body.is_empty() {
            body = everyone(shapes.iter().map(|(g, _)| self.mix(shapes, alleles, *g)));
        }
        if body.is_empty() {
            body.push((0, 1.0));
        }
        let zones: Vec<Mix> = self
            .zones
            .iter()
            .map(|z| self.mix(shapes, alleles, z.zone.gene))
            .collect();
        rig.express(&body, &zones, positions, out);
        true
    }
}

/// Every variant of several mixes, each mix counted once, weights summing
/// to 1, in order of first appearance.
fn everyone(mixes: impl Iterator<Item = Mix>) -> Mix {
    let mut total: Mix = Vec::new();
    let mut count = 0f32;
    for mix in mixes.filter(|m| !m.is_empty()) {
        count += 1.0;
        for (v, w) in mix {
            match total.iter_mut().find(|(u, _)| *u == v) {
                Some(t) => t.1 += w,
                None => total.push((v, w)),
            }
        }
    }
    for t in &mut total {
        t.1 /= count;
    }
    total
}
