//! `kindred init DROP_DIR`: a starter lineage from the founders found in a
//! drop folder, so that a first family needs no hand-written TOML.
//!
//! The founders come from `founders.json` (written by
//! `blender_scripts/export_founders.py`: `{"founders": [{"name", "mesh",
//! "sex"}]}`, other fields ignored so the exporter may add some) or, without
//! it, from the GLB files in the folder (id from the file name; sex from the
//! node's `kindred_sex` property, else from the name, else alternated). Three
//! files are written beside each other (`LINEAGE.toml`, `LINEAGE.genome.toml`,
//! `LINEAGE.zones.toml`; default `DROP_DIR/lineage.toml`), never over a file
//! that exists unless `force`; then the lineage is checked as `kindred check`
//! does, so what was written is known to pass.
//!
//! [`zones`] places the shape genes, [`plan`] decides everything else (ids,
//! sexes, colour traits and alleles, couples), [`text`] writes it out.

mod plan;
mod text;
mod zones;

use std::io::Write;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::config;
use crate::error::{Error, Location, Problem, Result};
use crate::genetics::Sex;
use crate::mesh::{MeshFile, glb};

/// The lineage file `kindred init` writes when `--out` is not given, in the
/// drop folder (so that `kindred watch DROP_DIR` builds it).
pub const DEFAULT_FILE: &str = "lineage.toml";
/// The exporter's list of founders, in the drop folder.
pub const FOUNDERS_JSON: &str = "founders.json";
/// How deep GLBs are looked for under the drop folder.
const MAX_DEPTH: usize = 8;

/// What `kindred init` is asked to do.
#[derive(Clone, Debug)]
pub struct InitOptions {
    /// The drop folder holding the founders.
    pub drop_dir: PathBuf,
    /// The lineage file to write (default: [`DEFAULT_FILE`] in the drop folder).
    pub out: Option<PathBuf>,
    /// Replace files that exist.
    pub force: bool,
}

/// Where a founder's sex came from (said in the written TOML).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SexFrom {
    /// `founders.json`.
    Json,
    /// The GLB node's `kindred_sex` property.
    Extras,
    /// A word of the file or founder name (`female`, `male`...).
    Name,
    /// Unknown: alternated male, female, ... in founder order.
    Alternated,
}

/// A founder found in the drop folder.
#[derive(Clone, Debug)]
pub struct Found {
    /// The name it was exported as (or its file's stem).
    pub name: String,
    /// Its GLB, absolute.
    pub mesh: PathBuf,
    /// Its sex, when known.
    pub sex: Option<Sex>,
    /// Where the sex came from.
    pub sex_from: SexFrom,
}

#[derive(Deserialize)]
struct FoundersJson {
    founders: Vec<JsonFounder>,
}

#[derive(Deserialize)]
struct JsonFounder {
    name: String,
    mesh: String,
    #[serde(default)]
    sex: Option<String>,
}

