//! OpenCRG writer: a road surface as a `.crg` file in any of the four
//! IPLOS formats, read back by [`super::parse_crg`] (and, by its layout, by
//! the ASAM tools).
//!
//! Written: `$CT` (the comment), `$ROAD_CRG` (START_U, END_U, INCREMENT,
//! V_RIGHT, V_LEFT, START_PHI, and START_Z with a reference elevation),
//! an empty `$ROAD_CRG_MODS` (no modifiers: the ASAM C API would otherwise
//! apply its defaults, moving the elevations), `$KD_DEFINITION` with the channels `reference line u` (only for an
//! explicit u axis), `reference line phi` (only if the heading varies),
//! `reference line slope` (from the reference elevation: slope_i =
//! (z_i - z_i-1) / (u_i - u_i-1), which the reader integrates back;
//! slope_0, unused, repeats slope_1), `reference line banking`, and one
//! `long section at v = X,m` per long section; then the `$$$$` line and the
//! data, binary padded with NaN to whole 80-byte records, text 80
//! characters per line at most.

use super::CrgFormat;
use crate::io::{write_atomic, IoError};
use crate::road::surface::{RoadSurface, UAxis};
use std::fmt::Write as _;
use std::path::Path;

/// Writes `surface` to `path` (atomically) in `format`, with `comment`
/// lines in the `$CT` block.
pub fn write_crg(
    path: &Path,
    surface: &RoadSurface,
    format: CrgFormat,
    comment: &str,
) -> Result<(), IoError> {
    write_atomic(path, &crg_bytes(surface, format, comment))
}

/// The bytes of `surface` as an OpenCRG file (see [`write_crg`]).
pub fn crg_bytes(surface: &RoadSurface, format: CrgFormat, comment: &str) -> Vec<u8> {
    let u = surface.u_axis();
    let rows = u.len();
    let heading = surface.heading_rad();
    let varying_heading = heading.iter().any(|&h| h != heading[0]);
    let slope = surface.reference_elevation_m().map(|zr| {
        let mut s: Vec<f64> = (1..rows)
            .map(|i| (zr[i] - zr[i - 1]) / (u.at(i) - u.at(i - 1)))
            .collect();
        s.insert(0, s[0]);
        s
    });
    let v = surface.v_m();

    let mut text = String::new();
    text.push_str("$CT\n");
    for line in comment.lines() {
        // A `$` in the first column would end the comment block.
        let _ = writeln!(
            text,
            "{}{line}",
            if line.starts_with('$') { " " } else { "" }
        );
    }
    text.push_str("$!**********************************************************************\n");
    text.push_str("$ROAD_CRG\n");
    let increment = match u {
        UAxis::Uniform { increment_m, .. } => *increment_m,
        UAxis::Explicit(_) => surface.length_m() / (rows - 1) as f64,
    };
    let _ = writeln!(text, "REFERENCE_LINE_START_U   = {}", surface.u_start_m());
    let _ = writeln!(text, "REFERENCE_LINE_END_U     = {}", surface.u_end_m());
    let _ = writeln!(text, "REFERENCE_LINE_INCREMENT = {increment}");
    let _ = writeln!(text, "LONG_SECTION_V_RIGHT     = {}", v[0]);
    let _ = writeln!(text, "LONG_SECTION_V_LEFT      = {}", v[v.len() - 1]);
    let _ = writeln!(text, "REFERENCE_LINE_START_PHI = {}", heading[0]);
    if let Some(zr) = surface.reference_elevation_m() {
        let _ = writeln!(text, "REFERENCE_LINE_START_Z   = {}", zr[0]);
    }
    text.push_str("$!**********************************************************************\n");
    // An empty modifier block: the grid is read as written (without the
    // block the C API applies its default modifiers, REFPOINT_Z = 0 among
    // them, which would move every elevation).
    text.push_str("$ROAD_CRG_MODS\n");
    text.push_str("$!**********************************************************************\n");
    text.push_str("$KD_DEFINITION\n");
    let _ = writeln!(text, "#:{}", format.code());
    let mut columns: Vec<Box<dyn Fn(usize) -> f64 + '_>> = Vec::new();
    if let UAxis::Explicit(positions) = u {
        text.push_str("D:reference line u,m\n");
        columns.push(Box::new(move |i| positions[i]));
    }
    if varying_heading {
        text.push_str("D:reference line phi,rad\n");
        columns.push(Box::new(move |i| heading[i]));
    }
    if let Some(s) = &slope {
        text.push_str("D:reference line slope,m/m\n");
        columns.push(Box::new(move |i| s[i]));
    }
    if let Some(b) = surface.banking() {
        text.push_str("D:reference line banking,m/m\n");
        columns.push(Box::new(move |i| b[i]));
    }
    for (j, vj) in v.iter().enumerate() {
        let _ = writeln!(text, "D:long section at v = {vj},m");
        columns.push(Box::new(move |i| surface.grid_z_m(i, j)));
    }
    text.push_str("$!**********************************************************************\n");
    text.push_str(&"$".repeat(72));
    text.push('\n');

    let mut bytes = text.into_bytes();
    let width = format.value_width();
    match format {
        CrgFormat::Krbi | CrgFormat::Kdbi => {
            bytes.reserve(rows * columns.len() * width + 80);
            let mut written = 0;
            for i in 0..rows {
                for column in &columns {
                    push_binary(&mut bytes, column(i), format);
                    written += width;
                }
            }
            while written % 80 != 0 {
                push_binary(&mut bytes, f64::NAN, format);
                written += width;
            }
        }
        CrgFormat::Lrfi | CrgFormat::Ldfi => {
            let per_line = 80 / width;
            for i in 0..rows {
                for (k, column) in columns.iter().enumerate() {
                    bytes.extend_from_slice(fixed_width(column(i), width).as_bytes());
                    if (k + 1) % per_line == 0 || k + 1 == columns.len() {
                        bytes.push(b'\n');
                    }
                }
            }
        }
    }
    bytes
}

