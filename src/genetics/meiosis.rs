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
//! The four steps need only the masks ([`meiosis_masks`]); a gamete's alleles
//! are then written from its masks ([`write_gamete`]).

use rand::Rng;

use super::genome::{Chromosome, CrossoverModel, Genome};
use super::{AlleleId, GametePool, Genotype};

/// Gametes produced by one meiosis.
pub const GAMETES_PER_MEIOSIS: usize = 4;

/// The chromatid masks of one chromosome in the four gametes of a meiosis.
pub type Tetrad = [u64; GAMETES_PER_MEIOSIS];

/// Runs one meiosis of `parent` and appends its four gametes to `pool`.
pub fn meiosis<R: Rng + ?Sized>(
    genome: &Genome,
    parent: &Genotype,
    rng: &mut R,
    pool: &mut GametePool,
) {
    let genes = genome.len();
    let chromosomes = genome.chromosomes.len();
    let mut tetrads = vec![[0; GAMETES_PER_MEIOSIS]; chromosomes];
    meiosis_masks(genome, rng, &mut BitSource::default(), &mut tetrads);
    let (alleles, origins) = pool.push_blank(GAMETES_PER_MEIOSIS);
    for gamete in 0..GAMETES_PER_MEIOSIS {
        let masks = tetrads.iter().map(|t| t[gamete]);
        let out = &mut origins[gamete * chromosomes..(gamete + 1) * chromosomes];
        for (o, mask) in out.iter_mut().zip(masks.clone()) {
            *o = mask;
        }
        write_gamete(
            genome,
            parent,
            masks,
            &mut alleles[gamete * genes..(gamete + 1) * genes],
        );
    }
}

/// The four steps of one meiosis on chromatid masks, which do not depend on
/// the parent's alleles: `tetrads[c][k]` is gamete `k`'s mask on chromosome
/// `c` (bit `j` set: gene `j` from the parent's maternal homolog).
pub fn meiosis_masks<R: Rng + ?Sized>(
    genome: &Genome,
    rng: &mut R,
    outer: &mut BitSource,
    tetrads: &mut [Tetrad],
) {
    debug_assert_eq!(tetrads.len(), genome.chromosomes.len());
    // A local copy can stay in registers between refills.
    let mut local = std::mem::take(outer);
    let bits = &mut local;
    for (chromosome, tetrad) in genome.chromosomes.iter().zip(tetrads.iter_mut()) {
        let count = chromosome.genes.len();
        let all = low_bits(count);
        // 1. duplication and 2. crossover: chromatids 0, 1 the paternal
        // sisters, 2, 3 the maternal ones; then three coins for metaphase.
        let free = low_bits(count.saturating_sub(1));
        let ([a, b, c, d], coins) = match genome.crossover {
            // The usual case in one draw: the partners' coin, the two
            // exchanges' n - 1 bits each, the three coins.
            CrossoverModel::Uniform if count <= 30 => {
                let width = 2 * count.max(1) - 1;
                let draw = bits.take(rng, width + 3);
                let (e0, e1) = (draw >> 1 & free, draw >> count & free);
                let chromatids = uniform_crossover(all, count, draw & 1 == 1, e0, e1);
                (chromatids, draw >> width)
            }
            CrossoverModel::Uniform => {
                let straight = bits.bit(rng);
                let e0 = bits.take(rng, count - 1);
                let e1 = bits.take(rng, count - 1);
                let chromatids = uniform_crossover(all, count, straight, e0, e1);
                (chromatids, bits.take(rng, 3))
            }
            CrossoverModel::Map => {
                let mut chromatids = [0, 0, all, all];
                map_crossover(&mut chromatids, genome, chromosome, rng, bits);
                (chromatids, bits.take(rng, 3))
            }
        };
        // 3. metaphase I: which homolog pair goes to the first cell; 4.
        // metaphase II: which sister of each cell goes to its first gamete.
        let ([a, b], [c, d]) = swap_if(coins & 1 == 0, [a, b], [c, d]);
        let (a, b) = swap_if(coins >> 1 & 1 == 1, a, b);
        let (c, d) = swap_if(coins >> 2 & 1 == 1, c, d);
        *tetrad = [a, b, c, d];
    }
    *outer = local;
}

