//! `ridesim study`'s own report: the ride of several designs of one
//! scenario side by side (compare.csv, the changes from the first design
//! in compare_delta.csv and compare.png, and a printed table).
//! The study's other steps report as their commands do.

use crate::kinematics::Axle;
use std::path::{Path, PathBuf};

use crate::report::chart::{Figure, LegendPosition, LineChart, LineStyle, Panels, Series};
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

/// compare.csv: one row per design and speed.
pub fn design_comparison_table(runs: &[(String, &ScenarioOutcome)]) -> Table {
    let num = |v: Option<f64>| v.map(csv_field).unwrap_or_default();
    let mut t = Table::new(&DESIGN_COMPARISON_HEADER);
    t.rows = runs
        .iter()
        .flat_map(|(label, o)| {
            o.speeds.iter().map(move |r| {
                vec![
                    label.clone(),
                    csv_field(r.speed_kmh),
                    num(body_accel_rms(r)),
                    num(r.wk_rms_m_s2),
                    num(travel_rms(r, Axle::Front)),
                    num(tyre_load_ratio(r, Axle::Front)),
                    r.comfort.to_string(),
                ]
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

/// Column names of compare_delta.csv.
pub fn design_delta_header() -> Vec<&'static str> {
    let mut h = vec!["design", "reference_design", "speed_kmh"];
    h.extend(MEASURES.iter().map(|m| m.0));
    h
}

/// compare_delta.csv: per design (the first, the reference, included at
/// 0 %) and speed, the change of each measure from the reference's at the
/// same speed, in %.
pub fn design_delta_table(runs: &[(String, &ScenarioOutcome)]) -> Table {
    let mut t = Table::new(&design_delta_header());
    let Some((ref_name, reference)) = runs.first() else {
        return t;
    };
    for (label, o) in runs {
        for r in &o.speeds {
            let mut row = vec![label.clone(), ref_name.clone(), csv_field(r.speed_kmh)];
            row.extend(MEASURES.iter().map(|m| {
                change_pct(reference, r, m.4)
                    .map(csv_field)
                    .unwrap_or_default()
            }));
            t.rows.push(row);
        }
    }
    t
}

/// compare.png: per measure (Wk-weighted body acceleration, front travel,
/// front dynamic tyre load) the change of each design from the first (the
/// reference) at each speed, as bars in %; the reference's own values are
/// stated in the legend, on its zero line.
pub fn design_comparison_figure(runs: &[(String, &ScenarioOutcome)]) -> Panels {
    let speeds: Vec<f64> = runs
        .first()
        .map(|(_, o)| o.speeds.iter().map(|r| r.speed_kmh).collect())
        .unwrap_or_default();
    let (v0, v1) = speeds
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(*v), b.max(*v))
        });
    let spacing = speeds
        .windows(2)
        .map(|w| (w[1] - w[0]).abs())
        .fold(f64::INFINITY, f64::min);
    let spacing = if spacing.is_finite() && spacing > 0.0 {
        spacing
    } else {
        20.0
    };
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
        if v0.is_finite() {
            c.x_range = Some((v0 - spacing * 0.6, v1 + spacing * 0.6));
        }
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
                    vec![(v0 - spacing * 0.6, 0.0), (v1 + spacing * 0.6, 0.0)],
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
    Panels {
        charts: MEASURES[1..].iter().map(panel).collect(),
        columns: 3,
        size_px: SPEED_REPORT_SIZE,
    }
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
/// tyre load, and the comfort wording.
pub fn design_comparison_text(runs: &[(String, &ScenarioOutcome)]) -> String {
    let mut t = format!(
        "{:<22} {:>6} {:>10} {:>9} {:>9} {:>9}  {}\n",
        "design", "km/h", "body acc", "Wk acc", "travel f", "tyre f", "comfort"
    );
    t.push_str(&format!(
        "{:<22} {:>6} {:>10} {:>9} {:>9} {:>9}\n",
        "", "", "m/s^2 rms", "m/s^2", "mm rms", "rms/stat"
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
    t
}
