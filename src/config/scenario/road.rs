//! The `[road]` table, read through its grammar [`RoadTable`]: the kind,
//! the kind's keys, their types, and the keys the kind requires.

use std::path::Path;
use std::sync::Arc;

use crate::config::profile::ProfileTracks;
use crate::road::{
    InputSide, MeasuredRoad, MeasuredTrack, RoadSpec, RoadTable, RoadTracks, TrackCoherence,
    TrackPlace,
};
use crate::simulate::ModelKind;

use super::raw::{kind_keys_of, kinds_of, read_entries, GrammarError, Scalar};
use super::{ScenarioError, Source};

/// What a `[road]` key of a road `kind` holds, for messages.
fn road_expected(kind: &str, key: &str) -> &'static str {
    match (kind, key) {
        (_, "class") => "an ISO 8608 class letter \"A\"..\"H\"",
        (_, "gd_n0_m3") => "G_d(n0) > 0 in m^3, e.g. 256e-6",
        (_, "noise_power_m3") => "the noise power P in m^3, e.g. 256e-6",
        (_, "sample_time_s") => "the hold time Te > 0 in s, e.g. 0.01",
        ("step", "height_m") => "the step height in m",
        ("step", "start_m") => "where the step is, in m along the road",
        (_, "height_m") => "the bump height in m",
        (_, "length_m") => "the bump length > 0 in m",
        (_, "start_m") => "where the bump starts, in m along the road",
        (_, "amplitude_m") => "the amplitude in m",
        (_, "wavelength_m") => "the wavelength > 0 in m",
        ("opencrg", "file") => "an OpenCRG file (.crg), relative to the scenario's folder",
        (_, "file") => "a profile CSV (distance_m, elevation_m or elevation_mm), relative to the scenario's folder",
        (_, "lateral_offset_m") => "the wheel track's lateral position v in m (+ left of the reference line), default 0",
        (_, "start_u_m") => "the rear axle's start position u0 in m along the reference line, default the file's first u",
        (_, "track_coherence") => "a full car's tracks: \"isotropic\" (the default), \"identical\" or \"independent\"",
        (_, "side") => "a full car's input side: \"both\" (the default), \"left\", \"right\" or \"opposite\"",
        _ => "the road grid spacing > 0 in m, e.g. 0.01",
    }
}

/// The `[road]` keys whose value is a string; every other is a number.
const ROAD_TEXT_KEYS: [&str; 4] = ["class", "file", "track_coherence", "side"];

