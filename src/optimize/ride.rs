//! Ride objectives of the hardpoint optimization (issue 10): the alignment
//! change on the road actually driven, and the comfort, from the linear
//! half car with the front-to-rear delay tau = (a+b)/v, the candidate's
//! own full wheel rate (CONVENTIONS §7) and the road's PSD.
//!
//! For each speed v:
//! - the front travel's standard deviation sigma_s(v)^2 = integral of
//!   |H_travel(f)|^2 G_q(f) df, G_q(f) = G(f / v) / v the road's time PSD
//!   (the first-order ISO 8608 model of CONVENTIONS §5), H_travel with the
//!   rear input delayed by tau, on a logarithmic grid of
//!   [`FREQUENCY_POINTS`] from 0.01 to 100 Hz (the tail above, bounded by
//!   |H_travel(100 Hz)|^2 times the road's variance there, is added);
//! - toe_ride_rms = sqrt(E[(toe(s) - toe(0))^2]) over s ~ N(0, sigma_s^2),
//!   by Gauss-Hermite quadrature with the kinematic solver at the nodes
//!   (camber alike);
//! - the ISO 2631-1 Wk-weighted body acceleration, sqrt(integral of
//!   |W_k(f)|^2 |H_acc(f)|^2 G_q(f) df).
//!
//! Each objective is the mean over the speeds. The dynamic stiffness
//! K - w^2 M + j w C does not depend on the speed: it is factorized once
//! per frequency and serves every speed (only the rear input's phase
//! exp(-j w tau) changes).

use nalgebra::Complex;

use crate::analysis::wk_magnitude;
use crate::kinematics::{Design, KinematicsError, Linkage};
use crate::road::{iso8608_psd_m3, ISO8608_N00_CYCLE_PER_M, ISO8608_N0_CYCLE_PER_M};
use crate::vehicle::coupling::{coil_over_wheel_rates, CoilOver, CouplingError};
use crate::vehicle::HalfCar;

pub mod full_car;
pub use full_car::FullCarRide;

/// Gauss-Hermite nodes used: the quadrature is exact for polynomial
/// alignment curves up to degree 9 in the squared change; 10 nodes
/// converge the paper designs' values to 1e-6 (tests).
pub const GAUSS_HERMITE_NODES: usize = 10;
/// The frequency grid of the variance integrals: logarithmic, from
/// [`MIN_FREQUENCY_HZ`] to [`MAX_FREQUENCY_HZ`]; the travel's tail above it
/// is bounded in closed form and added (see [`RideContext::spectra`]).
pub const MIN_FREQUENCY_HZ: f64 = 0.01;
pub const MAX_FREQUENCY_HZ: f64 = 100.0;
pub const FREQUENCY_POINTS: usize = 400;

/// Everything a ride objective needs besides the candidate design: plain
/// data, built by the configuration layer from a ride scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct RideContext {
    /// The half car; its front wheel rates are replaced by each
    /// candidate's (the rear, masses, tyres and geometry are kept). For a
    /// full-car scenario, its in-phase equivalent (half the body's mass
    /// and pitch inertia), unused by the objectives.
    pub vehicle: HalfCar,
    /// A full-car scenario: the objectives come from the full car on its
    /// two-track road ([`full_car`]); `None`: from the half car.
    pub full_car: Option<FullCarRide>,
    /// The front coil-over (kept when the design changes).
    pub coil: CoilOver,
    /// G_d(n0) of the ISO 8608 road (m^3).
    pub road_gd_n0_m3: f64,
    pub speeds_kmh: Vec<f64>,
}

/// One speed's ride measures of a design.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RideAtSpeed {
    pub speed_kmh: f64,
    /// sigma_s (m): the front travel's (the full car's front-left wheel's).
    pub travel_rms_front_m: f64,
    pub toe_ride_rms_deg: f64,
    pub camber_ride_rms_deg: f64,
    /// The Wk-weighted body acceleration (m/s^2): the half car's at the CG,
    /// the full car's at the seat (vertical).
    pub wk_rms_body_accel_m_s2: f64,
}

