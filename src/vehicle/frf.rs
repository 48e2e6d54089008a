//! Analytic frequency response of a [`LinearModel`] (CONVENTIONS §4):
//! `(-w^2 M + j w C + K) X = F U(w)`, each wheel's road input equal to the
//! front one delayed by its tau_i (paper eqs. 6-7: the rear's is (a+b)/v),
//! U_i = exp(-j w tau_i).

use nalgebra::{Complex, DMatrix, DVector};

use super::LinearModel;

/// The complex outputs per unit front road displacement at one frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyResponse {
    pub frequency_hz: f64,
    /// One per model output, in the order of `LinearModel::channels`.
    pub outputs: Vec<Complex<f64>>,
}

impl FrequencyResponse {
    /// |output| of output `index`.
    pub fn gain(&self, index: usize) -> f64 {
        self.outputs[index].norm()
    }
}

/// Road input phasors per unit front input: exp(-j w tau_i) for each
/// input's delay tau_i (`input_delays_s`, e.g. [`LinearModel::input_delays_s`]),
/// exactly 1 for an undelayed one.
pub fn delayed_inputs(input_delays_s: &[f64], omega_rad_s: f64) -> Vec<Complex<f64>> {
    input_delays_s
        .iter()
        .map(|&delay_s| {
            if delay_s == 0.0 {
                Complex::new(1.0, 0.0)
            } else {
                Complex::from_polar(1.0, -omega_rad_s * delay_s)
            }
        })
        .collect()
}

/// The response at `frequency_hz` to the input phasors `inputs`
/// (one per model input). `None` if the dynamic stiffness is singular
/// (an undamped resonance hit exactly).
pub fn response_to(
    model: &LinearModel,
    frequency_hz: f64,
    inputs: &[Complex<f64>],
) -> Option<FrequencyResponse> {
    responses_to(model, frequency_hz, &[inputs])?.pop()
}

/// The responses at `frequency_hz` to several sets of input phasors, by
/// one factorization of the dynamic stiffness K + j w C - w^2 M: x =
/// (K + j w C - w^2 M)^-1 F u and y = (D + j w V - w^2 A) x + E u for
/// each u.
pub fn responses_to(
    model: &LinearModel,
    frequency_hz: f64,
    inputs: &[&[Complex<f64>]],
) -> Option<Vec<FrequencyResponse>> {
    let n = model.n_coordinates();
    let w = 2.0 * std::f64::consts::PI * frequency_hz;
    let jw = Complex::new(0.0, w);
    let c = |m: &DMatrix<f64>| m.map(|v| Complex::new(v, 0.0));
    let w2 = Complex::new(w * w, 0.0);
    let dynamic = (c(&model.stiffness) + c(&model.damping) * jw - c(&model.mass) * w2).lu();
    let o = &model.outputs;
    let per_x = c(&o.displacement) + c(&o.velocity) * jw - c(&o.acceleration) * w2;
    let (forcing, through) = (c(&model.forcing), c(&o.input));
    inputs
        .iter()
        .map(|inputs| {
            let u = DVector::from_column_slice(inputs);
            let x = dynamic.solve(&(&forcing * &u))?;
            debug_assert_eq!(x.len(), n);
            let y = &per_x * &x + &through * &u;
            Some(FrequencyResponse {
                frequency_hz,
                outputs: y.iter().copied().collect(),
            })
        })
        .collect()
}

/// The response per unit front road displacement with each input delayed
/// by its `input_delays_s` (one per model input).
pub fn frequency_response(
    model: &LinearModel,
    frequency_hz: f64,
    input_delays_s: &[f64],
) -> Option<FrequencyResponse> {
    let w = 2.0 * std::f64::consts::PI * frequency_hz;
    response_to(model, frequency_hz, &delayed_inputs(input_delays_s, w))
}

