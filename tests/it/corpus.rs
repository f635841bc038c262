//! The bad-input corpus (`tests/corpus/`): every case of SPEC §8 that
//! `tests/lineages/bad` does not already cover, run through `kindred run` and
//! `kindred check`.
//!
//! Each case is `tests/corpus/<case>.toml` (sharing the small synthetic
//! founders in `tests/corpus/meshes/`) with its expected stderr in
//! `tests/corpus/expected/<case>.run.txt` and `<case>.check.txt`. For each
//! command the test checks the golden stderr, the documented exit code, that
//! an existing output folder is left byte-identical and that no staging
//! folder is left. Cases too big to commit (size limits) are generated here
//! in a temporary folder. `KINDRED_BLESS=1` rewrites the goldens and the
//! synthetic GLBs.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use glam::Vec3;
use kindred::error::exit;
use kindred::mesh::glb::{self, GlbContent};
use kindred::mesh::{Primitive, Topology};

use crate::support::{files as snapshot, golden_file, kindred, root};

const CORPUS: &str = "tests/corpus";

/// Compares with (or, blessing, rewrites) a file under `tests/corpus/`.
#[track_caller]
fn golden_at(relative: &str, actual: &[u8]) {
    golden_file(&root().join(CORPUS).join(relative), actual);
}

// ------------------------------------------------------------ synthetic GLBs

/// A small founder: a 3×3 grid of skin (8 triangles) and one eye triangle,
/// with UVs and the default genome's `skin` and `eye` materials. `bump`
/// moves the grid's centre vertex, so founders differ in shape only.
pub fn founder_glb(bump: f32, extra_eye_vertex: bool) -> Vec<u8> {
    let mut positions = Vec::new();
    let mut uvs = Vec::new();
    for y in 0..3 {
        for x in 0..3 {
            let z = if (x, y) == (1, 1) { bump } else { 0.0 };
            positions.push(Vec3::new(x as f32, y as f32, z));
            uvs.push([x as f32 / 2.0, y as f32 / 2.0]);
        }
    }
    let mut indices = Vec::new();
    for y in 0..2u32 {
        for x in 0..2u32 {
            let a = y * 3 + x;
            indices.extend([a, a + 1, a + 4, a, a + 4, a + 3]);
        }
    }
    let mut eye = vec![
        Vec3::new(0.2, 0.2, 1.0),
        Vec3::new(0.4, 0.2, 1.0),
        Vec3::new(0.3, 0.4, 1.0),
    ];
    let mut eye_indices = vec![0, 1, 2];
    if extra_eye_vertex {
        eye.push(Vec3::new(0.3, 0.0, 1.0));
        eye_indices.extend([0, 3, 1]);
    }
    let skin_end = positions.len();
    let eye_uvs: Vec<[f32; 2]> = eye.iter().map(|v| [v.x, v.y]).collect();
    positions.extend(eye);
    let material = |name: &str| gltf_json::Material {
        name: Some(name.into()),
        ..Default::default()
    };
    let topology = Topology {
        primitives: vec![
            Primitive {
                vertices: 0..skin_end,
                indices,
                uvs: Some(uvs),
                material: Some(0),
            },
            Primitive {
                vertices: skin_end..positions.len(),
                indices: eye_indices,
                uvs: Some(eye_uvs),
                material: Some(1),
            },
        ],
        materials: vec![material("skin"), material("eye")],
    };
    let normals = vec![Vec3::Z; positions.len()];
    let extras = serde_json::json!({});
    let mut out = Vec::new();
    glb::write(
        &GlbContent {
            topology: &topology,
            positions: &positions,
            normals: &normals,
            name: "founder",
            extras: &extras,
            colours: &[],
        },
        &mut out,
    );
    out
}