/// A design's ride measures: per speed, and their means.
#[derive(Debug, Clone, PartialEq)]
pub struct RideValues {
    pub speeds: Vec<RideAtSpeed>,
    /// The full front wheel rate used (N/m) and the wheel damping (N s/m).
    pub wheel_rate_n_per_m: f64,
    pub wheel_damping_n_s_per_m: f64,
}

impl RideValues {
    fn mean(&self, f: impl Fn(&RideAtSpeed) -> f64) -> f64 {
        self.speeds.iter().map(f).sum::<f64>() / self.speeds.len().max(1) as f64
    }
    pub fn toe_ride_rms_deg(&self) -> f64 {
        self.mean(|s| s.toe_ride_rms_deg)
    }
    pub fn camber_ride_rms_deg(&self) -> f64 {
        self.mean(|s| s.camber_ride_rms_deg)
    }
    pub fn wk_rms_body_accel_m_s2(&self) -> f64 {
        self.mean(|s| s.wk_rms_body_accel_m_s2)
    }
}

/// Why a design has no ride values.
#[derive(Debug, thiserror::Error)]
pub enum RideError {
    #[error(transparent)]
    Coupling(#[from] CouplingError),
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    #[error("the dynamic stiffness is singular at {0} Hz")]
    Singular(f64),
}

/// The physicists' Gauss-Hermite rule of `n` nodes: integral of
/// exp(-x^2) g(x) dx ~ sum w_i g(x_i), by the Golub-Welsch eigenvalue
/// method (the Jacobi matrix of the Hermite polynomials, off-diagonal
/// sqrt(k/2); weights sqrt(pi) times the first eigenvector components
/// squared).
pub fn gauss_hermite(n: usize) -> Vec<(f64, f64)> {
    let mut j = nalgebra::DMatrix::<f64>::zeros(n, n);
    for k in 1..n {
        let b = (k as f64 / 2.0).sqrt();
        j[(k, k - 1)] = b;
        j[(k - 1, k)] = b;
    }
    let eig = j.symmetric_eigen();
    let mut nodes: Vec<(f64, f64)> = (0..n)
        .map(|i| {
            let v0 = eig.eigenvectors[(0, i)];
            (eig.eigenvalues[i], std::f64::consts::PI.sqrt() * v0 * v0)
        })
        .collect();
    nodes.sort_by(|a, b| a.0.total_cmp(&b.0));
    nodes
}

/// The one-sided time PSD of the road's front input at `speed_m_s`
/// (m^2/Hz): G(f / v) / v.
pub fn road_time_psd(gd_n0_m3: f64, speed_m_s: f64, f_hz: f64) -> f64 {
    iso8608_psd_m3(gd_n0_m3, f_hz / speed_m_s) / speed_m_s
}

/// The integral of G_q from `f_hz` to infinity (m^2): the road's variance
/// above a frequency, G_d n0^2 / n00 (pi/2 - atan(n / n00)), n = f / v.
fn road_tail_m2(gd_n0_m3: f64, speed_m_s: f64, f_hz: f64) -> f64 {
    let (n0, n00) = (ISO8608_N0_CYCLE_PER_M, ISO8608_N00_CYCLE_PER_M);
    let n = f_hz / speed_m_s;
    gd_n0_m3 * n0 * n0 / n00 * (std::f64::consts::FRAC_PI_2 - (n / n00).atan())
}

/// The frequency grid of the variance integrals with what does not depend
/// on the design: trapezoid weights, |W_k|^2, and the road's time PSD at
/// each speed; and the Gauss-Hermite nodes. Built once per optimization.
#[derive(Debug, Clone, PartialEq)]
pub struct RideQuadrature {
    pub nodes: Vec<(f64, f64)>,
    omega_rad_s: Vec<f64>,
    /// Trapezoid weight (Hz) of each grid frequency.
    weight_hz: Vec<f64>,
    wk2: Vec<f64>,
    /// Per speed: G_q at each frequency (m^2/Hz), the speed (m/s), and the
    /// road's variance above the grid (m^2).
    road: Vec<(Vec<f64>, f64, f64)>,
}

/// 2x2 complex matrix inverse (None when singular).
fn inverse2(m: [[Complex<f64>; 2]; 2]) -> Option<[[Complex<f64>; 2]; 2]> {
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    if det.norm() == 0.0 || !det.norm().is_finite() {
        return None;
    }
    Some([
        [m[1][1] / det, -m[0][1] / det],
        [-m[1][0] / det, m[0][0] / det],
    ])
}

impl RideContext {
    /// The grid and nodes for this context's speeds and road:
    /// [`FREQUENCY_POINTS`] frequencies, [`GAUSS_HERMITE_NODES`] nodes.
    pub fn quadrature(&self) -> RideQuadrature {
        self.quadrature_with(FREQUENCY_POINTS, GAUSS_HERMITE_NODES)
    }

