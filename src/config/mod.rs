//! Loading and validating lineage, genome and region TOML files.
//!
//! [`load`] reads a lineage file and everything it names (genome, regions),
//! checks it all and either returns a [`Lineage`] or every problem found, each
//! with its file, line and column. The schema is in [`schema`].

pub mod schema;

mod genome;
mod lines;
mod suggest;

use std::collections::{BTreeMap, BTreeSet};
use std::ops::Range;
use std::path::{Path, PathBuf};

use rand::Rng;
use toml::Spanned;

use crate::error::{Error, Location, Problem, Result};
use crate::genetics::alleles::MAX_ALLELES;
use crate::genetics::pedigree::{Couple, Pedigree, PedigreeError, Person, PersonKind};
use crate::genetics::{
    Allele, AlleleId, AlleleKind, AlleleTable, DominanceMode, GeneKind, Genome, Genotype, Sex,
};
use crate::lineage::{
    DEFAULT_MEIOSES_PER_PARENT, ExpressionModel, FileRef, LandmarkAt, LandmarkDef, Lineage,
    MAX_ID_LEN, MAX_INDIVIDUALS, MAX_MEIOSES_PER_PARENT, MeshSettings, NormalModel, RegionDef,
    RegionSource,
};
use crate::paths::absolute;
use crate::seed::rng_for;
use lines::LineIndex;
pub(crate) use suggest::closest;

pub use genome::{DEFAULT_GENOME, MAX_GENES, MAX_LENGTH_CM, parse_genome};

/// The largest TOML file kindred reads.
pub const MAX_TOML_BYTES: u64 = 16 * 1024 * 1024;

/// A TOML text with its path and line index, for turning spans into locations.
pub(crate) struct Source<'a> {
    pub path: &'a Path,
    pub text: &'a str,
    lines: LineIndex,
}

impl<'a> Source<'a> {
    pub fn new(path: &'a Path, text: &'a str) -> Self {
        Source {
            path,
            text,
            lines: LineIndex::new(text),
        }
    }

    pub fn at(&self, span: Range<usize>) -> Location {
        Location {
            file: self.path.to_path_buf(),
            line_col: Some(self.lines.line_col(self.text, span.start)),
        }
    }

    pub fn problem(
        &self,
        span: Range<usize>,
        field: impl Into<String>,
        message: impl Into<String>,
    ) -> Problem {
        Problem::new(self.at(span), field, message)
    }

    /// Parses the text as `T`, turning a syntax or schema error into a problem.
    pub fn parse<T: serde::de::DeserializeOwned>(&self) -> std::result::Result<T, Problem> {
        toml::from_str(self.text).map_err(|e| {
            let location = match e.span() {
                Some(span) => self.at(span),
                None => Location::file(self.path),
            };
            let message = e.message().trim_end();
            // A misspelt field is not a syntax error: say what to do about it.
            let advice = if message.starts_with("unknown field") {
                "check its spelling or remove it"
            } else {
                "fix the TOML syntax or field"
            };
            Problem::new(location, "", format!("{message} ({advice})"))
        })
    }
}

/// Reads a UTF-8 input file within the size limit, as a problem on failure.
pub(crate) fn read_text(path: &Path, what: &str) -> std::result::Result<String, Problem> {
    use crate::input::read_text_limited;
    let message = match read_text_limited(path, MAX_TOML_BYTES) {
        Ok(Some(text)) => return Ok(text),
        Ok(None) => format!("{what} is not UTF-8 text; save it as UTF-8"),
        Err(e) => format!("{what} {}", e.message()),
    };
    Err(Problem::new(Location::file(path), "", message))
}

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
}

/// Loads and validates a lineage file and the files it names, with every
/// path confined to the lineage file's folder.
pub fn load(path: &Path) -> Result<Lineage> {
    load_with(path, &LoadOptions::default())
}

/// Loads and validates a lineage file and the files it names.
pub fn load_with(path: &Path, options: &LoadOptions) -> Result<Lineage> {
    let text = read_text(path, "the lineage file").map_err(|p| Error::Lineage(vec![p]))?;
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
}

/// The folder a lineage's files are confined to.
#[derive(Clone, Debug)]
struct Root {
    /// As given, for messages.
    shown: PathBuf,
    /// Absolute and lexically normalised.
    lexical: PathBuf,
    /// With symlinks resolved (when the folder exists).
    real: Option<PathBuf>,
    /// A drop folder given by `watch` rather than the lineage's own folder.
    drop_folder: bool,
}

