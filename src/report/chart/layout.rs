//! Where a chart's text goes, decided from the text's measured size
//! ([`super::glyphs`]) and the data's pixels: the title (sized to the
//! panel, on two lines when one does not fit), the legend (in a corner of
//! the plot that no data crosses, else beside or under the plot), the
//! notes (beside, not over, the lines they name), and which series lie on
//! top of one another.

use super::glyphs::{line_height_px, text_width_px};
use super::{LegendPosition, LineChart, LineStyle};

/// A pixel point, in the backend's coordinates.
pub type Px = (f64, f64);

/// A pixel rectangle: left, top, right, bottom.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rect {
    pub x0: f64,
    pub y0: f64,
    pub x1: f64,
    pub y1: f64,
}

impl Rect {
    pub fn new(x0: f64, y0: f64, w: f64, h: f64) -> Rect {
        Rect {
            x0,
            y0,
            x1: x0 + w,
            y1: y0 + h,
        }
    }
    pub fn width(&self) -> f64 {
        self.x1 - self.x0
    }
    pub fn height(&self) -> f64 {
        self.y1 - self.y0
    }
    pub fn contains(&self, p: Px) -> bool {
        p.0 >= self.x0 && p.0 <= self.x1 && p.1 >= self.y0 && p.1 <= self.y1
    }
    pub fn inflate(&self, d: f64) -> Rect {
        Rect {
            x0: self.x0 - d,
            y0: self.y0 - d,
            x1: self.x1 + d,
            y1: self.y1 + d,
        }
    }
    pub fn overlaps(&self, o: &Rect) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }
    /// Whether the segment `a`-`b` crosses or lies in the rectangle
    /// (Liang-Barsky).
    pub fn meets_segment(&self, a: Px, b: Px) -> bool {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
        for (p, q) in [
            (-dx, a.0 - self.x0),
            (dx, self.x1 - a.0),
            (-dy, a.1 - self.y0),
            (dy, self.y1 - a.1),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return false;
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
        t0 <= t1
    }
}

/// What a chart's drawing occupies in pixels: each series' points (as
/// drawn, in series order), the bars and the notes' boxes.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Marks {
    pub series: Vec<Vec<Px>>,
    pub bars: Vec<Rect>,
    pub notes: Vec<Rect>,
}

impl Marks {
    /// How many marks `r` touches: segments and lone points of the series,
    /// bars and notes.
    pub fn hits(&self, r: &Rect) -> usize {
        let mut n = 0;
        for s in &self.series {
            if s.len() == 1 {
                n += r.contains(s[0]) as usize;
            }
            n += s.windows(2).filter(|w| r.meets_segment(w[0], w[1])).count();
        }
        n + self.bars.iter().filter(|b| b.overlaps(r)).count()
            + self.notes.iter().filter(|b| b.overlaps(r)).count()
    }
}

/// Where a chart's parts went, in the backend's pixels: what the tests
/// assert (the legend clear of the data, the title's size).
#[derive(Debug, Clone, PartialEq)]
pub struct ChartLayout {
    /// The title's plotters size (an em of size / 1.24 px) and its lines.
    pub title_size: f64,
    pub title_lines: Vec<String>,
    /// The tick and axis labels' size.
    pub label_size: f64,
    /// The plotting area (inside the axes).
    pub plot: Rect,
    pub legend: Option<Rect>,
    /// The legend is beside or under the plot, not in it.
    pub legend_outside: bool,
    pub marks: Marks,
    /// Pixels kept free right of the plot (the legend beside it, or room
    /// to line up with such a chart).
    pub right_px: u32,
    /// (i, j): series j lies on series i (within [`COINCIDE_PX`] at every
    /// point), so j is drawn dashed and its legend entry says so.
    pub coincident: Vec<(usize, usize)>,
}

/// The smallest title size, and the size of a title relative to the labels.
pub const MIN_TITLE_SIZE: f64 = 18.0;

