//! Similarity frames: where a part of one mesh sits relative to another.
//!
//! [`fit`] finds the rotation, uniform scale and translation that best map
//! weighted points of a reference onto the same points of a target (weighted
//! least squares; Umeyama 1991, with the rotation from Horn's 1987 unit
//! quaternion method). The expression model uses it to take the global part
//! (placement, tilt, size) out of a founder's local features.
//!
//! Everything is plain `f64` arithmetic and square roots (a Jacobi
//! eigensolver, no platform maths library), so a frame is bit-identical on
//! every machine.

use glam::{DMat3, DQuat, DVec3, Mat3, Vec3};

/// A similarity transform `x ↦ scale · rotation · x + translation`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Similarity {
    /// A proper rotation.
    pub rotation: DMat3,
    /// Uniform scale (> 0).
    pub scale: f64,
    /// Translation.
    pub translation: DVec3,
}

impl Similarity {
    /// The identity.
    pub const IDENTITY: Similarity = Similarity {
        rotation: DMat3::IDENTITY,
        scale: 1.0,
        translation: DVec3::ZERO,
    };

    /// `scale · rotation`, in `f32`.
    pub fn linear(&self) -> Mat3 {
        (self.rotation * self.scale).as_mat3()
    }

    /// The transform applied to `p`.
    pub fn apply(&self, p: Vec3) -> Vec3 {
        (self.rotation * p.as_dvec3() * self.scale + self.translation).as_vec3()
    }

    /// The inverse transform applied to `p`.
    pub fn unapply(&self, p: Vec3) -> Vec3 {
        (self.rotation.transpose() * (p.as_dvec3() - self.translation) / self.scale).as_vec3()
    }
}

/// The similarity that best maps `reference[v]` onto `target[v]` over the
/// weighted vertices `(v, weight)`. Degenerate inputs (no weight, all points
/// on one spot) give the identity rotation and scale, and the translation
/// between the weighted centroids.
pub fn fit(reference: &[Vec3], target: &[Vec3], weights: &[(u32, f32)]) -> Similarity {
    let total: f64 = weights.iter().map(|&(_, w)| f64::from(w)).sum();
    if total <= 0.0 {
        return Similarity::IDENTITY;
    }
    let centroid = |mesh: &[Vec3]| {
        weights
            .iter()
            .map(|&(v, w)| mesh[v as usize].as_dvec3() * f64::from(w))
            .sum::<DVec3>()
            / total
    };
    let (ca, cb) = (centroid(reference), centroid(target));
    // Weighted cross-covariance S[i][j] = Σ w a_i b_j and the spread of a.
    let mut s = [[0f64; 3]; 3];
    let mut spread = 0f64;
    for &(v, w) in weights {
        let w = f64::from(w);
        let a = reference[v as usize].as_dvec3() - ca;
        let b = target[v as usize].as_dvec3() - cb;
        spread += w * a.length_squared();
        for (i, row) in s.iter_mut().enumerate() {
            for (j, cell) in row.iter_mut().enumerate() {
                *cell += w * a[i] * b[j];
            }
        }
    }
    if spread <= f64::MIN_POSITIVE {
        return Similarity {
            translation: cb - ca,
            ..Similarity::IDENTITY
        };
    }
    let rotation = DMat3::from_quat(horn_rotation(&s));
    // scale = Σ w b·(R a) / Σ w |a|².
    let mut along = 0f64;
    for &(v, w) in weights {
        let a = reference[v as usize].as_dvec3() - ca;
        let b = target[v as usize].as_dvec3() - cb;
        along += f64::from(w) * b.dot(rotation * a);
    }
    let scale = if along > 0.0 { along / spread } else { 1.0 };
    Similarity {
        rotation,
        scale,
        translation: cb - rotation * ca * scale,
    }
}

/// Horn's method: the rotation maximising Σ w b·(R a) is the unit
/// quaternion of the largest eigenvalue of a symmetric 4 × 4 matrix built
/// from the cross-covariance `s`.
fn horn_rotation(s: &[[f64; 3]; 3]) -> DQuat {
    let [[xx, xy, xz], [yx, yy, yz], [zx, zy, zz]] = *s;
    let n = [
        [xx + yy + zz, yz - zy, zx - xz, xy - yx],
        [yz - zy, xx - yy - zz, xy + yx, zx + xz],
        [zx - xz, xy + yx, -xx + yy - zz, yz + zy],
        [xy - yx, zx + xz, yz + zy, -xx - yy + zz],
    ];
    let (values, vectors) = jacobi_eigen(n);
    let mut best = 0;
    for k in 1..4 {
        if values[k] > values[best] {
            best = k;
        }
    }
    let q = [0, 1, 2, 3].map(|i| vectors[i][best]);
    let quat = DQuat::from_xyzw(q[1], q[2], q[3], q[0]);
    let length = quat.length();
    if length > 0.0 && length.is_finite() {
        quat / length
    } else {
        DQuat::IDENTITY
    }
}