impl Root {
    fn new(shown: PathBuf, drop_folder: bool) -> Self {
        let dir = if shown.as_os_str().is_empty() {
            Path::new(".")
        } else {
            shown.as_path()
        };
        Root {
            lexical: absolute(dir),
            real: std::fs::canonicalize(dir).ok(),
            shown,
            drop_folder,
        }
    }

    fn describe(&self) -> String {
        let shown = if self.shown.as_os_str().is_empty() {
            ".".to_string()
        } else {
            self.shown.display().to_string()
        };
        if self.drop_folder {
            format!("the drop folder {shown}")
        } else {
            format!("the lineage's folder {shown}")
        }
    }

    /// Why `written` (relative to `base`) leads out of the root, if it does.
    fn escape(&self, base: &Path, written: &str) -> Option<String> {
        let named = Path::new(written);
        if named.is_absolute() || named.has_root() {
            return Some(format!(
                "'{written}' is an absolute path; name it relative to {}",
                self.describe()
            ));
        }
        let joined = base.join(named);
        if !absolute(&joined).starts_with(&self.lexical) {
            return Some(format!(
                "'{written}' climbs out of {} with '..'",
                self.describe()
            ));
        }
        // Symlinks: resolve the deepest part of the path that exists.
        let real_root = self.real.as_ref()?;
        let mut existing = joined.as_path();
        loop {
            if let Ok(real) = std::fs::canonicalize(existing) {
                if !real.starts_with(real_root) {
                    return Some(format!(
                        "'{written}' leads through a symlink to {}, outside {}",
                        real.display(),
                        self.describe()
                    ));
                }
                return None;
            }
            existing = existing.parent()?;
        }
    }
}

/// Founder data gathered before alleles are interned.
struct FounderDraft {
    spec: Spanned<schema::Founder>,
}

