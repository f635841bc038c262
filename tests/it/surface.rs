//! Surface quality of every child, measured on the mesh (see
//! `kindred::mesh::quality`): on the head, roughness within 1.25x of the
//! roughest founder's, the 99th percentile of the edge-stretch excess at most
//! 0.3 (log ratio), and each eyeball within 1 mm of the founders' range of
//! eyeball-to-eyelid offsets. On both examples, in both expression modes, and
//! on a stress lineage whose founders are moved, turned and scaled against
//! each other.

use glam::{Quat, Vec3};
use kindred::lineage::Lineage;
use kindred::mesh::assets::{Assets, load_assets, model};
use kindred::mesh::model::Model;
use kindred::mesh::quality::{SurfaceProbe, quantile};
use kindred::mesh::{MeshFile, Topology};

use crate::support::{lineage_str, read};

/// Roughness may exceed the roughest founder's by this factor.
const ROUGHNESS_FACTOR: f32 = 1.25;
/// Limit on the 99th percentile of the stretch excess (log ratio).
const STRETCH_P99: f32 = 0.3;
/// How far (metres) an eyeball may sit outside the founders' range of
/// offsets from its eyelid ring, per axis.
const EYE_SLACK: f32 = 0.001;

/// Figures of one child.
pub struct Figures {
    id: String,
    roughness: f32,
    stretch_p99: f32,
    stretch_max: f32,
    eye_excess: f32,
}

/// Expresses every child of `lineage` with `model`: `(id, positions)`.
fn children(lineage: &Lineage, model: &Model) -> Vec<(String, Vec<Vec3>)> {
    let family = lineage.breed();
    let (mut pos, mut nor) = (Vec::new(), Vec::new());
    let mut out = Vec::new();
    for p in 0..lineage.pedigree.persons.len() {
        if lineage.pedigree.is_founder(p) {
            continue;
        }
        let phenotype = kindred::describe::express(lineage, &family.genotypes[p]);
        model.express(
            phenotype.sex,
            &phenotype.shapes,
            &lineage.alleles,
            &mut pos,
            &mut nor,
        );
        out.push((lineage.pedigree.persons[p].id.clone(), pos.clone()));
    }
    out
}

/// Measures each of `children` (`(id, positions)`) against the founders'
/// meshes `founders`; returns the founders' roughest value and each child's
/// figures.
pub fn measure(
    topology: &Topology,
    founders: &[&[Vec3]],
    children: &[(String, Vec<Vec3>)],
) -> (f32, Vec<Figures>) {
    assert!(
        founders.len() >= 2,
        "fixture: {} founder meshes",
        founders.len()
    );
    let probe = SurfaceProbe::new(topology, founders, &["eye".to_string()]);
    assert!(
        probe.head_vertices() > 1000,
        "fixture: only {} head vertices",
        probe.head_vertices()
    );
    assert_eq!(probe.eye_count(), 2, "fixture: two eyeballs expected");
    let roughest = founders
        .iter()
        .map(|m| probe.roughness(m).0)
        .fold(0f32, f32::max);
    // The founders' range of eye offsets, per eye and axis.
    let offsets: Vec<Vec<Vec3>> = founders.iter().map(|m| probe.eye_offsets(m)).collect();
    let lo: Vec<Vec3> = (0..2)
        .map(|e| offsets.iter().fold(Vec3::INFINITY, |a, o| a.min(o[e])))
        .collect();
    let hi: Vec<Vec3> = (0..2)
        .map(|e| offsets.iter().fold(Vec3::NEG_INFINITY, |a, o| a.max(o[e])))
        .collect();
    let figures = children
        .iter()
        .map(|(id, pos)| {
            let stretch = probe.stretch(pos);
            let eye_excess = probe
                .eye_offsets(pos)
                .iter()
                .enumerate()
                .map(|(e, o)| (lo[e] - *o).max(*o - hi[e]).max(Vec3::ZERO).max_element())
                .fold(0f32, f32::max);
            Figures {
                id: id.clone(),
                roughness: probe.roughness(pos).0,
                stretch_p99: quantile(&stretch, 0.99),
                stretch_max: stretch.last().copied().unwrap_or(0.0),
                eye_excess,
            }
        })
        .collect();
    (roughest, figures)
}

/// Asserts the limits on every child of `lineage`, printing the figures of
/// all of them.
fn assert_seamless(what: &str, lineage: &Lineage, model: &Model, founders: &[MeshFile]) {
    let meshes: Vec<&[Vec3]> = founders.iter().map(|f| f.positions.as_slice()).collect();
    let (roughest, figures) = measure(&model.topology, &meshes, &children(lineage, model));
    assert_figures(what, roughest, &figures);
}

