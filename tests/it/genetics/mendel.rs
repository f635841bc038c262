//! Mendel's ratios, linkage, colour counts and sex.

use super::*;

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
    let l = lineage_str(
        "tests/lineages/families.toml",
        &super::siblings::big_families(200, 50, 3),
    );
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
