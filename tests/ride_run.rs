//! Simulated runs against physics: the Welch FRF against the analytic
//! one, rms responses against CHECK-VALUES.md, the rear input as the
//! delayed front one, exact against ODE stepping.

mod ride_support;

use ride_support::{Case, CLASS_C};
use ridesim::kinematics::Axle;
use ridesim::progress::NoProgress;
use ridesim::simulate::run::{run_speed, run_speed_with, MemoryHistory, NoHistory};
use ridesim::simulate::{OdeMethod, OdeStepper};
use ridesim::vehicle::{Channel, StateSpace};

fn db(a: f64, b: f64) -> f64 {
    20.0 * (a / b).log10()
}

/// Checks both gains of every frf row in 0.3-20 Hz whose coherence is
/// above 0.95 lie within 1 dB of the analytic model; returns how many
/// rows were checked.
fn check_frf_within_1_db(case: &Case, speed_kmh: f64) -> usize {
    let s = case.scenario();
    let r = run_speed(&s, speed_kmh, &mut NoHistory, &NoProgress).unwrap();
    let mut checked = 0;
    let mut in_band = 0;
    for row in r
        .frf
        .iter()
        .filter(|f| (0.3..=20.0).contains(&f.frequency_hz))
    {
        in_band += 1;
        if row.coherence > 0.95 {
            let e = db(row.body_accel_gain, row.body_accel_gain_analytic);
            assert!(
                e.abs() < 1.0,
                "{speed_kmh} km/h {} Hz: body accel off by {e:.2} dB",
                row.frequency_hz
            );
            checked += 1;
        }
        if row.travel_front_coherence > 0.95 {
            let e = db(row.travel_front_gain, row.travel_front_gain_analytic);
            assert!(
                e.abs() < 1.0,
                "{speed_kmh} km/h {} Hz: travel off by {e:.2} dB",
                row.frequency_hz
            );
            checked += 1;
        }
    }
    // Most of the band is coherent (the body-accel nulls are not).
    assert!(
        checked > in_band,
        "{speed_kmh} km/h: only {checked} checks of {in_band} rows"
    );
    checked
}

#[test]
fn welch_frf_matches_analytic_within_1_db_for_the_paper_half_car() {
    // The issue's target: |estimate / analytic| within 1 dB at 0.3-20 Hz
    // wherever coherence > 0.95, at 40 and 80 km/h (tau 0.225, 0.1125 s).
    let case = Case::half_car();
    for v in [40.0, 80.0] {
        check_frf_within_1_db(&case, v);
    }
}

#[test]
fn welch_frf_matches_analytic_for_other_vehicles_and_speeds() {
    // A half car with dynamic index 0.8 (front and rear coupled), unequal
    // axles, at 63 km/h; and the quarter car at 57 km/h.
    let vehicle = r#"sprung_mass_kg = 610.0
pitch_inertia_kg_m2 = 815.0
cg_to_front_axle_m = 1.05
cg_to_rear_axle_m = 1.6
unsprung_mass_kg = 40.0
spring_rate_n_per_m = 21000.0
damping_n_s_per_m = 1700.0
tyre_rate_n_per_m = 190000.0
[vehicle.rear]
unsprung_mass_kg = 45.0
spring_rate_n_per_m = 26000.0
damping_n_s_per_m = 1900.0"#;
    let case = Case {
        vehicle,
        speeds_kmh: "[63.0]",
        seed: 7,
        ..Case::half_car()
    };
    check_frf_within_1_db(&case, 63.0);
    let case = Case {
        speeds_kmh: "[57.0]",
        seed: 3,
        ..Case::quarter_car()
    };
    check_frf_within_1_db(&case, 57.0);
}

