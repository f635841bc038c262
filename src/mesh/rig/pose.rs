//! Posing a rigged mesh as an engine does, for measuring it: a clip sampled
//! at a time (linear keys, spherical for rotations; step and cubic keys at
//! their values), morph targets at given weights, then linear blend
//! skinning `v' = Σ_j w_j (W_j · B_j⁻¹) v` with `W_j` the posed world matrix
//! of joint `j` and `B_j` its bind matrix. The surface tests pose founders
//! and children alike and measure them.

use glam::{Mat4, Quat, Vec3};

use super::{
    Animated, Channel, Clip, Influences, Interpolation, Joint, Transform, local_transforms,
};

/// A channel's value at time `t` (clamped to its keys): `width` floats.
pub fn sample(channel: &Channel, t: f32, width: usize) -> Vec<f32> {
    let keys = channel.times.len();
    let stride = if channel.interpolation == Interpolation::CubicSpline {
        3
    } else {
        1
    };
    // The value of key `k` (a cubic key's middle element).
    let value = |k: usize| -> &[f32] {
        let at = (k * stride + stride / 2) * width;
        &channel.values[at..at + width]
    };
    let after = channel.times.partition_point(|&x| x <= t);
    if after == 0 {
        return value(0).to_vec();
    }
    if after >= keys {
        return value(keys - 1).to_vec();
    }
    let (k, (t0, t1)) = (after - 1, (channel.times[after - 1], channel.times[after]));
    let u = if t1 > t0 { (t - t0) / (t1 - t0) } else { 0.0 };
    if channel.interpolation == Interpolation::Step {
        return value(k).to_vec();
    }
    let (a, b) = (value(k), value(k + 1));
    if width == 4 && matches!(channel.target, Animated::Rotation(_)) {
        let q = Quat::from_slice(a).slerp(Quat::from_slice(b), u);
        return q.to_array().to_vec();
    }
    a.iter().zip(b).map(|(x, y)| x + (y - x) * u).collect()
}

/// Every joint's local transform at time `t` of `clip`, starting from the
/// rest pose `bind`; and the clip's morph weights at `t` (if it has any).
pub fn clip_pose(
    joints: &[Joint],
    bind: &[Mat4],
    clip: &Clip,
    t: f32,
    targets: usize,
) -> (Vec<Transform>, Option<Vec<f32>>) {
    let mut local = local_transforms(joints, bind);
    let mut weights = None;
    for c in &clip.channels {
        match c.target {
            Animated::Translation(j) => {
                local[j as usize].translation = Vec3::from_slice(&sample(c, t, 3));
            }
            Animated::Rotation(j) => {
                local[j as usize].rotation = Quat::from_slice(&sample(c, t, 4)).normalize();
            }
            Animated::Scale(j) => local[j as usize].scale = Vec3::from_slice(&sample(c, t, 3)),
            Animated::Weights => weights = Some(sample(c, t, targets)),
        }
    }
    (local, weights)
}

/// The mesh skinned by linear blend skinning: `positions` (with any morph
/// deltas already added) moved by the joints' local transforms `local`
/// (glTF node TRS, parents before or after children) against their bind
/// matrices.
pub fn skin(
    positions: &[Vec3],
    joints: &[Joint],
    bind: &[Mat4],
    local: &[Transform],
    influences: &Influences,
) -> Vec<Vec3> {
    let mut world: Vec<Option<Mat4>> = vec![None; joints.len()];
    fn resolve(
        j: usize,
        joints: &[Joint],
        local: &[Transform],
        world: &mut [Option<Mat4>],
    ) -> Mat4 {
        if let Some(m) = world[j] {
            return m;
        }
        let own = local[j].matrix();
        let m = match joints[j].parent {
            Some(p) => resolve(p as usize, joints, local, world) * own,
            None => own,
        };
        world[j] = Some(m);
        m
    }
    let skinning: Vec<Mat4> = (0..joints.len())
        .map(|j| resolve(j, joints, local, &mut world) * bind[j].inverse())
        .collect();
    positions
        .iter()
        .enumerate()
        .map(|(v, p)| {
            influences
                .of(v)
                .map(|(j, w)| skinning[j as usize].transform_point3(*p) * w)
                .sum()
        })
        .collect()
}
