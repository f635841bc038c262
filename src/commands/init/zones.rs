//! Where a starter lineage's shape genes go: one landmark zone per place
//! where the founders differ most.
//!
//! Each founder is first brought onto the mean of the founders of its sex
//! by the similarity that fits it best over the whole mesh
//! ([`frames::fit`]), so that where a founder stands, how tall it is and
//! how it is turned (the `rest` gene's business) do not count as a
//! difference, and neither does what tells the sexes apart (the sex
//! averages' business: a zone there would give a daughter her father's
//! chest). What is left at each vertex is the founders' spread (root mean
//! square distance to their sex's mean). Its
//! average over a ball of the zone radius is the *score* of a zone centred
//! there; zones are picked greedily at the highest score, each one shutting
//! out the vertices near it, until the score falls below
//! [`STOP_SHARE`] of the first one's or [`MAX_ZONES`] are placed.

use glam::Vec3;

use crate::genetics::Sex;
use crate::mesh::diagnostics::MIN_SPHERE_VERTICES;
use crate::mesh::frames;
use crate::mesh::regions::bounding_diagonal;

/// The zone radius, as a share of the mean mesh's bounding-box diagonal.
pub const RADIUS_SHARE: f32 = 0.08;
/// The most zones (shape genes besides `rest`) a starter lineage gets.
pub const MAX_ZONES: usize = 8;
/// A zone is placed only while its score is at least this share of the
/// first (best) zone's.
pub const STOP_SHARE: f32 = 0.25;
/// No zone at all when the best score is below this share of the diagonal:
/// the founders are the same shape (up to placement and size).
pub const SAME_SHAPE_SHARE: f32 = 1e-4;
/// Zone centres are at least this many radii apart.
const SEPARATION: f32 = 1.5;

/// One placed zone.
#[derive(Clone, Debug, PartialEq)]
pub struct Placed {
    /// The landmark vertex (concatenated over primitives).
    pub vertex: u32,
    /// Its position on the founders' mean.
    pub at: Vec3,
    /// The sphere's radius, in the meshes' units.
    pub radius: f32,
    /// The founders' mean spread within the sphere, in the meshes' units.
    pub spread: f32,
}

/// The mean of `meshes` (at least one, all of `n` vertices).
fn mean_of(meshes: &[&[Vec3]], n: usize) -> Vec<Vec3> {
    (0..n)
        .map(|v| meshes.iter().map(|m| m[v]).sum::<Vec3>() / meshes.len() as f32)
        .collect()
}

