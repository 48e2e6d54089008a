//! The nonlinear ride model (CONVENTIONS §7) against physics: small motion
//! against the linear model, static equilibrium, energy conservation and
//! the energy's forces, the stops and the unilateral tyre, a run leaving
//! its table, and the step rule for a stiff stop.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use ridesim::config::design::load_design;
use ridesim::config::scenario::{parse_scenario, ScenarioError};
use ridesim::kinematics::{Axle, CornerTable, Linkage};
use ridesim::progress::NoProgress;
use ridesim::simulate::nonlinear::Rk4Stepper;
use ridesim::simulate::run::{run_speed, MemoryHistory, NoHistory};
use ridesim::simulate::{RideSetup, RunError};
use ridesim::vehicle::curve::Curve;
use ridesim::vehicle::nonlinear::{
    Body, CoilOverCorner, NonlinearAxle, NonlinearModel, Stop, Suspension,
};
use ridesim::vehicle::{Channel, GRAVITY_M_S2};

/// paper-coil.toml's coil and damper (CONVENTIONS §7 / its comment): the
/// full wheel rate 16000 N/m and the wheel damping 1400 N s/m at the
/// design position of paper-original.
const COIL: f64 = 28557.666277356893;
const DAMPER: f64 = 2521.723785230251;

fn project() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// A path inside scenarios/, so that `designs/...` resolves.
fn scenario_path() -> PathBuf {
    project().join("scenarios/ride-nonlinear-test.toml")
}

/// The paper half car (Table 4) with its front coupled to paper-original:
/// `dynamics`, extra `[vehicle.front]` lines, the `[road]` table, one speed.
fn scenario_text(
    dynamics: &str,
    front: &str,
    road: &str,
    speed_kmh: f64,
    duration_s: f64,
    step_s: f64,
    output_step_s: f64,
) -> String {
    format!(
        r#"name = "ride-nonlinear-test"
model = "half-car"
dynamics = "{dynamics}"
speeds_kmh = [{speed_kmh:?}]
duration_s = {duration_s:?}
step_s = {step_s:?}
output_step_s = {output_step_s:?}
seed = 3

[vehicle]
sprung_mass_kg = 480.0
cg_to_front_axle_m = 1.2
cg_to_rear_axle_m = 1.3
unsprung_mass_kg = 36.0
tyre_rate_n_per_m = 160000.0
spring_rate_n_per_m = 16000.0
damping_n_s_per_m = 1400.0

[vehicle.front]
design = "designs/paper-original.toml"
coil_spring_rate_n_per_m = {COIL:?}
{front}

[road]
{road}

[frf]
segment_s = 5.0
max_frequency_hz = 30.0
"#
    )
}

