//! The genome layout: genes, their kinds, and how they sit on chromosomes.
//!
//! A [`Genome`] is validated once (by [`crate::config`]) and then only read.
//! Genes are stored chromosome by chromosome, in locus order, so a chromosome
//! is a contiguous range of gene indices and a gamete can be built one
//! chromosome at a time with bit masks.

use std::ops::Range;

/// Index of a gene in [`Genome::genes`].
pub type GeneIndex = usize;

/// The most genes one chromosome may hold: a chromatid is a 64-bit mask.
pub const MAX_GENES_PER_CHROMOSOME: usize = 64;

/// How genes on one chromosome are exchanged during crossover.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CrossoverModel {
    /// The paper's model: every chromatid exchanges a uniformly random subset
    /// of genes with a non-sister chromatid, so genes assort independently.
    Uniform,
    /// Chiasmata at uniform positions, Poisson in number with mean 2L per
    /// bivalent (L in Morgans): recombination follows Haldane's map function.
    Map,
}

/// What kind of trait a gene carries.
#[derive(Clone, Debug, PartialEq)]
pub enum GeneKind {
    /// An allele is a deformation of a mesh region, named by its founder.
    Shape,
    /// An allele is a dominant or recessive symbol.
    Colour {
        /// The dominant symbol (e.g. `A`).
        dominant: String,
        /// The recessive symbol (e.g. `a`).
        recessive: String,
    },
    /// Alleles `X` and `Y`.
    Sex,
}

/// One gene of the genome.
#[derive(Clone, Debug, PartialEq)]
pub struct Gene {
    /// Stable name, used in the lineage TOML, the manifest and seeds.
    pub name: String,
    /// What the gene's alleles are.
    pub kind: GeneKind,
    /// Index of its chromosome in [`Genome::chromosomes`].
    pub chromosome: usize,
    /// Locus position in Morgans from the start of the chromosome.
    pub position: f64,
}

/// One homologous chromosome pair.
#[derive(Clone, Debug, PartialEq)]
pub struct Chromosome {
    /// Name as written in the genome file.
    pub name: String,
    /// The genes it holds, in locus order.
    pub genes: Range<GeneIndex>,
    /// Map length in Morgans (used by [`CrossoverModel::Map`]).
    pub length: f64,
}

/// How a colour trait turns dominant alleles into a phenotype.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColourRule {
    /// Polygenic: the number of dominant alleles (0..=2k) indexes a palette of 2k+1.
    Additive,
    /// Any dominant allele wins: palette of two, `[recessive, dominant]`.
    AnyDominant,
}

/// A colour trait (skin, eye) expressed from one or more colour genes.
#[derive(Clone, Debug, PartialEq)]
pub struct ColourTrait {
    /// Trait name (`skin`, `eye`), used in the manifest and for materials.
    pub name: String,
    /// The colour genes it counts.
    pub genes: Vec<GeneIndex>,
    /// Expression rule.
    pub rule: ColourRule,
    /// Colours as `[r, g, b]` in 0..=255, indexed by the phenotype.
    pub palette: Vec<[u8; 3]>,
    /// Names of the mesh materials whose base colour it sets.
    pub materials: Vec<String>,
}

impl ColourTrait {
    /// The palette length the rule needs for this many genes.
    pub fn palette_len(rule: ColourRule, genes: usize) -> usize {
        match rule {
            ColourRule::Additive => 2 * genes + 1,
            ColourRule::AnyDominant => 2,
        }
    }
}

/// A validated genome layout.
#[derive(Clone, Debug, PartialEq)]
pub struct Genome {
    /// All genes, chromosome by chromosome in locus order.
    pub genes: Vec<Gene>,
    /// Chromosome pairs; their gene ranges tile `0..genes.len()`.
    pub chromosomes: Vec<Chromosome>,
    /// Crossover model used in meiosis.
    pub crossover: CrossoverModel,
    /// Colour traits.
    pub traits: Vec<ColourTrait>,
    /// The single sex gene.
    pub sex_gene: GeneIndex,
}

impl Genome {
    /// Number of genes.
    pub fn len(&self) -> usize {
        self.genes.len()
    }

    /// True when the genome has no genes (never for a validated genome).
    pub fn is_empty(&self) -> bool {
        self.genes.is_empty()
    }

    /// Finds a gene by name.
    pub fn gene(&self, name: &str) -> Option<GeneIndex> {
        self.genes.iter().position(|g| g.name == name)
    }

    /// Indices of the shape genes.
    pub fn shape_genes(&self) -> impl Iterator<Item = GeneIndex> + '_ {
        self.genes
            .iter()
            .enumerate()
            .filter(|(_, g)| g.kind == GeneKind::Shape)
            .map(|(i, _)| i)
    }
}
