//! The text header of an OpenCRG file: its sections, keys and channel
//! definitions, up to the `$$$$` line where the data start.

use super::{CrgError, CrgErrorKind, CrgFormat, CrgPlace};
use std::collections::HashMap;

/// `$ROAD_CRG` keys of the OpenCRG 1.2 specification (section 3.4.2), and
/// the curvature-check flag the ASAM Matlab writer adds (`crg_write.m`).
const ROAD_KEYS: [&str; 29] = [
    "REFERENCE_LINE_START_U",
    "REFERENCE_LINE_END_U",
    "REFERENCE_LINE_INCREMENT",
    "LONG_SECTION_V_RIGHT",
    "LONG_SECTION_V_LEFT",
    "LONG_SECTION_V_INCREMENT",
    "REFERENCE_LINE_START_S",
    "REFERENCE_LINE_END_S",
    "REFERENCE_LINE_START_B",
    "REFERENCE_LINE_END_B",
    "REFERENCE_LINE_START_X",
    "REFERENCE_LINE_START_Y",
    "REFERENCE_LINE_END_X",
    "REFERENCE_LINE_END_Y",
    "REFERENCE_LINE_OFFSET_X",
    "REFERENCE_LINE_OFFSET_Y",
    "REFERENCE_LINE_START_PHI",
    "REFERENCE_LINE_END_PHI",
    "REFERENCE_LINE_OFFSET_PHI",
    "REFERENCE_LINE_START_Z",
    "REFERENCE_LINE_END_Z",
    "REFERENCE_LINE_OFFSET_Z",
    "REFERENCE_LINE_START_LON",
    "REFERENCE_LINE_START_LAT",
    "REFERENCE_LINE_END_LON",
    "REFERENCE_LINE_END_LAT",
    "REFERENCE_LINE_START_ALT",
    "REFERENCE_LINE_END_ALT",
    "REFERENCE_LINE_CURV_CHECK",
];

/// `$ROAD_CRG_MODS` keys that change z(u, v) and are applied.
const APPLIED_MODS: [&str; 6] = [
    "SCALE_Z_GRID",
    "SCALE_SLOPE",
    "SCALE_BANKING",
    "REFLINE_OFFSET_Z",
    "GRID_NAN_MODE",
    "GRID_NAN_OFFSET",
];

/// Modifiers that only move the road in x/y: z(u, v) does not change.
const XY_MODS: [&str; 6] = [
    "REFLINE_OFFSET_X",
    "REFLINE_OFFSET_Y",
    "REFLINE_OFFSET_PHI",
    "REFLINE_ROTCENTER_X",
    "REFLINE_ROTCENTER_Y",
    "SCALE_CURVATURE",
];

/// Modifiers that change z(u, v) in ways not implemented here.
const UNSUPPORTED_MODS: [&str; 12] = [
    "REFPOINT_U",
    "REFPOINT_U_FRACTION",
    "REFPOINT_U_OFFSET",
    "REFPOINT_V",
    "REFPOINT_V_FRACTION",
    "REFPOINT_V_OFFSET",
    "REFPOINT_X",
    "REFPOINT_Y",
    "REFPOINT_Z",
    "REFPOINT_PHI",
    "SCALE_LENGTH",
    "SCALE_WIDTH",
];

/// `$ROAD_CRG_OPTS` options that do not change z inside the grid (border
/// modes act outside it, the rest steer searches, messages and checks;
/// CHECK_PRO / CHECK_WGS as the ASAM Matlab writer names them).
const UNUSED_OPTS: [&str; 24] = [
    "BORDER_MODE_U",
    "BORDER_OFFSET_U",
    "BORDER_MODE_V",
    "BORDER_OFFSET_V",
    "REFLINE_CONTINUATION",
    "REFLINE_SEARCH_FAR",
    "REFLINE_SEARCH_CLOSE",
    "REFLINE_SEARCH_U",
    "REFLINE_SEARCH_UFRAC",
    "WARN_MSGS",
    "WARN_CURV_LOCAL",
    "WARN_CURV_GLOBAL",
    "LOG_MSGS",
    "LOG_EVAL",
    "LOG_EVAL_FREQ",
    "LOG_HIST",
    "LOG_HIST_FREQ",
    "LOG_STAT",
    "LOG_STAT_FREQ",
    "CHECK_EPS",
    "CHECK_INC",
    "CHECK_TOL",
    "CHECK_PRO",
    "CHECK_WGS",
];

