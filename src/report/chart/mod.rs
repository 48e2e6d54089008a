//! PNG charts with an embedded font (Noto Sans), so that text renders on a
//! machine with no system fonts.
//!
//! Charts are described as data ([`LineChart`], [`Series`], [`Panels`],
//! [`heatmap::HeatMap`], together a [`Figure`]) by the report modules that own the
//! numbers, and drawn here. Files are written atomically.

pub mod axes;
mod draw;
pub mod glyphs;
pub mod heatmap;
pub mod layout;
pub mod linkage;
pub mod raster;
pub mod svg;

use std::path::Path;
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::io::{temp_path_for, IoError};
#[cfg(test)]
use axes::{drawable_range, fitted_range};
pub use axes::{log_ticks, tick_label, MIN_SPAN};
pub(crate) use draw::draw_chart;
use glyphs::Typeset;
use heatmap::HeatMap;
pub use layout::ChartLayout;

/// The font family name every chart uses.
pub const FONT: &str = "sans-serif";

static REGISTER_FONT: Once = Once::new();

/// Registers the embedded Noto Sans with plotters, once per process.
pub fn register_font() {
    REGISTER_FONT.call_once(|| {
        for style in [FontStyle::Normal, FontStyle::Bold] {
            // The embedded TTF is valid: a failure here is a build defect.
            plotters::style::register_font(FONT, style, ttf_noto_sans::REGULAR)
                .unwrap_or_else(|_| panic!("embedded Noto Sans font is invalid"));
        }
    });
}

/// A plotting failure.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    #[error(transparent)]
    Io(#[from] IoError),
    #[error("{path}: drawing failed: {message}")]
    Draw { path: String, message: String },
    #[error("{path}: nothing to plot ({what})")]
    Empty { path: String, what: String },
}

/// A qualitative palette (Tableau 10), readable on white.
pub const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LineStyle {
    Solid,
    Dashed,
    /// Points only (small filled circles).
    Markers,
    /// A line with a marker at each point.
    LineMarkers,
    /// A bar from 0 to each point's y. The bar series of a chart are
    /// grouped: at each x, side by side in series order, together 80 % of
    /// the smallest spacing of their x values.
    Bars,
}

/// One curve of a chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    /// Index into [`PALETTE`]; `None` = the series' position.
    pub color: Option<usize>,
    /// A colour of its own (e.g. of a ramp over many speeds), over `color`.
    pub rgb: Option<(u8, u8, u8)>,
    pub style: LineStyle,
    /// Stroke width in pixels.
    pub width: u32,
}

impl Series {
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.into(),
            points,
            color: None,
            rgb: None,
            style: LineStyle::Solid,
            width: 2,
        }
    }

    /// A colour outside the palette.
    pub fn rgb(mut self, rgb: (u8, u8, u8)) -> Self {
        self.rgb = Some(rgb);
        self
    }

    /// The colour drawn for the series at `index` of its chart.
    pub fn colour_at(&self, index: usize) -> RGBColor {
        match self.rgb {
            Some((r, g, b)) => RGBColor(r, g, b),
            None => PALETTE[self.color.unwrap_or(index) % PALETTE.len()],
        }
    }

    pub fn style(mut self, style: LineStyle) -> Self {
        self.style = style;
        self
    }

    pub fn color(mut self, index: usize) -> Self {
        self.color = Some(index);
        self
    }

    pub fn width(mut self, width: u32) -> Self {
        self.width = width;
        self
    }
}

/// Where the legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LegendPosition {
    UpperLeft,
    UpperRight,
    LowerLeft,
    LowerRight,
}

