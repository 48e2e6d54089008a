//! PNG charts with an embedded font (Noto Sans), so that text renders on a
//! machine with no system fonts.
//!
//! Charts are described as data ([`LineChart`], [`Series`], [`Panels`],
//! [`heatmap::HeatMap`], together a [`Figure`]) by the report modules that own the
//! numbers, and drawn here. Files are written atomically.

pub mod heatmap;
pub mod linkage;

use std::path::Path;
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::io::{temp_path_for, IoError};
use heatmap::HeatMap;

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
}

/// One curve of a chart.
#[derive(Debug, Clone)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    /// Index into [`PALETTE`]; `None` = the series' position.
    pub color: Option<usize>,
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
            style: LineStyle::Solid,
            width: 2,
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
        }
    }

    pub fn with_series(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }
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

/// Everything that becomes one PNG.
#[derive(Debug, Clone)]
pub enum Figure {
    /// One chart of [`CHART_SIZE`].
    Chart(LineChart),
    Panels(Panels),
    HeatMap(HeatMap),
}

impl Figure {
    /// Draws the figure to a PNG at `path` (atomically).
    pub fn write(&self, path: &Path) -> Result<(), PlotError> {
        match self {
            Figure::Chart(c) => write_line_chart(c, path),
            Figure::Panels(p) => write_panels(&p.charts, p.columns, p.size_px, path),
            Figure::HeatMap(h) => heatmap::write_heatmap(h, path),
        }
    }

    /// The line charts drawn (one, each panel, or none for a heat map).
    pub fn charts(&self) -> &[LineChart] {
        match self {
            Figure::Chart(c) => std::slice::from_ref(c),
            Figure::Panels(p) => &p.charts,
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
    register_font();
    let name = path.display().to_string();
    if charts.is_empty() {
        return Err(PlotError::Empty {
            path: name,
            what: "no charts".into(),
        });
    }
    let tmp = temp_path_for(path)?;
    {
        let root = BitMapBackend::new(&tmp, size).into_drawing_area();
        let draw_err = |e: &dyn std::fmt::Display| PlotError::Draw {
            path: name.clone(),
            message: e.to_string(),
        };
        root.fill(&WHITE).map_err(|e| draw_err(&e))?;
        let columns = columns.max(1);
        let rows = charts.len().div_ceil(columns);
        let areas = root.split_evenly((rows, columns));
        for (chart, area) in charts.iter().zip(areas.iter()) {
            draw_chart(chart, area).map_err(|m| PlotError::Draw {
                path: name.clone(),
                message: m,
            })?;
        }
        root.present().map_err(|e| draw_err(&e))?;
    }
    tmp.persist(path)
        .map_err(|e| IoError::at(path, e.error))
        .map_err(PlotError::from)?;
    Ok(())
}

/// The data range of all series along one axis, padded by 5 %; positive
/// values only on a log axis.
fn fitted_range(values: impl Iterator<Item = f64>, log: bool) -> Option<(f64, f64)> {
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
    let span = hi - lo;
    let pad = if span > 0.0 {
        span * 0.05
    } else {
        (lo.abs() * 0.05).max(1e-3)
    };
    Some((lo - pad, hi + pad))
}

/// An axis tick label: at most six decimals, trailing zeros dropped, no
/// "-0" (tick positions like -1e-17 are round-off of 0); scientific
/// notation for other very small or large magnitudes.
pub fn tick_label(v: f64) -> String {
    let a = v.abs();
    if a < 1e-9 {
        return "0".to_string();
    }
    if !(1e-3..1e6).contains(&a) {
        let s = format!("{v:e}");
        return s;
    }
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" || s.is_empty() {
        "0".to_string()
    } else {
        s.to_string()
    }
}

fn draw_chart(chart: &LineChart, area: &DrawingArea<BitMapBackend, Shift>) -> Result<(), String> {
    let x_range = chart
        .x_range
        .or_else(|| {
            fitted_range(
                chart
                    .series
                    .iter()
                    .flat_map(|s| s.points.iter().map(|p| p.0)),
                chart.log_x,
            )
        })
        .unwrap_or((0.0, 1.0));
    let mut y_range = chart
        .y_range
        .or_else(|| {
            fitted_range(
                chart
                    .series
                    .iter()
                    .flat_map(|s| s.points.iter().map(|p| p.1)),
                chart.log_y,
            )
        })
        .unwrap_or((0.0, 1.0));
    let (w, h) = area.dim_in_pixel();
    if chart.equal_aspect && !chart.log_x && !chart.log_y {
        // Widen y so that one data unit is the same number of pixels on both axes.
        let plot_w = (w as f64 - 110.0).max(1.0);
        let plot_h = (h as f64 - 110.0).max(1.0);
        let needed = (x_range.1 - x_range.0) * plot_h / plot_w;
        let have = y_range.1 - y_range.0;
        if needed > have {
            let mid = 0.5 * (y_range.0 + y_range.1);
            y_range = (mid - needed / 2.0, mid + needed / 2.0);
        }
    }
    let title_size = (h as f64 * 0.045).clamp(18.0, 30.0) as u32;
    let label_size = (h as f64 * 0.035).clamp(15.0, 24.0) as u32;
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(&chart.title, (FONT, title_size).into_font())
        .margin(12)
        .x_label_area_size(label_size * 3)
        .y_label_area_size(label_size * 4);
    let e = |e: &dyn std::fmt::Display| e.to_string();
    macro_rules! finish {
        ($ctx:expr) => {{
            let mut ctx = $ctx;
            ctx.configure_mesh()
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
            draw_series_into(&mut ctx, chart).map_err(|x| e(&x))?;
            if chart.series.iter().any(|s| !s.label.is_empty()) {
                let pos = match chart.legend {
                    LegendPosition::UpperLeft => SeriesLabelPosition::UpperLeft,
                    LegendPosition::UpperRight => SeriesLabelPosition::UpperRight,
                    LegendPosition::LowerLeft => SeriesLabelPosition::LowerLeft,
                    LegendPosition::LowerRight => SeriesLabelPosition::LowerRight,
                };
                ctx.configure_series_labels()
                    .position(pos)
                    .background_style(WHITE.mix(0.85))
                    .border_style(RGBColor(160, 160, 160))
                    .label_font((FONT, label_size))
                    .draw()
                    .map_err(|x| e(&x))?;
            }
        }};
    }
    let (x0, x1) = x_range;
    let (y0, y1) = y_range;
    match (chart.log_x, chart.log_y) {
        (false, false) => finish!(builder
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|x| e(&x))?),
        (true, false) => finish!(builder
            .build_cartesian_2d((x0..x1).log_scale(), y0..y1)
            .map_err(|x| e(&x))?),
        (false, true) => finish!(builder
            .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
            .map_err(|x| e(&x))?),
        (true, true) => finish!(builder
            .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
            .map_err(|x| e(&x))?),
    }
    Ok(())
}

