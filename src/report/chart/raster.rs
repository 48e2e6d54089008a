//! How series are rasterized: lines stroked segment by segment (no mitre
//! spikes), dashes, markers, grouped bars, and their legend keys.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{LineChart, LineStyle, Series};
/// The width of a group of bars (80 % of the smallest spacing of the bar
/// series' x values; with one x, 40 % of the x axis) and the number of bar
/// series.
pub(crate) fn bar_layout(chart: &LineChart) -> (f64, f64) {
    let bars: Vec<&Series> = chart
        .series
        .iter()
        .filter(|s| s.style == LineStyle::Bars)
        .collect();
    let mut xs: Vec<f64> = bars
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0))
        .filter(|x| x.is_finite())
        .collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let spacing = xs
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::INFINITY, f64::min);
    let spacing = if spacing.is_finite() {
        spacing
    } else {
        chart.x_range.map(|(a, b)| (b - a) * 0.5).unwrap_or(1.0)
    };
    (0.8 * spacing, bars.len().max(1) as f64)
}

/// Where bars start: 0, or on a log y axis the axis' bottom (its fixed
/// range, else a decade under the smallest positive value).
pub(crate) fn bar_base(chart: &LineChart) -> f64 {
    if !chart.log_y {
        return 0.0;
    }
    chart.y_range.map(|r| r.0).unwrap_or_else(|| {
        let lo = chart
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1))
            .filter(|v| *v > 0.0)
            .fold(f64::INFINITY, f64::min);
        if lo.is_finite() {
            lo / 10.0
        } else {
            1.0
        }
    })
}

/// The dash pattern of [`LineStyle::Dashed`]: pixels on, pixels off.
const DASH_PX: (f64, f64) = (10.0, 6.0);

/// A pixel point (f64, relative to the plotting area).
type Px = (f64, f64);

/// `a`-`b` clipped to the rectangle 0..w x 0..h (Liang-Barsky); `None`
/// when it lies outside.
fn clip_segment(a: Px, b: Px, w: f64, h: f64) -> Option<(Px, Px)> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (p, q) in [(-dx, a.0), (dx, w - a.0), (-dy, a.1), (dy, h - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    (t0 <= t1).then_some((
        (a.0 + t0 * dx, a.1 + t0 * dy),
        (a.0 + t1 * dx, a.1 + t1 * dy),
    ))
}

/// The pieces of a polyline to stroke: the whole line, or its dashes.
fn strokes(points: &[Px], dashed: bool) -> Vec<Vec<Px>> {
    if !dashed {
        return vec![points.to_vec()];
    }
    let mut out = Vec::new();
    let mut current: Vec<Px> = Vec::new();
    // Position within the pattern, and whether the pen is down.
    let (mut left, mut on) = (DASH_PX.0, true);
    for w in points.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        let mut t = 0.0;
        if on && current.is_empty() {
            current.push(a);
        }
        while len - t > left {
            t += left;
            let p = (a.0 + (b.0 - a.0) * t / len, a.1 + (b.1 - a.1) * t / len);
            if on {
                current.push(p);
                out.push(std::mem::take(&mut current));
                left = DASH_PX.1;
            } else {
                current.push(p);
                left = DASH_PX.0;
            }
            on = !on;
        }
        left -= len - t;
        if on {
            current.push(b);
        }
    }
    if current.len() >= 2 {
        out.push(current);
    }
    out
}

/// Strokes a polyline of pixel points onto the plotting area (`w` x `h`
/// pixels), clipped to it. Each segment is drawn on its own (a band of
/// the stroke width) with round joins, so a join can never reach past its
/// two points: plotters' thick paths are one mitred polygon, which at a
/// deep notch (a near-reversal of direction) or at two points on the same
/// pixel spikes far beyond the data.
fn stroke_polyline<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    points: &[Px],
    colour: RGBColor,
    width: u32,
    dashed: bool,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (w, h) = area.dim_in_pixel();
    let (w, h) = (w as f64, h as f64);
    let half = width as f64 / 2.0;
    let px = |p: Px| (p.0.round() as i32, p.1.round() as i32);
    let inside = |p: Px| p.0 >= 0.0 && p.0 <= w && p.1 >= 0.0 && p.1 <= h;
    for stroke in strokes(points, dashed) {
        for (i, seg) in stroke.windows(2).enumerate() {
            let Some((a, b)) = clip_segment(seg[0], seg[1], w, h) else {
                continue;
            };
            let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
            if width <= 1 || len < 1e-9 {
                area.draw(&PathElement::new(vec![px(a), px(b)], colour))?;
            } else {
                let (nx, ny) = (-(b.1 - a.1) / len * half, (b.0 - a.0) / len * half);
                let band = vec![
                    px((a.0 + nx, a.1 + ny)),
                    px((b.0 + nx, b.1 + ny)),
                    px((b.0 - nx, b.1 - ny)),
                    px((a.0 - nx, a.1 - ny)),
                ];
                area.draw(&Polygon::new(band, colour.filled()))?;
            }
            // A round join at the segment's far end, inside the plot.
            if width >= 2 && i + 2 < stroke.len() && inside(seg[1]) {
                let r = (half - 0.5).max(0.5).round() as i32;
                area.draw(&Circle::new(px(seg[1]), r, colour.filled()))?;
            }
        }
    }
    Ok(())
}

