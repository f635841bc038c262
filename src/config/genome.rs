//! Validating a genome TOML into a [`Genome`].

use std::collections::BTreeMap;
use std::path::Path;

use toml::Spanned;

use super::field::Field;
use super::{Source, closest, schema};
use crate::error::Problem;
use crate::genetics::genome::MAX_GENES_PER_CHROMOSOME;
use crate::genetics::{Chromosome, ColourRule, ColourTrait, Gene, GeneKind, Genome};

/// The paper's genome, shipped in `config/genome.toml` and built in.
pub const DEFAULT_GENOME: &str = include_str!("../../config/genome.toml");

/// The most genes a genome may hold.
pub const MAX_GENES: usize = 4096;
/// The longest chromosome map, in centimorgans.
pub const MAX_LENGTH_CM: f64 = 1000.0;
/// Default map length of a chromosome without positions.
const DEFAULT_LENGTH_CM: f64 = 100.0;

/// Parses and validates a genome; `path` names it in problems.
pub fn parse_genome(path: &Path, text: &str) -> Result<Genome, Vec<Problem>> {
    let source = Source::new(path, text);
    let file: schema::GenomeFile = source.parse().map_err(|p| vec![p])?;
    let mut problems = Vec::new();
    let report = |problems: &mut Vec<Problem>, span, field: Field, msg: String| {
        problems.push(source.problem(span, field, msg));
    };

    if file.gene.len() > MAX_GENES {
        report(
            &mut problems,
            0..0,
            Field::new("gene"),
            format!("a genome may hold at most {MAX_GENES} genes"),
        );
        return Err(problems);
    }
    let mut genes: Vec<Gene> = Vec::new();
    let mut chromosomes: Vec<Chromosome> = Vec::new();
    let mut placed: BTreeMap<String, String> = BTreeMap::new();
    for (c, chromosome) in file.chromosome.iter().enumerate() {
        let spec = chromosome.get_ref();
        let field = Field::new("chromosome").index(c);
        if spec.genes.is_empty() {
            report(
                &mut problems,
                chromosome.span(),
                field.clone(),
                "a chromosome needs at least one gene".into(),
            );
        }
        if spec.genes.len() > MAX_GENES_PER_CHROMOSOME {
            report(
                &mut problems,
                chromosome.span(),
                field.clone(),
                format!("a chromosome may hold at most {MAX_GENES_PER_CHROMOSOME} genes; split it"),
            );
            // Past a limit nothing else is checked (its genes would all
            // look unplaced).
            return Err(problems);
        }
        let positions = match &spec.positions_cm {
            Some(p) => {
                let p_ok = p.get_ref().len() == spec.genes.len()
                    && p.get_ref().iter().all(|x| x.is_finite() && *x >= 0.0)
                    && p.get_ref().windows(2).all(|w| w[0] <= w[1]);
                if !p_ok {
                    report(
                        &mut problems,
                        p.span(),
                        field.clone().push("positions_cm"),
                        "give one non-negative, non-decreasing position per gene".into(),
                    );
                }
                p.get_ref().clone()
            }
            None => {
                let step = DEFAULT_LENGTH_CM / spec.genes.len().max(1) as f64;
                (0..spec.genes.len())
                    .map(|i| (i as f64 + 0.5) * step)
                    .collect()
            }
        };
        let last = positions.last().copied().unwrap_or(0.0);
        let length = match &spec.length_cm {
            Some(l) => {
                let l_ok = l.get_ref().is_finite()
                    && *l.get_ref() >= last
                    && *l.get_ref() <= MAX_LENGTH_CM;
                if !l_ok {
                    report(
                        &mut problems,
                        l.span(),
                        field.clone().push("length_cm"),
                        format!(
                            "must be at least the last position ({last}) and at most {MAX_LENGTH_CM}"
                        ),
                    );
                }
                *l.get_ref()
            }
            None => last.clamp(DEFAULT_LENGTH_CM, MAX_LENGTH_CM),
        };
        let start = genes.len();
        for (i, name) in spec.genes.iter().enumerate() {
            let n = name.get_ref();
            let Some((_, def)) = file.gene.get_key_value(n.as_str()) else {
                let names: Vec<&str> = file.gene.keys().map(|k| k.get_ref().as_str()).collect();
                let hint = closest(n, &names)
                    .map(|b| format!(" (did you mean '{b}'?)"))
                    .unwrap_or_default();
                report(
                    &mut problems,
                    name.span(),
                    field.clone().push("genes"),
                    format!(
                        "'{n}' is not declared in [gene]{hint}; add `{n} = {{ kind = \"shape\" }}` or fix the name"
                    ),
                );
                continue;
            };
            if let Some(other) = placed.get(n) {
                report(
                    &mut problems,
                    name.span(),
                    field.clone().push("genes"),
                    format!(
                        "gene '{n}' is already on chromosome '{other}'; a gene sits on exactly one chromosome"
                    ),
                );
                continue;
            }
            placed.insert(n.clone(), spec.name.get_ref().clone());
            let kind = match gene_kind(def, n) {
                Ok(k) => k,
                Err(msg) => {
                    report(&mut problems, def.span(), Field::new("gene").push(n), msg);
                    continue;
                }
            };
            genes.push(Gene {
                name: n.clone(),
                kind,
                chromosome: chromosomes.len(),
                position: positions.get(i).copied().unwrap_or(0.0) / 100.0,
            });
        }
        chromosomes.push(Chromosome {
            name: spec.name.get_ref().clone(),
            genes: start..genes.len(),
            length: length / 100.0,
        });
    }
    if file.chromosome.is_empty() {
        report(
            &mut problems,
            0..0,
            Field::new("chromosome"),
            "the genome has no [[chromosome]]".into(),
        );
    }
    for name in file.gene.keys() {
        if !placed.contains_key(name.get_ref()) {
            report(
                &mut problems,
                name.span(),
                Field::new("gene").push(name.get_ref()),
                format!(
                    "gene '{}' is on no chromosome; add it to a [[chromosome]] genes list",
                    name.get_ref()
                ),
            );
        }
    }
    let sex_genes: Vec<usize> = genes
        .iter()
        .enumerate()
        .filter(|(_, g)| g.kind == GeneKind::Sex)
        .map(|(i, _)| i)
        .collect();
    if sex_genes.len() != 1 && problems.is_empty() {
        report(
            &mut problems,
            0..0,
            Field::new("gene"),
            format!(
                "the genome needs exactly one gene of kind \"sex\", found {}",
                sex_genes.len()
            ),
        );
    }

    let mut traits = Vec::new();
    let mut in_trait: BTreeMap<usize, String> = BTreeMap::new();
    for (name, def) in &file.traits {
        let d = def.get_ref();
        let field = Field::new("trait").push(name.get_ref());
        let mut members = Vec::new();
        for gene in &d.genes {
            match genes.iter().position(|g| &g.name == gene.get_ref()) {
                Some(g) if matches!(genes[g].kind, GeneKind::Colour { .. }) => {
                    if let Some(other) = in_trait.insert(g, name.get_ref().clone()) {
                        report(
                            &mut problems,
                            gene.span(),
                            field.clone().push("genes"),
                            format!(
                                "gene '{}' already belongs to trait '{other}'",
                                gene.get_ref()
                            ),
                        );
                    }
                    members.push(g);
                }
                Some(_) => report(
                    &mut problems,
                    gene.span(),
                    field.clone().push("genes"),
                    format!("'{}' is not a colour gene", gene.get_ref()),
                ),
                None => report(
                    &mut problems,
                    gene.span(),
                    field.clone().push("genes"),
                    format!("'{}' is not a gene of the genome", gene.get_ref()),
                ),
            }
        }
        let rule = match d.rule.unwrap_or(schema::Rule::Additive) {
            schema::Rule::Additive => ColourRule::Additive,
            schema::Rule::AnyDominant => ColourRule::AnyDominant,
        };
        let palette = palette(
            &source,
            &d.palette,
            rule,
            members.len(),
            field.clone().push("palette").as_str(),
            &mut problems,
        );
        traits.push(ColourTrait {
            name: name.get_ref().clone(),
            genes: members,
            rule,
            palette: palette.unwrap_or_default(),
            materials: d
                .materials
                .clone()
                .unwrap_or_else(|| vec![name.get_ref().clone()]),
        });
    }

    if !problems.is_empty() {
        return Err(problems);
    }
    Ok(Genome {
        genes,
        chromosomes,
        crossover: file.crossover.unwrap_or(schema::Crossover::Uniform).into(),
        traits,
        sex_gene: sex_genes[0],
    })
}

