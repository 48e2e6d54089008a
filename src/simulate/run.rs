//! The streaming run of one speed: the road is read through the axle
//! delay line at x = v t, the model is stepped, every sample feeds the
//! running statistics, the ISO 2631-1 Wk filter and VDV, and the Welch FRF
//! estimator, and every `output_step_s` a time-history row goes straight to
//! a sink (the CSV writer). Memory is bounded by the road's ring buffer,
//! one Welch segment and the plotted window: a 1-hour run does not hold
//! the hour.

use crate::analysis::{AnalysisError, RunningStats, WeightedMeasures, WelchFrf, WkFilter};
use crate::kinematics::Axle;
use crate::progress::Progress;
use crate::road::{AxleInputs, RoadError};
use crate::vehicle::{frf::frequency_response, Channel, LinearModel, SizedWork, StateSpace};

use super::{speed_m_s, ExactStepper, RideSetup, SimError, Stepper};

/// A failure during a run.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    #[error(transparent)]
    Sim(#[from] SimError),
    #[error(transparent)]
    Road(#[from] RoadError),
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    #[error("writing the time history: {0}")]
    History(std::io::Error),
    #[error("{0}")]
    Model(String),
    #[error("interrupted")]
    Interrupted,
    #[error("the simulation at {speed_kmh} km/h produced a non-finite {what}")]
    NonFinite { speed_kmh: f64, what: String },
}

/// Receives the decimated time history, one row at a time.
pub trait HistorySink {
    /// One row: time (s), road inputs (m), outputs (SI).
    fn row(&mut self, t_s: f64, inputs: &[f64], outputs: &[f64]) -> std::io::Result<()>;
}

/// Discards the time history.
pub struct NoHistory;

impl HistorySink for NoHistory {
    fn row(&mut self, _: f64, _: &[f64], _: &[f64]) -> std::io::Result<()> {
        Ok(())
    }
}

/// Collects the time history in memory (tests, short runs).
#[derive(Debug, Default)]
pub struct MemoryHistory {
    pub rows: Vec<(f64, Vec<f64>, Vec<f64>)>,
}

impl HistorySink for MemoryHistory {
    fn row(&mut self, t_s: f64, inputs: &[f64], outputs: &[f64]) -> std::io::Result<()> {
        self.rows.push((t_s, inputs.to_vec(), outputs.to_vec()));
        Ok(())
    }
}

/// One row of frf.csv: gains |output / q_f| (SI), Welch H1 estimate and
/// analytic, and the coherence of the body acceleration with q_f.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrfRow {
    pub frequency_hz: f64,
    pub body_accel_gain: f64,
    pub body_accel_gain_analytic: f64,
    pub travel_front_gain: f64,
    pub travel_front_gain_analytic: f64,
    /// Body-acceleration coherence with q_f.
    pub coherence: f64,
    /// Front-travel coherence with q_f (not written to frf.csv).
    pub travel_front_coherence: f64,
}

/// What one speed's run produced (all bounded in size).
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedResult {
    pub speed_kmh: f64,
    /// tau = (a+b)/v; `None` for the quarter car.
    pub delay_s: Option<f64>,
    /// The model's outputs, in the order of `output_rms`.
    pub channels: Vec<Channel>,
    /// The axle of each wheel, in the order of the per-wheel vectors
    /// (`input_rms`, `tyre_load_ratio`, `tyre_lift_off_fraction`).
    pub wheel_axles: Vec<Axle>,
    /// rms of each input (m), in the order of the model's wheels.
    pub input_rms: Vec<f64>,
    /// rms of each output (SI), about zero (static equilibrium).
    pub output_rms: Vec<f64>,
    /// rms dynamic tyre force over the static tyre load, per wheel.
    pub tyre_load_ratio: Vec<f64>,
    /// Per wheel, the fraction of time steps at which the dynamic tyre force
    /// pulls harder than the static load holds (k_t (q - z_u) < -F_static):
    /// a real tyre would leave the road there, where the linear model (a
    /// tyre spring that can pull) no longer holds. 0 for a valid run.
    pub tyre_lift_off_fraction: Vec<f64>,
    /// ISO 2631-1 Wk-weighted rms of the body (CG) acceleration (m/s^2);
    /// `None` when 1/step_s <= 200 Hz (the filter's band reaches 100 Hz).
    pub wk_rms_m_s2: Option<f64>,
    /// VDV of the Wk-weighted body acceleration (m/s^1.75).
    pub vdv_m_s1_75: Option<f64>,
    /// Crest factor of the Wk-weighted body acceleration, peak |a_w| / a_w
    /// (ISO 2631-1 §6.2.1); `None` without the filter or for a zero signal.
    pub crest_factor: Option<f64>,
    /// MTVV of the Wk-weighted body acceleration (m/s^2): the maximum 1 s
    /// running rms, linear integration (ISO 2631-1 eq. 4, §6.3.1).
    pub mtvv_m_s2: Option<f64>,
    /// ISO 2631-1 comfort wording of the Wk rms, or `not valid: ...` where
    /// the basic rms method does not apply (crest factor > 9, MTVV/a_w >
    /// 1.5 or VDV/(a_w T^1/4) > 1.75: shocks), or `undefined`.
    pub comfort: String,
    /// Welch segments averaged.
    pub frf_segments: usize,
    /// frf.csv rows up to `frf.max_frequency_hz`.
    pub frf: Vec<FrfRow>,
    /// Body acceleration (t_s, m/s^2) over the plotted window at the
    /// time-history rate.
    pub body_accel_window: Vec<(f64, f64)>,
}

