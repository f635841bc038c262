//! The connectors of a laid-out pedigree: marriage lines, descent lines,
//! sibship bars at their own heights, and drops (see [`super`]).

use serde_json::{Value, json};

use super::measure::crossings_among;
use super::{CLEARANCE, Connector, EPS, Kind};
use crate::genetics::pedigree::Pedigree;

/// The connectors of a laid-out pedigree (see the module docs).
pub fn connectors(pedigree: &Pedigree, positions: &[[f64; 2]]) -> Vec<Connector> {
    let mut out = Vec::new();
    // Families with children, by the gap their bar lies in.
    struct Bar {
        couple: usize,
        gap: u32,
        mid: [f64; 2],
        lo: f64,
        hi: f64,
        kids: Vec<usize>,
    }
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
        let levels = cluster.len();
        let height = |level: usize, gap: u32| {
            f64::from(gap)
                + CLEARANCE
                + (1.0 - 2.0 * CLEARANCE) * (level as f64 + 1.0) / (levels as f64 + 1.0)
        };
        let draw = |perm: &[usize]| -> Vec<Connector> {
            cluster
                .iter()
                .zip(perm)
                .flat_map(|(bar, &level)| segments(bar, height(level, bar.gap)))
                .collect()
        };
        let mut best: Vec<usize> = (0..levels).collect();
        if levels > 1 {
            let mut best_q = (usize::MAX, usize::MAX);
            let mut perm: Vec<usize> = (0..levels).collect();
            let mut try_perm = |perm: &[usize]| {
                let q = crossings_among(&draw(perm));
                if q < best_q {
                    best_q = q;
                    best = perm.to_vec();
                }
            };
            if levels <= 6 {
                permutations(&mut perm, 0, &mut try_perm);
            } else {
                try_perm(&perm);
                let reversed: Vec<usize> = perm.iter().rev().copied().collect();
                try_perm(&reversed);
            }
        }
        out.extend(draw(&best));
        start = end;
    }
    out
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

/// The connectors as the manifest's `"connectors"`: people by id, so that
/// every renderer (kindred_tree.py, the chart, the viewer) draws the same
/// segments.
pub fn connectors_json(pedigree: &Pedigree, connectors: &[Connector]) -> Value {
    let id = |p: usize| pedigree.persons[p].id.as_str();
    connectors
        .iter()
        .map(|s| {
            let c = &pedigree.couples[s.couple];
            let mut v = json!({
                "kind": s.kind,
                "father": id(c.father),
                "mother": id(c.mother),
                "from": s.from,
                "to": s.to,
            });
            if let (Some(child), Some(map)) = (s.child, v.as_object_mut()) {
                map.insert("child".into(), json!(id(child)));
            }
            v
        })
        .collect()
}
