//! A validated lineage: everything a run needs, resolved and checked.
//!
//! Built by [`crate::config::load`] from the TOML files; read by the
//! genetics, mesh and output stages. Paths are resolved relative to the
//! lineage file; every item keeps the [`Location`] it was declared at so that
//! later stages (meshes, regions) can still name the file, line and column.

use std::path::PathBuf;

use crate::error::{Location, Problem};
use crate::genetics::family::{Family, breed};
use crate::genetics::pedigree::Pedigree;
use crate::genetics::population::World;
use crate::genetics::{AlleleTable, DominanceMode, GeneIndex, Genome};

/// `meioses_per_parent` when not written (no longer used by breeding).
pub const DEFAULT_MEIOSES_PER_PARENT: u32 = 32;
/// The most meioses per parent a lineage may ask for.
pub const MAX_MEIOSES_PER_PARENT: u32 = 4096;
/// What a build writes per individual (`[output] format`, or `run --pack`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum OutputFormat {
    /// `individuals/<id>.glb`, one GLB each.
    #[default]
    Glb,
    /// `pack/part-NNNNN.glb`: shared mesh and morph targets, one node each
    /// ([`crate::pack`]).
    Pack,
}

/// `[output]`'s settings of how a run writes (besides whom it expresses,
/// which the population plan holds).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OutputSettings {
    /// `format`: what a run writes per individual.
    pub format: OutputFormat,
    /// `part_size`: the most individuals per pack part (1 to
    /// [`crate::pack::PART_SIZE`], the default).
    pub part_size: usize,
}

impl Default for OutputSettings {
    fn default() -> Self {
        OutputSettings {
            format: OutputFormat::Glb,
            part_size: crate::pack::PART_SIZE,
        }
    }
}

/// The most individuals (founders and children) in one lineage: memory
/// grows by a bounded amount per individual (genotypes, pedigree, ids;
/// docs/performance.md measures it), and meshes are streamed.
pub const MAX_INDIVIDUALS: usize = 2_000_000;
/// The longest id (ids become file names).
pub const MAX_ID_LEN: usize = 64;

/// Whether `id` may name an individual or a lineage: 1 to [`MAX_ID_LEN`]
/// ASCII letters, digits, `_`, `-` or `.`, not starting with `.`, so that it
/// is a safe file name everywhere (`individuals/<id>.glb`, `out/<name>`).
pub fn is_valid_id(id: &str) -> bool {
    !id.is_empty()
        && id.len() <= MAX_ID_LEN
        && !id.starts_with('.')
        && id
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'))
}

/// A file named by the lineage, resolved, with where it was named.
#[derive(Clone, Debug, PartialEq)]
pub struct FileRef {
    /// Resolved path.
    pub path: PathBuf,
    /// As written in the TOML.
    pub written: String,
    /// Where it was written.
    pub declared_at: Location,
}

impl FileRef {
    /// A problem about this file, placed at its declaration.
    pub fn problem(&self, field: impl Into<String>, message: impl Into<String>) -> Problem {
        Problem::new(self.declared_at.clone(), field, message)
    }
}

/// How shape alleles are expressed on the mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExpressionModel {
    /// Region displacement fields (default).
    Region,
    /// The paper's Figure 10: landmark displacement with linear falloff.
    Landmark,
}

/// How normals are produced.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NormalModel {
    /// Blend the founders' normals with the positions' weights.
    Blend,
    /// Recompute area-weighted normals, welded across UV seams.
    Recompute,
}

/// Where a landmark is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LandmarkAt {
    /// A vertex index in the concatenated primitives.
    Vertex(u32),
    /// A position in the GLB's coordinates, snapped to the nearest vertex.
    Position([f64; 3]),
}

/// One landmark of a region.
#[derive(Clone, Debug, PartialEq)]
pub struct LandmarkDef {
    /// Anthropometric name, if given.
    pub name: Option<String>,
    /// Where it is.
    pub at: LandmarkAt,
    /// Influence radius (> 0), in mesh units.
    pub radius: f64,
    /// Where it was declared.
    pub declared_at: Location,
}

/// How a shape gene's influence zone is given.
#[derive(Clone, Debug, PartialEq)]
pub enum RegionSource {
    /// Spherical zones around landmarks with linear falloff.
    Landmarks(Vec<LandmarkDef>),
    /// A per-vertex weight map (JSON array of numbers in 0..=1).
    Weights(FileRef),
    /// The weight the other genes leave.
    Rest,
}

