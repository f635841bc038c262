//! `kindred cross`: the children two individuals would have.
//!
//! Each child comes from a fresh meiosis of each parent, exactly as a lineage
//! breeds its children ([`Conception`]). Children are simulated in chunks of
//! [`CHUNK`], each with its own named stream (`["cross", father, mother,
//! chunk]`), in parallel; chunks are counted or written in order, so the
//! output depends on the seed and ids, never on the number of threads.
//!
//! A child is only its two gametes' masks, so at each gene it is one of four
//! *combinations* (which homolog of the father, which of the mother). Every
//! name in the outputs is a function of that combination (genotype, shape
//! expression, the sex) or of a sum over a trait's genes (colours): tables
//! count combinations, and JSON lines are pasted from fragments rendered once
//! through `serde_json`, so they are byte for byte what `serde_json` would
//! write for each child.

use std::collections::BTreeMap;
use std::io::{ErrorKind, Write};
use std::sync::mpsc;

use rayon::prelude::*;
use serde_json::Value;

use crate::describe::{colour_json, pair_key, shape_json, shape_key};
use crate::error::{Error, Result};
use crate::genetics::expression::{colour_of, express_shape};
use crate::genetics::family::Conception;
use crate::genetics::{AlleleId, GeneKind, Genotype, Homolog, Sex};
use crate::lineage::Lineage;
use crate::seed::rng_for;

/// The most children one `cross` may simulate.
pub const MAX_COUNT: u64 = 100_000_000;

/// Children per chunk (and per named stream).
pub const CHUNK: u64 = 1024;

/// Chunks simulated in parallel per batch of JSON lines (~1 KB a line on the
/// default genome: 32 chunks are ~32 MB; two batches are alive at a time).
const BATCH_CHUNKS: u64 = 32;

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
/// writes either frequency tables or one JSON line per child. A closed
/// output (`| head`) ends it quietly.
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
    let father = &family.genotypes[find(&options.father, "father", Sex::Male)?];
    let mother = &family.genotypes[find(&options.mother, "mother", Sex::Female)?];
    let sim = Simulation::new(lineage, options, (father, mother));
    let written = if options.json {
        sim.write_json(out)
    } else {
        let table = sim.table(lineage, options);
        out.write_all(table.as_bytes())
    };
    match written.and_then(|()| out.flush()) {
        Err(e) if e.kind() == ErrorKind::BrokenPipe => Ok(()),
        other => other.map_err(|e| Error::io("write", std::path::Path::new("<stdout>"), e)),
    }
}

/// At gene `g`, combination `2 * f + m`: the father's homolog `f` and the
/// mother's homolog `m` (0 paternal, 1 maternal).
type Combination = usize;

fn homolog(bit: usize) -> Homolog {
    if bit == 1 {
        Homolog::Maternal
    } else {
        Homolog::Paternal
    }
}

/// Everything a chunk needs, computed once.
struct Simulation<'a> {
    lineage: &'a Lineage,
    parents: (&'a Genotype, &'a Genotype),
    seed: u64,
    names: [&'a str; 2],
    count: u64,
    /// Per gene and combination, dominant alleles (colour genes).
    dominant: Vec<[u32; 4]>,
    /// JSON fragments (see [`Fragments`]), rendered only for `--json`.
    json: Option<Fragments>,
}

/// A JSON line is `head[sex] {genotype} middle {phenotype} "}}\n"`, each map
/// a comma-separated list of `"key":value` fragments.
struct Fragments {
    /// `{"sex":"female","genotype":{` and the male one.
    head: [String; 2],
    /// Per gene and combination, `"gene":["p","m"]`.
    genotype: Vec<[String; 4]>,
    /// The phenotype's keys in `serde_json`'s order (a later key equal to an
    /// earlier one replaces its value in place, as in a `Map`).
    phenotype: Vec<Slot>,
}

enum Slot {
    /// `"gene":{...}` per combination.
    Shape(usize, [String; 4]),
    /// `"trait":{...}` per count of dominant alleles.
    Colour(usize, Vec<String>),
}

impl<'a> Simulation<'a> {
    fn new(
        lineage: &'a Lineage,
        options: &'a CrossOptions,
        parents: (&'a Genotype, &'a Genotype),
    ) -> Self {
        let genome = &lineage.genome;
        let alleles = &lineage.alleles;
        let dominant = (0..genome.len())
            .map(|g| {
                Self::pairs(parents, g)
                    .map(|p| p.map(|a| u32::from(alleles.is_dominant(a))).iter().sum())
            })
            .collect();
        let mut sim = Simulation {
            lineage,
            parents,
            seed: lineage.seed,
            names: [&options.father, &options.mother],
            count: options.count,
            dominant,
            json: None,
        };
        if options.json {
            sim.json = Some(sim.fragments());
        }
        sim
    }

