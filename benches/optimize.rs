//! Speed of the hardpoint optimization (issue 4): one design evaluation
//! (decode, bump sweep of 61 points, steer sweep, objectives), one GA
//! generation of 100 designs, and the paper-scale run (population 100 x 200
//! generations, target <= 2 s wall on 2 cores); and the same on the ride
//! objectives of scenarios/optimize-ride.toml (issue 10: one evaluation at
//! most 3x the paper's, the paper-scale GA <= 3 s).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use ridesim::config::design::load_design;
use ridesim::config::optimize::load_study_config;
use ridesim::optimize::config::StudyConfig;
use ridesim::optimize::suspension::{optimize_design, SuspensionProblem};
use ridesim::optimize::{optimize, Problem};
use ridesim::progress::NoProgress;

fn benches(c: &mut Criterion) {
    let design = load_design("scenarios/designs/paper-original.toml").expect("paper design");
    let config = StudyConfig::paper();
    let problem = SuspensionProblem::new(&design, &config).expect("problem");
    let x: Vec<f64> = problem
        .encoding()
        .variables()
        .iter()
        .map(|v| 0.5 * (v.min + v.max) + 0.3)
        .collect();
    c.bench_function(
        "one design evaluation (bump 61 + steer 25 points, 2 objectives)",
        |b| b.iter(|| black_box(problem.evaluate(black_box(&x)))),
    );

    let mut one = config.settings.clone();
    one.generations = 1;
    c.bench_function("one GA generation: 100 new designs (parallel)", |b| {
        b.iter(|| black_box(optimize(&problem, problem.encoding(), &one, &NoProgress).unwrap()))
    });

    let ride_config = load_study_config("scenarios/optimize-ride.toml").expect("ride config");
    let ride_problem = SuspensionProblem::new(&design, &ride_config).expect("ride problem");
    c.bench_function(
        "one design evaluation on ride objectives (sweeps + 2 speeds x 10 nodes)",
        |b| b.iter(|| black_box(ride_problem.evaluate(black_box(&x)))),
    );

    let mut group = c.benchmark_group("paper-scale");
    group.sample_size(10);
    group.bench_function("GA population 100 x 200 generations", |b| {
        b.iter(|| black_box(optimize_design(&design, &config, &NoProgress).unwrap()))
    });
    group.bench_function(
        "GA population 100 x 200 generations, ride objectives",
        |b| b.iter(|| black_box(optimize_design(&design, &ride_config, &NoProgress).unwrap())),
    );
    group.finish();
}

criterion_group!(optimize_benches, benches);
criterion_main!(optimize_benches);
