//! The pedigree chart as SVG, in the standard notation (Bennett et al.,
//! NSGC): squares for males, circles for females, diamonds for unknown sex;
//! filled when expressing the allele, a central dot for a hidden carrier,
//! a line through when unknown; marriage, descent and sibship lines from
//! the shared layout; generations in rows I, II, III…; every individual
//! numbered (II-3) and named, founders' names in bold.
//!
//! Deterministic: the same manifest gives the same bytes (fixed decimals,
//! manifest order).

use std::fmt::Write as _;

use super::status::{Status, Trait, status};
use crate::manifest::Manifest;

/// Pixels per layout unit along a row.
const UNIT: f64 = 64.0;
/// Pixels per generation row.
const ROW: f64 = 132.0;
/// Half the side of a symbol.
const R: f64 = 15.0;
const LEFT: f64 = 56.0;
const TOP: f64 = 64.0;
/// A hidden carrier's dot (the viewer copies these two marks).
pub const DOT: &str = "<circle class=\"dot\" r=\"4.5\"/>";
/// The line through an unknown's symbol.
pub const SLASH: &str = "<line class=\"slash\" x1=\"-21\" y1=\"21\" x2=\"21\" y2=\"-21\"/>";

/// Roman numeral of a generation row (0 -> I).
pub fn roman(row: u32) -> String {
    let mut n = row + 1;
    let mut out = String::new();
    for (value, digits) in [
        (1000, "M"),
        (900, "CM"),
        (500, "D"),
        (400, "CD"),
        (100, "C"),
        (90, "XC"),
        (50, "L"),
        (40, "XL"),
        (10, "X"),
        (9, "IX"),
        (5, "V"),
        (4, "IV"),
        (1, "I"),
    ] {
        while n >= value {
            out.push_str(digits);
            n -= value;
        }
    }
    out
}