fn gene_kind(def: &Spanned<schema::GeneDef>, name: &str) -> Result<GeneKind, String> {
    let d = def.get_ref();
    match d.kind {
        schema::Kind::Colour => {
            let dominant = d.dominant.clone().unwrap_or_else(|| "A".into());
            let recessive = d.recessive.clone().unwrap_or_else(|| "a".into());
            if dominant.is_empty() || dominant == recessive {
                return Err(format!(
                    "colour gene '{name}' needs two different, non-empty symbols"
                ));
            }
            Ok(GeneKind::Colour {
                dominant,
                recessive,
            })
        }
        kind if d.dominant.is_some() || d.recessive.is_some() => Err(format!(
            "`dominant`/`recessive` symbols only apply to colour genes, not {kind:?} genes"
        )),
        schema::Kind::Shape => Ok(GeneKind::Shape),
        schema::Kind::Sex => Ok(GeneKind::Sex),
    }
}

/// Validates a palette's length and colours; `None` (and a problem) when wrong.
pub(crate) fn palette(
    source: &Source<'_>,
    palette: &Spanned<Vec<Spanned<String>>>,
    rule: ColourRule,
    genes: usize,
    field: &str,
    problems: &mut Vec<Problem>,
) -> Option<Vec<[u8; 3]>> {
    let want = ColourTrait::palette_len(rule, genes);
    let colours = palette.get_ref();
    if colours.len() != want {
        let why = match rule {
            ColourRule::Additive => format!(
                "one colour per count of dominant alleles, 0..={} over {genes} genes",
                2 * genes
            ),
            ColourRule::AnyDominant => "[recessive colour, dominant colour]".into(),
        };
        problems.push(source.problem(
            palette.span(),
            field,
            format!(
                "the palette has {} colours but needs {want} ({why})",
                colours.len()
            ),
        ));
        return None;
    }
    let mut out = Vec::new();
    for c in colours {
        match parse_hex(c.get_ref()) {
            Some(rgb) => out.push(rgb),
            None => {
                problems.push(source.problem(
                    c.span(),
                    field,
                    format!("'{}' is not a colour; write it as \"#rrggbb\"", c.get_ref()),
                ));
                return None;
            }
        }
    }
    Some(out)
}

