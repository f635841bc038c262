//! Complete, incomplete and drawn dominance.

use super::*;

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
