//! The alignment charts of a nonlinear run (its design-coupled corners
//! driven through the kinematics, CONVENTIONS §7): the front toe and
//! camber FRF over the front road input (frf_alignment.png), the camber
//! and toe change against time (alignment.png), and their distributions
//! over the whole run (alignment_distribution.png).

use crate::report::chart::{LegendPosition, LineChart, LineStyle, Series};
use crate::simulate::result::CornerInRide;
use crate::simulate::run::PLOT_WINDOW_S;
use crate::simulate::{RideSetup, SpeedResult};

use super::charts::{
    coherence_chart, frf_axis, scenario_title, share_y_range, speed_label, FrfKind,
};

/// The lower and upper quantiles of every speed's distribution that
/// bound alignment_distribution.png's x axis (0.1 % and 99.9 %).
pub const DISTRIBUTION_QUANTILES: (f64, f64) = (0.001, 0.999);

/// Bins of a distribution drawn (at most; fewer when the run's histogram
/// is too coarse for them, see [`distribution_bins`]).
pub const DISTRIBUTION_BINS: usize = 60;

/// Pixel size of alignment_distribution.png (camber and toe side by side).
pub const DISTRIBUTION_SIZE: (u32, u32) = (2000, 700);

/// Pixel size of one speed's cell of alignment.png: camber over toe.
pub const ALIGNMENT_CELL_PX: (u32, u32) = (1000, 750);

/// Camber or toe.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Angle {
    Camber,
    Toe,
}

impl Angle {
    pub fn name(self) -> &'static str {
        match self {
            Angle::Camber => "camber",
            Angle::Toe => "toe",
        }
    }

    fn window(self, c: &CornerInRide) -> &[(f64, f64)] {
        match self {
            Angle::Camber => &c.camber_change_window,
            Angle::Toe => &c.toe_change_window,
        }
    }

    fn histogram(self, c: &CornerInRide) -> &crate::analysis::Histogram {
        match self {
            Angle::Camber => &c.camber_change_histogram,
            Angle::Toe => &c.toe_change_histogram,
        }
    }

    fn rms(self, c: &CornerInRide) -> f64 {
        match self {
            Angle::Camber => c.rms_camber_change_deg,
            Angle::Toe => c.rms_toe_change_deg,
        }
    }

    /// The change's axis label, with its unit.
    pub fn change_label(self) -> String {
        format!("{} change from the design position (deg)", self.name())
    }
}

/// Whether a run has design-coupled corners driven through the
/// kinematics (a nonlinear run with a coupled axle).
pub fn has_corners(results: &[&SpeedResult]) -> bool {
    results.iter().any(|r| !r.corners.is_empty())
}

/// Whether every speed has the front alignment's FRF.
pub fn has_alignment_frf(results: &[&SpeedResult]) -> bool {
    !results.is_empty()
        && results
            .iter()
            .all(|r| !r.frf.is_empty() && r.frf.iter().all(|f| f.alignment.is_some()))
}

/// A corner's wheel in legends: `front`, `front left`.
fn corner_name(c: &CornerInRide) -> &'static str {
    c.label()
}

