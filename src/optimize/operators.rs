//! Binary genetic operators. Every random draw comes from the one `Pcg64`
//! the run owns, in the main thread, in a fixed order.

use rand::RngExt;
use rand_pcg::Pcg64;

use super::encoding::Chromosome;
use super::settings::{Crossover, Settings};

/// A chromosome of `bits` independent fair bits.
pub fn random_chromosome(rng: &mut Pcg64, bits: usize) -> Chromosome {
    Chromosome {
        bits: (0..bits).map(|_| rng.random_bool(0.5)).collect(),
    }
}

/// Recombines `a` and `b` in place with the given crossover kind. A
/// chromosome of one bit has no interior cut and is left unchanged by the
/// point crossovers.
pub fn crossover(rng: &mut Pcg64, kind: Crossover, a: &mut Chromosome, b: &mut Chromosome) {
    let n = a.bits.len();
    match kind {
        Crossover::SinglePoint => {
            if n < 2 {
                return;
            }
            // Cut after bit `cut - 1`, cut in 1..n: both parts non-empty.
            let cut = rng.random_range(1..n);
            for i in cut..n {
                std::mem::swap(&mut a.bits[i], &mut b.bits[i]);
            }
        }
        Crossover::TwoPoint => {
            if n < 2 {
                return;
            }
            let c1 = rng.random_range(1..n);
            let c2 = rng.random_range(1..n);
            let (lo, hi) = if c1 <= c2 { (c1, c2) } else { (c2, c1) };
            for i in lo..hi {
                std::mem::swap(&mut a.bits[i], &mut b.bits[i]);
            }
        }
        Crossover::Uniform => {
            for i in 0..n {
                if rng.random_bool(0.5) {
                    std::mem::swap(&mut a.bits[i], &mut b.bits[i]);
                }
            }
        }
    }
}

/// Flips each bit independently with probability `p`.
pub fn mutate(rng: &mut Pcg64, p: f64, c: &mut Chromosome) {
    if p <= 0.0 {
        return;
    }
    for bit in c.bits.iter_mut() {
        if rng.random_bool(p) {
            *bit = !*bit;
        }
    }
}

/// The variation both methods share (the paper's Steps 5-6): a selected
/// pair is recombined with its probability, then every bit of each child
/// flips with the mutation probability. Both methods use it, so that a
/// comparison of them measures selection alone.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variation {
    pub crossover: Crossover,
    pub crossover_probability: f64,
    pub mutation_probability: f64,
}

impl Variation {
    pub fn of(settings: &Settings) -> Variation {
        Variation {
            crossover: settings.crossover,
            crossover_probability: settings.crossover_probability,
            mutation_probability: settings.mutation_probability,
        }
    }

    /// The children of `parents`. The second is mutated and returned only
    /// if `second_wanted`, so that a child the offspring has no room for
    /// costs no random draw.
    pub fn apply(
        &self,
        rng: &mut Pcg64,
        parents: [Chromosome; 2],
        second_wanted: bool,
    ) -> (Chromosome, Option<Chromosome>) {
        let [mut a, mut b] = parents;
        if rng.random_bool(self.crossover_probability) {
            crossover(rng, self.crossover, &mut a, &mut b);
        }
        mutate(rng, self.mutation_probability, &mut a);
        if !second_wanted {
            return (a, None);
        }
        mutate(rng, self.mutation_probability, &mut b);
        (a, Some(b))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn single_point_exchanges_one_tail() {
        let mut rng = Pcg64::seed_from_u64(7);
        for _ in 0..50 {
            let mut a = Chromosome {
                bits: vec![false; 16],
            };
            let mut b = Chromosome {
                bits: vec![true; 16],
            };
            crossover(&mut rng, Crossover::SinglePoint, &mut a, &mut b);
            // a = 0...01...1 with a non-empty head and tail, b its complement.
            let cut = a
                .bits
                .iter()
                .position(|&x| x)
                .expect("a tail was exchanged");
            assert!((1..16).contains(&cut));
            assert!(a.bits[cut..].iter().all(|&x| x));
            assert!(a.bits.iter().zip(&b.bits).all(|(x, y)| x != y));
        }
    }

    #[test]
    fn mutation_rate_is_the_flip_probability() {
        // 100 000 bits at p = 0.01: 1000 flips expected, sd ~ 31.5.
        let mut rng = Pcg64::seed_from_u64(3);
        let mut c = Chromosome {
            bits: vec![false; 100_000],
        };
        mutate(&mut rng, 0.01, &mut c);
        let flips = c.bits.iter().filter(|&&b| b).count();
        assert!((850..1150).contains(&flips), "{flips}");
    }

    #[test]
    fn crossover_conserves_bits() {
        let mut rng = Pcg64::seed_from_u64(11);
        for kind in [
            Crossover::SinglePoint,
            Crossover::TwoPoint,
            Crossover::Uniform,
        ] {
            let mut a = random_chromosome(&mut rng, 40);
            let mut b = random_chromosome(&mut rng, 40);
            let before: Vec<(bool, bool)> =
                a.bits.iter().copied().zip(b.bits.iter().copied()).collect();
            crossover(&mut rng, kind, &mut a, &mut b);
            for (i, (x, y)) in before.iter().enumerate() {
                let now = (a.bits[i], b.bits[i]);
                assert!(now == (*x, *y) || now == (*y, *x), "{kind:?} bit {i}");
            }
        }
    }
}
