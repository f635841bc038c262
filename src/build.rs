//! Building a lineage's output folder: the pipeline behind `run` and `watch`.
//!
//! 1. load the founder meshes and check that they share one topology;
//! 2. breed everyone (pure genetics) and lay out the tree;
//! 3. express and encode each individual in parallel, straight to a staging
//!    folder (one mesh in memory per worker, so memory does not grow with the
//!    number of individuals); an individual whose inputs did not change since
//!    the last build is hard-linked from it instead;
//! 4. stream the manifest, then swap the staging folder in ([`crate::output`]).

use std::collections::BTreeMap;
use std::hash::{Hash, Hasher};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::time::Instant;

use glam::Vec3;
use rayon::prelude::*;
use serde_json::{Value, json};

use crate::claim::Claim;
use crate::describe::{express, genotype_json, hidden_json, origin_json, phenotype_json};
use crate::error::{Error, Problem, Result};
use crate::genetics::expression::Phenotype;
use crate::genetics::family::Family;
use crate::genetics::pedigree::Pedigree;
use crate::genetics::{AlleleKind, Sex};
use crate::layout::{connectors_json, lay_out};
use crate::lineage::{FileRef, Lineage};
use crate::mesh::glb::{self, GlbContent, GlbError};
use crate::mesh::model::{Model, ModelInputs};
use crate::mesh::topology::{ADVICE, first_difference};
use crate::mesh::{MeshFile, Topology};
use crate::output::{MANIFEST, STATE, Staging};
use crate::seed::StableHasher;

/// How to build.
#[derive(Clone, Debug, Default)]
pub struct BuildOptions {
    /// The output folder.
    pub out: PathBuf,
    /// Worker threads (`None`: one per core).
    pub jobs: Option<usize>,
    /// Show a progress bar (on a terminal).
    pub progress: bool,
}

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
    /// What the meshes hold that kindred dropped (see [`Assets::warnings`]).
    pub warnings: Vec<Problem>,
}

/// The founder meshes of a lineage, read and checked.
pub struct Assets {
    /// Each founder mesh file once, in order of first naming.
    pub meshes: Vec<MeshFile>,
    /// Per founder, in pedigree order: its mesh in `meshes`.
    pub founder_mesh: Vec<usize>,
    /// Given female average.
    pub female_average: Option<MeshFile>,
    /// Given male average.
    pub male_average: Option<MeshFile>,
    /// What the files hold that kindred drops (skins, morph targets...),
    /// once per file, placed where the file is first named.
    pub warnings: Vec<Problem>,
}

/// A founder mesh that could not be read, with whether it looked incomplete
/// (still being written) rather than broken.
#[derive(Debug)]
pub struct MeshProblem {
    /// The problem.
    pub problem: Problem,
    /// True when the file looked truncated.
    pub incomplete: bool,
}

/// Reads every founder mesh and the given averages; checks one topology.
/// Returns every problem found.
pub fn load_assets(lineage: &Lineage) -> std::result::Result<Assets, Vec<MeshProblem>> {
    load_assets_with(lineage, &mut |path| glb::read_file(path))
}

