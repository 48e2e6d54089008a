//! The design comparison of full-car runs (CONVENTIONS §9), the columns
//! [`super::study`]'s compare.csv, compare_delta.csv, compare.png and
//! printed table take when the runs compared are of the full car: the
//! seat's ISO 2631-1 values and a_v, the body's roll, and each front
//! wheel's travel and (runs through the kinematics) its toe and camber
//! change in ride, bump-stop contact and tyre lift-off, left and right.
//! The half car's columns would read one front wheel only.

use crate::kinematics::Axle;
use crate::report::ride::ScenarioOutcome;
use crate::report::table::{csv_field, Table};
use crate::simulate::result::CornerInRide;
use crate::simulate::SpeedResult;
use crate::vehicle::{Channel, Corner, Side, WheelQuantity};

/// A measure of one speed's result, if the run has it.
pub type Value = fn(&SpeedResult) -> Option<f64>;

/// How a compare_delta.csv column compares a value with the reference's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Delta {
    /// (v - reference) / reference in % (empty for a zero reference).
    Percent,
    /// v - reference (fractions of the time, which are often 0).
    Difference,
}

/// Whether the runs are of the full car: some speed has a wheel off the
/// centre line.
pub fn is_full_car(runs: &[(String, &ScenarioOutcome)]) -> bool {
    runs.iter().any(|(_, o)| {
        o.speeds
            .iter()
            .any(|r| r.wheel_sides.iter().any(Option::is_some))
    })
}

/// The side of `LEFT`.
const fn side(left: bool) -> Side {
    if left {
        Side::Left
    } else {
        Side::Right
    }
}

/// The front corner on the left (`LEFT`) or right through the kinematics.
fn front<const LEFT: bool>(r: &SpeedResult) -> Option<&CornerInRide> {
    r.corners
        .iter()
        .find(|c| c.axle == Axle::Front && c.side == Some(side(LEFT)))
}

fn av(r: &SpeedResult) -> Option<f64> {
    r.seat.map(|s| s.comfort_total_m_s2)
}

fn seat_z(r: &SpeedResult) -> Option<f64> {
    r.seat.map(|s| s.wk_rms_seat_z_m_s2)
}

fn seat_x(r: &SpeedResult) -> Option<f64> {
    r.seat.map(|s| s.wd_rms_seat_x_m_s2)
}

fn seat_y(r: &SpeedResult) -> Option<f64> {
    r.seat.map(|s| s.wd_rms_seat_y_m_s2)
}

fn seat_roll(r: &SpeedResult) -> Option<f64> {
    r.seat.map(|s| s.we_rms_roll_rad_s2)
}

fn seat_pitch(r: &SpeedResult) -> Option<f64> {
    r.seat.map(|s| s.we_rms_pitch_rad_s2)
}

fn roll_deg(r: &SpeedResult) -> Option<f64> {
    r.output_rms_of(Channel::RollAngle)
}

fn roll_accel(r: &SpeedResult) -> Option<f64> {
    r.output_rms_of(Channel::RollAccel)
}

fn body_accel(r: &SpeedResult) -> Option<f64> {
    r.output_rms_of(Channel::BodyAccel)
}

fn travel<const LEFT: bool>(r: &SpeedResult) -> Option<f64> {
    let corner = Corner {
        axle: Axle::Front,
        side: side(LEFT),
    };
    r.output_rms_of(Channel::AtCorner(corner, WheelQuantity::Travel))
}

fn toe_rms<const LEFT: bool>(r: &SpeedResult) -> Option<f64> {
    front::<LEFT>(r).map(|c| c.rms_toe_change_deg)
}

fn camber_rms<const LEFT: bool>(r: &SpeedResult) -> Option<f64> {
    front::<LEFT>(r).map(|c| c.rms_camber_change_deg)
}

fn toe_max<const LEFT: bool>(r: &SpeedResult) -> Option<f64> {
    front::<LEFT>(r).map(|c| c.max_abs_toe_change_deg)
}

fn camber_max<const LEFT: bool>(r: &SpeedResult) -> Option<f64> {
    front::<LEFT>(r).map(|c| c.max_abs_camber_change_deg)
}

fn bump<const LEFT: bool>(r: &SpeedResult) -> Option<f64> {
    front::<LEFT>(r).map(|c| c.bump_stop_contact_fraction)
}

