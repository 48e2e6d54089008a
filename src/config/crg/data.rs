//! Decoding an OpenCRG file's data section (binary KRBI / KDBI or text
//! LRFI / LDFI) and the header look-ups decoding needs.

use super::header::{line_at, parse_number, Entry, Header};
use super::{CrgError, CrgErrorKind, CrgFormat, CrgPlace};

/// The decoded data: `rows` cross sections of `channels` values, and where
/// each value stands in the file.
pub(super) struct Data {
    pub rows: usize,
    channels: usize,
    values: Vec<f64>,
    origin: Origin,
}

enum Origin {
    Binary {
        start: usize,
        width: usize,
    },
    Text {
        lines: Vec<usize>,
        lines_per_row: usize,
        per_line: usize,
    },
}

impl Data {
    pub(super) fn at(&self, row: usize, column: usize) -> f64 {
        self.values[row * self.channels + column]
    }

    pub(super) fn place(&self, row: usize, column: usize) -> CrgPlace {
        match &self.origin {
            Origin::Binary { start, width } => {
                CrgPlace::Byte(start + (row * self.channels + column) * width)
            }
            Origin::Text {
                lines,
                lines_per_row,
                per_line,
            } => CrgPlace::Line(lines[row * lines_per_row + column / per_line]),
        }
    }
}

/// One file being read: its name (for errors) and its header.
pub(super) struct Context<'a> {
    pub path: &'a str,
    pub header: Header,
}

