//! A run's FRF of every speed on one chart (issue 16, items 3 and 16): one
//! line per speed, drawn from each speed's own `frf.csv`, coloured along
//! the ramp of the run's own overlay PNGs (slow dark blue to fast
//! yellow), log axes as each speed's chart has them. Each speed's chart
//! (its estimate against the analytic gain) stays below, folded past a few
//! speeds.

use std::fmt::Write as _;

use crate::report::chart::{LegendPosition, LineChart, PlotError, Series};
use crate::report::ride::overlay::speed_colour;

use super::super::ride::speed_heading;
use super::super::{figure, SpeedFiles};

/// The Welch H1 gains of a run's frf.csv that are overlaid, in page
/// order: (column, what the chart shows, its input, y label). A half car's body
/// acceleration; a full car's body and seat (CONVENTIONS' seat point)
/// under the in-phase input q_avg, the input its per-speed charts show.
pub const OVERLAID_GAINS: [(&str, &str, &str, &str); 3] = [
    (
        "body_accel_gain_1_s2",
        "Body-acceleration FRF",
        "",
        "|H| body accel / front road (1/s²)",
    ),
    (
        "body_accel_in_phase_gain_1_s2",
        "Body-acceleration FRF",
        ", in-phase input",
        "|H| body accel / road q_avg (1/s²)",
    ),
    (
        "seat_accel_z_in_phase_gain_1_s2",
        "Seat vertical-acceleration FRF",
        ", in-phase input",
        "|H| seat accel z / road q_avg (1/s²)",
    ),
];

/// Up to this many speeds the overlay's lines are 2 px wide (as each
/// speed's chart draws its estimate); past it 1 px, so that the lines of
/// neighbouring speeds stay apart.
const WIDE_LINES_UP_TO: usize = 4;

/// The overlays of `speeds` (in speed order): for each gain of
/// [`OVERLAID_GAINS`] that two or more speeds' frf.csv hold, one chart
/// with a line per speed (its legend entry the speed in km/h; points
/// with a non-positive frequency or gain, which a log axis cannot show,
/// left out).
pub fn frf_overlays(speeds: &[SpeedFiles]) -> Vec<LineChart> {
    let mut charts = Vec::new();
    for (col, what, input, y_label) in OVERLAID_GAINS {
        let lines: Vec<(String, Vec<(f64, f64)>)> = speeds
            .iter()
            .filter_map(|sp| {
                let t = sp.frf.as_ref()?;
                t.col(col)?;
                let points = t
                    .xy("frequency_hz", col, 1.0)
                    .into_iter()
                    .filter(|&(f, g)| f > 0.0 && g > 0.0)
                    .collect();
                Some((speed_heading(&sp.name), points))
            })
            .collect();
        if lines.len() < 2 {
            continue;
        }
        let mut c = LineChart::new(
            format!("{what} of every speed{input} (Welch H1 estimates)"),
            "frequency (Hz)",
            y_label,
        );
        c.log_x = true;
        c.log_y = true;
        c.legend = LegendPosition::LowerRight;
        let n = lines.len();
        let width = if n <= WIDE_LINES_UP_TO { 2 } else { 1 };
        for (k, (label, points)) in lines.into_iter().enumerate() {
            c.series.push(
                Series::new(label, points)
                    .rgb(speed_colour(k, n))
                    .width(width),
            );
        }
        charts.push(c);
    }
    charts
}

/// The overlays of [`frf_overlays`] as the page's figures, under a heading
/// naming the files they come from (`folder`: the run's folder as shown);
/// "" when no gain has two speeds.
pub fn overlay_block(speeds: &[SpeedFiles], folder: &str) -> Result<String, PlotError> {
    let charts = frf_overlays(speeds);
    if charts.is_empty() {
        return Ok(String::new());
    }
    let mut s = String::from("<h3>FRF of every speed</h3>\n");
    let _ = writeln!(
        s,
        "<p>Each line is one speed's Welch H1 estimate, read from its <code>{}/&lt;speed&gt;/frf.csv</code>; each speed's estimate against the analytic gain is its own chart below.</p>",
        super::super::escape(folder)
    );
    for c in &charts {
        s.push_str(&figure(c)?);
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::html::Table;

    /// A frf.csv of `cols` with rows at 0, 1 and 2 Hz; the gain at f is
    /// `scale` (f + 1).
    fn frf(cols: &[&str], scale: f64) -> Table {
        let mut headers = vec!["frequency_hz".to_string()];
        headers.extend(cols.iter().map(|c| c.to_string()));
        let rows = [0.0, 1.0, 2.0]
            .iter()
            .map(|f: &f64| {
                let mut r = vec![f.to_string()];
                r.extend(cols.iter().map(|_| (scale * (f + 1.0)).to_string()));
                r
            })
            .collect();
        Table { headers, rows }
    }

    fn speed(name: &str, t: Table) -> SpeedFiles {
        SpeedFiles {
            name: name.into(),
            time_history: None,
            frf: Some(t),
        }
    }

    #[test]
    fn a_half_car_sweep_has_one_body_overlay_a_line_per_speed() {
        let speeds = [
            speed("30kmh", frf(&["body_accel_gain_1_s2"], 1.0)),
            speed("90kmh", frf(&["body_accel_gain_1_s2"], 3.0)),
        ];
        let charts = frf_overlays(&speeds);
        assert_eq!(charts.len(), 1);
        let c = &charts[0];
        assert!(c.log_x && c.log_y);
        let labels: Vec<&str> = c.series.iter().map(|s| s.label.as_str()).collect();
        assert_eq!(labels, ["30 km/h", "90 km/h"]);
        // The 0 Hz row is off a log axis: 1 and 2 Hz remain, the gain
        // scale (f + 1) as written.
        assert_eq!(c.series[1].points, vec![(1.0, 6.0), (2.0, 9.0)]);
        // The ramp's two ends: dark blue for the slowest speed.
        assert_eq!(c.series[0].rgb, Some(speed_colour(0, 2)));
        assert_eq!(c.series[0].rgb, Some((68, 1, 84)));
    }

    #[test]
    fn a_full_car_sweep_overlays_body_and_seat_under_the_in_phase_input() {
        let cols = [
            "body_accel_in_phase_gain_1_s2",
            "seat_accel_z_in_phase_gain_1_s2",
        ];
        let speeds = [
            speed("40kmh", frf(&cols, 1.0)),
            speed("80kmh", frf(&cols, 2.0)),
            speed("120kmh", frf(&cols, 4.0)),
        ];
        let charts = frf_overlays(&speeds);
        let titles: Vec<&str> = charts.iter().map(|c| c.title.as_str()).collect();
        assert_eq!(
            titles,
            [
                "Body-acceleration FRF of every speed, in-phase input (Welch H1 estimates)",
                "Seat vertical-acceleration FRF of every speed, in-phase input (Welch H1 estimates)"
            ]
        );
        assert!(charts.iter().all(|c| c.series.len() == 3));
    }

    #[test]
    fn one_speed_has_no_overlay() {
        let speeds = [speed("50kmh", frf(&["body_accel_gain_1_s2"], 1.0))];
        assert!(frf_overlays(&speeds).is_empty());
        assert_eq!(overlay_block(&speeds, ".").unwrap(), "");
    }
}
