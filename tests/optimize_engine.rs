//! The optimization engine on analytic problems with known optima.

use std::sync::atomic::{AtomicUsize, Ordering};

use ridesim::optimize::{
    hypervolume_2d, optimize, Encoding, Evaluation, Method, Problem, RunResult, Settings,
    StopReason, Variable, Weighting,
};
use ridesim::progress::NoProgress;

/// f(x) = sum (x_i - c_i)^2, minimum 0 at c; counts its calls.
struct Sphere {
    centre: Vec<f64>,
    calls: AtomicUsize,
}

impl Problem for Sphere {
    fn objective_names(&self) -> Vec<String> {
        vec!["sphere".into()]
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        self.calls.fetch_add(1, Ordering::Relaxed);
        Evaluation::Feasible(vec![x
            .iter()
            .zip(&self.centre)
            .map(|(a, c)| (a - c).powi(2))
            .sum()])
    }
}

/// ZDT1 (Zitzler, Deb, Thiele 2000): f1 = x1, g = 1 + 9 mean(x2..xn),
/// f2 = g (1 - sqrt(f1 / g)); Pareto front f2 = 1 - sqrt(f1) at x2..xn = 0.
struct Zdt1;

impl Problem for Zdt1 {
    fn objective_names(&self) -> Vec<String> {
        vec!["f1".into(), "f2".into()]
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        let f1 = x[0];
        let g = 1.0 + 9.0 * x[1..].iter().sum::<f64>() / (x.len() - 1) as f64;
        Evaluation::Feasible(vec![f1, g * (1.0 - (f1 / g).sqrt())])
    }
}

fn unit_vars(n: usize, bits: u32) -> Encoding {
    Encoding::new(
        (0..n)
            .map(|i| Variable::new(format!("x{i}"), 0.0, 1.0, bits).unwrap())
            .collect(),
    )
    .unwrap()
}

fn sphere_setup() -> (Sphere, Encoding) {
    let centre = vec![1.3, -2.1, 0.7];
    let enc = Encoding::new(
        (0..3)
            .map(|i| Variable::new(format!("x{i}"), -5.0, 5.0, 8).unwrap())
            .collect(),
    )
    .unwrap();
    (
        Sphere {
            centre,
            calls: AtomicUsize::new(0),
        },
        enc,
    )
}

#[test]
fn ga_beats_blind_random_search_on_the_sphere_by_far() {
    // The grid: 8 bits on [-5, 5] per coordinate, step h = 10/255. Its
    // optimum, by arithmetic: each coordinate of the centre rounded to the
    // nearest grid value -5 + k h, k = round((c + 5) / h).
    let h = 10.0 / 255.0;
    let f_grid_optimum: f64 = sphere_setup()
        .0
        .centre
        .iter()
        .map(|c| (-5.0 + ((c + 5.0) / h).round() * h - c).powi(2))
        .sum();
    // The yardstick: blind random search with the same number N of distinct
    // designs (N = the most any of these runs evaluated, 770). Its best f is
    // the squared distance to the nearest of N uniform points in the
    // 10 x 10 x 10 box (the centre is > 2.9 from every face, so the small
    // balls around it lie inside); the median r of that distance solves
    // N (4/3) pi r^3 / 1000 = ln 2, so its median best is r^2 = 0.36. The GA
    // must do at least 20 times better in the median over the first 20 seeds
    // (it measures 0.0065; per seed its best ranges from the grid optimum
    // to ~0.5 over 200 seeds, so one seed proves little), and some seed must
    // find the grid optimum itself (about 30 % of seeds do).
    let mut bests = Vec::new();
    let mut most_unique = 0;
    for seed in 1..=20 {
        let (p, enc) = sphere_setup();
        let s = Settings {
            population: 60,
            generations: 150,
            convergence_tolerance: None,
            seed,
            ..Settings::default()
        };
        let r = optimize(&p, &enc, &s, &NoProgress).unwrap();
        let f_best = r.best.as_ref().unwrap().evaluation.objectives().unwrap()[0];
        assert!(
            f_best >= f_grid_optimum - 1e-12,
            "seed {seed}: {f_best} beats the grid optimum {f_grid_optimum}"
        );
        bests.push(f_best);
        most_unique = most_unique.max(r.unique_evaluations);
        // The cache: the problem was called exactly once per unique chromosome.
        assert_eq!(p.calls.load(Ordering::Relaxed), r.unique_evaluations);
        assert_eq!(r.requested_evaluations, 60 * 150);
        assert!(
            r.unique_evaluations < r.requested_evaluations,
            "a GA revisits designs"
        );
        assert_eq!(r.history.len(), 150);
        assert_eq!(r.stop, StopReason::GenerationLimit);
    }
    bests.sort_by(f64::total_cmp);
    let median = 0.5 * (bests[9] + bests[10]);
    let r_random = (1000.0 * std::f64::consts::LN_2 * 3.0
        / (4.0 * std::f64::consts::PI * most_unique as f64))
        .cbrt();
    let f_random = r_random * r_random;
    assert!(
        median <= f_random / 20.0,
        "GA median best {median} vs blind random search's median {f_random} (N = {most_unique})"
    );
    assert!(
        (bests[0] - f_grid_optimum).abs() < 1e-12,
        "no seed found the grid optimum {f_grid_optimum}: {bests:?}"
    );
}