    /// The grid of `points` frequencies and `nodes` Gauss-Hermite nodes.
    pub fn quadrature_with(&self, points: usize, nodes: usize) -> RideQuadrature {
        let points = points.max(2);
        let ratio = (MAX_FREQUENCY_HZ / MIN_FREQUENCY_HZ).ln();
        let f: Vec<f64> = (0..points)
            .map(|i| MIN_FREQUENCY_HZ * (ratio * i as f64 / (points - 1) as f64).exp())
            .collect();
        let mut weight_hz = vec![0.0; f.len()];
        for i in 1..f.len() {
            let h = 0.5 * (f[i] - f[i - 1]);
            weight_hz[i - 1] += h;
            weight_hz[i] += h;
        }
        let road = self
            .speeds_kmh
            .iter()
            .map(|&kmh| {
                let v = crate::road::speed_m_s(kmh);
                (
                    f.iter()
                        .map(|&fi| road_time_psd(self.road_gd_n0_m3, v, fi))
                        .collect(),
                    v,
                    road_tail_m2(self.road_gd_n0_m3, v, MAX_FREQUENCY_HZ),
                )
            })
            .collect();
        RideQuadrature {
            nodes: gauss_hermite(nodes),
            omega_rad_s: f.iter().map(|fi| 2.0 * std::f64::consts::PI * fi).collect(),
            weight_hz,
            wk2: f.iter().map(|&fi| wk_magnitude(fi).powi(2)).collect(),
            road,
        }
    }