impl Context<'_> {
    pub(super) fn error(
        &self,
        place: CrgPlace,
        kind: CrgErrorKind,
        what: impl Into<String>,
        expected: impl Into<String>,
    ) -> CrgError {
        CrgError::new(self.path, place, kind, what, expected)
    }

    pub(super) fn road(&self, key: &str) -> Option<Entry> {
        self.header.road.get(key).copied()
    }

    pub(super) fn modifier(&self, key: &str) -> Option<Entry> {
        self.header.mods.get(key).copied()
    }

    /// A required `$ROAD_CRG` key.
    pub(super) fn required(&self, key: &str, why: &str) -> Result<Entry, CrgError> {
        self.road(key).ok_or_else(|| {
            self.error(
                CrgPlace::File,
                CrgErrorKind::Invalid,
                format!("$ROAD_CRG has no {key}"),
                format!("{key} = <number>: {why}"),
            )
        })
    }

    /// REFERENCE_LINE_INCREMENT, > 0.
    pub(super) fn increment(&self, why: &str) -> Result<f64, CrgError> {
        let inc = self.required("REFERENCE_LINE_INCREMENT", why)?;
        if inc.value > 0.0 {
            Ok(inc.value)
        } else {
            Err(self.error(
                CrgPlace::Line(inc.line),
                CrgErrorKind::Invalid,
                format!("REFERENCE_LINE_INCREMENT = {}", inc.value),
                "an increment > 0 (m)",
            ))
        }
    }

    /// The number of cross sections START_U, END_U and INCREMENT declare,
    /// round((END_U - START_U) / INCREMENT) + 1, as f64 (not yet trusted).
    pub(super) fn declared_rows(&self, why: &str) -> Result<f64, CrgError> {
        let end = self.required("REFERENCE_LINE_END_U", why)?;
        let start = self.road("REFERENCE_LINE_START_U").map_or(0.0, |e| e.value);
        let inc = self.increment(why)?;
        let rows = ((end.value - start) / inc).round() + 1.0;
        if !(rows >= 2.0 && rows.is_finite()) {
            return Err(self.error(
                CrgPlace::Line(end.line),
                CrgErrorKind::Invalid,
                format!(
                    "REFERENCE_LINE_START_U = {}, END_U = {}, INCREMENT = {} give {} cross sections",
                    num(start),
                    num(end.value),
                    num(inc),
                    num(rows)
                ),
                "a finite number of cross sections, at least 2 (END_U at least one INCREMENT beyond START_U)",
            ));
        }
        Ok(rows)
    }

    /// KRBI / KDBI data: big-endian values, rows counted from the header.
    pub(super) fn binary_data(
        &self,
        bytes: &[u8],
        format: CrgFormat,
        channels: usize,
    ) -> Result<Data, CrgError> {
        let width = format.value_width();
        let start = self.header.data_start;
        let rows = self.declared_rows(
            "binary data are counted from START_U, END_U and INCREMENT (as the C API)",
        )?;
        let row_bytes = channels * width;
        let available = bytes.len() - start;
        let needed = rows * row_bytes as f64;
        if needed > available as f64 {
            return Err(self.error(
                CrgPlace::Byte(start),
                CrgErrorKind::Invalid,
                format!(
                    "the header declares {} cross sections of {channels} {} values ({} bytes), the file holds {available} bytes of data",
                    num(rows),
                    format.code(),
                    num(needed)
                ),
                "the complete data section (is the file truncated, or END_U / INCREMENT wrong?)",
            ));
        }
        let rows = rows as usize;
        let needed = rows * row_bytes;
        let extra = available - needed;
        let pad_start = start + needed;
        if extra >= 80 || !extra.is_multiple_of(width) {
            return Err(self.error(
                CrgPlace::Byte(pad_start),
                CrgErrorKind::Invalid,
                format!("{extra} bytes follow the {rows} cross sections the header declares"),
                format!("at most 79 bytes of NaN padding ({width}-byte values) after the data"),
            ));
        }
        let decode = |chunk: &[u8]| -> f64 {
            if width == 4 {
                f32::from_be_bytes([chunk[0], chunk[1], chunk[2], chunk[3]]) as f64
            } else {
                f64::from_be_bytes([
                    chunk[0], chunk[1], chunk[2], chunk[3], chunk[4], chunk[5], chunk[6], chunk[7],
                ])
            }
        };
        if let Some(k) = bytes[pad_start..]
            .chunks_exact(width)
            .position(|c| !decode(c).is_nan())
        {
            return Err(self.error(
                CrgPlace::Byte(pad_start + k * width),
                CrgErrorKind::Invalid,
                format!("a number after the {rows} cross sections the header declares"),
                "only NaN padding after the data (or END_U / INCREMENT for more cross sections)",
            ));
        }
        let values = bytes[start..pad_start]
            .chunks_exact(width)
            .map(decode)
            .collect();
        Ok(Data {
            rows,
            channels,
            values,
            origin: Origin::Binary { start, width },
        })
    }

    /// LRFI / LDFI data: fixed-width values, 80 characters per line at
    /// most, each cross section starting on a new line; blank lines skipped.
    pub(super) fn text_data(
        &self,
        bytes: &[u8],
        format: CrgFormat,
        channels: usize,
    ) -> Result<Data, CrgError> {
        let width = format.value_width();
        let per_line = 80 / width;
        let lines_per_row = channels.div_ceil(per_line);
        let mut values = Vec::new();
        let mut lines = Vec::new();
        let mut pos = self.header.data_start;
        let mut line_number = self.header.data_line;
        let mut column = 0;
        while pos < bytes.len() {
            let (raw, next) = line_at(bytes, pos);
            pos = next;
            let this_line = line_number;
            line_number += 1;
            if raw.iter().all(|b| b.is_ascii_whitespace()) {
                continue;
            }
            let row = values.len() / channels + 1;
            let count = per_line.min(channels - column);
            let chars = count * width;
            let place = CrgPlace::Line(this_line);
            if raw.len() < chars {
                return Err(self.error(
                    place,
                    CrgErrorKind::Invalid,
                    format!("{} characters on a line of data row {row}", raw.len()),
                    format!(
                        "{count} values of {width} characters ({chars} characters): {channels} values per row, {per_line} per line, in {}",
                        format.code()
                    ),
                ));
            }
            if !raw[chars..].iter().all(|b| b.is_ascii_whitespace()) {
                return Err(self.error(
                    place,
                    CrgErrorKind::Invalid,
                    format!("text after column {chars} on a line of data row {row}"),
                    format!("{count} values of {width} characters on this line ({channels} per row, {per_line} per line)"),
                ));
            }
            for k in 0..count {
                let field = &raw[k * width..(k + 1) * width];
                let Some(value) = parse_field(field) else {
                    return Err(self.error(
                        place,
                        CrgErrorKind::Invalid,
                        format!(
                            "value {} of data row {row}, `{}`, is not a number",
                            column + k + 1,
                            String::from_utf8_lossy(field)
                        ),
                        format!("a number in {width} characters, or a `*` placeholder for a missing value"),
                    ));
                };
                values.push(value);
            }
            lines.push(this_line);
            column = (column + count) % channels;
        }
        if column != 0 {
            return Err(self.error(
                CrgPlace::Line(line_number.saturating_sub(1)),
                CrgErrorKind::Invalid,
                format!(
                    "the data end inside data row {}: {column} of its {channels} values",
                    values.len() / channels + 1
                ),
                "complete data rows (is the file truncated?)",
            ));
        }
        Ok(Data {
            rows: values.len() / channels,
            channels,
            values,
            origin: Origin::Text {
                lines,
                lines_per_row,
                per_line,
            },
        })
    }
}

/// A header-derived number for a message: plain, or scientific when huge
/// or tiny (a mistyped END_U must not print 300 digits).
fn num(x: f64) -> String {
    if x != 0.0 && !(1e-6..1e15).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// A text data value: a number, `**unused**` (0, as the C API reads it),
/// another `*` placeholder (missing: NaN), or `None`.
fn parse_field(field: &[u8]) -> Option<f64> {
    let text = std::str::from_utf8(field).ok()?.trim();
    if text.starts_with('*') {
        return Some(if text == "**unused**" { 0.0 } else { f64::NAN });
    }
    parse_number(text)
}
