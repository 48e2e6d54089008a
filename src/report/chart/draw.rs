//! One [`LineChart`] drawn into a drawing area: the title, the axes and
//! their mesh, the series, the notes and the legend, each placed by
//! [`super::layout`] from the measured text and the data's pixels.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::axes::{drawable_range, fitted_range, log_ticks, tick_label, FixedTicks};
use super::glyphs::{em_px, line_height_px, text_width_px};
use super::layout::{
    coincident, place_legend, place_note, title_layout, ChartLayout, LegendMetrics, Marks, Rect,
    MIN_TITLE_SIZE,
};
use super::raster::{bar_base, bar_layout, draw_series_into};
use super::{LineChart, LineStyle, Series, FONT};

/// The pixels of each series (finite points, positive on a log axis) and
/// of each bar, through the chart's coordinates.
fn marks<DB: DrawingBackend, X, Y>(
    ctx: &ChartContext<'_, DB, Cartesian2d<X, Y>>,
    chart: &LineChart,
) -> Marks
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let keep = |(x, y): &(f64, f64)| {
        x.is_finite() && y.is_finite() && (!chart.log_x || *x > 0.0) && (!chart.log_y || *y > 0.0)
    };
    let px = |p: &(f64, f64)| {
        let (x, y) = ctx.backend_coord(p);
        (x as f64, y as f64)
    };
    let (group, n) = bar_layout(chart);
    let base = bar_base(chart);
    let mut out = Marks::default();
    let mut k = 0.0;
    for s in &chart.series {
        if s.style == LineStyle::Bars {
            let w = group / n;
            for &(x, y) in s.points.iter().filter(|p| keep(p)) {
                let x0 = x - group / 2.0 + k * w;
                let (a, b) = (px(&(x0, base)), px(&(x0 + w * 0.92, y)));
                out.bars.push(Rect {
                    x0: a.0.min(b.0),
                    y0: a.1.min(b.1),
                    x1: a.0.max(b.0),
                    y1: a.1.max(b.1),
                });
            }
            k += 1.0;
            out.series.push(Vec::new());
        } else {
            out.series
                .push(s.points.iter().filter(|p| keep(p)).map(px).collect());
        }
    }
    out
}

/// The plotting area's pixels.
fn plot_rect<DB: DrawingBackend, CT: CoordTranslate>(ctx: &ChartContext<'_, DB, CT>) -> Rect {
    let (xr, yr) = ctx.plotting_area().get_pixel_range();
    Rect {
        x0: xr.start as f64,
        y0: yr.start as f64,
        x1: xr.end as f64,
        y1: yr.end as f64,
    }
}

/// The legend's lines: each labelled series' label, and for one drawn
/// dashed on another, which.
fn legend_entries(chart: &LineChart, coincident: &[(usize, usize)]) -> Vec<(usize, String)> {
    chart
        .series
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.label.is_empty())
        .map(|(j, s)| {
            let on = coincident.iter().find(|(_, b)| *b == j).map(|(a, _)| *a);
            match on {
                Some(i) => (
                    j,
                    format!("{} (dashed: on {})", s.label, chart.series[i].label),
                ),
                None => (j, s.label.clone()),
            }
        })
        .collect()
}

/// A legend key at (x, y) (its left end, mid-height), `key` px wide.
fn draw_key<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &Series,
    colour: RGBColor,
    dashed: bool,
    (x, y): (i32, i32),
    key: i32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let line = ShapeStyle::from(&colour).stroke_width(s.width.max(1));
    match s.style {
        LineStyle::Bars => root.draw(&Rectangle::new(
            [(x + 5, y - 7), (x + 19, y + 7)],
            colour.filled(),
        )),
        LineStyle::Markers => root.draw(&Circle::new((x + key / 2, y), 4, colour.filled())),
        _ if dashed => {
            root.draw(&PathElement::new(vec![(x, y), (x + 10, y)], line))?;
            root.draw(&PathElement::new(vec![(x + 16, y), (x + key, y)], line))
        }
        _ => {
            root.draw(&PathElement::new(vec![(x, y), (x + key, y)], line))?;
            if s.style == LineStyle::LineMarkers {
                root.draw(&Circle::new((x + key / 2, y), 3, colour.filled()))?;
            }
            Ok(())
        }
    }
}

