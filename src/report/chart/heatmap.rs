//! Heat maps: a grid of coloured cells with their numbers written in them,
//! row and column labels and a colour-scale legend. Signed data get a
//! diverging blue-white-red scale symmetric about zero; non-negative data a
//! white-to-red one. Cells without a value are grey and read "n/a".

use std::path::Path;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::glyphs::Typeset;
use super::{register_font, tick_label, PlotError, FONT};
use crate::io::{temp_path_for, IoError};

/// A table of values to draw as a heat map; `values[row][column]`.
#[derive(Debug, Clone)]
pub struct HeatMap {
    pub title: String,
    pub row_labels: Vec<String>,
    /// Column headers; a `\n` breaks a header into lines.
    pub column_labels: Vec<String>,
    pub values: Vec<Vec<Option<f64>>>,
    /// The legend's title, with units, e.g. `"effect (%)"`.
    pub value_label: String,
    /// Decimals written in the cells.
    pub decimals: usize,
    /// A note printed under the grid (e.g. why some cells are n/a).
    pub note: String,
    /// Colour by a signed logarithm (linear below 1 % of the largest |value|),
    /// so that a few large values do not wash out the others.
    pub log_colour: bool,
}

const BLUE: (f64, f64, f64) = (33.0, 102.0, 172.0);
const RED: (f64, f64, f64) = (178.0, 24.0, 43.0);
const NONE_GREY: RGBColor = RGBColor(215, 215, 215);

fn mix(a: (f64, f64, f64), t: f64) -> RGBColor {
    // Linear blend from white (t = 0) to `a` (t = 1).
    let c = |x: f64| (255.0 + (x - 255.0) * t).round().clamp(0.0, 255.0) as u8;
    RGBColor(c(a.0), c(a.1), c(a.2))
}

/// The colour scale of a data set: diverging about 0 when any value is
/// negative (limit = max |v|), else white to red over `0..=max`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColourScale {
    pub diverging: bool,
    pub limit: f64,
    /// Signed-log mapping `t = sign(v) ln(1 + |v|/v0) / ln(1 + limit/v0)`,
    /// v0 = limit / 100; else linear `t = v / limit`.
    pub log: bool,
}

impl ColourScale {
    pub fn fit(values: impl Iterator<Item = f64>, log: bool) -> ColourScale {
        let (mut limit, mut negative) = (0.0f64, false);
        for v in values.filter(|v| v.is_finite()) {
            limit = limit.max(v.abs());
            negative |= v < 0.0;
        }
        ColourScale {
            diverging: negative,
            limit: if limit > 0.0 { limit } else { 1.0 },
            log,
        }
    }

    fn v0(&self) -> f64 {
        self.limit / 100.0
    }

    /// The position of `v` on the scale, -1..=1.
    pub fn position(&self, v: f64) -> f64 {
        let t = if self.log {
            v.signum() * (1.0 + v.abs() / self.v0()).ln() / (1.0 + self.limit / self.v0()).ln()
        } else {
            v / self.limit
        };
        t.clamp(-1.0, 1.0)
    }

    /// The value at position `t` (the inverse of [`ColourScale::position`]).
    pub fn value_at(&self, t: f64) -> f64 {
        if self.log {
            t.signum() * self.v0() * ((t.abs() * (1.0 + self.limit / self.v0()).ln()).exp() - 1.0)
        } else {
            t * self.limit
        }
    }

    /// The colour of `v`, and whether text on it should be white.
    pub fn colour(&self, v: f64) -> (RGBColor, bool) {
        let t = self.position(v);
        let c = if t < 0.0 { mix(BLUE, -t) } else { mix(RED, t) };
        (c, t.abs() > 0.6)
    }

    /// The lower end of the scale's positions (-1 diverging, else 0).
    pub fn low(&self) -> f64 {
        if self.diverging {
            -1.0
        } else {
            0.0
        }
    }
}