/// Rewrites a GLB's JSON chunk with `f` (the binary chunk is kept).
pub fn patch_json(glb: &[u8], f: impl FnOnce(&mut serde_json::Value)) -> Vec<u8> {
    let word =
        |at: usize| u32::from_le_bytes(glb[at..at + 4].try_into().expect("4 bytes")) as usize;
    let json_len = word(12);
    let mut json: serde_json::Value =
        serde_json::from_slice(&glb[20..20 + json_len]).expect("GLB JSON");
    f(&mut json);
    glb_container(&json, &glb[20 + json_len..])
}

/// A GLB: the header, the JSON chunk (padded with spaces to 4 bytes), then
/// `chunks` (the following chunks, already framed) as they are.
pub fn glb_container(json: &serde_json::Value, chunks: &[u8]) -> Vec<u8> {
    let mut text = serde_json::to_vec(json).expect("JSON");
    while !text.len().is_multiple_of(4) {
        text.push(b' ');
    }
    let total = 12 + 8 + text.len() + chunks.len();
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(text.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&text);
    out.extend_from_slice(chunks);
    out
}

/// Every committed synthetic GLB, by name under `tests/corpus/meshes/`.
fn synthetic_meshes() -> BTreeMap<&'static str, Vec<u8>> {
    let a = founder_glb(0.5, false);
    let mut m = BTreeMap::new();
    m.insert("a_male.glb", a.clone());
    m.insert("b_female.glb", founder_glb(-0.5, false));
    m.insert("c_female.glb", founder_glb(0.25, false));
    m.insert("other_topology.glb", founder_glb(0.0, true));
    m.insert("truncated.glb", a[..a.len() * 2 / 3].to_vec());
    m.insert(
        "quantized.glb",
        patch_json(&a, |j| {
            j["extensionsUsed"] = serde_json::json!(["KHR_mesh_quantization"]);
            j["extensionsRequired"] = serde_json::json!(["KHR_mesh_quantization"]);
        }),
    );
    m.insert(
        "draco.glb",
        patch_json(&a, |j| {
            j["extensionsUsed"] = serde_json::json!(["KHR_draco_mesh_compression"]);
            j["extensionsRequired"] = serde_json::json!(["KHR_draco_mesh_compression"]);
        }),
    );
    m.insert(
        "external_buffer.glb",
        patch_json(&a, |j| {
            j["buffers"][0]["uri"] = serde_json::json!("founder.bin");
        }),
    );
    m.insert(
        "data_uri_buffer.glb",
        patch_json(&a, |j| {
            j["buffers"][0]["uri"] =
                serde_json::json!("data:application/octet-stream;base64,AAAAAA==");
        }),
    );
    // A first primitive with no vertices (POSITION count 0, no indices).
    m.insert(
        "zero_vertices.glb",
        patch_json(&a, |j| {
            j["accessors"][0]["count"] = serde_json::json!(0);
            j["accessors"][0]["min"] = serde_json::json!([0.0, 0.0, 0.0]);
            j["accessors"][0]["max"] = serde_json::json!([0.0, 0.0, 0.0]);
            let p = &mut j["meshes"][0]["primitives"][0];
            p["attributes"]
                .as_object_mut()
                .expect("attributes")
                .retain(|k, _| k == "POSITION");
            p.as_object_mut().expect("primitive").remove("indices");
        }),
    );
    // Finite positions so large that their sum overflows the average.
    m.insert("huge_positions.glb", founder_glb(3.4e38, false));
    // An accessor claiming far more vertices than the binary chunk holds.
    m.insert(
        "count_beyond_blob.glb",
        patch_json(&a, |j| {
            j["accessors"][0]["count"] = serde_json::json!(3_000_000);
        }),
    );
    m
}

/// The committed GLBs are what the generator makes (KINDRED_BLESS=1 rewrites).
#[test]
fn synthetic_meshes_are_up_to_date() {
    for (name, bytes) in synthetic_meshes() {
        golden_at(&format!("meshes/{name}"), &bytes);
    }
}

// ------------------------------------------------------------------ running

