//! Time-domain simulation of the ride models.
//!
//! Two steppers advance a model by a fixed step with the road input held
//! first-order (linearly interpolated) over the step, behind one
//! interface ([`Stepper`]):
//! - [`exact::ExactStepper`]: linear models, exactly, by the matrix
//!   exponential (x[k+1] = Phi x[k] + Gamma0 u[k] + Gamma1 u[k+1]);
//! - [`ode::OdeStepper`]: any [`Dynamics`] (later nonlinear models) with
//!   ode_solvers' Rk4 or Dopri5.
//!
//! [`run`] streams a ride setup ([`setup::RideSetup`]): road -> stepper ->
//! history rows, statistics, FRF.

pub mod coupled;
pub mod exact;
mod full_car;
pub mod nonlinear;
pub mod ode;
mod record;
pub mod result;
pub mod run;
pub mod setup;

use crate::field::FieldError;
use crate::vehicle::{StateSpace, Vehicle};

pub use coupled::AxleDesign;
pub use exact::ExactStepper;
pub use ode::{OdeMethod, OdeStepper};
pub use run::{run_speed, run_speed_with, RunError, SpeedResult};
pub use setup::{speed_m_s, DynamicsKind, FrfSettings, ModelKind, RideSetup};

/// A simulation failure.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    #[error("step_s = {step_s}: too large for the model's fastest mode ({fastest_hz:.3} Hz); expected step_s <= {max_step_s:.6} s (at least {STEPS_PER_FASTEST_PERIOD} steps per period)")]
    StepTooLarge {
        step_s: f64,
        max_step_s: f64,
        fastest_hz: f64,
    },
    #[error("step_s = {0}: expected a positive finite time step (s)")]
    BadStep(f64),
    #[error("model dimensions ({what}) do not match the stepper: got {got}, expected {expected}")]
    Dimension {
        what: &'static str,
        got: usize,
        expected: usize,
    },
    #[error("ODE integration failed: {0}")]
    Integration(String),
}

/// Steps per period of the fastest mode the step must allow (the step
/// criterion): a coarser step would no longer resolve the wheel-hop mode
/// in the outputs, and Rk4 would lose accuracy (its stability limit is
/// about 2.8 / |lambda|, 2.2 steps per period).
pub const STEPS_PER_FASTEST_PERIOD: f64 = 10.0;

/// The largest admissible step for `ss`: 2 pi / (10 |lambda|max(A)).
pub fn max_step_s(ss: &StateSpace) -> f64 {
    2.0 * std::f64::consts::PI / (STEPS_PER_FASTEST_PERIOD * ss.fastest_mode_rad_s())
}

/// Checks `step_s` against [`max_step_s`].
pub fn check_step(ss: &StateSpace, step_s: f64) -> Result<(), SimError> {
    if !(step_s.is_finite() && step_s > 0.0) {
        return Err(SimError::BadStep(step_s));
    }
    let max = max_step_s(ss);
    if step_s > max {
        return Err(SimError::StepTooLarge {
            step_s,
            max_step_s: max,
            fastest_hz: ss.fastest_mode_rad_s() / (2.0 * std::f64::consts::PI),
        });
    }
    Ok(())
}

/// The step rule for `vehicle`'s model as a check of the field `step_s`
/// ([`check_step`], worded for a scenario file).
pub fn check_step_s(vehicle: &Vehicle, step_s: f64) -> Result<(), FieldError> {
    let ss = StateSpace::from_model(&vehicle.linear_model())
        .ok_or_else(|| FieldError::new("vehicle", "(singular mass matrix)", "positive masses"))?;
    check_step(&ss, step_s).map_err(|e| match e {
        SimError::StepTooLarge {
            max_step_s,
            fastest_hz,
            ..
        } => FieldError::new(
            "step_s",
            step_s.to_string(),
            format!(
                "<= {} s: at least {} steps per period of the model's fastest mode ({} Hz)",
                significant(max_step_s),
                STEPS_PER_FASTEST_PERIOD,
                significant(fastest_hz)
            ),
        ),
        other => FieldError::new("step_s", step_s.to_string(), other.to_string()),
    })
}

pub(crate) use crate::field::significant;

/// A model's continuous dynamics `x' = f(x, u)` and outputs `y = g(x, u)`:
/// the interface the ODE steppers integrate (linear now, nonlinear later).
pub trait Dynamics: Send + Sync {
    fn n_states(&self) -> usize;
    fn n_inputs(&self) -> usize;
    fn n_outputs(&self) -> usize;
    /// Writes x' into `d_state`.
    fn derivative(&self, state: &[f64], input: &[f64], d_state: &mut [f64]);
    /// Writes y into `out`.
    fn outputs(&self, state: &[f64], input: &[f64], out: &mut [f64]);
}

impl Dynamics for StateSpace {
    fn n_states(&self) -> usize {
        StateSpace::n_states(self)
    }
    fn n_inputs(&self) -> usize {
        StateSpace::n_inputs(self)
    }
    fn n_outputs(&self) -> usize {
        StateSpace::n_outputs(self)
    }
    fn derivative(&self, state: &[f64], input: &[f64], d_state: &mut [f64]) {
        for (i, d) in d_state.iter_mut().enumerate() {
            let ax: f64 = self.a.row(i).iter().zip(state).map(|(a, x)| a * x).sum();
            let bu: f64 = self.b.row(i).iter().zip(input).map(|(b, u)| b * u).sum();
            *d = ax + bu;
        }
    }
    fn outputs(&self, state: &[f64], input: &[f64], out: &mut [f64]) {
        for (i, y) in out.iter_mut().enumerate() {
            let cx: f64 = self.c.row(i).iter().zip(state).map(|(c, x)| c * x).sum();
            let du: f64 = self.d.row(i).iter().zip(input).map(|(d, u)| d * u).sum();
            *y = cx + du;
        }
    }
}

/// Advances a model by a fixed step, the input held first-order
/// (linear) between the current input and the next one.
pub trait Stepper: Send {
    fn n_states(&self) -> usize;
    fn n_inputs(&self) -> usize;
    fn n_outputs(&self) -> usize;
    fn step_s(&self) -> f64;
    /// Sets the state and the current input.
    fn reset(&mut self, state: &[f64], input: &[f64]);
    /// Advances one step; `input_next` is the input at the end of it.
    fn step(&mut self, input_next: &[f64]) -> Result<(), SimError>;
    fn state(&self) -> &[f64];
    /// The outputs at the current state and input.
    fn outputs(&self, out: &mut [f64]);
}
