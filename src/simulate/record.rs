//! What a run keeps of every step, whatever the model (linear or
//! nonlinear): running statistics of the inputs and of each output about
//! its static value, tyre lift-off and stop contact, the ISO 2631-1 Wk
//! filter and VDV, the Welch FRF estimator, the decimated time history
//! (streamed to a sink) and the plotted windows. Bounded memory.

use crate::analysis::{Histogram, RunningStats, WeightedMeasures, WelchFrf, WkFilter};
use crate::kinematics::{Axle, CornerColumn, CornerTable};
use crate::vehicle::frf::frequency_response;
use crate::vehicle::nonlinear::NonlinearModel;
use crate::vehicle::{Channel, LinearModel, Side, WheelQuantity};

use crate::road::WheelRoad;

use super::full_car::FullCarTrack;
use super::result::{
    AlignmentFrf, CornerInRide, FrfRow, HistorySink, RunError, SpeedResult, PLOT_WINDOW_S,
};
use super::RideSetup;

/// Bins of the alignment-change histograms over the table's whole range.
pub const ALIGNMENT_HISTOGRAM_BINS: usize = 20_000;

/// A wheel as a run follows it.
struct WheelTrack {
    /// The dynamic tyre force output.
    tyre_force: usize,
    /// The absolute tyre load output (nonlinear runs).
    tyre_load: Option<usize>,
    static_load_n: f64,
    lift_off_steps: u64,
}

/// A design-coupled corner as a nonlinear run follows it.
struct CornerTrack {
    axle: Axle,
    side: Option<Side>,
    camber: usize,
    toe: usize,
    bump: usize,
    rebound: usize,
    camber_design_deg: f64,
    toe_design_deg: f64,
    camber_slope_deg_per_m: f64,
    toe_slope_deg_per_m: f64,
    bump_steps: u64,
    rebound_steps: u64,
    camber_window: Vec<(f64, f64)>,
    toe_window: Vec<(f64, f64)>,
    camber_hist: Histogram,
    toe_hist: Histogram,
}

/// The range of column `c` minus its design value over the table.
fn change_range(table: &CornerTable, c: CornerColumn) -> (f64, f64) {
    let at0 = table.value_and_slope(c, 0.0).map_or(0.0, |v| v.0);
    let mut lo = 0.0f64;
    let mut hi = 0.0f64;
    let (t0, t1) = table.travel_range_mm();
    let n = 4000;
    for i in 0..=n {
        let t = t0 + (t1 - t0) * i as f64 / n as f64;
        if let Some((v, _)) = table.value_and_slope(c, t) {
            lo = lo.min(v - at0);
            hi = hi.max(v - at0);
        }
    }
    (lo, hi)
}

pub(super) struct Recorder {
    every: usize,
    window_rows: usize,
    output_step_s: f64,
    step_s: f64,
    static_outputs: Vec<f64>,
    in_stats: Vec<RunningStats>,
    out_stats: Vec<RunningStats>,
    wheels: Vec<WheelTrack>,
    corners: Vec<CornerTrack>,
    body: usize,
    travel: usize,
    /// The single-input estimator (the quarter and half car; the full
    /// car's body and travel FRFs come from its two-input estimate).
    welch: Option<WelchFrf>,
    welch_out: Vec<f64>,
    /// The front corner's index in `corners`, when its alignment FRF is estimated.
    front_alignment: Option<usize>,
    wk: Option<WkFilter>,
    weighted: WeightedMeasures,
    window: Vec<(f64, f64)>,
    channels: Vec<Channel>,
    steps: u64,
    /// The full car's seat, two-input FRF and windows.
    full: Option<FullCarTrack>,
}

