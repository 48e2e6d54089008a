//! OpenCRG reader: header, data and modifiers into a road surface (the
//! rules are listed in the module documentation of `config::crg`).

use super::data::{Context, Data};
use super::header::{parse_header, ChannelKind};
use super::{CrgError, CrgErrorKind, CrgFormat, CrgPlace};
use crate::road::surface::{reference_elevation_from_slope, RoadSurface, UAxis};
use std::path::Path;

/// Reads the OpenCRG file at `path` (see [`parse_crg`]).
pub fn read_crg(path: &Path) -> Result<RoadSurface, CrgError> {
    let name = path.display().to_string();
    let bytes = crate::io::read_input(path).map_err(|e| {
        let (value, expected) = match e {
            crate::io::IoError::Io { error, .. } => (
                format!("cannot read the file: {error}"),
                "a readable OpenCRG file",
            ),
            crate::io::IoError::NotAFile { what, .. } => {
                (what.to_string(), "a regular file: an OpenCRG file")
            }
            other => (other.to_string(), "a readable OpenCRG file"),
        };
        CrgError::new(&name, CrgPlace::File, CrgErrorKind::Read, value, expected)
    })?;
    parse_crg(&bytes, &name)
}

/// The road surface an OpenCRG file's bytes describe; `path` names the
/// file in errors. Never panics: every malformed input is an error.
pub fn parse_crg(bytes: &[u8], path: &str) -> Result<RoadSurface, CrgError> {
    let header = parse_header(bytes, path)?;
    let file = Context { path, header };
    let layout = file.layout()?;
    let format = file.header.format.unwrap_or(CrgFormat::Krbi);
    let data = if format.is_binary() {
        file.binary_data(bytes, format, layout.channels)?
    } else {
        file.text_data(bytes, format, layout.channels)?
    };
    file.surface(&layout, &data, format)
}

/// Which data column holds what; long sections sorted by v.
struct Layout {
    channels: usize,
    u: Option<usize>,
    phi: Option<usize>,
    slope: Option<usize>,
    banking: Option<usize>,
    /// (v, column) of each long section, v increasing.
    long_sections: Vec<(f64, usize)>,
}

