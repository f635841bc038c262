//! How genotypes and phenotypes are named in every output.
//!
//! The manifest, `kindred cross --json` and `kindred inspect` all describe
//! individuals the same way: shape alleles by the founder they come from,
//! colour alleles by their symbols, sex alleles `X`/`Y`; a shape gene's
//! phenotype as the weight of each expressed allele, a colour trait's as its
//! count of dominant alleles and its colour. This module is that one place.

use serde_json::{Map, Value, json};

use crate::genetics::expression::{ColourPhenotype, Phenotype, ShapeExpression, phenotype};
use crate::genetics::{AlleleId, Blend, GeneKind, Genotype, Homolog};
use crate::lineage::Lineage;

/// `{gene: [paternal, maternal]}`.
pub fn genotype_json(lineage: &Lineage, genotype: &Genotype) -> Map<String, Value> {
    lineage
        .genome
        .genes
        .iter()
        .enumerate()
        .map(|(g, gene)| {
            let [p, m] = genotype.pair(g);
            (
                gene.name.clone(),
                json!([lineage.alleles.label(p), lineage.alleles.label(m)]),
            )
        })
        .collect()
}

/// Expresses a genotype with the lineage's dominance modes.
pub fn express(lineage: &Lineage, genotype: &Genotype) -> Phenotype {
    phenotype(
        &lineage.genome,
        &lineage.alleles,
        &lineage.dominance,
        genotype,
    )
}

/// `{shape gene: {allele: weight}, trait: {dominant_alleles, color}}`.
pub fn phenotype_json(lineage: &Lineage, phenotype: &Phenotype) -> Map<String, Value> {
    let mut out = Map::new();
    for (g, expression) in &phenotype.shapes {
        out.insert(
            lineage.genome.genes[*g].name.clone(),
            shape_json(lineage, expression),
        );
    }
    for (t, colour) in lineage.genome.traits.iter().zip(&phenotype.colours) {
        out.insert(t.name.clone(), colour_json(colour));
    }
    out
}

/// A shape gene's phenotype: `{allele: weight}` of its expressed alleles.
pub fn shape_json(lineage: &Lineage, expression: &ShapeExpression) -> Value {
    expression
        .by_allele()
        .into_iter()
        .filter(|&(_, w)| w > 0.0)
        .map(|(a, w)| (lineage.alleles.label(a).to_string(), json!(round(w))))
        .collect::<Map<String, Value>>()
        .into()
}

/// A colour trait's phenotype: `{dominant_alleles, color}`.
pub fn colour_json(colour: &ColourPhenotype) -> Value {
    json!({"dominant_alleles": colour.dominant_alleles, "color": colour.hex()})
}

/// What a genotype carries hidden, gene by gene in genome order: a shape
/// allele its phenotype gives no weight (a recessive one beside a dominant
/// one), a recessive colour allele beside a dominant one. `kindred inspect`,
/// the manifest's `"hidden"` and the pedigree chart's carriers all come
/// from here.
pub fn hidden(
    lineage: &Lineage,
    genotype: &Genotype,
    phenotype: &Phenotype,
) -> Vec<(usize, AlleleId)> {
    let alleles = &lineage.alleles;
    let mut out = Vec::new();
    let mut shapes = phenotype.shapes.iter().peekable();
    for (g, gene) in lineage.genome.genes.iter().enumerate() {
        match &gene.kind {
            GeneKind::Shape => {
                if let Some((_, expression)) = shapes.next_if(|(sg, _)| *sg == g) {
                    out.extend(expression.hidden().into_iter().map(|a| (g, a)));
                }
            }
            GeneKind::Colour { .. } => {
                let [p, m] = genotype.pair(g);
                if alleles.is_dominant(p) != alleles.is_dominant(m) {
                    out.push((g, if alleles.is_dominant(p) { m } else { p }));
                }
            }
            GeneKind::Sex => {}
        }
    }
    out
}

/// [`hidden`] as the manifest's `{gene: [allele, ...]}` (genes carrying
/// nothing hidden are left out).
pub fn hidden_json(
    lineage: &Lineage,
    genotype: &Genotype,
    phenotype: &Phenotype,
) -> Map<String, Value> {
    let mut out = Map::new();
    for (g, a) in hidden(lineage, genotype, phenotype) {
        let entry = out
            .entry(lineage.genome.genes[g].name.clone())
            .or_insert_with(|| Value::Array(Vec::new()));
        if let Value::Array(v) = entry {
            v.push(json!(lineage.alleles.label(a)));
        }
    }
    out
}

