//! The full car's tables and text (CONVENTIONS §9): summary.csv's columns
//! (the ride measures, the ISO 2631-1 seat values and a_v, and per wheel
//! the rms travel, tyre load and lift-off), frf.csv against the two track
//! inputs, and the run header's natural modes and seat.

use crate::report::table::{csv_field, Table};
use crate::simulate::result::TrackFrfRow;
use crate::simulate::{RideSetup, SpeedResult};
use crate::vehicle::full_car::mode_name;
use crate::vehicle::{natural_modes, Channel, Corner, TrackInput, Vehicle, WheelQuantity};

/// A measure for CSV: empty when there is none.
fn num(v: Option<f64>) -> String {
    v.map(csv_field).unwrap_or_default()
}

/// summary.csv's columns of the full car.
pub fn summary_header() -> Vec<&'static str> {
    let mut h = vec![
        "speed_kmh",
        "tau_s",
        "rms_body_accel_m_s2",
        "rms_pitch_accel_rad_s2",
        "rms_roll_accel_rad_s2",
        "rms_roll_deg",
        "rms_seat_accel_z_m_s2",
        "wk_rms_seat_z_m_s2",
        "wd_rms_seat_x_m_s2",
        "wd_rms_seat_y_m_s2",
        "we_rms_roll_rad_s2",
        "we_rms_pitch_rad_s2",
        "comfort_total_m_s2",
        "comfort",
        "wk_rms_body_accel_m_s2",
        "vdv_body_accel_m_s1_75",
    ];
    h.extend(WHEEL_COLUMNS.iter().flatten());
    h
}

/// Per wheel (FL, FR, RL, RR): rms travel, rms dynamic tyre load over
/// static, lift-off fraction.
const WHEEL_COLUMNS: [[&str; 4]; 3] = [
    [
        "rms_travel_front_left_m",
        "rms_travel_front_right_m",
        "rms_travel_rear_left_m",
        "rms_travel_rear_right_m",
    ],
    [
        "rms_tyre_load_over_static_front_left",
        "rms_tyre_load_over_static_front_right",
        "rms_tyre_load_over_static_rear_left",
        "rms_tyre_load_over_static_rear_right",
    ],
    [
        "tyre_lift_off_fraction_front_left",
        "tyre_lift_off_fraction_front_right",
        "tyre_lift_off_fraction_rear_left",
        "tyre_lift_off_fraction_rear_right",
    ],
];

/// summary.csv's fields of one speed, in [`summary_header`] order.
pub fn summary_row(r: &SpeedResult) -> Vec<String> {
    let seat = r.seat;
    let mut row = vec![
        csv_field(r.speed_kmh),
        num(r.delay_s),
        num(r.output_rms_of(Channel::BodyAccel)),
        num(r.output_rms_of(Channel::PitchAccel)),
        num(r.output_rms_of(Channel::RollAccel)),
        num(r.output_rms_of(Channel::RollAngle)),
        num(r.output_rms_of(Channel::SeatAccelZ)),
        num(seat.map(|s| s.wk_rms_seat_z_m_s2)),
        num(seat.map(|s| s.wd_rms_seat_x_m_s2)),
        num(seat.map(|s| s.wd_rms_seat_y_m_s2)),
        num(seat.map(|s| s.we_rms_roll_rad_s2)),
        num(seat.map(|s| s.we_rms_pitch_rad_s2)),
        num(seat.map(|s| s.comfort_total_m_s2)),
        seat.map_or_else(|| "undefined".to_string(), |s| s.comfort().to_string()),
        num(r.wk_rms_m_s2),
        num(r.vdv_m_s1_75),
    ];
    for i in 0..4 {
        row.push(num(
            r.output_rms_of(r.wheel_channel(i, WheelQuantity::Travel))
        ));
    }
    row.extend(r.tyre_load_ratio.iter().map(|v| csv_field(*v)));
    row.extend(r.tyre_lift_off_fraction.iter().map(|v| csv_field(*v)));
    row
}