/// The front toe and camber FRF of one speed (a panel of
/// frf_alignment.png): per angle the Welch H1 estimate (solid) and the
/// linearized analytic gain |d(angle)/ds| |H_travel| at the design
/// position (dashed), in deg per m of front road input, on log axes.
pub fn alignment_frf_chart(scenario: &RideSetup, r: &SpeedResult) -> LineChart {
    let title = format!(
        "{}: front toe and camber change / front road input, {}",
        scenario_title(scenario),
        speed_label(r)
    );
    let mut chart = LineChart::new(title, "frequency (Hz)", "gain |angle change / q_f| (deg/m)");
    chart.log_x = true;
    chart.log_y = true;
    let (f_lo, x_range) = frf_axis(scenario);
    chart.x_range = Some(x_range);
    // The gains rise from the low frequencies: the upper left is clear.
    chart.legend = LegendPosition::UpperLeft;
    let rows: Vec<_> = r
        .frf
        .iter()
        .filter(|f| f.frequency_hz >= f_lo * 0.999)
        .filter_map(|f| f.alignment.map(|a| (f.frequency_hz, a)))
        .collect();
    let pick = |g: fn(&crate::simulate::result::AlignmentFrf) -> f64| -> Vec<(f64, f64)> {
        rows.iter().map(|(f, a)| (*f, g(a))).collect()
    };
    chart.series.push(
        Series::new("toe, Welch H1 estimate", pick(|a| a.toe_front_gain))
            .color(0)
            .width(2),
    );
    chart.series.push(
        Series::new(
            "toe, analytic |dtoe/ds| |H_travel| (linearized)",
            pick(|a| a.toe_front_gain_analytic),
        )
        .color(1)
        .style(LineStyle::Dashed)
        .width(2),
    );
    chart.series.push(
        Series::new("camber, Welch H1 estimate", pick(|a| a.camber_front_gain))
            .color(2)
            .width(2),
    );
    chart.series.push(
        Series::new(
            "camber, analytic |dcamber/ds| |H_travel| (linearized)",
            pick(|a| a.camber_front_gain_analytic),
        )
        .color(3)
        .style(LineStyle::Dashed)
        .width(2),
    );
    chart
}

/// The coherence under a speed's alignment FRF: the front travel's with
/// q_f (the alignment change is a function of the travel; the run keeps
/// no separate coherence of the angles).
pub fn alignment_coherence_chart(scenario: &RideSetup, r: &SpeedResult) -> LineChart {
    let mut chart = coherence_chart(scenario, r, FrfKind::Travel);
    chart.title = format!(
        "{}: coherence of the front travel with q_f, {} km/h",
        scenario_title(scenario),
        r.speed_kmh
    );
    if let Some(s) = chart.series.first_mut() {
        s.label = "front travel (the angles follow it)".into();
    }
    chart
}

/// Per speed its alignment FRF and the coherence under it, the FRFs on
/// one y range: `[frf, coherence]` per speed, in order.
pub fn alignment_frf_cells(scenario: &RideSetup, results: &[&SpeedResult]) -> Vec<LineChart> {
    let mut frfs: Vec<LineChart> = results
        .iter()
        .map(|r| alignment_frf_chart(scenario, r))
        .collect();
    share_y_range(&mut frfs);
    for c in &mut frfs {
        // Head room above the resonances for the four-line legend: 45 %
        // more decades on top.
        if let Some((lo, hi)) = c.y_range {
            if lo > 0.0 && hi > lo {
                c.y_range = Some((lo, hi * (hi / lo).powf(0.45)));
            }
        }
    }
    frfs.into_iter()
        .zip(results)
        .flat_map(|(f, r)| [f, alignment_coherence_chart(scenario, r)])
        .collect()
}

/// One speed's change of `angle` against time over the first
/// [`PLOT_WINDOW_S`] s, a series per coupled corner labelled with its rms
/// about the static value over the whole run.
pub fn alignment_time_chart(scenario: &RideSetup, r: &SpeedResult, angle: Angle) -> LineChart {
    let window = PLOT_WINDOW_S.min(scenario.duration_s);
    let title = format!(
        "{}: {} change from the design position, {}, first {window} s of {} s",
        scenario_title(scenario),
        angle.name(),
        speed_label(r),
        scenario.duration_s
    );
    let mut chart = LineChart::new(title, "time (s)", format!("{} change (deg)", angle.name()));
    chart.x_range = Some((0.0, window));
    chart.legend = LegendPosition::UpperRight;
    for (i, c) in r.corners.iter().enumerate() {
        chart.series.push(
            Series::new(
                format!(
                    "{}, rms {:.3} deg about static over the run",
                    corner_name(c),
                    angle.rms(c)
                ),
                angle.window(c).to_vec(),
            )
            .color(if angle == Angle::Camber { 2 } else { 0 } + 2 * i)
            .width(1),
        );
    }
    chart
}

