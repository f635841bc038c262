//! Reading an output folder's `manifest.json` (the pedigree chart, the web
//! viewer, `merge`'s checks): the fields readers use, typed, lenient about
//! what older manifests lack.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::CoupleEntry;
use crate::error::{Error, Location, Problem, Result};

/// A whole manifest.
#[derive(Debug, Deserialize)]
pub struct Manifest {
    /// `"kindred.manifest"`.
    pub format: String,
    /// The lineage's name.
    pub lineage: String,
    /// Everyone, in the lineage's order.
    pub individuals: Vec<Entry>,
    /// Who had children with whom.
    #[serde(default)]
    pub couples: Vec<CoupleEntry>,
    /// The shared connector segments (absent in manifests written before
    /// kindred computed them).
    #[serde(default)]
    pub connectors: Option<Vec<Segment>>,
}

/// One individual.
#[derive(Debug, Deserialize)]
pub struct Entry {
    /// Its id.
    pub id: String,
    /// `male`, `female` (anything else is drawn as unknown sex).
    pub sex: String,
    /// Its generation row.
    pub generation: u32,
    /// Whether it is a founder.
    #[serde(default)]
    pub founder: bool,
    /// The father's id (`None` for a founder).
    #[serde(default)]
    pub father: Option<String>,
    /// The mother's id (`None` for a founder).
    #[serde(default)]
    pub mother: Option<String>,
    /// Its GLB, relative to the output folder (`None`: not expressed, see
    /// `[output] express`).
    #[serde(default)]
    pub mesh: Option<String>,
    /// Its population, for simulated persons.
    #[serde(default)]
    pub population: Option<String>,
    /// `[x, y]` in layout units.
    pub layout: [f64; 2],
    /// `{gene: [paternal, maternal]}`.
    #[serde(default)]
    pub genotype: BTreeMap<String, [String; 2]>,
    /// `{gene: [allele]}` carried hidden; `None` in older manifests.
    #[serde(default)]
    pub hidden: Option<BTreeMap<String, Vec<String>>>,
    /// `{gene: "PM"}`: the parent's homolog each allele was copied from
    /// ([`crate::describe::origin_json`]); empty for founders and in older
    /// manifests.
    #[serde(default)]
    pub origin: BTreeMap<String, String>,
}

/// One connector segment, as [`crate::layout::ConnectorEntry`] writes it.
#[derive(Debug, Deserialize)]
pub struct Segment {
    /// `marriage`, `descent`, `sibship` or `drop`.
    pub kind: String,
    /// Start `[x, y]`.
    pub from: [f64; 2],
    /// End `[x, y]`.
    pub to: [f64; 2],
    /// For drops, the child.
    #[serde(default)]
    pub child: Option<String>,
}

/// The manifest path of an output folder.
pub fn path_in(out: &Path) -> PathBuf {
    out.join(super::MANIFEST)
}

/// Reads and checks `OUT/manifest.json`.
pub fn read(out: &Path) -> Result<Manifest> {
    let path = path_in(out);
    let text = std::fs::read_to_string(&path).map_err(|e| Error::io("read", &path, e))?;
    parse(&path, &text)
}

/// Parses a manifest's text (`path` names it in errors).
pub fn parse(path: &Path, text: &str) -> Result<Manifest> {
    let bad = |field: &str, message: String| {
        Error::Lineage(vec![Problem::new(Location::file(path), field, message)])
    };
    let manifest: Manifest = serde_json::from_str(text).map_err(|e| {
        let offset = text
            .lines()
            .take(e.line().saturating_sub(1))
            .map(|l| l.len() + 1)
            .sum::<usize>()
            + e.column().saturating_sub(1);
        Error::Lineage(vec![Problem::new(
            Location::at(path, text, offset),
            "",
            format!("not a kindred manifest: {e}"),
        )])
    })?;
    if manifest.format != super::FORMAT {
        return Err(bad(
            "format",
            format!(
                "expected \"kindred.manifest\", found {:?}",
                crate::paths::shown(&manifest.format)
            ),
        ));
    }
    let mut seen = std::collections::BTreeSet::new();
    for (k, entry) in manifest.individuals.iter().enumerate() {
        if !seen.insert(entry.id.as_str()) {
            return Err(bad(
                &format!("individuals[{k}].id"),
                format!("'{}' appears twice", crate::paths::shown(&entry.id)),
            ));
        }
        if entry.layout.iter().any(|v| !v.is_finite()) {
            return Err(bad(
                &format!("individuals[{k}].layout"),
                "expected two finite numbers".into(),
            ));
        }
    }
    for (k, c) in manifest.couples.iter().enumerate() {
        for (field, id) in [("father", &c.father), ("mother", &c.mother)]
            .into_iter()
            .chain(c.children.iter().map(|ch| ("children", ch)))
        {
            if !seen.contains(id.as_str()) {
                return Err(bad(
                    &format!("couples[{k}].{field}"),
                    format!("'{}' is not an individual", crate::paths::shown(id)),
                ));
            }
        }
    }
    Ok(manifest)
}
