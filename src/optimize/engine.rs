//! The generational loop both methods share, and its machinery: the random
//! initial population, evaluation through a cache (identical chromosomes are
//! evaluated once) in parallel with rayon, the per-generation statistics, the
//! stop rules, progress and cancellation, the archive of non-dominated
//! designs and the best design. A method ([`SearchMethod`]: the GA, NSGA-II)
//! supplies selection, variation and survival; [`run`] owns everything else.

use std::collections::{HashMap, HashSet};

use rand::SeedableRng;
use rand_pcg::Pcg64;
use rayon::prelude::*;

use super::encoding::{Chromosome, Encoding};
use super::operators::random_chromosome;
use super::pareto::ParetoArchive;
use super::problem::{Evaluation, Problem};
use super::settings::Settings;
use crate::progress::Progress;

/// One evaluated design.
#[derive(Debug, Clone, PartialEq)]
pub struct Individual {
    pub chromosome: Chromosome,
    /// The decoded variable values (eq. 5).
    pub x: Vec<f64>,
    pub evaluation: Evaluation,
}

/// Statistics of one generation's population.
#[derive(Debug, Clone, PartialEq)]
pub struct GenerationStats {
    /// 1 = the random initial population.
    pub generation: usize,
    /// Unique designs evaluated so far (cache misses).
    pub unique_evaluations: usize,
    /// Feasible members of this generation.
    pub feasible: usize,
    /// Lowest summary objective (see [`RunResult::summary`]) among the
    /// feasible members; `None` when none is feasible.
    pub best: Option<f64>,
    /// Mean summary objective of the feasible members.
    pub mean: Option<f64>,
    /// Lowest summary objective of every design evaluated so far.
    pub best_so_far: Option<f64>,
}

/// Why a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    GenerationLimit,
    /// The GA's fitness-within-tolerance test passed at this generation.
    Converged {
        generation: usize,
    },
}

/// The outcome of a run.
#[derive(Debug, Clone)]
pub struct RunResult {
    pub settings: Settings,
    pub objective_names: Vec<String>,
    /// The importance `c_j` of each objective (all 1 unless set).
    pub importance: Vec<f64>,
    /// The feasible design with the lowest summary objective of all designs
    /// evaluated (the first found on ties); `None` if none was feasible.
    pub best: Option<Individual>,
    /// The method's front: for NSGA-II the feasible members of rank 1 of
    /// the final population, for the GA the non-dominated feasible members
    /// of the final population; without duplicates, sorted by objective 1.
    pub front: Vec<Individual>,
    /// Every non-dominated feasible design evaluated, in order of discovery.
    pub archive: Vec<Individual>,
    pub final_population: Vec<Individual>,
    pub history: Vec<GenerationStats>,
    /// Designs actually evaluated (the cache removes repeats).
    pub unique_evaluations: usize,
    /// Designs asked for (population times generations run).
    pub requested_evaluations: usize,
    pub stop: StopReason,
}

/// The summary objective `S = sum_j c_j f_j / sum_j c_j`: the
/// importance-weighted mean of the (normalized) objectives, the number a
/// run reports as "the objective" and minimizes in its choice of `best`.
pub fn summary_objective(importance: &[f64], f: &[f64]) -> f64 {
    let total: f64 = importance.iter().sum();
    importance.iter().zip(f).map(|(c, v)| c * v).sum::<f64>() / total
}

impl RunResult {
    /// The summary objective of an objective vector (see [`summary_objective`]).
    pub fn summary(&self, f: &[f64]) -> f64 {
        summary_objective(&self.importance, f)
    }
}

/// Evaluates chromosomes through a cache, in parallel, and keeps the archive
/// and the best design. Everything order-dependent happens sequentially in
/// population order, so the result does not depend on the thread count.
struct Evaluator<'a, P: Problem + ?Sized> {
    problem: &'a P,
    encoding: &'a Encoding,
    settings: &'a Settings,
    names: Vec<String>,
    objectives: usize,
    importance: Vec<f64>,
    cache: HashMap<Chromosome, Evaluation>,
    archive: ParetoArchive<Individual>,
    best: Option<(f64, Individual)>,
    requested: usize,
}

