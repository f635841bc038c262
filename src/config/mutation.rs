//! A population's `mutation` table: rates within 0 and 1, genes that exist
//! and can mutate (shape genes), and a bound on how many alleles the runs
//! may make, checked before anything is simulated.

use toml::Spanned;

use super::field::Field;
use super::genes::unknown_gene;
use super::{Validator, schema};
use crate::genetics::alleles::MAX_ALLELES;
use crate::genetics::population::{Mutation, World};
use crate::genetics::{GeneKind, Genome};

impl Validator<'_> {
    /// A population's mutation rates per gene (`Mutation::default()` when
    /// it has no `mutation` table).
    pub(super) fn mutation(
        &mut self,
        def: Option<&Spanned<schema::MutationDef>>,
        field: &Field,
        genome: &Genome,
    ) -> Mutation {
        let Some(def) = def else {
            return Mutation::default();
        };
        let def = def.get_ref();
        let field = field.clone().push("mutation");
        let rate_of = |v: &mut Self, value: &Spanned<f64>, field: Field| {
            let r = *value.get_ref();
            if !(0.0..=1.0).contains(&r) {
                v.report(
                    value.span(),
                    field,
                    "must be between 0 and 1 (the probability that a gene copy a child receives mutates)",
                );
                return 0.0;
            }
            r
        };
        let all = def
            .rate
            .as_ref()
            .map_or(0.0, |r| rate_of(self, r, field.clone().push("rate")));
        let mut rates: Vec<f64> = genome
            .genes
            .iter()
            .map(|g| if g.kind == GeneKind::Shape { all } else { 0.0 })
            .collect();
        for (name, value) in &def.genes {
            let f = field.clone().push("genes").push(name.get_ref());
            let rate = rate_of(self, value, f.clone());
            match genome.gene(name.get_ref()) {
                Some(g) if genome.genes[g].kind == GeneKind::Shape => rates[g] = rate,
                Some(_) => self.report(
                    name.span(),
                    f,
                    format!(
                        "'{}' is not a shape gene: only shape genes mutate (a colour allele is a dominant or recessive symbol, with nothing to blend)",
                        name.get_ref()
                    ),
                ),
                None => self.report(name.span(), f, unknown_gene(genome, name.get_ref())),
            }
        }
        Mutation { rates }
    }

    /// Whether the mutants the populations may make fit the allele table
    /// beside the `founded` alleles the founders bring (reported when not):
    /// the expected count (rate x 2 copies x births, summed over genes,
    /// generations and populations, at the largest sizes) with five
    /// standard deviations of room.
    pub(super) fn mutation_capacity(
        &mut self,
        defs: &[Spanned<schema::PopulationDef>],
        world: &World,
        founded: usize,
    ) -> bool {
        let expected: f64 = world
            .populations
            .iter()
            .map(|p| {
                let per_copy: f64 = p.mutation.rates.iter().sum();
                let births: u64 = (1..=p.generations).map(|t| u64::from(p.size.at(t))).sum();
                per_copy * 2.0 * births as f64
            })
            .sum();
        let room = MAX_ALLELES.saturating_sub(founded) as f64;
        if expected + 5.0 * expected.sqrt() <= room {
            return true;
        }
        let first = defs.iter().enumerate().find_map(|(i, d)| {
            let m = d.get_ref().mutation.as_ref()?;
            Some((m.span(), Field::new("population").index(i).push("mutation")))
        });
        let (span, field) = first.unwrap_or((0..0, Field::new("population")));
        self.report(
            span,
            field,
            format!(
                "mutation may make about {expected:.0} new alleles (rate x 2 gene copies x births, over the genes, generations and populations); a lineage holds at most {MAX_ALLELES} alleles and its founders bring {founded}: lower the mutation rates, sizes or generations"
            ),
        );
        false
    }
}
