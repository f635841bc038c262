//! What a starter lineage holds, decided before anything is written: the
//! files' names, founder ids and sexes, colour traits (one per named
//! material) with each founder's alleles, the zones, and the couples.

use std::path::{Path, PathBuf};

use super::zones::{self, Placed};
use super::{Found, SexFrom, Source};
use crate::error::{Error, Result};
use crate::genetics::Sex;
use crate::lineage::MAX_ID_LEN;
use crate::mesh::MeshFile;

/// The most colour traits (one per named material) a starter genome gets.
pub const MAX_TRAITS: usize = 4;
/// Founders' colours of a material whose luminances differ by at least this
/// (of 255) span the palette; closer ones get shades of one colour.
const DISTINCT_LUMINANCE: f32 = 8.0;
/// The shape gene that takes whatever weight the zones leave.
pub const REST_GENE: &str = "body_shape";

/// The three files `kindred init` writes, side by side.
#[derive(Clone, Debug)]
pub struct Files {
    /// `LINEAGE.toml`.
    pub lineage: PathBuf,
    /// `LINEAGE.genome.toml`.
    pub genome: PathBuf,
    /// `LINEAGE.zones.toml`.
    pub zones: PathBuf,
    /// `LINEAGE`, the file stem.
    pub stem: String,
}

impl Files {
    /// The files for the lineage file `lineage` (which must end in `.toml`).
    pub fn beside(lineage: &Path) -> Result<Files> {
        let stem = lineage
            .file_stem()
            .and_then(|s| s.to_str())
            .filter(|_| lineage.extension().is_some_and(|x| x == "toml"))
            .ok_or_else(|| {
                Error::Usage(format!(
                    "--out {}: the lineage file must be named NAME.toml (UTF-8), so that kindred watch finds it",
                    lineage.display()
                ))
            })?;
        let sibling = |suffix: &str| lineage.with_file_name(format!("{stem}.{suffix}.toml"));
        Ok(Files {
            lineage: lineage.to_path_buf(),
            genome: sibling("genome"),
            zones: sibling("zones"),
            stem: stem.to_string(),
        })
    }

    /// A sibling's name as the lineage file names it.
    pub fn relative(path: &Path) -> String {
        path.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default()
    }
}

/// The founders' meshes, read.
pub struct Meshes {
    /// Each distinct GLB once: its path and contents.
    pub files: Vec<(PathBuf, MeshFile)>,
    /// Per founder, its entry in `files`.
    pub of_founder: Vec<usize>,
}

/// One founder as written.
#[derive(Clone, Debug)]
pub struct FounderPlan {
    /// Its id (the exported name, made a valid id).
    pub id: String,
    /// The exported name, when the id differs.
    pub name: String,
    /// Its GLB, relative to the lineage file, with `/`.
    pub mesh: String,
    /// Its sex.
    pub sex: Sex,
    /// Where the sex came from.
    pub sex_from: SexFrom,
    /// Per colour trait, the palette entry of its material's colour.
    pub colour_index: Vec<usize>,
}

/// One colour trait: the colour of one named material.
#[derive(Clone, Debug)]
pub struct TraitPlan {
    /// Trait name.
    pub name: String,
    /// The material it colours.
    pub material: String,
    /// Its two genes, with their dominant and recessive symbols.
    pub genes: [(String, char, char); 2],
    /// `#rrggbb` for 0..=4 dominant alleles.
    pub palette: [[u8; 3]; 5],
    /// True when the palette spans the founders' own colours; false when it
    /// is shades of the one colour they share.
    pub from_founders: bool,
}

/// One couple of the skeleton.
#[derive(Clone, Debug)]
pub struct CouplePlan {
    /// Father's id.
    pub father: String,
    /// Mother's id.
    pub mother: String,
    /// Children's ids and sexes.
    pub children: Vec<(String, Sex)>,
}

