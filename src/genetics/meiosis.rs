//! Meiosis in the paper's four steps, one chromosome at a time.
//!
//! A chromatid is represented by a 64-bit mask over the genes of its
//! chromosome: bit `j` set means gene `j` carries the allele of the parent's
//! maternal homolog. So the steps are bit operations:
//!
//! 1. duplication: the paternal homolog gives sisters `0, 1` (all bits clear),
//!    the maternal one sisters `2, 3` (all bits set);
//! 2. crossover between non-sister chromatids swaps the bits under a mask;
//! 3. metaphase I sends each homolog pair to one of two cells;
//! 4. metaphase II sends each sister of a cell to one of two gametes.
//!
//! The four gametes are then written from the masks.

use rand::Rng;

use super::genome::{Chromosome, CrossoverModel, Genome};
use super::{GametePool, Genotype};

/// Gametes produced by one meiosis.
pub const GAMETES_PER_MEIOSIS: usize = 4;

/// Runs one meiosis of `parent` and appends its four gametes to `pool`.
pub fn meiosis<R: Rng + ?Sized>(
    genome: &Genome,
    parent: &Genotype,
    rng: &mut R,
    pool: &mut GametePool,
) {
    let genes = genome.len();
    let chromosomes = genome.chromosomes.len();
    let paternal = parent.paternal();
    let maternal = parent.maternal();
    let (alleles, origins) = pool.push_blank(GAMETES_PER_MEIOSIS);
    let mut bits = BitSource::default();

    for (c, chromosome) in genome.chromosomes.iter().enumerate() {
        let count = chromosome.genes.len();
        let all = low_bits(count);
        // 1. duplication.
        let mut chromatids = [0, 0, all, all];
        // 2. crossover.
        match genome.crossover {
            CrossoverModel::Uniform => uniform_crossover(&mut chromatids, count, rng, &mut bits),
            CrossoverModel::Map => {
                map_crossover(&mut chromatids, genome, chromosome, rng, &mut bits)
            }
        }
        // 3. metaphase I: which homolog pair goes to the first cell.
        let cells = if bits.bit(rng) {
            [[0, 1], [2, 3]]
        } else {
            [[2, 3], [0, 1]]
        };
        // 4. metaphase II: which sister of each cell goes to its first gamete.
        let mut order = [0usize; GAMETES_PER_MEIOSIS];
        for (cell, pair) in cells.iter().enumerate() {
            let flip = usize::from(bits.bit(rng));
            order[2 * cell] = pair[flip];
            order[2 * cell + 1] = pair[1 - flip];
        }

        for (gamete, &chromatid) in order.iter().enumerate() {
            let mask = chromatids[chromatid];
            origins[gamete * chromosomes + c] = mask;
            let out = &mut alleles[gamete * genes..(gamete + 1) * genes];
            for (bit, gene) in chromosome.genes.clone().enumerate() {
                out[gene] = if mask >> bit & 1 == 1 {
                    maternal[gene]
                } else {
                    paternal[gene]
                };
            }
        }
    }
}

/// The paper's crossover: each chromatid of the paternal pair exchanges with a
/// distinct, randomly paired chromatid of the maternal pair; each exchange is
/// one of the `2^(n-1)` distinct subsets (gene 0 stays, since exchanging a set
/// or its complement yields the same two chromatids). With both pairs
/// exchanging, every gamete's genes are independent fair draws.
fn uniform_crossover<R: Rng + ?Sized>(
    chromatids: &mut [u64; 4],
    count: usize,
    rng: &mut R,
    bits: &mut BitSource,
) {
    if count < 2 {
        return;
    }
    let partners = if bits.bit(rng) { [2, 3] } else { [3, 2] };
    for (sister, partner) in [0, 1].into_iter().zip(partners) {
        let exchanged = bits.take(rng, count - 1) << 1;
        exchange(chromatids, sister, partner, exchanged);
    }
}