fn lift_off<const LEFT: bool>(r: &SpeedResult) -> Option<f64> {
    let i = r
        .wheel_axles
        .iter()
        .zip(&r.wheel_sides)
        .position(|(a, s)| *a == Axle::Front && *s == Some(side(LEFT)))?;
    r.tyre_lift_off_fraction.get(i).copied()
}

/// compare.csv's numeric columns of full-car runs after `design` and
/// `speed_kmh` (the `comfort` label of a_v follows them), with their
/// values and how compare_delta.csv compares them with the reference's:
/// the seat's a_v and its ISO 2631-1 parts (the summary.csv names), the
/// roll (deg rms, rad/s² rms), the CG's heave, then per front wheel the
/// travel (m rms about static) and, through the kinematics, the rms and
/// max |.| toe and camber change about static (deg), the fraction of the
/// time on the bump stop and with the tyre off the road.
pub fn columns() -> Vec<(&'static str, Delta, Value)> {
    use Delta::{Difference, Percent};
    let columns: [(&'static str, Delta, Value); 23] = [
        ("comfort_total_m_s2", Percent, av),
        ("wk_rms_seat_z_m_s2", Percent, seat_z),
        ("wd_rms_seat_x_m_s2", Percent, seat_x),
        ("wd_rms_seat_y_m_s2", Percent, seat_y),
        ("we_rms_roll_rad_s2", Percent, seat_roll),
        ("we_rms_pitch_rad_s2", Percent, seat_pitch),
        ("rms_roll_deg", Percent, roll_deg),
        ("rms_roll_accel_rad_s2", Percent, roll_accel),
        ("rms_body_accel_m_s2", Percent, body_accel),
        ("rms_travel_front_left_m", Percent, travel::<true>),
        ("rms_travel_front_right_m", Percent, travel::<false>),
        ("rms_toe_change_front_left_deg", Percent, toe_rms::<true>),
        ("rms_toe_change_front_right_deg", Percent, toe_rms::<false>),
        (
            "rms_camber_change_front_left_deg",
            Percent,
            camber_rms::<true>,
        ),
        (
            "rms_camber_change_front_right_deg",
            Percent,
            camber_rms::<false>,
        ),
        (
            "max_abs_toe_change_front_left_deg",
            Percent,
            toe_max::<true>,
        ),
        (
            "max_abs_toe_change_front_right_deg",
            Percent,
            toe_max::<false>,
        ),
        (
            "max_abs_camber_change_front_left_deg",
            Percent,
            camber_max::<true>,
        ),
        (
            "max_abs_camber_change_front_right_deg",
            Percent,
            camber_max::<false>,
        ),
        (
            "bump_stop_contact_fraction_front_left",
            Difference,
            bump::<true>,
        ),
        (
            "bump_stop_contact_fraction_front_right",
            Difference,
            bump::<false>,
        ),
        (
            "tyre_lift_off_fraction_front_left",
            Difference,
            lift_off::<true>,
        ),
        (
            "tyre_lift_off_fraction_front_right",
            Difference,
            lift_off::<false>,
        ),
    ];
    columns.to_vec()
}

/// compare.csv of full-car runs: per design and speed, [`columns`] and
/// the comfort label of a_v.
pub fn comparison_table(runs: &[(String, &ScenarioOutcome)]) -> Table {
    let cols = columns();
    let mut header = vec!["design", "speed_kmh"];
    header.extend(cols.iter().map(|c| c.0));
    header.push("comfort");
    let mut t = Table::new(&header);
    let num = |v: Option<f64>| v.map(csv_field).unwrap_or_default();
    for (label, o) in runs {
        for r in &o.speeds {
            let mut row = vec![label.clone(), csv_field(r.speed_kmh)];
            row.extend(cols.iter().map(|c| num((c.2)(r))));
            row.push(r.seat.map_or("undefined", |s| s.comfort()).to_string());
            t.rows.push(row);
        }
    }
    t
}

/// compare_delta.csv of full-car runs: per design (the first, the
/// reference, at 0) and speed, each of [`columns`] against the
/// reference's at the same speed (`_change_pct`, or `_difference` for
/// the fractions).
pub fn delta_table(runs: &[(String, &ScenarioOutcome)]) -> Table {
    let cols = columns();
    let names: Vec<String> = cols
        .iter()
        .map(|(name, kind, _)| match kind {
            Delta::Percent => format!("{name}_change_pct"),
            Delta::Difference => format!("{name}_difference"),
        })
        .collect();
    let mut header = vec!["design", "reference_design", "speed_kmh"];
    header.extend(names.iter().map(String::as_str));
    let mut t = Table::new(&header);
    let Some((ref_name, reference)) = runs.first() else {
        return t;
    };
    let field = |v: Option<f64>| v.map(csv_field).unwrap_or_default();
    for (label, o) in runs {
        for r in &o.speeds {
            let base = reference.speeds.iter().find(|b| b.speed_kmh == r.speed_kmh);
            let mut row = vec![label.clone(), ref_name.clone(), csv_field(r.speed_kmh)];
            row.extend(cols.iter().map(|(_, kind, f)| {
                let (Some(v), Some(b)) = (f(r), base.and_then(f)) else {
                    return String::new();
                };
                field(match kind {
                    Delta::Percent => (b != 0.0).then(|| (v - b) / b * 100.0),
                    Delta::Difference => Some(v - b),
                })
            }));
            t.rows.push(row);
        }
    }
    t
}

/// compare.png's panels of full-car runs, as the half car's measures
/// (column of compare_delta.csv, panel title, unit, scale, value): a_v,
/// the roll, and each front wheel's toe and camber change in ride.
pub fn figure_measures() -> [(&'static str, &'static str, &'static str, f64, Value); 6] {
    [
        (
            "comfort_total_m_s2_change_pct",
            "seat a_v (ISO 2631-1)",
            "m/s²",
            1.0,
            av,
        ),
        (
            "rms_roll_deg_change_pct",
            "body roll angle",
            "deg rms",
            1.0,
            roll_deg,
        ),
        (
            "rms_toe_change_front_left_deg_change_pct",
            "front-left toe change",
            "deg rms",
            1.0,
            toe_rms::<true>,
        ),
        (
            "rms_toe_change_front_right_deg_change_pct",
            "front-right toe change",
            "deg rms",
            1.0,
            toe_rms::<false>,
        ),
        (
            "rms_camber_change_front_left_deg_change_pct",
            "front-left camber change",
            "deg rms",
            1.0,
            camber_rms::<true>,
        ),
        (
            "rms_camber_change_front_right_deg_change_pct",
            "front-right camber change",
            "deg rms",
            1.0,
            camber_rms::<false>,
        ),
    ]
}

/// The printed table of full-car runs: per design and speed the seat's
/// a_v and its parts and the roll, then each front wheel's travel, toe
/// and camber change in ride.
pub fn comparison_text(runs: &[(String, &ScenarioOutcome)]) -> String {
    let line = |c: [&str; 10]| {
        format!(
            "{:<22} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}  {}\n",
            c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9]
        )
    };
    let f = |v: Option<f64>, d: usize| v.map_or("-".to_string(), |v| format!("{v:.d$}"));
    let mut t = line([
        "design", "km/h", "a_v", "Wk z", "Wd x", "Wd y", "We roll", "roll", "roll acc", "comfort",
    ]);
    t.push_str(&line([
        "", "", "m/s^2", "m/s^2", "m/s^2", "m/s^2", "rad/s^2", "deg rms", "rad/s^2", "(a_v)",
    ]));
    for (name, o) in runs {
        for r in &o.speeds {
            t.push_str(&line([
                name,
                &r.speed_kmh.to_string(),
                &f(av(r), 3),
                &f(seat_z(r), 3),
                &f(seat_x(r), 3),
                &f(seat_y(r), 3),
                &f(seat_roll(r), 3),
                &f(roll_deg(r), 3),
                &f(roll_accel(r), 3),
                r.seat.map_or("undefined", |s| s.comfort()),
            ]));
        }
    }
    t.push_str("front wheels (left / right; change about the static position):\n");
    t.push_str(&line([
        "design",
        "km/h",
        "travel FL",
        "FR",
        "toe FL",
        "FR",
        "camber FL",
        "FR",
        "",
        "",
    ]));
    t.push_str(&line([
        "", "", "mm rms", "mm rms", "deg rms", "deg rms", "deg rms", "deg rms", "", "",
    ]));
    for (name, o) in runs {
        for r in &o.speeds {
            let mm = |v: Option<f64>| f(v.map(|v| 1e3 * v), 2);
            t.push_str(&line([
                name,
                &r.speed_kmh.to_string(),
                &mm(travel::<true>(r)),
                &mm(travel::<false>(r)),
                &f(toe_rms::<true>(r), 4),
                &f(toe_rms::<false>(r), 4),
                &f(camber_rms::<true>(r), 4),
                &f(camber_rms::<false>(r), 4),
                "",
                "",
            ]));
        }
    }
    t
}
