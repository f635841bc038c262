//! Path confinement: what a lineage may name outside its folder.

use super::*;

// ------------------------------------------------------------ confinement

pub(crate) fn load(path: &Path, options: &kindred::config::LoadOptions) -> Result<(), String> {
    kindred::config::load_with(path, options)
        .map(|_| ())
        .map_err(|e| e.to_string())
}

#[test]
pub(crate) fn the_examples_load_confined() {
    for example in ["examples/case1.toml", "examples/case2.toml"] {
        kindred::config::load(&root().join(example))
            .unwrap_or_else(|e| panic!("{example} loads confined to examples/: {e}"));
    }
}

#[test]
pub(crate) fn dotdot_that_stays_inside_is_allowed() {
    let (_tmp, path) =
        temp_lineage(|good| good.replace("meshes/a_male.glb", "meshes/../meshes/./a_male.glb"));
    load(&path, &Default::default()).expect("stays inside");
}

#[test]
pub(crate) fn a_symlink_inside_the_folder_is_allowed() {
    let (tmp, path) = temp_lineage(|good| good.replace("meshes/a_male.glb", "link.glb"));
    std::os::unix::fs::symlink("meshes/a_male.glb", tmp.path().join("link.glb")).expect("ln");
    load(&path, &Default::default()).expect("a symlink to a file inside");
}

#[test]
pub(crate) fn a_symlinked_folder_pointing_out_is_refused() {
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
pub(crate) fn the_drop_folder_is_the_root_when_given() {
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
pub(crate) fn allow_outside_on_every_command() {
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
