//! `ridesim study`'s own report: the ride of several designs of one
//! scenario side by side (compare.csv, the changes from the first design
//! in compare_delta.csv and compare.png, and a printed table).
//! The study's other steps report as their commands do.
//!
//! Runs through the kinematics (nonlinear runs with a coupled front axle,
//! [`is_nonlinear`]) add the front corner's alignment change, bump-stop
//! contact and tyre lift-off: columns appended to compare.csv
//! ([`NONLINEAR_COMPARISON_COLUMNS`]) and compare_delta.csv
//! ([`NONLINEAR_DELTAS`]), a second row of panels in compare.png and a
//! second block in the printed table. Any number of designs compare, the
//! first the reference. Linear comparisons are unchanged. Full-car runs
//! compare the seat, the roll and both front wheels instead
//! ([`super::study_full_car`]).

use crate::kinematics::Axle;
use crate::report::study_full_car as full_car;
pub use crate::report::study_full_car::{Delta, Value};
use std::path::{Path, PathBuf};

use crate::report::chart::{
    bar_x_range, Figure, LegendPosition, LineChart, LineStyle, Panels, Series,
};
use crate::report::output::{write_outputs, Output, ReportError};
use crate::report::ride::measures::{body_accel_rms, travel_rms, tyre_load_ratio};
use crate::report::ride::{ScenarioOutcome, SPEED_REPORT_SIZE};
use crate::report::table::{csv_field, Table};
use crate::report::text::fmt_scaled;
use crate::simulate::SpeedResult;

/// Column names of the design comparison (compare.csv).
pub const DESIGN_COMPARISON_HEADER: [&str; 7] = [
    "design",
    "speed_kmh",
    "rms_body_accel_m_s2",
    "wk_rms_body_accel_m_s2",
    "rms_travel_front_m",
    "rms_tyre_load_over_static_front",
    "comfort",
];

/// Columns appended to compare.csv for runs through the kinematics, with
/// the values of [`NONLINEAR_VALUES`]: the front corner's rms (about the
/// static position) and max |.| toe and camber change (deg), the fraction
/// of the time in contact with its bump stop and the fraction with its
/// tyre off the road, then the means from static of its travel (m), toe
/// and camber (deg), which the rms about static holds (a rebound-heavy
/// damper jacks the corner into bump).
pub const NONLINEAR_COMPARISON_COLUMNS: [&str; 9] = [
    "rms_toe_change_front_deg",
    "max_abs_toe_change_front_deg",
    "rms_camber_change_front_deg",
    "max_abs_camber_change_front_deg",
    "bump_stop_contact_fraction_front",
    "tyre_lift_off_fraction_front",
    "mean_travel_front_m",
    "mean_toe_change_front_deg",
    "mean_camber_change_front_deg",
];

/// The values of [`NONLINEAR_COMPARISON_COLUMNS`], in order.
pub const NONLINEAR_VALUES: [Value; 9] = [
    toe_rms_front,
    toe_max_front,
    camber_rms_front,
    camber_max_front,
    bump_front,
    lift_off_front,
    travel_mean_front,
    toe_mean_front,
    camber_mean_front,
];

fn travel_mean_front(r: &SpeedResult) -> Option<f64> {
    crate::report::ride::measures::travel_mean(r, Axle::Front)
}

fn toe_mean_front(r: &SpeedResult) -> Option<f64> {
    r.corner(Axle::Front).map(|c| c.mean_toe_change_deg)
}

fn camber_mean_front(r: &SpeedResult) -> Option<f64> {
    r.corner(Axle::Front).map(|c| c.mean_camber_change_deg)
}

fn toe_rms_front(r: &SpeedResult) -> Option<f64> {
    r.corner(Axle::Front).map(|c| c.rms_toe_change_deg)
}

fn toe_max_front(r: &SpeedResult) -> Option<f64> {
    r.corner(Axle::Front).map(|c| c.max_abs_toe_change_deg)
}

fn camber_rms_front(r: &SpeedResult) -> Option<f64> {
    r.corner(Axle::Front).map(|c| c.rms_camber_change_deg)
}

fn camber_max_front(r: &SpeedResult) -> Option<f64> {
    r.corner(Axle::Front).map(|c| c.max_abs_camber_change_deg)
}

fn bump_front(r: &SpeedResult) -> Option<f64> {
    r.corner(Axle::Front).map(|c| c.bump_stop_contact_fraction)
}

fn lift_off_front(r: &SpeedResult) -> Option<f64> {
    r.tyre_lift_off_fraction_of(Axle::Front)
}

