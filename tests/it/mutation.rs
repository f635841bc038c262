//! Mutation in populations: the count of new alleles against rate x 2N x
//! genes, variation kept where drift fixes it, a mutant's mesh the blend of
//! its parents', rate 0 the same as none, stability, and where mutants show
//! (manifest names, `inspect`, `kindred report`). Statistics at alpha =
//! 0.001 with fixed seeds, as in `population.rs`.

use glam::Vec3;
use kindred::genetics::expression::{ShapeExpression, express_shape};
use kindred::genetics::population::summary::summarise;
use kindred::genetics::population::{
    Children, Cohort, Founders, Mating, Mutation, Population, Size, World, simulate,
};
use kindred::genetics::{AlleleId, AlleleTable, GeneIndex, GeneKind, Sex};
use kindred::lineage::Lineage;
use kindred::mesh::model::Model;
use proptest::prelude::*;

use crate::mesh::{four_founder_model, four_grid_founders};
use crate::support::{CHI2_CRITICAL_0_001, chi_square, kindred, lineage_str, root};

/// Normal two-sided alpha = 0.001 quantile.
const Z_0_001: f64 = 3.2905;
/// Chi-square upper 0.001 quantile with 17 df (the standard tables).
const CHI2_0_001_DF17: f64 = 40.790;
/// Student's t two-sided alpha = 0.001 quantile with 19 df.
const T_0_001_DF19: f64 = 3.883;

/// Four founders on the default genome (no meshes), two of each sex, each
/// with shape alleles of its own.
fn lineage() -> Lineage {
    let mut text = String::from("[lineage]\nname = \"mut\"\nseed = 1\n");
    for (id, sex) in [
        ("m1", "male"),
        ("f1", "female"),
        ("m2", "male"),
        ("f2", "female"),
    ] {
        text.push_str(&format!(
            "\n[[founder]]\nid = \"{id}\"\nsex = \"{sex}\"\ncolour = {{ skin_1 = [\"A\", \"a\"], skin_2 = [\"b\", \"b\"], eye_1 = [\"e\", \"e\"], eye_2 = [\"f\", \"f\"] }}\n"
        ));
    }
    lineage_str("mutation.toml", &text)
}

fn population(l: &Lineage, size: u32, generations: u32, mutation: Mutation) -> Population {
    Population {
        name: "north".into(),
        founders: Founders::Pool {
            pool: ["m1", "f1", "m2", "f2"]
                .iter()
                .map(|id| l.person(id).expect("founder"))
                .collect(),
            count: size,
        },
        size: Size {
            initial: size,
            growth: 0.0,
        },
        generations,
        mating: Mating::Random,
        children: Children::Fill,
        joins: Vec::new(),
        mutation,
    }
}

/// Every shape gene at `rate`.
fn everywhere(l: &Lineage, rate: f64) -> Mutation {
    let rates = l
        .genome
        .genes
        .iter()
        .map(|g| if g.kind == GeneKind::Shape { rate } else { 0.0 })
        .collect();
    Mutation { rates }
}

/// Runs a world: every cohort and the grown allele table.
fn run(l: &Lineage, world: &World, seed: u64) -> (Vec<Cohort>, AlleleTable) {
    let family = l.breed();
    let mut alleles = l.alleles.clone();
    let mut out = Vec::new();
    simulate(world, &l.genome, &mut alleles, &family, seed, |c, _| {
        out.push(c.clone())
    });
    (out, alleles)
}

fn world(populations: Vec<Population>) -> World {
    World {
        populations,
        migrations: Vec::new(),
    }
}

