//! Mutation: new shape alleles, so long runs keep variation that drift
//! would fix.
//!
//! Once a cohort is bred, each copy of a shape gene `g` a child received
//! (paternal and maternal: one per transmitted gene copy) mutates with the
//! population's rate for `g`. A mutated copy's allele `a` is replaced by a
//! new allele, a [`Blend`]: `share` of `a` and `1 - share` of a partner `b`,
//! with `b` drawn uniformly among the population's **founding alleles** of
//! `g` (those its generation 0 carries) other than `a`, and `share` uniform
//! in `(0, 1)`. Its deformation is the same mix of `a`'s and `b`'s (as
//! founders' deformations: [`Blend::sources`]), its weight the mix of
//! theirs, its dominance that of the parent with the larger share. A mutant
//! is transmitted like any allele and may mutate again.
//!
//! Partners come from the population's own founders, not from the alleles
//! present: a gene that drifted to fixation still gets new variation, the
//! partners do not depend on other populations (so adding one changes no
//! one here), and every mutant stays within the range its founders span. A
//! gene whose founders carry a single allele cannot mutate (there is
//! nothing to blend); colour and sex genes do not mutate (a colour allele
//! is a dominant or recessive symbol: nothing to mix).
//!
//! The mutant is named after where it arose: `<child id>~p` for the
//! paternal copy, `~m` for the maternal one (`north-g07-000042~p`); `~` is
//! not allowed in ids, so no founder's allele has that name.
//!
//! Draws come from the cohort's stream `["population", name, t, "mutate"]`
//! only when some gene mutates: gene by gene in genome order, the gaps
//! between mutated copies (geometric, from products of `1 - rate` only: no
//! `ln`, whose last bit may differ between platforms), then per mutation
//! the partner and the share. So rate 0 draws nothing and changes nothing.

use rand::Rng;

use super::super::alleles::Blend;
use super::super::{Allele, AlleleId, AlleleKind, AlleleTable, GeneKind, Genome};
use super::{Cohort, Population, sim_id, stream};

/// A population's founding alleles: per gene, the distinct alleles its
/// generation 0 carries, by id.
#[derive(Clone, Debug, PartialEq)]
pub struct Founding {
    per_gene: Vec<Vec<AlleleId>>,
}

/// The founding alleles of a population's generation 0.
pub(crate) fn founding(genome: &Genome, founders: &Cohort) -> Founding {
    let genes = genome.len();
    let mut per_gene: Vec<Vec<AlleleId>> = vec![Vec::new(); genes];
    // An id belongs to one gene: one flag per possible id is enough.
    let mut seen = vec![false; usize::from(AlleleId::MAX) + 1];
    for member in founders.all_alleles().chunks(2 * genes) {
        for (g, &a) in member.iter().enumerate() {
            if !std::mem::replace(&mut seen[usize::from(a)], true) {
                per_gene[g % genes].push(a);
            }
        }
    }
    for alleles in &mut per_gene {
        alleles.sort_unstable();
    }
    Founding { per_gene }
}

/// Mutates the gene copies of a freshly bred `cohort` (see the module).
pub(crate) fn mutate(
    population: &Population,
    founding: &Founding,
    genome: &Genome,
    table: &mut AlleleTable,
    seed: u64,
    cohort: &mut Cohort,
) {
    let genes = genome.len();
    let copies = 2 * cohort.len() as u64;
    let mutable = |g: usize| {
        let rate = population.mutation.rates.get(g).copied().unwrap_or(0.0);
        let shape = genome.genes[g].kind == GeneKind::Shape;
        (rate > 0.0 && shape && founding.per_gene[g].len() >= 2).then_some(rate)
    };
    if copies == 0 || !(0..genes).any(|g| mutable(g).is_some()) {
        return;
    }
    let t = cohort.generation;
    let mut rng = stream(seed, &population.name, t, "mutate");
    for g in 0..genes {
        let Some(rate) = mutable(g) else { continue };
        let gaps = Gaps::new(rate);
        let mut copy = gaps.draw(&mut rng);
        while copy < copies {
            let (member, side) = ((copy / 2) as usize, (copy % 2) as usize);
            let slot = 2 * genes * member + side * genes + g;
            let from = cohort.alleles[slot];
            let partners = &founding.per_gene[g];
            // Uniform among the partners other than `from` (at least one).
            let others = partners.len() - usize::from(partners.contains(&from));
            let k = rng.random_range(0..others);
            let partner = partners.iter().copied().filter(|&b| b != from).nth(k);
            let share = open_unit(&mut rng);
            if let Some(partner) = partner {
                let label = format!(
                    "{}~{}",
                    sim_id(&population.name, t, member as u32),
                    if side == 0 { 'p' } else { 'm' }
                );
                let kind = AlleleKind::Blend(blend(table, [from, partner], share));
                match table.intern(Allele {
                    gene: g,
                    label,
                    kind,
                }) {
                    Some(id) => {
                        cohort.alleles[slot] = id;
                        cohort.mutants.push(id);
                    }
                    None => cohort.mutations_lost += 1,
                }
            }
            copy = copy.saturating_add(1).saturating_add(gaps.draw(&mut rng));
        }
    }
}

