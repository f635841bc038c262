//! The synthetic founders of `tests/corpus/meshes/`, made by kindred's own writer, and their broken variants.

use super::*;

// ------------------------------------------------------------ synthetic GLBs

/// A small founder: a 3×3 grid of skin (8 triangles) and one eye triangle,
/// with UVs and the default genome's `skin` and `eye` materials. `bump`
/// moves the grid's centre vertex, so founders differ in shape only.
pub(crate) fn founder_glb(bump: f32, extra_eye_vertex: bool) -> Vec<u8> {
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
    glb_bytes(&topology, &positions, &normals, "founder", &extras)
}

/// Rewrites a GLB's JSON chunk with `f` (the binary chunk is kept).
pub(crate) fn patch_json(glb: &[u8], f: impl FnOnce(&mut serde_json::Value)) -> Vec<u8> {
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
pub(crate) fn glb_container(json: &serde_json::Value, chunks: &[u8]) -> Vec<u8> {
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
pub(crate) fn synthetic_meshes() -> BTreeMap<&'static str, Vec<u8>> {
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
    // Same vertices, the first quad split along its other diagonal (what
    // Blender's exporter does to a quad base when the founders' shapes
    // differ).
    m.insert("other_triangles.glb", {
        let mut mesh = glb::read(&a).expect("the synthetic founder reads");
        mesh.topology.primitives[0].indices[..6].copy_from_slice(&[0, 1, 3, 1, 4, 3]);
        let normals = mesh.normals.clone().expect("normals");
        glb_bytes(
            &mesh.topology,
            &mesh.positions,
            &normals,
            "founder",
            &serde_json::json!({}),
        )
    });
    // A PNG image named `.glb` (signature, IHDR, IDAT, IEND of a 1x1 image).
    m.insert(
        "png_image.glb",
        [
            &b"\x89PNG\r\n\x1a\n"[..],
            b"\0\0\0\x0dIHDR\0\0\0\x01\0\0\0\x01\x08\x06\0\0\0\x1f\x15\xc4\x89",
            b"\0\0\0\x0dIDATx\x9cc\xf8\x0f\0\0\x01\x01\0\x05\x18\xd8N",
            b"\0\0\0\0IEND\xaeB`\x82",
        ]
        .concat(),
    );
    // An accessor claiming far more vertices than the binary chunk holds.
    m.insert(
        "count_beyond_blob.glb",
        patch_json(&a, |j| {
            j["accessors"][0]["count"] = serde_json::json!(3_000_000);
        }),
    );
    m
}

/// The Blender-made Draco founder really is Draco-compressed (it is
/// regenerated by `tests/corpus/meshes/make_draco.py`, not by the tests).
#[test]
pub(crate) fn the_blender_draco_founder_requires_draco() {
    let path = root().join(CORPUS).join("meshes/draco_from_blender.glb");
    let draco = std::fs::read(&path).expect("draco_from_blender.glb");
    assert_eq!(&draco[..4], b"glTF");
    let json_len = u32::from_le_bytes(draco[12..16].try_into().expect("4 bytes")) as usize;
    let json: serde_json::Value =
        serde_json::from_slice(&draco[20..20 + json_len]).expect("json chunk");
    assert!(
        json["extensionsRequired"]
            .to_string()
            .contains("KHR_draco_mesh_compression"),
        "{} does not require KHR_draco_mesh_compression",
        path.display()
    );
}

/// The committed GLBs are what the generator makes (KINDRED_BLESS=1 rewrites).
#[test]
pub(crate) fn synthetic_meshes_are_up_to_date() {
    for (name, bytes) in synthetic_meshes() {
        golden_at(&format!("meshes/{name}"), &bytes);
    }
}
