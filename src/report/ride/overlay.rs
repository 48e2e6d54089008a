//! Many speeds on one chart: past [`super::MAX_ONE_COLUMN_SPEEDS`] speeds
//! a grid of one FRF cell per speed grows past what can be read (20
//! speeds: 3000 x 5390 px), so the run's folder gets one chart per output
//! instead, a line per speed coloured along a ramp (slow dark blue to fast
//! yellow), over the coherences drawn the same way. Each speed's own
//! folder keeps its estimate against the analytic gain.

use crate::report::chart::{LineChart, Series};
use crate::simulate::result::AlignmentFrf;
use crate::simulate::run::SpeedResult;
use crate::simulate::RideSetup;

use super::charts::{coherence_chart, frf_axis, frf_chart, scenario_title, speed_label, FrfKind};

/// Pixel size of an overlay figure: the gain charts over the coherence.
pub const OVERLAY_SIZE_PX: (u32, u32) = (1400, 1000);

/// The colour of speed `k` of `n`: viridis' ramp (dark blue, teal, green,
/// yellow), linear between its five stops.
pub fn speed_colour(k: usize, n: usize) -> (u8, u8, u8) {
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    // Up to 90 % of the ramp: its yellow end is faint on white.
    let t = if n <= 1 {
        0.0
    } else {
        0.9 * k as f64 / (n - 1) as f64
    };
    let x = t * (STOPS.len() - 1) as f64;
    let i = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - i as f64;
    let mix = |a: f64, b: f64| (a + (b - a) * f).round() as u8;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The Welch estimates of every speed on one chart (a line per speed),
/// titled `what`.
fn overlay(
    scenario: &RideSetup,
    results: &[&SpeedResult],
    what: &str,
    y_label: &str,
    gain: impl Fn(&SpeedResult) -> Vec<(f64, f64)>,
) -> LineChart {
    let mut chart = LineChart::new(
        format!(
            "{}: {what}, Welch H1 estimate per speed",
            scenario_title(scenario)
        ),
        "frequency (Hz)",
        y_label,
    );
    chart.log_x = true;
    chart.log_y = true;
    chart.x_range = Some(frf_axis(scenario).1);
    for (k, r) in results.iter().enumerate() {
        chart.series.push(
            Series::new(speed_label(r), gain(r))
                .rgb(speed_colour(k, results.len()))
                .width(1),
        );
    }
    chart
}

/// The coherences of every speed (unlabelled: coloured as the gains above).
fn coherence_overlay(scenario: &RideSetup, results: &[&SpeedResult], kind: FrfKind) -> LineChart {
    let mut chart = LineChart::new(
        format!(
            "{}: coherence with q_f per speed (colours as above)",
            scenario_title(scenario)
        ),
        "frequency (Hz)",
        "coherence (-)",
    );
    for (k, r) in results.iter().enumerate() {
        let c = coherence_chart(scenario, r, kind);
        chart.log_x = c.log_x;
        chart.x_range = c.x_range;
        chart.y_range = c.y_range;
        if let Some(s) = c.series.into_iter().next() {
            chart.series.push(
                Series::new("", s.points)
                    .rgb(speed_colour(k, results.len()))
                    .width(1),
            );
        }
    }
    chart
}

/// The body-acceleration or travel FRF of every speed: `[gains, coherences]`.
pub fn frf_overlay(
    scenario: &RideSetup,
    results: &[&SpeedResult],
    kind: FrfKind,
) -> Vec<LineChart> {
    let (what, y_label) = match results.first() {
        Some(r) => {
            let c = frf_chart(scenario, r, kind);
            let what = match kind {
                FrfKind::BodyAccel => "body acceleration / front road input",
                FrfKind::Travel => "front suspension travel / front road input",
            };
            (what, c.y_label)
        }
        None => ("", String::new()),
    };
    let gains = overlay(scenario, results, what, &y_label, |r| {
        frf_chart(scenario, r, kind)
            .series
            .into_iter()
            .next()
            .map(|s| s.points)
            .unwrap_or_default()
    });
    vec![gains, coherence_overlay(scenario, results, kind)]
}

/// The front toe and camber FRFs of every speed: `[toe, camber, the
/// travel's coherences]` (the angles follow the travel).
pub fn alignment_frf_overlay(scenario: &RideSetup, results: &[&SpeedResult]) -> Vec<LineChart> {
    let (f_lo, _) = frf_axis(scenario);
    let angle = |g: fn(&AlignmentFrf) -> f64| {
        move |r: &SpeedResult| -> Vec<(f64, f64)> {
            r.frf
                .iter()
                .filter(|f| f.frequency_hz >= f_lo * 0.999)
                .filter_map(|f| f.alignment.map(|a| (f.frequency_hz, g(&a))))
                .collect()
        }
    };
    vec![
        overlay(
            scenario,
            results,
            "front toe change / front road input",
            "gain |toe change / q_f| (deg/m)",
            angle(|a| a.toe_front_gain),
        ),
        overlay(
            scenario,
            results,
            "front camber change / front road input",
            "gain |camber change / q_f| (deg/m)",
            angle(|a| a.camber_front_gain),
        ),
        coherence_overlay(scenario, results, FrfKind::Travel),
    ]
}
