//! Statistical and property tests of the genetics core, through the library.
//!
//! Every test uses fixed seeds, so a run is reproducible; statistics are on
//! at least 10,000 draws, chi-square at alpha = 0.001 and binomial bounds at
//! 3 standard errors, so a correct implementation fails about once in a
//! thousand seeds per test and a wrong one fails outright.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use kindred::describe::express;
use kindred::genetics::expression::express_shape;
use kindred::genetics::family::{Conception, child};
use kindred::genetics::meiosis::{GAMETES_PER_MEIOSIS, meiosis};
use kindred::genetics::{
    AlleleId, AlleleKind, DominanceMode, GametePool, Genome, Genotype, Homolog, Sex,
};
use kindred::lineage::Lineage;
use kindred::seed::rng_for;
use proptest::prelude::*;

use crate::support::{assert_binomial, assert_fits, lineage, lineage_str, person, read};

const N: usize = 10_000;

/// `n` children of two individuals of a lineage from fresh meioses.
fn fresh(l: &Lineage, father: &str, mother: &str, n: usize, stream: &str) -> Vec<Genotype> {
    let family = l.breed();
    let (f, m) = (person(l, father), person(l, mother));
    let mut rng = rng_for(l.seed, &["test", stream]);
    let mut scratch = Conception::new(&l.genome);
    let parents = (&family.genotypes[f], &family.genotypes[m]);
    (0..n)
        .map(|_| child(&l.genome, &l.alleles, parents, &mut rng, None, &mut scratch))
        .collect()
}

fn gene(l: &Lineage, name: &str) -> usize {
    l.genome
        .gene(name)
        .unwrap_or_else(|| panic!("no gene {name}"))
}

/// The labels of the alleles a shape gene expresses (weight > 0), sorted.
fn expressed(l: &Lineage, child: &Genotype, name: &str) -> Vec<String> {
    let g = gene(l, name);
    let p = express(l, child);
    let (_, e) = p.shapes.iter().find(|(i, _)| *i == g).expect("shape gene");
    let mut labels: Vec<String> = e
        .by_allele()
        .into_iter()
        .filter(|&(_, w)| w > 0.0)
        .map(|(a, _)| l.alleles.label(a).to_string())
        .collect();
    labels.sort();
    labels
}

/// Unordered genotype at a gene, e.g. `["short", "tall"]`.
fn unordered(l: &Lineage, child: &Genotype, name: &str) -> [String; 2] {
    let [a, b] = child.pair(gene(l, name));
    let mut pair = [
        l.alleles.label(a).to_string(),
        l.alleles.label(b).to_string(),
    ];
    pair.sort();
    pair
}

fn dominant_colour(l: &Lineage, child: &Genotype, name: &str) -> bool {
    child
        .pair(gene(l, name))
        .iter()
        .any(|&a| l.alleles.is_dominant(a))
}

// ---------------------------------------------------------------- Mendel

#[test]
fn f1_of_pure_lines_is_all_heterozygous_and_dominant() {
    let l = lineage("tests/lineages/mendel.toml");
    for child in fresh(&l, "tall", "short", N, "f1") {
        assert_eq!(unordered(&l, &child, "stature"), ["short", "tall"]);
        assert_eq!(expressed(&l, &child, "stature"), ["tall"]);
        assert_eq!(unordered(&l, &child, "skin_1"), ["A", "a"]);
    }
    // The lineage's own F1 (from the couple's pools) too.
    let family = l.breed();
    for id in ["f1_son", "f1_daughter"] {
        let g = &family.genotypes[person(&l, id)];
        assert_eq!(unordered(&l, g, "stature"), ["short", "tall"], "{id}");
    }
}

#[test]
fn f2_genotypes_are_1_2_1_and_phenotypes_3_1() {
    let l = lineage("tests/lineages/mendel.toml");
    let mut genotypes = [0u64; 3];
    let mut phenotypes = [0u64; 2];
    for child in fresh(&l, "f1_son", "f1_daughter", N, "f2") {
        let tall = unordered(&l, &child, "stature")
            .iter()
            .filter(|a| *a == "tall")
            .count();
        genotypes[tall] += 1;
        let shows_tall = expressed(&l, &child, "stature") == ["tall"];
        assert_eq!(shows_tall, tall > 0, "tall is completely dominant");
        phenotypes[usize::from(!shows_tall)] += 1;
    }
    assert_fits(
        "F2 short/short : het : tall/tall",
        &genotypes,
        &[1.0, 2.0, 1.0],
    );
    assert_fits("F2 tall : short", &phenotypes, &[3.0, 1.0]);
}

/// Phenotype classes of two traits `[AB, Ab, aB, ab]`.
fn dihybrid(classes: impl Iterator<Item = (bool, bool)>) -> [u64; 4] {
    let mut counts = [0u64; 4];
    for (a, b) in classes {
        counts[2 * usize::from(!a) + usize::from(!b)] += 1;
    }
    counts
}

