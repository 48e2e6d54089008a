//! Measured road profiles as CSV (CONVENTIONS §8): a header naming the
//! columns `distance_m` and `elevation_m` (or `elevation_mm`), one point
//! per line, distances strictly increasing, read into a
//! [`crate::road::profile::Profile`] (linear between points).

use crate::road::profile::Profile;
use std::path::Path;

/// A profile CSV that cannot be used: the file, the line and column where
/// it happened (when there is one), the value found and what is expected.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub struct ProfileFileError {
    pub path: String,
    /// 1-based line of the file.
    pub line: Option<u64>,
    /// The column's header name.
    pub column: Option<String>,
    pub value: String,
    pub expected: String,
}

impl std::fmt::Display for ProfileFileError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: ", self.path)?;
        if let Some(line) = self.line {
            write!(f, "line {line}, ")?;
        }
        if let Some(column) = &self.column {
            write!(f, "column `{column}`, ")?;
        }
        write!(f, "{}: expected {}", self.value, self.expected)
    }
}

/// Reads the profile CSV at `path` (see [`parse_profile_csv`]).
pub fn read_profile_csv(path: &Path) -> Result<Profile, ProfileFileError> {
    let name = path.display().to_string();
    let bytes = crate::io::read_input(path).map_err(|e| ProfileFileError {
        path: name.clone(),
        line: None,
        column: None,
        value: match e {
            crate::io::IoError::Io { error, .. } => format!("cannot read the file ({error})"),
            crate::io::IoError::NotAFile { what, .. } => what.to_string(),
            other => other.to_string(),
        },
        expected: "a regular file: a profile CSV".into(),
    })?;
    parse_profile_csv(&bytes, &name)
}

/// The profile in CSV `bytes` (`path` names the file in errors): exactly the
/// columns `distance_m` and one of `elevation_m` / `elevation_mm`, in any
/// order, at least two points, every value a finite number, distances
/// strictly increasing.
pub fn parse_profile_csv(bytes: &[u8], path: &str) -> Result<Profile, ProfileFileError> {
    let error =
        |line: Option<u64>, column: Option<&str>, value: String, expected: &str| ProfileFileError {
            path: path.to_string(),
            line,
            column: column.map(str::to_string),
            value,
            expected: expected.to_string(),
        };
    let csv_error = |e: csv::Error| {
        let line = e.position().map(|p| p.line());
        error(
            line,
            None,
            format!("unreadable CSV ({e})"),
            "comma-separated numbers under a header line",
        )
    };
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(bytes);
    let headers = reader.headers().map_err(csv_error)?.clone();
    let header_line = Some(1);
    let (mut distance, mut elevation) = (None, None);
    for (index, name) in headers.iter().enumerate() {
        let slot = match name {
            "distance_m" => &mut distance,
            "elevation_m" => &mut elevation,
            "elevation_mm" => &mut elevation,
            other => {
                return Err(error(
                    header_line,
                    Some(other),
                    format!("unknown column `{other}`"),
                    "the columns distance_m and elevation_m (or elevation_mm)",
                ))
            }
        };
        if slot.is_some() {
            return Err(error(
                header_line,
                Some(name),
                format!(
                    "a second {} column",
                    if name == "distance_m" {
                        "distance"
                    } else {
                        "elevation"
                    }
                ),
                "one distance_m column and one elevation_m or elevation_mm column",
            ));
        }
        *slot = Some((index, name.to_string()));
    }
    let (Some((distance_index, _)), Some((elevation_index, elevation_name))) =
        (distance, elevation)
    else {
        let names: Vec<&str> = headers.iter().collect();
        return Err(error(
            header_line,
            None,
            format!("header `{}`", names.join(",")),
            "the columns distance_m and elevation_m (or elevation_mm)",
        ));
    };
    let to_m = if elevation_name == "elevation_mm" {
        1e-3
    } else {
        1.0
    };
    let (mut distances, mut elevations) = (Vec::new(), Vec::new());
    let mut previous: Option<(f64, u64)> = None;
    for record in reader.records() {
        let record = record.map_err(csv_error)?;
        let line = record.position().map_or(0, |p| p.line());
        let number = |index: usize, name: &str| -> Result<f64, ProfileFileError> {
            let text = record.get(index).unwrap_or("");
            match text.parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(x),
                _ => Err(error(
                    Some(line),
                    Some(name),
                    format!("`{text}`"),
                    "a finite number",
                )),
            }
        };
        let x = number(distance_index, "distance_m")?;
        let z = number(elevation_index, &elevation_name)?;
        if let Some((x_previous, line_previous)) = previous {
            if x <= x_previous {
                return Err(error(
                    Some(line),
                    Some("distance_m"),
                    x.to_string(),
                    &format!("a distance greater than {x_previous} m (line {line_previous}): distances must increase"),
                ));
            }
        }
        previous = Some((x, line));
        distances.push(x);
        elevations.push(z * to_m);
    }
    if distances.len() < 2 {
        return Err(error(
            None,
            None,
            format!("{} data line(s)", distances.len()),
            "at least 2 points under the header",
        ));
    }
    Profile::new(distances, elevations)
        .map_err(|e| error(None, None, e.to_string(), "a valid profile"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Profile, ProfileFileError> {
        parse_profile_csv(text.as_bytes(), "p.csv")
    }

    #[test]
    fn reads_metres_or_millimetres_in_any_column_order() {
        let p = parse("distance_m,elevation_m\n0,0.001\n0.5,-0.002\n1.5,0\n").unwrap();
        assert_eq!(p.distance_m(), &[0.0, 0.5, 1.5]);
        assert_eq!(p.elevation_m(), &[0.001, -0.002, 0.0]);
        let p = parse(" elevation_mm , distance_m \n 1 , 10\n-2,11\n").unwrap();
        assert_eq!(p.distance_m(), &[10.0, 11.0]);
        assert!((p.elevation_m()[1] + 0.002).abs() < 1e-15);
    }

    #[test]
    fn errors_name_file_line_column_value_and_expectation() {
        let e = parse("distance_m,elevation_m\n0,0\n1,x\n").unwrap_err();
        assert_eq!(
            e.to_string(),
            "p.csv: line 3, column `elevation_m`, `x`: expected a finite number"
        );
        let e = parse("distance_m,elevation_m\n0,0\n1,0\n1,0\n").unwrap_err();
        assert_eq!(e.line, Some(4));
        assert!(e.expected.contains("greater than 1 m (line 3)"), "{e}");
        let e = parse("distance_m,height\n0,0\n").unwrap_err();
        assert_eq!(e.column.as_deref(), Some("height"));
        let e = parse("distance_m,elevation_m,elevation_mm\n0,0,0\n").unwrap_err();
        assert!(e.value.contains("second elevation"), "{e}");
        assert!(parse("distance_m\n0\n1\n").is_err());
        assert!(parse("distance_m,elevation_m\n0,0\n").is_err());
        assert!(parse("distance_m,elevation_m\n0,0\n1,0,7\n")
            .unwrap_err()
            .line
            .is_some());
        assert!(parse("distance_m,elevation_m\n0,0\n1,inf\n").is_err());
        assert!(parse("").is_err());
        assert!(parse_profile_csv(b"distance_m,elevation_m\n0,0\n1,\xff\n", "p").is_err());
    }
}
