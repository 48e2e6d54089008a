//! The suspension summary (CONVENTIONS §11) as data: summary.csv
//! (metric, value, unit, definition), roll.csv and roll.png (camber and
//! toe against roll), the steering columns steer.csv gains, the
//! anti-percentages bump.csv gains, and the printed summary.

use crate::kinematics::steering::{SteerGeometry, STEER_GEOMETRY_COLUMNS};
use crate::kinematics::summary::AntiSweep;
use crate::kinematics::{
    KinematicsError, Linkage, RollSweep, Summary, SweepRange, VehicleInputs, ROLL_CSV_COLUMNS,
};
use crate::report::chart::{LineChart, LineStyle, Panels, Series};
use crate::report::table::{csv_number, NumberTable, Table};
use crate::report::text::outln;

/// Pixel size of roll.png (camber and toe against roll).
pub const ROLL_FIGURE_PX: (u32, u32) = (1800, 650);

/// A design's summary and the tables beside it, as `ridesim kinematics`
/// writes them.
#[derive(Debug, Clone)]
pub struct DesignSummary {
    pub summary: Summary,
    pub roll_range: SweepRange,
    pub roll: RollSweep,
    /// The steering columns per steer.csv row; `None` for a rear axle.
    pub steer: Option<Vec<SteerGeometry>>,
    /// The anti-percentages per bump.csv row.
    pub anti: AntiSweep,
}

/// The summary of a solved linkage with its roll sweep over `roll`, the
/// steering columns over `steer` (front axle) and the anti-percentages
/// over `bump`.
pub fn design_summary(
    linkage: &Linkage,
    inputs: &VehicleInputs,
    bump: &SweepRange,
    steer: Option<&SweepRange>,
    roll: &SweepRange,
) -> Result<DesignSummary, KinematicsError> {
    let summary = linkage.summary(inputs)?;
    let roll_sweep = linkage.roll_sweep(roll)?;
    let (steer, anti) = sweep_columns(linkage, inputs, bump, steer)?;
    Ok(DesignSummary {
        summary,
        roll_range: *roll,
        roll: roll_sweep,
        steer,
        anti,
    })
}

/// The columns the vehicle inputs add to the sweeps: the steering
/// geometry per steer.csv row over `steer` (if given: a front axle's) and
/// the anti-percentages per bump.csv row over `bump`.
pub fn sweep_columns(
    linkage: &Linkage,
    inputs: &VehicleInputs,
    bump: &SweepRange,
    steer: Option<&SweepRange>,
) -> Result<(Option<Vec<SteerGeometry>>, AntiSweep), KinematicsError> {
    let geometry = match steer {
        Some(range) => {
            Some(linkage.steer_geometry(range, inputs.wheelbase_mm, inputs.rack_mm_per_rev)?)
        }
        None => None,
    };
    Ok((geometry, linkage.anti_sweep(bump, inputs)?))
}

/// summary.csv: metric, value, unit, definition.
pub fn summary_table(summary: &Summary) -> Table {
    let mut t = Table::new(&["metric", "value", "unit", "definition"]);
    t.rows = summary
        .metrics
        .iter()
        .map(|m| {
            vec![
                m.name.to_string(),
                csv_number(Some(m.value)),
                m.unit.to_string(),
                m.definition.to_string(),
            ]
        })
        .collect();
    t
}

/// roll.csv: one row per roll angle.
pub fn roll_numbers(roll: &RollSweep) -> NumberTable {
    NumberTable::from_rows(
        &ROLL_CSV_COLUMNS,
        roll.points.iter().map(|p| p.csv_values()),
    )
}

/// steer.csv's `table` with the steering columns appended, row by row.
pub fn with_steer_geometry(table: &mut NumberTable, geometry: &[SteerGeometry]) {
    let rows: Vec<_> = geometry.iter().map(|g| g.csv_values()).collect();
    for (i, name) in STEER_GEOMETRY_COLUMNS.iter().enumerate() {
        table.push_column(name, rows.iter().map(|r| r[i]).collect());
    }
}

/// bump.csv's `table` with the anti-percentage columns appended.
pub fn with_anti(table: &mut NumberTable, anti: &AntiSweep) {
    for (i, name) in anti.columns.iter().enumerate() {
        table.push_column(name, anti.rows.iter().map(|r| Some(r[i])).collect());
    }
}

/// roll.png's series: (legend, roll.csv column, colour, dashed), the
/// camber panel's then the toe panel's.
const ROLL_CAMBER_SERIES: [(&str, &str, usize, bool); 4] = [
    ("right to ground", "camber_ground_right_deg", 0, false),
    ("left to ground", "camber_ground_left_deg", 1, true),
    ("right to body", "camber_body_right_deg", 2, false),
    ("left to body", "camber_body_left_deg", 3, true),
];
const ROLL_TOE_SERIES: [(&str, &str, usize, bool); 3] = [
    ("right", "toe_right_deg", 0, false),
    ("left", "toe_left_deg", 1, true),
    ("mean steer (+ left)", "steer_mean_deg", 2, false),
];

