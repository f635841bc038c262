//! Populations: many generations of random mating within populations, and
//! migration between them, with the same meiosis and fecundation as a
//! hand-written family.
//!
//! A run goes generation by generation. At generation `t` each population's
//! members may emigrate (`mating::adults`), the adults present (those who
//! stayed, the immigrants, hand-written persons joining) pair into random
//! monogamous couples of opposite sex (`mating::pair`), and the couples'
//! children form the population's generation `t + 1`. Only the generation
//! being bred and the one breeding are held: memory grows with a
//! generation's size, not with everyone who ever lived; the caller sees each
//! [`Cohort`] once, through a visitor, and keeps what it needs.
//!
//! Every draw comes from a stream named by the population, the generation
//! and what is drawn (`["population", name, t, "pair"]`), and each child's
//! conception from the stream of its generation set to its block of 64
//! children (ChaCha's stream number), so adding a generation, or a population that
//! sends no migrants, changes no one already simulated, and the result does
//! not depend on the number of threads.
//!
//! A population may mutate (`mutation.rs`): once a cohort is bred, each
//! shape gene copy it received may be replaced by a new allele blended from
//! the one transmitted and another of the population's founding alleles,
//! drawn from the cohort's stream `["population", name, t, "mutate"]`.

pub mod mating;
pub mod mutation;
pub mod summary;

use rand::{Rng, SeedableRng};
use rayon::prelude::*;

use super::family::{Conception, Family, write_child};
use super::{AlleleId, AlleleTable, Genome, Sex};
use crate::seed::{KindredRng, derive};

/// Everything a run simulates: populations and the migrations between them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct World {
    /// The populations, in lineage order.
    pub populations: Vec<Population>,
    /// Migration routes, in lineage order (the order of a source's routes
    /// decides which of its draws go where, so new routes go last).
    pub migrations: Vec<Migration>,
}

/// One population.
#[derive(Clone, Debug, PartialEq)]
pub struct Population {
    /// Stable name: ids, seeds, the summary.
    pub name: String,
    /// Who generation 0 is.
    pub founders: Founders,
    /// How many are born per generation.
    pub size: Size,
    /// Generations bred after the founders (the last is `generations`).
    pub generations: u32,
    /// How couples form.
    pub mating: Mating,
    /// How many children a couple has.
    pub children: Children,
    /// Hand-written persons who join the population's adults.
    pub joins: Vec<Join>,
    /// New alleles by mutation (none by default).
    pub mutation: Mutation,
}

/// Mutation in a population: per gene, the probability that a gene copy a
/// child receives is replaced by a new allele ([`mutation`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mutation {
    /// One rate per gene, in genome order, within `0..=1` (0 for colour and
    /// sex genes, which do not mutate); empty for no mutation.
    pub rates: Vec<f64>,
}

impl Mutation {
    /// Whether some gene mutates.
    pub fn is_active(&self) -> bool {
        self.rates.iter().any(|&r| r > 0.0)
    }
}

/// Generation 0 of a population.
#[derive(Clone, Debug, PartialEq)]
pub enum Founders {
    /// These persons of the hand-written pedigree, by index.
    Listed(Vec<usize>),
    /// `count` new persons, each a copy of one person of `pool` (pedigree
    /// indices) drawn with replacement.
    Pool {
        /// The persons drawn from.
        pool: Vec<usize>,
        /// How many are drawn.
        count: u32,
    },
}

/// Size per generation: `initial` at generation 1, times `1 + growth` per
/// generation after.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Size {
    /// Births in generation 1.
    pub initial: u32,
    /// Relative growth per generation (0: constant).
    pub growth: f64,
}

/// The most persons one generation of one population may hold.
pub const MAX_COHORT: u32 = 50_000_000;

