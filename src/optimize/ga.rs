//! The paper's GA (section 3.1, Steps 2-7; Step 1, the random initial
//! population, is the engine's): each generation draws new objective
//! weights (Step 2), scalarizes the objectives, selects parents by
//! tournaments of three, recombines pairs with probability 0.8, flips bits
//! with probability 1 %, and carries the best member over unchanged
//! (elitism). It stops at the generation limit or when every member's
//! fitness lies within 4 % of the best's.
//!
//! Infeasible designs are penalized, never dropped: any infeasible design
//! ranks below every feasible one, and of two infeasible designs the smaller
//! violation ranks higher (Deb's parameter-free penalty, 2000).

use std::cmp::Ordering;

use rand::RngExt;
use rand_pcg::Pcg64;

use super::encoding::Chromosome;
use super::engine::{Population, SearchMethod};
use super::operators::Variation;
use super::pareto::dominates;
use super::problem::Evaluation;
use super::settings::{Settings, Weighting};

/// The penalized fitness of one member: (infeasible?, value), value = the
/// weighted objective sum if feasible, else the violation. Smaller is better.
#[derive(Debug, Clone, Copy)]
struct Fitness {
    infeasible: bool,
    value: f64,
}

impl Fitness {
    fn of(e: &Evaluation, weights: &[f64]) -> Fitness {
        match e {
            Evaluation::Feasible(f) => Fitness {
                infeasible: false,
                value: weights.iter().zip(f).map(|(w, v)| w * v).sum(),
            },
            Evaluation::Infeasible { violation, .. } => Fitness {
                infeasible: true,
                value: *violation,
            },
        }
    }

    fn cmp(&self, other: &Fitness) -> Ordering {
        self.infeasible
            .cmp(&other.infeasible)
            .then(self.value.total_cmp(&other.value))
    }
}

/// This generation's scalarization weights (sum 1).
fn draw_weights(rng: &mut Pcg64, weighting: Weighting, importance: &[f64]) -> Vec<f64> {
    let raw: Vec<f64> = match weighting {
        // r in (0, 1]: never all zero.
        Weighting::Random => importance
            .iter()
            .map(|c| c * (1.0 - rng.random::<f64>()))
            .collect(),
        Weighting::Fixed => importance.to_vec(),
    };
    let total: f64 = raw.iter().sum();
    raw.into_iter().map(|w| w / total).collect()
}

/// The paper's stop test: all members feasible and `|F_i - F_best| <= tol |F_best|`.
fn converged(fitness: &[Fitness], tol: f64) -> bool {
    if fitness.iter().any(|f| f.infeasible) {
        return false;
    }
    let best = fitness
        .iter()
        .map(|f| f.value)
        .fold(f64::INFINITY, f64::min);
    fitness
        .iter()
        .all(|f| (f.value - best).abs() <= tol * best.abs())
}

/// Index of the winner of a tournament of `size` members drawn uniformly
/// with replacement (the first drawn wins ties).
fn tournament(rng: &mut Pcg64, fitness: &[Fitness], size: usize) -> usize {
    let mut winner = rng.random_range(0..fitness.len());
    for _ in 1..size {
        let c = rng.random_range(0..fitness.len());
        if fitness[c].cmp(&fitness[winner]) == Ordering::Less {
            winner = c;
        }
    }
    winner
}

/// The paper's GA as a [`SearchMethod`]: its state is the current
/// generation's penalized fitness, one per member.
pub(crate) struct Ga {
    weighting: Weighting,
    /// The importance `c_j` of each objective.
    importance: Vec<f64>,
    tournament_size: usize,
    convergence_tolerance: Option<f64>,
    variation: Variation,
    fitness: Vec<Fitness>,
}