/// The zones of founders sharing one topology (`meshes`: each distinct
/// founder mesh's positions once, at least one, with its founder's sex),
/// best first.
pub fn place(meshes: &[(&[Vec3], Sex)]) -> (Vec<Placed>, f32) {
    let n = meshes.first().map_or(0, |m| m.0.len());
    let all: Vec<&[Vec3]> = meshes.iter().map(|m| m.0).collect();
    if n == 0 {
        return (Vec::new(), 0.0);
    }
    let mean = mean_of(&all, n);
    let diagonal = bounding_diagonal(&mean);
    if diagonal <= 0.0 {
        return (Vec::new(), 0.0);
    }
    let everywhere: Vec<(u32, f32)> = (0..n as u32).map(|v| (v, 1.0)).collect();
    let mut spread2 = vec![0f32; n];
    for sex in [Sex::Female, Sex::Male] {
        let of_sex: Vec<&[Vec3]> = meshes.iter().filter(|m| m.1 == sex).map(|m| m.0).collect();
        if of_sex.is_empty() {
            continue;
        }
        let reference = mean_of(&of_sex, n);
        for m in of_sex {
            let frame = frames::fit(&reference, m, &everywhere);
            for (v, s) in spread2.iter_mut().enumerate() {
                *s += frame.unapply(m[v]).distance_squared(reference[v]);
            }
        }
    }
    let spread: Vec<f32> = spread2
        .iter()
        .map(|s| (s / meshes.len() as f32).sqrt())
        .collect();
    let radius = RADIUS_SHARE * diagonal;
    let grid = Grid::new(&mean, radius);
    let score: Vec<f32> = (0..n)
        .map(|v| {
            let (mut sum, mut weight) = (0f32, 0f32);
            grid.within(&mean, mean[v], radius, |u, d| {
                let w = (radius - d) / radius;
                sum += w * spread[u];
                weight += w;
            });
            if weight > 0.0 { sum / weight } else { 0.0 }
        })
        .collect();
    let mut open = vec![true; n];
    let mut placed: Vec<Placed> = Vec::new();
    while placed.len() < MAX_ZONES {
        // Highest score, lowest index on ties: deterministic.
        let best = (0..n)
            .filter(|&v| open[v])
            .fold(None, |best: Option<usize>, v| match best {
                Some(b) if score[b] >= score[v] => Some(b),
                _ => Some(v),
            });
        let Some(v) = best else { break };
        let first = placed.first().map_or(score[v], |p| p.spread);
        if score[v] < SAME_SHAPE_SHARE * diagonal || score[v] < STOP_SHARE * first {
            break;
        }
        grid.within(&mean, mean[v], SEPARATION * radius, |u, _| open[u] = false);
        placed.push(Placed {
            vertex: v as u32,
            at: mean[v],
            radius: sphere_radius(&grid, &mean, v, radius),
            spread: score[v],
        });
    }
    (placed, diagonal)
}

/// `radius`, grown when its sphere around `v` would hold fewer than
/// [`MIN_SPHERE_VERTICES`] vertices (a coarse mesh), to just past the
/// distance that holds them.
fn sphere_radius(grid: &Grid, mean: &[Vec3], v: usize, radius: f32) -> f32 {
    let mut inside = 0;
    grid.within(mean, mean[v], radius, |_, _| inside += 1);
    if inside > MIN_SPHERE_VERTICES {
        return radius;
    }
    let mut d: Vec<f32> = mean.iter().map(|p| p.distance(mean[v])).collect();
    d.sort_by(f32::total_cmp);
    let k = (MIN_SPHERE_VERTICES + 1).min(d.len()) - 1;
    // Past the k-th nearest, with room for the falloff to leave weight there.
    (d[k] * 1.25).max(radius)
}

/// A uniform grid over the vertices, cells of the query radius: a ball
/// query looks at the 27 cells around its centre.
struct Grid {
    lo: Vec3,
    cell: f32,
    dims: [usize; 3],
    /// Per cell, its vertices ascending.
    cells: Vec<Vec<u32>>,
}

impl Grid {
    fn new(points: &[Vec3], cell: f32) -> Self {
        let lo = points.iter().fold(Vec3::INFINITY, |a, b| a.min(*b));
        let hi = points.iter().fold(Vec3::NEG_INFINITY, |a, b| a.max(*b));
        let span = ((hi - lo) / cell).floor();
        // At most 64 cells per axis: a long thin mesh stays small in memory.
        let dims = [span.x, span.y, span.z].map(|s| (s as usize + 1).min(64));
        let mut grid = Grid {
            lo,
            cell,
            dims,
            cells: vec![Vec::new(); dims[0] * dims[1] * dims[2]],
        };
        for (i, p) in points.iter().enumerate() {
            let c = grid.coords(*p);
            let k = grid.index(c);
            grid.cells[k].push(i as u32);
        }
        grid
    }

    fn coords(&self, p: Vec3) -> [usize; 3] {
        let q = (p - self.lo) / self.cell;
        [q.x, q.y, q.z]
            .iter()
            .zip(self.dims)
            .map(|(&c, d)| (c.max(0.0) as usize).min(d - 1))
            .collect::<Vec<_>>()
            .try_into()
            .unwrap_or([0, 0, 0])
    }