/// The map model: chiasmata uniform along the chromosome, Poisson in number
/// with mean `2L`, each between a random pair of non-sister chromatids, which
/// exchange everything distal to it.
///
/// The chiasmata are applied from the most distal to the most proximal. An
/// exchange only changes genes distal to its chiasma, so when a chiasma is
/// applied the chromatids at its position are still the duplicated homologs
/// (0, 1 paternal sisters; 2, 3 maternal sisters) and "a sister of 0/1 with a
/// sister of 2/3" is really a non-sister pair there. Applied in draw order, a
/// proximal exchange applied first would have swapped the chromatids' content
/// at a more distal position, so later "non-sister" picks were often sisters
/// there (a no-op for recombination): recombination fell below Haldane's
/// function (4.3% instead of 4.8% at 5 cM in the tests).
fn map_crossover<R: Rng + ?Sized>(
    chromatids: &mut [u64; 4],
    genome: &Genome,
    chromosome: &Chromosome,
    rng: &mut R,
    bits: &mut BitSource,
) {
    let chiasmata = poisson(rng, 2.0 * chromosome.length) as usize;
    if chiasmata == 0 {
        return;
    }
    let positions = &genome.genes[chromosome.genes.clone()];
    let all = low_bits(positions.len());
    // (position, sister, partner), drawn in the same order as before; kept on
    // the stack for the usual counts (mean 2L <= 20), on the heap beyond.
    const ON_STACK: usize = 64;
    let mut stack = [(0.0f64, 0usize, 0usize); ON_STACK];
    let mut heap = Vec::new();
    let drawn: &mut [(f64, usize, usize)] = if chiasmata <= ON_STACK {
        &mut stack[..chiasmata]
    } else {
        heap.resize(chiasmata, (0.0, 0, 0));
        &mut heap
    };
    for slot in drawn.iter_mut() {
        let at = rng.random::<f64>() * chromosome.length;
        let sister = usize::from(bits.bit(rng));
        let partner = 2 + usize::from(bits.bit(rng));
        *slot = (at, sister, partner);
    }
    drawn.sort_unstable_by(|a, b| b.0.total_cmp(&a.0));
    for &(at, sister, partner) in drawn.iter() {
        let proximal = positions.iter().take_while(|g| g.position <= at).count();
        let distal = all & !low_bits(proximal);
        exchange(chromatids, sister, partner, distal);
    }
}

/// Swaps the bits under `mask` between chromatids `a` and `b`.
fn exchange(chromatids: &mut [u64; 4], a: usize, b: usize, mask: u64) {
    let differ = (chromatids[a] ^ chromatids[b]) & mask;
    chromatids[a] ^= differ;
    chromatids[b] ^= differ;
}

/// A mask of the `n` lowest bits (`n <= 64`).
fn low_bits(n: usize) -> u64 {
    if n >= 64 { u64::MAX } else { (1u64 << n) - 1 }
}

/// Knuth's multiplication method; means here are small (`2L`, L <= 10 Morgans).
fn poisson<R: Rng + ?Sized>(rng: &mut R, mean: f64) -> u32 {
    if mean <= 0.0 {
        return 0;
    }
    let limit = portable_exp(-mean);
    let mut product = rng.random::<f64>();
    let mut count = 0;
    while product > limit {
        count += 1;
        product *= rng.random::<f64>();
    }
    count
}

/// `e^x` from `+ - * /` only. The maths library's `exp` may differ in its
/// last bit between platforms, which could change a chiasma count and so a
/// whole lineage; this gives the same bits everywhere. Halving is exact, the
/// series converges to well below an ulp for `|y| <= 2^-10`, and squaring
/// back `k` times costs about `2^k` ulps: far below what a comparison with
/// uniform draws can notice.
fn portable_exp(x: f64) -> f64 {
    let mut y = x;
    let mut halvings = 0;
    while y.abs() > 1.0 / 1024.0 && halvings < 64 {
        y /= 2.0;
        halvings += 1;
    }
    let mut term = 1.0;
    let mut sum = 1.0;
    for i in 1..=8 {
        term *= y / f64::from(i);
        sum += term;
    }
    for _ in 0..halvings {
        sum *= sum;
    }
    sum
}

/// Hands out random bits from 64-bit draws, so one meiosis of the default
/// genome costs about one draw for all its coin flips.
#[derive(Default)]
struct BitSource {
    word: u64,
    left: u32,
}

impl BitSource {
    fn bit<R: Rng + ?Sized>(&mut self, rng: &mut R) -> bool {
        self.take(rng, 1) == 1
    }

    /// `n` random bits, `n <= 63`.
    fn take<R: Rng + ?Sized>(&mut self, rng: &mut R, n: usize) -> u64 {
        let n = n as u32;
        if n == 0 {
            return 0;
        }
        if self.left < n {
            self.word = rng.next_u64();
            self.left = 64;
        }
        let out = self.word & ((1u64 << n) - 1);
        self.word >>= n;
        self.left -= n;
        out
    }
}

#[cfg(test)]
mod tests {
    use super::portable_exp;

    #[test]
    fn portable_exp_agrees_with_libm() {
        for x in [0.0, -1e-6, -0.1, -0.5, -1.0, -2.0, -5.0, -10.0, -20.0] {
            let (ours, libm) = (portable_exp(x), f64::exp(x));
            // Squaring back amplifies rounding: ~2^15 ulps at x = -20.
            assert!(
                (ours - libm).abs() <= 1e-10 * libm,
                "exp({x}): {ours} vs {libm}"
            );
        }
    }
}