#[test]
fn genes_on_different_chromosomes_give_9_3_3_1() {
    let l = lineage("tests/lineages/mendel.toml");
    assert_ne!(
        l.genome.genes[gene(&l, "stature")].chromosome,
        l.genome.genes[gene(&l, "skin_2")].chromosome
    );
    let children = fresh(&l, "f1_son", "f1_daughter", N, "dihybrid");
    let counts = dihybrid(children.iter().map(|c| {
        (
            expressed(&l, c, "stature") == ["tall"],
            dominant_colour(&l, c, "skin_2"),
        )
    }));
    assert_fits("stature x skin_2 in the F2", &counts, &[9.0, 3.0, 3.0, 1.0]);
}

#[test]
fn genes_on_one_chromosome_under_uniform_crossover_assort_independently() {
    let l = lineage("tests/lineages/mendel.toml");
    assert_eq!(
        l.genome.genes[gene(&l, "stature")].chromosome,
        l.genome.genes[gene(&l, "skin_1")].chromosome
    );
    let children = fresh(&l, "f1_son", "f1_daughter", N, "linked_f2");
    let counts = dihybrid(children.iter().map(|c| {
        (
            expressed(&l, c, "stature") == ["tall"],
            dominant_colour(&l, c, "skin_1"),
        )
    }));
    assert_fits("stature x skin_1 in the F2", &counts, &[9.0, 3.0, 3.0, 1.0]);

    // Testcross: the F1 son (tall A / short a) with the double recessive.
    let children = fresh(&l, "f1_son", "short", N, "testcross");
    let mut classes = [0u64; 4];
    let mut recombinant = 0;
    for c in &children {
        let tall = expressed(&l, c, "stature") == ["tall"];
        let a = dominant_colour(&l, c, "skin_1");
        classes[2 * usize::from(!tall) + usize::from(!a)] += 1;
        recombinant += u64::from(tall != a);
    }
    assert_fits("testcross classes", &classes, &[1.0; 4]);
    assert_binomial("uniform recombinant fraction", recombinant, N as u64, 0.5);
}

// ---------------------------------------------------------------- linkage

fn haldane(cm: f64) -> f64 {
    (1.0 - (-2.0 * cm / 100.0).exp()) / 2.0
}

/// Recombinant fraction of the father's gametes between `a{d}` and `b{d}`.
fn recombinant_fraction(l: &Lineage, d: u32, n: usize) -> u64 {
    let children = fresh(l, "dihet", "recessive", n, &format!("map{d}"));
    let (a, b) = (gene(l, &format!("a{d}")), gene(l, &format!("b{d}")));
    children
        .iter()
        .filter(|c| {
            l.alleles.is_dominant(c.paternal()[a]) != l.alleles.is_dominant(c.paternal()[b])
        })
        .count() as u64
}

#[test]
fn map_crossover_follows_haldane() {
    let l = lineage("tests/lineages/map.toml");
    assert_eq!(l.genome.crossover, kindred::genetics::CrossoverModel::Map);
    // At 400,000 draws (KINDRED_MAP_N=400000) the fractions are 0.0473,
    // 0.1641 and 0.3493 against 0.0476, 0.1648 and 0.3494.
    let n: usize = std::env::var("KINDRED_MAP_N")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(20_000);
    for d in [5, 20, 60] {
        let hits = recombinant_fraction(&l, d, n);
        assert_binomial(
            &format!(
                "recombination at {d} cM (Haldane {:.4})",
                haldane(f64::from(d))
            ),
            hits,
            n as u64,
            haldane(f64::from(d)),
        );
    }
}

#[test]
fn uniform_crossover_ignores_distance() {
    let l = lineage("tests/lineages/map_uniform.toml");
    assert_eq!(
        l.genome.crossover,
        kindred::genetics::CrossoverModel::Uniform
    );
    for d in [5, 20, 60] {
        let hits = recombinant_fraction(&l, d, N);
        assert_binomial(
            &format!("uniform recombination at {d} cM"),
            hits,
            N as u64,
            0.5,
        );
    }
}

// ---------------------------------------------------------------- colour, sex

#[test]
fn skin_of_the_f2_counts_dominant_alleles_1_4_6_4_1() {
    let l = lineage("tests/lineages/mendel.toml");
    let mut counts = [0u64; 5];
    for child in fresh(&l, "f1_son", "f1_daughter", N, "skin") {
        let p = express(&l, &child);
        let skin = p.colours[0];
        counts[skin.dominant_alleles as usize] += 1;
        assert_eq!(
            skin.colour,
            l.genome.traits[0].palette[skin.dominant_alleles as usize]
        );
    }
    assert_fits("F2 skin", &counts, &[1.0, 4.0, 6.0, 4.0, 1.0]);
}

