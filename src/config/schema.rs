//! The TOML files as written by users: lineage, genome and regions.
//!
//! These types mirror the files one to one and reject unknown fields; they
//! carry spans so that [`super::load`] can name the line and column of every
//! problem. Nothing here is validated yet.

use std::collections::BTreeMap;

use serde::Deserialize;
use toml::Spanned;

/// A name with its position in the file.
pub type Name = Spanned<String>;

/// `lineage.toml`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LineageFile {
    /// `[lineage]`: name, seed, genome.
    pub lineage: Header,
    /// `[dominance]`: how shape alleles combine.
    #[serde(default)]
    pub dominance: Dominance,
    /// `[mesh]`: expression settings.
    #[serde(default)]
    pub mesh: Mesh,
    /// `[palette]`: colour palettes overriding the genome's, per trait.
    #[serde(default)]
    pub palette: BTreeMap<Name, Spanned<Vec<Spanned<String>>>>,
    /// `[materials]`: material names per colour trait, overriding the genome's.
    #[serde(default)]
    pub materials: BTreeMap<Name, Vec<String>>,
    /// `[region.<gene>]`: influence zones written inline.
    #[serde(default)]
    pub region: BTreeMap<Name, Spanned<Region>>,
    /// `[[founder]]`.
    #[serde(default)]
    pub founder: Vec<Spanned<Founder>>,
    /// `[[couple]]`.
    #[serde(default)]
    pub couple: Vec<Spanned<Couple>>,
    /// `[[population]]`: populations simulated over generations.
    #[serde(default)]
    pub population: Vec<Spanned<PopulationDef>>,
    /// `[[migration]]`: migration routes between populations.
    #[serde(default)]
    pub migration: Vec<Spanned<MigrationDef>>,
    /// `[output]`: what a run writes and whom it expresses.
    pub output: Option<Spanned<OutputDef>>,
}

/// `[lineage]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Header {
    /// Lineage name (manifest, output folder).
    pub name: Name,
    /// The seed all draws derive from (0 ..= 2^63-1).
    pub seed: Spanned<i64>,
    /// `"default"` or a path to a genome TOML, relative to this file.
    pub genome: Option<Name>,
    /// Overrides the genome's crossover model.
    pub crossover: Option<Spanned<Crossover>>,
    /// Meioses per parent and couple that fill the gamete pools.
    pub meioses_per_parent: Option<Spanned<i64>>,
}

/// Crossover model names.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum Crossover {
    /// The paper's model.
    Uniform,
    /// Centimorgan map with Haldane recombination.
    Map,
}

/// Dominance mode names.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// Dominant allele expressed.
    Complete,
    /// Weighted mean.
    Incomplete,
}

/// `[dominance]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Dominance {
    /// Mode for every shape gene (default `complete`).
    pub mode: Option<Mode>,
    /// Range from which unspecified incomplete-dominance weights are drawn.
    pub weight_range: Option<Spanned<[f64; 2]>>,
    /// Per-gene mode overrides.
    #[serde(default)]
    pub genes: BTreeMap<Name, Mode>,
}

/// How shapes are expressed.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "lowercase")]
pub enum Expression {
    /// Region displacement fields (default).
    #[default]
    Region,
    /// The paper's Figure 10: landmark displacement with linear falloff.
    Landmark,
}

/// How normals are produced.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "lowercase")]
pub enum Normals {
    /// Blend the founders' normals with the same weights as positions:
    /// faster, but wrong where a large feature is swapped for another.
    Blend,
    /// Recompute area-weighted normals, welded across UV seams (default:
    /// they always match the surface).
    #[default]
    Recompute,
}

/// `[output] format`.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    /// `individuals/<id>.glb`.
    #[default]
    Glb,
    /// `pack/part-NNNNN.glb`.
    Pack,
}

/// `[mesh]`.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mesh {
    /// Expression model.
    #[serde(default)]
    pub expression: Expression,
    /// Normal model.
    #[serde(default)]
    pub normals: Normals,
    /// A regions TOML, relative to the lineage file.
    pub regions: Option<Name>,
    /// A female average mesh (else the mean of the female founders).
    pub female_average: Option<Name>,
    /// A male average mesh (else the mean of the male founders).
    pub male_average: Option<Name>,
}

/// `[region.<gene>]`: exactly one of `landmarks`, `weights`, `rest`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Region {
    /// Anthropometric points with a spherical influence.
    pub landmarks: Option<Vec<Spanned<Landmark>>>,
    /// Influence radius of the landmarks, in the mesh's units.
    pub radius: Option<Spanned<f64>>,
    /// A JSON file with one weight per vertex.
    pub weights: Option<Name>,
    /// Takes whatever weight the other genes leave.
    pub rest: Option<bool>,
}