impl Ga {
    /// The GA of `settings` on objectives of the given importance.
    pub fn new(settings: &Settings, importance: Vec<f64>) -> Ga {
        Ga {
            weighting: settings.weighting,
            importance,
            tournament_size: settings.tournament_size,
            convergence_tolerance: settings.convergence_tolerance,
            variation: Variation::of(settings),
            fitness: Vec::new(),
        }
    }
}

impl SearchMethod for Ga {
    fn progress_label(&self) -> &'static str {
        "GA generations"
    }

    /// Step 2: new weights; Step 3: fitness.
    fn assess(&mut self, rng: &mut Pcg64, evaluations: &[Evaluation]) {
        let weights = draw_weights(rng, self.weighting, &self.importance);
        self.fitness = evaluations
            .iter()
            .map(|e| Fitness::of(e, &weights))
            .collect();
    }

    fn converged(&self) -> bool {
        self.convergence_tolerance
            .is_some_and(|tol| converged(&self.fitness, tol))
    }

    /// Elitism: the best member survives unchanged (first on ties).
    fn carry_over(&self, population: &[Chromosome], offspring: &mut Vec<Chromosome>) {
        let elite = (0..population.len())
            .reduce(|a, b| {
                if self.fitness[b].cmp(&self.fitness[a]) == Ordering::Less {
                    b
                } else {
                    a
                }
            })
            .unwrap_or(0);
        offspring.push(population[elite].clone());
    }

    /// Step 4: a tournament.
    fn select(&self, rng: &mut Pcg64) -> usize {
        tournament(rng, &self.fitness, self.tournament_size)
    }

    /// Steps 5-6: crossover and mutation.
    fn vary(
        &self,
        rng: &mut Pcg64,
        parents: [Chromosome; 2],
        second_wanted: bool,
    ) -> (Chromosome, Option<Chromosome>) {
        self.variation.apply(rng, parents, second_wanted)
    }

    /// Generational replacement: the offspring (the elite among them) is
    /// the next population.
    fn survive(&mut self, _parents: Population, offspring: Population) -> Population {
        offspring
    }

    /// The non-dominated feasible members of the final population.
    fn front(&self, evaluations: &[Evaluation]) -> Vec<usize> {
        (0..evaluations.len())
            .filter(|&i| {
                evaluations[i].objectives().is_some_and(|fi| {
                    !evaluations
                        .iter()
                        .any(|e| e.objectives().is_some_and(|fj| dominates(fj, fi)))
                })
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn weights_sum_to_one_and_follow_importance_when_fixed() {
        let mut rng = Pcg64::seed_from_u64(1);
        let w = draw_weights(&mut rng, Weighting::Fixed, &[1.0, 3.0]);
        assert_eq!(w, vec![0.25, 0.75]);
        for _ in 0..100 {
            let w = draw_weights(&mut rng, Weighting::Random, &[1.0, 1.0, 2.0]);
            assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-12);
            assert!(w.iter().all(|&x| x > 0.0));
        }
    }

    #[test]
    fn convergence_test_is_relative_to_the_best() {
        let f = |v: &[f64]| -> Vec<Fitness> {
            v.iter()
                .map(|&value| Fitness {
                    infeasible: false,
                    value,
                })
                .collect()
        };
        assert!(converged(&f(&[1.0, 1.039, 1.02]), 0.04));
        assert!(!converged(&f(&[1.0, 1.041]), 0.04));
        let mut g = f(&[1.0, 1.0]);
        g[1].infeasible = true;
        assert!(
            !converged(&g, 0.04),
            "an infeasible member blocks convergence"
        );
    }

    #[test]
    fn tournament_of_the_whole_population_size_prefers_feasible() {
        let fit = vec![
            Fitness {
                infeasible: true,
                value: 0.0,
            },
            Fitness {
                infeasible: false,
                value: 5.0,
            },
        ];
        let mut rng = Pcg64::seed_from_u64(2);
        // With 40 draws the chance of never drawing index 1 is 2^-40.
        assert_eq!(tournament(&mut rng, &fit, 40), 1);
    }
}
