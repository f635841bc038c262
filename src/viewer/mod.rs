//! The offline web viewer of an output folder (`kindred view`): writes
//! `OUT/index.html` (the pedigree chart as inline SVG, everyone's genotype,
//! origins and hidden alleles as inline JSON) and `OUT/viewer/` (the
//! three.js bundle built from `viewer/` at the repository root, embedded in
//! the binary; the zones of the shape genes as a script), and can serve the
//! folder on localhost ([`serve()`], hardened in [`mod@serve`]).
//!
//! Nothing is fetched at page load but the page and its two scripts: a GLB
//! is read when its individual is clicked, so a 10,000-individual output
//! opens as fast as its chart draws. Browsers refuse `fetch` from
//! `file://`; with `--file-meshes` every GLB also gets a script wrapper
//! (`viewer/meshes/ID.js`) that the page loads instead.
//!
//! A crowd pack (`pack/part-NNNNN.glb`: one shared mesh with morph
//! targets, one node per individual) gets a crowd view: everyone drawn as
//! instances with their own morph weights (`viewer/src/crowd.js`); a click
//! shows the person's node evaluated from the part (`viewer/src/pack.js`).
//! A part is read once for everyone in it, and `--file-meshes` wraps each
//! part once (named by the first individual in it).

pub mod serve;

pub use serve::serve;

use std::fmt::Write as _;
use std::path::Path;

use serde_json::{Value, json};

use crate::chart::Chart;
use crate::chart::status::{Trait, status};
use crate::chart::svg;
use crate::error::{Error, Result};
use crate::lineage::Lineage;
use crate::manifest::Manifest;
use crate::mesh::model::Model;
use crate::output::{VIEW_ASSETS, VIEW_PAGE, ZONES, write_atomic};

/// The viewer's script, built by `npm run build` in `viewer/` (checked
/// against its sources by `tests/browser/bundle.test.mjs`).
pub const BUNDLE: &str = include_str!("../../viewer/dist/viewer.js");
/// The viewer's style sheet.
const STYLE: &str = include_str!("../../viewer/src/viewer.css");

/// Charts of more individuals than this get their labels from the page's
/// script, for the people near the view (see [`svg::write_with`]).
pub const LABELS_IN_SVG: usize = 2000;

/// What `kindred view` wrote.
#[derive(Debug)]
pub struct Written {
    /// The page.
    pub page: std::path::PathBuf,
    /// Individuals shown.
    pub individuals: usize,
    /// Alleles offered in the gene picker.
    pub traits: usize,
}

/// `{gene: [[vertex, weight], ...]}` of every shape gene's zone (weights
/// rounded to 1/1000), written by `kindred run` as `zones.json`.
pub fn zones_json(lineage: &Lineage, model: &Model) -> Vec<u8> {
    let mut out = serde_json::Map::new();
    for zone in model.zones() {
        let name = lineage.genome.genes[zone.gene].name.clone();
        let weights: Vec<Value> = zone
            .weights
            .iter()
            .filter(|(_, w)| *w >= 0.001)
            .map(|&(v, w)| json!([v, (f64::from(w) * 1000.0).round() / 1000.0]))
            .collect();
        out.insert(name, Value::Array(weights));
    }
    Value::Object(out).to_string().into_bytes()
}

/// Every allele someone carries hidden, gene by gene: the picker's choices.
pub fn traits(manifest: &Manifest) -> Vec<Trait> {
    let mut set = std::collections::BTreeSet::new();
    for e in &manifest.individuals {
        for (gene, alleles) in e.hidden.iter().flatten() {
            for a in alleles {
                set.insert((gene.clone(), a.clone()));
            }
        }
    }
    set.into_iter()
        .map(|(gene, allele)| Trait { gene, allele })
        .collect()
}