/// The title's size and lines for a panel `width` px wide: `wanted` on one
/// line if it fits; else on two lines split at the space that balances
/// them (after a ':' or ',' where one is near), shrunk only if the longer
/// line still does not fit.
pub fn title_layout(title: &str, wanted: f64, width: f64) -> (f64, Vec<String>) {
    if title.is_empty() || text_width_px(title, wanted) <= width {
        return (wanted, vec![title.to_string()]);
    }
    let spaces: Vec<usize> = title.match_indices(' ').map(|(i, _)| i).collect();
    let best = spaces
        .iter()
        .map(|&i| {
            let (a, b) = (title[..i].trim_end(), title[i..].trim_start());
            let longer = text_width_px(a, wanted).max(text_width_px(b, wanted));
            // A break after punctuation reads better: worth 8 % of width.
            let after_punct = a.ends_with(':') || a.ends_with(',');
            let cost = longer * if after_punct { 0.92 } else { 1.0 };
            (cost, longer, a.to_string(), b.to_string())
        })
        .min_by(|p, q| p.0.total_cmp(&q.0));
    match best {
        Some((_, longer, a, b)) => {
            let size = if longer <= width {
                wanted
            } else {
                wanted * width / longer
            };
            (size, vec![a, b])
        }
        None => (
            wanted * width / text_width_px(title, wanted),
            vec![title.to_string()],
        ),
    }
}

/// The legend's measures at label size `size`: padding, key width, gap
/// between key and text, row height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegendMetrics {
    pub pad: f64,
    pub key: f64,
    pub gap: f64,
    pub row: f64,
}

impl LegendMetrics {
    pub fn at(size: f64) -> LegendMetrics {
        LegendMetrics {
            pad: 8.0,
            key: 26.0,
            gap: 8.0,
            row: line_height_px(size) * 1.05,
        }
    }

    /// The box's width and height for these lines of text.
    pub fn size(&self, labels: &[String], size: f64) -> (f64, f64) {
        let text = labels
            .iter()
            .map(|l| text_width_px(l, size))
            .fold(0.0, f64::max);
        (
            (2.0 * self.pad + self.key + self.gap + text).ceil(),
            (2.0 * self.pad + self.row * labels.len() as f64).ceil(),
        )
    }
}

/// The legend's box inside `plot`: the `preferred` corner if no mark is
/// under it, else the first free one of the other corners, then the top and
/// bottom middles; `None` when every place covers data.
pub fn place_legend(
    size: (f64, f64),
    plot: &Rect,
    preferred: LegendPosition,
    marks: &Marks,
) -> Option<Rect> {
    let inset = 8.0;
    let (w, h) = size;
    if w + 2.0 * inset > plot.width() || h + 2.0 * inset > plot.height() {
        return None;
    }
    let (left, right) = (plot.x0 + inset, plot.x1 - inset - w);
    let (top, bottom) = (plot.y0 + inset, plot.y1 - inset - h);
    let mid = plot.x0 + (plot.width() - w) / 2.0;
    let corner = |p: LegendPosition| match p {
        LegendPosition::UpperLeft => (left, top),
        LegendPosition::UpperRight => (right, top),
        LegendPosition::LowerLeft => (left, bottom),
        LegendPosition::LowerRight => (right, bottom),
    };
    let mut places = vec![corner(preferred)];
    for p in [
        LegendPosition::UpperRight,
        LegendPosition::UpperLeft,
        LegendPosition::LowerRight,
        LegendPosition::LowerLeft,
    ] {
        places.push(corner(p));
    }
    places.extend([(mid, top), (mid, bottom)]);
    places
        .into_iter()
        .map(|(x, y)| Rect::new(x, y, w, h))
        .find(|r| marks.hits(&r.inflate(3.0)) == 0)
}

/// Two series closer than this at every point look like one line.
pub const COINCIDE_PX: f64 = 2.5;

/// The labelled line series that lie on an earlier one: (earlier, later)
/// pairs, the later one's points all within [`COINCIDE_PX`] of the
/// earlier one's at the same x (the same number of points, the same x
/// values).
pub fn coincident(chart: &LineChart, series_px: &[Vec<Px>]) -> Vec<(usize, usize)> {
    let line = |i: usize| {
        let s = &chart.series[i];
        !s.label.is_empty()
            && matches!(s.style, LineStyle::Solid | LineStyle::LineMarkers)
            && series_px[i].len() >= 2
    };
    let mut out = Vec::new();
    for j in 0..chart.series.len().min(series_px.len()) {
        if !line(j) {
            continue;
        }
        let (sj, pj) = (&chart.series[j], &series_px[j]);
        let on = (0..j).find(|&i| {
            let (si, pi) = (&chart.series[i], &series_px[i]);
            line(i)
                && si.points.len() == sj.points.len()
                && pi.len() == pj.len()
                && si
                    .points
                    .iter()
                    .zip(&sj.points)
                    .all(|(a, b)| (a.0 - b.0).abs() <= 1e-9 * (1.0 + a.0.abs()))
                && pi
                    .iter()
                    .zip(pj)
                    .all(|(a, b)| (a.0 - b.0).hypot(a.1 - b.1) <= COINCIDE_PX)
        });
        if let Some(i) = on {
            out.push((i, j));
        }
    }
    out
}