/// frf.csv's gains of the full car: (output, input, column, its analytic
/// twin), in order; then the multiple coherences.
const FRF_GAINS: [(Channel, TrackInput, &str, &str); 8] = [
    (
        Channel::SeatAccelZ,
        TrackInput::InPhase,
        "seat_accel_z_in_phase_gain_1_s2",
        "seat_accel_z_in_phase_gain_analytic_1_s2",
    ),
    (
        Channel::SeatAccelZ,
        TrackInput::AntiPhase,
        "seat_accel_z_anti_phase_gain_1_s2",
        "seat_accel_z_anti_phase_gain_analytic_1_s2",
    ),
    (
        Channel::RollAccel,
        TrackInput::AntiPhase,
        "roll_accel_anti_phase_gain_rad_s2_per_m",
        "roll_accel_anti_phase_gain_analytic_rad_s2_per_m",
    ),
    (
        Channel::PitchAccel,
        TrackInput::InPhase,
        "pitch_accel_in_phase_gain_rad_s2_per_m",
        "pitch_accel_in_phase_gain_analytic_rad_s2_per_m",
    ),
    (
        Channel::AtCorner(Corner::FRONT_LEFT, WheelQuantity::Travel),
        TrackInput::InPhase,
        "travel_front_left_in_phase_gain_m_per_m",
        "travel_front_left_in_phase_gain_analytic_m_per_m",
    ),
    (
        Channel::AtCorner(Corner::FRONT_LEFT, WheelQuantity::Travel),
        TrackInput::AntiPhase,
        "travel_front_left_anti_phase_gain_m_per_m",
        "travel_front_left_anti_phase_gain_analytic_m_per_m",
    ),
    (
        Channel::BodyAccel,
        TrackInput::InPhase,
        "body_accel_in_phase_gain_1_s2",
        "body_accel_in_phase_gain_analytic_1_s2",
    ),
    (
        Channel::RollAccel,
        TrackInput::InPhase,
        "roll_accel_in_phase_gain_rad_s2_per_m",
        "roll_accel_in_phase_gain_analytic_rad_s2_per_m",
    ),
];

/// The multiple coherence columns.
const FRF_COHERENCE: [(Channel, &str); 4] = [
    (Channel::SeatAccelZ, "seat_accel_z_coherence"),
    (Channel::RollAccel, "roll_accel_coherence"),
    (Channel::PitchAccel, "pitch_accel_coherence"),
    (
        Channel::AtCorner(Corner::FRONT_LEFT, WheelQuantity::Travel),
        "travel_front_left_coherence",
    ),
];

/// The gain of `channel` against `input` in `row`: (estimate, analytic).
pub fn track_gain(row: &TrackFrfRow, channel: Channel, input: TrackInput) -> Option<(f64, f64)> {
    row.of(channel).map(|g| match input {
        TrackInput::InPhase => (g.in_phase_gain, g.in_phase_gain_analytic),
        TrackInput::AntiPhase => (g.anti_phase_gain, g.anti_phase_gain_analytic),
    })
}

/// The full car's frf.csv: per frequency the two-input Welch H1 and the
/// analytic gains of [`FRF_GAINS`], the multiple coherences, and the
/// anti-phase input's share of the road power.
pub fn frf_table(r: &SpeedResult) -> Table {
    let mut header = vec!["frequency_hz"];
    for (_, _, est, analytic) in FRF_GAINS {
        header.push(est);
        header.push(analytic);
    }
    header.extend(FRF_COHERENCE.iter().map(|c| c.1));
    header.push("anti_phase_input_power_fraction");
    let mut t = Table::new(&header);
    t.rows = r
        .track_frf
        .iter()
        .map(|row| {
            let mut fields = vec![csv_field(row.frequency_hz)];
            for (c, input, _, _) in FRF_GAINS {
                let g = track_gain(row, c, input);
                fields.push(num(g.map(|g| g.0)));
                fields.push(num(g.map(|g| g.1)));
            }
            for (c, _) in FRF_COHERENCE {
                fields.push(num(row.of(c).map(|g| g.coherence)));
            }
            fields.push(csv_field(row.anti_phase_power_fraction));
            fields
        })
        .collect();
    t
}

