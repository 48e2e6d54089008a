//! The full car's ride objectives (issue 18): a `[ride] scenario` naming a
//! full car takes the front-left wheel's travel spread and the seat's
//! Wk-weighted vertical acceleration from the full car's analytic response
//! to the two-track road (CONVENTIONS §9), not from the half car's.
//!
//! With h_i(f) the output per unit road at wheel i (no delay), tau_i the
//! wheel's delay behind the front axle and G_q(f) the single track's time
//! PSD, the output's PSD is
//! S_y(f) = G_q(f) sum_ij h_i conj(h_j) rho_ij(f / v) exp(-j w (tau_i - tau_j)),
//! rho_ij the coherency of the tracks the two wheels read (1 on one
//! track: with equal tracks the rear wheels read the front ones delayed;
//! isotropic kappa K1(kappa) at their lateral distance; 0 between distinct
//! independent tracks; 1 for identical tracks). Its integral over the grid
//! of [`super::RideQuadrature`] is the variance.

use nalgebra::{Complex, DMatrix};

use crate::road::two_track::isotropic_coherency;
use crate::road::TrackCoherence;
use crate::vehicle::{Channel, Corner, FullCar, WheelQuantity};

use super::{RideError, RideQuadrature};

/// A full-car ride scenario: the car (its front wheel rates replaced by
/// each candidate's, on both front corners) and how its tracks cohere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullCarRide {
    pub car: FullCar,
    pub track_coherence: TrackCoherence,
}

/// The coherency of the tracks under two wheels `dy_m` apart laterally at
/// spatial frequency `n` (cycle/m).
fn coherency(coherence: TrackCoherence, n: f64, dy_m: f64) -> f64 {
    let same_track = dy_m.abs() < 1e-9;
    match coherence {
        TrackCoherence::Identical => 1.0,
        TrackCoherence::Independent => f64::from(u8::from(same_track)),
        TrackCoherence::Isotropic => isotropic_coherency(n, dy_m.abs()),
    }
}

