//! Text for the charts: shaped by rustybuzz (HarfBuzz's algorithm, so the
//! embedded Noto Sans' GPOS kerning applies), rasterized by ab_glyph.
//!
//! plotters' own ab_glyph text drops each glyph's left side bearing and
//! reads kerning only from a `kern` table, which Noto Sans does not have:
//! "class" drew as "dass". [`Typeset`] wraps a drawing backend and lays
//! text out here instead. A style's size `s` is an em of `s / 1.24` px,
//! as plotters' SVG backend writes it (`font-size = s / 1.24`), and the
//! vertical anchors are the SVG's (`dy` of 0.76 em, 0.5 ex, -0.5 ex), so
//! that a PNG's text and the same chart's SVG in a browser (with the
//! embedded font, see [`FONT_TTF`]) have the same size and place.

use std::sync::OnceLock;

use ab_glyph::{Font, FontRef, GlyphId, PxScale};
use plotters::prelude::*;
use plotters_backend::{
    text_anchor::{HPos, VPos},
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind, FontTransform,
};

/// The embedded font (Noto Sans Regular), the one every chart's text is
/// measured and drawn with.
pub const FONT_TTF: &[u8] = ttf_noto_sans::REGULAR;

/// plotters' size unit: a style of size `s` is an em of `s / EM_DIVISOR` px.
pub const EM_DIVISOR: f64 = 1.24;

struct Fonts {
    shaper: rustybuzz::Face<'static>,
    outlines: FontRef<'static>,
    units_per_em: f64,
    ascender: f64,
    descender: f64,
    x_height: f64,
}

fn fonts() -> &'static Fonts {
    static FONTS: OnceLock<Fonts> = OnceLock::new();
    FONTS.get_or_init(|| {
        // The embedded TTF is valid: a failure here is a build defect.
        let shaper = rustybuzz::Face::from_slice(FONT_TTF, 0)
            .unwrap_or_else(|| panic!("embedded Noto Sans font is invalid"));
        let outlines = FontRef::try_from_slice(FONT_TTF)
            .unwrap_or_else(|_| panic!("embedded Noto Sans font is invalid"));
        let units_per_em = shaper.units_per_em() as f64;
        let x_height = shaper
            .x_height()
            .map(f64::from)
            .unwrap_or(0.536 * units_per_em);
        Fonts {
            units_per_em,
            ascender: shaper.ascender() as f64,
            descender: shaper.descender() as f64,
            x_height,
            shaper,
            outlines,
        }
    })
}

/// One glyph of a shaped line: its id and its origin in px from the
/// line's origin (on the baseline).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlacedGlyph {
    pub id: u16,
    pub x_px: f64,
    pub y_px: f64,
}

/// A line of text shaped at one size.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapedLine {
    pub glyphs: Vec<PlacedGlyph>,
    /// The pen's advance over the whole line, px.
    pub width_px: f64,
    /// The em, px.
    pub em_px: f64,
}

/// The em in px of a plotters text size.
pub fn em_px(size: f64) -> f64 {
    size / EM_DIVISOR
}

/// `text` shaped (kerning included) at plotters size `size`.
pub fn shape(text: &str, size: f64) -> ShapedLine {
    let f = fonts();
    let em = em_px(size);
    let scale = em / f.units_per_em;
    let mut buffer = rustybuzz::UnicodeBuffer::new();
    buffer.push_str(text);
    let out = rustybuzz::shape(&f.shaper, &[], buffer);
    let mut pen = 0.0;
    let glyphs = out
        .glyph_infos()
        .iter()
        .zip(out.glyph_positions())
        .map(|(info, pos)| {
            let g = PlacedGlyph {
                id: info.glyph_id as u16,
                x_px: (pen + pos.x_offset as f64) * scale,
                y_px: -(pos.y_offset as f64) * scale,
            };
            pen += pos.x_advance as f64;
            g
        })
        .collect();
    ShapedLine {
        glyphs,
        width_px: pen * scale,
        em_px: em,
    }
}

