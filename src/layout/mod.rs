//! The family-tree layout, shared by the Blender tree, the pedigree chart
//! and the web viewer: where each person stands and the connectors that
//! join them, in layout units (one person slot along a row, one row per
//! generation, y growing downwards).
//!
//! After the pedigree drawings of R's kinship2 and Madeline 2:
//! 1. **Order** each row: children of one couple stand together (a
//!    sibship), sibships in the order of their parents above; a sibling who
//!    marries into a family to its left stands at the left end of its
//!    sibship (to the right, right end), and a spouse from outside the
//!    lineage stands on the outer side of its partner. Marriage components
//!    without parents (founders) are walked as chains.
//! 2. **Place** each row, given the order, by weighted isotonic regression
//!    (pool-adjacent-violators): each person wants to stand in its slot
//!    under its parents' midpoint and its couples want to be centred over
//!    their children, keeping one slot between people and a gap between
//!    sibships. Sweeps alternate down and up the rows (Gauss-Seidel on one
//!    quadratic objective), so both wishes are balanced.
//! 3. **Improve**: for lineages of up to [`SEARCH_LIMIT`] people, swapping
//!    neighbouring sibships is kept when it lowers the measured overlaps,
//!    then crossings ([`measure`]).
//! 4. **Connect** ([`connectors`]): a marriage line between spouses, a
//!    descent line from its midpoint down to the sibship bar, the bar over
//!    the children, and one drop per child. Bars of families whose spans
//!    overlap in one gap get their own heights, in the order that crosses
//!    least, so each child's line leads back to its own parents.
//!
//! Connector ends are person centres; each renderer trims the ends inside
//! its own symbol (a chart's square or circle, a mesh's bounding box).
//! Renderers keep their symbols within [`CLEARANCE`] rows of a row's line:
//! bars lie in the band between.

use serde::Serialize;

use crate::genetics::pedigree::Pedigree;

/// Extra horizontal gap between sibships, in person slots.
const UNIT_GAP: f64 = 0.5;
/// Lineages up to this many people get the sibship-swapping search.
pub const SEARCH_LIMIT: usize = 400;
/// Half the height, in rows, that a symbol may take around its row's line;
/// sibship bars are drawn between `row + CLEARANCE` and `row + 1 - CLEARANCE`.
pub const CLEARANCE: f64 = 0.36;
/// Gauss-Seidel sweeps (one down and one up each) of the placement.
const SWEEPS: usize = 12;
/// Tolerance of geometric tests, in layout units.
const EPS: f64 = 1e-7;

/// What a connector segment is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    /// Between the two spouses.
    Marriage,
    /// From the marriage line's midpoint down to the sibship bar.
    Descent,
    /// The horizontal bar over a couple's children.
    Sibship,
    /// From the bar down to one child.
    Drop,
}

/// One straight connector segment.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Connector {
    /// What it joins.
    pub kind: Kind,
    /// Index of the couple in [`Pedigree::couples`].
    pub couple: usize,
    /// The child, for [`Kind::Drop`].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub child: Option<usize>,
    /// Start `[x, y]`, layout units.
    pub from: [f64; 2],
    /// End `[x, y]`, layout units.
    pub to: [f64; 2],
}

/// The whole drawing: one position per person and the connectors.
#[derive(Clone, Debug)]
pub struct Layout {
    /// `[x, y]` of each person: x along the row, y the generation row.
    pub positions: Vec<[f64; 2]>,
    /// Marriage, descent, sibship and drop segments of every couple.
    pub connectors: Vec<Connector>,
}

/// `[x, y]` of each person (see [`lay_out`] for connectors too).
pub fn layout(pedigree: &Pedigree) -> Vec<[f64; 2]> {
    lay_out(pedigree).positions
}

/// Lays out the pedigree: positions and connectors.
pub fn lay_out(pedigree: &Pedigree) -> Layout {
    let tree = Tree::new(pedigree);
    let first = tree.order(None);
    let mut x = tree.place(&first);
    // Reorder once by where the placement put everyone, then place again.
    let rows = tree.order(Some(&x));
    x = tree.place(&rows);
    if pedigree.persons.len() <= SEARCH_LIMIT {
        x = tree.search(rows, x);
    }
    let min = x.iter().copied().fold(f64::INFINITY, f64::min);
    let shift = if min.is_finite() { min } else { 0.0 };
    let positions: Vec<[f64; 2]> = (0..x.len())
        .map(|p| [x[p] - shift, f64::from(pedigree.generation[p])])
        .collect();
    let connectors = connectors(pedigree, &positions);
    Layout {
        positions,
        connectors,
    }
}

