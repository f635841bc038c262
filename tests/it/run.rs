//! `kindred run` end to end with the real binary: every GLB passes the
//! Khronos validator and matches the manifest, runs are byte-identical and
//! atomic (even when killed), and bad inputs fail cleanly with goldens.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;
use std::time::Instant;

use glam::Vec3;
use kindred::genetics::Sex;
use kindred::mesh::glb::{GlbContent, write};
use serde_json::Value;

use crate::mesh::{grid, grid_founder};
use crate::support::{Run, files as snapshot, golden, kindred, root, scratch_beside};

fn kindred_bin() -> PathBuf {
    PathBuf::from(env!("CARGO_BIN_EXE_kindred"))
}

fn run(lineage: &str, out: &Path) -> Run {
    let out = out.to_str().expect("utf-8 temp path");
    kindred(&["run", lineage, "--quiet", "--out", out])
}

#[track_caller]
fn run_ok(lineage: &str, out: &Path) {
    let r = run(lineage, out);
    assert_eq!(r.code, 0, "kindred run {lineage} failed: {}", r.stderr);
}

#[track_caller]
fn assert_same(what: &str, a: &BTreeMap<PathBuf, Vec<u8>>, b: &BTreeMap<PathBuf, Vec<u8>>) {
    let names = |m: &BTreeMap<PathBuf, Vec<u8>>| m.keys().cloned().collect::<Vec<_>>();
    assert_eq!(names(a), names(b), "{what}: different files");
    for (k, v) in a {
        assert!(b[k] == *v, "{what}: {} differs", k.display());
    }
}

// ----------------------------------------------------------------- fixtures

/// The synthetic founder files of tests/lineages/mesh/founders (the bad
/// inputs are the corpus's, `tests/corpus/`).
fn fixture_files() -> Vec<(&'static str, Vec<u8>)> {
    let encode = |mesh: &kindred::mesh::MeshFile, name: &str| {
        let mut normals = Vec::new();
        let welds = kindred::mesh::normals::Welds::new([mesh.positions.as_slice()]);
        kindred::mesh::normals::recompute(&mesh.topology, &mesh.positions, &welds, &mut normals);
        let extras = Value::Null;
        let mut bytes = Vec::new();
        write(
            &GlbContent {
                topology: &mesh.topology,
                positions: &mesh.positions,
                normals: &normals,
                name,
                extras: &extras,
                colours: &[],
                rig: None,
            },
            &mut bytes,
        );
        bytes
    };
    let base = grid(4, 3, false);
    let male = encode(&grid_founder(&base, Sex::Male, 7), "grid_male");
    let female = encode(&grid_founder(&base, Sex::Female, 8), "grid_female");
    vec![("grid_male.glb", male), ("grid_female.glb", female)]
}

/// The committed fixtures are what [`fixture_files`] makes
/// (`KINDRED_BLESS=1` rewrites them).
fn fixtures() {
    static DONE: OnceLock<()> = OnceLock::new();
    DONE.get_or_init(|| {
        let dir = root().join("tests/lineages/mesh/founders");
        for (name, bytes) in fixture_files() {
            crate::support::golden_file(&dir.join(name), &bytes);
        }
    });
}

#[test]
fn fixtures_are_current() {
    fixtures();
}

// ------------------------------------------------ the example lineages' runs

struct Outputs {
    _dir: tempfile::TempDir,
    case1: PathBuf,
    case2: PathBuf,
}

/// case1 and case2 run once into a temporary folder, shared by the tests.
fn outputs() -> &'static Outputs {
    static OUT: OnceLock<Outputs> = OnceLock::new();
    OUT.get_or_init(|| {
        let dir = tempfile::tempdir().expect("tempdir");
        let (case1, case2) = (dir.path().join("case1"), dir.path().join("case2"));
        run_ok("examples/case1.toml", &case1);
        run_ok("examples/case2.toml", &case2);
        Outputs {
            _dir: dir,
            case1,
            case2,
        }
    })
}

fn glbs(out: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(out.join("individuals"))
        .expect("individuals/")
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    files
}

