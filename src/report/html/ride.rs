//! The ride sections of the page: 40 and 80 km/h, comfort against speed,
//! the designs in ride, the road, and the paper's headline beside ours.

use std::fmt::Write as _;

use super::super::chart::{LegendPosition, LineChart, LineStyle, PlotError, Series};
use super::{csv_table, escape, figure, fmt_num, min_max, missing, ReportInput, SpeedFiles, Table};
use crate::simulate::run::PLOT_WINDOW_S;

/// At most this many points per series in an SVG time history.
pub const MAX_POINTS: usize = 2000;

/// `points` reduced to at most [`MAX_POINTS`]: the minimum and the maximum
/// of each of `MAX_POINTS / 2` consecutive buckets, in time order, so that
/// the peaks stay.
pub fn decimate(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    if points.len() <= MAX_POINTS {
        return points.to_vec();
    }
    let buckets = MAX_POINTS / 2;
    let size = points.len().div_ceil(buckets);
    let mut out = Vec::with_capacity(MAX_POINTS);
    for chunk in points.chunks(size) {
        let lo = chunk.iter().min_by(|a, b| a.1.total_cmp(&b.1));
        let hi = chunk.iter().max_by(|a, b| a.1.total_cmp(&b.1));
        if let (Some(&lo), Some(&hi)) = (lo, hi) {
            if lo.0 <= hi.0 {
                out.extend([lo, hi]);
            } else {
                out.extend([hi, lo]);
            }
        }
    }
    out
}

/// A speed folder's name as a heading: `40kmh` reads "40 km/h" (other
/// names as they are).
pub fn speed_heading(folder: &str) -> String {
    match folder.strip_suffix("kmh") {
        Some(v) if v.parse::<f64>().is_ok() => format!("{v} km/h"),
        _ => folder.to_string(),
    }
}

/// The first [`PLOT_WINDOW_S`] of a time history, as the run's PNG shows
/// it, and the history's length.
pub fn time_window(points: &[(f64, f64)]) -> (Vec<(f64, f64)>, f64) {
    let start = points.first().map(|p| p.0).unwrap_or(0.0);
    let end = points.last().map(|p| p.0).unwrap_or(0.0);
    let window = points
        .iter()
        .copied()
        .take_while(|p| p.0 <= start + PLOT_WINDOW_S + 1e-9)
        .collect();
    (window, end - start)
}

/// A duration in s as a title gives it: to the ms, no trailing zeros.
fn seconds(t: f64) -> String {
    format!("{}", (t * 1000.0).round() / 1000.0)
}

/// The summary columns shown for the ride runs.
const SUMMARY: [&str; 12] = [
    "speed_kmh",
    "tau_s",
    "rms_body_accel_m_s2",
    "wk_rms_body_accel_m_s2",
    "vdv_body_accel_m_s1_75",
    "rms_pitch_accel_rad_s2",
    "rms_travel_front_m",
    "rms_travel_rear_m",
    "rms_tyre_load_over_static_front",
    "rms_tyre_load_over_static_rear",
    "tyre_lift_off_fraction_front",
    "comfort",
];

pub(super) fn ride_section(input: &ReportInput) -> Result<String, PlotError> {
    let mut s = String::from(
        "<section id=\"ride\"><h2>5. Ride at 40 and 80 km/h (half car, ISO 8608 class C)</h2>\n",
    );
    match &input.paper_summary {
        Some(t) => s.push_str(&csv_table("ride-summary", "paper/summary.csv", t, &SUMMARY)),
        None => s.push_str(&missing("paper/summary.csv")),
    }
    if input.paper_speeds.is_empty() {
        s.push_str(&missing("paper/<speed>/time_history.csv and frf.csv"));
    }
    s.push_str(&speeds_block(&input.paper_speeds, "paper")?);
    s.push_str("</section>\n");
    Ok(s)
}

