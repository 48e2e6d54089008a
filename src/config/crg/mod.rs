//! ASAM OpenCRG 1.x road surface files (`.crg`) in and out, to and from
//! [`crate::road::surface::RoadSurface`] (CONVENTIONS §8).
//!
//! Followed: the OpenCRG 1.2 specification (`documents/specification`,
//! sections 3.4.2 road parameters, 3.4.3 data definition, 3.4.5
//! modifiers, 3.4.7 road data) and, where it is silent, the C API's loader
//! (`c-api/baselib/src/crgLoader.c`), modifiers (`crgMgr.c`) and writer
//! conventions of the Matlab tools (`matlab/lib/ipl_write.m`).
//!
//! Read:
//! - sections `$CT` (comments), `$ROAD_CRG`, `$KD_DEFINITION`,
//!   `$ROAD_CRG_MODS`, `$ROAD_CRG_OPTS`, `$ROAD_CRG_MPRO` (map projection:
//!   x/y only, skipped), ended by a line starting with `$`; the data start
//!   after the line starting with `$$$$`;
//! - every `$ROAD_CRG` key of the specification; those that only place the
//!   road in x/y or WGS84 (START_X/Y, END_X/Y, OFFSET_X/Y/PHI, END_PHI,
//!   *_LON/LAT/ALT) are checked to be numbers and otherwise unused, since
//!   z(u, v) does not depend on them;
//! - formats `#:KRBI` (binary big-endian f32), `#:KDBI` (f64), `#:LRFI`
//!   (text, 10-character values, 8 per line), `#:LDFI` (20 characters, 4 per
//!   line), each row starting on a new line; no `#:` line means KRBI (the
//!   specification); binary data may be followed by < 80 bytes of NaN
//!   padding (the specification's 80-byte records);
//! - channels `reference line u` (explicit u; without it u_i = START_U +
//!   i INCREMENT), `reference line phi`, `reference line slope`, `reference
//!   line banking`, and the long sections `long section at v = X,m`
//!   (explicit v, any order) or `long section N,m` (N = 1..n, v = V_RIGHT +
//!   (N - 1) V_INCREMENT); `U:` virtual channels are skipped;
//! - the reference line as the C API builds it: phi_0 = START_PHI; the
//!   elevation integrated from the slope channel (or a constant START_S),
//!   starting at START_Z and blended towards END_Z when given
//!   ([`crate::road::surface::reference_elevation_from_slope`]); without a
//!   slope START_Z / END_Z are not used (as the C API); banking from its
//!   channel or the constant START_B;
//! - modifiers that change z(u, v): SCALE_Z_GRID, SCALE_SLOPE,
//!   SCALE_BANKING, REFLINE_OFFSET_Z (added to every z), GRID_NAN_MODE
//!   (0 keep, 1 replace by GRID_NAN_OFFSET, 2 replace by the neighbour
//!   towards the right, as `crgLoaderHandleNaNs`); modifiers that only move
//!   the road in x/y (REFLINE_OFFSET_X/Y/PHI, REFLINE_ROTCENTER_X/Y,
//!   SCALE_CURVATURE) are accepted and unused;
//! - a file **without** a `$ROAD_CRG_MODS` section gets the C API's default
//!   modifiers (`crgOptionSetDefaultModifiers`, which every data set starts
//!   with and which a modifier section replaces whole, `setSection` in
//!   `crgLoader.c`): GRID_NAN_MODE = 2 ("keep last") and REFPOINT_Z = 0
//!   (every elevation moved by -z(u_first, 0); not when START_Z is given
//!   without a slope, where the C API moves only unused header values);
//!   REFPOINT_X / Y / PHI = 0 only place the road in x / y. A file with the
//!   section, even an empty one, gets exactly what it says.
//!
//! Missing values (`*...` placeholders in text, NaN in binary) in the grid
//! are an error naming the first one when the file's own modifier section
//! does not say how to replace them (`GRID_NAN_MODE` 1 or 2).
//! `**unused**` reads as 0, as in the C API (it marks values that are not
//! used, e.g. the first phi).
//!
//! Refused with an error naming the feature: file references
//! (`$ROAD_CRG_FILE`), reference lines given by x/y channels, other
//! channels, REFPOINT_* / SCALE_LENGTH / SCALE_WIDTH modifiers, GRID_NAN_MODE
//! 2 with a GRID_NAN_OFFSET, BORDER_SMOOTH_UBEG/UEND options (they change z
//! inside the grid), REFERENCE_LINE_OFFSET_Z, END_S / END_B differing from
//! START_S / START_B without a slope / banking channel (the C API uses the
//! start value throughout), unknown sections, keys and channels. Sizes the
//! header declares are checked against the file length before anything is
//! allocated for them.