/// Writes a starter lineage for the founders of `options.drop_dir`, then
/// checks it and writes the check's report to `out`.
pub fn init(options: &InitOptions, out: &mut dyn Write) -> Result<()> {
    let drop = crate::paths::absolute(&options.drop_dir);
    if !drop.is_dir() {
        return Err(Error::Usage(format!(
            "{} is not a folder: give the drop folder holding the founder GLBs (and founders.json)",
            options.drop_dir.display()
        )));
    }
    let lineage_path = crate::paths::absolute(
        &options
            .out
            .clone()
            .unwrap_or_else(|| drop.join(DEFAULT_FILE)),
    );
    let files = plan::Files::beside(&lineage_path)?;
    if !options.force {
        let existing: Vec<String> = [&files.lineage, &files.genome, &files.zones]
            .iter()
            .filter(|p| std::fs::symlink_metadata(p).is_ok())
            .map(|p| p.display().to_string())
            .collect();
        if !existing.is_empty() {
            return Err(Error::Usage(format!(
                "{} already exist{}: kindred init never replaces a file; pass --force to replace {}, or --out OTHER.toml to write beside them",
                existing.join(", "),
                if existing.len() == 1 { "s" } else { "" },
                if existing.len() == 1 { "it" } else { "them" },
            )));
        }
    }
    let (mut found, source) = discover(&drop)?;
    let meshes = read_meshes(&mut found, source)?;
    let plan = plan::plan(&drop, &files, &found, &meshes, source)?;
    let written = [
        (&files.lineage, text::lineage(&plan)),
        (&files.genome, text::genome(&plan)),
        (&files.zones, text::zones(&plan)),
    ];
    if let Some(parent) = files.lineage.parent() {
        std::fs::create_dir_all(parent).map_err(|e| Error::io("create", parent, e))?;
    }
    for (path, bytes) in &written {
        crate::output::write_atomic(path, bytes.as_bytes())?;
    }
    let mut report = format!(
        "wrote {} ({} founder{} from {}, {} couple{}), {} ({} shape gene{}), {}\n",
        files.lineage.display(),
        plan.founders.len(),
        if plan.founders.len() == 1 { "" } else { "s" },
        source.describe(),
        plan.couples.len(),
        if plan.couples.len() == 1 { "" } else { "s" },
        files.genome.display(),
        plan.zones.len() + 1,
        if plan.zones.is_empty() { "" } else { "s" },
        files.zones.display(),
    );
    for note in &plan.notes {
        report.push_str(&format!("note: {note}\n"));
    }
    out.write_all(report.as_bytes())
        .map_err(|e| Error::io("write", Path::new("<stdout>"), e))?;
    super::check(&files.lineage, &config::LoadOptions::default(), out)
}

/// Where the founders were found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// `founders.json`.
    Json,
    /// The GLB files of the folder.
    Glbs,
}

impl Source {
    fn describe(self) -> &'static str {
        match self {
            Source::Json => "founders.json",
            Source::Glbs => "the GLB files",
        }
    }
}

/// The founders of the drop folder: from `founders.json`, else its GLBs.
fn discover(drop: &Path) -> Result<(Vec<Found>, Source)> {
    let json = drop.join(FOUNDERS_JSON);
    if std::fs::symlink_metadata(&json).is_ok() {
        return from_json(drop, &json).map(|f| (f, Source::Json));
    }
    let mut glbs = Vec::new();
    find_glbs(drop, 0, &mut glbs);
    glbs.sort();
    if glbs.is_empty() {
        return Err(Error::Mesh(vec![Problem::new(
            Location::file(drop),
            "",
            "no founders here: neither founders.json nor any .glb file; export founders into this folder first (the Kindred add-on or blender_scripts/export_founders.py)",
        )]));
    }
    let found = glbs
        .into_iter()
        .map(|mesh| {
            let name = mesh
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default();
            Found {
                name,
                mesh,
                sex: None,
                sex_from: SexFrom::Alternated,
            }
        })
        .collect();
    Ok((found, Source::Glbs))
}

/// The founders listed by `founders.json`.
fn from_json(drop: &Path, json: &Path) -> Result<Vec<Found>> {
    let problem = |field: &str, message: String| {
        Error::Lineage(vec![Problem::new(Location::file(json), field, message)])
    };
    let text = crate::input::read_text_limited(json, config::MAX_TOML_BYTES)
        .map_err(|e| problem("", format!("{} {}", json.display(), e.message())))?
        .ok_or_else(|| problem("", "it is not UTF-8 text".into()))?;
    let parsed: FoundersJson = serde_json::from_str(&text).map_err(|e| {
        problem(
            "founders",
            format!("not the exporter's format ({{\"founders\": [{{\"name\", \"mesh\", \"sex\"}}]}}): {e}; re-export the founders, or delete it to use the GLB files"),
        )
    })?;
    if parsed.founders.is_empty() {
        return Err(problem(
            "founders",
            "the list is empty: export founders first".into(),
        ));
    }
    let mut out = Vec::new();
    for (i, f) in parsed.founders.into_iter().enumerate() {
        let field = format!("founders[{i}].mesh");
        let relative = Path::new(&f.mesh);
        if relative.is_absolute()
            || relative
                .components()
                .any(|c| !matches!(c, std::path::Component::Normal(_)))
        {
            return Err(problem(
                &field,
                format!(
                    "'{}' is not a path inside the drop folder; the exporter writes a file name such as \"{}.glb\"",
                    crate::paths::shown(&f.mesh),
                    crate::paths::shown(&f.name)
                ),
            ));
        }
        let (sex, sex_from) = match f.sex.as_deref() {
            Some("female") => (Some(Sex::Female), SexFrom::Json),
            Some("male") => (Some(Sex::Male), SexFrom::Json),
            _ => (None, SexFrom::Alternated),
        };
        out.push(Found {
            name: f.name,
            mesh: drop.join(relative),
            sex,
            sex_from,
        });
    }
    Ok(out)
}

