//! Loading and validating lineage, genome and region TOML files.
//!
//! [`load`] reads a lineage file and everything it names (genome, regions),
//! checks it all and either returns a [`Lineage`] or every problem found, each
//! with its file, line and column. The schema is in [`schema`].
//!
//! The checks are grouped by the kind of mistake they catch, each a file
//! adding methods to `Validator`: `source.rs` (reading and parsing),
//! `confine.rs` (paths that leave the lineage's folder), `genes.rs` (the
//! genome and names of genes and traits), `founders.rs` (founders and their
//! alleles), `pedigree.rs` (ids and couples), `mesh.rs` (mesh settings and
//! regions), `population.rs` (populations, migrations, `[output]`) and
//! `mutation.rs` (a population's `mutation` table); `field.rs` builds the field paths problems name, `convert.rs`
//! turns the schema's enums into the domain's.

pub mod raw;
pub mod schema;

mod confine;
mod convert;
mod field;
mod founders;
mod genes;
mod genome;
mod lines;
mod mesh;
mod mutation;
mod output;
mod pedigree;
mod population;
mod source;
mod suggest;

use std::ops::Range;
use std::path::{Path, PathBuf};

use crate::error::{Error, Problem, Result};
use crate::genetics::alleles::MAX_ALLELES;
use crate::lineage::{DEFAULT_MEIOSES_PER_PARENT, Lineage, MAX_MEIOSES_PER_PARENT};
use confine::Root;
use founders::FounderDraft;
pub(crate) use source::Source;
pub(crate) use suggest::closest;

pub use genome::{DEFAULT_GENOME, MAX_GENES, MAX_LENGTH_CM, parse_genome};

/// The largest genome or regions TOML file (and weight map) kindred reads.
pub const MAX_TOML_BYTES: u64 = crate::input::MAX_TEXT_BYTES;
/// The largest lineage file: a million individuals take about 60 MB of
/// TOML (scripts/make_lineage.py), so lineage files have a limit of their own.
pub const MAX_LINEAGE_BYTES: u64 = 256 * 1024 * 1024;

/// How a lineage is loaded.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LoadOptions {
    /// The folder that every path named by the lineage (founder and average
    /// meshes, genome, regions, weight maps) must stay in. `None`: the folder
    /// of the lineage file. `kindred watch` passes its drop folder.
    pub root: Option<PathBuf>,
    /// Allow absolute paths, `..` and symlinks that lead out of `root`
    /// (`--allow-outside`).
    pub allow_outside: bool,
    /// Check the populations but do not simulate them into the pedigree
    /// (`kindred report` simulates them itself, keeping only summaries, so
    /// it is not bound by the individuals limit).
    pub plan_only: bool,
}

/// Loads and validates a lineage file and the files it names, with every
/// path confined to the lineage file's folder.
pub fn load(path: &Path) -> Result<Lineage> {
    load_with(path, &LoadOptions::default())
}

/// Loads and validates a lineage file and the files it names.
pub fn load_with(path: &Path, options: &LoadOptions) -> Result<Lineage> {
    let text = source::read_lineage_text(path).map_err(|p| Error::Lineage(vec![p]))?;
    load_str_with(path, &text, options)
}

/// Validates a lineage given as text; `path` names it and anchors relative
/// paths, which are confined to its folder.
pub fn load_str(path: &Path, text: &str) -> Result<Lineage> {
    load_str_with(path, text, &LoadOptions::default())
}

/// Validates a lineage given as text, with `options`.
pub fn load_str_with(path: &Path, text: &str, options: &LoadOptions) -> Result<Lineage> {
    let source = Source::new(path, text);
    let file: schema::LineageFile = source.parse().map_err(|p| Error::Lineage(vec![p]))?;
    let base = path.parent().unwrap_or(Path::new("")).to_path_buf();
    let root = (!options.allow_outside).then(|| {
        let shown = options.root.clone().unwrap_or_else(|| base.clone());
        Root::new(shown, options.root.is_some())
    });
    let mut v = Validator {
        source,
        base,
        root,
        problems: Vec::new(),
        read: Vec::new(),
        plan_only: options.plan_only,
    };
    let lineage = v.lineage(file);
    let mut problems = v.problems;
    problems.sort();
    problems.dedup();
    match lineage {
        Some(lineage) if problems.is_empty() => Ok(lineage),
        _ => Err(Error::Lineage(problems)),
    }
}