    fn index(&self, c: [usize; 3]) -> usize {
        (c[0] * self.dims[1] + c[1]) * self.dims[2] + c[2]
    }

    /// Calls `f(vertex, distance)` for every vertex closer than `r` to `p`.
    fn within(&self, points: &[Vec3], p: Vec3, r: f32, mut f: impl FnMut(usize, f32)) {
        let reach = (r / self.cell).ceil() as usize;
        let c = self.coords(p);
        let range = |i: usize| c[i].saturating_sub(reach)..=(c[i] + reach).min(self.dims[i] - 1);
        for x in range(0) {
            for y in range(1) {
                for z in range(2) {
                    for &u in &self.cells[self.index([x, y, z])] {
                        let d = points[u as usize].distance(p);
                        if d < r {
                            f(u as usize, d);
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 21 x 21 grid in the unit square.
    fn square() -> Vec<Vec3> {
        (0..21 * 21)
            .map(|i| Vec3::new((i % 21) as f32 / 20.0, (i / 21) as f32 / 20.0, 0.0))
            .collect()
    }

    #[test]
    fn a_bump_on_one_founder_gets_the_first_zone_at_the_bump() {
        let base = square();
        let mut bumped = base.clone();
        // Vertex 21 * 15 + 5 = (0.25, 0.75): a bump of 0.2 there.
        for p in bumped.iter_mut() {
            let d = p.distance(Vec3::new(0.25, 0.75, 0.0));
            if d < 0.15 {
                p.z += 0.2 * (0.15 - d) / 0.15;
            }
        }
        let (zones, diagonal) = place(&[(&base, Sex::Male), (&bumped, Sex::Male)]);
        assert!((diagonal - 2.01f32.sqrt()).abs() < 1e-4, "{diagonal}");
        assert!(!zones.is_empty());
        assert!(
            zones[0].at.distance(Vec3::new(0.25, 0.75, 0.1)) < 0.08,
            "{:?}",
            zones[0]
        );
        // Zones are spread out.
        for (i, a) in zones.iter().enumerate() {
            for b in &zones[i + 1..] {
                assert!(a.at.distance(b.at) >= SEPARATION * RADIUS_SHARE * diagonal * 0.999);
            }
        }
    }

    #[test]
    fn founders_of_one_shape_moved_and_scaled_get_no_zone() {
        let base = square();
        let moved: Vec<Vec3> = base
            .iter()
            .map(|p| *p * 1.3 + Vec3::new(2.0, -1.0, 0.5))
            .collect();
        let (zones, _) = place(&[(&base, Sex::Female), (&moved, Sex::Female)]);
        assert!(zones.is_empty(), "{zones:?}");
    }

    #[test]
    fn what_tells_the_sexes_apart_gets_no_zone() {
        let base = square();
        let mut female = base.clone();
        female[21 * 10 + 10].z += 0.3;
        // Two men, two women: the women differ from the men, not among themselves.
        let (zones, _) = place(&[
            (&base, Sex::Male),
            (&base, Sex::Male),
            (&female, Sex::Female),
            (&female, Sex::Female),
        ]);
        assert!(zones.is_empty(), "{zones:?}");
    }

    #[test]
    fn a_coarse_mesh_gets_a_sphere_holding_enough_vertices() {
        let coarse: Vec<Vec3> = (0..16)
            .map(|i| Vec3::new((i % 4) as f32, (i / 4) as f32, 0.0))
            .collect();
        let mut other = coarse.clone();
        other[5].z = 1.0;
        let (zones, _) = place(&[(&coarse, Sex::Male), (&other, Sex::Male)]);
        let z = &zones[0];
        let inside = coarse
            .iter()
            .filter(|p| p.distance(z.at) < z.radius)
            .count();
        assert!(inside > MIN_SPHERE_VERTICES, "{inside} in {z:?}");
    }
}
