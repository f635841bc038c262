//! One child on the MakeHuman mesh (14,677 glTF vertices, 18 shape genes,
//! `region` expression), each next to a plain copy of the same bytes so the
//! ratio is visible (SPEC §9: expression within 3x of copying its bytes):
//!
//! - `express/blend`: `Model::express` with blended normals;
//!   baseline `express/copy_vertex_data`: copying the positions and normals it
//!   writes (2 × 14,677 × 12 bytes) into reused buffers;
//! - `express/recompute`: the same with recomputed, seam-welded normals
//!   (the default);
//! - `glb/write`: encoding the child's GLB (`glb::write`, 634 KB); baseline
//!   `glb/copy_file_bytes`: copying a 634 KB buffer into a reused one.

use std::hint::black_box;
use std::path::{Path, PathBuf};

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use glam::Vec3;
use kindred::describe::express;
use kindred::lineage::Lineage;
use kindred::mesh::assets::{load_assets, model};
use kindred::mesh::glb::{self, GlbContent};
use kindred::mesh::model::Model;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// case1 (six MakeHuman founders, default genome) with `normals =
/// "recompute"` (the default) or `"blend"`.
fn lineage(recompute: bool) -> Lineage {
    let path = root().join("examples/case1.toml");
    let text = std::fs::read_to_string(&path).expect("examples/case1.toml");
    let normals = if recompute { "recompute" } else { "blend" };
    let text = text.replacen(
        "expression = \"region\"",
        &format!("expression = \"region\"\nnormals = \"{normals}\""),
        1,
    );
    kindred::config::load_str(Path::new(&path), &text).expect("case1 loads")
}

struct Child {
    lineage: Lineage,
    model: Model,
    person: usize,
}

fn child(recompute: bool) -> Child {
    let lineage = lineage(recompute);
    let assets = load_assets(&lineage).unwrap_or_else(|_| panic!("founders load"));
    let model = model(&lineage, &assets).expect("model builds");
    // The last individual: a grandchild of four founders.
    let person = lineage.pedigree.persons.len() - 1;
    assert!(!lineage.pedigree.is_founder(person));
    Child {
        lineage,
        model,
        person,
    }
}

fn bench(c: &mut Criterion) {
    let blend = child(false);
    let recompute = child(true);
    let family = blend.lineage.breed();
    let phenotype = express(&blend.lineage, &family.genotypes[blend.person]);
    assert_eq!(phenotype.shapes.len(), 18, "18 shape genes");
    let n = blend.model.vertex_count();
    assert!(n > 14_000, "the MakeHuman mesh");

    let mut pos: Vec<Vec3> = Vec::new();
    let mut nor: Vec<Vec3> = Vec::new();
    let vertex_bytes = (2 * n * std::mem::size_of::<Vec3>()) as u64;

    let mut group = c.benchmark_group("express");
    group.throughput(Throughput::Bytes(vertex_bytes));
    group.bench_function("copy_vertex_data", |b| {
        let (src_p, src_n) = blend.model.founder(0);
        b.iter(|| {
            pos.clear();
            pos.extend_from_slice(black_box(src_p));
            nor.clear();
            nor.extend_from_slice(black_box(src_n));
            black_box((&pos, &nor));
        })
    });
    group.bench_function("blend", |b| {
        b.iter(|| {
            blend.model.express(
                phenotype.sex,
                black_box(&phenotype.shapes),
                &blend.lineage.alleles,
                &mut pos,
                &mut nor,
            );
            black_box((&pos, &nor));
        })
    });
    group.bench_function("recompute", |b| {
        b.iter(|| {
            recompute.model.express(
                phenotype.sex,
                black_box(&phenotype.shapes),
                &recompute.lineage.alleles,
                &mut pos,
                &mut nor,
            );
            black_box((&pos, &nor));
        })
    });
    group.finish();

    // Its normals alone, from the expressed positions.
    recompute.model.express(
        phenotype.sex,
        &phenotype.shapes,
        &recompute.lineage.alleles,
        &mut pos,
        &mut nor,
    );
    let mut group = c.benchmark_group("normals");
    group.throughput(Throughput::Bytes(vertex_bytes / 2));
    group.bench_function("recompute", |b| {
        b.iter(|| {
            recompute.model.faces().recompute(black_box(&pos), &mut nor);
            black_box(&nor);
        })
    });
    group.finish();

    // The GLB of the same child.
    blend.model.express(
        phenotype.sex,
        &phenotype.shapes,
        &blend.lineage.alleles,
        &mut pos,
        &mut nor,
    );
    let extras =
        serde_json::json!({ "kindred": { "id": "bench", "sex": "female", "generation": 2 } });
    let colours = [(0usize, [0.5f32, 0.4, 0.3, 1.0])];
    let content = GlbContent {
        topology: &blend.model.topology,
        positions: &pos,
        normals: &nor,
        name: "bench",
        extras: &extras,
        colours: &colours,
        rig: None,
    };
    let mut bytes = Vec::new();
    glb::write(&content, &mut bytes);
    let file_bytes = bytes.len();
    assert!(file_bytes > 600_000, "a MakeHuman GLB is about 634 KB");
    let source = bytes.clone();

    let mut group = c.benchmark_group("glb");
    group.throughput(Throughput::Bytes(file_bytes as u64));
    group.bench_function("copy_file_bytes", |b| {
        b.iter(|| {
            bytes.clear();
            bytes.extend_from_slice(black_box(&source));
            black_box(&bytes);
        })
    });
    group.bench_function("write", |b| {
        b.iter(|| {
            glb::write(black_box(&content), &mut bytes);
            black_box(&bytes);
        })
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
