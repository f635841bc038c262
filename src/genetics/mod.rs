//! The genetics core: genome layout, alleles, meiosis, fecundation, dominance.
//!
//! Everything here is pure: no I/O, no global state, every random draw from a
//! seeded RNG passed in. On validated inputs nothing here can fail.

pub mod alleles;
pub mod expression;
pub mod family;
pub mod genome;
pub mod meiosis;
pub mod pedigree;
pub mod population;

pub use alleles::{Allele, AlleleId, AlleleKind, AlleleTable, Blend, DominanceMode};
pub use genome::{
    Chromosome, ColourRule, ColourTrait, CrossoverModel, Gene, GeneIndex, GeneKind, Genome,
};

use serde::Serialize;

/// Biological sex, from the sex gene: XX female, XY male.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Sex {
    /// XX.
    Female,
    /// XY.
    Male,
}

impl Sex {
    /// `"female"` or `"male"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Sex::Female => "female",
            Sex::Male => "male",
        }
    }
}

impl std::fmt::Display for Sex {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Which homolog of a parent an allele was copied from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Homolog {
    /// The homolog the parent got from its father.
    Paternal,
    /// The homolog the parent got from its mother.
    Maternal,
}

/// A diploid genotype: one paternal and one maternal allele per gene, and for
/// each allele which homolog of the parent it was copied from.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Genotype {
    /// `[paternal alleles.. | maternal alleles..]`, one per gene each.
    alleles: Box<[AlleleId]>,
    /// `[paternal masks.. | maternal masks..]`, one per chromosome each: bit
    /// `j` set means gene `j` of that chromosome came from the parent's
    /// maternal homolog. All zero for founders.
    origins: Box<[u64]>,
}

impl Genotype {
    /// A genotype from explicit paternal and maternal alleles (founders).
    pub fn founder(paternal: &[AlleleId], maternal: &[AlleleId], chromosomes: usize) -> Self {
        assert_eq!(
            paternal.len(),
            maternal.len(),
            "one allele per gene on each homolog"
        );
        Genotype {
            alleles: paternal.iter().chain(maternal).copied().collect(),
            origins: vec![0; 2 * chromosomes].into_boxed_slice(),
        }
    }

    /// The fecundation of a sperm and an ovum.
    pub fn fecundation(sperm: Gamete<'_>, ovum: Gamete<'_>) -> Self {
        Genotype {
            alleles: sperm.alleles.iter().chain(ovum.alleles).copied().collect(),
            origins: sperm.origins.iter().chain(ovum.origins).copied().collect(),
        }
    }

    /// A genotype from flat storage: `[paternal | maternal]` alleles and
    /// `[paternal | maternal]` origin masks (a population's cohort).
    pub fn from_parts(alleles: &[AlleleId], origins: &[u64]) -> Self {
        Genotype {
            alleles: alleles.into(),
            origins: origins.into(),
        }
    }

    /// The alleles as stored, `[paternal | maternal]`.
    pub fn alleles(&self) -> &[AlleleId] {
        &self.alleles
    }

    /// The origin masks as stored, `[paternal | maternal]`.
    pub fn origins(&self) -> &[u64] {
        &self.origins
    }

    /// A genotype of the genome's shape with every allele 0, to be written.
    pub(crate) fn blank(genome: &Genome) -> Self {
        Genotype {
            alleles: vec![0; 2 * genome.len()].into_boxed_slice(),
            origins: vec![0; 2 * genome.chromosomes.len()].into_boxed_slice(),
        }
    }

    /// The alleles and origin masks, to be written.
    pub(crate) fn parts_mut(&mut self) -> (&mut [AlleleId], &mut [u64]) {
        (&mut self.alleles, &mut self.origins)
    }

    /// Number of genes.
    pub fn len(&self) -> usize {
        self.alleles.len() / 2
    }

    /// True for a genotype of no genes.
    pub fn is_empty(&self) -> bool {
        self.alleles.is_empty()
    }

