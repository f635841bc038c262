//! Normals: unit length, welded across UV seams.

use super::*;

/// Groups of vertices that coincide (bit for bit) in every founder.
fn coincident_groups(founders: &[&[Vec3]]) -> Vec<Vec<usize>> {
    let mut by_key: HashMap<[u32; 3], Vec<usize>> = HashMap::new();
    for (v, p) in founders[0].iter().enumerate() {
        by_key
            .entry(p.to_array().map(f32::to_bits))
            .or_default()
            .push(v);
    }
    let mut groups: Vec<Vec<usize>> = by_key
        .into_values()
        .filter(|g| g.len() > 1)
        .filter(|g| founders.iter().all(|f| g.iter().all(|&v| f[v] == f[g[0]])))
        .collect();
    groups.sort();
    groups
}

fn check_normals(l: &Lineage, m: &Model, require_welded: bool) -> (usize, f32) {
    let founders: Vec<&[Vec3]> = (0..l.pedigree.persons.len())
        .filter(|&p| l.pedigree.is_founder(p))
        .map(|p| m.founder(p).0)
        .collect();
    let groups = coincident_groups(&founders);
    assert!(
        groups.len() > 50,
        "the MakeHuman mesh should have UV-seam splits, found {}",
        groups.len()
    );
    let family = l.breed();
    let (mut pos, mut nor) = (Vec::new(), Vec::new());
    let mut worst_seam = 0f32;
    for p in 0..l.pedigree.persons.len() {
        if l.pedigree.is_founder(p) {
            continue;
        }
        let id = &l.pedigree.persons[p].id;
        let phenotype = kindred::describe::express(l, &family.genotypes[p]);
        m.express(
            phenotype.sex,
            &phenotype.shapes,
            &l.alleles,
            &mut pos,
            &mut nor,
        );
        assert_eq!(nor.len(), pos.len());
        for (v, n) in nor.iter().enumerate() {
            assert!(
                (n.length() - 1.0).abs() < 1e-5,
                "{id}: normal {v} {n:?} has length {}",
                n.length()
            );
        }
        for g in &groups {
            for &v in &g[1..] {
                let diff = (nor[v] - nor[g[0]]).length();
                worst_seam = worst_seam.max(diff);
                if require_welded {
                    assert!(
                        diff <= 1e-6,
                        "{id}: vertices {} and {v} coincide but their normals differ by {diff:e} ({:?} vs {:?}): a visible seam",
                        g[0],
                        nor[g[0]],
                        nor[v]
                    );
                }
            }
        }
    }
    (groups.len(), worst_seam)
}

#[test]
fn recomputed_normals_are_unit_and_welded_across_uv_seams() {
    // The default.
    let l = lineage("examples/case2.toml");
    let m = real_model(&l);
    let (groups, worst) = check_normals(&l, &m, true);
    eprintln!("recompute: {groups} seam groups, worst normal difference {worst:e}");
}

#[test]
fn blended_normals_are_unit_length() {
    let text = read("examples/case2.toml");
    let replaced = text.replacen(
        "expression = \"region\"\n",
        "expression = \"region\"\nnormals = \"blend\"\n",
        1,
    );
    assert_ne!(replaced, text);
    let l = lineage_str("examples/case2.toml", &replaced);
    let m = real_model(&l);
    let (groups, worst) = check_normals(&l, &m, false);
    eprintln!("blend: {groups} seam groups, worst normal difference across a seam {worst:e}");
}
