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

/// The number a [`csv_number`] field reads back as: `parse(csv_number(value))`,
/// bit for bit but for a NaN's sign and payload (any NaN reads back as a
/// NaN), with an empty field (`None`) as NaN. Rust's `{v}` is the shortest
/// text that round-trips, so this is `v` itself but for |v| <
/// [`CSV_ZERO_BELOW`] and -0.0, written as `0` (the Python package's tables).
pub fn csv_number_value(value: Option<f64>) -> f64 {
    match value {
        Some(v) if v.abs() < CSV_ZERO_BELOW => 0.0,
        Some(v) => v,
        None => f64::NAN,
    }
}

/// A table of numbers before formatting: a header and one column of
/// values per name (`None` an undefined value, an empty CSV field). The
/// CLI writes it as [`NumberTable::to_table`]; the Python package takes
/// its columns as they are ([`csv_number_value`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct NumberTable {
    pub header: Vec<&'static str>,
    pub columns: Vec<Vec<Option<f64>>>,
}

impl NumberTable {
    /// Columns `header`, filled from `rows` (one slice of values per row,
    /// in header order).
    pub fn from_rows<R: AsRef<[Option<f64>]>>(
        header: &[&'static str],
        rows: impl IntoIterator<Item = R>,
    ) -> NumberTable {
        let mut t = NumberTable {
            header: header.to_vec(),
            columns: vec![Vec::new(); header.len()],
        };
        for row in rows {
            t.push_row(row.as_ref());
        }
        t
    }

    /// Appends one row (values in header order).
    pub fn push_row(&mut self, values: &[Option<f64>]) {
        debug_assert_eq!(values.len(), self.columns.len());
        for (column, v) in self.columns.iter_mut().zip(values) {
            column.push(*v);
        }
    }

    /// Appends a column (as long as the others).
    pub fn push_column(&mut self, name: &'static str, values: Vec<Option<f64>>) {
        debug_assert!(self.columns.first().is_none_or(|c| c.len() == values.len()));
        self.header.push(name);
        self.columns.push(values);
    }

    /// The number of rows.
    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    /// Whether the table has no rows.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The values of the column named `name`, top to bottom.
    pub fn column(&self, name: &str) -> Option<&[Option<f64>]> {
        let i = self.header.iter().position(|h| *h == name)?;
        Some(&self.columns[i])
    }

    /// The table as its CSV fields ([`csv_number`] of every value; a row
    /// past a shorter column's end has an empty field there).
    pub fn to_table(&self) -> Table {
        let rows = self.columns.iter().map(Vec::len).max().unwrap_or(0);
        let mut t = Table::new(&self.header);
        t.rows = (0..rows)
            .map(|r| {
                self.columns
                    .iter()
                    .map(|c| csv_number(c.get(r).copied().flatten()))
                    .collect()
            })
            .collect();
        t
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

    /// The value the Python package takes is what the CSV field reads
    /// back as, to the bit: the zero rule, -0.0, None as NaN, and values
    /// that need all 17 digits.
    #[test]
    fn csv_number_value_is_the_field_read_back() {
        let values = [
            Some(2.22e-14),
            Some(-1.19e-15),
            Some(-0.0),
            Some(1e-10),
            Some(-9.99e-11),
            Some(0.1 + 0.2),
            Some(-2.5e-6),
            Some(1.0 / 3.0),
            Some(-123456.78901234567),
            Some(f64::MAX),
            Some(f64::INFINITY),
            Some(f64::NEG_INFINITY),
        ];
        for v in values {
            let read: f64 = csv_number(v).parse().unwrap();
            assert_eq!(csv_number_value(v).to_bits(), read.to_bits(), "{v:?}");
        }
        assert_eq!(csv_number_value(Some(-0.0)).to_bits(), 0.0f64.to_bits());
        assert!(csv_number_value(None).is_nan());
        assert_eq!(csv_number(None), "");
        assert!(csv_number_value(Some(f64::NAN)).is_nan());
        assert_eq!(
            csv_number(Some(f64::NAN)).parse::<f64>().map(f64::is_nan),
            Ok(true)
        );
    }

    #[test]
    fn a_number_table_writes_its_columns_as_rows() {
        let mut t = NumberTable::from_rows(
            &["a", "b"],
            [[Some(1.0), None], [Some(2.5e-14), Some(-0.5)]],
        );
        t.push_column("c", vec![Some(3.0), Some(4.0)]);
        assert_eq!(t.len(), 2);
        assert_eq!(t.column("b"), Some(&[None, Some(-0.5)][..]));
        let fields = t.to_table();
        assert_eq!(fields.header, ["a", "b", "c"]);
        assert_eq!(fields.rows, [["1", "", "3"], ["0", "-0.5", "4"]]);
        // A shorter column (a table built by hand) leaves its fields empty.
        t.columns[2].pop();
        assert_eq!(t.to_table().rows[1], ["0", "-0.5", ""]);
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