    /// For the half car `car`, at each speed: the front travel's rms (m),
    /// the body acceleration's rms and its Wk-weighted rms (m/s^2).
    ///
    /// The dynamic stiffness D = K - w^2 M + j w C has the body block
    /// (z, theta) and a diagonal wheel block (the wheels touch only the
    /// body): D x = F (forcing on the wheels only) is solved by the Schur
    /// complement, x_b = -(A - B W^-1 B^T)^-1 B W^-1 F_w, x_w = W^-1 (F_w
    /// - B^T x_b), once per frequency for the front and the rear input.
    pub fn spectra(
        &self,
        car: &HalfCar,
        q: &RideQuadrature,
    ) -> Result<Vec<(f64, f64, f64)>, RideError> {
        let model = car.linear_model();
        let (m, c, k) = (&model.mass, &model.damping, &model.stiffness);
        let (ktf, ktr) = (model.forcing[(2, 0)], model.forcing[(3, 1)]);
        let a = car.cg_to_front_axle_m;
        let wheelbase = car.wheelbase_m();
        let mut var = vec![(0.0, 0.0, 0.0); q.road.len()];
        let mut last_travel_gain2 = vec![0.0; q.road.len()];
        let d =
            |i: usize, j: usize, w: f64| Complex::new(k[(i, j)] - w * w * m[(i, j)], w * c[(i, j)]);
        for (i, &w) in q.omega_rad_s.iter().enumerate() {
            let f_hz = w / (2.0 * std::f64::consts::PI);
            let a_blk = [[d(0, 0, w), d(0, 1, w)], [d(1, 0, w), d(1, 1, w)]];
            let b_blk = [[d(0, 2, w), d(0, 3, w)], [d(1, 2, w), d(1, 3, w)]];
            let (w0, w1) = (d(2, 2, w), d(3, 3, w));
            if w0.norm() == 0.0 || w1.norm() == 0.0 {
                return Err(RideError::Singular(f_hz));
            }
            let winv = [Complex::new(1.0, 0.0) / w0, Complex::new(1.0, 0.0) / w1];
            // S = A - B W^-1 B^T.
            let mut schur = a_blk;
            for (r, row) in schur.iter_mut().enumerate() {
                for (cc, v) in row.iter_mut().enumerate() {
                    *v -=
                        b_blk[r][0] * winv[0] * b_blk[cc][0] + b_blk[r][1] * winv[1] * b_blk[cc][1];
                }
            }
            let sinv = inverse2(schur).ok_or(RideError::Singular(f_hz))?;
            // One wheel forced by k_t (front: wheel 0, rear: wheel 1).
            let solve = |wheel: usize, kt: f64| {
                let fw = Complex::new(kt, 0.0) * winv[wheel];
                let rhs = [-b_blk[0][wheel] * fw, -b_blk[1][wheel] * fw];
                let xb = [
                    sinv[0][0] * rhs[0] + sinv[0][1] * rhs[1],
                    sinv[1][0] * rhs[0] + sinv[1][1] * rhs[1],
                ];
                let mut xw = [Complex::new(0.0, 0.0); 2];
                for (j, x) in xw.iter_mut().enumerate() {
                    let force = if j == wheel {
                        Complex::new(kt, 0.0)
                    } else {
                        Complex::new(0.0, 0.0)
                    };
                    *x = (force - b_blk[0][j] * xb[0] - b_blk[1][j] * xb[1]) * winv[j];
                }
                (xb, xw)
            };
            let (xbf, xwf) = solve(0, ktf);
            let (xbr, xwr) = solve(1, ktr);
            let (tf, tr) = (xwf[0] - xbf[0] - xbf[1] * a, xwr[0] - xbr[0] - xbr[1] * a);
            let (af, ar) = (xbf[0] * (-w * w), xbr[0] * (-w * w));
            for (kk, (psd, v, _)) in q.road.iter().enumerate() {
                let phase = Complex::from_polar(1.0, -w * wheelbase / v);
                let t = (tf + tr * phase).norm_sqr();
                let acc = (af + ar * phase).norm_sqr();
                let g = psd[i] * q.weight_hz[i];
                last_travel_gain2[kk] = t;
                let e = &mut var[kk];
                e.0 += t * g;
                e.1 += acc * g;
                e.2 += q.wk2[i] * acc * g;
            }
        }
        Ok(var
            .iter()
            .zip(&q.road)
            .zip(&last_travel_gain2)
            .map(|((v, road), g2)| {
                // Above MAX_FREQUENCY_HZ the unsprung mass isolates the
                // wheel (|H_travel|^2 falls as f^-4, 1.3e-4 at 100 Hz for
                // the paper car): the tail is bounded by its last value
                // times the road's variance above the grid, added.
                let tail = g2 * road.2;
                ((v.0 + tail).sqrt(), v.1.sqrt(), v.2.sqrt())
            })
            .collect())
    }

    /// The half car with `design` in front, keeping the coil-over: the full
    /// wheel rate k_coil MR^2 + (W / MR) dMR/ds and c_damper MR^2.
    pub fn car_with(&self, design: &Design) -> Result<HalfCar, RideError> {
        let (w, _) = self.vehicle.static_sprung_loads_n();
        let rates = coil_over_wheel_rates(design, self.coil, w)?;
        let mut car = self.vehicle;
        car.front.spring_rate_n_per_m = rates.wheel_rate_n_per_m;
        car.front.damping_n_s_per_m = rates.wheel_damping_n_s_per_m;
        Ok(car)
    }