/// Whether the runs went through the kinematics: some speed of some run
/// has a design-coupled front corner (a nonlinear run).
pub fn is_nonlinear(runs: &[(String, &ScenarioOutcome)]) -> bool {
    runs.iter()
        .any(|(_, o)| o.speeds.iter().any(|r| r.corner(Axle::Front).is_some()))
}

/// Column names of compare.csv: [`DESIGN_COMPARISON_HEADER`], and
/// [`NONLINEAR_COMPARISON_COLUMNS`] for runs through the kinematics.
pub fn design_comparison_header(runs: &[(String, &ScenarioOutcome)]) -> Vec<&'static str> {
    let mut h = DESIGN_COMPARISON_HEADER.to_vec();
    if is_nonlinear(runs) {
        h.extend(NONLINEAR_COMPARISON_COLUMNS);
    }
    h
}

/// compare.csv: one row per design and speed.
pub fn design_comparison_table(runs: &[(String, &ScenarioOutcome)]) -> Table {
    if full_car::is_full_car(runs) {
        return full_car::comparison_table(runs);
    }
    let num = |v: Option<f64>| v.map(csv_field).unwrap_or_default();
    let nonlinear = is_nonlinear(runs);
    let mut t = Table::new(&design_comparison_header(runs));
    t.rows = runs
        .iter()
        .flat_map(|(label, o)| {
            o.speeds.iter().map(move |r| {
                let mut row = vec![
                    label.clone(),
                    csv_field(r.speed_kmh),
                    num(body_accel_rms(r)),
                    num(r.wk_rms_m_s2),
                    num(travel_rms(r, Axle::Front)),
                    num(tyre_load_ratio(r, Axle::Front)),
                    r.comfort.to_string(),
                ];
                if nonlinear {
                    row.extend(NONLINEAR_VALUES.iter().map(|f| num(f(r))));
                }
                row
            })
        })
        .collect();
    t
}

/// The measures compared, in order: column name of compare_delta.csv,
/// panel title, unit of the reference's values, scale to that unit, value.
type Measure = (
    &'static str,
    &'static str,
    &'static str,
    f64,
    fn(&SpeedResult) -> Option<f64>,
);

const MEASURES: [Measure; 4] = [
    (
        "rms_body_accel_change_pct",
        "rms body acceleration",
        "m/s²",
        1.0,
        body_accel_rms,
    ),
    (
        "wk_rms_body_accel_change_pct",
        "Wk-weighted body acceleration",
        "m/s²",
        1.0,
        wk_rms,
    ),
    (
        "rms_travel_front_change_pct",
        "front suspension travel",
        "mm",
        1e3,
        travel_front,
    ),
    (
        "rms_tyre_load_over_static_front_change_pct",
        "front dynamic tyre load",
        "of static",
        1.0,
        tyre_front,
    ),
];

fn wk_rms(r: &SpeedResult) -> Option<f64> {
    r.wk_rms_m_s2
}

fn travel_front(r: &SpeedResult) -> Option<f64> {
    travel_rms(r, Axle::Front)
}

fn tyre_front(r: &SpeedResult) -> Option<f64> {
    tyre_load_ratio(r, Axle::Front)
}

/// The change of `value` from the reference's at the same speed, in % of
/// the reference's; `None` when either is missing or the reference is 0.
fn change_pct(
    reference: &ScenarioOutcome,
    r: &SpeedResult,
    value: fn(&SpeedResult) -> Option<f64>,
) -> Option<f64> {
    let base = reference
        .speeds
        .iter()
        .find(|b| b.speed_kmh == r.speed_kmh)
        .and_then(value)?;
    let v = value(r)?;
    (base != 0.0).then(|| (v - base) / base * 100.0)
}

/// The front toe and camber change panels of compare.png (runs through
/// the kinematics), as [`MEASURES`].
const ALIGNMENT_MEASURES: [Measure; 2] = [
    (
        "rms_toe_change_front_change_pct",
        "front toe change",
        "deg rms",
        1.0,
        toe_rms_front,
    ),
    (
        "rms_camber_change_front_change_pct",
        "front camber change",
        "deg rms",
        1.0,
        camber_rms_front,
    ),
];

/// Columns appended to compare_delta.csv for runs through the kinematics:
/// the [`NONLINEAR_VALUES`] compared with the reference's at each speed.
pub const NONLINEAR_DELTAS: [(&str, Delta, Value); 6] = [
    (
        "rms_toe_change_front_change_pct",
        Delta::Percent,
        toe_rms_front,
    ),
    (
        "max_abs_toe_change_front_change_pct",
        Delta::Percent,
        toe_max_front,
    ),
    (
        "rms_camber_change_front_change_pct",
        Delta::Percent,
        camber_rms_front,
    ),
    (
        "max_abs_camber_change_front_change_pct",
        Delta::Percent,
        camber_max_front,
    ),
    (
        "bump_stop_contact_fraction_front_difference",
        Delta::Difference,
        bump_front,
    ),
    (
        "tyre_lift_off_fraction_front_difference",
        Delta::Difference,
        lift_off_front,
    ),
];

