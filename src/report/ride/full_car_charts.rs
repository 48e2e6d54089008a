//! The full car's charts (CONVENTIONS §9): the seat's vertical
//! acceleration against time, its FRFs against the in-phase and the
//! anti-phase track input (each Welch estimate on its analytic line, over
//! the multiple coherence and the anti-phase input's share of the road
//! power: where the tracks are nearly coherent that share is small and the
//! anti-phase estimate poor, and the chart says so), and the four corners'
//! travel against time.

use crate::report::chart::{LegendPosition, LineChart, LineStyle, Series};
use crate::simulate::run::PLOT_WINDOW_S;
use crate::simulate::{RideSetup, SpeedResult};
use crate::vehicle::{Channel, TrackInput};

use super::charts::{frf_axis, scenario_title, share_y_range, speed_label};
use super::full_car::track_gain;

/// Below this share of the road power in the anti-phase input its
/// estimate is called poor on the charts.
pub const POOR_ANTI_PHASE_SHARE: f64 = 0.10;

/// Per speed, the seat's vertical acceleration over the first seconds, on
/// one y range symmetric about zero.
pub fn seat_time_charts(scenario: &RideSetup, results: &[&SpeedResult]) -> Vec<LineChart> {
    let window = PLOT_WINDOW_S.min(scenario.duration_s);
    let mut charts: Vec<LineChart> = results
        .iter()
        .map(|r| {
            let mut c = LineChart::new(
                format!(
                    "{}: seat vertical acceleration, {} km/h, first {window} s of {} s ({})",
                    scenario_title(scenario),
                    r.speed_kmh,
                    scenario.duration_s,
                    scenario.road_description()
                ),
                "time (s)",
                "seat acceleration z (m/s²)",
            );
            c.x_range = Some((0.0, window));
            c.legend = LegendPosition::UpperRight;
            let label = match r.seat {
                Some(s) => format!(
                    "{}, Wk rms {:.3} m/s², a_v {:.3} m/s²",
                    speed_label(r),
                    s.wk_rms_seat_z_m_s2,
                    s.comfort_total_m_s2
                ),
                None => speed_label(r),
            };
            c.series.push(
                Series::new(label, r.seat_accel_window.clone())
                    .color(0)
                    .width(1),
            );
            c
        })
        .collect();
    symmetric(&mut charts);
    charts
}

/// A shared y range, made symmetric about zero.
fn symmetric(charts: &mut [LineChart]) {
    share_y_range(charts);
    for c in charts {
        if let Some((lo, hi)) = c.y_range {
            let m = lo.abs().max(hi.abs());
            c.y_range = Some((-m, m));
        }
    }
}

/// One FRF panel: `channel` against `input`, estimate and analytic.
fn gain_chart(
    scenario: &RideSetup,
    r: &SpeedResult,
    channel: Channel,
    input: TrackInput,
    what: &str,
    y_label: &str,
) -> LineChart {
    let (f_lo, x_range) = frf_axis(scenario);
    let input_name = match input {
        TrackInput::InPhase => "in-phase input q_avg",
        TrackInput::AntiPhase => "anti-phase input q_hd",
    };
    let mut c = LineChart::new(
        format!(
            "{}: {what} / {input_name}, {}",
            scenario_title(scenario),
            speed_label(r)
        ),
        "frequency (Hz)",
        y_label,
    );
    c.log_x = true;
    c.log_y = true;
    c.x_range = Some(x_range);
    c.legend = LegendPosition::LowerRight;
    let pick = |analytic: bool| -> Vec<(f64, f64)> {
        r.track_frf
            .iter()
            .filter(|row| row.frequency_hz >= f_lo * 0.999)
            .filter_map(|row| {
                track_gain(row, channel, input)
                    .map(|g| (row.frequency_hz, if analytic { g.1 } else { g.0 }))
            })
            .collect()
    };
    let mut label = "two-input Welch H1 estimate".to_string();
    if input == TrackInput::AntiPhase {
        let poor = r
            .track_frf
            .iter()
            .filter(|row| row.anti_phase_power_fraction < POOR_ANTI_PHASE_SHARE)
            .map(|row| row.frequency_hz)
            .fold(0.0_f64, f64::max);
        if poor > 0.0 {
            label = format!(
                "{label} (poor below {poor:.2} Hz: q_hd < {:.0} % of the road power)",
                100.0 * POOR_ANTI_PHASE_SHARE
            );
        }
    }
    c.series
        .push(Series::new(label, pick(false)).color(0).width(2));
    c.series.push(
        Series::new("analytic (with delay)", pick(true))
            .color(1)
            .style(LineStyle::Dashed)
            .width(2),
    );
    c
}

