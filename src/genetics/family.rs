//! Breeding a pedigree: each child from a meiosis of each parent of its own.
//!
//! A child's draws come from an RNG seeded by the lineage seed and the
//! child's id (see [`crate::seed`]), never from processing order: one
//! meiosis of the father, one of the mother, and the fecundation of one of
//! the four sperm with one of the four ova. The couple's gamete pools of the
//! SPEC are thus unbounded, indexed by the child's stable name: no two
//! siblings share a meiosis, so their relatedness is Mendelian whatever their
//! sexes (siblings drawing with replacement from a pool of a few meioses
//! shared gametes, and within a meiosis the X- and Y-bearing sperm carry
//! complementary chromatids: brothers were more alike than a brother and a
//! sister). A child depends only on the seed, its id and its parents'
//! genotypes, so adding a child or a couple changes no one already there.

use rand::Rng;

use super::meiosis::{
    BitSource, GAMETES_PER_MEIOSIS, Tetrad, meiosis_masks, write_gamete, write_gamete_from,
};
use super::pedigree::{Pedigree, PersonKind};
use super::{AlleleId, AlleleTable, Genome, Genotype, Sex};
use crate::seed::rng_for;

/// Redraws of the fecundation allowed for a child of a requested sex before
/// the deterministic scan of the sixteen pairs (a meiosis of an XY father
/// gives two Y sperm of four, so the chance of reaching it is 2^-64).
const SEX_REDRAWS: usize = 64;

/// The genotypes and sexes of everyone in a pedigree, by person index.
#[derive(Clone, Debug, PartialEq)]
pub struct Family {
    /// Genotype of each person.
    pub genotypes: Vec<Genotype>,
    /// Sex of each person.
    pub sexes: Vec<Sex>,
}

/// One conception: a meiosis of each parent and which of their gametes met.
/// Reused from child to child, so conceiving allocates nothing.
#[derive(Clone, Debug)]
pub struct Conception {
    sperm: Vec<Tetrad>,
    ova: Vec<Tetrad>,
    /// Which of the four sperm and which of the four ova.
    chosen: (usize, usize),
}

impl Conception {
    /// Scratch for a genome.
    pub fn new(genome: &Genome) -> Self {
        let blank = vec![[0; GAMETES_PER_MEIOSIS]; genome.chromosomes.len()];
        Conception {
            sperm: blank.clone(),
            ova: blank,
            chosen: (0, 0),
        }
    }

    /// Runs one meiosis of each parent and fecundates one of the four sperm
    /// with one of the four ova, redrawn until the child has the requested
    /// sex. `alleles` is read only when a sex is requested.
    pub fn conceive<R: Rng + ?Sized>(
        &mut self,
        genome: &Genome,
        alleles: &AlleleTable,
        parents: (&Genotype, &Genotype),
        rng: &mut R,
        sex: Option<Sex>,
    ) {
        let mut bits = BitSource::default();
        meiosis_masks(genome, rng, &mut bits, &mut self.sperm);
        meiosis_masks(genome, rng, &mut bits, &mut self.ova);
        // Four bits: the sperm (high two) and the ovum (low two).
        let mut draw = || {
            let k = bits.take(rng, 4) as usize;
            (k >> 2, k & 3)
        };
        self.chosen = draw();
        let Some(sex) = sex else { return };
        // The child's sex is read from the two gametes' sex alleles alone.
        let gene = genome.sex_gene;
        let chromosome = genome.genes[gene].chromosome;
        let bit = gene - genome.chromosomes[chromosome].genes.start;
        let carries_y = |parent: &Genotype, tetrad: &Tetrad| {
            tetrad.map(|mask| alleles.is_y(parent.pair(gene)[(mask >> bit & 1) as usize]))
        };
        let sperm_y = carries_y(parents.0, &self.sperm[chromosome]);
        let ovum_y = carries_y(parents.1, &self.ova[chromosome]);
        let fits = |(s, o): (usize, usize)| (sperm_y[s] || ovum_y[o]) == (sex == Sex::Male);
        for _ in 0..SEX_REDRAWS {
            if fits(self.chosen) {
                return;
            }
            self.chosen = draw();
        }
        // Deterministic scan from the last draw; on a validated lineage
        // (XY fathers) a pair of the right kind exists.
        let start = self.chosen.0 * 4 + self.chosen.1;
        self.chosen = (0..16)
            .map(|k| ((start + k) % 16 / 4, (start + k) % 4))
            .find(|&pair| fits(pair))
            .unwrap_or(self.chosen);
    }

    /// Runs one meiosis of each parent and picks one sperm and one ovum,
    /// with no sex requested (it then needs no parent): how populations
    /// conceive, their parents held in flat storage.
    pub fn conceive_any<R: Rng + ?Sized>(&mut self, genome: &Genome, rng: &mut R) {
        let mut bits = BitSource::default();
        meiosis_masks(genome, rng, &mut bits, &mut self.sperm);
        meiosis_masks(genome, rng, &mut bits, &mut self.ova);
        let k = bits.take(rng, 4) as usize;
        self.chosen = (k >> 2, k & 3);
    }