#[test]
fn elitism_makes_the_generation_best_monotone_for_a_single_objective() {
    // With one objective the random weights are all 1: the elite's fitness
    // can never get worse from one generation to the next.
    let (p, enc) = sphere_setup();
    let s = Settings {
        population: 20,
        generations: 60,
        convergence_tolerance: None,
        ..Settings::default()
    };
    let r = optimize(&p, &enc, &s, &NoProgress).unwrap();
    for w in r.history.windows(2) {
        assert!(w[1].best.unwrap() <= w[0].best.unwrap(), "{:?}", w);
    }
    assert_eq!(
        r.history.last().unwrap().best,
        r.history.last().unwrap().best_so_far
    );
}

fn front_points(ind: &[ridesim::optimize::Individual]) -> Vec<[f64; 2]> {
    ind.iter()
        .map(|i| {
            let f = i.evaluation.objectives().unwrap();
            [f[0], f[1]]
        })
        .collect()
}

/// The exact ZDT1 front is f2 = 1 - sqrt(f1), 0 <= f1 <= 1, reached where
/// x2..xn = 0 (g = 1, its minimum; the grid of [`unit_vars`] holds 0 exactly).
/// The hypervolume it dominates within the reference point (1, 1) is
/// int_0^1 (1 - f2) df1 = int_0^1 sqrt(f1) df1 = 2/3 exactly, and no point
/// set can exceed it (a finite one stays strictly below).
const ZDT1_REFERENCE: [f64; 2] = [1.0, 1.0];
const ZDT1_MAX_HYPERVOLUME: f64 = 2.0 / 3.0;