#[test]
fn new_alleles_per_generation_follow_rate_times_copies_times_genes() {
    const N: u32 = 5_000;
    const T: u32 = 4;
    let rate = 1e-3;
    let l = lineage();
    let shape: Vec<GeneIndex> = l.genome.shape_genes().collect();
    assert_eq!(shape.len(), 18, "fixture: the default genome");
    let w = world(vec![population(&l, N, T, everywhere(&l, rate))]);
    let (cohorts, table) = run(&l, &w, 17);
    let mut per_generation = Vec::new();
    let mut per_gene = vec![0u64; l.genome.len()];
    for c in cohorts.iter().filter(|c| c.generation > 0) {
        assert_eq!(c.len(), N as usize);
        assert_eq!(c.mutations_lost, 0);
        per_generation.push(c.mutants.len() as u64);
        let summary = summarise(c, &l.genome, &table);
        assert_eq!(summary.mutations, c.mutants.len() as u64);
        for &m in &c.mutants {
            per_gene[table.get(m).gene] += 1;
            // Each arose in one gene copy of this cohort.
            assert_eq!(summary.count(m), 1, "{}", table.label(m));
            let blend = table.blend(m).expect("a blend");
            assert!(blend.share > 0.0 && blend.share < 1.0);
            assert_ne!(blend.parents[0], blend.parents[1]);
        }
    }
    // The total is binomial over T x 2N x genes copies.
    let trials = f64::from(T) * 2.0 * f64::from(N) * shape.len() as f64;
    let total: u64 = per_generation.iter().sum();
    let expected = trials * rate;
    let z = (total as f64 - expected) / (trials * rate * (1.0 - rate)).sqrt();
    assert!(
        z.abs() < Z_0_001,
        "{total} new alleles over {T} generations, expected {expected:.0} (z = {z:.2})"
    );
    // Evenly over the generations and over the genes.
    let x2 = chi_square(&per_generation, &[1.0; T as usize]);
    assert!(
        x2 < CHI2_CRITICAL_0_001[T as usize - 1],
        "per generation {per_generation:?}: chi-square {x2:.2}"
    );
    let genes: Vec<u64> = shape.iter().map(|&g| per_gene[g]).collect();
    let x2 = chi_square(&genes, &vec![1.0; genes.len()]);
    assert!(
        x2 < CHI2_0_001_DF17,
        "per gene {genes:?}: chi-square {x2:.2}"
    );
    // Colour and sex genes never mutate.
    for (g, gene) in l.genome.genes.iter().enumerate() {
        if gene.kind != GeneKind::Shape {
            assert_eq!(per_gene[g], 0, "{}", gene.name);
        }
    }
}

#[test]
fn a_gene_of_its_own_rate_mutates_alone_at_that_rate() {
    const N: u32 = 2_000;
    const T: u32 = 3;
    let l = lineage();
    let chin = l.genome.gene("chin_width").expect("chin_width");
    let mut mutation = everywhere(&l, 0.0);
    mutation.rates[chin] = 0.01;
    let (cohorts, table) = run(&l, &world(vec![population(&l, N, T, mutation)]), 4);
    let made: Vec<AlleleId> = cohorts.iter().flat_map(|c| c.mutants.clone()).collect();
    assert!(made.iter().all(|&m| table.get(m).gene == chin));
    let trials = f64::from(2 * N * T);
    let z = (made.len() as f64 - trials * 0.01) / (trials * 0.01 * 0.99).sqrt();
    assert!(
        z.abs() < Z_0_001,
        "{} chin mutants (z = {z:.2})",
        made.len()
    );
    // Named after the child and the copy: north-g02-000042~p.
    let label = table.label(made[0]);
    let (id, copy) = label.split_once('~').expect("~ in a mutant's name");
    assert!(
        id.starts_with("north-g0") && (copy == "p" || copy == "m"),
        "{label}"
    );
}

/// Mean over the shape genes of the expected heterozygosity `1 - sum p^2`.
fn heterozygosity(l: &Lineage, c: &Cohort) -> f64 {
    let shape: Vec<GeneIndex> = l.genome.shape_genes().collect();
    let genes = l.genome.len();
    let mut total = 0.0;
    for &g in &shape {
        let mut counts = std::collections::HashMap::new();
        for i in 0..c.len() {
            let a = c.alleles(i);
            *counts.entry(a[g]).or_insert(0u64) += 1;
            *counts.entry(a[genes + g]).or_insert(0u64) += 1;
        }
        let n = (2 * c.len()) as f64;
        total += 1.0
            - counts
                .values()
                .map(|&k| (k as f64 / n).powi(2))
                .sum::<f64>();
    }
    total / shape.len() as f64
}