/// Each speed of a run (its folder `folder`): the body acceleration over
/// the run's plot window and the body-acceleration FRF, estimate against
/// analytic (a full car's in-phase input where the run has no other).
pub fn speeds_block(speeds: &[SpeedFiles], folder: &str) -> Result<String, PlotError> {
    let mut s = String::new();
    for sp in speeds {
        let speed = speed_heading(&sp.name);
        let _ = write!(s, "<h3>{}</h3>\n<div class=\"grid\">", escape(&speed));
        match &sp.time_history {
            Some(t) => {
                let (window, length) = time_window(&t.xy("t_s", "body_accel_m_s2", 1.0));
                let pts = decimate(&window);
                let mut c = LineChart::new(
                    format!(
                        "Body acceleration, {speed}, first {} s of {} s",
                        seconds(PLOT_WINDOW_S.min(length)),
                        seconds(length)
                    ),
                    "time (s)",
                    "body acceleration (m/s²)",
                );
                c.series.push(Series::new("body (CG)", pts).width(1));
                s.push_str(&figure(&c)?);
            }
            None => s.push_str(&missing(&format!("{folder}/{}/time_history.csv", sp.name))),
        }
        match &sp.frf {
            Some(t) => {
                // A full car's FRF is per input (in phase, anti-phase).
                let (gain, analytic, input) = if t.col("body_accel_gain_1_s2").is_some() {
                    ("body_accel_gain_1_s2", "body_accel_gain_analytic_1_s2", "")
                } else {
                    (
                        "body_accel_in_phase_gain_1_s2",
                        "body_accel_in_phase_gain_analytic_1_s2",
                        ", in-phase input",
                    )
                };
                let mut c = LineChart::new(
                    format!("Body-acceleration FRF, {speed}{input}"),
                    "frequency (Hz)",
                    "|H| body accel / front road (1/s²)",
                );
                c.log_x = true;
                c.log_y = true;
                c.legend = LegendPosition::LowerRight;
                c.series.push(
                    Series::new("Welch H1 estimate", t.xy("frequency_hz", gain, 1.0)).color(0),
                );
                c.series.push(
                    Series::new("analytic", t.xy("frequency_hz", analytic, 1.0))
                        .color(3)
                        .style(LineStyle::Dashed),
                );
                s.push_str(&figure(&c)?);
            }
            None => s.push_str(&missing(&format!("{folder}/{}/frf.csv", sp.name))),
        }
        s.push_str("</div>\n");
    }
    Ok(s)
}

/// ISO 2631-1 Annex C comfort band limits (m/s², Wk-weighted rms).
pub const ISO_BANDS: [f64; 5] = [0.315, 0.63, 1.0, 1.6, 2.5];

pub(super) fn speed_section(input: &ReportInput) -> Result<String, PlotError> {
    let mut s =
        String::from("<section id=\"speed\"><h2>6. Comfort against speed (ISO 2631-1)</h2>\n");
    match &input.speed_sweep {
        Some(t) => s.push_str(&sweep_block(t, Some("speed-sweep/summary.csv"))?),
        None => s.push_str(&missing("speed-sweep/summary.csv")),
    }
    s.push_str("</section>\n");
    Ok(s)
}

