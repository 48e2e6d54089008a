//! The ride charts: the body-acceleration time history (the seed paper's
//! Figure 6), the FRF gains against frequency (Figures 7-8), and the
//! ride-comfort report against speed (comfort.png).

use crate::analysis::COMFORT_BANDS;
use crate::report::chart::{LegendPosition, LineChart, LineStyle, Series};
use crate::road::RoadSpec;
use crate::simulate::run::PLOT_WINDOW_S;
use crate::simulate::{ModelKind, RideSetup, SpeedResult};

use super::measures::{body_accel_rms, wheel_travel_rms};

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

/// The scenario's name, with the designs coupled to its axles, e.g.
/// "paper-coil (front design paper-original-ga)": runs of one scenario
/// with different designs must say which they show.
pub fn scenario_title(s: &RideSetup) -> String {
    let designs: Vec<String> = [("front", &s.front_design), ("rear", &s.rear_design)]
        .iter()
        .filter_map(|(axle, d)| {
            d.as_ref()
                .map(|d| format!("{axle} design {}", d.design_name))
        })
        .collect();
    if designs.is_empty() {
        s.name.clone()
    } else {
        format!("{} ({})", s.name, designs.join(", "))
    }
}

/// "CG body acceleration" (half car) or "Body acceleration".
fn body_accel_name(model: ModelKind) -> &'static str {
    match model {
        ModelKind::HalfCar | ModelKind::FullCar => "CG body acceleration",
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
            scenario_title(scenario),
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

    let mut travel = LineChart::new(
        format!("{}: suspension travel", scenario_title(scenario)),
        "speed (km/h)",
        "travel (mm rms)",
    );
    travel.legend = LegendPosition::UpperLeft;
    let mut tyre = LineChart::new(
        format!(
            "{}: road holding, dynamic tyre load",
            scenario_title(scenario)
        ),
        "speed (km/h)",
        "rms dynamic tyre load / static load (-)",
    );
    tyre.legend = LegendPosition::UpperLeft;
    let wheels = results.first().map_or(0, |r| r.wheel_axles.len());
    for i in 0..wheels {
        let label = match scenario.model {
            ModelKind::QuarterCar => "corner",
            _ => results[0].wheel_label(i),
        };
        travel.series.push(
            Series::new(label, points(&|r| wheel_travel_rms(r, i), 1e3))
                .style(LineStyle::LineMarkers)
                .color(i + 2),
        );
        tyre.series.push(
            Series::new(label, points(&|r| r.tyre_load_ratio.get(i).copied(), 1.0))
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
pub fn speed_label(r: &SpeedResult) -> String {
    match r.delay_s {
        Some(tau) => format!("{} km/h (tau = {:.4} s)", r.speed_kmh, tau),
        None => format!("{} km/h", r.speed_kmh),
    }
}

/// The time-history chart of one speed (a panel of Figure 6): the body
/// acceleration over the first seconds, labelled with the speed, its delay
/// and the rms over the whole run.
pub fn time_chart(scenario: &RideSetup, r: &SpeedResult) -> LineChart {
    let window = PLOT_WINDOW_S.min(scenario.duration_s);
    let what = body_accel_name(scenario.model);
    let title = format!(
        "{}: {what}, {} km/h, first {window} s of {} s ({})",
        scenario_title(scenario),
        r.speed_kmh,
        scenario.duration_s,
        scenario.road_description()
    );
    let mut chart = LineChart::new(title, "time (s)", "body acceleration (m/s²)");
    chart.x_range = Some((0.0, window));
    chart.legend = LegendPosition::UpperRight;
    let label = match body_accel_rms(r) {
        Some(rms) => format!("{}, rms {rms:.3} m/s²", speed_label(r)),
        None => speed_label(r),
    };
    chart.series.push(
        Series::new(label, r.body_accel_window.clone())
            .color(0)
            .width(1),
    );
    chart
}

/// The time-history charts of every speed, on one y range (symmetric
/// about zero, so that the panels compare at a glance).
pub fn time_charts(scenario: &RideSetup, results: &[&SpeedResult]) -> Vec<LineChart> {
    let mut charts: Vec<LineChart> = results.iter().map(|r| time_chart(scenario, r)).collect();
    share_y_range(&mut charts);
    for c in &mut charts {
        if let Some((lo, hi)) = c.y_range {
            let m = lo.abs().max(hi.abs());
            c.y_range = Some((-m, m));
        }
    }
    charts
}

/// Which gain an FRF chart shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrfKind {
    /// Body acceleration over the front road input (frf_body_accel.png).
    BodyAccel,
    /// Front suspension travel over the front road input (frf_travel.png).
    Travel,
}

/// The first frequency drawn (the second Welch bin: the first is all
/// leakage) and the axis range, from the decade below it to
/// max_frequency_hz.
pub fn frf_axis(scenario: &RideSetup) -> (f64, (f64, f64)) {
    let f_lo = (2.0 / scenario.frf.segment_s).max(0.1);
    let axis_lo = 10f64.powf(f_lo.log10().floor());
    (f_lo, (axis_lo, scenario.frf.max_frequency_hz))
}

/// The FRF chart of one speed (a panel of Figures 7-8): the Welch H1
/// estimate (solid) and the analytic gain (dashed) on log axes.
pub fn frf_chart(scenario: &RideSetup, r: &SpeedResult, kind: FrfKind) -> LineChart {
    let (what, y_label) = match kind {
        FrfKind::BodyAccel => (
            "body acceleration / front road input",
            "gain |z'' / q_f| (1/s²)",
        ),
        FrfKind::Travel => (
            "front suspension travel / front road input",
            "gain |travel / q_f| (m/m)",
        ),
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
    let title = format!("{}: {what}, {}", scenario_title(scenario), speed_label(r));
    let mut chart = LineChart::new(title, "frequency (Hz)", y_label);
    chart.log_x = true;
    chart.log_y = true;
    let (f_lo, x_range) = frf_axis(scenario);
    chart.x_range = Some(x_range);
    chart.legend = LegendPosition::LowerRight;
    let pick = |analytic: bool| -> Vec<(f64, f64)> {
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
    chart.series.push(
        Series::new(format!("Welch H1 estimate{note}"), pick(false))
            .color(0)
            .width(2),
    );
    chart.series.push(
        Series::new("analytic (with delay)", pick(true))
            .color(1)
            .style(LineStyle::Dashed)
            .width(2),
    );
    chart
}

/// The coherence of one speed's FRF estimate with the front road input
/// (the panel under its FRF): 0..1 on the FRF's frequency axis.
pub fn coherence_chart(scenario: &RideSetup, r: &SpeedResult, kind: FrfKind) -> LineChart {
    let (f_lo, x_range) = frf_axis(scenario);
    let mut chart = LineChart::new(
        format!(
            "{}: coherence with q_f, {} km/h",
            scenario_title(scenario),
            r.speed_kmh
        ),
        "frequency (Hz)",
        "coherence (-)",
    );
    chart.log_x = true;
    chart.x_range = Some(x_range);
    chart.y_range = Some((0.0, 1.05));
    chart.legend = LegendPosition::LowerLeft;
    let points = r
        .frf
        .iter()
        .filter(|f| f.frequency_hz >= f_lo * 0.999)
        .map(|f| {
            let c = match kind {
                FrfKind::BodyAccel => f.coherence,
                FrfKind::Travel => f.travel_front_coherence,
            };
            (f.frequency_hz, c)
        })
        .collect();
    chart.series.push(Series::new("", points).color(2).width(2));
    chart
}

/// Per speed, its FRF chart and its coherence under it, the FRF charts of
/// all speeds on one y range: `[frf, coherence]` per speed, in order.
pub fn frf_cells(scenario: &RideSetup, results: &[&SpeedResult], kind: FrfKind) -> Vec<LineChart> {
    let mut frfs: Vec<LineChart> = results
        .iter()
        .map(|r| frf_chart(scenario, r, kind))
        .collect();
    share_y_range(&mut frfs);
    frfs.into_iter()
        .zip(results)
        .flat_map(|(f, r)| [f, coherence_chart(scenario, r, kind)])
        .collect()
}
