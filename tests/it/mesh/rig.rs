//! Rigged founders on the synthetic grid: a skeleton of four joints (one
//! that drives no vertex), skin weights, two morph targets and a clip,
//! written by kindred's own GLB writer and read back. A founder crossed
//! with itself gets its own skeleton and blendshapes back; a child's joints
//! follow its own body; bad rigs are refused naming the founder, joint or
//! target.

use glam::{Mat3, Mat4, Quat, Vec3};
use kindred::mesh::glb::{self, GlbContent, RigContent, SkinContent};
use kindred::mesh::rig::{
    Animated, Channel, Clip, Delta, InfluenceSet, Influences, Interpolation, Joint, Rig, RigPose,
    Skin, Target,
};

use super::*;
use crate::support::root;

/// The synthetic lineage's `[mesh]`: a nose zone at vertex 0 and `body` as
/// the rest gene.
const MESH: &str = "[mesh]\nexpression = \"region\"\n\n[region.nose]\nlandmarks = [{ vertex = 0 }]\nradius = 2.6\n\n[region.body]\nrest = true\n";

/// Joint columns of the grid (x = 0, 4, 8) and the unweighted tip.
const COLUMNS: [usize; 3] = [0, 4, 8];

/// A grid founder with a rig of its own: joints at its columns' centres
/// (moved a little per founder), turned a little per founder; weights
/// blending linearly between neighbouring joints; targets `smile` (the far
/// end moves up, more for larger seeds) and `blink` (the near end moves in
/// z); a clip `bend` turning the knee and raising `smile`.
pub fn rigged(founder: &MeshFile, seed: u32) -> MeshFile {
    let mut m = founder.clone();
    let cols = 9;
    let column_centre = |c: usize| -> Vec3 {
        let members: Vec<Vec3> = (0..m.positions.len())
            .filter(|v| v % cols == c)
            .map(|v| m.positions[v])
            .collect();
        members.iter().sum::<Vec3>() / members.len() as f32
    };
    let mut bind = Vec::new();
    for (j, &c) in COLUMNS.iter().enumerate() {
        let at = column_centre(c) + jitter(seed, 100 + j, 0.05);
        let turn = Quat::from_rotation_z(0.03 * seed as f32 * (j as f32 + 1.0));
        bind.push(Mat4::from_rotation_translation(turn, at));
    }
    let tip = bind[2] * Mat4::from_translation(Vec3::new(1.0, 0.0, 0.0));
    bind.push(tip);
    let joints = vec![
        Joint {
            name: "hips".into(),
            parent: None,
        },
        Joint {
            name: "knee".into(),
            parent: Some(0),
        },
        Joint {
            name: "foot".into(),
            parent: Some(1),
        },
        Joint {
            name: "tip".into(),
            parent: Some(2),
        },
    ];
    let n = m.positions.len();
    let mut set = InfluenceSet {
        joints: Vec::with_capacity(n),
        weights: Vec::with_capacity(n),
    };
    for v in 0..n {
        let x = (v % cols) as f32 / 4.0; // 0..=2 along the joints
        let j = (x.floor() as u16).min(1);
        let t = x - f32::from(j);
        // Canonical, as kindred reads and writes them: joint 0 where the
        // weight is 0.
        let slot = |joint: u16, w: f32| if w > 0.0 { joint } else { 0 };
        set.joints.push([slot(j, 1.0 - t), slot(j + 1, t), 0, 0]);
        set.weights.push([1.0 - t, t, 0.0, 0.0]);
    }
    let sparse = |pick: &dyn Fn(usize) -> Option<Vec3>| -> Delta {
        let (indices, values) = (0..n)
            .filter_map(|v| pick(v).map(|d| (v as u32, d)))
            .unzip();
        Delta {
            indices: Some(indices),
            values,
        }
    };
    let lift = 0.1 * (1.0 + 0.2 * seed as f32);
    let targets = vec![
        Target {
            name: "smile".into(),
            delta: sparse(&|v| (v % cols >= 6).then(|| Vec3::new(0.0, lift, 0.0))),
        },
        Target {
            name: "blink".into(),
            delta: sparse(&|v| (v % cols <= 1).then(|| Vec3::new(0.0, 0.0, 0.2))),
        },
    ];
    let rest = kindred::mesh::rig::local_transforms(&joints, &bind);
    let knee = rest[1].rotation;
    let bent = knee * Quat::from_rotation_z(std::f32::consts::FRAC_PI_4);
    let clips = vec![Clip {
        name: "bend".into(),
        channels: vec![
            Channel {
                target: Animated::Rotation(1),
                interpolation: Interpolation::Linear,
                times: vec![0.0, 1.0],
                values: [knee.to_array(), bent.to_array()].concat(),
            },
            Channel {
                target: Animated::Weights,
                interpolation: Interpolation::Linear,
                times: vec![0.0, 1.0],
                values: vec![0.0, 0.0, 1.0, 0.0],
            },
        ],
    }];
    m.rig = Rig {
        skin: Some(Skin {
            joints,
            bind,
            influences: Influences { sets: vec![set] },
        }),
        targets,
        clips,
    };
    m
}