/// A speed sweep's summary: comfort, travel and tyre load against speed,
/// the comfort wording and (given its `caption`, the file) the table.
pub fn sweep_block(t: &Table, caption: Option<&str>) -> Result<String, PlotError> {
    let mut s = String::new();
    let speeds = t.numbers("speed_kmh");
    let (lo, hi) = min_max(&speeds).unwrap_or((0.0, 1.0));
    let mut c = LineChart::new(
        "Comfort against speed",
        "speed (km/h)",
        "acceleration (m/s²)",
    );
    c.legend = LegendPosition::UpperLeft;
    c.series.push(
        Series::new(
            "Wk-weighted rms",
            t.xy("speed_kmh", "wk_rms_body_accel_m_s2", 1.0),
        )
        .color(0)
        .style(LineStyle::LineMarkers),
    );
    c.series.push(
        Series::new(
            "unweighted rms",
            t.xy("speed_kmh", "rms_body_accel_m_s2", 1.0),
        )
        .color(1)
        .style(LineStyle::LineMarkers),
    );
    let top = min_max(&t.numbers("rms_body_accel_m_s2"))
        .map(|m| m.1)
        .unwrap_or(1.0);
    for (i, b) in ISO_BANDS.iter().enumerate() {
        if *b <= top * 1.3 || i == 0 {
            let label = if i == 0 {
                "ISO 2631-1 band limits 0.315/0.63/1.0/1.6/2.5"
            } else {
                ""
            };
            c.series.push(
                Series::new(label, vec![(lo, *b), (hi, *b)])
                    .color(7)
                    .style(LineStyle::Dashed)
                    .width(1),
            );
        }
    }
    s.push_str("<div class=\"grid\">");
    s.push_str(&figure(&c)?);
    // Travel (mm) and tyre load (% of static) on charts of their own: one
    // unit per axis.
    let mut c = LineChart::new(
        "Suspension travel against speed",
        "speed (km/h)",
        "rms travel (mm)",
    );
    c.legend = LegendPosition::UpperLeft;
    for (i, (label, col)) in [
        ("front", "rms_travel_front_m"),
        ("rear", "rms_travel_rear_m"),
    ]
    .into_iter()
    .enumerate()
    {
        c.series.push(
            Series::new(label, t.xy("speed_kmh", col, 1000.0))
                .color(i)
                .style(LineStyle::LineMarkers),
        );
    }
    s.push_str(&figure(&c)?);
    let mut c = LineChart::new(
        "Dynamic tyre load against speed",
        "speed (km/h)",
        "rms dynamic tyre load / static (%)",
    );
    c.legend = LegendPosition::UpperLeft;
    for (i, (label, col)) in [
        ("front", "rms_tyre_load_over_static_front"),
        ("rear", "rms_tyre_load_over_static_rear"),
    ]
    .into_iter()
    .enumerate()
    {
        c.series.push(
            Series::new(label, t.xy("speed_kmh", col, 100.0))
                .color(i + 2)
                .style(LineStyle::LineMarkers),
        );
    }
    s.push_str(&figure(&c)?);
    let _ = writeln!(
        s,
        "</div>\n<p>ISO 2631-1 comfort wording by Wk-weighted rms, for {}: below 0.315 not uncomfortable; 0.315-0.63 a little uncomfortable; 0.5-1.0 fairly uncomfortable; 0.8-1.6 uncomfortable; 1.25-2.5 very uncomfortable; above 2 extremely uncomfortable (m/s²). A label is qualified \"may underestimate\" where VDV/(a_w T^1/4) exceeds 1.75 (ISO 2631-1 eq. 9: the fourth root of the kurtosis, 1.32 for a Gaussian road at any speed), and void (\"not valid\") where the crest factor exceeds 9.</p>",
        crate::report::ride::text::COMFORT_AXIS
    );
    let mut cols = SUMMARY.to_vec();
    cols.insert(11, "tyre_lift_off_fraction_rear");
    if let Some(caption) = caption {
        s.push_str(&csv_table("speed-summary", caption, t, &cols));
    }
    Ok(s)
}

/// The means from static a nonlinear comparison's compare.csv adds after
/// [`CORNER_COMPARE_COLUMNS`] (shown when present).
const CORNER_MEAN_COLUMNS: [&str; 3] = [
    "mean_travel_front_m",
    "mean_toe_change_front_deg",
    "mean_camber_change_front_deg",
];

