//! The nonlinear run (CONVENTIONS §7): the model of [`NonlinearModel`]
//! advanced by the classical fourth-order Runge-Kutta method at `step_s`,
//! the road read at the stage times (t, t + h/2, t + h: linear in space
//! between road grid points, the rear a + b behind), from the static
//! equilibrium under the initial road heights.

use crate::progress::Progress;
use crate::vehicle::nonlinear::{NonlinearModel, OutOfTable};

use super::record::{road_inputs, Recorder};
use super::result::{HistorySink, RunError, SpeedResult};
use super::{speed_m_s, RideSetup};

/// RK4 on `model` with a state of `S` values (4: quarter car, 8: half car,
/// 14: full car).
#[derive(Debug, Clone)]
pub struct Rk4Stepper<'m, const S: usize> {
    model: &'m NonlinearModel,
    state: [f64; S],
    step_s: f64,
}

impl<'m, const S: usize> Rk4Stepper<'m, S> {
    /// A stepper from `state` (of length S).
    pub fn new(model: &'m NonlinearModel, state: &[f64], step_s: f64) -> Self {
        let mut x = [0.0; S];
        x.copy_from_slice(state);
        Rk4Stepper {
            model,
            state: x,
            step_s,
        }
    }

    pub fn state(&self) -> &[f64; S] {
        &self.state
    }

    /// One step from the road `u0` (now) through `u_mid` (h/2) to `u1` (h).
    #[inline]
    pub fn step(&mut self, u0: &[f64], u_mid: &[f64], u1: &[f64]) -> Result<(), OutOfTable> {
        let h = self.step_s;
        let x = &self.state;
        let m = self.model;
        let mut k1 = [0.0; S];
        let mut k2 = [0.0; S];
        let mut k3 = [0.0; S];
        let mut k4 = [0.0; S];
        let mut xt = [0.0; S];
        m.derivative(x, u0, &mut k1)?;
        for i in 0..S {
            xt[i] = x[i] + 0.5 * h * k1[i];
        }
        m.derivative(&xt, u_mid, &mut k2)?;
        for i in 0..S {
            xt[i] = x[i] + 0.5 * h * k2[i];
        }
        m.derivative(&xt, u_mid, &mut k3)?;
        for i in 0..S {
            xt[i] = x[i] + h * k3[i];
        }
        m.derivative(&xt, u1, &mut k4)?;
        for i in 0..S {
            self.state[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        Ok(())
    }
}

/// Runs `scenario` nonlinearly at `speed_kmh` (see the module doc).
pub fn run_nonlinear_speed(
    scenario: &RideSetup,
    speed_kmh: f64,
    history: &mut dyn HistorySink,
    progress: &dyn Progress,
) -> Result<SpeedResult, RunError> {
    let model = scenario
        .nonlinear_model()
        .map_err(|e| RunError::Model(e.to_string()))?;
    match model.n_states() {
        4 => run_sized::<4>(scenario, &model, speed_kmh, history, progress),
        8 => run_sized::<8>(scenario, &model, speed_kmh, history, progress),
        14 => run_sized::<14>(scenario, &model, speed_kmh, history, progress),
        n => Err(RunError::Model(format!(
            "a nonlinear model of {n} states (expected 4, 8 or 14)"
        ))),
    }
}

fn run_sized<const S: usize>(
    scenario: &RideSetup,
    model: &NonlinearModel,
    speed_kmh: f64,
    history: &mut dyn HistorySink,
    progress: &dyn Progress,
) -> Result<SpeedResult, RunError> {
    let linear = scenario.vehicle.linear_model();
    let v = speed_m_s(speed_kmh);
    let h = scenario.step_s;
    let steps = scenario.steps();
    let mut road = road_inputs(scenario, &linear, v)?;
    let n_in = linear.n_inputs();
    let mut u = vec![0.0; n_in];
    let mut u_mid = vec![0.0; n_in];
    let mut u_next = vec![0.0; n_in];
    road.read(0.0, &mut u)?;
    let x0 = model.static_state(&u);
    let mut stepper = Rk4Stepper::<S>::new(model, &x0, h);
    let channels = model.channels().to_vec();
    let mut y = vec![0.0; channels.len()];
    let out_of_table = |k: usize, e: OutOfTable| RunError::OutOfTable {
        speed_kmh,
        time_s: k as f64 * h,
        source: e,
    };
    model
        .outputs(stepper.state(), &u, &mut y)
        .map_err(|e| out_of_table(0, e))?;
    let static_outputs = y.clone();
    let mut rec = Recorder::new(scenario, &linear, &channels, &static_outputs, Some(model))?;
    let chunk = 8192;
    for k in 0..=steps {
        if k > 0 {
            road.read(v * h * (k as f64 - 0.5), &mut u_mid)?;
            road.read(v * h * k as f64, &mut u_next)?;
            stepper
                .step(&u, &u_mid, &u_next)
                .map_err(|e| out_of_table(k - 1, e))?;
            std::mem::swap(&mut u, &mut u_next);
            if k % chunk == 0 {
                progress.advance(chunk as u64);
                if progress.cancelled() {
                    return Err(RunError::Interrupted);
                }
            }
            model
                .outputs(stepper.state(), &u, &mut y)
                .map_err(|e| out_of_table(k, e))?;
        }
        rec.push(k, &u, &y, history)?;
    }
    progress.advance((steps % chunk) as u64);
    rec.finish(scenario, speed_kmh, &linear)
}
