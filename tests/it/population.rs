//! Populations: random mating, drift, migration, linkage and recessive
//! alleles checked by statistics over replicate seeds at alpha = 0.001
//! (chi-square, or the replicates' mean against its standard error with
//! Student's t quantile), and the simulation's stability.

use kindred::genetics::AlleleKind;
use kindred::genetics::population::summary::summarise;
use kindred::genetics::population::{
    Children, Cohort, Founders, Mating, Migration, Mutation, Population, Size, World, simulate,
};
use kindred::lineage::Lineage;

use crate::support::{CHI2_CRITICAL_0_001, chi_square, lineage_str};

/// Two-sided alpha = 0.001 quantiles of Student's t, `t(0.9995, df)` (the
/// standard tables), by replicates (df = replicates - 1).
fn t_critical(replicates: usize) -> f64 {
    match replicates - 1 {
        19 => 3.883,
        49 => 3.500,
        99 => 3.392,
        199 => 3.340,
        df => panic!("no t quantile tabled for df {df}"),
    }
}

/// Normal two-sided alpha = 0.001 quantile.
const Z_0_001: f64 = 3.2905;

/// A founder: id, sex, its skin_1 pair.
struct F(&'static str, &'static str, [&'static str; 2]);

/// A lineage of founders only (no meshes: shape alleles are named by their
/// founder), on the default genome with `crossover`.
fn lineage_of(founders: &[(String, &str, [&str; 2])], crossover: &str) -> Lineage {
    let mut text = format!("[lineage]\nname = \"pop\"\nseed = 1\ncrossover = \"{crossover}\"\n");
    for (id, sex, [a, b]) in founders {
        text.push_str(&format!(
            "\n[[founder]]\nid = \"{id}\"\nsex = \"{sex}\"\ncolour = {{ skin_1 = [\"{a}\", \"{b}\"], skin_2 = [\"b\", \"b\"], eye_1 = [\"e\", \"e\"], eye_2 = [\"f\", \"f\"] }}\n"
        ));
    }
    lineage_str("population.toml", &text)
}

fn lineage_fixed(founders: &[F], crossover: &str) -> Lineage {
    let owned: Vec<(String, &str, [&str; 2])> = founders
        .iter()
        .map(|f| (f.0.to_string(), f.1, f.2))
        .collect();
    lineage_of(&owned, crossover)
}

fn index(l: &Lineage, id: &str) -> usize {
    l.person(id).unwrap_or_else(|| panic!("no person {id}"))
}

/// A randomly mating population of `size` per generation.
fn population(name: &str, founders: Founders, size: u32, generations: u32) -> Population {
    Population {
        name: name.into(),
        founders,
        size: Size {
            initial: size,
            growth: 0.0,
        },
        generations,
        mating: Mating::Random,
        children: Children::Fill,
        joins: Vec::new(),
        mutation: Mutation::default(),
    }
}

fn pool(l: &Lineage, ids: &[&str], count: u32) -> Founders {
    Founders::Pool {
        pool: ids.iter().map(|id| index(l, id)).collect(),
        count,
    }
}

/// Runs a world and keeps every cohort.
fn run(l: &Lineage, world: &World, seed: u64) -> Vec<Cohort> {
    let family = l.breed();
    let mut out = Vec::new();
    let mut alleles = l.alleles.clone();
    simulate(world, &l.genome, &mut alleles, &family, seed, |c, _| {
        out.push(c.clone())
    });
    out
}

fn cohort(cohorts: &[Cohort], population: usize, generation: u32) -> &Cohort {
    cohorts
        .iter()
        .find(|c| c.population == population && c.generation == generation)
        .expect("cohort")
}

fn gene(l: &Lineage, name: &str) -> usize {
    l.genome.gene(name).expect("gene")
}

/// Number of recessive (`a`) copies of skin_1 in each member.
fn recessive_copies(l: &Lineage, c: &Cohort) -> Vec<u8> {
    let g = gene(l, "skin_1");
    (0..c.len())
        .map(|i| {
            let [p, m] = c.genotype(i).pair(g);
            u8::from(!l.alleles.is_dominant(p)) + u8::from(!l.alleles.is_dominant(m))
        })
        .collect()
}

/// Mean and standard error of replicate values.
fn mean_se(values: &[f64]) -> (f64, f64) {
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, (var / n).sqrt())
}

#[track_caller]
fn assert_mean(what: &str, values: &[f64], expected: f64) {
    let (mean, se) = mean_se(values);
    let t = t_critical(values.len());
    assert!(
        (mean - expected).abs() <= t * se,
        "{what}: mean {mean:.5} over {} replicates, expected {expected:.5} +- {:.5} (t {t}, alpha 0.001)",
        values.len(),
        t * se
    );
}

/// A pool of homozygous founders, `AA` and `aa` of each sex.
const AA_AND_AA: [F; 4] = [
    F("dm", "male", ["A", "A"]),
    F("df", "female", ["A", "A"]),
    F("rm", "male", ["a", "a"]),
    F("rf", "female", ["a", "a"]),
];

#[test]
fn one_generation_of_random_mating_gives_hardy_weinberg_proportions() {
    let l = lineage_fixed(&AA_AND_AA, "uniform");
    let founders = pool(&l, &["dm", "df", "rm", "rf"], 2_000);
    let world = World {
        populations: vec![population("hw", founders, 20_000, 1)],
        migrations: Vec::new(),
    };
    let cohorts = run(&l, &world, 7);
    // Generation 0 holds homozygotes only: no heterozygote at all.
    assert!(
        recessive_copies(&l, cohort(&cohorts, 0, 0))
            .iter()
            .all(|&k| k != 1)
    );
    let copies = recessive_copies(&l, cohort(&cohorts, 0, 1));
    let mut counts = [0u64; 3];
    copies.iter().for_each(|&k| counts[usize::from(k)] += 1);
    let q = (counts[1] + 2 * counts[2]) as f64 / (2 * copies.len()) as f64;
    let p = 1.0 - q;
    // One frequency estimated from the data: 3 classes - 1 - 1 = 1 df.
    let x2 = chi_square(&counts, &[p * p, 2.0 * p * q, q * q]);
    assert!(
        x2 < CHI2_CRITICAL_0_001[1],
        "genotypes {counts:?} at q = {q:.4} are not in Hardy-Weinberg proportions: chi-square {x2:.3}"
    );
    assert!((0.4..0.6).contains(&q), "q = {q}");
}

/// The frequency of `a` in a cohort.
fn q_of(l: &Lineage, c: &Cohort) -> f64 {
    let copies = recessive_copies(l, c);
    copies.iter().map(|&k| f64::from(k)).sum::<f64>() / (2 * copies.len()) as f64
}

#[test]
fn drift_per_generation_has_the_wright_fisher_variance() {
    // Var(dp) = p(1-p)/(2N) per generation. Adults left single (the sexes
    // are not equal in number) add about sqrt(2/(pi N)) = 3.6% at N = 500,
    // below what 500 replicates resolve (+- 15%); a population of half the
    // effective size would be twice off.
    const N: u32 = 500;
    const REPLICATES: u64 = 500;
    let l = lineage_fixed(&AA_AND_AA, "uniform");
    let world = World {
        populations: vec![population(
            "drift",
            pool(&l, &["dm", "df", "rm", "rf"], N),
            N,
            2,
        )],
        migrations: Vec::new(),
    };
    let mut sum = 0.0;
    let mut sum_dp = 0.0;
    for seed in 0..REPLICATES {
        let cohorts = run(&l, &world, seed);
        let (q1, q2) = (
            q_of(&l, cohort(&cohorts, 0, 1)),
            q_of(&l, cohort(&cohorts, 0, 2)),
        );
        let expected = q1 * (1.0 - q1) / f64::from(2 * N);
        sum += (q2 - q1).powi(2) / expected;
        sum_dp += (q2 - q1) / expected.sqrt();
    }
    // Sum of R squared standard normals: chi-square(R), about N(R, 2R).
    let r = REPLICATES as f64;
    let z = (sum - r) / (2.0 * r).sqrt();
    assert!(
        z.abs() < Z_0_001,
        "variance of dp is {:.3} x Wright-Fisher's (z = {z:.2})",
        sum / r
    );
    let z_mean = sum_dp / r.sqrt();
    assert!(z_mean.abs() < Z_0_001, "dp is biased: z = {z_mean:.2}");
}

/// Founders of two groups: `n` male and `n` female ids per group.
fn two_groups(n: usize) -> Vec<(String, &'static str, [&'static str; 2])> {
    let mut out = Vec::new();
    for (group, skin) in [("a", ["A", "A"]), ("b", ["a", "a"])] {
        for i in 0..n {
            out.push((format!("{group}m{i}"), "male", skin));
            out.push((format!("{group}f{i}"), "female", skin));
        }
    }
    out
}