/// The difference of `value` from the reference's at the same speed.
fn difference(
    reference: &ScenarioOutcome,
    r: &SpeedResult,
    value: fn(&SpeedResult) -> Option<f64>,
) -> Option<f64> {
    let base = reference
        .speeds
        .iter()
        .find(|b| b.speed_kmh == r.speed_kmh)
        .and_then(value)?;
    Some(value(r)? - base)
}

/// Column names of compare_delta.csv (a linear comparison's).
pub fn design_delta_header() -> Vec<&'static str> {
    let mut h = vec!["design", "reference_design", "speed_kmh"];
    h.extend(MEASURES.iter().map(|m| m.0));
    h
}

/// compare_delta.csv: per design (the first, the reference, included at
/// 0 %) and speed, the change of each measure from the reference's at the
/// same speed, in %; runs through the kinematics append
/// [`NONLINEAR_DELTAS`].
pub fn design_delta_table(runs: &[(String, &ScenarioOutcome)]) -> Table {
    if full_car::is_full_car(runs) {
        return full_car::delta_table(runs);
    }
    let nonlinear = is_nonlinear(runs);
    let mut header = design_delta_header();
    if nonlinear {
        header.extend(NONLINEAR_DELTAS.iter().map(|d| d.0));
    }
    let mut t = Table::new(&header);
    let Some((ref_name, reference)) = runs.first() else {
        return t;
    };
    let field = |v: Option<f64>| v.map(csv_field).unwrap_or_default();
    for (label, o) in runs {
        for r in &o.speeds {
            let mut row = vec![label.clone(), ref_name.clone(), csv_field(r.speed_kmh)];
            row.extend(
                MEASURES
                    .iter()
                    .map(|m| field(change_pct(reference, r, m.4))),
            );
            if nonlinear {
                row.extend(NONLINEAR_DELTAS.iter().map(|(_, kind, f)| {
                    field(match kind {
                        Delta::Percent => change_pct(reference, r, *f),
                        Delta::Difference => difference(reference, r, *f),
                    })
                }));
            }
            t.rows.push(row);
        }
    }
    t
}

/// compare.png: per measure (Wk-weighted body acceleration, front travel,
/// front dynamic tyre load) the change of each design from the first (the
/// reference) at each speed, as bars in %; the reference's own values are
/// stated in the legend, on its zero line. Runs through the kinematics
/// add a second row: the front toe and the front camber change rms as
/// changes from the reference, and every design's front bump-stop contact
/// and tyre lift-off in % of the time ([`stop_contact_chart`]).
pub fn design_comparison_figure(runs: &[(String, &ScenarioOutcome)]) -> Panels {
    let speeds: Vec<f64> = runs
        .first()
        .map(|(_, o)| o.speeds.iter().map(|r| r.speed_kmh).collect())
        .unwrap_or_default();
    // The bar groups' range; the reference's zero line spans it.
    let bars = bar_x_range(&speeds);
    let (x0, x1) = bars.unwrap_or((f64::INFINITY, f64::NEG_INFINITY));
    let panel = |m: &Measure| {
        let (_, what, unit, scale, value) = *m;
        let reference = runs.first();
        let ref_name = reference.map(|r| r.0.as_str()).unwrap_or("");
        let mut c = LineChart::new(
            format!("{what}: change from {ref_name}"),
            "speed (km/h)",
            "change from the reference (%)",
        );
        c.legend = LegendPosition::UpperLeft;
        c.x_range = bars;
        if let Some((name, o)) = reference {
            let values: Vec<String> = o
                .speeds
                .iter()
                .map(|r| {
                    let v = value(r)
                        .map(|v| format!("{:.3}", v * scale))
                        .unwrap_or_else(|| "-".into());
                    format!("{v} at {} km/h", r.speed_kmh)
                })
                .collect();
            c.series.push(
                Series::new(
                    format!("{name} (reference, {unit}): {}", values.join(", ")),
                    vec![(x0, 0.0), (x1, 0.0)],
                )
                .color(7)
                .width(2),
            );
        }
        c.x_ticks = Some(speeds.clone());
        for (i, (label, o)) in runs.iter().enumerate().skip(1) {
            let pts = reference
                .map(|(_, base)| {
                    o.speeds
                        .iter()
                        .filter_map(|r| change_pct(base, r, value).map(|d| (r.speed_kmh, d)))
                        .collect()
                })
                .unwrap_or_default();
            c.series.push(
                Series::new(label.clone(), pts)
                    .style(LineStyle::Bars)
                    .color(i - 1),
            );
        }
        // Room above the bars (and 0) for the legend.
        let (lo, hi) = c
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1))
            .fold((0.0_f64, 0.0_f64), |(a, b), y| (a.min(y), b.max(y)));
        let span = (hi - lo).max(0.1);
        c.y_range = Some((lo - 0.08 * span, hi + 0.5 * span));
        c
    };
    // Three columns 800 px wide: each legend's reference line ("<design>
    // (reference, deg rms): 0.274 at 40 km/h, 0.398 at 80 km/h") fits its
    // panel (at 700 px the right-hand column's ran off the image).
    let mut size_px = (COMPARISON_WIDTH_PX, SPEED_REPORT_SIZE.1);
    if full_car::is_full_car(runs) {
        size_px.1 *= 2;
        let charts = full_car::figure_measures().iter().map(panel).collect();
        return Panels {
            charts,
            columns: 3,
            size_px,
        };
    }
    let mut charts: Vec<LineChart> = MEASURES[1..].iter().map(panel).collect();
    if is_nonlinear(runs) {
        charts.extend(ALIGNMENT_MEASURES.iter().map(panel));
        charts.push(stop_contact_chart(runs, &speeds));
        size_px.1 *= 2;
    }
    Panels {
        charts,
        columns: 3,
        size_px,
    }
}

