//! Tests of the family-tree layout: structure on small pedigrees and the
//! measured quality (overlaps, crossings) on the examples and on a lineage
//! whose children marry across families.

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
fn couple(father: usize, mother: usize, children: &[usize]) -> Couple {
    Couple {
        father,
        mother,
        children: children.to_vec(),
    }
}

fn example(name: &str) -> Pedigree {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples")
        .join(name);
    crate::config::load(&path).expect("example loads").pedigree
}

/// Structural rules every layout keeps, whatever its quality.
fn check_rules(pedigree: &Pedigree, drawing: &Layout) {
    let xy = &drawing.positions;
    for (p, [_, y]) in xy.iter().enumerate() {
        assert_eq!(*y, f64::from(pedigree.generation[p]));
    }
    for (ci, c) in pedigree.couples.iter().enumerate() {
        if xy[c.father][1] == xy[c.mother][1] {
            assert!(
                ((xy[c.father][0] - xy[c.mother][0]).abs() - 1.0).abs() < 1e-9,
                "spouses {} and {} not side by side: {xy:?}",
                c.father,
                c.mother
            );
        }
        // Every child hangs from its own parents' bar, which hangs from
        // their marriage line's midpoint.
        let mid = [
            (xy[c.father][0] + xy[c.mother][0]) / 2.0,
            (xy[c.father][1] + xy[c.mother][1]) / 2.0,
        ];
        let own: Vec<&Connector> = drawing
            .connectors
            .iter()
            .filter(|s| s.couple == ci)
            .collect();
        let descent = own
            .iter()
            .find(|s| s.kind == Kind::Descent)
            .expect("a descent line");
        assert_eq!(descent.from, mid);
        for &ch in &c.children {
            let drop = own
                .iter()
                .find(|s| s.child == Some(ch))
                .expect("a drop line");
            assert_eq!(drop.to, xy[ch]);
            assert_eq!(drop.from[0], xy[ch][0]);
            let bar_y = drop.from[1];
            assert_eq!(descent.to[1], bar_y, "child {ch} off its parents' bar");
            let bar = own.iter().find(|s| s.kind == Kind::Sibship);
            if let Some(bar) = bar {
                assert!(bar.from[0] <= xy[ch][0] + 1e-9 && xy[ch][0] <= bar.to[0] + 1e-9);
            } else {
                assert_eq!(descent.to[0], xy[ch][0]);
            }
            assert!(bar_y > xy[ch][1] - 1.0 + CLEARANCE - 1e-9 && bar_y < xy[ch][1] - CLEARANCE);
        }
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
        couple(0, 1, &[5, 6]),
        couple(2, 3, &[7]),
        couple(5, 7, &[8]),
        couple(6, 4, &[9]),
    ];
    let pedigree = Pedigree::new(persons, couples).expect("valid");
    let drawing = lay_out(&pedigree);
    assert_eq!(pedigree.generation, vec![0, 0, 0, 0, 1, 1, 1, 1, 2, 2]);
    check_rules(&pedigree, &drawing);
    // The outsider sits in its spouse's row.
    assert_eq!(drawing.positions[4][1], 1.0);
    let q = measure(&pedigree, &drawing.positions, &drawing.connectors);
    assert_eq!(q, Quality::default(), "{drawing:?}");
}

/// Three families whose children marry across (A with C, C with E), with
/// outsiders, and whose grandchildren marry across again (two sibships
/// with two marriages between them cannot be drawn flat: not here).
fn cross_family() -> Pedigree {
    let mut persons = vec![
        founder("a", Sex::Male),    // 0
        founder("b", Sex::Female),  // 1
        founder("c", Sex::Male),    // 2
        founder("d", Sex::Female),  // 3
        founder("e", Sex::Male),    // 4
        founder("f", Sex::Female),  // 5
        founder("o1", Sex::Female), // 6, outsider
        founder("o2", Sex::Male),   // 7, outsider
    ];
    // G1: a+b -> a1 (m), a2 (m); c+d -> c1 (f), c2 (m); e+f -> e1 (f)
    for id in ["a1", "a2", "c1", "c2", "e1"] {
        persons.push(child(id)); // 8..=12
    }
    // G2: a2+c1 -> g1 (m), g2 (f); c2+e1 -> h1 (m), h2 (f); a1+o1 -> k1 (f)
    for id in ["g1", "g2", "h1", "h2", "k1"] {
        persons.push(child(id)); // 13..=17
    }
    // G3: g1+k1 -> x1, x2; h1+g2 -> y1, y2, y3; o2+h2 -> z1
    for id in ["x1", "x2", "y1", "y2", "y3", "z1"] {
        persons.push(child(id)); // 18..=23
    }
    let couples = vec![
        couple(0, 1, &[8, 9]),
        couple(2, 3, &[10, 11]),
        couple(4, 5, &[12]),
        couple(9, 10, &[13, 14]),
        couple(11, 12, &[15, 16]),
        couple(8, 6, &[17]),
        couple(13, 17, &[18, 19]),
        couple(15, 14, &[20, 21, 22]),
        couple(7, 16, &[23]),
    ];
    Pedigree::new(persons, couples).expect("valid")
}

