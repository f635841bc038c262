//! Fingerprints for incremental builds: a hash of everything an
//! individual's GLB is made of, stored in the output folder's state file, so
//! that the next build hard-links the GLBs whose inputs did not change
//! instead of expressing them again.
//!
//! The hashes use [`StableHasher`], whose definition is fixed, so a state file
//! written by one build means the same to the next.

use std::collections::BTreeMap;
use std::hash::{Hash, Hasher};
use std::path::Path;

use serde_json::{Value, json};

use crate::genetics::AlleleKind;
use crate::genetics::expression::Phenotype;
use crate::lineage::Lineage;
use crate::mesh::model::Model;
use crate::seed::StableHasher;

/// Name of the build-state file in an output folder.
pub const STATE: &str = ".kindred-state.json";

/// The fingerprints of the previous build of `out` by individual id (empty
/// when there is none or it cannot be read: everything is then rebuilt).
pub fn previous(out: &Path) -> BTreeMap<String, u64> {
    let Ok(text) = std::fs::read_to_string(out.join(STATE)) else {
        return BTreeMap::new();
    };
    let Ok(value) = serde_json::from_str::<Value>(&text) else {
        return BTreeMap::new();
    };
    value
        .get("fingerprints")
        .and_then(Value::as_object)
        .map(|m| {
            m.iter()
                .filter_map(|(k, v)| Some((k.clone(), u64::from_str_radix(v.as_str()?, 16).ok()?)))
                .collect()
        })
        .unwrap_or_default()
}

/// The state file's bytes for these `(id, fingerprint)` pairs.
pub fn state<'a>(prints: impl IntoIterator<Item = (&'a str, u64)>) -> Vec<u8> {
    let prints: BTreeMap<&str, String> = prints
        .into_iter()
        .map(|(id, f)| (id, format!("{f:016x}")))
        .collect();
    json!({ "format": "kindred.state", "version": 1, "fingerprints": prints })
        .to_string()
        .into_bytes()
}

/// Hash of everything shared by all individuals: kindred's version, the
/// settings, topology, averages and zones.
pub fn model(lineage: &Lineage, model: &Model) -> u64 {
    let mut h = StableHasher::default();
    env!("CARGO_PKG_VERSION").hash(&mut h);
    format!("{:?}{:?}", lineage.mesh.expression, lineage.mesh.normals).hash(&mut h);
    model.fingerprint(&mut h);
    h.finish()
}

/// Hash of one founder's own mesh (written as is for the founder).
pub fn founder(model: &Model, founder: usize) -> u64 {
    let mut h = StableHasher::default();
    let (p, n) = model.founder(founder);
    for v in p.iter().chain(n) {
        v.to_array().map(f32::to_bits).hash(&mut h);
    }
    h.finish()
}

/// What one individual's GLB is made of, to be hashed.
pub struct IndividualInputs<'a> {
    /// [`model`]'s hash.
    pub model: u64,
    /// The GLB's node extras.
    pub extras: &'a Value,
    /// The material colours.
    pub colours: &'a [(usize, [f32; 4])],
    /// The phenotype.
    pub phenotype: &'a Phenotype,
    /// `Some(i)` for the founder `i`, whose mesh is written as is.
    pub founder: Option<usize>,
}

/// Hash of one individual's GLB inputs; `founders` holds [`founder`]'s hash
/// of each founder.
pub fn individual(lineage: &Lineage, inputs: &IndividualInputs<'_>, founders: &[u64]) -> u64 {
    let mut h = StableHasher::default();
    inputs.model.hash(&mut h);
    inputs.extras.to_string().hash(&mut h);
    for (m, c) in inputs.colours {
        m.hash(&mut h);
        c.map(f32::to_bits).hash(&mut h);
    }
    inputs.phenotype.sex.hash(&mut h);
    match inputs.founder {
        Some(f) => founders[f].hash(&mut h),
        None => {
            for (gene, e) in &inputs.phenotype.shapes {
                for (allele, w) in e.by_allele() {
                    match &lineage.alleles.get(allele).kind {
                        AlleleKind::Shape { source, .. } => {
                            (gene, *source, w.to_bits(), founders[*source]).hash(&mut h);
                        }
                        AlleleKind::Blend(b) => {
                            for &(source, c) in &b.sources {
                                let x = (w * c).to_bits();
                                ("blend", gene, source, x, founders[source]).hash(&mut h);
                            }
                        }
                        AlleleKind::Colour { .. } | AlleleKind::Sex { .. } => {}
                    }
                }
            }
        }
    }
    h.finish()
}