/// Per speed of `q`: the front-left travel's rms (m) and the seat's
/// Wk-weighted vertical acceleration rms (m/s^2) of `car` on the two-track
/// road (see the module doc). The travel's tail above the grid is added as
/// the half car's is: its last spectral gain times the road's variance
/// above the grid.
pub fn spectra(
    car: &FullCar,
    coherence: TrackCoherence,
    q: &RideQuadrature,
) -> Result<Vec<(f64, f64)>, RideError> {
    let model = car.linear_model();
    let travel = model
        .channel_index(Channel::AtCorner(Corner::FRONT_LEFT, WheelQuantity::Travel))
        .expect("the full car has a front-left travel");
    let seat = model
        .channel_index(Channel::SeatAccelZ)
        .expect("the full car has a seat");
    let lateral: Vec<f64> = model.wheels.iter().map(|w| w.lateral_m).collect();
    let behind: Vec<f64> = model.wheels.iter().map(|w| w.behind_front_axle_m).collect();
    let nw = lateral.len();
    let c = |m: &DMatrix<f64>| m.map(|v| Complex::new(v, 0.0));
    let (k, d, m, f) = (
        c(&model.stiffness),
        c(&model.damping),
        c(&model.mass),
        c(&model.forcing),
    );
    let o = &model.outputs;
    let rows = |i: usize| {
        (
            c(&o.displacement.rows(i, 1).into_owned()),
            c(&o.velocity.rows(i, 1).into_owned()),
            c(&o.acceleration.rows(i, 1).into_owned()),
            c(&o.input.rows(i, 1).into_owned()),
        )
    };
    let outputs = [rows(travel), rows(seat)];
    let mut var = vec![(0.0, 0.0); q.road.len()];
    let mut last_travel_gain2 = vec![0.0; q.road.len()];
    for (i, &w) in q.omega_rad_s.iter().enumerate() {
        let f_hz = w / (2.0 * std::f64::consts::PI);
        let jw = Complex::new(0.0, w);
        let w2 = Complex::new(w * w, 0.0);
        let dynamic = &k + &d * jw - &m * w2;
        // x = D^-1 F: one column per wheel's unit input.
        let x = dynamic.lu().solve(&f).ok_or(RideError::Singular(f_hz))?;
        let h: Vec<Vec<Complex<f64>>> = outputs
            .iter()
            .map(|(cd, cv, ca, cu)| {
                let y = cd * &x + cv * &x * jw - ca * &x * w2 + cu;
                y.iter().copied().collect()
            })
            .collect();
        for (kk, (psd, v, _)) in q.road.iter().enumerate() {
            let n = f_hz / v;
            let phase: Vec<Complex<f64>> = behind
                .iter()
                .map(|b| Complex::from_polar(1.0, -w * b / v))
                .collect();
            let density = |h: &[Complex<f64>]| {
                let mut s = 0.0;
                for a in 0..nw {
                    for b in 0..nw {
                        let r = coherency(coherence, n, lateral[a] - lateral[b]);
                        s += r * (h[a] * phase[a] * (h[b] * phase[b]).conj()).re;
                    }
                }
                s
            };
            let (t, a) = (density(&h[0]), density(&h[1]));
            let g = psd[i] * q.weight_hz[i];
            last_travel_gain2[kk] = t;
            var[kk].0 += t * g;
            var[kk].1 += q.wk2[i] * a * g;
        }
    }
    Ok(var
        .iter()
        .zip(&q.road)
        .zip(&last_travel_gain2)
        .map(|((v, road), g2)| ((v.0 + g2 * road.2).sqrt(), v.1.sqrt()))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optimize::ride::RideContext;
    use crate::road::iso8608_class_gd_n0_m3;
    use crate::vehicle::coupling::CoilOver;
    use crate::vehicle::HalfCar;

    fn context(speed_kmh: f64) -> RideContext {
        RideContext {
            vehicle: HalfCar::paper(),
            full_car: None,
            coil: CoilOver {
                coil_spring_rate_n_per_m: 30000.0,
                damper_rate_n_s_per_m: 2500.0,
            },
            road_gd_n0_m3: iso8608_class_gd_n0_m3("C").unwrap(),
            speeds_kmh: vec![speed_kmh],
        }
    }

    #[test]
    fn class_c_travel_and_seat_match_check_values() {
        // CHECK-VALUES "Full car", class C at 60 km/h, spectral rms over
        // 0.01-100 Hz, isotropic / identical / independent tracks: FL
        // travel 10.465 / 10.768 / 9.460 mm, seat a_wz (Wk) 0.6357 / 0.6958
        // / 0.6205 m/s^2. The 400-point logarithmic trapezoid (and the
        // travel's tail above 100 Hz, < 1e-6 of it) agrees within 0.3 %.
        let q = context(60.0).quadrature();
        let car = FullCar::check_values_car();
        for (coherence, travel_mm, wk) in [
            (TrackCoherence::Isotropic, 10.465, 0.6357),
            (TrackCoherence::Identical, 10.768, 0.6958),
            (TrackCoherence::Independent, 9.460, 0.6205),
        ] {
            let (t, a) = spectra(&car, coherence, &q).unwrap()[0];
            assert!(
                (1e3 * t / travel_mm - 1.0).abs() < 3e-3,
                "{coherence:?}: travel {} mm",
                1e3 * t
            );
            assert!((a / wk - 1.0).abs() < 3e-3, "{coherence:?}: seat {a}");
        }
    }

    #[test]
    fn identical_tracks_give_the_half_cars_travel() {
        // On identical tracks the symmetric full car is two half cars with
        // half the body (CONVENTIONS §9): its front-left travel spread is
        // the half car's front travel spread (the half car's own Schur
        // solve), to 1e-9, at 40 and 80 km/h.
        let car = FullCar::check_values_car();
        let half = HalfCar {
            sprung_mass_kg: 700.0,
            pitch_inertia_kg_m2: 1050.0,
            cg_to_front_axle_m: 1.1,
            cg_to_rear_axle_m: 1.4,
            front: car.front.wheel,
            rear: car.rear.wheel,
        };
        let mut ctx = context(40.0);
        ctx.speeds_kmh = vec![40.0, 80.0];
        let q = ctx.quadrature();
        let full = spectra(&car, TrackCoherence::Identical, &q).unwrap();
        let halves = ctx.spectra(&half, &q).unwrap();
        for (f, h) in full.iter().zip(&halves) {
            assert!((f.0 / h.0 - 1.0).abs() < 1e-9, "{} vs {}", f.0, h.0);
        }
    }
}