/// The Table 4 quarter car's dynamic tyre force per unit road displacement,
/// in closed form: with Delta(s) = m_s m_u s^4 + (m_s + m_u) c_s s^3 +
/// (m_s (k_s + k_t) + m_u k_s) s^2 + c_s k_t s + k_s k_t (CHECK-VALUES.md)
/// the wheel follows Z_u/Q = k_t (m_s s^2 + c_s s + k_s) / Delta, so
/// F/Q = k_t (1 - Z_u/Q) = k_t s^2 (m_s m_u s^2 + (m_s + m_u)(c_s s + k_s)) / Delta
/// (at low frequency (m_s + m_u) s^2: the whole mass rides the road).
fn quarter_car_tyre_force_gain(f: f64) -> f64 {
    let (ms, mu, ks, kt, cs) = (240.0f64, 36.0, 16000.0, 160000.0, 1400.0);
    let w = 2.0 * std::f64::consts::PI * f;
    // s = j w: s^2 = -w^2, s^3 = -j w^3, s^4 = w^4 (real, imaginary parts).
    let delta = (
        ms * mu * w.powi(4) - (ms * (ks + kt) + mu * ks) * w * w + ks * kt,
        -(ms + mu) * cs * w.powi(3) + cs * kt * w,
    );
    let num = (
        kt * w * w * (ms * mu * w * w - (ms + mu) * ks),
        -kt * w * w * (ms + mu) * cs * w,
    );
    (num.0.hypot(num.1)) / delta.0.hypot(delta.1)
}

/// The rms dynamic tyre force (N) of that quarter car on the class C road
/// at `speed_m_s`: the variance integral of |F/Q|^2 against the road's time
/// PSD n0^2 G_d v / (f^2 + (n00 v)^2) (CONVENTIONS §5), by Simpson's rule in
/// ln f from 1e-5 to 1e4 Hz, plus the tail above, where |F/Q| -> k_t:
/// k_t^2 n0^2 G_d v / 1e4.
fn class_c_rms_tyre_force_n(speed_m_s: f64) -> f64 {
    let g = |f: f64| 0.1f64.powi(2) * 256e-6 * speed_m_s / (f * f + (0.011 * speed_m_s).powi(2));
    let (a, b, n) = (1e-5f64.ln(), 1e4f64.ln(), 20_000);
    let h = (b - a) / n as f64;
    let integral: f64 = (0..=n)
        .map(|i| {
            let f = (a + i as f64 * h).exp();
            let weight = if i == 0 || i == n {
                1.0
            } else {
                [2.0, 4.0][i % 2]
            };
            weight * quarter_car_tyre_force_gain(f).powi(2) * g(f) * f
        })
        .sum::<f64>()
        * h
        / 3.0;
    let tail = 160000.0f64.powi(2) * 0.1f64.powi(2) * 256e-6 * speed_m_s / 1e4;
    (integral + tail).sqrt()
}

#[test]
fn quarter_car_on_class_c_has_the_check_value_rms() {
    // CHECK-VALUES.md (integral of |H|^2 times the class C PSD): rms body
    // accel 1.155 / 1.628 m/s^2, Wk-weighted 1.007 / 1.423 m/s^2, travel
    // 7.41 / 10.36 mm, tyre force ~490 / 692 N at 40 / 80 km/h. Over
    // 2000 s the rms estimates scatter by about 1 % (travel 1.5 %), so
    // 3 % (travel 4 %) is a > 2 sigma tolerance.
    let case = Case {
        duration_s: 2000.0,
        ..Case::quarter_car()
    };
    let s = case.scenario();
    for (v, acc, wk, travel, tyre) in [
        (40.0, 1.155, 1.007, 7.41e-3, 490.0),
        (80.0, 1.628, 1.423, 10.36e-3, 692.0),
    ] {
        let r = run_speed(&s, v, &mut NoHistory, &NoProgress).unwrap();
        let rel = |a: f64, b: f64| (a / b - 1.0).abs();
        let got_acc = r.output_rms_of(Channel::BodyAccel).unwrap();
        let got_travel = r.output_rms_of(Channel::Travel(Axle::Front)).unwrap();
        let got_tyre = r.output_rms_of(Channel::TyreForce(Axle::Front)).unwrap();
        let got_wk = r.wk_rms_m_s2.unwrap();
        assert!(rel(got_acc, acc) < 0.03, "{v}: accel {got_acc}");
        assert!(rel(got_wk, wk) < 0.03, "{v}: Wk {got_wk}");
        assert!(rel(got_travel, travel) < 0.04, "{v}: travel {got_travel}");
        assert!(rel(got_tyre, tyre) < 0.03, "{v}: tyre {got_tyre}");
        // The road-holding ratio against the closed-form tyre force: the
        // analytic rms force (493.9 N at 40 km/h, 697.7 N at 80 km/h, the
        // whole band; CHECK-VALUES' ~490 / 692 N stop at 500 Hz) over the
        // static load (240 + 36) kg x 9.80665 m/s^2 = 2706.6 N: 0.1825 and
        // 0.2578. The simulated ratio scatters like the force, 3 %.
        let analytic_n = class_c_rms_tyre_force_n(v / 3.6);
        let (analytic_expected, ratio_expected) = match v {
            40.0 => (493.9, 0.1825),
            _ => (697.7, 0.2578),
        };
        assert!(
            rel(analytic_n, analytic_expected) < 2e-4,
            "{v}: {analytic_n} N"
        );
        assert!(rel(analytic_n / 2706.6354, ratio_expected) < 5e-4);
        assert!(
            rel(r.tyre_load_ratio[0], ratio_expected) < 0.03,
            "{v}: tyre load ratio {}",
            r.tyre_load_ratio[0]
        );
        // VDV^4 ~ integral a_w^4 dt: for a Gaussian a_w, E[a^4] = 3 sigma^4,
        // so VDV ~ (3 T)^(1/4) sigma (within 5 %: the fourth moment
        // scatters more than the second).
        let vdv_gauss = (3.0 * 2000.0f64).powf(0.25) * got_wk;
        assert!(
            rel(r.vdv_m_s1_75.unwrap(), vdv_gauss) < 0.05,
            "{v}: VDV {:?}",
            r.vdv_m_s1_75
        );
    }
}

