//! The joint regressor: each joint a fixed sparse linear function of the
//! vertices (as SMPL's `J = J_regressor · V` and MPFB2's joint vertex
//! groups), found once per lineage so that it reproduces every founder's
//! joint. A child's joints are then the same genetic mix as its vertices.
//!
//! For joint `j` the candidates are the vertices it drives (weight at least
//! [`CANDIDATE_WEIGHT`] in some founder), with its neighbours' when they are
//! too few to meet every founder; the prior is their normalised weights `r₀`
//! (the weight centroid). The regressor is the `r` closest to
//! the prior, `min Σ (r_v − r₀_v)² / w_v`, that puts every founder's joint
//! exactly where it is, `Σ_v r_v V_f(v) = J_f`, with `Σ_v r_v = 1` so it
//! moves with the mesh (translation-equivariant):
//! `r = r₀ + W Aᵀ λ`, `(A W Aᵀ) λ = b − A r₀`, solved in `f64` by a pivoted
//! Cholesky factorisation that drops dependent founders (two founders of
//! one shape). Vertices a joint drives strongly take most of the
//! correction, so a joint never depends on a far vertex it barely moves.
//!
//! A joint that drives no vertex (a root, a helper bone) has no regressor:
//! it follows its parent ([`super::inherit`]).

use glam::{DVec3, Vec3};

use super::Influences;

/// The least weight by which a vertex counts as driven by a joint.
pub const CANDIDATE_WEIGHT: f32 = 0.02;

/// One joint's regressor: `(vertex, coefficient)`, coefficients summing to 1.
pub type Regressor = Vec<(u32, f64)>;

/// The position a regressor gives on `positions`.
pub fn apply(regressor: &[(u32, f64)], positions: &[Vec3]) -> Vec3 {
    let mut sum = DVec3::ZERO;
    for &(v, r) in regressor {
        sum += positions[v as usize].as_dvec3() * r;
    }
    sum.as_vec3()
}

/// The regressor of every joint (`None` for a joint that drives no vertex)
/// over the founders' distinct meshes: `meshes[f]` the positions,
/// `joints[f][j]` joint `j`'s bind position, `influences[f]` the weights.
pub fn regressors(
    meshes: &[&[Vec3]],
    joints: &[Vec<Vec3>],
    influences: &[&Influences],
    parents: &[Option<u16>],
) -> Vec<Option<Regressor>> {
    let joint_count = parents.len();
    // Per joint, the largest weight each candidate vertex has for it.
    let mut candidates: Vec<std::collections::BTreeMap<u32, f32>> =
        vec![Default::default(); joint_count];
    for inf in influences {
        for v in 0..inf.vertex_count() {
            for (j, w) in inf.of(v) {
                if w >= CANDIDATE_WEIGHT {
                    let best = candidates[j as usize].entry(v as u32).or_insert(0.0);
                    *best = best.max(w);
                }
            }
        }
    }
    let rows = 3 * meshes.len() + 1;
    (0..joint_count)
        .map(|j| {
            if candidates[j].is_empty() {
                return None;
            }
            let mut c = candidates[j].clone();
            // Too few vertices to meet every founder exactly: borrow the
            // neighbouring joints' (parent and children), at a tenth of
            // their weight, so they take little of the correction.
            if c.len() < 2 * rows {
                for k in neighbours(parents, j) {
                    for (&v, &w) in &candidates[k] {
                        c.entry(v).or_insert(w * 0.1);
                    }
                }
            }
            let prior: Vec<f32> = c
                .keys()
                .map(|v| candidates[j].get(v).copied().unwrap_or(0.0))
                .collect();
            let targets: Vec<DVec3> = joints.iter().map(|js| js[j].as_dvec3()).collect();
            Some(solve(meshes, &targets, &c, &prior))
        })
        .collect()
}

/// The parent and the children of joint `j`.
fn neighbours(parents: &[Option<u16>], j: usize) -> impl Iterator<Item = usize> + '_ {
    let parent = parents[j].map(usize::from);
    parent.into_iter().chain(
        parents
            .iter()
            .enumerate()
            .filter(move |(_, p)| p.map(usize::from) == Some(j))
            .map(|(k, _)| k),
    )
}