/// Draws `chart` into `area` and says where its parts went; `min_right_px`
/// are kept free right of the plot (so that the plots of a column line up
/// when one of them has its legend beside it).
pub(crate) fn draw_chart<DB: DrawingBackend>(
    chart: &LineChart,
    area: &DrawingArea<DB, Shift>,
    min_right_px: u32,
) -> Result<ChartLayout, String> {
    let e = |e: &dyn std::fmt::Display| e.to_string();
    let range = |values: Vec<f64>, fixed: Option<(f64, f64)>, log: bool| {
        let r = fixed
            .or_else(|| fitted_range(values.into_iter(), log))
            .unwrap_or((0.0, 1.0));
        drawable_range(r, log)
    };
    let all = |f: fn(&(f64, f64)) -> f64| -> Vec<f64> {
        chart
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(f))
            .collect()
    };
    let x_range = range(all(|p| p.0), chart.x_range, chart.log_x);
    let y_range = range(all(|p| p.1), chart.y_range, chart.log_y);
    let (w, h) = area.dim_in_pixel();
    let (area_x, area_y) = area.get_base_pixel();
    // Tick and axis labels sized by the panel's width too, so that the
    // short panels of a stack (a coherence under its FRF) keep the same
    // label areas, and their plots line up with the tall ones.
    let label_size = (h.max(w * 13 / 20) as f64 * 0.035)
        .clamp(15.0, 24.0)
        .floor();
    // The title: larger than the labels, on two lines rather than small.
    let wanted = (h as f64 * 0.045)
        .max(label_size * 1.15)
        .clamp(MIN_TITLE_SIZE, 30.0)
        .floor();
    let (title_size, title_lines) = title_layout(&chart.title, wanted, w as f64 - 24.0);
    let title_row = line_height_px(title_size);
    let band = if chart.title.is_empty() {
        6
    } else {
        (8.0 + title_row * title_lines.len() as f64).ceil() as u32
    };
    let title_font = TextStyle::from((FONT, title_size).into_font())
        .pos(Pos::new(HPos::Center, VPos::Top))
        .color(&BLACK);
    for (k, line) in title_lines.iter().enumerate() {
        let y = 6 + (k as f64 * title_row) as i32;
        area.draw_text(line, &title_font, (w as i32 / 2, y))
            .map_err(|x| e(&x))?;
    }
    let (_, body_all) = area.split_vertically(band);
    let (bw, bh) = body_all.dim_in_pixel();
    let min_right_px = min_right_px.min(bw / 2);
    let (body, _) = body_all.split_horizontally(bw - min_right_px);
    // For a drawing of geometry, y widened so that one data unit is the
    // same number of pixels on both axes of the plot as built.
    let aspect = |plot: &Rect| -> (f64, f64) {
        if !(chart.equal_aspect && !chart.log_x && !chart.log_y) {
            return y_range;
        }
        let needed = (x_range.1 - x_range.0) * plot.height().max(1.0) / plot.width().max(1.0);
        let have = y_range.1 - y_range.0;
        if needed > have {
            let mid = 0.5 * (y_range.0 + y_range.1);
            (mid - needed / 2.0, mid + needed / 2.0)
        } else {
            y_range
        }
    };
    // About one y tick label per 45 px of height (plotters' 10 at most).
    let y_labels = (h as usize / 45).clamp(3, 10);
    let metrics = LegendMetrics::at(label_size);
    let note_font = (FONT, label_size).into_font().color(&RGBColor(50, 50, 50));
    // A chart context on `$on`, built twice: once to learn the plot's
    // pixels (building draws nothing), then with y fitted to them.
    macro_rules! build {
        ($on:expr, $mx:expr, $my:expr) => {{
            let trial = ChartBuilder::on($on)
                .margin(12)
                .x_label_area_size(label_size as u32 * 3)
                .y_label_area_size(label_size as u32 * 4)
                .build_cartesian_2d($mx(x_range), $my(y_range))
                .map_err(|x| e(&x))?;
            let yr = aspect(&plot_rect(&trial));
            ChartBuilder::on($on)
                .margin(12)
                .x_label_area_size(label_size as u32 * 3)
                .y_label_area_size(label_size as u32 * 4)
                .build_cartesian_2d($mx(x_range), $my(yr))
                .map_err(|x| e(&x))?
        }};
    }
    macro_rules! finish {
        ($xs:expr, $ys:expr) => {{
            let (mx, my) = ($xs, $ys);
            let first = build!(&body, mx, my);
            let mut m = marks(&first, chart);
            let coincident = coincident(chart, &m.series);
            let entries = legend_entries(chart, &coincident);
            let texts: Vec<String> = entries.iter().map(|x| x.1.clone()).collect();
            let size = metrics.size(&texts, label_size);
            // Notes first, beside the lines they name.
            let plot = plot_rect(&first);
            // A note's ink: from its capitals' top to its descenders, an em.
            let note_h = 1.02 * em_px(label_size);
            let mut note_boxes = Vec::new();
            for n in &chart.notes {
                let (x, y) = first.backend_coord(&(n.x, n.y));
                let r = place_note(
                    (x as f64, y as f64),
                    text_width_px(&n.text, label_size) + 4.0,
                    note_h,
                    &plot,
                    &m,
                );
                m.notes.push(r);
                note_boxes.push(r);
            }
            let inside = if entries.is_empty() {
                None
            } else {
                place_legend(size, &plot, chart.legend, &m)
            };
            // No free corner: beside the plot when the legend is narrow,
            // else under it.
            let beside = (size.0 + 24.0) <= 0.38 * w as f64;
            let split;
            let (ctx, m, legend, outside) = match inside {
                Some(r) => (first, m, Some(r), false),
                None if entries.is_empty() => (first, m, None, false),
                None => {
                    split = if beside {
                        body_all.split_horizontally(bw - (size.0 as u32 + 12).max(min_right_px))
                    } else {
                        body.split_vertically(bh - (size.1 as u32 + 8))
                    };
                    let ctx = build!(&split.0, mx, my);
                    let mut m2 = marks(&ctx, chart);
                    let plot = plot_rect(&ctx);
                    note_boxes.clear();
                    for n in &chart.notes {
                        let (x, y) = ctx.backend_coord(&(n.x, n.y));
                        let r = place_note(
                            (x as f64, y as f64),
                            text_width_px(&n.text, label_size) + 4.0,
                            note_h,
                            &plot,
                            &m2,
                        );
                        m2.notes.push(r);
                        note_boxes.push(r);
                    }
                    let (ox, oy) = split.1.get_base_pixel();
                    let r = if beside {
                        Rect::new(ox as f64, plot.y0, size.0, size.1)
                    } else {
                        let x = plot.x0 + (plot.width() - size.0).max(0.0) / 2.0;
                        Rect::new(x, oy as f64, size.0, size.1)
                    };
                    (ctx, m2, Some(r), true)
                }
            };
            let mut ctx = ctx;
            ctx.configure_mesh()
                .y_labels(y_labels)
                .x_label_formatter(&|v| tick_label(*v))
                .y_label_formatter(&|v| tick_label(*v))
                .x_desc(&chart.x_label)
                .y_desc(&chart.y_label)
                .label_style((FONT, label_size))
                .axis_desc_style((FONT, label_size))
                .light_line_style(RGBColor(235, 235, 235))
                .bold_line_style(RGBColor(205, 205, 205))
                .draw()
                .map_err(|x| e(&x))?;
            let dashed: Vec<usize> = coincident.iter().map(|c| c.1).collect();
            draw_series_into(&mut ctx, chart, &dashed).map_err(|x| e(&x))?;
            let plot = plot_rect(&ctx);
            (
                ctx, m, legend, outside, coincident, entries, note_boxes, plot,
            )
        }};
    }
    // Log axes get their ticks at the decades (see [`log_ticks`]).
    let log = |(a, b): (f64, f64)| {
        let (bold, light) = log_ticks(a, b);
        (a..b)
            .log_scale()
            .with_key_points(bold)
            .with_light_points(light)
    };
    let linear = |(a, b): (f64, f64)| a..b;
    // The coordinate types differ per axis kind: each arm draws the chart
    // and drops its context, keeping what the legend and notes need.
    macro_rules! done {
        ($t:expr) => {{
            let (_, m, legend, outside, coincident, entries, notes, plot) = $t;
            (m, legend, outside, coincident, entries, notes, plot)
        }};
    }
    let (marks, legend, legend_outside, coincident, entries, note_boxes, plot) =
        match (chart.log_x, chart.log_y) {
            (false, false) if chart.x_ticks.is_some() => {
                let ticks = chart.x_ticks.clone().unwrap_or_default();
                let fixed = |(a, b): (f64, f64)| FixedTicks::new(a..b, ticks.clone());
                done!(finish!(fixed, linear))
            }
            (false, true) if chart.x_ticks.is_some() => {
                let ticks = chart.x_ticks.clone().unwrap_or_default();
                let fixed = |(a, b): (f64, f64)| FixedTicks::new(a..b, ticks.clone());
                done!(finish!(fixed, log))
            }
            (false, false) => done!(finish!(linear, linear)),
            (true, false) => done!(finish!(log, linear)),
            (false, true) => done!(finish!(linear, log)),
            (true, true) => done!(finish!(log, log)),
        };
    // Notes, on a light box so that a grid line under them does not cut
    // the letters.
    let at = |r: &Rect| ((r.x0 - area_x as f64) as i32, (r.y0 - area_y as f64) as i32);
    for (n, r) in chart.notes.iter().zip(&note_boxes) {
        let (x, y) = at(r);
        area.draw(&Rectangle::new(
            [(x, y), (x + r.width() as i32, y + r.height() as i32)],
            WHITE.mix(0.75).filled(),
        ))
        .map_err(|x| e(&x))?;
        area.draw_text(&n.text, &note_font, (x + 2, y))
            .map_err(|x| e(&x))?;
    }
    if let Some(r) = &legend {
        let (x, y) = at(r);
        let (bw, bh) = (r.width() as i32, r.height() as i32);
        area.draw(&Rectangle::new(
            [(x, y), (x + bw, y + bh)],
            WHITE.mix(0.9).filled(),
        ))
        .map_err(|x| e(&x))?;
        area.draw(&Rectangle::new(
            [(x, y), (x + bw, y + bh)],
            RGBColor(160, 160, 160).stroke_width(1),
        ))
        .map_err(|x| e(&x))?;
        let text = TextStyle::from((FONT, label_size).into_font())
            .pos(Pos::new(HPos::Left, VPos::Center))
            .color(&BLACK);
        for (k, (j, label)) in entries.iter().enumerate() {
            let s = &chart.series[*j];
            let yc = y + (metrics.pad + metrics.row * (k as f64 + 0.5)) as i32;
            let xk = x + metrics.pad as i32;
            let colour = s.colour_at(*j);
            let dashed = s.style == LineStyle::Dashed || coincident.iter().any(|c| c.1 == *j);
            draw_key(area, s, colour, dashed, (xk, yc), metrics.key as i32).map_err(|x| e(&x))?;
            area.draw_text(label, &text, (xk + (metrics.key + metrics.gap) as i32, yc))
                .map_err(|x| e(&x))?;
        }
    }
    let right_px = if legend_outside && legend.is_some_and(|r| r.y0 < plot.y1) {
        (area_x as f64 + w as f64 - plot.x1 - 12.0).max(0.0) as u32
    } else {
        min_right_px
    };
    Ok(ChartLayout {
        right_px,
        title_size,
        title_lines,
        label_size,
        plot,
        legend,
        legend_outside,
        marks,
        coincident,
    })
}
