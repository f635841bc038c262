//! The family-tree layout: one row per generation, spouses side by side,
//! children under their parents, no two people on one spot.
//!
//! Each row is cut into units of people married to each other within the
//! row. A unit wants to sit centred under the parents of its members;
//! units are placed left to right in the order of those wishes, each pushed
//! right as far as needed to keep one slot per person and a gap between
//! units. Rows are laid out from the top, so every wish is known in time.

use crate::genetics::pedigree::Pedigree;

/// Horizontal gap between units, in person slots.
const UNIT_GAP: f64 = 0.5;

/// `[x, y]` of each person: x along the row (one unit per person), y the
/// generation row.
pub fn layout(pedigree: &Pedigree) -> Vec<[f64; 2]> {
    let n = pedigree.persons.len();
    let mut x = vec![0f64; n];
    let rows = pedigree
        .generation
        .iter()
        .copied()
        .max()
        .map_or(0, |g| g + 1);
    let mut spouses: Vec<Vec<usize>> = vec![Vec::new(); n];
    for c in &pedigree.couples {
        spouses[c.father].push(c.mother);
        spouses[c.mother].push(c.father);
    }
    let parent_midpoint =
        |x: &[f64], p: usize| pedigree.parents_of(p).map(|(f, m)| (x[f] + x[m]) / 2.0);

    let mut by_row: Vec<Vec<usize>> = vec![Vec::new(); rows as usize];
    for p in 0..n {
        by_row[pedigree.generation[p] as usize].push(p);
    }
    let mut row_units: Vec<Vec<Vec<usize>>> = Vec::new();
    for (row, members) in (0u32..).zip(&by_row) {
        // Units: connected components of marriages within the row.
        let mut unit_of = vec![usize::MAX; n];
        let mut units: Vec<Vec<usize>> = Vec::new();
        for &p in members {
            if unit_of[p] != usize::MAX {
                continue;
            }
            let id = units.len();
            let mut unit = Vec::new();
            let mut stack = vec![p];
            unit_of[p] = id;
            while let Some(q) = stack.pop() {
                unit.push(q);
                for &s in &spouses[q] {
                    if pedigree.generation[s] == row && unit_of[s] == usize::MAX {
                        unit_of[s] = id;
                        stack.push(s);
                    }
                }
            }
            units.push(order_unit(unit, &spouses, |p| parent_midpoint(&x, p)));
        }
        let wish = |unit: &[usize]| -> Option<f64> {
            let wishes: Vec<f64> = unit
                .iter()
                .filter_map(|&p| parent_midpoint(&x, p))
                .collect();
            (!wishes.is_empty()).then(|| wishes.iter().sum::<f64>() / wishes.len() as f64)
        };
        let mut placed: Vec<(f64, usize)> = units
            .iter()
            .enumerate()
            .map(|(i, u)| (wish(u).unwrap_or(f64::INFINITY), i))
            .collect();
        // Stable: equal wishes keep lineage order; units with no parents go last.
        placed.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let family = |unit: &[usize]| unit.iter().find_map(|&p| pedigree.parents[p]);
        let mut next_free = f64::NEG_INFINITY;
        let mut previous_family = None;
        for (w, u) in placed {
            let unit = &units[u];
            // Siblings stand shoulder to shoulder; families keep a gap.
            if previous_family.is_some() && family(unit) == previous_family && next_free.is_finite()
            {
                next_free -= UNIT_GAP;
            }
            previous_family = family(unit);
            let width = unit.len() as f64;
            let wanted = if w.is_finite() {
                w - (width - 1.0) / 2.0
            } else {
                next_free
            };
            let start = if next_free.is_finite() {
                wanted.max(next_free)
            } else if wanted.is_finite() {
                wanted
            } else {
                0.0
            };
            for (i, &p) in unit.iter().enumerate() {
                x[p] = start + i as f64;
            }
            next_free = start + width + UNIT_GAP;
        }
        row_units.push(units);
    }
    centre_parents(pedigree, &row_units, &mut x);
    // Start the tree at x = 0.
    let min = x.iter().copied().fold(f64::INFINITY, f64::min);
    let shift = if min.is_finite() { min } else { 0.0 };
    (0..n)
        .map(|p| [x[p] - shift, f64::from(pedigree.generation[p])])
        .collect()
}

