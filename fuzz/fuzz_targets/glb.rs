//! Arbitrary bytes as a founder GLB.
//!
//! A file that reads goes on through kindred's own validation: the topology
//! check against itself (must match) and against a reference founder (must not
//! panic), then kindred's writer and a re-read, which must give back the same
//! topology and positions.
#![no_main]

use std::sync::OnceLock;

use glam::Vec3;
use kindred::mesh::glb::{self, GlbContent};
use kindred::mesh::topology::first_difference;
use kindred::mesh::{MeshFile, normals::unit_or};
use libfuzzer_sys::fuzz_target;

/// A committed seed (a small synthetic founder written by kindred's writer).
fn reference() -> &'static MeshFile {
    static REFERENCE: OnceLock<MeshFile> = OnceLock::new();
    REFERENCE.get_or_init(|| {
        glb::read(include_bytes!("../corpus/glb/two_primitives.glb"))
            .expect("the reference seed reads")
    })
}

fuzz_target!(|data: &[u8]| {
    let Ok(mesh) = glb::read(data) else {
        return;
    };
    assert_eq!(
        first_difference(&mesh.topology, &mesh.topology, "itself"),
        None,
        "a mesh must match its own topology"
    );
    let _ = first_difference(&reference().topology, &mesh.topology, "reference");
    let _ = first_difference(&mesh.topology, &reference().topology, "fuzzed");

    let normals: Vec<Vec3> = match &mesh.normals {
        Some(n) => n.iter().map(|v| unit_or(*v, Vec3::Y)).collect(),
        None => vec![Vec3::Y; mesh.positions.len()],
    };
    let extras = serde_json::json!({ "kindred": { "id": "fuzz" } });
    let content = GlbContent {
        topology: &mesh.topology,
        positions: &mesh.positions,
        normals: &normals,
        name: "fuzz",
        extras: &extras,
        colours: &[(0, [0.5, 0.5, 0.5, 1.0])],
        rig: None,
    };
    let mut bytes = Vec::new();
    glb::write(&content, &mut bytes);
    let again = match glb::read(&bytes) {
        Ok(m) => m,
        Err(e) => panic!("kindred cannot re-read its own GLB: {}", e.message()),
    };
    assert_eq!(
        first_difference(&mesh.topology, &again.topology, "original"),
        None,
        "the written GLB must keep the topology"
    );
    assert_eq!(mesh.positions, again.positions, "positions must round-trip");
});