mod data;
mod header;
mod reader;
mod writer;

pub use reader::{parse_crg, read_crg};
pub use writer::{crg_bytes, write_crg};

/// The IPLOS data formats of an OpenCRG file (`#:` line).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CrgFormat {
    /// Binary, big-endian IEEE f32.
    Krbi,
    /// Binary, big-endian IEEE f64.
    Kdbi,
    /// Text, 10 characters per value, 8 values per line.
    Lrfi,
    /// Text, 20 characters per value, 4 values per line.
    Ldfi,
}

impl CrgFormat {
    /// The format's code as written after `#:`.
    pub fn code(self) -> &'static str {
        match self {
            CrgFormat::Krbi => "KRBI",
            CrgFormat::Kdbi => "KDBI",
            CrgFormat::Lrfi => "LRFI",
            CrgFormat::Ldfi => "LDFI",
        }
    }

    fn from_code(code: &str) -> Option<Self> {
        [
            CrgFormat::Krbi,
            CrgFormat::Kdbi,
            CrgFormat::Lrfi,
            CrgFormat::Ldfi,
        ]
        .into_iter()
        .find(|f| f.code().eq_ignore_ascii_case(code))
    }

    fn is_binary(self) -> bool {
        matches!(self, CrgFormat::Krbi | CrgFormat::Kdbi)
    }

    /// Bytes per binary value, or characters per text value.
    fn value_width(self) -> usize {
        match self {
            CrgFormat::Krbi => 4,
            CrgFormat::Kdbi => 8,
            CrgFormat::Lrfi => 10,
            CrgFormat::Ldfi => 20,
        }
    }
}

/// Where in a file an error stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CrgPlace {
    /// The file as a whole.
    File,
    /// A line of the header or of text data (1-based).
    Line(usize),
    /// A byte offset into the file (0-based), for binary data.
    Byte(usize),
}

impl std::fmt::Display for CrgPlace {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CrgPlace::File => Ok(()),
            CrgPlace::Line(n) => write!(f, "line {n}: "),
            CrgPlace::Byte(n) => write!(f, "byte {n}: "),
        }
    }
}

/// What kind of problem a [`CrgError`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CrgErrorKind {
    /// The file cannot be read.
    Read,
    /// A feature of OpenCRG this reader does not implement.
    Unsupported,
    /// The file is not a valid OpenCRG file (or contradicts itself).
    Invalid,
}

/// An OpenCRG file that cannot be used: the file, where in it, what was
/// found and what is expected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{path}: {place}{what}; expected {expected}")]
pub struct CrgError {
    pub path: String,
    pub place: CrgPlace,
    pub kind: CrgErrorKind,
    pub what: String,
    pub expected: String,
}

impl CrgError {
    fn new(
        path: &str,
        place: CrgPlace,
        kind: CrgErrorKind,
        what: impl Into<String>,
        expected: impl Into<String>,
    ) -> Self {
        CrgError {
            path: path.to_string(),
            place,
            kind,
            what: what.into(),
            expected: expected.into(),
        }
    }
}