impl Source<'_> {
    /// The `[road]` table: its kind, the kind's keys as the grammar
    /// ([`RoadTable`]) takes them, and exactly one of `class` and
    /// `gd_n0_m3` for an ISO 8608 road.
    pub(super) fn road(&self, value: &toml::Value) -> Result<RoadTable, ScenarioError> {
        let table = self.as_table(value, "road")?;
        let kinds = kinds_of::<RoadSpec>("kind");
        let kinds_expected = kinds
            .iter()
            .map(|k| format!("{k:?}"))
            .collect::<Vec<_>>()
            .join(", ");
        let kind = match table.get("kind") {
            None => return Err(self.missing("road.kind", &kinds_expected)),
            Some(toml::Value::String(s)) => s.as_str(),
            Some(other) => {
                return Err(self.invalid(
                    "road.kind",
                    other.to_string(),
                    &format!("a string: {kinds_expected}"),
                ))
            }
        };
        if !kinds.contains(&kind) {
            return Err(self.invalid("road.kind", format!("{kind:?}"), &kinds_expected));
        }
        let keys: Vec<&str> = kind_keys_of::<RoadSpec>("kind", kind)
            .iter()
            .chain(&RoadTable::GRID_KEYS)
            .chain(RoadTable::track_keys(kind))
            .copied()
            .collect();
        let allowed: Vec<&str> = std::iter::once("kind")
            .chain(keys.iter().copied())
            .collect();
        self.allow(table, "road", &allowed)?;
        // Each key's type in order, then the first key the grammar misses:
        // whichever comes first is reported.
        let mut entries = vec![("kind", Scalar::Text(kind.to_string()))];
        let mut wrong_type = None;
        for (i, &key) in keys.iter().enumerate() {
            let Some(v) = table.get(key) else { continue };
            let text = ROAD_TEXT_KEYS.contains(&key);
            let scalar = match v {
                toml::Value::String(s) if text => Some(Scalar::Text(s.clone())),
                toml::Value::Float(x) if !text => Some(Scalar::Number(*x)),
                toml::Value::Integer(n) if !text => Some(Scalar::Number(*n as f64)),
                _ => None,
            };
            match scalar {
                Some(s) => entries.push((key, s)),
                None if wrong_type.is_none() => {
                    let what = if text { "a string" } else { "a number" };
                    wrong_type = Some((
                        i,
                        self.invalid(
                            &format!("road.{key}"),
                            v.to_string(),
                            &format!("{what}: {}", road_expected(kind, key)),
                        ),
                    ));
                }
                None => {}
            }
        }
        let mut road = match (read_entries::<RoadTable>(entries), wrong_type) {
            (Err(GrammarError::Missing(missing)), wrong)
                if wrong
                    .as_ref()
                    .is_none_or(|(i, _)| keys.iter().position(|k| *k == missing) < Some(*i)) =>
            {
                return Err(self.missing(&format!("road.{missing}"), road_expected(kind, missing)))
            }
            (_, Some((_, e))) => return Err(e),
            (Err(e), None) => return Err(self.invalid("road", value.to_string(), &e.to_string())),
            (Ok(road), None) => road,
        };
        if let RoadSpec::Iso8608 { class, gd_n0_m3 } = &road.spec {
            match (class, gd_n0_m3) {
                (Some(_), Some(g)) => {
                    return Err(self.invalid(
                        "road.gd_n0_m3",
                        g.to_string(),
                        "either class or gd_n0_m3, not both",
                    ))
                }
                (None, None) => {
                    return Err(self.missing(
                        "road.class",
                        "an ISO 8608 class \"A\"..\"H\" (or gd_n0_m3 in m^3, e.g. 256e-6)",
                    ))
                }
                _ => {}
            }
        }
        // The class letter as ISO 8608 writes it (`class = "c"` is class C,
        // and every output says "C").
        if let RoadSpec::Iso8608 { class: Some(c), .. } = &mut road.spec {
            *c = c.trim().to_ascii_uppercase();
        }
        Ok(road)
    }

    /// A road kind that reads a file (`opencrg`, `profile`) resolved into
    /// the data the run drives over ([`RoadSpec::Measured`]): the file
    /// read relative to the scenario's folder, the OpenCRG track taken at
    /// `lateral_offset_m`, u0 defaulting to the road's first u. Every other
    /// kind is returned as it is. Errors name the scenario, the key, the
    /// value and the road file's own error.
    /// A full car's road layout, `[road] track_coherence` and `side`; both
    /// are refused for a quarter or half car (one track).
    pub(super) fn road_tracks(
        &self,
        road: &RoadTable,
        model: ModelKind,
    ) -> Result<RoadTracks, ScenarioError> {
        let mut tracks = RoadTracks::default();
        for (key, value) in [
            ("track_coherence", &road.track_coherence),
            ("side", &road.side),
        ] {
            let Some(v) = value else { continue };
            if model != ModelKind::FullCar {
                return Err(self.invalid(
                    &format!("road.{key}"),
                    format!("{v:?}"),
                    &format!(
                        "no {key} for model = \"{}\", which reads one track: it lays a full car's two wheel paths (model = \"full-car\")",
                        model.as_str()
                    ),
                ));
            }
            let bad =
                |expected: &str| self.invalid(&format!("road.{key}"), format!("{v:?}"), expected);
            if key == "side" {
                tracks.side = InputSide::from_name(v).ok_or_else(|| bad(InputSide::EXPECTED))?;
            } else {
                tracks.coherence =
                    TrackCoherence::from_name(v).ok_or_else(|| bad(TrackCoherence::EXPECTED))?;
            }
        }
        Ok(tracks)
    }

    pub(super) fn resolve_road(
        &self,
        spec: RoadSpec,
        lateral_m: &[f64],
    ) -> Result<RoadSpec, ScenarioError> {
        let (kind, file, lateral_offset_m, start_u_m) = match &spec {
            RoadSpec::OpenCrg {
                file,
                lateral_offset_m,
                start_u_m,
            } => ("opencrg", file.clone(), *lateral_offset_m, *start_u_m),
            RoadSpec::Profile { file } => ("profile", file.clone(), None, None),
            _ => return Ok(spec),
        };
        for (key, value) in [
            ("road.lateral_offset_m", lateral_offset_m),
            ("road.start_u_m", start_u_m),
        ] {
            if let Some(x) = value.filter(|x| !x.is_finite()) {
                return Err(self.invalid(key, x.to_string(), road_expected(kind, &key[5..])));
            }
        }
        let path = self.path.parent().unwrap_or(Path::new("")).join(&file);
        let file_error = |error: String| ScenarioError::RoadFile {
            file: self.file.clone(),
            key: "road.file".into(),
            value: format!("{file:?}"),
            error,
        };
        let mut tracks = Vec::new();
        let profile = if kind == "opencrg" {
            let surface = self
                .files
                .crg(&path)
                .map_err(|e| file_error(e.to_string()))?;
            let v = lateral_offset_m.unwrap_or(0.0);
            // A full car's wheels run at v + y (y + left, the car's).
            let mut places: Vec<f64> = Vec::new();
            for &y in lateral_m.iter().filter(|y| **y != 0.0) {
                if !places.iter().any(|p| (p - y).abs() < 1e-9) {
                    places.push(y);
                }
            }
            for y in places {
                let track = surface.track(v + y).map_err(|e| {
                    file_error(format!(
                        "{}: a full car's wheel path at v = lateral_offset_m + {y} m: {}",
                        path.display(),
                        e.within("road")
                    ))
                })?;
                tracks.push(MeasuredTrack {
                    place: TrackPlace::Lateral(y),
                    profile: Arc::new(track),
                });
            }
            surface
                .track(v)
                .map_err(|e| file_error(format!("{}: {}", path.display(), e.within("road"))))?
        } else {
            match self
                .files
                .profile_tracks(&path)
                .map_err(|e| file_error(e.to_string()))?
            {
                ProfileTracks::One(p) => p,
                // A full car's left wheels read the left track, its right
                // wheels the right one (CONVENTIONS §9).
                ProfileTracks::LeftRight { left, right } => {
                    if lateral_m.iter().all(|y| *y == 0.0) {
                        return Err(file_error(format!(
                            "{}: a two-track profile (elevation_left_m, elevation_right_m) drives a full car's two wheel paths; this model reads one track (give elevation_m, or model = \"full-car\")",
                            path.display()
                        )));
                    }
                    tracks.push(MeasuredTrack {
                        place: TrackPlace::Left,
                        profile: Arc::new(left.clone()),
                    });
                    tracks.push(MeasuredTrack {
                        place: TrackPlace::Right,
                        profile: Arc::new(right),
                    });
                    left
                }
            }
        };
        Ok(RoadSpec::Measured(MeasuredRoad {
            kind,
            file,
            lateral_offset_m: (kind == "opencrg").then(|| lateral_offset_m.unwrap_or(0.0)),
            start_u_m: start_u_m.unwrap_or(profile.start_m()),
            profile: Arc::new(profile),
            tracks,
        }))
    }
}
