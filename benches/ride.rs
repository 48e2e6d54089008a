//! Ride speed targets (issue 3): one exact half-car step (8 states, 2
//! inputs) <= 40 ns; the whole `scenarios/paper.toml` run <= 3 s wall.
//! Issue 9: one nonlinear half-car RK4 step with two tabulated corners
//! <= 150 ns; `scenarios/paper-coil-nonlinear.toml` <= 3x paper.toml.
//! Issue 18: one exact full-car step (14 states, 4 inputs) <= 80 ns; a
//! 120 s full-car run <= 3x the half car's of the same settings; 20 km of
//! two-track road <= 0.2 s.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::SVector;
use ridesim::simulate::ExactStepper;
use ridesim::vehicle::{FullCar, HalfCar, QuarterCar, StateSpace};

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
    let ss = StateSpace::from_model(&FullCar::check_values_car().linear_model()).unwrap();
    let mut full = ExactStepper::<14, 4, 15>::new(&ss, 0.001).unwrap();
    c.bench_function("full_car_exact_step", |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            let q = (k & 1023) as f64 * 1e-5;
            full.step_fixed(black_box(&SVector::<f64, 4>::new(q, -q, 0.5 * q, q)));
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
    // The full car of the same settings (120 s at 1 ms, 80 km/h), against
    // the half car's 120 s.
    let full_path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/full-car.toml");
    let full = parse_scenario(&std::fs::read_to_string(&full_path).unwrap(), &full_path).unwrap();
    let half = parse_scenario(&std::fs::read_to_string(&path).unwrap(), &path).unwrap();
    group.bench_function("half_car_80kmh_120s", |b| {
        b.iter(|| run_speed(&half, 80.0, &mut NoHistory, &NoProgress).unwrap())
    });
    group.bench_function("full_car_80kmh_120s", |b| {
        b.iter(|| run_speed(&full, 80.0, &mut NoHistory, &NoProgress).unwrap())
    });
    // 20 km of isotropic two-track class C road on the 1 cm grid.
    group.bench_function("two_track_road_20km_1cm", |b| {
        use ridesim::road::{CorrelatedTracks, TrackCoherence, TrackGenerator};
        b.iter(|| {
            let mut g =
                CorrelatedTracks::new(256e-6, 0.01, 1, &[0.75, -0.75], TrackCoherence::Isotropic)
                    .unwrap();
            g.start_at_index(0);
            let mut row = [0.0; 2];
            let mut sum = 0.0;
            for _ in 0..2_000_000 {
                g.next_samples(&mut row);
                sum += row[0];
            }
            black_box(sum)
        })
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
        b.iter(|| {
            run_scenario(
                &scenario,
                out.path(),
                &NoProgress,
                &ridesim::io::Provenance::new("bench", Vec::new(), Vec::new()),
            )
            .unwrap()
        })
    });
    group.finish();
}

/// A tabulated corner of `file` carrying `w` (N): the coil of
/// paper-coil.toml, its default free length, paper-coil-nonlinear's
/// digressive damper and stops.
fn tabulated_corner(file: &str, w: f64) -> ridesim::vehicle::nonlinear::Suspension {
    use ridesim::config::design::load_design;
    use ridesim::kinematics::{CornerTable, Linkage};
    use ridesim::vehicle::curve::Curve;
    use ridesim::vehicle::nonlinear::{CoilOverCorner, Stop, Suspension};
    use std::sync::Arc;
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let linkage = Linkage::new(&load_design(root.join(file)).unwrap()).unwrap();
    let t = Arc::new(CornerTable::tabulate(&linkage, None).unwrap());
    let coil = 28557.666277356893;
    let damper = Curve::damper(
        "damper_curve",
        &[
            (-1.0, -1320.0),
            (-0.3, -690.0),
            (-0.1, -390.0),
            (0.0, 0.0),
            (0.1, 130.0),
            (0.3, 230.0),
            (1.0, 440.0),
        ],
    )
    .unwrap();
    let bump = Curve::stop(
        "bump_stop_curve",
        &[
            (0.0, 0.0),
            (5.0, 300.0),
            (10.0, 1000.0),
            (15.0, 2500.0),
            (20.0, 5500.0),
            (25.0, 10000.0),
        ],
    )
    .unwrap();
    let rebound = Curve::stop(
        "rebound_stop_curve",
        &[(0.0, 0.0), (5.0, 2000.0), (10.0, 8000.0)],
    )
    .unwrap();
    Suspension::CoilOver(CoilOverCorner {
        spring_free_length_mm: CoilOverCorner::default_free_length_mm(&t, coil, w).unwrap(),
        table: t,
        coil_spring_rate_n_per_m: coil,
        damper,
        bump_stop: Some(Stop {
            length_mm: 335.0,
            curve: bump,
        }),
        rebound_stop: Some(Stop {
            length_mm: 412.0,
            curve: rebound,
        }),
    })
}

