//! Building a lineage's output folder as a crowd pack (`--pack`): the pack
//! GLBs (`pack/part-NNNNN.glb`), the manifest (each individual's `mesh` is
//! its part) and an empty fingerprint state (packs are written whole).

use std::collections::BTreeSet;
use std::time::Instant;

use rayon::prelude::*;

use super::writer::{Part, node};
use super::{Pack, Plan, part_path, terms};
use crate::build::{BuildOptions, BuildReport, details, progress_bar, worker_pool, write_manifest};
use crate::claim::Claim;
use crate::error::{Error, Result};
use crate::fingerprint::{self, STATE};
use crate::layout::lay_out;
use crate::lineage::Lineage;
use crate::mesh::model::Model;
use crate::mesh::model::morph::Key;
use crate::output::{Staging, ZONES};

/// Individuals formatted per parallel task: enough to amortise the task,
/// few enough to keep both cores busy.
const CHUNK: usize = 1024;

/// One individual, formatted: its material colours and its node's JSON.
type Formatted = (Vec<(usize, [f32; 4])>, String);

/// Builds the pack of a lineage into an output folder already claimed.
pub fn build_claimed(
    lineage: &Lineage,
    model: &Model,
    claim: &Claim,
    options: &BuildOptions,
) -> Result<BuildReport> {
    let started = Instant::now();
    let pool = worker_pool(options.jobs)?;
    let family = lineage.breed();
    let drawing = lay_out(&lineage.pedigree);
    let staging = Staging::begin(claim)?;
    let folder = staging.dir().join("pack");
    std::fs::create_dir(&folder).map_err(|e| Error::io("create", &folder, e))?;
    // A pack has no GLB per individual.
    let individuals = staging.dir().join("individuals");
    std::fs::remove_dir(&individuals).map_err(|e| Error::io("remove", &individuals, e))?;
    let count = lineage.pedigree.persons.len();
    let bar = progress_bar(options.progress, count as u64);
    let plan = pool.install(|| -> Result<Plan> {
        let part_size = options.part_size.unwrap_or(lineage.output.part_size);
        let pack = Pack::new(lineage, model, &family, part_size);
        let mut bytes = Vec::new();
        for (k, held) in pack.plan.parts.iter().enumerate() {
            if options.shard.is_some_and(|s| !s.owns(k)) {
                continue;
            }
            // Each member's terms once: their keys choose the part's
            // targets, then they give the weights.
            let terms: Vec<Vec<(Key, f32)>> = held
                .members
                .par_iter()
                .map(|&p| terms(lineage, model, &family, p as usize))
                .collect();
            let used: BTreeSet<Key> = terms.iter().flatten().map(|&(key, _)| key).collect();
            let share = pack.share(&used);
            let chunks: Vec<Vec<Formatted>> = held
                .members
                .par_chunks(CHUNK)
                .zip(terms.par_chunks(CHUNK))
                .map(|(members, terms)| {
                    members
                        .iter()
                        .zip(terms)
                        .map(|(&p, terms)| {
                            let p = p as usize;
                            let d = details(lineage, model, &family, p);
                            let weights = share.weights(terms);
                            let id = &lineage.pedigree.persons[p].id;
                            (d.colours, node(id, &weights, &d.extras))
                        })
                        .collect()
                })
                .collect();
            drop(terms);
            let mut part = Part::default();
            for (colours, text) in chunks.iter().flatten() {
                part.add(colours, text);
            }
            drop(chunks);
            part.write(&model.topology, &share.morphs, &share.names, &mut bytes);
            staging.write(&part_path(k), &bytes)?;
            if let Some(b) = &bar {
                b.inc(part.len() as u64);
            }
        }
        Ok(pack.plan)
    })?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let ids = (0..count).map(|p| (p, lineage.pedigree.persons[p].id.as_str()));
    let mesh = |p: usize, _: &str| Some(part_path(plan.part_of(p)));
    write_manifest(lineage, &family, ids, &drawing, &staging, &mesh)?;
    staging.write(ZONES, &crate::viewer::zones_json(lineage, model))?;
    staging.write(STATE, &fingerprint::state(std::iter::empty()))?;
    let mut written = count;
    if let Some(s) = options.shard {
        let parts: Vec<usize> = (0..plan.parts.len()).filter(|&k| s.owns(k)).collect();
        written = parts.iter().map(|&k| plan.parts[k].members.len()).sum();
        let files: Vec<String> = parts.into_iter().map(part_path).collect();
        crate::shard::write_record(&staging, &lineage.name, lineage.seed, s, &files)?;
    }
    staging.commit()?;
    Ok(BuildReport {
        lineage: lineage.name.clone(),
        individuals: count,
        written,
        reused: 0,
        seconds: started.elapsed().as_secs_f64(),
        warnings: rig_dropped(lineage, model),
    })
}

/// What a pack leaves out of a rigged lineage, said once.
fn rig_dropped(lineage: &Lineage, model: &Model) -> Vec<crate::error::Problem> {
    if model.rig().is_none() {
        return Vec::new();
    }
    vec![crate::error::Problem::new(
        crate::error::Location::file(&lineage.file),
        "--pack",
        "the founders carry a skeleton, blendshapes or clips, which crowd packs do not hold yet: the pack's individuals are their rest-pose surfaces; run without --pack for rigged GLBs (docs/rig.md)",
    )]
}
