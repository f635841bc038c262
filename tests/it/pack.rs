//! Crowd packs: every individual evaluated from the pack (base + Σ weight ×
//! target, as an engine does) equals its own expression within 1e-5 of the
//! bounding-box diagonal, in both expression modes, with blended normals,
//! on founders moved apart, and read back from the GLB files `kindred run
//! --pack` writes (checked against the GLBs of a plain `kindred run`, by the
//! Khronos validator, and as three.js's GLTFLoader morphs them).

use std::path::Path;
use std::process::Command;

use glam::{Quat, Vec3};
use kindred::lineage::Lineage;
use kindred::mesh::MeshFile;
use kindred::mesh::assets::{load_assets, model};
use kindred::mesh::regions::bounding_diagonal;
use kindred::pack::{PART_SIZE, Pack, terms};
use serde_json::Value;

use crate::support::{kindred, lineage_str, read, root};

/// The largest position deviation allowed, as a share of the diagonal.
const TOLERANCE: f32 = 1e-5;

/// Worst deviations over a lineage: positions (share of the diagonal) and
/// normals (1 − cos of the angle).
#[derive(Debug, Default)]
struct Worst {
    position: f32,
    normal: f32,
    /// Share of (individual, vertex) whose normal is more than 5° off.
    off_5_degrees: f64,
    /// Mean angle between pack and expressed normals, in degrees.
    mean_degrees: f64,
}

fn variant(relative: &str, mode: &str, normals: &str) -> Lineage {
    let text = read(relative);
    assert!(text.contains("expression = \"region\""), "{relative}");
    let text = text.replacen(
        "expression = \"region\"",
        &format!("expression = \"{mode}\"\nnormals = \"{normals}\""),
        1,
    );
    lineage_str(relative, &text)
}