/// An x-y chart of one or more series. Labels carry their units,
/// e.g. `"travel (mm)"`.
#[derive(Debug, Clone)]
pub struct LineChart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    pub log_x: bool,
    pub log_y: bool,
    /// Fixed axis ranges; `None` = fitted to the data with a margin.
    pub x_range: Option<(f64, f64)>,
    pub y_range: Option<(f64, f64)>,
    pub legend: LegendPosition,
    /// Keep x and y at the same scale (for drawings of geometry).
    pub equal_aspect: bool,
    /// Text written into the plot at data positions (x, y): names of the
    /// parts of a drawing.
    pub notes: Vec<Note>,
    /// Labelled ticks on a linear x axis (e.g. at each speed of a bar
    /// chart); `None` = chosen by the axis.
    pub x_ticks: Option<Vec<f64>>,
}

/// A text in the plot, its top left corner at data position (x, y).
#[derive(Debug, Clone, PartialEq)]
pub struct Note {
    pub x: f64,
    pub y: f64,
    pub text: String,
}

impl LineChart {
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        LineChart {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: Vec::new(),
            log_x: false,
            log_y: false,
            x_range: None,
            y_range: None,
            legend: LegendPosition::UpperRight,
            equal_aspect: false,
            notes: Vec::new(),
            x_ticks: None,
        }
    }

    pub fn with_series(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    /// The y axis from 0 to `headroom` times the series' largest y (the
    /// room above them is the legend's).
    pub fn y_from_zero(&mut self, headroom: f64) {
        let top = self
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1))
            .fold(0.0, f64::max);
        self.y_range = Some((0.0, top * headroom));
    }
}

/// The spacing of groups of bars at the x values `xs`: their smallest
/// gap, or 20 (km/h: one speed) where there is none.
pub fn bar_spacing(xs: &[f64]) -> f64 {
    let spacing = xs
        .windows(2)
        .map(|w| (w[1] - w[0]).abs())
        .fold(f64::INFINITY, f64::min);
    if spacing.is_finite() && spacing > 0.0 {
        spacing
    } else {
        20.0
    }
}

/// An x range holding whole the groups of bars at `xs` (each 80 % of
/// their [`bar_spacing`] wide): 0.6 of the spacing beyond the first and
/// the last; `None` without an x.
pub fn bar_x_range(xs: &[f64]) -> Option<(f64, f64)> {
    let spacing = bar_spacing(xs);
    let (lo, hi) = xs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(*v), b.max(*v))
        });
    lo.is_finite()
        .then_some((lo - 0.6 * spacing, hi + 0.6 * spacing))
}

/// Default size of a single chart, in pixels.
pub const CHART_SIZE: (u32, u32) = (1000, 650);

/// Several charts in a grid of `columns` columns, drawn into one image of
/// `size_px` pixels.
#[derive(Debug, Clone)]
pub struct Panels {
    pub charts: Vec<LineChart>,
    pub columns: usize,
    pub size_px: (u32, u32),
}

/// Cells of stacked charts in a grid of `columns` columns, drawn into one
/// image of `size_px` pixels: e.g. per speed an FRF with its coherence
/// under it.
#[derive(Debug, Clone)]
pub struct Stacked {
    /// Cell by cell, each cell's charts top to bottom: cell `k` is
    /// `charts[k * heights.len()..(k + 1) * heights.len()]`.
    pub charts: Vec<LineChart>,
    /// The relative heights of the charts of a cell.
    pub heights: Vec<u32>,
    pub columns: usize,
    pub size_px: (u32, u32),
}

/// Everything that becomes one PNG.
#[derive(Debug, Clone)]
pub enum Figure {
    /// One chart of [`CHART_SIZE`].
    Chart(LineChart),
    Panels(Panels),
    Stacked(Stacked),
    HeatMap(HeatMap),
}

impl Figure {
    /// Draws the figure to a PNG at `path` (atomically).
    pub fn write(&self, path: &Path) -> Result<(), PlotError> {
        match self {
            Figure::Chart(c) => write_line_chart(c, path),
            Figure::Panels(p) => write_panels(&p.charts, p.columns, p.size_px, path),
            Figure::Stacked(s) => write_stacked(s, path),
            Figure::HeatMap(h) => heatmap::write_heatmap(h, path),
        }
    }