/// The four grid founders, rigged.
pub fn four_rigged_founders() -> Vec<MeshFile> {
    four_grid_founders()
        .iter()
        .enumerate()
        .map(|(k, f)| rigged(f, k as u32 + 1))
        .collect()
}

/// A founder's GLB as kindred writes it, with its rig.
pub fn rigged_glb(m: &MeshFile, name: &str) -> Vec<u8> {
    let normals = m
        .normals
        .clone()
        .unwrap_or_else(|| vec![Vec3::Z; m.positions.len()]);
    let rig = &m.rig;
    let names: Vec<String> = rig.targets.iter().map(|t| t.name.clone()).collect();
    let content = RigContent {
        skin: rig.skin.as_ref().map(|s| SkinContent {
            joints: &s.joints,
            bind: &s.bind,
            influences: &s.influences,
        }),
        target_names: &names,
        targets: rig
            .targets
            .iter()
            .map(|t| {
                (
                    t.delta.indices.as_deref().unwrap_or(&[]),
                    t.delta.values.as_slice(),
                )
            })
            .collect(),
        clips: &rig.clips,
    };
    let extras = serde_json::json!({});
    let mut out = Vec::new();
    glb::write(
        &GlbContent {
            topology: &m.topology,
            positions: &m.positions,
            normals: &normals,
            name,
            extras: &extras,
            colours: &[],
            rig: Some(&content),
        },
        &mut out,
    );
    out
}

fn synthetic_rigged() -> (Lineage, Model, Vec<MeshFile>) {
    let text = std::fs::read_to_string(root().join("tests/it/mesh/rig_lineage.toml"))
        .expect("rig lineage");
    let text = text.replace("#MESH-TABLE", MESH);
    let l = lineage_str("tests/lineages/mesh/synthetic.toml", &text);
    let founders = four_rigged_founders();
    let model = four_founder_model(&l, &founders);
    (l, model, founders)
}

fn bind_positions(pose: &RigPose) -> Vec<Vec3> {
    pose.bind.iter().map(|b| b.w_axis.truncate()).collect()
}

#[test]
fn a_rig_survives_kindreds_writer_and_reader() {
    let founders = four_rigged_founders();
    for (k, f) in founders.iter().enumerate() {
        let bytes = rigged_glb(f, &format!("f{k}"));
        let back = glb::read(&bytes).unwrap_or_else(|e| panic!("read back: {}", e.message()));
        let (a, b) = (
            f.rig.skin.as_ref().unwrap(),
            back.rig.skin.as_ref().unwrap(),
        );
        assert_eq!(a.joints, b.joints);
        assert_eq!(a.influences, b.influences);
        for (x, y) in a.bind.iter().zip(&b.bind) {
            assert!(x.abs_diff_eq(*y, 1e-5), "bind {x} read back as {y}");
        }
        assert_eq!(f.rig.targets, back.rig.targets);
        assert_eq!(f.rig.clips.len(), back.rig.clips.len());
        assert_eq!(f.rig.clips[0].channels, back.rig.clips[0].channels);
        assert!(back.warnings.is_empty(), "warnings: {:?}", back.warnings);
    }
}

#[test]
fn a_founder_crossed_with_itself_gets_its_own_skeleton_and_blendshapes_back() {
    let (l, model, founders) = synthetic_rigged();
    let mut pose = RigPose::default();
    let (mut pos, mut nor) = (Vec::new(), Vec::new());
    for (k, id) in ["m1", "m2", "f1", "f2"].iter().enumerate() {
        let shapes = homozygous(&l, id);
        model.express(founder_sex(&l, id), &shapes, &l.alleles, &mut pos, &mut nor);
        assert!(model.express_rig(&shapes, &l.alleles, &pos, &mut pose));
        let diagonal = bbox_diagonal(&founders[k].positions);
        let skin = founders[k].rig.skin.as_ref().unwrap();
        for (j, (got, want)) in bind_positions(&pose).iter().zip(&skin.bind).enumerate() {
            let want_at = want.w_axis.truncate();
            assert!(
                got.distance(want_at) < 1e-5 * diagonal,
                "{id} x {id}: joint {} at {got}, the founder's at {want_at} (diagonal {diagonal})",
                skin.joints[j].name
            );
            let (got_axes, want_axes) = (Mat3::from_mat4(pose.bind[j]), Mat3::from_mat4(*want));
            assert!(
                got_axes.abs_diff_eq(want_axes, 1e-5),
                "{id}: joint {j} has the axes {got_axes}, the founder's are {want_axes}"
            );
        }
        for (t, target) in founders[k].rig.targets.iter().enumerate() {
            let support: Vec<u32> = model.rig().unwrap().supports().nth(t).unwrap().to_vec();
            let dense = |indices: &[u32], values: &[Vec3]| -> Vec<Vec3> {
                let mut out = vec![Vec3::ZERO; pos.len()];
                for (&i, v) in indices.iter().zip(values) {
                    out[i as usize] = *v;
                }
                out
            };
            let got = dense(&support, &pose.targets[t]);
            let want = dense(
                target.delta.indices.as_deref().unwrap(),
                &target.delta.values,
            );
            let worst = got
                .iter()
                .zip(&want)
                .map(|(a, b)| a.distance(*b))
                .fold(0f32, f32::max);
            assert!(
                worst < 1e-5 * diagonal,
                "{id} x {id}: target {} is {worst} off",
                target.name
            );
        }
    }
}

