//! Building a lineage's output folder: the pipeline behind `run` and `watch`.
//!
//! 1. load the founder meshes and check that they share one topology;
//! 2. breed everyone (pure genetics) and lay out the tree;
//! 3. express and encode each individual in parallel, straight to a staging
//!    folder (one mesh in memory per worker, so memory does not grow with the
//!    number of individuals); an individual whose inputs did not change since
//!    the last build is hard-linked from it instead;
//! 4. stream the manifest, then swap the staging folder in ([`crate::output`]).

use std::path::PathBuf;
use std::time::Instant;

use glam::Vec3;
use rayon::prelude::*;
use serde_json::{Value, json};

use crate::claim::Claim;
use crate::describe::{express, genotype_json, hidden_json, origin_json, phenotype_json};
use crate::error::{Error, Problem, Result};
use crate::fingerprint::{self, IndividualInputs, STATE};
use crate::genetics::expression::Phenotype;
use crate::genetics::family::Family;
use crate::layout::{Layout, connector_entries, lay_out};
use crate::lineage::Lineage;
use crate::manifest::{self, Individual, MANIFEST, ManifestWriter, mesh_path};
use crate::mesh::colours::material_colours;
use crate::mesh::glb::{self, GlbContent};
use crate::mesh::model::Model;
use crate::mesh::rig::RigPose;
use crate::output::{Staging, ZONES};
use crate::shard::{self, Shard};

/// How to build.
#[derive(Clone, Debug, Default)]
pub struct BuildOptions {
    /// The output folder.
    pub out: PathBuf,
    /// Worker threads (`None`: one per core).
    pub jobs: Option<usize>,
    /// Show a progress bar (on a terminal).
    pub progress: bool,
    /// One GLB per individual, or a crowd pack ([`crate::pack`]); a
    /// lineage's `[output] format = "pack"` makes a pack either way.
    pub format: OutputFormat,
    /// Write only this shard's part of the output ([`crate::shard`]).
    pub shard: Option<Shard>,
    /// The most individuals per pack part, in place of the lineage's
    /// `[output] part_size`.
    pub part_size: Option<usize>,
}

pub use crate::lineage::OutputFormat;

/// What a build did.
#[derive(Clone, Debug, PartialEq)]
pub struct BuildReport {
    /// Lineage name.
    pub lineage: String,
    /// Individuals in the output.
    pub individuals: usize,
    /// GLBs expressed and written.
    pub written: usize,
    /// GLBs reused unchanged from the previous output.
    pub reused: usize,
    /// Wall time.
    pub seconds: f64,
    /// What the meshes hold that kindred dropped (see [`crate::mesh::assets::Assets::warnings`]).
    pub warnings: Vec<Problem>,
}

/// One individual to write, computed before the parallel part. Only what
/// is needed for everyone at once is held: memory stays flat in the number of
/// individuals ([`Details`] are recomputed where they are used).
struct Job<'a> {
    person: usize,
    id: &'a str,
    fingerprint: u64,
}

/// What one individual's GLB is made of: cheap to compute (microseconds),
/// too big (kilobytes) to hold for every individual at once.
pub(crate) struct Details {
    pub(crate) phenotype: Phenotype,
    pub(crate) extras: Value,
    pub(crate) colours: Vec<(usize, [f32; 4])>,
}

/// Claims `options.out` (ownership and lock, see [`crate::claim`]) and
/// builds the output folder of a lineage into it.
pub fn build(lineage: &Lineage, model: &Model, options: &BuildOptions) -> Result<BuildReport> {
    let claim = Claim::take(&options.out, lineage, &mut |m| eprintln!("{m}"))?;
    build_claimed(lineage, model, &claim, options)
}

