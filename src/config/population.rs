//! Populations, migrations and `[output]`: names resolved, numbers in range,
//! the size bound checked before anything is simulated.

use std::collections::BTreeMap;

use toml::Spanned;

use super::field::Field;
use super::pedigree::Ids;
use super::{Validator, schema};
use crate::error::Problem;
use crate::genetics::alleles::MAX_ALLELES;
use crate::genetics::pedigree::Pedigree;
use crate::genetics::population::{
    Children, Founders, Join, MAX_COHORT, Mating, Migration, Population, Size, World,
};
use crate::genetics::{AlleleTable, Genome};
use crate::lineage::{Express, MAX_INDIVIDUALS, Populations};
use crate::populate::{PopulateError, populate};

/// The most generations a population may breed.
pub const MAX_GENERATIONS: i64 = 999;
/// The largest mean or fixed number of children per couple.
pub const MAX_CHILDREN: f64 = 20.0;

impl Validator<'_> {
    /// Simulates the populations into the pedigree (unless plan only); the
    /// mutants they make join `alleles`, and `warnings` says if some could
    /// not (the allele table was full).
    pub(super) fn populate(
        &mut self,
        hand: Pedigree,
        genome: &Genome,
        alleles: &mut AlleleTable,
        (world, express): (World, Express),
        seed: u64,
        warnings: &mut Vec<Problem>,
    ) -> Option<(Pedigree, Option<Populations>)> {
        let hand_written = hand.persons.len();
        if self.plan_only {
            let plan = Populations {
                world,
                express,
                population_of: Vec::new(),
                expressed: Vec::new(),
                hand_written,
            };
            return Some((hand, Some(plan)));
        }
        match populate(&hand, genome, alleles, (&world, &express), seed) {
            Ok(done) => {
                *alleles = done.alleles;
                if done.mutations_lost > 0 {
                    warnings.push(self.source.problem(
                        0..0,
                        "population",
                        format!(
                            "{} mutations were not made: the lineage's allele table is full ({MAX_ALLELES} alleles); lower the mutation rates",
                            done.mutations_lost
                        ),
                    ));
                }
                let plan = Populations {
                    world,
                    express,
                    population_of: done.population_of,
                    expressed: done.expressed,
                    hand_written,
                };
                Some((done.pedigree, Some(plan)))
            }
            Err(e) => {
                let message = match e {
                    PopulateError::IdTaken(id) => format!(
                        "the simulated person '{id}' has the id of a hand-written person; rename one of them"
                    ),
                    PopulateError::Pedigree(errors) => format!(
                        "the hand-written persons who join populations do not fit: {errors:?} (a joiner must not descend from a population)"
                    ),
                };
                self.report(0..0, "population", message);
                None
            }
        }
    }

    /// The populations and migrations as a [`World`], and whom to express;
    /// `None` (with problems reported) when something is wrong.
    pub(super) fn world(
        &mut self,
        file: &schema::LineageFile,
        genome: &Genome,
        ids: &Ids,
    ) -> Option<(World, Express)> {
        let before = self.problems.len();
        let mut names: BTreeMap<String, usize> = BTreeMap::new();
        let mut listed: BTreeMap<usize, String> = BTreeMap::new();
        let mut populations = Vec::new();
        for (i, def) in file.population.iter().enumerate() {
            let def = def.get_ref();
            let field = Field::new("population").index(i);
            self.check_id(&def.name, &field.clone().push("name").to_string());
            if names.insert(def.name.get_ref().clone(), i).is_some() {
                self.report(
                    def.name.span(),
                    field.clone().push("name"),
                    format!("population '{}' is defined twice", def.name.get_ref()),
                );
            }
            if let Some(p) = self.population(def, &field, genome, ids, &mut listed) {
                populations.push(p);
            }
        }
        let migrations = self.migrations(&file.migration, &names);
        let express = self.express(file.output.as_ref());
        let world = World {
            populations,
            migrations,
        };
        self.check_rates(&world, &file.migration);
        let bound = upper_bound(&world);
        // `kindred report` keeps summaries only: no pedigree to bound.
        if !self.plan_only && bound + ids.spans.len() as u64 > MAX_INDIVIDUALS as u64 {
            self.report(
                file.population.first().map_or(0..0, |p| p.span()),
                "population",
                format!(
                    "the populations may hold up to {bound} persons; a lineage may hold at most {MAX_INDIVIDUALS} individuals: lower size or generations"
                ),
            );
        }
        (self.problems.len() == before).then_some((world, express))
    }

    fn population(
        &mut self,
        def: &schema::PopulationDef,
        field: &Field,
        genome: &Genome,
        ids: &Ids,
        listed: &mut BTreeMap<usize, String>,
    ) -> Option<Population> {
        let name = def.name.get_ref().clone();
        let span = def.founders.span();
        let f = field.clone().push("founders");
        let resolve = |v: &mut Self, list: &[String]| -> Vec<usize> {
            list.iter()
                .filter_map(|id| {
                    let found = ids.index.get(id).copied();
                    if found.is_none() {
                        v.report(span.clone(), f.clone(), format!("unknown person '{id}'"));
                    }
                    found
                })
                .collect()
        };
        let founders = match def.founders.get_ref() {
            schema::FoundersDef::Listed(list) => {
                let people = resolve(self, list);
                for &p in &people {
                    if let Some(other) = listed.insert(p, name.clone()) {
                        self.report(
                            span.clone(),
                            f.clone(),
                            format!(
                                "'{}' already founds population '{other}'; a person founds one population",
                                list[people.iter().position(|&q| q == p).unwrap_or(0)]
                            ),
                        );
                    }
                }
                Founders::Listed(people)
            }
            schema::FoundersDef::Pool(pool) => {
                let people = resolve(self, &pool.pool);
                if !(1..=i64::from(MAX_COHORT)).contains(&pool.count) {
                    self.report(
                        span.clone(),
                        f.clone(),
                        format!("count must be between 1 and {MAX_COHORT}"),
                    );
                }
                Founders::Pool {
                    pool: people,
                    count: pool.count.clamp(0, i64::from(MAX_COHORT)) as u32,
                }
            }
        };
        if matches!(&founders, Founders::Listed(l) | Founders::Pool { pool: l, .. } if l.is_empty())
        {
            self.report(
                span,
                field.clone().push("founders"),
                "a population needs founders",
            );
        }
        let size = self.count(
            &def.size,
            field.clone().push("size"),
            1,
            i64::from(MAX_COHORT),
        );
        let generations = self.count(
            &def.generations,
            field.clone().push("generations"),
            1,
            MAX_GENERATIONS,
        );
        let growth = def.growth.as_ref().map_or(0.0, |g| {
            let v = *g.get_ref();
            if !(v > -1.0 && v <= 10.0) {
                self.report(
                    g.span(),
                    field.clone().push("growth"),
                    "growth must be above -1 and at most 10 (per generation)",
                );
            }
            v
        });
        let mating = self.mating(def.mating.as_ref(), field, genome);
        let children = self.children(def.children.as_ref(), field);
        let mutation = self.mutation(def.mutation.as_ref(), field, genome);
        let mut joins = Vec::new();
        for (j, join) in def.join.iter().enumerate() {
            let join = join.get_ref();
            let jf = field.clone().push("join").index(j);
            let generation = self.count(
                &join.generation,
                jf.clone().push("generation"),
                0,
                MAX_GENERATIONS,
            );
            if generation >= generations {
                self.report(
                    join.generation.span(),
                    jf.clone().push("generation"),
                    format!(
                        "the population breeds generations 0 to {}; join one of them",
                        generations.saturating_sub(1)
                    ),
                );
            }
            match ids.index.get(join.id.get_ref()) {
                Some(&person) => joins.push(Join { person, generation }),
                None => self.report(
                    join.id.span(),
                    jf.push("id"),
                    format!("unknown person '{}'", join.id.get_ref()),
                ),
            }
        }
        Some(Population {
            name,
            founders,
            size: Size {
                initial: size,
                growth,
            },
            generations,
            mating: mating?,
            children: children?,
            joins,
            mutation,
        })
    }

    /// An integer within `min..=max`.
    fn count(&mut self, value: &Spanned<i64>, field: Field, min: i64, max: i64) -> u32 {
        let v = *value.get_ref();
        if !(min..=max).contains(&v) {
            self.report(
                value.span(),
                field,
                format!("must be between {min} and {max}"),
            );
        }
        v.clamp(min, max) as u32
    }

    fn mating(
        &mut self,
        def: Option<&Spanned<schema::MatingDef>>,
        field: &Field,
        genome: &Genome,
    ) -> Option<Mating> {
        let Some(def) = def else {
            return Some(Mating::Random);
        };
        let f = field.clone().push("mating");
        match def.get_ref() {
            schema::MatingDef::Named(n) if n == "random" => Some(Mating::Random),
            schema::MatingDef::Named(n) => {
                self.report(def.span(), f, format!("'{n}' is not a mating: use \"random\" or {{ assortative = \"<trait>\", strength = 0.8 }}"));
                None
            }
            schema::MatingDef::Assortative(a) => {
                let strength = a.strength.unwrap_or(1.0);
                if !(0.0..=1.0).contains(&strength) {
                    self.report(def.span(), f.clone(), "strength must be between 0 and 1");
                }
                let Some(colour_trait) = genome.traits.iter().position(|t| t.name == a.assortative)
                else {
                    let traits: Vec<&str> = genome.traits.iter().map(|t| t.name.as_str()).collect();
                    self.report(
                        def.span(),
                        f,
                        format!(
                            "'{}' is not a colour trait of the genome ({})",
                            a.assortative,
                            traits.join(", ")
                        ),
                    );
                    return None;
                };
                Some(Mating::Assortative {
                    colour_trait,
                    strength,
                })
            }
        }
    }

    fn children(
        &mut self,
        def: Option<&Spanned<schema::ChildrenDef>>,
        field: &Field,
    ) -> Option<Children> {
        let Some(def) = def else {
            return Some(Children::Fill);
        };
        let f = field.clone().push("children");
        let wrong = "use \"fill\", { fixed = 2 } or { poisson = 2.2 }";
        match def.get_ref() {
            schema::ChildrenDef::Named(n) if n == "fill" => Some(Children::Fill),
            schema::ChildrenDef::Named(n) => {
                self.report(
                    def.span(),
                    f,
                    format!("'{n}' is not a number of children: {wrong}"),
                );
                None
            }
            schema::ChildrenDef::Counted(c) => match (c.fixed, c.poisson) {
                (Some(k), None) if (0..=MAX_CHILDREN as i64).contains(&k) => {
                    Some(Children::Fixed(k as u32))
                }
                (None, Some(m)) if m > 0.0 && m <= MAX_CHILDREN => Some(Children::Poisson(m)),
                (Some(_), None) | (None, Some(_)) => {
                    self.report(def.span(), f, format!("children per couple must be between 0 and {MAX_CHILDREN} (a Poisson mean above 0)"));
                    None
                }
                _ => {
                    self.report(
                        def.span(),
                        f,
                        format!("give exactly one of fixed and poisson: {wrong}"),
                    );
                    None
                }
            },
        }
    }

    fn migrations(
        &mut self,
        defs: &[Spanned<schema::MigrationDef>],
        names: &BTreeMap<String, usize>,
    ) -> Vec<Migration> {
        let mut out = Vec::new();
        for (i, def) in defs.iter().enumerate() {
            let def = def.get_ref();
            let field = Field::new("migration").index(i);
            let find = |v: &mut Self, name: &Spanned<String>, key: &str| {
                let found = names.get(name.get_ref()).copied();
                if found.is_none() {
                    let known: Vec<&str> = names.keys().map(String::as_str).collect();
                    v.report(
                        name.span(),
                        field.clone().push(key),
                        format!(
                            "unknown population '{}' (populations: {})",
                            name.get_ref(),
                            known.join(", ")
                        ),
                    );
                }
                found
            };
            let (from, to) = (find(self, &def.from, "from"), find(self, &def.to, "to"));
            let rate = *def.rate.get_ref();
            if !(0.0..=1.0).contains(&rate) {
                self.report(
                    def.rate.span(),
                    field.clone().push("rate"),
                    "rate must be between 0 and 1 (per generation)",
                );
            }
            let start = def.start.as_ref().map_or(0, |s| {
                self.count(s, field.clone().push("start"), 0, MAX_GENERATIONS)
            });
            let (Some(from), Some(to)) = (from, to) else {
                continue;
            };
            if from == to {
                self.report(
                    def.to.span(),
                    field.push("to"),
                    "a population cannot migrate to itself",
                );
                continue;
            }
            out.push(Migration {
                from,
                to,
                rate,
                start,
            });
            if def.both_ways {
                out.push(Migration {
                    from: to,
                    to: from,
                    rate,
                    start,
                });
            }
        }
        out
    }

    /// A population's routes may send at most everyone away.
    fn check_rates(&mut self, world: &World, defs: &[Spanned<schema::MigrationDef>]) {
        for (p, population) in world.populations.iter().enumerate() {
            let total: f64 = world
                .migrations
                .iter()
                .filter(|m| m.from == p)
                .map(|m| m.rate)
                .sum();
            if total > 1.0 + 1e-12 {
                self.report(
                    defs.first().map_or(0..0, |d| d.span()),
                    "migration",
                    format!(
                        "the rates out of '{}' add up to {total}; they may add up to at most 1",
                        population.name
                    ),
                );
            }
        }
    }

    fn express(&mut self, output: Option<&Spanned<schema::OutputDef>>) -> Express {
        let Some(def) = output.and_then(|o| o.get_ref().express.as_ref()) else {
            return Express::All;
        };
        let field = "output.express";
        let wrong = "use \"all\", \"last\", a list of generations or { sample = N }";
        match def.get_ref() {
            schema::ExpressDef::Named(n) if n == "all" => Express::All,
            schema::ExpressDef::Named(n) if n == "last" => Express::Last,
            schema::ExpressDef::Named(n) => {
                self.report(def.span(), field, format!("'{n}' is not a choice: {wrong}"));
                Express::All
            }
            schema::ExpressDef::Generations(list) => {
                if list.iter().any(|&g| !(0..=MAX_GENERATIONS).contains(&g)) {
                    self.report(
                        def.span(),
                        field,
                        format!("generations are between 0 and {MAX_GENERATIONS}"),
                    );
                }
                Express::Generations(
                    list.iter()
                        .map(|&g| g.clamp(0, MAX_GENERATIONS) as u32)
                        .collect(),
                )
            }
            schema::ExpressDef::Sample(s) => {
                if !(1..=i64::from(MAX_COHORT)).contains(&s.sample)
                    || s.generation
                        .is_some_and(|g| !(0..=MAX_GENERATIONS).contains(&g))
                {
                    self.report(def.span(), field, format!("sample is between 1 and {MAX_COHORT}, generation between 0 and {MAX_GENERATIONS}"));
                }
                Express::Sample {
                    per_population: s.sample.clamp(1, i64::from(MAX_COHORT)) as u32,
                    generation: s.generation.map(|g| g.clamp(0, MAX_GENERATIONS) as u32),
                }
            }
        }
    }
}

/// The most persons the populations can hold: founders plus each
/// generation's size (children per couple are capped at it).
pub fn upper_bound(world: &World) -> u64 {
    world
        .populations
        .iter()
        .map(|p| {
            let founders = match &p.founders {
                Founders::Listed(_) => 0,
                Founders::Pool { count, .. } => u64::from(*count),
            };
            founders
                + (1..=p.generations)
                    .map(|t| u64::from(p.size.at(t)))
                    .sum::<u64>()
        })
        .sum()
}
