//! The rigged example (examples/case3.toml) posed and expressive: every
//! founder and every child gets the same clip frames by linear blend
//! skinning, or one blendshape at weight 1, and the surface measures of
//! `surface.rs` (head roughness, edge stretch against the founders' range,
//! eyes in their lids) hold on the posed and expressive meshes as they do at
//! rest. Also: a founder crossed with itself gets its own skeleton and
//! blendshapes back on the real data, and every child's joints sit where
//! their vertices are, as the founders' do.

use glam::Vec3;
use kindred::lineage::Lineage;
use kindred::mesh::assets::{load_assets, model};
use kindred::mesh::model::Model;
use kindred::mesh::rig::{RigPose, pose};

use crate::support::{lineage, person};
use crate::surface::{assert_figures, measure};

/// Each individual of case3 as `(id, founder, positions, rig)`.
struct Family {
    lineage: Lineage,
    model: Model,
    people: Vec<(String, bool, Vec<Vec3>, RigPose)>,
}

fn case3() -> Family {
    let l = lineage("examples/case3.toml");
    let assets = load_assets(&l).unwrap_or_else(|p| panic!("founders load: {:?}", p[0].problem));
    let m = model(&l, &assets).unwrap_or_else(|e| panic!("model builds: {e}"));
    let family = l.breed();
    let mut people = Vec::new();
    for p in 0..l.pedigree.persons.len() {
        let id = l.pedigree.persons[p].id.clone();
        let mut rig = RigPose::default();
        if l.pedigree.is_founder(p) {
            assert!(m.founder_rig(p, &mut rig), "case3's founders are rigged");
            people.push((id, true, m.founder(p).0.to_vec(), rig));
        } else {
            let phenotype = kindred::describe::express(&l, &family.genotypes[p]);
            let (mut pos, mut nor) = (Vec::new(), Vec::new());
            m.express(
                phenotype.sex,
                &phenotype.shapes,
                &l.alleles,
                &mut pos,
                &mut nor,
            );
            assert!(m.express_rig(&phenotype.shapes, &l.alleles, &pos, &mut rig));
            people.push((id, false, pos, rig));
        }
    }
    Family {
        lineage: l,
        model: m,
        people,
    }
}

/// An individual's mesh with target `target` at weight 1 (if any), posed by
/// `clip` at `time` (if any).
fn shaped(
    f: &Family,
    positions: &[Vec3],
    rig: &RigPose,
    clip: Option<(&str, f32)>,
    target: Option<usize>,
) -> Vec<Vec3> {
    let model = f.model.rig().expect("rigged");
    let mut out = positions.to_vec();
    if let Some(t) = target {
        let support = model.supports().nth(t).expect("target");
        for (&v, d) in support.iter().zip(&rig.targets[t]) {
            out[v as usize] += *d;
        }
    }
    let Some((name, time)) = clip else {
        return out;
    };
    let joints = model.joints().expect("a skeleton");
    let clip = rig
        .clips
        .iter()
        .find(|c| c.name == name)
        .unwrap_or_else(|| panic!("no clip {name}"));
    let (local, weights) = pose::clip_pose(joints, &rig.bind, clip, time, rig.targets.len());
    if let Some(weights) = weights {
        for (t, w) in weights.iter().enumerate().filter(|(_, w)| **w != 0.0) {
            let support = model.supports().nth(t).expect("target");
            for (&v, d) in support.iter().zip(&rig.targets[t]) {
                out[v as usize] += *d * *w;
            }
        }
    }
    let influences = model.influences(rig.influences).expect("influences");
    pose::skin(&out, joints, &rig.bind, &local, influences)
}

/// Measures every child against the founders, all shaped alike.
fn check(f: &Family, what: &str, clip: Option<(&str, f32)>, target: Option<usize>) {
    let all: Vec<(String, bool, Vec<Vec3>)> = f
        .people
        .iter()
        .map(|(id, founder, pos, rig)| (id.clone(), *founder, shaped(f, pos, rig, clip, target)))
        .collect();
    let founders: Vec<&[Vec3]> = all.iter().filter(|p| p.1).map(|p| p.2.as_slice()).collect();
    let children: Vec<(String, Vec<Vec3>)> = all
        .iter()
        .filter(|p| !p.1)
        .map(|p| (p.0.clone(), p.2.clone()))
        .collect();
    let (roughest, figures) = measure(&f.model.topology, &founders, &children);
    assert_figures(what, roughest, &figures);
}

#[test]
fn every_child_of_case3_is_seamless_at_rest_and_posed() {
    let f = case3();
    check(&f, "case3 at rest", None, None);
    check(&f, "case3 waving (1.0 s)", Some(("wave", 1.0)), None);
    check(&f, "case3 walking (0.25 s)", Some(("walk", 0.25)), None);
    check(&f, "case3 smiling (0.75 s)", Some(("smile", 0.75)), None);
}

#[test]
fn every_child_of_case3_is_seamless_with_each_blendshape() {
    let f = case3();
    let names = f.model.rig().expect("rigged").target_names().to_vec();
    assert_eq!(names.len(), 52, "the 52 ARKit face units");
    for (t, name) in names.iter().enumerate() {
        check(&f, &format!("case3 with {name} = 1"), None, Some(t));
    }
}

