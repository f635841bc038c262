//! Property tests: every gamete and child is made of its parents' alleles as meiosis allows, on random genomes.

use super::*;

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