/// One landmark: `vertex` or `position`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Landmark {
    /// Anthropometric name (documentation and messages).
    pub name: Option<String>,
    /// Vertex index in the concatenated primitives.
    pub vertex: Option<Spanned<i64>>,
    /// A position in the GLB's coordinates, snapped to the nearest vertex.
    pub position: Option<[f64; 3]>,
    /// Overrides the region's radius.
    pub radius: Option<Spanned<f64>>,
}

/// A regions TOML: `[region.<gene>]` tables only.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RegionsFile {
    /// The regions.
    #[serde(default)]
    pub region: BTreeMap<Name, Spanned<Region>>,
}

/// `female` / `male`.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum Sex {
    /// XX.
    Female,
    /// XY.
    Male,
}

/// `[[founder]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Founder {
    /// Unique id.
    pub id: Name,
    /// Sex.
    pub sex: Spanned<Sex>,
    /// GLB path, relative to the lineage file.
    pub mesh: Option<Name>,
    /// Colour alleles per colour gene, `[paternal, maternal]`.
    #[serde(default, alias = "color")]
    pub colour: BTreeMap<Name, Spanned<Vec<String>>>,
    /// Shape genes where this founder's allele is dominant.
    #[serde(default)]
    pub dominant: Vec<Name>,
    /// Shape genes where this founder's allele is recessive.
    #[serde(default)]
    pub recessive: Vec<Name>,
    /// Incomplete-dominance weights of this founder's alleles.
    #[serde(default)]
    pub weights: BTreeMap<Name, Spanned<f64>>,
    /// Shape genes whose second allele comes from another founder's mesh.
    #[serde(default)]
    pub carries: BTreeMap<Name, Name>,
}

/// `[[couple]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Couple {
    /// Father's id.
    pub father: Name,
    /// Mother's id.
    pub mother: Name,
    /// The children.
    #[serde(default)]
    pub children: Vec<Spanned<Child>>,
}

/// One child of a couple.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Child {
    /// Unique id.
    pub id: Name,
    /// Requested sex (met by redrawing the fecundation).
    pub sex: Option<Spanned<Sex>>,
}

/// A genome TOML.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GenomeFile {
    /// Crossover model (default `uniform`).
    pub crossover: Option<Crossover>,
    /// Every gene, by name.
    pub gene: BTreeMap<Name, Spanned<GeneDef>>,
    /// Chromosome pairs in order.
    pub chromosome: Vec<Spanned<ChromosomeDef>>,
    /// Colour traits.
    #[serde(default, rename = "trait")]
    pub traits: BTreeMap<Name, Spanned<TraitDef>>,
}

/// Gene kinds.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    /// Mesh deformation.
    Shape,
    /// Dominant/recessive symbol.
    #[serde(alias = "color")]
    Colour,
    /// X/Y.
    Sex,
}

/// `[gene.<name>]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeneDef {
    /// The kind.
    pub kind: Kind,
    /// Colour: dominant symbol.
    pub dominant: Option<String>,
    /// Colour: recessive symbol.
    pub recessive: Option<String>,
}

/// `[[chromosome]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChromosomeDef {
    /// Name.
    pub name: Name,
    /// Genes in locus order.
    pub genes: Vec<Name>,
    /// Positions in centimorgans, one per gene, non-decreasing.
    pub positions_cm: Option<Spanned<Vec<f64>>>,
    /// Map length in centimorgans (default: 100, or the last position).
    pub length_cm: Option<Spanned<f64>>,
}

/// Colour trait rules.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Rule {
    /// Count of dominant alleles.
    Additive,
    /// Any dominant allele wins.
    AnyDominant,
}

/// `[trait.<name>]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TraitDef {
    /// Its colour genes.
    pub genes: Vec<Name>,
    /// Expression rule (default `additive`).
    pub rule: Option<Rule>,
    /// `#rrggbb` colours.
    pub palette: Spanned<Vec<Spanned<String>>>,
    /// Materials it colours (default: the trait's name).
    pub materials: Option<Vec<String>>,
}

/// `[[population]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PopulationDef {
    /// Unique name: the prefix of its persons' ids.
    pub name: Name,
    /// Generation 0: listed ids, or `{ pool = [ids], count = N }`.
    pub founders: Spanned<FoundersDef>,
    /// Births in generation 1 (and every generation without `growth`).
    pub size: Spanned<i64>,
    /// Relative growth of the size per generation (default 0).
    pub growth: Option<Spanned<f64>>,
    /// Generations bred after the founders.
    pub generations: Spanned<i64>,
    /// `"random"` (default) or `{ assortative = "<trait>", strength = s }`.
    pub mating: Option<Spanned<MatingDef>>,
    /// `"fill"` (default), `{ fixed = k }` or `{ poisson = mean }`.
    pub children: Option<Spanned<ChildrenDef>>,
    /// Hand-written persons joining the adults of a generation.
    #[serde(default)]
    pub join: Vec<Spanned<JoinDef>>,
    /// `{ rate = r, genes = { gene = r } }`: new alleles by mutation.
    pub mutation: Option<Spanned<MutationDef>>,
}