/// The width of compare.png (three panels a row).
pub const COMPARISON_WIDTH_PX: u32 = 2400;

/// Every design's front bump-stop contact and front tyre lift-off in % of
/// the time, per speed: bars on a log axis (contact reaches 1.5 % where
/// it starts at 0.003 %: on a linear axis the small bars vanish), side by
/// side per design, the contact in the design's colour and the lift-off in
/// a light tint of it; a zero has no bar. One legend entry per design, in
/// the colours of the other panels (the reference grey).
pub fn stop_contact_chart(runs: &[(String, &ScenarioOutcome)], speeds: &[f64]) -> LineChart {
    let mut c = LineChart::new(
        "front bump-stop contact (dark) and tyre lift-off (light)",
        "speed (km/h)",
        "time (% of the run, log)",
    );
    c.legend = LegendPosition::UpperLeft;
    c.log_y = true;
    c.x_ticks = Some(speeds.to_vec());
    c.x_range = bar_x_range(speeds);
    let what: [Value; 2] = [bump_front, lift_off_front];
    for (i, (label, o)) in runs.iter().enumerate() {
        let palette = if i == 0 { 7 } else { (i - 1) % 10 };
        let p = crate::report::chart::PALETTE[palette];
        let (r, g, b) = (p.0, p.1, p.2);
        let tint = |x: u8| ((x as u16 + 2 * 255) / 3) as u8;
        for (k, value) in what.iter().enumerate() {
            let pts: Vec<(f64, f64)> = o
                .speeds
                .iter()
                .filter_map(|r| value(r).map(|v| (r.speed_kmh, 100.0 * v)))
                .collect();
            let series = if k == 0 {
                Series::new(label.clone(), pts).color(palette)
            } else {
                Series::new("", pts).rgb((tint(r), tint(g), tint(b)))
            };
            c.series.push(series.style(LineStyle::Bars));
        }
    }
    let positive = c
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .filter(|v| *v > 0.0);
    let (lo, hi) = positive.fold((f64::INFINITY, 0.0_f64), |(a, b), v| (a.min(v), b.max(v)));
    // Whole decades: from the one under the smallest value to one decade
    // above the largest (room for the legend over the small bars).
    c.y_range = Some(if hi > 0.0 {
        (
            10f64.powf(lo.log10().floor()),
            10f64.powf(hi.log10().ceil() + 1.0),
        )
    } else {
        (1e-3, 1.0)
    });
    c
}

/// Compares runs of one scenario with different designs (e.g. the front
/// design of a design-coupled axle): writes compare.csv, compare_delta.csv
/// (the changes from the first design) and compare.png in `out_dir`;
/// returns their paths.
pub fn write_design_comparison(
    out_dir: &Path,
    runs: &[(String, &ScenarioOutcome)],
) -> Result<Vec<PathBuf>, ReportError> {
    write_outputs(
        out_dir,
        &[
            Output::table("compare.csv", design_comparison_table(runs)),
            Output::table("compare_delta.csv", design_delta_table(runs)),
            Output::figure(
                "compare.png",
                Figure::Panels(design_comparison_figure(runs)),
            ),
        ],
    )
}

