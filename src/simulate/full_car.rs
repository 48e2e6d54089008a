//! What a run of the full car keeps besides every model's (CONVENTIONS
//! §9): the ISO 2631-1 weightings at the seat (Wk on z, Wd on x and y, We
//! on roll and pitch) and a_v, the two-input Welch FRF against the front
//! axle's q_avg and q_hd with the analytic twins, and the plotted windows
//! of the seat and of each wheel's travel.

use crate::analysis::{point_vibration_total_m_s2, RunningStats, Weighting, WelchMimo, WkFilter};
use crate::vehicle::frf::responses_to;
use crate::vehicle::{Channel, LinearModel, TrackInput, WheelQuantity};

use super::result::{RunError, SeatComfort, TrackFrfRow, TrackGain};
use super::RideSetup;

/// The outputs estimated against the two track inputs, in frf.csv's
/// order: the CG heave (for the in-phase body chart), the seat, roll,
/// pitch and the front-left travel.
fn track_frf_channels(model: &LinearModel) -> Vec<Channel> {
    vec![
        Channel::BodyAccel,
        Channel::SeatAccelZ,
        Channel::RollAccel,
        Channel::PitchAccel,
        model.wheels[0].channel(WheelQuantity::Travel),
    ]
}

/// The seat's weighted channels: (output, weighting).
const SEAT_AXES: [(Channel, Weighting); 5] = [
    (Channel::SeatAccelZ, Weighting::Wk),
    (Channel::SeatAccelX, Weighting::Wd),
    (Channel::SeatAccelY, Weighting::Wd),
    (Channel::RollAccel, Weighting::We),
    (Channel::PitchAccel, Weighting::We),
];

/// What a full-car run adds to its result ([`FullCarTrack::finish`]).
pub(super) struct FullCarFinish {
    pub seat: Option<SeatComfort>,
    pub track_frf: Vec<TrackFrfRow>,
    /// The two-input estimate's segments.
    pub segments: usize,
    pub seat_window: Vec<(f64, f64)>,
    pub travel_windows: Vec<Vec<(f64, f64)>>,
}

pub(super) struct FullCarTrack {
    /// Output indices of the seat axes, their filters and weighted stats.
    seat: Vec<(usize, WkFilter, RunningStats)>,
    seat_z: usize,
    /// Wheel travel outputs.
    travels: Vec<usize>,
    frf_outputs: Vec<usize>,
    frf_channels: Vec<Channel>,
    welch: WelchMimo,
    frf_buffer: Vec<f64>,
    seat_window: Vec<(f64, f64)>,
    travel_windows: Vec<Vec<(f64, f64)>>,
}

