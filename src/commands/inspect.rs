//! `kindred inspect`: one individual's genotype, where each allele came
//! from, what is expressed and what is carried hidden.

use std::fmt::Write as _;
use std::io::Write;

use crate::describe::{allele_path, blend_key, express, hidden, shape_key};
use crate::error::{Error, Result};
use crate::genetics::{GeneKind, Homolog};
use crate::lineage::Lineage;

/// Writes the report of individual `id`.
pub fn inspect(lineage: &Lineage, id: &str, out: &mut dyn Write) -> Result<()> {
    let person = lineage.person(id).ok_or_else(|| {
        Error::Usage(format!(
            "'{}' is not an individual of {}",
            crate::paths::shown(id),
            lineage.file.display()
        ))
    })?;
    let family = lineage.breed();
    let genotype = &family.genotypes[person];
    let phenotype = express(lineage, genotype);
    let pedigree = &lineage.pedigree;
    let genome = &lineage.genome;
    let alleles = &lineage.alleles;

    let mut text = String::new();
    let origin = match pedigree.parents_of(person) {
        Some((f, m)) => format!(
            "child of {} and {}",
            pedigree.persons[f].id, pedigree.persons[m].id
        ),
        None => "founder".to_string(),
    };
    let _ = writeln!(
        text,
        "{id}: {}, generation {}, {origin}",
        family.sexes[person], pedigree.generation[person]
    );
    let _ = writeln!(
        text,
        "\n{:<20} {:<34} {:<34} expressed",
        "gene", "paternal allele", "maternal allele"
    );
    let mut shapes = phenotype.shapes.iter();
    let mut next_shape = shapes.next();
    // The mutants carried: gene, allele, the person it arose in.
    let mut mutants = Vec::new();
    for (g, gene) in genome.genes.iter().enumerate() {
        let mut side = |slot: Homolog| {
            let allele = genotype.allele(g, slot);
            let label = alleles.label(allele).to_string();
            let chain = allele_path(lineage, &family.genotypes, person, g, slot);
            let holder = chain.last().copied().unwrap_or(person);
            let mut s = label.clone();
            if !chain.is_empty() {
                let names: Vec<&str> = chain
                    .iter()
                    .map(|&p| pedigree.persons[p].id.as_str())
                    .collect();
                let _ = write!(s, " via {}", names.join(" < "));
            }
            if alleles.blend(allele).is_some() {
                mutants.push((g, allele, holder));
            } else if gene.kind == GeneKind::Shape && pedigree.persons[holder].id != label {
                s.push_str(" (carried)");
            }
            s
        };
        let expressed = match &gene.kind {
            GeneKind::Shape => match next_shape {
                Some((sg, expression)) if *sg == g => {
                    next_shape = shapes.next();
                    shape_key(lineage, expression)
                }
                _ => String::new(),
            },
            GeneKind::Colour { .. } => {
                let [p, m] = genotype.pair(g);
                let dominant =
                    u32::from(alleles.is_dominant(p)) + u32::from(alleles.is_dominant(m));
                format!("{dominant} dominant")
            }
            GeneKind::Sex => family.sexes[person].to_string(),
        };
        let (paternal, maternal) = (side(Homolog::Paternal), side(Homolog::Maternal));
        let _ = writeln!(
            text,
            "{:<20} {paternal:<34} {maternal:<34} {expressed}",
            gene.name,
        );
    }
    let _ = writeln!(text, "\ntraits");
    for (t, colour) in genome.traits.iter().zip(&phenotype.colours) {
        let _ = writeln!(
            text,
            "  {:<18} {} dominant alleles -> {}",
            t.name,
            colour.dominant_alleles,
            colour.hex()
        );
    }
    let hidden: Vec<String> = hidden(lineage, genotype, &phenotype)
        .into_iter()
        .map(|(g, a)| format!("{}: {} (recessive)", genome.genes[g].name, alleles.label(a)))
        .collect();
    if !mutants.is_empty() {
        let _ = writeln!(text, "\nmutant alleles");
    }
    for (g, a, arose) in mutants {
        let blend = alleles.blend(a).map(|b| blend_key(lineage, b));
        let _ = writeln!(
            text,
            "  {}: {} = {} (arose in {})",
            genome.genes[g].name,
            alleles.label(a),
            blend.unwrap_or_default(),
            pedigree.persons[arose].id
        );
    }
    let _ = writeln!(text, "\ncarries hidden");
    if hidden.is_empty() {
        let _ = writeln!(text, "  nothing");
    }
    for h in &hidden {
        let _ = writeln!(text, "  {h}");
    }
    out.write_all(text.as_bytes())
        .map_err(|e| Error::io("write", std::path::Path::new("<stdout>"), e))
}
