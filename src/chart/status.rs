//! Which allele a chart follows and where each individual stands with it:
//! expresses it, carries it hidden, does not carry it, or unknown.
//!
//! Nothing is re-derived here: "carries hidden" is the manifest's
//! `"hidden"`, written by [`crate::describe::hidden`], the code behind
//! `kindred inspect`'s "carries hidden". An individual *expresses* the
//! allele when its genotype holds it and does not hide it (a shape gene's
//! phenotype gives it weight; a colour allele shows). Its status is
//! *unknown* when its manifest entry does not say: no genotype for the
//! gene, or no `"hidden"` (a manifest written before kindred recorded it).
//! In a simulated lineage everything else is known.

use std::collections::BTreeSet;

use serde::Serialize;

use crate::error::{Error, Result};
use crate::manifest::{Entry, Manifest};

/// Where one individual stands with the chart's allele.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Shows it: a filled symbol.
    Expresses,
    /// Carries it hidden: a dot in the symbol.
    Carrier,
    /// Does not carry it: an open symbol.
    Clear,
    /// Cannot be told from the manifest: a line through the symbol.
    Unknown,
}

impl Status {
    /// The word used in SVG classes and the viewer.
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Expresses => "expresses",
            Status::Carrier => "carrier",
            Status::Clear => "clear",
            Status::Unknown => "unknown",
        }
    }
}

/// A gene and one of its alleles: what the chart follows.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Trait {
    /// The gene's name.
    pub gene: String,
    /// The allele's label (a founder's id, or a colour symbol).
    pub allele: String,
}

/// Parses `GENE` or `GENE=ALLELE` against a manifest. Without an allele,
/// the gene's allele that someone carries hidden is chosen (a pedigree
/// chart follows a recessive allele); if none or several are, the error
/// lists the choices.
pub fn choose(manifest: &Manifest, spec: &str) -> Result<Trait> {
    let (gene, allele) = match spec.split_once('=') {
        Some((g, a)) => (g.trim(), Some(a.trim())),
        None => (spec.trim(), None),
    };
    let genes: BTreeSet<&str> = manifest
        .individuals
        .iter()
        .flat_map(|e| e.genotype.keys().map(String::as_str))
        .collect();
    if !genes.contains(gene) {
        return Err(Error::Usage(format!(
            "--trait: '{}' is not a gene of {}; its genes: {}",
            crate::paths::shown(gene),
            manifest.lineage,
            genes.into_iter().collect::<Vec<_>>().join(", ")
        )));
    }
    let present: BTreeSet<&str> = manifest
        .individuals
        .iter()
        .filter_map(|e| e.genotype.get(gene))
        .flat_map(|pair| pair.iter().map(String::as_str))
        .collect();
    let list = |set: &BTreeSet<&str>| set.iter().copied().collect::<Vec<_>>().join(", ");
    if let Some(a) = allele {
        if !present.contains(a) {
            return Err(Error::Usage(format!(
                "--trait: no one in {} carries allele '{}' of {gene}; its alleles there: {}",
                manifest.lineage,
                crate::paths::shown(a),
                list(&present)
            )));
        }
        return Ok(Trait {
            gene: gene.into(),
            allele: a.into(),
        });
    }
    let hidden: BTreeSet<&str> = manifest
        .individuals
        .iter()
        .filter_map(|e| e.hidden.as_ref()?.get(gene))
        .flat_map(|v| v.iter().map(String::as_str))
        .collect();
    match hidden.len() {
        1 => Ok(Trait {
            gene: gene.into(),
            allele: hidden
                .iter()
                .next()
                .map(|s| s.to_string())
                .unwrap_or_default(),
        }),
        0 => Err(Error::Usage(format!(
            "--trait: no allele of {gene} is carried hidden in {}: name one as {gene}=ALLELE, one of: {}",
            manifest.lineage,
            list(&present)
        ))),
        _ => Err(Error::Usage(format!(
            "--trait: several alleles of {gene} are carried hidden in {}: name one as {gene}=ALLELE, one of: {}",
            manifest.lineage,
            list(&hidden)
        ))),
    }
}

/// Where `entry` stands with `t` (see the module docs).
pub fn status(entry: &Entry, t: &Trait) -> Status {
    let (Some(pair), Some(hidden)) = (entry.genotype.get(&t.gene), entry.hidden.as_ref()) else {
        return Status::Unknown;
    };
    let hides = hidden.get(&t.gene).is_some_and(|v| v.contains(&t.allele));
    if hides {
        Status::Carrier
    } else if pair.contains(&t.allele) {
        Status::Expresses
    } else {
        Status::Clear
    }
}
