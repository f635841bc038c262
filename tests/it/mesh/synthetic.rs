//! A synthetic head with a known answer: sex adaptation, a local feature
//! that does not carry where its founder stands, the landmark falloff.

use super::*;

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
    let founders = four_grid_founders();
    let model = four_founder_model(&l, &founders);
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
    four_founder_model(&s.lineage, &founders)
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
