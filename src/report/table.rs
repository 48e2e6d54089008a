//! CSV tables as data: a header and rows of formatted fields, written
//! atomically. Numbers are formatted here, once for every command.

use std::path::Path;

use crate::io::{write_atomic_with, IoError};

/// A CSV table: a header row and one row of fields per record.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Table {
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

impl Table {
    pub fn new<S: AsRef<str>>(header: &[S]) -> Table {
        Table {
            header: header.iter().map(|h| h.as_ref().to_string()).collect(),
            rows: Vec::new(),
        }
    }

    /// The fields of the column named `name`, top to bottom (tests, readers).
    pub fn column(&self, name: &str) -> Option<Vec<&str>> {
        let i = self.header.iter().position(|h| h == name)?;
        Some(self.rows.iter().map(|r| r[i].as_str()).collect())
    }

    /// Writes the table to `path` atomically (fields quoted where CSV needs it).
    pub fn write(&self, path: &Path) -> Result<(), IoError> {
        write_atomic_with(path, |w| {
            let mut out = csv::Writer::from_writer(w);
            out.write_record(&self.header)
                .map_err(std::io::Error::other)?;
            for row in &self.rows {
                out.write_record(row).map_err(std::io::Error::other)?;
            }
            out.flush()
        })
    }
}

/// Magnitudes below this are written as 0 by [`csv_number`]: its columns
/// are in mm, degrees, ratios or normalized objectives, so 1e-10 of their
/// unit (0.1 pm, 1e-10 deg) is far below any tolerance a design is built
/// to, and far above the round-off the solver leaves on a zero
/// (~1e-14, which printed as `0.0000000000000222`).
pub const CSV_ZERO_BELOW: f64 = 1e-10;

/// Formats one CSV field: numbers with enough digits to round-trip,
/// magnitudes below [`CSV_ZERO_BELOW`] (round-off noise) and negative zero
/// as `0`, `None` as an empty field (the kinematics, sensitivity and
/// optimization tables).
pub fn csv_number(value: Option<f64>) -> String {
    match value {
        Some(v) if v.abs() < CSV_ZERO_BELOW => "0".to_string(),
        Some(v) => format!("{v}"),
        None => String::new(),
    }
}

/// A number for the ride CSVs: shortest round-trip form, plain for
/// magnitudes in [1e-3, 1e7) and zero, scientific (`1.5e-5`) otherwise;
/// empty if not finite.
pub fn csv_field(v: f64) -> String {
    let mut s = String::new();
    push_field(&mut s, v);
    s
}

/// Appends [`csv_field`] of `v` to `s` (no allocation: the time-history rows).
#[inline]
pub fn push_field(s: &mut String, v: f64) {
    use std::fmt::Write as _;
    let a = v.abs();
    if !v.is_finite() {
    } else if v == 0.0 {
        s.push('0');
    } else if (1e-3..1e7).contains(&a) {
        let _ = write!(s, "{v}");
    } else {
        let _ = write!(s, "{v:e}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_fields_round_trip_and_stay_short() {
        for v in [0.0255, -7.77e-16, 1.5e-5, 123456.789, 3.0e9, -0.001, 0.5] {
            let s = csv_field(v);
            assert_eq!(s.parse::<f64>().unwrap(), v, "{s}");
            assert!(s.len() <= 24, "{s}");
        }
        assert_eq!(csv_field(0.0), "0");
        assert_eq!(csv_field(f64::NAN), "");
        assert_eq!(csv_field(-7.77e-16), "-7.77e-16");
    }

    /// Solver round-off on a zero (static toe 2.22e-14 deg) once printed as
    /// `0.0000000000000222`, and -0.0 as `-0`; both are written as 0,
    /// while small real values keep every digit.
    #[test]
    fn round_off_noise_and_negative_zero_print_as_zero() {
        assert_eq!(csv_number(Some(2.22e-14)), "0");
        assert_eq!(csv_number(Some(-1.19e-15)), "0");
        assert_eq!(csv_number(Some(-0.0)), "0");
        assert_eq!(csv_number(Some(0.0056)), "0.0056");
        assert_eq!(csv_number(Some(-2.5e-6)), "-0.0000025");
        assert_eq!(csv_number(Some(1.5)), "1.5");
    }

    #[test]
    fn writes_atomically_and_quotes_where_needed() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sub/out.csv");
        let mut t = Table::new(&["a", "b"]);
        t.rows
            .push(vec![csv_number(Some(1.0)), csv_number(Some(2.5))]);
        t.rows.push(vec!["x, y".into(), csv_number(None)]);
        t.write(&path).unwrap();
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            "a,b\n1,2.5\n\"x, y\",\n"
        );
        assert_eq!(t.column("b"), Some(vec!["2.5", ""]));
        let entries = std::fs::read_dir(path.parent().unwrap()).unwrap().count();
        assert_eq!(entries, 1, "only the output file remains");
    }
}