    /// Writes the child of the last conception into flat storage: `alleles`
    /// as a [`Genotype`]'s (`[paternal | maternal]`, one per gene each) and
    /// `origins` one mask per chromosome each. Parents are given as their
    /// `[paternal | maternal]` allele slices.
    pub fn write_child(
        &self,
        genome: &Genome,
        parents: (&[AlleleId], &[AlleleId]),
        alleles: &mut [AlleleId],
        origins: &mut [u64],
    ) {
        self.chosen_masks(origins);
        write_child(genome, parents, origins, alleles);
    }

    /// The chosen sperm's and ovum's masks, one per chromosome each, into
    /// `origins` (`[sperm | ovum]`: the child's origin masks).
    pub fn chosen_masks(&self, origins: &mut [u64]) {
        for (o, mask) in origins.iter_mut().zip(self.sperm().chain(self.ovum())) {
            *o = mask;
        }
    }

    /// The chosen sperm's mask on each chromosome.
    pub fn sperm(&self) -> impl Iterator<Item = u64> + Clone + '_ {
        let k = self.chosen.0;
        self.sperm.iter().map(move |t| t[k])
    }

    /// The chosen ovum's mask on each chromosome.
    pub fn ovum(&self) -> impl Iterator<Item = u64> + Clone + '_ {
        let k = self.chosen.1;
        self.ova.iter().map(move |t| t[k])
    }

    /// The child's genotype.
    pub fn genotype(&self, genome: &Genome, father: &Genotype, mother: &Genotype) -> Genotype {
        let mut child = Genotype::blank(genome);
        let (alleles, origins) = child.parts_mut();
        let (sperm, ovum) = alleles.split_at_mut(genome.len());
        write_gamete(genome, father, self.sperm(), sperm);
        write_gamete(genome, mother, self.ovum(), ovum);
        for (o, mask) in origins.iter_mut().zip(self.sperm().chain(self.ovum())) {
            *o = mask;
        }
        child
    }
}

/// Writes a child's alleles (`[paternal | maternal]`, one per gene each)
/// from its parents' `[paternal | maternal]` allele slices and its origin
/// masks (`[sperm | ovum]`, one per chromosome each, as
/// [`Conception::chosen_masks`] gives them).
pub fn write_child(
    genome: &Genome,
    (father, mother): (&[AlleleId], &[AlleleId]),
    masks: &[u64],
    alleles: &mut [AlleleId],
) {
    let (genes, chromosomes) = (genome.len(), genome.chromosomes.len());
    let (sperm, ovum) = alleles.split_at_mut(genes);
    let (from_father, from_mother) = masks.split_at(chromosomes);
    write_gamete_from(
        genome,
        father.split_at(genes),
        from_father.iter().copied(),
        sperm,
    );
    write_gamete_from(
        genome,
        mother.split_at(genes),
        from_mother.iter().copied(),
        ovum,
    );
}

/// One child of two genotypes from a fresh meiosis of each, of the requested
/// sex if any: how a lineage breeds each child, and `kindred cross`.
pub fn child<R: Rng + ?Sized>(
    genome: &Genome,
    alleles: &AlleleTable,
    (father, mother): (&Genotype, &Genotype),
    rng: &mut R,
    sex: Option<Sex>,
    scratch: &mut Conception,
) -> Genotype {
    scratch.conceive(genome, alleles, (father, mother), rng, sex);
    scratch.genotype(genome, father, mother)
}

/// Breeds everyone in the pedigree.
pub fn breed(genome: &Genome, alleles: &AlleleTable, pedigree: &Pedigree, seed: u64) -> Family {
    let n = pedigree.persons.len();
    let mut genotypes: Vec<Option<Genotype>> = vec![None; n];
    let mut scratch = Conception::new(genome);
    for &p in &pedigree.order {
        let person = &pedigree.persons[p];
        let genotype = match (&person.kind, pedigree.parents[p]) {
            (PersonKind::Founder { genotype, .. }, _)
            | (PersonKind::Simulated { genotype, .. }, _) => genotype.clone(),
            (PersonKind::Child { .. }, Some(c)) => {
                let couple = &pedigree.couples[c];
                let parent = |i: usize| {
                    genotypes[i]
                        .as_ref()
                        .expect("parents are bred before children")
                };
                let mut rng = rng_for(seed, &["child", &person.id]);
                child(
                    genome,
                    alleles,
                    (parent(couple.father), parent(couple.mother)),
                    &mut rng,
                    pedigree.required_sex[p],
                    &mut scratch,
                )
            }
            (PersonKind::Child { .. }, None) => unreachable!("a validated pedigree has no orphans"),
        };
        genotypes[p] = Some(genotype);
    }
    let genotypes: Vec<Genotype> = genotypes
        .into_iter()
        .map(|g| g.expect("the breeding order covers everyone"))
        .collect();
    let sexes = genotypes.iter().map(|g| g.sex(genome, alleles)).collect();
    Family { genotypes, sexes }
}