    /// The ride values of `design` (see the module doc).
    pub fn evaluate(&self, design: &Design, q: &RideQuadrature) -> Result<RideValues, RideError> {
        // The full car: its front-left travel and the seat's Wk-weighted
        // vertical acceleration on the two-track road.
        let (spectra, wheel_rates) = match &self.full_car {
            Some(fc) => {
                let w = fc.car.static_sprung_loads_n()[0];
                let rates = coil_over_wheel_rates(design, self.coil, w)?;
                let mut full = fc.car;
                full.front.wheel.spring_rate_n_per_m = rates.wheel_rate_n_per_m;
                full.front.wheel.damping_n_s_per_m = rates.wheel_damping_n_s_per_m;
                let s = full_car::spectra(&full, fc.track_coherence, q)?;
                (
                    s.into_iter().map(|(t, wk)| (t, f64::NAN, wk)).collect(),
                    (rates.wheel_rate_n_per_m, rates.wheel_damping_n_s_per_m),
                )
            }
            None => {
                let car = self.car_with(design)?;
                (
                    self.spectra(&car, q)?,
                    (car.front.spring_rate_n_per_m, car.front.damping_n_s_per_m),
                )
            }
        };
        let nodes = &q.nodes;
        let linkage = Linkage::new(design)?;
        let design_point = linkage.bump_point(&linkage.design_state());
        let mut speeds = Vec::with_capacity(spectra.len());
        for (&speed_kmh, &(sigma_m, _, wk)) in self.speeds_kmh.iter().zip(&spectra) {
            let (toe, camber) = alignment_rms(&linkage, &design_point, sigma_m * 1e3, nodes)?;
            speeds.push(RideAtSpeed {
                speed_kmh,
                travel_rms_front_m: sigma_m,
                toe_ride_rms_deg: toe,
                camber_ride_rms_deg: camber,
                wk_rms_body_accel_m_s2: wk,
            });
        }
        Ok(RideValues {
            speeds,
            wheel_rate_n_per_m: wheel_rates.0,
            wheel_damping_n_s_per_m: wheel_rates.1,
        })
    }
}

/// rms toe and camber change (deg) over a Gaussian travel of standard
/// deviation `sigma_mm`: sqrt(sum w_i (toe(sqrt2 sigma x_i) - toe(0))^2 /
/// sqrt(pi)), the nodes solved by continuation from the design position.
pub fn alignment_rms(
    linkage: &Linkage,
    design_point: &crate::kinematics::BumpPoint,
    sigma_mm: f64,
    nodes: &[(f64, f64)],
) -> Result<(f64, f64), RideError> {
    let mut toe = 0.0;
    let mut camber = 0.0;
    let norm = std::f64::consts::PI.sqrt();
    // Upward from the design position through the positive nodes, then
    // downward through the negative ones (continuation on one branch).
    let split = nodes.partition_point(|(x, _)| *x < 0.0);
    for range in [split..nodes.len(), 0..split] {
        let mut state = linkage.design_state();
        let idx: Vec<usize> = if range.start == split {
            range.collect()
        } else {
            range.rev().collect()
        };
        for i in idx {
            let (x, w) = nodes[i];
            let t = std::f64::consts::SQRT_2 * sigma_mm * x;
            state = linkage.step(&state, t, 0.0)?;
            let p = linkage.bump_point(&state);
            toe += w / norm * (p.toe_deg - design_point.toe_deg).powi(2);
            camber += w / norm * (p.camber_deg - design_point.camber_deg).powi(2);
        }
    }
    Ok((toe.sqrt(), camber.sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 10-node rule integrates exp(-x^2) x^(2k) exactly up to k = 9:
    /// sqrt(pi) (2k-1)!! / 2^k; its weights sum to sqrt(pi).
    #[test]
    fn gauss_hermite_integrates_even_moments_exactly() {
        let nodes = gauss_hermite(10);
        let pi = std::f64::consts::PI;
        let mut exact = pi.sqrt();
        for k in 0..10 {
            let q: f64 = nodes.iter().map(|(x, w)| w * x.powi(2 * k)).sum();
            assert!((q / exact - 1.0).abs() < 1e-10, "k = {k}: {q} vs {exact}");
            exact *= (2 * k + 1) as f64 / 2.0;
        }
    }

    fn paper_coil() -> RideContext {
        RideContext {
            full_car: None,
            vehicle: HalfCar::paper(),
            coil: CoilOver {
                coil_spring_rate_n_per_m: 28557.666277356893,
                damper_rate_n_s_per_m: 2521.723785230251,
            },
            road_gd_n0_m3: 256e-6,
            speeds_kmh: vec![40.0, 80.0],
        }
    }

    /// CHECK-VALUES "Alignment in ride" (paper-coil.toml's coil-over, class
    /// C, the analytic linear half car): paper-original travel rms 7.535 /
    /// 10.533 mm, toe change rms 0.1507 / 0.2108 deg, camber 0.1139 /
    /// 0.1597 deg at 40 / 80 km/h; paper-optimized 7.675 / 10.724 mm,
    /// 0.3221 / 0.4504 deg, 0.1829 / 0.2559 deg (to the table's digits).
    #[test]
    fn paper_designs_match_the_check_values() {
        let ctx = paper_coil();
        let nodes = ctx.quadrature();
        for (file, expect) in [
            (
                "scenarios/designs/paper-original.toml",
                [[7.535, 0.1507, 0.1139], [10.533, 0.2108, 0.1597]],
            ),
            (
                "scenarios/designs/paper-optimized.toml",
                [[7.675, 0.3221, 0.1829], [10.724, 0.4504, 0.2559]],
            ),
        ] {
            let d = crate::config::design::load_design(file).unwrap();
            let v = ctx.evaluate(&d, &nodes).unwrap();
            for (s, e) in v.speeds.iter().zip(expect) {
                let got = [
                    s.travel_rms_front_m * 1e3,
                    s.toe_ride_rms_deg,
                    s.camber_ride_rms_deg,
                ];
                eprintln!("{file} {} km/h: {got:?}", s.speed_kmh);
                assert!(
                    (got[0] / e[0] - 1.0).abs() < 2e-4,
                    "{file}: travel {got:?} vs {e:?}"
                );
                assert!(
                    (got[1] / e[1] - 1.0).abs() < 5e-4,
                    "{file}: toe {got:?} vs {e:?}"
                );
                assert!(
                    (got[2] / e[2] - 1.0).abs() < 5e-4,
                    "{file}: camber {got:?} vs {e:?}"
                );
            }
        }
    }

    /// The shipped quadrature is converged: 400 frequencies against 8000
    /// agree to 1e-4 in every value (the variance integrands are smooth on
    /// the log grid), and 10 Gauss-Hermite nodes against 16 to 0.1 % (the
    /// issue's requirement) for both paper designs.
    #[test]
    fn quadrature_is_converged() {
        let ctx = paper_coil();
        let (q, fine, more_nodes) = (
            ctx.quadrature(),
            ctx.quadrature_with(8000, GAUSS_HERMITE_NODES),
            ctx.quadrature_with(FREQUENCY_POINTS, 16),
        );
        for file in [
            "scenarios/designs/paper-original.toml",
            "scenarios/designs/paper-optimized.toml",
        ] {
            let d = crate::config::design::load_design(file).unwrap();
            let (a, b, c) = (
                ctx.evaluate(&d, &q).unwrap(),
                ctx.evaluate(&d, &fine).unwrap(),
                ctx.evaluate(&d, &more_nodes).unwrap(),
            );
            for ((x, y), z) in a.speeds.iter().zip(&b.speeds).zip(&c.speeds) {
                for (u, v) in [
                    (x.travel_rms_front_m, y.travel_rms_front_m),
                    (x.toe_ride_rms_deg, y.toe_ride_rms_deg),
                    (x.camber_ride_rms_deg, y.camber_ride_rms_deg),
                    (x.wk_rms_body_accel_m_s2, y.wk_rms_body_accel_m_s2),
                ] {
                    assert!((u / v - 1.0).abs() < 1e-4, "{file}: grid {u} vs {v}");
                }
                for (u, v) in [
                    (x.toe_ride_rms_deg, z.toe_ride_rms_deg),
                    (x.camber_ride_rms_deg, z.camber_ride_rms_deg),
                ] {
                    assert!((u / v - 1.0).abs() < 1e-3, "{file}: nodes {u} vs {v}");
                }
            }
        }
    }

    /// The analytic Wk-weighted body acceleration agrees with the linear
    /// half car's own variance identity (vehicle::frf::output_rms_on_road,
    /// the generic LU path) for paper-original at 40 and 80 km/h, to 1e-3
    /// (different grids); the Schur-complement solve is the same physics.
    #[test]
    fn wk_rms_matches_the_generic_frf_integral() {
        let ctx = paper_coil();
        let d =
            crate::config::design::load_design("scenarios/designs/paper-original.toml").unwrap();
        let car = ctx.car_with(&d).unwrap();
        let spectra = ctx.spectra(&car, &ctx.quadrature_with(4000, 10)).unwrap();
        let model = car.linear_model();
        let body = model
            .channel_index(crate::vehicle::Channel::BodyAccel)
            .unwrap();
        let travel = model
            .channel_index(crate::vehicle::Channel::Travel(
                crate::kinematics::Axle::Front,
            ))
            .unwrap();
        for (kmh, s) in ctx.speeds_kmh.iter().zip(&spectra) {
            let v = crate::road::speed_m_s(*kmh);
            let delays = model.input_delays_s(v);
            let weighted = crate::vehicle::frf::output_rms_on_road(
                &model,
                &delays,
                |f| road_time_psd(256e-6, v, f),
                |k, f| if k == body { wk_magnitude(f) } else { 1.0 },
                MIN_FREQUENCY_HZ,
                MAX_FREQUENCY_HZ,
                4000,
            )
            .unwrap();
            assert!(
                (s.2 / weighted[body] - 1.0).abs() < 1e-3,
                "{kmh}: {} vs {}",
                s.2,
                weighted[body]
            );
            // (Both integrals stop at 100 Hz; the travel's tail beyond is
            // below 1e-6 of its variance.)
            let t = weighted[travel];
            assert!((s.0 / t - 1.0).abs() < 1e-3, "{kmh}: {} vs {t}", s.0);
        }
    }

    /// The road's time-PSD tail integral equals a direct trapezoid sum of
    /// G_q (from 100 Hz to 1e6 Hz plus the closed form beyond).
    #[test]
    fn road_tail_is_the_integral_of_the_psd() {
        let (g, v) = (256e-6, 80.0 / 3.6);
        let n = 200_000;
        let (f0, f1): (f64, f64) = (100.0, 1e6);
        let r = (f1 / f0).ln();
        let mut sum = 0.0;
        let mut prev = (f0, road_time_psd(g, v, f0));
        for i in 1..=n {
            let f = f0 * (r * i as f64 / n as f64).exp();
            let p = road_time_psd(g, v, f);
            sum += 0.5 * (p + prev.1) * (f - prev.0);
            prev = (f, p);
        }
        sum += road_tail_m2(g, v, f1);
        let tail = road_tail_m2(g, v, f0);
        assert!((sum / tail - 1.0).abs() < 1e-6, "{sum} vs {tail}");
    }
}