impl Validator<'_> {
    fn report(&mut self, span: Range<usize>, field: impl Into<String>, message: impl Into<String>) {
        let p = self.source.problem(span, field, message);
        self.problems.push(p);
    }

    /// Reads a file the lineage names at `name`; a failure is placed at that
    /// name, with the resolved path.
    fn read_named(
        &mut self,
        name: &Spanned<String>,
        path: &Path,
        what: &str,
        field: &str,
    ) -> std::result::Result<String, Problem> {
        self.read.push(path.to_path_buf());
        read_text(path, what).map_err(|p| {
            self.source.problem(
                name.span(),
                field,
                format!("{} ({})", p.message, path.display()),
            )
        })
    }

    fn file_ref(&mut self, name: &Spanned<String>, field: &str) -> FileRef {
        self.confined(name, field);
        FileRef {
            path: self.base.join(name.get_ref()),
            written: name.get_ref().clone(),
            declared_at: self.source.at(name.span()),
        }
    }

    /// Reports a path that leads out of the root; returns whether it stays in.
    fn confined(&mut self, name: &Spanned<String>, field: &str) -> bool {
        if name.get_ref().trim().is_empty() {
            self.report(
                name.span(),
                field,
                "the path is empty; name a file (relative to the lineage file)",
            );
            return false;
        }
        let Some(why) = self
            .root
            .as_ref()
            .and_then(|r| r.escape(&self.base, name.get_ref()))
        else {
            return true;
        };
        self.report(
            name.span(),
            field,
            format!("{why}; copy the file inside it, or pass --allow-outside to allow it"),
        );
        false
    }

    fn lineage(&mut self, file: schema::LineageFile) -> Option<Lineage> {
        let header = &file.lineage;
        let name = header.name.get_ref().clone();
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

        let mut genome = self.genome(header)?;
        self.palettes(&file, &mut genome);

        let founder_ids: Vec<&Spanned<String>> =
            file.founder.iter().map(|f| &f.get_ref().id).collect();
        let child_ids: Vec<&Spanned<String>> = file
            .couple
            .iter()
            .flat_map(|c| c.get_ref().children.iter().map(|ch| &ch.get_ref().id))
            .collect();
        if founder_ids.len() + child_ids.len() > MAX_INDIVIDUALS {
            self.report(
                0..0,
                "",
                format!("a lineage may hold at most {MAX_INDIVIDUALS} individuals"),
            );
            return None;
        }
        let mut ids: BTreeMap<String, usize> = BTreeMap::new();
        let mut spans: Vec<Range<usize>> = Vec::new();
        for (i, id) in founder_ids.iter().chain(child_ids.iter()).enumerate() {
            self.check_id(id, "id");
            if let Some(&first) = ids.get(id.get_ref()) {
                let (line, _) = self
                    .source
                    .at(spans[first].clone())
                    .line_col
                    .unwrap_or((0, 0));
                self.report(
                    id.span(),
                    "id",
                    format!(
                        "'{}' is already defined on line {line}; ids must be unique",
                        id.get_ref()
                    ),
                );
            } else {
                ids.insert(id.get_ref().clone(), i);
            }
            spans.push(id.span());
        }
        if founder_ids.is_empty() {
            self.report(
                0..0,
                "founder",
                "the lineage has no founders; add [[founder]] tables",
            );
        }

        let drafts: Vec<FounderDraft> = file
            .founder
            .into_iter()
            .map(|spec| FounderDraft { spec })
            .collect();
        let dominance = self.dominance(&file.dominance, &genome);
        let (alleles, founder_genotypes) =
            self.founder_alleles(&genome, &drafts, &ids, seed as u64, &file.dominance);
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

        let mut persons: Vec<Person> = Vec::new();
        let mut meshes: Vec<Option<FileRef>> = Vec::new();
        for (draft, genotype) in drafts.iter().zip(founder_genotypes) {
            let spec = draft.spec.get_ref();
            persons.push(Person {
                id: spec.id.get_ref().clone(),
                kind: PersonKind::Founder {
                    sex: sex(*spec.sex.get_ref()),
                    genotype,
                },
            });
            let field = format!("founder \"{}\".mesh", spec.id.get_ref());
            meshes.push(spec.mesh.as_ref().map(|m| self.file_ref(m, &field)));
        }
        for couple in &file.couple {
            for child in &couple.get_ref().children {
                let child = child.get_ref();
                persons.push(Person {
                    id: child.id.get_ref().clone(),
                    kind: PersonKind::Child {
                        sex: child.sex.as_ref().map(|s| sex(*s.get_ref())),
                    },
                });
                meshes.push(None);
            }
        }
        let lookup = |id: &str| -> Option<usize> {
            // The first definition wins; duplicates are already reported.
            ids.get(id).copied()
        };
        let mut couples = Vec::new();
        let mut next_child = drafts.len();
        let mut couple_spans = Vec::new();
        let mut dropped_children = BTreeSet::new();
        for (c, couple) in file.couple.iter().enumerate() {
            let spec = couple.get_ref();
            let resolve = |name: &Spanned<String>, role: &str, v: &mut Self| {
                let found = lookup(name.get_ref());
                if found.is_none() {
                    v.report(
                        name.span(),
                        format!("couple[{c}].{role}"),
                        format!(
                            "'{}' is not defined; add a [[founder]] or a child with this id",
                            crate::paths::shown(name.get_ref())
                        ),
                    );
                }
                found
            };
            let father = resolve(&spec.father, "father", self);
            let mother = resolve(&spec.mother, "mother", self);
            let children: Vec<usize> = (next_child..next_child + spec.children.len()).collect();
            next_child += spec.children.len();
            if let (Some(father), Some(mother)) = (father, mother) {
                couples.push(Couple {
                    father,
                    mother,
                    children,
                });
                couple_spans.push((c, spec.father.span(), spec.mother.span()));
            } else {
                dropped_children.extend(children);
            }
        }
        // A child listed twice (same id) resolves to its first index; only
        // well-formed couples go on to the structural checks.
        let pedigree = match Pedigree::new(persons, couples) {
            Ok(p) => Some(p),
            Err(errors) => {
                // Ids by person index, built once (not searched per problem).
                let mut names: Vec<Option<&str>> = vec![None; spans.len()];
                for (n, &i) in &ids {
                    if let Some(slot) = names.get_mut(i) {
                        *slot = Some(n.as_str());
                    }
                }
                for e in errors {
                    if matches!(e, PedigreeError::Orphan { person } if dropped_children.contains(&person))
                    {
                        continue;
                    }
                    self.pedigree_problem(e, &spans, &couple_spans, &names);
                }
                None
            }
        };
        let mesh = self.mesh_settings(&file.mesh, &file.region, &genome);
        let mut warnings = self.warnings(&genome, &mesh, &meshes);
        let pedigree = pedigree?;
        warnings.extend(self.carrier_warnings(&genome, &alleles, &dominance, &pedigree));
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
            warnings,
            sources: std::mem::take(&mut self.read),
        })
    }

    /// Ids become file names: keep them portable.
    fn check_id(&mut self, id: &Spanned<String>, field: &str) {
        let s = id.get_ref();
        let ok = !s.is_empty()
            && s.len() <= MAX_ID_LEN
            && !s.starts_with('.')
            && s.chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'));
        if !ok {
            self.report(
                id.span(),
                field,
                format!(
                    "'{}'{} is not a valid id: use 1 to {MAX_ID_LEN} letters, digits, '_', '-' or '.', not starting with '.'",
                    crate::paths::shown(s),
                    if s.len() > MAX_ID_LEN {
                        format!(" ({} characters)", s.chars().count())
                    } else {
                        String::new()
                    }
                ),
            );
        }
    }

    fn genome(&mut self, header: &schema::Header) -> Option<Genome> {
        let spec = header
            .genome
            .as_ref()
            .map(|g| g.get_ref().as_str())
            .unwrap_or("default");
        let result = if spec == "default" {
            parse_genome(Path::new("<default genome>"), DEFAULT_GENOME)
        } else {
            let name = header.genome.as_ref()?;
            if !self.confined(name, "lineage.genome") {
                return None;
            }
            let path = self.base.join(spec);
            match self.read_named(name, &path, "the genome file", "lineage.genome") {
                Ok(text) => parse_genome(&path, &text),
                Err(p) => Err(vec![p]),
            }
        };
        match result {
            Ok(mut genome) => {
                if let Some(c) = &header.crossover {
                    genome.crossover = genome::crossover(*c.get_ref());
                }
                Some(genome)
            }
            Err(problems) => {
                self.problems.extend(problems);
                None
            }
        }
    }

    fn palettes(&mut self, file: &schema::LineageFile, genome: &mut Genome) {
        for (name, palette) in &file.palette {
            let Some(t) = genome.traits.iter().position(|t| &t.name == name.get_ref()) else {
                self.report(
                    name.span(),
                    format!("palette.{}", name.get_ref()),
                    unknown_trait(genome, name.get_ref()),
                );
                continue;
            };
            let field = format!("palette.{}", name.get_ref());
            let colour = &genome.traits[t];
            if let Some(colours) = genome::palette(
                &self.source,
                palette,
                colour.rule,
                colour.genes.len(),
                &field,
                &mut self.problems,
            ) {
                genome.traits[t].palette = colours;
            }
        }
        for (name, materials) in &file.materials {
            match genome.traits.iter_mut().find(|t| &t.name == name.get_ref()) {
                Some(t) => t.materials = materials.clone(),
                None => {
                    let msg = unknown_trait(genome, name.get_ref());
                    self.report(name.span(), format!("materials.{}", name.get_ref()), msg);
                }
            }
        }
    }

    fn dominance(&mut self, spec: &schema::Dominance, genome: &Genome) -> Vec<DominanceMode> {
        let default = spec.mode.map_or(DominanceMode::Complete, mode);
        let mut modes = vec![default; genome.len()];
        for (name, m) in &spec.genes {
            match self.shape_gene(genome, name, &format!("dominance.genes.{}", name.get_ref())) {
                Some(g) => modes[g] = mode(*m),
                None => continue,
            }
        }
        if let Some(range) = &spec.weight_range {
            let [lo, hi] = *range.get_ref();
            if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && lo <= hi) {
                self.report(
                    range.span(),
                    "dominance.weight_range",
                    "must be [low, high] with 0 < low <= high",
                );
            }
        }
        modes
    }

    /// Looks up a shape gene by name, reporting unknown or non-shape genes.
    fn shape_gene(
        &mut self,
        genome: &Genome,
        name: &Spanned<String>,
        field: &str,
    ) -> Option<usize> {
        match genome.gene(name.get_ref()) {
            Some(g) if genome.genes[g].kind == GeneKind::Shape => Some(g),
            Some(_) => {
                self.report(
                    name.span(),
                    field,
                    format!("'{}' is not a shape gene", name.get_ref()),
                );
                None
            }
            None => {
                self.report(name.span(), field, unknown_gene(genome, name.get_ref()));
                None
            }
        }
    }

    /// Interns every founder allele and builds the founders' genotypes.
    fn founder_alleles(
        &mut self,
        genome: &Genome,
        drafts: &[FounderDraft],
        ids: &BTreeMap<String, usize>,
        seed: u64,
        dominance: &schema::Dominance,
    ) -> (AlleleTable, Vec<Genotype>) {
        let mut table = AlleleTable::default();
        let chromosomes = genome.chromosomes.len();
        let founder_index = |id: &str| ids.get(id).copied().filter(|&i| i < drafts.len());
        let weight_range = dominance
            .weight_range
            .as_ref()
            .map(|r| *r.get_ref())
            .filter(|[lo, hi]| lo.is_finite() && hi.is_finite() && *lo > 0.0 && lo <= hi);

        // Dominance and weight of each founder's own shape alleles.
        let mut own: Vec<Vec<(bool, f64)>> = Vec::new();
        for draft in drafts {
            let f = draft.spec.get_ref();
            let id = f.id.get_ref();
            let mut declared: BTreeMap<usize, bool> = BTreeMap::new();
            for (list, dominant, field) in [
                (&f.dominant, true, "dominant"),
                (&f.recessive, false, "recessive"),
            ] {
                for name in list {
                    let field = format!("founder \"{id}\".{field}");
                    if let Some(g) = self.shape_gene(genome, name, &field)
                        && declared.insert(g, dominant).is_some_and(|d| d != dominant)
                    {
                        self.report(
                            name.span(),
                            field,
                            format!(
                                "'{}' is listed as both dominant and recessive",
                                name.get_ref()
                            ),
                        );
                    }
                }
            }
            let mut weights: BTreeMap<usize, f64> = BTreeMap::new();
            for (name, w) in &f.weights {
                let field = format!("founder \"{id}\".weights.{}", name.get_ref());
                if let Some(g) = self.shape_gene(genome, name, &field) {
                    let w = *w.get_ref();
                    if w.is_finite() && w > 0.0 {
                        weights.insert(g, w);
                    } else {
                        self.report(
                            f.weights
                                .get_key_value(name)
                                .map_or(name.span(), |(_, v)| v.span()),
                            field,
                            "a weight must be a positive number",
                        );
                    }
                }
            }
            let per_gene = (0..genome.len())
                .map(|g| {
                    let gene = &genome.genes[g].name;
                    let dominant = declared.get(&g).copied().unwrap_or_else(|| {
                        rng_for(seed, &["dominance", id, gene]).random::<bool>()
                    });
                    let weight = weights
                        .get(&g)
                        .copied()
                        .unwrap_or_else(|| match weight_range {
                            Some([lo, hi]) if lo < hi => {
                                rng_for(seed, &["weight", id, gene]).random_range(lo..=hi)
                            }
                            Some([lo, _]) => lo,
                            None => 1.0,
                        });
                    (dominant, weight)
                })
                .collect();
            own.push(per_gene);
        }

        let x = intern(
            &mut table,
            Allele {
                gene: genome.sex_gene,
                label: "X".into(),
                kind: AlleleKind::Sex { y: false },
            },
        );
        let y = intern(
            &mut table,
            Allele {
                gene: genome.sex_gene,
                label: "Y".into(),
                kind: AlleleKind::Sex { y: true },
            },
        );
        let shape_allele = |table: &mut AlleleTable, g: usize, source: usize| {
            let (dominant, weight) = own[source][g];
            intern(
                table,
                Allele {
                    gene: g,
                    label: drafts[source].spec.get_ref().id.get_ref().clone(),
                    kind: AlleleKind::Shape {
                        source,
                        dominant,
                        weight,
                    },
                },
            )
        };

        let mut genotypes = Vec::new();
        for (k, draft) in drafts.iter().enumerate() {
            let f = draft.spec.get_ref();
            let id = f.id.get_ref();
            let mut paternal: Vec<AlleleId> = vec![0; genome.len()];
            let mut maternal: Vec<AlleleId> = vec![0; genome.len()];
            for (g, gene) in genome.genes.iter().enumerate() {
                match &gene.kind {
                    GeneKind::Shape => {
                        paternal[g] = shape_allele(&mut table, g, k);
                        maternal[g] = paternal[g];
                    }
                    GeneKind::Sex => {
                        // A male's Y came from his father: [paternal, maternal] = [Y, X].
                        let male = *f.sex.get_ref() == schema::Sex::Male;
                        paternal[g] = if male { y } else { x };
                        maternal[g] = x;
                    }
                    GeneKind::Colour {
                        dominant,
                        recessive,
                    } => {
                        let field = format!("founder \"{id}\".colour.{}", gene.name);
                        let Some((_, pair)) = f.colour.get_key_value(gene.name.as_str()) else {
                            self.report(
                                f.id.span(),
                                field,
                                format!(
                                    "founder '{id}' has no alleles for colour gene '{}'; add colour.{} = [\"{dominant}\", \"{recessive}\"] (paternal, maternal)",
                                    gene.name, gene.name
                                ),
                            );
                            continue;
                        };
                        let symbols = pair.get_ref();
                        if symbols.len() != 2 {
                            self.report(pair.span(), field, format!("give exactly two alleles, e.g. [\"{dominant}\", \"{recessive}\"]"));
                            continue;
                        }
                        for (slot, symbol) in symbols.iter().enumerate() {
                            if symbol != dominant && symbol != recessive {
                                self.report(
                                    pair.span(),
                                    field.clone(),
                                    format!("'{symbol}' is not an allele of '{}': use \"{dominant}\" or \"{recessive}\"", gene.name),
                                );
                                continue;
                            }
                            let id = intern(
                                &mut table,
                                Allele {
                                    gene: g,
                                    label: symbol.clone(),
                                    kind: AlleleKind::Colour {
                                        dominant: symbol == dominant,
                                    },
                                },
                            );
                            if slot == 0 {
                                paternal[g] = id;
                            } else {
                                maternal[g] = id;
                            }
                        }
                    }
                }
            }
            for name in f.colour.keys() {
                match genome.gene(name.get_ref()) {
                    Some(g) if matches!(genome.genes[g].kind, GeneKind::Colour { .. }) => {}
                    Some(_) => self.report(
                        name.span(),
                        format!("founder \"{id}\".colour"),
                        format!("'{}' is not a colour gene", name.get_ref()),
                    ),
                    None => self.report(
                        name.span(),
                        format!("founder \"{id}\".colour"),
                        unknown_gene(genome, name.get_ref()),
                    ),
                }
            }
            for (gene, carried) in &f.carries {
                let field = format!("founder \"{id}\".carries.{}", gene.get_ref());
                let Some(g) = self.shape_gene(genome, gene, &field) else {
                    continue;
                };
                match founder_index(carried.get_ref()) {
                    Some(source) if source == k => self.report(carried.span(), field, "a founder cannot carry its own allele as a hidden one; name another founder"),
                    Some(source) => maternal[g] = shape_allele(&mut table, g, source),
                    None => self.report(
                        carried.span(),
                        field,
                        format!("'{}' is not a founder; a carried allele comes from another founder's mesh", crate::paths::shown(carried.get_ref())),
                    ),
                }
            }
            genotypes.push(Genotype::founder(&paternal, &maternal, chromosomes));
        }
        (table, genotypes)
    }

    fn pedigree_problem(
        &mut self,
        error: PedigreeError,
        id_spans: &[Range<usize>],
        couples: &[(usize, Range<usize>, Range<usize>)],
        names: &[Option<&str>],
    ) {
        let name = |p: usize| {
            names
                .get(p)
                .copied()
                .flatten()
                .map_or("?".to_string(), crate::paths::shown)
        };
        let couple = |c: usize| &couples[c];
        match error {
            PedigreeError::FounderIsChild { person, couple: c } => {
                let (idx, ..) = couple(c);
                self.report(
                    id_spans[person].clone(),
                    format!("couple[{idx}].children"),
                    format!("'{}' is a founder and cannot also be a child", name(person)),
                );
            }
            PedigreeError::TwoParentCouples { person, .. } => {
                self.report(
                    id_spans[person].clone(),
                    "children",
                    format!("'{}' is listed as the child of two couples", name(person)),
                );
            }
            PedigreeError::Orphan { person } => {
                self.report(
                    id_spans[person].clone(),
                    "children",
                    format!("'{}' has no parents", name(person)),
                );
            }
            PedigreeError::SelfCouple { couple: c } => {
                let (idx, f, _) = couple(c).clone();
                self.report(
                    f,
                    format!("couple[{idx}]"),
                    "father and mother are the same person",
                );
            }
            PedigreeError::FemaleFather { couple: c } => {
                let (idx, f, _) = couple(c).clone();
                // The id as written, without its TOML quotes, quoted like
                // every other id in messages ('eve', not "eve").
                let father = self.source.text[f.clone()].trim_matches(['"', '\'']);
                self.report(
                    f,
                    format!("couple[{idx}].father"),
                    format!("'{father}' is female; a father must be male (swap father and mother, or fix the sex)"),
                );
            }
            PedigreeError::MaleMother { couple: c } => {
                let (idx, _, m) = couple(c).clone();
                let mother = self.source.text[m.clone()].trim_matches(['"', '\'']);
                self.report(
                    m,
                    format!("couple[{idx}].mother"),
                    format!("'{mother}' is male; a mother must be female (swap father and mother, or fix the sex)"),
                );
            }
            PedigreeError::BothRoles { person } => {
                self.report(
                    id_spans[person].clone(),
                    "couple",
                    format!(
                        "'{}' is a father in one couple and a mother in another",
                        name(person)
                    ),
                );
            }
            PedigreeError::OwnAncestor { person } => {
                self.report(
                    id_spans[person].clone(),
                    "children",
                    format!(
                        "'{}' is their own ancestor; check the couples' children lists",
                        name(person)
                    ),
                );
            }
            PedigreeError::DuplicateCouple { couple: c, first } => {
                let (idx, f, _) = couple(c).clone();
                let (first_idx, ..) = couple(first);
                self.report(f, format!("couple[{idx}]"), format!("the same couple is already couple[{first_idx}]; list all their children there"));
            }
        }
    }

    fn mesh_settings(
        &mut self,
        mesh: &schema::Mesh,
        inline: &BTreeMap<Spanned<String>, Spanned<schema::Region>>,
        genome: &Genome,
    ) -> MeshSettings {
        let mut regions: Vec<RegionDef> = Vec::new();
        self.regions(inline, genome, &mut regions, None);
        if let Some(file) = mesh
            .regions
            .as_ref()
            .filter(|f| self.confined(f, "mesh.regions"))
        {
            let path = self.base.join(file.get_ref());
            match self.read_named(file, &path, "the regions file", "mesh.regions") {
                Err(p) => self.problems.push(p),
                Ok(text) => {
                    let source = Source::new(&path, &text);
                    match source.parse::<schema::RegionsFile>() {
                        Err(p) => self.problems.push(p),
                        Ok(parsed) => {
                            let mut sub = Validator {
                                source,
                                base: path.parent().unwrap_or(Path::new("")).to_path_buf(),
                                root: self.root.clone(),
                                problems: Vec::new(),
                                read: Vec::new(),
                            };
                            sub.regions(&parsed.region, genome, &mut regions, Some(&self.source));
                            self.problems.extend(sub.problems);
                        }
                    }
                }
            }
        }
        regions.sort_by_key(|r| r.gene);
        let rest = regions
            .iter()
            .filter(|r| r.source == RegionSource::Rest)
            .count();
        if rest > 1 {
            let at = regions
                .iter()
                .filter(|r| r.source == RegionSource::Rest)
                .nth(1)
                .map(|r| r.declared_at.clone());
            if let Some(at) = at {
                self.problems.push(Problem::new(
                    at,
                    "rest",
                    "only one gene may take the remaining weight",
                ));
            }
        }
        MeshSettings {
            expression: match mesh.expression {
                schema::Expression::Region => ExpressionModel::Region,
                schema::Expression::Landmark => ExpressionModel::Landmark,
            },
            normals: match mesh.normals {
                schema::Normals::Blend => NormalModel::Blend,
                schema::Normals::Recompute => NormalModel::Recompute,
            },
            regions,
            female_average: mesh
                .female_average
                .as_ref()
                .map(|f| self.file_ref(f, "mesh.female_average")),
            male_average: mesh
                .male_average
                .as_ref()
                .map(|f| self.file_ref(f, "mesh.male_average")),
        }
    }

    /// Validates `[region.*]` tables into `out`; `other` is the lineage file
    /// when these come from a regions file (for duplicate messages).
    fn regions(
        &mut self,
        specs: &BTreeMap<Spanned<String>, Spanned<schema::Region>>,
        genome: &Genome,
        out: &mut Vec<RegionDef>,
        _other: Option<&Source<'_>>,
    ) {
        for (name, region) in specs {
            let field = format!("region.{}", name.get_ref());
            let Some(gene) = self.shape_gene(genome, name, &field) else {
                continue;
            };
            if let Some(first) = out.iter().find(|r| r.gene == gene) {
                let msg = format!(
                    "gene '{}' already has a region at {}",
                    name.get_ref(),
                    first.declared_at
                );
                self.report(name.span(), field, msg);
                continue;
            }
            let r = region.get_ref();
            let given = [
                r.landmarks.is_some(),
                r.weights.is_some(),
                r.rest == Some(true),
            ];
            if given.iter().filter(|&&g| g).count() != 1 {
                self.report(
                    region.span(),
                    field,
                    "give exactly one of `landmarks`, `weights` or `rest = true`",
                );
                continue;
            }
            let source = if let Some(landmarks) = &r.landmarks {
                let mut defs = Vec::new();
                if landmarks.is_empty() {
                    self.report(region.span(), field.clone(), "`landmarks` is empty");
                }
                for (i, lm) in landmarks.iter().enumerate() {
                    let l = lm.get_ref();
                    let lf = format!("{field}.landmarks[{i}]");
                    let radius = l.radius.as_ref().or(r.radius.as_ref());
                    let radius = match radius {
                        Some(rad) if rad.get_ref().is_finite() && *rad.get_ref() > 0.0 => {
                            *rad.get_ref()
                        }
                        Some(rad) => {
                            self.report(
                                rad.span(),
                                lf.clone(),
                                "the radius must be a positive number",
                            );
                            continue;
                        }
                        None => {
                            self.report(
                                lm.span(),
                                lf.clone(),
                                "no radius: set `radius` on the region or the landmark",
                            );
                            continue;
                        }
                    };
                    let at = match (&l.vertex, &l.position) {
                        (Some(v), None) => match u32::try_from(*v.get_ref()) {
                            Ok(v) => LandmarkAt::Vertex(v),
                            Err(_) => {
                                self.report(
                                    v.span(),
                                    lf,
                                    "a vertex index must be between 0 and 4294967295",
                                );
                                continue;
                            }
                        },
                        (None, Some(p)) if p.iter().all(|c| c.is_finite()) => {
                            LandmarkAt::Position(*p)
                        }
                        (None, Some(_)) => {
                            self.report(lm.span(), lf, "the position must be three finite numbers");
                            continue;
                        }
                        _ => {
                            self.report(
                                lm.span(),
                                lf,
                                "give exactly one of `vertex` or `position`",
                            );
                            continue;
                        }
                    };
                    defs.push(LandmarkDef {
                        name: l.name.clone(),
                        at,
                        radius,
                        declared_at: self.source.at(lm.span()),
                    });
                }
                RegionSource::Landmarks(defs)
            } else if let Some(w) = &r.weights {
                RegionSource::Weights(self.file_ref(w, &format!("{field}.weights")))
            } else {
                RegionSource::Rest
            };
            out.push(RegionDef {
                gene,
                source,
                declared_at: self.source.at(name.span()),
            });
        }
    }

    /// A carried allele is meant to be hidden; one that would be expressed
    /// contradicts the founder's own mesh, which is written as it is.
    fn carrier_warnings(
        &self,
        genome: &Genome,
        alleles: &AlleleTable,
        dominance: &[DominanceMode],
        pedigree: &Pedigree,
    ) -> Vec<Problem> {
        let mut warnings = Vec::new();
        for person in &pedigree.persons {
            let PersonKind::Founder { genotype, .. } = &person.kind else {
                continue;
            };
            for g in genome.shape_genes() {
                let [own, carried] = genotype.pair(g);
                if own == carried {
                    continue;
                }
                let expression = crate::genetics::expression::express_shape(
                    alleles,
                    dominance[g],
                    [own, carried],
                );
                if expression.terms[1].1 > 0.0 {
                    let gene = &genome.genes[g].name;
                    let source = alleles.label(carried);
                    warnings.push(Problem::new(
                        Location::file(self.source.path),
                        format!("founder \"{}\".carries.{gene}", person.id),
                        format!(
                            "'{}' carries {source}'s {gene} allele, but it is not recessive to their own, so their phenotype would show it while their GLB is their own mesh; declare it recessive (`recessive = [\"{gene}\"]` on {source}) or drop the carrier",
                            person.id
                        ),
                    ));
                }
            }
        }
        warnings
    }

    fn warnings(
        &self,
        genome: &Genome,
        mesh: &MeshSettings,
        meshes: &[Option<FileRef>],
    ) -> Vec<Problem> {
        let mut warnings = Vec::new();
        if meshes.iter().any(Option::is_some) {
            for g in genome.shape_genes() {
                if !mesh.regions.iter().any(|r| r.gene == g) {
                    warnings.push(Problem::new(
                        Location::file(self.source.path),
                        format!("region.{}", genome.genes[g].name),
                        format!("shape gene '{}' has no region, so its alleles change nothing on the mesh", genome.genes[g].name),
                    ));
                }
            }
        }
        warnings
    }
}