/// The coherence panel: each output's multiple coherence with the two
/// inputs and the anti-phase input's share of the road power.
fn coherence_chart(scenario: &RideSetup, r: &SpeedResult) -> LineChart {
    let (f_lo, x_range) = frf_axis(scenario);
    let mut c = LineChart::new(
        format!(
            "{}: multiple coherence with q_avg and q_hd, {} km/h",
            scenario_title(scenario),
            r.speed_kmh
        ),
        "frequency (Hz)",
        "coherence, share (-)",
    );
    c.log_x = true;
    c.x_range = Some(x_range);
    c.y_range = Some((0.0, 1.05));
    c.legend = LegendPosition::LowerRight;
    let rows = || {
        r.track_frf
            .iter()
            .filter(|row| row.frequency_hz >= f_lo * 0.999)
    };
    for (i, (channel, name)) in [
        (Channel::SeatAccelZ, "seat z"),
        (Channel::RollAccel, "roll"),
    ]
    .into_iter()
    .enumerate()
    {
        let points = rows()
            .filter_map(|row| row.of(channel).map(|g| (row.frequency_hz, g.coherence)))
            .collect();
        c.series.push(
            Series::new(format!("coherence, {name}"), points)
                .color(2 + i)
                .width(2),
        );
    }
    c.series.push(
        Series::new(
            "anti-phase share of the road power G_hd / (G_avg + G_hd)",
            rows()
                .map(|row| (row.frequency_hz, row.anti_phase_power_fraction))
                .collect(),
        )
        .color(7)
        .style(LineStyle::Dashed)
        .width(2),
    );
    c
}

/// The panels of frf_seat.png per speed, in order: the seat against the
/// in-phase and the anti-phase input, the roll against the anti-phase
/// input, the coherence. Each kind on one y range over the speeds.
pub fn seat_frf_cells(scenario: &RideSetup, results: &[&SpeedResult]) -> Vec<LineChart> {
    let kinds = [
        (
            Channel::SeatAccelZ,
            TrackInput::InPhase,
            "seat vertical acceleration",
            "gain |a_z / q_avg| (1/s²)",
        ),
        (
            Channel::SeatAccelZ,
            TrackInput::AntiPhase,
            "seat vertical acceleration",
            "gain |a_z / q_hd| (1/s²)",
        ),
        (
            Channel::RollAccel,
            TrackInput::AntiPhase,
            "roll acceleration",
            "gain |phi'' / q_hd| (rad/s² per m)",
        ),
    ];
    let mut per_kind: Vec<Vec<LineChart>> = kinds
        .iter()
        .map(|(c, i, what, y)| {
            let mut charts: Vec<LineChart> = results
                .iter()
                .map(|r| gain_chart(scenario, r, *c, *i, what, y))
                .collect();
            share_y_range(&mut charts);
            charts
        })
        .collect();
    let mut out = Vec::new();
    for (k, r) in results.iter().enumerate() {
        for charts in per_kind.iter_mut() {
            out.push(charts[k].clone());
        }
        out.push(coherence_chart(scenario, r));
    }
    out
}

/// Per speed, the four corners' travel about static over the first
/// seconds (one chart per speed, a series per corner).
pub fn corner_travel_charts(scenario: &RideSetup, results: &[&SpeedResult]) -> Vec<LineChart> {
    let window = PLOT_WINDOW_S.min(scenario.duration_s);
    let mut charts: Vec<LineChart> = results
        .iter()
        .map(|r| {
            let mut c = LineChart::new(
                format!(
                    "{}: the four corners' travel (+ bump), {} km/h, first {window} s",
                    scenario_title(scenario),
                    r.speed_kmh
                ),
                "time (s)",
                "travel (mm)",
            );
            c.x_range = Some((0.0, window));
            c.legend = LegendPosition::UpperRight;
            for (i, w) in r.travel_windows.iter().enumerate() {
                let rms = r
                    .output_rms_of(r.wheel_channel(i, crate::vehicle::WheelQuantity::Travel))
                    .unwrap_or(f64::NAN);
                c.series.push(
                    Series::new(
                        format!("{}, rms {:.2} mm", r.wheel_label(i), 1e3 * rms),
                        w.iter().map(|(t, s)| (*t, 1e3 * s)).collect(),
                    )
                    .color(i)
                    .width(1),
                );
            }
            c
        })
        .collect();
    symmetric(&mut charts);
    charts
}
