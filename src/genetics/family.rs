//! Breeding a pedigree: gamete pools per couple and fecundation per child.
//!
//! Every draw comes from an RNG seeded by the lineage seed and stable names
//! (see [`crate::seed`]), never from processing order: a couple's pools
//! depend only on the seed, the two ids and the parents' genotypes; a child's
//! draws only on the seed, its id and those pools. Adding a child or a couple
//! therefore changes no one already there.

use rand::Rng;

use super::meiosis::{GAMETES_PER_MEIOSIS, meiosis};
use super::pedigree::{Pedigree, PersonKind};
use super::{AlleleTable, GametePool, Genome, Genotype, Sex};
use crate::seed::rng_for;

/// Redraws allowed for a child of a requested sex before the deterministic
/// scan of the pool (the chance of reaching it is 2^-256).
const SEX_REDRAWS: usize = 256;

/// The genotypes and sexes of everyone in a pedigree, by person index.
#[derive(Clone, Debug, PartialEq)]
pub struct Family {
    /// Genotype of each person.
    pub genotypes: Vec<Genotype>,
    /// Sex of each person.
    pub sexes: Vec<Sex>,
}

/// The sperm and ovum pools of one couple.
pub struct CouplePools {
    /// Father's gametes.
    pub sperm: GametePool,
    /// Mother's gametes.
    pub ova: GametePool,
}

impl CouplePools {
    /// Fills both pools with `meioses` meioses of each parent.
    pub fn new(
        genome: &Genome,
        seed: u64,
        father: (&str, &Genotype),
        mother: (&str, &Genotype),
        meioses: u32,
    ) -> Self {
        let fill = |role: &str, parent: &Genotype| {
            let mut rng = rng_for(seed, &["gametes", father.0, mother.0, role]);
            let mut pool = GametePool::new(genome);
            for _ in 0..meioses {
                meiosis(genome, parent, &mut rng, &mut pool);
            }
            pool
        };
        CouplePools {
            sperm: fill("sperm", father.1),
            ova: fill("ova", mother.1),
        }
    }

    /// Fecundation of one sperm and one ovum drawn from the pools with `rng`,
    /// redrawn until the child has the requested sex.
    pub fn child<R: Rng + ?Sized>(
        &self,
        genome: &Genome,
        alleles: &AlleleTable,
        rng: &mut R,
        sex: Option<Sex>,
    ) -> Genotype {
        let draw = |rng: &mut R, pool: &GametePool| rng.random_range(0..pool.len() as u32) as usize;
        let mut sperm = 0;
        let mut ovum = 0;
        for _ in 0..SEX_REDRAWS {
            sperm = draw(rng, &self.sperm);
            ovum = draw(rng, &self.ova);
            // The child's sex is read from the two gametes' sex alleles, so a
            // redraw builds (allocates) no genotype; same draws, same result.
            let is_male = || {
                alleles.is_y(self.sperm.get(sperm).alleles[genome.sex_gene])
                    || alleles.is_y(self.ova.get(ovum).alleles[genome.sex_gene])
            };
            if sex.is_none_or(|s| (s == Sex::Male) == is_male()) {
                return Genotype::fecundation(self.sperm.get(sperm), self.ova.get(ovum));
            }
        }
        // Every meiosis of an XY father yields two X and two Y sperm, so a
        // sperm of the right kind is in the pool.
        let wants_y = sex == Some(Sex::Male);
        let start = sperm;
        let n = self.sperm.len();
        let sperm = (0..n)
            .map(|k| (start + k) % n)
            .find(|&i| alleles.is_y(self.sperm.get(i).alleles[genome.sex_gene]) == wants_y)
            .unwrap_or(start);
        Genotype::fecundation(self.sperm.get(sperm), self.ova.get(ovum))
    }
}

/// Breeds everyone in the pedigree. `meioses` is the pool size per parent.
pub fn breed(
    genome: &Genome,
    alleles: &AlleleTable,
    pedigree: &Pedigree,
    seed: u64,
    meioses: u32,
) -> Family {
    let n = pedigree.persons.len();
    let mut genotypes: Vec<Option<Genotype>> = vec![None; n];
    let mut pools: Vec<Option<CouplePools>> = (0..pedigree.couples.len()).map(|_| None).collect();
    // Children still to breed per couple: a couple's pools are dropped after
    // its last child, so memory stays flat in the number of couples.
    let mut left: Vec<usize> = pedigree.couples.iter().map(|c| c.children.len()).collect();
    for &p in &pedigree.order {
        let person = &pedigree.persons[p];
        let genotype = match (&person.kind, pedigree.parents[p]) {
            (PersonKind::Founder { genotype, .. }, _) => genotype.clone(),
            (PersonKind::Child { .. }, Some(c)) => {
                let couple = &pedigree.couples[c];
                let pool = pools[c].get_or_insert_with(|| {
                    let genotype_of = |i: usize| {
                        genotypes[i]
                            .as_ref()
                            .expect("parents are bred before children")
                    };
                    CouplePools::new(
                        genome,
                        seed,
                        (
                            &pedigree.persons[couple.father].id,
                            genotype_of(couple.father),
                        ),
                        (
                            &pedigree.persons[couple.mother].id,
                            genotype_of(couple.mother),
                        ),
                        meioses.max(1),
                    )
                });
                let mut rng = rng_for(seed, &["child", &person.id]);
                let child = pool.child(genome, alleles, &mut rng, pedigree.required_sex[p]);
                left[c] -= 1;
                if left[c] == 0 {
                    pools[c] = None;
                }
                child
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

/// One child of two genotypes from fresh meioses (an unbounded gamete pool):
/// the Mendelian expectation, used by `kindred cross`.
pub fn fresh_child<R: Rng + ?Sized>(
    genome: &Genome,
    father: &Genotype,
    mother: &Genotype,
    rng: &mut R,
    scratch: &mut [GametePool; 2],
) -> Genotype {
    let [sperm, ova] = scratch;
    sperm.clear();
    ova.clear();
    meiosis(genome, father, rng, sperm);
    meiosis(genome, mother, rng, ova);
    let s = rng.random_range(0..GAMETES_PER_MEIOSIS as u32) as usize;
    let o = rng.random_range(0..GAMETES_PER_MEIOSIS as u32) as usize;
    Genotype::fecundation(sperm.get(s), ova.get(o))
}
