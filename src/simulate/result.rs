//! What a ride run produces: its errors, the time-history sink, the FRF
//! rows and the per-speed result ([`SpeedResult`]), for the linear and the
//! nonlinear runs alike.

use crate::analysis::{AnalysisError, Histogram};
use crate::kinematics::Axle;
use crate::road::RoadError;
use crate::vehicle::nonlinear::OutOfTable;
use crate::vehicle::{Channel, Side, WheelQuantity};

use super::SimError;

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
    /// A nonlinear run whose travel left a corner's table (the cause, the
    /// travel and the range, follows in the error's chain).
    #[error("the run at {speed_kmh} km/h stopped at t = {time_s:.4} s")]
    OutOfTable {
        speed_kmh: f64,
        time_s: f64,
        #[source]
        source: OutOfTable,
    },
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
    /// A nonlinear run with a coupled front axle: the front toe and camber
    /// change per road input (deg/m), Welch H1 and the linearized analytic
    /// gain |d(angle)/ds| |H_travel| at the design position.
    pub alignment: Option<AlignmentFrf>,
}

/// The front alignment's FRF at one frequency (deg per m of road).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AlignmentFrf {
    pub toe_front_gain: f64,
    pub toe_front_gain_analytic: f64,
    pub camber_front_gain: f64,
    pub camber_front_gain_analytic: f64,
}

/// The full car's ISO 2631-1 values at the seat surface (CONVENTIONS §9):
/// the weighted rms of each axis and the point vibration total value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeatComfort {
    /// Wk on the seat's vertical acceleration (m/s^2).
    pub wk_rms_seat_z_m_s2: f64,
    /// Wd on the fore-aft and the lateral acceleration (m/s^2).
    pub wd_rms_seat_x_m_s2: f64,
    pub wd_rms_seat_y_m_s2: f64,
    /// We on the roll (rx) and the pitch (ry) acceleration (rad/s^2).
    pub we_rms_roll_rad_s2: f64,
    pub we_rms_pitch_rad_s2: f64,
    /// a_v = sqrt(a_wx^2 + a_wy^2 + a_wz^2 + (0.63 a_wrx)^2 + (0.40 a_wry)^2).
    pub comfort_total_m_s2: f64,
}

impl SeatComfort {
    /// The ISO 2631-1 comfort wording of a_v (CONVENTIONS §6's scale).
    pub fn comfort(&self) -> &'static str {
        crate::analysis::comfort_label(self.comfort_total_m_s2)
    }
}

/// One output's gains against the full car's two track inputs at one
/// frequency (CONVENTIONS §9): the two-input Welch H1 and the analytic
/// gain per input, and the multiple coherence.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackGain {
    pub channel: Channel,
    pub in_phase_gain: f64,
    pub in_phase_gain_analytic: f64,
    pub anti_phase_gain: f64,
    pub anti_phase_gain_analytic: f64,
    pub coherence: f64,
}

/// A row of the full car's frf.csv: each output's [`TrackGain`] and the
/// share of the front axle's road power in the anti-phase input, G_hd /
/// (G_avg + G_hd) (near 0 where the tracks are nearly coherent: the
/// anti-phase estimate is poor there).
#[derive(Debug, Clone, PartialEq)]
pub struct TrackFrfRow {
    pub frequency_hz: f64,
    pub anti_phase_power_fraction: f64,
    pub outputs: Vec<TrackGain>,
}

impl TrackFrfRow {
    /// The gains of `channel`, if estimated.
    pub fn of(&self, channel: Channel) -> Option<&TrackGain> {
        self.outputs.iter().find(|g| g.channel == channel)
    }
}

/// A design-coupled corner in a nonlinear run: its alignment change and
/// stop contact (CONVENTIONS §7).
#[derive(Debug, Clone, PartialEq)]
pub struct CornerInRide {
    pub axle: Axle,
    /// The full car's corner side (`None` on the centre line).
    pub side: Option<Side>,
    /// Camber and toe at the design position (s = 0) and at rest (deg).
    pub camber_design_deg: f64,
    pub toe_design_deg: f64,
    pub camber_static_deg: f64,
    pub toe_static_deg: f64,
    /// rms and max |.| of camber and toe about the static value (deg): the
    /// rms about the static position includes the change's mean (a corner
    /// jacked by a rebound-heavy damper sits away from static on average).
    pub rms_camber_change_deg: f64,
    pub rms_toe_change_deg: f64,
    /// The mean camber and toe change from the static value (deg); the rms
    /// about the mean is sqrt(rms^2 - mean^2).
    pub mean_camber_change_deg: f64,
    pub mean_toe_change_deg: f64,
    pub max_abs_camber_change_deg: f64,
    pub max_abs_toe_change_deg: f64,
    /// Fractions of the time steps in contact with each stop.
    pub bump_stop_contact_fraction: f64,
    pub rebound_stop_contact_fraction: f64,
    /// Slopes at the design position (deg per m of travel).
    pub camber_slope_deg_per_m: f64,
    pub toe_slope_deg_per_m: f64,
    /// Alignment change camber(s) - camber(0), toe(s) - toe(0) over the
    /// plotted window at the time-history rate: (t_s, deg).
    pub camber_change_window: Vec<(f64, f64)>,
    pub toe_change_window: Vec<(f64, f64)>,
    /// Distributions of the alignment change over the whole run (deg).
    pub camber_change_histogram: Histogram,
    pub toe_change_histogram: Histogram,
}