/// Eigenvalues and eigenvectors (as columns) of a symmetric 4 × 4 matrix,
/// by cyclic Jacobi rotations.
fn jacobi_eigen(mut a: [[f64; 4]; 4]) -> ([f64; 4], [[f64; 4]; 4]) {
    let mut v = [[0f64; 4]; 4];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for _sweep in 0..50 {
        let off: f64 = (0..4)
            .flat_map(|p| (p + 1..4).map(move |q| (p, q)))
            .map(|(p, q)| a[p][q] * a[p][q])
            .sum();
        let scale: f64 = (0..4).map(|i| a[i][i] * a[i][i]).sum::<f64>() + off;
        if off <= 1e-30 * scale.max(f64::MIN_POSITIVE) {
            break;
        }
        for p in 0..4 {
            for q in p + 1..4 {
                if a[p][q] == 0.0 {
                    continue;
                }
                // The rotation that zeroes a[p][q] (Numerical Recipes' form).
                let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                // A ← Jᵀ A J: columns p and q, then rows p and q.
                for row in a.iter_mut() {
                    let (akp, akq) = (row[p], row[q]);
                    row[p] = c * akp - s * akq;
                    row[q] = s * akp + c * akq;
                }
                let (row_p, row_q) = (a[p], a[q]);
                for k in 0..4 {
                    a[p][k] = c * row_p[k] - s * row_q[k];
                    a[q][k] = s * row_p[k] + c * row_q[k];
                }
                for row in v.iter_mut() {
                    let (vp, vq) = (row[p], row[q]);
                    row[p] = c * vp - s * vq;
                    row[q] = s * vp + c * vq;
                }
            }
        }
    }
    ([a[0][0], a[1][1], a[2][2], a[3][3]], v)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cloud() -> Vec<Vec3> {
        (0..40)
            .map(|i| {
                let t = i as f32;
                Vec3::new(
                    (t * 0.37).sin(),
                    (t * 0.71).cos() * 0.8,
                    (t * 1.3).sin() * 0.5,
                )
            })
            .collect()
    }

    #[test]
    fn a_known_similarity_is_recovered() {
        let a = cloud();
        let rotation = glam::Quat::from_euler(glam::EulerRot::YXZ, 0.3, -0.2, 0.1);
        let b: Vec<Vec3> = a
            .iter()
            .map(|p| rotation * (*p * 1.07) + Vec3::new(0.1, -0.4, 2.0))
            .collect();
        let weights: Vec<(u32, f32)> = (0..a.len() as u32).map(|v| (v, 1.0)).collect();
        let s = fit(&a, &b, &weights);
        assert!((s.scale - 1.07).abs() < 1e-6, "scale {} vs 1.07", s.scale);
        for (p, q) in a.iter().zip(&b) {
            let back = s.unapply(*q);
            assert!(back.distance(*p) < 1e-5, "{back} vs {p}");
        }
    }

    #[test]
    fn a_plane_and_a_degenerate_set_give_sane_frames() {
        let flat: Vec<Vec3> = cloud().iter().map(|p| Vec3::new(p.x, p.y, 0.0)).collect();
        let moved: Vec<Vec3> = flat.iter().map(|p| *p + Vec3::X).collect();
        let weights: Vec<(u32, f32)> = (0..flat.len() as u32).map(|v| (v, 1.0)).collect();
        let s = fit(&flat, &moved, &weights);
        // The points are f32: the shift rounds them by ~1e-7.
        assert!(
            s.rotation.abs_diff_eq(DMat3::IDENTITY, 1e-6),
            "{:?}",
            s.rotation
        );
        assert!((s.scale - 1.0).abs() < 1e-6);
        let one = fit(&flat, &moved, &[(3, 1.0)]);
        assert_eq!(one.rotation, DMat3::IDENTITY);
        assert!((one.translation - DVec3::X).length() < 1e-6);
        assert_eq!(fit(&flat, &moved, &[]), Similarity::IDENTITY);
    }
}