/// A temporary folder holding a good output in `out/`.
fn good_output() -> (tempfile::TempDir, PathBuf, BTreeMap<PathBuf, Vec<u8>>) {
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("out");
    let out_s = out.to_str().expect("utf-8 temp path");
    let run = kindred(&["run", "-q", "tests/corpus/good.toml", "--out", out_s]);
    assert_eq!(run.code, 0, "the good corpus lineage runs: {}", run.stderr);
    let before = snapshot(&out);
    assert!(
        before.contains_key(Path::new("manifest.json")),
        "good output has a manifest"
    );
    (tmp, out, before)
}

/// Runs `run` and `check` on a corpus lineage (relative to the repository)
/// and checks the goldens `expected/<name>.{run,check}.txt`, the exit code,
/// that the previous output is untouched and that no staging folder is left.
pub(crate) fn expect_failure(
    lineage: &str,
    name: &str,
    code: u8,
    extra: &[&str],
    scrub: Option<&Path>,
) {
    let (tmp, out, before) = good_output();
    let out_s = out.to_str().expect("utf-8 temp path");
    // Machine-specific folders (a symlink's target is shown resolved) become
    // placeholders, so the goldens hold on every checkout.
    let clean = |text: &str| {
        let text = match scrub {
            Some(p) => text.replace(p.to_str().expect("utf-8"), "<tmp>"),
            None => text.to_string(),
        };
        let repo = root().canonicalize().expect("repository root");
        text.replace(repo.to_str().expect("utf-8 repository path"), "<repo>")
    };
    let mut run_args = vec!["run", "-q", lineage, "--out", out_s];
    run_args.extend(extra);
    let mut check_args = vec!["check", lineage];
    check_args.extend(extra);
    for (command, args) in [("run", run_args), ("check", check_args)] {
        let r = kindred(&args);
        assert_eq!(
            r.code,
            i32::from(code),
            "{name}: kindred {command}: exit code; stderr: {}",
            r.stderr
        );
        assert_eq!(r.stdout, "", "{name}: kindred {command}: stdout on failure");
        assert!(
            r.stderr.starts_with("error: ") && !r.stderr.contains("panicked"),
            "{name}: kindred {command}: {}",
            r.stderr
        );
        golden_at(
            &format!("expected/{name}.{command}.txt"),
            clean(&r.stderr).as_bytes(),
        );
        assert!(
            snapshot(&out) == before,
            "{name}: kindred {command} changed the previous output"
        );
        let mut names: Vec<String> = std::fs::read_dir(tmp.path())
            .expect("tmp readable")
            .flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        // The good run's lock file stays beside its output by design.
        assert_eq!(
            names,
            [".out.kindred-lock", "out"],
            "{name}: kindred {command} left {names:?}"
        );
    }
}

macro_rules! corpus {
    ($($name:ident => $code:expr),* $(,)?) => {
        $(
            #[test]
            fn $name() {
                let name = stringify!($name);
                expect_failure(&format!("{CORPUS}/{name}.toml"), name, $code, &[], None);
            }
        )*
        /// Every committed case has a test (and no test lacks its file).
        #[test]
        fn every_committed_case_is_run() {
            let mut listed: Vec<&str> = vec![$(stringify!($name)),*];
            listed.push("good");
            listed.sort_unstable();
            let mut committed: Vec<String> = std::fs::read_dir(root().join(CORPUS))
                .expect("corpus")
                .flatten()
                .filter_map(|e| e.file_name().to_str()?.strip_suffix(".toml").map(String::from))
                .collect();
            committed.sort_unstable();
            assert_eq!(committed, listed);
        }
    };
}

const LINEAGE: u8 = exit::LINEAGE;
const MESH: u8 = exit::MESH;

