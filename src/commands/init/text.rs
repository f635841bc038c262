//! The text of the three starter files, commented for an artist: what each
//! section means and what to edit next. Deterministic: the same founders
//! give the same bytes.

use std::fmt::Write;

use super::plan::{Files, Plan, REST_GENE};
use super::{SexFrom, Source};
use crate::genetics::Sex;

/// A TOML string literal.
fn q(s: &str) -> String {
    toml::Value::String(s.to_string()).to_string()
}

fn sex(s: Sex) -> &'static str {
    match s {
        Sex::Female => "female",
        Sex::Male => "male",
    }
}

fn hex(c: [u8; 3]) -> String {
    format!("\"#{:02x}{:02x}{:02x}\"", c[0], c[1], c[2])
}

/// `x` rounded to 3 decimals, with no `-0.000`.
fn mm(x: f32) -> f32 {
    (x * 1000.0).round() / 1000.0 + 0.0
}

/// Shape gene `k` (0-based) of the zones.
pub fn shape_gene(k: usize) -> String {
    format!("shape_{}", k + 1)
}

/// `LINEAGE.toml`.
pub fn lineage(plan: &Plan) -> String {
    let genome = Files::relative(&plan.files.genome);
    let zones = Files::relative(&plan.files.zones);
    let lineage = Files::relative(&plan.files.lineage);
    let mut t = String::new();
    let from = match plan.source {
        Source::Json => "founders.json (written by the exporter)",
        Source::Glbs => "the founder GLB files",
    };
    let _ = writeln!(
        t,
        "# A starter lineage written by `kindred init` from {from}.\n\
         # It passes `kindred check` as written. Build it with\n\
         #     kindred run {lineage}\n\
         # or keep it building while you edit: `kindred watch` on the drop folder builds every\n\
         # lineage TOML at its top.\n\
         #\n\
         # What to edit next, in this order:\n\
         #   1. the founders' `sex` where it says it was guessed;\n\
         #   2. the [[couple]] tables at the end: who has children with whom, and the children;\n\
         #   3. the colour alleles of each founder (below);\n\
         #   4. the genes: {genome} (the genome) and {zones} (where each shape\n\
         #      gene acts on the mesh). Rename `shape_1`... to what they are (`nose`...) in both.\n\
         # kindred's README explains it all: \"Starting a lineage\", \"Writing a lineage\"."
    );
    let _ = writeln!(
        t,
        "\n[lineage]\n\
         # The name of the family: its output folder is out/<name>.\n\
         name = {}\n\
         # Every random draw (each meiosis, each fecundation) comes from this seed: change it\n\
         # for another family from the same founders, keep it to get the same family again.\n\
         seed = 1\n\
         # The genes and chromosomes, written for these founders by `kindred init`.\n\
         genome = {}",
        q(&plan.name),
        q(&genome)
    );
    let _ = writeln!(
        t,
        "\n[dominance]\n\
         # \"complete\": for each shape gene a child shows the dominant one of its two alleles.\n\
         # Which founder's allele is dominant is drawn from the seed, unless a founder lists the\n\
         # gene in its `dominant = [...]` or `recessive = [...]`. \"incomplete\" mixes both.\n\
         mode = \"complete\""
    );
    let _ = writeln!(
        t,
        "\n[mesh]\n\
         # Each shape gene replaces the shape of its zone of the mesh by that of the founder its\n\
         # allele comes from; `{REST_GENE}` takes everything the zones leave (and where the body\n\
         # stands and its size).\n\
         expression = \"region\"\n\
         regions = {}",
        q(&zones)
    );
    let _ = writeln!(
        t,
        "\n# The founders: the people the family starts from, one per exported mesh.\n\
         # `sex`: \"female\" or \"male\" (children get theirs from their parents' sex genes).\n\
         # `colour`: two alleles per colour gene, [from the father, from the mother]; a capital\n\
         # letter is dominant. A colour trait counts the dominant alleles over its genes (0 to\n\
         # 4) and takes that colour of its palette (in {genome}); the alleles below give\n\
         # each founder the palette colour nearest its own material's colour."
    );
    for f in &plan.founders {
        let _ = writeln!(t, "\n[[founder]]");
        if f.id != f.name {
            let _ = writeln!(t, "# exported as {}", q(&f.name));
        }
        let _ = writeln!(t, "id = {}", q(&f.id));
        let why = match f.sex_from {
            SexFrom::Json => "from founders.json",
            SexFrom::Extras => "from the GLB's kindred_sex property",
            SexFrom::Name => "guessed from the name: check it",
            SexFrom::Alternated => "NOT KNOWN, alternated male/female: set it",
        };
        let _ = writeln!(t, "sex = \"{}\"  # {why}", sex(f.sex));
        let _ = writeln!(t, "mesh = {}", q(&f.mesh));
        if !plan.traits.is_empty() {
            let alleles: Vec<String> = plan
                .traits
                .iter()
                .zip(&f.colour_index)
                .flat_map(|(tr, &k)| {
                    // k dominant alleles: the first gene's two first, then the second's.
                    let first = k.min(2);
                    [(&tr.genes[0], first), (&tr.genes[1], k - first)]
                })
                .map(|((gene, d, r), n)| {
                    let a = |i: usize| if i < n { *d } else { *r };
                    format!("{gene} = [\"{}\", \"{}\"]", a(0), a(1))
                })
                .collect();
            let _ = writeln!(t, "colour = {{ {} }}", alleles.join(", "));
        }
    }
    let _ = writeln!(
        t,
        "\n# The couples: a father, a mother and their children. A child's `sex` is optional\n\
         # (drawn from the seed when left out). Children can marry too: add a couple whose\n\
         # father or mother is a child, e.g.\n\
         #     [[couple]]\n\
         #     father = \"child_1_1\"\n\
         #     mother = \"child_2_2\"\n\
         #     children = [{{ id = \"grandchild_1\" }}, {{ id = \"grandchild_2\", sex = \"female\" }}]"
    );
    if !plan.unpaired.is_empty() {
        let _ = writeln!(
            t,
            "# In no couple yet: {}.",
            plan.unpaired
                .iter()
                .map(|s| q(s))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    for c in &plan.couples {
        let children: Vec<String> = c
            .children
            .iter()
            .map(|(id, s)| format!("{{ id = {}, sex = \"{}\" }}", q(id), sex(*s)))
            .collect();
        let _ = writeln!(
            t,
            "\n[[couple]]\nfather = {}\nmother = {}\nchildren = [{}]",
            q(&c.father),
            q(&c.mother),
            children.join(", ")
        );
    }
    t
}

/// `LINEAGE.genome.toml`.
pub fn genome(plan: &Plan) -> String {
    let zones = Files::relative(&plan.files.zones);
    let mut t = String::new();
    let _ = writeln!(
        t,
        "# The genome of the starter lineage {}, written by `kindred init` for its founders:\n\
         # which genes there are and how they sit on chromosome pairs. Genes on one chromosome\n\
         # are inherited independently with `crossover = \"uniform\"` (the paper's model); with\n\
         # \"map\", add `positions_cm` to each chromosome and near genes travel together.\n\
         # kindred's built-in genome of 23 named human genes is `genome = \"default\"`\n\
         # (config/genome.toml in kindred's sources); it needs a zone for each of its 18 shape\n\
         # genes on your mesh (see examples/makehuman/regions.toml for MakeHuman meshes).\n\
         \n\
         crossover = \"uniform\"\n\
         \n\
         [gene]\n\
         # Shape genes: each one moves its zone of the mesh ({zones}); an allele is the\n\
         # shape of that zone on the founder it comes from. Rename a gene to what it is (`nose`)\n\
         # here and in {zones}; add one by adding a zone there too.",
        q(&plan.name)
    );
    let shape: Vec<String> = (0..plan.zones.len()).map(shape_gene).collect();
    for g in &shape {
        let _ = writeln!(t, "{g} = {{ kind = \"shape\" }}");
    }
    let _ = writeln!(
        t,
        "# Everything no zone covers, and where the body stands and its size.\n\
         {REST_GENE} = {{ kind = \"shape\" }}"
    );
    let mut colour = Vec::new();
    if !plan.traits.is_empty() {
        let _ = writeln!(
            t,
            "# Colour genes: one dominant and one recessive symbol each (used in the founders' `colour`)."
        );
    }
    for tr in &plan.traits {
        for (g, d, r) in &tr.genes {
            let _ = writeln!(
                t,
                "{g} = {{ kind = \"colour\", dominant = \"{d}\", recessive = \"{r}\" }}"
            );
            colour.push(g.clone());
        }
    }
    let _ = writeln!(
        t,
        "# XX female, XY male.\nsex = {{ kind = \"sex\" }}\n\n\
         # Chromosome pairs: every gene is on exactly one."
    );
    let all: Vec<String> = shape
        .into_iter()
        .chain([REST_GENE.to_string()])
        .chain(colour)
        .chain(["sex".to_string()])
        .collect();
    for (k, genes) in all.chunks(4).enumerate() {
        let list: Vec<String> = genes.iter().map(|g| q(g)).collect();
        let _ = writeln!(
            t,
            "\n[[chromosome]]\nname = \"{}\"\ngenes = [{}]",
            k + 1,
            list.join(", ")
        );
    }
    for tr in &plan.traits {
        let how = if tr.from_founders {
            "from the lightest founder's colour of it to the darkest's"
        } else {
            "shades of the founders' colour of it, which they share"
        };
        let palette: Vec<String> = tr.palette.iter().map(|c| hex(*c)).collect();
        let _ = writeln!(
            t,
            "\n# The colour of the material {}: the number of dominant alleles over {} and {}\n\
             # (0 to 4) picks a palette colour, {how}.\n\
             [trait.{}]\ngenes = [{}, {}]\nrule = \"additive\"\npalette = [{}]\nmaterials = [{}]",
            q(&tr.material),
            tr.genes[0].0,
            tr.genes[1].0,
            tr.name,
            q(&tr.genes[0].0),
            q(&tr.genes[1].0),
            palette.join(", "),
            q(&tr.material)
        );
    }
    t
}

/// `LINEAGE.zones.toml`.
pub fn zones(plan: &Plan) -> String {
    let mut t = String::new();
    let _ = writeln!(
        t,
        "# Where each shape gene of the starter lineage {} acts on the founders' mesh ({} vertices),\n\
         # written by `kindred init`. A zone is a sphere of `radius` (in the meshes' units, metres\n\
         # for glTF) around a landmark vertex, with weight falling from 1 at the landmark to 0 at\n\
         # the radius. Each landmark was put where the founders differ most (after lining them up\n\
         # on their mean), each zone away from the others; `{REST_GENE}` takes the rest. The\n\
         # radius is {:.0}% of the mesh's size (its bounding box diagonal, {:.3}).\n\
         #\n\
         # To edit: move a landmark (`vertex` is an index into the GLB's vertices, counted through\n\
         # its primitives; or write `position = [x, y, z]` in the GLB's coordinates), change a\n\
         # radius, add landmarks to a zone (`landmarks = [{{ vertex = 1 }}, {{ vertex = 2 }}]`), or add a\n\
         # zone for a new shape gene of the genome. `kindred check` says what falls outside every zone.",
        q(&plan.name),
        plan.vertex_count,
        100.0 * super::zones::RADIUS_SHARE,
        plan.diagonal
    );
    for (k, z) in plan.zones.iter().enumerate() {
        let _ = writeln!(
            t,
            "\n# Around ({:.3}, {:.3}, {:.3}) on the founders' mean; they differ there by {:.4} on average.\n\
             [region.{}]\nlandmarks = [{{ name = \"most_different_{}\", vertex = {} }}]\nradius = {:.4}",
            mm(z.at.x),
            mm(z.at.y),
            mm(z.at.z),
            z.spread,
            shape_gene(k),
            k + 1,
            z.vertex,
            z.radius
        );
    }
    let _ = writeln!(
        t,
        "\n# Everything the zones leave, and where the body stands and its size.\n\
         [region.{REST_GENE}]\nrest = true"
    );
    t
}