/// The columns of compare.csv a nonlinear comparison adds (CONVENTIONS §7).
const CORNER_COMPARE_COLUMNS: [&str; 6] = [
    "rms_toe_change_front_deg",
    "max_abs_toe_change_front_deg",
    "rms_camber_change_front_deg",
    "max_abs_camber_change_front_deg",
    "bump_stop_contact_fraction_front",
    "tyre_lift_off_fraction_front",
];

/// The alignment change in ride against speed, one line per design, from
/// alignment_in_ride.csv (`col`: its toe or camber column).
fn alignment_chart(t: &Table, col: &str, what: &str) -> LineChart {
    let mut c = LineChart::new(
        format!("{what} change in ride (rms over the front travel, analytic)"),
        "speed (km/h)",
        format!("{what} change rms (deg)"),
    );
    c.legend = LegendPosition::UpperLeft;
    let mut designs: Vec<String> = Vec::new();
    if let Some(d) = t.col("design") {
        for r in &t.rows {
            if let Some(name) = r.get(d) {
                if !designs.contains(name) {
                    designs.push(name.clone());
                }
            }
        }
    }
    for name in designs {
        let rows = Table {
            headers: t.headers.clone(),
            rows: t
                .rows
                .iter()
                .filter(|r| t.col("design").and_then(|d| r.get(d)) == Some(&name))
                .cloned()
                .collect(),
        };
        let mut s = Series::new(name, rows.xy("speed_kmh", col, 1.0));
        s.style = LineStyle::LineMarkers;
        c.series.push(s);
    }
    c.y_from_zero(1.4);
    c
}

pub(super) fn designs_ride_section(input: &ReportInput) -> Result<String, PlotError> {
    let mut s = String::from("<section id=\"designs-ride\"><h2>7. The designs in ride (nonlinear, through each design's kinematics: paper-coil-nonlinear.toml)</h2>\n<p>Each design's front corner is driven through its own tables of coil-over length, motion ratio, camber and toe against travel, with the digressive damper (rebound 3x bump), the bump and rebound stops and tyres that may leave the road (CONVENTIONS §7). Travel and alignment changes are about the static position, and each rms holds the change's mean: the rebound-heavy damper pulls the front corner into bump on average (the mean travel below), so these rms values exceed the linear model's (section 5) and the ride check's (below, a linear damper without stops). The fractions are of the run's time.</p>\n");
    s.push_str(&comparison_block(
        input.ride_compare.as_ref(),
        input.ride_delta.as_ref(),
        "ride-designs",
    ));
    s.push_str("<h3>Alignment change in ride against speed (optimize-ride)</h3>\n");
    match &input.alignment_in_ride {
        Some(t) => {
            s.push_str("<p>The ride objectives' values: at each speed the front travel's spread from the linear half car with the delay and each design's full wheel rate, then the rms toe and camber change about the design position over a zero-mean Gaussian travel of that spread (Gauss-Hermite quadrature through the kinematic solver).</p>\n");
            s.push_str(&figure(&alignment_chart(t, "toe_ride_rms_deg", "toe"))?);
            s.push_str(&figure(&alignment_chart(
                t,
                "camber_ride_rms_deg",
                "camber",
            ))?);
        }
        None => s.push_str(&missing("optimize-ride/<design>/alignment_in_ride.csv")),
    }
    match &input.ride_check {
        Some(t) => s.push_str(&csv_table(
            "ride-check",
            "optimize-ride/<design>/ride_check.csv: predicted (the linear half car, rms about the design position) against 1200 s runs per speed through each design's kinematics with the [ride] scenario's coil-over (rms about the static position; the study's optimize-ride.toml names paper-coil.toml: a linear damper, no stops, so no jacking: smaller than section 7's values, which the digressive damper and stops raise)",
            t,
            &[
                "design",
                "speed_kmh",
                "travel_rms_front_mm",
                "toe_ride_rms_deg",
                "toe_ride_rms_simulated_deg",
                "camber_ride_rms_deg",
                "camber_ride_rms_simulated_deg",
            ],
        )),
        None => s.push_str(&missing("optimize-ride/<design>/ride_check.csv")),
    }
    s.push_str("</section>\n");
    Ok(s)
}