fn parse(text: &str) -> RideSetup {
    parse_scenario(text, &scenario_path()).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

/// paper-coil-nonlinear.toml's stops (met at 335 mm and 412 mm).
const STOPS: &str = r#"bump_stop_length_mm = 335.0
bump_stop_curve = [[0.0, 0.0], [5.0, 300.0], [10.0, 1000.0], [15.0, 2500.0], [20.0, 5500.0], [25.0, 10000.0]]
rebound_stop_length_mm = 412.0
rebound_stop_curve = [[0.0, 0.0], [5.0, 2000.0], [10.0, 8000.0]]"#;

fn linear_damper() -> String {
    format!("damper_rate_n_s_per_m = {DAMPER:?}")
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

// ---------------------------------------------------------------- 1

/// Runs the linear and the nonlinear model of the same scenario; returns
/// (rms body accel, rms front travel) of each.
fn linear_and_nonlinear(road: &str, speed_kmh: f64) -> [(f64, f64); 2] {
    ["linear", "nonlinear"].map(|d| {
        let s = parse(&scenario_text(
            d,
            &linear_damper(),
            road,
            speed_kmh,
            20.0,
            0.001,
            0.01,
        ));
        let r = run_speed(&s, speed_kmh, &mut NoHistory, &NoProgress).unwrap();
        (
            r.output_rms_of(Channel::BodyAccel).unwrap(),
            r.output_rms_of(Channel::Travel(Axle::Front)).unwrap(),
        )
    })
}

/// On a 1 mm sine and on an ISO 8608 class A road the nonlinear half car
/// (front through paper-original's tables, linear damper, default free
/// length, no stops) and the linear model with the full wheel rate
/// k_coil MR0^2 + F_s0 dMR/ds = 16000 N/m agree within 0.2 % in rms body
/// acceleration and rms front travel. The linearization is exact to first
/// order: the residual is second order in the travel, of relative size
/// about (dMR/ds) |s| / MR0 = 0.0443/m x 1 mm / 0.745 = 6e-5 on the sine
/// (and, on class A's ~5 mm rms road, travels of a few mm: ~3e-4 at
/// most). What is measured is mostly numerical, and from the linear side:
/// its exact stepper holds the road linearly between steps, which passes a
/// sine of omega at sinc^2(omega h / 2) ~ 1 - (omega h)^2 / 12 of its
/// amplitude: 4.1e-4 at 11.1 Hz, 4.7e-6 at 1.2 Hz (measured: 4.06e-4 and
/// 5.4e-6; a 4x finer road grid changes neither), while RK4 reads the road
/// at its stage times ((omega h)^4 / 120 ~ 2e-7 at wheel hop).
/// Sines: 9.26 m at 40 km/h (11.11 m/s) is 1.2 Hz (the body's heave and
/// pitch modes, 1.0-1.3 Hz); 1.25 m at 50 km/h is 11.1 Hz (wheel hop),
/// two whole wavelengths between the axles so that front and rear add (at
/// 2.5 wavelengths they cancel in the heave acceleration, leaving a
/// residual of 1e-3 of either axle's force that magnifies every relative
/// difference a thousandfold).
#[test]
fn small_motion_matches_the_linear_model_within_0_2_percent() {
    let cases = [
        (
            "kind = \"sine\"\namplitude_m = 0.001\nwavelength_m = 9.26",
            40.0,
        ),
        (
            "kind = \"sine\"\namplitude_m = 0.001\nwavelength_m = 1.25",
            50.0,
        ),
        ("kind = \"iso8608\"\nclass = \"A\"", 60.0),
    ];
    for (road, v) in cases {
        let [(al, tl), (an, tn)] = linear_and_nonlinear(road, v);
        let (ea, et) = (rel(an, al), rel(tn, tl));
        eprintln!(
            "{road:?} at {v} km/h: body accel rms {al:.6e} linear, {an:.6e} nonlinear ({ea:.2e}); front travel rms {tl:.6e}, {tn:.6e} ({et:.2e})"
        );
        assert!(al > 0.0 && tl > 0.0);
        assert!(ea < 2e-3, "{road}: body accel rms off by {ea:.3e}");
        assert!(et < 2e-3, "{road}: front travel rms off by {et:.3e}");
    }
}

// ---------------------------------------------------------------- 2

/// Steps `model` `steps` times at `h` on road 0 from `x0`; returns the
/// largest deviation of any coordinate (m, rad, m/s, rad/s) from `x0`.
fn max_drift(model: &NonlinearModel, x0: &[f64], h: f64, steps: usize) -> f64 {
    let road = [0.0, 0.0];
    let mut st = Rk4Stepper::<8>::new(model, x0, h);
    let mut worst = 0.0f64;
    for _ in 0..steps {
        st.step(&road, &road, &road).unwrap();
        for (x, x0) in st.state().iter().zip(x0) {
            worst = worst.max((x - x0).abs());
        }
    }
    worst
}

/// The static travel by a bisection written here: MR(s) F_s(s) = W,
/// F_s = k_coil (L_free - L(s)) (mm -> m), over [lo, hi] (m).
fn bisect_static_travel(c: &CoilOverCorner, w: f64, mut lo: f64, mut hi: f64) -> f64 {
    let g = |s: f64| {
        let (l, mr) = c.table.length_and_motion_ratio(1e3 * s).unwrap();
        mr * c.coil_spring_rate_n_per_m * 1e-3 * (c.spring_free_length_mm - l) - w
    };
    let glo = g(lo);
    assert!(glo * g(hi) < 0.0, "no sign change");
    for _ in 0..100 {
        let m = 0.5 * (lo + hi);
        if g(m) * glo > 0.0 {
            lo = m;
        } else {
            hi = m;
        }
    }
    0.5 * (lo + hi)
}

/// On a flat road (q = 0) the car released in its static state stays there
/// to 1e-9 in every coordinate over 10 s at 1 ms: the static state is an
/// exact equilibrium of the derivative (all forces cancel to rounding,
/// ~1e-12 N, a drift of ~1e-14 m), with the default free length (static
/// travel 0, the spring alone holds W = 480 g 1.3/2.5 = 2447.74 N at s = 0)
/// and with a free length 5 mm longer (the spring pushes the body up: a
/// static travel of about -5 mm / MR0 = -6.7 mm, solved by the model and
/// checked here by an independent bisection to 1e-9 mm).
#[test]
fn the_static_state_is_an_equilibrium_on_a_flat_road() {
    let default = parse(&scenario_text(
        "nonlinear",
        &format!("{}\n{STOPS}", linear_damper()),
        "kind = \"sine\"\namplitude_m = 0.0\nwavelength_m = 10.0",
        40.0,
        10.0,
        0.001,
        0.01,
    ));
    let model = default.nonlinear_model().unwrap();
    // 0 to rounding: the bisection stops where MR F_s - W changes sign,
    // within a few 1e-16 m of the design position.
    assert!(
        model.static_travel_m()[0].abs() < 1e-12,
        "{:?}",
        model.static_travel_m()
    );
    assert_eq!(model.static_travel_m()[1], 0.0);
    let x0 = model.static_state(&[0.0, 0.0]);
    assert!(x0.iter().all(|v| v.abs() < 1e-12), "{x0:?}");
    let drift = max_drift(&model, &x0, 0.001, 10_000);
    eprintln!("default free length: drift {drift:.3e}");
    assert!(drift < 1e-9, "{drift}");

    let Suspension::CoilOver(c) = &model.axles[0].suspension else {
        panic!("the front is coupled")
    };
    let free = c.spring_free_length_mm + 5.0;
    let longer = parse(&scenario_text(
        "nonlinear",
        &format!(
            "{}\n{STOPS}\nspring_free_length_mm = {free:?}",
            linear_damper()
        ),
        "kind = \"sine\"\namplitude_m = 0.0\nwavelength_m = 10.0",
        40.0,
        10.0,
        0.001,
        0.01,
    ));
    let model = longer.nonlinear_model().unwrap();
    let Suspension::CoilOver(c) = &model.axles[0].suspension else {
        panic!("the front is coupled")
    };
    let w = model.axles[0].static_sprung_load_n;
    assert!((w - 480.0 * GRAVITY_M_S2 * 1.3 / 2.5).abs() < 1e-9);
    let s_bisect = bisect_static_travel(c, w, -0.030, 0.0);
    let s_model = model.static_travel_m()[0];
    eprintln!("free length +5 mm: static travel {s_model:.12} m (bisection {s_bisect:.12})");
    assert!((-0.0075..-0.006).contains(&s_model), "{s_model}");
    assert!((s_model - s_bisect).abs() < 1e-12, "{s_model} {s_bisect}");
    assert_eq!(model.static_travel_m()[1], 0.0);
    let x0 = model.static_state(&[0.0, 0.0]);
    // The front body point sits 6.7 mm above the design position.
    assert!((x0[0] + 1.2 * x0[1] + s_model).abs() < 1e-15);
    let drift = max_drift(&model, &x0, 0.001, 10_000);
    eprintln!("free length +5 mm: drift {drift:.3e}");
    assert!(drift < 1e-9, "{drift}");
}

// ---------------------------------------------------------------- 3

fn table(design: &str) -> Arc<CornerTable> {
    let linkage = Linkage::new(&load_design(project().join(design)).unwrap()).unwrap();
    Arc::new(CornerTable::tabulate(&linkage, None).unwrap())
}

/// The paper half car with both axles tabulated (front paper-original,
/// rear tests/data/designs/rear.toml, the same corner as a rear toe-link
/// one), coil COIL, default free lengths, damper `damper`, `stops`.
fn two_corner_model(damper: Curve, stops: bool) -> NonlinearModel {
    let (m, a, b) = (480.0, 1.2, 1.3);
    let loads = [
        m * GRAVITY_M_S2 * b / (a + b),
        m * GRAVITY_M_S2 * a / (a + b),
    ];
    let corner = |t: Arc<CornerTable>, w: f64| {
        let free = CoilOverCorner::default_free_length_mm(&t, COIL, w).unwrap();
        CoilOverCorner {
            table: t,
            coil_spring_rate_n_per_m: COIL,
            spring_free_length_mm: free,
            damper: damper.clone(),
            bump_stop: stops.then(|| Stop {
                length_mm: 335.0,
                curve: Curve::stop(
                    "b",
                    &[(0.0, 0.0), (5.0, 300.0), (10.0, 1000.0), (25.0, 10000.0)],
                )
                .unwrap(),
            }),
            rebound_stop: stops.then(|| Stop {
                length_mm: 412.0,
                curve: Curve::stop("r", &[(0.0, 0.0), (5.0, 2000.0), (10.0, 8000.0)]).unwrap(),
            }),
        }
    };
    let axle = |axle, arm_m, behind, t, w| NonlinearAxle {
        axle,
        unsprung_mass_kg: 36.0,
        tyre_rate_n_per_m: 160000.0,
        static_sprung_load_n: w,
        arm_m,
        behind_front_axle_m: behind,
        lateral_m: 0.0,
        side: None,
        suspension: Suspension::CoilOver(corner(t, w)),
    };
    NonlinearModel::new(
        Body::Half {
            sprung_mass_kg: m,
            pitch_inertia_kg_m2: m * a * b,
        },
        vec![
            axle(
                Axle::Front,
                a,
                0.0,
                table("scenarios/designs/paper-original.toml"),
                loads[0],
            ),
            axle(
                Axle::Rear,
                -b,
                a + b,
                table("tests/data/designs/rear.toml"),
                loads[1],
            ),
        ],
    )
    .unwrap()
}

/// Without damping (damper Curve::linear(0)) on a fixed road (q = 0) the
/// mechanical energy is conserved: released with the body 20 mm up and
/// pitched 0.01 rad nose up (about 7.8 J above the static state: the front
/// body point 32 mm and the rear 7 mm from equilibrium on the spring and
/// tyre in series, 16000 x 160000 / 176000 = 14545 N/m), the energy stays
/// within 1e-6 of that 7.8 J over 10 s at 1 ms. The table's
/// MR is the exact derivative of its interpolated L, so the spring's work
/// is exact; what remains is RK4's energy error, (ω h)^6 / 72 per step for
/// a mode of ω: for the ~1 J of wheel hop (70 rad/s, ω h = 0.07) about
/// 1.6e-9 per step, ~2e-6 of 7.8 J over 10^4 steps — the wheels start at
/// their quasi-static positions under the displaced body (z_u =
/// k_w / (k_w + k_t) of their body point's displacement), so little
/// energy goes into wheel hop and the bound holds with a margin.
#[test]
fn energy_is_conserved_without_damping() {
    let model = two_corner_model(Curve::linear(0.0), false);
    let road = [0.0, 0.0];
    let x_static = model.static_state(&road);
    let e_static = model.energy_j(&x_static, &road).unwrap();
    let mut x0 = x_static.clone();
    x0[0] += 0.020;
    x0[1] += 0.01;
    let ratio = 16000.0 / (16000.0 + 160000.0);
    x0[2] += ratio * (x0[0] + 1.2 * x0[1]);
    x0[3] += ratio * (x0[0] - 1.3 * x0[1]);
    let e0 = model.energy_j(&x0, &road).unwrap();
    let above = e0 - e_static;
    assert!((7.0..10.0).contains(&above), "{above} J");
    let mut st = Rk4Stepper::<8>::new(&model, &x0, 0.001);
    let mut worst = 0.0f64;
    let mut moved = 0.0f64;
    for _ in 0..10_000 {
        st.step(&road, &road, &road).unwrap();
        let e = model.energy_j(st.state(), &road).unwrap();
        worst = worst.max((e - e0).abs() / above);
        moved = moved.max((st.state()[0] - x0[0]).abs());
    }
    eprintln!("energy above static {above:.6} J, worst relative change {worst:.3e}");
    // It moves (the body travels tens of mm), and keeps its energy.
    assert!(moved > 0.01, "{moved}");
    assert!(worst < 1e-6, "{worst:.3e}");
}

/// energy_j's forces: at rest (velocities 0) E = V(q), and the equations
/// of motion are M q'' = -dV/dq with M = diag(M, I_y, m_u, m_u). So for
/// each position coordinate j, -dE/dq_j (central difference, h = 1e-7 m
/// or rad: truncation ~h^2 V''' and rounding ~1e-16 x 200 J / h, both
/// below 1e-6 N) equals m_j times the derivative's acceleration, to 1e-6
/// of the largest force. Checked with stops, at a state in the bump stop,
/// one in the rebound stop and one with a lifted front tyre.
#[test]
fn energy_forces_match_the_derivative() {
    let model = two_corner_model(Curve::linear(0.0), true);
    let road = [0.0, 0.0];
    let x_static = model.static_state(&road);
    let masses = [480.0, 480.0 * 1.2 * 1.3, 36.0, 36.0];
    let mut states = Vec::new();
    // Front in bump (about 45 mm: into the bump stop at 335 mm).
    let mut x = x_static.clone();
    x[2] += 0.045;
    states.push(x);
    // Front in rebound (about 70 mm: into the rebound stop at 412 mm).
    let mut x = x_static.clone();
    x[0] += 0.05;
    x[1] += 0.02;
    x[2] -= 0.001;
    states.push(x);
    // Front tyre off the ground (wheel 30 mm up from the road: 17.5 mm of
    // static tyre deflection); rear wheel down.
    let mut x = x_static.clone();
    x[0] += 0.04;
    x[2] += 0.03;
    x[3] -= 0.005;
    states.push(x);
    for (k, x) in states.iter().enumerate() {
        let mut dx = [0.0; 8];
        model.derivative(x, &road, &mut dx).unwrap();
        let forces: Vec<f64> = (0..4).map(|j| masses[j] * dx[4 + j]).collect();
        let scale = forces.iter().fold(0.0f64, |m, f| m.max(f.abs()));
        let h = 1e-7;
        for j in 0..4 {
            let mut up = x.clone();
            let mut down = x.clone();
            up[j] += h;
            down[j] -= h;
            let de = (model.energy_j(&up, &road).unwrap() - model.energy_j(&down, &road).unwrap())
                / (2.0 * h);
            let err = (-de - forces[j]).abs();
            eprintln!(
                "state {k} coordinate {j}: -dE/dq {:.6} force {:.6} (err {err:.2e})",
                -de, forces[j]
            );
            assert!(err < 1e-6 * scale, "state {k} coordinate {j}: {err}");
        }
        let f = model.axles[0].coil_over().unwrap();
        let s = x[2] - (x[0] + 1.2 * x[1]);
        let af = f.forces(s, 0.0).unwrap();
        match k {
            0 => assert!(af.bump_stop_n > 0.0, "{af:?}"),
            1 => assert!(af.rebound_stop_n < 0.0, "{af:?}"),
            _ => assert_eq!(model.axles[0].tyre_load_n(0.0, x[2]), 0.0),
        }
    }
}

// ---------------------------------------------------------------- 4

/// A piecewise-linear interpolation written here (end slopes beyond).
fn interpolate(points: &[(f64, f64)], x: f64) -> f64 {
    let i = points
        .windows(2)
        .position(|w| x <= w[1].0)
        .unwrap_or(points.len() - 2);
    let (a, b) = (points[i], points[i + 1]);
    a.1 + (x - a.0) * (b.1 - a.1) / (b.0 - a.0)
}

/// Pushed quasi-statically (travel rate 0) through the travel range, the
/// axis bump-stop force equals the curve at L_b - L whenever the coil-over
/// is shorter than L_b = 335 mm (and is 0 otherwise), the rebound-stop
/// force is minus the curve at L - L_r above L_r = 412 mm; the spring force
/// is k_coil (L_free - L); and the wheel force is MR(s) F_axis, all to
/// 1e-9 relative (the same piecewise-linear arithmetic, rounding only).
/// paper-coil-nonlinear.toml's stops: the bump stop is met near +43 mm and
/// the rebound stop near -60 mm, so both are reached within +-100 mm.
#[test]
fn stops_give_their_curves_force_along_the_axis() {
    let s = parse(&scenario_text(
        "nonlinear",
        &format!("{}\n{STOPS}", linear_damper()),
        "kind = \"sine\"\namplitude_m = 0.0\nwavelength_m = 10.0",
        40.0,
        10.0,
        0.001,
        0.01,
    ));
    let model = s.nonlinear_model().unwrap();
    let c = model.axles[0].coil_over().unwrap();
    let bump = [
        (0.0, 0.0),
        (5.0, 300.0),
        (10.0, 1000.0),
        (15.0, 2500.0),
        (20.0, 5500.0),
        (25.0, 10000.0),
    ];
    let rebound = [(0.0, 0.0), (5.0, 2000.0), (10.0, 8000.0)];
    let (mut in_bump, mut in_rebound) = (0, 0);
    let mut first_bump = f64::NAN;
    for i in -1000..=1000 {
        let s_m = i as f64 * 1e-4;
        let f = c.forces(s_m, 0.0).unwrap();
        let (l, mr) = c.table.length_and_motion_ratio(1e3 * s_m).unwrap();
        assert_eq!((f.coilover_length_mm, f.motion_ratio), (l, mr));
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1.0);
        assert!(close(
            f.spring_n,
            COIL * 1e-3 * (c.spring_free_length_mm - l)
        ));
        assert_eq!(f.damper_n, 0.0);
        if l < 335.0 {
            in_bump += 1;
            if first_bump.is_nan() {
                first_bump = s_m;
            }
            assert!(close(f.bump_stop_n, interpolate(&bump, 335.0 - l)), "{f:?}");
            assert!(f.bump_stop_n > 0.0);
        } else {
            assert_eq!(f.bump_stop_n, 0.0);
        }
        if l > 412.0 {
            in_rebound += 1;
            assert!(
                close(f.rebound_stop_n, -interpolate(&rebound, l - 412.0)),
                "{f:?}"
            );
            assert!(f.rebound_stop_n < 0.0);
        } else {
            assert_eq!(f.rebound_stop_n, 0.0);
        }
        let axis = f.spring_n + f.damper_n + f.bump_stop_n + f.rebound_stop_n;
        let w = model.axles[0].wheel_force_n(s_m, 0.0).unwrap();
        assert!(close(w, mr * axis), "{w} {}", mr * axis);
    }
    eprintln!("bump stop from {first_bump} m, {in_bump} and {in_rebound} samples in the stops");
    // The bump stop meets at (367.185 - 335) / MR ~ 43 mm of bump.
    assert!((0.040..0.046).contains(&first_bump), "{first_bump}");
    assert!(in_bump > 100 && in_rebound > 100, "{in_bump} {in_rebound}");
}

/// A step 80 mm down at 2 m, met by the front wheel at 0.18 s (40 km/h):
/// the road falls away by more than the tyre's static deflection
/// (F_t0 / k_t = (2447.7 + 36 g) / 160000 = 17.5 mm), so the front tyre load
/// is exactly 0.0 from the step until the wheel, starting at rest, has
/// fallen d = 62.5 mm and lands (load > 0 again). In flight the wheel falls
/// at a = g + F_w / m_u, F_w the suspension force (+ pushing it down;
/// the damper resists the extension), so the flight lasts between
/// sqrt(2 d / a_max) and sqrt(2 d / a_min) over the F_w the run shows
/// (about 45 to 150 ms), +-1 ms of sampling. The run's lift-off fraction
/// equals the fraction of samples (every step a row) at zero load.
#[test]
fn a_tall_step_lifts_the_tyre_and_it_lands() {
    let s = parse(&scenario_text(
        "nonlinear",
        &format!("{}\n{STOPS}", linear_damper()),
        "kind = \"step\"\nheight_m = -0.08\nstart_m = 2.0",
        40.0,
        5.0,
        0.001,
        0.001,
    ));
    let channels = s.output_channels();
    let col = |c: Channel| channels.iter().position(|x| *x == c).unwrap();
    let load = col(Channel::TyreLoad(Axle::Front));
    let [mr, spring, damper, bump, rebound] = [
        Channel::MotionRatio(Axle::Front),
        Channel::SpringForce(Axle::Front),
        Channel::DamperForce(Axle::Front),
        Channel::BumpStopForce(Axle::Front),
        Channel::ReboundStopForce(Axle::Front),
    ]
    .map(col);
    let mut h = MemoryHistory::default();
    let r = run_speed(&s, 40.0, &mut h, &NoProgress).unwrap();
    let rows = &h.rows;
    assert_eq!(rows.len(), 5001);
    let zero: Vec<bool> = rows.iter().map(|(_, _, y)| y[load] == 0.0).collect();
    let i0 = zero.iter().position(|z| *z).expect("the tyre lifts off");
    let flight = zero[i0..].iter().position(|z| !*z).expect("and lands");
    let t0 = rows[i0].0;
    let wheel_forces: Vec<f64> = rows[i0..i0 + flight]
        .iter()
        .map(|(_, _, y)| y[mr] * (y[spring] + y[damper] + y[bump] + y[rebound]))
        .collect();
    let min_wheel_force = wheel_forces.iter().copied().fold(f64::INFINITY, f64::min);
    let max_wheel_force = wheel_forces
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    let d = 0.08 - (2447.74 + 36.0 * GRAVITY_M_S2) / 160000.0;
    let t_min = (2.0 * d / (GRAVITY_M_S2 + max_wheel_force / 36.0)).sqrt();
    let t_max = (2.0 * d / (GRAVITY_M_S2 + min_wheel_force / 36.0)).sqrt();
    let zeros = zero.iter().filter(|z| **z).count();
    let fraction = r.tyre_lift_off_fraction_of(Axle::Front).unwrap();
    eprintln!(
        "lift-off at {t0} s for {flight} ms (bounds {t_min:.4}..{t_max:.4} s), wheel force {min_wheel_force:.1}..{max_wheel_force:.1} N; {zeros} zero samples of {}, fraction {fraction}",
        rows.len()
    );
    assert!((t0 - 2.0 / (40.0 / 3.6)).abs() < 0.002, "{t0}");
    assert!(min_wheel_force > -36.0 * GRAVITY_M_S2, "{min_wheel_force}");
    let t_flight = flight as f64 * 0.001;
    assert!(
        t_flight >= t_min - 0.001 && t_flight <= t_max + 0.001,
        "{t_flight} s not in {t_min}..{t_max}"
    );
    assert!(rows[i0 + flight].2[load] > 0.0);
    assert_eq!(fraction, zeros as f64 / rows.len() as f64);
    assert!(fraction > 0.0);
}

// ---------------------------------------------------------------- 5

/// A 50 mm half-sine bump (1 m long, at 2 m) drives the front travel far
/// beyond a table of -10..10 mm: the run stops with RunError::OutOfTable at
/// 40 km/h, at the step where the travel first leaves +10 mm. The same run
/// with the default table (the same 1 mm grid nodes, so the same
/// interpolant inside -10..10) first exceeds 10 mm at sample k (t_k); the
/// failing step starts at t_(k-1) (its last stage reaches t_k), or one step
/// earlier if a stage overshoots first; the travel reported lies just past
/// 10 mm (travel rate ~0.9 m/s: under 1 mm per step).
#[test]
fn a_travel_leaving_the_table_stops_the_run() {
    let road = "kind = \"bump\"\nheight_m = 0.05\nlength_m = 1.0\nstart_m = 2.0";
    let front = linear_damper();
    let wide = parse(&scenario_text(
        "nonlinear",
        &front,
        road,
        40.0,
        5.0,
        0.001,
        0.001,
    ));
    let travel = wide
        .output_channels()
        .iter()
        .position(|c| *c == Channel::Travel(Axle::Front))
        .unwrap();
    let mut h = MemoryHistory::default();
    run_speed(&wide, 40.0, &mut h, &NoProgress).unwrap();
    let k = h
        .rows
        .iter()
        .position(|(_, _, y)| y[travel].abs() > 0.010)
        .expect("the bump drives more than 10 mm");
    let t_cross = h.rows[k].0;

    let narrow = parse(&scenario_text(
        "nonlinear",
        &format!("{front}\ntravel_range_mm = [-10.0, 10.0]"),
        road,
        40.0,
        5.0,
        0.001,
        0.001,
    ));
    let e = run_speed(&narrow, 40.0, &mut NoHistory, &NoProgress).unwrap_err();
    eprintln!("{e} (wide run first past 10 mm at {t_cross} s)");
    let RunError::OutOfTable {
        speed_kmh,
        time_s,
        source,
    } = e
    else {
        panic!("expected OutOfTable, got {e}")
    };
    assert_eq!(speed_kmh, 40.0);
    assert_eq!(source.axle, Axle::Front);
    assert_eq!(source.range_mm, (-10.0, 10.0));
    assert!(
        (10.0..11.0).contains(&source.travel_mm),
        "{}",
        source.travel_mm
    );
    let lead = t_cross - time_s;
    assert!((0.0005..0.0025).contains(&lead), "{time_s} vs {t_cross}");
}

// ---------------------------------------------------------------- 6

/// The undamped half car's fastest natural frequency (rad/s) with front
/// wheel rate `kf` and rear `kr` (N/m): the eigenvalues of M^-1/2 K M^-1/2
/// over (z, theta, z_uf, z_ur).
fn fastest_undamped_rad_s(kf: f64, kr: f64) -> f64 {
    let (a, b, kt) = (1.2, 1.3, 160000.0);
    let m = [480.0, 480.0 * a * b, 36.0, 36.0];
    let k = nalgebra::Matrix4::new(
        kf + kr,
        kf * a - kr * b,
        -kf,
        -kr,
        kf * a - kr * b,
        kf * a * a + kr * b * b,
        -kf * a,
        kr * b,
        -kf,
        -kf * a,
        kf + kt,
        0.0,
        -kr,
        kr * b,
        0.0,
        kr + kt,
    );
    let s = nalgebra::Matrix4::from_fn(|i, j| k[(i, j)] / (m[i] * m[j]).sqrt());
    s.symmetric_eigenvalues().max().sqrt()
}

/// A stiff bump stop, 50000 N/mm (5e7 N/m along the axis), makes the step
/// rule reject step_s = 0.001. By hand: the stiffest front wheel rate is
/// (k_coil + 5e7) MR_max^2 + F_s0 dMR/ds ~ 5.003e7 x 0.56 = 2.8e7 N/m; the
/// fast mode is the wheel against the body's front point (effective mass
/// M b / (a + b) = 249.6 kg): omega^2 ~ k_w (1/36 + 1/249.6) + k_t/36 =
/// 8.9e5 + 4.4e3, omega ~ 946 rad/s (150 Hz), so 10 steps per period need
/// step_s <= 2 pi / (10 omega) ~ 6.6e-4 s. The test computes omega from the
/// undamped 4-dof eigenproblem (the damping, zeta ~ 0.05, moves |lambda| by
/// O(zeta^2)) and expects the error's limit within 1 %; step_s = 0.0005
/// is accepted.
#[test]
fn a_stiff_bump_stop_tightens_the_step_rule() {
    let stiff = format!(
        "{}\nbump_stop_length_mm = 335.0\nbump_stop_curve = [[0.0, 0.0], [1.0, 50000.0]]",
        linear_damper()
    );
    let road = "kind = \"iso8608\"\nclass = \"A\"";
    let text = scenario_text("nonlinear", &stiff, road, 40.0, 10.0, 0.001, 0.01);
    let e = parse_scenario(&text, &scenario_path()).unwrap_err();
    eprintln!("{e}");
    let ScenarioError::Invalid { field, .. } = &e else {
        panic!("expected an invalid step_s, got {e}")
    };
    assert_eq!(field.key, "step_s");
    assert_eq!(field.value, "0.001");
    let limit: f64 = field
        .expected
        .trim_start_matches("<= ")
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();

    let t = table("scenarios/designs/paper-original.toml");
    let mr_max = t.max_abs_motion_ratio();
    let (_, mr0) = t.length_and_motion_ratio(0.0).unwrap();
    let dmr = (t.length_and_motion_ratio(1.0).unwrap().1
        - t.length_and_motion_ratio(-1.0).unwrap().1)
        / 2e-3;
    let w = 480.0 * GRAVITY_M_S2 * 1.3 / 2.5;
    let kf = (COIL + 5e7) * mr_max * mr_max + (w / mr0 * dmr).abs();
    let omega = fastest_undamped_rad_s(kf, 16000.0);
    let expected = 2.0 * std::f64::consts::PI / (10.0 * omega);
    eprintln!("MR_max {mr_max}, k_w {kf:.4e} N/m, omega {omega:.2} rad/s: limit {expected:.5e} s (error says {limit})");
    assert!((8.5e2..1.05e3).contains(&omega), "{omega}");
    assert!(rel(limit, expected) < 0.01, "{limit} vs {expected}");

    let text = scenario_text("nonlinear", &stiff, road, 40.0, 10.0, 0.0005, 0.01);
    parse_scenario(&text, &scenario_path()).unwrap_or_else(|e| panic!("{e}"));
}
