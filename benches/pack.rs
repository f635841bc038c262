//! Crowd-pack writing rate: individuals per second into a pack part.
//!
//! - `pack/nodes_10000`: morph weights and node JSON of 10,000 individuals
//!   (case1's people over and over; 166 targets) and the part's GLB, shared
//!   mesh and targets included;
//! - `pack/targets`: building the shared part (`Pack::new`: the keys of
//!   everyone, then the targets with their recomputed normal deltas), once
//!   per lineage.

use std::hint::black_box;
use std::path::PathBuf;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use kindred::mesh::assets::{load_assets, model};
use kindred::pack::writer::{Part, node};
use kindred::pack::{PART_SIZE, Pack, terms};
use serde_json::json;

const NODES: usize = 10_000;

fn bench(c: &mut Criterion) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("examples/case1.toml");
    let lineage = kindred::config::load(&path).expect("case1 loads");
    let assets = load_assets(&lineage).unwrap_or_else(|_| panic!("founders load"));
    let model = model(&lineage, &assets).expect("model builds");
    let family = lineage.breed();
    let people = lineage.pedigree.persons.len();

    let mut g = c.benchmark_group("pack");
    g.sample_size(10);
    g.bench_function("targets", |b| {
        b.iter(|| {
            black_box(
                Pack::new(&lineage, &model, &family, PART_SIZE)
                    .morphs
                    .targets
                    .len(),
            )
        })
    });
    let pack = Pack::new(&lineage, &model, &family, PART_SIZE);
    let part = pack.part(&lineage, &model, &family, 0);
    let extras = json!({ "kindred": { "id": "x", "sex": "female", "generation": 3, "father": "a", "mother": "b" } });
    let colours = [(0usize, [0.5f32, 0.4, 0.3, 1.0])];
    let mut bytes = Vec::new();
    g.throughput(Throughput::Elements(NODES as u64));
    g.bench_function("nodes_10000", |b| {
        b.iter(|| {
            let mut nodes = Part::default();
            for i in 0..NODES {
                let p = i % people;
                let weights = part.weights(&terms(&lineage, &model, &family, p));
                let id = format!("{}_{i}", lineage.pedigree.persons[p].id);
                nodes.add(&colours, &node(&id, &weights, &extras));
            }
            nodes.write(&model.topology, &part.morphs, &part.names, &mut bytes);
            black_box(bytes.len())
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