fn push_binary(bytes: &mut Vec<u8>, value: f64, format: CrgFormat) {
    if format == CrgFormat::Krbi {
        bytes.extend_from_slice(&(value as f32).to_be_bytes());
    } else {
        bytes.extend_from_slice(&value.to_be_bytes());
    }
}

/// `value` right-aligned in `width` characters, as precisely as fits: the
/// shortest exact form (plain or scientific) if it fits, otherwise the
/// closest of the widest fixed and scientific roundings.
pub(super) fn fixed_width(value: f64, width: usize) -> String {
    if value.is_nan() {
        return "*".repeat(width);
    }
    for exact in [format!("{value}"), format!("{value:e}")] {
        if exact.len() <= width {
            return format!("{exact:>width$}");
        }
    }
    let fixed = (0..width)
        .rev()
        .map(|d| format!("{value:.d$}"))
        .find(|s| s.len() <= width);
    let scientific = (0..width)
        .rev()
        .map(|p| format!("{value:.p$e}"))
        .find(|s| s.len() <= width);
    let error = |s: &String| (s.parse::<f64>().unwrap_or(f64::INFINITY) - value).abs();
    let best = match (fixed, scientific) {
        (Some(f), Some(s)) => {
            if error(&f) <= error(&s) {
                f
            } else {
                s
            }
        }
        (Some(f), None) => f,
        (None, Some(s)) => s,
        (None, None) => "*".repeat(width),
    };
    format!("{best:>width$}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_width_numbers_are_as_precise_as_the_width_allows() {
        assert_eq!(fixed_width(0.0, 10), "         0");
        assert_eq!(fixed_width(-0.0111111, 10), "-0.0111111");
        assert_eq!(fixed_width(1e-7, 10), " 0.0000001");
        assert_eq!(fixed_width(1.5e-9, 10), "    1.5e-9");
        // 1/3 in 10 characters: 0.33333333 (8 decimals).
        assert_eq!(fixed_width(1.0 / 3.0, 10), "0.33333333");
        // -1/3e5: fixed gives -0.0000033 (2 digits), scientific 5 digits.
        assert_eq!(fixed_width(-1.0 / 3.0e5, 10), "-3.3333e-6");
        assert_eq!(fixed_width(123456789012.0, 10), "1.23457e11");
        // 20 characters hold every f64 of a road exactly.
        let x = 0.012345678901234567;
        assert_eq!(fixed_width(x, 20).trim().parse::<f64>().unwrap(), x);
        assert_eq!(fixed_width(f64::NAN, 10), "**********");
    }
}