impl Size {
    /// Births in generation `t >= 1`: `initial * (1 + growth)^(t - 1)`,
    /// rounded, within `1 ..= MAX_COHORT`. Multiplied out step by step
    /// (no `powf`, whose last bit may differ between platforms).
    pub fn at(&self, t: u32) -> u32 {
        let mut size = f64::from(self.initial);
        for _ in 1..t {
            size *= 1.0 + self.growth;
            if size >= f64::from(MAX_COHORT) {
                break;
            }
        }
        size.round().clamp(1.0, f64::from(MAX_COHORT)) as u32
    }
}

/// How couples form among a generation's adults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mating {
    /// Random monogamous pairs of opposite sex.
    Random,
    /// Pairs ranked by a colour trait's class: each adult's rank key is its
    /// class with probability `strength`, else a random class.
    Assortative {
        /// Index in [`Genome::traits`].
        colour_trait: usize,
        /// 0 (random) ..= 1 (by class only).
        strength: f64,
    },
}

/// How many children a couple has.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Children {
    /// Exactly the generation's size: each child from a couple drawn
    /// uniformly (the Wright–Fisher population of monogamous couples).
    Fill,
    /// This many per couple, the generation capped at its size.
    Fixed(u32),
    /// Poisson with this mean per couple, capped at the size.
    Poisson(f64),
}

/// A hand-written person joining a population's adults at a generation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Join {
    /// Pedigree index.
    pub person: usize,
    /// The generation whose adults they join.
    pub generation: u32,
}

/// Adults moving from one population to another before mating.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Migration {
    /// Source population index.
    pub from: usize,
    /// Destination population index.
    pub to: usize,
    /// Probability that a member of the source emigrates along this route
    /// at a generation (the source's routes sum to at most 1).
    pub rate: f64,
    /// The first generation whose adults migrate.
    pub start: u32,
}

/// A person a simulated child may have as a parent.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Member {
    /// A hand-written person (pedigree index).
    Hand(usize),
    /// A simulated person.
    Sim {
        /// Population of birth.
        population: u32,
        /// Generation of birth.
        generation: u32,
        /// Index in that cohort.
        index: u32,
    },
}

/// How a member of a cohort came to be.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Origin {
    /// A listed founder: the hand-written person itself.
    Founder(usize),
    /// A copy of a hand-written person drawn from a founder pool.
    Drawn(usize),
    /// Born to couple `couple` of the cohort's [`Cohort::couples`].
    Born(u32),
}

/// One generation of one population: everyone born there then (or its
/// founders), in index order, in flat storage.
#[derive(Clone, Debug, PartialEq)]
pub struct Cohort {
    /// Population index.
    pub population: usize,
    /// Generation.
    pub generation: u32,
    genes: usize,
    chromosomes: usize,
    components: usize,
    alleles: Vec<AlleleId>,
    origins: Vec<u64>,
    /// Sex of each member.
    pub sexes: Vec<Sex>,
    /// How each member came to be.
    pub origin: Vec<Origin>,
    /// The couples (father, mother) whose children these are.
    pub couples: Vec<(Member, Member)>,
    ancestry: Vec<f32>,
    /// The alleles mutation made in this cohort, in the order made.
    pub mutants: Vec<AlleleId>,
    /// Mutations not made because the lineage's allele table was full
    /// ([`super::alleles::MAX_ALLELES`]).
    pub mutations_lost: u64,
}

impl Cohort {
    fn empty(population: usize, generation: u32, genome: &Genome, components: usize) -> Self {
        Cohort {
            population,
            generation,
            genes: genome.len(),
            chromosomes: genome.chromosomes.len(),
            components,
            alleles: Vec::new(),
            origins: Vec::new(),
            sexes: Vec::new(),
            origin: Vec::new(),
            couples: Vec::new(),
            ancestry: Vec::new(),
            mutants: Vec::new(),
            mutations_lost: 0,
        }
    }

    /// An empty cohort holding the storage of `old` (a cohort no longer
    /// needed), so that breeding one generation after another reuses memory
    /// already mapped instead of faulting in fresh pages each time.
    fn reusing(
        old: Option<Cohort>,
        population: usize,
        generation: u32,
        genome: &Genome,
        components: usize,
    ) -> Self {
        let mut cohort = Cohort::empty(population, generation, genome, components);
        if let Some(old) = old {
            let (mut alleles, mut origins, mut ancestry) = (old.alleles, old.origins, old.ancestry);
            alleles.clear();
            origins.clear();
            ancestry.clear();
            (cohort.alleles, cohort.origins, cohort.ancestry) = (alleles, origins, ancestry);
        }
        cohort
    }