impl FullCarTrack {
    /// The full car's extra recording, `None` for another model.
    pub(super) fn new(
        scenario: &RideSetup,
        model: &LinearModel,
        channels: &[Channel],
    ) -> Result<Option<FullCarTrack>, RunError> {
        if model.wheels.iter().all(|w| w.side.is_none()) {
            return Ok(None);
        }
        let idx = |channel: Channel| {
            channels.iter().position(|c| *c == channel).ok_or_else(|| {
                RunError::Model(format!("the model has no output {}", channel.name()))
            })
        };
        let fs = 1.0 / scenario.step_s;
        let mut seat = Vec::new();
        if fs > 200.0 {
            for (c, w) in SEAT_AXES {
                seat.push((
                    idx(c)?,
                    WkFilter::with_weighting(w, fs)?,
                    RunningStats::new(),
                ));
            }
        }
        let frf_channels = track_frf_channels(model);
        let frf_outputs = frf_channels
            .iter()
            .map(|c| idx(*c))
            .collect::<Result<Vec<_>, _>>()?;
        let travels = model
            .wheels
            .iter()
            .map(|w| idx(w.channel(WheelQuantity::Travel)))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Some(FullCarTrack {
            seat,
            seat_z: idx(Channel::SeatAccelZ)?,
            travel_windows: vec![Vec::new(); travels.len()],
            travels,
            welch: WelchMimo::new(
                fs,
                scenario.segment_len(),
                2,
                frf_outputs.len(),
                Some(scenario.frf.max_frequency_hz),
            )?,
            frf_buffer: vec![0.0; frf_outputs.len()],
            frf_outputs,
            frf_channels,
            seat_window: Vec::new(),
        }))
    }

    /// Step's inputs `u` (FL, FR, ...) and outputs `y` about `static_y`;
    /// `window`: the step is a plotted time-history row at `t`.
    #[inline]
    pub(super) fn push(&mut self, u: &[f64], y: &[f64], static_y: &[f64], window: Option<f64>) {
        for (i, filter, stats) in &mut self.seat {
            stats.push(filter.process(y[*i] - static_y[*i]));
        }
        for (b, &i) in self.frf_buffer.iter_mut().zip(&self.frf_outputs) {
            *b = y[i] - static_y[i];
        }
        // The front axle's q_avg and q_hd.
        let inputs = [0.5 * (u[0] + u[1]), 0.5 * (u[0] - u[1])];
        self.welch.push(&inputs, &self.frf_buffer);
        if let Some(t) = window {
            self.seat_window
                .push((t, y[self.seat_z] - static_y[self.seat_z]));
            for (w, &i) in self.travel_windows.iter_mut().zip(&self.travels) {
                w.push((t, y[i] - static_y[i]));
            }
        }
    }

    /// The seat's values, the FRF rows up to `max_frequency_hz` (analytic
    /// from `model` with the delays `input_delays_s`) and the windows.
    pub(super) fn finish(
        self,
        model: &LinearModel,
        input_delays_s: &[f64],
        max_frequency_hz: f64,
    ) -> Result<FullCarFinish, RunError> {
        let seat = (self.seat.len() == 5).then(|| {
            let r: Vec<f64> = self.seat.iter().map(|(_, _, s)| s.rms()).collect();
            SeatComfort {
                wk_rms_seat_z_m_s2: r[0],
                wd_rms_seat_x_m_s2: r[1],
                wd_rms_seat_y_m_s2: r[2],
                we_rms_roll_rad_s2: r[3],
                we_rms_pitch_rad_s2: r[4],
                comfort_total_m_s2: point_vibration_total_m_s2(r[1], r[2], r[0], r[3], r[4]),
            }
        });
        let estimates = self.welch.finish()?;
        let model_index: Vec<usize> = self
            .frf_channels
            .iter()
            .map(|c| {
                model.channel_index(*c).ok_or_else(|| {
                    RunError::Model(format!("the linear model has no output {}", c.name()))
                })
            })
            .collect::<Result<_, _>>()?;
        let mut rows = Vec::new();
        let first = &estimates[0];
        for b in 0..first.frequency_hz.len() {
            let f = first.frequency_hz[b];
            if f > max_frequency_hz + 1e-9 {
                break;
            }
            let w = 2.0 * std::f64::consts::PI * f;
            let phasors = |input: TrackInput| input.phasors(&model.wheels, input_delays_s, w);
            let (inp, anti) = (phasors(TrackInput::InPhase), phasors(TrackInput::AntiPhase));
            let mut both = responses_to(model, f, &[&inp, &anti])
                .ok_or_else(|| RunError::Model(format!("singular dynamic stiffness at {f} Hz")))?;
            let (anti, inp) = (
                both.pop().expect("one response per input"),
                both.pop().expect("one response per input"),
            );
            let psd = &first.input_psd[b];
            rows.push(TrackFrfRow {
                frequency_hz: f,
                anti_phase_power_fraction: psd[1] / (psd[0] + psd[1]),
                outputs: self
                    .frf_channels
                    .iter()
                    .zip(&estimates)
                    .zip(&model_index)
                    .map(|((c, e), &k)| TrackGain {
                        channel: *c,
                        in_phase_gain: e.h1[b][0].norm(),
                        in_phase_gain_analytic: inp.gain(k),
                        anti_phase_gain: e.h1[b][1].norm(),
                        anti_phase_gain_analytic: anti.gain(k),
                        coherence: e.coherence[b],
                    })
                    .collect(),
            });
        }
        Ok(FullCarFinish {
            seat,
            track_frf: rows,
            segments: first.segments,
            seat_window: self.seat_window,
            travel_windows: self.travel_windows,
        })
    }
}