/// Writes the viewer into `out` (see the module docs). `spec` chooses the
/// chart's first allele; `file_meshes` writes the GLB wrappers.
pub fn write(out: &Path, spec: Option<&str>, file_meshes: bool) -> Result<Written> {
    let manifest = crate::manifest::read(out)?;
    let choices = traits(&manifest);
    let spec = match (spec, choices.first()) {
        (Some(s), _) => s.to_string(),
        (None, Some(t)) => format!("{}={}", t.gene, t.allele),
        (None, None) => manifest
            .individuals
            .first()
            .and_then(|e| e.genotype.keys().next().cloned())
            .ok_or_else(|| Error::Usage(format!("{}: no individuals", out.display())))?,
    };
    let chart = Chart::open(out, &spec)?;
    let manifest = &chart.manifest;
    let numbers = svg::numbers(manifest);
    let mut all = choices;
    if !all.contains(&chart.followed) {
        all.insert(0, chart.followed.clone());
    }
    // Compact per person (a 10,000-person page stays small): alleles as
    // one flat list in `genes` order, origins as one string ("PM" per gene).
    let genes: Vec<String> = manifest
        .individuals
        .iter()
        .flat_map(|e| e.genotype.keys().cloned())
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .collect();
    // Allele labels once, people by index into them.
    let mut labels: Vec<String> = Vec::new();
    let mut label_at: std::collections::HashMap<String, usize> = std::collections::HashMap::new();
    let mut intern = |a: &str| -> usize {
        if let Some(&k) = label_at.get(a) {
            return k;
        }
        labels.push(a.to_string());
        label_at.insert(a.to_string(), labels.len() - 1);
        labels.len() - 1
    };
    let unknown = intern("?");
    let allele_ids: Vec<Vec<usize>> = manifest
        .individuals
        .iter()
        .map(|e| {
            genes
                .iter()
                .flat_map(|g| match e.genotype.get(g) {
                    Some([p, m]) => [intern(p), intern(m)],
                    None => [unknown, unknown],
                })
                .collect()
        })
        .collect();
    let people: Vec<Value> = manifest
        .individuals
        .iter()
        .zip(&numbers)
        .zip(&allele_ids)
        .map(|((e, n), alleles)| {
            let origin: String = genes
                .iter()
                .map(|g| e.origin.get(g).map_or("--", String::as_str))
                .collect();
            json!({
                "id": e.id, "sex": e.sex, "generation": e.generation, "founder": e.founder,
                "father": e.father, "mother": e.mother, "mesh": e.mesh, "number": n,
                "alleles": alleles, "hidden": e.hidden, "origin": origin,
            })
        })
        .collect();
    let trait_list: Vec<Value> = all
        .iter()
        .map(|t| {
            let codes: String = manifest
                .individuals
                .iter()
                .map(|e| match status(e, t) {
                    crate::chart::status::Status::Expresses => 'E',
                    crate::chart::status::Status::Carrier => 'C',
                    crate::chart::status::Status::Clear => 'X',
                    crate::chart::status::Status::Unknown => 'U',
                })
                .collect();
            json!({"gene": t.gene, "allele": t.allele, "status": codes})
        })
        .collect();
    let initial = all.iter().position(|t| *t == chart.followed).unwrap_or(0);
    let crowd = manifest
        .individuals
        .iter()
        .any(|e| e.mesh.as_deref().is_some_and(is_pack_part));
    let data = json!({
        "lineage": manifest.lineage,
        "genes": genes,
        "labels": labels,
        "people": people,
        "traits": trait_list,
        "initial": initial,
        "fileMeshes": file_meshes,
        "crowd": crowd,
        "lazyLabels": manifest.individuals.len() > LABELS_IN_SVG,
    });
    let assets = out.join(VIEW_ASSETS);
    std::fs::create_dir_all(&assets).map_err(|e| Error::io("create", &assets, e))?;
    write_atomic(&assets.join("viewer.js"), BUNDLE.as_bytes())?;
    // Zones as a script, so that file:// pages can load them too.
    let zones_path = out.join(ZONES);
    let zones = match std::fs::read_to_string(&zones_path) {
        Ok(text) => text,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => "{}".into(),
        Err(e) => return Err(Error::io("read", &zones_path, e)),
    };
    write_atomic(
        &assets.join("zones.js"),
        format!("window.kindredZones={zones};\n").as_bytes(),
    )?;
    if file_meshes {
        write_wrappers(out, manifest)?;
    }
    let page = out.join(VIEW_PAGE);
    let labels = manifest.individuals.len() <= LABELS_IN_SVG;
    write_atomic(
        &page,
        html(manifest, &chart.svg_with(labels), &data).as_bytes(),
    )?;
    Ok(Written {
        page,
        individuals: manifest.individuals.len(),
        traits: all.len(),
    })
}