#[test]
fn mutation_keeps_the_variation_that_drift_fixes() {
    // N = 40 for 300 generations: without mutation heterozygosity decays by
    // (1 - 1/2Ne) a generation, to a few hundredths; with 0.005 per copy
    // (4 N mu about 0.8) it settles near 4N mu / (1 + 4N mu), within some
    // 50 generations, and stays there.
    const N: u32 = 40;
    const REPLICATES: u64 = 20;
    let l = lineage();
    let none = world(vec![population(&l, N, 300, Mutation::default())]);
    let some = world(vec![population(&l, N, 300, everywhere(&l, 0.005))]);
    let at = |cohorts: &[Cohort], t: u32| {
        let c = cohorts.iter().find(|c| c.generation == t).expect("cohort");
        heterozygosity(&l, c)
    };
    let (mut kept, mut drifted, mut gain, mut settled) = (vec![], vec![], vec![], vec![]);
    for seed in 0..REPLICATES {
        let without = at(&run(&l, &none, seed).0, 300);
        let (cohorts, _) = run(&l, &some, seed);
        let (middle, end) = (at(&cohorts, 150), at(&cohorts, 300));
        kept.push(end);
        drifted.push(without);
        gain.push(end - without);
        settled.push(end - middle);
    }
    let mean_se = |v: &[f64]| {
        let n = v.len() as f64;
        let mean = v.iter().sum::<f64>() / n;
        let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
        (mean, (var / n).sqrt())
    };
    let (h0, _) = mean_se(&drifted);
    let (h1, _) = mean_se(&kept);
    assert!(
        h0 < 0.1,
        "without mutation H = {h0:.3}: drift should nearly fix"
    );
    assert!(h1 > 0.25, "with mutation H = {h1:.3}");
    let (g, se) = mean_se(&gain);
    assert!(g > T_0_001_DF19 * se, "gain {g:.3} +- {se:.3}");
    // At equilibrium: no change between generations 150 and 300.
    let (d, se) = mean_se(&settled);
    assert!(
        d.abs() <= T_0_001_DF19 * se,
        "H(300) - H(150) = {d:.4} +- {se:.4}: not settled"
    );
    eprintln!("H after 300 generations: {h0:.3} without mutation, {h1:.3} with");
}

#[test]
fn rate_zero_is_no_mutation_and_mutation_changes_nobody_already_simulated() {
    let l = lineage();
    let (none, table) = run(
        &l,
        &world(vec![population(&l, 300, 5, Mutation::default())]),
        2,
    );
    let (zero, zero_table) = run(
        &l,
        &world(vec![population(&l, 300, 5, everywhere(&l, 0.0))]),
        2,
    );
    assert!(none == zero, "rate 0 changed the run");
    assert_eq!(table, zero_table);
    assert_eq!(table.len(), l.alleles.len());
    // With mutation: a generation more and a population more change no one.
    let mutating = |generations| population(&l, 300, generations, everywhere(&l, 0.01));
    let (before, before_table) = run(&l, &world(vec![mutating(4)]), 2);
    let mut south = mutating(5);
    south.name = "south".into();
    let (after, after_table) = run(&l, &world(vec![mutating(5), south]), 2);
    let labels = |c: &Cohort, i: usize, t: &AlleleTable| -> Vec<String> {
        c.alleles(i)
            .iter()
            .map(|&a| t.label(a).to_string())
            .collect()
    };
    let mut mutants = 0;
    for c in &before {
        let a = after
            .iter()
            .find(|a| a.population == 0 && a.generation == c.generation)
            .expect("cohort");
        assert_eq!(c.len(), a.len());
        mutants += c.mutants.len();
        for i in 0..c.len() {
            assert_eq!(
                labels(c, i, &before_table),
                labels(a, i, &after_table),
                "generation {} member {i}",
                c.generation
            );
        }
    }
    assert!(mutants > 50, "{mutants} mutants: the test proves little");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    /// Whatever the seed, size and generations, explicit zero rates give
    /// the same cohorts as no mutation table.
    #[test]
    fn explicit_zero_rates_equal_no_mutation(
        seed in any::<u64>(),
        size in 2u32..60,
        generations in 1u32..4,
    ) {
        let l = lineage();
        let (a, ta) = run(&l, &world(vec![population(&l, size, generations, Mutation::default())]), seed);
        let (b, tb) = run(&l, &world(vec![population(&l, size, generations, everywhere(&l, 0.0))]), seed);
        prop_assert!(a == b);
        prop_assert_eq!(ta, tb);
    }
}