#[test]
fn sex_ratio_is_one_to_one() {
    let l = lineage("tests/lineages/mendel.toml");
    let males = fresh(&l, "f1_son", "f1_daughter", N, "sex")
        .iter()
        .filter(|c| c.sex(&l.genome, &l.alleles) == Sex::Male)
        .count() as u64;
    assert_binomial("males from fresh meioses", males, N as u64, 0.5);

    // As a lineage breeds: each child from its own named stream.
    let l = lineage_str("tests/lineages/families.toml", &big_families(200, 50, 3));
    let family = l.breed();
    let kids = l.pedigree.couples.iter().flat_map(|c| &c.children);
    let males = kids.filter(|&&c| family.sexes[c] == Sex::Male).count() as u64;
    assert_binomial("males of a lineage", males, N as u64, 0.5);
}

#[test]
fn mothers_never_pass_y_and_fathers_pass_half_y() {
    let l = lineage("tests/lineages/stable.toml");
    let family = l.breed();
    let sex_gene = l.genome.sex_gene;
    let mut ova = 0;
    for couple in &l.pedigree.couples {
        let (fid, mid) = (
            &l.pedigree.persons[couple.father].id,
            &l.pedigree.persons[couple.mother].id,
        );
        let mut rng = rng_for(1, &["sex alleles", fid, mid]);
        let (mut sperm, mut eggs) = (GametePool::new(&l.genome), GametePool::new(&l.genome));
        for _ in 0..2_500 {
            sperm.clear();
            eggs.clear();
            meiosis(
                &l.genome,
                &family.genotypes[couple.father],
                &mut rng,
                &mut sperm,
            );
            meiosis(
                &l.genome,
                &family.genotypes[couple.mother],
                &mut rng,
                &mut eggs,
            );
            // Each meiosis of an XY father gives exactly two Y sperm.
            let y = (0..4)
                .filter(|&i| l.alleles.is_y(sperm.get(i).alleles[sex_gene]))
                .count();
            assert_eq!(y, 2, "{fid}: half the sperm carry Y");
            for i in 0..4 {
                assert!(
                    !l.alleles.is_y(eggs.get(i).alleles[sex_gene]),
                    "{mid} passed Y"
                );
                ova += 1;
            }
        }
    }
    assert!(ova >= 10_000, "checked {ova} ova");
}

// ---------------------------------------------------------------- properties

/// A genome TOML: chromosomes of the given sizes (shape genes), the sex gene
/// appended to chromosome `sex_on`, positions in cM when given.
fn genome_toml(sizes: &[usize], sex_on: usize, map: bool, positions: &[Vec<f64>]) -> String {
    let mut genes = String::from("[gene]\nsex = { kind = \"sex\" }\n");
    let mut chromosomes = String::new();
    for (c, &size) in sizes.iter().enumerate() {
        let mut names: Vec<String> = (0..size).map(|j| format!("\"g{c}_{j}\"")).collect();
        for name in &names {
            genes.push_str(&format!(
                "{} = {{ kind = \"shape\" }}\n",
                name.trim_matches('"')
            ));
        }
        if c == sex_on {
            names.push("\"sex\"".into());
        }
        chromosomes.push_str(&format!(
            "\n[[chromosome]]\nname = \"c{c}\"\ngenes = [{}]\n",
            names.join(", ")
        ));
        if map {
            let mut p: Vec<f64> = positions[c].iter().take(names.len()).copied().collect();
            p.sort_by(f64::total_cmp);
            let p: Vec<String> = p.iter().map(|x| format!("{x:.3}")).collect();
            chromosomes.push_str(&format!("positions_cm = [{}]\n", p.join(", ")));
        }
    }
    let crossover = if map { "map" } else { "uniform" };
    format!("crossover = \"{crossover}\"\n{genes}{chromosomes}")
}

fn random_genome() -> impl Strategy<Value = Genome> {
    (1usize..=5)
        .prop_flat_map(|m| {
            (
                prop::collection::vec(1usize..=9, m),
                0..m,
                any::<bool>(),
                prop::collection::vec(prop::collection::vec(0.0f64..300.0, 10), m),
            )
        })
        .prop_map(|(sizes, sex_on, map, positions)| {
            let text = genome_toml(&sizes, sex_on, map, &positions);
            kindred::config::parse_genome(Path::new("random.toml"), &text)
                .unwrap_or_else(|p| panic!("generated genome invalid: {p:?}\n{text}"))
        })
}

/// A genome and two parents whose alleles are random small ids (so some
/// genes are homozygous and most are not).
fn genome_and_parents() -> impl Strategy<Value = (Genome, Genotype, Genotype)> {
    random_genome().prop_flat_map(|genome| {
        let n = genome.len();
        let c = genome.chromosomes.len();
        let ids = move || prop::collection::vec(0 as AlleleId..6, n);
        (Just(genome), ids(), ids(), ids(), ids()).prop_map(move |(g, fp, fm, mp, mm)| {
            (
                g,
                Genotype::founder(&fp, &fm, c),
                Genotype::founder(&mp, &mm, c),
            )
        })
    })
}