/// Round values to label the colour bar with (`bar_h` px long), at least
/// `gap_px` apart: 0 and the limits' signs, then the powers of ten inside
/// the scale, largest first, then their 2 and 5 multiples while fewer than
/// five ticks stand (a linear scale: multiples of a 1-2-5 step).
pub fn colour_bar_ticks(scale: &ColourScale, bar_h: f64, gap_px: f64) -> Vec<f64> {
    let span = 1.0 - scale.low();
    let px = |v: f64| scale.position(v) / span * bar_h;
    let within = |v: f64| v <= scale.limit * (1.0 + 1e-9) && (scale.diverging || v >= 0.0);
    let signs: &[f64] = if scale.diverging {
        &[1.0, -1.0]
    } else {
        &[1.0]
    };
    let top = scale.limit.log10().floor() as i32;
    let mut candidates = vec![0.0];
    if scale.log {
        for mult in [[1.0].as_slice(), &[5.0, 2.0]] {
            for k in (top - 3..=top).rev() {
                for m in mult {
                    for s in signs {
                        candidates.push(s * m * 10f64.powi(k));
                    }
                }
            }
        }
    } else {
        let raw = scale.limit / 4.0;
        let decade = 10f64.powi(raw.log10().floor() as i32);
        let step = [1.0, 2.0, 5.0, 10.0]
            .iter()
            .map(|m| m * decade)
            .find(|s| *s >= raw)
            .unwrap_or(decade * 10.0);
        for k in 1..=8 {
            for s in signs {
                candidates.push(s * k as f64 * step);
            }
        }
    }
    let mut ticks: Vec<f64> = Vec::new();
    for (n, v) in candidates.into_iter().enumerate() {
        // The 2 and 5 multiples only fill a bar that has few ticks.
        let fill = scale.log && n > 4 * signs.len();
        if !within(v) || (fill && ticks.len() >= 5) {
            continue;
        }
        if ticks.iter().all(|t| (px(*t) - px(v)).abs() >= gap_px) {
            ticks.push(v);
        }
    }
    ticks.sort_by(f64::total_cmp);
    ticks
}

