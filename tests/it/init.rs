//! `kindred init`: a starter lineage from a drop folder that `kindred check`
//! passes with no error and no warning, and that `kindred run` builds; on
//! the MakeHuman examples (GLBs only) and on a synthetic non-human mesh
//! (founders.json, GLB properties), with goldens of the written files.

use std::path::{Path, PathBuf};

use glam::Vec3;
use kindred::mesh::MeshFile;
use serde_json::json;

use crate::support::{glb_bytes, golden, kindred, one_primitive, root};

fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 temp path")
}

/// `kindred init ARGS`, which must succeed; returns its stdout.
fn init_ok(args: &[&str]) -> String {
    let mut all = vec!["init"];
    all.extend(args);
    let run = kindred(&all);
    assert_eq!(run.code, 0, "kindred {all:?}: {}{}", run.stdout, run.stderr);
    assert_eq!(run.stderr, "", "kindred {all:?} wrote to stderr");
    run.stdout
}

/// `kindred check` passes with no warning; `kindred run` builds every
/// individual. Returns the number of individuals.
fn check_and_run(lineage: &Path, out: &Path) -> usize {
    let check = kindred(&["check", s(lineage)]);
    assert_eq!(check.code, 0, "check: {}{}", check.stdout, check.stderr);
    assert!(
        !check.stdout.contains("warning") && check.stderr.is_empty(),
        "check warned: {}{}",
        check.stdout,
        check.stderr
    );
    assert!(
        check.stdout.contains(" 0.0% of the founders' variation"),
        "{}",
        check.stdout
    );
    let run = kindred(&["run", s(lineage), "--out", s(out), "--quiet"]);
    assert_eq!(run.code, 0, "run: {}", run.stderr);
    assert_eq!(run.stderr, "", "run warned");
    let manifest: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("manifest.json")).expect("manifest"),
    )
    .expect("manifest JSON");
    let individuals = manifest["individuals"].as_array().expect("individuals");
    for i in individuals {
        let file = i["mesh"].as_str().expect("mesh");
        assert!(out.join(file).is_file(), "{file} missing");
    }
    individuals.len()
}

/// The three written files, compared with goldens under tests/golden/init/NAME/.
fn golden_files(name: &str, dir: &Path, stem: &str) {
    for suffix in ["toml", "genome.toml", "zones.toml"] {
        let file = format!("{stem}.{suffix}");
        let text = std::fs::read_to_string(dir.join(&file)).expect("written");
        golden(&format!("init/{name}/{file}"), &text);
    }
}

#[test]
fn the_makehuman_examples_give_a_lineage_that_checks_clean_and_runs() {
    let tmp = tempfile::tempdir().expect("tmp");
    let drop = tmp.path().join("drop");
    std::fs::create_dir(&drop).expect("mkdir");
    let src = root().join("examples/founders");
    for e in std::fs::read_dir(&src).expect("examples") {
        let p = e.expect("entry").path();
        if p.extension().is_some_and(|x| x == "glb") {
            std::fs::copy(&p, drop.join(p.file_name().expect("name"))).expect("copy");
        }
    }
    let stdout = init_ok(&[s(&drop)]);
    assert!(
        stdout.contains("11 founders from the GLB files, 5 couples"),
        "{stdout}"
    );
    assert!(!stdout.contains("warning"), "{stdout}");
    golden_files("makehuman", &drop, "lineage");
    let n = check_and_run(&drop.join("lineage.toml"), &tmp.path().join("out"));
    assert_eq!(n, 11 + 10);
}

// ------------------------------------------------------------ a creature

/// A UV sphere (a blob creature) of `rings` x `segments`, material "hide".
pub fn blob(rings: usize, segments: usize) -> MeshFile {
    let mut positions = Vec::new();
    let mut uvs = Vec::new();
    for r in 0..=rings {
        let theta = std::f32::consts::PI * r as f32 / rings as f32;
        for k in 0..=segments {
            let phi = 2.0 * std::f32::consts::PI * k as f32 / segments as f32;
            positions.push(Vec3::new(
                theta.sin() * phi.cos(),
                theta.cos(),
                theta.sin() * phi.sin(),
            ));
            uvs.push([k as f32 / segments as f32, r as f32 / rings as f32]);
        }
    }
    let w = segments as u32 + 1;
    let mut indices = Vec::new();
    for r in 0..rings as u32 {
        for k in 0..segments as u32 {
            let (a, b) = (r * w + k, r * w + k + 1);
            let (c, d) = (a + w, b + w);
            indices.extend([a, c, b, b, c, d]);
        }
    }
    let material = |rgb: [f32; 3]| gltf_json::Material {
        name: Some("hide".into()),
        pbr_metallic_roughness: gltf_json::material::PbrMetallicRoughness {
            base_color_factor: gltf_json::material::PbrBaseColorFactor([
                rgb[0], rgb[1], rgb[2], 1.0,
            ]),
            ..Default::default()
        },
        ..Default::default()
    };
    one_primitive(positions, uvs, indices, material([0.2, 0.5, 0.1]))
}