/// A comparison of designs in ride (the folder `folder`'s compare.csv
/// and compare_delta.csv): the ride table, the front corner's table of a
/// nonlinear comparison, and the changes from the reference design.
pub fn comparison_block(compare: Option<&Table>, delta: Option<&Table>, folder: &str) -> String {
    let mut s = String::new();
    match compare {
        Some(t) => {
            let mut cols = vec![
                "design",
                "speed_kmh",
                "rms_body_accel_m_s2",
                "wk_rms_body_accel_m_s2",
                "rms_travel_front_m",
                "rms_tyre_load_over_static_front",
                "comfort",
            ];
            let corner = CORNER_COMPARE_COLUMNS.iter().all(|c| t.col(c).is_some());
            // The means from static, in a compare.csv that has them.
            let means: Vec<&str> = CORNER_MEAN_COLUMNS
                .into_iter()
                .filter(|c| t.col(c).is_some())
                .collect();
            s.push_str(&csv_table(
                "ride-compare",
                &format!("{folder}/compare.csv"),
                t,
                &cols,
            ));
            if corner {
                cols.truncate(2);
                cols.extend(CORNER_COMPARE_COLUMNS);
                cols.extend(means);
                s.push_str(&csv_table(
                    "ride-corner",
                                        &format!("{folder}/compare.csv: the front corner in ride (alignment change about the static position, bump-stop contact, tyre lift-off, means from static)"),
                    t,
                    &cols,
                ));
            } else {
                s.push_str("<p>Not shown: the alignment change in ride and the bump-stop contact; this compare.csv is of linear runs, which do not hold them.</p>\n");
            }
        }
        None => s.push_str(&missing(&format!("{folder}/compare.csv"))),
    }
    match delta {
        Some(t) => s.push_str(&csv_table(
            "ride-delta",
            &format!("{folder}/compare_delta.csv: change from the reference design"),
            t,
            &[
                "design",
                "reference_design",
                "speed_kmh",
                "rms_body_accel_change_pct",
                "wk_rms_body_accel_change_pct",
                "rms_travel_front_change_pct",
                "rms_tyre_load_over_static_front_change_pct",
            ],
        )),
        None => s.push_str(&missing(&format!("{folder}/compare_delta.csv"))),
    }
    s
}

pub(super) fn road_section(input: &ReportInput) -> Result<String, PlotError> {
    let mut s = String::from("<section id=\"road\"><h2>8. The road</h2>\n<p>The IRI (ASTM E1926) and the fitted ISO 8608 class of the road the front wheel drove, from each run's summary.csv.</p>\n");
    match &input.road {
        Some((note, track)) => {
            let fit = &track.roughness.iso8608;
            let (lo, hi) = fit.fit_band_cycle_per_m;
            let _ = writeln!(
                s,
                "<p>The displacement PSD of the paper run's road ({}), in third-octave bands, against the eight ISO 8608 class lines, with its fit over the {}-{} cycle/m its PSD covers: G_d(n0) = {} m³, class {}, R² = {:.3} in log-log (as <code>ridesim road scenarios/paper.toml</code> draws it in psd.png).{}</p>",
                escape(note),
                fmt_num(lo),
                fmt_num(hi),
                fmt_num(fit.gd_n0_m3),
                escape(fit.class),
                fit.r_squared,
                fit.concerns()
                    .iter()
                    .map(|c| format!(" Note: {}.", escape(c)))
                    .collect::<String>()
            );
            s.push_str(&figure(&crate::report::road::psd_chart(track))?);
        }
        None => s.push_str(&missing(
            "paper/summary.csv and scenarios/paper.toml (the road's PSD)",
        )),
    }
    let mut any = false;
    for (id, name, t) in [
        ("road-paper", "paper/summary.csv", &input.paper_summary),
        ("road-speed", "speed-sweep/summary.csv", &input.speed_sweep),
    ] {
        match t {
            Some(t) if t.col("iri_front_m_per_km").is_some() => {
                any = true;
                s.push_str(&csv_table(
                    id,
                    name,
                    t,
                    &["speed_kmh", "iri_front_m_per_km", "iso8608_class_front"],
                ));
            }
            _ => {}
        }
    }
    if !any {
        s.push_str(&missing(
            "the iri_front_m_per_km / iso8608_class_front columns of a summary.csv",
        ));
    }
    s.push_str("</section>\n");
    Ok(s)
}

