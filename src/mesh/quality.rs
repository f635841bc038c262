//! Surface quality of expressed meshes, measured against the founders.
//!
//! A child is a good mix of its founders when its surface looks like one of
//! theirs: no spikes, no torn or stretched faces, eyes in their sockets. The
//! measures here make that a number, on the head (where the inherited
//! features are, and where a tear shows), with vertices welded across UV
//! seams so a seam is not mistaken for a tear:
//!
//! - [`SurfaceProbe::roughness`]: the largest umbrella Laplacian
//!   (`|mean(neighbours) − v|`) over the mean edge length of the head;
//!   a spike or a fold makes it large;
//! - [`SurfaceProbe::stretch`]: for each edge, how far (as `|ln|` of a
//!   ratio) its length falls outside the range of that edge's lengths over
//!   the founders; 0 when it lies inside;
//! - [`SurfaceProbe::eye_offsets`]: each eyeball's centroid relative to the
//!   ring of eyelid vertices around it, to be compared with the founders'.
//!
//! Used by the surface tests and by `kindred check --surface`; pure, no I/O.

use glam::Vec3;

use super::Topology;
use super::normals::Welds;

/// Share of the mesh's height, from the top, that counts as the head.
pub const HEAD_SHARE: f32 = 0.2;

/// The head of a topology, welded, with the founders' edge-length ranges.
#[derive(Clone, Debug)]
pub struct SurfaceProbe {
    /// Welded head vertices (representatives) with their welded neighbours:
    /// `neighbours[offsets[k]..offsets[k + 1]]` are those of `vertices[k]`.
    vertices: Vec<u32>,
    offsets: Vec<u32>,
    neighbours: Vec<u32>,
    /// Unique welded head edges.
    edges: Vec<[u32; 2]>,
    /// Per edge: the shortest and longest over the founders.
    ranges: Vec<[f32; 2]>,
    /// The eyeballs (primitives whose material is named in `eye_materials`),
    /// one per connected piece, each with the skin vertices of its eyelid ring.
    eyes: Vec<Eye>,
}

#[derive(Clone, Debug)]
struct Eye {
    ball: Vec<u32>,
    ring: Vec<u32>,
}

impl SurfaceProbe {
    /// Builds the probe from the founders' meshes (all of one topology).
    /// `eye_materials` names the eyeball materials (e.g. `["eye"]`).
    pub fn new(topology: &Topology, founders: &[&[Vec3]], eye_materials: &[String]) -> Self {
        let welds = Welds::new(founders.iter().copied());
        let n = topology.vertex_count();
        let reference: Vec<Vec3> = (0..n)
            .map(|v| founders.iter().map(|f| f[v]).sum::<Vec3>() / founders.len().max(1) as f32)
            .collect();
        let (lo, hi) = reference
            .iter()
            .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.y), hi.max(p.y))
            });
        let cut = hi - HEAD_SHARE * (hi - lo);
        let in_head = |v: usize| reference[v].y >= cut;

        // Welded edges of the head, each once.
        let mut edges: Vec<[u32; 2]> = Vec::new();
        for p in &topology.primitives {
            let base = p.vertices.start;
            for tri in p.indices.chunks_exact(3) {
                for (a, b) in [(tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])] {
                    let a = welds.representative(base + a as usize);
                    let b = welds.representative(base + b as usize);
                    if a != b && in_head(a as usize) && in_head(b as usize) {
                        edges.push([a.min(b), a.max(b)]);
                    }
                }
            }
        }
        edges.sort_unstable();
        edges.dedup();

        let mut vertices: Vec<u32> = edges.iter().flatten().copied().collect();
        vertices.sort_unstable();
        vertices.dedup();
        let slot = |v: u32| vertices.binary_search(&v).unwrap_or(usize::MAX);
        let mut degree = vec![0u32; vertices.len()];
        for [a, b] in &edges {
            degree[slot(*a)] += 1;
            degree[slot(*b)] += 1;
        }
        let mut offsets = vec![0u32; vertices.len() + 1];
        for k in 0..vertices.len() {
            offsets[k + 1] = offsets[k] + degree[k];
        }
        let mut fill = offsets.clone();
        let mut neighbours = vec![0u32; offsets[vertices.len()] as usize];
        for [a, b] in &edges {
            for (x, y) in [(*a, *b), (*b, *a)] {
                let k = slot(x);
                neighbours[fill[k] as usize] = y;
                fill[k] += 1;
            }
        }

        let ranges = edges
            .iter()
            .map(|&[a, b]| {
                founders.iter().fold([f32::INFINITY, 0f32], |[lo, hi], f| {
                    let l = f[a as usize].distance(f[b as usize]);
                    [lo.min(l), hi.max(l)]
                })
            })
            .collect();
        let eyes = find_eyes(topology, &welds, &reference, eye_materials);
        SurfaceProbe {
            vertices,
            offsets,
            neighbours,
            edges,
            ranges,
            eyes,
        }
    }

    /// Number of welded head vertices measured.
    pub fn head_vertices(&self) -> usize {
        self.vertices.len()
    }

    /// Number of eyeballs found.
    pub fn eye_count(&self) -> usize {
        self.eyes.len()
    }

    /// Largest `|umbrella Laplacian|` over the head, divided by the mean
    /// length of the head's edges in `positions`, and the vertex where it is.
    pub fn roughness(&self, positions: &[Vec3]) -> (f32, u32) {
        let total: f64 = self
            .edges
            .iter()
            .map(|&[a, b]| f64::from(positions[a as usize].distance(positions[b as usize])))
            .sum();
        let mean_edge = (total / self.edges.len().max(1) as f64) as f32;
        let mut worst = (0f32, 0u32);
        for (k, &v) in self.vertices.iter().enumerate() {
            let around = &self.neighbours[self.offsets[k] as usize..self.offsets[k + 1] as usize];
            let centre = around.iter().map(|&u| positions[u as usize]).sum::<Vec3>()
                / around.len().max(1) as f32;
            let value =
                (centre - positions[v as usize]).length() / mean_edge.max(f32::MIN_POSITIVE);
            if value > worst.0 || !value.is_finite() {
                worst = (value, v);
                if !value.is_finite() {
                    break;
                }
            }
        }
        worst
    }

    /// Per head edge, how far its length falls outside the founders' range
    /// (`|ln(length / nearest bound)|`, 0 inside), sorted ascending.
    pub fn stretch(&self, positions: &[Vec3]) -> Vec<f32> {
        let mut excess: Vec<f32> = self.edge_excess(positions).map(|(e, _)| e).collect();
        excess.sort_unstable_by(f32::total_cmp);
        excess
    }

    /// The `count` most stretched head edges, worst first, with their ends.
    pub fn worst_edges(&self, positions: &[Vec3], count: usize) -> Vec<(f32, [u32; 2])> {
        let mut all: Vec<(f32, [u32; 2])> = self.edge_excess(positions).collect();
        all.sort_unstable_by(|a, b| b.0.total_cmp(&a.0));
        all.truncate(count);
        all
    }

    fn edge_excess<'a>(
        &'a self,
        positions: &'a [Vec3],
    ) -> impl Iterator<Item = (f32, [u32; 2])> + 'a {
        self.edges
            .iter()
            .zip(&self.ranges)
            .map(|(&[a, b], &[lo, hi])| {
                let l = positions[a as usize].distance(positions[b as usize]);
                let excess = if l > hi {
                    (l / hi).ln()
                } else if l < lo {
                    (lo / l.max(f32::MIN_POSITIVE)).ln()
                } else {
                    0.0
                };
                (excess, [a, b])
            })
    }

    /// Each eyeball's centroid minus the centroid of its eyelid ring.
    pub fn eye_offsets(&self, positions: &[Vec3]) -> Vec<Vec3> {
        let centroid = |vs: &[u32]| {
            vs.iter().map(|&v| positions[v as usize]).sum::<Vec3>() / vs.len().max(1) as f32
        };
        self.eyes
            .iter()
            .map(|e| centroid(&e.ball) - centroid(&e.ring))
            .collect()
    }
}

