//! Warnings about zones and founders that would break the surface, found
//! while the expression model is built and printed by `kindred check`.
//!
//! Each names the file and field it is about and what to do:
//!
//! - a landmark sphere holding too few vertices for its radius (the sign of
//!   a radius in other units than the meshes', which gives one-vertex
//!   spikes);
//! - a landmark `position` that snaps farther than a quarter of its radius
//!   from the point given (a position in another frame or unit);
//! - founders whose surroundings of a zone sit farther from the average's
//!   than the zone's radius (what kindred does about it: the feature is
//!   taken in the frame of its surroundings, the placement goes to the
//!   `rest` gene);
//! - in `landmark` expression, founders whose features at a landmark differ
//!   by much of its radius, which the paper's linear falloff turns into
//!   stretched faces.

use glam::Vec3;

use super::regions::Landmark;
use crate::error::Problem;
use crate::lineage::{LandmarkAt, LandmarkDef, Lineage};

/// Fewer vertices than this in a landmark's sphere is suspicious.
pub const MIN_SPHERE_VERTICES: usize = 8;
/// A position may snap this share of its radius away before a warning.
pub const MAX_SNAP_SHARE: f32 = 0.25;
/// In `landmark` expression, founders' features at a landmark may differ by
/// this share of its radius before a warning: the falloff stretches the
/// surface by about the share, and past 1 it can fold it over itself.
pub const MAX_LANDMARK_SHIFT_SHARE: f32 = 1.0;

/// A length in the meshes' units (metres, for glTF), for messages.
fn cm(length: f32) -> String {
    format!("{length:.3}")
}

/// Warnings about one resolved landmark: too few vertices in its sphere, or
/// a position that snapped far from where it was given.
pub fn landmark(
    def: &LandmarkDef,
    landmark: &Landmark,
    sphere_vertices: usize,
    reference: &[Vec3],
    field: &str,
) -> Vec<Problem> {
    let mut out = Vec::new();
    let at = reference[landmark.vertex as usize];
    if sphere_vertices < MIN_SPHERE_VERTICES {
        out.push(Problem::new(
            def.declared_at.clone(),
            field,
            format!(
                "its sphere of radius {} holds only {sphere_vertices} vertices of the founders' mesh, which gives spikes; \
                 the radius is in the meshes' own units (metres for glTF): check that the radius and the meshes use the same unit",
                def.radius
            ),
        ));
    }
    if let LandmarkAt::Position(p) = def.at {
        let given = Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32);
        let off = given.distance(at);
        if off > MAX_SNAP_SHARE * landmark.radius {
            out.push(Problem::new(
                def.declared_at.clone(),
                field,
                format!(
                    "the position snaps to vertex {} at ({:.4}, {:.4}, {:.4}), {off:.4} away: more than a quarter of the radius {}; \
                     positions are in the founder GLBs' own frame (glTF: Y up, metres): check the frame and units, or give `vertex = {}`",
                    landmark.vertex, at.x, at.y, at.z, def.radius, landmark.vertex
                ),
            ));
        }
    }
    out
}

/// The worst placement of one founder: how far its surroundings of a zone
/// sit from the average's, against that zone's radius.
#[derive(Clone, Copy, Debug, Default)]
pub struct Placement {
    /// Distance between the zone's centre on the average and on the founder.
    pub offset: f32,
    /// The zone's radius about its centre.
    pub radius: f32,
    /// The zone's gene.
    pub gene: usize,
}

/// A warning for each founder whose placement at some zone is larger than
/// the zone: harmless (that is what the frames are for), but worth knowing.
pub fn placements(lineage: &Lineage, worst: &[Placement], has_rest: bool) -> Vec<Problem> {
    worst
        .iter()
        .enumerate()
        .filter(|(_, w)| w.offset > w.radius && w.radius > 0.0)
        .filter_map(|(f, w)| {
            let file = lineage.meshes.get(f)?.as_ref()?;
            let id = &lineage.pedigree.persons[f].id;
            let gene = &lineage.genome.genes[w.gene].name;
            let what = if has_rest {
                "kindred takes each gene's feature in the frame of its zone's surroundings and leaves where the head sits to the `rest` gene, so the features still fit together"
            } else {
                "kindred takes each gene's feature in the frame of its zone's surroundings, but no gene has `rest = true`, so where this founder's head sits is not inherited: add one (e.g. `[region.body_shape] rest = true`)"
            };
            Some(file.problem(
                format!("founder \"{id}\".mesh"),
                format!(
                    "{}: around the {gene} zone this founder sits {} from the average, more than the zone's radius ({}): {what}",
                    file.path.display(),
                    cm(w.offset),
                    cm(w.radius)
                ),
            ))
        })
        .collect()
}

/// In `landmark` expression: a warning when two founders' features at a
/// landmark differ by more than [`MAX_LANDMARK_SHIFT_SHARE`] of its radius
/// (`features` and `ids` per distinct founder mesh and sex).
pub fn landmark_shift(
    ids: &[&str],
    def: &LandmarkDef,
    radius: f32,
    features: &[Vec3],
    field: &str,
) -> Option<Problem> {
    let mut worst = (0f32, 0, 0);
    for (a, fa) in features.iter().enumerate() {
        for (b, fb) in features.iter().enumerate().skip(a + 1) {
            let d = fa.distance(*fb);
            if d > worst.0 {
                worst = (d, a, b);
            }
        }
    }
    let (d, a, b) = worst;
    (d > MAX_LANDMARK_SHIFT_SHARE * radius).then(|| {
        let id = |f: usize| ids[f];
        Problem::new(
            def.declared_at.clone(),
            field,
            format!(
                "founders \"{}\" and \"{}\" differ by {} here, {:.0}% of the radius {}: in `landmark` expression the linear falloff stretches the surface around this point by about that share and can fold it over itself; \
                 use `expression = \"region\"` (the default), or a larger radius",
                id(a),
                id(b),
                cm(d),
                100.0 * d / radius,
                def.radius
            ),
        )
    })
}
