//! One generation's mating: who migrates, who pairs with whom, how many
//! children each couple has.
//!
//! Each step draws from its own stream named by the population, the
//! generation and the step (see `population::stream`), in the order of the
//! population's members, so a population's draws do not depend on any other
//! population unless migrants link them.

use rand::Rng;
use rand::seq::SliceRandom;

use super::super::meiosis::poisson;
use super::super::{AlleleTable, ColourRule, Genome, Sex};
use super::{Adult, At, Children, Current, Mating, Population, World, stream};

/// The adults of every population at generation `t`, after migration: those
/// who stayed (in index order), then the immigrants (by source population,
/// in index order), then hand-written persons joining at `t`.
pub(crate) fn adults(world: &World, now: &Current<'_>, t: u32, seed: u64) -> Vec<Vec<Adult>> {
    let count = world.populations.len();
    let mut stay: Vec<Vec<Adult>> = vec![Vec::new(); count];
    let mut arrive: Vec<Vec<Adult>> = vec![Vec::new(); count];
    for (s, source) in world.populations.iter().enumerate() {
        let cohort = &now.cohorts[s];
        let routes: Vec<(usize, f64)> = world
            .migrations
            .iter()
            .filter(|m| m.from == s && t >= m.start && m.rate > 0.0)
            .map(|m| (m.to, m.rate))
            .collect();
        // No stream is drawn without routes, so adding a route elsewhere
        // changes nothing here.
        let mut rng = (!routes.is_empty()).then(|| stream(seed, &source.name, t, "migrate"));
        for i in 0..cohort.len() {
            let adult = Adult {
                member: cohort.member(i),
                at: At::Row {
                    population: s,
                    index: i,
                },
            };
            let destination = rng.as_mut().and_then(|rng| {
                let u: f64 = rng.random();
                let mut edge = 0.0;
                routes.iter().find_map(|&(to, rate)| {
                    edge += rate;
                    (u < edge).then_some(to)
                })
            });
            match destination {
                Some(d) => arrive[d].push(adult),
                None => stay[s].push(adult),
            }
        }
    }
    for (p, population) in world.populations.iter().enumerate() {
        stay[p].append(&mut arrive[p]);
        stay[p].extend(
            population
                .joins
                .iter()
                .filter(|j| j.generation == t)
                .map(|j| Adult {
                    member: super::Member::Hand(j.person),
                    at: At::Hand(j.person),
                }),
        );
    }
    stay
}

/// Random monogamous couples `(father, mother)` of opposite sex among
/// `adults`: both sexes shuffled, the larger cut to the smaller (so who
/// stays single is random), then paired in order, or for assortative
/// mating in the order of each adult's rank key.
pub(crate) fn pair(
    population: &Population,
    adults: &[Adult],
    now: &Current<'_>,
    genome: &Genome,
    table: &AlleleTable,
    t: u32,
    seed: u64,
) -> Vec<(Adult, Adult)> {
    let (mut men, mut women): (Vec<Adult>, Vec<Adult>) =
        adults.iter().partition(|a| now.sex(a.at) == Sex::Male);
    let mut rng = stream(seed, &population.name, t, "pair");
    men.shuffle(&mut rng);
    women.shuffle(&mut rng);
    let couples = men.len().min(women.len());
    men.truncate(couples);
    women.truncate(couples);
    if let Mating::Assortative {
        colour_trait,
        strength,
    } = population.mating
    {
        let colour = &genome.traits[colour_trait];
        let classes = colour.palette.len() as u32;
        let class = |adult: &Adult| {
            let alleles = now.alleles(adult.at);
            let dominant: u32 = colour
                .genes
                .iter()
                .flat_map(|&g| [alleles[g], alleles[genome.len() + g]])
                .map(|a| u32::from(table.is_dominant(a)))
                .sum();
            match colour.rule {
                ColourRule::Additive => dominant,
                ColourRule::AnyDominant => u32::from(dominant > 0),
            }
        };
        for side in [&mut men, &mut women] {
            let mut keyed: Vec<((u32, u64), Adult)> = side
                .iter()
                .map(|a| {
                    let own = rng.random::<f64>() < strength;
                    let drawn = rng.random_range(0..classes);
                    ((if own { class(a) } else { drawn }, rng.random()), *a)
                })
                .collect();
            keyed.sort_unstable_by_key(|(key, _)| *key);
            *side = keyed.into_iter().map(|(_, a)| a).collect();
        }
    }
    men.into_iter().zip(women).collect()
}

/// The couple of each child of generation `t + 1`, in birth order: `None`
/// for [`Children::Fill`] (each child draws its couple from its own stream).
/// For a fixed or Poisson number per couple the generation is capped at
/// `size`: a uniformly random subset of the conceived is born, in order.
pub(crate) fn children_per_couple(
    population: &Population,
    couples: usize,
    size: usize,
    t: u32,
    seed: u64,
) -> Option<Vec<u32>> {
    let mut rng = stream(seed, &population.name, t, "children");
    let mut list = Vec::new();
    for c in 0..couples as u32 {
        let count = match population.children {
            Children::Fill => return None,
            Children::Fixed(k) => k,
            Children::Poisson(mean) => poisson(&mut rng, mean),
        };
        list.extend(std::iter::repeat_n(c, count as usize));
    }
    if list.len() > size {
        let mut rng = stream(seed, &population.name, t, "cap");
        let mut born = list.partial_shuffle(&mut rng, size).0.to_vec();
        born.sort_unstable();
        list = born;
    }
    Some(list)
}