/// The `q`-quantile (0..=1) of ascending `sorted` values (nearest rank).
pub fn quantile(sorted: &[f32], q: f64) -> f32 {
    if sorted.is_empty() {
        return 0.0;
    }
    let rank = ((q * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len());
    sorted[rank - 1]
}

/// Eyeballs: the welded connected pieces of the primitives whose material is
/// an eye material; the ring of each is the other primitives' vertices
/// within 1.25 eyeball radii of its centre (the eyelids and the socket).
fn find_eyes(topology: &Topology, welds: &Welds, reference: &[Vec3], names: &[String]) -> Vec<Eye> {
    let materials = topology.materials_named(names);
    let is_eye = |p: &super::Primitive| p.material.is_some_and(|m| materials.contains(&m));
    let n = reference.len();
    // Union-find over the eye primitives' triangles.
    let mut parent: Vec<u32> = (0..n as u32).collect();
    fn root(parent: &mut [u32], mut v: u32) -> u32 {
        while parent[v as usize] != v {
            parent[v as usize] = parent[parent[v as usize] as usize];
            v = parent[v as usize];
        }
        v
    }
    let mut eye_vertices = Vec::new();
    for p in topology.primitives.iter().filter(|p| is_eye(p)) {
        eye_vertices.extend(p.vertices.clone().map(|v| v as u32));
        for tri in p.indices.chunks_exact(3) {
            let [a, b, c] = [tri[0], tri[1], tri[2]]
                .map(|i| welds.representative(p.vertices.start + i as usize));
            for (x, y) in [(a, b), (b, c)] {
                let (rx, ry) = (root(&mut parent, x), root(&mut parent, y));
                if rx != ry {
                    parent[rx.max(ry) as usize] = rx.min(ry);
                }
            }
        }
    }
    let mut pieces: std::collections::BTreeMap<u32, Vec<u32>> = Default::default();
    for v in eye_vertices {
        let r = root(&mut parent, welds.representative(v as usize));
        pieces.entry(r).or_default().push(v);
    }
    let skin: Vec<u32> = topology
        .primitives
        .iter()
        .filter(|p| !is_eye(p))
        .flat_map(|p| p.vertices.clone().map(|v| v as u32))
        .collect();
    pieces
        .into_values()
        .filter_map(|ball| {
            let centre =
                ball.iter().map(|&v| reference[v as usize]).sum::<Vec3>() / ball.len() as f32;
            let radius = ball
                .iter()
                .map(|&v| reference[v as usize].distance(centre))
                .fold(0f32, f32::max);
            let ring: Vec<u32> = skin
                .iter()
                .copied()
                .filter(|&v| reference[v as usize].distance(centre) < 1.25 * radius)
                .collect();
            (!ring.is_empty()).then_some(Eye { ball, ring })
        })
        .collect()
}