/// Checks `points` against the exact ZDT1 front: their hypervolume is at
/// least `fraction` of the exact maximum (and below it), and each point
/// inside the reference box (the ones that count in the hypervolume) lies
/// at most `worst_gap` above the front, `mean_gap` on average. Returns the
/// hypervolume.
fn assert_near_zdt1_front(
    what: &str,
    points: &[[f64; 2]],
    fraction: f64,
    worst_gap: f64,
    mean_gap: f64,
) -> f64 {
    let hv = hypervolume_2d(points, ZDT1_REFERENCE);
    assert!(
        hv >= fraction * ZDT1_MAX_HYPERVOLUME && hv < ZDT1_MAX_HYPERVOLUME,
        "{what}: hypervolume {hv}, exact maximum {ZDT1_MAX_HYPERVOLUME}"
    );
    let gaps: Vec<f64> = points
        .iter()
        .filter(|p| p[0] < ZDT1_REFERENCE[0] && p[1] < ZDT1_REFERENCE[1])
        .map(|p| p[1] - (1.0 - p[0].sqrt()))
        .collect();
    assert!(!gaps.is_empty(), "{what}: no point in the reference box");
    assert!(
        gaps.iter().all(|&g| g >= -1e-12),
        "{what}: a point below the exact front"
    );
    let worst = gaps.iter().copied().fold(0.0, f64::max);
    let mean = gaps.iter().sum::<f64>() / gaps.len() as f64;
    assert!(
        worst <= worst_gap && mean <= mean_gap,
        "{what}: gaps above the front: worst {worst} (allowed {worst_gap}), mean {mean} (allowed {mean_gap})"
    );
    hv
}

// Why these bounds. A design's vertical gap above the front is
// (sqrt g - 1)(sqrt g + 1 - sqrt f1) >= sqrt g - 1, so a gap <= 0.1 needs
// g <= 1.21, i.e. x2 + .. + x5 <= 0.093: a uniform random design does that
// with probability 0.093^4 / 4! = 3e-6, so blind search with these budgets
// (9000 evaluations) places even one point that close only with
// probability 3 %, let alone all of them. A front covered
// with f1-gaps of at most d and gaps above it of at most e loses at most
// about d + e of the area (the staircase misses < d per unit of f2, the
// offset < e per unit of f1): 95 % of 2/3 allows d + e = 1/30. Both methods
// must meet the bounds for each of the first five seeds, not one chosen
// seed. For reference (not the bounds' source), seeds 1..=30 measure: the
// GA's archive 96.4..98.8 % of 2/3, worst gap <= 0.071, mean <= 0.0055;
// NSGA-II's front 97.8..98.1 %, worst gap <= 0.022.

#[test]
fn nsga2_front_is_close_to_the_zdt1_front() {
    // The final population's first front: 60 members at most.
    let enc = unit_vars(5, 12);
    for seed in 1..=5 {
        let s = Settings {
            method: Method::Nsga2,
            population: 60,
            generations: 150,
            seed,
            ..Settings::default()
        };
        let r = optimize(&Zdt1, &enc, &s, &NoProgress).unwrap();
        assert!(
            r.front.len() >= 20,
            "seed {seed}: front of {}",
            r.front.len()
        );
        let what = format!("NSGA-II seed {seed} front");
        let hv = assert_near_zdt1_front(&what, &front_points(&r.front), 0.95, 0.05, 0.01);
        let hv_archive = hypervolume_2d(&front_points(&r.archive), ZDT1_REFERENCE);
        assert!(
            hv_archive >= hv - 1e-12,
            "the archive holds everything the front holds"
        );
        // The archive is mutually non-dominated.
        let a = front_points(&r.archive);
        for p in &a {
            for q in &a {
                assert!(!(q[0] <= p[0] && q[1] <= p[1] && (q[0] < p[0] || q[1] < p[1])));
            }
        }
    }
}

#[test]
fn ga_with_random_weights_also_approaches_the_zdt1_front() {
    // The paper's random weights scatter the search along the front: every
    // point of a convex front minimizes some weighted sum, so the archive of
    // all non-dominated designs found must cover it (bounds above). The GA's
    // archive also keeps early designs in corners of the front it rarely
    // revisits, hence the looser worst gap than NSGA-II's front.
    let enc = unit_vars(5, 12);
    for seed in 1..=5 {
        let s = Settings {
            population: 60,
            generations: 150,
            convergence_tolerance: None,
            seed,
            ..Settings::default()
        };
        let r = optimize(&Zdt1, &enc, &s, &NoProgress).unwrap();
        let what = format!("GA seed {seed} archive");
        assert_near_zdt1_front(&what, &front_points(&r.archive), 0.95, 0.1, 0.01);
    }
}