/// The run header's lines of a full car: its seven undamped natural
/// frequencies with their mode names, and where the seat is (the CG when
/// the scenario has no `[seat]`).
pub fn header_lines(s: &RideSetup) -> String {
    let Vehicle::Full(car) = &s.vehicle else {
        return String::new();
    };
    let model = car.linear_model();
    let mut t = String::new();
    if let Some(modes) = natural_modes(&model) {
        let parts: Vec<String> = modes
            .iter()
            .map(|m| format!("{} {:.3} Hz", mode_name(&model, m), m.frequency_hz))
            .collect();
        t.push_str(&format!("  natural frequencies: {}\n", parts.join(", ")));
    }
    match car.seat {
        Some(seat) => t.push_str(&format!(
            "  seat: {} m forward of the CG, {} m left of the centre line, {} m above the CG\n",
            seat.forward_of_cg_m, seat.left_of_centre_m, seat.height_above_cg_m
        )),
        None => t.push_str("  seat: at the CG (the scenario has no [seat] table)\n"),
    }
    t.push_str(&format!(
        "  tracks {} / {} m, anti-roll bars {} / {} N/m (wheel rate), road tracks {}\n",
        car.front.track_m,
        car.rear.track_m,
        car.front.anti_roll_bar_n_per_m,
        car.rear.anti_roll_bar_n_per_m,
        road_layout(s)
    ));
    t
}

/// How the road lies under the wheel paths, for text.
pub fn road_layout(s: &RideSetup) -> String {
    use crate::road::RoadSpec;
    match &s.road {
        RoadSpec::Iso8608 { .. } => s.road_tracks.coherence.as_str().to_string(),
        RoadSpec::Bump { .. } | RoadSpec::Step { .. } | RoadSpec::Sine { .. } => {
            format!("input on {}", s.road_tracks.side.as_str())
        }
        RoadSpec::Measured(m) if !m.tracks.is_empty() => format!("{} wheel paths", m.tracks.len()),
        _ => "one track under both sides".to_string(),
    }
}

/// The printed table of a full car's speeds: ride and the seat's comfort.
pub fn speed_table(o: &[SpeedResult]) -> String {
    let line = |c: [&str; 10]| {
        format!(
            "{:>7} {:>7} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}  {}\n",
            c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9]
        )
    };
    let mut t = line([
        "speed",
        "tau",
        "seat Wk z",
        "Wd x",
        "Wd y",
        "We roll",
        "We pitch",
        "a_v",
        "roll",
        "comfort",
    ]);
    t.push_str(&line([
        "km/h",
        "s",
        "m/s^2",
        "m/s^2",
        "m/s^2",
        "rad/s^2",
        "rad/s^2",
        "m/s^2",
        "deg rms",
        "(ISO 2631-1, a_v)",
    ]));
    for r in o {
        let f = |v: Option<f64>, d: usize| v.map_or("-".to_string(), |v| format!("{v:.d$}"));
        let s = r.seat;
        t.push_str(&line([
            &r.speed_kmh.to_string(),
            &f(r.delay_s, 4),
            &f(s.map(|s| s.wk_rms_seat_z_m_s2), 3),
            &f(s.map(|s| s.wd_rms_seat_x_m_s2), 3),
            &f(s.map(|s| s.wd_rms_seat_y_m_s2), 3),
            &f(s.map(|s| s.we_rms_roll_rad_s2), 3),
            &f(s.map(|s| s.we_rms_pitch_rad_s2), 3),
            &f(s.map(|s| s.comfort_total_m_s2), 3),
            &f(r.output_rms_of(Channel::RollAngle), 3),
            s.map_or("undefined", |s| s.comfort()),
        ]));
    }
    t.push_str(&line([
        "speed",
        "",
        "travel FL",
        "FR",
        "RL",
        "RR",
        "tyre FL",
        "FR",
        "RL",
        "RR (rms/static)",
    ]));
    for r in o {
        let mm = |i: usize| {
            r.output_rms_of(r.wheel_channel(i, WheelQuantity::Travel))
                .map_or("-".to_string(), |v| format!("{:.2}", 1e3 * v))
        };
        let ratio = |i: usize| {
            r.tyre_load_ratio
                .get(i)
                .map_or("-".to_string(), |v| format!("{v:.3}"))
        };
        t.push_str(&line([
            &r.speed_kmh.to_string(),
            "mm rms",
            &mm(0),
            &mm(1),
            &mm(2),
            &mm(3),
            &ratio(0),
            &ratio(1),
            &ratio(2),
            &ratio(3),
        ]));
    }
    t
}
