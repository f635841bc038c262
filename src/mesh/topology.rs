//! The shared-topology check: every founder must have the same primitives,
//! vertex counts, index buffers and UVs as the first, so that vertex `i`
//! means the same point of the body in every file.

use super::Topology;

/// Largest UV difference still taken as equal (exporters round differently).
const UV_TOLERANCE: f32 = 1e-5;

/// Advice appended to every mismatch.
pub const ADVICE: &str = "export every founder from one mesh (same object, different shapes), smooth-shaded, \
with Compression off, through kindred's export_founders.py or Blender add-on (they split quads along \
the same diagonals for every founder; Blender's own exporter splits each quad by its shape)";

/// The first difference between two topologies, described for the user, or
/// `None` when they match. `reference` names the first founder's file.
pub fn first_difference(expected: &Topology, found: &Topology, reference: &str) -> Option<String> {
    if expected.primitives.len() != found.primitives.len() {
        return Some(format!(
            "it has {} primitives but {reference} has {}",
            found.primitives.len(),
            expected.primitives.len()
        ));
    }
    for (i, (a, b)) in expected
        .primitives
        .iter()
        .zip(&found.primitives)
        .enumerate()
    {
        let (na, nb) = (a.vertices.len(), b.vertices.len());
        if na != nb {
            return Some(format!(
                "primitive {i} has {nb} vertices but {reference} has {na}"
            ));
        }
        if a.indices.len() != b.indices.len() {
            return Some(format!(
                "primitive {i} has {} triangles but {reference} has {}",
                b.indices.len() / 3,
                a.indices.len() / 3
            ));
        }
        if let Some(k) = a.indices.iter().zip(&b.indices).position(|(x, y)| x != y) {
            return Some(format!(
                "primitive {i} differs from {reference} in its index buffer at triangle {} (index {} vs {})",
                k / 3,
                b.indices[k],
                a.indices[k]
            ));
        }
        match (&a.uvs, &b.uvs) {
            (Some(ua), Some(ub)) => {
                let differs = |(x, y): (&[f32; 2], &[f32; 2])| {
                    (x[0] - y[0]).abs() > UV_TOLERANCE || (x[1] - y[1]).abs() > UV_TOLERANCE
                };
                if let Some(v) = ua.iter().zip(ub).position(differs) {
                    return Some(format!(
                        "primitive {i} has different UVs from {reference} at vertex {v}"
                    ));
                }
            }
            (None, None) => {}
            (Some(_), None) => {
                return Some(format!("primitive {i} has no UVs but {reference} has"));
            }
            (None, Some(_)) => {
                return Some(format!("primitive {i} has UVs but {reference} has none"));
            }
        }
        let name = |t: &Topology, m: Option<usize>| {
            m.and_then(|m| t.materials.get(m))
                .and_then(|m| m.name.clone())
        };
        if name(expected, a.material) != name(found, b.material) {
            return Some(format!(
                "primitive {i} uses material {:?} but {reference} uses {:?}",
                name(found, b.material).unwrap_or_default(),
                name(expected, a.material).unwrap_or_default()
            ));
        }
    }
    None
}