    /// Number of members.
    pub fn len(&self) -> usize {
        self.sexes.len()
    }

    /// True for an extinct generation.
    pub fn is_empty(&self) -> bool {
        self.sexes.is_empty()
    }

    /// Member `i`'s alleles, `[paternal | maternal]`.
    pub fn alleles(&self, i: usize) -> &[AlleleId] {
        &self.alleles[2 * self.genes * i..2 * self.genes * (i + 1)]
    }

    /// Member `i`'s genotype.
    pub fn genotype(&self, i: usize) -> super::Genotype {
        let o = 2 * self.chromosomes;
        super::Genotype::from_parts(self.alleles(i), &self.origins[o * i..o * (i + 1)])
    }

    /// Member `i`'s ancestry: the share of its genome expected from each
    /// founding population (by index), the last share from hand-written
    /// persons who joined.
    pub fn ancestry(&self, i: usize) -> &[f32] {
        &self.ancestry[self.components * i..self.components * (i + 1)]
    }

    /// The member as a parent: the hand-written person for a listed founder.
    pub fn member(&self, i: usize) -> Member {
        match self.origin[i] {
            Origin::Founder(h) => Member::Hand(h),
            _ => Member::Sim {
                population: self.population as u32,
                generation: self.generation,
                index: i as u32,
            },
        }
    }

    /// All alleles, member after member (for summaries).
    pub fn all_alleles(&self) -> &[AlleleId] {
        &self.alleles
    }
}

/// The id of a simulated person: `north-g07-000042`.
pub fn sim_id(population: &str, generation: u32, index: u32) -> String {
    format!("{population}-g{generation:02}-{index:06}")
}

/// The seed of a population's stream at a generation.
pub(crate) fn stream_key(seed: u64, population: &str, generation: u32, what: &str) -> u64 {
    derive(
        seed,
        &["population", population, &generation.to_string(), what],
    )
}

/// A stream of a population at a generation.
pub(crate) fn stream(seed: u64, population: &str, generation: u32, what: &str) -> KindredRng {
    KindredRng::seed_from_u64(stream_key(seed, population, generation, what))
}

/// Children conceived from one stream: ChaCha makes 256 bytes at a time and
/// a child needs about 32, so a stream per child would waste most of it.
const BLOCK: usize = 64;

/// An adult at mating time: who they are and where their genes are held.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Adult {
    pub member: Member,
    pub at: At,
}

/// Where an adult's genes are held.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum At {
    /// Member `index` of population `population`'s current cohort.
    Row { population: usize, index: usize },
    /// A hand-written person who joined.
    Hand(usize),
}

/// What a generation's breeding reads: the current cohorts and the family.
pub(crate) struct Current<'a> {
    pub cohorts: &'a [Cohort],
    pub family: &'a Family,
    pub components: usize,
}

impl Current<'_> {
    pub fn alleles(&self, at: At) -> &[AlleleId] {
        match at {
            At::Row { population, index } => self.cohorts[population].alleles(index),
            At::Hand(h) => self.family.genotypes[h].alleles(),
        }
    }

    pub fn sex(&self, at: At) -> Sex {
        match at {
            At::Row { population, index } => self.cohorts[population].sexes[index],
            At::Hand(h) => self.family.sexes[h],
        }
    }

    /// Ancestry share `k` (joined hand-written persons: all "elsewhere").
    pub fn ancestry(&self, at: At, k: usize) -> f32 {
        match at {
            At::Row { population, index } => self.cohorts[population].ancestry(index)[k],
            At::Hand(_) => f32::from(u8::from(k + 1 == self.components)),
        }
    }
}

