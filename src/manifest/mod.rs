//! The manifest format: `manifest.json` of an output folder, the one home of
//! its shape.
//!
//! An output folder holds one GLB per individual and this manifest, which
//! says who everyone is (sex, generation, parents, where they stand in the
//! tree), their genotype and phenotype in the names of [`crate::describe`],
//! and the couples. Every reader in Rust goes through [`Manifest`]; the
//! Blender scripts read the same fields (`blender_scripts/kindred_tree.py`
//! checks them one by one) and the README documents them for users.
//!
//! The writer streams one individual at a time, so writing a manifest takes
//! memory for one entry, not for every individual. The reader ([`read()`],
//! `read.rs`) is lenient where older or hand-written manifests differ
//! (fields kindred added later default; unknown fields are ignored, so newer
//! manifests stay readable) and checks what its readers rely on: unique ids,
//! finite layout, couples naming individuals.

mod read;

pub use read::{Entry, Manifest, Segment, parse, path_in, read};

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use crate::error::{Error, Result};
use crate::genetics::pedigree::Pedigree;

/// File name of the manifest in an output folder.
pub const MANIFEST: &str = "manifest.json";
/// The value of the manifest's `format` field.
pub const FORMAT: &str = "kindred.manifest";
/// The manifest version this kindred writes and reads.
pub const VERSION: u32 = 1;

/// One individual's entry.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Individual {
    /// Stable id (also the GLB's file stem).
    pub id: String,
    /// `female` or `male`.
    pub sex: String,
    /// 0 for founders, one more than the older parent's otherwise.
    pub generation: u32,
    /// Whether this is a founder (no parents in the lineage).
    pub founder: bool,
    /// The father's id (`null` for a founder).
    pub father: Option<String>,
    /// The mother's id (`null` for a founder).
    pub mother: Option<String>,
    /// The population of a simulated person or of a population's listed
    /// founder (absent for everyone else).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub population: Option<String>,
    /// The GLB, relative to the output folder ([`mesh_path`]); `null` for
    /// a person `[output] express` leaves without a mesh.
    pub mesh: Option<String>,
    /// `[x, y]` in the family tree ([`crate::layout`]).
    pub layout: [f64; 2],
    /// Gene → `"paternal/maternal"` allele names ([`crate::describe::genotype_json`]).
    pub genotype: Map<String, Value>,
    /// What shows ([`crate::describe::phenotype_json`]).
    pub phenotype: Map<String, Value>,
    /// Gene → alleles carried but not shown ([`crate::describe::hidden_json`]).
    pub hidden: Map<String, Value>,
    /// Gene → which parental homolog each allele came from, `"PM"`
    /// ([`crate::describe::origin_json`]); empty for a founder.
    pub origin: Map<String, Value>,
}

/// One couple's entry.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoupleEntry {
    /// The father's id.
    pub father: String,
    /// The mother's id.
    pub mother: String,
    /// Their children's ids, in declaration order.
    #[serde(default)]
    pub children: Vec<String>,
}

/// Where an individual's GLB goes, relative to the output folder.
pub fn mesh_path(id: &str) -> String {
    format!("individuals/{id}.glb")
}

/// Father's and mother's ids (`None` for a founder), as the manifest and
/// the GLB's node extras both write them.
pub fn parents(pedigree: &Pedigree, person: usize) -> (Option<&str>, Option<&str>) {
    match pedigree.parents_of(person) {
        Some((f, m)) => (
            Some(pedigree.persons[f].id.as_str()),
            Some(pedigree.persons[m].id.as_str()),
        ),
        None => (None, None),
    }
}

/// The couples of a pedigree as manifest entries.
pub fn couples(pedigree: &Pedigree) -> Vec<CoupleEntry> {
    let id = |p: usize| pedigree.persons[p].id.clone();
    pedigree
        .couples
        .iter()
        .map(|c| CoupleEntry {
            father: id(c.father),
            mother: id(c.mother),
            children: c.children.iter().map(|&ch| id(ch)).collect(),
        })
        .collect()
}

/// Streams a manifest to a file: [`ManifestWriter::create`], one
/// [`ManifestWriter::individual`] per person, then [`ManifestWriter::finish`].
pub struct ManifestWriter<'a> {
    path: &'a Path,
    out: BufWriter<File>,
    written: usize,
}

impl<'a> ManifestWriter<'a> {
    /// Creates the file and writes the header.
    pub fn create(path: &'a Path, lineage: &str, seed: u64) -> Result<Self> {
        let file = File::create(path).map_err(|e| Error::io("create", path, e))?;
        let mut writer = Self {
            path,
            out: BufWriter::new(file),
            written: 0,
        };
        let header = format!(
            "{{\n  \"format\": \"{FORMAT}\",\n  \"version\": {VERSION},\n  \"lineage\": {},\n  \"seed\": {seed},\n  \"individuals\": [",
            Value::from(lineage)
        );
        writer.raw(header.as_bytes())?;
        Ok(writer)
    }

    /// Appends one individual.
    pub fn individual(&mut self, entry: &Individual) -> Result<()> {
        let json = serde_json::to_string(entry)
            .map_err(|e| Error::System(format!("cannot encode a manifest entry: {e}")))?;
        let separator = if self.written == 0 { "" } else { "," };
        self.written += 1;
        self.raw(format!("{separator}\n    {json}").as_bytes())
    }

    /// Writes the couples and the connectors and closes the file.
    pub fn finish(
        mut self,
        couples: &[CoupleEntry],
        connectors: impl Iterator<Item = impl Serialize>,
    ) -> Result<()> {
        let couples = serde_json::to_string(couples)
            .map_err(|e| Error::System(format!("cannot encode the couples: {e}")))?;
        self.raw(format!("\n  ],\n  \"couples\": {couples},\n  \"connectors\": [").as_bytes())?;
        for (i, connector) in connectors.enumerate() {
            if i > 0 {
                self.raw(b",")?;
            }
            let path = self.path;
            serde_json::to_writer(&mut self.out, &connector)
                .map_err(|e| Error::io("write", path, e.into()))?;
        }
        self.raw(b"]\n}\n")?;
        let path = self.path;
        self.out.flush().map_err(|e| Error::io("write", path, e))
    }

    fn raw(&mut self, bytes: &[u8]) -> Result<()> {
        let path = self.path;
        self.out
            .write_all(bytes)
            .map_err(|e| Error::io("write", path, e))
    }
}