    /// The line charts drawn (one, each panel, or none for a heat map).
    pub fn charts(&self) -> &[LineChart] {
        match self {
            Figure::Chart(c) => std::slice::from_ref(c),
            Figure::Panels(p) => &p.charts,
            Figure::Stacked(s) => &s.charts,
            Figure::HeatMap(_) => &[],
        }
    }
}

/// Draws one chart to a PNG at `path`.
pub fn write_line_chart(chart: &LineChart, path: &Path) -> Result<(), PlotError> {
    write_panels(std::slice::from_ref(chart), 1, CHART_SIZE, path)
}

/// Draws several charts in a grid of `columns` columns into one PNG of
/// `size` pixels.
pub fn write_panels(
    charts: &[LineChart],
    columns: usize,
    size: (u32, u32),
    path: &Path,
) -> Result<(), PlotError> {
    write_stacked(
        &Stacked {
            charts: charts.to_vec(),
            heights: vec![1],
            columns,
            size_px: size,
        },
        path,
    )
}

/// Draws a [`Stacked`] figure to a PNG at `path` (atomically).
pub fn write_stacked(figure: &Stacked, path: &Path) -> Result<(), PlotError> {
    register_font();
    let name = path.display().to_string();
    if figure.charts.is_empty() {
        return Err(PlotError::Empty {
            path: name,
            what: "no charts".into(),
        });
    }
    let tmp = temp_path_for(path)?;
    {
        let root = Typeset {
            inner: BitMapBackend::new(&tmp, figure.size_px),
            raster: true,
        }
        .into_drawing_area();
        let right = column_alignment(figure).map_err(|m| PlotError::Draw {
            path: name.clone(),
            message: m,
        })?;
        draw_stacked(figure, &root, &right).map_err(|m| PlotError::Draw {
            path: name.clone(),
            message: m,
        })?;
    }
    tmp.persist(path)
        .map_err(|e| IoError::at(path, e.error))
        .map_err(PlotError::from)?;
    Ok(())
}

/// Where the parts of each chart of `figure` go (drawn into a discarded
/// SVG: the layout depends only on the measured text and the data).
pub fn stacked_layouts(figure: &Stacked) -> Result<Vec<ChartLayout>, PlotError> {
    register_font();
    let mut out = String::new();
    let root = Typeset {
        inner: SVGBackend::with_string(&mut out, figure.size_px),
        raster: false,
    }
    .into_drawing_area();
    let err = |m| PlotError::Draw {
        path: "<layout>".into(),
        message: m,
    };
    let right = column_alignment(figure).map_err(err)?;
    draw_stacked(figure, &root, &right).map_err(err)
}

/// Per chart of `figure`, the pixels to keep free right of its plot: the
/// most that any chart of its grid column needs for a legend beside its
/// plot, so that the plots of a column line up (found by a first layout
/// into a discarded SVG; none for a figure of one chart).
fn column_alignment(figure: &Stacked) -> Result<Vec<u32>, String> {
    let n = figure.charts.len();
    if n < 2 {
        return Ok(vec![0; n]);
    }
    let mut out = String::new();
    let root = Typeset {
        inner: SVGBackend::with_string(&mut out, figure.size_px),
        raster: false,
    }
    .into_drawing_area();
    let first = draw_stacked(figure, &root, &vec![0; n])?;
    let per_cell = figure.heights.len().max(1);
    let columns = figure.columns.max(1);
    let column = |k: usize| (k / per_cell) % columns;
    let mut need = vec![0u32; columns];
    for (k, l) in first.iter().enumerate() {
        need[column(k)] = need[column(k)].max(l.right_px);
    }
    Ok((0..n).map(|k| need[column(k)]).collect())
}