/// `mutation = { rate = 1e-4, genes = { chin_width = 1e-3 } }`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MutationDef {
    /// Probability that a transmitted copy of each shape gene mutates
    /// (default 0).
    pub rate: Option<Spanned<f64>>,
    /// Per-gene rates, overriding `rate`.
    #[serde(default)]
    pub genes: BTreeMap<Name, Spanned<f64>>,
}

/// A population's founders. (Untagged: inner values carry no spans; the
/// problems point at the whole `founders` value.)
#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum FoundersDef {
    /// These hand-written persons.
    Listed(Vec<String>),
    /// Copies drawn with replacement.
    Pool(PoolDef),
}

/// `founders = { pool = [...], count = N }`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoolDef {
    /// Hand-written persons drawn from.
    pub pool: Vec<String>,
    /// How many are drawn.
    pub count: i64,
}

/// How couples form.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum MatingDef {
    /// `"random"`.
    Named(String),
    /// `{ assortative = "skin", strength = 0.8 }`.
    Assortative(AssortativeDef),
}

/// `{ assortative = "<colour trait>", strength = s }`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AssortativeDef {
    /// The colour trait ranked by.
    pub assortative: String,
    /// 0 ..= 1 (default 1).
    pub strength: Option<f64>,
}

/// Children per couple.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum ChildrenDef {
    /// `"fill"`.
    Named(String),
    /// `{ fixed = k }` or `{ poisson = mean }`.
    Counted(ChildrenCount),
}

/// `{ fixed = k }` or `{ poisson = mean }`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChildrenCount {
    /// Exactly this many per couple.
    pub fixed: Option<i64>,
    /// Poisson with this mean per couple.
    pub poisson: Option<f64>,
}

/// `join = [{ id = "...", generation = g }]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JoinDef {
    /// A hand-written person.
    pub id: Name,
    /// The generation whose adults they join.
    pub generation: Spanned<i64>,
}

/// `[[migration]]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MigrationDef {
    /// Source population.
    pub from: Name,
    /// Destination population.
    pub to: Name,
    /// Probability per generation that a member of `from` moves to `to`.
    pub rate: Spanned<f64>,
    /// First generation whose adults migrate (default 0).
    pub start: Option<Spanned<i64>>,
    /// The same rate from `to` to `from` too (default false).
    #[serde(default)]
    pub both_ways: bool,
}

/// `[output]`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputDef {
    /// `"glb"` (one GLB per individual, the default) or `"pack"` (a crowd pack).
    #[serde(default)]
    pub format: Format,
    /// The most individuals per pack part (default 50,000).
    pub part_size: Option<Spanned<i64>>,
    /// Whom to express as meshes (default `"all"`).
    pub express: Option<Spanned<ExpressDef>>,
}

/// `express = "all" | "last" | [generations] | { sample = N }`.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
pub enum ExpressDef {
    /// `"all"` or `"last"`.
    Named(String),
    /// These generations of every population.
    Generations(Vec<i64>),
    /// A seeded sample per population.
    Sample(SampleDef),
}

/// `{ sample = N, generation = g }`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SampleDef {
    /// Persons per population.
    pub sample: i64,
    /// Of this generation (default: each population's last).
    pub generation: Option<i64>,
}

/// What may be written where serde's message for an untagged enum (a value
/// of several shapes) names only the Rust type: `None` for other messages.
pub fn untagged_shapes(message: &str) -> Option<&'static str> {
    let shapes = [
        (
            "FoundersDef",
            "founders = [\"id\", ...] or founders = { pool = [\"id\", ...], count = N }",
        ),
        (
            "MatingDef",
            "mating = \"random\" or mating = { assortative = \"<colour trait>\", strength = 0.8 }",
        ),
        (
            "ChildrenDef",
            "children = \"fill\", children = { fixed = K } or children = { poisson = MEAN }",
        ),
        (
            "ExpressDef",
            "express = \"all\", \"last\", a list of generations [0, 5] or { sample = N, generation = G }",
        ),
    ];
    let rest = message.strip_prefix("data did not match any variant of untagged enum ")?;
    shapes
        .iter()
        .find(|(name, _)| rest.trim() == *name)
        .map(|(_, shapes)| *shapes)
}
