//! Atomic output under `kill -9`: a large `kindred run` (about 300 children
//! on the MakeHuman founders) is killed at seeded random moments, again and
//! again, alternating between two lineages; after every kill the output folder
//! must be exactly one complete run (the previous one or the new one, compared
//! file by file with clean runs), never a mix, and the next run must succeed
//! and leave no staging folder.

use std::collections::BTreeMap;
use std::hash::{DefaultHasher, Hasher};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use rand::{Rng, SeedableRng};

use crate::support::{files_with, kindred_command, root, scratch_beside};

const CHILDREN: usize = 300;
const KILLS: usize = 20;

/// Length and hash of every file under `dir` (hashes: 300 GLBs are too
/// many bytes to hold twice).
fn fingerprint(dir: &Path) -> BTreeMap<PathBuf, (u64, u64)> {
    files_with(dir, |bytes| {
        let mut h = DefaultHasher::new();
        h.write(bytes);
        (bytes.len() as u64, h.finish())
    })
}

/// A lineage of two MakeHuman founders and `CHILDREN` children, in `dir`
/// with copies of the founders and regions (paths stay inside `dir`).
fn write_lineage(dir: &Path, name: &str, seed: u64) -> PathBuf {
    let examples = root().join("examples");
    std::fs::create_dir_all(dir.join("founders")).expect("mkdir");
    std::fs::create_dir_all(dir.join("makehuman")).expect("mkdir");
    for f in ["african_male.glb", "asian_female.glb"] {
        let to = dir.join("founders").join(f);
        if !to.exists() {
            std::fs::copy(examples.join("founders").join(f), to).expect("copy founder");
        }
    }
    let regions = dir.join("makehuman/regions.toml");
    if !regions.exists() {
        std::fs::copy(examples.join("makehuman/regions.toml"), regions).expect("copy regions");
    }
    let colour = r#"colour = { skin_1 = ["A", "a"], skin_2 = ["B", "b"], eye_1 = ["E", "e"], eye_2 = ["F", "f"] }"#;
    let mut text = format!(
        "[lineage]\nname = \"{name}\"\nseed = {seed}\n\n[mesh]\nregions = \"makehuman/regions.toml\"\n\n\
         [[founder]]\nid = \"kwame\"\nsex = \"male\"\nmesh = \"founders/african_male.glb\"\n{colour}\n\n\
         [[founder]]\nid = \"mei\"\nsex = \"female\"\nmesh = \"founders/asian_female.glb\"\n{colour}\n\n\
         [[couple]]\nfather = \"kwame\"\nmother = \"mei\"\nchildren = [\n"
    );
    for i in 0..CHILDREN {
        text.push_str(&format!("  {{ id = \"child{i:03}\" }},\n"));
    }
    text.push_str("]\n");
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text).expect("write lineage");
    path
}

fn kindred() -> Command {
    let mut c = kindred_command();
    c.stdout(Stdio::null()).stderr(Stdio::piped());
    c
}

fn run_to_end(lineage: &Path, out: &Path) -> Duration {
    let started = Instant::now();
    let output = kindred()
        .args(["run", "-q", "--jobs", "2"])
        .arg(lineage)
        .arg("--out")
        .arg(out)
        .output()
        .expect("kindred runs");
    assert!(
        output.status.success(),
        "run failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    started.elapsed()
}

#[test]
fn kill_9_at_random_moments_never_leaves_a_mix() {
    let tmp = tempfile::tempdir().expect("tempdir");
    let dir = tmp.path().join("drop");
    // Two lineages with the same name (so the same output layout) and
    // different seeds: every child's genotype, mesh and manifest entry differ.
    let a = write_lineage(&dir, "big", 1);
    let b_dir = tmp.path().join("drop_b");
    let b = write_lineage(&b_dir, "big", 2);

    // Clean references.
    let ref_a = tmp.path().join("ref_a");
    let ref_b = tmp.path().join("ref_b");
    let full = run_to_end(&a, &ref_a).max(run_to_end(&b, &ref_b));
    let clean = [fingerprint(&ref_a), fingerprint(&ref_b)];
    assert_ne!(
        clean[0], clean[1],
        "the two lineages give different outputs"
    );
    assert!(
        clean[0].len() > CHILDREN,
        "one GLB per individual and a manifest"
    );

    let out = tmp.path().join("out");
    run_to_end(&a, &out);
    let mut current = 0usize;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0x6b696c6c);
    let mut outcomes = [0usize; 2];
    for k in 0..KILLS {
        let next = 1 - current;
        let lineage = if next == 0 { &a } else { &b };
        // Anywhere from the start to just past the end of a full run; every
        // other kill aims at the end, where the manifest and the swap are.
        let fraction = if k % 2 == 0 {
            rng.random_range(0.0..1.1)
        } else {
            rng.random_range(0.8..1.2)
        };
        let delay = full.mul_f64(fraction);
        let mut child = kindred()
            .args(["run", "-q", "--jobs", "2"])
            .arg(lineage)
            .arg("--out")
            .arg(&out)
            .spawn()
            .expect("spawn kindred");
        std::thread::sleep(delay);
        let _ = child.kill(); // SIGKILL
        let _ = child.wait();
        let now = fingerprint(&out);
        let which = clean.iter().position(|c| *c == now).unwrap_or_else(|| {
            panic!(
                "kill {k} after {delay:?}: the output is neither complete run ({} files; previous had {}, new {})",
                now.len(),
                clean[current].len(),
                clean[next].len()
            )
        });
        assert!(
            which == current || which == next,
            "kill {k}: unexpected output"
        );
        outcomes[usize::from(which != current)] += 1;
        current = which;
    }
    eprintln!(
        "{KILLS} kills over a {full:?} run: {} left the previous output, {} the new one",
        outcomes[0], outcomes[1]
    );

    // The next run succeeds, gives the clean output and cleans up.
    let next = 1 - current;
    run_to_end(if next == 0 { &a } else { &b }, &out);
    assert!(
        fingerprint(&out) == clean[next],
        "the run after the kills is complete"
    );
    assert_eq!(
        scratch_beside(&out),
        Vec::<String>::new(),
        "no staging left"
    );
}