/// The influence zone of one shape gene.
#[derive(Clone, Debug, PartialEq)]
pub struct RegionDef {
    /// The gene.
    pub gene: GeneIndex,
    /// The zone.
    pub source: RegionSource,
    /// Where it was declared.
    pub declared_at: Location,
}

/// The `[mesh]` settings and regions.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshSettings {
    /// Expression model.
    pub expression: ExpressionModel,
    /// Normal model.
    pub normals: NormalModel,
    /// Regions, in genome order of their genes.
    pub regions: Vec<RegionDef>,
    /// Given female average mesh.
    pub female_average: Option<FileRef>,
    /// Given male average mesh.
    pub male_average: Option<FileRef>,
}

/// Whom `[output] express` gives a mesh (hand-written persons always get one).
#[derive(Clone, Debug, PartialEq)]
pub enum Express {
    /// Everyone (the default).
    All,
    /// Each population's last generation.
    Last,
    /// These generations of every population.
    Generations(Vec<u32>),
    /// A seeded sample of this many per population, of one generation
    /// (`None`: each population's last).
    Sample {
        /// Persons per population.
        per_population: u32,
        /// The generation sampled.
        generation: Option<u32>,
    },
}

/// A lineage's populations: the simulation's plan and where each simulated
/// person belongs.
#[derive(Clone, Debug, PartialEq)]
pub struct Populations {
    /// Populations and migrations.
    pub world: World,
    /// Whom to express.
    pub express: Express,
    /// Each person's population (listed founders and simulated persons);
    /// empty when not simulated (`LoadOptions::plan_only`).
    pub population_of: Vec<Option<usize>>,
    /// Whether each person gets a mesh; empty when not simulated.
    pub expressed: Vec<bool>,
    /// Persons written by hand (they come first in the pedigree).
    pub hand_written: usize,
}

/// A validated lineage.
#[derive(Clone, Debug)]
pub struct Lineage {
    /// Its name.
    pub name: String,
    /// The seed every draw derives from.
    pub seed: u64,
    /// The lineage file.
    pub file: PathBuf,
    /// Genome layout, with the lineage's palette and material overrides.
    pub genome: Genome,
    /// Every allele of the lineage.
    pub alleles: AlleleTable,
    /// Dominance mode of each gene.
    pub dominance: Vec<DominanceMode>,
    /// Founders, couples, children.
    pub pedigree: Pedigree,
    /// `meioses_per_parent` as written (accepted, and range-checked, for
    /// lineages written when children drew from a couple's pool of that many
    /// meioses). Breeding no longer reads it: each child has meioses of its
    /// own (see [`crate::genetics::family`]).
    pub meioses_per_parent: u32,
    /// Mesh of each person (founders only).
    pub meshes: Vec<Option<FileRef>>,
    /// Expression settings.
    pub mesh: MeshSettings,
    /// `[output]`: what a run writes per individual.
    pub output: OutputSettings,
    /// Things that are allowed but probably not meant (shown by `check`).
    pub warnings: Vec<Problem>,
    /// The files read to build it besides the lineage file (genome, regions).
    pub sources: Vec<PathBuf>,
    /// `[[population]]`s, if any (their persons are in the pedigree).
    pub populations: Option<Populations>,
}

impl Lineage {
    /// Breeds everyone: the genotype and sex of each person.
    pub fn breed(&self) -> Family {
        breed(&self.genome, &self.alleles, &self.pedigree, self.seed)
    }

    /// Whether a person gets a mesh (`[output] express`).
    pub fn is_expressed(&self, person: usize) -> bool {
        self.populations
            .as_ref()
            .and_then(|p| p.expressed.get(person).copied())
            .unwrap_or(true)
    }

    /// The name of a person's population, if any.
    pub fn population_of(&self, person: usize) -> Option<&str> {
        let p = self.populations.as_ref()?;
        let index = (*p.population_of.get(person)?)?;
        Some(p.world.populations[index].name.as_str())
    }

    /// Index of a person by id.
    pub fn person(&self, id: &str) -> Option<usize> {
        self.pedigree.find(id)
    }

    /// The files the lineage names besides its own file: genome, regions,
    /// founder and average meshes, weight maps.
    pub fn inputs(&self) -> Vec<PathBuf> {
        let mut out: Vec<PathBuf> = self.sources.clone();
        out.extend(self.meshes.iter().flatten().map(|f| f.path.clone()));
        out.extend(
            [&self.mesh.female_average, &self.mesh.male_average]
                .into_iter()
                .flatten()
                .map(|f| f.path.clone()),
        );
        for r in &self.mesh.regions {
            if let RegionSource::Weights(f) = &r.source {
                out.push(f.path.clone());
            }
        }
        out
    }
}