// ------------------------------------------------------ expression

/// The synthetic grid lineage of `mesh.rs` (nose zone around vertex 0, the
/// body as rest) with a mutating population of its four founders.
fn grid_lineage(expression: &str) -> (Lineage, Model) {
    let text = format!(
        r#"
[lineage]
name = "grid_mutation"
seed = 5
genome = "genome.toml"

[dominance]
mode = "complete"

[mesh]
expression = "{expression}"

[region.nose]
landmarks = [{{ vertex = 0 }}]
radius = 2.6

[region.body]
rest = true

[[founder]]
id = "m1"
sex = "male"
mesh = "m1.glb"
colour = {{ skin_1 = ["A", "A"] }}

[[founder]]
id = "m2"
sex = "male"
mesh = "m2.glb"
colour = {{ skin_1 = ["a", "a"] }}

[[founder]]
id = "f1"
sex = "female"
mesh = "f1.glb"
colour = {{ skin_1 = ["a", "a"] }}

[[founder]]
id = "f2"
sex = "female"
mesh = "f2.glb"
colour = {{ skin_1 = ["A", "a"] }}

[[population]]
name = "isle"
founders = {{ pool = ["m1", "m2", "f1", "f2"], count = 60 }}
size = 60
generations = 6
mutation = {{ rate = 0.05 }}
"#
    );
    let l = lineage_str("tests/lineages/mesh/mutation.toml", &text);
    let model = four_founder_model(&l, &four_grid_founders());
    (l, model)
}

/// The mesh of `sex` homozygous for `allele` at its gene, and for founder
/// `f2`'s alleles at the other shape genes.
fn homozygous_for(l: &Lineage, m: &Model, sex: Sex, allele: AlleleId) -> Vec<Vec3> {
    let gene = l.alleles.get(allele).gene;
    let shapes: Vec<(GeneIndex, ShapeExpression)> = l
        .genome
        .shape_genes()
        .map(|g| {
            let a = if g == gene {
                allele
            } else {
                l.alleles.find(g, "f2").expect("f2's allele")
            };
            (g, express_shape(&l.alleles, l.dominance[g], [a, a]))
        })
        .collect();
    let (mut positions, mut normals) = (Vec::new(), Vec::new());
    m.express(sex, &shapes, &l.alleles, &mut positions, &mut normals);
    positions
}