#[test]
fn every_glb_of_both_examples_passes_the_khronos_validator() {
    let validator = root().join("tests/validator");
    assert!(
        validator.join("node_modules/gltf-validator").is_dir(),
        "the Khronos glTF-Validator is not installed in tests/validator/node_modules: run scripts/setup.sh"
    );
    let out = outputs();
    let mut files = glbs(&out.case1);
    files.extend(glbs(&out.case2));
    assert!(files.len() >= 40, "only {} GLBs", files.len());
    let output = Command::new("node")
        .current_dir(root())
        .arg("tests/validator/validate.mjs")
        .args(&files)
        .output()
        .expect("node runs (install Node.js and run scripts/setup.sh)");
    let stdout = String::from_utf8_lossy(&output.stdout);
    let reports: Vec<Value> = stdout
        .lines()
        .map(|l| serde_json::from_str(l).expect("one JSON line per file"))
        .collect();
    assert_eq!(
        reports.len(),
        files.len(),
        "validator output: {stdout}\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let bad: Vec<&Value> = reports.iter().filter(|r| r["errors"] != 0).collect();
    assert!(bad.is_empty(), "validator errors: {bad:#?}");
    assert_eq!(
        output.status.code(),
        Some(0),
        "validator exit code; stderr {}",
        String::from_utf8_lossy(&output.stderr)
    );
}

fn srgb_to_linear(c: u8) -> f64 {
    let c = f64::from(c) / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

fn hex(s: &str) -> [u8; 3] {
    assert!(
        s.len() == 7 && s.starts_with('#'),
        "colour {s:?} is not #rrggbb"
    );
    let b = |i: usize| u8::from_str_radix(&s[i..i + 2], 16).expect("hex");
    [b(1), b(3), b(5)]
}

/// Checks a run's manifest (SPEC section 4) against its GLBs.
fn check_output(out: &Path) {
    let manifest: Value =
        serde_json::from_slice(&std::fs::read(out.join("manifest.json")).expect("manifest.json"))
            .expect("JSON");
    for key in [
        "format",
        "version",
        "lineage",
        "seed",
        "individuals",
        "couples",
    ] {
        assert!(manifest.get(key).is_some(), "manifest has no {key}");
    }
    assert_eq!(manifest["format"], "kindred.manifest");
    assert_eq!(manifest["version"], 1);
    assert!(manifest["lineage"].is_string() && manifest["seed"].is_u64());
    let individuals = manifest["individuals"].as_array().expect("individuals");
    // The typed reader (the one every Rust reader uses) reads what the writer wrote.
    let typed = kindred::manifest::read(out).expect("kindred::manifest::read");
    assert_eq!(typed.individuals.len(), individuals.len());
    assert_eq!(
        typed.couples.len(),
        manifest["couples"].as_array().expect("couples").len()
    );
    assert_eq!(individuals.len(), glbs(out).len(), "one GLB per individual");
    let by_id: BTreeMap<&str, &Value> = individuals
        .iter()
        .map(|i| (i["id"].as_str().expect("id"), i))
        .collect();
    for ind in individuals {
        let id = ind["id"].as_str().unwrap();
        for key in [
            "id",
            "sex",
            "generation",
            "founder",
            "father",
            "mother",
            "mesh",
            "layout",
            "genotype",
            "phenotype",
        ] {
            assert!(ind.get(key).is_some(), "{id}: no {key}");
        }
        assert!(ind["sex"] == "female" || ind["sex"] == "male", "{id}: sex");
        assert!(ind["founder"].is_boolean() && ind["generation"].is_u64());
        assert_eq!(ind["mesh"], format!("individuals/{id}.glb"));
        let layout = ind["layout"].as_array().expect("layout");
        assert!(
            layout.len() == 2 && layout.iter().all(Value::is_number),
            "{id}: layout {layout:?}"
        );
        for (gene, pair) in ind["genotype"].as_object().expect("genotype") {
            let pair = pair.as_array().expect("pair");
            assert!(
                pair.len() == 2 && pair.iter().all(Value::is_string),
                "{id}: genotype {gene}"
            );
        }
        // Generations: a child is one more than its parents' larger one.
        match (ind["father"].as_str(), ind["mother"].as_str()) {
            (Some(f), Some(m)) => {
                assert_eq!(ind["founder"], false);
                let g = by_id[f]["generation"]
                    .as_u64()
                    .unwrap()
                    .max(by_id[m]["generation"].as_u64().unwrap());
                assert_eq!(ind["generation"].as_u64(), Some(g + 1), "{id}: generation");
            }
            (None, None) => assert_eq!(ind["founder"], true, "{id}"),
            _ => panic!("{id}: one parent"),
        }

        // The GLB: node named by id, extras as in the manifest, colours.
        let bytes = std::fs::read(out.join(ind["mesh"].as_str().unwrap())).expect("GLB");
        let gltf = gltf::Gltf::from_slice(&bytes).expect("readable GLB");
        let node = gltf.document.nodes().next().expect("a node");
        assert_eq!(node.name(), Some(id));
        let extras: Value =
            serde_json::from_str(node.extras().as_ref().expect("node extras").get())
                .expect("extras JSON");
        let k = &extras["kindred"];
        for key in ["id", "sex", "generation", "father", "mother"] {
            assert_eq!(k[key], ind[key], "{id}: node extras kindred.{key}");
        }
        let phenotype = &ind["phenotype"];
        for material in gltf.document.materials() {
            let name = material.name().unwrap_or("");
            if let Some(t) = ["skin", "eye"].iter().find(|&&t| t == name) {
                let colour = phenotype[*t]["color"]
                    .as_str()
                    .unwrap_or_else(|| panic!("{id}: phenotype.{t}.color"));
                assert!(
                    phenotype[*t]["dominant_alleles"].is_u64(),
                    "{id}: {t}.dominant_alleles"
                );
                let expected = hex(colour).map(srgb_to_linear);
                let got = material.pbr_metallic_roughness().base_color_factor();
                for c in 0..3 {
                    assert!(
                        (f64::from(got[c]) - expected[c]).abs() < 1e-5,
                        "{id}: material {name} base colour {got:?} is not {colour} ({expected:?} linear)"
                    );
                }
            }
        }
        // Normals: unit length.
        let blob = gltf.blob.as_deref().expect("binary chunk");
        for mesh in gltf.document.meshes() {
            for p in mesh.primitives() {
                let reader = p.reader(|_| Some(blob));
                for (v, n) in reader.read_normals().expect("normals").enumerate() {
                    let len = Vec3::from(n).length();
                    assert!(
                        (len - 1.0).abs() < 1e-5,
                        "{id}: normal {v} has length {len}"
                    );
                }
            }
        }
    }
    for couple in manifest["couples"].as_array().expect("couples") {
        for key in ["father", "mother", "children"] {
            assert!(couple.get(key).is_some(), "couple without {key}");
        }
    }
}

#[test]
fn the_glbs_match_the_manifest_in_names_extras_colours_and_unit_normals() {
    let out = outputs();
    check_output(&out.case1);
    check_output(&out.case2);
    let skin: std::collections::BTreeSet<String> = {
        let m: Value =
            serde_json::from_slice(&std::fs::read(out.case1.join("manifest.json")).unwrap())
                .unwrap();
        m["individuals"]
            .as_array()
            .unwrap()
            .iter()
            .map(|i| i["phenotype"]["skin"]["color"].to_string())
            .collect()
    };
    assert!(
        skin.len() > 1,
        "case1 should show more than one skin colour: {skin:?}"
    );
}

// ------------------------------------------------------------ 6. atomicity

#[test]
fn runs_are_byte_identical_into_new_and_existing_folders() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    run_ok("examples/case2.toml", &a);
    run_ok("examples/case2.toml", &b);
    let first = snapshot(&a);
    assert!(first.len() > 20);
    assert_same("a second run into another folder", &first, &snapshot(&b));
    run_ok("examples/case2.toml", &a);
    assert_same("a second run into the same folder", &first, &snapshot(&a));
    assert!(
        scratch_beside(&a).is_empty() && scratch_beside(&b).is_empty(),
        "left beside: {:?} {:?}",
        scratch_beside(&a),
        scratch_beside(&b)
    );
}

/// FNV-1a: a hash fixed by its definition, unlike std's, for digests that
/// must mean the same on every machine.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The same inputs and seed give the same bytes on any machine: the digest
/// of case1's and case2's outputs is committed, so a machine (or compiler,
/// or dependency) that computes different bytes fails here.
#[test]
fn example_outputs_match_their_committed_digest() {
    let out = outputs();
    let mut digest = String::new();
    for (name, dir) in [("case1", &out.case1), ("case2", &out.case2)] {
        // The ownership marker (tested on its own in claim.rs and run.rs)
        // is not the run's data: the digest covers exactly what it did
        // before the marker existed.
        for (path, bytes) in snapshot(dir) {
            if path == Path::new(kindred::claim::MARKER) {
                continue;
            }
            digest.push_str(&format!(
                "{name}/{} {} {:016x}\n",
                path.display(),
                bytes.len(),
                fnv1a(&bytes)
            ));
        }
    }
    golden("run/example_digest.txt", &digest);
}

/// A bigger lineage on the MakeHuman founders (copied beside it: lineages
/// may not name files outside their folder), `children` children of one couple.
fn big_lineage(dir: &Path, seed: u64, children: usize) -> PathBuf {
    for (from, to) in [
        ("examples/founders/african_male.glb", "african_male.glb"),
        ("examples/founders/asian_female.glb", "asian_female.glb"),
        ("examples/makehuman/regions.toml", "regions.toml"),
    ] {
        if !dir.join(to).exists() {
            std::fs::copy(root().join(from), dir.join(to)).unwrap();
        }
    }
    let kids: Vec<String> = (0..children)
        .map(|i| format!("{{ id = \"c{i:03}\" }}"))
        .collect();
    let text = format!(
        "[lineage]\nname = \"big\"\nseed = {seed}\n\n[mesh]\nregions = \"regions.toml\"\n\n\
         [[founder]]\nid = \"kwame\"\nsex = \"male\"\nmesh = \"african_male.glb\"\ncolour = {{ skin_1 = [\"A\", \"a\"], skin_2 = [\"B\", \"b\"], eye_1 = [\"E\", \"e\"], eye_2 = [\"F\", \"f\"] }}\n\n\
         [[founder]]\nid = \"mei\"\nsex = \"female\"\nmesh = \"asian_female.glb\"\ncolour = {{ skin_1 = [\"A\", \"a\"], skin_2 = [\"B\", \"b\"], eye_1 = [\"E\", \"e\"], eye_2 = [\"F\", \"f\"] }}\n\n\
         [[couple]]\nfather = \"kwame\"\nmother = \"mei\"\nchildren = [{}]\n",
        kids.join(", ")
    );
    let path = dir.join(format!("big{seed}.toml"));
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn a_killed_run_leaves_the_previous_output_or_the_new_one_never_a_mix() {
    let dir = tempfile::tempdir().unwrap();
    let (old_toml, new_toml) = (
        big_lineage(dir.path(), 1, 120),
        big_lineage(dir.path(), 2, 120),
    );
    let (old_toml, new_toml) = (old_toml.to_str().unwrap(), new_toml.to_str().unwrap());
    let reference_new = dir.path().join("reference_new");
    let started = Instant::now();
    run_ok(new_toml, &reference_new);
    let full = started.elapsed();
    let new = snapshot(&reference_new);
    let out = dir.path().join("out");
    run_ok(old_toml, &out);
    let old = snapshot(&out);
    assert!(old != new);

    // Deterministic "random" delays over the run's length.
    let mut state = 0x2545_F491_4F6C_DD1Du64;
    let (mut killed, mut finished) = (0, 0);
    for _ in 0..6 {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        let delay = full.mul_f64(0.05 + 0.9 * (state % 1000) as f64 / 1000.0);
        let mut child = Command::new(kindred_bin())
            .current_dir(root())
            .args(["run", new_toml, "--quiet", "--out"])
            .arg(&out)
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(delay);
        let _ = child.kill(); // SIGKILL
        let status = child.wait().unwrap();
        let now = snapshot(&out);
        if now == old {
            killed += 1;
        } else {
            assert_same(
                &format!("output after a kill at {delay:?} (exit {status:?})"),
                &new,
                &now,
            );
            finished += 1;
            run_ok(old_toml, &out); // back to the old output for the next round
            assert_same("old output restored", &old, &snapshot(&out));
        }
    }
    eprintln!(
        "kill test: full run {full:?}; {killed} killed midway left the old output, {finished} had finished"
    );
    assert!(
        killed >= 2,
        "too few runs were killed midway ({killed}); the test proves little"
    );
    run_ok(new_toml, &out);
    assert_same("a complete run after the kills", &new, &snapshot(&out));
    assert!(
        scratch_beside(&out).is_empty(),
        "left beside the output: {:?}",
        scratch_beside(&out)
    );
}

// ------------------------------------------------------------ 7. the grid lineage

#[test]
fn the_good_grid_lineage_runs_and_validates() {
    fixtures();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    run_ok("tests/lineages/mesh/good.toml", &out);
    check_output(&out);
}