/// A wheel of the nonlinear model through [`tabulated_corner`] (Table 4's
/// unsprung mass and tyre): at `(x, y)` from the CG, `behind` the front
/// axle, carrying `w`.
fn tabulated_wheel(
    axle: ridesim::kinematics::Axle,
    side: Option<ridesim::vehicle::Side>,
    file: &str,
    (arm_m, lateral_m): (f64, f64),
    behind: f64,
    w: f64,
) -> ridesim::vehicle::nonlinear::NonlinearAxle {
    ridesim::vehicle::nonlinear::NonlinearAxle {
        axle,
        unsprung_mass_kg: 36.0,
        tyre_rate_n_per_m: 160000.0,
        static_sprung_load_n: w,
        arm_m,
        behind_front_axle_m: behind,
        lateral_m,
        side,
        suspension: tabulated_corner(file, w),
    }
}

const FRONT_DESIGN: &str = "scenarios/designs/paper-original.toml";
const REAR_DESIGN: &str = "tests/data/designs/rear.toml";

/// The paper half car (Table 4) with both axles through tabulated corners:
/// front scenarios/designs/paper-original.toml, rear
/// tests/data/designs/rear.toml (the same corner with a toe link).
fn two_corner_model() -> ridesim::vehicle::nonlinear::NonlinearModel {
    use ridesim::kinematics::Axle;
    use ridesim::vehicle::nonlinear::{Body, NonlinearModel};
    use ridesim::vehicle::GRAVITY_M_S2;
    let (m, a, b) = (480.0, 1.2, 1.3);
    let w = m * GRAVITY_M_S2 / (a + b);
    NonlinearModel::new(
        Body::Half {
            sprung_mass_kg: m,
            pitch_inertia_kg_m2: m * a * b,
        },
        vec![
            tabulated_wheel(Axle::Front, None, FRONT_DESIGN, (a, 0.0), 0.0, w * b),
            tabulated_wheel(Axle::Rear, None, REAR_DESIGN, (-b, 0.0), a + b, w * a),
        ],
    )
    .unwrap()
}

/// The full car of two such half cars side by side (CONVENTIONS §9): all
/// four corners tabulated (the left ones the mirror images, on the same
/// tables), tracks 1.5 m, I_x 2 m (0.75 m)^2 = 540 kg m^2, bars 12000 /
/// 4000 N/m.
fn four_corner_model() -> ridesim::vehicle::nonlinear::NonlinearModel {
    use ridesim::vehicle::nonlinear::{AntiRollBar, Body, NonlinearModel};
    use ridesim::vehicle::{Corner, Seat, GRAVITY_M_S2};
    let (m, a, b, t) = (960.0, 1.2, 1.3, 1.5);
    let w = 0.5 * m * GRAVITY_M_S2 / (a + b);
    let wheels = Corner::ALL
        .iter()
        .map(|c| {
            let y = c.side.sign() * 0.5 * t;
            match c.axle {
                ridesim::kinematics::Axle::Front => {
                    tabulated_wheel(c.axle, Some(c.side), FRONT_DESIGN, (a, y), 0.0, w * b)
                }
                ridesim::kinematics::Axle::Rear => {
                    tabulated_wheel(c.axle, Some(c.side), REAR_DESIGN, (-b, y), a + b, w * a)
                }
            }
        })
        .collect();
    let bar = |left, rate_n_per_m| AntiRollBar {
        left,
        right: left + 1,
        rate_n_per_m,
    };
    NonlinearModel::new(
        Body::Full {
            sprung_mass_kg: m,
            pitch_inertia_kg_m2: m * a * b,
            roll_inertia_kg_m2: m * 0.25 * t * t,
            seat: Seat::default(),
        },
        wheels,
    )
    .unwrap()
    .with_anti_roll_bars(vec![bar(0, 12000.0), bar(2, 4000.0)])
    .unwrap()
}