/// The blob with a horn of `height` pointing out at `towards`, scaled by
/// `size`, coloured `rgb` (linear).
pub fn creature(base: &MeshFile, towards: Vec3, height: f32, size: f32, rgb: [f32; 3]) -> MeshFile {
    let mut m = base.clone();
    let tip = towards.normalize();
    for p in &mut m.positions {
        let d = p.distance(tip);
        if d < 0.5 {
            *p += *p * height * (0.5 - d) / 0.5;
        }
        *p *= size;
    }
    m.topology.materials[0]
        .pbr_metallic_roughness
        .base_color_factor
        .0[..3]
        .copy_from_slice(&rgb);
    m
}

/// The GLB of a synthetic founder, normals recomputed as kindred does.
pub fn creature_glb(mesh: &MeshFile, extras: &serde_json::Value) -> Vec<u8> {
    let mut normals = Vec::new();
    let welds = kindred::mesh::normals::Welds::new([mesh.positions.as_slice()]);
    kindred::mesh::normals::recompute(&mesh.topology, &mesh.positions, &welds, &mut normals);
    glb_bytes(
        &mesh.topology,
        &mesh.positions,
        &normals,
        "creature",
        extras,
    )
}

pub fn write_glb(path: &Path, mesh: &MeshFile, extras: serde_json::Value) {
    std::fs::write(path, creature_glb(mesh, &extras)).expect("write GLB");
}

/// Four creatures: horns on top, in front, on the side; one plain.
fn creatures(drop: &Path) -> Vec<(&'static str, Option<&'static str>)> {
    let base = blob(16, 24);
    let made = [
        ("Gronk", Some("male"), Vec3::Y, 0.6, 1.0, [0.2, 0.5, 0.1]),
        ("Mirra", Some("female"), Vec3::Z, 0.5, 0.9, [0.6, 0.3, 0.1]),
        ("Tusk Jr", None, Vec3::X, 0.4, 1.1, [0.1, 0.2, 0.4]),
        ("Plain", Some("female"), Vec3::Y, 0.0, 1.0, [0.2, 0.5, 0.1]),
    ];
    std::fs::create_dir_all(drop).expect("mkdir");
    let mut out = Vec::new();
    for (name, sex, towards, h, size, rgb) in made {
        let file = name.replace(' ', "_");
        write_glb(
            &drop.join(format!("{file}.glb")),
            &creature(&base, towards, h, size, rgb),
            sex.map_or(serde_json::Value::Null, |s| json!({ "kindred_sex": s })),
        );
        out.push((name, sex));
    }
    out
}

#[test]
fn a_creature_exported_with_founders_json_checks_clean_and_runs() {
    let tmp = tempfile::tempdir().expect("tmp");
    let drop = tmp.path().join("creatures");
    let made = creatures(&drop);
    let entries: Vec<serde_json::Value> = made
        .iter()
        .map(|(name, sex)| {
            json!({ "name": name, "mesh": format!("{}.glb", name.replace(' ', "_")), "sex": sex })
        })
        .collect();
    std::fs::write(
        drop.join("founders.json"),
        serde_json::to_string_pretty(&json!({ "founders": entries })).expect("json"),
    )
    .expect("write founders.json");
    // The add-on's form: --out in the drop folder's parent.
    let lineage = tmp.path().join("herd.toml");
    let stdout = init_ok(&[s(&drop), "--out", s(&lineage)]);
    assert!(
        stdout.contains("4 founders from founders.json, 2 couples"),
        "{stdout}"
    );
    // "Tusk Jr" has no sex anywhere: it is alternated, and the user is told.
    assert!(
        stdout.contains("note: the sex of Tusk_Jr is not known"),
        "{stdout}"
    );
    golden_files("creatures", tmp.path(), "herd");
    let text = std::fs::read_to_string(&lineage).expect("lineage");
    assert!(text.contains("mesh = \"creatures/Gronk.glb\""), "{text}");
    // The first three zones sit on the three horns, where the founders of a
    // sex differ most (the men's horns point along X and Y, the women's Z).
    let zones: toml::Table = std::fs::read_to_string(tmp.path().join("herd.zones.toml"))
        .expect("zones")
        .parse()
        .expect("TOML");
    let sphere = blob(16, 24);
    let mut directions: Vec<Vec3> = (1..=3)
        .map(|k| {
            let v = zones["region"][&format!("shape_{k}")]["landmarks"][0]["vertex"]
                .as_integer()
                .expect("vertex");
            sphere.positions[v as usize]
        })
        .collect();
    for horn in [Vec3::X, Vec3::Y, Vec3::Z] {
        let i = directions
            .iter()
            .position(|d| d.distance(horn) < 0.15)
            .unwrap_or_else(|| panic!("no zone on the {horn} horn: {directions:?}"));
        directions.remove(i);
    }
    assert_eq!(check_and_run(&lineage, &tmp.path().join("out")), 4 + 4);
}

