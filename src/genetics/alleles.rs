//! The alleles present in a lineage and their dominance.
//!
//! Alleles are interned once per lineage: a shape allele is identified by its
//! gene and the founder whose mesh it comes from, a colour allele by its gene
//! and symbol, a sex allele by `X`/`Y`, a mutant (a [`Blend`] made in a
//! population) by its gene and where it arose. Genotypes then hold small
//! [`AlleleId`]s.

use std::collections::HashMap;

use super::genome::GeneIndex;

/// Index into an [`AlleleTable`].
pub type AlleleId = u16;

/// How a shape gene's two alleles combine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DominanceMode {
    /// The dominant allele is expressed; equal status gives the mean.
    Complete,
    /// The weighted mean of both alleles.
    Incomplete,
}

/// What an allele is.
#[derive(Clone, Debug, PartialEq)]
pub enum AlleleKind {
    /// A deformation taken from a founder's mesh.
    Shape {
        /// Index (in the pedigree) of the founder whose mesh it comes from.
        source: usize,
        /// Dominant in [`DominanceMode::Complete`].
        dominant: bool,
        /// Weight in [`DominanceMode::Incomplete`] (> 0).
        weight: f64,
    },
    /// A colour symbol.
    Colour {
        /// Whether the symbol is the gene's dominant one.
        dominant: bool,
    },
    /// A sex chromosome allele.
    Sex {
        /// `Y` (true) or `X` (false).
        y: bool,
    },
    /// A shape allele made by mutation in a population: a weighted mix of
    /// two existing alleles of its gene.
    Blend(Blend),
}

/// A mutant shape allele: `share` of the allele that mutated and `1 -
/// share` of another allele of the same gene. Its deformation is the same
/// mix of theirs, written out as founders' deformations (`sources`), so a
/// blend of blends is still a mix of founders.
#[derive(Clone, Debug, PartialEq)]
pub struct Blend {
    /// The allele that mutated, then the allele blended into it.
    pub parents: [AlleleId; 2],
    /// The share of `parents[0]`, within `(0, 1)`.
    pub share: f64,
    /// `(founder, coefficient)`, by founder index, coefficients > 0 summing
    /// to 1: the founders whose deformations it mixes.
    pub sources: Vec<(usize, f64)>,
    /// Dominant in [`DominanceMode::Complete`]: that of the parent with the
    /// larger share (the mutated one at one half).
    pub dominant: bool,
    /// Weight in [`DominanceMode::Incomplete`]: the parents' weights mixed
    /// by their shares.
    pub weight: f64,
}

impl AlleleKind {
    /// A shape allele's `(dominant, weight)`; `None` for colour and sex
    /// alleles.
    pub fn shape_traits(&self) -> Option<(bool, f64)> {
        match self {
            AlleleKind::Shape {
                dominant, weight, ..
            } => Some((*dominant, *weight)),
            AlleleKind::Blend(b) => Some((b.dominant, b.weight)),
            AlleleKind::Colour { .. } | AlleleKind::Sex { .. } => None,
        }
    }
}

/// One allele.
#[derive(Clone, Debug, PartialEq)]
pub struct Allele {
    /// The gene it belongs to.
    pub gene: GeneIndex,
    /// Its name in the manifest: the founder's id, the colour symbol, `X`/`Y`.
    pub label: String,
    /// What it is.
    pub kind: AlleleKind,
}

/// Every allele of a lineage.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct AlleleTable {
    alleles: Vec<Allele>,
    /// `(gene, label)` → id, so interning stays linear in the lineage's size.
    index: HashMap<(GeneIndex, String), AlleleId>,
}

/// The most distinct alleles a lineage may hold.
pub const MAX_ALLELES: usize = AlleleId::MAX as usize;

impl AlleleTable {
    /// Interns an allele, returning the existing id when an equal one is there.
    ///
    /// Returns `None` when the table is full ([`MAX_ALLELES`]).
    pub fn intern(&mut self, allele: Allele) -> Option<AlleleId> {
        if let Some(&id) = self.index.get(&(allele.gene, allele.label.clone())) {
            return Some(id);
        }
        if self.alleles.len() >= MAX_ALLELES {
            return None;
        }
        let id = AlleleId::try_from(self.alleles.len()).ok()?;
        self.index.insert((allele.gene, allele.label.clone()), id);
        self.alleles.push(allele);
        Some(id)
    }

    /// The allele with this id.
    pub fn get(&self, id: AlleleId) -> &Allele {
        &self.alleles[usize::from(id)]
    }

    /// Looks an allele up by gene and label.
    pub fn find(&self, gene: GeneIndex, label: &str) -> Option<AlleleId> {
        self.index.get(&(gene, label.to_string())).copied()
    }

    /// Number of alleles.
    pub fn len(&self) -> usize {
        self.alleles.len()
    }

    /// True when empty.
    pub fn is_empty(&self) -> bool {
        self.alleles.is_empty()
    }

    /// All alleles with their ids.
    pub fn iter(&self) -> impl Iterator<Item = (AlleleId, &Allele)> {
        self.alleles
            .iter()
            .enumerate()
            .map(|(i, a)| (i as AlleleId, a))
    }

    /// The manifest name of an allele.
    pub fn label(&self, id: AlleleId) -> &str {
        &self.get(id).label
    }

    /// Whether the allele is `Y`.
    pub fn is_y(&self, id: AlleleId) -> bool {
        matches!(self.get(id).kind, AlleleKind::Sex { y: true })
    }

    /// Whether the allele is dominant (colour symbol or complete-dominance shape allele).
    pub fn is_dominant(&self, id: AlleleId) -> bool {
        match &self.get(id).kind {
            AlleleKind::Shape { dominant, .. } | AlleleKind::Colour { dominant } => *dominant,
            AlleleKind::Blend(b) => b.dominant,
            AlleleKind::Sex { .. } => false,
        }
    }

    /// The mutant's blend, if the allele is one.
    pub fn blend(&self, id: AlleleId) -> Option<&Blend> {
        match &self.get(id).kind {
            AlleleKind::Blend(b) => Some(b),
            _ => None,
        }
    }
}