#[test]
fn case3_founders_crossed_with_themselves_get_their_skeletons_and_blendshapes_back() {
    let f = case3();
    let l = &f.lineage;
    let mut rig = RigPose::default();
    let (mut pos, mut nor) = (Vec::new(), Vec::new());
    for (id, founder, own, own_rig) in f.people.iter().filter(|p| p.1) {
        assert!(*founder);
        let p = person(l, id);
        let shapes = crate::mesh::homozygous(l, id);
        let sex = crate::mesh::founder_sex(l, id);
        f.model
            .express(sex, &shapes, &l.alleles, &mut pos, &mut nor);
        f.model.express_rig(&shapes, &l.alleles, &pos, &mut rig);
        let diagonal = crate::mesh::bbox_diagonal(own);
        let worst_joint = rig
            .bind
            .iter()
            .zip(&own_rig.bind)
            .map(|(a, b)| a.w_axis.truncate().distance(b.w_axis.truncate()))
            .fold(0f32, f32::max);
        assert!(
            worst_joint < 1e-5 * diagonal,
            "{id} x {id}: a joint is {worst_joint} m from the founder's (diagonal {diagonal}, person {p})"
        );
        let worst_axes = rig
            .bind
            .iter()
            .zip(&own_rig.bind)
            .map(|(a, b)| {
                (glam::Mat3::from_mat4(*a) - glam::Mat3::from_mat4(*b))
                    .abs()
                    .to_cols_array()
                    .into_iter()
                    .fold(0f32, f32::max)
            })
            .fold(0f32, f32::max);
        assert!(
            worst_axes < 1e-5,
            "{id} x {id}: joint axes differ by {worst_axes}"
        );
        let worst_delta = rig
            .targets
            .iter()
            .zip(&own_rig.targets)
            .flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| x.distance(*y)))
            .fold(0f32, f32::max);
        assert!(
            worst_delta < 1e-5 * diagonal,
            "{id} x {id}: a blendshape delta is {worst_delta} m from the founder's"
        );
        assert_eq!(rig.influences, own_rig.influences, "{id}: skin weights");
    }
}

#[test]
fn case3_childrens_joints_sit_where_their_vertices_are_as_the_founders_do() {
    let f = case3();
    let model = f.model.rig().expect("rigged");
    let joints = model.joints().expect("skeleton");
    // The weight centroid of the vertices each joint drives.
    let centroid = |pos: &[Vec3], rig: &RigPose, j: usize| -> Option<Vec3> {
        let inf = model.influences(rig.influences)?;
        let (mut sum, mut total) = (Vec3::ZERO, 0f32);
        for (v, p) in pos.iter().enumerate() {
            for (k, w) in inf.of(v) {
                if usize::from(k) == j {
                    sum += *p * w;
                    total += w;
                }
            }
        }
        (total > 0.0).then(|| sum / total)
    };
    // The distance to that centroid in units of the vertices' own spread
    // (their weighted RMS distance from it), so a smaller body with smaller
    // bones compares with larger founders.
    let distance = |pos: &[Vec3], rig: &RigPose, j: usize| -> Option<f32> {
        let c = centroid(pos, rig, j)?;
        let inf = model.influences(rig.influences)?;
        let (mut spread, mut total) = (0f32, 0f32);
        for (v, p) in pos.iter().enumerate() {
            for (k, w) in inf.of(v) {
                if usize::from(k) == j {
                    spread += p.distance_squared(c) * w;
                    total += w;
                }
            }
        }
        Some(c.distance(rig.bind[j].w_axis.truncate()) / (spread / total).sqrt())
    };
    // Children's bodies are mixes of the founders' in either sex's form, so
    // they may fall a little outside the founders' range; a joint left at a
    // founder's place, or regressed from the wrong vertices, falls far out.
    const BAND: f32 = 0.10;
    let mut report = Vec::new();
    let mut worst = 0f32;
    for (j, joint) in joints.iter().enumerate() {
        let range = f
            .people
            .iter()
            .filter(|p| p.1)
            .filter_map(|p| distance(&p.2, &p.3, j))
            .fold((f32::INFINITY, 0f32), |(lo, hi), d| (lo.min(d), hi.max(d)));
        if range.0 == f32::INFINITY {
            continue; // drives no vertex (Root)
        }
        for (id, _, pos, rig) in f.people.iter().filter(|p| !p.1) {
            let d = distance(pos, rig, j).expect("children share the weights");
            let out = (range.0 / d).max(d / range.1).max(1.0) - 1.0;
            worst = worst.max(out);
            assert!(
                out <= BAND,
                "{id}: joint {} is {d:.4} spreads from its vertices' centroid; the founders' are {:.4}..{:.4} (more than {BAND} out)",
                joint.name,
                range.0,
                range.1
            );
        }
        report.push(format!("{} {:.4}..{:.4}", joint.name, range.0, range.1));
    }
    eprintln!(
        "worst child outside the founders' range: {:.1} %",
        worst * 100.0
    );
    eprintln!("founders' joint-to-centroid ranges: {}", report.join(", "));
}

#[test]
fn every_glb_of_case3_passes_the_validator_without_warnings_and_carries_the_rig() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("case3");
    let r = crate::support::kindred(&[
        "run",
        "-q",
        "examples/case3.toml",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let mut files: Vec<_> = std::fs::read_dir(out.join("individuals"))
        .expect("individuals")
        .flatten()
        .map(|e| e.path())
        .collect();
    files.sort();
    assert_eq!(files.len(), 15);
    for report in crate::mesh::rig::validate(&files) {
        assert_eq!(report["errors"], 0, "{report}");
        assert_eq!(report["warnings"], 0, "{report}");
    }
    for f in &files {
        let mesh = kindred::mesh::glb::read_file(f).unwrap_or_else(|e| panic!("{}", e.message()));
        assert_eq!(
            mesh.rig.skin.as_ref().map(|s| s.joints.len()),
            Some(53),
            "{}",
            f.display()
        );
        assert_eq!(mesh.rig.targets.len(), 52, "{}", f.display());
        let clips: Vec<&str> = mesh.rig.clips.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(clips, ["smile", "walk", "wave"], "{}", f.display());
    }
}
