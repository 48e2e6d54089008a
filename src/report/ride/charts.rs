//! The ride charts: the body-acceleration time history (the seed paper's
//! Figure 6), the FRF gains against frequency (Figures 7-8), and the
//! ride-comfort report against speed (comfort.png).

use crate::analysis::COMFORT_BANDS;
use crate::report::chart::{LegendPosition, LineChart, LineStyle, Series};
use crate::road::RoadSpec;
use crate::simulate::run::PLOT_WINDOW_S;
use crate::simulate::{ModelKind, RideSetup, SpeedResult};

use super::measures::{axles_of, body_accel_rms, travel_rms, tyre_load_ratio};

/// Gives every chart the y range spanning all of them (panels of one
/// figure compare at a glance), padded by 5 % (in decades on a log axis).
pub fn share_y_range(charts: &mut [LineChart]) {
    let log = charts.iter().any(|c| c.log_y);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for c in charts.iter() {
        let x_range = c.x_range;
        for s in &c.series {
            for &(x, y) in &s.points {
                let in_x = x_range.is_none_or(|(a, b)| x >= a && x <= b);
                if in_x && y.is_finite() && (!log || y > 0.0) {
                    lo = lo.min(y);
                    hi = hi.max(y);
                }
            }
        }
    }
    if !(lo.is_finite() && hi.is_finite() && hi > lo) {
        return;
    }
    let range = if log {
        let (l, h) = (lo.log10(), hi.log10());
        let pad = (h - l) * 0.05;
        (10f64.powf(l - pad), 10f64.powf(h + pad))
    } else {
        let pad = (hi - lo) * 0.05;
        (lo - pad, hi + pad)
    };
    for c in charts.iter_mut() {
        c.y_range = Some(range);
    }
}

/// "CG body acceleration" (half car) or "Body acceleration".
fn body_accel_name(model: ModelKind) -> &'static str {
    match model {
        ModelKind::HalfCar => "CG body acceleration",
        ModelKind::QuarterCar => "Body acceleration",
    }
}

/// The ride-comfort report against speed (comfort.png, two or more
/// speeds): rms and ISO 2631-1 Wk-weighted rms body acceleration with the
/// standard's comfort bands, rms suspension travel, and rms dynamic tyre
/// load over static load (road holding), per axle.
pub fn speed_report_charts(scenario: &RideSetup, results: &[&SpeedResult]) -> Vec<LineChart> {
    let points = |f: &dyn Fn(&SpeedResult) -> Option<f64>, scale: f64| -> Vec<(f64, f64)> {
        results
            .iter()
            .filter_map(|r| f(r).map(|v| (r.speed_kmh, v * scale)))
            .collect()
    };
    let mut accel = LineChart::new(
        format!(
            "{}: {} ({})",
            scenario.name,
            body_accel_name(scenario.model),
            scenario.road_description()
        ),
        "speed (km/h)",
        "acceleration (m/s², rms)",
    );
    accel.legend = LegendPosition::UpperLeft;
    accel.series.push(
        Series::new("rms", points(&body_accel_rms, 1.0))
            .style(LineStyle::LineMarkers)
            .color(0),
    );
    let weighted = points(&|r| r.wk_rms_m_s2, 1.0);
    if !weighted.is_empty() {
        accel.series.push(
            Series::new("ISO 2631-1 Wk-weighted rms", weighted)
                .style(LineStyle::LineMarkers)
                .color(1),
        );
    }
    // The comfort bands as horizontal lines, up to the first band above the data.
    let top = accel
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .fold(0.0_f64, f64::max);
    let (v0, v1) = results
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), r| {
            (a.min(r.speed_kmh), b.max(r.speed_kmh))
        });
    let mut below = 0.0_f64;
    let mut limits = Vec::new();
    for (limit, _) in COMFORT_BANDS {
        if below > top {
            break;
        }
        limits.push(limit);
        below = limit;
    }
    let legend = format!(
        "ISO 2631-1 comfort limits ({} m/s²)",
        limits
            .iter()
            .map(|l| l.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );
    for (i, limit) in limits.iter().enumerate() {
        let label = if i == 0 {
            legend.clone()
        } else {
            String::new()
        };
        accel.series.push(
            Series::new(label, vec![(v0, *limit), (v1, *limit)])
                .style(LineStyle::Dashed)
                .color(7)
                .width(1),
        );
    }
    accel.y_range = Some((0.0, top.max(below) * 1.08));

    let mut travel = LineChart::new("Suspension travel", "speed (km/h)", "travel (mm rms)");
    travel.legend = LegendPosition::UpperLeft;
    let mut tyre = LineChart::new(
        "Road holding: dynamic tyre load",
        "speed (km/h)",
        "rms dynamic tyre load / static load (-)",
    );
    tyre.legend = LegendPosition::UpperLeft;
    for (i, &axle) in axles_of(scenario.model).iter().enumerate() {
        let label = match scenario.model {
            ModelKind::HalfCar => axle.name(),
            ModelKind::QuarterCar => "corner",
        };
        travel.series.push(
            Series::new(label, points(&|r| travel_rms(r, axle), 1e3))
                .style(LineStyle::LineMarkers)
                .color(i + 2),
        );
        tyre.series.push(
            Series::new(label, points(&|r| tyre_load_ratio(r, axle), 1.0))
                .style(LineStyle::LineMarkers)
                .color(i + 2),
        );
    }
    for c in [&mut travel, &mut tyre] {
        let top = c
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1))
            .fold(0.0_f64, f64::max);
        c.y_range = Some((0.0, top * 1.1));
    }
    vec![accel, travel, tyre]
}

