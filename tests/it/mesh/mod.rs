//! Expression on the mesh, checked by numbers: self-crosses reproduce the
//! founder, sex adaptation on a synthetic mesh with a known answer, the
//! paper's landmark falloff, the hidden wide chin of case study 2 measured on
//! the geometry, and normals. Shared helpers and the self-cross here; the
//! synthetic head (sex adaptation, placement, landmark falloff), case 2's
//! chin and normals in their own files.

use std::collections::HashMap;

use glam::Vec3;
use kindred::genetics::expression::{ShapeExpression, express_shape};
use kindred::genetics::{GeneIndex, GeneKind, Sex};
use kindred::lineage::{LandmarkAt, Lineage, RegionSource};
use kindred::mesh::MeshFile;
use kindred::mesh::assets::{load_assets, model};
use kindred::mesh::model::{Model, ModelInputs};

use crate::support::{assert_binomial, lineage, lineage_str, one_primitive, person, read};
mod chin;
mod normals;
pub(crate) mod rig;
mod synthetic;

// ------------------------------------------------------------------ helpers

/// A grid of `cols x rows` vertices (x along columns, y along rows, z = 0,
/// spacing 1) with UVs, one primitive, material "skin"; each quad split into
/// two triangles along the diagonal chosen by `flip`.
pub fn grid(cols: usize, rows: usize, flip: bool) -> MeshFile {
    let mut positions = Vec::new();
    let mut uvs = Vec::new();
    for r in 0..rows {
        for c in 0..cols {
            positions.push(Vec3::new(c as f32, r as f32, 0.0));
            uvs.push([c as f32 / (cols - 1) as f32, r as f32 / (rows - 1) as f32]);
        }
    }
    let mut indices = Vec::new();
    for r in 0..rows - 1 {
        for c in 0..cols - 1 {
            let a = (r * cols + c) as u32;
            let (b, d, e) = (a + 1, a + cols as u32, a + cols as u32 + 1);
            if flip {
                indices.extend([a, b, d, b, e, d]);
            } else {
                indices.extend([a, b, e, a, e, d]);
            }
        }
    }
    let material = gltf_json::Material {
        name: Some("skin".into()),
        ..Default::default()
    };
    one_primitive(positions, uvs, indices, material)
}

/// A deterministic offset in [-amp, amp]^3 per (founder, vertex).
pub(super) fn jitter(seed: u32, v: usize, amp: f32) -> Vec3 {
    let h = |k: u32| {
        let mut x = seed
            .wrapping_mul(0x9E37_79B1)
            .wrapping_add((v as u32).wrapping_mul(0x85EB_CA6B))
            .wrapping_add(k.wrapping_mul(0xC2B2_AE35));
        x ^= x >> 15;
        x = x.wrapping_mul(0x2C1B_3C6D);
        x ^= x >> 12;
        (x % 10_001) as f32 / 5_000.0 - 1.0
    };
    Vec3::new(h(1), h(2), h(3)) * amp
}

/// A founder shape of the grid: males wider (x * 1.5) than females, plus
/// a founder's own deformation everywhere.
pub fn grid_founder(base: &MeshFile, sex: Sex, seed: u32) -> MeshFile {
    let mut m = base.clone();
    for (v, p) in m.positions.iter_mut().enumerate() {
        let scale = match sex {
            Sex::Male => Vec3::new(1.5, 1.1, 1.0),
            Sex::Female => Vec3::ONE,
        };
        *p = *p * scale + jitter(seed, v, 0.15);
    }
    m
}

/// Four founders m1, m2 (male), f1, f2 (female) on one 9 x 3 grid, each
/// jittered by its own seed.
pub fn four_grid_founders() -> Vec<MeshFile> {
    let base = grid(9, 3, false);
    vec![
        grid_founder(&base, Sex::Male, 1),
        grid_founder(&base, Sex::Male, 2),
        grid_founder(&base, Sex::Female, 3),
        grid_founder(&base, Sex::Female, 4),
    ]
}

