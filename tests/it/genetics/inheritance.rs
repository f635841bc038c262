//! A hidden recessive's return, determinism and stability of a family.

use super::*;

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
