//! The alignment change in ride of several designs against speed (issue
//! 10, the study's optimize-ride folder): alignment_in_ride.csv and
//! alignment_in_ride.png, the rms toe and camber change over the front
//! travel's Gaussian spread at each speed (the ride objectives of
//! [`crate::optimize::ride`], the analytic linear half car with the delay),
//! and the travel spread itself.

use crate::optimize::ride::RideValues;
use crate::report::chart::{Figure, LegendPosition, LineChart, LineStyle, Panels, Series};
use crate::report::output::Output;
use crate::report::table::{csv_field, Table};

/// Columns of alignment_in_ride.csv.
pub const ALIGNMENT_IN_RIDE_HEADER: [&str; 6] = [
    "design",
    "speed_kmh",
    "travel_rms_front_mm",
    "toe_ride_rms_deg",
    "camber_ride_rms_deg",
    "wk_rms_body_accel_m_s2",
];

/// alignment_in_ride.csv: one row per design and speed.
pub fn alignment_in_ride_table(designs: &[(String, RideValues)]) -> Table {
    let mut t = Table::new(&ALIGNMENT_IN_RIDE_HEADER);
    for (label, v) in designs {
        for s in &v.speeds {
            let mut row = vec![label.clone()];
            row.extend(
                [
                    s.speed_kmh,
                    s.travel_rms_front_m * 1e3,
                    s.toe_ride_rms_deg,
                    s.camber_ride_rms_deg,
                    s.wk_rms_body_accel_m_s2,
                ]
                .map(csv_field),
            );
            t.rows.push(row);
        }
    }
    t
}

/// alignment_in_ride.png: toe, camber and the front travel against speed,
/// one line per design.
pub fn alignment_in_ride_figure(designs: &[(String, RideValues)]) -> Panels {
    let panel = |title: &str, y: &str, value: fn(&crate::optimize::ride::RideAtSpeed) -> f64| {
        let mut c = LineChart::new(title, "speed (km/h)", y);
        c.legend = LegendPosition::UpperLeft;
        for (label, v) in designs {
            let mut s = Series::new(
                label.clone(),
                v.speeds.iter().map(|s| (s.speed_kmh, value(s))).collect(),
            );
            s.style = LineStyle::LineMarkers;
            c.series.push(s);
        }
        c.y_from_zero(1.35);
        c
    };
    Panels {
        charts: vec![
            panel(
                "toe change in ride (rms over the front travel)",
                "toe change rms (deg)",
                |s| s.toe_ride_rms_deg,
            ),
            panel(
                "camber change in ride (rms over the front travel)",
                "camber change rms (deg)",
                |s| s.camber_ride_rms_deg,
            ),
            panel(
                "front suspension travel (rms, linear half car with the delay)",
                "travel rms (mm)",
                |s| s.travel_rms_front_m * 1e3,
            ),
        ],
        columns: 3,
        size_px: (2100, 650),
    }
}

/// Both files, named for a folder.
pub fn alignment_in_ride_outputs(designs: &[(String, RideValues)]) -> Vec<Output> {
    vec![
        Output::table("alignment_in_ride.csv", alignment_in_ride_table(designs)),
        Output::figure(
            "alignment_in_ride.png",
            Figure::Panels(alignment_in_ride_figure(designs)),
        ),
    ]
}