/// Options that change z near the ends of the grid (smoothing zones).
const UNSUPPORTED_OPTS: [&str; 2] = ["BORDER_SMOOTH_UBEG", "BORDER_SMOOTH_UEND"];

/// A number from the header and the line it was on.
#[derive(Debug, Clone, Copy)]
pub(super) struct Entry {
    pub value: f64,
    pub line: usize,
}

/// What a data channel (`D:` line) holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum ChannelKind {
    U,
    Phi,
    Slope,
    Banking,
    /// `long section at v = X,m`.
    LongSectionAt(f64),
    /// `long section N,m`.
    LongSectionNumber(f64),
}

/// One data channel, in the order of the data columns.
#[derive(Debug, Clone, Copy)]
pub(super) struct Channel {
    pub kind: ChannelKind,
    pub line: usize,
}

/// Everything the header says.
#[derive(Debug, Default)]
pub(super) struct Header {
    pub road: HashMap<&'static str, Entry>,
    pub mods: HashMap<&'static str, Entry>,
    /// Whether the file has a `$ROAD_CRG_MODS` section (even an empty
    /// one): without it the C API's default modifiers apply.
    pub has_mods_section: bool,
    pub format: Option<CrgFormat>,
    pub channels: Vec<Channel>,
    /// Byte offset of the first data byte.
    pub data_start: usize,
    /// Line number of the first data line.
    pub data_line: usize,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Section {
    None,
    Comment,
    Road,
    Definition,
    Mods,
    Opts,
    Projection,
}

/// A header number: fixed or scientific notation (a Fortran `D` exponent
/// allowed), finite.
pub(super) fn parse_number(text: &str) -> Option<f64> {
    let t = text.trim();
    if t.is_empty()
        || !t
            .bytes()
            .all(|b| b.is_ascii_digit() || b"+-.eEdD".contains(&b))
    {
        return None;
    }
    let t = t.replace(['d', 'D'], "e");
    t.parse::<f64>().ok().filter(|x| x.is_finite())
}

/// The line starting at `pos` (without its `\n` and a trailing `\r`) and
/// where the next one starts.
pub(super) fn line_at(bytes: &[u8], pos: usize) -> (&[u8], usize) {
    let rest = &bytes[pos..];
    let (line, next) = match rest.iter().position(|&b| b == b'\n') {
        Some(i) => (&rest[..i], pos + i + 1),
        None => (rest, bytes.len()),
    };
    (line.strip_suffix(b"\r").unwrap_or(line), next)
}

struct Parser<'a> {
    path: &'a str,
    header: Header,
    line: usize,
}

