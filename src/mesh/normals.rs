//! Vertex normals: unit length, and identical on both sides of a UV seam.
//!
//! Exporters split a vertex where UVs (or materials) change; the copies share
//! a position in every founder. [`Welds`] groups such copies once, and
//! [`recompute`] sums the area-weighted face normals over each group, so the
//! copies get one normal and no seam shows.

use std::collections::HashMap;

use glam::Vec3;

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

/// Recomputes area-weighted normals into `out`, welded across seams.
pub fn recompute(topology: &Topology, positions: &[Vec3], welds: &Welds, out: &mut Vec<Vec3>) {
    let n = positions.len();
    out.clear();
    out.resize(n, Vec3::ZERO);
    for p in &topology.primitives {
        let base = p.vertices.start;
        for tri in p.indices.chunks_exact(3) {
            let [a, b, c] = [tri[0], tri[1], tri[2]].map(|i| base + i as usize);
            // The cross product's length is twice the area: area weighting.
            let face = (positions[b] - positions[a]).cross(positions[c] - positions[a]);
            for v in [a, b, c] {
                out[welds.representative[v] as usize] += face;
            }
        }
    }
    for v in 0..n {
        let r = welds.representative[v] as usize;
        out[v] = out[r];
    }
    for v in out.iter_mut() {
        *v = unit_or(*v, Vec3::Y);
    }
}
