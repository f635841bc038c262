//! `kindred cross` in process: children per second for the table and for
//! `--json` (written to a sink), on `examples/case2.toml`'s tom x rosa
//! (default genome, 23 genes), with rayon's default threads. Goal (SPEC §9):
//! at least 5 M/s for the table and 1 M/s for JSON, end to end; the timed
//! `kindred cross` runs of docs/performance.md add start-up and a real stdout.

use std::path::Path;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use kindred::commands::{CrossOptions, cross};

fn bench(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/case2.toml");
    let lineage = kindred::config::load(&path).expect("case2 loads");
    let mut group = c.benchmark_group("cross");
    group.sample_size(10);
    for (name, count, json) in [("table", 2_000_000, false), ("json", 500_000, true)] {
        let options = CrossOptions {
            father: "tom".into(),
            mother: "rosa".into(),
            count,
            json,
        };
        group.throughput(Throughput::Elements(count));
        group.bench_function(name, |b| {
            b.iter(|| cross(&lineage, &options, &mut std::io::sink()).expect("cross"))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