/// Which of its parent's two homologs each allele was copied from:
/// `{gene: "PM"}` (paternal allele from the father's paternal homolog,
/// maternal from the mother's maternal), the step [`allele_path`] walks;
/// empty for a founder. The web viewer walks it to show origins.
pub fn origin_json(lineage: &Lineage, genotype: &Genotype, founder: bool) -> Map<String, Value> {
    if founder {
        return Map::new();
    }
    let letter = |h: Homolog| if h == Homolog::Paternal { 'P' } else { 'M' };
    lineage
        .genome
        .genes
        .iter()
        .enumerate()
        .map(|(g, gene)| {
            let s: String = [Homolog::Paternal, Homolog::Maternal]
                .into_iter()
                .map(|slot| letter(genotype.origin(&lineage.genome, g, slot)))
                .collect();
            (gene.name.clone(), json!(s))
        })
        .collect()
}

/// Rounds a weight to 6 decimals so that outputs are stable and readable.
fn round(w: f64) -> f64 {
    (w * 1e6).round() / 1e6
}

/// An unordered genotype key for tables: `Aa`, `XY`, `ama/kofi`.
pub fn genotype_key(lineage: &Lineage, gene: usize, genotype: &Genotype) -> String {
    pair_key(lineage, gene, genotype.pair(gene))
}

/// [`genotype_key`] of a `[paternal, maternal]` pair.
pub fn pair_key(lineage: &Lineage, gene: usize, [p, m]: [AlleleId; 2]) -> String {
    let (a, b) = (lineage.alleles.label(p), lineage.alleles.label(m));
    match &lineage.genome.genes[gene].kind {
        GeneKind::Colour { .. } => {
            // Dominant first, as geneticists write it.
            let (a, b) = if lineage.alleles.is_dominant(m) && !lineage.alleles.is_dominant(p) {
                (b, a)
            } else {
                (a, b)
            };
            format!("{a}{b}")
        }
        GeneKind::Sex => {
            let (a, b) = if a == "Y" { (b, a) } else { (a, b) };
            format!("{a}{b}")
        }
        GeneKind::Shape => {
            let (a, b) = if a <= b { (a, b) } else { (b, a) };
            format!("{a}/{b}")
        }
    }
}

/// A shape gene's expression for tables: `ama`, `ama+kofi`, `ama 0.67 + kofi 0.33`.
pub fn shape_key(lineage: &Lineage, expression: &ShapeExpression) -> String {
    let mut terms: Vec<(String, f64)> = expression
        .by_allele()
        .into_iter()
        .filter(|&(_, w)| w > 0.0)
        .map(|(a, w)| (lineage.alleles.label(a).to_string(), w))
        .collect();
    terms.sort_by(|a, b| a.0.cmp(&b.0));
    match terms.as_slice() {
        [(a, _)] => a.clone(),
        [(a, wa), (b, wb)] if (wa - wb).abs() < 1e-9 => format!("{a}+{b}"),
        _ => terms
            .iter()
            .map(|(a, w)| format!("{a} {w:.2}"))
            .collect::<Vec<_>>()
            .join(" + "),
    }
}

/// Where an allele came from: the chain of ancestors it was copied through,
/// from the person's parent up to the founder that holds it, or to the
/// person it arose in by mutation (whose parent holds another allele).
pub fn allele_path(
    lineage: &Lineage,
    genotypes: &[Genotype],
    person: usize,
    gene: usize,
    side: Homolog,
) -> Vec<usize> {
    let mut chain = Vec::new();
    let mut at = person;
    let mut slot = side;
    let allele = genotypes[person].allele(gene, side);
    while let Some((father, mother)) = lineage.pedigree.parents_of(at) {
        let from = genotypes[at].origin(&lineage.genome, gene, slot);
        let parent = if slot == Homolog::Paternal {
            father
        } else {
            mother
        };
        if genotypes[parent].allele(gene, from) != allele {
            break;
        }
        at = parent;
        chain.push(at);
        slot = from;
    }
    chain
}

/// A mutant's parents and, when they are not founders' alleles, the
/// founders it mixes: `amara 0.62 + kwame 0.38`, or
/// `north-g03-000001~m 0.50 + mei 0.50 = amara 0.31 + kwame 0.19 + mei 0.50`.
pub fn blend_key(lineage: &Lineage, blend: &Blend) -> String {
    let alleles = &lineage.alleles;
    let [a, b] = blend.parents;
    let mut s = format!(
        "{} {:.2} + {} {:.2}",
        alleles.label(a),
        blend.share,
        alleles.label(b),
        1.0 - blend.share
    );
    if alleles.blend(a).is_some() || alleles.blend(b).is_some() {
        let founders: Vec<String> = blend
            .sources
            .iter()
            .map(|&(f, c)| format!("{} {c:.2}", lineage.pedigree.persons[f].id))
            .collect();
        s.push_str(" = ");
        s.push_str(&founders.join(" + "));
    }
    s
}