fn group_pool(l: &Lineage, group: &str, n: usize, count: u32) -> Founders {
    let ids: Vec<String> = (0..n)
        .flat_map(|i| [format!("{group}m{i}"), format!("{group}f{i}")])
        .collect();
    let ids: Vec<&str> = ids.iter().map(String::as_str).collect();
    pool(l, &ids, count)
}

fn islands(l: &Lineage, rate: f64, start: u32, generations: u32) -> World {
    let n = 500;
    World {
        populations: vec![
            population("west", group_pool(l, "a", 3, n), n, generations),
            population("east", group_pool(l, "b", 3, n), n, generations),
        ],
        migrations: vec![
            Migration {
                from: 0,
                to: 1,
                rate,
                start,
            },
            Migration {
                from: 1,
                to: 0,
                rate,
                start,
            },
        ],
    }
}

fn mean_ancestry(c: &Cohort, from: usize) -> f64 {
    (0..c.len())
        .map(|i| f64::from(c.ancestry(i)[from]))
        .sum::<f64>()
        / c.len() as f64
}

#[test]
fn ancestry_follows_the_island_model() {
    // Two islands of equal size exchanging a fraction m each way from
    // generation s on: the west share in the east is (1 - (1-2m)^(t-s)) / 2.
    let (m, s, t) = (0.05, 5, 10);
    let l = lineage_of(&two_groups(3), "uniform");
    let world = islands(&l, m, s, t);
    let expected = (1.0 - (1.0 - 2.0 * m).powi((t - s) as i32)) / 2.0;
    let mut east = Vec::new();
    let mut west = Vec::new();
    for seed in 0..50 {
        let cohorts = run(&l, &world, seed);
        // Nobody has moved before generation s's adults did.
        assert_eq!(mean_ancestry(cohort(&cohorts, 1, s), 0), 0.0);
        east.push(mean_ancestry(cohort(&cohorts, 1, t), 0));
        west.push(mean_ancestry(cohort(&cohorts, 0, t), 1));
    }
    assert_mean("west ancestry in the east", &east, expected);
    assert_mean("east ancestry in the west", &west, expected);
}