#[test]
fn glbs_alone_give_sexes_from_their_properties_and_overwriting_needs_force() {
    let tmp = tempfile::tempdir().expect("tmp");
    let drop = tmp.path().join("drop");
    creatures(&drop);
    let stdout = init_ok(&[s(&drop)]);
    assert!(stdout.contains("4 founders from the GLB files"), "{stdout}");
    let lineage = drop.join("lineage.toml");
    let text = std::fs::read_to_string(&lineage).expect("lineage");
    assert!(
        text.contains("id = \"Gronk\"\nsex = \"male\"  # from the GLB's kindred_sex property"),
        "{text}"
    );
    // Built inside the drop folder: a later init must not take the
    // individuals for founders (kindred's output folders are skipped).
    check_and_run(&lineage, &drop.join("out/lineage"));

    // A second init refuses, changes nothing, and says how to proceed.
    std::fs::write(&lineage, "# mine\n").expect("edit");
    let again = kindred(&["init", s(&drop)]);
    assert_eq!(again.code, 2, "{}", again.stderr);
    assert!(again.stderr.contains("already exist") && again.stderr.contains("--force"));
    assert_eq!(std::fs::read_to_string(&lineage).expect("kept"), "# mine\n");
    init_ok(&[s(&drop), "--force"]);
    assert_eq!(std::fs::read_to_string(&lineage).expect("replaced"), text);
}

#[test]
fn founders_of_one_shape_get_only_the_rest_gene() {
    let tmp = tempfile::tempdir().expect("tmp");
    let drop = tmp.path().join("drop");
    std::fs::create_dir(&drop).expect("mkdir");
    let base = blob(8, 12);
    // Two of each sex, of one shape but for their size.
    for (name, size) in [
        ("a_male", 1.0),
        ("b_male", 1.3),
        ("c_female", 1.2),
        ("d_female", 0.8),
    ] {
        let m = creature(&base, Vec3::Y, 0.0, size, [0.5, 0.5, 0.5]);
        write_glb(
            &drop.join(format!("{name}.glb")),
            &m,
            serde_json::Value::Null,
        );
    }
    let stdout = init_ok(&[s(&drop)]);
    assert!(
        stdout.contains("note: the founders of each sex have one shape"),
        "{stdout}"
    );
    let zones = std::fs::read_to_string(drop.join("lineage.zones.toml")).expect("zones");
    assert!(!zones.contains("shape_1") && zones.contains("[region.body_shape]\nrest = true"));
    check_and_run(&drop.join("lineage.toml"), &tmp.path().join("out"));
}

#[test]
fn bad_drop_folders_are_refused_with_the_file_and_the_cause() {
    let tmp = tempfile::tempdir().expect("tmp");
    let empty = tmp.path().join("empty");
    std::fs::create_dir(&empty).expect("mkdir");
    let run = kindred(&["init", s(&empty)]);
    run.refused(4, "no founders here");
    assert!(!empty.join("lineage.toml").exists());

    // Two topologies.
    let drop = tmp.path().join("mixed");
    std::fs::create_dir(&drop).expect("mkdir");
    write_glb(&drop.join("a.glb"), &blob(8, 12), serde_json::Value::Null);
    write_glb(&drop.join("b.glb"), &blob(8, 13), serde_json::Value::Null);
    let run = kindred(&["init", s(&drop)]);
    run.refused(4, "b.glb does not share the founders' topology");
    assert!(!drop.join("lineage.toml").exists());

    // A lineage outside the drop folder could not name its meshes.
    let elsewhere: PathBuf = tmp.path().join("empty/x.toml");
    std::fs::remove_file(drop.join("b.glb")).expect("rm");
    let run = kindred(&["init", s(&drop), "--out", s(&elsewhere)]);
    run.refused(2, "is not inside");
    // Not a TOML name.
    let run = kindred(&["init", s(&drop), "--out", s(&drop.join("lineage.txt"))]);
    run.refused(2, "NAME.toml");
    // founders.json naming a GLB that is not there.
    std::fs::write(
        drop.join("founders.json"),
        r#"{"founders": [{"name": "a", "mesh": "a.glb", "sex": "male"}, {"name": "gone", "mesh": "gone.glb", "sex": null}]}"#,
    )
    .expect("write");
    let run = kindred(&["init", s(&drop)]);
    run.refused(4, "gone.glb does not exist, but founders.json lists it");
    // founders.json that is not the exporter's.
    std::fs::write(drop.join("founders.json"), "[1, 2]").expect("write");
    let run = kindred(&["init", s(&drop)]);
    run.refused(3, "founders.json: founders: not the exporter's format");
}