impl SpeedResult {
    /// rms of the output `channel`, if the model has it.
    pub fn output_rms_of(&self, channel: Channel) -> Option<f64> {
        self.channels
            .iter()
            .position(|c| *c == channel)
            .map(|i| self.output_rms[i])
    }

    /// rms dynamic tyre force over the static load at `axle`'s wheel.
    pub fn tyre_load_ratio_of(&self, axle: Axle) -> Option<f64> {
        self.wheel_index(axle).map(|i| self.tyre_load_ratio[i])
    }

    /// The fraction of time steps at which `axle`'s tyre would lift off.
    pub fn tyre_lift_off_fraction_of(&self, axle: Axle) -> Option<f64> {
        self.wheel_index(axle)
            .map(|i| self.tyre_lift_off_fraction[i])
    }

    fn wheel_index(&self, axle: Axle) -> Option<usize> {
        self.wheel_axles.iter().position(|a| *a == axle)
    }
}

/// Length of the body-acceleration window kept for the time-history plot.
pub const PLOT_WINDOW_S: f64 = 10.0;

/// Runs `scenario` at `speed_kmh` with the exact stepper (of the sizes the
/// model chooses), streaming rows to `history`; `progress.advance` is
/// called with steps done.
pub fn run_speed(
    scenario: &RideSetup,
    speed_kmh: f64,
    history: &mut dyn HistorySink,
    progress: &dyn Progress,
) -> Result<SpeedResult, RunError> {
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

/// A wheel as a run follows it: its dynamic tyre force output, its static
/// load, and the steps at which the tyre would lift off.
struct WheelTrack {
    tyre_force: usize,
    static_load_n: f64,
    lift_off_steps: u64,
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
    let idx = |channel: Channel| {
        model
            .channel_index(channel)
            .ok_or_else(|| RunError::Model(format!("the model has no output {}", channel.name())))
    };
    // The FRF is of the body acceleration and the front travel to the
    // front road input (frf.csv).
    let body = idx(Channel::BodyAccel)?;
    let travel = idx(Channel::Travel(Axle::Front))?;
    let mut wheels = model
        .wheels
        .iter()
        .map(|w| {
            Ok(WheelTrack {
                tyre_force: idx(Channel::TyreForce(w.axle))?,
                static_load_n: w.static_tyre_load_n,
                lift_off_steps: 0,
            })
        })
        .collect::<Result<Vec<_>, RunError>>()?;
    let behind_front_axle_m: Vec<f64> =
        model.wheels.iter().map(|w| w.behind_front_axle_m).collect();

    let speed_m_s = speed_m_s(speed_kmh);
    let h = scenario.step_s;
    let fs = 1.0 / h;
    let steps = scenario.steps();
    let every = scenario.output_every();
    let delay_s = scenario.vehicle.delay_s(speed_m_s);
    // Grid index 0 is the front axle at t = 0 (a measured road's u0 + a + b).
    let wheelbase_m = behind_front_axle_m.iter().copied().fold(0.0, f64::max);
    let generator = scenario.road.axle_generator(
        speed_m_s,
        scenario.road_spacing_m,
        scenario.seed,
        wheelbase_m,
    )?;
    let mut axles = AxleInputs::new(generator, wheelbase_m)?;

    let mut u = vec![0.0f64; n_in];
    axles.try_at_wheels(0.0, &behind_front_axle_m, &mut u)?;
    // Start at the equilibrium under the initial road heights, at rest.
    let x0 = ss
        .steady_state(&u)
        .ok_or_else(|| RunError::Model("no static equilibrium (singular A)".into()))?;
    stepper.reset(x0.as_slice(), &u);

    let mut welch = WelchFrf::new(fs, scenario.segment_len(), 2)?;
    let mut wk = if fs > 200.0 {
        Some(WkFilter::new(fs)?)
    } else {
        None
    };
    let mut weighted = WeightedMeasures::new(fs)?;
    let mut in_stats = vec![RunningStats::new(); n_in];
    let mut out_stats = vec![RunningStats::new(); n_out];
    let mut window = Vec::new();
    let window_rows = (PLOT_WINDOW_S / scenario.output_step_s).round() as usize;
    let mut y = vec![0.0; n_out];
    let chunk = 8192;

    for k in 0..=steps {
        if k > 0 {
            axles.try_at_wheels(speed_m_s * h * k as f64, &behind_front_axle_m, &mut u)?;
            stepper.step(&u)?;
            if k % chunk == 0 {
                progress.advance(chunk as u64);
                if progress.cancelled() {
                    return Err(RunError::Interrupted);
                }
            }
        }
        stepper.outputs(&mut y);
        for (s, v) in in_stats.iter_mut().zip(&u) {
            s.push(*v);
        }
        for (s, v) in out_stats.iter_mut().zip(&y) {
            s.push(*v);
        }
        for w in wheels.iter_mut() {
            if y[w.tyre_force] < -w.static_load_n {
                w.lift_off_steps += 1;
            }
        }
        welch.push(u[0], &[y[body], y[travel]]);
        if let Some(wk) = wk.as_mut() {
            weighted.push(wk.process(y[body]));
        }
        if k % every == 0 {
            let t = k as f64 * h;
            history.row(t, &u, &y).map_err(RunError::History)?;
            if k / every <= window_rows {
                window.push((t, y[body]));
            }
        }
    }
    progress.advance((steps % chunk) as u64);

    let output_rms: Vec<f64> = out_stats.iter().map(|s| s.rms()).collect();
    for (channel, v) in model.channels.iter().zip(&output_rms) {
        if !v.is_finite() {
            return Err(RunError::NonFinite {
                speed_kmh,
                what: channel.name().to_string(),
            });
        }
    }
    let tyre_load_ratio = wheels
        .iter()
        .map(|w| output_rms[w.tyre_force] / w.static_load_n)
        .collect();
    let shock = wk.as_ref().map(|_| weighted.summary());
    let estimates = welch.finish()?;
    let input_delays_s = model.input_delays_s(speed_m_s);
    let (eb, et) = (&estimates[0], &estimates[1]);
    let mut frf = Vec::new();
    for i in 0..eb.frequency_hz.len() {
        let f = eb.frequency_hz[i];
        if f > scenario.frf.max_frequency_hz + 1e-9 {
            break;
        }
        let r = frequency_response(model, f, &input_delays_s)
            .ok_or_else(|| RunError::Model(format!("singular dynamic stiffness at {f} Hz")))?;
        frf.push(FrfRow {
            frequency_hz: f,
            body_accel_gain: eb.gain[i],
            body_accel_gain_analytic: r.gain(body),
            travel_front_gain: et.gain[i],
            travel_front_gain_analytic: r.gain(travel),
            coherence: eb.coherence[i],
            travel_front_coherence: et.coherence[i],
        });
    }
    Ok(SpeedResult {
        speed_kmh,
        delay_s,
        channels: model.channels.clone(),
        wheel_axles: model.wheels.iter().map(|w| w.axle).collect(),
        input_rms: in_stats.iter().map(|s| s.rms()).collect(),
        output_rms,
        tyre_load_ratio,
        tyre_lift_off_fraction: wheels
            .iter()
            .map(|w| w.lift_off_steps as f64 / (steps + 1) as f64)
            .collect(),
        wk_rms_m_s2: shock.map(|m| m.rms),
        vdv_m_s1_75: shock.map(|m| m.vdv),
        crest_factor: shock.and_then(|m| m.crest_factor),
        mtvv_m_s2: shock.map(|m| m.mtvv),
        comfort: shock.map_or_else(|| "undefined".to_string(), |m| m.comfort()),
        frf_segments: eb.segments,
        frf,
        body_accel_window: window,
    })
}
