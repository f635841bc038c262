//! Populations: the genotypes of 10^6 individuals per generation over 20
//! generations (two populations of 500,000 exchanging 1% each way from
//! generation 5), with each cohort summarised as `kindred report` does, on
//! every core. Goal (issue 12): under 10 s on this machine's 2 cores.
//! Peak memory is measured on a CLI run (docs/performance.md).

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use kindred::genetics::population::summary::summarise;
use kindred::genetics::population::{
    Children, Founders, Mating, Migration, Mutation, Population, Size, World, simulate,
};

/// Homozygous founders of two groups, one of each sex per group.
const LINEAGE: &str = r#"
[lineage]
name = "bench"
seed = 1

[[founder]]
id = "nm"
sex = "male"
colour = { skin_1 = ["A", "A"], skin_2 = ["B", "B"], eye_1 = ["E", "E"], eye_2 = ["F", "F"] }

[[founder]]
id = "nf"
sex = "female"
colour = { skin_1 = ["A", "a"], skin_2 = ["B", "B"], eye_1 = ["E", "e"], eye_2 = ["F", "F"] }

[[founder]]
id = "sm"
sex = "male"
colour = { skin_1 = ["a", "a"], skin_2 = ["b", "B"], eye_1 = ["e", "e"], eye_2 = ["f", "f"] }

[[founder]]
id = "sf"
sex = "female"
colour = { skin_1 = ["a", "a"], skin_2 = ["b", "b"], eye_1 = ["e", "e"], eye_2 = ["f", "F"] }
"#;

const PER_POPULATION: u32 = 500_000;
const GENERATIONS: u32 = 20;

fn bench(c: &mut Criterion) {
    let lineage = kindred::config::load_str(Path::new("bench.toml"), LINEAGE).expect("valid");
    let family = lineage.breed();
    let people = |ids: [&str; 2]| Founders::Pool {
        pool: ids
            .iter()
            .map(|id| lineage.person(id).expect("id"))
            .collect(),
        count: PER_POPULATION,
    };
    let population = |name: &str, founders| Population {
        name: name.into(),
        founders,
        size: Size {
            initial: PER_POPULATION,
            growth: 0.0,
        },
        generations: GENERATIONS,
        mating: Mating::Random,
        children: Children::Fill,
        joins: Vec::new(),
        mutation: Mutation::default(),
    };
    let route = |from, to| Migration {
        from,
        to,
        rate: 0.01,
        start: 5,
    };
    let world = World {
        populations: vec![
            population("north", people(["nm", "nf"])),
            population("south", people(["sm", "sf"])),
        ],
        migrations: vec![route(0, 1), route(1, 0)],
    };
    let mut group = c.benchmark_group("population");
    group.sample_size(10);
    group.throughput(Throughput::Elements(u64::from(
        2 * PER_POPULATION * GENERATIONS,
    )));
    group.bench_function("1e6_x_20_generations", |b| {
        b.iter(|| {
            let mut people = 0usize;
            let mut alleles = lineage.alleles.clone();
            simulate(
                &world,
                &lineage.genome,
                &mut alleles,
                &family,
                1,
                |cohort, table| {
                    people += cohort.len();
                    black_box(summarise(cohort, &lineage.genome, table));
                },
            );
            assert_eq!(
                people,
                2 * PER_POPULATION as usize * (GENERATIONS as usize + 1)
            );
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