#[test]
fn examples_and_cross_family_marriages_read_right() {
    for (name, pedigree) in [
        ("case1", example("case1.toml")),
        ("case2", example("case2.toml")),
        ("cross-family", cross_family()),
    ] {
        let drawing = lay_out(&pedigree);
        check_rules(&pedigree, &drawing);
        let q = measure(&pedigree, &drawing.positions, &drawing.connectors);
        eprintln!("{name}: {q:?}");
        assert_eq!(q.overlaps, 0, "{name}: {q:?} {drawing:?}");
        assert_eq!(q.crossings, 0, "{name}: {q:?} {drawing:?}");
    }
}

#[test]
fn measure_finds_what_it_counts() {
    let pedigree = cross_family();
    let drawing = lay_out(&pedigree);
    // Everyone in one spot of their row: people overlap.
    let stacked: Vec<[f64; 2]> = drawing.positions.iter().map(|&[_, y]| [0.0, y]).collect();
    let q = measure(&pedigree, &stacked, &connectors(&pedigree, &stacked));
    assert!(q.overlaps > 0, "{q:?}");
    // The layout before the connectors were shared (case2, kindred 0.1's
    // positions), with every bar of a gap at one height as kindred_tree.py
    // drew them: merging bars and drops through other families' bars.
    let case2 = example("case2.toml");
    let old: Vec<(&str, f64, f64)> = vec![
        ("bruno", 0.5, 0.0),
        ("lena", 1.5, 0.0),
        ("otto", 3.25, 0.0),
        ("greta", 4.25, 0.0),
        ("wade", 1.0, 1.0),
        ("rosa", 4.5, 2.0),
        ("max", 2.0, 1.0),
        ("ida", 0.0, 1.0),
        ("finn", 4.5, 1.0),
        ("ella", 3.0, 1.0),
        ("tom", 3.5, 2.0),
        ("liv", 9.0, 2.0),
        ("ben", 10.0, 2.0),
        ("ava", 0.5, 3.0),
        ("eli", 1.5, 3.0),
        ("ivy", 2.5, 3.0),
        ("jon", 3.5, 3.0),
        ("kim", 4.5, 3.0),
        ("lou", 5.5, 3.0),
        ("noa", 6.5, 3.0),
        ("pia", 7.5, 3.0),
        ("sam", 9.0, 3.0),
        ("zoe", 10.0, 3.0),
    ];
    let mut pos = vec![[0.0; 2]; case2.persons.len()];
    for (id, x, y) in old {
        pos[case2.find(id).expect("case2 id")] = [x, y];
    }
    let mut flat = connectors(&case2, &pos);
    for s in &mut flat {
        let y = |v: f64| v.floor() + 0.5;
        match s.kind {
            Kind::Descent => s.to[1] = y(s.to[1]),
            Kind::Sibship => {
                s.from[1] = y(s.from[1]);
                s.to[1] = y(s.to[1]);
            }
            Kind::Drop => s.from[1] = y(s.from[1]),
            Kind::Marriage => {}
        }
    }
    let q = measure(&case2, &pos, &flat);
    assert_eq!(
        q,
        Quality {
            overlaps: 1,
            crossings: 3
        }
    );
    let mut swapped = drawing.positions.clone();
    let (a, b) = (19, 20); // x2 (of g1+k1) and y1 (of h1+g2) trade places
    let (xa, xb) = (swapped[a][0], swapped[b][0]);
    swapped[a][0] = xb;
    swapped[b][0] = xa;
    let q = measure(&pedigree, &swapped, &connectors(&pedigree, &swapped));
    assert!(q.crossings > 0, "{q:?}");
}

#[test]
fn isotonic_keeps_gaps_and_wishes() {
    let wish = [(0, 0.0, 1.0), (1, 0.0, 1.0), (2, 5.0, 1.0)];
    let gaps = [Gap::AtLeast(1.0), Gap::AtLeast(1.0), Gap::AtLeast(1.5)];
    assert_eq!(isotonic(&wish, &gaps), vec![-0.5, 0.5, 5.0]);
    // Tied: exactly one slot apart, however far the wishes.
    let wish = [(0, 0.0, 1.0), (1, 4.0, 1.0)];
    assert_eq!(
        isotonic(&wish, &[Gap::AtLeast(1.0), Gap::Tied]),
        vec![1.5, 2.5]
    );
}

#[test]
fn a_founder_without_family_stays_in_place() {
    // A single founder beside a couple: the lone one has no wish at all,
    // and the sweeps must not move it anywhere (they once scaled it away).
    let persons = vec![
        founder("a", Sex::Male),
        founder("b", Sex::Female),
        founder("lone", Sex::Male),
        child("c"),
    ];
    let pedigree = Pedigree::new(persons, vec![couple(0, 1, &[3])]).expect("valid");
    let drawing = lay_out(&pedigree);
    check_rules(&pedigree, &drawing);
    let width = drawing.positions.iter().map(|p| p[0]).fold(0.0, f64::max);
    assert!(width < 5.0, "{:?}", drawing.positions);
}