impl Parser<'_> {
    fn error(
        &self,
        kind: CrgErrorKind,
        what: impl Into<String>,
        expected: impl Into<String>,
    ) -> CrgError {
        CrgError::new(self.path, CrgPlace::Line(self.line), kind, what, expected)
    }

    /// A section keyword line (`$...`); returns the new section.
    fn keyword(&self, text: &str) -> Result<Section, CrgError> {
        let word: String = text
            .split(|c: char| c.is_whitespace() || c == '!')
            .next()
            .unwrap_or("")
            .to_ascii_uppercase();
        Ok(match word.as_str() {
            "$CT" => Section::Comment,
            "$ROAD_CRG" => Section::Road,
            "$KD_DEFINITION" => Section::Definition,
            "$ROAD_CRG_MODS" => Section::Mods,
            "$ROAD_CRG_OPTS" => Section::Opts,
            "$ROAD_CRG_MPRO" => Section::Projection,
            "$ROAD_CRG_FILE" => {
                return Err(self.error(
                    CrgErrorKind::Unsupported,
                    "`$ROAD_CRG_FILE` (a reference to another OpenCRG file) is not supported",
                    "one self-contained file: header and data together",
                ))
            }
            "$" => Section::None,
            w if w.starts_with("$!") => Section::None,
            w => {
                return Err(self.error(
                    CrgErrorKind::Unsupported,
                    format!("unknown section `{w}`"),
                    "$CT, $ROAD_CRG, $KD_DEFINITION, $ROAD_CRG_MODS, $ROAD_CRG_OPTS, $ROAD_CRG_MPRO, a `$` end line or the `$$$$` data line",
                ))
            }
        })
    }

    /// `KEY = value` of `section`, checked against its known keys.
    fn key_value(&mut self, section: Section, text: &str) -> Result<(), CrgError> {
        let Some((key, value)) = text.split_once('=') else {
            return Err(self.error(
                CrgErrorKind::Invalid,
                format!("`{text}` in {}", section_name(section)),
                "a `KEY = value` line",
            ));
        };
        let key_upper = key.trim().to_ascii_uppercase();
        let known: Vec<&'static str> = match section {
            Section::Road => ROAD_KEYS.to_vec(),
            Section::Mods => [&APPLIED_MODS[..], &XY_MODS[..], &UNSUPPORTED_MODS[..]].concat(),
            _ => [&UNUSED_OPTS[..], &UNSUPPORTED_OPTS[..]].concat(),
        };
        let Some(&key) = known.iter().find(|k| **k == key_upper) else {
            return Err(self.error(
                CrgErrorKind::Unsupported,
                format!("unknown key `{}` in {}", key.trim(), section_name(section)),
                format!("one of {}", known.join(", ")),
            ));
        };
        if UNSUPPORTED_MODS.contains(&key) {
            return Err(self.error(
                CrgErrorKind::Unsupported,
                format!("modifier `{key}` is not supported (it re-locates or re-scales the grid in u/v)"),
                "only SCALE_Z_GRID, SCALE_SLOPE, SCALE_BANKING, REFLINE_OFFSET_Z, GRID_NAN_MODE, GRID_NAN_OFFSET change z; x/y-only modifiers are ignored",
            ));
        }
        if UNSUPPORTED_OPTS.contains(&key) {
            return Err(self.error(
                CrgErrorKind::Unsupported,
                format!("option `{key}` is not supported (it smooths z near the end of the grid)"),
                "a file without BORDER_SMOOTH_UBEG / BORDER_SMOOTH_UEND",
            ));
        }
        let Some(number) = parse_number(value) else {
            return Err(self.error(
                CrgErrorKind::Invalid,
                format!("{key} = `{}` is not a number", value.trim()),
                "a finite number (fixed or scientific notation)",
            ));
        };
        let map = match section {
            Section::Road => &mut self.header.road,
            Section::Mods => &mut self.header.mods,
            _ => return Ok(()),
        };
        if let Some(first) = map.get(key) {
            let first_line = first.line;
            return Err(self.error(
                CrgErrorKind::Invalid,
                format!("{key} given twice (first on line {first_line})"),
                "each key once",
            ));
        }
        map.insert(
            key,
            Entry {
                value: number,
                line: self.line,
            },
        );
        Ok(())
    }

    /// A `$KD_DEFINITION` line: the format, a channel, or a virtual channel.
    fn definition(&mut self, text: &str) -> Result<(), CrgError> {
        if let Some(code) = text.strip_prefix("#:") {
            let code = code.split_whitespace().next().unwrap_or("");
            let Some(format) = CrgFormat::from_code(code) else {
                return Err(self.error(
                    CrgErrorKind::Unsupported,
                    format!("data format `#:{code}`"),
                    "#:KRBI, #:KDBI, #:LRFI or #:LDFI",
                ));
            };
            if self.header.format.is_some() {
                return Err(self.error(
                    CrgErrorKind::Invalid,
                    "a second `#:` format line",
                    "one data format",
                ));
            }
            self.header.format = Some(format);
            return Ok(());
        }
        if text.starts_with("U:") || text.starts_with("u:") {
            return Ok(()); // virtual channel, for IPLOS viewing only
        }
        let Some(definition) = text.strip_prefix("D:").or_else(|| text.strip_prefix("d:")) else {
            return Err(self.error(
                CrgErrorKind::Invalid,
                format!("`{text}` in $KD_DEFINITION"),
                "a `#:` format, `D:` channel or `U:` virtual channel line",
            ));
        };
        let kind = self.channel_kind(definition)?;
        self.header.channels.push(Channel {
            kind,
            line: self.line,
        });
        Ok(())
    }

    fn channel_kind(&self, definition: &str) -> Result<ChannelKind, CrgError> {
        let (name, unit) = definition.split_once(',').unwrap_or((definition, ""));
        let name = name
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
            .to_ascii_lowercase();
        let unit = unit.trim().to_ascii_lowercase();
        let want_unit = |wanted: &str, kind: ChannelKind| {
            if unit == wanted {
                Ok(kind)
            } else {
                Err(self.error(
                    CrgErrorKind::Invalid,
                    format!("channel `{name}` with unit `{unit}`"),
                    format!("the unit `{wanted}`: `D:{name},{wanted}`"),
                ))
            }
        };
        if let Some(rest) = name.strip_prefix("long section") {
            let rest = rest.trim();
            let kind = if let Some(at) = rest.strip_prefix("at v") {
                let value = at.trim().strip_prefix('=').and_then(parse_number);
                match value {
                    Some(v) => ChannelKind::LongSectionAt(v),
                    None => {
                        return Err(self.error(
                            CrgErrorKind::Invalid,
                            format!("long section position `{rest}`"),
                            "`D:long section at v = X,m` with X a number (m)",
                        ))
                    }
                }
            } else {
                match parse_number(rest) {
                    Some(n) => ChannelKind::LongSectionNumber(n),
                    None => {
                        return Err(self.error(
                            CrgErrorKind::Invalid,
                            format!("long section `{rest}`"),
                            "`D:long section at v = X,m` or `D:long section N,m`",
                        ))
                    }
                }
            };
            return want_unit("m", kind);
        }
        match name.as_str() {
            "reference line u" => want_unit("m", ChannelKind::U),
            "reference line phi" => want_unit("rad", ChannelKind::Phi),
            "reference line slope" => want_unit("m/m", ChannelKind::Slope),
            "reference line banking" => want_unit("m/m", ChannelKind::Banking),
            "reference line x" | "reference line y" => Err(self.error(
                CrgErrorKind::Unsupported,
                format!("channel `{name}`: a reference line given by x/y points is not supported"),
                "a reference line given by u (implicit or a `reference line u` channel) and phi",
            )),
            _ => Err(self.error(
                CrgErrorKind::Unsupported,
                format!("channel `{name}`"),
                "reference line u, phi, slope, banking, or long sections",
            )),
        }
    }
}