/// The model of a lineage of founders m1, m2, f1, f2 on `founders`.
pub fn four_founder_model(l: &Lineage, founders: &[MeshFile]) -> Model {
    let sexes = [Sex::Male, Sex::Male, Sex::Female, Sex::Female];
    let inputs = ModelInputs {
        meshes: founders,
        founder_mesh: &[0, 1, 2, 3],
        sexes: &sexes,
        female_average: None,
        male_average: None,
    };
    Model::build(l, &inputs).unwrap_or_else(|p| panic!("model: {p:?}"))
}

pub(super) fn mean(meshes: &[&MeshFile]) -> Vec<Vec3> {
    let n = meshes[0].positions.len();
    (0..n)
        .map(|v| meshes.iter().map(|m| m.positions[v]).sum::<Vec3>() / meshes.len() as f32)
        .collect()
}

/// Shape expressions of a genotype homozygous for `founder`'s alleles.
pub(crate) fn homozygous(l: &Lineage, founder: &str) -> Vec<(GeneIndex, ShapeExpression)> {
    l.genome
        .genes
        .iter()
        .enumerate()
        .filter(|(_, g)| g.kind == GeneKind::Shape)
        .map(|(g, gene)| {
            let a = l
                .alleles
                .find(g, founder)
                .unwrap_or_else(|| panic!("no allele {founder} of {}", gene.name));
            (g, express_shape(&l.alleles, l.dominance[g], [a, a]))
        })
        .collect()
}

pub(crate) fn founder_sex(l: &Lineage, id: &str) -> Sex {
    match l.pedigree.persons[person(l, id)].kind {
        kindred::genetics::pedigree::PersonKind::Founder { sex, .. } => sex,
        _ => panic!("{id} is not a founder"),
    }
}

pub(crate) fn bbox_diagonal(p: &[Vec3]) -> f32 {
    let lo = p.iter().fold(Vec3::splat(f32::INFINITY), |a, b| a.min(*b));
    let hi = p
        .iter()
        .fold(Vec3::splat(f32::NEG_INFINITY), |a, b| a.max(*b));
    (hi - lo).length()
}

pub(super) fn real_model(l: &Lineage) -> Model {
    let assets = load_assets(l).unwrap_or_else(|p| panic!("founders load: {:?}", p[0].problem));
    model(l, &assets).unwrap_or_else(|e| panic!("model builds: {e}"))
}

// ------------------------------------------------------------- 1. self-cross

#[test]
fn a_child_of_a_founder_with_itself_reproduces_the_founder() {
    let l = lineage("examples/case1.toml");
    let m = real_model(&l);
    let (mut pos, mut nor) = (Vec::new(), Vec::new());
    let mut worst = Vec::new();
    for p in 0..l.pedigree.persons.len() {
        if !l.pedigree.is_founder(p) {
            continue;
        }
        let id = l.pedigree.persons[p].id.clone();
        m.express(
            founder_sex(&l, &id),
            &homozygous(&l, &id),
            &l.alleles,
            &mut pos,
            &mut nor,
        );
        let (expected, _) = m.founder(p);
        let diagonal = bbox_diagonal(expected);
        let (v, err) = pos
            .iter()
            .zip(expected)
            .map(|(a, b)| a.distance(*b))
            .enumerate()
            .fold(
                (0, 0f32),
                |best, (v, e)| if e > best.1 { (v, e) } else { best },
            );
        worst.push(format!(
            "{id}: {:.3e} of the diagonal at vertex {v}",
            err / diagonal
        ));
        assert!(
            err < 1e-5 * diagonal,
            "{id} x {id}: vertex {v} is {err:e} away from the founder (diagonal {diagonal}), over 1e-5 of the diagonal"
        );
        // And it is not trivially the average (the founder differs from it).
        let from_average = expected
            .iter()
            .zip(m.average(founder_sex(&l, &id)))
            .map(|(a, b)| a.distance(*b))
            .fold(0f32, f32::max);
        assert!(
            from_average > 1e-3 * diagonal,
            "{id} equals its sex average: the test proves nothing"
        );
    }
    eprintln!("self-cross errors: {}", worst.join("; "));
}

// ------------------------------------------------ synthetic lineage (2 and 3)
