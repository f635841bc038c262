//! The pedigree chart of an output folder: who expresses, carries hidden or
//! lacks one allele of one gene, drawn in the standard notation on the
//! shared family-tree layout ([`crate::layout`], read back from the
//! manifest's `"layout"` and `"connectors"`).
//!
//! - [`manifest`]: the manifest fields the chart and the viewer read;
//! - [`status`]: the allele followed and each individual's status;
//! - [`svg`]: the SVG writer.

pub mod status;
pub mod svg;

use std::path::Path;

use crate::error::{Error, Location, Problem, Result};
use crate::manifest::{self, Manifest};
use status::Trait;

/// A chart ready to write: the manifest and the allele it follows.
#[derive(Debug)]
pub struct Chart {
    /// The output folder's manifest.
    pub manifest: Manifest,
    /// The allele followed.
    pub followed: Trait,
}

impl Chart {
    /// Reads `out`'s manifest and chooses the trait (`GENE` or
    /// `GENE=ALLELE`, see [`status::choose`]).
    pub fn open(out: &Path, spec: &str) -> Result<Self> {
        let manifest = manifest::read(out)?;
        if manifest.connectors.is_none() {
            return Err(Error::Lineage(vec![Problem::new(
                Location::file(manifest::path_in(out)),
                "connectors",
                "missing: this output was written by an older kindred; run `kindred run` again to update it",
            )]));
        }
        let followed = status::choose(&manifest, spec)?;
        Ok(Chart { manifest, followed })
    }

    /// The chart as SVG text.
    pub fn svg(&self) -> String {
        svg::write(&self.manifest, &self.followed)
    }

    /// The chart as SVG text, without labels when `labels` is false.
    pub fn svg_with(&self, labels: bool) -> String {
        svg::write_with(&self.manifest, &self.followed, labels)
    }

    /// One line per individual: pedigree number, id, status.
    pub fn table(&self) -> String {
        let numbers = svg::numbers(&self.manifest);
        let mut text = format!(
            "{}: {} = {}\n",
            self.manifest.lineage, self.followed.gene, self.followed.allele
        );
        for (e, n) in self.manifest.individuals.iter().zip(numbers) {
            let st = status::status(e, &self.followed);
            text.push_str(&format!("{n:<8} {:<20} {}\n", e.id, st.as_str()));
        }
        text
    }
}