struct Validator<'a> {
    source: Source<'a>,
    base: PathBuf,
    /// Where named files must stay (`None`: anywhere).
    root: Option<Root>,
    problems: Vec<Problem>,
    /// Files read besides the lineage file (genome, regions).
    read: Vec<PathBuf>,
    /// See [`LoadOptions::plan_only`].
    plan_only: bool,
}

impl Validator<'_> {
    fn report(&mut self, span: Range<usize>, field: impl Into<String>, message: impl Into<String>) {
        let p = self.source.problem(span, field, message);
        self.problems.push(p);
    }

    /// Validates a parsed lineage file, in the order each part needs the
    /// ones before it: header, genome, ids, founders' alleles, pedigree, mesh.
    fn lineage(&mut self, file: schema::LineageFile) -> Option<Lineage> {
        let header = &file.lineage;
        let name = header.name.get_ref().clone();
        let (seed, meioses) = self.header(header);

        let mut genome = self.genome(header)?;
        self.palettes(&file, &mut genome);
        let ids = self.ids(&file)?;
        // `[output]` alone (say a pack `format`) plans no population; an
        // `express` is checked even without one.
        let declares_populations = !(file.population.is_empty()
            && file.migration.is_empty()
            && file
                .output
                .as_ref()
                .is_none_or(|o| o.get_ref().express.is_none()));
        let plan = if declares_populations {
            Some(self.world(&file, &genome, &ids)?)
        } else {
            None
        };

        let drafts: Vec<FounderDraft> = file
            .founder
            .into_iter()
            .map(|spec| FounderDraft { spec })
            .collect();
        let dominance = self.dominance(&file.dominance, &genome);
        let (mut alleles, founder_genotypes) =
            self.founder_alleles(&genome, &drafts, &ids.index, seed as u64, &file.dominance);
        if alleles.len() >= MAX_ALLELES {
            // `intern` saturated: some genotypes hold a placeholder id.
            self.report(
                0..0,
                "founder",
                format!(
                    "the founders bring more than {MAX_ALLELES} distinct alleles (shape genes x founders); use fewer founders or shape genes"
                ),
            );
            return None;
        }

        let (persons, meshes) = self.persons(&drafts, founder_genotypes, &file.couple);
        let pedigree = self.pedigree(persons, &file.couple, drafts.len(), &ids);
        let mesh = self.mesh_settings(&file.mesh, &file.region, &genome);
        let mut warnings = self.warnings(&genome, &mesh, &meshes);
        let pedigree = pedigree?;
        warnings.extend(self.carrier_warnings(&genome, &alleles, &dominance, &pedigree));
        let (pedigree, populations) = match plan {
            None => (pedigree, None),
            Some(plan) => {
                if !self.mutation_capacity(&file.population, &plan.0, alleles.len()) {
                    return None;
                }
                let seed = seed.max(0) as u64;
                self.populate(pedigree, &genome, &mut alleles, plan, seed, &mut warnings)?
            }
        };
        let output = self.output(file.output.as_ref().map(|o| o.get_ref()));
        let mut meshes = meshes;
        meshes.resize(pedigree.persons.len(), None);
        Some(Lineage {
            name,
            seed: seed.max(0) as u64,
            file: self.source.path.to_path_buf(),
            genome,
            alleles,
            dominance,
            pedigree,
            meioses_per_parent: meioses,
            meshes,
            mesh,
            output,
            warnings,
            sources: std::mem::take(&mut self.read),
            populations,
        })
    }

    /// The lineage's name, seed and meioses per parent.
    fn header(&mut self, header: &schema::Header) -> (i64, u32) {
        self.check_id(&header.name, "lineage.name");
        let seed = *header.seed.get_ref();
        if seed < 0 {
            self.report(
                header.seed.span(),
                "lineage.seed",
                "the seed must be between 0 and 9223372036854775807",
            );
        }
        let meioses = match &header.meioses_per_parent {
            None => DEFAULT_MEIOSES_PER_PARENT,
            Some(m) => match u32::try_from(*m.get_ref()) {
                Ok(v) if (1..=MAX_MEIOSES_PER_PARENT).contains(&v) => v,
                _ => {
                    self.report(
                        m.span(),
                        "lineage.meioses_per_parent",
                        format!("must be between 1 and {MAX_MEIOSES_PER_PARENT}"),
                    );
                    DEFAULT_MEIOSES_PER_PARENT
                }
            },
        };
        (seed, meioses)
    }
}