/// roll.png's two charts: camber (to ground and to body) and toe of both
/// wheels against roll, each series the (roll, value) points `points`
/// gives for its roll.csv column; `title_prefix` begins each title. The
/// legends are left where the caller puts them.
pub fn roll_charts(title_prefix: &str, points: impl Fn(&str) -> Vec<(f64, f64)>) -> [LineChart; 2] {
    let x_label = "roll (deg, + right side down)";
    let chart = |what: &str, y_label: &str, series: &[(&str, &str, usize, bool)]| {
        let mut c = LineChart::new(format!("{title_prefix}{what} vs roll"), x_label, y_label);
        c.series = series
            .iter()
            .map(|&(label, column, color, dashed)| {
                let s = Series::new(label, points(column)).color(color);
                if dashed {
                    s.style(LineStyle::Dashed)
                } else {
                    s
                }
            })
            .collect();
        c
    };
    [
        chart("camber", "camber (deg, + top out)", &ROLL_CAMBER_SERIES),
        chart("toe", "toe (deg, + toe-in)", &ROLL_TOE_SERIES),
    ]
}

/// roll.png: [`roll_charts`] of the sweep, each legend where the curves
/// leave room.
pub fn roll_figure(name: &str, roll: &RollSweep) -> Panels {
    let points = |column: &str| -> Vec<(f64, f64)> {
        let Some(i) = ROLL_CSV_COLUMNS.iter().position(|c| *c == column) else {
            return Vec::new();
        };
        roll.points
            .iter()
            .filter_map(|p| p.csv_values()[i].map(|v| (p.roll_deg, v)))
            .collect()
    };
    let mut charts = roll_charts(&format!("{name}: "), points);
    for c in &mut charts {
        crate::report::kinematics::place_legend(c);
    }
    Panels {
        charts: charts.into(),
        columns: 2,
        size_px: ROLL_FIGURE_PX,
    }
}

/// The printed summary: one line per metric, then one per metric left out.
pub fn summary_text(summary: &Summary) -> String {
    let mut t = String::new();
    outln!(t, "suspension summary (CONVENTIONS §11):");
    for m in &summary.metrics {
        outln!(
            t,
            "  {:<38} {:>14} {}",
            m.name,
            format_value(m.value),
            m.unit
        );
    }
    for m in &summary.missing {
        outln!(t, "  {m}");
    }
    t
}

/// Six significant digits, as the summary prints them.
pub fn format_value(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let digits = (5 - v.abs().log10().floor() as i32).clamp(0, 12) as usize;
    format!("{v:.digits$}")
}

/// The metric names of several summaries, in summary.csv order: every
/// name some design has.
fn union_names(summaries: &[&Summary]) -> Vec<(&'static str, &'static str)> {
    let mut names: Vec<(&'static str, &'static str)> = Vec::new();
    for s in summaries {
        for m in &s.metrics {
            if !names.iter().any(|(n, _)| *n == m.name) {
                names.push((m.name, m.unit));
            }
        }
    }
    names
}

/// compare's summary.csv: metric, unit, each design's value, then each
/// further design's delta to the first (`delta_<label>`); empty where a
/// design lacks the metric.
pub fn summary_comparison_table(labels: &[String], summaries: &[&Summary]) -> Table {
    let mut header = vec!["metric".to_string(), "unit".to_string()];
    header.extend(labels.iter().cloned());
    header.extend(labels.iter().skip(1).map(|l| format!("delta_{l}")));
    let mut t = Table::new(&header);
    for (name, unit) in union_names(summaries) {
        let values: Vec<Option<f64>> = summaries.iter().map(|s| s.value(name)).collect();
        let mut row = vec![name.to_string(), unit.to_string()];
        row.extend(values.iter().map(|v| csv_number(*v)));
        row.extend(values.iter().skip(1).map(|v| {
            csv_number(match (values[0], v) {
                (Some(a), Some(b)) => Some(b - a),
                _ => None,
            })
        }));
        t.rows.push(row);
    }
    t
}

/// compare's printed summary side by side, with each further design's
/// delta to the first.
pub fn summary_comparison_text(labels: &[String], summaries: &[&Summary]) -> String {
    let mut t = String::new();
    let width = labels
        .iter()
        .map(|l| l.len() + 6)
        .max()
        .unwrap_or(0)
        .max(14);
    outln!(
        t,
        "suspension summary (CONVENTIONS §11), deltas to {}:",
        labels.first().map(String::as_str).unwrap_or("")
    );
    t.push_str(&format!("{:<38}", "metric"));
    for label in labels {
        t.push_str(&format!(" {label:>width$}"));
    }
    for label in labels.iter().skip(1) {
        let d = format!("delta {label}");
        t.push_str(&format!(" {d:>width$}"));
    }
    outln!(t);
    let cell = |v: Option<f64>| v.map(format_value).unwrap_or_else(|| "-".to_string());
    for (name, _) in union_names(summaries) {
        let values: Vec<Option<f64>> = summaries.iter().map(|s| s.value(name)).collect();
        t.push_str(&format!("{name:<38}"));
        for v in &values {
            t.push_str(&format!(" {:>width$}", cell(*v)));
        }
        for v in values.iter().skip(1) {
            let d = match (values[0], v) {
                (Some(a), Some(b)) => Some(b - a),
                _ => None,
            };
            t.push_str(&format!(" {:>width$}", cell(d)));
        }
        outln!(t);
    }
    t
}