/// True for a mesh path that is a crowd pack's part (`pack/…`).
fn is_pack_part(mesh: &str) -> bool {
    mesh.starts_with("pack/")
}

/// `viewer/meshes/K.js`: `kindredMesh(K, "<base64 GLB>")`, K the index of
/// the first individual whose mesh the GLB is (a pack part is everyone's
/// in it: one wrapper per part).
fn write_wrappers(out: &Path, manifest: &Manifest) -> Result<()> {
    let dir = out.join(VIEW_ASSETS).join("meshes");
    std::fs::create_dir_all(&dir).map_err(|e| Error::io("create", &dir, e))?;
    let mut wrapped = std::collections::HashSet::new();
    for (k, e) in manifest.individuals.iter().enumerate() {
        // Not expressed (`[output] express`): no mesh to wrap.
        let Some(mesh) = &e.mesh else { continue };
        if !wrapped.insert(mesh.as_str()) {
            continue;
        }
        let glb = out.join(mesh);
        let bytes = std::fs::read(&glb).map_err(|err| Error::io("read", &glb, err))?;
        let b64 = base64(&bytes);
        let text = format!("kindredMesh({},\"{b64}\");\n", json!(k));
        write_atomic(&dir.join(format!("{k}.js")), text.as_bytes())?;
    }
    Ok(())
}

fn html(manifest: &Manifest, svg: &str, data: &Value) -> String {
    let title = escape(&manifest.lineage);
    // `</` cannot end the JSON's script element early.
    let json = data.to_string().replace("</", "<\\/");
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>kindred: {title}</title>
<meta name="viewport" content="width=device-width, initial-scale=1"><link rel="icon" href="data:,">
<style>{STYLE}</style></head>
<body>
<header><h1>kindred: {title}</h1>
<label>gene <select id="trait"></select></label>
<label><input type="checkbox" id="compare"> side by side (click a second individual)</label>
<label id="crowd-label" hidden><input type="checkbox" id="crowd-toggle" checked> crowd</label>
<span id="status"></span></header>
<main>
<section id="chart">{svg}</section>
<section id="side">
<div id="crowd" hidden><canvas></canvas><p><span class="crowd-note"></span> <label><input type="checkbox" id="crowd-full"> every vertex (a big crowd is drawn with coarse meshes)</label></p></div>
<div id="views">
<div class="view" id="view-a"><canvas></canvas><div class="info"></div></div>
<div class="view" id="view-b" hidden><canvas></canvas><div class="info"></div></div>
</div>
</section>
</main>
<script id="kindred-data" type="application/json">{json}</script>
<script src="viewer/viewer.js"></script>
</body></html>
"#
    );
    s
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Standard base64 with padding.
fn base64(bytes: &[u8]) -> String {
    const ABC: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = u32::from(b[0]) << 16 | u32::from(b[1]) << 8 | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(char::from(ABC[(n >> (18 - 6 * k) & 63) as usize]));
            } else {
                out.push('=');
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn base64_matches_the_standard() {
        assert_eq!(super::base64(b""), "");
        assert_eq!(super::base64(b"f"), "Zg==");
        assert_eq!(super::base64(b"fo"), "Zm8=");
        assert_eq!(super::base64(b"foo"), "Zm9v");
        assert_eq!(super::base64(b"foobar"), "Zm9vYmFy");
    }
}
