//! Analytic rms responses on ISO 8608 roads from the model's own FRF: the
//! variance identity sigma_y^2 = integral |H(f)|^2 G_q(f) df with the class
//! C time PSD G_q(f) = n0^2 G_d(n0) v / (f^2 + (n00 v)^2) (CONVENTIONS §5).

use ridesim::analysis::wk_magnitude;
use ridesim::vehicle::frf::output_rms_on_road;
use ridesim::vehicle::{HalfCar, QuarterCar};

fn class_c_psd(v: f64) -> impl Fn(f64) -> f64 {
    move |f: f64| 0.1f64.powi(2) * 256e-6 * v / (f * f + (0.011 * v).powi(2))
}

#[test]
fn quarter_car_analytic_rms_matches_check_values_including_wk() {
    // CHECK-VALUES.md: rms body accel 1.155 / 1.628 m/s^2, Wk-weighted
    // 1.007 / 1.423 m/s^2, travel 7.41 / 10.36 mm at 40 / 80 km/h.
    let m = QuarterCar::paper().linear_model();
    for (kmh, acc, wk, travel) in [
        (40.0, 1.155, 1.007, 7.41e-3),
        (80.0, 1.628, 1.423, 10.36e-3),
    ] {
        let v = kmh / 3.6;
        let plain = output_rms_on_road(&m, &[0.0], class_c_psd(v), |_, _| 1.0, 1e-4, 500.0, 40_000)
            .unwrap();
        let weighted = output_rms_on_road(
            &m,
            &[0.0],
            class_c_psd(v),
            |_, f| wk_magnitude(f),
            1e-4,
            500.0,
            40_000,
        )
        .unwrap();
        assert!((plain[0] - acc).abs() < 1e-3, "{kmh}: {}", plain[0]);
        assert!((weighted[0] - wk).abs() < 1e-3, "{kmh}: Wk {}", weighted[0]);
        assert!(
            (plain[1] - travel).abs() < 1e-5,
            "{kmh}: travel {}",
            plain[1]
        );
    }
}

#[test]
fn half_car_heave_rms_is_below_the_quarter_car_by_the_wheelbase_filter() {
    // With dynamic index 1 the CG heave is (b z_f + a z_r)/(a+b): two
    // partly incoherent corners average out, so its rms is below the
    // corner's, while the front travel stays close to the quarter car's
    // (its corner mass is 249.6 kg instead of 240).
    let h = HalfCar::paper();
    let m = h.linear_model();
    let q = QuarterCar::paper().linear_model();
    for kmh in [40.0, 80.0] {
        let v = kmh / 3.6;
        let delays = [0.0, h.delay_s(v)];
        let half = output_rms_on_road(&m, &delays, class_c_psd(v), |_, _| 1.0, 1e-4, 500.0, 40_000)
            .unwrap();
        let quarter =
            output_rms_on_road(&q, &[0.0], class_c_psd(v), |_, _| 1.0, 1e-4, 500.0, 40_000)
                .unwrap();
        assert!(
            half[0] < 0.8 * quarter[0],
            "{kmh}: {} vs {}",
            half[0],
            quarter[0]
        );
        assert!(
            (half[2] / quarter[1] - 1.0).abs() < 0.05,
            "{kmh}: travel {} vs {}",
            half[2],
            quarter[1]
        );
    }
}

#[path = "ride_support/mod.rs"]
mod ride_support;

#[test]
fn simulated_half_car_rms_matches_its_analytic_integral() {
    // The whole chain (road, delay line, exact stepping, statistics)
    // against the variance identity with the delayed rear input, for all
    // six outputs, over 2000 s (scatter about 1-1.5 %; tolerance 4 %).
    use ridesim::progress::NoProgress;
    use ridesim::simulate::run::{run_speed, NoHistory};
    let case = ride_support::Case {
        duration_s: 2000.0,
        ..ride_support::Case::half_car()
    };
    let s = case.scenario();
    let h = HalfCar::paper();
    let m = h.linear_model();
    for kmh in [40.0, 80.0] {
        let v = kmh / 3.6;
        let analytic = output_rms_on_road(
            &m,
            &[0.0, h.delay_s(v)],
            class_c_psd(v),
            |_, _| 1.0,
            1e-4,
            500.0,
            40_000,
        )
        .unwrap();
        let r = run_speed(&s, kmh, &mut NoHistory, &NoProgress).unwrap();
        for ((name, a), b) in m.output_names().iter().zip(&analytic).zip(&r.output_rms) {
            assert!(
                (b / a - 1.0).abs() < 0.04,
                "{kmh} km/h {name}: simulated {b} vs analytic {a}"
            );
        }
    }
}
