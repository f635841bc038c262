//! The arithmetic of [`Model::express`](super::Model::express) for one
//! child: the body's dense pass and each zone's swapped feature. Every loop
//! does the float operations of the formula in docs/expression.md in one
//! fixed order, so that a faster loop changes no byte of the output.

use glam::{Mat3, Vec3};

use super::{LocalZone, Mix};

/// `out = base + Σ x_b · deltas[b]` (resized), summed in the order of the
/// terms. Over the floats as one flat array, so the loops vectorise: the
/// same operations on every component as on [`Vec3`]s, so the same bits.
pub(super) fn add_scaled(out: &mut Vec<Vec3>, base: &[Vec3], terms: &Mix, deltas: &[Vec<Vec3>]) {
    out.clear();
    out.extend_from_slice(base);
    let flat: &mut [f32] = bytemuck::cast_slice_mut(&mut out[..]);
    for &(b, x) in terms {
        let d: &[f32] = bytemuck::cast_slice(&deltas[b][..]);
        for (p, d) in flat.iter_mut().zip(d) {
            *p += *d * x;
        }
    }
}

/// Swaps the body's feature in one zone for the mix of `alleles`:
/// `Σ_body x F_body (target − ℓ_body) = F̄ target − Σ_body x F_body ℓ_body`,
/// with `F̄ = Σ_body x F_body` once per zone and `F_body ℓ_body` stored.
pub(super) fn place_feature<'a>(
    zone: &'a LocalZone,
    alleles: &Mix,
    body: &Mix,
    positions: &mut [Vec3],
    normals: Option<&mut [Vec3]>,
) {
    let (linear, rotation) = if body.is_empty() {
        (Mat3::IDENTITY, Mat3::IDENTITY)
    } else {
        body.iter()
            .fold((Mat3::ZERO, Mat3::ZERO), |(l, r), &(b, x)| {
                let p = zone.placements[b];
                (l + p.linear * x, r + p.rotation * x)
            })
    };
    let terms = |values: &'a [Vec<Vec3>], mix: &Mix| -> Terms<'a> {
        mix.iter().map(|&(f, y)| (&values[f][..], y)).collect()
    };
    let shift = |features, placed, m, out: &mut [Vec3]| {
        let (targets, own) = (terms(features, alleles), terms(placed, body));
        shift_zone(&zone.zone.weights, &targets, &own, m, out);
    };
    shift(&zone.features, &zone.placed, linear, positions);
    if let Some(normals) = normals {
        shift(
            &zone.normal_features,
            &zone.placed_normals,
            rotation,
            normals,
        );
    }
}

/// Per-vertex arrays of a zone with their weights in a mix.
type Terms<'a> = Vec<(&'a [Vec3], f32)>;

/// `out[v] += (m · Σ targets − Σ own) · w` over a zone's `(v, w)`: the sums
/// taken term by term from zero, in order, as [`Iterator::sum`] does. Mixes
/// of one or two terms (nearly all: a gene has two alleles) get loops of
/// their own, unrolled, over slices checked once.
fn shift_zone(
    weights: &[(u32, f32)],
    targets: &Terms<'_>,
    own: &Terms<'_>,
    m: Mat3,
    out: &mut [Vec3],
) {
    /// The loop, over terms of a length known at compile time (arrays) or
    /// not (slices).
    fn apply<'a, T, O>(weights: &[(u32, f32)], t: T, o: O, m: Mat3, out: &mut [Vec3])
    where
        T: AsRef<[(&'a [Vec3], f32)]>,
        O: AsRef<[(&'a [Vec3], f32)]>,
    {
        let (t, o) = (t.as_ref(), o.as_ref());
        for (k, &(v, w)) in weights.iter().enumerate() {
            let target = t.iter().fold(Vec3::ZERO, |s, (a, y)| s + a[k] * *y);
            let placed = o.iter().fold(Vec3::ZERO, |s, (a, x)| s + a[k] * *x);
            out[v as usize] += (m * target - placed) * w;
        }
    }
    fn fixed<const A: usize, const B: usize>(
        weights: &[(u32, f32)],
        targets: &Terms<'_>,
        own: &Terms<'_>,
        m: Mat3,
        out: &mut [Vec3],
    ) {
        let n = weights.len();
        let t: [(&[Vec3], f32); A] = std::array::from_fn(|i| (&targets[i].0[..n], targets[i].1));
        let o: [(&[Vec3], f32); B] = std::array::from_fn(|i| (&own[i].0[..n], own[i].1));
        apply(weights, t, o, m, out);
    }
    match (targets.len(), own.len()) {
        (1, 0) => fixed::<1, 0>(weights, targets, own, m, out),
        (1, 1) => fixed::<1, 1>(weights, targets, own, m, out),
        (1, 2) => fixed::<1, 2>(weights, targets, own, m, out),
        (2, 0) => fixed::<2, 0>(weights, targets, own, m, out),
        (2, 1) => fixed::<2, 1>(weights, targets, own, m, out),
        (2, 2) => fixed::<2, 2>(weights, targets, own, m, out),
        _ => apply(weights, targets, own, m, out),
    }
}

/// `Σ_body x · F_body (target − own(body))`, or `target` without a body
/// gene: a landmark's local displacement placed in the body founder's frame.
pub(super) fn relative_to_body(
    zone: &LocalZone,
    body: &Mix,
    own: impl Fn(usize) -> Vec3,
    target: Vec3,
) -> Vec3 {
    if body.is_empty() {
        return target;
    }
    body.iter()
        .map(|&(b, x)| zone.placements[b].linear * (target - own(b)) * x)
        .sum()
}