/// `share` of `parents[0]` and `1 - share` of `parents[1]`.
fn blend(table: &AlleleTable, parents: [AlleleId; 2], share: f64) -> Blend {
    let traits = |a: AlleleId| table.get(a).kind.shape_traits().unwrap_or((false, 1.0));
    let ((d0, w0), (d1, w1)) = (traits(parents[0]), traits(parents[1]));
    let mut sources: Vec<(usize, f64)> = Vec::new();
    for (a, x) in [(parents[0], share), (parents[1], 1.0 - share)] {
        let own: Vec<(usize, f64)> = match &table.get(a).kind {
            AlleleKind::Shape { source, .. } => vec![(*source, 1.0)],
            AlleleKind::Blend(b) => b.sources.clone(),
            AlleleKind::Colour { .. } | AlleleKind::Sex { .. } => Vec::new(),
        };
        for (f, c) in own {
            match sources.iter_mut().find(|(s, _)| *s == f) {
                Some((_, total)) => *total += c * x,
                None => sources.push((f, c * x)),
            }
        }
    }
    sources.sort_by_key(|&(f, _)| f);
    Blend {
        parents,
        share,
        sources,
        dominant: if share >= 0.5 { d0 } else { d1 },
        weight: share * w0 + (1.0 - share) * w1,
    }
}

/// Uniform in the open interval `(0, 1)`: 53 random bits, centred.
fn open_unit<R: Rng + ?Sized>(rng: &mut R) -> f64 {
    ((rng.random::<u64>() >> 11) as f64 + 0.5) / (1u64 << 53) as f64
}

/// Geometric gaps between mutated copies: the number of copies skipped
/// before the next mutated one, `P(gap >= k) = (1 - rate)^k`.
struct Gaps {
    /// `(1 - rate)^(2^j)`, `j = 0..`, by repeated squaring (exact bits on
    /// every platform).
    powers: Vec<f64>,
}

impl Gaps {
    fn new(rate: f64) -> Self {
        let mut powers = vec![1.0 - rate];
        while powers.len() < 62 {
            let last = powers[powers.len() - 1];
            if last == 0.0 {
                break;
            }
            powers.push(last * last);
        }
        Gaps { powers }
    }

    /// The largest `k` with `(1 - rate)^k > u` for a uniform `u`, built
    /// from the high bit down.
    fn draw<R: Rng + ?Sized>(&self, rng: &mut R) -> u64 {
        let u: f64 = rng.random();
        let (mut k, mut product) = (0u64, 1.0f64);
        for (j, &p) in self.powers.iter().enumerate().rev() {
            let next = product * p;
            if next > u {
                product = next;
                k += 1 << j;
            }
        }
        k
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seed::rng_for;

    #[test]
    fn gaps_are_geometric() {
        // Mean gap (1 - r) / r; all gaps 0 at rate 1.
        let mut rng = rng_for(3, &["gaps"]);
        let gaps = Gaps::new(0.01);
        let n = 20_000;
        let mean = (0..n).map(|_| gaps.draw(&mut rng) as f64).sum::<f64>() / f64::from(n);
        // sd of one gap ~ sqrt(1 - r) / r = 99.5; of the mean ~ 0.70.
        assert!((mean - 99.0).abs() < 3.3 * 0.71, "mean gap {mean}");
        let all = Gaps::new(1.0);
        assert!((0..100).all(|_| all.draw(&mut rng) == 0));
    }

    #[test]
    fn a_blend_of_blends_is_a_mix_of_founders() {
        let mut table = AlleleTable::default();
        let shape = |source: usize, dominant: bool, weight: f64| AlleleKind::Shape {
            source,
            dominant,
            weight,
        };
        let mut add = |label: &str, kind| {
            table
                .intern(Allele {
                    gene: 0,
                    label: label.into(),
                    kind,
                })
                .expect("room")
        };
        let a = add("a", shape(0, true, 1.0));
        let b = add("b", shape(1, false, 3.0));
        let c = add("c", shape(2, false, 2.0));
        let ab = blend(&table, [a, b], 0.25);
        assert_eq!(ab.sources, vec![(0, 0.25), (1, 0.75)]);
        assert!(!ab.dominant, "b has the larger share");
        assert_eq!(ab.weight, 0.25 + 2.25);
        let m = table
            .intern(Allele {
                gene: 0,
                label: "m".into(),
                kind: AlleleKind::Blend(ab),
            })
            .expect("room");
        let mc = blend(&table, [m, c], 0.5);
        assert_eq!(mc.sources, vec![(0, 0.125), (1, 0.375), (2, 0.5)]);
        assert_eq!(mc.parents, [m, c]);
        let total: f64 = mc.sources.iter().map(|s| s.1).sum();
        assert!((total - 1.0).abs() < 1e-15);
        let back = blend(&table, [m, a], 0.5);
        assert_eq!(back.sources, vec![(0, 0.625), (1, 0.375)]);
    }
}