fn centred(size: u32, colour: &'static RGBColor) -> TextStyle<'static> {
    TextStyle::from((FONT, size).into_font())
        .color(colour)
        .pos(Pos::new(HPos::Center, VPos::Center))
}

fn format_value(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    // "-0.00" reads as a sign where there is none.
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// Draws `map` to a PNG at `path` (atomically); the image size follows the
/// table's shape.
pub fn write_heatmap(map: &HeatMap, path: &Path) -> Result<(), PlotError> {
    register_font();
    let name = path.display().to_string();
    let rows = map.row_labels.len();
    let cols = map.column_labels.len();
    if rows == 0
        || cols == 0
        || map.values.len() != rows
        || map.values.iter().any(|r| r.len() != cols)
    {
        return Err(PlotError::Empty {
            path: name,
            what: format!("a {rows} x {cols} heat map needs {rows} rows of {cols} values"),
        });
    }
    let scale = ColourScale::fit(
        map.values.iter().flatten().filter_map(|v| *v),
        map.log_colour,
    );
    let (cell_w, cell_h) = (118i32, 40i32);
    let label_font = 17;
    let longest_row = map
        .row_labels
        .iter()
        .map(|l| l.chars().count())
        .max()
        .unwrap_or(1) as i32;
    let left = 24 + longest_row * 10;
    let header_lines = map
        .column_labels
        .iter()
        .map(|l| l.lines().count())
        .max()
        .unwrap_or(1) as i32;
    let top = 64 + header_lines * 22;
    let legend_w = 170;
    let note_h = if map.note.is_empty() { 16 } else { 48 };
    let width = (left + cols as i32 * cell_w + legend_w) as u32;
    let height = (top + (rows as i32 * cell_h).max(260) + note_h) as u32;

    let tmp = temp_path_for(path)?;
    let draw_err = |e: &dyn std::fmt::Display| PlotError::Draw {
        path: name.clone(),
        message: e.to_string(),
    };
    {
        let root = Typeset {
            inner: BitMapBackend::new(&tmp, (width, height)),
            raster: true,
        }
        .into_drawing_area();
        root.fill(&WHITE).map_err(|e| draw_err(&e))?;
        let title = centred(24, &BLACK);
        root.draw_text(&map.title, &title, (width as i32 / 2, 24))
            .map_err(|e| draw_err(&e))?;
        // Column headers.
        for (j, label) in map.column_labels.iter().enumerate() {
            let lines: Vec<&str> = label.lines().collect();
            let x = left + j as i32 * cell_w + cell_w / 2;
            for (k, line) in lines.iter().enumerate() {
                let y = top - 12 - (lines.len() as i32 - 1 - k as i32) * 22;
                root.draw_text(line, &centred(label_font, &BLACK), (x, y))
                    .map_err(|e| draw_err(&e))?;
            }
        }
        // Rows: label, then cells.
        let right_aligned = TextStyle::from((FONT, label_font).into_font())
            .pos(Pos::new(HPos::Right, VPos::Center));
        for (i, label) in map.row_labels.iter().enumerate() {
            let y0 = top + i as i32 * cell_h;
            root.draw_text(label, &right_aligned, (left - 10, y0 + cell_h / 2))
                .map_err(|e| draw_err(&e))?;
            for j in 0..cols {
                let x0 = left + j as i32 * cell_w;
                let (fill, text, white) = match map.values[i][j] {
                    Some(v) => {
                        let (c, white) = scale.colour(v);
                        (c, format_value(v, map.decimals), white)
                    }
                    None => (NONE_GREY, "n/a".to_string(), false),
                };
                root.draw(&Rectangle::new(
                    [(x0, y0), (x0 + cell_w, y0 + cell_h)],
                    fill.filled(),
                ))
                .map_err(|e| draw_err(&e))?;
                root.draw(&Rectangle::new(
                    [(x0, y0), (x0 + cell_w, y0 + cell_h)],
                    RGBColor(255, 255, 255).stroke_width(1),
                ))
                .map_err(|e| draw_err(&e))?;
                let colour: &'static RGBColor = if white { &WHITE } else { &BLACK };
                root.draw_text(
                    &text,
                    &centred(16, colour),
                    (x0 + cell_w / 2, y0 + cell_h / 2),
                )
                .map_err(|e| draw_err(&e))?;
            }
        }
        // Colour-scale legend: a vertical bar with ticks.
        let bar_x = left + cols as i32 * cell_w + 36;
        let (bar_top, bar_h, bar_w) = (top + 20, 220, 24);
        root.draw_text(
            &map.value_label,
            &centred(label_font, &BLACK),
            (bar_x + 50, top - 12),
        )
        .map_err(|e| draw_err(&e))?;
        if map.log_colour {
            root.draw_text(
                "(signed log scale)",
                &centred(14, &BLACK),
                (bar_x + 50, bar_top + bar_h + 24),
            )
            .map_err(|e| draw_err(&e))?;
        }
        let steps = 110;
        for k in 0..steps {
            let frac = k as f64 / (steps - 1) as f64;
            let v = scale.value_at(1.0 - frac * (1.0 - scale.low()));
            let (c, _) = scale.colour(v);
            let y = bar_top + (frac * (bar_h - 2) as f64) as i32;
            root.draw(&Rectangle::new(
                [(bar_x, y), (bar_x + bar_w, y + 3)],
                c.filled(),
            ))
            .map_err(|e| draw_err(&e))?;
        }
        root.draw(&Rectangle::new(
            [(bar_x, bar_top), (bar_x + bar_w, bar_top + bar_h)],
            RGBColor(120, 120, 120).stroke_width(1),
        ))
        .map_err(|e| draw_err(&e))?;
        let tick_style =
            TextStyle::from((FONT, 15).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
        for v in colour_bar_ticks(&scale, bar_h as f64, 18.0) {
            let frac = (1.0 - scale.position(v)) / (1.0 - scale.low());
            let y = bar_top + (frac * bar_h as f64).round() as i32;
            root.draw(&PathElement::new(
                vec![(bar_x + bar_w, y), (bar_x + bar_w + 6, y)],
                BLACK.stroke_width(1),
            ))
            .map_err(|e| draw_err(&e))?;
            root.draw_text(&tick_label(v), &tick_style, (bar_x + bar_w + 10, y))
                .map_err(|e| draw_err(&e))?;
        }
        if !map.note.is_empty() {
            let note =
                TextStyle::from((FONT, 15).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
            let y = height as i32 - note_h / 2;
            root.draw_text(&map.note, &note, (12, y))
                .map_err(|e| draw_err(&e))?;
        }
        root.present().map_err(|e| draw_err(&e))?;
    }
    tmp.persist(path)
        .map_err(|e| IoError::at(path, e.error))
        .map_err(PlotError::from)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diverging_scale_is_white_at_zero_and_saturated_at_the_limit() {
        let s = ColourScale::fit([-2.0, 1.0].into_iter(), false);
        assert!(s.diverging);
        assert_eq!(s.limit, 2.0);
        assert_eq!(s.colour(0.0).0, RGBColor(255, 255, 255));
        assert_eq!(s.colour(-2.0).0, RGBColor(33, 102, 172));
        assert_eq!(
            s.colour(5.0).0,
            RGBColor(178, 24, 43),
            "clamped beyond the limit"
        );
        let p = ColourScale::fit([0.5, 3.0].into_iter(), false);
        assert!(!p.diverging);
        assert_eq!(p.low(), 0.0);
    }

    #[test]
    fn log_scale_inverts_and_spreads_small_values() {
        let s = ColourScale::fit([-200.0, 1.0].into_iter(), true);
        assert!((s.position(-200.0) + 1.0).abs() < 1e-12);
        for v in [-150.0, -3.0, 0.0, 0.5, 12.0] {
            assert!((s.value_at(s.position(v)) - v).abs() < 1e-9 * (1.0 + v.abs()));
        }
        // 2 % of the limit sits at ln(3)/ln(101) = 0.238 of the scale, not 0.01.
        assert!((s.position(4.0) - 3f64.ln() / 101f64.ln()).abs() < 1e-12);
    }

    #[test]
    fn colour_bar_ticks_are_round_values_apart() {
        // The sensitivity table's scale: signed log up to 200.26 %. On a
        // 220 px bar (110 px a side) 1 % sits 10 px from 0 (ln 1.5 / ln 101
        // of a side) and 100 % 17 px from 200 %: the ticks 18 px apart are
        // 0, +-10 and +-100, not 200 / 41 / 7.3.
        let s = ColourScale::fit([-200.26, 199.9].into_iter(), true);
        assert_eq!(
            colour_bar_ticks(&s, 220.0, 18.0),
            [-100.0, -10.0, 0.0, 10.0, 100.0]
        );
        // Linear 0..3.4: a step of 1 (3.4 / 4 rounded up to 1-2-5).
        let l = ColourScale::fit([0.2, 3.4].into_iter(), false);
        assert_eq!(colour_bar_ticks(&l, 220.0, 18.0), [0.0, 1.0, 2.0, 3.0]);
        // Every tick is 1, 2 or 5 times a power of ten.
        let m = ColourScale::fit([-0.37, 0.9].into_iter(), true);
        for t in colour_bar_ticks(&m, 220.0, 18.0) {
            let r = t.abs() / 10f64.powf(t.abs().log10().floor());
            assert!(
                t == 0.0 || [1.0, 2.0, 5.0].iter().any(|m| (r - m).abs() < 1e-9),
                "{t}"
            );
        }
    }

    #[test]
    fn negative_zero_is_written_without_a_sign() {
        assert_eq!(format_value(-0.0001, 2), "0.00");
        assert_eq!(format_value(-0.016, 2), "-0.02");
    }

    #[test]
    fn written_png_shows_each_cell_in_its_colour_and_rejects_a_ragged_table() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("h.png");
        let mut map = HeatMap {
            title: "t".into(),
            row_labels: vec!["a".into(), "b".into()],
            column_labels: vec!["x\n(deg)".into(), "y".into()],
            values: vec![vec![Some(1.0), None], vec![Some(-3.0), Some(0.0)]],
            value_label: "effect (%)".into(),
            decimals: 2,
            note: "n/a: nominal value 0".into(),
            log_colour: true,
        };
        write_heatmap(&map, &path).unwrap();
        let img = image::open(&path).unwrap().to_rgb8();
        // Rows of 40 px and columns of 118 px after a row-label margin of
        // 24 + 10 px per character and a header of 64 + 22 px per line;
        // the colour legend (170 px) on the right, the note (48 px) below.
        let (left, top) = (24 + 10, 64 + 2 * 22);
        assert_eq!(img.dimensions(), (left + 2 * 118 + 170, top + 260 + 48));
        // A pixel inside a cell, clear of its number.
        let cell = |row: u32, col: u32| img.get_pixel(left + col * 118 + 6, top + row * 40 + 6).0;
        assert_eq!(cell(1, 0), [33, 102, 172], "-3, the limit: full blue");
        assert_eq!(cell(0, 1), [215, 215, 215], "no value: grey");
        assert_eq!(cell(1, 1), [255, 255, 255], "0: white");
        // +1 on the signed log scale of limit 3: t = ln(1 + 1/0.03) / ln(101)
        // of the way from white to red.
        let t = (1.0f64 + 1.0 / 0.03).ln() / 101f64.ln();
        let toward = |c: f64| (255.0 + (c - 255.0) * t).round() as u8;
        assert_eq!(
            cell(0, 0),
            [toward(178.0), toward(24.0), toward(43.0)],
            "+1: red"
        );
        // The numbers are written in the cells: dark and light text pixels
        // in the middle of the blue cell (white text) and the white one (black).
        let has = |row: u32, col: u32, f: &dyn Fn([u8; 3]) -> bool| {
            (0..60).any(|dx| {
                (0..12).any(|dy| {
                    f(img
                        .get_pixel(left + col * 118 + 29 + dx, top + row * 40 + 14 + dy)
                        .0)
                })
            })
        };
        assert!(
            has(1, 0, &|p| p.iter().all(|c| *c > 240)),
            "white digits on blue"
        );
        assert!(
            has(1, 1, &|p| p.iter().all(|c| *c < 80)),
            "black digits on white"
        );
        // The title band is not blank.
        let title_dark = (0..img.width())
            .flat_map(|x| (10..40).map(move |y| (x, y)))
            .filter(|(x, y)| img.get_pixel(*x, *y).0.iter().all(|c| *c < 100))
            .count();
        assert!(title_dark > 5, "title band blank");
        map.values[1].pop();
        assert!(write_heatmap(&map, &dir.path().join("bad.png")).is_err());
        assert!(!dir.path().join("bad.png").exists());
    }
}