/// The paper's reported ranges (deg): camber and toe, original -> optimized.
pub const PAPER_HEADLINE: [(&str, f64, f64); 2] =
    [("camber_deg", 1.152, 1.05), ("toe_deg", 1.036, 0.944)];

fn range_of(t: &Table, col: &str) -> Option<f64> {
    min_max(&t.numbers(col)).map(|(a, b)| b - a)
}

pub(super) fn headline_section(input: &ReportInput) -> String {
    let mut s =
        String::from("<section id=\"headline\"><h2>9. The paper's headline beside ours</h2>\n");
    if input.bump.is_empty() {
        s.push_str(&missing("kinematics/<design>/bump.csv"));
        s.push_str("</section>\n");
        return s;
    }
    s.push_str("<div class=\"scroll\"><table id=\"headline-table\"><caption>Range over bump -30..+30 mm (deg)</caption><thead><tr><th>quantity</th><th>paper original (deg)</th><th>paper optimized (deg)</th>");
    for (name, _) in &input.bump {
        let _ = write!(s, "<th>ours: {} (deg)</th>", escape(name));
    }
    s.push_str("</tr></thead><tbody>");
    for (col, orig, opt) in PAPER_HEADLINE {
        let _ = write!(
            s,
            "<tr><td>{}</td><td>{}</td><td>{}</td>",
            super::heading(col),
            fmt_num(orig),
            fmt_num(opt)
        );
        for (_, t) in &input.bump {
            let _ = write!(
                s,
                "<td>{}</td>",
                range_of(t, col).map(fmt_num).unwrap_or_else(|| "-".into())
            );
        }
        s.push_str("</tr>");
    }
    s.push_str("</tbody></table></div>\n<p class=\"finding\"><b>The paper's headline is not reproduced.</b> The paper reports camber 1.152° &rarr; 1.05° and toe 1.036° &rarr; 0.944°. Our reading of its data gives the ranges above, and nothing was tuned to match. Table 3's tie-rod end z_G = -75 lies 25 mm above Table 1's -100 (Table 3's own \"original\" is -80); that change alone raises the toe range from 1.20° to 2.04°. docs/kinematics.md and docs/optimize.md give the details. The GA's design beats both paper designs on the paper's two objectives (camber and toe range); its caster range grows because those objectives ignore caster.</p>\n</section>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_at_most_2000_points_and_the_peaks() {
        // 24001 samples of a sine with one spike: the min/max of each
        // bucket keep the spike and the sine's extremes exactly.
        let mut pts: Vec<(f64, f64)> = (0..24_001)
            .map(|i| (i as f64 * 0.005, (i as f64 * 0.01).sin()))
            .collect();
        pts[12_345].1 = 7.0;
        let d = decimate(&pts);
        assert!(d.len() <= MAX_POINTS, "{}", d.len());
        assert!(d.contains(&pts[12_345]));
        let lo = d.iter().map(|p| p.1).fold(f64::MAX, f64::min);
        let lo_all = pts.iter().map(|p| p.1).fold(f64::MAX, f64::min);
        assert_eq!(lo, lo_all);
        assert!(d.windows(2).all(|w| w[0].0 <= w[1].0), "time order");
        assert_eq!(decimate(&pts[..100]), pts[..100].to_vec());
    }
}
