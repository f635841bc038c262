//! Influence zones of the shape genes.
//!
//! A zone is a sparse list of `(vertex, weight)`. Landmark zones are unions of
//! spheres with the paper's linear falloff `(R - d) / R` (Figure 10); weight
//! maps give one weight per vertex. Where zones overlap so that weights sum
//! above 1, they are scaled down to sum to 1; the `rest` gene then takes
//! whatever weight is left, so that everything that differs between founders
//! is inherited. A zone's *support* (its weighted surroundings) is where the
//! expression model measures where the zone sits on each founder.

use glam::Vec3;

use crate::error::Problem;
use crate::genetics::GeneIndex;
use crate::lineage::{LandmarkAt, LandmarkDef, RegionDef, RegionSource};

/// Weights below this are dropped from zones.
const MIN_WEIGHT: f32 = 1e-6;

/// One gene's zone.
#[derive(Clone, Debug, PartialEq)]
pub struct Zone {
    /// The shape gene.
    pub gene: GeneIndex,
    /// `(vertex, weight)` with weight in `(0, 1]`, vertices ascending.
    pub weights: Vec<(u32, f32)>,
}

/// A landmark resolved to a vertex of the mesh.
#[derive(Clone, Debug, PartialEq)]
pub struct Landmark {
    /// The vertex it sits on.
    pub vertex: u32,
    /// Influence radius.
    pub radius: f32,
}

/// Resolves a landmark to a vertex: checks an index, snaps a position to the
/// nearest vertex of `mesh`.
pub fn resolve_landmark(
    def: &LandmarkDef,
    mesh: &[Vec3],
    field: &str,
) -> Result<Landmark, Problem> {
    let vertex = match def.at {
        LandmarkAt::Vertex(v) if (v as usize) < mesh.len() => v,
        LandmarkAt::Vertex(v) => {
            return Err(Problem::new(
                def.declared_at.clone(),
                field,
                format!(
                    "vertex {v} is out of range: the founder meshes have {} vertices (0..={})",
                    mesh.len(),
                    mesh.len().saturating_sub(1)
                ),
            ));
        }
        LandmarkAt::Position(p) => {
            let p = Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32);
            nearest(mesh, p).ok_or_else(|| {
                Problem::new(def.declared_at.clone(), field, "the mesh has no vertices")
            })?
        }
    };
    Ok(Landmark {
        vertex,
        radius: def.radius as f32,
    })
}

/// The vertex of `mesh` nearest to `p` (lowest index on ties).
pub fn nearest(mesh: &[Vec3], p: Vec3) -> Option<u32> {
    let mut best: Option<(f32, u32)> = None;
    for (i, v) in mesh.iter().enumerate() {
        let d = v.distance_squared(p);
        if best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, i as u32));
        }
    }
    best.map(|(_, i)| i)
}

/// The sphere of a landmark on `mesh`: every vertex with `d < R` and its
/// falloff `(R - d) / R`.
pub fn sphere(mesh: &[Vec3], landmark: &Landmark) -> Vec<(u32, f32)> {
    let centre = mesh[landmark.vertex as usize];
    let r = landmark.radius;
    mesh.iter()
        .enumerate()
        .filter_map(|(i, v)| {
            let d = v.distance(centre);
            (d < r).then(|| (i as u32, (r - d) / r))
        })
        .filter(|&(_, w)| w > MIN_WEIGHT)
        .collect()
}

/// A weight map read from its JSON file.
pub fn read_weight_map(
    region: &RegionDef,
    vertex_count: usize,
    field: &str,
) -> Result<Vec<(u32, f32)>, Problem> {
    let RegionSource::Weights(file) = &region.source else {
        return Ok(Vec::new());
    };
    let text = crate::input::read_text(&file.path, "the weight map")
        .map_err(|m| file.problem(field, format!("{m} ({})", file.path.display())))?;
    let values: Vec<f64> = serde_json::from_str(&text).map_err(|e| {
        file.problem(
            field,
            format!(
                "{} is not a JSON array of numbers: {e}",
                file.path.display()
            ),
        )
    })?;
    if values.len() != vertex_count {
        return Err(file.problem(
            field,
            format!(
                "{} has {} weights but the meshes have {vertex_count} vertices",
                file.path.display(),
                values.len()
            ),
        ));
    }
    if let Some(i) = values
        .iter()
        .position(|w| !(w.is_finite() && (0.0..=1.0).contains(w)))
    {
        return Err(file.problem(
            field,
            format!("{}: weight {i} is not between 0 and 1", file.path.display()),
        ));
    }
    Ok(values
        .iter()
        .enumerate()
        .filter(|&(_, &w)| w as f32 > MIN_WEIGHT)
        .map(|(i, &w)| (i as u32, w as f32))
        .collect())
}