/// A speed in legends and titles, with its delay on the half car.
fn speed_label(r: &SpeedResult) -> String {
    match r.delay_s {
        Some(tau) => format!("{} km/h (tau = {:.4} s)", r.speed_kmh, tau),
        None => format!("{} km/h", r.speed_kmh),
    }
}

/// The body-acceleration time history over the first seconds (Figure 6),
/// one series per speed.
pub fn time_chart(scenario: &RideSetup, results: &[&SpeedResult]) -> LineChart {
    let window = PLOT_WINDOW_S.min(scenario.duration_s);
    let what = body_accel_name(scenario.model);
    let title = if results.len() == 1 {
        format!(
            "{what}, {}: first {window} s of {} s ({})",
            speed_label(results[0]),
            scenario.duration_s,
            scenario.road_description()
        )
    } else {
        format!(
            "{what}: first {window} s of {} s ({})",
            scenario.duration_s,
            scenario.road_description()
        )
    };
    let mut chart = LineChart::new(title, "time (s)", "body acceleration (m/s²)");
    chart.x_range = Some((0.0, window));
    chart.legend = LegendPosition::UpperRight;
    for (i, r) in results.iter().enumerate() {
        chart.series.push(
            Series::new(speed_label(r), r.body_accel_window.clone())
                .color(i)
                .width(1),
        );
    }
    chart
}

/// Which gain an FRF chart shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrfKind {
    /// Body acceleration over the front road input (frf_body_accel.png).
    BodyAccel,
    /// Front suspension travel over the front road input (frf_travel.png).
    Travel,
}

/// FRF estimate (solid) and analytic (dashed) on a log frequency axis.
pub fn frf_chart(scenario: &RideSetup, results: &[&SpeedResult], kind: FrfKind) -> LineChart {
    let (what, y_label) = match kind {
        FrfKind::BodyAccel => (
            "Body acceleration / front road input",
            "gain |z'' / q_f| (1/s²)",
        ),
        FrfKind::Travel => (
            "Front suspension travel / front road input",
            "gain |travel / q_f| (m/m)",
        ),
    };
    let title = if results.len() == 1 {
        format!("{what}, {}", speed_label(results[0]))
    } else {
        format!("{what} (solid: Welch H1, dashed: analytic)")
    };
    // Welch H1 assumes a stationary broadband input; say so on the legend
    // when the road is a bump, step or sine.
    let note = if matches!(
        scenario.road,
        RoadSpec::Bump { .. } | RoadSpec::Step { .. } | RoadSpec::Sine { .. }
    ) {
        " (deterministic road: indicative)"
    } else {
        ""
    };
    let mut chart = LineChart::new(title, "frequency (Hz)", y_label);
    chart.log_x = true;
    chart.log_y = true;
    // From the second Welch bin (the first is all leakage), on an axis
    // starting at a decade so the log ticks stay legible.
    let f_lo = (2.0 / scenario.frf.segment_s).max(0.1);
    let axis_lo = 10f64.powf(f_lo.log10().floor());
    chart.x_range = Some((axis_lo, scenario.frf.max_frequency_hz));
    chart.legend = LegendPosition::LowerRight;
    let pick = |r: &SpeedResult, analytic: bool| -> Vec<(f64, f64)> {
        r.frf
            .iter()
            .filter(|f| f.frequency_hz >= f_lo * 0.999)
            .map(|f| {
                let g = match (kind, analytic) {
                    (FrfKind::BodyAccel, false) => f.body_accel_gain,
                    (FrfKind::BodyAccel, true) => f.body_accel_gain_analytic,
                    (FrfKind::Travel, false) => f.travel_front_gain,
                    (FrfKind::Travel, true) => f.travel_front_gain_analytic,
                };
                (f.frequency_hz, g)
            })
            .collect()
    };
    for (i, r) in results.iter().enumerate() {
        let (est_label, ana_label) = if results.len() == 1 {
            (
                format!("Welch H1 estimate{note}"),
                "analytic (with delay)".to_string(),
            )
        } else {
            (format!("{} km/h{note}", r.speed_kmh), String::new())
        };
        chart
            .series
            .push(Series::new(est_label, pick(r, false)).color(i).width(2));
        chart.series.push(
            Series::new(ana_label, pick(r, true))
                .color(if results.len() == 1 { 1 } else { i })
                .style(LineStyle::Dashed)
                .width(2),
        );
    }
    chart
}