/// Asserts the limits on every child's figures, printing all of them.
pub fn assert_figures(what: &str, roughest: f32, figures: &[Figures]) {
    assert!(!figures.is_empty(), "{what}: no children");
    let mut report = format!("{what}: roughest founder {roughest:.3}\n");
    let mut failures = Vec::new();
    for f in figures {
        report.push_str(&format!(
            "  {:8} roughness {:.3} ({:.2}x)  stretch p99 {:.4} max {:.3}  eyes +{:.2} mm\n",
            f.id,
            f.roughness,
            f.roughness / roughest,
            f.stretch_p99,
            f.stretch_max,
            f.eye_excess * 1000.0
        ));
        if f.roughness > ROUGHNESS_FACTOR * roughest {
            failures.push(format!(
                "{}: roughness {:.3} > {ROUGHNESS_FACTOR} x {roughest:.3}",
                f.id, f.roughness
            ));
        }
        if f.stretch_p99 > STRETCH_P99 {
            failures.push(format!(
                "{}: stretch p99 {:.4} > {STRETCH_P99}",
                f.id, f.stretch_p99
            ));
        }
        if f.eye_excess > EYE_SLACK {
            failures.push(format!(
                "{}: an eyeball sits {:.2} mm outside the founders' range of eyelid offsets (limit {} mm)",
                f.id,
                f.eye_excess * 1000.0,
                EYE_SLACK * 1000.0
            ));
        }
    }
    eprint!("{report}");
    assert!(
        failures.is_empty(),
        "{what}: {} failures:\n{}\n{report}",
        failures.len(),
        failures.join("\n")
    );
}

/// An example lineage with its `[mesh] expression` set to `mode`.
fn example(relative: &str, mode: &str) -> Lineage {
    let text = read(relative);
    assert!(
        text.contains("expression = \"region\""),
        "{relative} no longer sets expression = \"region\""
    );
    let text = text.replacen(
        "expression = \"region\"",
        &format!("expression = \"{mode}\""),
        1,
    );
    lineage_str(relative, &text)
}

fn assets(l: &Lineage) -> Assets {
    load_assets(l).unwrap_or_else(|p| panic!("founders load: {:?}", p[0].problem))
}

fn check_example(relative: &str, mode: &str) {
    let l = example(relative, mode);
    let a = assets(&l);
    let m = model(&l, &a).unwrap_or_else(|e| panic!("model builds: {e}"));
    assert_seamless(&format!("{relative} ({mode})"), &l, &m, &a.meshes);
}

#[test]
fn every_child_of_case1_is_seamless_in_region_mode() {
    check_example("examples/case1.toml", "region");
}

#[test]
fn every_child_of_case1_is_seamless_in_landmark_mode() {
    check_example("examples/case1.toml", "landmark");
}

#[test]
fn every_child_of_case2_is_seamless_in_region_mode() {
    check_example("examples/case2.toml", "region");
}

#[test]
fn every_child_of_case2_is_seamless_in_landmark_mode() {
    check_example("examples/case2.toml", "landmark");
}

/// Moves founder `k` of a lineage rigidly and scales it: a few cm, a few
/// degrees and a few per cent, different for every founder, about the
/// mesh's own origin (so the head moves more than the feet).
fn displaced(founder: &MeshFile, k: usize) -> MeshFile {
    let t = k as f32;
    let shift = Vec3::new(
        0.04 * (t * 1.7).sin(),
        0.05 * (t * 2.3).cos(),
        0.03 * (t * 0.9).sin(),
    );
    let turn = Quat::from_euler(
        glam::EulerRot::YXZ,
        (4.0 * (t * 1.3).sin()).to_radians(),
        (3.0 * (t * 0.7).cos()).to_radians(),
        (2.5 * (t * 1.9).sin()).to_radians(),
    );
    let scale = 1.0 + 0.04 * (t * 2.9).sin();
    let mut m = founder.clone();
    for p in &mut m.positions {
        *p = turn * (*p * scale) + shift;
    }
    if let Some(normals) = &mut m.normals {
        for n in normals {
            *n = turn * *n;
        }
    }
    m
}

/// The stress lineage: case1's people and genes, every founder moved,
/// turned and scaled against the others (on top of the MakeHuman founders'
/// own different statures).
fn stress(mode: &str) {
    let l = example("examples/case1.toml", mode);
    let mut a = assets(&l);
    a.meshes = a
        .meshes
        .iter()
        .enumerate()
        .map(|(k, f)| displaced(f, k))
        .collect();
    let m = model(&l, &a).unwrap_or_else(|e| panic!("model builds: {e}"));
    assert_seamless(&format!("stress lineage ({mode})"), &l, &m, &a.meshes);
}

#[test]
fn every_child_of_the_stress_lineage_is_seamless_in_region_mode() {
    stress("region");
}

#[test]
fn every_child_of_the_stress_lineage_is_seamless_in_landmark_mode() {
    stress("landmark");
}

