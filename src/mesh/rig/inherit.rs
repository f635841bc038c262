//! The lineage's rig model: what every child inherits beyond its surface.
//!
//! - **Skeleton.** Each joint's bind position is its regressor ([`fit`])
//!   applied to the child's own vertices, so a child's joints are the same
//!   genetic mix as its body; a joint that drives no vertex keeps its body
//!   founders' offset from its parent. Its orientation and scale are its body
//!   founders' (the `rest` gene's alleles; without one, every expressed
//!   shape allele's), blended by their weights (normalised quaternion mean),
//!   so a founder crossed with itself gets its own skeleton back.
//! - **Skin weights** are per vertex, so with one topology they carry over:
//!   a child takes its body founder's (the body allele of largest weight),
//!   which are everyone's when the founders share their weights (the usual
//!   case: one rig bound to one topology).
//! - **Blendshapes** (morph targets) are carried like local features: a
//!   target's delta is the body founders' delta, and in each local gene's
//!   zone the expressed allele's delta measured in its own frame and placed
//!   in the body's, `δ = Σ_b x_b δ_b + Σ_zones w (F̄ Σ_a y_a F_a⁻¹ δ_a − Σ_b
//!   x_b δ_b)` with `F` the zones' similarity frames of the expression model,
//!   so `jawOpen` opens the child's own mouth, at its own size. Deltas are
//!   sparse: only the vertices some founder's target moves.
//! - **Clips** play on every child: each clip comes from the first founder
//!   that has it and is retargeted to the child's rest pose (a joint's key is
//!   taken relative to the source founder's rest and applied to the child's:
//!   `q' = R_child R_src⁻¹ q`, `t' = t − t_src + t_child`, `s' = s ⊘ s_src ⊙
//!   s_child`), so a walk does not pull a child's bones to another body's
//!   lengths.

use glam::{Mat3, Mat3A, Mat4, Quat, Vec3, Vec3A};

use super::fit::{self, Regressor};
use super::{Animated, Clip, Influences, Interpolation, Joint, Rig, Transform, local_transforms};

/// A gene's expressed alleles as `(variant, weight)`.
pub type Mix = [(usize, f32)];

/// One local gene's zone as the rig sees it: its `(vertex, weight)` and,
/// per variant, the linear part of the variant's frame there.
pub struct ZoneFrames<'a> {
    /// `(vertex, weight)`, sorted by vertex.
    pub weights: &'a [(u32, f32)],
    /// Per variant: `scale · rotation` of its frame.
    pub linear: Vec<Mat3>,
}

/// Where a joint's bind position comes from.
#[derive(Clone, Debug)]
enum Placement {
    /// Its regressor on the child's vertices.
    Regressed(Regressor),
    /// Its body founders' offset from its parent (or, for a root, their
    /// position).
    Follows,
}

#[derive(Clone, Debug)]
struct SkinModel {
    joints: Vec<Joint>,
    /// Joints in an order where parents come first.
    order: Vec<u16>,
    placement: Vec<Placement>,
    /// Per variant, per joint: its bind transform.
    bind: Vec<Vec<Transform>>,
    /// Per variant, per joint: its rest transform relative to its parent.
    local: Vec<Vec<Transform>>,
    /// Distinct influences, and per variant which.
    influences: Vec<Influences>,
    variant_influences: Vec<usize>,
}

#[derive(Clone, Debug)]
struct TargetModel {
    /// The vertices some founder's target moves, increasing.
    support: Vec<u32>,
    /// The support entries some zone covers: `(entry, place in the union of
    /// all targets' supports)`; the others always take the body's delta.
    zoned: Vec<(u32, u32)>,
    /// Per variant: its delta on the support.
    values: Vec<Vec<Vec3>>,
}

/// Where the targets meet the zones: the union `U` of every target's
/// support, and per local zone its `(place in U, weight)`.
#[derive(Clone, Debug, Default)]
struct Blendshapes {
    union: Vec<u32>,
    zones: Vec<Vec<(u32, f32)>>,
    /// Per zone, per variant: the inverse of the linear part of its frame.
    inverse: Vec<Vec<Mat3>>,
}