/// Everything the three files say.
pub struct Plan {
    /// `[lineage] name`.
    pub name: String,
    /// The file names.
    pub files: Files,
    /// Where the founders came from.
    pub source: Source,
    /// The founders, in the order found.
    pub founders: Vec<FounderPlan>,
    /// Colour traits.
    pub traits: Vec<TraitPlan>,
    /// The shape genes' zones, best first (`shape_1` ...).
    pub zones: Vec<Placed>,
    /// The mean mesh's bounding-box diagonal.
    pub diagonal: f32,
    /// Vertices of the shared topology.
    pub vertex_count: usize,
    /// The couple skeleton.
    pub couples: Vec<CouplePlan>,
    /// Founders in no couple.
    pub unpaired: Vec<String>,
    /// What the user should know, one sentence each (printed).
    pub notes: Vec<String>,
}

/// Decides the starter lineage.
pub fn plan(
    drop: &Path,
    files: &Files,
    found: &[Found],
    meshes: &Meshes,
    source: Source,
) -> Result<Plan> {
    let base = files.lineage.parent().unwrap_or(Path::new("/"));
    let mut notes = Vec::new();
    let mut ids: Vec<String> = Vec::new();
    let mut founders = Vec::new();
    let mut alternate = Sex::Male;
    for f in found {
        let id = unique(valid_id(&f.name), &ids);
        ids.push(id.clone());
        let mesh = relative(base, &f.mesh).ok_or_else(|| {
            Error::Usage(format!(
                "{} is not inside {}: write the lineage into the drop folder {} or a folder above it (--out), since kindred refuses mesh paths leading out of the lineage's folder",
                f.mesh.display(),
                base.display(),
                drop.display()
            ))
        })?;
        let (sex, sex_from) = match (f.sex, f.sex_from) {
            (Some(s), from) => (s, from),
            (None, _) => match sex_in_name(&f.name) {
                Some(s) => (s, SexFrom::Name),
                None => {
                    let s = alternate;
                    alternate = other(s);
                    (s, SexFrom::Alternated)
                }
            },
        };
        founders.push(FounderPlan {
            id,
            name: f.name.clone(),
            mesh,
            sex,
            sex_from,
            colour_index: Vec::new(),
        });
    }
    let guessed: Vec<&str> = founders
        .iter()
        .filter(|f| f.sex_from == SexFrom::Alternated)
        .map(|f| f.id.as_str())
        .collect();
    if !guessed.is_empty() {
        notes.push(format!(
            "the sex of {} is not known (no \"sex\" in founders.json, no kindred_sex property, no female/male in the name): alternated male, female...; set `sex` in {}",
            guessed.join(", "),
            Files::relative(&files.lineage)
        ));
    }
    let traits = colour_traits(meshes, &mut founders);
    // Each distinct mesh with the sex of the first founder named with it.
    let distinct: Vec<(&[glam::Vec3], Sex)> = meshes
        .files
        .iter()
        .enumerate()
        .map(|(k, (_, m))| {
            let first = meshes.of_founder.iter().position(|&j| j == k);
            let sex = first.map_or(Sex::Female, |f| founders[f].sex);
            (m.positions.as_slice(), sex)
        })
        .collect();
    let (placed, diagonal) = zones::place(&distinct);
    if placed.is_empty() {
        notes.push(format!(
            "the founders of each sex have one shape (up to where they stand and their size): only the `{REST_GENE}` gene, which takes the whole founder"
        ));
    }
    let (couples, unpaired) = couples(&founders, &ids);
    if couples.is_empty() {
        notes.push(
            "no couple: the founders are all of one sex; set their `sex` and add [[couple]] tables"
                .into(),
        );
    }
    Ok(Plan {
        name: valid_id(&files.stem),
        files: files.clone(),
        source,
        founders,
        traits,
        zones: placed,
        diagonal,
        vertex_count: meshes
            .files
            .first()
            .map_or(0, |(_, m)| m.topology.vertex_count()),
        couples,
        unpaired,
        notes,
    })
}

fn other(s: Sex) -> Sex {
    match s {
        Sex::Male => Sex::Female,
        Sex::Female => Sex::Male,
    }
}