/// The pedigree as rows of blocks, with what ordering and placement need.
struct Tree<'a> {
    pedigree: &'a Pedigree,
    spouses: Vec<Vec<usize>>,
    /// Couples each person is a parent in.
    couples_of: Vec<Vec<usize>>,
    /// People by row.
    by_row: Vec<Vec<usize>>,
}

/// One row: blocks (sibships with their spouses from outside, or marriage
/// chains without parents), left to right.
type Row = Vec<Vec<usize>>;

impl<'a> Tree<'a> {
    fn new(pedigree: &'a Pedigree) -> Self {
        let n = pedigree.persons.len();
        let mut spouses: Vec<Vec<usize>> = vec![Vec::new(); n];
        let mut couples_of: Vec<Vec<usize>> = vec![Vec::new(); n];
        for (ci, c) in pedigree.couples.iter().enumerate() {
            spouses[c.father].push(c.mother);
            spouses[c.mother].push(c.father);
            couples_of[c.father].push(ci);
            couples_of[c.mother].push(ci);
        }
        let rows = pedigree.generation.iter().max().map_or(0, |g| g + 1) as usize;
        let mut by_row = vec![Vec::new(); rows];
        for p in 0..n {
            by_row[pedigree.generation[p] as usize].push(p);
        }
        Tree {
            pedigree,
            spouses,
            couples_of,
            by_row,
        }
    }

    fn row_of(&self, p: usize) -> u32 {
        self.pedigree.generation[p]
    }

    fn midpoint(&self, x: &[f64], couple: usize) -> f64 {
        let c = &self.pedigree.couples[couple];
        (x[c.father] + x[c.mother]) / 2.0
    }

    /// Rows of blocks in order; `x` (a previous placement) gives the keys,
    /// else the rows are ordered top-down from the lineage's order.
    fn order(&self, x: Option<&[f64]>) -> Vec<Row> {
        let n = self.pedigree.persons.len();
        let mut at = match x {
            Some(x) => x.to_vec(),
            None => vec![0.0; n],
        };
        let mut rows = Vec::with_capacity(self.by_row.len());
        for members in &self.by_row {
            let row = self.order_row(members, &at, x.is_some());
            if x.is_none() {
                // Provisional positions, so the next row can follow this one.
                let mut next = 0.0;
                for block in &row {
                    for &p in block {
                        at[p] = next;
                        next += 1.0;
                    }
                    next += UNIT_GAP;
                }
            }
            rows.push(row);
        }
        rows
    }

    fn order_row(&self, members: &[usize], x: &[f64], placed: bool) -> Row {
        let pedigree = self.pedigree;
        let in_row = |p: usize, q: usize| self.row_of(p) == self.row_of(q);
        // Sibships by parent couple, in index order.
        let mut sibships: Vec<(usize, Vec<usize>)> = Vec::new();
        let mut sibship_at = std::collections::HashMap::new();
        let mut loose: Vec<usize> = Vec::new();
        for &p in members {
            match pedigree.parents[p] {
                Some(c) => {
                    let k = *sibship_at.entry(c).or_insert_with(|| {
                        sibships.push((c, Vec::new()));
                        sibships.len() - 1
                    });
                    sibships[k].1.push(p);
                }
                None => loose.push(p),
            }
        }
        // A person without parents joins the sibship of its first spouse
        // (by index) who has parents in this row.
        let mut attached: Vec<(usize, usize)> = Vec::new(); // (outsider, partner)
        let mut free: Vec<usize> = Vec::new();
        for &p in &loose {
            let mut partners: Vec<usize> = self.spouses[p]
                .iter()
                .copied()
                .filter(|&q| in_row(p, q) && pedigree.parents[q].is_some())
                .collect();
            partners.sort_unstable();
            match partners.first() {
                Some(&q) => attached.push((p, q)),
                None => free.push(p),
            }
        }
        let mut outsiders: std::collections::HashMap<usize, Vec<usize>> =
            std::collections::HashMap::new();
        for &(o, q) in &attached {
            outsiders.entry(q).or_default().push(o);
        }
        let sibship_key = |c: usize| self.midpoint(x, c);
        let block_of_parent = |q: usize| pedigree.parents[q];
        let mut blocks: Vec<(f64, usize, Vec<usize>)> = Vec::new();
        for (c, sibs) in &sibships {
            let key = sibship_key(*c);
            // Pull: which side the sibling's in-row spouses' families stand.
            let pull = |s: usize| -> f64 {
                self.spouses[s]
                    .iter()
                    .filter(|&&q| in_row(s, q))
                    .filter_map(|&q| block_of_parent(q))
                    .filter(|&cq| cq != *c)
                    .map(|cq| (sibship_key(cq) - key).signum())
                    .sum()
            };
            let mut order: Vec<(f64, usize)> = sibs.iter().map(|&s| (pull(s), s)).collect();
            order.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            let half = order.len() as f64 / 2.0;
            let mut block = Vec::new();
            for (i, &(pl, s)) in order.iter().enumerate() {
                let outs: &[usize] = outsiders.get(&s).map_or(&[], Vec::as_slice);
                let left = pl < 0.0 || (pl == 0.0 && (i as f64) + 0.5 < half);
                if left {
                    block.extend(outs);
                    block.push(s);
                } else {
                    block.push(s);
                    block.extend(outs);
                }
            }
            blocks.push((key, sibs[0], block));
        }
        // People without parents and without a partner who has some: chains
        // of marriages, keyed by their children (or by lineage order).
        let mut seen = vec![false; pedigree.persons.len()];
        for (i, &p) in free.iter().enumerate() {
            if seen[p] {
                continue;
            }
            let chain = self.chain(p, &free, &mut seen);
            let kids: Vec<f64> = chain
                .iter()
                .flat_map(|&q| self.children_of(q))
                .map(|ch| x[ch])
                .collect();
            let key = if placed && !kids.is_empty() {
                kids.iter().sum::<f64>() / kids.len() as f64
            } else if placed {
                x[chain[0]]
            } else {
                i as f64 + 1e6
            };
            blocks.push((key, chain[0], chain));
        }
        blocks.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        blocks.into_iter().map(|(_, _, b)| b).collect()
    }

