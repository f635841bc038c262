//! How well a drawing reads: overlaps and crossings of connectors, people
//! too close, lines through people. What the layout minimises and the
//! tests bound.

use super::{Connector, EPS, Kind};
use crate::genetics::pedigree::Pedigree;

/// How well a drawing reads: what [`super::lay_out`] minimises and tests bound.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord)]
pub struct Quality {
    /// Connectors of different couples sharing a stretch of line, a
    /// connector running through a person who is not one of its ends, and
    /// two people closer than one slot in a row.
    pub overlaps: usize,
    /// Connectors of different couples meeting at a point that is not a
    /// common end (a crossing or a T).
    pub crossings: usize,
}

/// (overlaps, crossings) among connectors only.
pub(super) fn crossings_among(connectors: &[Connector]) -> (usize, usize) {
    let q = pairs(connectors);
    (q.overlaps, q.crossings)
}

/// Measures a drawing: overlaps and crossings (see [`Quality`]).
pub fn measure(pedigree: &Pedigree, positions: &[[f64; 2]], connectors: &[Connector]) -> Quality {
    let mut q = pairs(connectors);
    // People too close in a row.
    let mut by_row: Vec<(f64, f64)> = positions.iter().map(|&[x, y]| (y, x)).collect();
    by_row.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    for w in by_row.windows(2) {
        if (w[0].0 - w[1].0).abs() < EPS && w[1].1 - w[0].1 < 1.0 - EPS {
            q.overlaps += 1;
        }
    }
    // A connector through a person who is not one of its ends.
    for s in connectors {
        for (p, &at) in positions.iter().enumerate() {
            let own = match s.kind {
                Kind::Drop => s.child == Some(p),
                _ => {
                    let c = &pedigree.couples[s.couple];
                    c.father == p || c.mother == p
                }
            };
            if !own && on_segment(at, s.from, s.to) && !near(at, s.from) && !near(at, s.to) {
                q.overlaps += 1;
            }
        }
    }
    q
}

fn pairs(connectors: &[Connector]) -> Quality {
    let mut q = Quality::default();
    let mut order: Vec<usize> = (0..connectors.len()).collect();
    let min_x = |s: &Connector| s.from[0].min(s.to[0]);
    let max_x = |s: &Connector| s.from[0].max(s.to[0]);
    order.sort_by(|&a, &b| min_x(&connectors[a]).total_cmp(&min_x(&connectors[b])));
    for (i, &a) in order.iter().enumerate() {
        let sa = &connectors[a];
        for &b in &order[i + 1..] {
            let sb = &connectors[b];
            if min_x(sb) > max_x(sa) + EPS {
                break;
            }
            if sa.couple == sb.couple {
                continue;
            }
            match meet(sa, sb) {
                Meet::Apart | Meet::Ends => {}
                Meet::Overlap => q.overlaps += 1,
                Meet::Cross => q.crossings += 1,
            }
        }
    }
    q
}

enum Meet {
    Apart,
    /// At a common end only (a child's drop and its own marriage line).
    Ends,
    Overlap,
    Cross,
}

fn near(a: [f64; 2], b: [f64; 2]) -> bool {
    (a[0] - b[0]).abs() < EPS && (a[1] - b[1]).abs() < EPS
}

fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

fn on_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> bool {
    cross(a, b, p).abs() < EPS
        && p[0] >= a[0].min(b[0]) - EPS
        && p[0] <= a[0].max(b[0]) + EPS
        && p[1] >= a[1].min(b[1]) - EPS
        && p[1] <= a[1].max(b[1]) + EPS
}

fn meet(s: &Connector, t: &Connector) -> Meet {
    let (a, b, c, d) = (s.from, s.to, t.from, t.to);
    let d1 = cross(c, d, a);
    let d2 = cross(c, d, b);
    let d3 = cross(a, b, c);
    let d4 = cross(a, b, d);
    if d1.abs() < EPS && d2.abs() < EPS {
        // Collinear: overlap when they share more than a point.
        let dir = [b[0] - a[0], b[1] - a[1]];
        let len2 = dir[0] * dir[0] + dir[1] * dir[1];
        let proj = |p: [f64; 2]| ((p[0] - a[0]) * dir[0] + (p[1] - a[1]) * dir[1]) / len2.max(EPS);
        let (t0, t1) = {
            let (u, v) = (proj(c), proj(d));
            (u.min(v), u.max(v))
        };
        let shared = (t1.min(1.0) - t0.max(0.0)) * len2.sqrt();
        return if shared > EPS {
            Meet::Overlap
        } else if shared > -EPS {
            Meet::Ends
        } else {
            Meet::Apart
        };
    }
    let touching = on_segment(c, a, b) || on_segment(d, a, b);
    let touched = on_segment(a, c, d) || on_segment(b, c, d);
    let proper = (d1 > EPS && d2 < -EPS || d1 < -EPS && d2 > EPS)
        && (d3 > EPS && d4 < -EPS || d3 < -EPS && d4 > EPS);
    if proper {
        return Meet::Cross;
    }
    if touching || touched {
        let shared_end = [a, b].iter().any(|&e| near(e, c) || near(e, d));
        return if shared_end { Meet::Ends } else { Meet::Cross };
    }
    Meet::Apart
}