/// Draws the series of `chart`; those in `dashed` (series drawn on an
/// earlier one) dashed whatever their style.
pub(crate) fn draw_series_into<'a, DB: DrawingBackend + 'a, X, Y>(
    ctx: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    chart: &LineChart,
    dashed: &[usize],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let area = ctx.plotting_area().strip_coord_spec();
    let base = area.get_base_pixel();
    let bars = bar_layout(chart);
    let bar_from = bar_base(chart);
    for (i, s) in chart.series.iter().enumerate() {
        let color = s.colour_at(i);
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .copied()
            .filter(|(x, y)| {
                x.is_finite()
                    && y.is_finite()
                    && (!chart.log_x || *x > 0.0)
                    && (!chart.log_y || *y > 0.0)
            })
            .collect();
        // Pixel positions, relative to the plotting area, repeats dropped.
        let mut pixels: Vec<Px> = Vec::with_capacity(pts.len());
        for p in &pts {
            let (x, y) = ctx.backend_coord(p);
            let q = ((x - base.0) as f64, (y - base.1) as f64);
            if pixels.last() != Some(&q) {
                pixels.push(q);
            }
        }
        // A single point is drawn as a marker whatever the style: a line
        // through one point would draw nothing.
        let markers = matches!(s.style, LineStyle::Markers | LineStyle::LineMarkers)
            || (pixels.len() == 1 && s.style != LineStyle::Bars);
        if s.style == LineStyle::Bars {
            let k = chart.series[..i]
                .iter()
                .filter(|t| t.style == LineStyle::Bars)
                .count() as f64;
            let (group, n) = bars;
            let w = group / n;
            ctx.draw_series(pts.iter().map(|&(x, y)| {
                let x0 = x - group / 2.0 + k * w;
                Rectangle::new([(x0, bar_from), (x0 + w * 0.92, y)], color.filled())
            }))?;
        } else if s.style != LineStyle::Markers && pixels.len() >= 2 {
            let dashed = s.style == LineStyle::Dashed || dashed.contains(&i);
            stroke_polyline(&area, &pixels, color, s.width.max(1), dashed)?;
        }
        if markers {
            let (w, h) = area.dim_in_pixel();
            for p in pixels
                .iter()
                .filter(|p| p.0 >= 0.0 && p.1 >= 0.0 && p.0 <= w as f64 && p.1 <= h as f64)
            {
                area.draw(&Circle::new((p.0 as i32, p.1 as i32), 3, color.filled()))?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::chart::{write_line_chart, PALETTE};

    fn draw(chart: &LineChart) -> image::RgbImage {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("chart.png");
        write_line_chart(chart, &path).unwrap();
        image::open(&path).unwrap().to_rgb8()
    }

    /// The topmost and bottommost rows holding a pixel of `colour`.
    fn rows_of(img: &image::RgbImage, colour: RGBColor) -> Option<(u32, u32)> {
        img.enumerate_pixels()
            .filter(|(_, _, p)| p.0 == [colour.0, colour.1, colour.2])
            .fold(None, |acc, (_, y, _)| match acc {
                None => Some((y, y)),
                Some((a, b)) => Some((a.min(y), b.max(y))),
            })
    }

    /// A gain with deep notches every 2.9 Hz, sampled at 0.1 Hz as the
    /// Welch estimate is: the notch bins fall to 1e-3 of the peaks.
    fn notched() -> Vec<(f64, f64)> {
        (1..=300)
            .map(|i| {
                let f = i as f64 * 0.1;
                (
                    f,
                    100.0 * (std::f64::consts::PI * f / 2.9).sin().abs() + 0.1,
                )
            })
            .collect()
    }

    #[test]
    fn thick_lines_never_rise_above_the_data_at_deep_notches() {
        let pts = notched();
        let top = pts.iter().map(|p| p.1).fold(0.0, f64::max);
        for (log, width) in [(true, 2), (true, 3), (false, 2)] {
            let mut chart = LineChart::new("", "f (Hz)", "gain (-)");
            chart.log_x = log;
            chart.log_y = log;
            chart.x_range = Some((0.1, 30.0));
            chart.y_range = Some((0.05, 1000.0));
            let mut flat = chart.clone();
            chart.series.push(Series::new("", pts.clone()).width(width));
            flat.series
                .push(Series::new("", vec![(0.1, top), (30.0, top)]).width(1));
            let (data_top, _) = rows_of(&draw(&chart), PALETTE[0]).unwrap();
            let (max_row, _) = rows_of(&draw(&flat), PALETTE[0]).unwrap();
            // A stroke may reach half its width above the largest value.
            assert!(
                data_top + width / 2 + 1 >= max_row,
                "log {log}, width {width}: line drawn up to row {data_top}, \
                 the data's maximum is at row {max_row}"
            );
        }
    }
}