#[test]
fn long_class_c_road_has_19_1_mm_rms() {
    // CONVENTIONS §5: stationary rms sqrt(pi n0^2 G_d / (2 n00)) = 19.12 mm
    // at any speed. 1800 s at 140 km/h is 70 km of road (the profile's
    // correlation length is 1/(2 pi n00) = 14.5 m): within 5 %.
    let case = Case {
        duration_s: 1800.0,
        speeds_kmh: "[140.0]",
        ..Case::quarter_car()
    };
    let r = run_speed(&case.scenario(), 140.0, &mut NoHistory, &NoProgress).unwrap();
    assert!(
        (r.input_rms[0] / 19.12e-3 - 1.0).abs() < 0.05,
        "{}",
        r.input_rms[0]
    );
}

#[test]
fn rear_input_is_the_front_input_delayed_by_tau() {
    // tau = 2.5 m / v: 0.225 s at 40 km/h (45 rows of 5 ms), 0.25 s at
    // 36 km/h (50 rows): road_rear(t) = road_front(t - tau) from t = tau,
    // and the rear is fed (non-zero, stationary) from t = 0.
    let case = Case {
        duration_s: 30.0,
        speeds_kmh: "[40.0, 36.0]",
        segment_s: 10.0,
        ..Case::half_car()
    };
    let s = case.scenario();
    for (v, lag) in [(40.0, 45usize), (36.0, 50usize)] {
        let mut h = MemoryHistory::default();
        let r = run_speed(&s, v, &mut h, &NoProgress).unwrap();
        // 2.5 m at 11.11 m/s (CHECK-VALUES) and at 10 m/s.
        let tau = if v == 40.0 { 0.225 } else { 0.25 };
        assert!((r.delay_s.unwrap() - tau).abs() < 1e-12);
        let rows = &h.rows;
        assert_eq!(rows.len(), 6001);
        for k in lag..rows.len() {
            let (front, rear) = (rows[k - lag].1[0], rows[k].1[1]);
            assert!(
                (front - rear).abs() < 1e-9,
                "{v} km/h row {k}: {front} vs {rear}"
            );
        }
        assert!(rows[..lag].iter().all(|r| r.1[1] != 0.0));
    }
}