/// Builds the output folder of a lineage into an output folder already
/// claimed (callers claim first, so that a refused folder or a wait happens
/// before the meshes are read).
pub fn build_claimed(
    lineage: &Lineage,
    model: &Model,
    claim: &Claim,
    options: &BuildOptions,
) -> Result<BuildReport> {
    if options.format == OutputFormat::Pack || lineage.output.format == OutputFormat::Pack {
        return crate::pack::build::build_claimed(lineage, model, claim, options);
    }
    let started = Instant::now();
    let family = lineage.breed();
    let drawing = lay_out(&lineage.pedigree);
    let staging = Staging::begin(claim)?;
    let previous = fingerprint::previous(claim.target());

    let global = fingerprint::model(lineage, model);
    let founder_prints: Vec<u64> = lineage
        .pedigree
        .founders()
        .map(|f| fingerprint::founder(model, f))
        .collect();
    let jobs: Vec<Job<'_>> = (0..lineage.pedigree.persons.len())
        .map(|p| job(lineage, model, &family, p, global, &founder_prints))
        .collect();

    let pool = worker_pool(options.jobs)?;
    let bar = progress_bar(options.progress, jobs.len() as u64);
    let results: Vec<Result<bool>> = pool.install(|| {
        jobs.par_iter()
            .filter(|job| lineage.is_expressed(job.person))
            .map_init(
                || (Vec::new(), Vec::new(), Vec::new(), RigPose::default()),
                |(pos, nor, bytes, rig), job| {
                    if options.shard.is_some_and(|s| !s.owns(job.person)) {
                        return Ok(false);
                    }
                    let relative = mesh_path(job.id);
                    let reused =
                        previous.get(job.id) == Some(&job.fingerprint) && staging.reuse(&relative);
                    if !reused {
                        let details = details(lineage, model, &family, job.person);
                        encode(lineage, model, job, &details, (pos, nor, rig), bytes);
                        staging.write(&relative, bytes)?;
                    }
                    if let Some(b) = &bar {
                        b.inc(1);
                    }
                    Ok(reused)
                },
            )
            .collect()
    });
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let mut reused = 0;
    let expressed = results.len();
    for r in results {
        reused += usize::from(r?);
    }

    let ids = jobs.iter().map(|j| (j.person, j.id));
    write_manifest(lineage, &family, ids, &drawing, &staging, &|p, id| {
        lineage.is_expressed(p).then(|| mesh_path(id))
    })?;
    staging.write(ZONES, &crate::viewer::zones_json(lineage, model))?;
    let state = fingerprint::state(
        jobs.iter()
            .filter(|j| lineage.is_expressed(j.person))
            .map(|j| (j.id, j.fingerprint)),
    );
    staging.write(STATE, &state)?;
    let mut written = expressed - reused;
    if let Some(s) = options.shard {
        let mine: Vec<String> = jobs
            .iter()
            .filter(|j| lineage.is_expressed(j.person) && s.owns(j.person))
            .map(|j| mesh_path(j.id))
            .collect();
        written = mine.len() - reused;
        shard::write_record(&staging, &lineage.name, lineage.seed, s, &mine)?;
    }
    staging.commit()?;
    Ok(BuildReport {
        lineage: lineage.name.clone(),
        individuals: jobs.len(),
        written,
        reused,
        seconds: started.elapsed().as_secs_f64(),
        warnings: Vec::new(),
    })
}

/// Available cores (1 when unknown).
fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// How many `--jobs` a build may ask for: more threads than this only wait
/// on each other (and thousands of them take longer to start than to work).
pub fn max_jobs() -> usize {
    4 * cores()
}

/// The worker threads for `--jobs` (`None`: one per core), refused when 0
/// or over [`max_jobs`].
pub fn worker_threads(jobs: Option<usize>) -> Result<usize> {
    match jobs {
        None => Ok(cores()),
        Some(0) => Err(Error::Usage("--jobs must be at least 1".into())),
        Some(n) if n > max_jobs() => Err(Error::Usage(format!(
            "--jobs {n} is more than {} (4 per core on this machine's {} cores); ask for at most {}, or leave --jobs out for one per core",
            max_jobs(),
            cores(),
            max_jobs()
        ))),
        Some(n) => Ok(n),
    }
}

/// A pool of [`worker_threads`] for a build.
pub(crate) fn worker_pool(jobs: Option<usize>) -> Result<rayon::ThreadPool> {
    let threads = worker_threads(jobs)?;
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Error::System(format!("cannot start {threads} worker threads: {e}")))
}