/// Union of landmark spheres (the largest falloff where spheres overlap).
pub fn landmark_zone(mesh: &[Vec3], landmarks: &[Landmark]) -> Vec<(u32, f32)> {
    let mut dense = vec![0f32; mesh.len()];
    for l in landmarks {
        for (v, w) in sphere(mesh, l) {
            let slot = &mut dense[v as usize];
            *slot = slot.max(w);
        }
    }
    sparse(&dense)
}

fn sparse(dense: &[f32]) -> Vec<(u32, f32)> {
    dense
        .iter()
        .enumerate()
        .filter(|&(_, &w)| w > MIN_WEIGHT)
        .map(|(i, &w)| (i as u32, w))
        .collect()
}

/// Normalises overlapping zones (weights summing above 1 are scaled to 1) and
/// gives the `rest` gene, if any, the remaining weight. Returns the zones and
/// the weight left uncovered at each vertex.
pub fn normalise(
    mut zones: Vec<Zone>,
    rest: Option<GeneIndex>,
    vertex_count: usize,
) -> (Vec<Zone>, Vec<f32>) {
    let mut total = vec![0f32; vertex_count];
    for z in &zones {
        for &(v, w) in &z.weights {
            total[v as usize] += w;
        }
    }
    for z in &mut zones {
        for (v, w) in &mut z.weights {
            let t = total[*v as usize];
            if t > 1.0 {
                *w /= t;
            }
        }
    }
    let left: Vec<f32> = total.iter().map(|&t| (1.0 - t).max(0.0)).collect();
    match rest {
        Some(gene) => {
            zones.push(Zone {
                gene,
                weights: sparse(&left),
            });
            zones.sort_by_key(|z| z.gene);
            (zones, vec![0.0; vertex_count])
        }
        None => (zones, left),
    }
}

/// A zone's surroundings, whose placement is taken out of its features:
/// every vertex within `max(SUPPORT_FACTOR × extent, SUPPORT_SHARE × the
/// mesh's bounding-box diagonal)` of the zone's weighted centre, where
/// `extent` is the zone's own radius about that centre. Large enough that a
/// feature (a nose) barely moves its frame, so the frame is that of the body
/// part it sits on (the head).
pub const SUPPORT_FACTOR: f32 = 2.0;
/// See [`SUPPORT_FACTOR`].
pub const SUPPORT_SHARE: f32 = 0.1;

/// The weighted surroundings of a zone (see [`SUPPORT_FACTOR`]), with the
/// linear falloff `(S − d) / S`, whose placement the expression model takes
/// out of the zone's features. Also returns the zone's weighted centre and its extent about it.
pub fn support(reference: &[Vec3], zone: &Zone, diagonal: f32) -> (Vec<(u32, f32)>, Vec3, f32) {
    let total: f32 = zone.weights.iter().map(|&(_, w)| w).sum();
    if total <= 0.0 {
        return (Vec::new(), Vec3::ZERO, 0.0);
    }
    let centre = zone
        .weights
        .iter()
        .map(|&(v, w)| reference[v as usize] * w)
        .sum::<Vec3>()
        / total;
    let extent = zone
        .weights
        .iter()
        .map(|&(v, _)| reference[v as usize].distance(centre))
        .fold(0f32, f32::max);
    let radius = (SUPPORT_FACTOR * extent).max(SUPPORT_SHARE * diagonal);
    let weights = reference
        .iter()
        .enumerate()
        .filter_map(|(v, p)| {
            let d = p.distance(centre);
            (d < radius).then(|| (v as u32, (radius - d) / radius))
        })
        .collect();
    (weights, centre, extent)
}

pub fn bounding_diagonal(mesh: &[Vec3]) -> f32 {
    let lo = mesh.iter().fold(Vec3::INFINITY, |a, b| a.min(*b));
    let hi = mesh.iter().fold(Vec3::NEG_INFINITY, |a, b| a.max(*b));
    if mesh.is_empty() {
        0.0
    } else {
        (hi - lo).length()
    }
}

/// Share of the founders' variation (distance from the mean, summed over
/// vertices and founders) that falls where no zone has weight.
pub fn uncovered_variation<'a>(
    founders: impl Iterator<Item = &'a [Vec3]>,
    mean: &[Vec3],
    left: &[f32],
) -> f64 {
    let mut total = 0f64;
    let mut uncovered = 0f64;
    for p in founders {
        for (v, (a, m)) in p.iter().zip(mean).enumerate() {
            let d = f64::from(a.distance(*m));
            total += d;
            uncovered += d * f64::from(left[v]);
        }
    }
    if total > 0.0 { uncovered / total } else { 0.0 }
}
