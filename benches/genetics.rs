//! Children's genotypes per second for the default 23-gene genome, one core.
//!
//! (a) fecundation from a couple's pools (`CouplePools::child`, the lineage
//! path), (b) a child from fresh meioses (`fresh_child`, `kindred cross`),
//! (c) one meiosis (four gametes). Goal (SPEC §9): >= 10 million genotypes/s.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use kindred::genetics::family::{CouplePools, fresh_child};
use kindred::genetics::meiosis::meiosis;
use kindred::genetics::{GametePool, Sex};
use kindred::seed::rng_for;

/// Two heterozygous F1 parents on the default genome.
const LINEAGE: &str = r#"
[lineage]
name = "bench"
seed = 1

[[founder]]
id = "p"
sex = "male"
colour = { skin_1 = ["A", "A"], skin_2 = ["B", "B"], eye_1 = ["E", "E"], eye_2 = ["F", "F"] }

[[founder]]
id = "q"
sex = "female"
colour = { skin_1 = ["a", "a"], skin_2 = ["b", "b"], eye_1 = ["e", "e"], eye_2 = ["f", "f"] }

[[couple]]
father = "p"
mother = "q"
children = [{ id = "son", sex = "male" }, { id = "daughter", sex = "female" }]
"#;

const BATCH: u64 = 10_000;

fn bench(c: &mut Criterion) {
    let lineage = kindred::config::load_str(Path::new("bench.toml"), LINEAGE).expect("valid");
    let genome = &lineage.genome;
    let alleles = &lineage.alleles;
    let family = lineage.breed();
    let father = &family.genotypes[lineage.person("son").expect("son")];
    let mother = &family.genotypes[lineage.person("daughter").expect("daughter")];
    assert_eq!(genome.len(), 23);

    let pools = CouplePools::new(genome, 1, ("son", father), ("daughter", mother), 32);
    let mut group = c.benchmark_group("genotypes");
    group.throughput(Throughput::Elements(BATCH));

    group.bench_function("pools_child", |b| {
        let mut rng = rng_for(1, &["bench pools"]);
        b.iter(|| {
            for _ in 0..BATCH {
                black_box(pools.child(genome, alleles, &mut rng, None));
            }
        })
    });
    group.bench_function("pools_child_of_sex", |b| {
        let mut rng = rng_for(1, &["bench pools sex"]);
        b.iter(|| {
            for i in 0..BATCH {
                let sex = if i % 2 == 0 { Sex::Male } else { Sex::Female };
                black_box(pools.child(genome, alleles, &mut rng, Some(sex)));
            }
        })
    });
    group.bench_function("fresh_child", |b| {
        let mut rng = rng_for(1, &["bench fresh"]);
        let mut scratch = [GametePool::new(genome), GametePool::new(genome)];
        b.iter(|| {
            for _ in 0..BATCH {
                black_box(fresh_child(genome, father, mother, &mut rng, &mut scratch));
            }
        })
    });
    group.bench_function("meiosis", |b| {
        let mut rng = rng_for(1, &["bench meiosis"]);
        let mut pool = GametePool::new(genome);
        b.iter(|| {
            for _ in 0..BATCH {
                pool.clear();
                meiosis(genome, father, &mut rng, &mut pool);
                black_box(pool.get(3));
            }
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