impl Recorder {
    /// A recorder of outputs `channels` (static values `static_outputs`)
    /// of a run of `model`'s wheels; `nonlinear` gives the coupled corners.
    pub fn new(
        scenario: &RideSetup,
        model: &LinearModel,
        channels: &[Channel],
        static_outputs: &[f64],
        nonlinear: Option<&NonlinearModel>,
    ) -> Result<Recorder, RunError> {
        let idx = |channel: Channel| {
            channels.iter().position(|c| *c == channel).ok_or_else(|| {
                RunError::Model(format!("the model has no output {}", channel.name()))
            })
        };
        let wheels = model
            .wheels
            .iter()
            .map(|w| {
                Ok(WheelTrack {
                    tyre_force: idx(w.channel(WheelQuantity::TyreForce))?,
                    tyre_load: idx(w.channel(WheelQuantity::TyreLoad)).ok(),
                    static_load_n: w.static_tyre_load_n,
                    lift_off_steps: 0,
                })
            })
            .collect::<Result<Vec<_>, RunError>>()?;
        let mut corners = Vec::new();
        for a in nonlinear.map(|m| m.axles.as_slice()).unwrap_or_default() {
            let Some(c) = a.coil_over() else { continue };
            let t = &c.table;
            let at = |col| t.value_and_slope(col, 0.0).unwrap_or((f64::NAN, f64::NAN));
            let (camber0, dcamber) = at(CornerColumn::Camber);
            let (toe0, dtoe) = at(CornerColumn::Toe);
            let (clo, chi) = change_range(t, CornerColumn::Camber);
            let (tlo, thi) = change_range(t, CornerColumn::Toe);
            corners.push(CornerTrack {
                axle: a.axle,
                side: a.side,
                camber: idx(a.channel(WheelQuantity::Camber))?,
                toe: idx(a.channel(WheelQuantity::Toe))?,
                bump: idx(a.channel(WheelQuantity::BumpStopForce))?,
                rebound: idx(a.channel(WheelQuantity::ReboundStopForce))?,
                camber_design_deg: camber0,
                toe_design_deg: toe0,
                camber_slope_deg_per_m: 1e3 * dcamber,
                toe_slope_deg_per_m: 1e3 * dtoe,
                bump_steps: 0,
                rebound_steps: 0,
                camber_window: Vec::new(),
                toe_window: Vec::new(),
                camber_hist: Histogram::new(clo, chi, ALIGNMENT_HISTOGRAM_BINS),
                toe_hist: Histogram::new(tlo, thi, ALIGNMENT_HISTOGRAM_BINS),
            });
        }
        // The alignment FRF against the one road input (the quarter and
        // half car); the full car's two tracks are not one input.
        let front_alignment = corners
            .iter()
            .position(|c| c.axle == Axle::Front && c.side.is_none());
        let n_welch = if front_alignment.is_some() { 4 } else { 2 };
        let fs = 1.0 / scenario.step_s;
        let full = FullCarTrack::new(scenario, model, channels)?;
        let welch = match full {
            Some(_) => None,
            None => Some(WelchFrf::new(fs, scenario.segment_len(), n_welch)?),
        };
        Ok(Recorder {
            every: scenario.output_every(),
            window_rows: (PLOT_WINDOW_S / scenario.output_step_s).round() as usize,
            output_step_s: scenario.output_step_s,
            step_s: scenario.step_s,
            static_outputs: static_outputs.to_vec(),
            in_stats: vec![RunningStats::new(); model.n_inputs()],
            out_stats: vec![RunningStats::new(); channels.len()],
            wheels,
            corners,
            body: idx(Channel::BodyAccel)?,
            travel: idx(model.wheels[0].channel(WheelQuantity::Travel))?,
            welch,
            welch_out: vec![0.0; n_welch],
            front_alignment,
            wk: if fs > 200.0 {
                Some(WkFilter::new(fs)?)
            } else {
                None
            },
            weighted: WeightedMeasures::new(fs)?,
            window: Vec::new(),
            channels: channels.to_vec(),
            steps: 0,
            full,
        })
    }

    /// Step `k`'s road inputs `u` and outputs `y`.
    #[inline]
    pub fn push(
        &mut self,
        k: usize,
        u: &[f64],
        y: &[f64],
        history: &mut dyn HistorySink,
    ) -> Result<(), RunError> {
        self.steps += 1;
        for (s, v) in self.in_stats.iter_mut().zip(u) {
            s.push(*v);
        }
        for ((s, v), y0) in self.out_stats.iter_mut().zip(y).zip(&self.static_outputs) {
            s.push(*v - *y0);
        }
        for w in self.wheels.iter_mut() {
            let off = match w.tyre_load {
                Some(i) => y[i] <= 0.0,
                None => y[w.tyre_force] < -w.static_load_n,
            };
            if off {
                w.lift_off_steps += 1;
            }
        }
        let row = k.is_multiple_of(self.every);
        let t = k as f64 * self.step_s;
        let in_window = row && k / self.every <= self.window_rows;
        for c in self.corners.iter_mut() {
            if y[c.bump] > 0.0 {
                c.bump_steps += 1;
            }
            if y[c.rebound] < 0.0 {
                c.rebound_steps += 1;
            }
            let dc = y[c.camber] - c.camber_design_deg;
            let dt = y[c.toe] - c.toe_design_deg;
            c.camber_hist.push(dc);
            c.toe_hist.push(dt);
            if in_window {
                c.camber_window.push((t, dc));
                c.toe_window.push((t, dt));
            }
        }
        if let Some(welch) = self.welch.as_mut() {
            self.welch_out[0] = y[self.body];
            self.welch_out[1] = y[self.travel];
            if let Some(i) = self.front_alignment {
                let c = &self.corners[i];
                self.welch_out[2] = y[c.toe] - c.toe_design_deg;
                self.welch_out[3] = y[c.camber] - c.camber_design_deg;
            }
            welch.push(u[0], &self.welch_out);
        }
        if let Some(wk) = self.wk.as_mut() {
            self.weighted.push(wk.process(y[self.body]));
        }
        if let Some(full) = self.full.as_mut() {
            full.push(u, y, &self.static_outputs, in_window.then_some(t));
        }
        if row {
            history.row(t, u, y).map_err(RunError::History)?;
            if in_window {
                self.window.push((t, y[self.body]));
            }
        }
        Ok(())
    }