/// One RK4 step of the nonlinear half car (four derivative evaluations,
/// two table look-ups, damper and stop curves each): target <= 150 ns. The
/// road is a +-10 mm triangle wave per axle so that the travel sweeps the
/// table (stops included) rather than sitting in one cell.
fn bench_nonlinear_step(c: &mut Criterion) {
    use ridesim::simulate::nonlinear::Rk4Stepper;
    let model = two_corner_model();
    let x0 = model.static_state(&[0.0, 0.0]);
    let mut stepper = Rk4Stepper::<8>::new(&model, &x0, 0.001);
    let mut k = 0u32;
    let road = |k: u32| {
        let p = (k % 400) as f64;
        0.01 * (if p < 200.0 { p } else { 400.0 - p } / 100.0 - 1.0)
    };
    c.bench_function("nonlinear_half_car_rk4_step", |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            let (q0, q1) = (road(k), road(k + 1));
            let u0 = [q0, road(k.wrapping_add(225))];
            let u1 = [q1, road(k.wrapping_add(226))];
            let um = [0.5 * (u0[0] + u1[0]), 0.5 * (u0[1] + u1[1])];
            stepper
                .step(black_box(&u0), black_box(&um), black_box(&u1))
                .unwrap();
            black_box(stepper.state()[0])
        })
    });
    // The full car: four tabulated corners, bars; target <= 300 ns. The
    // left and the right track +-10 mm triangle waves out of phase.
    let full = four_corner_model();
    let x0 = full.static_state(&[0.0; 4]);
    let mut full_stepper = Rk4Stepper::<14>::new(&full, &x0, 0.001);
    c.bench_function("nonlinear_full_car_rk4_step", |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            let q = |k: u32| road(k);
            let u0 = [
                q(k),
                q(k.wrapping_add(137)),
                q(k.wrapping_add(225)),
                q(k.wrapping_add(362)),
            ];
            let u1 = [
                q(k + 1),
                q(k.wrapping_add(138)),
                q(k.wrapping_add(226)),
                q(k.wrapping_add(363)),
            ];
            let um = [
                0.5 * (u0[0] + u1[0]),
                0.5 * (u0[1] + u1[1]),
                0.5 * (u0[2] + u1[2]),
                0.5 * (u0[3] + u1[3]),
            ];
            full_stepper
                .step(black_box(&u0), black_box(&um), black_box(&u1))
                .unwrap();
            black_box(full_stepper.state()[0])
        })
    });
    let mut dx = [0.0; 8];
    let x = *stepper.state();
    c.bench_function("nonlinear_half_car_derivative", |b| {
        b.iter(|| {
            model
                .derivative(black_box(&x), black_box(&[0.001, -0.002]), &mut dx)
                .unwrap();
            black_box(dx[4])
        })
    });
}

/// The whole-process comparison of issue 9: `ridesim run
/// scenarios/paper-coil-nonlinear.toml` against `ridesim run
/// scenarios/paper.toml` as the command runs them (both speeds, 120 s at
/// 1 ms, every CSV, FRF and PNG written to a temporary folder); target
/// nonlinear <= 3x paper.toml.
fn bench_nonlinear_scenario(c: &mut Criterion) {
    use ridesim::config::scenario::load_scenario;
    use ridesim::progress::NoProgress;
    use ridesim::report::run_scenario;
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut group = c.benchmark_group("nonlinear_scenario");
    group.sample_size(10);
    for name in ["paper", "paper-coil-nonlinear", "full-car-nonlinear"] {
        let scenario = load_scenario(&root.join(format!("scenarios/{name}.toml"))).unwrap();
        let out = tempfile::tempdir().unwrap();
        group.bench_function(format!("run_scenarios_{name}_toml"), |b| {
            b.iter(|| {
                run_scenario(
                    &scenario,
                    out.path(),
                    &NoProgress,
                    &ridesim::io::Provenance::new("bench", Vec::new(), Vec::new()),
                )
                .unwrap()
            })
        });
    }
    group.finish();
}

criterion_group!(
    benches,
    bench_steps,
    bench_run,
    bench_paper_scenario,
    bench_nonlinear_step,
    bench_nonlinear_scenario
);
criterion_main!(benches);