fn check_gamete(genome: &Genome, parent: &Genotype, alleles: &[AlleleId], origins: &[u64]) {
    assert_eq!(alleles.len(), genome.len(), "one allele per gene");
    assert_eq!(
        origins.len(),
        genome.chromosomes.len(),
        "one mask per chromosome"
    );
    for (c, chromosome) in genome.chromosomes.iter().enumerate() {
        let width = chromosome.genes.len();
        if width < 64 {
            assert_eq!(
                origins[c] >> width,
                0,
                "no origin bits beyond the chromosome"
            );
        }
        for (bit, g) in chromosome.genes.clone().enumerate() {
            let maternal = origins[c] >> bit & 1 == 1;
            let from = if maternal {
                Homolog::Maternal
            } else {
                Homolog::Paternal
            };
            assert_eq!(
                alleles[g],
                parent.allele(g, from),
                "gene {g}: allele agrees with its origin bit"
            );
        }
    }
}

fn check_child(genome: &Genome, father: &Genotype, mother: &Genotype, child: &Genotype) {
    assert_eq!(child.len(), genome.len());
    for g in 0..genome.len() {
        let from_father = child.origin(genome, g, Homolog::Paternal);
        let from_mother = child.origin(genome, g, Homolog::Maternal);
        assert_eq!(
            child.paternal()[g],
            father.allele(g, from_father),
            "gene {g} from the father"
        );
        assert_eq!(
            child.maternal()[g],
            mother.allele(g, from_mother),
            "gene {g} from the mother"
        );
        assert!(father.pair(g).contains(&child.paternal()[g]));
        assert!(mother.pair(g).contains(&child.maternal()[g]));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn meiosis_gives_four_gametes_each_one_allele_per_gene_from_the_parent(
        (genome, parent, _) in genome_and_parents(),
        seed in any::<u64>(),
        meioses in 1usize..4,
    ) {
        let mut rng = rng_for(seed, &["prop"]);
        let mut pool = GametePool::new(&genome);
        for k in 1..=meioses {
            meiosis(&genome, &parent, &mut rng, &mut pool);
            prop_assert_eq!(pool.len(), k * GAMETES_PER_MEIOSIS);
        }
        for i in 0..pool.len() {
            let gamete = pool.get(i);
            check_gamete(&genome, &parent, gamete.alleles, gamete.origins);
        }
        // Duplication then exchanges: at every gene, two of the four gametes
        // of a meiosis carry the maternal copy and two the paternal one.
        for m in 0..meioses {
            for (c, chromosome) in genome.chromosomes.iter().enumerate() {
                for bit in 0..chromosome.genes.len() {
                    let maternal = (0..4)
                        .filter(|k| pool.get(4 * m + k).origins[c] >> bit & 1 == 1)
                        .count();
                    prop_assert_eq!(maternal, 2);
                }
            }
        }
    }

    #[test]
    fn a_child_has_one_allele_from_each_parent_at_every_gene(
        (genome, father, mother) in genome_and_parents(),
        seed in any::<u64>(),
    ) {
        let mut rng = rng_for(seed, &["prop child"]);
        let mut scratch = Conception::new(&genome);
        // No sex asked: the allele table is not consulted.
        let table = kindred::genetics::AlleleTable::default();
        for _ in 0..16 {
            let child = child(&genome, &table, (&father, &mother), &mut rng, None, &mut scratch);
            check_child(&genome, &father, &mother, &child);
        }
    }
}

// ---------------------------------------------------------------- hidden trait

#[test]
fn a_recessive_hidden_in_every_f1_returns_in_a_quarter_of_the_f2() {
    let text = read("tests/lineages/hidden.toml");
    assert!(text.contains("seed = 2024\n"));
    let mut shows_p = 0u64;
    let mut total = 0u64;
    for seed in 0..250 {
        let l = lineage_str(
            "tests/lineages/hidden.toml",
            &text.replace("seed = 2024\n", &format!("seed = {seed}\n")),
        );
        let family = l.breed();
        let chin = gene(&l, "chin_width");
        let p = l.alleles.find(chin, "p").expect("p's chin allele");
        for id in ["f1_a", "f1_b", "f1_c", "f1_d"] {
            let g = &family.genotypes[person(&l, id)];
            assert_eq!(expressed(&l, g, "chin_width"), ["q"], "{id} shows q's chin");
            let e = express_shape(&l.alleles, l.dominance[chin], g.pair(chin));
            assert_eq!(e.hidden(), [p], "{id} carries p's chin hidden");
        }
        for (i, person) in l.pedigree.persons.iter().enumerate() {
            if person.id.starts_with("f2_") {
                total += 1;
                shows_p += u64::from(expressed(&l, &family.genotypes[i], "chin_width") == ["p"]);
            }
        }
    }
    assert_eq!(total, 10_000);
    assert_binomial("F2 showing p's recessive chin", shows_p, total, 0.25);
}

// ---------------------------------------------------------------- determinism

/// Each person's genotype by id, as allele labels and origins (allele ids
/// depend on the order alleles were interned, so they are not compared).
type Labelled = Vec<(String, String, Homolog, Homolog)>;

fn genotypes_by_id(l: &Lineage) -> BTreeMap<String, Labelled> {
    let family = l.breed();
    l.pedigree
        .persons
        .iter()
        .zip(family.genotypes)
        .map(|(p, g)| {
            let genes = (0..l.genome.len())
                .map(|i| {
                    let [a, b] = g.pair(i);
                    (
                        l.alleles.label(a).to_string(),
                        l.alleles.label(b).to_string(),
                        g.origin(&l.genome, i, Homolog::Paternal),
                        g.origin(&l.genome, i, Homolog::Maternal),
                    )
                })
                .collect();
            (p.id.clone(), genes)
        })
        .collect()
}

#[test]
fn the_same_inputs_and_seed_give_the_same_family_and_cross() {
    let a = lineage("tests/lineages/stable.toml");
    let b = lineage("tests/lineages/stable.toml");
    assert_eq!(genotypes_by_id(&a), genotypes_by_id(&b));
    let cross = |l: &Lineage| {
        let mut out = Vec::new();
        let options = kindred::commands::CrossOptions {
            father: "g_2".into(),
            mother: "daughter".into(),
            count: 500,
            json: true,
        };
        kindred::commands::cross(l, &options, &mut out).expect("cross");
        out
    };
    assert_eq!(cross(&a), cross(&b));
    // A different seed gives a different family (the seed is used).
    let text = read("tests/lineages/stable.toml").replace("seed = 99\n", "seed = 100\n");
    let c = lineage_str("tests/lineages/stable.toml", &text);
    assert_ne!(cross(&a), cross(&c));
}

#[test]
fn adding_a_child_or_a_couple_changes_no_one_already_there() {
    let base_text = read("tests/lineages/stable.toml");
    let base = genotypes_by_id(&lineage("tests/lineages/stable.toml"));
    let edits = [
        // A child added to the first couple, listed first.
        base_text.replace(
            "children = [{ id = \"son\"",
            "children = [{ id = \"newborn\" }, { id = \"son\"",
        ),
        // A child added at the end of the last couple.
        base_text.replace("{ id = \"gg_2\" }]", "{ id = \"gg_2\" }, { id = \"gg_3\", sex = \"female\" }]"),
        // A new couple: an outsider marries into the third generation.
        format!(
            "{base_text}\n[[founder]]\nid = \"late_outsider\"\nsex = \"female\"\ncolour = {{ skin_1 = [\"a\", \"A\"], skin_2 = [\"b\", \"b\"] }}\n\n[[couple]]\nfather = \"third\"\nmother = \"late_outsider\"\nchildren = [{{ id = \"late_1\" }}, {{ id = \"late_2\" }}]\n"
        ),
        // A new founder listed first and a new couple of two existing
        // individuals of declared sexes.
        format!(
            "{}\n[[couple]]\nfather = \"son\"\nmother = \"daughter\"\nchildren = [{{ id = \"sib_1\" }}, {{ id = \"sib_2\" }}]\n",
            base_text.replacen(
                "[[founder]]\nid = \"tall\"",
                "[[founder]]\nid = \"aaa\"\nsex = \"male\"\ncolour = { skin_1 = [\"a\", \"A\"], skin_2 = [\"b\", \"b\"] }\n\n[[founder]]\nid = \"tall\"",
                1
            )
        ),
    ];
    for (k, text) in edits.iter().enumerate() {
        assert_ne!(text, &base_text, "edit {k} applies");
        let l = lineage_str("tests/lineages/stable.toml", text);
        let after = genotypes_by_id(&l);
        assert!(after.len() > base.len(), "edit {k} adds someone");
        for (id, genotype) in &base {
            assert_eq!(after.get(id), Some(genotype), "edit {k} changed {id}");
        }
    }
}

#[test]
fn a_child_asked_to_be_of_a_sex_is_of_that_sex() {
    let mut text = read("tests/lineages/mendel.toml");
    text.push_str("\n[[couple]]\nfather = \"f2_a\"\nmother = \"f1_daughter\"\nchildren = [\n");
    // f2_a must be male to be a father: it is in mendel.toml (seed 7).
    for i in 0..400 {
        let sex = if i % 3 == 0 { "female" } else { "male" };
        text.push_str(&format!("  {{ id = \"asked_{i}\", sex = \"{sex}\" }},\n"));
    }
    text.push_str("]\n");
    let l = lineage_str("tests/lineages/mendel.toml", &text);
    let family = l.breed();
    for i in 0..400 {
        let want = if i % 3 == 0 { Sex::Female } else { Sex::Male };
        assert_eq!(
            family.sexes[person(&l, &format!("asked_{i}"))],
            want,
            "asked_{i}"
        );
    }

    // Straight from `child`, many draws of each sex, deterministically, and
    // the other genes still Mendelian (the redraw picks among the gametes).
    let (f, m) = (person(&l, "f1_son"), person(&l, "f1_daughter"));
    let parents = (&family.genotypes[f], &family.genotypes[m]);
    let mut scratch = Conception::new(&l.genome);
    let stature = gene(&l, "stature");
    for sex in [Sex::Female, Sex::Male] {
        let mut rng = rng_for(5, &["asked", sex.as_str()]);
        let mut again = rng_for(5, &["asked", sex.as_str()]);
        let mut tall_from_father = 0;
        for _ in 0..N {
            let c = child(
                &l.genome,
                &l.alleles,
                parents,
                &mut rng,
                Some(sex),
                &mut scratch,
            );
            assert_eq!(c.sex(&l.genome, &l.alleles), sex);
            let d = child(
                &l.genome,
                &l.alleles,
                parents,
                &mut again,
                Some(sex),
                &mut scratch,
            );
            assert_eq!(c, d);
            tall_from_father += u64::from(l.alleles.label(c.paternal()[stature]) == "tall");
        }
        assert_binomial(
            &format!("{sex}s with the father's tall allele"),
            tall_from_father,
            N as u64,
            0.5,
        );
    }
}

// ---------------------------------------------------------------- dominance

const MENDEL_HEAD: &str = "[lineage]\nname = \"dom\"\nseed = 3\ngenome = \"mendel_genome.toml\"\n";

fn two_founders(extra: &str, a: &str, b: &str) -> String {
    format!(
        "{MENDEL_HEAD}{extra}\n[[founder]]\nid = \"a\"\nsex = \"male\"\ncolour = {{ skin_1 = [\"A\", \"a\"], skin_2 = [\"B\", \"b\"] }}\n{a}\n\n[[founder]]\nid = \"b\"\nsex = \"female\"\ncolour = {{ skin_1 = [\"A\", \"a\"], skin_2 = [\"B\", \"b\"] }}\n{b}\n\n[[couple]]\nfather = \"a\"\nmother = \"b\"\nchildren = [{{ id = \"c\" }}]\n"
    )
}

fn stature_weights(l: &Lineage) -> BTreeMap<String, f64> {
    let family = l.breed();
    let g = gene(l, "stature");
    let child = &family.genotypes[person(l, "c")];
    express_shape(&l.alleles, l.dominance[g], child.pair(g))
        .by_allele()
        .into_iter()
        .map(|(a, w)| (l.alleles.label(a).to_string(), w))
        .collect()
}

#[test]
fn complete_dominance_with_equal_status_gives_the_mean() {
    for (a, b) in [
        ("dominant = [\"stature\"]", "dominant = [\"stature\"]"),
        ("recessive = [\"stature\"]", "recessive = [\"stature\"]"),
    ] {
        let l = lineage_str("tests/lineages/dom.toml", &two_founders("", a, b));
        let w = stature_weights(&l);
        assert_eq!(
            w,
            BTreeMap::from([("a".into(), 0.5), ("b".into(), 0.5)]),
            "{a} x {b}"
        );
    }
    let l = lineage_str(
        "tests/lineages/dom.toml",
        &two_founders("", "recessive = [\"stature\"]", "dominant = [\"stature\"]"),
    );
    assert_eq!(
        stature_weights(&l),
        BTreeMap::from([("a".into(), 0.0), ("b".into(), 1.0)])
    );
}

#[test]
fn incomplete_dominance_is_the_weighted_mean() {
    let l = lineage_str(
        "tests/lineages/dom.toml",
        &two_founders(
            "\n[dominance]\nmode = \"incomplete\"\n",
            "weights = { stature = 3.0 }",
            "weights = { stature = 1.0 }",
        ),
    );
    let w = stature_weights(&l);
    assert!(
        (w["a"] - 0.75).abs() < 1e-12 && (w["b"] - 0.25).abs() < 1e-12,
        "{w:?}"
    );
    // Per-gene override back to complete, with the default weight 1 elsewhere.
    let l = lineage_str(
        "tests/lineages/dom.toml",
        &two_founders(
            "\n[dominance]\nmode = \"incomplete\"\ngenes = { stature = \"complete\" }\n",
            "dominant = [\"stature\"]\nweights = { stature = 3.0 }",
            "recessive = [\"stature\"]",
        ),
    );
    assert_eq!(l.dominance[gene(&l, "stature")], DominanceMode::Complete);
    assert_eq!(
        stature_weights(&l),
        BTreeMap::from([("a".into(), 1.0), ("b".into(), 0.0)])
    );
}

/// A lineage of `n` founders on the default genome (18 shape genes), nothing declared.
fn many_founders(n: usize, seed: u64, extra: &str) -> String {
    let mut text = format!("[lineage]\nname = \"many\"\nseed = {seed}\n{extra}\n");
    for i in 0..n {
        let sex = if i % 2 == 0 { "male" } else { "female" };
        text.push_str(&format!(
            "[[founder]]\nid = \"f{i}\"\nsex = \"{sex}\"\ncolour = {{ skin_1 = [\"A\", \"a\"], skin_2 = [\"b\", \"b\"], eye_1 = [\"E\", \"e\"], eye_2 = [\"f\", \"F\"] }}\n"
        ));
    }
    text
}

/// `(founder id, gene) -> (dominant, weight)` of every shape allele.
fn shape_alleles(l: &Lineage) -> BTreeMap<(String, usize), (bool, f64)> {
    l.alleles
        .iter()
        .filter_map(|(_, a)| match a.kind {
            AlleleKind::Shape {
                dominant, weight, ..
            } => Some(((a.label.clone(), a.gene), (dominant, weight))),
            _ => None,
        })
        .collect()
}

#[test]
fn drawn_dominance_is_stable_per_seed_and_fair() {
    let founders = 560; // 560 x 18 shape genes = 10,080 draws.
    let l = lineage_str("tests/lineages/many.toml", &many_founders(founders, 8, ""));
    let flags = shape_alleles(&l);
    assert_eq!(flags.len(), founders * 18);
    let dominant = flags.values().filter(|(d, _)| *d).count() as u64;
    assert_binomial("drawn dominant flags", dominant, flags.len() as u64, 0.5);

    // Same seed: same flags, even with fewer founders (draws are by name).
    let again = shape_alleles(&lineage_str(
        "tests/lineages/many.toml",
        &many_founders(40, 8, ""),
    ));
    for (key, value) in &again {
        assert_eq!(flags.get(key), Some(value), "{key:?}");
    }
    // Another seed: other flags.
    let other = shape_alleles(&lineage_str(
        "tests/lineages/many.toml",
        &many_founders(40, 9, ""),
    ));
    assert_ne!(again, other);
}

#[test]
fn weight_range_draws_are_inside_the_range() {
    let extra = "\n[dominance]\nmode = \"incomplete\"\nweight_range = [0.5, 2.0]\n";
    let l = lineage_str("tests/lineages/many.toml", &many_founders(100, 4, extra));
    let weights: Vec<f64> = shape_alleles(&l).values().map(|&(_, w)| w).collect();
    assert_eq!(weights.len(), 1800);
    assert!(
        weights.iter().all(|w| (0.5..=2.0).contains(w)),
        "a weight outside [0.5, 2]"
    );
    let min = weights.iter().copied().fold(f64::INFINITY, f64::min);
    let max = weights.iter().copied().fold(0.0, f64::max);
    assert!(
        min < 0.55 && max > 1.95,
        "weights spread over the range: {min}..{max}"
    );
    let distinct: BTreeSet<u64> = weights.iter().map(|w| w.to_bits()).collect();
    assert!(distinct.len() > 1700, "weights are drawn, not constant");
    // Stable for the seed.
    let again = shape_alleles(&lineage_str(
        "tests/lineages/many.toml",
        &many_founders(100, 4, extra),
    ));
    assert_eq!(shape_alleles(&l), again);
}

// ---------------------------------------------------------------- siblings

/// `families` couples of founders on the default genome, `children` children
/// each, no sex declared.
fn big_families(families: usize, children: usize, seed: u64) -> String {
    let colour = "colour = { skin_1 = [\"A\", \"a\"], skin_2 = [\"B\", \"b\"], eye_1 = [\"E\", \"e\"], eye_2 = [\"F\", \"f\"] }";
    let mut text = format!("[lineage]\nname = \"families\"\nseed = {seed}\n");
    for f in 0..families {
        for (id, sex) in [(format!("dad{f}"), "male"), (format!("mum{f}"), "female")] {
            text.push_str(&format!(
                "\n[[founder]]\nid = \"{id}\"\nsex = \"{sex}\"\n{colour}\n"
            ));
        }
        let kids: Vec<String> = (0..children)
            .map(|c| format!("{{ id = \"kid{f}_{c}\" }}"))
            .collect();
        text.push_str(&format!(
            "\n[[couple]]\nfather = \"dad{f}\"\nmother = \"mum{f}\"\nchildren = [{}]\n",
            kids.join(", ")
        ));
    }
    text
}

/// Bit `g` set when gene `g` came from that parent's maternal homolog.
fn origin_bits(genome: &Genome, child: &Genotype, side: Homolog) -> u64 {
    (0..genome.len())
        .filter(|&g| child.origin(genome, g, side) == Homolog::Maternal)
        .fold(0, |bits, g| bits | 1 << g)
}

/// The upper 0.001 quantile of chi-square with `df` degrees of freedom
/// (Wilson–Hilferty; within 0.1% of the table for df >= 100).
fn chi2_critical_large(df: f64) -> f64 {
    let z = 3.090_232; // the standard normal's upper 0.001 quantile
    let k = 2.0 / (9.0 * df);
    df * (1.0 - k + z * k.sqrt()).powi(3)
}

/// The smallest `k` with `P(X > k) <= 0.001` for `X ~ Poisson(mean)`.
fn poisson_critical(mean: f64) -> u64 {
    let (mut k, mut term) = (0u64, (-mean).exp());
    let mut cdf = term;
    while 1.0 - cdf > 0.001 {
        k += 1;
        term *= mean / k as f64;
        cdf += term;
    }
    k
}

/// Siblings share alleles as Mendel says whatever their sexes: each child's
/// gametes are its own, so brothers, sisters and brother–sister pairs share
/// half their alleles from each parent (identity by descent), no two
/// siblings get the same gamete but by chance, and a family's children
/// recombine unlinked loci as independent children would.
#[test]
fn siblings_are_mendelian_whatever_their_sexes() {
    let (families, children) = (400, 50);
    let l = lineage_str(
        "tests/lineages/families.toml",
        &big_families(families, children, 11),
    );
    let genome = &l.genome;
    let family = l.breed();
    let autosomal: u64 = (0..genome.len())
        .filter(|&g| g != genome.sex_gene)
        .fold(0, |bits, g| bits | 1 << g);
    let autosomes = u64::from(autosomal.count_ones());
    // One autosomal gene per chromosome, paired across chromosomes (unlinked,
    // and disjoint pairs so their recombinations are independent).
    let firsts: Vec<usize> = genome
        .chromosomes
        .iter()
        .map(|c| {
            c.genes
                .clone()
                .find(|&g| g != genome.sex_gene)
                .expect("an autosomal gene")
        })
        .collect();
    let unlinked: Vec<(usize, usize)> = firsts.chunks_exact(2).map(|p| (p[0], p[1])).collect();
    assert_eq!(unlinked.len(), 3);

    // [side][same sex, brother-sister] -> (shared genes, genes compared)
    let mut ibd = [[(0u64, 0u64); 2]; 2];
    let mut identical_sperm = 0u64;
    let mut pairs = 0u64;
    let mut dispersion = 0.0;
    let mut cells = 0u64;
    for couple in &l.pedigree.couples {
        let kids: Vec<(Sex, [u64; 2])> = couple
            .children
            .iter()
            .map(|&c| {
                let g = &family.genotypes[c];
                (
                    family.sexes[c],
                    [
                        origin_bits(genome, g, Homolog::Paternal),
                        origin_bits(genome, g, Homolog::Maternal),
                    ],
                )
            })
            .collect();
        assert_eq!(kids.len(), children);
        for (i, (sex_a, a)) in kids.iter().enumerate() {
            for (sex_b, b) in &kids[i + 1..] {
                let class = usize::from(sex_a != sex_b);
                for side in 0..2 {
                    let shared = !(a[side] ^ b[side]) & autosomal;
                    ibd[side][class].0 += u64::from(shared.count_ones());
                    ibd[side][class].1 += autosomes;
                }
                identical_sperm += u64::from(a[0] == b[0]);
                pairs += 1;
            }
        }
        // Recombinants between unlinked loci among the family's gametes:
        // binomial(n, 1/2) if children are independent.
        for side in 0..2 {
            for &(x, y) in &unlinked {
                let r = kids
                    .iter()
                    .filter(|(_, bits)| (bits[side] >> x ^ bits[side] >> y) & 1 == 1)
                    .count() as f64;
                let n = children as f64;
                dispersion += (r - n / 2.0).powi(2) / (n / 4.0);
                cells += 1;
            }
        }
    }

    // The figures, for reports (`--nocapture`).
    for (side, name) in ["paternal", "maternal"].into_iter().enumerate() {
        for (class, pair) in ["same-sex", "brother-sister"].into_iter().enumerate() {
            let (shared, compared) = ibd[side][class];
            let se = (0.25 / compared as f64).sqrt();
            let ratio = shared as f64 / compared as f64;
            eprintln!(
                "{name} IBD, {pair}: {ratio:.4} (z {:+.1})",
                (ratio - 0.5) / se
            );
        }
    }
    eprintln!(
        "identical sperm: {identical_sperm} of {pairs} pairs; unlinked recombination dispersion {:.3}x",
        dispersion / cells as f64
    );
    for (side, name) in ["paternal", "maternal"].into_iter().enumerate() {
        for (class, pair) in ["same-sex", "brother-sister"].into_iter().enumerate() {
            let (shared, compared) = ibd[side][class];
            assert!(compared > 1_000_000, "{name} {pair}: {compared} genes");
            assert_binomial(
                &format!("{name} IBD of {pair} siblings"),
                shared,
                compared,
                0.5,
            );
        }
    }
    // Two independent sperm of a founder father agree at all 23 genes with
    // probability 2^-23.
    let limit = poisson_critical(pairs as f64 / f64::from(1u32 << genome.len()));
    assert!(
        identical_sperm <= limit,
        "{identical_sperm} of {pairs} sibling pairs got the same sperm (chance: <= {limit})"
    );
    let critical = chi2_critical_large(cells as f64);
    assert!(
        dispersion < critical,
        "recombination between unlinked loci overdispersed within families: \
         chi-square {dispersion:.1} >= {critical:.1} (df {cells}, {:.2}x)",
        dispersion / cells as f64
    );
}