/// The rms of each output on a stationary random road whose front input
/// has the one-sided time PSD `road_psd(f)` (m^2/Hz): the integral of
/// |H(f)|^2 G_q(f) df from 0 to `max_frequency_hz` by the trapezoid rule on
/// a logarithmic grid of `points` frequencies from `min_frequency_hz`.
/// This is the variance identity of a linear system driven by a stationary
/// input; each input is the front one delayed by its `input_delays_s`.
pub fn output_rms_on_road(
    model: &LinearModel,
    input_delays_s: &[f64],
    road_psd: impl Fn(f64) -> f64,
    weight: impl Fn(usize, f64) -> f64,
    min_frequency_hz: f64,
    max_frequency_hz: f64,
    points: usize,
) -> Option<Vec<f64>> {
    let mut var = vec![0.0; model.n_outputs()];
    let ratio = (max_frequency_hz / min_frequency_hz).ln();
    let mut previous: Option<(f64, Vec<f64>)> = None;
    // The band [0, min_frequency_hz] is added as a rectangle at its upper
    // edge's value (negligible for accelerations and travels).
    for i in 0..points {
        let f = min_frequency_hz * (ratio * i as f64 / (points - 1) as f64).exp();
        let r = frequency_response(model, f, input_delays_s)?;
        let g = road_psd(f);
        let density: Vec<f64> = (0..model.n_outputs())
            .map(|k| {
                let h = r.gain(k) * weight(k, f);
                h * h * g
            })
            .collect();
        match &previous {
            None => {
                for (v, d) in var.iter_mut().zip(&density) {
                    *v += d * f;
                }
            }
            Some((f0, d0)) => {
                for ((v, d), d0) in var.iter_mut().zip(&density).zip(d0) {
                    *v += 0.5 * (d + d0) * (f - f0);
                }
            }
        }
        previous = Some((f, density));
    }
    Some(var.into_iter().map(f64::sqrt).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::{HalfCar, QuarterCar};

    /// The closed-form quarter-car body acceleration per road displacement,
    /// s^2 k_t (c_s s + k_s) / Delta(s) (CHECK-VALUES.md).
    fn closed_form(f: f64) -> Complex<f64> {
        let (ms, mu, ks, kt, cs) = (240.0, 36.0, 16000.0, 160000.0, 1400.0);
        let s = Complex::new(0.0, 2.0 * std::f64::consts::PI * f);
        let delta = s.powu(4) * (ms * mu)
            + s.powu(3) * ((ms + mu) * cs)
            + s * s * (ms * (ks + kt) + mu * ks)
            + s * (cs * kt)
            + ks * kt;
        s * s * kt * (s * cs + ks) / delta
    }

    #[test]
    fn quarter_car_body_accel_equals_closed_form_and_check_values() {
        let m = QuarterCar::paper().linear_model();
        // CHECK-VALUES.md: |H| at 0.5, 1, 2, 4, 8, 10, 20 Hz.
        let expect = [
            (0.5, 11.660),
            (1.0, 72.939),
            (2.0, 134.081),
            (4.0, 185.635),
            (8.0, 462.651),
            (10.0, 643.644),
            (20.0, 269.701),
        ];
        for (f, g) in expect {
            let r = frequency_response(&m, f, &[0.0]).unwrap();
            let cf = closed_form(f);
            assert!((r.outputs[0] - cf).norm() < 1e-9 * cf.norm(), "{f} Hz");
            assert!((r.gain(0) - g).abs() < 5e-4, "{f} Hz: {} vs {g}", r.gain(0));
        }
        // Travel z_u - z_s and tyre force k_t (q - z_u) against the same
        // closed form family: travel = -s^2 m_s k_t / Delta (from the body
        // equation m_s s^2 Z_s = (c_s s + k_s)(Z_u - Z_s)).
        for f in [0.7, 3.0, 12.0] {
            let r = frequency_response(&m, f, &[0.0]).unwrap();
            let h = closed_form(f);
            let travel =
                h * 240.0 / (Complex::new(0.0, 2.0 * std::f64::consts::PI * f) * 1400.0 + 16000.0);
            assert!((r.outputs[1] - travel).norm() < 1e-9 * travel.norm());
        }
    }

    #[test]
    fn half_car_with_unit_dynamic_index_is_two_independent_corners() {
        // I = M a b: the body is two point masses M b/(a+b) over the front
        // axle and M a/(a+b) over the rear one, so the CG heave is
        // (b z_f + a z_r)/(a+b) with z_f, z_r quarter-car responses, the
        // rear one delayed by tau.
        let h = HalfCar::paper();
        let m = h.linear_model();
        let (a, b) = (1.2, 1.3);
        let front = QuarterCar {
            sprung_mass_kg: 480.0 * b / (a + b),
            axle: h.front,
        }
        .linear_model();
        let rear = QuarterCar {
            sprung_mass_kg: 480.0 * a / (a + b),
            axle: h.rear,
        }
        .linear_model();
        let tau = h.delay_s(40.0 / 3.6);
        for f in [0.3, 1.1, 2.22, 5.0, 11.1, 25.0] {
            let w = 2.0 * std::f64::consts::PI * f;
            let r = frequency_response(&m, f, &[0.0, tau]).unwrap();
            let zf = frequency_response(&front, f, &[0.0]).unwrap().outputs[0];
            let zr = frequency_response(&rear, f, &[0.0]).unwrap().outputs[0]
                * Complex::from_polar(1.0, -w * tau);
            let heave = (zf * b + zr * a) / (a + b);
            assert!(
                (r.outputs[0] - heave).norm() < 1e-9 * heave.norm().max(1.0),
                "{f}"
            );
            let pitch = (zf - zr) / (a + b);
            assert!((r.outputs[1] - pitch).norm() < 1e-9 * pitch.norm().max(1.0));
        }
    }

    /// The local minimum of |CG heave accel / q_f| nearest `f0` on a fine grid.
    fn null_near(m: &LinearModel, tau: f64, f0: f64) -> (f64, f64, f64) {
        let mut best = (f0, f64::INFINITY);
        let mut peak: f64 = 0.0;
        let n = 2000;
        for i in 0..=n {
            let f = f0 * (0.75 + 0.5 * i as f64 / n as f64);
            let g = frequency_response(m, f, &[0.0, tau]).unwrap().gain(0);
            peak = peak.max(g);
            if g < best.1 {
                best = (f, g);
            }
        }
        (best.0, best.1, peak)
    }

    #[test]
    fn half_car_heave_has_wheelbase_filter_nulls_at_odd_half_delays() {
        // CHECK-VALUES.md: nulls near (2k+1)/(2 tau): 2.22, 6.67, 11.1 Hz at
        // 40 km/h (tau 0.225 s), 4.44, 13.3 Hz at 80 km/h (tau 0.1125 s).
        let h = HalfCar::paper();
        let m = h.linear_model();
        for (kmh, nulls) in [(40.0, vec![2.22, 6.67, 11.1]), (80.0, vec![4.44, 13.3])] {
            let tau = h.delay_s(kmh / 3.6);
            for f0 in nulls {
                let (f, g, peak) = null_near(&m, tau, f0);
                assert!(
                    (f - f0).abs() < 0.03 * f0,
                    "{kmh} km/h: null at {f} Hz, expected {f0}"
                );
                // |b + a e^{-jwt}| / (a+b) = 0.1/2.5 at the null: a deep dip.
                assert!(g < 0.2 * peak, "{kmh} km/h {f0} Hz: dip {g} vs {peak}");
            }
        }
    }

    #[test]
    fn quarter_car_rms_on_class_c_matches_check_values() {
        // CHECK-VALUES.md: class C (G_d(n0) = 256e-6 m^3, n0 = 0.1, n00 =
        // 0.011): rms body accel 1.155 / 1.628 m/s^2, travel 7.41 / 10.36 mm,
        // dynamic tyre force about 490 / 692 N at 40 / 80 km/h.
        let m = QuarterCar::paper().linear_model();
        for (kmh, acc, travel, tyre) in [
            (40.0, 1.155, 7.41e-3, 490.0),
            (80.0, 1.628, 10.36e-3, 692.0),
        ] {
            let v: f64 = kmh / 3.6;
            let psd = |f: f64| 0.01 * 256e-6 * v / (f * f + (0.011 * v).powi(2));
            let rms = output_rms_on_road(&m, &[0.0], psd, |_, _| 1.0, 1e-4, 500.0, 40_000).unwrap();
            assert!((rms[0] - acc).abs() < 1e-3, "{kmh}: accel {}", rms[0]);
            assert!((rms[1] - travel).abs() < 1e-5, "{kmh}: travel {}", rms[1]);
            assert!(
                (rms[2] - tyre).abs() < 0.02 * tyre,
                "{kmh}: tyre {}",
                rms[2]
            );
        }
    }
}