/// f in [1, 1.01] everywhere: every population is within 4 % at once.
struct Flat;

impl Problem for Flat {
    fn objective_names(&self) -> Vec<String> {
        vec!["flat".into()]
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        Evaluation::Feasible(vec![1.0 + 0.01 * x[0] * x[0]])
    }
}

#[test]
fn fitness_within_four_percent_stops_the_ga() {
    let enc = unit_vars(1, 8);
    let s = Settings {
        population: 10,
        generations: 50,
        ..Settings::default()
    };
    let r = optimize(&Flat, &enc, &s, &NoProgress).unwrap();
    // Spread at most 1 % < 4 %: the initial population already passes.
    assert_eq!(r.stop, StopReason::Converged { generation: 1 });
    assert_eq!(r.history.len(), 1);
    assert_eq!(r.requested_evaluations, 10);
    // With the test disabled the run goes to the limit.
    let s = Settings {
        convergence_tolerance: None,
        ..s
    };
    let r = optimize(&Flat, &enc, &s, &NoProgress).unwrap();
    assert_eq!(r.stop, StopReason::GenerationLimit);
    assert_eq!(r.history.len(), 50);
}

#[test]
fn sphere_ga_converges_by_the_tolerance_before_the_limit() {
    // f = 1 + sum (x - c)^2: near the optimum all members fall within 4 %
    // (mutants that leave the optimum by more than 0.2 in a coordinate are
    // rare enough at 1 % per bit on a 24-bit chromosome with 10 members).
    struct Shifted(Sphere);
    impl Problem for Shifted {
        fn objective_names(&self) -> Vec<String> {
            self.0.objective_names()
        }
        fn evaluate(&self, x: &[f64]) -> Evaluation {
            match self.0.evaluate(x) {
                Evaluation::Feasible(f) => Evaluation::Feasible(vec![1.0 + f[0]]),
                e => e,
            }
        }
    }
    let (p, enc) = sphere_setup();
    let s = Settings {
        population: 10,
        generations: 2000,
        seed: 9,
        ..Settings::default()
    };
    let r = optimize(&Shifted(p), &enc, &s, &NoProgress).unwrap();
    match r.stop {
        StopReason::Converged { generation } => {
            assert!(generation < 2000);
            assert_eq!(r.history.len(), generation);
        }
        other => panic!("expected convergence, got {other:?}"),
    }
}

/// Maximize x (minimize -x) subject to x <= 0.5; violation x - 0.5.
struct Constrained;

impl Problem for Constrained {
    fn objective_names(&self) -> Vec<String> {
        vec!["minus_x".into()]
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        if x[0] > 0.5 {
            Evaluation::Infeasible {
                violation: x[0] - 0.5,
                reason: format!("x = {} > 0.5", x[0]),
            }
        } else {
            Evaluation::Feasible(vec![-x[0]])
        }
    }
}

#[test]
fn infeasible_designs_are_penalized_and_the_optimum_sits_on_the_constraint() {
    // 10 bits on [0, 1]: the largest feasible grid value is 511/1023 = 0.49951.
    let enc = unit_vars(1, 10);
    for method in [Method::Ga, Method::Nsga2] {
        let s = Settings {
            method,
            population: 30,
            generations: 80,
            convergence_tolerance: None,
            ..Settings::default()
        };
        let r = optimize(&Constrained, &enc, &s, &NoProgress).unwrap();
        let x = r.best.as_ref().unwrap().x[0];
        assert!((x - 511.0 / 1023.0).abs() < 1e-12, "{method:?}: {x}");
        assert!(r.archive.iter().all(|i| i.evaluation.is_feasible()));
    }
}

/// Nothing is feasible, and some evaluations return NaN.
struct Hopeless;

