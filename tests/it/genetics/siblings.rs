//! Siblings from their own meioses: Mendelian relatedness whatever their sexes.

use super::*;

// ---------------------------------------------------------------- siblings

/// `families` couples of founders on the default genome, `children` children
/// each, no sex declared.
pub(super) fn big_families(families: usize, children: usize, seed: u64) -> String {
    let colour = "colour = { skin_1 = [\"A\", \"a\"], skin_2 = [\"B\", \"b\"], eye_1 = [\"E\", \"e\"], eye_2 = [\"F\", \"f\"] }";
    let mut text = format!("[lineage]\nname = \"families\"\nseed = {seed}\n");
    for f in 0..families {
        for (id, sex) in [(format!("dad{f}"), "male"), (format!("mum{f}"), "female")] {
            text.push_str(&format!(
                "\n[[founder]]\nid = \"{id}\"\nsex = \"{sex}\"\n{colour}\n"
            ));
        }
        let kids: Vec<String> = (0..children)
            .map(|c| format!("{{ id = \"kid{f}_{c}\" }}"))
            .collect();
        text.push_str(&format!(
            "\n[[couple]]\nfather = \"dad{f}\"\nmother = \"mum{f}\"\nchildren = [{}]\n",
            kids.join(", ")
        ));
    }
    text
}

/// Bit `g` set when gene `g` came from that parent's maternal homolog.
fn origin_bits(genome: &Genome, child: &Genotype, side: Homolog) -> u64 {
    (0..genome.len())
        .filter(|&g| child.origin(genome, g, side) == Homolog::Maternal)
        .fold(0, |bits, g| bits | 1 << g)
}

/// The upper 0.001 quantile of chi-square with `df` degrees of freedom
/// (Wilson–Hilferty; within 0.1% of the table for df >= 100).
fn chi2_critical_large(df: f64) -> f64 {
    let z = 3.090_232; // the standard normal's upper 0.001 quantile
    let k = 2.0 / (9.0 * df);
    df * (1.0 - k + z * k.sqrt()).powi(3)
}

/// The smallest `k` with `P(X > k) <= 0.001` for `X ~ Poisson(mean)`.
fn poisson_critical(mean: f64) -> u64 {
    let (mut k, mut term) = (0u64, (-mean).exp());
    let mut cdf = term;
    while 1.0 - cdf > 0.001 {
        k += 1;
        term *= mean / k as f64;
        cdf += term;
    }
    k
}

/// Siblings share alleles as Mendel says whatever their sexes: each child's
/// gametes are its own, so brothers, sisters and brother–sister pairs share
/// half their alleles from each parent (identity by descent), no two
/// siblings get the same gamete but by chance, and a family's children
/// recombine unlinked loci as independent children would.
#[test]
fn siblings_are_mendelian_whatever_their_sexes() {
    let (families, children) = (400, 50);
    let l = lineage_str(
        "tests/lineages/families.toml",
        &big_families(families, children, 11),
    );
    let genome = &l.genome;
    let family = l.breed();
    let autosomal: u64 = (0..genome.len())
        .filter(|&g| g != genome.sex_gene)
        .fold(0, |bits, g| bits | 1 << g);
    let autosomes = u64::from(autosomal.count_ones());
    // One autosomal gene per chromosome, paired across chromosomes (unlinked,
    // and disjoint pairs so their recombinations are independent).
    let firsts: Vec<usize> = genome
        .chromosomes
        .iter()
        .map(|c| {
            c.genes
                .clone()
                .find(|&g| g != genome.sex_gene)
                .expect("an autosomal gene")
        })
        .collect();
    let unlinked: Vec<(usize, usize)> = firsts.chunks_exact(2).map(|p| (p[0], p[1])).collect();
    assert_eq!(unlinked.len(), 3);

    // [side][same sex, brother-sister] -> (shared genes, genes compared)
    let mut ibd = [[(0u64, 0u64); 2]; 2];
    let mut identical_sperm = 0u64;
    let mut pairs = 0u64;
    let mut dispersion = 0.0;
    let mut cells = 0u64;
    for couple in &l.pedigree.couples {
        let kids: Vec<(Sex, [u64; 2])> = couple
            .children
            .iter()
            .map(|&c| {
                let g = &family.genotypes[c];
                (
                    family.sexes[c],
                    [
                        origin_bits(genome, g, Homolog::Paternal),
                        origin_bits(genome, g, Homolog::Maternal),
                    ],
                )
            })
            .collect();
        assert_eq!(kids.len(), children);
        for (i, (sex_a, a)) in kids.iter().enumerate() {
            for (sex_b, b) in &kids[i + 1..] {
                let class = usize::from(sex_a != sex_b);
                for side in 0..2 {
                    let shared = !(a[side] ^ b[side]) & autosomal;
                    ibd[side][class].0 += u64::from(shared.count_ones());
                    ibd[side][class].1 += autosomes;
                }
                identical_sperm += u64::from(a[0] == b[0]);
                pairs += 1;
            }
        }
        // Recombinants between unlinked loci among the family's gametes:
        // binomial(n, 1/2) if children are independent.
        for side in 0..2 {
            for &(x, y) in &unlinked {
                let r = kids
                    .iter()
                    .filter(|(_, bits)| (bits[side] >> x ^ bits[side] >> y) & 1 == 1)
                    .count() as f64;
                let n = children as f64;
                dispersion += (r - n / 2.0).powi(2) / (n / 4.0);
                cells += 1;
            }
        }
    }

    // The figures, for reports (`--nocapture`).
    for (side, name) in ["paternal", "maternal"].into_iter().enumerate() {
        for (class, pair) in ["same-sex", "brother-sister"].into_iter().enumerate() {
            let (shared, compared) = ibd[side][class];
            let se = (0.25 / compared as f64).sqrt();
            let ratio = shared as f64 / compared as f64;
            eprintln!(
                "{name} IBD, {pair}: {ratio:.4} (z {:+.1})",
                (ratio - 0.5) / se
            );
        }
    }
    eprintln!(
        "identical sperm: {identical_sperm} of {pairs} pairs; unlinked recombination dispersion {:.3}x",
        dispersion / cells as f64
    );
    for (side, name) in ["paternal", "maternal"].into_iter().enumerate() {
        for (class, pair) in ["same-sex", "brother-sister"].into_iter().enumerate() {
            let (shared, compared) = ibd[side][class];
            assert!(compared > 1_000_000, "{name} {pair}: {compared} genes");
            assert_binomial(
                &format!("{name} IBD of {pair} siblings"),
                shared,
                compared,
                0.5,
            );
        }
    }
    // Two independent sperm of a founder father agree at all 23 genes with
    // probability 2^-23.
    let limit = poisson_critical(pairs as f64 / f64::from(1u32 << genome.len()));
    assert!(
        identical_sperm <= limit,
        "{identical_sperm} of {pairs} sibling pairs got the same sperm (chance: <= {limit})"
    );
    let critical = chi2_critical_large(cells as f64);
    assert!(
        dispersion < critical,
        "recombination between unlinked loci overdispersed within families: \
         chi-square {dispersion:.1} >= {critical:.1} (df {cells}, {:.2}x)",
        dispersion / cells as f64
    );
}