fn parse_hex(s: &str) -> Option<[u8; 3]> {
    let hex = s.strip_prefix('#')?;
    if hex.len() != 6 || !hex.is_ascii() {
        return None;
    }
    let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).ok();
    Some([byte(0)?, byte(2)?, byte(4)?])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_genome_is_the_papers() {
        let g =
            parse_genome(Path::new("default"), DEFAULT_GENOME).expect("default genome is valid");
        assert_eq!(g.len(), 23);
        let sizes: Vec<usize> = g.chromosomes.iter().map(|c| c.genes.len()).collect();
        assert_eq!(sizes, [4, 4, 4, 4, 4, 3]);
        assert_eq!(g.shape_genes().count(), 18);
        let colour = g
            .genes
            .iter()
            .filter(|x| matches!(x.kind, GeneKind::Colour { .. }))
            .count();
        assert_eq!(colour, 4);
        assert_eq!(g.genes[g.sex_gene].name, "sex");
        assert_eq!(g.traits.len(), 2);
        assert!(g.traits.iter().all(|t| t.palette.len() == 5));
    }

    #[test]
    fn hex_colours() {
        assert_eq!(parse_hex("#ff0080"), Some([255, 0, 128]));
        assert_eq!(parse_hex("ff0080"), None);
        assert_eq!(parse_hex("#ff00"), None);
        assert_eq!(parse_hex("#gg0000"), None);
    }
}