/// Pedigree numbers (`II-3`): row numeral, then rank from the left.
pub fn numbers(manifest: &Manifest) -> Vec<String> {
    let mut order: Vec<usize> = (0..manifest.individuals.len()).collect();
    let at = |i: usize| manifest.individuals[i].layout;
    order.sort_by(|&a, &b| {
        at(a)[1]
            .total_cmp(&at(b)[1])
            .then(at(a)[0].total_cmp(&at(b)[0]))
            .then(a.cmp(&b))
    });
    let mut out = vec![String::new(); order.len()];
    let mut rank = 0;
    let mut row = None;
    for i in order {
        let g = manifest.individuals[i].generation;
        if row != Some(g) {
            row = Some(g);
            rank = 0;
        }
        rank += 1;
        out[i] = format!("{}-{rank}", roman(g));
    }
    out
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn px(x: f64) -> f64 {
    LEFT + UNIT / 2.0 + x * UNIT
}
fn py(y: f64) -> f64 {
    TOP + R + y * ROW
}

/// Writes the chart of `manifest` following `t`.
pub fn write(manifest: &Manifest, t: &Trait) -> String {
    write_with(manifest, t, true)
}

/// [`write()`], with or without the name and number under each symbol (the
/// viewer draws them itself, near the view, for crowds: 20,000 SVG texts
/// are most of a 10,000-person page's load time).
pub fn write_with(manifest: &Manifest, t: &Trait, labels: bool) -> String {
    let people = &manifest.individuals;
    let width_units = people.iter().map(|e| e.layout[0]).fold(0.0, f64::max) + 1.0;
    let rows = people
        .iter()
        .map(|e| e.generation)
        .max()
        .map_or(1, |g| g + 1);
    let width = (LEFT + width_units * UNIT + 24.0).max(560.0);
    let height = py(f64::from(rows - 1)) + R + 36.0;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"kindred-pedigree\" width=\"{width:.0}\" height=\"{height:.0}\" viewBox=\"0 0 {width:.0} {height:.0}\" font-family=\"DejaVu Sans, Arial, sans-serif\" data-gene=\"{}\" data-allele=\"{}\">",
        escape(&t.gene),
        escape(&t.allele)
    );
    let _ = writeln!(
        s,
        "<title>{}: pedigree of {} = {}</title>",
        escape(&manifest.lineage),
        escape(&t.gene),
        escape(&t.allele)
    );
    s.push_str(concat!(
        "<style>",
        ".symbol{fill:#fff;stroke:#111;stroke-width:2}",
        ".expresses .symbol{fill:#111}",
        ".dot{fill:#111;display:none}.carrier .dot{display:inline}",
        ".slash{stroke:#111;stroke-width:2;display:none}.unknown .slash{display:inline}",
        ".line{stroke:#111;stroke-width:2;fill:none}",
        ".name{font-size:12px;text-anchor:middle}.founder .name{font-weight:bold}",
        ".number{font-size:10px;text-anchor:middle;fill:#555}",
        ".row{font-size:16px;font-weight:bold;text-anchor:middle}",
        ".legend{font-size:12px}",
        ".person{cursor:pointer}.person.selected .symbol{stroke:#d33;stroke-width:4}",
        "</style>\n"
    ));
    let _ = writeln!(
        s,
        "<text class=\"heading\" x=\"{LEFT:.0}\" y=\"24\" font-size=\"16\" font-weight=\"bold\">{}: {} = {}</text>",
        escape(&manifest.lineage),
        escape(&t.gene),
        escape(&t.allele)
    );
    legend(&mut s);
    // Connectors, ends inside a symbol trimmed to its edge; one path per
    // kind (a 10,000-person chart stays a light page).
    let key = |p: [f64; 2]| ((p[0] * 1e6).round() as i64, (p[1] * 1e6).round() as i64);
    let centres: std::collections::HashSet<(i64, i64)> =
        people.iter().map(|e| key(e.layout)).collect();
    let mut paths: std::collections::BTreeMap<&str, String> = std::collections::BTreeMap::new();
    for seg in manifest.connectors.iter().flatten() {
        let (a, b) = (seg.from, seg.to);
        let (dx, dy) = ((b[0] - a[0]) * UNIT, (b[1] - a[1]) * ROW);
        let len = (dx * dx + dy * dy).sqrt();
        if len < 1e-9 {
            continue;
        }
        let (mut ax, mut ay, mut bx, mut by) = (px(a[0]), py(a[1]), px(b[0]), py(b[1]));
        if centres.contains(&key(a)) {
            ax += dx / len * R;
            ay += dy / len * R;
        }
        if centres.contains(&key(b)) {
            bx -= dx / len * R;
            by -= dy / len * R;
        }
        let d = paths.entry(seg.kind.as_str()).or_default();
        let _ = write!(d, "M{ax:.1} {ay:.1}L{bx:.1} {by:.1}");
    }
    s.push_str("<g class=\"connectors\">\n");
    for (kind, d) in &paths {
        let _ = writeln!(s, "<path class=\"line {}\" d=\"{d}\"/>", escape(kind));
    }
    s.push_str("</g>\n<g class=\"rows\">\n");
    for g in 0..rows {
        let _ = writeln!(
            s,
            "<text class=\"row\" x=\"{:.0}\" y=\"{:.1}\">{}</text>",
            LEFT / 2.0,
            py(f64::from(g)) + 5.0,
            roman(g)
        );
    }
    s.push_str("</g>\n<g class=\"people\">\n");
    let numbers = numbers(manifest);
    for (e, number) in people.iter().zip(&numbers) {
        let st = status(e, t);
        let (x, y) = (px(e.layout[0]), py(e.layout[1]));
        let founder = if e.founder { " founder" } else { "" };
        let _ = write!(
            s,
            "<g class=\"person {}{founder}\" data-id=\"{}\" data-status=\"{}\" transform=\"translate({x:.1},{y:.1})\">",
            st.as_str(),
            escape(&e.id),
            st.as_str()
        );
        s.push_str(&symbol(&e.sex));
        // Marks only where they show (the viewer adds them when it
        // recolours): a 10,000-person chart keeps few elements.
        match st {
            Status::Carrier => s.push_str(DOT),
            Status::Unknown => s.push_str(SLASH),
            Status::Expresses | Status::Clear => {}
        }
        if labels {
            let _ = write!(
                s,
                "<text class=\"name\" y=\"{:.1}\">{}</text><text class=\"number\" y=\"{:.1}\">{number}</text>",
                R + 15.0,
                escape(&e.id),
                R + 27.0
            );
        }
        s.push_str("</g>\n");
    }
    s.push_str("</g>\n</svg>\n");
    s
}

fn symbol(sex: &str) -> String {
    match sex {
        "male" => format!(
            "<rect class=\"symbol\" x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\"/>",
            -R,
            -R,
            2.0 * R,
            2.0 * R
        ),
        "female" => format!("<circle class=\"symbol\" r=\"{R:.1}\"/>"),
        _ => {
            let d = R * 1.3;
            format!(
                "<polygon class=\"symbol\" points=\"0,{:.1} {d:.1},0 0,{d:.1} {:.1},0\"/>",
                -d, -d
            )
        }
    }
}

fn legend(s: &mut String) {
    let items = [
        ("expresses", "expresses"),
        ("carrier", "carries hidden"),
        ("clear", "does not carry"),
        ("unknown", "unknown"),
    ];
    s.push_str("<g class=\"legend\" transform=\"translate(56,40)\">");
    for (k, (class, label)) in items.iter().enumerate() {
        let x = k as f64 * 120.0;
        let _ = write!(
            s,
            "<g class=\"{class}\" transform=\"translate({x:.0},0)\"><rect class=\"symbol\" x=\"0\" y=\"-4\" width=\"12\" height=\"12\" style=\"stroke-width:1.5\"/><circle class=\"dot\" cx=\"6\" cy=\"2\" r=\"2.5\"/><line class=\"slash\" x1=\"-3\" y1=\"11\" x2=\"15\" y2=\"-7\" style=\"stroke-width:1.5\"/><text x=\"18\" y=\"7\">{label}</text></g>"
        );
    }
    s.push_str("</g>\n");
}