/// The regressor of one joint at `targets[f]` on `meshes[f]`, over the
/// candidate vertices with their weights in the metric and in the prior.
fn solve(
    meshes: &[&[Vec3]],
    targets: &[DVec3],
    candidates: &std::collections::BTreeMap<u32, f32>,
    prior: &[f32],
) -> Regressor {
    let vertices: Vec<u32> = candidates.keys().copied().collect();
    let w: Vec<f64> = candidates.values().map(|&w| f64::from(w)).collect();
    let total: f64 = prior.iter().map(|&p| f64::from(p)).sum();
    let prior: Vec<f64> = prior.iter().map(|&p| f64::from(p) / total).collect();
    // Rows: three per founder (centred for conditioning), and the sum.
    let centre = vertices
        .iter()
        .map(|&v| meshes[0][v as usize].as_dvec3())
        .sum::<DVec3>()
        / vertices.len() as f64;
    let m = 3 * meshes.len() + 1;
    let n = vertices.len();
    let mut a = vec![0f64; m * n];
    let mut b = vec![0f64; m];
    for (f, mesh) in meshes.iter().enumerate() {
        for (k, &v) in vertices.iter().enumerate() {
            let p = mesh[v as usize].as_dvec3() - centre;
            a[(3 * f) * n + k] = p.x;
            a[(3 * f + 1) * n + k] = p.y;
            a[(3 * f + 2) * n + k] = p.z;
        }
        let t = targets[f] - centre;
        b[3 * f] = t.x;
        b[3 * f + 1] = t.y;
        b[3 * f + 2] = t.z;
    }
    a[(m - 1) * n..].fill(1.0);
    b[m - 1] = 1.0;
    // G = A W Aᵀ, factored once; then r = r₀ + W Aᵀ λ with G λ the residual,
    // refined twice (G is ill-conditioned when the candidates barely
    // outnumber the rows).
    let mut g = vec![0f64; m * m];
    for i in 0..m {
        for j in 0..=i {
            let s: f64 = (0..n).map(|k| a[i * n + k] * w[k] * a[j * n + k]).sum();
            g[i * m + j] = s;
            g[j * m + i] = s;
        }
    }
    let factor = Factor::new(g, m);
    let mut r = prior;
    for _ in 0..3 {
        let residual: Vec<f64> = (0..m)
            .map(|i| b[i] - (0..n).map(|k| a[i * n + k] * r[k]).sum::<f64>())
            .collect();
        let lambda = factor.solve(&residual);
        for (k, x) in r.iter_mut().enumerate() {
            let correction: f64 = (0..m).map(|i| a[i * n + k] * lambda[i]).sum();
            *x += w[k] * correction;
        }
    }
    vertices.into_iter().zip(r).collect()
}

/// A symmetric positive semi-definite `m × m` matrix factored by Cholesky
/// with diagonal pivoting, stopped at its numerical rank.
struct Factor {
    /// `L` in the lower triangle (row-major), pivoted.
    l: Vec<f64>,
    m: usize,
    perm: Vec<usize>,
    rank: usize,
}

impl Factor {
    fn new(mut g: Vec<f64>, m: usize) -> Factor {
        let mut perm: Vec<usize> = (0..m).collect();
        let largest = (0..m).map(|i| g[i * m + i]).fold(0f64, f64::max);
        let tolerance = largest * 1e-13;
        let mut rank = 0;
        for k in 0..m {
            let p = (k..m)
                .max_by(|&x, &y| g[x * m + x].total_cmp(&g[y * m + y]))
                .unwrap_or(k);
            // (NaN stops the factorisation too.)
            if g[p * m + p].partial_cmp(&tolerance) != Some(std::cmp::Ordering::Greater) {
                break;
            }
            if p != k {
                for c in 0..m {
                    g.swap(k * m + c, p * m + c);
                }
                for r in 0..m {
                    g.swap(r * m + k, r * m + p);
                }
                perm.swap(k, p);
            }
            let d = g[k * m + k].sqrt();
            g[k * m + k] = d;
            for i in k + 1..m {
                g[i * m + k] /= d;
            }
            for i in k + 1..m {
                for j in k + 1..=i {
                    let s = g[i * m + k] * g[j * m + k];
                    g[i * m + j] -= s;
                    g[j * m + i] = g[i * m + j];
                }
            }
            rank = k + 1;
        }
        Factor {
            l: g,
            m,
            perm,
            rank,
        }
    }

