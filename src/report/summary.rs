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
    Ok(DesignSummary {
        summary: linkage.summary(inputs)?,
        roll_range: *roll,
        roll: linkage.roll_sweep(roll)?,
        steer: match steer {
            Some(range) => {
                Some(linkage.steer_geometry(range, inputs.wheelbase_mm, inputs.rack_mm_per_rev)?)
            }
            None => None,
        },
        anti: linkage.anti_sweep(bump, inputs)?,
    })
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

/// roll.png: camber (to ground and to body) and toe of both wheels
/// against roll.
pub fn roll_figure(name: &str, roll: &RollSweep) -> Panels {
    let x_label = "roll (deg, + right side down)";
    let mut camber = LineChart::new(
        format!("{name}: camber vs roll"),
        x_label,
        "camber (deg, + top out)",
    );
    let mut toe = LineChart::new(
        format!("{name}: toe vs roll"),
        x_label,
        "toe (deg, + toe-in)",
    );
    let pts = |f: &dyn Fn(&crate::kinematics::RollPoint) -> f64| -> Vec<(f64, f64)> {
        roll.points.iter().map(|p| (p.roll_deg, f(p))).collect()
    };
    camber
        .series
        .push(Series::new("right to ground", pts(&|p| p.right.camber_ground_deg)).color(0));
    camber.series.push(
        Series::new("left to ground", pts(&|p| p.left.camber_ground_deg))
            .color(1)
            .style(LineStyle::Dashed),
    );
    camber
        .series
        .push(Series::new("right to body", pts(&|p| p.right.camber_body_deg)).color(2));
    camber.series.push(
        Series::new("left to body", pts(&|p| p.left.camber_body_deg))
            .color(3)
            .style(LineStyle::Dashed),
    );
    toe.series
        .push(Series::new("right", pts(&|p| p.right.toe_deg)).color(0));
    toe.series.push(
        Series::new("left", pts(&|p| p.left.toe_deg))
            .color(1)
            .style(LineStyle::Dashed),
    );
    toe.series
        .push(Series::new("mean steer (+ left)", pts(&|p| p.steer_mean_deg)).color(2));
    crate::report::kinematics::place_legend(&mut camber);
    crate::report::kinematics::place_legend(&mut toe);
    Panels {
        charts: vec![camber, toe],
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
