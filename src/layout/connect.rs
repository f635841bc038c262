//! The connectors of a laid-out pedigree: marriage lines, descent lines,
//! sibship bars at their own heights, and drops (see [`super`]).

use serde::Serialize;

use super::measure::crossings_among;
use super::{CLEARANCE, Connector, EPS, Kind};
use crate::genetics::pedigree::Pedigree;

/// One couple's children in one row: the bar over them.
struct Bar {
    couple: usize,
    gap: u32,
    mid: [f64; 2],
    lo: f64,
    hi: f64,
    kids: Vec<usize>,
}

/// The connectors of a laid-out pedigree (see the module docs).
pub fn connectors(pedigree: &Pedigree, positions: &[[f64; 2]]) -> Vec<Connector> {
    let mut out = Vec::new();
    let mut bars: Vec<Bar> = Vec::new();
    for (ci, c) in pedigree.couples.iter().enumerate() {
        let (f, m) = (positions[c.father], positions[c.mother]);
        let (a, b) = if f[0] <= m[0] { (f, m) } else { (m, f) };
        out.push(Connector {
            kind: Kind::Marriage,
            couple: ci,
            child: None,
            from: a,
            to: b,
        });
        let mid = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
        let mut by_row: Vec<(u32, Vec<usize>)> = Vec::new();
        for &ch in &c.children {
            let row = pedigree.generation[ch];
            match by_row.iter_mut().find(|(r, _)| *r == row) {
                Some((_, v)) => v.push(ch),
                None => by_row.push((row, vec![ch])),
            }
        }
        for (row, mut kids) in by_row {
            kids.sort_by(|&p, &q| positions[p][0].total_cmp(&positions[q][0]));
            let xs = kids.iter().map(|&k| positions[k][0]);
            let lo = xs.clone().fold(mid[0], f64::min);
            let hi = xs.fold(mid[0], f64::max);
            bars.push(Bar {
                couple: ci,
                gap: row.saturating_sub(1),
                mid,
                lo,
                hi,
                kids,
            });
        }
    }
    // Bars of one gap whose spans overlap form a cluster: each gets a level.
    bars.sort_by(|a, b| {
        a.gap
            .cmp(&b.gap)
            .then(a.lo.total_cmp(&b.lo))
            .then(a.couple.cmp(&b.couple))
    });
    let segments = |bar: &Bar, y: f64| -> Vec<Connector> {
        let mut v = vec![Connector {
            kind: Kind::Descent,
            couple: bar.couple,
            child: None,
            from: bar.mid,
            to: [bar.mid[0], y],
        }];
        if bar.hi - bar.lo > EPS {
            v.push(Connector {
                kind: Kind::Sibship,
                couple: bar.couple,
                child: None,
                from: [bar.lo, y],
                to: [bar.hi, y],
            });
        }
        for &k in &bar.kids {
            v.push(Connector {
                kind: Kind::Drop,
                couple: bar.couple,
                child: Some(k),
                from: [positions[k][0], y],
                to: positions[k],
            });
        }
        v
    };
    let mut start = 0;
    while start < bars.len() {
        let mut end = start + 1;
        let mut reach = bars[start].hi;
        while end < bars.len() && bars[end].gap == bars[start].gap && bars[end].lo <= reach + EPS {
            reach = reach.max(bars[end].hi);
            end += 1;
        }
        let cluster = &bars[start..end];
        // Small clusters: every order of distinct levels, the one crossing
        // least. Big ones (crowds): greedy interval colouring, so that the
        // levels are as few as the deepest overlap.
        let (best, levels) = if cluster.len() <= MAX_PERMUTED {
            let n = cluster.len();
            let mut best: Vec<usize> = (0..n).collect();
            if n > 1 {
                let mut best_q = (usize::MAX, usize::MAX);
                let mut perm: Vec<usize> = (0..n).collect();
                permutations(&mut perm, 0, &mut |perm: &[usize]| {
                    let q = crossings_among(&draw(cluster, perm, n, &segments));
                    if q < best_q {
                        best_q = q;
                        best = perm.to_vec();
                    }
                });
            }
            (best, n)
        } else {
            let mut ends: Vec<f64> = Vec::new();
            let levels: Vec<usize> = cluster
                .iter()
                .map(|bar| match ends.iter().position(|&e| e < bar.lo - EPS) {
                    Some(k) => {
                        ends[k] = bar.hi;
                        k
                    }
                    None => {
                        ends.push(bar.hi);
                        ends.len() - 1
                    }
                })
                .collect();
            (levels, ends.len())
        };
        out.extend(draw(cluster, &best, levels, &segments));
        start = end;
    }
    out
}

/// Clusters of overlapping bars up to this size try every order of levels.
const MAX_PERMUTED: usize = 6;

/// The segments of a cluster's bars, bar `i` at level `level[i]` of
/// `levels` evenly spaced in the band of its gap.
fn draw(
    cluster: &[Bar],
    level: &[usize],
    levels: usize,
    segments: &dyn Fn(&Bar, f64) -> Vec<Connector>,
) -> Vec<Connector> {
    cluster
        .iter()
        .zip(level)
        .flat_map(|(bar, &k)| {
            let y = f64::from(bar.gap)
                + CLEARANCE
                + (1.0 - 2.0 * CLEARANCE) * (k as f64 + 1.0) / (levels as f64 + 1.0);
            segments(bar, y)
        })
        .collect()
}

/// Calls `f` with every permutation of `v[k..]` (Heap-free recursion, in a
/// fixed order so results are deterministic).
fn permutations(v: &mut [usize], k: usize, f: &mut dyn FnMut(&[usize])) {
    if k == v.len() {
        f(v);
        return;
    }
    for i in k..v.len() {
        v.swap(k, i);
        permutations(v, k + 1, f);
        v.swap(k, i);
    }
}

/// One connector as the manifest's `"connectors"` list it: people by id,
/// so that every renderer (kindred_tree.py, the chart, the viewer) draws
/// the same segments.
#[derive(Serialize)]
pub struct ConnectorEntry<'a> {
    kind: Kind,
    father: &'a str,
    mother: &'a str,
    from: [f64; 2],
    to: [f64; 2],
    #[serde(skip_serializing_if = "Option::is_none")]
    child: Option<&'a str>,
}

/// The connectors as the manifest lists them, one at a time (a million
/// people have millions of segments: they are streamed, not built).
pub fn connector_entries<'a>(
    pedigree: &'a Pedigree,
    connectors: &'a [Connector],
) -> impl Iterator<Item = ConnectorEntry<'a>> + 'a {
    let id = |p: usize| pedigree.persons[p].id.as_str();
    connectors.iter().map(move |s| {
        let c = &pedigree.couples[s.couple];
        ConnectorEntry {
            kind: s.kind,
            father: id(c.father),
            mother: id(c.mother),
            from: s.from,
            to: s.to,
            child: s.child.map(id),
        }
    })
}
