//! What the nonlinear model adds for the full car (CONVENTIONS §9): the
//! anti-roll bars between an axle's two wheels, the body's and the seat's
//! outputs, and the static equilibrium of a body on four wheels (whose
//! four body points need not lie in a plane when the road under the
//! wheels is uneven at the start).

use nalgebra::{DMatrix, DVector};

use crate::field::FieldError;

use crate::kinematics::Axle;

use super::full_car::Seat;
use super::Side;

/// The most wheels a nonlinear model has (the full car's four).
pub const MAX_WHEELS: usize = 4;

/// An anti-roll bar as its wheel-rate equivalent k_arb (CONVENTIONS §9):
/// the energy 1/2 k_arb (s_L - s_R)^2, a force k_arb (s_L - s_R) down on
/// the left wheel and up on the left body point (the opposite on the
/// right) when s_L > s_R. Unloaded while both wheels travel alike.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AntiRollBar {
    /// The model's index of the axle's left wheel.
    pub left: usize,
    /// The model's index of the axle's right wheel.
    pub right: usize,
    /// k_arb (N/m).
    pub rate_n_per_m: f64,
}

impl AntiRollBar {
    /// The force on the left wheel's suspension, k_arb (s_L - s_R) (N,
    /// added to its F_w; the right wheel's F_w takes minus it).
    #[inline]
    pub fn force_n(&self, travel_m: &[f64; MAX_WHEELS]) -> f64 {
        self.rate_n_per_m * (travel_m[self.left] - travel_m[self.right])
    }

    /// Its stored energy 1/2 k_arb (s_L - s_R)^2 (J).
    pub fn energy_j(&self, travel_m: &[f64; MAX_WHEELS]) -> f64 {
        let d = travel_m[self.left] - travel_m[self.right];
        0.5 * self.rate_n_per_m * d * d
    }

    /// Its wheels are a left and a right wheel of one axle of `wheels`
    /// (each wheel's axle and side, in the model's order), its rate finite
    /// and >= 0.
    pub(super) fn check(&self, wheels: &[(Axle, Option<Side>)]) -> Result<(), FieldError> {
        let (l, r) = (wheels.get(self.left), wheels.get(self.right));
        let ok = match (l, r) {
            (Some(l), Some(r)) => l.0 == r.0 && l.1 == Some(Side::Left) && r.1 == Some(Side::Right),
            _ => false,
        };
        if !ok {
            return Err(FieldError::new(
                "anti_roll_bar",
                format!("wheels {} and {}", self.left, self.right),
                "the left and the right wheel of one axle",
            ));
        }
        if !(self.rate_n_per_m.is_finite() && self.rate_n_per_m >= 0.0) {
            let axle = wheels[self.left].0.name();
            return Err(FieldError::new(
                format!("{axle}.anti_roll_bar_n_per_m"),
                self.rate_n_per_m.to_string(),
                "a finite wheel-rate equivalent >= 0 in N/m",
            ));
        }
        Ok(())
    }
}

/// Writes the full car's body outputs after the CG's heave acceleration
/// ([`super::full_car`]'s order) at state `x` with derivative `dx` into
/// `y`; returns how many: theta'', phi'', phi (deg), z'' + x_s theta'' +
/// y_s phi'', -h theta'', -h phi'' (CONVENTIONS §9, kinematic seat).
pub(super) fn body_outputs(seat: &Seat, x: &[f64], dx: &[f64], y: &mut [f64]) -> usize {
    let n = x.len() / 2;
    let (z_acc, theta_acc, phi_acc) = (dx[n], dx[n + 1], dx[n + 2]);
    y[0] = theta_acc;
    y[1] = phi_acc;
    y[2] = x[2].to_degrees();
    y[3] = z_acc + seat.forward_of_cg_m * theta_acc + seat.left_of_centre_m * phi_acc;
    y[4] = -seat.height_above_cg_m * theta_acc;
    y[5] = -seat.height_above_cg_m * phi_acc;
    6
}

/// The full car's static state under road heights `road_m` (one per
/// wheel at `positions_m`, its (x, y) from the CG, with its static travel
/// `static_travel_m`): the body pose (z, theta, phi) that best fits the
/// four body points q_i - s_i (each wheel at its static travel and load),
/// then Newton's method on the seven accelerations at rest (a central
/// difference Jacobian), so that an uneven start loads the bars and the
/// warp as it must. `accelerations` writes the model's accelerations at a
/// state (`false` outside its tables). On a level start the first guess is
/// the equilibrium.
pub(super) fn static_state(
    positions_m: &[(f64, f64)],
    static_travel_m: &[f64],
    road_m: &[f64],
    accelerations: impl Fn(&[f64], &mut [f64]) -> bool,
) -> Vec<f64> {
    let nw = positions_m.len();
    let n = 3 + nw;
    let mut x = vec![0.0; 2 * n];
    // Least squares: rows [1, x_i, y_i] (z, theta, phi) = q_i - s_i.
    let t = DMatrix::from_fn(nw, 3, |i, j| match j {
        0 => 1.0,
        1 => positions_m[i].0,
        _ => positions_m[i].1,
    });
    let p = DVector::from_fn(nw, |i, _| road_m[i] - static_travel_m[i]);
    if let Ok(pose) = t.svd(true, true).solve(&p, 1e-12) {
        x[..3].copy_from_slice(pose.as_slice());
    }
    x[3..n].copy_from_slice(&road_m[..nw]);
    let residual = |x: &[f64]| -> Option<DVector<f64>> {
        let mut acc = vec![0.0; n];
        accelerations(x, &mut acc).then(|| DVector::from_vec(acc))
    };
    let guess = x.clone();
    for _ in 0..20 {
        let Some(r) = residual(&x) else {
            return guess;
        };
        if r.amax() < 1e-11 {
            return x;
        }
        let h = 1e-7;
        let mut jac = DMatrix::zeros(n, n);
        for j in 0..n {
            let mut up = x.clone();
            let mut down = x.clone();
            up[j] += h;
            down[j] -= h;
            let (Some(ru), Some(rd)) = (residual(&up), residual(&down)) else {
                return guess;
            };
            jac.set_column(j, &((ru - rd) / (2.0 * h)));
        }
        let Some(delta) = jac.lu().solve(&r) else {
            return guess;
        };
        for (xi, d) in x[..n].iter_mut().zip(delta.iter()) {
            *xi -= d;
        }
    }
    match residual(&x) {
        Some(r) if r.amax() < 1e-6 => x,
        _ => guess,
    }
}