/// `name` as an id: characters other than letters, digits, `_`, `-`, `.`
/// become `_`, no leading `.`, at most [`MAX_ID_LEN`] bytes.
fn valid_id(name: &str) -> String {
    let mut id: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.') {
                c
            } else {
                '_'
            }
        })
        .collect();
    if id.starts_with('.') {
        id.replace_range(..1, "_");
    }
    id.truncate(MAX_ID_LEN - 4);
    if id.is_empty() { "founder".into() } else { id }
}

/// `id`, or `id_2`, `id_3`... when taken.
fn unique(id: String, taken: &[String]) -> String {
    if !taken.contains(&id) {
        return id;
    }
    (2..)
        .map(|k| format!("{id}_{k}"))
        .find(|c| !taken.contains(c))
        .unwrap_or(id)
}

/// The path of `file` relative to `base`, with `/`, when `file` is inside it.
fn relative(base: &Path, file: &Path) -> Option<String> {
    let rest = file.strip_prefix(base).ok()?;
    let parts: Option<Vec<&str>> = rest.components().map(|c| c.as_os_str().to_str()).collect();
    parts.map(|p| p.join("/")).filter(|p| !p.is_empty())
}

/// A sex named by a word of `name`: `female`, `woman`, `girl`, `f` or
/// `male`, `man`, `boy`, `m` (words split at anything not a letter or digit).
fn sex_in_name(name: &str) -> Option<Sex> {
    let lower = name.to_ascii_lowercase();
    let words: Vec<&str> = lower
        .split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|w| !w.is_empty())
        .collect();
    let has = |set: &[&str]| words.iter().any(|w| set.contains(w));
    match (
        has(&["female", "woman", "girl", "f"]),
        has(&["male", "man", "boy", "m"]),
    ) {
        (true, false) => Some(Sex::Female),
        (false, true) => Some(Sex::Male),
        _ => None,
    }
}

/// One colour trait per named material (up to [`MAX_TRAITS`]), and each
/// founder's palette entry: the palette runs from the lightest founder's
/// colour of that material to the darkest, and each founder gets the entry
/// nearest its own colour, so that founders look as exported and children
/// mix them.
fn colour_traits(meshes: &Meshes, founders: &mut [FounderPlan]) -> Vec<TraitPlan> {
    let Some((_, first)) = meshes.files.first() else {
        return Vec::new();
    };
    let mut traits: Vec<TraitPlan> = Vec::new();
    let mut symbols = ('A'..='Z').filter(|c| !matches!(c, 'X' | 'Y'));
    for (m, material) in first.topology.materials.iter().enumerate() {
        let Some(material_name) = material.name.clone() else {
            continue;
        };
        if traits.len() == MAX_TRAITS || traits.iter().any(|t| t.material == material_name) {
            continue;
        }
        let mut name = ident(&material_name);
        if ["shape", "body", "sex"].contains(&name.as_str())
            || traits.iter().any(|t| t.name == name)
        {
            name = format!("{name}_colour_{}", traits.len() + 1);
        }
        let colours: Vec<[u8; 3]> = meshes
            .of_founder
            .iter()
            .map(|&k| {
                let materials = &meshes.files[k].1.topology.materials;
                let c = materials
                    .get(m)
                    .unwrap_or(material)
                    .pbr_metallic_roughness
                    .base_color_factor
                    .0;
                [c[0], c[1], c[2]].map(crate::mesh::colours::linear_to_srgb)
            })
            .collect();
        let luminance = |c: &[u8; 3]| {
            0.2126 * f32::from(c[0]) + 0.7152 * f32::from(c[1]) + 0.0722 * f32::from(c[2])
        };
        let lightest = colours
            .iter()
            .copied()
            .reduce(|a, b| if luminance(&b) > luminance(&a) { b } else { a })
            .unwrap_or([200, 200, 200]);
        let darkest = colours
            .iter()
            .copied()
            .reduce(|a, b| if luminance(&b) < luminance(&a) { b } else { a })
            .unwrap_or(lightest);
        let (lo, hi) = (luminance(&darkest), luminance(&lightest));
        let from_founders = hi - lo >= DISTINCT_LUMINANCE;
        let palette: [[u8; 3]; 5] = if from_founders {
            std::array::from_fn(|k| mix(lightest, darkest, k as f32 / 4.0))
        } else {
            let c = lightest;
            [
                mix(c, [255; 3], 0.5),
                mix(c, [255; 3], 0.25),
                c,
                mix(c, [0; 3], 0.25),
                mix(c, [0; 3], 0.5),
            ]
        };
        for (f, c) in founders.iter_mut().zip(&colours) {
            let index = if from_founders {
                (4.0 * (hi - luminance(c)) / (hi - lo))
                    .round()
                    .clamp(0.0, 4.0) as usize
            } else {
                2
            };
            f.colour_index.push(index);
        }
        let mut gene = |k: usize| {
            let d = symbols.next().unwrap_or('Z');
            (format!("{name}_{k}"), d, d.to_ascii_lowercase())
        };
        let genes = [gene(1), gene(2)];
        traits.push(TraitPlan {
            name,
            material: material_name,
            genes,
            palette,
            from_founders,
        });
    }
    traits
}

