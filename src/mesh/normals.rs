//! Vertex normals: unit length, and identical on both sides of a UV seam.
//!
//! Exporters split a vertex where UVs (or materials) change; the copies share
//! a position in every founder. [`Welds`] groups such copies once, and
//! [`recompute`] sums the area-weighted face normals over each group, so the
//! copies get one normal and no seam shows.

use std::collections::HashMap;

use std::cell::RefCell;

use glam::{Vec3, Vec3A};

use super::Topology;

/// For each vertex, the representative of its group of coincident copies.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Welds {
    representative: Vec<u32>,
}

impl Welds {
    /// Groups vertices that coincide (bit for bit) in every mesh of `meshes`.
    pub fn new<'a>(meshes: impl IntoIterator<Item = &'a [Vec3]>) -> Self {
        let meshes: Vec<&[Vec3]> = meshes.into_iter().collect();
        let n = meshes.first().map_or(0, |m| m.len());
        let key = |v: Vec3| v.to_array().map(f32::to_bits);
        let mut first: HashMap<[u32; 3], u32> = HashMap::new();
        let mut representative: Vec<u32> = (0..n as u32).collect();
        if let Some(reference) = meshes.first() {
            for (i, v) in reference.iter().enumerate() {
                let r = *first.entry(key(*v)).or_insert(i as u32);
                let everywhere = meshes.iter().all(|m| m[i] == m[r as usize]);
                if everywhere {
                    representative[i] = r;
                }
            }
        }
        Welds { representative }
    }

    /// The representative of vertex `v`'s group of coincident copies.
    pub fn representative(&self, v: usize) -> u32 {
        self.representative[v]
    }

    /// Number of vertices.
    pub fn len(&self) -> usize {
        self.representative.len()
    }

    /// True when there are no vertices.
    pub fn is_empty(&self) -> bool {
        self.representative.is_empty()
    }
}

/// A unit vector, or `fallback` for a degenerate one.
pub fn unit_or(v: Vec3, fallback: Vec3) -> Vec3 {
    let len = v.length();
    if len > 1e-20 && len.is_finite() {
        v / len
    } else {
        fallback
    }
}

/// Recomputes area-weighted normals into `out`, welded across seams (a
/// one-off: [`Faces`] keeps the tables for many meshes of one topology).
pub fn recompute(topology: &Topology, positions: &[Vec3], welds: &Welds, out: &mut Vec<Vec3>) {
    Faces::new(topology, welds).recompute(positions, out);
}

/// The triangles of a topology as the normal computation walks them: each
/// corner's vertex, and the welded vertex its face's normal adds to. Built
/// once per model, so a child's normals cost one pass over flat arrays
/// (no primitive offsets, no weld lookups).
#[derive(Clone, Debug)]
pub struct Faces {
    /// Per triangle, its three vertices (over all primitives).
    corners: Vec<[u32; 3]>,
    /// Per triangle, the representatives of its three vertices.
    targets: Vec<[u32; 3]>,
    /// Per vertex, the representative of its group.
    representative: Vec<u32>,
}

impl Faces {
    /// The tables of `topology` welded by `welds`.
    pub fn new(topology: &Topology, welds: &Welds) -> Self {
        let mut corners = Vec::new();
        for p in &topology.primitives {
            let base = p.vertices.start as u32;
            corners.extend(
                p.indices
                    .chunks_exact(3)
                    .map(|t| [t[0], t[1], t[2]].map(|i| base + i)),
            );
        }
        let targets = corners
            .iter()
            .map(|t| t.map(|v| welds.representative[v as usize]))
            .collect();
        Faces {
            corners,
            targets,
            representative: welds.representative.clone(),
        }
    }

    /// Area-weighted unit normals of `positions` into `out`, one per welded
    /// group: each group sums its faces in triangle order, and every copy
    /// takes its representative's normal.
    ///
    /// The arithmetic runs on SIMD [`Vec3A`]s, whose `cross`, `dot` and
    /// division take the same products and sums in the same order as
    /// [`Vec3`]'s, so the normals are the same bits, about twice as fast.
    pub fn recompute(&self, positions: &[Vec3], out: &mut Vec<Vec3>) {
        thread_local! {
            /// Positions and sums as `Vec3A`, reused across calls.
            static SCRATCH: RefCell<(Vec<Vec3A>, Vec<Vec3A>)> = const { RefCell::new((Vec::new(), Vec::new())) };
        }
        SCRATCH.with_borrow_mut(|(points, sums)| {
            let n = positions.len();
            points.clear();
            points.extend(positions.iter().map(|&p| Vec3A::from(p)));
            sums.clear();
            sums.resize(n, Vec3A::ZERO);
            for (corners, targets) in self.corners.iter().zip(&self.targets) {
                let [a, b, c] = corners.map(|v| points[v as usize]);
                // The cross product's length is twice the area: area weighting.
                let face = (b - a).cross(c - a);
                for t in targets {
                    sums[*t as usize] += face;
                }
            }
            out.clear();
            out.reserve(n);
            // A representative comes before its copies, so it is already
            // unit when they take it.
            for (v, (&r, &sum)) in self.representative.iter().zip(sums.iter()).enumerate() {
                let r = r as usize;
                let normal = if r == v {
                    unit_or(Vec3::from(sum), Vec3::Y)
                } else {
                    out[r]
                };
                out.push(normal);
            }
        });
    }
}
