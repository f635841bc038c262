//! Case study 2's hidden wide chin, measured on the geometry.

use super::*;

/// The vertices of the `chin_width` zone: within the radius of one of its
/// landmarks, snapped on the mean of the two sex averages as kindred does.
fn chin_zone(l: &Lineage, m: &Model) -> Vec<usize> {
    let gene = l.genome.gene("chin_width").expect("chin_width gene");
    let region = l
        .mesh
        .regions
        .iter()
        .find(|r| r.gene == gene)
        .expect("chin region");
    let RegionSource::Landmarks(defs) = &region.source else {
        panic!("chin_width has no landmarks")
    };
    let reference: Vec<Vec3> = m
        .average(Sex::Female)
        .iter()
        .zip(m.average(Sex::Male))
        .map(|(a, b)| (*a + *b) * 0.5)
        .collect();
    let centres: Vec<(Vec3, f32)> = defs
        .iter()
        .map(|def| {
            let v = match def.at {
                LandmarkAt::Vertex(v) => v as usize,
                LandmarkAt::Position(p) => {
                    let p = Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32);
                    kindred::mesh::regions::nearest(&reference, p).expect("a vertex") as usize
                }
            };
            (reference[v], def.radius as f32)
        })
        .collect();
    (0..reference.len())
        .filter(|&v| centres.iter().any(|(c, r)| reference[v].distance(*c) < *r))
        .collect()
}

/// Largest distance between two meshes over some vertices.
fn max_distance(a: &[Vec3], b: &[Vec3], over: &[usize]) -> f32 {
    over.iter()
        .map(|&v| a[v].distance(b[v]))
        .fold(0f32, f32::max)
}

fn with_chin(
    l: &Lineage,
    shapes: &[(GeneIndex, ShapeExpression)],
    chin: GeneIndex,
    founder: &str,
) -> Vec<(GeneIndex, ShapeExpression)> {
    let a = l.alleles.find(chin, founder).expect("a chin allele");
    shapes
        .iter()
        .map(|&(g, e)| {
            if g == chin {
                (g, express_shape(&l.alleles, l.dominance[g], [a, a]))
            } else {
                (g, e)
            }
        })
        .collect()
}

fn case2_with_seed(text: &str, seed: u64) -> Lineage {
    assert!(
        text.contains("seed = 7\n"),
        "examples/case2.toml no longer has 'seed = 7'"
    );
    let replaced = text.replacen("seed = 7\n", &format!("seed = {seed}\n"), 1);
    lineage_str("examples/case2.toml", &replaced)
}

/// Wade's recessive wide chin, hidden in tom and rosa, shows in about a
/// quarter of their children. "Shows" is decided on the expressed mesh: the
/// child's chin zone coincides with the same child carrying wade's chin
/// (closer than half the distance between wade's chin and any other
/// founder's), never from the chin genotype, which is then checked to be
/// wade/wade exactly when the chin shows.
#[test]
fn the_hidden_wide_chin_returns_in_a_quarter_of_tom_and_rosas_children() {
    let text = read("examples/case2.toml");
    let base = case2_with_seed(&text, 7);
    let m = real_model(&base);
    let chin = base.genome.gene("chin_width").expect("chin gene");
    let zone = chin_zone(&base, &m);
    assert!(zone.len() > 100, "chin zone of {} vertices", zone.len());
    let founders = ["bruno", "lena", "otto", "greta", "wade", "rosa"];

    // How far wade's chin is from every other founder's, on each sex, with
    // the rest of a fixed genotype held equal.
    let (mut pos, mut nor, mut other) = (Vec::new(), Vec::new(), Vec::new());
    let mut separation = f32::INFINITY;
    for sex in [Sex::Female, Sex::Male] {
        let background = homozygous(&base, "otto");
        m.express(
            sex,
            &with_chin(&base, &background, chin, "wade"),
            &base.alleles,
            &mut pos,
            &mut nor,
        );
        for id in founders.iter().filter(|&&f| f != "wade") {
            m.express(
                sex,
                &with_chin(&base, &background, chin, id),
                &base.alleles,
                &mut other,
                &mut nor,
            );
            separation = separation.min(max_distance(&pos, &other, &zone));
        }
    }
    assert!(
        separation > 1e-3,
        "wade's chin differs from another founder's by only {separation} m"
    );

    let (mut n, mut wide) = (0u64, 0u64);
    let (mut max_wide, mut min_narrow) = (0f32, f32::INFINITY);
    let mut seed = 1000u64;
    while n < 2000 {
        seed += 1;
        let l = case2_with_seed(&text, seed);
        let family = l.breed();
        let (tom, rosa) = (person(&l, "tom"), person(&l, "rosa"));
        let couple = l
            .pedigree
            .couples
            .iter()
            .find(|c| c.father == tom && c.mother == rosa)
            .expect("tom x rosa");
        for &c in &couple.children {
            let phenotype = kindred::describe::express(&l, &family.genotypes[c]);
            m.express(
                phenotype.sex,
                &phenotype.shapes,
                &l.alleles,
                &mut pos,
                &mut nor,
            );
            let as_wade = with_chin(&l, &phenotype.shapes, chin, "wade");
            m.express(phenotype.sex, &as_wade, &l.alleles, &mut other, &mut nor);
            let off = max_distance(&pos, &other, &zone);
            let shows = off < separation / 2.0;
            let [a, b] = family.genotypes[c].pair(chin);
            let wade_wade = l.alleles.label(a) == "wade" && l.alleles.label(b) == "wade";
            assert_eq!(
                shows,
                wade_wade,
                "seed {seed}, {}: chin zone {off:e} m from wade's chin (threshold {:e}), but genotype {}/{}",
                l.pedigree.persons[c].id,
                separation / 2.0,
                l.alleles.label(a),
                l.alleles.label(b)
            );
            if shows {
                max_wide = max_wide.max(off);
            } else {
                min_narrow = min_narrow.min(off);
            }
            n += 1;
            wide += u64::from(shows);
        }
    }
    eprintln!(
        "wide chin: {wide}/{n} = {:.4} (seeds 1001..={seed}); chin zone ({} vertices) off wade's chin: shown <= {max_wide:e} m, hidden >= {min_narrow:e} m; wade vs the nearest other chin {separation:e} m",
        wide as f64 / n as f64,
        zone.len()
    );
    assert_binomial("tom x rosa children showing the wide chin", wide, n, 0.25);
}

// ------------------------------------------------------------- 8. normals
