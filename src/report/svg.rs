//! The population summary as an SVG plot: one panel per measure (the
//! ancestry share from each founding population, each colour trait's mean
//! class, the frequency of each colour gene's dominant allele), a line per
//! population over the generations. Written by hand, numbers printed with
//! fixed decimals, so the same summary gives the same bytes.

use std::fmt::Write;

use crate::genetics::GeneKind;
use crate::genetics::population::summary::CohortSummary;
use crate::lineage::Lineage;

/// Line colours by population (Okabe–Ito, readable by colour-blind eyes).
const COLOURS: [&str; 8] = [
    "#d55e00", "#0072b2", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#f0e442", "#000000",
];
const PANEL_W: f64 = 420.0;
const PANEL_H: f64 = 240.0;
const MARGIN: f64 = 48.0;
const COLUMNS: usize = 2;

/// One panel: a title, the y range, the value of a cohort.
struct Panel<'a> {
    title: String,
    max: f64,
    value: Box<dyn Fn(&CohortSummary) -> f64 + 'a>,
}

/// The plot of a lineage's summary rows.
pub fn plot(lineage: &Lineage, rows: &[CohortSummary]) -> String {
    let names = super::components(lineage);
    let populations = names.len() - 1;
    let mut panels: Vec<Panel<'_>> = Vec::new();
    for (k, name) in names.iter().take(populations).enumerate() {
        panels.push(Panel {
            title: format!("ancestry from {name}"),
            max: 1.0,
            value: Box::new(move |r| r.ancestry[k]),
        });
    }
    for (t, colour) in lineage.genome.traits.iter().enumerate() {
        panels.push(Panel {
            title: format!(
                "mean {} class (0 = {})",
                colour.name,
                hex(colour.palette[0])
            ),
            max: (colour.palette.len() - 1) as f64,
            value: Box::new(move |r| r.colour[t]),
        });
    }
    for (g, gene) in lineage.genome.genes.iter().enumerate() {
        if let GeneKind::Colour { dominant, .. } = &gene.kind
            && let Some(id) = lineage.alleles.find(g, dominant)
        {
            panels.push(Panel {
                title: format!("frequency of {} {}", gene.name, dominant),
                max: 1.0,
                value: Box::new(move |r| r.frequency(id)),
            });
        }
    }
    if super::mutates(lineage) {
        let shape: Vec<usize> = lineage.genome.shape_genes().collect();
        let mean = move |r: &CohortSummary| {
            let total: u32 = shape.iter().map(|&g| r.alleles_present[g]).sum();
            f64::from(total) / shape.len().max(1) as f64
        };
        let most = rows.iter().map(&mean).fold(1.0, f64::max).ceil();
        panels.push(Panel {
            title: "shape alleles present (mean per gene)".into(),
            max: most,
            value: Box::new(mean),
        });
    }
    let last = rows.iter().map(|r| r.generation).max().unwrap_or(0).max(1);
    let rows_of_panels = panels.len().div_ceil(COLUMNS);
    let legend = 28.0;
    let (w, h) = (
        COLUMNS as f64 * PANEL_W,
        rows_of_panels as f64 * PANEL_H + legend + 24.0,
    );
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0}" height="{h:.0}" viewBox="0 0 {w:.0} {h:.0}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(s, r#"<rect width="{w:.0}" height="{h:.0}" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="12" y="18" font-size="14" font-weight="bold">{}: populations over {last} generations (seed {})</text>"#,
        escape(&lineage.name),
        lineage.seed
    );
    // Legend.
    for (p, name) in names.iter().take(populations).enumerate() {
        let x = 12.0 + p as f64 * 140.0;
        let c = COLOURS[p % COLOURS.len()];
        let _ = writeln!(
            s,
            r#"<line x1="{x:.1}" y1="34" x2="{:.1}" y2="34" stroke="{c}" stroke-width="3"/><text x="{:.1}" y="38">{}</text>"#,
            x + 24.0,
            x + 30.0,
            escape(name)
        );
    }
    for (i, panel) in panels.iter().enumerate() {
        let ox = (i % COLUMNS) as f64 * PANEL_W;
        let oy = legend + 24.0 + (i / COLUMNS) as f64 * PANEL_H;
        axes(&mut s, ox, oy, panel, last);
        let x = |g: u32| ox + MARGIN + f64::from(g) / f64::from(last) * (PANEL_W - 1.5 * MARGIN);
        let y = |v: f64| {
            let top = oy + 24.0;
            let bottom = oy + PANEL_H - MARGIN + 8.0;
            bottom - (v / panel.max.max(1e-9)).clamp(0.0, 1.0) * (bottom - top)
        };
        for p in 0..populations {
            let points: Vec<String> = rows
                .iter()
                .filter(|r| r.population == p && r.size > 0)
                .map(|r| format!("{:.1},{:.1}", x(r.generation), y((panel.value)(r))))
                .collect();
            let _ = writeln!(
                s,
                r#"<polyline fill="none" stroke="{}" stroke-width="2" points="{}"/>"#,
                COLOURS[p % COLOURS.len()],
                points.join(" ")
            );
        }
    }
    s.push_str("</svg>\n");
    s
}

/// A panel's frame, title, ticks and labels.
fn axes(s: &mut String, ox: f64, oy: f64, panel: &Panel<'_>, last: u32) {
    let (left, right) = (ox + MARGIN, ox + PANEL_W - MARGIN / 2.0);
    let (top, bottom) = (oy + 24.0, oy + PANEL_H - MARGIN + 8.0);
    let _ = writeln!(
        s,
        r#"<text x="{left:.1}" y="{:.1}" font-weight="bold">{}</text>"#,
        oy + 16.0,
        escape(&panel.title)
    );
    let _ = writeln!(
        s,
        r##"<rect x="{left:.1}" y="{top:.1}" width="{:.1}" height="{:.1}" fill="none" stroke="#888"/>"##,
        right - left,
        bottom - top
    );
    for k in 0..=4 {
        let v = panel.max * f64::from(k) / 4.0;
        let yy = bottom - f64::from(k) / 4.0 * (bottom - top);
        let _ = writeln!(
            s,
            r##"<line x1="{left:.1}" y1="{yy:.1}" x2="{right:.1}" y2="{yy:.1}" stroke="#eee"/><text x="{:.1}" y="{:.1}" text-anchor="end">{v:.2}</text>"##,
            left - 4.0,
            yy + 4.0
        );
    }
    let step = last.div_ceil(10).max(1);
    let mut g = 0;
    while g <= last {
        let xx = left + f64::from(g) / f64::from(last) * (PANEL_W - 1.5 * MARGIN);
        let _ = writeln!(
            s,
            r#"<text x="{xx:.1}" y="{:.1}" text-anchor="middle">{g}</text>"#,
            bottom + 16.0
        );
        g += step;
    }
    let _ = writeln!(
        s,
        r##"<text x="{:.1}" y="{:.1}" text-anchor="middle" fill="#444">generation</text>"##,
        (left + right) / 2.0,
        bottom + 32.0
    );
}

fn hex([r, g, b]: [u8; 3]) -> String {
    format!("#{r:02x}{g:02x}{b:02x}")
}

/// Text as SVG character data.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