/// Everything needed to give any individual of a lineage its rig.
#[derive(Clone, Debug)]
pub struct RigModel {
    skin: Option<SkinModel>,
    target_names: Vec<String>,
    targets: Vec<TargetModel>,
    /// Each clip once, with the variant it was taken from.
    clips: Vec<(Clip, usize)>,
    /// Per local zone, per variant: the linear part of its frame.
    frames: Vec<Vec<Mat3>>,
    blendshapes: Blendshapes,
}

/// One individual's rig, as written: reused from child to child.
#[derive(Clone, Debug, Default)]
pub struct RigPose {
    /// Per joint: its bind matrix in the mesh's coordinates.
    pub bind: Vec<Mat4>,
    /// Which of the model's distinct influences the individual has.
    pub influences: usize,
    /// Per target: its deltas on the target's support.
    pub targets: Vec<Vec<Vec3>>,
    /// The clips retargeted to the individual's rest pose.
    pub clips: Vec<Clip>,
    /// Per vertex of the targets' union: each variant's coefficient in the
    /// child's deltas there (reused from child to child).
    coefficients: Vec<Vec<(usize, Mat3A)>>,
}

/// `Σ x q` over a mix, each quaternion turned into the first one's
/// hemisphere, normalised.
fn blend_rotations(mix: &Mix, rotation: impl Fn(usize) -> Quat) -> Quat {
    let first = rotation(mix[0].0);
    let mut sum = glam::Vec4::ZERO;
    for &(b, x) in mix {
        let q = rotation(b);
        let q = if q.dot(first) < 0.0 { -q } else { q };
        sum += glam::Vec4::from(q) * x;
    }
    Quat::from_vec4(sum).normalize()
}

