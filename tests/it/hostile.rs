//! Inputs an adversarial user would try (issue 16): decoding amplification
//! under an address-space limit, founders sharing one file, FIFOs, devices
//! and symlink loops, many problems at once, dropped glTF features, command
//! line edges (--jobs, panics, closed pipes, a Blender that saves nothing),
//! and messages (long ids). Goldens of the generated cases live with the
//! corpus's (`tests/corpus/expected/generated_*`).

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use kindred::error::exit;
use kindred::mesh::glb;

use crate::corpus::{
    expect_failure, expect_generated_failure, glb_container, patch_json, temp_lineage,
};
use crate::support::{Run, kindred, root};

const LINEAGE: u8 = exit::LINEAGE;
const MESH: u8 = exit::MESH;

/// One gibibyte: the address-space limit the amplification cases run under.
pub const ONE_GIB: u64 = 1 << 30;

/// A GLB of 256 primitives sharing one POSITION accessor (3 vertices) and
/// one `u8` index accessor of `index_bytes` zero indices: small on disk,
/// 256 × 4 × `index_bytes` bytes once each primitive holds its indices.
pub fn amplification_glb(index_bytes: usize) -> Vec<u8> {
    let mut bin: Vec<u8> = [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]
        .iter()
        .flat_map(|f| f.to_le_bytes())
        .collect();
    bin.resize(36 + index_bytes, 0);
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let primitive = serde_json::json!({ "attributes": { "POSITION": 0 }, "indices": 1 });
    let json = serde_json::json!({
        "asset": { "version": "2.0" },
        "buffers": [{ "byteLength": bin.len() }],
        "bufferViews": [
            { "buffer": 0, "byteOffset": 0, "byteLength": 36 },
            { "buffer": 0, "byteOffset": 36, "byteLength": index_bytes },
        ],
        "accessors": [
            { "bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
              "min": [0.0, 0.0, 0.0], "max": [1.0, 1.0, 0.0] },
            { "bufferView": 1, "componentType": 5121, "count": index_bytes, "type": "SCALAR" },
        ],
        "meshes": [{ "primitives": vec![primitive; glb::MAX_PRIMITIVES] }],
        "nodes": [{ "mesh": 0 }],
        "scenes": [{ "nodes": [0] }],
        "scene": 0,
    });
    let mut chunk = Vec::with_capacity(8 + bin.len());
    chunk.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    chunk.extend_from_slice(b"BIN\0");
    chunk.extend_from_slice(&bin);
    glb_container(&json, &chunk)
}

/// 12 MiB of indices (a multiple of 3): about 12 GiB if each primitive decoded its own.
pub const AMPLIFICATION_INDICES: usize = 12 * 1024 * 1024;

