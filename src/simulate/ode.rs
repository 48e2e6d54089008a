//! ODE stepping of any [`Dynamics`] with ode_solvers (Rk4 or Dopri5), the
//! input linearly interpolated over each step as in the exact stepper, so
//! that both solve the same problem. This is the path for the nonlinear
//! models to come; for linear models it checks the exact stepper.

use std::cell::RefCell;

use ode_solvers::{DVector, Dopri5, Rk4, System};

use super::{Dynamics, SimError, Stepper};

/// The integration method of an [`OdeStepper`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum OdeMethod {
    /// Classical Runge-Kutta, `substeps` fixed sub-steps per step.
    Rk4 { substeps: usize },
    /// Dormand-Prince 5(4), adaptive within each step.
    Dopri5 { rtol: f64, atol: f64 },
}

/// Steps a [`Dynamics`] by integrating over each step with ode_solvers.
pub struct OdeStepper<D: Dynamics> {
    dynamics: D,
    method: OdeMethod,
    step_s: f64,
    x: Vec<f64>,
    u: Vec<f64>,
}

impl<D: Dynamics> OdeStepper<D> {
    /// A stepper of `step_s` (must be positive); the state starts at zero.
    pub fn new(dynamics: D, method: OdeMethod, step_s: f64) -> Result<Self, SimError> {
        if !(step_s.is_finite() && step_s > 0.0) {
            return Err(SimError::BadStep(step_s));
        }
        let (n, p) = (dynamics.n_states(), dynamics.n_inputs());
        Ok(OdeStepper {
            dynamics,
            method,
            step_s,
            x: vec![0.0; n],
            u: vec![0.0; p],
        })
    }
}

/// The system over one step: time runs over [0, h], the input is
/// u0 + (u1 - u0) t / h.
struct HeldSystem<'a, D: Dynamics> {
    dynamics: &'a D,
    u0: &'a [f64],
    u1: &'a [f64],
    h: f64,
    u: RefCell<Vec<f64>>,
}

impl<D: Dynamics> System<f64, DVector<f64>> for HeldSystem<'_, D> {
    fn system(&self, t: f64, y: &DVector<f64>, dy: &mut DVector<f64>) {
        let mut u = self.u.borrow_mut();
        let s = t / self.h;
        for ((u, a), b) in u.iter_mut().zip(self.u0).zip(self.u1) {
            *u = a + (b - a) * s;
        }
        self.dynamics
            .derivative(y.as_slice(), &u, dy.as_mut_slice());
    }
}

impl<D: Dynamics> Stepper for OdeStepper<D> {
    fn n_states(&self) -> usize {
        self.dynamics.n_states()
    }
    fn n_inputs(&self) -> usize {
        self.dynamics.n_inputs()
    }
    fn n_outputs(&self) -> usize {
        self.dynamics.n_outputs()
    }
    fn step_s(&self) -> f64 {
        self.step_s
    }
    fn reset(&mut self, state: &[f64], input: &[f64]) {
        self.x.copy_from_slice(state);
        self.u.copy_from_slice(input);
    }
    fn step(&mut self, input_next: &[f64]) -> Result<(), SimError> {
        if input_next.len() != self.u.len() {
            return Err(SimError::Dimension {
                what: "inputs",
                got: input_next.len(),
                expected: self.u.len(),
            });
        }
        let h = self.step_s;
        let sys = HeldSystem {
            dynamics: &self.dynamics,
            u0: &self.u,
            u1: input_next,
            h,
            u: RefCell::new(vec![0.0; self.u.len()]),
        };
        let y0 = DVector::from_column_slice(&self.x);
        let end = match self.method {
            OdeMethod::Rk4 { substeps } => {
                let n = substeps.max(1);
                let mut solver = Rk4::new(sys, 0.0, y0, h, h / n as f64);
                solver
                    .integrate()
                    .map_err(|e| SimError::Integration(e.to_string()))?;
                solver.y_out().last().cloned()
            }
            OdeMethod::Dopri5 { rtol, atol } => {
                let mut solver = Dopri5::new(sys, 0.0, h, h, y0, rtol, atol);
                solver
                    .integrate()
                    .map_err(|e| SimError::Integration(e.to_string()))?;
                solver.y_out().last().cloned()
            }
        };
        let end = end.ok_or_else(|| SimError::Integration("no output".into()))?;
        self.x.copy_from_slice(end.as_slice());
        self.u.copy_from_slice(input_next);
        Ok(())
    }
    fn state(&self) -> &[f64] {
        &self.x
    }
    fn outputs(&self, out: &mut [f64]) {
        self.dynamics.outputs(&self.x, &self.u, out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulate::ExactStepper;
    use crate::vehicle::{HalfCar, StateSpace};

    /// A 0.3 m long, 50 mm half-sine bump under the front wheel at 10 m/s
    /// starting at x = 1 m, reaching the rear 2.5 m later.
    fn bump(x: f64) -> f64 {
        if (1.0..1.3).contains(&x) {
            0.05 * (std::f64::consts::PI * (x - 1.0) / 0.3).sin()
        } else {
            0.0
        }
    }

    fn run(stepper: &mut dyn Stepper, steps: usize) -> Vec<Vec<f64>> {
        let v = 10.0;
        let h = stepper.step_s();
        let mut out = Vec::new();
        let mut y = vec![0.0; stepper.n_outputs()];
        for k in 1..=steps {
            let x = v * h * k as f64;
            stepper.step(&[bump(x), bump(x - 2.5)]).unwrap();
            stepper.outputs(&mut y);
            out.push(y.clone());
        }
        out
    }

    #[test]
    fn exact_rk4_and_dopri5_agree_on_a_bump() {
        // Same model, same piecewise-linear input: the exact solution and
        // two integrators. Rk4 at h = 1 ms has a local error ~ (h |lambda|)^5
        // / 120 ~ 1e-8 relative; Dopri5 runs at rtol 1e-10.
        let ss = StateSpace::from_model(&HalfCar::paper().linear_model()).unwrap();
        let h = 0.001;
        let steps = 600;
        let mut exact = ExactStepper::<8, 2, 6>::new(&ss, h).unwrap();
        let mut rk4 = OdeStepper::new(ss.clone(), OdeMethod::Rk4 { substeps: 1 }, h).unwrap();
        let mut dp = OdeStepper::new(
            ss.clone(),
            OdeMethod::Dopri5 {
                rtol: 1e-10,
                atol: 1e-12,
            },
            h,
        )
        .unwrap();
        let e = run(&mut exact, steps);
        let r = run(&mut rk4, steps);
        let d = run(&mut dp, steps);
        for k in 0..6 {
            let scale = e.iter().map(|y| y[k].abs()).fold(0.0, f64::max);
            assert!(scale > 0.0);
            let err_r = e
                .iter()
                .zip(&r)
                .map(|(a, b)| (a[k] - b[k]).abs())
                .fold(0.0, f64::max);
            let err_d = e
                .iter()
                .zip(&d)
                .map(|(a, b)| (a[k] - b[k]).abs())
                .fold(0.0, f64::max);
            assert!(
                err_r < 1e-6 * scale,
                "output {k}: rk4 err {err_r} of {scale}"
            );
            assert!(
                err_d < 1e-7 * scale,
                "output {k}: dopri5 err {err_d} of {scale}"
            );
        }
    }
}