corpus! {
    invalid_utf8 => LINEAGE,
    wrong_type => LINEAGE,
    unclosed_table => LINEAGE,
    unknown_founder_field => LINEAGE,
    unknown_mesh_field => LINEAGE,
    unknown_gene_in_region => LINEAGE,
    unknown_gene_in_dominance => LINEAGE,
    duplicated_gene => LINEAGE,
    duplicated_gene_table => LINEAGE,
    colour_gene_on_no_chromosome => LINEAGE,
    own_ancestor_loop => LINEAGE,
    male_mother => LINEAGE,
    undefined_mother => LINEAGE,
    undefined_carrier => LINEAGE,
    missing_mesh => MESH,
    missing_genome => LINEAGE,
    missing_regions => LINEAGE,
    missing_weight_map => LINEAGE,
    truncated_mesh => MESH,
    not_gltf_text => MESH,
    gltf_json_not_glb => MESH,
    empty_mesh_file => MESH,
    draco => MESH,
    quantized => MESH,
    external_buffer => MESH,
    data_uri_buffer => MESH,
    count_beyond_blob => MESH,
    mismatched_topology => MESH,
    mismatched_average => MESH,
    landmark_vertex_out_of_range => LINEAGE,
    landmark_vertex_negative => LINEAGE,
    landmark_bad_radius => LINEAGE,
    palette_too_short => LINEAGE,
    palette_bad_colour => LINEAGE,
    weight_map_wrong_length => LINEAGE,
    escape_absolute_mesh => LINEAGE,
    escape_dotdot_mesh => LINEAGE,
    escape_symlink_mesh => LINEAGE,
    escape_genome => LINEAGE,
    escape_regions => LINEAGE,
    escape_average => LINEAGE,
    escape_weight_map_in_regions_file => LINEAGE,
    limit_meioses => LINEAGE,
    limit_id_length => LINEAGE,
    bad_id_characters => LINEAGE,
    limit_seed => LINEAGE,
    fuzz_missing_position_accessor => MESH,
    fuzz_normal_count => MESH,
    zero_vertices => MESH,
    huge_positions => MESH,
    empty_mesh_path => LINEAGE,
    self_couple => LINEAGE,
}

// ------------------------------------------- size limits, generated in a test

/// The good lineage with `edit` applied, written into a fresh temp folder with
/// copies of the meshes it names.
pub(crate) fn temp_lineage(edit: impl FnOnce(String) -> String) -> (tempfile::TempDir, PathBuf) {
    let tmp = tempfile::tempdir().expect("tempdir");
    let dir = tmp.path();
    std::fs::create_dir_all(dir.join("meshes")).expect("mkdir");
    for m in ["a_male.glb", "b_female.glb"] {
        std::fs::copy(
            root().join(CORPUS).join("meshes").join(m),
            dir.join("meshes").join(m),
        )
        .expect("copy mesh");
    }
    let text = edit(std::fs::read_to_string(root().join(CORPUS).join("good.toml")).expect("good"));
    let path = dir.join("lineage.toml");
    std::fs::write(&path, text).expect("write lineage");
    (tmp, path)
}

pub(crate) fn expect_generated_failure(
    name: &str,
    tmp: &tempfile::TempDir,
    lineage: &Path,
    code: u8,
) {
    let lineage = lineage.to_str().expect("utf-8");
    expect_failure(lineage, name, code, &[], Some(tmp.path()));
}

#[test]
fn limit_too_many_individuals() {
    let max = kindred::lineage::MAX_INDIVIDUALS;
    let (tmp, path) = temp_lineage(|good| {
        let mut text = good.replace(
            "children = [{ id = \"cain\" }, { id = \"abel\" }]",
            "children = [",
        );
        // Two founders plus MAX_INDIVIDUALS - 1 children: one too many.
        for i in 0..max - 1 {
            text.push_str(&format!("{{ id = \"c{i}\" }},\n"));
        }
        text.push_str("]\n");
        text
    });
    expect_generated_failure("generated_too_many_individuals", &tmp, &path, LINEAGE);
}

#[test]
fn limit_toml_file_size() {
    let (tmp, path) = temp_lineage(|good| good);
    let file = std::fs::OpenOptions::new()
        .write(true)
        .open(&path)
        .expect("open");
    // A sparse file: the size is checked before anything is read.
    file.set_len(kindred::config::MAX_LINEAGE_BYTES + 1)
        .expect("set_len");
    expect_generated_failure("generated_toml_too_big", &tmp, &path, LINEAGE);
}