// ------------------------------------------- what `kindred check` warns about

fn warnings(l: &Lineage) -> Vec<String> {
    let a = assets(l);
    let m = model(l, &a).unwrap_or_else(|e| panic!("model builds: {e}"));
    m.warnings.iter().map(ToString::to_string).collect()
}

/// case1 with its zones replaced by `regions` (inline `[region.*]` tables).
fn case1_with_regions(regions: &str) -> Lineage {
    with_regions("examples/case1.toml", "region", regions)
}

/// An example in expression `mode` with its zones replaced by `regions`.
fn with_regions(relative: &str, mode: &str, regions: &str) -> Lineage {
    let text = read(relative).replacen(
        "expression = \"region\"",
        &format!("expression = \"{mode}\""),
        1,
    );
    let without = text.replacen("regions = \"makehuman/regions.toml\"\n", "", 1);
    assert_ne!(
        without, text,
        "{relative} no longer names makehuman/regions.toml"
    );
    lineage_str(
        relative,
        &format!("{without}\n{regions}\n[region.body_shape]\nrest = true\n"),
    )
}

#[test]
fn check_warns_about_a_radius_in_the_wrong_unit() {
    // 1.5 mm where 1.5 cm was meant (a radius written for other units).
    let l = case1_with_regions(
        "[region.nose_width]\nlandmarks = [{ vertex = 12662 }]\nradius = 0.0015\n",
    );
    let w = warnings(&l);
    assert!(
        w.iter()
            .any(|w| w.contains("region.nose_width.landmarks[0]") && w.contains("holds only")),
        "{w:#?}"
    );
    let fine = case1_with_regions(
        "[region.nose_width]\nlandmarks = [{ vertex = 12662 }]\nradius = 0.015\n",
    );
    assert!(
        !warnings(&fine).iter().any(|w| w.contains("holds only")),
        "a 1.5 cm sphere on the nose is fine"
    );
}

#[test]
fn check_says_where_a_far_landmark_position_snapped() {
    let l = case1_with_regions(
        "[region.nose_protrusion]\nlandmarks = [{ vertex = 5512 }]\nradius = 0.022\n",
    );
    let a = assets(&l);
    let m = model(&l, &a).expect("model");
    let tip = (m.average(kindred::genetics::Sex::Female)[5512]
        + m.average(kindred::genetics::Sex::Male)[5512])
        * 0.5;
    let near = tip + Vec3::new(0.0, 0.0, 0.002);
    let far = tip + Vec3::new(0.0, 0.0, 0.03);
    let region = |p: Vec3| {
        format!(
            "[region.nose_protrusion]\nlandmarks = [{{ position = [{}, {}, {}] }}]\nradius = 0.022\n",
            p.x, p.y, p.z
        )
    };
    let w = warnings(&case1_with_regions(&region(far)));
    assert!(
        w.iter()
            .any(|w| w.contains("region.nose_protrusion.landmarks[0]")
                && w.contains("snaps to vertex")
                && w.contains("glTF: Y up, metres")),
        "{w:#?}"
    );
    let w = warnings(&case1_with_regions(&region(near)));
    assert!(!w.iter().any(|w| w.contains("snaps to vertex")), "{w:#?}");
}

#[test]
fn check_says_what_kindred_does_with_founders_placed_apart() {
    let w = warnings(&example("examples/case1.toml", "region"));
    // The Asian founders stand about 10 cm lower than the average at the face.
    let haruto = w
        .iter()
        .find(|w| w.contains("founder \"haruto\".mesh"))
        .unwrap_or_else(|| panic!("{w:#?}"));
    assert!(
        haruto.contains("more than the zone's radius") && haruto.contains("`rest` gene"),
        "{haruto}"
    );
}

#[test]
fn check_warns_when_landmark_features_would_fold_the_surface() {
    // wade's chin is 2.5x MakeHuman's wide-chin target: its lateral chin
    // points sit farther from the others' than a 2 cm sphere.
    let small =
        "[region.chin_width]\nlandmarks = [{ vertex = 12773 }, { vertex = 5625 }]\nradius = 0.02\n";
    let w = warnings(&with_regions("examples/case2.toml", "landmark", small));
    assert!(
        w.iter()
            .any(|w| w.contains("region.chin_width.landmarks[0]")
                && w.contains("\"wade\"")
                && w.contains("fold")),
        "{w:#?}"
    );
    assert!(
        !warnings(&with_regions("examples/case2.toml", "region", small))
            .iter()
            .any(|w| w.contains("fold")),
        "region mode does not fold"
    );
    // The examples' zones are sized so that no landmark folds.
    assert!(
        !warnings(&example("examples/case2.toml", "landmark"))
            .iter()
            .any(|w| w.contains("fold")),
        "examples/makehuman/regions.toml folds in landmark mode"
    );
}