/// [`load_assets`] with the GLB reader given, so that a caller (the watch
/// daemon) can reuse meshes it read before and that did not change. Each
/// file is read once, however many founders name it.
pub fn load_assets_with(
    lineage: &Lineage,
    read_glb: &mut dyn FnMut(&Path) -> std::result::Result<MeshFile, GlbError>,
) -> std::result::Result<Assets, Vec<MeshProblem>> {
    let mut problems: Vec<MeshProblem> = Vec::new();
    let mut warnings: Vec<Problem> = Vec::new();
    let founders: Vec<usize> = lineage.pedigree.founders().collect();
    let mut read_once: BTreeMap<PathBuf, std::result::Result<MeshFile, GlbError>> = BTreeMap::new();
    let mut read =
        |file: &FileRef, field: String, problems: &mut Vec<MeshProblem>| -> Option<MeshFile> {
            let result =
                read_once.entry(file.path.clone()).or_insert_with(|| {
                    let read = read_glb(&file.path);
                    if let Ok(mesh) = &read {
                        warnings.extend(mesh.warnings.iter().map(|w| {
                            file.problem(&field, format!("{}: {w}", file.path.display()))
                        }));
                    }
                    read
                });
            match result.clone() {
                Ok(mesh) => Some(mesh),
                Err(e) => {
                    let incomplete = matches!(e, GlbError::Incomplete(_));
                    let message = match &e {
                        GlbError::Unreadable(m) => format!("{} {m}", file.path.display()),
                        _ => format!("{}: {}", file.path.display(), e.message()),
                    };
                    problems.push(MeshProblem {
                        problem: file.problem(field, message),
                        incomplete,
                    });
                    None
                }
            }
        };
    // A file several founders name is held once: the later founders point
    // to the first one's mesh (memory does not grow with the number of
    // founders of one look).
    let mut meshes: Vec<Option<MeshFile>> = Vec::new();
    let mut alias: Vec<Option<usize>> = Vec::new();
    let mut first: BTreeMap<&Path, usize> = BTreeMap::new();
    for (k, &f) in founders.iter().enumerate() {
        let id = &lineage.pedigree.persons[f].id;
        match &lineage.meshes[f] {
            Some(file) => {
                let earlier = first.get(file.path.as_path()).copied();
                if let Some(j) = earlier.filter(|&j| meshes[j].is_some()) {
                    meshes.push(None);
                    alias.push(Some(j));
                    continue;
                }
                first.entry(file.path.as_path()).or_insert(k);
                meshes.push(read(file, format!("founder \"{id}\".mesh"), &mut problems));
                alias.push(None);
            }
            None => {
                problems.push(MeshProblem {
                    problem: Problem::new(
                        crate::error::Location::file(&lineage.file),
                        format!("founder \"{id}\".mesh"),
                        format!("founder '{id}' has no mesh; add mesh = \"founders/{id}.glb\" to build meshes"),
                    ),
                    incomplete: false,
                });
                meshes.push(None);
                alias.push(None);
            }
        }
    }
    let female_average = lineage
        .mesh
        .female_average
        .as_ref()
        .and_then(|f| read(f, "mesh.female_average".into(), &mut problems));
    let male_average = lineage
        .mesh
        .male_average
        .as_ref()
        .and_then(|f| read(f, "mesh.male_average".into(), &mut problems));

    // One topology: compare everyone to the first readable founder.
    let reference = founders
        .iter()
        .zip(&meshes)
        .find_map(|(&f, m)| m.as_ref().map(|m| (f, m)));
    if let Some((rf, reference)) = reference {
        let reference_name = lineage.meshes[rf]
            .as_ref()
            .map_or(String::new(), |r| r.path.display().to_string());
        let others = founders
            .iter()
            .zip(&meshes)
            .filter_map(|(&f, m)| {
                Some((
                    lineage.meshes[f].as_ref()?,
                    m.as_ref()?,
                    format!("founder \"{}\".mesh", lineage.pedigree.persons[f].id),
                ))
            })
            .chain(
                lineage
                    .mesh
                    .female_average
                    .as_ref()
                    .zip(female_average.as_ref())
                    .map(|(r, m)| (r, m, "mesh.female_average".to_string())),
            )
            .chain(
                lineage
                    .mesh
                    .male_average
                    .as_ref()
                    .zip(male_average.as_ref())
                    .map(|(r, m)| (r, m, "mesh.male_average".to_string())),
            );
        for (file, mesh, field) in others {
            if let Some(diff) =
                first_difference(&reference.topology, &mesh.topology, &reference_name)
            {
                problems.push(MeshProblem {
                    problem: file.problem(
                        field,
                        format!(
                            "{} does not share the founders' topology: {diff}; {ADVICE}",
                            file.path.display()
                        ),
                    ),
                    incomplete: false,
                });
            }
        }
    }
    if !problems.is_empty() {
        return Err(problems);
    }
    let mut distinct: Vec<MeshFile> = Vec::new();
    let mut slot_of = vec![0; founders.len()];
    for (k, mesh) in meshes.into_iter().enumerate() {
        if let Some(mesh) = mesh {
            slot_of[k] = distinct.len();
            distinct.push(mesh);
        }
    }
    let founder_mesh = alias
        .iter()
        .enumerate()
        .map(|(k, a)| slot_of[a.unwrap_or(k)])
        .collect();
    Ok(Assets {
        meshes: distinct,
        founder_mesh,
        female_average,
        male_average,
        warnings,
    })
}