#[test]
fn a_childs_joints_follow_its_own_body() {
    let (l, model, founders) = synthetic_rigged();
    let family = l.breed();
    let mut pose = RigPose::default();
    let (mut pos, mut nor) = (Vec::new(), Vec::new());
    for id in ["daughter", "son"] {
        let p = person(&l, id);
        let phenotype = kindred::describe::express(&l, &family.genotypes[p]);
        model.express(
            phenotype.sex,
            &phenotype.shapes,
            &l.alleles,
            &mut pos,
            &mut nor,
        );
        model.express_rig(&phenotype.shapes, &l.alleles, &pos, &mut pose);
        // Each weighted joint sits at its column's centre as the founders'
        // joints do, within the founders' own offsets from it.
        for (j, &c) in COLUMNS.iter().enumerate() {
            let centre = |p: &[Vec3]| {
                let m: Vec<Vec3> = (0..p.len()).filter(|v| v % 9 == c).map(|v| p[v]).collect();
                m.iter().sum::<Vec3>() / m.len() as f32
            };
            let worst = founders
                .iter()
                .map(|f| {
                    let b = f.rig.skin.as_ref().unwrap().bind[j].w_axis.truncate();
                    b.distance(centre(&f.positions))
                })
                .fold(0f32, f32::max);
            let off = bind_positions(&pose)[j].distance(centre(&pos));
            assert!(
                off <= worst * 1.5 + 1e-4,
                "{id}: joint {j} is {off} from its vertices' centre; the founders' are at most {worst}"
            );
        }
        // The tip (no weights) keeps its body founders' offset from the foot.
        let tip = bind_positions(&pose)[3] - bind_positions(&pose)[2];
        assert!((tip.length() - 1.0).abs() < 1e-3, "{id}: tip offset {tip}");
    }
}

/// A drop folder with the four rigged grid founders and the lineage, each
/// founder's GLB changed by `edit` first.
pub fn rigged_drop(edit: &dyn Fn(usize, &mut MeshFile)) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("temp dir");
    for (k, id) in ["m1", "m2", "f1", "f2"].iter().enumerate() {
        let mut founder = four_rigged_founders().swap_remove(k);
        edit(k, &mut founder);
        std::fs::write(
            dir.path().join(format!("{id}.glb")),
            rigged_glb(&founder, id),
        )
        .expect("founder written");
    }
    std::fs::copy(
        root().join("tests/lineages/mesh/genome.toml"),
        dir.path().join("genome.toml"),
    )
    .expect("genome copied");
    let text = read("tests/it/mesh/rig_lineage.toml").replace("#MESH-TABLE", MESH);
    std::fs::write(dir.path().join("rigged.toml"), text).expect("lineage written");
    dir
}