pub(crate) fn progress_bar(enabled: bool, len: u64) -> Option<indicatif::ProgressBar> {
    use std::io::IsTerminal;
    if !enabled || !std::io::stderr().is_terminal() {
        return None;
    }
    let bar = indicatif::ProgressBar::new(len);
    if let Ok(style) = indicatif::ProgressStyle::with_template(
        "{spinner} {pos}/{len} individuals [{bar:40}] {eta}",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    Some(bar)
}

fn job<'a>(
    lineage: &'a Lineage,
    model: &Model,
    family: &Family,
    person: usize,
    global: u64,
    founders: &[u64],
) -> Job<'a> {
    let pedigree = &lineage.pedigree;
    let details = details(lineage, model, family, person);
    let inputs = IndividualInputs {
        model: global,
        extras: &details.extras,
        colours: &details.colours,
        phenotype: &details.phenotype,
        founder: pedigree.is_founder(person).then_some(person),
    };
    Job {
        person,
        id: pedigree.persons[person].id.as_str(),
        fingerprint: fingerprint::individual(lineage, &inputs, founders),
    }
}

/// An individual's phenotype, node extras and material colours.
pub(crate) fn details(lineage: &Lineage, model: &Model, family: &Family, person: usize) -> Details {
    let pedigree = &lineage.pedigree;
    let id = pedigree.persons[person].id.as_str();
    let phenotype = express(lineage, &family.genotypes[person]);
    let (father, mother) = manifest::parents(pedigree, person);
    let extras = json!({ "kindred": {
        "id": id,
        "sex": family.sexes[person].as_str(),
        "generation": pedigree.generation[person],
        "father": father,
        "mother": mother,
    }});
    let colours = material_colours(lineage, &model.topology, &phenotype);
    Details {
        phenotype,
        extras,
        colours,
    }
}

/// Expresses (or, for founders, copies) one individual, with its rig, and
/// encodes its GLB; `scratch` holds the buffers reused from one to the next.
fn encode(
    lineage: &Lineage,
    model: &Model,
    job: &Job<'_>,
    details: &Details,
    scratch: (&mut Vec<Vec3>, &mut Vec<Vec3>, &mut RigPose),
    bytes: &mut Vec<u8>,
) {
    let (pos, nor, rig) = scratch;
    let (positions, normals): (&[Vec3], &[Vec3]) = if lineage.pedigree.is_founder(job.person) {
        model.founder_rig(job.person, rig);
        model.founder(job.person)
    } else {
        let shapes = &details.phenotype.shapes;
        model.express(details.phenotype.sex, shapes, &lineage.alleles, pos, nor);
        model.express_rig(shapes, &lineage.alleles, pos, rig);
        (pos, nor)
    };
    let rig = model.rig_content(rig);
    let content = GlbContent {
        topology: &model.topology,
        positions,
        normals,
        name: job.id,
        extras: &details.extras,
        colours: &details.colours,
        rig: rig.as_ref(),
    };
    glb::write(&content, bytes);
}

/// Streams the manifest of `individuals` (`(person, id)`), `mesh` naming
/// the file that holds each one's mesh.
pub(crate) fn write_manifest<'a>(
    lineage: &Lineage,
    family: &Family,
    individuals: impl Iterator<Item = (usize, &'a str)>,
    drawing: &Layout,
    staging: &Staging,
    mesh: &dyn Fn(usize, &str) -> Option<String>,
) -> Result<()> {
    let path = staging.dir().join(MANIFEST);
    let pedigree = &lineage.pedigree;
    let mut writer = ManifestWriter::create(&path, &lineage.name, lineage.seed)?;
    for (p, id) in individuals {
        let (father, mother) = manifest::parents(pedigree, p);
        let genotype = &family.genotypes[p];
        let phenotype = express(lineage, genotype);
        writer.individual(&Individual {
            id: id.to_string(),
            sex: family.sexes[p].as_str().to_string(),
            generation: pedigree.generation[p],
            founder: pedigree.is_founder(p),
            father: father.map(str::to_string),
            mother: mother.map(str::to_string),
            population: lineage.population_of(p).map(str::to_string),
            mesh: mesh(p, id),
            layout: drawing.positions[p],
            genotype: genotype_json(lineage, genotype),
            phenotype: phenotype_json(lineage, &phenotype),
            hidden: hidden_json(lineage, genotype, &phenotype),
            origin: origin_json(lineage, genotype, pedigree.is_founder(p)),
        })?;
    }
    writer.finish(
        &manifest::couples(pedigree),
        connector_entries(pedigree, &drawing.connectors),
    )
}