/// Bottom-up pass: moves each unit of parents right, towards the middle of
/// its children, as far as the next unit of its row allows. Children pushed
/// right by a crowded row so get their parents back above them; only moving
/// right keeps every row's order and spacing.
fn centre_parents(pedigree: &Pedigree, row_units: &[Vec<Vec<usize>>], x: &mut [f64]) {
    let mut kids_of: Vec<Vec<usize>> = vec![Vec::new(); pedigree.persons.len()];
    for c in &pedigree.couples {
        kids_of[c.father].extend(&c.children);
        kids_of[c.mother].extend(&c.children);
    }
    for units in row_units.iter().rev().skip(1) {
        let mut order: Vec<&Vec<usize>> = units.iter().collect();
        order.sort_by(|a, b| x[a[0]].total_cmp(&x[b[0]]));
        let mut limit = f64::INFINITY;
        for unit in order.into_iter().rev() {
            let mut kids: Vec<usize> = unit
                .iter()
                .flat_map(|&p| kids_of[p].iter().copied())
                .collect();
            kids.sort_unstable();
            kids.dedup();
            let children: Vec<f64> = kids.iter().map(|&ch| x[ch]).collect();
            let first = x[unit[0]];
            let last = first + (unit.len() as f64 - 1.0);
            if !children.is_empty() {
                let wanted =
                    children.iter().sum::<f64>() / children.len() as f64 - (last - first) / 2.0;
                let room = limit - UNIT_GAP - 1.0 - last;
                let shift = (wanted - first).min(room).max(0.0);
                for &p in unit {
                    x[p] += shift;
                }
            }
            limit = x[unit[0]];
        }
    }
}

/// Orders a unit so that spouses stand side by side: people with parents by
/// where their parents stand, each followed by spouses who have none.
fn order_unit(
    mut unit: Vec<usize>,
    spouses: &[Vec<usize>],
    midpoint: impl Fn(usize) -> Option<f64>,
) -> Vec<usize> {
    unit.sort_unstable();
    let (mut with, without): (Vec<usize>, Vec<usize>) =
        unit.iter().partition(|&&p| midpoint(p).is_some());
    with.sort_by(|&a, &b| {
        midpoint(a)
            .unwrap_or(0.0)
            .total_cmp(&midpoint(b).unwrap_or(0.0))
            .then(a.cmp(&b))
    });
    let mut ordered = Vec::with_capacity(unit.len());
    let mut remaining = without;
    if with.is_empty() {
        // A row of founders: start from the first, then walk marriages.
        if let Some(first) = remaining.first().copied() {
            with.push(first);
            remaining.retain(|&p| p != first);
        }
    }
    for p in with {
        if !ordered.contains(&p) {
            ordered.push(p);
        }
        let mut k = 0;
        while k < remaining.len() {
            let q = remaining[k];
            if spouses[p].contains(&q) || ordered.iter().any(|&o| spouses[o].contains(&q)) {
                ordered.push(q);
                remaining.remove(k);
                k = 0;
            } else {
                k += 1;
            }
        }
    }
    ordered.extend(remaining);
    ordered
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::genetics::pedigree::{Couple, Person, PersonKind};
    use crate::genetics::{Genotype, Sex};

    fn founder(id: &str, sex: Sex) -> Person {
        Person {
            id: id.into(),
            kind: PersonKind::Founder {
                sex,
                genotype: Genotype::founder(&[0], &[0], 1),
            },
        }
    }
    fn child(id: &str) -> Person {
        Person {
            id: id.into(),
            kind: PersonKind::Child { sex: None },
        }
    }

    #[test]
    fn rows_spouses_and_children() {
        // a+b -> c, d ; e+f -> g ; c+g -> h ; outsider o marries d -> i
        let persons = vec![
            founder("a", Sex::Male),
            founder("b", Sex::Female),
            founder("e", Sex::Male),
            founder("f", Sex::Female),
            founder("o", Sex::Female),
            child("c"),
            child("d"),
            child("g"),
            child("h"),
            child("i"),
        ];
        let couples = vec![
            Couple {
                father: 0,
                mother: 1,
                children: vec![5, 6],
            },
            Couple {
                father: 2,
                mother: 3,
                children: vec![7],
            },
            Couple {
                father: 5,
                mother: 7,
                children: vec![8],
            },
            Couple {
                father: 6,
                mother: 4,
                children: vec![9],
            },
        ];
        let pedigree = Pedigree::new(persons, couples).expect("valid");
        let xy = layout(&pedigree);
        assert_eq!(pedigree.generation, vec![0, 0, 0, 0, 1, 1, 1, 1, 2, 2]);
        for (p, [_, y]) in xy.iter().enumerate() {
            assert_eq!(*y, f64::from(pedigree.generation[p]));
        }
        // No overlaps within a row.
        for a in 0..xy.len() {
            for b in a + 1..xy.len() {
                if xy[a][1] == xy[b][1] {
                    assert!(
                        (xy[a][0] - xy[b][0]).abs() >= 1.0,
                        "{a} and {b} overlap: {xy:?}"
                    );
                }
            }
        }
        // Spouses adjacent.
        for c in &pedigree.couples {
            if xy[c.father][1] == xy[c.mother][1] {
                assert_eq!((xy[c.father][0] - xy[c.mother][0]).abs(), 1.0, "{xy:?}");
            }
        }
        // The outsider sits in its spouse's row.
        assert_eq!(xy[4][1], 1.0);
    }
}