/// Interns an allele; when the table is full it returns a placeholder and
/// the caller reports the lineage as too large (see `MAX_ALLELES`).
fn intern(table: &mut AlleleTable, allele: Allele) -> AlleleId {
    table.intern(allele).unwrap_or(AlleleId::MAX)
}

fn sex(s: schema::Sex) -> Sex {
    match s {
        schema::Sex::Female => Sex::Female,
        schema::Sex::Male => Sex::Male,
    }
}

fn mode(m: schema::Mode) -> DominanceMode {
    match m {
        schema::Mode::Complete => DominanceMode::Complete,
        schema::Mode::Incomplete => DominanceMode::Incomplete,
    }
}

fn unknown_gene(genome: &Genome, name: &str) -> String {
    let shown = crate::paths::shown(name);
    let names: Vec<&str> = genome.genes.iter().map(|g| g.name.as_str()).collect();
    match closest(name, &names) {
        Some(best) => format!("'{shown}' is not a gene of the genome (did you mean '{best}'?)"),
        None => format!("'{shown}' is not a gene of the genome"),
    }
}

fn unknown_trait(genome: &Genome, name: &str) -> String {
    let names: Vec<&str> = genome.traits.iter().map(|t| t.name.as_str()).collect();
    format!(
        "'{}' is not a colour trait of the genome (traits: {})",
        crate::paths::shown(name),
        names.join(", ")
    )
}