/// GLB files under `dir`, skipping hidden entries, symlinked folders and
/// kindred's output folders (they hold individuals, not founders).
fn find_glbs(dir: &Path, depth: usize, out: &mut Vec<PathBuf>) {
    if depth > MAX_DEPTH || dir.join(crate::claim::MARKER).exists() {
        return;
    }
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let name = e.file_name();
        if name.to_string_lossy().starts_with('.') {
            continue;
        }
        let Ok(kind) = e.file_type() else { continue };
        let path = e.path();
        if kind.is_dir() {
            find_glbs(&path, depth + 1, out);
        } else if path
            .extension()
            .is_some_and(|x| x.eq_ignore_ascii_case("glb"))
        {
            out.push(path);
        }
    }
}

/// Reads every founder's GLB once (the readers `kindred run` uses), takes
/// the sex from a GLB's `kindred_sex` property where none is known, and
/// checks that they share one topology. Returns the distinct meshes, in
/// order of first naming, and per founder its mesh.
fn read_meshes(found: &mut [Found], source: Source) -> Result<plan::Meshes> {
    let mut problems = Vec::new();
    let mut files: Vec<(PathBuf, MeshFile)> = Vec::new();
    let mut of_founder = Vec::new();
    for f in found.iter_mut() {
        if let Some(k) = files.iter().position(|(p, _)| *p == f.mesh) {
            of_founder.push(k);
            continue;
        }
        let read = crate::input::read_limited(&f.mesh, glb::MAX_GLB_BYTES)
            .map_err(|e| match (source, e) {
                (Source::Json, crate::input::ReadError::NotFound) => format!(
                    "{} does not exist, but founders.json lists it (founder \"{}\"); export the founders again, or remove the entry",
                    f.mesh.display(),
                    f.name
                ),
                (_, e) => format!("{} {}", f.mesh.display(), e.message()),
            })
            .and_then(|bytes| {
                let mesh = glb::read(&bytes)
                    .map_err(|e| format!("{}: {}", f.mesh.display(), e.message()))?;
                Ok((mesh, glb::node_extra(&bytes, "kindred_sex")))
            });
        match read {
            Ok((mesh, extra)) => {
                if f.sex.is_none() {
                    f.sex = match extra.as_deref() {
                        Some("female") => Some(Sex::Female),
                        Some("male") => Some(Sex::Male),
                        _ => None,
                    };
                    if f.sex.is_some() {
                        f.sex_from = SexFrom::Extras;
                    }
                }
                of_founder.push(files.len());
                files.push((f.mesh.clone(), mesh));
            }
            Err(message) => {
                problems.push(Problem::new(Location::file(&f.mesh), "", message));
                of_founder.push(usize::MAX);
            }
        }
    }
    if let Some((first, reference)) = files.first() {
        for (path, mesh) in &files[1..] {
            let shown = first.display().to_string();
            if let Some(diff) =
                crate::mesh::topology::first_difference(&reference.topology, &mesh.topology, &shown)
            {
                problems.push(Problem::new(
                    Location::file(path),
                    "",
                    format!(
                        "{} does not share the founders' topology: {diff}; {}",
                        path.display(),
                        crate::mesh::topology::ADVICE
                    ),
                ));
            }
        }
    }
    if !problems.is_empty() {
        return Err(Error::Mesh(problems));
    }
    Ok(plan::Meshes { files, of_founder })
}
