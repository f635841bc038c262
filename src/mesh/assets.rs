//! The founder meshes of a lineage, read once and checked against each
//! other: the inputs of the expression model ([`super::model`]).
//!
//! Every problem is collected (a missing mesh, a broken file, a topology that
//! differs from the first founder's) and placed where the lineage names the
//! file, so `kindred check` can list them all. A file several founders name
//! is read and held once.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::MeshFile;
use super::glb::{self, GlbError};
use super::model::{Model, ModelInputs};
use super::rig;
use super::topology::{ADVICE, first_difference};
use crate::error::{Error, Problem, Result};
use crate::genetics::Sex;
use crate::lineage::{FileRef, Lineage};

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
            // The averages are plain meshes: only founders carry a rig.
            let founder = !field.starts_with("mesh.");
            let rig = || {
                founder
                    .then(|| {
                        rig::compare::first_difference(&reference.rig, &mesh.rig, &reference_name)
                    })
                    .flatten()
            };
            let diff = first_difference(&reference.topology, &mesh.topology, &reference_name)
                .map(|d| {
                    format!(
                        "{} does not share the founders' topology: {d}; {ADVICE}",
                        file.path.display()
                    )
                })
                .or_else(|| {
                    rig().map(|d| {
                        format!(
                            "{} does not carry the founders' rig: {d}",
                            file.path.display()
                        )
                    })
                });
            if let Some(message) = diff {
                problems.push(MeshProblem {
                    problem: file.problem(field, message),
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