/// Draws `figure` onto `root`: a white background, then each chart in
/// its cell.
fn draw_stacked<DB: DrawingBackend>(
    figure: &Stacked,
    root: &DrawingArea<DB, Shift>,
    right_px: &[u32],
) -> Result<Vec<ChartLayout>, String> {
    let (charts, columns) = (&figure.charts, figure.columns);
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let columns = columns.max(1);
    let per_cell = figure.heights.len().max(1);
    let rows = charts.len().div_ceil(per_cell).div_ceil(columns);
    let total: u32 = figure.heights.iter().sum::<u32>().max(1);
    let mut areas = Vec::new();
    for cell in root.split_evenly((rows, columns)) {
        if per_cell == 1 {
            areas.push(cell);
            continue;
        }
        // Breakpoints between the cell's charts, in pixels.
        let h = cell.dim_in_pixel().1;
        let mut acc = 0;
        let breaks: Vec<i32> = figure.heights[..per_cell - 1]
            .iter()
            .map(|w| {
                acc += w;
                (h as u64 * acc as u64 / total as u64) as i32
            })
            .collect();
        areas.extend(cell.split_by_breakpoints([] as [i32; 0], breaks));
    }
    let mut layouts = Vec::new();
    for (k, (chart, area)) in charts.iter().zip(areas.iter()).enumerate() {
        layouts.push(draw_chart(
            chart,
            area,
            right_px.get(k).copied().unwrap_or(0),
        )?);
    }
    root.present().map_err(|e| e.to_string())?;
    Ok(layouts)
}

