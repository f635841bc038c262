//! Populations written in the lineage TOML: simulated persons as individuals
//! like any other, stability when the file grows, errors with line and
//! column, `[output] express`, `kindred report`, and a run of the example.

use kindred::genetics::pedigree::PersonKind;
use kindred::lineage::Lineage;

use crate::support::{golden, kindred, lineage_str, root};

/// Two groups of founders (no meshes) and `tail` appended.
fn text(tail: &str) -> String {
    let mut s = String::from("[lineage]\nname = \"pops\"\nseed = 5\n");
    for (id, sex, skin) in [
        ("nm", "male", "A"),
        ("nf", "female", "A"),
        ("sm", "male", "a"),
        ("sf", "female", "a"),
        ("visitor", "male", "A"),
    ] {
        s.push_str(&format!(
            "\n[[founder]]\nid = \"{id}\"\nsex = \"{sex}\"\ncolour = {{ skin_1 = [\"{skin}\", \"{skin}\"], skin_2 = [\"b\", \"b\"], eye_1 = [\"e\", \"e\"], eye_2 = [\"f\", \"f\"] }}\n"
        ));
    }
    s.push_str(tail);
    s
}

fn two_populations(generations: u32, extra: &str) -> String {
    text(&format!(
        r#"
[[population]]
name = "north"
founders = {{ pool = ["nm", "nf"], count = 30 }}
size = 40
generations = {generations}
children = {{ poisson = 2.5 }}
join = [{{ id = "visitor", generation = 1 }}]

[[population]]
name = "south"
founders = ["sm", "sf"]
size = 40
growth = 0.1
generations = {generations}
{extra}
"#
    ))
}

fn load(text: &str) -> Lineage {
    lineage_str("tests/lineages/populations.toml", text)
}

