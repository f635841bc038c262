//! Expression on the mesh, checked by numbers: self-crosses reproduce the
//! founder, sex adaptation on a synthetic mesh with a known answer, the
//! paper's landmark falloff, the hidden wide chin of case study 2 measured on
//! the geometry, and normals.

use std::collections::HashMap;

use glam::Vec3;
use kindred::genetics::expression::{ShapeExpression, express_shape};
use kindred::genetics::{GeneIndex, GeneKind, Sex};
use kindred::lineage::{LandmarkAt, Lineage, RegionSource};
use kindred::mesh::assets::{load_assets, model};
use kindred::mesh::model::{Model, ModelInputs};
use kindred::mesh::{MeshFile, Primitive, Topology};

use crate::support::{assert_binomial, lineage, lineage_str, person, read};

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
    MeshFile {
        topology: Topology {
            primitives: vec![Primitive {
                vertices: 0..positions.len(),
                indices,
                uvs: Some(uvs),
                material: Some(0),
            }],
            materials: vec![material],
        },
        positions,
        normals: None,
        warnings: Vec::new(),
    }
}

/// A deterministic offset in [-amp, amp]^3 per (founder, vertex).
fn jitter(seed: u32, v: usize, amp: f32) -> Vec3 {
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

fn mean(meshes: &[&MeshFile]) -> Vec<Vec3> {
    let n = meshes[0].positions.len();
    (0..n)
        .map(|v| meshes.iter().map(|m| m.positions[v]).sum::<Vec3>() / meshes.len() as f32)
        .collect()
}

/// Shape expressions of a genotype homozygous for `founder`'s alleles.
fn homozygous(l: &Lineage, founder: &str) -> Vec<(GeneIndex, ShapeExpression)> {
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

fn founder_sex(l: &Lineage, id: &str) -> Sex {
    match l.pedigree.persons[person(l, id)].kind {
        kindred::genetics::pedigree::PersonKind::Founder { sex, .. } => sex,
        _ => panic!("{id} is not a founder"),
    }
}

fn bbox_diagonal(p: &[Vec3]) -> f32 {
    let lo = p.iter().fold(Vec3::splat(f32::INFINITY), |a, b| a.min(*b));
    let hi = p
        .iter()
        .fold(Vec3::splat(f32::NEG_INFINITY), |a, b| a.max(*b));
    (hi - lo).length()
}

fn real_model(l: &Lineage) -> Model {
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

const SYNTHETIC_HEAD: &str = r#"
[lineage]
name = "synthetic"
seed = 11
genome = "genome.toml"

[dominance]
mode = "complete"
"#;

const SYNTHETIC_PEOPLE: &str = r#"
[[founder]]
id = "m1"
sex = "male"
mesh = "m1.glb"
dominant = ["nose"]
colour = { skin_1 = ["A", "A"] }

[[founder]]
id = "m2"
sex = "male"
mesh = "m2.glb"
recessive = ["nose"]
colour = { skin_1 = ["a", "a"] }

[[founder]]
id = "f1"
sex = "female"
mesh = "f1.glb"
recessive = ["nose"]
colour = { skin_1 = ["a", "a"] }

[[founder]]
id = "f2"
sex = "female"
mesh = "f2.glb"
dominant = ["nose"]
colour = { skin_1 = ["A", "a"] }

[[couple]]
father = "m1"
mother = "f1"
children = [{ id = "daughter", sex = "female" }]

[[couple]]
father = "m2"
mother = "f2"
children = [{ id = "son", sex = "male" }]
"#;

struct Synthetic {
    lineage: Lineage,
    model: Model,
    /// m1, m2, f1, f2.
    founders: Vec<MeshFile>,
    female_average: Vec<Vec3>,
    male_average: Vec<Vec3>,
}

/// Four founders (two of each sex) on a 9 x 3 grid, one `nose` zone around
/// vertex 0 of the given radius, the given `[mesh]` table.
fn synthetic(mesh_table: &str) -> Synthetic {
    let text = format!("{SYNTHETIC_HEAD}\n{mesh_table}\n{SYNTHETIC_PEOPLE}");
    let l = lineage_str("tests/lineages/mesh/synthetic.toml", &text);
    let base = grid(9, 3, false);
    let founders = vec![
        grid_founder(&base, Sex::Male, 1),
        grid_founder(&base, Sex::Male, 2),
        grid_founder(&base, Sex::Female, 3),
        grid_founder(&base, Sex::Female, 4),
    ];
    let model = synthetic_model(&l, &founders);
    let female_average = mean(&[&founders[2], &founders[3]]);
    let male_average = mean(&[&founders[0], &founders[1]]);
    Synthetic {
        lineage: l,
        model,
        founders,
        female_average,
        male_average,
    }
}

/// The model of the synthetic lineage on founders m1, m2, f1, f2.
fn synthetic_model(l: &Lineage, founders: &[MeshFile]) -> Model {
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

/// The expressed mesh of a bred child of the synthetic lineage.
fn child(s: &Synthetic, id: &str) -> (Sex, Vec<Vec3>, Vec<Vec3>) {
    let family = s.lineage.breed();
    let p = person(&s.lineage, id);
    let phenotype = kindred::describe::express(&s.lineage, &family.genotypes[p]);
    let (mut pos, mut nor) = (Vec::new(), Vec::new());
    s.model.express(
        phenotype.sex,
        &phenotype.shapes,
        &s.lineage.alleles,
        &mut pos,
        &mut nor,
    );
    (phenotype.sex, pos, nor)
}

const R: f32 = 2.6;

/// Moves a mesh rigidly and scales it.
fn moved(mesh: &MeshFile, turn: f32, scale: f32, shift: Vec3) -> MeshFile {
    let rotation = glam::Quat::from_rotation_z(turn.to_radians());
    let mut m = mesh.clone();
    for p in &mut m.positions {
        *p = rotation * (*p * scale) + shift;
    }
    m
}

/// The synthetic lineage with founder `m1` moved rigidly and scaled.
fn synthetic_with_moved_father(s: &Synthetic, turn: f32, scale: f32, shift: Vec3) -> Model {
    let mut founders = s.founders.clone();
    founders[0] = moved(&founders[0], turn, scale, shift);
    synthetic_model(&s.lineage, &founders)
}

#[test]
fn a_daughters_allele_from_her_father_is_expressed_on_the_female_average() {
    let s = synthetic(&format!(
        "[mesh]\nexpression = \"region\"\n\n[region.nose]\nlandmarks = [{{ vertex = 0 }}]\nradius = {R}\n"
    ));
    let (sex, got, normals) = child(&s, "daughter");
    assert_eq!(sex, Sex::Female);
    let nose = s.lineage.genome.gene("nose").expect("nose gene");
    let (zone, feature) = s.model.local_feature(nose, 0).expect("m1's nose feature");
    let fa = &s.female_average;
    // With no `rest` gene there is no global part: the daughter is the female
    // average plus, in the zone, her father's local feature (his nose measured
    // against the male average, in the frame of its surroundings).
    let mut expected = fa.clone();
    for (&(v, w), d) in zone.iter().zip(feature) {
        expected[v as usize] += *d * w;
    }
    for v in 0..got.len() {
        let err = got[v].distance(expected[v]);
        assert!(
            err < 1e-5,
            "vertex {v}: got {:?}, expected female average + weight x father's feature = {:?} (error {err:e})",
            got[v],
            expected[v]
        );
    }
    let inside = zone.len();
    assert!(
        inside >= 3 && got.len() - inside >= 3,
        "fixture: {inside} vertices in the zone of {}",
        got.len()
    );
    // The feature is his: close to his displacement from the male average
    // (the founders are not moved against each other here, so the frame is
    // nearly the identity), and far from nothing.
    let ma = &s.male_average;
    let m1 = &s.founders[0].positions;
    for (&(v, _), d) in zone.iter().zip(feature) {
        let raw = m1[v as usize] - ma[v as usize];
        assert!(
            d.distance(raw) < 0.05,
            "vertex {v}: feature {d:?} far from father - male average {raw:?}"
        );
    }
    assert!(
        feature.iter().any(|d| d.length() > 0.05),
        "fixture: the father's feature is too small to test"
    );
    for (v, n) in normals.iter().enumerate() {
        assert!(
            (n.length() - 1.0).abs() < 1e-5,
            "normal {v} has length {}",
            n.length()
        );
    }
}

/// A local feature follows the surface it sits on: moving, turning and
/// scaling the father's whole mesh changes nothing of his daughter.
#[test]
fn a_local_feature_does_not_carry_where_its_founder_stands() {
    let s = synthetic(&format!(
        "[mesh]\nexpression = \"region\"\n\n[region.nose]\nlandmarks = [{{ vertex = 0 }}]\nradius = {R}\n"
    ));
    let nose = s.lineage.genome.gene("nose").expect("nose gene");
    let (_, before) = s.model.local_feature(nose, 0).expect("feature");
    let moved = synthetic_with_moved_father(&s, 7.0, 1.06, Vec3::new(0.8, -1.5, 0.3));
    let (_, after) = moved.local_feature(nose, 0).expect("feature");
    let worst = before
        .iter()
        .zip(after)
        .map(|(a, b)| a.distance(*b))
        .fold(0f32, f32::max);
    // The averages move with him (he is one of two males), so the feature
    // changes by how much the male average changed shape, not by the move:
    // compare with what the move itself would have added.
    let raw_move = 0.8f32.hypot(1.5);
    assert!(
        worst < 0.1 * raw_move,
        "the father's nose feature changed by {worst} when he moved by {raw_move}"
    );
}

#[test]
fn landmark_mode_moves_exactly_the_vertices_in_the_sphere_by_the_linear_falloff() {
    let s = synthetic(&format!(
        "[mesh]\nexpression = \"landmark\"\n\n[region.nose]\nlandmarks = [{{ vertex = 0 }}]\nradius = {R}\n"
    ));
    let nose = s.lineage.genome.gene("nose").expect("nose gene");
    let mut moved_sets = Vec::new();
    // The daughter expresses her father m1's allele; the son his mother f2's.
    for (id, sex, average, allele_founder) in [
        ("daughter", Sex::Female, &s.female_average, 0usize),
        ("son", Sex::Male, &s.male_average, 3usize),
    ] {
        let (got_sex, got, _) = child(&s, id);
        assert_eq!(got_sex, sex);
        // v: the allele's local displacement at the landmark (vertex 0).
        let (zone, feature) = s
            .model
            .local_feature(nose, allele_founder)
            .expect("feature");
        let k = zone
            .iter()
            .position(|&(v, _)| v == 0)
            .expect("landmark in zone");
        let shift = feature[k];
        assert!(shift.length() > 0.05, "fixture: the landmark hardly moves");
        let mut moved = Vec::new();
        for v in 0..got.len() {
            let d = average[v].distance(average[0]);
            assert!(
                (d - R).abs() > 1e-3,
                "fixture: vertex {v} sits on the sphere"
            );
            let expected = if d < R {
                moved.push(v);
                average[v] + shift * ((R - d) / R)
            } else {
                average[v]
            };
            let err = got[v].distance(expected);
            assert!(
                err < 1e-5,
                "{id}: vertex {v} at distance {d:.4} of the landmark (R = {R}): got {:?}, expected {expected:?} (error {err:e})",
                got[v]
            );
            if d >= R {
                assert_eq!(
                    got[v], average[v],
                    "{id}: vertex {v} outside the sphere moved"
                );
            }
        }
        assert!(
            moved.len() >= 3 && moved.len() < got.len() / 2,
            "fixture: {} moved",
            moved.len()
        );
        moved_sets.push(moved);
    }
    assert_ne!(
        moved_sets[0], moved_sets[1],
        "fixture: the sphere should hold different vertices on the female and the male average"
    );
}

// -------------------------------------------------- 5. the hidden wide chin

/// The vertices of the `chin_width` zone: within the radius of one of its
/// landmarks, snapped on the mean of the two sex averages as kindred does.
fn chin_zone(l: &Lineage, m: &Model) -> Vec<usize> {
    let gene = l.genome.gene("chin_width").expect("chin_width gene");
    let region = l
        .mesh
        .regions
        .iter()
        .find(|r| r.gene == gene)
        .expect("chin region");
    let RegionSource::Landmarks(defs) = &region.source else {
        panic!("chin_width has no landmarks")
    };
    let reference: Vec<Vec3> = m
        .average(Sex::Female)
        .iter()
        .zip(m.average(Sex::Male))
        .map(|(a, b)| (*a + *b) * 0.5)
        .collect();
    let centres: Vec<(Vec3, f32)> = defs
        .iter()
        .map(|def| {
            let v = match def.at {
                LandmarkAt::Vertex(v) => v as usize,
                LandmarkAt::Position(p) => {
                    let p = Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32);
                    kindred::mesh::regions::nearest(&reference, p).expect("a vertex") as usize
                }
            };
            (reference[v], def.radius as f32)
        })
        .collect();
    (0..reference.len())
        .filter(|&v| centres.iter().any(|(c, r)| reference[v].distance(*c) < *r))
        .collect()
}

/// Largest distance between two meshes over some vertices.
fn max_distance(a: &[Vec3], b: &[Vec3], over: &[usize]) -> f32 {
    over.iter()
        .map(|&v| a[v].distance(b[v]))
        .fold(0f32, f32::max)
}

fn with_chin(
    l: &Lineage,
    shapes: &[(GeneIndex, ShapeExpression)],
    chin: GeneIndex,
    founder: &str,
) -> Vec<(GeneIndex, ShapeExpression)> {
    let a = l.alleles.find(chin, founder).expect("a chin allele");
    shapes
        .iter()
        .map(|&(g, e)| {
            if g == chin {
                (g, express_shape(&l.alleles, l.dominance[g], [a, a]))
            } else {
                (g, e)
            }
        })
        .collect()
}

fn case2_with_seed(text: &str, seed: u64) -> Lineage {
    assert!(
        text.contains("seed = 7\n"),
        "examples/case2.toml no longer has 'seed = 7'"
    );
    let replaced = text.replacen("seed = 7\n", &format!("seed = {seed}\n"), 1);
    lineage_str("examples/case2.toml", &replaced)
}

/// Wade's recessive wide chin, hidden in tom and rosa, shows in about a
/// quarter of their children. "Shows" is decided on the expressed mesh: the
/// child's chin zone coincides with the same child carrying wade's chin
/// (closer than half the distance between wade's chin and any other
/// founder's), never from the chin genotype, which is then checked to be
/// wade/wade exactly when the chin shows.
#[test]
fn the_hidden_wide_chin_returns_in_a_quarter_of_tom_and_rosas_children() {
    let text = read("examples/case2.toml");
    let base = case2_with_seed(&text, 7);
    let m = real_model(&base);
    let chin = base.genome.gene("chin_width").expect("chin gene");
    let zone = chin_zone(&base, &m);
    assert!(zone.len() > 100, "chin zone of {} vertices", zone.len());
    let founders = ["bruno", "lena", "otto", "greta", "wade", "rosa"];

    // How far wade's chin is from every other founder's, on each sex, with
    // the rest of a fixed genotype held equal.
    let (mut pos, mut nor, mut other) = (Vec::new(), Vec::new(), Vec::new());
    let mut separation = f32::INFINITY;
    for sex in [Sex::Female, Sex::Male] {
        let background = homozygous(&base, "otto");
        m.express(
            sex,
            &with_chin(&base, &background, chin, "wade"),
            &base.alleles,
            &mut pos,
            &mut nor,
        );
        for id in founders.iter().filter(|&&f| f != "wade") {
            m.express(
                sex,
                &with_chin(&base, &background, chin, id),
                &base.alleles,
                &mut other,
                &mut nor,
            );
            separation = separation.min(max_distance(&pos, &other, &zone));
        }
    }
    assert!(
        separation > 1e-3,
        "wade's chin differs from another founder's by only {separation} m"
    );

    let (mut n, mut wide) = (0u64, 0u64);
    let (mut max_wide, mut min_narrow) = (0f32, f32::INFINITY);
    let mut seed = 1000u64;
    while n < 2000 {
        seed += 1;
        let l = case2_with_seed(&text, seed);
        let family = l.breed();
        let (tom, rosa) = (person(&l, "tom"), person(&l, "rosa"));
        let couple = l
            .pedigree
            .couples
            .iter()
            .find(|c| c.father == tom && c.mother == rosa)
            .expect("tom x rosa");
        for &c in &couple.children {
            let phenotype = kindred::describe::express(&l, &family.genotypes[c]);
            m.express(
                phenotype.sex,
                &phenotype.shapes,
                &l.alleles,
                &mut pos,
                &mut nor,
            );
            let as_wade = with_chin(&l, &phenotype.shapes, chin, "wade");
            m.express(phenotype.sex, &as_wade, &l.alleles, &mut other, &mut nor);
            let off = max_distance(&pos, &other, &zone);
            let shows = off < separation / 2.0;
            let [a, b] = family.genotypes[c].pair(chin);
            let wade_wade = l.alleles.label(a) == "wade" && l.alleles.label(b) == "wade";
            assert_eq!(
                shows,
                wade_wade,
                "seed {seed}, {}: chin zone {off:e} m from wade's chin (threshold {:e}), but genotype {}/{}",
                l.pedigree.persons[c].id,
                separation / 2.0,
                l.alleles.label(a),
                l.alleles.label(b)
            );
            if shows {
                max_wide = max_wide.max(off);
            } else {
                min_narrow = min_narrow.min(off);
            }
            n += 1;
            wide += u64::from(shows);
        }
    }
    eprintln!(
        "wide chin: {wide}/{n} = {:.4} (seeds 1001..={seed}); chin zone ({} vertices) off wade's chin: shown <= {max_wide:e} m, hidden >= {min_narrow:e} m; wade vs the nearest other chin {separation:e} m",
        wide as f64 / n as f64,
        zone.len()
    );
    assert_binomial("tom x rosa children showing the wide chin", wide, n, 0.25);
}

// ------------------------------------------------------------- 8. normals

/// Groups of vertices that coincide (bit for bit) in every founder.
fn coincident_groups(founders: &[&[Vec3]]) -> Vec<Vec<usize>> {
    let mut by_key: HashMap<[u32; 3], Vec<usize>> = HashMap::new();
    for (v, p) in founders[0].iter().enumerate() {
        by_key
            .entry(p.to_array().map(f32::to_bits))
            .or_default()
            .push(v);
    }
    let mut groups: Vec<Vec<usize>> = by_key
        .into_values()
        .filter(|g| g.len() > 1)
        .filter(|g| founders.iter().all(|f| g.iter().all(|&v| f[v] == f[g[0]])))
        .collect();
    groups.sort();
    groups
}

fn check_normals(l: &Lineage, m: &Model, require_welded: bool) -> (usize, f32) {
    let founders: Vec<&[Vec3]> = (0..l.pedigree.persons.len())
        .filter(|&p| l.pedigree.is_founder(p))
        .map(|p| m.founder(p).0)
        .collect();
    let groups = coincident_groups(&founders);
    assert!(
        groups.len() > 50,
        "the MakeHuman mesh should have UV-seam splits, found {}",
        groups.len()
    );
    let family = l.breed();
    let (mut pos, mut nor) = (Vec::new(), Vec::new());
    let mut worst_seam = 0f32;
    for p in 0..l.pedigree.persons.len() {
        if l.pedigree.is_founder(p) {
            continue;
        }
        let id = &l.pedigree.persons[p].id;
        let phenotype = kindred::describe::express(l, &family.genotypes[p]);
        m.express(
            phenotype.sex,
            &phenotype.shapes,
            &l.alleles,
            &mut pos,
            &mut nor,
        );
        assert_eq!(nor.len(), pos.len());
        for (v, n) in nor.iter().enumerate() {
            assert!(
                (n.length() - 1.0).abs() < 1e-5,
                "{id}: normal {v} {n:?} has length {}",
                n.length()
            );
        }
        for g in &groups {
            for &v in &g[1..] {
                let diff = (nor[v] - nor[g[0]]).length();
                worst_seam = worst_seam.max(diff);
                if require_welded {
                    assert!(
                        diff <= 1e-6,
                        "{id}: vertices {} and {v} coincide but their normals differ by {diff:e} ({:?} vs {:?}): a visible seam",
                        g[0],
                        nor[g[0]],
                        nor[v]
                    );
                }
            }
        }
    }
    (groups.len(), worst_seam)
}

#[test]
fn recomputed_normals_are_unit_and_welded_across_uv_seams() {
    // The default.
    let l = lineage("examples/case2.toml");
    let m = real_model(&l);
    let (groups, worst) = check_normals(&l, &m, true);
    eprintln!("recompute: {groups} seam groups, worst normal difference {worst:e}");
}

#[test]
fn blended_normals_are_unit_length() {
    let text = read("examples/case2.toml");
    let replaced = text.replacen(
        "expression = \"region\"\n",
        "expression = \"region\"\nnormals = \"blend\"\n",
        1,
    );
    assert_ne!(replaced, text);
    let l = lineage_str("examples/case2.toml", &replaced);
    let m = real_model(&l);
    let (groups, worst) = check_normals(&l, &m, false);
    eprintln!("blend: {groups} seam groups, worst normal difference across a seam {worst:e}");
}