/// `kindred run` of a rigged drop folder into its `out` folder.
fn run_drop(dir: &tempfile::TempDir) -> (crate::support::Run, std::path::PathBuf) {
    let out = dir.path().join("out");
    let lineage = dir.path().join("rigged.toml");
    let run = crate::support::kindred(&[
        "run",
        lineage.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    (run, out)
}

/// The validator's report of each file, one JSON object per file.
pub(crate) fn validate(files: &[std::path::PathBuf]) -> Vec<serde_json::Value> {
    let output = std::process::Command::new("node")
        .current_dir(root())
        .arg("tests/validator/validate.mjs")
        .args(files)
        .output()
        .expect("node runs (install Node.js and run scripts/setup.sh)");
    let stdout = String::from_utf8_lossy(&output.stdout);
    let reports: Vec<serde_json::Value> = stdout
        .lines()
        .map(|l| serde_json::from_str(l).expect("one JSON line per file"))
        .collect();
    assert_eq!(reports.len(), files.len(), "validator output: {stdout}");
    reports
}

#[test]
fn every_rigged_individual_passes_the_validator_without_warnings() {
    let dir = rigged_drop(&|_, _| {});
    let (run, out) = run_drop(&dir);
    assert_eq!(run.code, 0, "run failed: {}", run.stderr);
    assert!(!run.stderr.contains("drops"), "warnings: {}", run.stderr);
    let files: Vec<_> = std::fs::read_dir(out.join("individuals"))
        .expect("individuals")
        .flatten()
        .map(|e| e.path())
        .collect();
    assert_eq!(files.len(), 6);
    for report in validate(&files) {
        assert_eq!(report["errors"], 0, "{report}");
        assert_eq!(report["warnings"], 0, "{report}");
    }
    // Each file carries the skeleton, the targets and the clip.
    for f in &files {
        let mesh = glb::read_file(f).unwrap_or_else(|e| panic!("{}: {}", f.display(), e.message()));
        let skin = mesh.rig.skin.as_ref().expect("a skin");
        let names: Vec<&str> = skin.joints.iter().map(|j| j.name.as_str()).collect();
        assert_eq!(names, ["hips", "knee", "foot", "tip"]);
        let targets: Vec<&str> = mesh.rig.targets.iter().map(|t| t.name.as_str()).collect();
        assert_eq!(targets, ["smile", "blink"]);
        assert_eq!(mesh.rig.clips.len(), 1);
        assert_eq!(mesh.rig.clips[0].name, "bend");
    }
}

/// Runs the rigged drop folder with founder `k` edited by `edit`; asserts
/// exit 4, a message holding every one of `needles`, and no output.
fn refused(k: usize, edit: &dyn Fn(&mut MeshFile), needles: &[&str]) {
    let dir = rigged_drop(&|i, m| {
        if i == k {
            edit(m)
        }
    });
    let (run, out) = run_drop(&dir);
    assert_eq!(run.code, 4, "exit code; stderr: {}", run.stderr);
    for needle in needles {
        assert!(
            run.stderr.contains(needle),
            "{needle:?} not in: {}",
            run.stderr
        );
    }
    assert!(!out.exists(), "an output was written");
}

fn skin_of(m: &mut MeshFile) -> &mut Skin {
    m.rig.skin.as_mut().expect("rigged")
}

#[test]
fn founders_with_another_skeleton_are_refused_naming_the_founder_and_joint() {
    refused(
        2,
        &|m| skin_of(m).joints[1].name = "elbow".into(),
        &["f1.glb", "joint 1 is 'elbow'", "'knee'"],
    );
    refused(
        1,
        &|m| skin_of(m).joints[3].parent = Some(1),
        &["m2.glb", "joint 'tip' has parent 'knee'", "parent 'foot'"],
    );
    refused(
        3,
        &|m| {
            let s = skin_of(m);
            s.joints.pop();
            s.bind.pop();
        },
        &["f2.glb", "3 joints", "has 4"],
    );
    refused(
        0,
        &|m| m.rig.skin = None,
        &[
            "m2.glb does not carry the founders' rig",
            "has a skin (armature) but",
        ],
    );
}

#[test]
fn founders_with_other_blendshapes_are_refused_naming_the_target() {
    refused(
        1,
        &|m| m.rig.targets[0].name = "grin".into(),
        &["m2.glb", "morph target 0 is 'grin'", "'smile'"],
    );
    refused(
        3,
        &|m| {
            m.rig.targets.pop();
            // The clip's weights channel keys one weight per target.
            m.rig.clips[0].channels[1].values = vec![0.0, 1.0];
        },
        &["f2.glb", "1 morph targets", "has 2"],
    );
    refused(
        2,
        &|m| m.rig.targets[1].delta.values[0].y = f32::NAN,
        &["f1.glb", "morph target 'blink' has a non-finite delta"],
    );
}

#[test]
fn bad_skin_weights_and_bind_matrices_are_refused_naming_the_vertex_or_joint() {
    refused(
        0,
        &|m| skin_of(m).influences.sets[0].weights[3] = [1.25, -0.25, 0.0, 0.0],
        &["m1.glb", "vertex 3", "-0.25", "non-negative"],
    );
    refused(
        0,
        &|m| skin_of(m).influences.sets[0].weights[5] = [0.5, 0.2, 0.0, 0.0],
        &[
            "m1.glb",
            "vertex 5",
            "summing to 0.7",
            "more than 4 influences",
        ],
    );
    refused(
        2,
        &|m| skin_of(m).influences.sets[0].joints[6] = [0, 9, 0, 0],
        &["f1.glb", "vertex 6", "names joint 9", "4 joints"],
    );
    // A bind pose 10^5 times the size leaves an inverse bind matrix of
    // determinant 10^-15: singular.
    refused(
        1,
        &|m| skin_of(m).bind[2] *= Mat4::from_scale(Vec3::splat(1e5)),
        &["m2.glb", "joint 'foot'", "singular"],
    );
}
