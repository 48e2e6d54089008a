//! NSGA-II (Deb, Pratap, Agarwal, Meyarivan 2002) on the binary encoding:
//! parents by binary tournament on (rank, crowding distance), children by the
//! same crossover and bit mutation as the GA (no SBX: both methods search
//! the same grid of eq. (5) with the same operators, so a comparison measures
//! selection alone), then the elitist (mu + lambda) survival of the best
//! fronts of parents and children, the last front cut by crowding distance.
//! Constraints by Deb's constraint domination.

use rand::RngExt;
use rand_pcg::Pcg64;

use super::encoding::Chromosome;
use super::engine::{Population, SearchMethod};
use super::operators::Variation;
use super::pareto::{crowding_distances, non_dominated_fronts};
use super::problem::Evaluation;
use super::settings::Settings;

/// Rank (0 = first front) and crowding distance of each member of `evals`.
fn rank_and_crowding(evals: &[Evaluation]) -> (Vec<Vec<usize>>, Vec<usize>, Vec<f64>) {
    let refs: Vec<&Evaluation> = evals.iter().collect();
    let fronts = non_dominated_fronts(&refs);
    let mut rank = vec![0usize; evals.len()];
    let mut crowd = vec![0.0f64; evals.len()];
    for (r, front) in fronts.iter().enumerate() {
        let objs: Vec<Option<&[f64]>> = front.iter().map(|&i| evals[i].objectives()).collect();
        for (&i, d) in front.iter().zip(crowding_distances(&objs)) {
            rank[i] = r;
            crowd[i] = d;
        }
    }
    (fronts, rank, crowd)
}

/// Binary tournament: lower rank wins, then larger crowding, then the first drawn.
fn binary_tournament(rng: &mut Pcg64, rank: &[usize], crowd: &[f64]) -> usize {
    let a = rng.random_range(0..rank.len());
    let b = rng.random_range(0..rank.len());
    if rank[b] < rank[a] || (rank[b] == rank[a] && crowd[b] > crowd[a]) {
        b
    } else {
        a
    }
}

/// NSGA-II as a [`SearchMethod`]: its state is the rank and crowding
/// distance of each member of the current population.
pub(crate) struct Nsga2 {
    size: usize,
    variation: Variation,
    rank: Vec<usize>,
    crowding: Vec<f64>,
}

impl Nsga2 {
    pub fn new(settings: &Settings) -> Nsga2 {
        Nsga2 {
            size: settings.population,
            variation: Variation::of(settings),
            rank: Vec::new(),
            crowding: Vec::new(),
        }
    }
}

impl SearchMethod for Nsga2 {
    fn progress_label(&self) -> &'static str {
        "NSGA-II generations"
    }

    fn initialize(&mut self, evaluations: &[Evaluation]) {
        (_, self.rank, self.crowding) = rank_and_crowding(evaluations);
    }

    fn select(&self, rng: &mut Pcg64) -> usize {
        binary_tournament(rng, &self.rank, &self.crowding)
    }

    fn vary(
        &self,
        rng: &mut Pcg64,
        parents: [Chromosome; 2],
        second_wanted: bool,
    ) -> (Chromosome, Option<Chromosome>) {
        self.variation.apply(rng, parents, second_wanted)
    }

    /// The elitist (mu + lambda) survival: the best fronts of parents and
    /// children together, the last front that does not fit whole cut by
    /// crowding distance. The survivors keep the rank and crowding they
    /// have in the merged set.
    fn survive(&mut self, parents: Population, offspring: Population) -> Population {
        let n = self.size;
        let mut all = parents.chromosomes;
        all.extend(offspring.chromosomes);
        let mut all_evals = parents.evaluations;
        all_evals.extend(offspring.evaluations);
        let (fronts, all_rank, all_crowd) = rank_and_crowding(&all_evals);
        let mut chosen: Vec<usize> = Vec::with_capacity(n);
        for front in fronts {
            if chosen.len() + front.len() <= n {
                chosen.extend(front);
            } else {
                let mut last = front;
                // Largest crowding first; the stable sort keeps index order on ties.
                last.sort_by(|&a, &b| all_crowd[b].total_cmp(&all_crowd[a]));
                chosen.extend(last.into_iter().take(n - chosen.len()));
            }
            if chosen.len() == n {
                break;
            }
        }
        self.rank = chosen.iter().map(|&i| all_rank[i]).collect();
        self.crowding = chosen.iter().map(|&i| all_crowd[i]).collect();
        Population {
            chromosomes: chosen.iter().map(|&i| all[i].clone()).collect(),
            evaluations: chosen.iter().map(|&i| all_evals[i].clone()).collect(),
        }
    }

    /// The first front of the final population.
    fn front(&self, evaluations: &[Evaluation]) -> Vec<usize> {
        let (fronts, _, _) = rank_and_crowding(evaluations);
        fronts.into_iter().next().unwrap_or_default()
    }
}
