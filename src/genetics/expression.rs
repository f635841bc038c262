//! From genotype to phenotype, at the level of alleles (no mesh).
//!
//! A shape gene's phenotype is which of its two alleles are expressed and
//! with what weight; the mesh stage turns that into vertex positions. A
//! colour trait's phenotype is its count of dominant alleles and the palette
//! colour it indexes.

use super::genome::{ColourRule, ColourTrait, GeneIndex, GeneKind, Genome};
use super::{AlleleId, AlleleTable, DominanceMode, Genotype, Sex};

/// The expressed mix of a shape gene's two alleles: `[paternal, maternal]`
/// with weights summing to 1. A weight of 0 is a hidden allele.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShapeExpression {
    /// `(allele, weight)` of the paternal and the maternal allele.
    pub terms: [(AlleleId, f64); 2],
}

impl ShapeExpression {
    /// Weight per distinct allele, merging a homozygous pair.
    pub fn by_allele(&self) -> Vec<(AlleleId, f64)> {
        let [(a, wa), (b, wb)] = self.terms;
        if a == b {
            vec![(a, wa + wb)]
        } else {
            vec![(a, wa), (b, wb)]
        }
    }

    /// Alleles present but not expressed (recessive under a dominant one).
    pub fn hidden(&self) -> Vec<AlleleId> {
        let [(a, wa), (b, wb)] = self.terms;
        if a == b {
            return Vec::new();
        }
        [(a, wa), (b, wb)]
            .into_iter()
            .filter(|&(_, w)| w == 0.0)
            .map(|(id, _)| id)
            .collect()
    }
}

/// Expresses one shape gene's pair under a dominance mode.
pub fn express_shape(
    alleles: &AlleleTable,
    mode: DominanceMode,
    pair: [AlleleId; 2],
) -> ShapeExpression {
    let [a, b] = pair;
    let (da, wa) = shape_traits(alleles, a);
    let (db, wb) = shape_traits(alleles, b);
    let (xa, xb) = match mode {
        DominanceMode::Complete if da != db => {
            if da {
                (1.0, 0.0)
            } else {
                (0.0, 1.0)
            }
        }
        DominanceMode::Complete => (0.5, 0.5),
        DominanceMode::Incomplete => (wa / (wa + wb), wb / (wa + wb)),
    };
    ShapeExpression {
        terms: [(a, xa), (b, xb)],
    }
}

fn shape_traits(alleles: &AlleleTable, id: AlleleId) -> (bool, f64) {
    alleles.get(id).kind.shape_traits().unwrap_or((false, 1.0))
}

/// The phenotype of a colour trait.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ColourPhenotype {
    /// Dominant alleles over all the trait's genes (0..=2k).
    pub dominant_alleles: u32,
    /// The palette colour, `[r, g, b]`.
    pub colour: [u8; 3],
}

impl ColourPhenotype {
    /// `#rrggbb`.
    pub fn hex(&self) -> String {
        let [r, g, b] = self.colour;
        format!("#{r:02x}{g:02x}{b:02x}")
    }
}

/// Expresses a colour trait.
pub fn express_colour(
    alleles: &AlleleTable,
    colour: &ColourTrait,
    genotype: &Genotype,
) -> ColourPhenotype {
    let dominant_alleles: u32 = colour
        .genes
        .iter()
        .flat_map(|&g| genotype.pair(g))
        .map(|id| u32::from(alleles.is_dominant(id)))
        .sum();
    colour_of(colour, dominant_alleles)
}

/// The phenotype of a colour trait with `dominant_alleles` dominant alleles
/// over its genes (at most twice its genes).
pub fn colour_of(colour: &ColourTrait, dominant_alleles: u32) -> ColourPhenotype {
    let index = match colour.rule {
        ColourRule::Additive => dominant_alleles as usize,
        ColourRule::AnyDominant => usize::from(dominant_alleles > 0),
    };
    ColourPhenotype {
        dominant_alleles,
        colour: colour.palette[index],
    }
}

/// Everything expressed by one genotype.
#[derive(Clone, Debug, PartialEq)]
pub struct Phenotype {
    /// Sex from the sex gene.
    pub sex: Sex,
    /// Each shape gene's expression, in genome order.
    pub shapes: Vec<(GeneIndex, ShapeExpression)>,
    /// Each colour trait's phenotype, in genome order.
    pub colours: Vec<ColourPhenotype>,
}

/// Expresses a whole genotype. `modes` holds one dominance mode per gene.
pub fn phenotype(
    genome: &Genome,
    alleles: &AlleleTable,
    modes: &[DominanceMode],
    genotype: &Genotype,
) -> Phenotype {
    let shapes = genome
        .genes
        .iter()
        .enumerate()
        .filter(|(_, g)| g.kind == GeneKind::Shape)
        .map(|(i, _)| (i, express_shape(alleles, modes[i], genotype.pair(i))))
        .collect();
    let colours = genome
        .traits
        .iter()
        .map(|t| express_colour(alleles, t, genotype))
        .collect();
    Phenotype {
        sex: genotype.sex(genome, alleles),
        shapes,
        colours,
    }
}