impl Context<'_> {
    /// The columns of the channels; long sections by position (sorted) or
    /// by number (placed from V_RIGHT and V_INCREMENT), at least 2.
    fn layout(&self) -> Result<Layout, CrgError> {
        let mut layout = Layout {
            channels: self.header.channels.len(),
            u: None,
            phi: None,
            slope: None,
            banking: None,
            long_sections: Vec::new(),
        };
        let mut at_v = Vec::new();
        let mut numbered = Vec::new();
        for (column, channel) in self.header.channels.iter().enumerate() {
            let slot = match channel.kind {
                ChannelKind::U => &mut layout.u,
                ChannelKind::Phi => &mut layout.phi,
                ChannelKind::Slope => &mut layout.slope,
                ChannelKind::Banking => &mut layout.banking,
                ChannelKind::LongSectionAt(v) => {
                    at_v.push((v, column, channel.line));
                    continue;
                }
                ChannelKind::LongSectionNumber(n) => {
                    numbered.push((n, column, channel.line));
                    continue;
                }
            };
            if slot.is_some() {
                return Err(self.error(
                    CrgPlace::Line(channel.line),
                    CrgErrorKind::Invalid,
                    format!("a second {:?} channel", channel.kind),
                    "each reference line channel once",
                ));
            }
            *slot = Some(column);
        }
        if !at_v.is_empty() && !numbered.is_empty() {
            return Err(self.error(
                CrgPlace::Line(numbered[0].2),
                CrgErrorKind::Invalid,
                format!(
                    "long sections given both by position (line {}) and by number",
                    at_v[0].2
                ),
                "all long sections as `long section at v = X,m` or all as `long section N,m`",
            ));
        }
        let count = at_v.len() + numbered.len();
        if count < 2 {
            return Err(self.error(
                CrgPlace::File,
                CrgErrorKind::Invalid,
                format!("{count} long section(s) in $KD_DEFINITION"),
                "at least 2 long sections (`D:long section at v = X,m`)",
            ));
        }
        if numbered.is_empty() {
            at_v.sort_by(|a, b| a.0.total_cmp(&b.0));
            for pair in at_v.windows(2) {
                if pair[1].0 - pair[0].0 < 1e-6 {
                    return Err(self.error(
                        CrgPlace::Line(pair[1].2),
                        CrgErrorKind::Invalid,
                        format!(
                            "long sections at v = {} m and {} m (line {})",
                            pair[1].0, pair[0].0, pair[0].2
                        ),
                        "long sections at least 1e-6 m apart",
                    ));
                }
            }
            layout.long_sections = at_v.iter().map(|&(v, c, _)| (v, c)).collect();
        } else {
            let why = "long sections given by number stand at V_RIGHT + (N - 1) V_INCREMENT";
            let right = self.required("LONG_SECTION_V_RIGHT", why)?.value;
            let inc = self.required("LONG_SECTION_V_INCREMENT", why)?;
            if inc.value <= 0.0 {
                return Err(self.error(
                    CrgPlace::Line(inc.line),
                    CrgErrorKind::Invalid,
                    format!("LONG_SECTION_V_INCREMENT = {}", inc.value),
                    "an increment > 0 (m)",
                ));
            }
            numbered.sort_by(|a, b| a.0.total_cmp(&b.0));
            for (k, &(n, _, line)) in numbered.iter().enumerate() {
                if n != (k + 1) as f64 {
                    return Err(self.error(
                        CrgPlace::Line(line),
                        CrgErrorKind::Invalid,
                        format!("long section number {n} (sorted position {})", k + 1),
                        format!("long sections numbered 1 to {}, each once", numbered.len()),
                    ));
                }
            }
            let last = right + (numbered.len() - 1) as f64 * inc.value;
            if let Some(left) = self.road("LONG_SECTION_V_LEFT") {
                if (left.value - last).abs() > 1e-3 * inc.value {
                    return Err(self.error(
                        CrgPlace::Line(left.line),
                        CrgErrorKind::Invalid,
                        format!(
                            "LONG_SECTION_V_LEFT = {} but {} long sections from V_RIGHT = {right} every {} m end at {last}",
                            left.value,
                            numbered.len(),
                            inc.value
                        ),
                        "V_LEFT = V_RIGHT + (number of long sections - 1) V_INCREMENT",
                    ));
                }
            }
            layout.long_sections = numbered
                .iter()
                .enumerate()
                .map(|(k, &(_, c, _))| (right + k as f64 * inc.value, c))
                .collect();
        }
        Ok(layout)
    }

    /// A reference-line channel's value at every row (`first` replaces row
    /// 0, as the C API does for phi and, by not using it, for slope).
    fn channel(
        &self,
        data: &Data,
        column: usize,
        name: &str,
        first: Option<f64>,
    ) -> Result<Vec<f64>, CrgError> {
        (0..data.rows)
            .map(|i| {
                let x = match (i, first) {
                    (0, Some(f)) => f,
                    _ => data.at(i, column),
                };
                if x.is_finite() {
                    Ok(x)
                } else {
                    Err(self.error(
                        data.place(i, column),
                        CrgErrorKind::Invalid,
                        format!("reference line {name} of data row {} is {x}", i + 1),
                        format!("a finite {name}"),
                    ))
                }
            })
            .collect()
    }

    /// A scale modifier: 1 when absent; 0 is refused (the specification
    /// says a factor 0 is ignored, the C API multiplies by it).
    fn scale(&self, key: &str) -> Result<f64, CrgError> {
        match self.modifier(key) {
            None => Ok(1.0),
            Some(e) if e.value == 0.0 => Err(self.error(
                CrgPlace::Line(e.line),
                CrgErrorKind::Unsupported,
                format!("{key} = 0 is ambiguous (the specification ignores it, the C API zeroes the values)"),
                format!("a non-zero {key}, or none"),
            )),
            Some(e) => Ok(e.value),
        }
    }

    /// Banking, slope, phi and other header values that only the C API's
    /// start value decides: END_x must agree with START_x.
    fn start_value(&self, start: &str, end: &str, channel: &str) -> Result<f64, CrgError> {
        let s = self.road(start).map_or(0.0, |e| e.value);
        if let Some(e) = self.road(end) {
            if e.value != s {
                return Err(self.error(
                    CrgPlace::Line(e.line),
                    CrgErrorKind::Unsupported,
                    format!("{end} = {} differs from {start} = {s} without a `reference line {channel}` channel (the C API uses {start} throughout)", e.value),
                    format!("a `D:reference line {channel}` channel for a varying {channel}, or {end} = {start}"),
                ));
            }
        }
        Ok(s)
    }

    fn surface(
        &self,
        layout: &Layout,
        data: &Data,
        format: CrgFormat,
    ) -> Result<RoadSurface, CrgError> {
        let rows = data.rows;
        if rows < 2 {
            return Err(self.error(
                CrgPlace::File,
                CrgErrorKind::Invalid,
                format!("{rows} cross section(s) of data"),
                "at least 2 cross sections",
            ));
        }
        let u = self.u_axis(layout, data, format)?;
        let nv = layout.long_sections.len();
        // Grid, v-sorted, SCALE_Z_GRID applied, then NaN replacement.
        let scale_z = self.scale("SCALE_Z_GRID")?;
        let mut z = Vec::with_capacity(rows * nv);
        for i in 0..rows {
            z.extend(
                layout
                    .long_sections
                    .iter()
                    .map(|&(_, c)| data.at(i, c) * scale_z),
            );
        }
        self.replace_missing(&mut z, nv)?;
        if let Some(k) = z.iter().position(|x| x.is_nan()) {
            let (i, j) = (k / nv, k % nv);
            let (v, column) = layout.long_sections[j];
            return Err(self.error(
                data.place(i, column),
                CrgErrorKind::Invalid,
                format!(
                    "missing elevation (NaN) in data row {} (u = {} m), long section at v = {v} m",
                    i + 1,
                    u.at(i)
                ),
                "a number, or GRID_NAN_MODE = 1 (replace by GRID_NAN_OFFSET) or 2 (by the neighbour towards the right) in $ROAD_CRG_MODS",
            ));
        }
        if let Some(k) = z.iter().position(|x| !x.is_finite()) {
            let (v, column) = layout.long_sections[k % nv];
            return Err(self.error(
                data.place(k / nv, column),
                CrgErrorKind::Invalid,
                format!("elevation {} at v = {v} m", z[k]),
                "a finite elevation (m)",
            ));
        }
        if let Some(offset) = self.modifier("REFLINE_OFFSET_Z") {
            z.iter_mut().for_each(|x| *x += offset.value);
        }
        if let Some(e) = self
            .road("REFERENCE_LINE_OFFSET_Z")
            .filter(|e| e.value != 0.0)
        {
            return Err(self.error(
                CrgPlace::Line(e.line),
                CrgErrorKind::Unsupported,
                format!(
                    "REFERENCE_LINE_OFFSET_Z = {} (the C API reads but does not apply it)",
                    e.value
                ),
                "REFERENCE_LINE_OFFSET_Z = 0 or none; REFLINE_OFFSET_Z in $ROAD_CRG_MODS moves z",
            ));
        }
        let start_phi = self
            .road("REFERENCE_LINE_START_PHI")
            .map_or(0.0, |e| e.value);
        let heading = match layout.phi {
            Some(c) => self.channel(data, c, "phi", Some(start_phi))?,
            None => vec![start_phi; rows],
        };
        let reference_elevation = self.reference_elevation(layout, data, &u)?;
        let banking = match layout.banking {
            Some(c) => {
                let scale = self.scale("SCALE_BANKING")?;
                let b = self.channel(data, c, "banking", None)?;
                Some(b.iter().map(|x| x * scale).collect())
            }
            None => {
                let b =
                    self.start_value("REFERENCE_LINE_START_B", "REFERENCE_LINE_END_B", "banking")?
                        * self.scale("SCALE_BANKING")?;
                (b != 0.0).then(|| vec![b; rows])
            }
        };
        let v: Vec<f64> = layout.long_sections.iter().map(|&(v, _)| v).collect();
        let field = |e: crate::field::FieldError| {
            self.error(
                CrgPlace::File,
                CrgErrorKind::Invalid,
                e.to_string(),
                "a consistent road surface",
            )
        };
        let mut surface = RoadSurface::new(u, v, z)
            .map_err(field)?
            .with_heading(heading)
            .map_err(field)?;
        if let Some(zr) = reference_elevation {
            surface = surface.with_reference_elevation(zr).map_err(field)?;
        }
        if let Some(b) = banking {
            surface = surface.with_banking(b).map_err(field)?;
        }
        Ok(surface)
    }

    fn u_axis(&self, layout: &Layout, data: &Data, format: CrgFormat) -> Result<UAxis, CrgError> {
        let Some(c) = layout.u else {
            let inc = self.increment("the distance between cross sections")?;
            let start = self.road("REFERENCE_LINE_START_U").map_or(0.0, |e| e.value);
            if !format.is_binary() && self.road("REFERENCE_LINE_END_U").is_some() {
                let declared = self.declared_rows("")?;
                if declared != data.rows as f64 {
                    return Err(self.error(
                        CrgPlace::File,
                        CrgErrorKind::Invalid,
                        format!(
                            "the header declares {declared} cross sections (START_U to END_U every INCREMENT), the data hold {}",
                            data.rows
                        ),
                        "as many data rows as START_U, END_U and INCREMENT declare (is the file truncated?)",
                    ));
                }
            }
            return Ok(UAxis::Uniform {
                start_m: start,
                increment_m: inc,
                count: data.rows,
            });
        };
        let u = self.channel(data, c, "u", None)?;
        let (mut du_min, mut du_max) = (f64::INFINITY, 0.0f64);
        for i in 1..u.len() {
            let du = u[i] - u[i - 1];
            if du < 1e-6 {
                return Err(self.error(
                    data.place(i, c),
                    CrgErrorKind::Invalid,
                    format!(
                        "reference line u = {} m after {} m in data row {}",
                        u[i],
                        u[i - 1],
                        i + 1
                    ),
                    "u increasing by at least 1e-6 m per cross section",
                ));
            }
            du_min = du_min.min(du);
            du_max = du_max.max(du);
        }
        if (du_max - du_min) / du_min > 0.03 {
            return Err(self.error(
                CrgPlace::File,
                CrgErrorKind::Unsupported,
                format!("the reference line u spacing varies from {du_min} to {du_max} m"),
                "a u channel spaced uniformly within 3 % (the C API's limit)",
            ));
        }
        Ok(UAxis::Explicit(u))
    }

    /// The reference line elevation from the slope channel or START_S.
    fn reference_elevation(
        &self,
        layout: &Layout,
        data: &Data,
        u: &UAxis,
    ) -> Result<Option<Vec<f64>>, CrgError> {
        let scale = self.scale("SCALE_SLOPE")?;
        let start_z = self.road("REFERENCE_LINE_START_Z").map_or(0.0, |e| e.value);
        // SCALE_SLOPE makes the header's END_Z invalid (crgMgr.c).
        let end_z = match self.modifier("SCALE_SLOPE") {
            Some(_) => None,
            None => self.road("REFERENCE_LINE_END_Z").map(|e| e.value),
        };
        let slope: Vec<f64> = match layout.slope {
            Some(c) => self.channel(data, c, "slope", Some(0.0))?,
            None => {
                let s =
                    self.start_value("REFERENCE_LINE_START_S", "REFERENCE_LINE_END_S", "slope")?;
                if s == 0.0 {
                    return Ok(None);
                }
                vec![s; data.rows]
            }
        };
        Ok(Some(reference_elevation_from_slope(
            u,
            |i| slope[i] * scale,
            start_z,
            end_z,
        )))
    }

    /// GRID_NAN_MODE: 0 keeps NaN, 1 sets it to GRID_NAN_OFFSET, 2 copies
    /// the neighbour towards lower v, leading NaNs the first value to their
    /// left (`crgLoaderHandleNaNs`, per cross section).
    fn replace_missing(&self, z: &mut [f64], nv: usize) -> Result<(), CrgError> {
        let mode = self.modifier("GRID_NAN_MODE");
        let offset = self.modifier("GRID_NAN_OFFSET");
        let mode_value = match (mode, offset) {
            (None, None) => return Ok(()),
            (Some(m), _) if ![0.0, 1.0, 2.0].contains(&m.value) => {
                return Err(self.error(
                    CrgPlace::Line(m.line),
                    CrgErrorKind::Invalid,
                    format!("GRID_NAN_MODE = {}", m.value),
                    "0 (keep), 1 (replace by GRID_NAN_OFFSET) or 2 (by the neighbouring value)",
                ))
            }
            (Some(m), Some(o)) if m.value == 0.0 => {
                return Err(self.error(
                    CrgPlace::Line(o.line),
                    CrgErrorKind::Invalid,
                    "GRID_NAN_OFFSET with GRID_NAN_MODE = 0 (NaN kept)",
                    "no GRID_NAN_OFFSET, or GRID_NAN_MODE 1 or 2",
                ))
            }
            (Some(m), _) => m.value,
            // The C API's default mode when only an offset is given.
            (None, Some(_)) => 2.0,
        };
        let offset_value = offset.map_or(0.0, |o| o.value);
        if mode_value == 2.0 && offset_value != 0.0 {
            return Err(self.error(
                CrgPlace::Line(offset.map_or(0, |o| o.line)),
                CrgErrorKind::Unsupported,
                format!("GRID_NAN_OFFSET = {offset_value} with GRID_NAN_MODE = 2"),
                "GRID_NAN_OFFSET = 0 with mode 2, or mode 1 (replace by the offset)",
            ));
        }
        for row in z.chunks_exact_mut(nv) {
            match mode_value as u8 {
                1 => row
                    .iter_mut()
                    .filter(|x| x.is_nan())
                    .for_each(|x| *x = offset_value),
                2 => {
                    for j in 1..nv {
                        if row[j].is_nan() {
                            row[j] = row[j - 1];
                        }
                    }
                    for j in (1..nv).rev() {
                        if row[j - 1].is_nan() && !row[j].is_nan() {
                            row[j - 1] = row[j];
                        }
                    }
                }
                _ => {}
            }
        }
        Ok(())
    }
}
