//! The streaming run of one speed: the road is read through the axle
//! delay line at x = v t, the model is stepped, every sample feeds the
//! running statistics, the ISO 2631-1 Wk filter and VDV, and the Welch FRF
//! estimator, and every `output_step_s` a time-history row goes straight to
//! a sink (the CSV writer). Memory is bounded by the road's ring buffer,
//! one Welch segment and the plotted window: a 1-hour run does not hold
//! the hour.

use crate::progress::Progress;
use crate::vehicle::{LinearModel, SizedWork, StateSpace};

use super::record::{road_inputs, Recorder};
pub use super::result::{
    AlignmentFrf, CornerInRide, FrfRow, HistorySink, MemoryHistory, NoHistory, RunError,
    SpeedResult, PLOT_WINDOW_S,
};
use super::{speed_m_s, DynamicsKind, ExactStepper, RideSetup, SimError, Stepper};

/// Runs `scenario` at `speed_kmh` with the exact stepper (of the sizes the
/// model chooses), streaming rows to `history`; `progress.advance` is
/// called with steps done.
pub fn run_speed(
    scenario: &RideSetup,
    speed_kmh: f64,
    history: &mut dyn HistorySink,
    progress: &dyn Progress,
) -> Result<SpeedResult, RunError> {
    if scenario.dynamics == DynamicsKind::Nonlinear {
        return super::nonlinear::run_nonlinear_speed(scenario, speed_kmh, history, progress);
    }
    let model = scenario.vehicle.linear_model();
    let ss = StateSpace::from_model(&model)
        .ok_or_else(|| RunError::Model("the mass matrix is singular".into()))?;
    scenario.vehicle.with_sizes(ExactRun {
        scenario,
        speed_kmh,
        model: &model,
        ss: &ss,
        history,
        progress,
    })
}

/// [`run_speed_with`] on an [`ExactStepper`] of the model's sizes.
struct ExactRun<'a> {
    scenario: &'a RideSetup,
    speed_kmh: f64,
    model: &'a LinearModel,
    ss: &'a StateSpace,
    history: &'a mut dyn HistorySink,
    progress: &'a dyn Progress,
}

impl SizedWork for ExactRun<'_> {
    type Output = Result<SpeedResult, RunError>;
    fn run<const STATES: usize, const INPUTS: usize, const OUTPUTS: usize>(self) -> Self::Output {
        let stepper = ExactStepper::<STATES, INPUTS, OUTPUTS>::new(self.ss, self.scenario.step_s)?;
        run_speed_with(
            self.scenario,
            self.speed_kmh,
            stepper,
            self.model,
            self.ss,
            self.history,
            self.progress,
        )
    }
}

/// [`run_speed`] with any stepper of the model (exact, Rk4, Dopri5).
pub fn run_speed_with<S: Stepper>(
    scenario: &RideSetup,
    speed_kmh: f64,
    mut stepper: S,
    model: &LinearModel,
    ss: &StateSpace,
    history: &mut dyn HistorySink,
    progress: &dyn Progress,
) -> Result<SpeedResult, RunError> {
    let n_in = stepper.n_inputs();
    let n_out = stepper.n_outputs();
    if n_in != model.n_inputs() || n_out != model.n_outputs() {
        return Err(SimError::Dimension {
            what: "inputs/outputs",
            got: n_in,
            expected: model.n_inputs(),
        }
        .into());
    }
    let speed_m_s = speed_m_s(speed_kmh);
    let h = scenario.step_s;
    let steps = scenario.steps();
    let mut road = road_inputs(scenario, model, speed_m_s)?;

    let mut u = vec![0.0f64; n_in];
    road.read(0.0, &mut u)?;
    // Start at the equilibrium under the initial road heights, at rest.
    let x0 = ss
        .steady_state(&u)
        .ok_or_else(|| RunError::Model("no static equilibrium (singular A)".into()))?;
    stepper.reset(x0.as_slice(), &u);
    // Linear outputs are about static equilibrium already.
    let static_outputs = vec![0.0; n_out];
    let mut rec = Recorder::new(scenario, model, &model.channels, &static_outputs, None)?;
    let mut y = vec![0.0; n_out];
    let chunk = 8192;

    for k in 0..=steps {
        if k > 0 {
            road.read(speed_m_s * h * k as f64, &mut u)?;
            stepper.step(&u)?;
            if k % chunk == 0 {
                progress.advance(chunk as u64);
                if progress.cancelled() {
                    return Err(RunError::Interrupted);
                }
            }
        }
        stepper.outputs(&mut y);
        rec.push(k, &u, &y, history)?;
    }
    progress.advance((steps % chunk) as u64);
    rec.finish(scenario, speed_kmh, model)
}
