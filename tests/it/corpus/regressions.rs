//! Fuzz regressions and the watch daemon on the corpus.

use super::*;

// ------------------------------------------------- fuzz regressions

/// Found by `cargo fuzz run glb`: a primitive naming a POSITION accessor the
/// file does not have made the `gltf` crate's validation index out of bounds.
#[test]
pub(crate) fn fuzz_regression_missing_position_accessor_is_an_error_not_a_panic() {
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
pub(crate) fn watch_reports_corpus_cases_and_keeps_the_last_good_output() {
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
pub(crate) fn fuzz_regression_normal_count_differing_from_position_is_an_error() {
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
pub(crate) fn limit_distinct_alleles_is_an_error_not_a_panic() {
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