    /// The alleles on the homolog from the father.
    pub fn paternal(&self) -> &[AlleleId] {
        &self.alleles[..self.len()]
    }

    /// The alleles on the homolog from the mother.
    pub fn maternal(&self) -> &[AlleleId] {
        &self.alleles[self.len()..]
    }

    /// `[paternal, maternal]` allele of one gene.
    pub fn pair(&self, gene: GeneIndex) -> [AlleleId; 2] {
        [self.alleles[gene], self.alleles[self.len() + gene]]
    }

    /// The allele of one gene on one homolog.
    pub fn allele(&self, gene: GeneIndex, homolog: Homolog) -> AlleleId {
        match homolog {
            Homolog::Paternal => self.alleles[gene],
            Homolog::Maternal => self.alleles[self.len() + gene],
        }
    }

    /// Which homolog of the parent on `side` the allele of `gene` was copied from.
    pub fn origin(&self, genome: &Genome, gene: GeneIndex, side: Homolog) -> Homolog {
        let chromosome = genome.genes[gene].chromosome;
        let bit = gene - genome.chromosomes[chromosome].genes.start;
        let mask = match side {
            Homolog::Paternal => self.origins[chromosome],
            Homolog::Maternal => self.origins[genome.chromosomes.len() + chromosome],
        };
        if mask >> bit & 1 == 1 {
            Homolog::Maternal
        } else {
            Homolog::Paternal
        }
    }

    /// Sex from the sex gene: male when either allele is `Y`.
    pub fn sex(&self, genome: &Genome, alleles: &AlleleTable) -> Sex {
        let [p, m] = self.pair(genome.sex_gene);
        if alleles.is_y(p) || alleles.is_y(m) {
            Sex::Male
        } else {
            Sex::Female
        }
    }
}

/// A haploid gamete, borrowed from a [`GametePool`].
#[derive(Clone, Copy, Debug)]
pub struct Gamete<'a> {
    /// One allele per gene.
    pub alleles: &'a [AlleleId],
    /// One origin mask per chromosome (see [`Genotype`]).
    pub origins: &'a [u64],
}

/// A pool of gametes of one parent, stored flat.
#[derive(Clone, Debug, Default)]
pub struct GametePool {
    genes: usize,
    chromosomes: usize,
    alleles: Vec<AlleleId>,
    origins: Vec<u64>,
}

impl GametePool {
    /// An empty pool for a genome.
    pub fn new(genome: &Genome) -> Self {
        GametePool {
            genes: genome.len(),
            chromosomes: genome.chromosomes.len(),
            alleles: Vec::new(),
            origins: Vec::new(),
        }
    }

    /// Number of gametes.
    pub fn len(&self) -> usize {
        self.alleles.len().checked_div(self.genes).unwrap_or(0)
    }

    /// True when it holds no gamete.
    pub fn is_empty(&self) -> bool {
        self.alleles.is_empty()
    }

    /// Removes every gamete, keeping the storage.
    pub fn clear(&mut self) {
        self.alleles.clear();
        self.origins.clear();
    }

    /// Gamete `i`.
    pub fn get(&self, i: usize) -> Gamete<'_> {
        Gamete {
            alleles: &self.alleles[i * self.genes..(i + 1) * self.genes],
            origins: &self.origins[i * self.chromosomes..(i + 1) * self.chromosomes],
        }
    }

    /// Appends `count` gametes of zeroed storage and returns their alleles and
    /// origins, gamete after gamete.
    pub(crate) fn push_blank(&mut self, count: usize) -> (&mut [AlleleId], &mut [u64]) {
        let a = self.alleles.len();
        let o = self.origins.len();
        self.alleles.resize(a + count * self.genes, 0);
        self.origins.resize(o + count * self.chromosomes, 0);
        (&mut self.alleles[a..], &mut self.origins[o..])
    }
}