/// Simulates every population, calling `visit` once per cohort, generation
/// by generation and population by population within one, with the allele
/// table as it is then. `family` holds the hand-written pedigree's
/// genotypes (founders, joiners). Mutants are added to `alleles` as they
/// arise (an allele already there under the same name keeps its id, so a
/// run on the table a previous run grew gives the same cohorts).
pub fn simulate(
    world: &World,
    genome: &Genome,
    alleles: &mut AlleleTable,
    family: &Family,
    seed: u64,
    mut visit: impl FnMut(&Cohort, &AlleleTable),
) {
    let components = world.populations.len() + 1;
    let mut current: Vec<Cohort> = world
        .populations
        .iter()
        .enumerate()
        .map(|(p, population)| founders(p, population, genome, family, seed, components))
        .collect();
    let horizon = world.populations.iter().map(|p| p.generations).max();
    let Some(horizon) = horizon else { return };
    // Each mutating population's founding alleles, per gene.
    let founding: Vec<Option<mutation::Founding>> = world
        .populations
        .iter()
        .zip(&current)
        .map(|(p, c)| {
            p.mutation
                .is_active()
                .then(|| mutation::founding(genome, c))
        })
        .collect();
    for cohort in &current {
        visit(cohort, alleles);
    }
    // The storage of the generation before the current one, per population.
    let mut spare: Vec<Option<Cohort>> = Vec::new();
    for t in 0..horizon {
        let now = Current {
            cohorts: &current,
            family,
            components,
        };
        let adults = mating::adults(world, &now, t, seed);
        let mut next = Vec::with_capacity(current.len());
        let mut reuse = std::mem::take(&mut spare).into_iter();
        for (p, population) in world.populations.iter().enumerate() {
            let mut cohort = Cohort::reusing(reuse.next().flatten(), p, t + 1, genome, components);
            if t < population.generations {
                let couples = mating::pair(population, &adults[p], &now, genome, alleles, t, seed);
                breed(
                    population,
                    &couples,
                    &now,
                    (genome, alleles),
                    seed,
                    &mut cohort,
                );
            }
            next.push(cohort);
        }
        // After everyone is bred: a mutant is interned in population order.
        for ((cohort, population), founding) in
            next.iter_mut().zip(&world.populations).zip(&founding)
        {
            if let Some(founding) = founding {
                mutation::mutate(population, founding, genome, alleles, seed, cohort);
            }
        }
        spare = std::mem::replace(&mut current, next)
            .into_iter()
            .map(Some)
            .collect();
        for (cohort, population) in current.iter().zip(&world.populations) {
            if cohort.generation <= population.generations {
                visit(cohort, alleles);
            }
        }
    }
}

/// Generation 0 of a population.
fn founders(
    p: usize,
    population: &Population,
    genome: &Genome,
    family: &Family,
    seed: u64,
    components: usize,
) -> Cohort {
    let mut cohort = Cohort::empty(p, 0, genome, components);
    let mut push = |h: usize, origin: Origin| {
        let g = &family.genotypes[h];
        cohort.alleles.extend_from_slice(g.alleles());
        cohort.origins.extend_from_slice(g.origins());
        cohort.sexes.push(family.sexes[h]);
        cohort.origin.push(origin);
        cohort
            .ancestry
            .extend((0..components).map(|k| f32::from(u8::from(k == p))));
    };
    match &population.founders {
        Founders::Listed(list) => list.iter().for_each(|&h| push(h, Origin::Founder(h))),
        Founders::Pool { pool, count } => {
            let mut rng = stream(seed, &population.name, 0, "draw");
            for _ in 0..*count {
                let h = pool[rng.random_range(0..pool.len())];
                push(h, Origin::Drawn(h));
            }
        }
    }
    cohort
}