/// The width in px of `text` at plotters size `size` (the pen's advance,
/// kerning included).
pub fn text_width_px(text: &str, size: f64) -> f64 {
    shape(text, size).width_px
}

/// The height in px of a line at plotters size `size` (ascender to
/// descender).
pub fn line_height_px(size: f64) -> f64 {
    let f = fonts();
    em_px(size) * (f.ascender - f.descender) / f.units_per_em
}

/// The largest size (at most `max`) at which `text` is at most `width_px`
/// wide.
pub fn fitting_size(text: &str, max: f64, width_px: f64) -> f64 {
    let w = text_width_px(text, max);
    if w <= width_px || w <= 0.0 {
        max
    } else {
        max * width_px / w
    }
}

/// The baseline's offset below the anchor point, px, for a vertical
/// anchor: the SVG backend's `dy`.
fn baseline_offset(v: VPos, em: f64) -> f64 {
    let f = fonts();
    let ex = em * f.x_height / f.units_per_em;
    match v {
        VPos::Top => 0.76 * em,
        VPos::Center => 0.5 * ex,
        VPos::Bottom => -0.5 * ex,
    }
}

/// The coverage of each pixel of `text` drawn with its anchor at (0, 0)
/// before any rotation: (x, y, coverage 0..1).
pub fn rasterize(text: &str, size: f64, h: HPos, v: VPos, mut pixel: impl FnMut(i32, i32, f32)) {
    let line = shape(text, size);
    let dx = match h {
        HPos::Left => 0.0,
        HPos::Center => -line.width_px / 2.0,
        HPos::Right => -line.width_px,
    };
    let base = baseline_offset(v, line.em_px);
    let f = fonts();
    // ab_glyph's scale is the ascender-to-descender height.
    let scale = PxScale::from(line_height_px(size) as f32);
    for g in &line.glyphs {
        let glyph = GlyphId(g.id).with_scale_and_position(
            scale,
            ab_glyph::point((g.x_px + dx) as f32, (base + g.y_px) as f32),
        );
        if let Some(outline) = f.outlines.outline_glyph(glyph) {
            let b = outline.px_bounds();
            outline.draw(|x, y, c| {
                pixel(b.min.x as i32 + x as i32, b.min.y as i32 + y as i32, c);
            });
        }
    }
}

/// A drawing backend whose text is laid out by [`shape`]: measured so in
/// both modes, and drawn glyph by glyph when `raster` (a bitmap), else by
/// the inner backend (an SVG's `<text>`, which a browser lays out).
pub struct Typeset<B> {
    pub inner: B,
    pub raster: bool,
}