impl Problem for Hopeless {
    fn objective_names(&self) -> Vec<String> {
        vec!["f".into(), "g".into()]
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        if x[0] < 0.5 {
            Evaluation::Feasible(vec![f64::NAN, 1.0])
        } else {
            Evaluation::Infeasible {
                violation: f64::NAN,
                reason: "never".into(),
            }
        }
    }
}

#[test]
fn an_all_infeasible_problem_ends_without_a_best_and_without_a_panic() {
    let enc = unit_vars(2, 8);
    for method in [Method::Ga, Method::Nsga2] {
        let s = Settings {
            method,
            population: 8,
            generations: 5,
            ..Settings::default()
        };
        let r = optimize(&Hopeless, &enc, &s, &NoProgress).unwrap();
        assert!(r.best.is_none());
        assert!(r.archive.is_empty() && r.front.is_empty());
        assert!(r
            .history
            .iter()
            .all(|h| h.feasible == 0 && h.best.is_none()));
        assert!(r
            .final_population
            .iter()
            .all(|i| i.evaluation.violation() == 1.0));
    }
}

#[test]
fn bad_settings_are_errors_naming_the_setting() {
    let (p, enc) = sphere_setup();
    let cases: Vec<(Settings, &str)> = vec![
        (
            Settings {
                population: 1,
                ..Settings::default()
            },
            "population",
        ),
        (
            Settings {
                generations: 0,
                ..Settings::default()
            },
            "generations",
        ),
        (
            Settings {
                mutation_probability: 1.5,
                ..Settings::default()
            },
            "mutation_probability",
        ),
        (
            Settings {
                crossover_probability: -0.1,
                ..Settings::default()
            },
            "crossover_probability",
        ),
        (
            Settings {
                tournament_size: 0,
                ..Settings::default()
            },
            "tournament_size",
        ),
        (
            Settings {
                convergence_tolerance: Some(-1.0),
                ..Settings::default()
            },
            "convergence_tolerance",
        ),
        (
            Settings {
                objective_weights: vec![1.0, 2.0],
                ..Settings::default()
            },
            "weights",
        ),
    ];
    for (s, key) in cases {
        let e = optimize(&p, &enc, &s, &NoProgress).unwrap_err().to_string();
        assert!(e.contains(key), "{e}");
    }
}

fn bits_of(r: &RunResult) -> Vec<u64> {
    let mut v = Vec::new();
    for h in &r.history {
        v.extend([h.unique_evaluations as u64, h.feasible as u64]);
        v.extend(
            [h.best, h.mean, h.best_so_far]
                .iter()
                .map(|x| x.map_or(u64::MAX, f64::to_bits)),
        );
    }
    for set in [&r.archive, &r.front, &r.final_population] {
        for i in set.iter() {
            v.extend(i.x.iter().map(|x| x.to_bits()));
            v.extend(
                i.evaluation
                    .objectives()
                    .unwrap_or(&[])
                    .iter()
                    .map(|x| x.to_bits()),
            );
        }
    }
    v
}

#[test]
fn results_are_bit_identical_for_one_and_two_threads() {
    let enc = unit_vars(5, 12);
    for method in [Method::Ga, Method::Nsga2] {
        let s = Settings {
            method,
            population: 40,
            generations: 40,
            weighting: Weighting::Random,
            seed: 42,
            ..Settings::default()
        };
        let run = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            pool.install(|| optimize(&Zdt1, &enc, &s, &NoProgress).unwrap())
        };
        let (one, two) = (run(1), run(2));
        assert_eq!(bits_of(&one), bits_of(&two), "{method:?}");
        assert_eq!(one.unique_evaluations, two.unique_evaluations);
        // A different seed gives a different run.
        let other = optimize(
            &Zdt1,
            &enc,
            &Settings {
                seed: 43,
                ..s.clone()
            },
            &NoProgress,
        )
        .unwrap();
        assert_ne!(bits_of(&one), bits_of(&other));
    }
}