/// Breeds the children of `couples` into `cohort` (generation `t + 1`).
fn breed(
    population: &Population,
    couples: &[(Adult, Adult)],
    now: &Current<'_>,
    (genome, table): (&Genome, &AlleleTable),
    seed: u64,
    cohort: &mut Cohort,
) {
    if couples.is_empty() {
        return;
    }
    let t1 = cohort.generation;
    let size = population.size.at(t1) as usize;
    // The couple of each child, or `None` for "drawn by the child" (Fill).
    let parents_of: Option<Vec<u32>> =
        mating::children_per_couple(population, couples.len(), size, t1 - 1, seed);
    let n = parents_of.as_ref().map_or(size, Vec::len);
    let (genes, chromosomes, k) = (genome.len(), genome.chromosomes.len(), now.components);
    cohort.alleles.resize(n * 2 * genes, 0);
    cohort.origins.resize(n * 2 * chromosomes, 0);
    cohort.ancestry.resize(n * k, 0.0);
    let mut couple_of = vec![0u32; n];
    let key = stream_key(seed, &population.name, t1, "child");
    let couple_list = parents_of.as_deref();
    cohort
        .alleles
        .par_chunks_mut(2 * genes * BLOCK)
        .zip(cohort.origins.par_chunks_mut(2 * chromosomes * BLOCK))
        .zip(cohort.ancestry.par_chunks_mut(k * BLOCK))
        .zip(couple_of.par_chunks_mut(BLOCK))
        .enumerate()
        .for_each_init(
            || (Conception::new(genome), Vec::with_capacity(BLOCK)),
            |(scratch, pairs), (b, (((alleles, origins), ancestry), couple))| {
                // One stream per block of children, its number the block's:
                // a child's draws depend on its index, never on threads.
                let mut rng = KindredRng::seed_from_u64(key);
                rng.set_stream(b as u64);
                // 1. The draws, child after child as ever: its couple and
                // its conception, whose masks are its origin masks. They
                // need no parent.
                for (j, (origins, couple)) in origins
                    .chunks_mut(2 * chromosomes)
                    .zip(couple.iter_mut())
                    .enumerate()
                {
                    *couple = match couple_list {
                        Some(list) => list[b * BLOCK + j],
                        None => rng.random_range(0..couples.len() as u32),
                    };
                    scratch.conceive_any(genome, &mut rng);
                    scratch.chosen_masks(origins);
                }
                // 2. The parents, read in loops of independent loads the
                // processor overlaps: they are scattered over the previous
                // generation, and reading them one child at a time, between
                // meioses, waited on memory for each.
                pairs.clear();
                pairs.extend(couple.iter().map(|&c| couples[c as usize]));
                let touched = pairs.iter().fold(0u32, |acc, (father, mother)| {
                    let (f, m) = (now.alleles(father.at), now.alleles(mother.at));
                    let ends = [f[0], f[f.len() - 1], m[0], m[m.len() - 1]];
                    let shares = now.ancestry(father.at, 0) + now.ancestry(mother.at, 0);
                    ends.iter()
                        .fold(acc ^ shares.to_bits(), |a, &x| a ^ u32::from(x))
                });
                std::hint::black_box(touched);
                // 3. The children, from the parents now in cache.
                let members = alleles
                    .chunks_mut(2 * genes)
                    .zip(origins.chunks(2 * chromosomes))
                    .zip(ancestry.chunks_mut(k))
                    .zip(pairs.iter());
                for (((alleles, masks), ancestry), (father, mother)) in members {
                    let parents = (now.alleles(father.at), now.alleles(mother.at));
                    write_child(genome, parents, masks, alleles);
                    for (c, a) in ancestry.iter_mut().enumerate() {
                        *a = (now.ancestry(father.at, c) + now.ancestry(mother.at, c)) / 2.0;
                    }
                }
            },
        );
    let sex_gene = genome.sex_gene;
    cohort.sexes = cohort
        .alleles
        .chunks(2 * genes)
        .map(|g| {
            // As `Genotype::sex` reads it: male when either allele is Y.
            if table.is_y(g[sex_gene]) || table.is_y(g[genes + sex_gene]) {
                Sex::Male
            } else {
                Sex::Female
            }
        })
        .collect();
    cohort.origin = couple_of.into_iter().map(Origin::Born).collect();
    cohort.couples = couples.iter().map(|(f, m)| (f.member, m.member)).collect();
}