/// Turns mesh problems into the error of a run.
pub fn mesh_error(problems: Vec<MeshProblem>) -> Error {
    Error::Mesh(problems.into_iter().map(|p| p.problem).collect())
}

/// Builds the expression model from loaded assets.
pub fn model(lineage: &Lineage, assets: &Assets) -> Result<Model> {
    let sexes: Vec<Sex> = lineage
        .pedigree
        .founders()
        .filter_map(|f| lineage.pedigree.founder_sex(f))
        .collect();
    let inputs = ModelInputs {
        meshes: &assets.meshes,
        founder_mesh: &assets.founder_mesh,
        sexes: &sexes,
        female_average: assets.female_average.as_ref(),
        male_average: assets.male_average.as_ref(),
    };
    Model::build(lineage, &inputs).map_err(Error::Lineage)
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
struct Details {
    phenotype: Phenotype,
    extras: Value,
    colours: Vec<(usize, [f32; 4])>,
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
    let started = Instant::now();
    let family = lineage.breed();
    let drawing = lay_out(&lineage.pedigree);
    let staging = Staging::begin(claim)?;
    let previous = previous_fingerprints(claim.target());

    let global = model_fingerprint(lineage, model);
    let founder_prints: Vec<u64> = lineage
        .pedigree
        .founders()
        .map(|f| founder_fingerprint(model, f))
        .collect();
    let jobs: Vec<Job<'_>> = (0..lineage.pedigree.persons.len())
        .map(|p| job(lineage, model, &family, p, global, &founder_prints))
        .collect();

    let threads = worker_threads(options.jobs)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Error::System(format!("cannot start {threads} worker threads: {e}")))?;
    let bar = progress_bar(options.progress, jobs.len() as u64);
    let results: Vec<Result<bool>> = pool.install(|| {
        jobs.par_iter()
            .map_init(
                || (Vec::new(), Vec::new(), Vec::new()),
                |(pos, nor, bytes), job| {
                    let relative = mesh_path(job.id);
                    let reused =
                        previous.get(job.id) == Some(&job.fingerprint) && staging.reuse(&relative);
                    if !reused {
                        let details = details(lineage, model, &family, job.person);
                        encode(lineage, model, job, &details, pos, nor, bytes);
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
    for r in results {
        reused += usize::from(r?);
    }

    write_manifest(lineage, &family, &jobs, &drawing, &staging)?;
    staging.write(
        crate::output::ZONES,
        &crate::viewer::zones_json(lineage, model),
    )?;
    let state: BTreeMap<&str, String> = jobs
        .iter()
        .map(|j| (j.id, format!("{:016x}", j.fingerprint)))
        .collect();
    let state = json!({ "format": "kindred.state", "version": 1, "fingerprints": state });
    staging.write(STATE, state.to_string().as_bytes())?;
    staging.commit()?;
    Ok(BuildReport {
        lineage: lineage.name.clone(),
        individuals: jobs.len(),
        written: jobs.len() - reused,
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

fn progress_bar(enabled: bool, len: u64) -> Option<indicatif::ProgressBar> {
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
    let id = pedigree.persons[person].id.as_str();
    let Details {
        phenotype,
        extras,
        colours,
    } = details(lineage, model, family, person);

    let mut h = StableHasher::default();
    global.hash(&mut h);
    extras.to_string().hash(&mut h);
    for (m, c) in &colours {
        m.hash(&mut h);
        c.map(f32::to_bits).hash(&mut h);
    }
    phenotype.sex.hash(&mut h);
    if pedigree.is_founder(person) {
        founders[person].hash(&mut h);
    } else {
        for (gene, e) in &phenotype.shapes {
            for (allele, w) in e.by_allele() {
                if let AlleleKind::Shape { source, .. } = lineage.alleles.get(allele).kind {
                    (gene, source, w.to_bits(), founders[source]).hash(&mut h);
                }
            }
        }
    }
    Job {
        person,
        id,
        fingerprint: h.finish(),
    }
}

/// Where an individual's GLB goes, relative to the output folder.
fn mesh_path(id: &str) -> String {
    format!("individuals/{id}.glb")
}

/// Father's and mother's ids as JSON (`null` for a founder), as the node
/// extras and the manifest both write them.
fn parents_json(pedigree: &Pedigree, person: usize) -> (Value, Value) {
    match pedigree.parents_of(person) {
        Some((f, m)) => (json!(pedigree.persons[f].id), json!(pedigree.persons[m].id)),
        None => (Value::Null, Value::Null),
    }
}

/// An individual's phenotype, node extras and material colours.
fn details(lineage: &Lineage, model: &Model, family: &Family, person: usize) -> Details {
    let pedigree = &lineage.pedigree;
    let id = pedigree.persons[person].id.as_str();
    let phenotype = express(lineage, &family.genotypes[person]);
    let (father, mother) = parents_json(pedigree, person);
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

/// Base colours of the materials named by colour traits (linear RGBA, the
/// material's own alpha kept).
fn material_colours(
    lineage: &Lineage,
    topology: &Topology,
    phenotype: &Phenotype,
) -> Vec<(usize, [f32; 4])> {
    let mut out = Vec::new();
    for (t, colour) in lineage.genome.traits.iter().zip(&phenotype.colours) {
        for m in topology.materials_named(&t.materials) {
            let alpha = topology.materials[m]
                .pbr_metallic_roughness
                .base_color_factor
                .0[3];
            let [r, g, b] = colour.colour.map(srgb_to_linear);
            out.push((m, [r, g, b, alpha]));
        }
    }
    out
}

/// sRGB to linear, as a table: computing it needs `powf`, whose last bit
/// may differ between platforms' maths libraries, and outputs must be
/// byte-identical everywhere. Generated with the sRGB formula
/// (`c / 12.92` up to 0.04045, else `((c + 0.055) / 1.055)^2.4`).
#[rustfmt::skip]
const SRGB_TO_LINEAR: [f32; 256] = [
    0.0e+00, 3.03527e-04, 6.07054e-04, 9.10581e-04, 0.001214108, 0.001517635, 0.001821162, 0.0021246888,
    0.002428216, 0.0027317428, 0.00303527, 0.0033465358, 0.0036765074, 0.004024717, 0.004391442, 0.0047769533,
    0.0051815165, 0.0056053917, 0.006048833, 0.0065120906, 0.00699541, 0.007499032, 0.008023193, 0.008568126,
    0.009134059, 0.009721218, 0.010329823, 0.010960094, 0.011612245, 0.012286488, 0.0129830325, 0.013702083,
    0.014443844, 0.015208514, 0.015996294, 0.016807375, 0.017641954, 0.01850022, 0.019382361, 0.020288562,
    0.02121901, 0.022173885, 0.023153367, 0.024157632, 0.02518686, 0.026241222, 0.027320892, 0.02842604,
    0.029556835, 0.030713445, 0.031896032, 0.033104766, 0.034339808, 0.035601314, 0.03688945, 0.038204372,
    0.039546236, 0.0409152, 0.04231141, 0.04373503, 0.045186203, 0.046665087, 0.048171826, 0.049706567,
    0.051269457, 0.052860647, 0.054480277, 0.05612849, 0.05780543, 0.059511237, 0.061246052, 0.063010015,
    0.064803265, 0.06662594, 0.06847817, 0.070360094, 0.07227185, 0.07421357, 0.07618538, 0.07818742,
    0.08021982, 0.08228271, 0.08437621, 0.08650046, 0.08865558, 0.09084171, 0.093058966, 0.09530747,
    0.09758735, 0.099898726, 0.10224173, 0.104616486, 0.107023105, 0.10946171, 0.11193243, 0.114435375,
    0.116970666, 0.11953843, 0.122138776, 0.12477182, 0.12743768, 0.13013647, 0.13286832, 0.13563333,
    0.13843161, 0.14126329, 0.14412847, 0.14702727, 0.14995979, 0.15292615, 0.15592647, 0.15896083,
    0.16202937, 0.1651322, 0.1682694, 0.17144111, 0.1746474, 0.17788842, 0.18116425, 0.18447499,
    0.18782078, 0.19120169, 0.19461784, 0.19806932, 0.20155625, 0.20507874, 0.20863687, 0.21223076,
    0.2158605, 0.2195262, 0.22322796, 0.22696587, 0.23074006, 0.23455058, 0.23839757, 0.24228112,
    0.24620132, 0.25015828, 0.2541521, 0.25818285, 0.26225066, 0.2663556, 0.2704978, 0.2746773,
    0.27889428, 0.28314874, 0.28744084, 0.29177064, 0.29613826, 0.30054379, 0.3049873, 0.30946892,
    0.31398872, 0.31854677, 0.3231432, 0.3277781, 0.33245152, 0.33716363, 0.34191442, 0.34670407,
    0.3515326, 0.35640013, 0.3613068, 0.3662526, 0.3712377, 0.37626213, 0.38132602, 0.38642943,
    0.39157248, 0.39675522, 0.40197778, 0.4072402, 0.4125426, 0.41788507, 0.42326766, 0.4286905,
    0.43415365, 0.43965718, 0.4452012, 0.4507858, 0.45641103, 0.462077, 0.4677838, 0.47353148,
    0.47932017, 0.48514995, 0.49102086, 0.49693298, 0.5028865, 0.50888133, 0.5149177, 0.52099556,
    0.5271151, 0.5332764, 0.5394795, 0.54572445, 0.55201143, 0.5583404, 0.5647115, 0.57112485,
    0.57758045, 0.58407843, 0.59061885, 0.59720176, 0.60382736, 0.61049557, 0.6172066, 0.6239604,
    0.63075715, 0.63759685, 0.6444797, 0.65140563, 0.65837485, 0.6653873, 0.67244315, 0.6795425,
    0.6866853, 0.69387174, 0.7011019, 0.70837575, 0.7156935, 0.7230551, 0.73046076, 0.7379104,
    0.7454042, 0.7529422, 0.7605245, 0.76815116, 0.7758222, 0.7835378, 0.7912979, 0.7991027,
    0.80695224, 0.8148466, 0.82278574, 0.8307699, 0.838799, 0.8468732, 0.8549926, 0.8631572,
    0.8713671, 0.8796224, 0.8879231, 0.8962694, 0.9046612, 0.91309863, 0.92158186, 0.9301109,
    0.9386857, 0.9473065, 0.9559733, 0.9646863, 0.9734453, 0.9822506, 0.9911021, 1.0,
];

fn srgb_to_linear(c: u8) -> f32 {
    SRGB_TO_LINEAR[usize::from(c)]
}

/// Expresses (or, for founders, copies) one individual and encodes its GLB.
fn encode(
    lineage: &Lineage,
    model: &Model,
    job: &Job<'_>,
    details: &Details,
    pos: &mut Vec<Vec3>,
    nor: &mut Vec<Vec3>,
    bytes: &mut Vec<u8>,
) {
    let (positions, normals): (&[Vec3], &[Vec3]) = if lineage.pedigree.is_founder(job.person) {
        model.founder(job.person)
    } else {
        model.express(
            details.phenotype.sex,
            &details.phenotype.shapes,
            &lineage.alleles,
            pos,
            nor,
        );
        (pos, nor)
    };
    let content = GlbContent {
        topology: &model.topology,
        positions,
        normals,
        name: job.id,
        extras: &details.extras,
        colours: &details.colours,
    };
    glb::write(&content, bytes);
}

fn write_manifest(
    lineage: &Lineage,
    family: &Family,
    jobs: &[Job<'_>],
    drawing: &crate::layout::Layout,
    staging: &Staging,
) -> Result<()> {
    let path = staging.dir().join(MANIFEST);
    let io = |e| Error::io("write", &path, e);
    let file = std::fs::File::create(&path).map_err(|e| Error::io("create", &path, e))?;
    let mut w = BufWriter::new(file);
    let pedigree = &lineage.pedigree;
    // Streamed one individual at a time: memory stays flat in their number.
    write!(
        w,
        "{{\n  \"format\": \"kindred.manifest\",\n  \"version\": 1,\n  \"lineage\": {},\n  \"seed\": {},\n  \"individuals\": [",
        json!(lineage.name),
        lineage.seed
    )
    .map_err(io)?;
    for (k, job) in jobs.iter().enumerate() {
        let p = job.person;
        let (father, mother) = parents_json(pedigree, p);
        let phenotype = express(lineage, &family.genotypes[p]);
        let entry = json!({
            "id": job.id,
            "sex": family.sexes[p].as_str(),
            "generation": pedigree.generation[p],
            "founder": pedigree.is_founder(p),
            "father": father,
            "mother": mother,
            "mesh": mesh_path(job.id),
            "layout": drawing.positions[p],
            "genotype": genotype_json(lineage, &family.genotypes[p]),
            "phenotype": phenotype_json(lineage, &phenotype),
            "hidden": hidden_json(lineage, &family.genotypes[p], &phenotype),
            "origin": origin_json(lineage, &family.genotypes[p], pedigree.is_founder(p)),
        });
        write!(w, "{}\n    {}", if k == 0 { "" } else { "," }, entry).map_err(io)?;
    }
    let couples: Vec<Value> = pedigree
        .couples
        .iter()
        .map(|c| {
            json!({
                "father": pedigree.persons[c.father].id,
                "mother": pedigree.persons[c.mother].id,
                "children": c.children.iter().map(|&ch| pedigree.persons[ch].id.as_str()).collect::<Vec<_>>(),
            })
        })
        .collect();
    let connectors = connectors_json(pedigree, &drawing.connectors);
    write!(
        w,
        "\n  ],\n  \"couples\": {},\n  \"connectors\": {connectors}\n}}\n",
        Value::Array(couples)
    )
    .map_err(io)?;
    w.flush().map_err(io)
}

fn previous_fingerprints(out: &Path) -> BTreeMap<String, u64> {
    let Ok(text) = std::fs::read_to_string(out.join(STATE)) else {
        return BTreeMap::new();
    };
    let Ok(value) = serde_json::from_str::<Value>(&text) else {
        return BTreeMap::new();
    };
    value
        .get("fingerprints")
        .and_then(Value::as_object)
        .map(|m| {
            m.iter()
                .filter_map(|(k, v)| Some((k.clone(), u64::from_str_radix(v.as_str()?, 16).ok()?)))
                .collect()
        })
        .unwrap_or_default()
}

/// Hash of everything shared by all individuals: kindred's version, the
/// settings, topology, averages and zones.
fn model_fingerprint(lineage: &Lineage, model: &Model) -> u64 {
    let mut h = StableHasher::default();
    env!("CARGO_PKG_VERSION").hash(&mut h);
    format!("{:?}{:?}", lineage.mesh.expression, lineage.mesh.normals).hash(&mut h);
    model.fingerprint(&mut h);
    h.finish()
}

fn founder_fingerprint(model: &Model, founder: usize) -> u64 {
    let mut h = StableHasher::default();
    let (p, n) = model.founder(founder);
    for v in p.iter().chain(n) {
        v.to_array().map(f32::to_bits).hash(&mut h);
    }
    h.finish()
}