#[test]
fn limit_glb_file_size() {
    let (tmp, path) = temp_lineage(|good| good.replace("meshes/b_female.glb", "meshes/huge.glb"));
    let file = std::fs::File::create(tmp.path().join("meshes/huge.glb")).expect("create");
    file.set_len(glb::MAX_GLB_BYTES + 1).expect("set_len");
    expect_generated_failure("generated_glb_too_big", &tmp, &path, MESH);
}

#[test]
fn limit_primitives() {
    let (tmp, path) = temp_lineage(|good| good.replace("meshes/b_female.glb", "meshes/many.glb"));
    let n = glb::MAX_PRIMITIVES + 1;
    let positions: Vec<Vec3> = (0..n * 3)
        .map(|i| Vec3::new(i as f32, (i % 3) as f32, 0.0))
        .collect();
    let topology = Topology {
        primitives: (0..n)
            .map(|p| Primitive {
                vertices: p * 3..p * 3 + 3,
                indices: vec![0, 1, 2],
                uvs: None,
                material: None,
            })
            .collect(),
        materials: Vec::new(),
    };
    let normals = vec![Vec3::Z; positions.len()];
    let extras = serde_json::json!({});
    let mut bytes = Vec::new();
    glb::write(
        &GlbContent {
            topology: &topology,
            positions: &positions,
            normals: &normals,
            name: "many",
            extras: &extras,
            colours: &[],
        },
        &mut bytes,
    );
    std::fs::write(tmp.path().join("meshes/many.glb"), bytes).expect("write");
    expect_generated_failure("generated_too_many_primitives", &tmp, &path, MESH);
}

#[test]
fn limit_vertices_checked_before_allocating() {
    // An accessor count over MAX_VERTICES in a file of a few KB: refused by
    // the count check, never allocated.
    let (tmp, path) = temp_lineage(|good| good.replace("meshes/b_female.glb", "meshes/lying.glb"));
    let a = std::fs::read(root().join(CORPUS).join("meshes/a_male.glb")).expect("a");
    let lying = patch_json(&a, |j| {
        j["accessors"][0]["count"] = serde_json::json!(glb::MAX_VERTICES as u64 * 4);
    });
    std::fs::write(tmp.path().join("meshes/lying.glb"), lying).expect("write");
    expect_generated_failure("generated_vertex_count_beyond_blob", &tmp, &path, MESH);
}

fn genome_with(genes: usize, per_chromosome: usize) -> String {
    let mut text = String::from("[gene]\n");
    for g in 0..genes {
        text.push_str(&format!("g{g} = {{ kind = \"shape\" }}\n"));
    }
    text.push_str("sex = { kind = \"sex\" }\n");
    let names: Vec<String> = (0..genes).map(|g| format!("\"g{g}\"")).collect();
    for (c, chunk) in names.chunks(per_chromosome).enumerate() {
        text.push_str(&format!(
            "[[chromosome]]\nname = \"{c}\"\ngenes = [{}]\n",
            chunk.join(", ")
        ));
    }
    text.push_str("[[chromosome]]\nname = \"sex\"\ngenes = [\"sex\"]\n");
    text
}

fn genome_case(name: &str, genes: usize, per_chromosome: usize) {
    let (tmp, path) = temp_lineage(|good| {
        good.replace("seed = 7", "seed = 7\ngenome = \"genome.toml\"")
            .replace(
                "colour = { skin_1 = [\"A\", \"a\"], skin_2 = [\"B\", \"b\"], eye_1 = [\"E\", \"e\"], eye_2 = [\"F\", \"f\"] }\n",
                "",
            )
    });
    std::fs::write(
        tmp.path().join("genome.toml"),
        genome_with(genes, per_chromosome),
    )
    .expect("genome");
    expect_generated_failure(name, &tmp, &path, LINEAGE);
}

#[test]
fn limit_genes() {
    genome_case(
        "generated_too_many_genes",
        kindred::config::MAX_GENES + 1,
        64,
    );
}