impl Figure {
    /// Where the parts of each line chart go, as [`write`](Figure::write)
    /// draws them (none for a heat map).
    pub fn layouts(&self) -> Result<Vec<ChartLayout>, PlotError> {
        match self {
            Figure::Chart(c) => stacked_layouts(&Stacked {
                charts: vec![c.clone()],
                heights: vec![1],
                columns: 1,
                size_px: CHART_SIZE,
            }),
            Figure::Panels(p) => stacked_layouts(&Stacked {
                charts: p.charts.clone(),
                heights: vec![1],
                columns: p.columns,
                size_px: p.size_px,
            }),
            Figure::Stacked(s) => stacked_layouts(s),
            Figure::HeatMap(_) => Ok(Vec::new()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Decodes a PNG written by [`write_line_chart`] into RGB pixels.
    fn draw_and_decode(chart: &LineChart) -> image::RgbImage {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("chart.png");
        write_line_chart(chart, &path).unwrap();
        assert_eq!(
            std::fs::read_dir(dir.path()).unwrap().count(),
            1,
            "no temporary file left"
        );
        image::open(&path).unwrap().to_rgb8()
    }

    /// Rows and columns of the pixels of exactly `colour`.
    fn pixels_of(img: &image::RgbImage, colour: RGBColor) -> Vec<(u32, u32)> {
        img.enumerate_pixels()
            .filter(|(_, _, p)| p.0 == [colour.0, colour.1, colour.2])
            .map(|(x, y, _)| (x, y))
            .collect()
    }

    fn median(mut v: Vec<u32>) -> u32 {
        v.sort_unstable();
        v[v.len() / 2]
    }

    #[test]
    fn written_png_shows_the_title_and_each_series_where_its_data_lie() {
        // Two horizontal lines on fixed axes: `low` at a quarter of the
        // height, `high` at three quarters, both across the whole width.
        let mut chart = LineChart::new("A title", "x (s)", "y (m)")
            .with_series(Series::new("low", vec![(0.0, 0.25), (1.0, 0.25)]))
            .with_series(
                Series::new("high", vec![(0.0, 0.75), (1.0, 0.75)]).style(LineStyle::Dashed),
            );
        chart.x_range = Some((0.0, 1.0));
        chart.y_range = Some((0.0, 1.0));
        let img = draw_and_decode(&chart);
        assert_eq!(img.dimensions(), CHART_SIZE);

        // The title band (above the plot) holds dark text pixels, centred.
        let dark: Vec<(u32, u32)> = img
            .enumerate_pixels()
            .filter(|(_, y, p)| *y < 40 && p.0.iter().all(|c| *c < 100))
            .map(|(x, y, _)| (x, y))
            .collect();
        assert!(
            dark.len() > 50,
            "title band blank: {} dark pixels",
            dark.len()
        );
        let mid = median(dark.iter().map(|p| p.0).collect()) as i64;
        assert!(
            (mid - CHART_SIZE.0 as i64 / 2).abs() < 80,
            "title centred, at {mid}"
        );

        // Each series in its palette colour, as a horizontal line.
        let low = pixels_of(&img, PALETTE[0]);
        let high = pixels_of(&img, PALETTE[1]);
        assert!(
            low.len() > 500 && high.len() > 300,
            "{} {}",
            low.len(),
            high.len()
        );
        let (low_y, high_y) = (
            median(low.iter().map(|p| p.1).collect()),
            median(high.iter().map(|p| p.1).collect()),
        );
        // y grows downwards: the 0.25 line lies below the 0.75 line, and the
        // plot's mid-height lies between them, halfway.
        assert!(
            low_y > high_y + 150,
            "low at row {low_y}, high at row {high_y}"
        );
        let gap = (low_y - high_y) as f64;
        let band = |v: &[(u32, u32)], row: u32| v.iter().filter(|p| p.1.abs_diff(row) <= 2).count();
        assert!(
            band(&low, low_y) as f64 > 0.9 * low.len() as f64 - 60.0,
            "low is one line"
        );
        // The solid line spans the plot's width (about 1000 - 12 - 84 - 12 px).
        let (x0, x1) = low
            .iter()
            .filter(|p| p.1.abs_diff(low_y) <= 2)
            .fold((u32::MAX, 0), |(a, b), p| (a.min(p.0), b.max(p.0)));
        assert!(x1 - x0 > 800, "low spans {x0}..{x1}");
        // The dashed line has gaps: fewer pixels per row than the solid one.
        assert!(band(&high, high_y) < band(&low, low_y));
        // Fixed y range 0..1: the two lines are half the plot height apart
        // (the image less the margins, 2 x 12 px, the title, about 30 px,
        // and the x label area, 3 x the 22 px label font).
        let plot_h = CHART_SIZE.1 as f64 - 12.0 * 2.0 - 30.0 - 3.0 * 22.0;
        assert!((gap / plot_h - 0.5).abs() < 0.1, "gap {gap} of {plot_h}");
    }

    #[test]
    fn figures_expose_their_charts() {
        let c = LineChart::new("t", "x (-)", "y (-)");
        assert_eq!(Figure::Chart(c.clone()).charts().len(), 1);
        let p = Figure::Panels(Panels {
            charts: vec![c.clone(), c],
            columns: 2,
            size_px: (200, 100),
        });
        assert_eq!(p.charts().len(), 2);
    }

    #[test]
    fn tick_labels_are_short_and_never_negative_zero() {
        assert_eq!(tick_label(-0.0), "0");
        assert_eq!(tick_label(-1.3e-17), "0");
        assert_eq!(tick_label(0.30000000000000004), "0.3");
        assert_eq!(tick_label(-0.0000001), "-1e-7");
        assert_eq!(tick_label(20.0), "20");
        assert_eq!(tick_label(0.0025), "0.0025");
    }

    #[test]
    fn tick_labels_are_rounded_before_formatting() {
        // Tick positions are sums of steps: 3 x 2e-4 is 6.000000000000001e-4
        // in binary, which printed as "6.000000000000001e-4".
        assert_eq!(tick_label(3.0 * 2e-4), "6e-4");
        assert_eq!(tick_label(6.0000000001e-4), "6e-4");
        assert_eq!(tick_label(0.1 + 0.2), "0.3");
        assert_eq!(tick_label(-2.9999999999), "-3");
        assert_eq!(tick_label(1.0e7 + 1e-3), "1e7");
        assert_eq!(tick_label(12.5), "12.5");
    }

    #[test]
    fn degenerate_ranges_get_a_minimum_span() {
        // One point, or a constant up to round-off: the axis is 5 % of the
        // value either side (at least 1e-3), not a span of 1e-16.
        assert_eq!(
            fitted_range([0.375].into_iter(), false),
            Some(axes::widened(0.375, 0.375))
        );
        let (lo, hi) = fitted_range([6e-4, 6e-4 + 1e-16].into_iter(), false).unwrap();
        assert!((lo - (6e-4 - 1e-3)).abs() < 1e-12 && (hi - (6e-4 + 1e-3)).abs() < 1e-12);
        let (lo, hi) = fitted_range([-30.0].into_iter(), false).unwrap();
        assert!((lo + 31.5).abs() < 1e-12 && (hi + 28.5).abs() < 1e-12);
        // A fixed range that collapsed (e.g. 0 .. 1.1 x 0) is widened too,
        // and a log range must be positive and increasing.
        assert_eq!(drawable_range((0.0, 0.0), false), (-1e-3, 1e-3));
        assert_eq!(drawable_range((5.0, 5.0), true), (0.5, 50.0));
        assert_eq!(drawable_range((0.2, 3.0), false), (0.2, 3.0));
        // A real, small variation keeps its range.
        assert_eq!(
            fitted_range([0.0, 0.01].into_iter(), false),
            Some((-0.0005, 0.0105))
        );
    }

    #[test]
    fn log_axes_label_each_decade_once() {
        let (bold, light) = log_ticks(0.1, 30.0);
        assert_eq!(bold, [0.1, 1.0, 10.0]);
        assert_eq!(light.len(), 9 + 9 + 3, "0.1..0.9, 1..9, 10, 20, 30");
        let labels: Vec<String> = bold.iter().map(|v| tick_label(*v)).collect();
        assert_eq!(labels, ["0.1", "1", "10"]);
        assert_eq!(log_ticks(0.05, 1200.0).0, [0.1, 1.0, 10.0, 100.0, 1000.0]);
        // Less than two decades: 1, 2 and 5 times the decade.
        assert_eq!(log_ticks(0.15, 0.9).0, [0.2, 0.5]);
    }

    #[test]
    fn a_one_point_series_is_drawn_as_a_marker() {
        let chart = LineChart::new("one point", "x (mm)", "y (deg)")
            .with_series(Series::new("p", vec![(-30.0, 0.375)]));
        let img = draw_and_decode(&chart);
        let dots = pixels_of(&img, PALETTE[0]);
        // The legend key (22 x 2 px) and a marker of radius 3 (about 29 px).
        assert!(dots.len() > 44 + 20, "{} pixels", dots.len());
        // The marker sits mid-plot: the axis is centred on the point.
        // (the legend is in the upper right corner, the marker mid-width).
        let rows: Vec<u32> = dots
            .iter()
            .filter(|p| p.0 > 400 && p.0 < 700)
            .map(|p| p.1)
            .collect();
        assert!(!rows.is_empty(), "no marker mid-width");
        let mid = median(rows) as f64;
        let plot_mid = 12.0 + 30.0 + (CHART_SIZE.1 as f64 - 24.0 - 30.0 - 66.0) / 2.0;
        assert!(
            (mid - plot_mid).abs() < 25.0,
            "marker at row {mid}, plot mid {plot_mid}"
        );
    }

    #[test]
    fn log_axis_range_ignores_non_positive() {
        let r = fitted_range([0.0, -1.0, 1.0, 100.0].into_iter(), true).unwrap();
        assert!(r.0 > 0.0 && r.0 < 1.0 && r.1 > 100.0);
    }
}