fn draw_series_into<'a, X, Y>(
    ctx: &mut ChartContext<'a, BitMapBackend<'a>, Cartesian2d<X, Y>>,
    chart: &LineChart,
) -> Result<(), DrawingAreaErrorKind<<BitMapBackend<'a> as DrawingBackend>::ErrorType>>
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    for (i, s) in chart.series.iter().enumerate() {
        let color = PALETTE[s.color.unwrap_or(i) % PALETTE.len()];
        let stroke = ShapeStyle::from(&color).stroke_width(s.width.max(1));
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
        if s.style == LineStyle::LineMarkers {
            ctx.draw_series(pts.iter().map(|p| Circle::new(*p, 3, color.filled())))?;
        }
        let anno = match s.style {
            LineStyle::Solid | LineStyle::LineMarkers => {
                ctx.draw_series(LineSeries::new(pts.clone(), stroke))?
            }
            LineStyle::Dashed => {
                ctx.draw_series(DashedLineSeries::new(pts.clone(), 10, 6, stroke))?
            }
            LineStyle::Markers => {
                ctx.draw_series(pts.iter().map(|p| Circle::new(*p, 3, color.filled())))?
            }
        };
        if !s.label.is_empty() {
            let w = s.width.max(1);
            let marker = s.style == LineStyle::Markers;
            anno.label(s.label.clone()).legend(move |(x, y)| {
                let line_style = if marker {
                    ShapeStyle::from(&color).stroke_width(0)
                } else {
                    ShapeStyle::from(&color).stroke_width(w)
                };
                let radius = if marker { 4 } else { 0 };
                EmptyElement::at((x, y))
                    + PathElement::new(vec![(0, 0), (22, 0)], line_style)
                    + Circle::new((11, 0), radius, color.filled())
            });
        }
    }
    Ok(())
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
    fn log_axis_range_ignores_non_positive() {
        let r = fitted_range([0.0, -1.0, 1.0, 100.0].into_iter(), true).unwrap();
        assert!(r.0 > 0.0 && r.0 < 1.0 && r.1 > 100.0);
    }
}