    /// The `[paternal, maternal]` alleles of each combination at gene `g`.
    fn pairs((father, mother): (&Genotype, &Genotype), g: usize) -> [[AlleleId; 2]; 4] {
        std::array::from_fn(|c| {
            [
                father.allele(g, homolog(c >> 1)),
                mother.allele(g, homolog(c & 1)),
            ]
        })
    }

    fn fragments(&self) -> Fragments {
        let lineage = self.lineage;
        let genome = &lineage.genome;
        let entry =
            |key: &str, value: &Value| format!("{}:{value}", Value::String(key.to_string()));
        let head = [Sex::Female, Sex::Male]
            .map(|sex| format!("{{\"sex\":{},\"genotype\":{{", Value::from(sex.as_str())));
        let genotype = genome
            .genes
            .iter()
            .enumerate()
            .map(|(g, gene)| {
                Self::pairs(self.parents, g).map(|[p, m]| {
                    let labels = [lineage.alleles.label(p), lineage.alleles.label(m)];
                    entry(&gene.name, &Value::from(labels.to_vec()))
                })
            })
            .collect();
        let mut phenotype: Vec<(&str, Slot)> = Vec::new();
        let mut insert =
            |key: &'a str, slot: Slot| match phenotype.iter_mut().find(|(k, _)| *k == key) {
                Some(existing) => existing.1 = slot,
                None => phenotype.push((key, slot)),
            };
        for (g, gene) in genome.genes.iter().enumerate() {
            if gene.kind != GeneKind::Shape {
                continue;
            }
            let values = Self::pairs(self.parents, g).map(|pair| {
                let expression = express_shape(&lineage.alleles, lineage.dominance[g], pair);
                entry(&gene.name, &shape_json(lineage, &expression))
            });
            insert(&gene.name, Slot::Shape(g, values));
        }
        for (t, colour) in genome.traits.iter().enumerate() {
            let values = (0..=2 * colour.genes.len() as u32)
                .map(|k| entry(&colour.name, &colour_json(&colour_of(colour, k))))
                .collect();
            insert(&colour.name, Slot::Colour(t, values));
        }
        Fragments {
            head,
            genotype,
            phenotype: phenotype.into_iter().map(|(_, slot)| slot).collect(),
        }
    }

    fn chunks(&self) -> u64 {
        self.count.div_ceil(CHUNK)
    }

    /// Simulates chunk `k`, calling `each` with every child's combinations.
    fn chunk(&self, k: u64, mut each: impl FnMut(&[Combination])) {
        let genome = &self.lineage.genome;
        let [father, mother] = self.names;
        let mut rng = rng_for(self.seed, &["cross", father, mother, &k.to_string()]);
        let mut conception = Conception::new(genome);
        let mut combos = vec![0; genome.len()];
        let children = CHUNK.min(self.count - k * CHUNK);
        for _ in 0..children {
            conception.conceive(genome, &self.lineage.alleles, self.parents, &mut rng, None);
            for ((chromosome, s), o) in genome
                .chromosomes
                .iter()
                .zip(conception.sperm())
                .zip(conception.ovum())
            {
                let genes = chromosome.genes.clone();
                for (bit, c) in combos[genes].iter_mut().enumerate() {
                    *c = ((s >> bit & 1) << 1 | (o >> bit & 1)) as usize;
                }
            }
            each(&combos);
        }
    }

    /// Dominant alleles of each trait for a child.
    fn dominant_alleles(&self, combos: &[Combination], t: usize) -> usize {
        self.lineage.genome.traits[t]
            .genes
            .iter()
            .map(|&g| self.dominant[g][combos[g]] as usize)
            .sum()
    }

    fn write_json(&self, out: &mut dyn Write) -> std::io::Result<()> {
        let fragments = self.json.as_ref().expect("fragments rendered for --json");
        let sex_gene = self.lineage.genome.sex_gene;
        let is_male = Self::pairs(self.parents, sex_gene)
            .map(|pair| pair.iter().any(|&a| self.lineage.alleles.is_y(a)));
        // Chunk `k`'s lines, appended to a buffer recycled from batch to
        // batch (fresh megabyte buffers cost more in page faults than the
        // lines themselves).
        let render = |k: u64, buf: &mut Vec<u8>| {
            buf.clear();
            self.chunk(k, |combos| {
                buf.extend_from_slice(
                    fragments.head[usize::from(is_male[combos[sex_gene]])].as_bytes(),
                );
                for (g, values) in fragments.genotype.iter().enumerate() {
                    if g > 0 {
                        buf.push(b',');
                    }
                    buf.extend_from_slice(values[combos[g]].as_bytes());
                }
                buf.extend_from_slice(b"},\"phenotype\":{");
                for (i, slot) in fragments.phenotype.iter().enumerate() {
                    if i > 0 {
                        buf.push(b',');
                    }
                    let value = match slot {
                        Slot::Shape(g, values) => &values[combos[*g]],
                        Slot::Colour(t, values) => &values[self.dominant_alleles(combos, *t)],
                    };
                    buf.extend_from_slice(value.as_bytes());
                }
                buf.extend_from_slice(b"}}\n");
            });
        };
        // Batches are simulated on rayon's threads while this one writes the
        // previous batch; a failed write (a closed pipe) drops the channels,
        // which stops the producer.
        let (send, receive) = mpsc::sync_channel::<Vec<Vec<u8>>>(1);
        let (recycle, recycled) = mpsc::channel::<Vec<Vec<u8>>>();
        let chunks = self.chunks();
        std::thread::scope(|scope| {
            scope.spawn(move || {
                for start in (0..chunks).step_by(BATCH_CHUNKS as usize) {
                    let end = (start + BATCH_CHUNKS).min(chunks);
                    let mut batch = recycled.try_recv().unwrap_or_default();
                    batch.resize_with((end - start) as usize, Vec::new);
                    batch
                        .par_iter_mut()
                        .enumerate()
                        .for_each(|(i, buf)| render(start + i as u64, buf));
                    if send.send(batch).is_err() {
                        return;
                    }
                }
            });
            for batch in receive {
                for buf in &batch {
                    out.write_all(buf)?;
                }
                // The producer may be done: then the batch is just dropped.
                let _ = recycle.send(batch);
            }
            Ok(())
        })
    }

    /// The frequency tables, as text.
    fn table(&self, lineage: &Lineage, options: &CrossOptions) -> String {
        self.tables(lineage).render(lineage, options)
    }

    /// The frequency tables.
    fn tables(&self, lineage: &Lineage) -> Tables {
        let genome = &lineage.genome;
        let traits = &genome.traits;
        // counts[4 g + combination], then per trait per dominant count.
        let blank = || {
            let colours: Vec<Vec<u64>> = traits
                .iter()
                .map(|t| vec![0; 2 * t.genes.len() + 1])
                .collect();
            (vec![0u64; 4 * genome.len()], colours)
        };
        let (genes, colours) = (0..self.chunks())
            .into_par_iter()
            .map(|k| {
                let (mut genes, mut colours) = blank();
                self.chunk(k, |combos| {
                    for (g, &c) in combos.iter().enumerate() {
                        genes[4 * g + c] += 1;
                    }
                    for (t, counts) in colours.iter_mut().enumerate() {
                        counts[self.dominant_alleles(combos, t)] += 1;
                    }
                });
                (genes, colours)
            })
            .reduce(blank, |(mut a, mut ac), (b, bc)| {
                a.iter_mut().zip(&b).for_each(|(x, y)| *x += y);
                for (x, y) in ac.iter_mut().zip(&bc) {
                    x.iter_mut().zip(y).for_each(|(x, y)| *x += y);
                }
                (a, ac)
            });

        // Names of the combinations, merged where they name the same thing.
        let mut sexes: BTreeMap<String, u64> = BTreeMap::new();
        let mut genotypes: Vec<BTreeMap<String, u64>> = vec![BTreeMap::new(); genome.len()];
        let mut shapes: Vec<BTreeMap<String, u64>> = vec![BTreeMap::new(); genome.len()];
        for g in 0..genome.len() {
            for (c, pair) in Self::pairs(self.parents, g).into_iter().enumerate() {
                let n = genes[4 * g + c];
                if n == 0 {
                    continue;
                }
                *genotypes[g].entry(pair_key(lineage, g, pair)).or_default() += n;
                if genome.genes[g].kind == GeneKind::Shape {
                    let expression = express_shape(&lineage.alleles, lineage.dominance[g], pair);
                    *shapes[g]
                        .entry(shape_key(lineage, &expression))
                        .or_default() += n;
                }
                if g == genome.sex_gene {
                    let male = pair.iter().any(|&a| lineage.alleles.is_y(a));
                    let sex = if male { Sex::Male } else { Sex::Female };
                    *sexes.entry(sex.to_string()).or_default() += n;
                }
            }
        }

        let colours = traits
            .iter()
            .zip(colours)
            .map(|(colour, counts)| {
                let named = counts.into_iter().enumerate().filter(|&(_, c)| c > 0);
                named
                    .map(|(k, c)| ((k as u32, colour_of(colour, k as u32).hex()), c))
                    .collect()
            })
            .collect();
        Tables {
            sexes,
            genotypes,
            shapes,
            colours,
        }
    }
}

