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
fn ga_finds_the_sphere_minimum_to_the_grid_resolution() {
    // The encoding's grid spacing is 10/255 = 0.0392; the best grid point is
    // within half a step of the centre in each coordinate. The GA must find
    // it: every coordinate of its best design within one step of the centre.
    let (p, enc) = sphere_setup();
    let s = Settings {
        population: 60,
        generations: 150,
        convergence_tolerance: None,
        seed: 5,
        ..Settings::default()
    };
    let r = optimize(&p, &enc, &s, &NoProgress).unwrap();
    let best = r.best.as_ref().unwrap();
    let step = enc.variables()[0].resolution();
    for (x, c) in best.x.iter().zip(&p.centre) {
        assert!((x - c).abs() <= step, "x = {x}, centre {c}, step {step}");
    }
    // The exact grid optimum has objective sum of the squared rounding errors.
    let grid_opt = enc.decode(&enc.encode_nearest(&p.centre));
    let f_opt: f64 = grid_opt
        .iter()
        .zip(&p.centre)
        .map(|(a, c)| (a - c).powi(2))
        .sum();
    let f_best = best.evaluation.objectives().unwrap()[0];
    assert!(
        f_best <= f_opt + 3.0 * step * step,
        "{f_best} vs grid optimum {f_opt}"
    );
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

#[test]
fn nsga2_front_is_close_to_the_zdt1_front() {
    // True front: f2 = 1 - sqrt(f1); its hypervolume with reference (1, 1)
    // is the integral of sqrt(f1) over 0..1 = 2/3.
    let enc = unit_vars(5, 12);
    let s = Settings {
        method: Method::Nsga2,
        population: 60,
        generations: 150,
        seed: 3,
        ..Settings::default()
    };
    let r = optimize(&Zdt1, &enc, &s, &NoProgress).unwrap();
    assert!(r.front.len() >= 20, "front of {}", r.front.len());
    let pts = front_points(&r.front);
    let max_gap = pts
        .iter()
        .map(|p| p[1] - (1.0 - p[0].sqrt()))
        .fold(0.0, f64::max);
    assert!(
        max_gap < 0.05,
        "front points are within 0.05 of the true front: {max_gap}"
    );
    let hv = hypervolume_2d(&pts, [1.0, 1.0]);
    assert!(
        hv > 0.62 && hv < 2.0 / 3.0,
        "hypervolume {hv} (ideal 0.6667)"
    );
    let hv_archive = hypervolume_2d(&front_points(&r.archive), [1.0, 1.0]);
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

#[test]
fn ga_with_random_weights_also_approaches_the_zdt1_front() {
    // The paper's random weights scatter the search along the front (a
    // convex front is reachable by weighted sums); its archive must reach
    // 95 % of the ideal hypervolume 2/3 (measured 0.651 for seed 3).
    let enc = unit_vars(5, 12);
    let s = Settings {
        population: 60,
        generations: 150,
        convergence_tolerance: None,
        seed: 3,
        ..Settings::default()
    };
    let r = optimize(&Zdt1, &enc, &s, &NoProgress).unwrap();
    let hv = hypervolume_2d(&front_points(&r.archive), [1.0, 1.0]);
    assert!(hv > 0.63, "GA archive hypervolume {hv}");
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