#[test]
fn isolated_populations_share_no_ancestry() {
    let l = lineage_of(&two_groups(3), "uniform");
    let world = islands(&l, 0.0, 0, 12);
    let cohorts = run(&l, &world, 3);
    let east = cohort(&cohorts, 1, 12);
    assert!(east.len() > 400);
    let head = gene(&l, "head_width");
    for i in 0..east.len() {
        assert_eq!(east.ancestry(i)[0], 0.0);
        assert_eq!(east.ancestry(i)[1], 1.0);
        for a in east.genotype(i).pair(head) {
            let AlleleKind::Shape { source, .. } = l.alleles.get(a).kind else {
                panic!("a shape allele")
            };
            assert!(l.pedigree.persons[source].id.starts_with('b'));
        }
    }
}

#[test]
fn linkage_disequilibrium_decays_as_one_minus_r_per_generation_under_map_crossover() {
    // head_width (5 cM) and face_height (35 cM): 30 cM, Haldane r.
    let r = (1.0 - (-0.6f64).exp()) / 2.0;
    const T: u32 = 6;
    const REPLICATES: u64 = 20;
    let founders = [
        F("um", "male", ["A", "A"]),
        F("uf", "female", ["A", "A"]),
        F("wm", "male", ["a", "a"]),
        F("wf", "female", ["a", "a"]),
    ];
    let l = lineage_fixed(&founders, "map");
    let world = World {
        populations: vec![population(
            "ld",
            pool(&l, &["um", "uf", "wm", "wf"], 2_000),
            2_000,
            T,
        )],
        migrations: Vec::new(),
    };
    let (g1, g2) = (gene(&l, "head_width"), gene(&l, "face_height"));
    // Allele "from a u founder" at a gene.
    let is_u = |a: u16| l.alleles.label(a).starts_with('u');
    let d_of = |c: &Cohort| {
        let (mut both, mut first, mut second, mut all) = (0u64, 0u64, 0u64, 0u64);
        for i in 0..c.len() {
            let g = c.genotype(i);
            for homolog in [g.paternal(), g.maternal()] {
                let (x, y) = (is_u(homolog[g1]), is_u(homolog[g2]));
                both += u64::from(x && y);
                first += u64::from(x);
                second += u64::from(y);
                all += 1;
            }
        }
        let f = |k: u64| k as f64 / all as f64;
        f(both) - f(first) * f(second)
    };
    let mut residuals = Vec::new();
    let mut first = Vec::new();
    for seed in 0..REPLICATES {
        let cohorts = run(&l, &world, seed);
        // Generation 1's haplotypes come from homozygous founders: all u-u
        // or w-w, so D_1 = p(1-p); from then on it decays.
        let d1 = d_of(cohort(&cohorts, 0, 1));
        let dt = d_of(cohort(&cohorts, 0, T));
        first.push(d1);
        residuals.push(dt - d1 * (1.0 - r).powi(T as i32 - 1));
    }
    assert_mean("D_T - (1-r)^(T-1) D_1", &residuals, 0.0);
    assert!(mean_se(&first).0 > 0.2, "D_1 = {:?}", mean_se(&first));
}