    /// The marriage component of `start` among `pool`, walked as a chain
    /// from an end (someone with at most one spouse there).
    fn chain(&self, start: usize, pool: &[usize], seen: &mut [bool]) -> Vec<usize> {
        let mut component = vec![start];
        seen[start] = true;
        let mut k = 0;
        while k < component.len() {
            let q = component[k];
            for &s in &self.spouses[q] {
                if pool.contains(&s) && !seen[s] {
                    seen[s] = true;
                    component.push(s);
                }
            }
            k += 1;
        }
        component.sort_unstable();
        let degree = |p: usize| {
            self.spouses[p]
                .iter()
                .filter(|s| component.contains(s))
                .count()
        };
        let first = component
            .iter()
            .copied()
            .find(|&p| degree(p) <= 1)
            .unwrap_or(component[0]);
        let mut chain = vec![first];
        let mut stack = vec![first];
        while let Some(&top) = stack.last() {
            let next = self.spouses[top]
                .iter()
                .copied()
                .filter(|s| component.contains(s) && !chain.contains(s))
                .min();
            match next {
                Some(s) => {
                    chain.push(s);
                    stack.push(s);
                }
                None => {
                    stack.pop();
                }
            }
        }
        chain
    }

    fn children_of(&self, p: usize) -> impl Iterator<Item = usize> + '_ {
        self.couples_of[p]
            .iter()
            .flat_map(|&c| self.pedigree.couples[c].children.iter().copied())
    }

    /// x of everyone for rows in a given order.
    fn place(&self, rows: &[Row]) -> Vec<f64> {
        let n = self.pedigree.persons.len();
        let mut x = vec![0.0; n];
        for row in rows {
            let mut next = 0.0;
            for block in row {
                for &p in block {
                    x[p] = next;
                    next += 1.0;
                }
                next += UNIT_GAP;
            }
        }
        // Slot of each child within its sibship, centred on 0.
        let mut slot = vec![0.0; n];
        for row in rows {
            for block in row {
                let sibs: Vec<usize> = (0..block.len())
                    .filter(|&i| self.pedigree.parents[block[i]].is_some())
                    .collect();
                if sibs.is_empty() {
                    continue;
                }
                let centre = sibs.iter().sum::<usize>() as f64 / sibs.len() as f64;
                for (i, &p) in block.iter().enumerate() {
                    slot[p] = i as f64 - centre;
                }
            }
        }
        let order: Vec<usize> = (0..rows.len()).chain((0..rows.len()).rev()).collect();
        for _ in 0..SWEEPS {
            for &r in &order {
                self.place_row(&rows[r], &slot, &mut x);
            }
        }
        for row in rows {
            self.place_row(row, &slot, &mut x);
        }
        x
    }

    /// Places one row given everyone else: weighted isotonic regression of
    /// the wishes under the spacing constraints.
    fn place_row(&self, row: &Row, slot: &[f64], x: &mut [f64]) {
        let pedigree = self.pedigree;
        let mut wish = Vec::new();
        let mut gaps = Vec::new();
        let mut previous: Option<usize> = None;
        for (b, block) in row.iter().enumerate() {
            for (i, &p) in block.iter().enumerate() {
                let mut sum = 0.0;
                let mut weight = 0.0;
                // Under its parents.
                let family = pedigree.parents[p].or_else(|| {
                    block
                        .iter()
                        .find_map(|&q| pedigree.parents[q])
                        .filter(|_| self.spouses[p].iter().any(|s| block.contains(s)))
                });
                if let Some(c) = family {
                    sum += self.midpoint(x, c) + slot[p];
                    weight += 1.0;
                }
                // Over its children, beside its spouse.
                for c in self.couples_of[p].iter().map(|&c| &pedigree.couples[c]) {
                    if c.children.is_empty() {
                        continue;
                    }
                    let spouse = if c.father == p { c.mother } else { c.father };
                    let centre =
                        c.children.iter().map(|&k| x[k]).sum::<f64>() / c.children.len() as f64;
                    let side = if x[spouse] >= x[p] { -0.5 } else { 0.5 };
                    sum += centre + side;
                    weight += 1.0;
                }
                if weight == 0.0 {
                    // No family here: stay put, giving way to everyone.
                    weight = 1e-3;
                    sum = x[p] * weight;
                }
                wish.push((p, sum / weight, weight));
                // Spouses side by side stay one slot apart, whatever their
                // families; other sibships keep a gap.
                let married = previous.is_some_and(|q| self.spouses[p].contains(&q));
                gaps.push(if married {
                    Gap::Tied
                } else if i == 0 && b > 0 {
                    Gap::AtLeast(1.0 + UNIT_GAP)
                } else {
                    Gap::AtLeast(1.0)
                });
                previous = Some(p);
            }
        }
        let placed = isotonic(&wish, &gaps);
        for ((p, _, _), v) in wish.iter().zip(placed) {
            x[*p] = v;
        }
    }

    /// Swaps neighbouring blocks while that lowers the measured quality.
    fn search(&self, mut rows: Vec<Row>, mut x: Vec<f64>) -> Vec<f64> {
        let score = |x: &[f64]| {
            let positions: Vec<[f64; 2]> = (0..x.len())
                .map(|p| [x[p], f64::from(self.pedigree.generation[p])])
                .collect();
            measure(
                self.pedigree,
                &positions,
                &connectors(self.pedigree, &positions),
            )
        };
        let mut best = score(&x);
        for _ in 0..4 {
            let mut improved = false;
            for r in 0..rows.len() {
                for b in 0..rows[r].len().saturating_sub(1) {
                    if best == Quality::default() {
                        return x;
                    }
                    rows[r].swap(b, b + 1);
                    let trial = self.place(&rows);
                    let q = score(&trial);
                    if q < best {
                        best = q;
                        x = trial;
                        improved = true;
                    } else {
                        rows[r].swap(b, b + 1);
                    }
                }
            }
            if !improved {
                break;
            }
        }
        x
    }
}

