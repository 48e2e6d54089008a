//! Axis ranges and ticks: ranges fitted to the data (a constant widened
//! to a minimum span), decade ticks on log axes, fixed ticks on a linear
//! axis, and the tick labels.

use plotters::prelude::*;
/// The data range of all series along one axis, padded by 5 %; positive
/// values only on a log axis.
pub(crate) fn fitted_range(values: impl Iterator<Item = f64>, log: bool) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return None;
    }
    if log {
        let (l, h) = (lo.log10(), hi.log10());
        let pad = ((h - l) * 0.05).max(0.05);
        return Some((10f64.powf(l - pad), 10f64.powf(h + pad)));
    }
    if is_degenerate(lo, hi) {
        return Some(widened(lo, hi));
    }
    let pad = (hi - lo) * 0.05;
    Some((lo - pad, hi + pad))
}

/// Below this span (absolute, and relative to the values' magnitude) a
/// linear axis range is a constant: round-off of one value, or one point.
pub const MIN_SPAN: f64 = 1e-6;

fn is_degenerate(lo: f64, hi: f64) -> bool {
    let magnitude = lo.abs().max(hi.abs());
    let span = hi - lo;
    span.is_nan() || span < MIN_SPAN * magnitude.max(1.0)
}

/// A constant's axis: 5 % of its magnitude either side, at least 1e-3
/// (so that a constant series sits mid-height with short tick labels).
pub(crate) fn widened(lo: f64, hi: f64) -> (f64, f64) {
    let mid = 0.5 * (lo + hi);
    let half = (mid.abs() * 0.05).max(1e-3);
    (mid - half, mid + half)
}

/// A drawable axis range: a linear range below [`MIN_SPAN`] is widened as
/// in [`widened`]; a log range must be positive and increasing (else a
/// decade either side of its top).
pub(crate) fn drawable_range((lo, hi): (f64, f64), log: bool) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) {
        return if log { (0.1, 10.0) } else { (0.0, 1.0) };
    }
    if log {
        if lo > 0.0 && hi > lo * (1.0 + 1e-9) {
            (lo, hi)
        } else {
            let top = if hi > 0.0 { hi } else { 1.0 };
            (top / 10.0, top * 10.0)
        }
    } else if is_degenerate(lo, hi) {
        widened(lo, hi)
    } else {
        (lo, hi)
    }
}

/// The ticks of a log axis from `lo` to `hi`: labelled ones at each
/// decade (1, 2 and 5 times a decade when fewer than two decades lie in
/// the range), unlabelled grid lines at 2..9 times each decade.
pub fn log_ticks(lo: f64, hi: f64) -> (Vec<f64>, Vec<f64>) {
    let (k0, k1) = (lo.log10().floor() as i32 - 1, hi.log10().ceil() as i32 + 1);
    let within = |v: f64| v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9);
    let decade = |k: i32, m: f64| format!("{m}e{k}").parse::<f64>().unwrap_or(f64::NAN);
    let mut bold: Vec<f64> = (k0..=k1)
        .map(|k| decade(k, 1.0))
        .filter(|v| within(*v))
        .collect();
    if bold.len() < 2 {
        bold = (k0..=k1)
            .flat_map(|k| [1.0, 2.0, 5.0].map(|m| decade(k, m)))
            .filter(|v| within(*v))
            .collect();
    }
    let light = (k0..=k1)
        .flat_map(|k| (1..=9).map(move |m| (k, m as f64)))
        .map(|(k, m)| decade(k, m))
        .filter(|v| within(*v))
        .collect();
    (bold, light)
}

/// An axis tick label: the value rounded to 9 significant digits (tick
/// positions are sums of steps, e.g. 6.0000000001e-4 for 6e-4), then at
/// most six decimals, trailing zeros dropped, no "-0" (tick positions like
/// -1e-17 are round-off of 0); the shortest scientific notation for other
/// very small or large magnitudes.
pub fn tick_label(v: f64) -> String {
    if !v.is_finite() {
        return v.to_string();
    }
    if v.abs() < 1e-9 {
        return "0".to_string();
    }
    let v: f64 = format!("{v:.8e}").parse().unwrap_or(v);
    let a = v.abs();
    if !(1e-3..1e6).contains(&a) {
        return format!("{v:e}");
    }
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" || s.is_empty() {
        "0".to_string()
    } else {
        s.to_string()
    }
}

/// A linear f64 axis with the given ticks (plotters' own fixed-tick
/// wrapper keeps the linear axis' formatting, which the mesh's label
/// formatter does not accept).
pub(crate) struct FixedTicks {
    inner: plotters::coord::types::RangedCoordf64,
    ticks: Vec<f64>,
}

impl FixedTicks {
    pub(crate) fn new(range: std::ops::Range<f64>, ticks: Vec<f64>) -> Self {
        let (a, b) = (range.start, range.end);
        let ticks = ticks
            .into_iter()
            .filter(|t| *t >= a.min(b) && *t <= a.max(b))
            .collect();
        FixedTicks {
            inner: range.into(),
            ticks,
        }
    }
}

impl Ranged for FixedTicks {
    type FormatOption = plotters::coord::ranged1d::DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(value, limit)
    }

    fn key_points<Hint: plotters::coord::ranged1d::KeyPointHint>(&self, _hint: Hint) -> Vec<f64> {
        self.ticks.clone()
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.inner.range()
    }
}
