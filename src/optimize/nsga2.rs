//! NSGA-II (Deb, Pratap, Agarwal, Meyarivan 2002) on the binary encoding:
//! parents by binary tournament on (rank, crowding distance), children by the
//! same crossover and bit mutation as the GA (no SBX: both methods search
//! the same grid of eq. (5) with the same operators, so a comparison measures
//! selection alone), then the elitist (mu + lambda) survival of the best
//! fronts of parents and children, the last front cut by crowding distance.
//! Constraints by Deb's constraint domination.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

use super::encoding::{Chromosome, Encoding};
use super::engine::{Evaluator, GenerationStats, RunResult, StopReason};
use super::operators::{crossover, mutate, random_chromosome};
use super::pareto::{crowding_distances, non_dominated_fronts};
use super::problem::{Evaluation, Problem};
use super::settings::Settings;
use crate::progress::Progress;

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

pub(crate) fn run<P: Problem + ?Sized>(
    problem: &P,
    encoding: &Encoding,
    settings: &Settings,
    names: Vec<String>,
    progress: &dyn Progress,
) -> RunResult {
    let mut rng = Pcg64::seed_from_u64(settings.seed);
    let n = settings.population;
    let mut eval = Evaluator::new(problem, encoding, settings, names);
    progress.start(settings.generations as u64, "NSGA-II generations");

    let mut population: Vec<Chromosome> = (0..n)
        .map(|_| random_chromosome(&mut rng, encoding.total_bits()))
        .collect();
    let mut evals = eval.evaluate(&population);
    let (_, mut rank, mut crowd) = rank_and_crowding(&evals);
    let mut history: Vec<GenerationStats> = Vec::new();

    for generation in 1..=settings.generations {
        history.push(eval.stats(generation, &evals));
        progress.advance(1);
        if progress.cancelled() || generation == settings.generations {
            break;
        }
        let mut children = Vec::with_capacity(n);
        while children.len() < n {
            let mut a = population[binary_tournament(&mut rng, &rank, &crowd)].clone();
            let mut b = population[binary_tournament(&mut rng, &rank, &crowd)].clone();
            if rng.random_bool(settings.crossover_probability) {
                crossover(&mut rng, settings.crossover, &mut a, &mut b);
            }
            mutate(&mut rng, settings.mutation_probability, &mut a);
            children.push(a);
            if children.len() < n {
                mutate(&mut rng, settings.mutation_probability, &mut b);
                children.push(b);
            }
        }
        let child_evals = eval.evaluate(&children);
        let mut all = std::mem::take(&mut population);
        all.extend(children);
        let mut all_evals = std::mem::take(&mut evals);
        all_evals.extend(child_evals);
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
        population = chosen.iter().map(|&i| all[i].clone()).collect();
        evals = chosen.iter().map(|&i| all_evals[i].clone()).collect();
        rank = chosen.iter().map(|&i| all_rank[i]).collect();
        crowd = chosen.iter().map(|&i| all_crowd[i]).collect();
    }

    let (fronts, _, _) = rank_and_crowding(&evals);
    let first = fronts.into_iter().next().unwrap_or_default();
    eval.finish(
        population,
        evals,
        &first,
        history,
        StopReason::GenerationLimit,
    )
}