/// Counts by name: sexes, per gene its genotypes and (shape genes) its
/// expressions, per colour trait its `(dominant alleles, colour)`.
#[derive(Debug, Default, PartialEq)]
struct Tables {
    sexes: BTreeMap<String, u64>,
    genotypes: Vec<BTreeMap<String, u64>>,
    shapes: Vec<BTreeMap<String, u64>>,
    colours: Vec<BTreeMap<(u32, String), u64>>,
}

impl Tables {
    fn render(&self, lineage: &Lineage, options: &CrossOptions) -> String {
        let genome = &lineage.genome;
        let Tables {
            sexes,
            genotypes,
            shapes,
            colours,
        } = self;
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
        for (sex, c) in sexes {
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
                let label = format!("{k} {hex}");
                let _ = writeln!(text, "    {label:<22} {c:>9} {:>6.2}%", percent(*c));
            }
        }
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::describe::{express, genotype_json, genotype_key, phenotype_json};

    /// The JSON object of one child, built with `serde_json` from its
    /// genotype, as `cross --json` wrote it before fragments.
    fn child_json(lineage: &Lineage, child: &Genotype) -> String {
        let phenotype = express(lineage, child);
        serde_json::json!({
            "sex": phenotype.sex.as_str(),
            "genotype": genotype_json(lineage, child),
            "phenotype": phenotype_json(lineage, &phenotype),
        })
        .to_string()
    }