/// Runs `kindred ARGS` in the repository root under an address-space limit.
fn kindred_limited(limit: u64, args: &[&str]) -> Run {
    let output = Command::new("prlimit")
        .arg(format!("--as={limit}"))
        .arg("--")
        .arg(env!("CARGO_BIN_EXE_kindred"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("prlimit runs");
    Run {
        code: output.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&output.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&output.stderr).into_owned(),
    }
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 temp path")
}

#[test]
fn the_amplification_glb_is_refused_with_exit_4_under_a_1_gib_limit() {
    let (tmp, path) = temp_lineage(|g| g.replace("meshes/b_female.glb", "meshes/amp.glb"));
    std::fs::write(
        tmp.path().join("meshes/amp.glb"),
        amplification_glb(AMPLIFICATION_INDICES),
    )
    .expect("write");
    let out = tmp.path().join("out");
    for args in [
        vec!["check", s(&path)],
        vec!["run", "-q", "--jobs", "1", s(&path), "--out", s(&out)],
    ] {
        let r = kindred_limited(ONE_GIB, &args);
        assert_eq!(r.code, i32::from(MESH), "{args:?}: {}", r.stderr);
        assert!(
            r.stderr.contains("decoding it would take 12288 MiB")
                && r.stderr.contains("over the 256 MiB limit"),
            "{}",
            r.stderr
        );
    }
    assert!(!out.exists(), "nothing written");
}

#[test]
fn founders_naming_one_file_read_it_once() {
    let (_tmp, path) = temp_lineage(|g| g.replace("meshes/b_female.glb", "meshes/a_male.glb"));
    let lineage = kindred::config::load(&path).expect("loads");
    let mut reads = 0;
    let assets = kindred::mesh::assets::load_assets_with(&lineage, &mut |p| {
        reads += 1;
        glb::read_file(p)
    })
    .unwrap_or_else(|_| panic!("meshes load"));
    assert_eq!(
        assets.founder_mesh,
        [0, 0],
        "both founders have the one mesh"
    );
    assert_eq!(assets.meshes.len(), 1, "the mesh is held once");
    assert_eq!(reads, 1, "one read for two founders naming one file");
}

/// 3,000 founders of one look: held per founder, their MakeHuman meshes
/// (a read copy, positions, normals and displacements, ~1.7 MB each) would
/// need about 5 GB; held once, `check` and `run` fit in 1 GiB.
#[test]
fn founders_naming_one_file_are_held_once_in_memory() {
    let (tmp, path) = temp_lineage(|_| {
        let mut t = String::from(
            "[lineage]\nname = \"one_look\"\nseed = 1\ngenome = \"one_gene.toml\"\n\
             [[founder]]\nid = \"adam\"\nsex = \"male\"\nmesh = \"meshes/human.glb\"\n",
        );
        for i in 0..3_000 {
            t += &format!(
                "[[founder]]\nid = \"w{i}\"\nsex = \"female\"\nmesh = \"meshes/human.glb\"\n"
            );
        }
        t += "[[couple]]\nfather = \"adam\"\nmother = \"w0\"\nchildren = [{ id = \"kid\" }]\n";
        t
    });
    std::fs::copy(
        root().join("examples/founders/caucasian_male.glb"),
        tmp.path().join("meshes/human.glb"),
    )
    .expect("copy mesh");
    std::fs::write(
        tmp.path().join("one_gene.toml"),
        "[gene]\nshape = { kind = \"shape\" }\nsex = { kind = \"sex\" }\n[[chromosome]]\nname = \"1\"\ngenes = [\"shape\"]\n[[chromosome]]\nname = \"sex\"\ngenes = [\"sex\"]\n",
    )
    .expect("genome");
    let r = kindred_limited(ONE_GIB, &["check", s(&path)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.contains("3001 founders"), "{}", r.stdout);
}

fn mkfifo(path: &Path) {
    let status = Command::new("mkfifo").arg(path).status().expect("mkfifo");
    assert!(status.success());
}

#[test]
fn a_fifo_as_a_mesh_is_refused_without_hanging() {
    let (tmp, path) = temp_lineage(|g| g.replace("meshes/b_female.glb", "meshes/pipe.glb"));
    mkfifo(&tmp.path().join("meshes/pipe.glb"));
    expect_generated_failure("generated_fifo_mesh", &tmp, &path, MESH);
}

#[test]
fn a_fifo_as_a_regions_file_is_refused_without_hanging() {
    let (tmp, path) = temp_lineage(|g| g + "\n[mesh]\nregions = \"pipe.toml\"\n");
    mkfifo(&tmp.path().join("pipe.toml"));
    expect_generated_failure("generated_fifo_regions", &tmp, &path, LINEAGE);
}

#[test]
fn dev_zero_as_the_genome_is_refused_even_when_allowed_outside() {
    let (tmp, path) = temp_lineage(|g| g.replace("seed = 7", "seed = 7\ngenome = \"/dev/zero\""));
    expect_failure(
        s(&path),
        "generated_dev_zero_genome",
        LINEAGE,
        &["--allow-outside"],
        Some(tmp.path()),
    );
}

#[test]
fn a_symlink_loop_is_called_a_loop() {
    let (tmp, path) = temp_lineage(|g| g.replace("meshes/b_female.glb", "meshes/loop.glb"));
    let link = tmp.path().join("meshes/loop.glb");
    std::os::unix::fs::symlink(&link, &link).expect("ln");
    expect_generated_failure("generated_symlink_loop_mesh", &tmp, &path, MESH);
}

// ------------------------------------------------ many problems, linear time

/// The corpus meshes' founders with many problems of one kind; `check`
/// prints the first 50 and counts the rest.
fn many(kind: &str, n: usize) -> String {
    let colour = r#"colour = { skin_1 = ["A", "a"], skin_2 = ["B", "b"], eye_1 = ["E", "e"], eye_2 = ["F", "f"] }"#;
    let founder =
        |id: &str, sex: &str| format!("[[founder]]\nid = \"{id}\"\nsex = \"{sex}\"\n{colour}\n");
    let mut t = format!("[lineage]\nname = \"{kind}\"\nseed = 1\n");
    match kind {
        "cycle" => {
            t += &founder("eve", "female");
            for i in 0..n {
                let father = if i == 0 { n - 1 } else { i - 1 };
                t += &format!(
                    "[[couple]]\nfather = \"c{father}\"\nmother = \"eve\"\nchildren = [{{ id = \"c{i}\", sex = \"male\" }}]\n"
                );
            }
        }
        "unknown" => {
            t += &founder("adam", "male");
            t += "[dominance.genes]\n";
            for i in 0..n {
                t += &format!("nogene{i} = \"complete\"\n");
            }
        }
        "couples" => {
            t += &founder("adam", "male");
            t += &founder("eve", "female");
            for _ in 0..n {
                t += "[[couple]]\nfather = \"adam\"\nmother = \"eve\"\n";
            }
        }
        "landmarks" => {
            t += &founder("adam", "male").replace(
                "[[founder]]\n",
                "[[founder]]\nmesh = \"meshes/a_male.glb\"\n",
            );
            t += &founder("eve", "female").replace(
                "[[founder]]\n",
                "[[founder]]\nmesh = \"meshes/b_female.glb\"\n",
            );
            t += "[region.nose_width]\nradius = 1.0\nlandmarks = [\n";
            for i in 0..n {
                t += &format!("  {{ vertex = {} }},\n", 1000 + i);
            }
            t += "]\n";
        }
        _ => unreachable!("{kind}"),
    }
    t
}

#[test]
fn thousands_of_problems_are_printed_50_then_counted() {
    let n = 20_000;
    for (kind, problems) in [
        ("cycle", n),
        ("unknown", n),
        ("couples", n - 1),
        ("landmarks", n),
    ] {
        let (_tmp, path) = temp_lineage(|_| many(kind, n));
        let r = kindred(&["check", s(&path)]);
        assert_eq!(r.code, i32::from(LINEAGE), "{kind}: {}", r.stderr);
        let lines: Vec<&str> = r.stderr.lines().collect();
        assert_eq!(
            lines.len(),
            51,
            "{kind}: {}",
            &r.stderr[..r.stderr.len().min(2000)]
        );
        assert_eq!(
            lines[50],
            format!(
                "… and {} more problems (fix these first and check again)",
                problems - 50
            ),
            "{kind}"
        );
    }
}

#[test]
fn a_valid_lineage_of_many_founders_married_to_one_checks() {
    let (tmp, path) = temp_lineage(|_| {
        let mut t = String::from(
            "[lineage]\nname = \"married\"\nseed = 1\ngenome = \"one_gene.toml\"\n[[founder]]\nid = \"adam\"\nsex = \"male\"\n",
        );
        for i in 0..20_000 {
            t += &format!(
                "[[founder]]\nid = \"w{i}\"\nsex = \"female\"\n[[couple]]\nfather = \"adam\"\nmother = \"w{i}\"\n"
            );
        }
        t
    });
    std::fs::write(
        tmp.path().join("one_gene.toml"),
        "[gene]\nshape = { kind = \"shape\" }\nsex = { kind = \"sex\" }\n[[chromosome]]\nname = \"1\"\ngenes = [\"shape\"]\n[[chromosome]]\nname = \"sex\"\ngenes = [\"sex\"]\n",
    )
    .expect("genome");
    let r = kindred(&["check", s(&path)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stdout.contains("20001 founders"), "{}", r.stdout);
}

// ------------------------------------------------------ dropped features

#[test]
fn check_warns_about_a_node_transform_and_refuses_broken_rigs() {
    let (tmp, path) = temp_lineage(|g| g.replace("meshes/b_female.glb", "meshes/rigged.glb"));
    let a = std::fs::read(tmp.path().join("meshes/a_male.glb")).expect("a");
    let write = |edit: &dyn Fn(&mut serde_json::Value)| {
        std::fs::write(tmp.path().join("meshes/rigged.glb"), patch_json(&a, edit)).expect("write");
    };
    // A transform on the mesh's node is read past, with a warning.
    write(&|j| j["nodes"][0]["scale"] = serde_json::json!([2.0, 2.0, 2.0]));
    let r = kindred(&["check", s(&path)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(
        r.stdout
            .contains("scale [2.0, 2.0, 2.0]) that kindred does not apply"),
        "{}",
        r.stdout
    );
    let out = tmp.path().join("out");
    let r = kindred(&["run", "-q", s(&path), "--out", s(&out)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(r.stderr.contains("warning: "), "{}", r.stderr);
    // Rigs kindred cannot carry are refused, naming the file and the part.
    type Edit<'a> = &'a dyn Fn(&mut serde_json::Value);
    let broken: [(Edit, &str); 3] = [
        (
            &|j| {
                j["animations"] = serde_json::json!([{
                    "channels": [{ "sampler": 0, "target": { "node": 0, "path": "scale" } }],
                    "samplers": [{ "input": 2, "output": 0 }],
                }]);
            },
            "a key time accessor has the unsupported type",
        ),
        (&|j| j["skins"] = serde_json::json!([{ "joints": [0] }]), ""),
        (
            &|j| {
                j["nodes"][0]["skin"] = serde_json::json!(0);
                j["skins"] = serde_json::json!([{ "joints": [0] }]);
            },
            "has no JOINTS_0/WEIGHTS_0 although the mesh has a skin",
        ),
    ];
    for (edit, needle) in broken {
        write(edit);
        let r = kindred(&["check", s(&path)]);
        if needle.is_empty() {
            // A skin no node uses skins nothing: the mesh is plain.
            assert_eq!(r.code, 0, "{}", r.stderr);
            continue;
        }
        assert_eq!(r.code, 4, "{needle}: {}", r.stderr);
        assert!(
            r.stderr.contains("rigged.glb") && r.stderr.contains(needle),
            "{needle}: {}",
            r.stderr
        );
    }
    // A morph target on one primitive only.
    write(&|j| j["meshes"][0]["primitives"][0]["targets"] = serde_json::json!([{ "POSITION": 0 }]));
    let r = kindred(&["check", s(&path)]);
    assert_eq!(r.code, 4, "{}", r.stderr);
    assert!(
        r.stderr.contains("rigged.glb") && r.stderr.contains("different numbers of morph targets"),
        "{}",
        r.stderr
    );
}

// --------------------------------------------------------- command line

#[test]
fn jobs_beyond_4_per_core_are_refused() {
    let r = kindred(&[
        "run",
        "-q",
        "tests/corpus/good.toml",
        "--jobs",
        "18446744073709551615",
    ]);
    assert_eq!(r.code, i32::from(exit::USAGE), "{}", r.stderr);
    assert!(r.stderr.contains("4 per core"), "{}", r.stderr);
    let r = kindred(&["watch", "tests/corpus", "--jobs", "10000"]);
    assert_eq!(r.code, i32::from(exit::USAGE), "{}", r.stderr);
}

#[test]
fn a_panic_is_an_internal_error_with_exit_1() {
    let output = crate::support::kindred_command()
        .args(["check", "tests/corpus/good.toml"])
        .env("KINDRED_TEST_PANIC", "1")
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(
        output.status.code(),
        Some(i32::from(exit::INTERNAL)),
        "{stderr}"
    );
    assert!(
        stderr.starts_with("error: internal error: ") && stderr.contains("please report it"),
        "{stderr}"
    );
}

#[test]
fn a_closed_stdout_pipe_is_a_clean_exit() {
    let mut child = crate::support::kindred_command()
        .args([
            "cross",
            "tests/corpus/good.toml",
            "--father",
            "adam",
            "--mother",
            "eve",
            "--count",
            "1000000",
            "--json",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let mut first = String::new();
    BufReader::new(child.stdout.take().expect("stdout"))
        .read_line(&mut first)
        .expect("a line");
    // The reader (here, as `head -1` would) closes the pipe.
    assert!(first.starts_with('{'), "{first}");
    let output = child.wait_with_output().expect("wait");
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert_eq!(String::from_utf8_lossy(&output.stderr), "");
}

#[test]
fn a_missing_lineage_file_is_exit_3_as_documented() {
    let r = kindred(&["check", "tests/corpus/no_such_lineage.toml"]);
    assert_eq!(r.code, i32::from(LINEAGE), "{}", r.stderr);
    assert!(r.stderr.contains("does not exist"), "{}", r.stderr);
    let readme = std::fs::read_to_string(root().join("README.md")).expect("readme");
    assert!(readme.contains("| 3 | invalid, missing or unreadable lineage"));
    assert_eq!(
        kindred::Error::System(String::new()).exit_code(),
        exit::SYSTEM,
        "runtime faults are not usage errors"
    );
}

#[test]
fn tree_fails_when_blender_saves_nothing() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let out = tmp.path().join("out");
    let r = kindred(&["run", "-q", "tests/corpus/good.toml", "--out", s(&out)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    // A "Blender" that exits 0 without doing anything.
    let fake = tmp.path().join("blender");
    std::fs::write(&fake, "#!/bin/sh\nexit 0\n").expect("write");
    let _ = Command::new("chmod").arg("+x").arg(&fake).status();
    let r = kindred(&["tree", s(&out), "--blender", s(&fake)]);
    assert_eq!(r.code, i32::from(exit::TOOL), "{}", r.stderr);
    assert!(r.stderr.contains("without saving"), "{}", r.stderr);
    assert!(!PathBuf::from(format!("{}.blend", out.display())).exists());
}

#[test]
fn a_10_kb_id_is_cut_in_messages() {
    let id = "x".repeat(10_000);
    let (_tmp, path) = temp_lineage(|g| g.replace("id = \"cain\"", &format!("id = \"{id}\"")));
    let r = kindred(&["check", s(&path)]);
    assert_eq!(r.code, i32::from(LINEAGE), "{}", r.stderr);
    assert!(
        r.stderr.lines().all(|l| l.chars().count() < 400),
        "{}",
        &r.stderr[..r.stderr.len().min(600)]
    );
    assert!(r.stderr.contains("…' (10000 characters)"), "{}", r.stderr);
}