impl<B: DrawingBackend> DrawingBackend for Typeset<B> {
    type ErrorType = B::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }
    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.inner.ensure_prepared()
    }
    fn present(&mut self) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.inner.present()
    }
    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.inner.draw_pixel(point, color)
    }
    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.inner.draw_line(from, to, style)
    }
    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }
    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.inner.draw_path(path, style)
    }
    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.inner.draw_circle(center, radius, style, fill)
    }
    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.inner.fill_polygon(vert, style)
    }
    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        (iw, ih): (u32, u32),
        src: &[u8],
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        self.inner.blit_bitmap(pos, (iw, ih), src)
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<B::ErrorType>> {
        let size = style.size();
        Ok((
            text_width_px(text, size).ceil() as u32,
            line_height_px(size).ceil() as u32,
        ))
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<B::ErrorType>> {
        if !self.raster {
            return self.inner.draw_text(text, style, pos);
        }
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let anchor = style.anchor();
        let trans: FontTransform = style.transform();
        let mut pixels = Vec::new();
        rasterize(text, style.size(), anchor.h_pos, anchor.v_pos, |x, y, c| {
            pixels.push((x, y, c))
        });
        for (x, y, c) in pixels {
            if c <= 0.0 {
                continue;
            }
            let (x, y) = trans.transform(x, y);
            self.inner.draw_pixel(
                (pos.0 + x, pos.1 + y),
                BackendColor {
                    alpha: color.alpha * c.min(1.0) as f64,
                    rgb: color.rgb,
                },
            )?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ab_glyph::ScaleFont;

    /// Columns of ink of `text` drawn left-anchored at size `size`.
    fn ink_columns(text: &str, size: f64) -> Vec<f32> {
        let w = text_width_px(text, size).ceil() as usize + 8;
        let mut cols = vec![0.0f32; w];
        rasterize(text, size, HPos::Left, VPos::Top, |x, _, c| {
            if x >= 0 && (x as usize) < w {
                cols[x as usize] += c;
            }
        });
        cols
    }

    /// Runs of inked columns (coverage summed over the column > 0.3).
    fn ink_runs(cols: &[f32]) -> Vec<(usize, usize)> {
        let mut runs = Vec::new();
        let mut start = None;
        for (i, c) in cols.iter().enumerate() {
            match (start, *c > 0.3) {
                (None, true) => start = Some(i),
                (Some(s), false) => {
                    runs.push((s, i));
                    start = None;
                }
                _ => {}
            }
        }
        if let Some(s) = start {
            runs.push((s, cols.len()));
        }
        runs
    }

    #[test]
    fn class_draws_five_separate_letters_at_their_advances() {
        // At 30 px (an em of 24.2 px) the five letters of "class" are five
        // runs of ink with blank columns between: 'c' and 'l' do not touch
        // ("dass" was the 'l' drawn without its left side bearing, onto
        // the 'c').
        let size = 30.0;
        let runs = ink_runs(&ink_columns("class", size));
        assert_eq!(runs.len(), 5, "runs of ink {runs:?}");
        // Each letter starts where the font puts it: the pen at the sum of
        // the previous advances (Noto Sans has no kerning pair in "class"),
        // plus the letter's left side bearing, within a pixel.
        let f = fonts();
        let font = f
            .outlines
            .as_scaled(PxScale::from(line_height_px(size) as f32));
        let mut pen = 0.0f32;
        for (ch, (start, _)) in "class".chars().zip(&runs) {
            let id = font.glyph_id(ch);
            let left = pen + font.h_side_bearing(id);
            assert!(
                (*start as f32 - left).abs() <= 1.0,
                "'{ch}' inked from column {start}, its bearing is at {left:.2}"
            );
            pen += font.h_advance(id);
        }
        // The line's width is the advances' sum: Noto Sans' hmtx gives c 983,
        // l 528, a 1149, s 981 of 2048 units per em (read from the file with
        // a separate script): 4622 / 2048 = 2.257 em.
        let em = em_px(size) as f32;
        assert!((pen - 2.257 * em).abs() < 0.02 * em, "{pen} px");
        assert!((text_width_px("class", size) as f32 - pen).abs() < 0.01);
    }

    #[test]
    fn kerning_pairs_of_the_gpos_table_apply() {
        // Noto Sans kerns "AV" and "To" in its GPOS table (no `kern`
        // table): shaped, each pair is narrower than its two advances.
        for pair in ["AV", "To", "Te"] {
            let pair_w = text_width_px(pair, 40.0);
            let apart: f64 = pair
                .chars()
                .map(|c| text_width_px(&c.to_string(), 40.0))
                .sum();
            assert!(pair_w < apart - 0.5, "{pair}: {pair_w} vs {apart}");
        }
    }

    #[test]
    fn sizes_follow_the_svg_backend() {
        // plotters' SVG writes font-size = size / 1.24: a size of 24.8 is
        // an em of 20 px, and "m" (advance 1915 of 2048 units) is 18.70 px.
        assert!((em_px(24.8) - 20.0).abs() < 1e-12);
        assert!((text_width_px("m", 24.8) - 1915.0 / 2048.0 * 20.0).abs() < 1e-9);
        // The fitted size of a line halves when its room halves.
        let s = fitting_size(
            "a long title",
            30.0,
            text_width_px("a long title", 30.0) / 2.0,
        );
        assert!((s - 15.0).abs() < 1e-9);
    }
}