#[test]
fn a_mutant_expresses_the_blend_of_its_parents_in_both_expression_modes() {
    for expression in ["region", "landmark"] {
        let (l, m) = grid_lineage(expression);
        let mutants: Vec<AlleleId> = l
            .alleles
            .iter()
            .filter(|(id, _)| l.alleles.blend(*id).is_some())
            .map(|(id, _)| id)
            .collect();
        let genes: std::collections::BTreeSet<usize> =
            mutants.iter().map(|&a| l.alleles.get(a).gene).collect();
        assert_eq!(genes.len(), 2, "{expression}: both shape genes mutated");
        assert!(
            mutants.iter().any(|&a| l
                .alleles
                .blend(l.alleles.blend(a).expect("blend").parents[0])
                .is_some()),
            "{expression}: some mutant of a mutant"
        );
        let mut worst = 0f32;
        let mut moved = 0;
        for &a in mutants.iter().take(60) {
            let blend = l.alleles.blend(a).expect("blend");
            let [p, q] = blend.parents;
            let s = blend.share as f32;
            for sex in [Sex::Female, Sex::Male] {
                let got = homozygous_for(&l, &m, sex, a);
                let (from, other) = (
                    homozygous_for(&l, &m, sex, p),
                    homozygous_for(&l, &m, sex, q),
                );
                for v in 0..got.len() {
                    let want = from[v] * s + other[v] * (1.0 - s);
                    let error = got[v].distance(want);
                    assert!(
                        error < 1e-4,
                        "{expression}: {} ({} {s:.3} + {} {:.3}), {sex} vertex {v}: expressed {:?}, blend of the parents' {:?} (error {error:e})",
                        l.alleles.label(a),
                        l.alleles.label(p),
                        l.alleles.label(q),
                        1.0 - s,
                        got[v],
                        want
                    );
                    worst = worst.max(error);
                }
                let change = got
                    .iter()
                    .zip(&from)
                    .map(|(x, y)| x.distance(*y))
                    .fold(0f32, f32::max);
                moved += usize::from(change > 1e-3);
            }
        }
        // A mutant carrier's mesh differs from its parent allele's.
        assert!(moved > 60, "{expression}: only {moved} mutant meshes moved");
        eprintln!(
            "{expression}: worst blend error {worst:e} over {} mutants",
            mutants.len().min(60)
        );
    }
}

// ------------------------------------------- where mutants show

#[test]
fn mutants_show_in_the_genotype_inspect_and_the_report() {
    let (l, _) = grid_lineage("region");
    let family = l.breed();
    // A carrier among the simulated persons.
    let carrier = (0..l.pedigree.persons.len())
        .find(|&p| {
            family.genotypes[p]
                .alleles()
                .iter()
                .any(|&a| l.alleles.blend(a).is_some())
        })
        .expect("a carrier");
    let genotype = kindred::describe::genotype_json(&l, &family.genotypes[carrier]);
    assert!(
        genotype.values().any(|v| v.to_string().contains('~')),
        "{genotype:?}"
    );
    let id = l.pedigree.persons[carrier].id.clone();
    let mut out = Vec::new();
    kindred::commands::inspect(&l, &id, &mut out).expect("inspect");
    let text = String::from_utf8(out).expect("utf-8");
    assert!(text.contains("\nmutant alleles\n"), "{text}");
    let line = text
        .lines()
        .find(|s| s.contains("(arose in "))
        .expect("a mutant line");
    assert!(line.contains('~') && line.contains(" + "), "{line}");

    // `kindred report`: new alleles counted, mutants listed with parents.
    let tmp = tempfile::tempdir().expect("tmp");
    let lineage = tmp.path().join("mutation.toml");
    let text = std::fs::read_to_string(root().join("tests/lineages/mesh/good.toml"))
        .expect("good")
        .replace(
            "genome = \"genome.toml\"",
            &format!(
                "genome = {:?}",
                root()
                    .join("tests/lineages/mesh/genome.toml")
                    .display()
                    .to_string()
            ),
        )
        + "\n[[population]]\nname = \"isle\"\nfounders = { pool = [\"adam\", \"eve\"], count = 40 }\nsize = 40\ngenerations = 8\nmutation = { rate = 0.02 }\n";
    std::fs::write(&lineage, text).expect("write");
    let dir = tmp.path().join("report");
    let r = kindred(&[
        "report",
        lineage.to_str().expect("utf-8"),
        "--allow-outside",
        "--out",
        dir.to_str().expect("utf-8"),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("population-summary.json")).expect("json"),
    )
    .expect("JSON");
    let cohorts = json["cohorts"].as_array().expect("cohorts");
    let made: u64 = cohorts
        .iter()
        .map(|c| c["new_alleles"].as_u64().expect("new_alleles"))
        .sum();
    let mutants = json["mutants"].as_object().expect("mutants");
    let listed: usize = mutants
        .values()
        .map(|m| m.as_object().map_or(0, |m| m.len()))
        .sum();
    assert!(made > 10, "{made} new alleles");
    assert_eq!(made as usize, listed);
    for c in cohorts {
        for (gene, alleles) in c["allele_frequencies"].as_object().expect("map") {
            let total: f64 = alleles
                .as_object()
                .expect("alleles")
                .values()
                .map(|v| v.as_f64().unwrap_or(0.0))
                .sum();
            assert!(
                (total - 1.0).abs() < 1e-4,
                "{gene}: frequencies sum to {total}"
            );
        }
        assert!(c["alleles_present"]["nose"].as_u64().expect("present") >= 1);
    }
    let (gene, some) = mutants.iter().next().expect("a gene");
    let (name, entry) = some
        .as_object()
        .and_then(|m| m.iter().next())
        .expect("a mutant");
    let shares: f64 = entry["of"]
        .as_object()
        .expect("of")
        .values()
        .map(|v| v.as_f64().unwrap_or(0.0))
        .sum();
    assert!((shares - 1.0).abs() < 1e-5, "{gene} {name}: {entry}");
    let svg = std::fs::read_to_string(dir.join("population-summary.svg")).expect("svg");
    assert!(svg.contains("shape alleles present"));
}