impl<'a, P: Problem + ?Sized> Evaluator<'a, P> {
    fn new(
        problem: &'a P,
        encoding: &'a Encoding,
        settings: &'a Settings,
        names: Vec<String>,
    ) -> Self {
        let importance = settings.importance(names.len());
        Evaluator {
            problem,
            encoding,
            settings,
            names,
            objectives: importance.len(),
            importance,
            cache: HashMap::new(),
            archive: ParetoArchive::new(),
            best: None,
            requested: 0,
        }
    }

    /// The evaluations of `population`, in order; new designs are evaluated
    /// in parallel, known ones come from the cache.
    fn evaluate(&mut self, population: &[Chromosome]) -> Vec<Evaluation> {
        self.requested += population.len();
        let mut seen = HashSet::new();
        let fresh: Vec<&Chromosome> = population
            .iter()
            .filter(|c| !self.cache.contains_key(*c) && seen.insert(*c))
            .collect();
        let (problem, encoding, m) = (self.problem, self.encoding, self.objectives);
        let results: Vec<(Vec<f64>, Evaluation)> = fresh
            .par_iter()
            .map(|c| {
                let x = encoding.decode(c);
                let e = problem.evaluate(&x).sanitized(m);
                (x, e)
            })
            .collect();
        for (c, (x, e)) in fresh.into_iter().zip(results) {
            if let Evaluation::Feasible(f) = &e {
                let ind = Individual {
                    chromosome: c.clone(),
                    x,
                    evaluation: e.clone(),
                };
                let s = summary_objective(&self.importance, f);
                if self.best.as_ref().is_none_or(|(b, _)| s < *b) {
                    self.best = Some((s, ind.clone()));
                }
                self.archive.offer(f, ind);
            }
            self.cache.insert(c.clone(), e);
        }
        population.iter().map(|c| self.cache[c].clone()).collect()
    }

    fn unique(&self) -> usize {
        self.cache.len()
    }

    fn best_summary(&self) -> Option<f64> {
        self.best.as_ref().map(|b| b.0)
    }

    /// Statistics of a population whose evaluations are `evals`.
    fn stats(&self, generation: usize, evals: &[Evaluation]) -> GenerationStats {
        let s: Vec<f64> = evals
            .iter()
            .filter_map(|e| e.objectives())
            .map(|f| summary_objective(&self.importance, f))
            .collect();
        GenerationStats {
            generation,
            unique_evaluations: self.unique(),
            feasible: s.len(),
            best: s.iter().copied().reduce(f64::min),
            mean: (!s.is_empty()).then(|| s.iter().sum::<f64>() / s.len() as f64),
            best_so_far: self.best_summary(),
        }
    }

    /// Wraps up: `population` becomes the final population, `front`
    /// (indices into it) the method's front.
    fn finish(
        self,
        population: Population,
        front: &[usize],
        history: Vec<GenerationStats>,
        stop: StopReason,
    ) -> RunResult {
        let final_population: Vec<Individual> = population
            .chromosomes
            .into_iter()
            .zip(population.evaluations)
            .map(|(chromosome, evaluation)| Individual {
                x: self.encoding.decode(&chromosome),
                chromosome,
                evaluation,
            })
            .collect();
        let mut seen = HashSet::new();
        let mut front: Vec<Individual> = front
            .iter()
            .map(|&i| &final_population[i])
            .filter(|ind| ind.evaluation.is_feasible() && seen.insert(ind.chromosome.clone()))
            .cloned()
            .collect();
        let key = |ind: &Individual| ind.evaluation.objectives().map_or(f64::INFINITY, |f| f[0]);
        front.sort_by(|a, b| key(a).total_cmp(&key(b)));
        RunResult {
            settings: self.settings.clone(),
            objective_names: self.names,
            importance: self.importance.clone(),
            best: self.best.map(|b| b.1),
            front,
            archive: self
                .archive
                .into_entries()
                .into_iter()
                .map(|e| e.1)
                .collect(),
            final_population,
            history,
            unique_evaluations: self.cache.len(),
            requested_evaluations: self.requested,
            stop,
        }
    }
}

/// A population and the evaluations of its members, in the same order.
pub(crate) struct Population {
    pub chromosomes: Vec<Chromosome>,
    pub evaluations: Vec<Evaluation>,
}

