//! `ridesim study`'s own report: the ride of several designs of one
//! scenario side by side (compare.csv, compare.png and a printed table).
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

/// compare.png: Wk-weighted body acceleration, front travel and front
/// dynamic tyre load against speed, one curve per design.
pub fn design_comparison_figure(runs: &[(String, &ScenarioOutcome)]) -> Panels {
    let panel = |title: &str, y_label: &str, value: &dyn Fn(&SpeedResult) -> Option<f64>| {
        let mut c = LineChart::new(title, "speed (km/h)", y_label);
        c.legend = LegendPosition::UpperLeft;
        for (i, (label, o)) in runs.iter().enumerate() {
            let pts = o
                .speeds
                .iter()
                .filter_map(|r| value(r).map(|v| (r.speed_kmh, v)))
                .collect();
            c.series.push(
                Series::new(label.clone(), pts)
                    .style(LineStyle::LineMarkers)
                    .color(i),
            );
        }
        c
    };
    Panels {
        charts: vec![
            panel(
                "ISO 2631-1 Wk-weighted body acceleration",
                "acceleration (m/s², Wk rms)",
                &|r| r.wk_rms_m_s2,
            ),
            panel("Front suspension travel", "travel (mm rms)", &|r| {
                travel_rms(r, Axle::Front).map(|v| v * 1e3)
            }),
            panel(
                "Front dynamic tyre load",
                "rms dynamic tyre load / static load (-)",
                &|r| tyre_load_ratio(r, Axle::Front),
            ),
        ],
        columns: 3,
        size_px: SPEED_REPORT_SIZE,
    }
}

/// Compares runs of one scenario with different designs (e.g. the front
/// design of a design-coupled axle): writes compare.csv and compare.png in
/// `out_dir`; returns their paths.
pub fn write_design_comparison(
    out_dir: &Path,
    runs: &[(String, &ScenarioOutcome)],
) -> Result<Vec<PathBuf>, ReportError> {
    write_outputs(
        out_dir,
        &[
            Output::table("compare.csv", design_comparison_table(runs)),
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