#[test]
fn the_road_is_the_same_in_space_at_every_speed() {
    // Row k at 80 km/h and row 2k at 40 km/h are at the same x.
    let case = Case {
        duration_s: 20.0,
        segment_s: 10.0,
        ..Case::half_car()
    };
    let s = case.scenario();
    let mut slow = MemoryHistory::default();
    let mut fast = MemoryHistory::default();
    run_speed(&s, 40.0, &mut slow, &NoProgress).unwrap();
    run_speed(&s, 80.0, &mut fast, &NoProgress).unwrap();
    for k in 0..2000 {
        let (a, b) = (&fast.rows[k].1, &slow.rows[2 * k].1);
        assert!(
            (a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9,
            "row {k}"
        );
    }
}

#[test]
fn exact_rk4_and_dopri5_runs_agree_on_a_random_road() {
    // The same run through the ODE path (one interface): Rk4 at 1 ms has
    // a relative local error ~ (h |lambda|)^5 / 120 ~ 1e-8; Dopri5 is run
    // at rtol 1e-9. All rms values agree to 1e-5.
    let case = Case {
        duration_s: 20.0,
        segment_s: 10.0,
        speeds_kmh: "[60.0]",
        ..Case::half_car()
    };
    let s = case.scenario();
    let model = s.vehicle.linear_model();
    let ss = StateSpace::from_model(&model).unwrap();
    let exact = run_speed(&s, 60.0, &mut NoHistory, &NoProgress).unwrap();
    for method in [
        OdeMethod::Rk4 { substeps: 1 },
        OdeMethod::Dopri5 {
            rtol: 1e-9,
            atol: 1e-12,
        },
    ] {
        let stepper = OdeStepper::new(ss.clone(), method, s.step_s).unwrap();
        let ode =
            run_speed_with(&s, 60.0, stepper, &model, &ss, &mut NoHistory, &NoProgress).unwrap();
        for (name, (a, b)) in model
            .output_names()
            .iter()
            .zip(exact.output_rms.iter().zip(&ode.output_rms))
        {
            assert!((a / b - 1.0).abs() < 1e-5, "{method:?} {name}: {a} vs {b}");
        }
    }
}

#[test]
fn an_hour_long_run_keeps_only_bounded_results() {
    // 3.6 million steps: the result holds the plotted window (10 s at the
    // 5 ms row rate: 2001 points) and the FRF rows up to 30 Hz (600), not
    // the hour.
    let case = Case {
        duration_s: 3600.0,
        speeds_kmh: "[60.0]",
        ..Case::quarter_car()
    };
    let r = run_speed(&case.scenario(), 60.0, &mut NoHistory, &NoProgress).unwrap();
    assert_eq!(r.body_accel_window.len(), 2001);
    assert_eq!(r.frf.len(), 600);
    // 3600 s in 20 s segments at 50 % overlap: 359 segments.
    assert_eq!(r.frf_segments, 359);
}

#[test]
fn progress_counts_every_step_of_every_speed() {
    use std::sync::atomic::{AtomicU64, Ordering};
    struct Count(AtomicU64, AtomicU64);
    impl ridesim::progress::Progress for Count {
        fn start(&self, total: u64, _: &str) {
            self.0.store(total, Ordering::SeqCst);
        }
        fn advance(&self, n: u64) {
            self.1.fetch_add(n, Ordering::SeqCst);
        }
    }
    // 2 speeds x 25 s / 1 ms = 50 000 steps.
    let case = Case {
        duration_s: 25.0,
        segment_s: 10.0,
        ..Case::half_car()
    };
    let out = tempfile::tempdir().unwrap();
    let p = Count(AtomicU64::new(0), AtomicU64::new(0));
    let o = ridesim::report::run_scenario(
        &case.scenario(),
        out.path(),
        &p,
        &ridesim::io::Provenance::new("test", Vec::new(), Vec::new()),
    )
    .unwrap();
    assert_eq!(p.0.load(Ordering::SeqCst), 50_000);
    assert_eq!(p.1.load(Ordering::SeqCst), 50_000);
    // 5 files per speed, 3 overlays, comfort.png and summary.csv.
    assert_eq!(o.files.len(), 15);
}

/// Standard normal lower tail P(Z < -x), x >= 0 (Abramowitz & Stegun
/// 26.2.17, absolute error < 7.5e-8).
fn normal_tail(x: f64) -> f64 {
    let t = 1.0 / (1.0 + 0.2316419 * x);
    let poly = t
        * (0.319381530
            + t * (-0.356563782 + t * (1.781477937 + t * (-1.821255978 + t * 1.330274429))));
    (-x * x / 2.0).exp() / (2.0 * std::f64::consts::PI).sqrt() * poly
}

#[test]
fn tyre_lift_off_fraction_is_the_gaussian_tail_of_the_dynamic_tyre_force() {
    // A linear model on a Gaussian road has a Gaussian dynamic tyre force F
    // of rms sigma, so P(F < -F_static) = Phi(-1 / (sigma / F_static)).
    // Class E (16 x class C's G_d, 4 x its rms) at 40 km/h gives
    // sigma / F_static = 4 x 0.1825 = 0.730 for the quarter car (the
    // closed-form class C ratio above): about 8.6 % lift-off.
    let case = Case {
        speeds_kmh: "[40.0]",
        duration_s: 600.0,
        road: "kind = \"iso8608\"\nclass = \"E\"",
        ..Case::quarter_car()
    };
    let r = run_speed(&case.scenario(), 40.0, &mut NoHistory, &NoProgress).unwrap();
    let ratio = r.tyre_load_ratio[0];
    let expected = normal_tail(1.0 / ratio);
    let got = r.tyre_lift_off_fraction[0];
    println!("class E: rms ratio {ratio:.4}, lift-off {got:.4}, Gaussian tail {expected:.4}");
    assert!((ratio / 0.730 - 1.0).abs() < 0.04, "ratio {ratio}");
    assert!(
        (got - expected).abs() < 0.1 * expected,
        "lift-off {got} vs {expected}"
    );
    // Class C at 40 km/h: ratio ~0.18, tail ~1e-8: the tyre never lifts.
    let case = Case {
        speeds_kmh: "[40.0]",
        ..Case::quarter_car()
    };
    let r = run_speed(&case.scenario(), 40.0, &mut NoHistory, &NoProgress).unwrap();
    assert_eq!(r.tyre_lift_off_fraction, vec![0.0]);
}

fn bump_case(start_m: f64) -> String {
    format!("kind = \"bump\"\nheight_m = 0.05\nlength_m = 0.5\nstart_m = {start_m}")
}

#[test]
fn a_bump_is_a_shock_the_rms_label_does_not_rate() {
    // A 0.05 m, 0.5 m half-sine bump at 40 km/h in a 120 s run. The body's
    // response decays with the body mode (zeta = c / (2 sqrt(k m)) = 0.36
    // per quarter, omega = 8.2 rad/s: energy time constant 0.17 s) and the
    // rear hit follows tau = 0.225 s later, so more than half of the
    // weighted energy lies in one 1 s window: MTVV^2 * 1 s >= E / 2 and
    // a_w^2 * 120 s = E give MTVV / a_w >= sqrt(60) = 7.7, far above
    // ISO 2631-1's 1.5. The rms label must not be given.
    let case = Case {
        speeds_kmh: "[40.0]",
        road: &bump_case(20.0),
        ..Case::half_car()
    };
    let r = run_speed(&case.scenario(), 40.0, &mut NoHistory, &NoProgress).unwrap();
    let (aw, mtvv) = (r.wk_rms_m_s2.unwrap(), r.mtvv_m_s2.unwrap());
    assert!(mtvv / aw > 60f64.sqrt(), "{mtvv} / {aw}");
    assert!(r.crest_factor.unwrap() > 9.0, "{:?}", r.crest_factor);
    assert!(
        r.comfort.starts_with("not valid: crest factor"),
        "{}",
        r.comfort
    );
    assert!(r.comfort.contains("see MTVV/VDV"));
}

#[test]
fn a_random_road_keeps_the_rms_label() {
    // Class C at 40 km/h: a Gaussian response. Over 120 000 samples the
    // largest |a_w| of a Gaussian is about 4.5 sigma (crest factor 3..6 <=
    // 9): the basic method applies and the label is the rms band's, and
    // VDV / (a_w T^1/4) = (E[a^4] / sigma^4)^(1/4) = 3^(1/4) = 1.32 (< 1.75).
    // (MTVV / a_w, the largest of 120 one-second rms estimates of a
    // narrow-band response, lies near 1.5 and may qualify the label.)
    let case = Case {
        speeds_kmh: "[40.0]",
        ..Case::half_car()
    };
    let r = run_speed(&case.scenario(), 40.0, &mut NoHistory, &NoProgress).unwrap();
    let c = r.crest_factor.unwrap();
    assert!((3.0..6.0).contains(&c), "{c}");
    let aw = r.wk_rms_m_s2.unwrap();
    let vdv_ratio = r.vdv_m_s1_75.unwrap() / (aw * 120f64.powf(0.25));
    assert!((vdv_ratio - 3f64.powf(0.25)).abs() < 0.05, "{vdv_ratio}");
    assert!(
        r.comfort.starts_with(ridesim::analysis::comfort_label(aw)),
        "{}",
        r.comfort
    );
    assert!(!r.comfort.contains("not valid"));
}

fn refused(case: &Case) -> String {
    ridesim::config::scenario::parse_scenario(&case.toml(), std::path::Path::new("t.toml"))
        .unwrap_err()
        .to_string()
}

#[test]
fn a_road_grid_too_coarse_for_the_wheel_hop_is_refused() {
    // Fastest mode: the wheel hop, sqrt((16000 + 160000) / 36) / 2 pi =
    // 11.1 Hz. Ten road samples per period at 40 km/h (11.11 m/s) need
    // dx <= 11.11 / (10 * 11.1) = 0.0999 m: 0.11 m and the issue's 100 m are
    // refused, naming road.spacing_m; 0.09 m passes.
    for dx in ["0.11", "100.0"] {
        let road = format!("{CLASS_C}\nspacing_m = {dx}");
        let case = Case {
            speeds_kmh: "[40.0]",
            road: &road,
            ..Case::quarter_car()
        };
        let e = refused(&case);
        assert!(
            e.contains("road.spacing_m") && e.contains("fastest mode"),
            "{e}"
        );
    }
    let road = format!("{CLASS_C}\nspacing_m = 0.09");
    let case = Case {
        speeds_kmh: "[40.0]",
        road: &road,
        ..Case::quarter_car()
    };
    case.scenario();
}

#[test]
fn a_speed_whose_axle_delay_exceeds_the_run_is_refused() {
    // tau = (a + b) / v = 2.5 m / v <= 120 s needs v >= 2.5 / 120 m/s =
    // 0.075 km/h; the issue's 1e-9 km/h (tau = 9e9 s) is refused.
    for v in ["[1e-9]", "[0.07]"] {
        let case = Case {
            speeds_kmh: v,
            ..Case::half_car()
        };
        let e = refused(&case);
        assert!(
            e.contains("speeds_kmh") && e.contains(">= 0.075 km/h"),
            "{e}"
        );
    }
}

#[test]
fn a_bump_the_wheels_never_meet_is_refused_or_warned() {
    // 40 km/h for 10 s covers 111.1 m of road: a bump at 200 m is never
    // met (refused, road.start_m); one at 110 m is met by the front wheel
    // but not the rear one, 2.5 m behind (108.6 m): a warning.
    let road = bump_case(200.0);
    let case = Case {
        speeds_kmh: "[40.0]",
        duration_s: 10.0,
        segment_s: 2.0,
        road: &road,
        ..Case::half_car()
    };
    let e = refused(&case);
    assert!(e.contains("road.start_m") && e.contains("111.1"), "{e}");
    let road = bump_case(-5.0);
    let case = Case {
        speeds_kmh: "[40.0]",
        duration_s: 10.0,
        segment_s: 2.0,
        road: &road,
        ..Case::half_car()
    };
    assert!(refused(&case).contains("behind"));
    let road = bump_case(110.0);
    let case = Case {
        speeds_kmh: "[40.0]",
        duration_s: 10.0,
        segment_s: 2.0,
        road: &road,
        ..Case::half_car()
    };
    let w = case.scenario().warnings();
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].contains("rear wheel never reaches"), "{w:?}");
    // The shipped-style class C case warns about nothing.
    assert!(Case::half_car().scenario().warnings().is_empty());
}