#[test]
fn limit_genes_per_chromosome() {
    genome_case("generated_too_many_genes_per_chromosome", 65, 65);
}

// ------------------------------------------------------------ confinement

fn load(path: &Path, options: &kindred::config::LoadOptions) -> Result<(), String> {
    kindred::config::load_with(path, options)
        .map(|_| ())
        .map_err(|e| e.to_string())
}

#[test]
fn the_examples_load_confined() {
    for example in ["examples/case1.toml", "examples/case2.toml"] {
        kindred::config::load(&root().join(example))
            .unwrap_or_else(|e| panic!("{example} loads confined to examples/: {e}"));
    }
}

#[test]
fn dotdot_that_stays_inside_is_allowed() {
    let (_tmp, path) =
        temp_lineage(|good| good.replace("meshes/a_male.glb", "meshes/../meshes/./a_male.glb"));
    load(&path, &Default::default()).expect("stays inside");
}

#[test]
fn a_symlink_inside_the_folder_is_allowed() {
    let (tmp, path) = temp_lineage(|good| good.replace("meshes/a_male.glb", "link.glb"));
    std::os::unix::fs::symlink("meshes/a_male.glb", tmp.path().join("link.glb")).expect("ln");
    load(&path, &Default::default()).expect("a symlink to a file inside");
}

#[test]
fn a_symlinked_folder_pointing_out_is_refused() {
    let outside = tempfile::tempdir().expect("tempdir");
    std::fs::copy(
        root().join(CORPUS).join("meshes/a_male.glb"),
        outside.path().join("a_male.glb"),
    )
    .expect("copy");
    let (tmp, path) = temp_lineage(|good| good.replace("meshes/a_male.glb", "linked/a_male.glb"));
    std::os::unix::fs::symlink(outside.path(), tmp.path().join("linked")).expect("ln");
    let e = load(&path, &Default::default()).expect_err("refused");
    assert!(
        e.contains("founder \"adam\".mesh: 'linked/a_male.glb' leads through a symlink to")
            && e.contains("--allow-outside"),
        "{e}"
    );
    let allowed = kindred::config::LoadOptions {
        allow_outside: true,
        ..Default::default()
    };
    load(&path, &allowed).expect("allowed with allow_outside");
}

#[test]
fn the_drop_folder_is_the_root_when_given() {
    // drop/sub/lineage.toml names ../shared/a.glb: outside its own folder,
    // inside the drop folder.
    let tmp = tempfile::tempdir().expect("tempdir");
    let drop = tmp.path().join("drop");
    std::fs::create_dir_all(drop.join("sub")).expect("mkdir");
    std::fs::create_dir_all(drop.join("shared")).expect("mkdir");
    let good = std::fs::read_to_string(root().join(CORPUS).join("good.toml")).expect("good");
    let path = drop.join("sub/lineage.toml");
    std::fs::write(&path, good.replace("meshes/", "../shared/")).expect("write");
    let e = load(&path, &Default::default()).expect_err("outside sub/");
    assert!(e.contains("climbs out of the lineage's folder"), "{e}");
    let in_drop = kindred::config::LoadOptions {
        root: Some(drop.clone()),
        allow_outside: false,
    };
    load(&path, &in_drop).expect("inside the drop folder");
    std::fs::write(&path, good.replace("meshes/", "../../")).expect("write");
    let e = load(&path, &in_drop).expect_err("outside the drop folder");
    assert!(e.contains("climbs out of the drop folder"), "{e}");
}