impl RigModel {
    /// Builds the rig model, or `None` when the founders carry no rig.
    /// `rigs[m]` and `positions[m]` are the distinct meshes' rigs and
    /// positions, `variant_mesh[f]` each variant's mesh, `zones` the local
    /// zones with their frames. The rigs must agree ([`super::compare`]).
    pub fn build(
        rigs: &[&Rig],
        positions: &[&[Vec3]],
        variant_mesh: &[usize],
        zones: &[ZoneFrames<'_>],
    ) -> Option<RigModel> {
        let first = rigs.first()?;
        if rigs.iter().all(|r| r.is_empty()) {
            return None;
        }
        let skin = first.skin.as_ref().map(|s| {
            let joints = s.joints.clone();
            let skins: Vec<&super::Skin> = rigs.iter().filter_map(|r| r.skin.as_ref()).collect();
            let bind_positions: Vec<Vec<Vec3>> = skins
                .iter()
                .map(|s| s.bind.iter().map(|b| b.w_axis.truncate()).collect())
                .collect();
            let influences: Vec<&Influences> = skins.iter().map(|s| &s.influences).collect();
            let parents: Vec<Option<u16>> = joints.iter().map(|j| j.parent).collect();
            let regressors = fit::regressors(positions, &bind_positions, &influences, &parents);
            let placement = regressors
                .into_iter()
                .map(|r| r.map_or(Placement::Follows, Placement::Regressed))
                .collect();
            let mut distinct: Vec<Influences> = Vec::new();
            let mut of_mesh = Vec::new();
            for skin in &skins {
                match distinct.iter().position(|d| *d == skin.influences) {
                    Some(i) => of_mesh.push(i),
                    None => {
                        of_mesh.push(distinct.len());
                        distinct.push(skin.influences.clone());
                    }
                }
            }
            SkinModel {
                order: parents_first(&joints),
                placement,
                bind: variant_mesh
                    .iter()
                    .map(|&m| skins[m].bind.iter().map(Transform::of).collect())
                    .collect(),
                local: variant_mesh
                    .iter()
                    .map(|&m| local_transforms(&joints, &skins[m].bind))
                    .collect(),
                variant_influences: variant_mesh.iter().map(|&m| of_mesh[m]).collect(),
                influences: distinct,
                joints,
            }
        });
        let target_names: Vec<String> = first.targets.iter().map(|t| t.name.clone()).collect();
        let mut targets: Vec<TargetModel> = (0..target_names.len())
            .map(|t| target_model(rigs, variant_mesh, t))
            .collect();
        let blendshapes = blendshapes(&mut targets, zones);
        let mut clips: Vec<(Clip, usize)> = Vec::new();
        for (variant, &m) in variant_mesh.iter().enumerate() {
            for clip in &rigs[m].clips {
                if !clips.iter().any(|(c, _)| c.name == clip.name) {
                    clips.push((clip.clone(), variant));
                }
            }
        }
        Some(RigModel {
            skin,
            target_names,
            targets,
            clips,
            frames: zones.iter().map(|z| z.linear.clone()).collect(),
            blendshapes,
        })
    }

    /// One line for `kindred check`: what every individual will carry.
    pub fn summary(&self) -> String {
        let skeleton = match &self.skin {
            Some(s) => {
                let driving = s
                    .placement
                    .iter()
                    .filter(|p| matches!(p, Placement::Regressed(_)))
                    .count();
                format!(
                    "{} joints ({driving} fitted to each body by the vertices they drive, {} placed by their parent), {} set{} of skin weights",
                    s.joints.len(),
                    s.joints.len() - driving,
                    s.influences.len(),
                    if s.influences.len() == 1 { "" } else { "s" }
                )
            }
            None => "no skeleton".to_string(),
        };
        let clips: Vec<&str> = self.clips.iter().map(|(c, _)| c.name.as_str()).collect();
        format!(
            "{skeleton}; {} morph targets; clips: {}",
            self.target_names.len(),
            if clips.is_empty() {
                "none".to_string()
            } else {
                clips.join(", ")
            }
        )
    }

    /// The skeleton, if the founders have a skin.
    pub fn joints(&self) -> Option<&[Joint]> {
        self.skin.as_ref().map(|s| s.joints.as_slice())
    }

    /// The morph targets' names.
    pub fn target_names(&self) -> &[String] {
        &self.target_names
    }

    /// Each target's support (the vertices it may move), in target order.
    pub fn supports(&self) -> impl Iterator<Item = &[u32]> {
        self.targets.iter().map(|t| t.support.as_slice())
    }

    /// The distinct skin influences a pose's `influences` indexes.
    pub fn influences(&self, index: usize) -> Option<&Influences> {
        self.skin.as_ref().and_then(|s| s.influences.get(index))
    }

    /// Feeds everything the rig writes to a hasher, for incremental builds.
    pub fn fingerprint<H: std::hash::Hasher>(&self, h: &mut H) {
        use std::hash::Hash;
        let bits = |v: Vec3| v.to_array().map(f32::to_bits);
        "rig: regressed joints, zone-carried targets, retargeted clips".hash(h);
        if let Some(s) = &self.skin {
            for j in &s.joints {
                (&j.name, j.parent).hash(h);
            }
            for p in &s.placement {
                match p {
                    Placement::Regressed(r) => {
                        for (v, x) in r {
                            (v, x.to_bits()).hash(h);
                        }
                    }
                    Placement::Follows => "follows".hash(h),
                }
            }
            for t in s.bind.iter().flatten() {
                (
                    bits(t.scale),
                    t.rotation.to_array().map(f32::to_bits),
                    bits(t.translation),
                )
                    .hash(h);
            }
            for set in s.influences.iter().flat_map(|i| &i.sets) {
                set.joints.hash(h);
                for w in &set.weights {
                    w.map(f32::to_bits).hash(h);
                }
            }
            s.variant_influences.hash(h);
        }
        self.target_names.hash(h);
        for t in &self.targets {
            t.support.hash(h);
            for v in t.values.iter().flatten() {
                bits(*v).hash(h);
            }
        }
        for z in &self.blendshapes.zones {
            for (u, w) in z {
                (u, w.to_bits()).hash(h);
            }
        }
        for m in self.frames.iter().flatten() {
            m.to_cols_array().map(f32::to_bits).hash(h);
        }
        for (clip, source) in &self.clips {
            (&clip.name, source).hash(h);
            for c in &clip.channels {
                format!("{:?}{:?}", c.target, c.interpolation).hash(h);
                for x in c.times.iter().chain(&c.values) {
                    x.to_bits().hash(h);
                }
            }
        }
    }

    /// A founder's own rig, as its file has it (its variant's bind pose,
    /// influences and deltas), with the clips retargeted to it.
    pub fn founder(&self, variant: usize, out: &mut RigPose) {
        if let Some(s) = &self.skin {
            out.bind.clear();
            out.bind
                .extend(s.bind[variant].iter().map(Transform::matrix));
            out.influences = s.variant_influences[variant];
        }
        out.targets.resize(self.targets.len(), Vec::new());
        for (t, target) in self.targets.iter().enumerate() {
            out.targets[t].clear();
            out.targets[t].extend_from_slice(&target.values[variant]);
        }
        self.retarget(out);
    }

    /// A child's rig: `body` its body founders' mix (never empty),
    /// `zone_mixes[z]` the mix expressed in local zone `z`, `positions` its
    /// expressed mesh.
    pub fn express(
        &self,
        body: &Mix,
        zone_mixes: &[Vec<(usize, f32)>],
        positions: &[Vec3],
        out: &mut RigPose,
    ) {
        if let Some(s) = &self.skin {
            let count = s.joints.len();
            let mut world = vec![Transform::of(&Mat4::IDENTITY); count];
            for &j in &s.order {
                let j = j as usize;
                let translation = match (&s.placement[j], s.joints[j].parent) {
                    (Placement::Regressed(r), _) => fit::apply(r, positions),
                    (Placement::Follows, Some(p)) => {
                        let offset: Vec3 = body
                            .iter()
                            .map(|&(b, x)| {
                                (s.bind[b][j].translation - s.bind[b][p as usize].translation) * x
                            })
                            .sum();
                        world[p as usize].translation + offset
                    }
                    (Placement::Follows, None) => body
                        .iter()
                        .map(|&(b, x)| s.bind[b][j].translation * x)
                        .sum(),
                };
                world[j] = Transform {
                    scale: body.iter().map(|&(b, x)| s.bind[b][j].scale * x).sum(),
                    rotation: blend_rotations(body, |b| s.bind[b][j].rotation),
                    translation,
                };
            }
            out.bind.clear();
            out.bind.extend(world.iter().map(Transform::matrix));
            let heaviest = body
                .iter()
                .fold(body[0], |best, &m| if m.1 > best.1 { m } else { best });
            out.influences = s.variant_influences[heaviest.0];
        }
        let touched = self.coefficients(body, zone_mixes, &mut out.coefficients);
        out.targets.resize(self.targets.len(), Vec::new());
        for (t, target) in self.targets.iter().enumerate() {
            let values = &mut out.targets[t];
            // The body's delta everywhere (one founder's: a copy), then the
            // vertices of the zones that differ from the body.
            values.clear();
            match body {
                [(b, x)] if *x == 1.0 => values.extend_from_slice(&target.values[*b]),
                _ => {
                    values.resize(target.support.len(), Vec3::ZERO);
                    for &(b, x) in body {
                        for (o, d) in values.iter_mut().zip(&target.values[b]) {
                            *o += *d * x;
                        }
                    }
                }
            }
            if !touched {
                continue;
            }
            for &(k, u) in &target.zoned {
                let slots = &out.coefficients[u as usize];
                if slots.is_empty() {
                    continue;
                }
                let k = k as usize;
                values[k] = slots
                    .iter()
                    .fold(Vec3A::ZERO, |d, (f, c)| {
                        d + *c * Vec3A::from(target.values[*f][k])
                    })
                    .into();
            }
        }
        self.retarget(out);
    }

    /// Per vertex of the targets' union, each variant's coefficient in a
    /// child's deltas: `δ(v) = Σ_f C_f(v) δ_f(v)`, the same for every target.
    /// Outside the zones whose alleles differ from the body's, `C_b = x_b I`
    /// for the body variants (left empty here: the body's delta is taken
    /// whole); in such a zone of weight `w` the body's part gives way to the
    /// alleles' features placed in the body's frame: `C_b −= w x_b I` and
    /// `C_a += w y_a F̄ F_a⁻¹`, `F̄ = Σ_b x_b F_b`. Returns whether any zone
    /// differs.
    fn coefficients(
        &self,
        body: &Mix,
        zone_mixes: &[Vec<(usize, f32)>],
        out: &mut Vec<Vec<(usize, Mat3A)>>,
    ) -> bool {
        let shapes = &self.blendshapes;
        out.resize(shapes.union.len(), Vec::new());
        for c in out.iter_mut() {
            c.clear();
        }
        fn add(c: &mut Vec<(usize, Mat3A)>, f: usize, m: Mat3A) {
            match c.iter_mut().find(|(g, _)| *g == f) {
                Some(slot) => slot.1 += m,
                None => c.push((f, m)),
            }
        }
        let mut touched = false;
        for (z, entries) in shapes.zones.iter().enumerate() {
            let alleles = &zone_mixes[z];
            if entries.is_empty() || alleles.as_slice() == body {
                continue;
            }
            touched = true;
            let linear: Mat3 = body
                .iter()
                .fold(Mat3::ZERO, |l, &(b, x)| l + self.frames[z][b] * x);
            let placed: Vec<(usize, Mat3A)> = alleles
                .iter()
                .map(|&(a, y)| (a, Mat3A::from(linear * shapes.inverse[z][a] * y)))
                .collect();
            for &(u, w) in entries {
                let c = &mut out[u as usize];
                if c.is_empty() {
                    // A vertex a differing zone reaches: its body part first.
                    c.extend(
                        body.iter()
                            .map(|&(b, x)| (b, Mat3A::from_diagonal(Vec3::splat(x)))),
                    );
                }
                for &(b, x) in body {
                    add(c, b, Mat3A::from_diagonal(Vec3::splat(-w * x)));
                }
                for &(a, m) in &placed {
                    add(c, a, m * w);
                }
            }
        }
        touched
    }

    /// The clips, retargeted from their source founders' rest pose to the
    /// pose's (`out.bind`).
    fn retarget(&self, out: &mut RigPose) {
        out.clips.clear();
        let rest = self
            .skin
            .as_ref()
            .map(|s| local_transforms(&s.joints, &out.bind));
        for (clip, source) in &self.clips {
            let mut clip = clip.clone();
            if let (Some(s), Some(rest)) = (&self.skin, &rest) {
                for channel in &mut clip.channels {
                    retarget_channel(channel, &s.local[*source], rest);
                }
            }
            out.clips.push(clip);
        }
    }
}

/// One channel's keys moved from the source's rest pose to `rest`.
fn retarget_channel(channel: &mut super::Channel, source: &[Transform], rest: &[Transform]) {
    let cubic = channel.interpolation == Interpolation::CubicSpline;
    // Per key, which of its elements are values (tangents are derivatives:
    // an offset does not change them, a linear map does).
    let is_value = |e: usize| !cubic || e % 3 == 1;
    match channel.target {
        Animated::Translation(j) => {
            let (from, to) = (source[j as usize].translation, rest[j as usize].translation);
            if from == to {
                return;
            }
            for (e, v) in channel.values.chunks_exact_mut(3).enumerate() {
                if is_value(e) {
                    let moved = Vec3::from_slice(v) - from + to;
                    v.copy_from_slice(&moved.to_array());
                }
            }
        }
        Animated::Rotation(j) => {
            let (from, to) = (source[j as usize].rotation, rest[j as usize].rotation);
            if from == to {
                return;
            }
            let turn = to * from.inverse();
            for v in channel.values.chunks_exact_mut(4) {
                let q = turn * Quat::from_slice(v);
                v.copy_from_slice(&q.to_array());
            }
        }
        Animated::Scale(j) => {
            let (from, to) = (source[j as usize].scale, rest[j as usize].scale);
            if from == to {
                return;
            }
            let ratio = to / from;
            for v in channel.values.chunks_exact_mut(3) {
                let s = Vec3::from_slice(v) * ratio;
                v.copy_from_slice(&s.to_array());
            }
        }
        Animated::Weights => {}
    }
}

/// The joints ordered so that each comes after its parent.
fn parents_first(joints: &[Joint]) -> Vec<u16> {
    let mut placed = vec![false; joints.len()];
    let mut order = Vec::with_capacity(joints.len());
    while order.len() < joints.len() {
        let before = order.len();
        for (j, joint) in joints.iter().enumerate() {
            if !placed[j] && joint.parent.is_none_or(|p| placed[p as usize]) {
                placed[j] = true;
                order.push(j as u16);
            }
        }
        if order.len() == before {
            // A cycle cannot come from a glTF node tree; place the rest as
            // they are rather than loop.
            order.extend((0..joints.len() as u16).filter(|&j| !placed[j as usize]));
            break;
        }
    }
    order
}

/// Target `t` over the variants: its support and each variant's delta on it
/// (its places in the union are set by [`blendshapes`]).
fn target_model(rigs: &[&Rig], variant_mesh: &[usize], t: usize) -> TargetModel {
    let mut support: Vec<u32> = rigs
        .iter()
        .filter_map(|r| r.targets.get(t))
        .flat_map(|target| target.delta.indices.iter().flatten().copied())
        .collect();
    support.sort_unstable();
    support.dedup();
    let dense = |m: usize| -> Vec<Vec3> {
        let mut values = vec![Vec3::ZERO; support.len()];
        if let Some(target) = rigs[m].targets.get(t) {
            let indices = target.delta.indices.iter().flatten();
            for (&i, d) in indices.zip(&target.delta.values) {
                if let Ok(k) = support.binary_search(&i) {
                    values[k] = *d;
                }
            }
        }
        values
    };
    let values = variant_mesh.iter().map(|&m| dense(m)).collect();
    TargetModel {
        zoned: Vec::new(),
        support,
        values,
    }
}

/// The union of the targets' supports, each target's places in it, and
/// where the zones meet it.
fn blendshapes(targets: &mut [TargetModel], zones: &[ZoneFrames<'_>]) -> Blendshapes {
    let mut union: Vec<u32> = targets
        .iter()
        .flat_map(|t| t.support.iter().copied())
        .collect();
    union.sort_unstable();
    union.dedup();
    let place = |v: u32| union.binary_search(&v).ok().map(|u| u as u32);
    let mut zoned = vec![false; union.len()];
    for z in zones {
        for &(v, _) in z.weights {
            if let Some(u) = place(v) {
                zoned[u as usize] = true;
            }
        }
    }
    for t in targets.iter_mut() {
        t.zoned = t
            .support
            .iter()
            .enumerate()
            .filter_map(|(k, &v)| {
                place(v)
                    .filter(|&u| zoned[u as usize])
                    .map(|u| (k as u32, u))
            })
            .collect();
    }
    let zone_entries = zones
        .iter()
        .map(|z| {
            z.weights
                .iter()
                .filter_map(|&(v, w)| Some((place(v)?, w)))
                .collect()
        })
        .collect();
    let inverse = zones
        .iter()
        .map(|z| z.linear.iter().map(|l| l.inverse()).collect())
        .collect();
    Blendshapes {
        zones: zone_entries,
        inverse,
        union,
    }
}