/// A founder moved, turned and scaled (as in surface.rs's stress lineage).
fn displaced(founder: &MeshFile, k: usize) -> MeshFile {
    let t = k as f32 + 1.0;
    let shift = Vec3::new(
        0.04 * (t * 1.7).sin(),
        0.05 * (t * 2.3).cos(),
        0.03 * t.sin(),
    );
    let turn = Quat::from_euler(
        glam::EulerRot::YXZ,
        (4.0 * (t * 1.3).sin()).to_radians(),
        (3.0 * (t * 0.7).cos()).to_radians(),
        0.0,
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

/// What [`compare`] found besides the deviations.
#[derive(Debug)]
struct Shape {
    /// Targets of the lineage.
    targets: usize,
    /// Parts, and the most targets one part holds.
    parts: usize,
    widest: usize,
}

/// Evaluates everyone from the part of the pack that holds it and compares
/// with `express` (or the founder's own mesh); checks that the parts hold
/// everyone once, at most `part_size` each, and exactly the targets their
/// individuals use.
fn compare(l: &Lineage, stress: bool, part_size: usize) -> (Worst, Shape) {
    let mut assets = load_assets(l).unwrap_or_else(|p| panic!("{:?}", p[0].problem));
    if stress {
        assets.meshes = assets
            .meshes
            .iter()
            .enumerate()
            .map(|(k, f)| displaced(f, k))
            .collect();
    }
    let m = model(l, &assets).unwrap_or_else(|e| panic!("model: {e}"));
    let family = l.breed();
    let pack = Pack::new(l, &m, &family, part_size);
    let diagonal = bounding_diagonal(m.average(kindred::genetics::Sex::Female));
    let (mut pos, mut nor, mut ep, mut en) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut worst = Worst::default();
    let (mut sum_degrees, mut off, mut seen) = (0f64, 0u64, 0u64);
    let mut held = vec![0usize; l.pedigree.persons.len()];
    let mut widest = 0;
    for (k, plan) in pack.plan.parts.iter().enumerate() {
        assert!(
            !plan.members.is_empty() && plan.members.len() <= part_size,
            "part {k}: {} individuals, at most {part_size}",
            plan.members.len()
        );
        assert!(plan.members.is_sorted(), "part {k}: nodes in lineage order");
        let part = pack.part(l, &m, &family, k);
        widest = widest.max(part.morphs.targets.len());
        let mut used = std::collections::BTreeSet::new();
        for &p in &plan.members {
            let p = p as usize;
            held[p] += 1;
            assert_eq!(pack.plan.part_of(p), k, "person {p}'s part");
            let terms = terms(l, &m, &family, p);
            used.extend(terms.iter().map(|t| t.0));
            let weights = part
                .morphs
                .weights(&terms)
                .expect("the part has every key its individuals use");
            part.morphs.evaluate(&weights, &mut ep, &mut en);
            let (want_p, want_n): (&[Vec3], &[Vec3]) = if l.pedigree.is_founder(p) {
                m.founder(p)
            } else {
                let ph = kindred::describe::express(l, &family.genotypes[p]);
                m.express(ph.sex, &ph.shapes, &l.alleles, &mut pos, &mut nor);
                (&pos, &nor)
            };
            for (a, b) in ep.iter().zip(want_p) {
                worst.position = worst.position.max(a.distance(*b) / diagonal);
            }
            for (a, b) in en.iter().zip(want_n) {
                assert!(
                    a.is_finite() && b.is_finite(),
                    "normal of person {p}: pack {a}, expressed {b}"
                );
                let cos = a.dot(*b).clamp(-1.0, 1.0);
                worst.normal = worst.normal.max(1.0 - cos);
                let degrees = f64::from(cos).acos().to_degrees();
                sum_degrees += degrees;
                off += u64::from(degrees > 5.0);
                seen += 1;
            }
        }
        let keys: Vec<_> = part.morphs.targets.iter().map(|t| t.key).collect();
        assert_eq!(
            keys,
            used.into_iter().collect::<Vec<_>>(),
            "part {k} holds exactly the targets its individuals use"
        );
    }
    assert!(held.iter().all(|&h| h == 1), "everyone in exactly one part");
    worst.off_5_degrees = off as f64 / seen as f64;
    worst.mean_degrees = sum_degrees / seen as f64;
    let shape = Shape {
        targets: pack.morphs.targets.len(),
        parts: pack.plan.parts.len(),
        widest,
    };
    (worst, shape)
}

fn check(relative: &str, mode: &str, normals: &str, stress: bool) -> Worst {
    let l = variant(relative, mode, normals);
    let (worst, shape) = compare(&l, stress, PART_SIZE);
    eprintln!("{relative} {mode} {normals} stress={stress}: {shape:?}, {worst:?}");
    assert_eq!(shape.parts, 1, "a small lineage is one part");
    assert!(
        worst.position <= TOLERANCE,
        "{relative} ({mode}, {normals}): a pack position is {} of the diagonal off its expression",
        worst.position
    );
    if normals == "recompute" {
        // Recomputed normals are not linear in the weights: per-target
        // normal deltas approximate them. Measured (docs/pack.md): a mean of
        // 0.11°–0.42° and 0.3–1.6 % of vertices more than 5° off, at folds.
        assert!(
            worst.mean_degrees < 0.5 && worst.off_5_degrees < 0.02,
            "{relative} ({mode}): normals {worst:?}"
        );
    }
    worst
}

#[test]
fn pack_positions_equal_expression_for_case1_in_region_mode() {
    check("examples/case1.toml", "region", "recompute", false);
}

#[test]
fn pack_positions_equal_expression_for_case2_in_region_mode() {
    check("examples/case2.toml", "region", "recompute", false);
}

#[test]
fn pack_positions_equal_expression_in_landmark_mode() {
    check("examples/case1.toml", "landmark", "recompute", false);
    check("examples/case2.toml", "landmark", "recompute", false);
}

#[test]
fn pack_blended_normals_equal_expression() {
    let w = check("examples/case1.toml", "region", "blend", false);
    assert!(w.normal < 1e-5, "blended normals are linear: {w:?}");
}

#[test]
fn pack_equals_expression_over_a_generated_lineage_with_incomplete_dominance() {
    // scripts/make_lineage.py: 11 founders, every body and zone mixed with
    // drawn weights (incomplete dominance), as in the million of docs/pack.md.
    let file = root().join("target/test-lineages/pack/n1200.toml");
    let status = Command::new("python3")
        .arg(root().join("scripts/make_lineage.py"))
        .arg("1200")
        .arg(&file)
        .status()
        .expect("python3 runs");
    assert!(status.success(), "make_lineage.py");
    let text = std::fs::read_to_string(&file).expect("generated lineage");
    assert!(
        text.contains("mode = \"incomplete\""),
        "the generated lineage mixes alleles"
    );
    let l = kindred::config::load(&file).unwrap_or_else(|e| panic!("{e}"));
    let (worst, shape) = compare(&l, false, PART_SIZE);
    eprintln!("generated n1200: {shape:?}, {worst:?}");
    assert!(
        shape.targets > 300,
        "many (body, allele) pairs occur: {shape:?}"
    );
    assert!(worst.position <= TOLERANCE, "{worst:?}");
    assert!(
        worst.mean_degrees < 0.5 && worst.off_5_degrees < 0.02,
        "{worst:?}"
    );
}

#[test]
fn parts_taken_class_by_class_hold_only_their_targets_and_stay_exact() {
    // Parts of at most 4: case2's individuals go into several parts, body
    // class by body class, each holding only what its individuals use.
    let l = variant("examples/case2.toml", "region", "recompute");
    let (worst, shape) = compare(&l, false, 4);
    eprintln!("case2 in parts of 4: {shape:?}, {worst:?}");
    assert!(shape.parts >= l.pedigree.persons.len() / 4, "{shape:?}");
    assert!(
        shape.widest < shape.targets,
        "no part holds every target: {shape:?}"
    );
    assert!(worst.position <= TOLERANCE, "{worst:?}");
}

#[test]
fn pack_equals_expression_on_founders_moved_apart() {
    check("examples/case1.toml", "region", "recompute", true);
    check("examples/case1.toml", "landmark", "recompute", true);
}

/// Positions of every primitive of a node's mesh evaluated from a GLB, as an
/// engine does: `base + Σ weight × target` (sparse accessors decoded by the
/// `gltf` crate).
fn evaluate_node(node: &gltf::Node<'_>, buffers: &[gltf::buffer::Data]) -> Vec<Vec3> {
    let mesh = node.mesh().expect("node has a mesh");
    let weights = node.weights().expect("node has weights").to_vec();
    let mut out = Vec::new();
    for prim in mesh.primitives() {
        let reader = prim.reader(|b| Some(&buffers[b.index()]));
        let mut positions: Vec<Vec3> = reader
            .read_positions()
            .expect("positions")
            .map(Vec3::from)
            .collect();
        let targets: Vec<_> = reader.read_morph_targets().collect();
        assert_eq!(targets.len(), weights.len(), "one weight per target");
        for ((p, _, _), w) in targets.into_iter().zip(&weights) {
            if *w == 0.0 {
                continue;
            }
            for (v, d) in positions.iter_mut().zip(p.expect("position target")) {
                *v += Vec3::from(d) * *w;
            }
        }
        out.extend(positions);
    }
    out
}

#[test]
fn packs_written_by_run_equal_the_individual_glbs_and_pass_the_validator() {
    let dir = tempfile::tempdir().expect("tempdir");
    // case2 also in parts of at most 5 individuals, taken class by class.
    for (case, part_size) in [("case1", None), ("case2", None), ("case2", Some("5"))] {
        let lineage = format!("examples/{case}.toml");
        let glbs = dir.path().join(format!("{case}-glb"));
        let packed = dir
            .path()
            .join(format!("{case}-pack-{}", part_size.unwrap_or("all")));
        if !glbs.exists() {
            let r = kindred(&[
                "run",
                &lineage,
                "--quiet",
                "--out",
                glbs.to_str().expect("utf-8"),
            ]);
            assert_eq!(r.code, 0, "{}", r.stderr);
        }
        let mut args = vec![
            "run",
            &lineage,
            "--quiet",
            "--pack",
            "--out",
            packed.to_str().expect("utf-8"),
        ];
        if let Some(n) = part_size {
            args.extend(["--part-size", n]);
        }
        let r = kindred(&args);
        assert_eq!(r.code, 0, "{}", r.stderr);
        assert!(
            !packed.join("individuals").exists(),
            "a pack has no individuals/"
        );

        let manifest: Value = serde_json::from_str(
            &std::fs::read_to_string(packed.join("manifest.json")).expect("manifest"),
        )
        .expect("manifest JSON");
        let people = manifest["individuals"].as_array().expect("individuals");
        // Each part's people, in manifest (lineage) order.
        let mut parts: std::collections::BTreeMap<&str, Vec<&Value>> = Default::default();
        for person in people {
            parts
                .entry(person["mesh"].as_str().expect("mesh"))
                .or_default()
                .push(person);
        }
        let max = part_size.map_or(usize::MAX, |n| n.parse().expect("number"));
        if part_size.is_none() {
            assert_eq!(
                parts.keys().copied().collect::<Vec<_>>(),
                ["pack/part-00000.glb"]
            );
        } else {
            assert!(
                parts.len() >= people.len().div_ceil(max),
                "{} parts",
                parts.len()
            );
        }
        let mut worst = 0f32;
        for (k, (mesh, members)) in parts.iter().enumerate() {
            assert_eq!(
                *mesh,
                format!("pack/part-{k:05}.glb"),
                "parts numbered from 0"
            );
            assert!(
                members.len() <= max,
                "{mesh}: {} individuals",
                members.len()
            );
            let file = packed.join(mesh);
            let bytes = std::fs::read(&file).expect("pack");
            let (doc, buffers, _) = gltf::import_slice(&bytes).expect("the pack reads back");
            let nodes: Vec<gltf::Node<'_>> = doc.nodes().collect();
            assert_eq!(
                nodes.len(),
                members.len(),
                "{mesh}: one node per individual"
            );
            let names = doc
                .meshes()
                .next()
                .and_then(|m| m.extras().as_ref().map(|e| e.get().to_string()));
            assert!(names.is_some_and(|n| n.contains("targetNames") && n.contains("body:")));
            for (node, person) in nodes.iter().zip(members) {
                let id = person["id"].as_str().expect("id");
                assert_eq!(node.name(), Some(id), "nodes in manifest order");
                let extras: Value =
                    serde_json::from_str(node.extras().as_ref().expect("extras").get())
                        .expect("extras JSON");
                assert_eq!(extras["kindred"]["id"], id);
                let own =
                    kindred::mesh::glb::read_file(&glbs.join(format!("individuals/{id}.glb")))
                        .expect("its own GLB");
                let diagonal = bounding_diagonal(&own.positions);
                let evaluated = evaluate_node(node, &buffers);
                assert_eq!(evaluated.len(), own.positions.len());
                for (a, b) in evaluated.iter().zip(&own.positions) {
                    worst = worst.max(a.distance(*b) / diagonal);
                }
            }
            validate(&file);
            three_js(&file, &glbs.join("individuals"), members.len());
        }
        eprintln!(
            "{case} (parts of {}): {} parts, worst deviation {worst:e} of the diagonal",
            part_size.unwrap_or("50000"),
            parts.len()
        );
        assert!(worst <= TOLERANCE, "{case}: {worst}");
    }
}

/// Loads the pack with three.js's GLTFLoader (tests/validator/three_pack.mjs)
/// and checks its morphed vertices against the individual GLBs.
fn three_js(file: &Path, individuals: &Path, people: usize) {
    let output = Command::new("node")
        .current_dir(root())
        .arg("tests/validator/three_pack.mjs")
        .arg(file)
        .arg(individuals)
        .output()
        .expect("node runs (run scripts/setup.sh)");
    assert_eq!(
        output.status.code(),
        Some(0),
        "three.js: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    let report: Value = serde_json::from_str(String::from_utf8_lossy(&output.stdout).trim())
        .expect("one JSON line");
    assert_eq!(report["nodes"], people, "{report}");
    let worst = report["worst"].as_f64().expect("worst");
    assert!(
        worst <= f64::from(TOLERANCE),
        "three.js morphed positions: {report}"
    );
}

fn validate(file: &Path) {
    let output = Command::new("node")
        .current_dir(root())
        .arg("tests/validator/validate.mjs")
        .arg(file)
        .output()
        .expect("node runs (run scripts/setup.sh)");
    let stdout = String::from_utf8_lossy(&output.stdout);
    let report: Value = serde_json::from_str(stdout.trim()).expect("one JSON line");
    assert_eq!(report["errors"], 0, "validator: {report}");
    assert_eq!(report["warnings"], 0, "validator: {report}");
    assert_eq!(output.status.code(), Some(0), "{stdout}");
}

/// case1 with an `[output]` table of these lines.
fn case1_with_output(lines: &str) -> Lineage {
    let text = format!("{}\n[output]\n{lines}\n", read("examples/case1.toml"));
    lineage_str("examples/case1.toml", &text)
}

#[test]
fn output_format_pack_in_the_lineage_writes_a_pack() {
    let l = case1_with_output("format = \"pack\"");
    assert_eq!(l.output.format, kindred::lineage::OutputFormat::Pack);
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("out");
    let options = kindred::build::BuildOptions {
        out: out.clone(),
        ..Default::default()
    };
    let report = kindred::commands::run_lineage(&l, &options).expect("runs");
    assert_eq!(report.individuals, 19);
    assert!(out.join("pack/part-00000.glb").is_file());
    assert!(!out.join("individuals").exists());
}

#[test]
fn output_part_size_in_the_lineage_cuts_the_pack_and_the_cli_overrides_it() {
    let l = case1_with_output("format = \"pack\"\npart_size = 4");
    assert_eq!(l.output.part_size, 4);
    let dir = tempfile::tempdir().expect("tempdir");
    let parts = |options: &kindred::build::BuildOptions| {
        kindred::commands::run_lineage(&l, options).expect("runs");
        std::fs::read_dir(options.out.join("pack"))
            .expect("pack folder")
            .count()
    };
    let mut options = kindred::build::BuildOptions {
        out: dir.path().join("out"),
        ..Default::default()
    };
    // 19 individuals, at most 4 a part.
    assert!(parts(&options) >= 5);
    options.part_size = Some(50_000);
    assert_eq!(parts(&options), 1, "the run's part size wins");
}

#[test]
fn a_bad_output_format_names_the_field_and_the_choices() {
    let text = format!(
        "{}\n[output]\nformat = \"gif\"\n",
        read("examples/case1.toml")
    );
    let path = root().join("examples/case1.toml");
    let e = kindred::config::load_str(&path, &text).expect_err("refused");
    let message = e.to_string();
    assert!(message.contains("case1.toml"), "{message}");
    assert!(
        message.contains("gif") && message.contains("glb") && message.contains("pack"),
        "{message}"
    );
}