#[test]
fn allow_outside_on_every_command() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let lineage_dir = tmp.path().join("lineage");
    let meshes = tmp.path().join("meshes");
    std::fs::create_dir_all(&lineage_dir).expect("mkdir");
    std::fs::create_dir_all(&meshes).expect("mkdir");
    for m in ["a_male.glb", "b_female.glb"] {
        std::fs::copy(root().join(CORPUS).join("meshes").join(m), meshes.join(m)).expect("copy");
    }
    let good = std::fs::read_to_string(root().join(CORPUS).join("good.toml")).expect("good");
    let path = lineage_dir.join("lineage.toml");
    std::fs::write(&path, good.replace("meshes/", "../meshes/")).expect("write");
    let p = path.to_str().expect("utf-8");
    let out = tmp.path().join("out");
    let o = out.to_str().expect("utf-8");
    let commands: [Vec<&str>; 4] = [
        vec!["run", "-q", p, "--out", o],
        vec!["check", p],
        vec![
            "cross", p, "--father", "adam", "--mother", "eve", "--count", "10",
        ],
        vec!["inspect", p, "cain"],
    ];
    for args in commands {
        let refused = kindred(&args);
        assert_eq!(
            refused.code,
            i32::from(LINEAGE),
            "{args:?}: {}",
            refused.stderr
        );
        assert!(
            refused.stderr.contains("--allow-outside"),
            "{}",
            refused.stderr
        );
        let mut allowed = args.clone();
        allowed.insert(1, "--allow-outside");
        let ok = kindred(&allowed);
        assert_eq!(ok.code, 0, "{allowed:?}: {}", ok.stderr);
    }
    assert!(out.join("manifest.json").is_file());
}

// ------------------------------------------------- fuzz regressions

/// Found by `cargo fuzz run glb`: a primitive naming a POSITION accessor the
/// file does not have made the `gltf` crate's validation index out of bounds.
#[test]
fn fuzz_regression_missing_position_accessor_is_an_error_not_a_panic() {
    let bytes = std::fs::read(
        root()
            .join(CORPUS)
            .join("meshes/fuzz_missing_position_accessor.glb"),
    )
    .expect("committed crash input");
    let e = glb::read(&bytes).expect_err("refused");
    assert!(
        e.message().contains("names accessor 0 for POSITION"),
        "{}",
        e.message()
    );
    // The same for every attribute and the indices, on a clean file.
    let a = std::fs::read(root().join(CORPUS).join("meshes/a_male.glb")).expect("a");
    for key in ["POSITION", "NORMAL", "TEXCOORD_0"] {
        let patched = patch_json(&a, |j| {
            j["meshes"][0]["primitives"][0]["attributes"][key] = serde_json::json!(99);
        });
        assert!(glb::read(&patched).is_err(), "{key}");
    }
    let patched = patch_json(&a, |j| {
        j["meshes"][0]["primitives"][1]["indices"] = serde_json::json!(-1);
    });
    assert!(glb::read(&patched).is_err(), "indices");
}

// ------------------------------------------------------------------- watch

