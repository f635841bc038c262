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

use super::manifest::Manifest;
use super::status::{Status, Trait, status};

/// Pixels per layout unit along a row.
const UNIT: f64 = 64.0;
/// Pixels per generation row.
const ROW: f64 = 132.0;
/// Half the side of a symbol.
const R: f64 = 15.0;
const LEFT: f64 = 56.0;
const TOP: f64 = 64.0;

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
    // Connectors, ends inside a symbol trimmed to its edge.
    let centres: Vec<[f64; 2]> = people.iter().map(|e| e.layout).collect();
    s.push_str("<g class=\"connectors\">\n");
    for seg in manifest.connectors.iter().flatten() {
        let (mut a, mut b) = (seg.from, seg.to);
        let (dx, dy) = ((b[0] - a[0]) * UNIT, (b[1] - a[1]) * ROW);
        let len = (dx * dx + dy * dy).sqrt();
        if len < 1e-9 {
            continue;
        }
        let at_person = |p: [f64; 2]| {
            centres
                .iter()
                .any(|c| (c[0] - p[0]).abs() < 1e-6 && (c[1] - p[1]).abs() < 1e-6)
        };
        let (mut ax, mut ay, mut bx, mut by) = (px(a[0]), py(a[1]), px(b[0]), py(b[1]));
        if at_person(a) {
            ax += dx / len * R;
            ay += dy / len * R;
        }
        if at_person(b) {
            bx -= dx / len * R;
            by -= dy / len * R;
        }
        (a, b) = ([ax, ay], [bx, by]);
        let _ = writeln!(
            s,
            "<line class=\"line {}\" x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\"/>",
            escape(&seg.kind),
            a[0],
            a[1],
            b[0],
            b[1]
        );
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
            "<g class=\"person {}{founder}\" data-id=\"{}\" data-number=\"{number}\" data-sex=\"{}\" data-status=\"{}\" transform=\"translate({x:.1},{y:.1})\">",
            st.as_str(),
            escape(&e.id),
            escape(&e.sex),
            st.as_str()
        );
        let _ = write!(
            s,
            "<title>{number} {}: {}</title>",
            escape(&e.id),
            describe(st, t)
        );
        s.push_str(&symbol(&e.sex));
        let _ = write!(
            s,
            "<circle class=\"dot\" r=\"4.5\"/><line class=\"slash\" x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\"/>",
            -R - 6.0,
            R + 6.0,
            R + 6.0,
            -R - 6.0
        );
        let _ = writeln!(
            s,
            "<text class=\"name\" y=\"{:.1}\">{}</text><text class=\"number\" y=\"{:.1}\">{number}</text></g>",
            R + 15.0,
            escape(&e.id),
            R + 27.0
        );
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

fn describe(st: Status, t: &Trait) -> String {
    let (g, a) = (escape(&t.gene), escape(&t.allele));
    match st {
        Status::Expresses => format!("expresses {g} {a}"),
        Status::Carrier => format!("carries {g} {a} hidden"),
        Status::Clear => format!("does not carry {g} {a}"),
        Status::Unknown => format!("{g} unknown"),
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