/// alignment.png's cells: per speed `[camber, toe]` against time, every
/// speed's charts of one angle on one y range symmetric about zero.
pub fn alignment_time_cells(scenario: &RideSetup, results: &[&SpeedResult]) -> Vec<LineChart> {
    let mut by_angle: Vec<Vec<LineChart>> = [Angle::Camber, Angle::Toe]
        .iter()
        .map(|a| {
            let mut charts: Vec<LineChart> = results
                .iter()
                .map(|r| alignment_time_chart(scenario, r, *a))
                .collect();
            share_y_range(&mut charts);
            for c in &mut charts {
                if let Some((lo, hi)) = c.y_range {
                    let m = lo.abs().max(hi.abs());
                    // Head room for the legend over the trace.
                    c.y_range = Some((-m, 1.3 * m));
                }
            }
            charts
        })
        .collect();
    let toe = by_angle.pop().unwrap_or_default();
    let camber = by_angle.pop().unwrap_or_default();
    camber
        .into_iter()
        .zip(toe)
        .flat_map(|(c, t)| [c, t])
        .collect()
}

/// The x range of `angle`'s distribution: from the lowest 0.1 % quantile
/// to the highest 99.9 % quantile of every speed's corners
/// ([`DISTRIBUTION_QUANTILES`]), padded by 5 % either side.
pub fn distribution_range(results: &[&SpeedResult], angle: Angle) -> Option<(f64, f64)> {
    let (lo, hi) = results
        .iter()
        .flat_map(|r| r.corners.iter())
        .map(|c| {
            let h = angle.histogram(c);
            (
                h.quantile(DISTRIBUTION_QUANTILES.0),
                h.quantile(DISTRIBUTION_QUANTILES.1),
            )
        })
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (l, h)| {
            (a.min(l), b.max(h))
        });
    (lo.is_finite() && hi.is_finite() && hi > lo).then(|| {
        let pad = 0.05 * (hi - lo);
        (lo - pad, hi + pad)
    })
}

/// Bins over `range` for a histogram of bin width `width`: at most
/// [`DISTRIBUTION_BINS`], each at least 4 of the histogram's bins wide (so
/// that re-binning does not alias), at least 1.
pub fn distribution_bins(range: (f64, f64), width: f64) -> usize {
    let fit = ((range.1 - range.0) / (4.0 * width)).floor();
    if fit.is_finite() {
        (fit as usize).clamp(1, DISTRIBUTION_BINS)
    } else {
        DISTRIBUTION_BINS
    }
}

/// The distribution of `angle`'s change over the whole run: probability
/// density (1/deg) against the change (deg), a line per speed (and per
/// coupled corner), overlaid.
pub fn distribution_chart(
    scenario: &RideSetup,
    results: &[&SpeedResult],
    angle: Angle,
) -> LineChart {
    let mut chart = LineChart::new(
        format!(
            "{}: distribution of the {} change over the run ({})",
            scenario_title(scenario),
            angle.name(),
            scenario.road_description()
        ),
        angle.change_label(),
        "probability density (1/deg)",
    );
    chart.legend = LegendPosition::UpperRight;
    let Some(range) = distribution_range(results, angle) else {
        return chart;
    };
    chart.x_range = Some(range);
    let many = results.iter().any(|r| r.corners.len() > 1);
    for (i, r) in results.iter().enumerate() {
        for (j, c) in r.corners.iter().enumerate() {
            let h = angle.histogram(c);
            let bins = distribution_bins(range, h.width());
            let label = if many {
                format!("{} km/h, {}", r.speed_kmh, corner_name(c))
            } else {
                format!("{} km/h", r.speed_kmh)
            };
            let style = if j == 0 {
                LineStyle::Solid
            } else {
                LineStyle::Dashed
            };
            chart.series.push(
                Series::new(label, h.density(range.0, range.1, bins))
                    .style(style)
                    .color(i)
                    .width(2),
            );
        }
    }
    let top = chart
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .fold(0.0_f64, f64::max);
    chart.y_range = Some((0.0, top * 1.15));
    chart
}

/// alignment_distribution.png's panels: camber, then toe.
pub fn distribution_charts(scenario: &RideSetup, results: &[&SpeedResult]) -> Vec<LineChart> {
    [Angle::Camber, Angle::Toe]
        .iter()
        .map(|a| distribution_chart(scenario, results, *a))
        .collect()
}