/// Corpus cases dropped one after the other into a watched folder (as edits
/// of one lineage file): each is reported as an error in the status file and
/// the last good output stays byte-identical; the daemon keeps running.
#[test]
fn watch_reports_corpus_cases_and_keeps_the_last_good_output() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let drop = tmp.path().join("drop");
    let meshes = drop.join("meshes");
    std::fs::create_dir_all(&meshes).expect("mkdir");
    for e in std::fs::read_dir(root().join(CORPUS).join("meshes"))
        .expect("meshes")
        .flatten()
    {
        if e.file_type().expect("type").is_file() {
            std::fs::copy(e.path(), meshes.join(e.file_name())).expect("copy");
        }
    }
    let out = tmp.path().join("out");
    let case = |name: &str| {
        std::fs::read_to_string(root().join(CORPUS).join(format!("{name}.toml")))
            .expect("case")
            .replace(&format!("name = \"{name}\""), "name = \"good\"")
    };
    let lineage = drop.join("good.toml");
    std::fs::write(&lineage, case("good")).expect("write");
    let log = tmp.path().join("watch.log");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_kindred"))
        .arg("watch")
        .arg(&drop)
        .arg("--out")
        .arg(&out)
        .args(["--jobs", "2", "--settle", "300"])
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::null())
        .stderr(std::fs::File::create(&log).expect("log"))
        .spawn()
        .expect("kindred watch starts");
    let status_path = out.join("good.status.json");
    let status = |after: u64| -> serde_json::Value {
        let started = std::time::Instant::now();
        loop {
            let s = std::fs::read_to_string(&status_path)
                .ok()
                .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok());
            if let Some(s) = s.filter(|s| s["build"].as_u64().is_some_and(|b| b > after)) {
                return s;
            }
            assert!(
                started.elapsed() < std::time::Duration::from_secs(60),
                "no status after build {after}; log:\n{}",
                std::fs::read_to_string(&log).unwrap_or_default()
            );
            std::thread::sleep(std::time::Duration::from_millis(50));
        }
    };
    let first = status(0);
    assert_eq!(first["state"], "ok", "{first}");
    let good = snapshot(&out.join("good"));
    assert!(good.contains_key(Path::new("manifest.json")));
    let mut build = first["build"].as_u64().expect("build");
    let cases = [
        ("unclosed_table", "unclosed array table"),
        ("missing_mesh", "does not exist"),
        (
            "mismatched_topology",
            "does not share the founders' topology",
        ),
        ("truncated_mesh", "truncated"),
        ("quantized", "KHR_mesh_quantization"),
        ("escape_dotdot_mesh", "climbs out of"),
        ("escape_absolute_mesh", "is an absolute path"),
        ("limit_meioses", "must be between 1 and 4096"),
    ];
    for (name, needle) in cases {
        std::fs::write(&lineage, case(name)).expect("write case");
        let s = status(build);
        build = s["build"].as_u64().expect("build");
        assert_eq!(s["state"], "error", "{name}: {s}");
        let message = s["message"].as_str().unwrap_or_default();
        assert!(message.contains(needle), "{name}: {message}");
        assert!(
            snapshot(&out.join("good")) == good,
            "{name}: the last good output changed"
        );
        assert!(
            child.try_wait().expect("wait").is_none(),
            "{name}: the daemon exited"
        );
    }
    let _ = child.kill();
    let _ = child.wait();
    let names: Vec<String> = std::fs::read_dir(&out)
        .expect("out")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| crate::support::is_leftover(n))
        .collect();
    assert_eq!(names, Vec::<String>::new(), "no staging left");
}

/// Found by `cargo fuzz run glb`: a NORMAL accessor shorter than POSITION was
/// read, and kindred then indexed the normals out of bounds when writing.
#[test]
fn fuzz_regression_normal_count_differing_from_position_is_an_error() {
    let bytes = std::fs::read(root().join(CORPUS).join("meshes/fuzz_normal_count.glb"))
        .expect("committed crash input");
    let e = glb::read(&bytes).expect_err("refused");
    assert!(
        e.message()
            .contains("NORMAL count that differs from POSITION"),
        "{}",
        e.message()
    );
    let a = std::fs::read(root().join(CORPUS).join("meshes/a_male.glb")).expect("a");
    let longer = patch_json(&a, |j| {
        j["accessors"][5]["count"] = serde_json::json!(4);
    });
    assert!(glb::read(&longer).is_err(), "a NORMAL longer than POSITION");
}

#[test]
fn limit_distinct_alleles_is_an_error_not_a_panic() {
    // 18 shape genes x 3,700 founders = 66,600 shape alleles: over the 65,535
    // ids an allele table holds.
    let colour = r#"colour = { skin_1 = ["A", "a"], skin_2 = ["B", "b"], eye_1 = ["E", "e"], eye_2 = ["F", "f"] }"#;
    let mut text = String::from("[lineage]\nname = \"many\"\nseed = 1\n");
    for i in 0..3700 {
        let sex = if i % 2 == 0 { "male" } else { "female" };
        text.push_str(&format!(
            "[[founder]]\nid = \"f{i}\"\nsex = \"{sex}\"\n{colour}\n"
        ));
    }
    let err = kindred::config::load_str(&root().join("many.toml"), &text)
        .expect_err("too many alleles is refused");
    assert_eq!(err.exit_code(), LINEAGE);
    assert!(err.to_string().contains("distinct alleles"), "{err}");
}
