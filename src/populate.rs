//! Simulated populations become persons of the pedigree: every simulated
//! person an individual like any other (stable id, parents in a couple,
//! generation, population), so `run`, `inspect` and `cross` work on them.
//!
//! The simulation itself is [`crate::genetics::population`]; here its
//! cohorts are appended to the hand-written pedigree, and `[output] express`
//! decides who gets a mesh (everyone stays in the manifest).

use std::collections::{BTreeSet, HashMap};

use rand::seq::index::sample;

use crate::genetics::family::breed;
use crate::genetics::pedigree::{Couple, Pedigree, PedigreeError, Person, PersonKind};
use crate::genetics::population::{Cohort, Member, Origin, World, sim_id, simulate};
use crate::genetics::{AlleleTable, Genome};
use crate::lineage::Express;
use crate::seed::rng_for;

/// The pedigree with the simulated persons, and per person its population
/// and whether it is expressed.
#[derive(Clone, Debug)]
pub struct Populated {
    /// Hand-written persons first (same indices), then the simulated ones.
    pub pedigree: Pedigree,
    /// Each person's population (listed founders and simulated persons).
    pub population_of: Vec<Option<usize>>,
    /// Whether each person gets a mesh.
    pub expressed: Vec<bool>,
    /// The lineage's alleles with the mutants the populations made.
    pub alleles: AlleleTable,
    /// Mutations not made because the allele table was full.
    pub mutations_lost: u64,
}

/// Why the simulated persons do not fit the pedigree.
#[derive(Clone, Debug, PartialEq)]
pub enum PopulateError {
    /// A simulated id is also a hand-written person's.
    IdTaken(String),
    /// A structural problem (a joiner's sex or ancestry).
    Pedigree(Vec<PedigreeError>),
}

/// Simulates `world` on the hand-written pedigree and appends everyone.
pub fn populate(
    hand: &Pedigree,
    genome: &Genome,
    alleles: &AlleleTable,
    (world, express): (&World, &Express),
    seed: u64,
) -> Result<Populated, PopulateError> {
    let family = breed(genome, alleles, hand, seed);
    let taken: BTreeSet<&str> = hand.persons.iter().map(|p| p.id.as_str()).collect();
    let mut persons = hand.persons.clone();
    let mut couples = hand.couples.clone();
    let mut population_of = vec![None; persons.len()];
    let mut expressed = vec![true; persons.len()];
    let mut base: HashMap<(usize, u32), usize> = HashMap::new();
    let mut clash = None;
    let mut table = alleles.clone();
    let mut mutations_lost = 0;
    simulate(
        world,
        genome,
        &mut table,
        &family,
        seed,
        |cohort: &Cohort, _| {
            mutations_lost += cohort.mutations_lost;
            let population = &world.populations[cohort.population];
            let (p, g) = (cohort.population, cohort.generation);
            base.insert((p, g), persons.len());
            let chosen = chosen(
                cohort,
                population.generations,
                &population.name,
                express,
                seed,
            );
            let index = |m: Member| match m {
                Member::Hand(h) => h,
                Member::Sim {
                    population,
                    generation,
                    index,
                } => base[&(population as usize, generation)] + index as usize,
            };
            // Couples with children only, in the cohort's couple order.
            let mut children: Vec<Vec<usize>> = vec![Vec::new(); cohort.couples.len()];
            for i in 0..cohort.len() {
                match cohort.origin[i] {
                    Origin::Founder(h) => population_of[h] = Some(p),
                    Origin::Drawn(_) | Origin::Born(_) => {
                        let id = sim_id(&population.name, g, i as u32);
                        if taken.contains(id.as_str()) {
                            clash.get_or_insert(id.clone());
                        }
                        if let Origin::Born(c) = cohort.origin[i] {
                            children[c as usize].push(persons.len());
                        }
                        persons.push(Person {
                            id,
                            kind: PersonKind::Simulated {
                                sex: cohort.sexes[i],
                                genotype: cohort.genotype(i),
                                generation: g,
                            },
                        });
                        population_of.push(Some(p));
                        expressed.push(chosen(i));
                    }
                }
            }
            for (&(father, mother), children) in cohort.couples.iter().zip(children) {
                if !children.is_empty() {
                    couples.push(Couple {
                        father: index(father),
                        mother: index(mother),
                        children,
                    });
                }
            }
        },
    );
    if let Some(id) = clash {
        return Err(PopulateError::IdTaken(id));
    }
    let pedigree = Pedigree::new(persons, couples).map_err(PopulateError::Pedigree)?;
    Ok(Populated {
        pedigree,
        population_of,
        expressed,
        alleles: table,
        mutations_lost,
    })
}

/// Whom of a cohort `[output] express` expresses, by member index.
fn chosen(
    cohort: &Cohort,
    last: u32,
    name: &str,
    express: &Express,
    seed: u64,
) -> impl Fn(usize) -> bool + use<> {
    let g = cohort.generation;
    let set: Option<BTreeSet<usize>> = match express {
        Express::All => None,
        Express::Last => Some(if g == last {
            (0..cohort.len()).collect()
        } else {
            BTreeSet::new()
        }),
        Express::Generations(list) => Some(if list.contains(&g) {
            (0..cohort.len()).collect()
        } else {
            BTreeSet::new()
        }),
        Express::Sample {
            per_population,
            generation,
        } => Some(if g == generation.unwrap_or(last) {
            // Seeded by the population and generation only, so the sample
            // does not move when another population is added.
            let mut rng = rng_for(seed, &["express", name, &g.to_string()]);
            let n = (*per_population as usize).min(cohort.len());
            sample(&mut rng, cohort.len(), n).into_iter().collect()
        } else {
            BTreeSet::new()
        }),
    };
    move |i| set.as_ref().is_none_or(|s| s.contains(&i))
}