/// What a search method adds to the loop of [`run`]: how it scores a
/// population, picks parents (selection), makes children (variation) and
/// forms the next population (survival). The engine calls these in a fixed
/// order and hands every method the one random stream of the run, so a
/// method's draws, and hence its results, depend on the seed alone.
pub(crate) trait SearchMethod {
    /// What the progress display counts, e.g. "GA generations".
    fn progress_label(&self) -> &'static str;

    /// Takes in the evaluations of the random initial population.
    fn initialize(&mut self, _evaluations: &[Evaluation]) {}

    /// Scores the current population at the start of each generation,
    /// before its statistics are recorded.
    fn assess(&mut self, _rng: &mut Pcg64, _evaluations: &[Evaluation]) {}

    /// The method's own stop test on the population just assessed.
    fn converged(&self) -> bool {
        false
    }

    /// Puts the members that pass unchanged into the offspring (elites)
    /// into `offspring`, before any child is bred.
    fn carry_over(&self, _population: &[Chromosome], _offspring: &mut Vec<Chromosome>) {}

    /// Selection: the index of one parent in the current population.
    fn select(&self, rng: &mut Pcg64) -> usize;

    /// Variation: the children of two parents. The second child is made
    /// only if `second_wanted` (the offspring has room for it), so that a
    /// child that would be dropped costs no random draw.
    fn vary(
        &self,
        rng: &mut Pcg64,
        parents: [Chromosome; 2],
        second_wanted: bool,
    ) -> (Chromosome, Option<Chromosome>);

    /// Survival: the next population from the current one and its
    /// offspring (both evaluated).
    fn survive(&mut self, parents: Population, offspring: Population) -> Population;

    /// The method's front: indices into the final population.
    fn front(&self, evaluations: &[Evaluation]) -> Vec<usize>;
}

/// Runs `method` on `problem` (whose objectives are `names`) over the
/// chromosomes of `encoding` for at most
/// `settings.generations` generations: a random initial population, then
/// per generation assessment, statistics, progress, the stop tests
/// (cancellation, the method's convergence, the generation limit) and, if
/// the run goes on, selection, variation, evaluation of the offspring and
/// survival. Deterministic for a given seed, whatever rayon's thread count:
/// all random draws happen in the calling thread. A cancelled run ends
/// after the generation it was cancelled in; the caller reports it.
pub(crate) fn run<P: Problem + ?Sized>(
    method: &mut dyn SearchMethod,
    problem: &P,
    encoding: &Encoding,
    settings: &Settings,
    names: Vec<String>,
    progress: &dyn Progress,
) -> RunResult {
    let mut rng = Pcg64::seed_from_u64(settings.seed);
    let size = settings.population;
    let mut evaluator = Evaluator::new(problem, encoding, settings, names);
    progress.start(settings.generations as u64, method.progress_label());

    let chromosomes: Vec<Chromosome> = (0..size)
        .map(|_| random_chromosome(&mut rng, encoding.total_bits()))
        .collect();
    let evaluations = evaluator.evaluate(&chromosomes);
    let mut population = Population {
        chromosomes,
        evaluations,
    };
    method.initialize(&population.evaluations);
    let mut history: Vec<GenerationStats> = Vec::new();
    let mut stop = StopReason::GenerationLimit;

    for generation in 1..=settings.generations {
        method.assess(&mut rng, &population.evaluations);
        history.push(evaluator.stats(generation, &population.evaluations));
        progress.advance(1);
        if progress.cancelled() {
            break;
        }
        if method.converged() {
            stop = StopReason::Converged { generation };
            break;
        }
        if generation == settings.generations {
            break;
        }
        let mut children = Vec::with_capacity(size);
        method.carry_over(&population.chromosomes, &mut children);
        while children.len() < size {
            let a = population.chromosomes[method.select(&mut rng)].clone();
            let b = population.chromosomes[method.select(&mut rng)].clone();
            let second_wanted = size - children.len() >= 2;
            let (first, second) = method.vary(&mut rng, [a, b], second_wanted);
            children.push(first);
            children.extend(second);
        }
        let evaluations = evaluator.evaluate(&children);
        let offspring = Population {
            chromosomes: children,
            evaluations,
        };
        population = method.survive(population, offspring);
    }

    let front = method.front(&population.evaluations);
    evaluator.finish(population, &front, history, stop)
}

