//! One rigged child of examples/case3.toml (the MakeHuman mesh with the
//! game-engine skeleton of 53 joints, the 52 ARKit face units and three
//! clips), against the same child's surface alone (SPEC §9: a rig and
//! blendshapes add at most the cost of expressing the shape once more):
//!
//! - `rig/express_surface`: `Model::express` (recomputed normals), the
//!   baseline;
//! - `rig/skeleton`: `Model::express_rig` on founders without morph targets
//!   (joints by the regressor, weights, clips retargeted);
//! - `rig/skeleton_and_blendshapes`: `Model::express_rig` with the 52 face
//!   units carried in the zones' frames;
//! - `glb/write_unrigged`, `glb/write_rigged`: encoding the child's GLB
//!   without and with its rig (the bytes of each are printed).

use std::hint::black_box;
use std::path::PathBuf;

use criterion::{Criterion, criterion_group, criterion_main};
use glam::Vec3;
use kindred::describe::express;
use kindred::lineage::Lineage;
use kindred::mesh::assets::{load_assets, model};
use kindred::mesh::glb::{self, GlbContent};
use kindred::mesh::model::Model;
use kindred::mesh::rig::{Animated, RigPose};

fn lineage() -> Lineage {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("examples/case3.toml");
    kindred::config::load(&path).expect("case3 loads")
}

/// case3's model, with or without the founders' morph targets (and the
/// clips' weight channels, which animate them).
fn model_of(lineage: &Lineage, blendshapes: bool) -> Model {
    let mut assets = load_assets(lineage).unwrap_or_else(|_| panic!("founders load"));
    if !blendshapes {
        for mesh in &mut assets.meshes {
            mesh.rig.targets.clear();
            for clip in &mut mesh.rig.clips {
                clip.channels.retain(|c| c.target != Animated::Weights);
            }
            mesh.rig.clips.retain(|c| !c.channels.is_empty());
        }
    }
    model(lineage, &assets).expect("model builds")
}

fn bench(c: &mut Criterion) {
    let l = lineage();
    let full = model_of(&l, true);
    let bare = model_of(&l, false);
    let family = l.breed();
    // The last individual: a grandchild.
    let person = l.pedigree.persons.len() - 1;
    assert!(!l.pedigree.is_founder(person));
    let phenotype = express(&l, &family.genotypes[person]);
    let (mut pos, mut nor): (Vec<Vec3>, Vec<Vec3>) = (Vec::new(), Vec::new());
    let mut pose = RigPose::default();

    let mut group = c.benchmark_group("rig");
    group.bench_function("express_surface", |b| {
        b.iter(|| {
            full.express(
                phenotype.sex,
                &phenotype.shapes,
                &l.alleles,
                &mut pos,
                &mut nor,
            );
            black_box((&pos, &nor));
        })
    });
    full.express(
        phenotype.sex,
        &phenotype.shapes,
        &l.alleles,
        &mut pos,
        &mut nor,
    );
    group.bench_function("skeleton", |b| {
        b.iter(|| {
            bare.express_rig(black_box(&phenotype.shapes), &l.alleles, &pos, &mut pose);
            black_box(&pose);
        })
    });
    group.bench_function("skeleton_and_blendshapes", |b| {
        b.iter(|| {
            full.express_rig(black_box(&phenotype.shapes), &l.alleles, &pos, &mut pose);
            black_box(&pose);
        })
    });
    group.finish();

    let extras = serde_json::json!({ "kindred": { "id": "bench" } });
    let mut group = c.benchmark_group("glb");
    let mut bytes = Vec::new();
    for (name, model) in [
        ("write_unrigged", None),
        ("write_rigged_no_blendshapes", Some(&bare)),
        ("write_rigged", Some(&full)),
    ] {
        let mut pose = RigPose::default();
        if let Some(m) = model {
            m.express_rig(&phenotype.shapes, &l.alleles, &pos, &mut pose);
        }
        let rig = model.and_then(|m| m.rig_content(&pose));
        let content = GlbContent {
            topology: &full.topology,
            positions: &pos,
            normals: &nor,
            name: "bench",
            extras: &extras,
            colours: &[],
            rig: rig.as_ref(),
        };
        glb::write(&content, &mut bytes);
        eprintln!("{name}: {} bytes", bytes.len());
        group.bench_function(name, |b| {
            b.iter(|| {
                glb::write(black_box(&content), &mut bytes);
                black_box(&bytes);
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