/// `a` towards `b` by `t`, rounded.
fn mix(a: [u8; 3], b: [u8; 3], t: f32) -> [u8; 3] {
    std::array::from_fn(|i| {
        let (x, y) = (f32::from(a[i]), f32::from(b[i]));
        (x + (y - x) * t).round().clamp(0.0, 255.0) as u8
    })
}

/// A material name as a trait name: lower-case letters, digits and `_`,
/// starting with a letter.
fn ident(name: &str) -> String {
    let mut out = String::new();
    for c in name.chars() {
        if c.is_ascii_alphanumeric() {
            out.push(c.to_ascii_lowercase());
        } else if !out.ends_with('_') && !out.is_empty() {
            out.push('_');
        }
    }
    let out = out.trim_end_matches('_').to_string();
    match out.chars().next() {
        Some(c) if c.is_ascii_alphabetic() => out,
        Some(_) => format!("m_{out}"),
        None => "material".into(),
    }
}

/// The `i`-th founder of each sex marries the `i`-th of the other, in the
/// order found; each couple gets a son and a daughter.
fn couples(founders: &[FounderPlan], taken: &[String]) -> (Vec<CouplePlan>, Vec<String>) {
    let of = |s: Sex| -> Vec<&str> {
        founders
            .iter()
            .filter(|f| f.sex == s)
            .map(|f| f.id.as_str())
            .collect()
    };
    let (men, women) = (of(Sex::Male), of(Sex::Female));
    let mut taken = taken.to_vec();
    let mut couples = Vec::new();
    for (k, (father, mother)) in men.iter().zip(&women).enumerate() {
        let mut children = Vec::new();
        for (c, sex) in [(1, Sex::Male), (2, Sex::Female)] {
            let id = unique(format!("child_{}_{c}", k + 1), &taken);
            taken.push(id.clone());
            children.push((id, sex));
        }
        couples.push(CouplePlan {
            father: father.to_string(),
            mother: mother.to_string(),
            children,
        });
    }
    let paired = couples.len();
    let unpaired = men
        .iter()
        .skip(paired)
        .chain(women.iter().skip(paired))
        .map(|s| s.to_string())
        .collect();
    (couples, unpaired)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sexes_come_from_whole_words_of_the_name() {
        assert_eq!(sex_in_name("african_female"), Some(Sex::Female));
        assert_eq!(sex_in_name("big_nose_male"), Some(Sex::Male));
        assert_eq!(sex_in_name("Orc-F-2"), Some(Sex::Female));
        assert_eq!(sex_in_name("maleficent"), None);
        assert_eq!(sex_in_name("male_and_female"), None);
    }

    #[test]
    fn names_become_valid_unique_ids() {
        assert_eq!(valid_id("Suzanne.001"), "Suzanne.001");
        assert_eq!(valid_id(".hidden one"), "_hidden_one");
        assert_eq!(valid_id(""), "founder");
        assert_eq!(unique("a".into(), &["a".into(), "a_2".into()]), "a_3");
        assert_eq!(ident("Material.001"), "material_001");
        assert_eq!(ident("01 Skin"), "m_01_skin");
    }
}