impl CornerInRide {
    /// Its wheel as text names it: `front`, `front left`.
    pub fn label(&self) -> &'static str {
        match self.side {
            Some(side) => crate::vehicle::Corner {
                axle: self.axle,
                side,
            }
            .label(),
            None => self.axle.name(),
        }
    }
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
    /// The side of each wheel (`None` on the centre line: the quarter and
    /// half car), in the same order.
    pub wheel_sides: Vec<Option<Side>>,
    /// rms of each input (m), in the order of the model's wheels.
    pub input_rms: Vec<f64>,
    /// rms of each output, about its static value (the units of its column).
    pub output_rms: Vec<f64>,
    /// mean of each output's change from its static value: 0 for a linear
    /// run but for sampling; a nonlinear run's travel jacked by a
    /// rebound-heavy damper (+ bump) shows here, and is part of its rms.
    pub output_mean: Vec<f64>,
    /// max |output - static value| of each output.
    pub output_max_abs: Vec<f64>,
    /// Nonlinear runs: each design-coupled corner's alignment and stops.
    pub corners: Vec<CornerInRide>,
    /// rms dynamic tyre force over the static tyre load, per wheel.
    pub tyre_load_ratio: Vec<f64>,
    /// Per wheel, the fraction of time steps with the tyre off the road.
    /// Linear runs: where the dynamic tyre force pulls harder than the
    /// static load holds (k_t (q - z_u) < -F_static), a real tyre would
    /// leave the road and the linear model (a tyre spring that can pull)
    /// no longer holds (0 for a valid run). Nonlinear runs: the simulated
    /// fraction of time at zero tyre load.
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
    /// The full car: the ISO 2631-1 values at the seat; `None` for the
    /// quarter and half car (or without the filters, 1/step_s <= 200 Hz).
    pub seat: Option<SeatComfort>,
    /// The full car's FRF against its two track inputs (empty otherwise).
    pub track_frf: Vec<TrackFrfRow>,
    /// The full car: the seat's vertical acceleration over the plotted
    /// window (t_s, m/s^2).
    pub seat_accel_window: Vec<(f64, f64)>,
    /// The full car: each wheel's travel about static (t_s, m) over the
    /// plotted window, in the order of the wheels.
    pub travel_windows: Vec<Vec<(f64, f64)>>,
}

impl SpeedResult {
    /// mean change from static of the output `channel`, if the model has it.
    pub fn output_mean_of(&self, channel: Channel) -> Option<f64> {
        self.channels
            .iter()
            .position(|c| *c == channel)
            .map(|i| self.output_mean[i])
    }

    /// rms of the output `channel`, if the model has it.
    pub fn output_rms_of(&self, channel: Channel) -> Option<f64> {
        self.channels
            .iter()
            .position(|c| *c == channel)
            .map(|i| self.output_rms[i])
    }

    /// max |output - static| of `channel`, if the model has it.
    pub fn output_max_abs_of(&self, channel: Channel) -> Option<f64> {
        self.channels
            .iter()
            .position(|c| *c == channel)
            .map(|i| self.output_max_abs[i])
    }

    /// The coupled corner of `axle` in a nonlinear run.
    pub fn corner(&self, axle: Axle) -> Option<&CornerInRide> {
        self.corners.iter().find(|c| c.axle == axle)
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

    /// The channel of quantity `q` at wheel `i` (its axle's, or its
    /// corner's on the full car).
    pub fn wheel_channel(&self, i: usize, q: WheelQuantity) -> Channel {
        match self.wheel_sides.get(i).copied().flatten() {
            Some(side) => Channel::AtCorner(
                crate::vehicle::Corner {
                    axle: self.wheel_axles[i],
                    side,
                },
                q,
            ),
            None => q.at_axle(self.wheel_axles[i]),
        }
    }

    /// How wheel `i` is named in text: `front`, `front left`.
    pub fn wheel_label(&self, i: usize) -> &'static str {
        match self.wheel_sides.get(i).copied().flatten() {
            Some(side) => crate::vehicle::Corner {
                axle: self.wheel_axles[i],
                side,
            }
            .label(),
            None => self.wheel_axles[i].name(),
        }
    }
}

/// Length of the body-acceleration window kept for the time-history plot.
pub const PLOT_WINDOW_S: f64 = 10.0;