/// `(y, x)` when `swap`, else `(x, y)`.
fn swap_if<T>(swap: bool, x: T, y: T) -> (T, T) {
    if swap { (y, x) } else { (x, y) }
}

/// Writes the alleles of the gamete of `parent` whose masks, chromosome by
/// chromosome, are `masks` (one allele per gene into `out`).
pub fn write_gamete(
    genome: &Genome,
    parent: &Genotype,
    masks: impl Iterator<Item = u64>,
    out: &mut [AlleleId],
) {
    write_gamete_from(genome, (parent.paternal(), parent.maternal()), masks, out);
}

/// [`write_gamete`] from a parent's paternal and maternal alleles as slices
/// (the populations' flat storage).
pub fn write_gamete_from(
    genome: &Genome,
    (paternal, maternal): (&[AlleleId], &[AlleleId]),
    masks: impl Iterator<Item = u64>,
    out: &mut [AlleleId],
) {
    for (chromosome, mask) in genome.chromosomes.iter().zip(masks) {
        let genes = chromosome.genes.clone();
        let (p, m, o) = (
            &paternal[genes.clone()],
            &maternal[genes.clone()],
            &mut out[genes],
        );
        for (bit, ((o, &p), &m)) in o.iter_mut().zip(p).zip(m).enumerate() {
            // Branch-free: the bits are coin flips, on which a branch would
            // mispredict half the time.
            let maternal = ((mask >> bit) as AlleleId & 1).wrapping_neg();
            *o = p ^ ((p ^ m) & maternal);
        }
    }
}

/// The paper's crossover: each chromatid of the paternal pair exchanges with a
/// distinct, randomly paired chromatid of the maternal pair; each exchange is
/// one of the `2^(n-1)` distinct subsets (gene 0 stays, since exchanging a set
/// or its complement yields the same two chromatids). With both pairs
/// exchanging, every gamete's genes are independent fair draws.
///
/// `straight` pairs sister 0 with 2 (else with 3); `e0` and `e1` are the
/// `n - 1` exchanged bits of sisters 0 and 1 above gene 0.
fn uniform_crossover(all: u64, count: usize, straight: bool, e0: u64, e1: u64) -> [u64; 4] {
    if count < 2 {
        return [0, 0, all, all];
    }
    // Sister 0 (all clear) and its maternal partner (all set) exchange the
    // genes under `e0`: they become `e0` and `all ^ e0`. Likewise sister 1.
    let (e0, e1) = (e0 << 1, e1 << 1);
    let (m0, m1) = (all ^ e0, all ^ e1);
    if straight {
        [e0, e1, m0, m1]
    } else {
        [e0, e1, m1, m0]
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

/// Knuth's multiplication method; means here are small (`2L`, L <= 10
/// Morgans; children per couple).
pub(crate) fn poisson<R: Rng + ?Sized>(rng: &mut R, mean: f64) -> u32 {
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
pub(crate) fn portable_exp(x: f64) -> f64 {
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
/// genome costs about one draw for all its coin flips. Shared by the two
/// meioses and the fecundation of a child, so a child costs about two draws.
#[derive(Default)]
pub struct BitSource {
    word: u64,
    left: u32,
}

impl BitSource {
    /// One random bit.
    pub fn bit<R: Rng + ?Sized>(&mut self, rng: &mut R) -> bool {
        self.take(rng, 1) == 1
    }

    /// `n` random bits, `n <= 63`.
    pub fn take<R: Rng + ?Sized>(&mut self, rng: &mut R, n: usize) -> u64 {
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