/// The spacing between a person and the previous one in its row.
#[derive(Clone, Copy, Debug)]
enum Gap {
    /// At least this many slots.
    AtLeast(f64),
    /// Exactly one slot (spouses).
    Tied,
}

/// Weighted isotonic regression with minimum gaps: minimises
/// `sum w (x - wish)^2` subject to `x[i] - x[i-1] >= gap` (or `== 1` when
/// tied), by pool-adjacent-violators on `x - offset`.
fn isotonic(wish: &[(usize, f64, f64)], gaps: &[Gap]) -> Vec<f64> {
    let mut offset = Vec::with_capacity(wish.len());
    let mut acc = 0.0;
    for (i, g) in gaps.iter().enumerate() {
        if i > 0 {
            acc += match g {
                Gap::AtLeast(v) => *v,
                Gap::Tied => 1.0,
            };
        }
        offset.push(acc);
    }
    // Pools: (weighted sum, weight, count).
    let mut pools: Vec<(f64, f64, usize)> = Vec::new();
    for (i, &(_, v, w)) in wish.iter().enumerate() {
        pools.push((w * (v - offset[i]), w, 1));
        let mut tied = matches!(gaps[i], Gap::Tied);
        while pools.len() > 1 {
            let (s1, w1, _) = pools[pools.len() - 1];
            let (s0, w0, _) = pools[pools.len() - 2];
            if std::mem::take(&mut tied) || s0 / w0 > s1 / w1 {
                let (s, w, c) = pools.pop().unwrap_or((0.0, 0.0, 0));
                if let Some(last) = pools.last_mut() {
                    last.0 += s;
                    last.1 += w;
                    last.2 += c;
                }
            } else {
                break;
            }
        }
    }
    let mut out = Vec::with_capacity(wish.len());
    for (s, w, c) in pools {
        for _ in 0..c {
            out.push(s / w + offset[out.len()]);
        }
    }
    out
}

mod connect;
mod measure;

pub use connect::{ConnectorEntry, connector_entries, connectors};
pub use measure::{Quality, measure};

#[cfg(test)]
mod tests;
