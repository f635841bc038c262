//! Founders and their alleles: dominance modes, each founder's own shape
//! alleles (dominance and weight, declared or drawn), colour alleles, carried
//! alleles, and the warning for a carried allele that would show.

use std::collections::BTreeMap;

use rand::Rng;
use toml::Spanned;

use super::field::Field;
use super::genes::unknown_gene;
use super::{Validator, schema};
use crate::error::{Location, Problem};
use crate::genetics::pedigree::{Pedigree, PersonKind};
use crate::genetics::{
    Allele, AlleleId, AlleleKind, AlleleTable, DominanceMode, GeneKind, Genome, Genotype,
};
use crate::seed::rng_for;

/// Founder data gathered before alleles are interned.
pub(super) struct FounderDraft {
    pub spec: Spanned<schema::Founder>,
}

impl Validator<'_> {
    pub(super) fn dominance(
        &mut self,
        spec: &schema::Dominance,
        genome: &Genome,
    ) -> Vec<DominanceMode> {
        let default = spec
            .mode
            .map_or(DominanceMode::Complete, DominanceMode::from);
        let mut modes = vec![default; genome.len()];
        for (name, m) in &spec.genes {
            let field = Field::new("dominance").push("genes").push(name.get_ref());
            match self.shape_gene(genome, name, field.as_str()) {
                Some(g) => modes[g] = (*m).into(),
                None => continue,
            }
        }
        if let Some(range) = &spec.weight_range {
            let [lo, hi] = *range.get_ref();
            if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && lo <= hi) {
                self.report(
                    range.span(),
                    "dominance.weight_range",
                    "must be [low, high] with 0 < low <= high",
                );
            }
        }
        modes
    }

    /// Interns every founder allele and builds the founders' genotypes.
    pub(super) fn founder_alleles(
        &mut self,
        genome: &Genome,
        drafts: &[FounderDraft],
        ids: &BTreeMap<String, usize>,
        seed: u64,
        dominance: &schema::Dominance,
    ) -> (AlleleTable, Vec<Genotype>) {
        let mut table = AlleleTable::default();
        let chromosomes = genome.chromosomes.len();
        let founder_index = |id: &str| ids.get(id).copied().filter(|&i| i < drafts.len());
        let weight_range = dominance
            .weight_range
            .as_ref()
            .map(|r| *r.get_ref())
            .filter(|[lo, hi]| lo.is_finite() && hi.is_finite() && *lo > 0.0 && lo <= hi);

        // Dominance and weight of each founder's own shape alleles.
        let own: Vec<Vec<(bool, f64)>> = drafts
            .iter()
            .map(|draft| self.own_alleles(genome, draft.spec.get_ref(), seed, weight_range))
            .collect();

        let x = intern(
            &mut table,
            Allele {
                gene: genome.sex_gene,
                label: "X".into(),
                kind: AlleleKind::Sex { y: false },
            },
        );
        let y = intern(
            &mut table,
            Allele {
                gene: genome.sex_gene,
                label: "Y".into(),
                kind: AlleleKind::Sex { y: true },
            },
        );
        let shape_allele = |table: &mut AlleleTable, g: usize, source: usize| {
            let (dominant, weight) = own[source][g];
            intern(
                table,
                Allele {
                    gene: g,
                    label: drafts[source].spec.get_ref().id.get_ref().clone(),
                    kind: AlleleKind::Shape {
                        source,
                        dominant,
                        weight,
                    },
                },
            )
        };

        let mut genotypes = Vec::new();
        for (k, draft) in drafts.iter().enumerate() {
            let f = draft.spec.get_ref();
            let id = f.id.get_ref();
            let mut paternal: Vec<AlleleId> = vec![0; genome.len()];
            let mut maternal: Vec<AlleleId> = vec![0; genome.len()];
            for (g, gene) in genome.genes.iter().enumerate() {
                match &gene.kind {
                    GeneKind::Shape => {
                        paternal[g] = shape_allele(&mut table, g, k);
                        maternal[g] = paternal[g];
                    }
                    GeneKind::Sex => {
                        // A male's Y came from his father: [paternal, maternal] = [Y, X].
                        let male = *f.sex.get_ref() == schema::Sex::Male;
                        paternal[g] = if male { y } else { x };
                        maternal[g] = x;
                    }
                    GeneKind::Colour { .. } => {
                        let [p, m] = self.colour_alleles(&mut table, genome, f, g);
                        paternal[g] = p.unwrap_or(paternal[g]);
                        maternal[g] = m.unwrap_or(maternal[g]);
                    }
                }
            }
            self.colour_keys(genome, f);
            for (gene, carried) in &f.carries {
                let field = Field::founder(id).push("carries").push(gene.get_ref());
                let Some(g) = self.shape_gene(genome, gene, field.as_str()) else {
                    continue;
                };
                match founder_index(carried.get_ref()) {
                    Some(source) if source == k => self.report(carried.span(), field, "a founder cannot carry its own allele as a hidden one; name another founder"),
                    Some(source) => maternal[g] = shape_allele(&mut table, g, source),
                    None => self.report(
                        carried.span(),
                        field,
                        format!("'{}' is not a founder; a carried allele comes from another founder's mesh", crate::paths::shown(carried.get_ref())),
                    ),
                }
            }
            genotypes.push(Genotype::founder(&paternal, &maternal, chromosomes));
        }
        (table, genotypes)
    }

    /// A founder's two alleles of colour gene `g` (paternal, maternal), each
    /// `None` where it is missing or not an allele of the gene.
    fn colour_alleles(
        &mut self,
        table: &mut AlleleTable,
        genome: &Genome,
        f: &schema::Founder,
        g: usize,
    ) -> [Option<AlleleId>; 2] {
        let gene = &genome.genes[g];
        let GeneKind::Colour {
            dominant,
            recessive,
        } = &gene.kind
        else {
            return [None, None];
        };
        let id = f.id.get_ref();
        let mut pair_ids = [None, None];
        let field = Field::founder(id).push("colour").push(&gene.name);
        let Some((_, pair)) = f.colour.get_key_value(gene.name.as_str()) else {
            self.report(
                    f.id.span(),
                    field,
                    format!(
                        "founder '{id}' has no alleles for colour gene '{}'; add colour.{} = [\"{dominant}\", \"{recessive}\"] (paternal, maternal)",
                        gene.name, gene.name
                    ),
                );
            return [None, None];
        };
        let symbols = pair.get_ref();
        if symbols.len() != 2 {
            self.report(
                pair.span(),
                field,
                format!("give exactly two alleles, e.g. [\"{dominant}\", \"{recessive}\"]"),
            );
            return [None, None];
        }
        for (slot, symbol) in symbols.iter().enumerate() {
            if symbol != dominant && symbol != recessive {
                self.report(
                        pair.span(),
                        field.clone(),
                        format!("'{symbol}' is not an allele of '{}': use \"{dominant}\" or \"{recessive}\"", gene.name),
                    );
                continue;
            }
            let id = intern(
                table,
                Allele {
                    gene: g,
                    label: symbol.clone(),
                    kind: AlleleKind::Colour {
                        dominant: symbol == dominant,
                    },
                },
            );
            pair_ids[slot] = Some(id);
        }
        pair_ids
    }

    /// Reports `colour` keys that are not colour genes of the genome.
    fn colour_keys(&mut self, genome: &Genome, f: &schema::Founder) {
        let id = f.id.get_ref();
        for name in f.colour.keys() {
            match genome.gene(name.get_ref()) {
                Some(g) if matches!(genome.genes[g].kind, GeneKind::Colour { .. }) => {}
                Some(_) => self.report(
                    name.span(),
                    Field::founder(id).push("colour"),
                    format!("'{}' is not a colour gene", name.get_ref()),
                ),
                None => self.report(
                    name.span(),
                    Field::founder(id).push("colour"),
                    unknown_gene(genome, name.get_ref()),
                ),
            }
        }
    }

    /// Dominance and weight of a founder's own allele of each gene: as
    /// declared, or drawn from the seed.
    fn own_alleles(
        &mut self,
        genome: &Genome,
        f: &schema::Founder,
        seed: u64,
        weight_range: Option<[f64; 2]>,
    ) -> Vec<(bool, f64)> {
        let id = f.id.get_ref();
        let mut declared: BTreeMap<usize, bool> = BTreeMap::new();
        for (list, dominant, field) in [
            (&f.dominant, true, "dominant"),
            (&f.recessive, false, "recessive"),
        ] {
            for name in list {
                let field = Field::founder(id).push(field);
                if let Some(g) = self.shape_gene(genome, name, field.as_str())
                    && declared.insert(g, dominant).is_some_and(|d| d != dominant)
                {
                    self.report(
                        name.span(),
                        field,
                        format!(
                            "'{}' is listed as both dominant and recessive",
                            name.get_ref()
                        ),
                    );
                }
            }
        }
        let mut weights: BTreeMap<usize, f64> = BTreeMap::new();
        for (name, w) in &f.weights {
            let field = Field::founder(id).push("weights").push(name.get_ref());
            if let Some(g) = self.shape_gene(genome, name, field.as_str()) {
                let w = *w.get_ref();
                if w.is_finite() && w > 0.0 {
                    weights.insert(g, w);
                } else {
                    self.report(
                        f.weights
                            .get_key_value(name)
                            .map_or(name.span(), |(_, v)| v.span()),
                        field,
                        "a weight must be a positive number",
                    );
                }
            }
        }
        (0..genome.len())
            .map(|g| {
                let gene = &genome.genes[g].name;
                let dominant = declared
                    .get(&g)
                    .copied()
                    .unwrap_or_else(|| rng_for(seed, &["dominance", id, gene]).random::<bool>());
                let weight = weights
                    .get(&g)
                    .copied()
                    .unwrap_or_else(|| match weight_range {
                        Some([lo, hi]) if lo < hi => {
                            rng_for(seed, &["weight", id, gene]).random_range(lo..=hi)
                        }
                        Some([lo, _]) => lo,
                        None => 1.0,
                    });
                (dominant, weight)
            })
            .collect()
    }

    /// A carried allele is meant to be hidden; one that would be expressed
    /// contradicts the founder's own mesh, which is written as it is.
    pub(super) fn carrier_warnings(
        &self,
        genome: &Genome,
        alleles: &AlleleTable,
        dominance: &[DominanceMode],
        pedigree: &Pedigree,
    ) -> Vec<Problem> {
        let mut warnings = Vec::new();
        for person in &pedigree.persons {
            let PersonKind::Founder { genotype, .. } = &person.kind else {
                continue;
            };
            for g in genome.shape_genes() {
                let [own, carried] = genotype.pair(g);
                if own == carried {
                    continue;
                }
                let expression = crate::genetics::expression::express_shape(
                    alleles,
                    dominance[g],
                    [own, carried],
                );
                if expression.terms[1].1 > 0.0 {
                    let gene = &genome.genes[g].name;
                    let source = alleles.label(carried);
                    warnings.push(Problem::new(
                        Location::file(self.source.path),
                        Field::founder(&person.id).push("carries").push(gene),
                        format!(
                            "'{}' carries {source}'s {gene} allele, but it is not recessive to their own, so their phenotype would show it while their GLB is their own mesh; declare it recessive (`recessive = [\"{gene}\"]` on {source}) or drop the carrier",
                            person.id
                        ),
                    ));
                }
            }
        }
        warnings
    }
}

/// Interns an allele; when the table is full it returns a placeholder and
/// the caller reports the lineage as too large (see `MAX_ALLELES`).
fn intern(table: &mut AlleleTable, allele: Allele) -> AlleleId {
    table.intern(allele).unwrap_or(AlleleId::MAX)
}