    /// The run's result; `model` gives the analytic FRF (the linear model,
    /// linearized at the design position for a nonlinear run).
    pub fn finish(
        mut self,
        scenario: &RideSetup,
        speed_kmh: f64,
        model: &LinearModel,
    ) -> Result<SpeedResult, RunError> {
        let _ = self.output_step_s;
        let output_rms: Vec<f64> = self.out_stats.iter().map(|s| s.rms()).collect();
        for (channel, v) in self.channels.iter().zip(&output_rms) {
            if !v.is_finite() {
                return Err(RunError::NonFinite {
                    speed_kmh,
                    what: channel.name().to_string(),
                });
            }
        }
        let output_max_abs: Vec<f64> = self
            .out_stats
            .iter()
            .map(|s| {
                if s.count() == 0 {
                    0.0
                } else {
                    s.min().abs().max(s.max().abs())
                }
            })
            .collect();
        let tyre_load_ratio = self
            .wheels
            .iter()
            .map(|w| output_rms[w.tyre_force] / w.static_load_n)
            .collect();
        let steps = self.steps.max(1) as f64;
        let shock = self.wk.as_ref().map(|_| self.weighted.summary());
        let speed_m_s = super::speed_m_s(speed_kmh);
        let input_delays_s = model.input_delays_s(speed_m_s);
        let body = model
            .channel_index(Channel::BodyAccel)
            .ok_or_else(|| RunError::Model("no body acceleration".into()))?;
        let travel = model
            .channel_index(model.wheels[0].channel(WheelQuantity::Travel))
            .ok_or_else(|| RunError::Model("no front travel".into()))?;
        let max_frequency_hz = scenario.frf.max_frequency_hz;
        let analytic = |f: f64| {
            frequency_response(model, f, &input_delays_s)
                .ok_or_else(|| RunError::Model(format!("singular dynamic stiffness at {f} Hz")))
        };
        let mut frf = Vec::new();
        let frf_segments;
        let full = match self.full.take() {
            Some(full) => Some(full.finish(model, &input_delays_s, max_frequency_hz)?),
            None => None,
        };
        match &full {
            // The full car's body and travel FRFs: the two-input estimate's
            // in-phase gains (against q_avg), beside the in-phase analytic
            // ones it has solved (the delayed inputs of every wheel).
            Some(full) => {
                frf_segments = full.segments;
                for t in &full.track_frf {
                    let (b, tr) = (&t.outputs[0], &t.outputs[4]);
                    frf.push(FrfRow {
                        frequency_hz: t.frequency_hz,
                        body_accel_gain: b.in_phase_gain,
                        body_accel_gain_analytic: b.in_phase_gain_analytic,
                        travel_front_gain: tr.in_phase_gain,
                        travel_front_gain_analytic: tr.in_phase_gain_analytic,
                        coherence: b.coherence,
                        travel_front_coherence: tr.coherence,
                        alignment: None,
                    });
                }
            }
            None => {
                let estimates = match &self.welch {
                    Some(welch) => welch.finish()?,
                    None => return Err(RunError::Model("no FRF estimator".into())),
                };
                let (eb, et) = (&estimates[0], &estimates[1]);
                frf_segments = eb.segments;
                let front = self.front_alignment.map(|i| &self.corners[i]);
                for i in 0..eb.frequency_hz.len() {
                    let f = eb.frequency_hz[i];
                    if f > max_frequency_hz + 1e-9 {
                        break;
                    }
                    let r = analytic(f)?;
                    let travel_gain = r.gain(travel);
                    frf.push(FrfRow {
                        frequency_hz: f,
                        body_accel_gain: eb.gain[i],
                        body_accel_gain_analytic: r.gain(body),
                        travel_front_gain: et.gain[i],
                        travel_front_gain_analytic: travel_gain,
                        coherence: eb.coherence[i],
                        travel_front_coherence: et.coherence[i],
                        alignment: front.map(|c| AlignmentFrf {
                            toe_front_gain: estimates[2].gain[i],
                            toe_front_gain_analytic: c.toe_slope_deg_per_m.abs() * travel_gain,
                            camber_front_gain: estimates[3].gain[i],
                            camber_front_gain_analytic: c.camber_slope_deg_per_m.abs()
                                * travel_gain,
                        }),
                    });
                }
            }
        }
        let (seat, track_frf, seat_accel_window, travel_windows) = match full {
            Some(f) => (f.seat, f.track_frf, f.seat_window, f.travel_windows),
            None => (None, Vec::new(), Vec::new(), Vec::new()),
        };
        let corners = self
            .corners
            .drain(..)
            .map(|c| {
                let (cs, ts) = (&self.out_stats[c.camber], &self.out_stats[c.toe]);
                CornerInRide {
                    axle: c.axle,
                    side: c.side,
                    camber_design_deg: c.camber_design_deg,
                    toe_design_deg: c.toe_design_deg,
                    camber_static_deg: self.static_outputs[c.camber],
                    toe_static_deg: self.static_outputs[c.toe],
                    rms_camber_change_deg: cs.rms(),
                    rms_toe_change_deg: ts.rms(),
                    mean_camber_change_deg: cs.mean(),
                    mean_toe_change_deg: ts.mean(),
                    max_abs_camber_change_deg: output_max_abs[c.camber],
                    max_abs_toe_change_deg: output_max_abs[c.toe],
                    bump_stop_contact_fraction: c.bump_steps as f64 / steps,
                    rebound_stop_contact_fraction: c.rebound_steps as f64 / steps,
                    camber_slope_deg_per_m: c.camber_slope_deg_per_m,
                    toe_slope_deg_per_m: c.toe_slope_deg_per_m,
                    camber_change_window: c.camber_window,
                    toe_change_window: c.toe_window,
                    camber_change_histogram: c.camber_hist,
                    toe_change_histogram: c.toe_hist,
                }
            })
            .collect();
        Ok(SpeedResult {
            speed_kmh,
            delay_s: scenario.vehicle.delay_s(speed_m_s),
            channels: self.channels.clone(),
            wheel_axles: model.wheels.iter().map(|w| w.axle).collect(),
            wheel_sides: model.wheels.iter().map(|w| w.side).collect(),
            input_rms: self.in_stats.iter().map(|s| s.rms()).collect(),
            output_mean: self.out_stats.iter().map(|s| s.mean()).collect(),
            output_rms,
            output_max_abs,
            corners,
            tyre_load_ratio,
            tyre_lift_off_fraction: self
                .wheels
                .iter()
                .map(|w| w.lift_off_steps as f64 / steps)
                .collect(),
            wk_rms_m_s2: shock.map(|m| m.rms),
            vdv_m_s1_75: shock.map(|m| m.vdv),
            crest_factor: shock.and_then(|m| m.crest_factor),
            mtvv_m_s2: shock.map(|m| m.mtvv),
            comfort: shock.map_or_else(|| "undefined".to_string(), |m| m.comfort()),
            frf_segments,
            frf,
            body_accel_window: self.window,
            seat,
            track_frf,
            seat_accel_window,
            travel_windows,
        })
    }
}

/// The road under `model`'s wheels at `speed_m_s` (one track for the
/// quarter and half car, the wheel paths of the full car).
pub(super) fn road_inputs(
    scenario: &RideSetup,
    model: &LinearModel,
    speed_m_s: f64,
) -> Result<WheelRoad, RunError> {
    let behind_front_axle_m: Vec<f64> =
        model.wheels.iter().map(|w| w.behind_front_axle_m).collect();
    let lateral_m: Vec<f64> = model.wheels.iter().map(|w| w.lateral_m).collect();
    // Grid index 0 is the front axle at t = 0 (a measured road's u0 + a + b).
    Ok(scenario.road.wheel_road(
        &scenario.road_tracks,
        speed_m_s,
        scenario.road_spacing_m,
        scenario.seed,
        &behind_front_axle_m,
        &lateral_m,
    )?)
}