#[test]
fn a_recessive_founder_allele_at_frequency_q_shows_in_q_squared() {
    // 20 founders of each sex, 4 of them aa: q = 0.2 in both sexes, so a
    // child of a random couple is aa with probability q^2.
    let mut founders = Vec::new();
    for i in 0..20 {
        let skin = if i < 4 { ["a", "a"] } else { ["A", "A"] };
        founders.push((format!("m{i}"), "male", skin));
        founders.push((format!("f{i}"), "female", skin));
    }
    let l = lineage_of(&founders, "uniform");
    let listed = Founders::Listed((0..40).collect());
    let world = World {
        populations: vec![population("rec", listed, 1_000, 1)],
        migrations: Vec::new(),
    };
    let shown: Vec<f64> = (0..100)
        .map(|seed| {
            let cohorts = run(&l, &world, seed);
            let copies = recessive_copies(&l, cohort(&cohorts, 0, 1));
            copies.iter().filter(|&&k| k == 2).count() as f64 / copies.len() as f64
        })
        .collect();
    assert_mean("share showing the recessive", &shown, 0.04);
}

#[test]
fn adding_a_generation_or_a_population_changes_nobody_simulated() {
    let l = lineage_of(&two_groups(3), "uniform");
    let mut small = islands(&l, 0.1, 2, 4);
    small.populations.truncate(1);
    small.migrations.clear();
    let mut larger = islands(&l, 0.1, 2, 5);
    // An east that exchanges no one with the west changes nothing there.
    larger.migrations.clear();
    let before = run(&l, &small, 11);
    let after = run(&l, &larger, 11);
    // The ancestry table gains a column for the new population; nothing
    // else may differ.
    for c in &before {
        let a = cohort(&after, c.population, c.generation);
        assert_eq!(c.len(), a.len());
        assert!(!c.is_empty());
        for i in 0..c.len() {
            assert!(
                c.genotype(i) == a.genotype(i)
                    && c.sexes[i] == a.sexes[i]
                    && c.origin[i] == a.origin[i]
                    && c.ancestry(i)[0] == a.ancestry(i)[0],
                "generation {} member {i} changed",
                c.generation
            );
        }
        assert!(
            c.couples == a.couples,
            "couples of generation {}",
            c.generation
        );
    }
    // And on one thread as on many.
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("pool");
    assert!(
        pool.install(|| run(&l, &larger, 11)) == after,
        "threads change the run"
    );
}

#[test]
fn poisson_children_grow_a_population_and_the_summary_counts_it() {
    let l = lineage_of(&two_groups(3), "uniform");
    let mut world = islands(&l, 0.0, 0, 3);
    world.populations[0].children = Children::Poisson(3.0);
    world.populations[0].size.initial = 1_000_000;
    let cohorts = run(&l, &world, 5);
    let sizes: Vec<usize> = (0..=3).map(|t| cohort(&cohorts, 0, t).len()).collect();
    // About 1.5 times per generation (3 children per 2 adults).
    for w in sizes.windows(2) {
        let ratio = w[1] as f64 / w[0] as f64;
        assert!((1.3..1.7).contains(&ratio), "sizes {sizes:?}");
    }
    let summary = summarise(cohort(&cohorts, 0, 3), &l.genome, &l.alleles);
    assert_eq!(summary.size as usize, sizes[3]);
    assert_eq!(summary.ancestry[0], 1.0);
    let a = l.alleles.find(gene(&l, "skin_1"), "A").expect("A");
    assert_eq!(summary.frequency(a), 1.0);
    // Fixed children per couple, capped at the size.
    world.populations[0].children = Children::Fixed(4);
    world.populations[0].size.initial = 800;
    let cohorts = run(&l, &world, 5);
    assert_eq!(cohort(&cohorts, 0, 1).len(), 800);
}