/// Where a note's box (`w` x `h`) goes: at its anchor (top left) when it
/// touches no mark, else the nearest free place around the anchor (above,
/// below, right, left, at growing distances), within `plot`; the place
/// of fewest hits when none is free.
pub fn place_note(anchor: Px, w: f64, h: f64, plot: &Rect, marks: &Marks) -> Rect {
    let (ax, ay) = anchor;
    let mut places = vec![(ax, ay)];
    for k in [1.0, 2.0, 3.0, 4.5] {
        let d = 6.0 * k;
        places.extend([
            (ax - w / 2.0, ay - h - d),
            (ax - w / 2.0, ay + d),
            (ax + d, ay - h / 2.0),
            (ax - w - d, ay - h / 2.0),
            (ax + d, ay - h - d),
            (ax + d, ay + d),
            (ax - w - d, ay - h - d),
            (ax - w - d, ay + d),
        ]);
    }
    let inside =
        |r: &Rect| r.x0 >= plot.x0 && r.x1 <= plot.x1 && r.y0 >= plot.y0 && r.y1 <= plot.y1;
    let mut best: Option<(usize, Rect)> = None;
    for (x, y) in places {
        let r = Rect::new(x, y, w, h);
        if !inside(&r) {
            continue;
        }
        let n = marks.hits(&r.inflate(1.0));
        if n == 0 {
            return r;
        }
        if best.is_none_or(|(m, _)| n < m) {
            best = Some((n, r));
        }
    }
    best.map(|b| b.1).unwrap_or(Rect::new(ax, ay, w, h))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::chart::Series;

    #[test]
    fn a_long_title_breaks_into_two_balanced_lines_before_it_shrinks() {
        let t = "paper-coil-nonlinear (front design paper-original): front toe and camber change / front road input, 40 km/h";
        let (size, lines) = title_layout(t, 24.0, 900.0);
        assert_eq!(lines.len(), 2);
        assert!(lines[0].ends_with(':'), "{lines:?}");
        assert_eq!(size, 24.0, "two lines fit at the wanted size");
        let short = "Camber against travel";
        assert_eq!(title_layout(short, 24.0, 900.0), (24.0, vec![short.into()]));
    }

    #[test]
    fn the_legend_goes_to_a_free_corner_or_none() {
        let plot = Rect::new(0.0, 0.0, 400.0, 300.0);
        // A line along the top edge: the upper corners are taken.
        let marks = Marks {
            series: vec![vec![(0.0, 20.0), (400.0, 20.0)]],
            ..Marks::default()
        };
        let r = place_legend((100.0, 60.0), &plot, LegendPosition::UpperRight, &marks).unwrap();
        assert_eq!((r.x0, r.y0), (292.0, 232.0), "lower right");
        // Lines across the whole plot every 40 px: no room inside.
        let full = Marks {
            series: (0..8)
                .map(|k| vec![(0.0, 40.0 * k as f64), (400.0, 40.0 * k as f64 + 5.0)])
                .collect(),
            ..Marks::default()
        };
        assert!(place_legend((100.0, 60.0), &plot, LegendPosition::UpperRight, &full).is_none());
    }

    #[test]
    fn series_on_top_of_each_other_are_found() {
        let mut chart = LineChart::new("", "x", "y");
        for label in ["a", "b", "c"] {
            chart
                .series
                .push(Series::new(label, vec![(0.0, 0.0), (1.0, 1.0)]));
        }
        // b lies on a (1 px off); c is 10 px away from both.
        let px = vec![
            vec![(0.0, 0.0), (100.0, 100.0)],
            vec![(0.0, 1.0), (100.0, 101.0)],
            vec![(0.0, 10.0), (100.0, 110.0)],
        ];
        assert_eq!(coincident(&chart, &px), vec![(0, 1)]);
    }

    #[test]
    fn a_note_moves_off_the_line_it_names() {
        let plot = Rect::new(0.0, 0.0, 400.0, 300.0);
        let marks = Marks {
            series: vec![vec![(0.0, 150.0), (400.0, 150.0)]],
            ..Marks::default()
        };
        // Anchored on the line: moved above or below it, clear of it.
        let r = place_note((200.0, 145.0), 60.0, 16.0, &plot, &marks);
        assert_eq!(marks.hits(&r), 0, "{r:?}");
        assert!((r.y1 <= 150.0 || r.y0 >= 150.0) && (r.x0 - 170.0).abs() < 40.0);
    }
}
