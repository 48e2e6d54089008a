//! Ride speed targets (issue 3): one exact half-car step (8 states, 2
//! inputs) <= 40 ns; the whole `scenarios/paper.toml` run <= 3 s wall.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::SVector;
use ridesim::simulate::ExactStepper;
use ridesim::vehicle::{HalfCar, QuarterCar, StateSpace};

fn bench_steps(c: &mut Criterion) {
    let ss = StateSpace::from_model(&HalfCar::paper().linear_model()).unwrap();
    let mut half = ExactStepper::<8, 2, 6>::new(&ss, 0.001).unwrap();
    let mut k = 0u32;
    c.bench_function("half_car_exact_step", |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            let q = (k & 1023) as f64 * 1e-5;
            half.step_fixed(black_box(&SVector::<f64, 2>::new(q, -q)));
        })
    });
    c.bench_function("half_car_exact_step_and_outputs", |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            let q = (k & 1023) as f64 * 1e-5;
            half.step_fixed(black_box(&SVector::<f64, 2>::new(q, -q)));
            black_box(half.outputs_fixed())
        })
    });
    let ss = StateSpace::from_model(&QuarterCar::paper().linear_model()).unwrap();
    let mut quarter = ExactStepper::<4, 1, 3>::new(&ss, 0.001).unwrap();
    c.bench_function("quarter_car_exact_step", |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            let q = (k & 1023) as f64 * 1e-5;
            quarter.step_fixed(black_box(&SVector::<f64, 1>::new(q)));
        })
    });
}

/// The whole streaming loop per step (road, delay line, step, outputs,
/// statistics, Wk, Welch), without file output: 10 s of the paper car at
/// 80 km/h.
fn bench_run(c: &mut Criterion) {
    use ridesim::config::scenario::parse_scenario;
    use ridesim::progress::NoProgress;
    use ridesim::simulate::run::{run_speed, NoHistory};
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/paper.toml");
    let text = std::fs::read_to_string(&path)
        .unwrap()
        .replace("duration_s = 120.0", "duration_s = 10.0")
        .replace("segment_s = 20.0", "segment_s = 5.0");
    let scenario = parse_scenario(&text, &path).unwrap();
    let mut group = c.benchmark_group("paper_run");
    group.sample_size(10);
    group.bench_function("half_car_80kmh_10s_10000_steps", |b| {
        b.iter(|| run_speed(&scenario, 80.0, &mut NoHistory, &NoProgress).unwrap())
    });
    group.finish();
}

/// The wall-time target (<= 3 s): `ridesim run scenarios/paper.toml`
/// as the command does it, two speeds of 120 s at 1 ms with every CSV,
/// FRF and PNG written (to a temporary folder).
fn bench_paper_scenario(c: &mut Criterion) {
    use ridesim::config::scenario::load_scenario;
    use ridesim::progress::NoProgress;
    use ridesim::report::run_scenario;
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/paper.toml");
    let scenario = load_scenario(&path).unwrap();
    let out = tempfile::tempdir().unwrap();
    let mut group = c.benchmark_group("paper_scenario");
    group.sample_size(10);
    group.bench_function("run_scenarios_paper_toml_all_outputs", |b| {
        b.iter(|| run_scenario(&scenario, out.path(), &NoProgress).unwrap())
    });
    group.finish();
}

criterion_group!(benches, bench_steps, bench_run, bench_paper_scenario);
criterion_main!(benches);
