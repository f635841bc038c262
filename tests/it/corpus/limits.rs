//! Size limits, generated in a temporary folder (too big to commit).

use super::*;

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
pub(crate) fn limit_too_many_individuals() {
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
pub(crate) fn limit_toml_file_size() {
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
pub(crate) fn limit_glb_file_size() {
    let (tmp, path) = temp_lineage(|good| good.replace("meshes/b_female.glb", "meshes/huge.glb"));
    let file = std::fs::File::create(tmp.path().join("meshes/huge.glb")).expect("create");
    file.set_len(glb::MAX_GLB_BYTES + 1).expect("set_len");
    expect_generated_failure("generated_glb_too_big", &tmp, &path, MESH);
}

#[test]
pub(crate) fn limit_primitives() {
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
    let bytes = glb_bytes(&topology, &positions, &normals, "many", &extras);
    std::fs::write(tmp.path().join("meshes/many.glb"), bytes).expect("write");
    expect_generated_failure("generated_too_many_primitives", &tmp, &path, MESH);
}

#[test]
pub(crate) fn limit_vertices_checked_before_allocating() {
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

pub(crate) fn genome_with(genes: usize, per_chromosome: usize) -> String {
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

pub(crate) fn genome_case(name: &str, genes: usize, per_chromosome: usize) {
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
pub(crate) fn limit_genes() {
    genome_case(
        "generated_too_many_genes",
        kindred::config::MAX_GENES + 1,
        64,
    );
}

#[test]
pub(crate) fn limit_genes_per_chromosome() {
    genome_case("generated_too_many_genes_per_chromosome", 65, 65);
}