/// The designs' ride side by side, as printed: per design and speed, the
/// plain and Wk-weighted rms body acceleration, front travel and front
/// tyre load, and the comfort wording; for runs through the kinematics a
/// second block with the front toe (rms, mean and max |.| about static)
/// and camber change, the mean front travel, the bump-stop contact and the
/// tyre lift-off.
pub fn design_comparison_text(runs: &[(String, &ScenarioOutcome)]) -> String {
    if full_car::is_full_car(runs) {
        return full_car::comparison_text(runs);
    }
    let mut t = format!(
        "{:<22} {:>6} {:>10} {:>9} {:>9} {:>9}  {}\n",
        "design", "km/h", "body acc", "Wk acc", "travel f", "tyre f", "comfort"
    );
    t.push_str(&format!(
        "{:<22} {:>6} {:>10} {:>9} {:>9} {:>9}  {}\n",
        "",
        "",
        "m/s^2 rms",
        "m/s^2",
        "mm rms",
        "rms/stat",
        crate::report::ride::text::COMFORT_AXIS_SHORT
    ));
    for (name, o) in runs {
        for r in &o.speeds {
            t.push_str(&format!(
                "{:<22} {:>6} {:>10} {:>9} {:>9} {:>9}  {}\n",
                name,
                r.speed_kmh,
                fmt_scaled(body_accel_rms(r), 1.0, 3),
                fmt_scaled(r.wk_rms_m_s2, 1.0, 3),
                fmt_scaled(travel_rms(r, Axle::Front), 1e3, 2),
                fmt_scaled(tyre_load_ratio(r, Axle::Front), 1.0, 3),
                r.comfort
            ));
        }
    }
    if is_nonlinear(runs) {
        t.push_str(&alignment_comparison_text(runs));
    }
    t
}

/// An alignment change in degrees for the comparison table: three
/// decimals, or three significant figures below 0.1 deg (the GA designs'
/// 0.0002 deg rms toe printed as 0.000), at most 7 decimals.
fn alignment_deg(x: Option<f64>) -> String {
    match x {
        Some(d) if d != 0.0 && d.abs() < 0.1 => {
            let decimals = (2 - d.abs().log10().floor() as i32).clamp(3, 7) as usize;
            crate::report::text::fixed(d, decimals)
        }
        _ => fmt_scaled(x, 1.0, 3),
    }
}

/// The second block of [`design_comparison_text`].
fn alignment_comparison_text(runs: &[(String, &ScenarioOutcome)]) -> String {
    use crate::report::ride::text::percent;
    let line = |c: [&str; 10]| {
        format!(
            "{:<22} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}\n",
            c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9]
        )
    };
    let mut t = String::from(
        "front corner through the kinematics (change about the static position; the rms holds the mean):\n",
    );
    t.push_str(&line([
        "design", "km/h", "toe", "toe", "toe", "camber", "camber", "travel", "bump", "lift-off",
    ]));
    t.push_str(&line([
        "", "", "deg rms", "deg mean", "deg max", "deg rms", "deg max", "mm mean", "% time",
        "% time",
    ]));
    for (name, o) in runs {
        for r in &o.speeds {
            let v = NONLINEAR_VALUES.map(|f| f(r));
            let deg = alignment_deg;
            let pct = |x: Option<f64>| x.map(percent).unwrap_or_else(|| "-".into());
            let cols = [
                name.clone(),
                r.speed_kmh.to_string(),
                deg(v[0]),
                deg(v[7]),
                deg(v[1]),
                deg(v[2]),
                deg(v[3]),
                fmt_scaled(v[6], 1e3, 2),
                pct(v[4]),
                pct(v[5]),
            ];
            t.push_str(&line(cols.each_ref().map(|c| c.as_str())));
        }
    }
    t
}

#[cfg(test)]
mod tests {
    use super::alignment_deg;

    /// Issue 16 item 18: the GA designs' front toe change in ride, about
    /// 0.0002 deg rms (README), printed as 0.000 in ride-designs' table.
    #[test]
    fn small_alignment_changes_keep_three_significant_figures() {
        assert_eq!(alignment_deg(Some(0.000223)), "0.000223");
        assert_eq!(alignment_deg(Some(0.0512)), "0.0512");
        assert_eq!(alignment_deg(Some(0.2209)), "0.221");
        assert_eq!(alignment_deg(Some(0.0)), "0.000");
        assert_eq!(alignment_deg(None), "-");
    }
}
