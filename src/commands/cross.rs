//! `kindred cross`: the children two individuals would have.

use std::collections::BTreeMap;
use std::io::Write;

use serde_json::json;

use crate::describe::{express, genotype_json, genotype_key, phenotype_json, shape_key};
use crate::error::{Error, Result};
use crate::genetics::Sex;
use crate::genetics::family::{Conception, child};
use crate::lineage::Lineage;
use crate::seed::rng_for;

/// The most children one `cross` may simulate.
pub const MAX_COUNT: u64 = 100_000_000;

/// What to cross.
#[derive(Clone, Debug)]
pub struct CrossOptions {
    /// Father's id.
    pub father: String,
    /// Mother's id.
    pub mother: String,
    /// Number of children.
    pub count: u64,
    /// One JSON object per child instead of the table.
    pub json: bool,
}

/// Simulates `count` children of two individuals from fresh meioses and
/// writes either frequency tables or one JSON line per child.
pub fn cross(lineage: &Lineage, options: &CrossOptions, out: &mut dyn Write) -> Result<()> {
    if options.count == 0 || options.count > MAX_COUNT {
        return Err(Error::Usage(format!(
            "--count must be between 1 and {MAX_COUNT}"
        )));
    }
    let family = lineage.breed();
    let find = |id: &str, role: &str, sex: Sex| -> Result<usize> {
        let p = lineage.person(id).ok_or_else(|| {
            Error::Usage(format!(
                "--{role} '{id}' is not an individual of {}",
                lineage.file.display()
            ))
        })?;
        if family.sexes[p] != sex {
            return Err(Error::Usage(format!(
                "--{role} '{id}' is {}; a {role} must be {sex}",
                family.sexes[p]
            )));
        }
        Ok(p)
    };
    let father = find(&options.father, "father", Sex::Male)?;
    let mother = find(&options.mother, "mother", Sex::Female)?;
    let genome = &lineage.genome;
    let mut rng = rng_for(lineage.seed, &["cross", &options.father, &options.mother]);
    let mut scratch = Conception::new(genome);
    let io = |e| Error::io("write", std::path::Path::new("<stdout>"), e);

    let mut sexes: BTreeMap<String, u64> = BTreeMap::new();
    let mut genotypes: Vec<BTreeMap<String, u64>> = vec![BTreeMap::new(); genome.len()];
    let mut shapes: Vec<BTreeMap<String, u64>> = vec![BTreeMap::new(); genome.len()];
    let mut colours: Vec<BTreeMap<(u32, String), u64>> = vec![BTreeMap::new(); genome.traits.len()];
    for _ in 0..options.count {
        let child = child(
            genome,
            &lineage.alleles,
            (&family.genotypes[father], &family.genotypes[mother]),
            &mut rng,
            None,
            &mut scratch,
        );
        let phenotype = express(lineage, &child);
        if options.json {
            let line = json!({
                "sex": phenotype.sex.as_str(),
                "genotype": genotype_json(lineage, &child),
                "phenotype": phenotype_json(lineage, &phenotype),
            });
            writeln!(out, "{line}").map_err(io)?;
            continue;
        }
        *sexes.entry(phenotype.sex.to_string()).or_default() += 1;
        for (g, counts) in genotypes.iter_mut().enumerate() {
            *counts.entry(genotype_key(lineage, g, &child)).or_default() += 1;
        }
        for (g, expression) in &phenotype.shapes {
            *shapes[*g]
                .entry(shape_key(lineage, expression))
                .or_default() += 1;
        }
        for (t, colour) in phenotype.colours.iter().enumerate() {
            *colours[t]
                .entry((colour.dominant_alleles, colour.hex()))
                .or_default() += 1;
        }
    }
    if options.json {
        return Ok(());
    }

    let n = options.count;
    let percent = |c: u64| 100.0 * c as f64 / n as f64;
    let mut text = String::new();
    use std::fmt::Write as _;
    let _ = writeln!(
        text,
        "{} x {}: {n} children from fresh meioses (seed {})",
        options.father, options.mother, lineage.seed
    );
    let _ = writeln!(text, "\nsex");
    for (sex, c) in &sexes {
        let _ = writeln!(text, "  {sex:<24} {c:>9} {:>6.2}%", percent(*c));
    }
    let _ = writeln!(text, "\ngenotypes");
    for (g, gene) in genome.genes.iter().enumerate() {
        let _ = writeln!(text, "  {}", gene.name);
        for (key, c) in &genotypes[g] {
            let _ = writeln!(text, "    {key:<22} {c:>9} {:>6.2}%", percent(*c));
        }
    }
    let _ = writeln!(text, "\nphenotypes");
    for (g, gene) in genome.genes.iter().enumerate() {
        if shapes[g].is_empty() {
            continue;
        }
        let _ = writeln!(text, "  {} (expressed)", gene.name);
        for (key, c) in &shapes[g] {
            let _ = writeln!(text, "    {key:<22} {c:>9} {:>6.2}%", percent(*c));
        }
    }
    for (t, colour) in genome.traits.iter().enumerate() {
        let _ = writeln!(text, "  {} (dominant alleles, colour)", colour.name);
        for ((k, hex), c) in &colours[t] {
            let _ = writeln!(
                text,
                "    {:<22} {c:>9} {:>6.2}%",
                format!("{k} {hex}"),
                percent(*c)
            );
        }
    }
    out.write_all(text.as_bytes()).map_err(io)
}