    fn matches_per_child_code(relative: &str, father: &str, mother: &str) {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(relative);
        let lineage = crate::config::load(&path).expect("fixture loads");
        let family = lineage.breed();
        let parent = |id: &str| &family.genotypes[lineage.person(id).expect("parent")];
        let options = CrossOptions {
            father: father.into(),
            mother: mother.into(),
            count: 3 * CHUNK / 2,
            json: true,
        };
        let parents = (parent(father), parent(mother));
        let sim = Simulation::new(&lineage, &options, parents);
        let mut out = Vec::new();
        sim.write_json(&mut out).expect("in memory");
        let text = String::from_utf8(out).expect("UTF-8");
        let mut lines = text.lines();
        let genome = &lineage.genome;
        // The tables as the per-child code built them, from the same children.
        let mut slow = Tables {
            genotypes: vec![BTreeMap::new(); genome.len()],
            shapes: vec![BTreeMap::new(); genome.len()],
            colours: vec![BTreeMap::new(); genome.traits.len()],
            ..Tables::default()
        };
        for k in 0..sim.chunks() {
            sim.chunk(k, |combos| {
                let side = |bits: fn(usize) -> usize, p: &Genotype| -> Vec<_> {
                    (0..genome.len())
                        .map(|g| p.allele(g, homolog(bits(combos[g]))))
                        .collect()
                };
                let child = Genotype::founder(
                    &side(|c| c >> 1, parents.0),
                    &side(|c| c & 1, parents.1),
                    genome.chromosomes.len(),
                );
                assert_eq!(lines.next(), Some(child_json(&lineage, &child).as_str()));
                let phenotype = express(&lineage, &child);
                *slow.sexes.entry(phenotype.sex.to_string()).or_default() += 1;
                for (g, counts) in slow.genotypes.iter_mut().enumerate() {
                    *counts.entry(genotype_key(&lineage, g, &child)).or_default() += 1;
                }
                for (g, expression) in &phenotype.shapes {
                    *slow.shapes[*g]
                        .entry(shape_key(&lineage, expression))
                        .or_default() += 1;
                }
                for (t, colour) in phenotype.colours.iter().enumerate() {
                    let key = (colour.dominant_alleles, colour.hex());
                    *slow.colours[t].entry(key).or_default() += 1;
                }
            });
        }
        assert_eq!(lines.next(), None, "one line per child");
        assert_eq!(sim.tables(&lineage), slow);
    }

    #[test]
    fn lines_and_tables_are_what_the_per_child_code_wrote() {
        matches_per_child_code("tests/lineages/mendel.toml", "f1_son", "f1_daughter");
        matches_per_child_code("examples/case2.toml", "tom", "rosa");
    }
}