fn section_name(section: Section) -> &'static str {
    match section {
        Section::Road => "$ROAD_CRG",
        Section::Mods => "$ROAD_CRG_MODS",
        Section::Opts => "$ROAD_CRG_OPTS",
        Section::Definition => "$KD_DEFINITION",
        Section::Comment => "$CT",
        Section::Projection => "$ROAD_CRG_MPRO",
        Section::None => "no section",
    }
}

/// Parses the header of `bytes` (for messages: the file `path`).
pub(super) fn parse_header(bytes: &[u8], path: &str) -> Result<Header, CrgError> {
    let mut parser = Parser {
        path,
        header: Header::default(),
        line: 0,
    };
    let mut section = Section::None;
    let mut pos = 0;
    while pos < bytes.len() {
        let (raw, next) = line_at(bytes, pos);
        pos = next;
        parser.line += 1;
        let text = String::from_utf8_lossy(raw);
        let trimmed = text.trim_start();
        if trimmed.starts_with("$$$$") {
            parser.header.data_start = pos;
            parser.header.data_line = parser.line + 1;
            return Ok(parser.header);
        }
        // In a comment block only a `$` in the first column ends it (C API).
        let is_keyword = if section == Section::Comment {
            text.starts_with('$')
        } else {
            trimmed.starts_with('$')
        };
        if is_keyword {
            section = parser.keyword(trimmed)?;
            parser.header.has_mods_section |= section == Section::Mods;
            continue;
        }
        if matches!(
            section,
            Section::Comment | Section::Projection | Section::None
        ) {
            continue;
        }
        let content = trimmed.split('!').next().unwrap_or("").trim();
        if content.is_empty() || content.starts_with('*') {
            continue;
        }
        match section {
            Section::Definition => parser.definition(content)?,
            _ => parser.key_value(section, content)?,
        }
    }
    Err(CrgError::new(
        path,
        CrgPlace::File,
        CrgErrorKind::Invalid,
        format!(
            "no data section ({} lines, {} bytes, without a `$$$$` line)",
            parser.line,
            bytes.len()
        ),
        "an OpenCRG file: header sections, then a line of `$$$$...` and the data",
    ))
}
