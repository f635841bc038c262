//! Children's genotypes per second for the default 23-gene genome, one core.
//!
//! (a) a child from a fresh meiosis of each parent (`family::child`: how a
//! lineage breeds each child and how `kindred cross` makes its children),
//! without and with a requested sex, given the stream; (b) the same with
//! the child's named stream seeded per child, as `breed` does; (c) the
//! same conception written into reused flat storage, as populations breed
//! (`child_flat`); (d) one meiosis on masks, and one written out as four
//! gametes.
//! Goal (SPEC §9): >= 10 million genotypes/s.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use kindred::genetics::family::{Conception, child};
use kindred::genetics::meiosis::{BitSource, Tetrad, meiosis, meiosis_masks};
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

    let parents = (father, mother);
    let mut group = c.benchmark_group("genotypes");
    group.throughput(Throughput::Elements(BATCH));

    group.bench_function("child", |b| {
        let mut rng = rng_for(1, &["bench child"]);
        let mut scratch = Conception::new(genome);
        b.iter(|| {
            for _ in 0..BATCH {
                black_box(child(
                    genome,
                    alleles,
                    parents,
                    &mut rng,
                    None,
                    &mut scratch,
                ));
            }
        })
    });
    group.bench_function("child_of_sex", |b| {
        let mut rng = rng_for(1, &["bench child sex"]);
        let mut scratch = Conception::new(genome);
        b.iter(|| {
            for i in 0..BATCH {
                let sex = if i % 2 == 0 { Sex::Male } else { Sex::Female };
                black_box(child(
                    genome,
                    alleles,
                    parents,
                    &mut rng,
                    Some(sex),
                    &mut scratch,
                ));
            }
        })
    });
    group.bench_function("child_named_stream", |b| {
        let names: Vec<String> = (0..BATCH).map(|i| format!("child_{i}")).collect();
        let mut scratch = Conception::new(genome);
        b.iter(|| {
            for name in &names {
                let mut rng = rng_for(1, &["child", name]);
                black_box(child(
                    genome,
                    alleles,
                    parents,
                    &mut rng,
                    None,
                    &mut scratch,
                ));
            }
        })
    });
    group.bench_function("child_flat", |b| {
        // As populations breed: the conception's masks and the child's
        // alleles written into reused flat storage (no `Genotype` made).
        let mut rng = rng_for(1, &["bench child flat"]);
        let mut scratch = Conception::new(genome);
        let mut alleles_out = vec![0; 2 * genome.len()];
        let mut origins = vec![0u64; 2 * genome.chromosomes.len()];
        let flat = (father.alleles(), mother.alleles());
        b.iter(|| {
            for _ in 0..BATCH {
                scratch.conceive_any(genome, &mut rng);
                scratch.write_child(genome, flat, &mut alleles_out, &mut origins);
                black_box((&alleles_out, &origins));
            }
        })
    });
    group.bench_function("meiosis_masks", |b| {
        let mut rng = rng_for(1, &["bench masks"]);
        let mut tetrads: Vec<Tetrad> = vec![[0; 4]; genome.chromosomes.len()];
        b.iter(|| {
            for _ in 0..BATCH {
                meiosis_masks(genome, &mut rng, &mut BitSource::default(), &mut tetrads);
                black_box(&tetrads);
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