#[test]
fn mutation_mistakes_name_the_file_line_and_field() {
    let base = "[lineage]\nname = \"m\"\nseed = 1\n\n[[founder]]\nid = \"a\"\nsex = \"male\"\ncolour = { skin_1 = [\"A\", \"a\"], skin_2 = [\"b\", \"b\"], eye_1 = [\"e\", \"e\"], eye_2 = [\"f\", \"f\"] }\n\n[[founder]]\nid = \"b\"\nsex = \"female\"\ncolour = { skin_1 = [\"A\", \"a\"], skin_2 = [\"b\", \"b\"], eye_1 = [\"e\", \"e\"], eye_2 = [\"f\", \"f\"] }\n\n[[population]]\nname = \"p\"\nfounders = [\"a\", \"b\"]\nsize = 10\ngenerations = 2\n";
    let path = root().join("tests/lineages/mutation.toml");
    for (mutation, expected) in [
        (
            "mutation = { rate = 1.5 }",
            "mutation.toml:20:21: population[0].mutation.rate: must be between 0 and 1",
        ),
        (
            "mutation = { rate = -0.1 }",
            "population[0].mutation.rate: must be between 0 and 1",
        ),
        (
            "mutation = { genes = { chin_widht = 1e-3 } }",
            "mutation.toml:20:24: population[0].mutation.genes.chin_widht: 'chin_widht' is not a gene of the genome (did you mean 'chin_width'?)",
        ),
        (
            "mutation = { genes = { chin_width = 2 } }",
            "population[0].mutation.genes.chin_width: must be between 0 and 1",
        ),
        (
            "mutation = { genes = { skin_1 = 1e-3 } }",
            "population[0].mutation.genes.skin_1: 'skin_1' is not a shape gene: only shape genes mutate",
        ),
        (
            "mutation = { rate = 1e-4, rates = 1 }",
            "unknown field `rates`",
        ),
        (
            "size = 50000\nmutation = { rate = 0.5 }",
            "population[0].mutation: mutation may make about 1800000 new alleles",
        ),
    ] {
        let text = match mutation.strip_prefix("size = 50000\n") {
            Some(m) => format!("{}{m}\n", base.replacen("size = 10", "size = 50000", 1)),
            None => format!("{base}{mutation}\n"),
        };
        let e = match kindred::config::load_str(&path, &text) {
            Ok(_) => panic!("should fail: {mutation}"),
            Err(e) => e.to_string(),
        };
        assert!(e.contains(expected), "expected {expected:?} in:\n{e}");
        assert!(e.contains("mutation.toml:"), "no file and line in:\n{e}");
    }
    // A zero rate is accepted and changes nothing.
    let plain = lineage_str("tests/lineages/mutation.toml", base);
    let zero = lineage_str(
        "tests/lineages/mutation.toml",
        &format!("{base}mutation = {{ rate = 0.0, genes = {{ chin_width = 0 }} }}\n"),
    );
    assert_eq!(plain.alleles, zero.alleles);
    assert_eq!(plain.breed(), zero.breed());
}