    /// A solution of `G x = rhs` (exact when the system is consistent; the
    /// unknowns of dependent rows are 0).
    fn solve(&self, rhs: &[f64]) -> Vec<f64> {
        let (g, m, rank) = (&self.l, self.m, self.rank);
        // L y = P rhs, then Lᵀ x = y, over the leading `rank` unknowns.
        let mut y: Vec<f64> = (0..rank).map(|i| rhs[self.perm[i]]).collect();
        for i in 0..rank {
            for k in 0..i {
                y[i] -= g[i * m + k] * y[k];
            }
            y[i] /= g[i * m + i];
        }
        for i in (0..rank).rev() {
            for k in i + 1..rank {
                y[i] -= g[k * m + i] * y[k];
            }
            y[i] /= g[i * m + i];
        }
        let mut x = vec![0f64; m];
        for i in 0..rank {
            x[self.perm[i]] = y[i];
        }
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_every_founder_and_sums_to_one() {
        // Three founders of 20 vertices in general position (each founder's
        // own irregular shape); the joint is some point per founder.
        let mesh = |f: usize| -> Vec<Vec3> {
            (0..20)
                .map(|v| {
                    let t = (v * 7 + f * 13) as f32;
                    Vec3::new(
                        (t * 1.3).sin(),
                        (t * 0.7).cos() + v as f32 * 0.05,
                        (t * 2.9).sin(),
                    )
                })
                .collect()
        };
        let meshes: Vec<Vec<Vec3>> = (0..3).map(mesh).collect();
        let refs: Vec<&[Vec3]> = meshes.iter().map(|m| m.as_slice()).collect();
        let joints: Vec<Vec<Vec3>> = (0..3)
            .map(|f| vec![Vec3::new(0.1 * f as f32, 0.4, -0.2)])
            .collect();
        let influences = Influences {
            sets: vec![super::super::InfluenceSet {
                joints: vec![[0, 0, 0, 0]; 20],
                weights: (0..20)
                    .map(|v| [if v < 12 { 1.0 } else { 0.0 }, 0.0, 0.0, 0.0])
                    .collect(),
            }],
        };
        let r = regressors(&refs, &joints, &[&influences; 3], &[None]);
        let r = r[0].as_ref().expect("a regressor");
        assert_eq!(r.len(), 12);
        let sum: f64 = r.iter().map(|x| x.1).sum();
        assert!((sum - 1.0).abs() < 1e-9, "sum {sum}");
        for f in 0..3 {
            let got = apply(r, &meshes[f]);
            assert!(
                got.distance(joints[f][0]) < 1e-5,
                "{got} vs {}",
                joints[f][0]
            );
        }
    }

    #[test]
    fn two_founders_of_one_shape_do_not_break_the_solve() {
        let base: Vec<Vec3> = (0..10)
            .map(|v| Vec3::new(v as f32, (v * v) as f32 * 0.1, 0.5))
            .collect();
        let meshes = [base.clone(), base.clone()];
        let refs: Vec<&[Vec3]> = meshes.iter().map(|m| m.as_slice()).collect();
        let joint = vec![vec![Vec3::new(3.0, 1.0, 0.5)]; 2];
        let influences = Influences {
            sets: vec![super::super::InfluenceSet {
                joints: vec![[0; 4]; 10],
                weights: vec![[1.0, 0.0, 0.0, 0.0]; 10],
            }],
        };
        let r = regressors(&refs, &joint, &[&influences; 2], &[None]);
        let got = apply(r[0].as_ref().expect("a regressor"), &base);
        assert!(got.distance(joint[0][0]) < 1e-5, "{got}");
    }
}