#[cfg(test)]
mod tests {
    use std::cell::RefCell;

    use super::super::encoding::Variable;
    use super::*;
    use crate::progress::NoProgress;

    /// f = x on one 4-bit variable.
    struct Identity;

    impl Problem for Identity {
        fn objective_names(&self) -> Vec<String> {
            vec!["x".into()]
        }
        fn evaluate(&self, x: &[f64]) -> Evaluation {
            Evaluation::Feasible(vec![x[0]])
        }
    }

    /// A method that logs every call the engine makes, keeps the first
    /// member as an elite, always selects member 0 and leaves children
    /// unchanged.
    struct Logger {
        log: RefCell<Vec<String>>,
        converge: bool,
    }

    impl Logger {
        fn note(&self, entry: String) {
            self.log.borrow_mut().push(entry);
        }
    }

    impl SearchMethod for Logger {
        fn progress_label(&self) -> &'static str {
            "test generations"
        }
        fn initialize(&mut self, evaluations: &[Evaluation]) {
            self.note(format!("initialize {}", evaluations.len()));
        }
        fn assess(&mut self, _rng: &mut Pcg64, evaluations: &[Evaluation]) {
            self.note(format!("assess {}", evaluations.len()));
        }
        fn converged(&self) -> bool {
            self.converge
        }
        fn carry_over(&self, population: &[Chromosome], offspring: &mut Vec<Chromosome>) {
            self.note("carry_over".into());
            offspring.push(population[0].clone());
        }
        fn select(&self, _rng: &mut Pcg64) -> usize {
            self.note("select".into());
            0
        }
        fn vary(
            &self,
            _rng: &mut Pcg64,
            [a, b]: [Chromosome; 2],
            second_wanted: bool,
        ) -> (Chromosome, Option<Chromosome>) {
            self.note(format!("vary {second_wanted}"));
            (a, second_wanted.then_some(b))
        }
        fn survive(&mut self, parents: Population, offspring: Population) -> Population {
            self.note(format!(
                "survive {} {}",
                parents.chromosomes.len(),
                offspring.chromosomes.len()
            ));
            offspring
        }
        fn front(&self, evaluations: &[Evaluation]) -> Vec<usize> {
            self.note(format!("front {}", evaluations.len()));
            vec![0]
        }
    }

    fn run_logger(converge: bool) -> (RunResult, Vec<String>) {
        let encoding = Encoding::new(vec![Variable::new("x", 0.0, 1.0, 4).unwrap()]).unwrap();
        let settings = Settings {
            population: 4,
            generations: 2,
            ..Settings::default()
        };
        let mut method = Logger {
            log: RefCell::new(Vec::new()),
            converge,
        };
        let names = Identity.objective_names();
        let result = run(
            &mut method,
            &Identity,
            &encoding,
            &settings,
            names,
            &NoProgress,
        );
        (result, method.log.into_inner())
    }

    #[test]
    fn the_loop_calls_the_method_in_order_and_breeds_exactly_the_population() {
        // Population 4 with one elite: three children to breed, so the
        // second pair's second child is not wanted.
        let (result, log) = run_logger(false);
        let expected = [
            "initialize 4",
            "assess 4",
            "carry_over",
            "select",
            "select",
            "vary true",
            "select",
            "select",
            "vary false",
            "survive 4 4",
            "assess 4",
            "front 4",
        ];
        assert_eq!(log, expected);
        assert_eq!(result.history.len(), 2);
        assert_eq!(result.requested_evaluations, 8);
        assert_eq!(result.stop, StopReason::GenerationLimit);
        assert_eq!(result.front.len(), 1);
    }

    #[test]
    fn the_methods_convergence_stops_the_loop_after_the_generations_statistics() {
        let (result, log) = run_logger(true);
        assert_eq!(log, ["initialize 4", "assess 4", "front 4"]);
        assert_eq!(result.history.len(), 1);
        assert_eq!(result.stop, StopReason::Converged { generation: 1 });
    }
}