fn load_err(text: &str) -> String {
    let path = root().join("tests/lineages/populations.toml");
    match kindred::config::load_str(&path, text) {
        Ok(_) => panic!("should fail:\n{text}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn simulated_persons_are_individuals_with_stable_ids_parents_and_populations() {
    let l = load(&two_populations(4, ""));
    let persons = &l.pedigree.persons;
    let simulated: Vec<usize> = (0..persons.len())
        .filter(|&p| matches!(persons[p].kind, PersonKind::Simulated { .. }))
        .collect();
    // north: 30 drawn + 4 x about 37 born; south: 40, 44, 48, 53 born.
    assert!(simulated.len() > 300, "{}", simulated.len());
    let first = l.person("north-g00-000000").expect("a drawn founder copy");
    assert_eq!(l.population_of(first), Some("north"));
    assert_eq!(l.pedigree.parents_of(first), None);
    let child = l.person("north-g03-000007").expect("a child");
    assert_eq!(l.pedigree.generation[child], 3);
    let (f, m) = l.pedigree.parents_of(child).expect("parents");
    assert!(persons[f].id.contains("-g02-") || persons[f].id == "visitor");
    assert!(persons[m].id.contains("-g02-"));
    // The listed founders belong to their population, hand-written persons
    // stay as written.
    assert_eq!(l.population_of(l.person("sm").expect("sm")), Some("south"));
    assert_eq!(l.population_of(l.person("visitor").expect("visitor")), None);
    // The visitor joined north's generation 1 and has children there (or
    // stayed single: then no one names him).
    let fathered = l
        .pedigree
        .couples
        .iter()
        .any(|c| persons[c.father].id == "visitor");
    let single = (0..persons.len()).all(|p| {
        l.pedigree
            .parents_of(p)
            .is_none_or(|(f, _)| persons[f].id != "visitor")
    });
    assert!(fathered != single);
    // Everyone is expressed by default.
    assert!((0..persons.len()).all(|p| l.is_expressed(p)));
    // The south grows by a tenth per generation (capped by its size).
    let south = |g: u32| {
        simulated
            .iter()
            .filter(|&&p| persons[p].id.starts_with(&format!("south-g{g:02}-")))
            .count()
    };
    assert_eq!([south(1), south(2), south(3), south(4)], [40, 44, 48, 53]);
}

#[test]
fn a_generation_more_in_the_file_changes_nobody_already_simulated() {
    let short = load(&two_populations(3, ""));
    let long = load(&two_populations(4, ""));
    let (a, b) = (short.breed(), long.breed());
    let mut compared = 0;
    for (p, person) in short.pedigree.persons.iter().enumerate() {
        let q = long.person(&person.id).expect("still there");
        assert_eq!(a.genotypes[p], b.genotypes[q], "{} changed", person.id);
        assert_eq!(
            short
                .pedigree
                .parents_of(p)
                .map(|(f, m)| (&short.pedigree.persons[f].id, &short.pedigree.persons[m].id)),
            long.pedigree
                .parents_of(q)
                .map(|(f, m)| (&long.pedigree.persons[f].id, &long.pedigree.persons[m].id))
        );
        compared += 1;
    }
    assert!(compared > 250, "{compared}");
}

#[test]
fn output_express_chooses_whom_to_mesh_and_keeps_everyone() {
    let all = load(&two_populations(4, "")).pedigree.persons.len();
    for (express, expected) in [
        ("\"last\"", None),
        ("[0, 2]", None),
        ("{ sample = 7 }", Some(5 + 14)),
        ("{ sample = 3, generation = 2 }", Some(5 + 6)),
    ] {
        let l = load(&two_populations(
            4,
            &format!("[output]\nexpress = {express}\n"),
        ));
        assert_eq!(l.pedigree.persons.len(), all, "{express}: everyone stays");
        let shown: Vec<usize> = (0..all).filter(|&p| l.is_expressed(p)).collect();
        if let Some(n) = expected {
            assert_eq!(shown.len(), n, "{express}");
        }
        for &p in &shown {
            let id = &l.pedigree.persons[p].id;
            let g = l.pedigree.generation[p];
            let hand = !id.contains("-g");
            match express {
                "\"last\"" => assert!(hand || g == 4, "{id}"),
                "[0, 2]" => assert!(hand || g == 0 || g == 2, "{id}"),
                "{ sample = 7 }" => assert!(hand || g == 4, "{id}"),
                _ => assert!(hand || g == 2, "{id}"),
            }
        }
    }
}

#[test]
fn population_mistakes_name_the_file_line_and_field() {
    let cases: [(&str, &str, &str); 7] = [
        (
            r#"founders = ["sm", "sf"]"#,
            r#"founders = ["sm", "nobody"]"#,
            "unknown person 'nobody'",
        ),
        (
            "size = 40\ngenerations = 4\nchildren",
            "size = 0\ngenerations = 4\nchildren",
            "population[0].size: must be between 1",
        ),
        (
            "children = { poisson = 2.5 }",
            "children = { poisson = 2.5, fixed = 2 }",
            "give exactly one of fixed and poisson",
        ),
        (
            "growth = 0.1",
            "growth = 0.1\nmating = { assortative = \"hair\" }",
            "'hair' is not a colour trait",
        ),
        (
            "growth = 0.1",
            "growth = 0.1\ncolour = 3",
            "unknown field `colour`",
        ),
        (
            "",
            "[[migration]]\nfrom = \"north\"\nto = \"west\"\nrate = 0.1\n",
            "unknown population 'west'",
        ),
        (
            "",
            "[[migration]]\nfrom = \"north\"\nto = \"south\"\nrate = 1.5\n",
            "migration[0].rate: rate must be between 0 and 1",
        ),
    ];
    for (from, to, expected) in cases {
        let good = two_populations(4, "");
        let bad = if from.is_empty() {
            format!("{good}{to}")
        } else {
            assert!(good.contains(from), "fixture: {from:?}");
            good.replacen(from, to, 1)
        };
        let e = load_err(&bad);
        assert!(e.contains(expected), "expected {expected:?} in:\n{e}");
        assert!(e.contains("populations.toml:"), "no file and line in:\n{e}");
    }
    // Values of several shapes say which shapes.
    let e = load_err(&two_populations(4, "[output]\nexpress = { sampel = 6 }\n"));
    assert!(
        e.contains("populations.toml:") && e.contains("expected express = \"all\""),
        "{e}"
    );
    let e =
        load_err(&two_populations(4, "").replacen(r#"founders = ["sm", "sf"]"#, "founders = 3", 1));
    assert!(e.contains("expected founders = [\"id\", ...] or"), "{e}");
    // Express mistakes too.
    let e = load_err(&two_populations(4, "[output]\nexpress = \"some\"\n"));
    assert!(e.contains("output.express: 'some' is not a choice"), "{e}");
}

#[test]
fn kindred_report_writes_the_summary_as_json_and_svg() {
    let out = tempfile::tempdir().expect("tmp");
    let dir = out.path().join("report");
    let dir_s = dir.to_str().expect("utf-8");
    let r = kindred(&["report", "examples/populations.toml", "--out", dir_s]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("population-summary.json")).expect("json"),
    )
    .expect("valid JSON");
    assert_eq!(json["format"], "kindred.population-summary");
    let cohorts = json["cohorts"].as_array().expect("cohorts");
    assert_eq!(cohorts.len(), 22);
    // Isolated until generation 5: no steppe ancestry in the savanna.
    for c in cohorts {
        let share = c["ancestry"]["steppe"].as_f64().expect("share");
        let g = c["generation"].as_u64().expect("generation");
        if c["population"] == "savanna" && g <= 5 {
            assert_eq!(share, 0.0);
        }
        let total: f64 = c["ancestry"]
            .as_object()
            .expect("map")
            .values()
            .map(|v| v.as_f64().unwrap_or(0.0))
            .sum();
        assert!((total - 1.0).abs() < 1e-5, "{c}");
        let skin_1: f64 = c["allele_frequencies"]["skin_1"]
            .as_object()
            .expect("skin_1")
            .values()
            .map(|v| v.as_f64().unwrap_or(0.0))
            .sum();
        assert!((skin_1 - 1.0).abs() < 1e-5);
    }
    let last_steppe = cohorts
        .iter()
        .rfind(|c| c["population"] == "steppe")
        .expect("steppe");
    assert!(last_steppe["ancestry"]["savanna"].as_f64().unwrap_or(0.0) > 0.1);
    let svg = std::fs::read_to_string(dir.join("population-summary.svg")).expect("svg");
    golden("population/summary.svg", &svg);
}

#[test]
fn the_example_run_keeps_everyone_in_the_manifest_and_meshes_the_sample() {
    let out = tempfile::tempdir().expect("tmp");
    let dir = out.path().join("populations");
    let r = kindred(&[
        "run",
        "-q",
        "examples/populations.toml",
        "--out",
        dir.to_str().expect("utf-8"),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let manifest = kindred::manifest::read(&dir).expect("manifest");
    let meshed: Vec<_> = manifest
        .individuals
        .iter()
        .filter(|i| i.mesh.is_some())
        .collect();
    // 4 hand-written founders and 6 of each population's last generation.
    assert_eq!(meshed.len(), 16);
    assert!(manifest.individuals.len() > 1_000);
    let glbs = std::fs::read_dir(dir.join("individuals"))
        .expect("individuals")
        .count();
    assert_eq!(glbs, 16);
    for i in &meshed {
        if i.population.is_some() {
            assert_eq!(i.generation, 10, "{}", i.id);
        }
    }
    assert!(
        manifest
            .individuals
            .iter()
            .filter(|i| i.population.as_deref() == Some("steppe"))
            .count()
            > 500
    );
}

/// The share of generation-1 couples whose father and mother have the same
/// skin_1 genotype, with `mating` in a population of AA and aa founders.
fn like_with_like(mating: &str) -> f64 {
    let l = load(&text(&format!(
        r#"
[[population]]
name = "mixed"
founders = {{ pool = ["nm", "nf", "sm", "sf"], count = 400 }}
size = 400
generations = 1
{mating}
"#
    )));
    let family = l.breed();
    let skin = l.genome.gene("skin_1").expect("skin_1");
    let couples = &l.pedigree.couples;
    assert!(couples.len() > 150, "{} couples", couples.len());
    let same = couples
        .iter()
        .filter(|c| family.genotypes[c.father].pair(skin) == family.genotypes[c.mother].pair(skin))
        .count();
    same as f64 / couples.len() as f64
}

#[test]
fn assortative_mating_pairs_like_with_like() {
    // Random couples of a pool about half AA, half aa match about half the
    // time; ranked by skin class (strength 1), all but those at the border
    // between the classes (the sexes' counts differ there) match.
    let random = like_with_like("");
    let assortative = like_with_like("mating = { assortative = \"skin\", strength = 1.0 }");
    assert!((0.3..0.7).contains(&random), "random: {random}");
    assert!(assortative > 0.9, "assortative: {assortative}");
}
