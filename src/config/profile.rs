//! Measured road profiles as CSV (CONVENTIONS §8): a header naming the
//! columns `distance_m` and `elevation_m` (or `elevation_mm`), one point
//! per line, distances strictly increasing, read into a
//! [`crate::road::profile::Profile`] (linear between points); for a full
//! car (CONVENTIONS §9) also two tracks, `elevation_left_m` and
//! `elevation_right_m` (or `_mm`).

use crate::road::profile::{Profile, SLOPE_BASE_M};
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

/// A profile CSV's tracks: one (`elevation_m`), or a left and a right one
/// (`elevation_left_m`, `elevation_right_m`: a full car's two wheel paths,
/// CONVENTIONS §9).
#[derive(Debug, Clone, PartialEq)]
pub enum ProfileTracks {
    One(Profile),
    LeftRight { left: Profile, right: Profile },
}

/// Reads the profile CSV at `path` (see [`parse_profile_csv`]).
pub fn read_profile_csv(path: &Path) -> Result<Profile, ProfileFileError> {
    let (bytes, name) = read_bytes(path)?;
    parse_profile_csv(&bytes, &name)
}

/// Reads the one- or two-track profile CSV at `path` (see
/// [`parse_profile_tracks_csv`]).
pub fn read_profile_tracks_csv(path: &Path) -> Result<ProfileTracks, ProfileFileError> {
    let (bytes, name) = read_bytes(path)?;
    parse_profile_tracks_csv(&bytes, &name)
}

fn read_bytes(path: &Path) -> Result<(Vec<u8>, String), ProfileFileError> {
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
    Ok((bytes, name))
}

/// The profile in CSV `bytes` (`path` names the file in errors): exactly the
/// columns `distance_m` and one of `elevation_m` / `elevation_mm`, in any
/// order, at least two points, every value a finite number, distances
/// strictly increasing, and a possible road ([`Profile::check_plausible`]:
/// its rms slope over 0.25 m at most 1).
pub fn parse_profile_csv(bytes: &[u8], path: &str) -> Result<Profile, ProfileFileError> {
    match parse_columns(bytes, path, false)? {
        ProfileTracks::One(p) => Ok(p),
        ProfileTracks::LeftRight { .. } => unreachable!("two tracks only when asked for"),
    }
}

/// [`parse_profile_csv`], or a two-track profile: `distance_m`,
/// `elevation_left_m` and `elevation_right_m` (each or both `_mm`).
pub fn parse_profile_tracks_csv(
    bytes: &[u8],
    path: &str,
) -> Result<ProfileTracks, ProfileFileError> {
    parse_columns(bytes, path, true)
}

/// The header's elevation columns: (slot, unit factor to m): slot 0 the
/// one track, 1 the left, 2 the right.
fn elevation_slot(name: &str) -> Option<(usize, f64)> {
    match name {
        "elevation_m" => Some((0, 1.0)),
        "elevation_mm" => Some((0, 1e-3)),
        "elevation_left_m" => Some((1, 1.0)),
        "elevation_left_mm" => Some((1, 1e-3)),
        "elevation_right_m" => Some((2, 1.0)),
        "elevation_right_mm" => Some((2, 1e-3)),
        _ => None,
    }
}

