//! The same charts as SVG text (plotters' SVG backend), for pages that
//! carry their charts inline: one [`LineChart`] drawn by the same code as
//! its PNG, into a string. Text is written with the generic `sans-serif`
//! family ([`super::FONT`]), so the SVG names no font file.

use plotters::prelude::*;

use super::glyphs::Typeset;
use super::{draw_chart, register_font, LineChart, PlotError};

/// `chart` as an SVG document of `size` pixels (width, height).
pub fn line_chart_svg(chart: &LineChart, size: (u32, u32)) -> Result<String, PlotError> {
    register_font();
    let mut out = String::new();
    {
        let root = Typeset {
            inner: SVGBackend::with_string(&mut out, size),
            raster: false,
        }
        .into_drawing_area();
        let err = |m: String| PlotError::Draw {
            path: format!("<svg: {}>", chart.title),
            message: m,
        };
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        draw_chart(chart, &root, 0).map_err(err)?;
        root.present().map_err(|e| err(e.to_string()))?;
    }
    Ok(out)
}