fn parse_columns(
    bytes: &[u8],
    path: &str,
    two_tracks: bool,
) -> Result<ProfileTracks, ProfileFileError> {
    let columns = if two_tracks {
        "the columns distance_m and elevation_m (or elevation_mm), or distance_m, elevation_left_m and elevation_right_m (or _mm)"
    } else {
        "the columns distance_m and elevation_m (or elevation_mm)"
    };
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
    let mut distance = None;
    // (column index, name, factor to m) of the one, left and right track.
    let mut elevation: [Option<(usize, String, f64)>; 3] = [None, None, None];
    for (index, name) in headers.iter().enumerate() {
        let (is_distance, slot) = match (name, elevation_slot(name)) {
            ("distance_m", _) => (true, None),
            (_, Some((slot, _))) if slot == 0 || two_tracks => (false, Some(slot)),
            (other, _) => {
                return Err(error(
                    header_line,
                    Some(other),
                    format!("unknown column `{other}`"),
                    columns,
                ))
            }
        };
        let taken = if is_distance {
            distance.is_some()
        } else {
            slot.is_some_and(|s| elevation[s].is_some())
        };
        if taken {
            return Err(error(
                header_line,
                Some(name),
                format!(
                    "a second {} column",
                    if is_distance { "distance" } else { "elevation" }
                ),
                "one distance_m column and one elevation column per track",
            ));
        }
        match slot {
            None => distance = Some(index),
            Some(s) => {
                let factor = elevation_slot(name).map_or(1.0, |e| e.1);
                elevation[s] = Some((index, name.to_string(), factor));
            }
        }
    }
    let tracks: Vec<(usize, String, f64)> = match (distance, &elevation) {
        (Some(_), [Some(one), None, None]) => vec![one.clone()],
        (Some(_), [None, Some(l), Some(r)]) => vec![l.clone(), r.clone()],
        _ => {
            let names: Vec<&str> = headers.iter().collect();
            return Err(error(
                header_line,
                None,
                format!("header `{}`", names.join(",")),
                columns,
            ));
        }
    };
    let distance_index = distance.unwrap_or_default();
    let mut distances = Vec::new();
    let mut elevations: Vec<Vec<f64>> = vec![Vec::new(); tracks.len()];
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
        for ((index, name, to_m), z) in tracks.iter().zip(elevations.iter_mut()) {
            z.push(number(*index, name)? * to_m);
        }
        previous = Some((x, line));
        distances.push(x);
    }
    if distances.len() < 2 {
        return Err(error(
            None,
            None,
            format!("{} data line(s)", distances.len()),
            "at least 2 points under the header",
        ));
    }
    let names: Vec<String> = tracks.iter().map(|(_, name, _)| name.clone()).collect();
    let mut profiles = elevations.into_iter().zip(&names).map(|(z, name)| {
        let profile = Profile::new(distances.clone(), z)
            .map_err(|e| error(None, None, e.to_string(), "a valid profile"))?;
        // A road's plausibility, checked where it is read (an `elevation_m`
        // column holding mm is refused here, naming the column).
        if let Err(why) = profile.check_plausible() {
            let rms = profile.rms_slope(SLOPE_BASE_M).unwrap_or(f64::NAN);
            return Err(error(
                None,
                Some(name),
                format!(
                    "rms slope {} over {SLOPE_BASE_M} m",
                    crate::field::significant(rms)
                ),
                &why,
            ));
        }
        Ok(profile)
    });
    let first = profiles.next().expect("one track at least")?;
    Ok(match profiles.next() {
        Some(right) => ProfileTracks::LeftRight {
            left: first,
            right: right?,
        },
        None => ProfileTracks::One(first),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Profile, ProfileFileError> {
        parse_profile_csv(text.as_bytes(), "p.csv")
    }

    #[test]
    fn two_track_profiles_read_left_and_right() {
        let t = parse_profile_tracks_csv(
            b"distance_m,elevation_right_mm,elevation_left_m\n0,1,0.002\n1,-3,0\n",
            "p.csv",
        )
        .unwrap();
        let ProfileTracks::LeftRight { left, right } = t else {
            panic!("{t:?}")
        };
        assert_eq!(left.elevation_m(), &[0.002, 0.0]);
        assert!((right.elevation_m()[1] + 0.003).abs() < 1e-15);
        let one = parse_profile_tracks_csv(b"distance_m,elevation_m\n0,0\n1,0\n", "p.csv");
        assert!(matches!(one, Ok(ProfileTracks::One(_))));
        // A left track without its right one, or beside a one-track column.
        for bad in [
            "distance_m,elevation_left_m\n0,0\n1,0\n",
            "distance_m,elevation_m,elevation_left_m,elevation_right_m\n0,0,0,0\n1,0,0,0\n",
        ] {
            let e = parse_profile_tracks_csv(bad.as_bytes(), "p.csv").unwrap_err();
            assert!(e.expected.contains("elevation_left_m"), "{e}");
        }
        // The one-track reader names only its own columns.
        let e = parse_profile_csv(b"distance_m,elevation_left_m\n0,0\n", "p.csv").unwrap_err();
        assert!(e.value.contains("unknown column"), "{e}");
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

    #[test]
    fn millimetres_under_an_elevation_m_header_are_refused() {
        // A 10 mm x 5 m sine every 1 cm, its values written in mm under
        // `elevation_m`: an amplitude of 10 m. Its rms slope over b = 0.25
        // m is sqrt(2) A sin(pi b / L) / b = 8.849 (0.008849 in metres),
        // over the 4 whole periods its slopes are taken on.
        let csv = |column: &str| {
            let mut s = format!("distance_m,{column}\n");
            for k in 0..=2025 {
                let x = k as f64 * 0.01;
                let z_mm = 10.0 * (2.0 * std::f64::consts::PI * x / 5.0).sin();
                s += &format!("{x},{z_mm}\n");
            }
            s
        };
        let e = parse(&csv("elevation_m")).unwrap_err();
        assert_eq!(e.column.as_deref(), Some("elevation_m"), "{e}");
        assert!(
            e.value.starts_with("rms slope 8.8") && e.value.ends_with("over 0.25 m"),
            "{e}"
        );
        assert!(e.expected.contains("elevation_mm"), "{e}");
        let p = parse(&csv("elevation_mm")).unwrap();
        let rms = p.rms_slope(0.25).unwrap();
        assert!((rms - 0.008849).abs() < 1e-5, "{rms}");
    }
}
