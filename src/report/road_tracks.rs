//! The wheel tracks whose roughness `ridesim road` (and the Python API's
//! `road_roughness`) reports: a profile resampled, an OpenCRG surface's
//! wheel paths, a scenario's road as its run drives it. Files are read by
//! `config`; these take the data read.

use crate::field::error_chain_text;
use crate::report::road::RoadTrack;
use crate::road::profile::Profile;
use crate::road::surface::RoadSurface;
use crate::road::DEFAULT_SPACING_M;
use crate::simulate::{speed_m_s, RideSetup};

/// Lateral positions of the wheel paths analysed on an OpenCRG road when
/// no lateral offset is given: half a passenger car's track (1.5 m)
/// either side of the reference line, and the line itself.
pub const WHEEL_PATHS_M: [(&str, f64); 3] = [("left", 0.75), ("centre", 0.0), ("right", -0.75)];

/// Most samples a track is resampled into; longer tracks are resampled
/// coarser than [`DEFAULT_SPACING_M`].
pub const MAX_SAMPLES: f64 = 1e7;

/// A road's tracks could not be analysed: the whole message, one line
/// (the file, what was being done and the cause).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct TracksError(pub String);

/// `context: cause: cause's cause ...`, the one line of an error chain.
fn with_chain(context: &str, e: &(dyn std::error::Error + 'static)) -> TracksError {
    TracksError(format!("{context}: {}", error_chain_text(e)))
}

/// What a road file is, by its extension: `ridesim road` and the Python
/// API read it accordingly.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RoadFileKind {
    /// An OpenCRG file (`.crg`).
    Crg,
    /// A profile CSV (`.csv`).
    Profile,
    /// A scenario (`.toml`): its road as its run drives it.
    Scenario,
}

/// The kind of the road file `file` (shown as `shown`); a lateral offset
/// is only for an OpenCRG file.
pub fn road_file_kind(
    file: &std::path::Path,
    shown: &str,
    lateral_offset_m: Option<f64>,
) -> Result<RoadFileKind, TracksError> {
    let ext = file
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if lateral_offset_m.is_some() && ext.as_deref() != Some("crg") {
        return Err(TracksError(format!(
            "{shown}: --lateral-offset applies to an OpenCRG (.crg) file only"
        )));
    }
    match ext.as_deref() {
        Some("crg") => Ok(RoadFileKind::Crg),
        Some("csv") => Ok(RoadFileKind::Profile),
        Some("toml") => Ok(RoadFileKind::Scenario),
        _ => Err(TracksError(format!(
            "{shown}: not a road file: expected an OpenCRG file (.crg), a profile CSV (.csv) or a scenario (.toml)"
        ))),
    }
}

/// A profile resampled at [`DEFAULT_SPACING_M`] (coarser past
/// [`MAX_SAMPLES`]), linear between its points as CONVENTIONS §8 reads
/// it; errors carry `context`.
pub fn profile_track(
    name: &str,
    profile: &Profile,
    context: &str,
) -> Result<RoadTrack, TracksError> {
    let dx = DEFAULT_SPACING_M.max(profile.length_m() / MAX_SAMPLES);
    let z = profile.resample(dx).map_err(|e| with_chain(context, &e))?;
    RoadTrack::new(name, profile.start_m(), dx, z).map_err(|e| with_chain(context, &e))
}

/// The one track of a profile (a profile CSV `shown`, or arrays).
pub fn profile_tracks(shown: &str, profile: &Profile) -> Result<Vec<RoadTrack>, TracksError> {
    let context = format!("{shown}: the roughness of the profile");
    Ok(vec![profile_track("profile", profile, &context)?])
}

/// The tracks of an OpenCRG surface (the file `shown`): the one at
/// `offset_m`, or the wheel paths the road is wide enough for; and the
/// note printed above the table.
pub fn surface_tracks(
    surface: &RoadSurface,
    shown: &str,
    offset_m: Option<f64>,
) -> Result<(Vec<RoadTrack>, String), TracksError> {
    let v = surface.v_m();
    let (v_min, v_max) = (v[0], v[v.len() - 1]);
    let wanted: Vec<(String, f64)> = match offset_m {
        Some(m) => vec![(format!("v={m}m"), m)],
        None => WHEEL_PATHS_M
            .iter()
            .filter(|(_, m)| *m >= v_min && *m <= v_max)
            .map(|(name, m)| (format!("{name} v={m:+}m"), *m))
            .collect(),
    };
    if wanted.is_empty() {
        return Err(TracksError(format!("{shown}: none of the wheel paths v = +0.75, 0, -0.75 m lies within the road's v = {v_min} to {v_max} m: give --lateral-offset")));
    }
    let mut tracks = Vec::new();
    for (name, m) in wanted {
        let profile = surface
            .track(m)
            .map_err(|e| TracksError(format!("{shown}: --lateral-offset {m}: {e}")))?;
        tracks.push(profile_track(
            &name,
            &profile,
            &format!("{shown}: the roughness of the track at v = {m} m"),
        )?);
    }
    let note = format!(
        "OpenCRG road, u = {} to {} m, v = {v_min} to {v_max} m; tracks resampled every {} m",
        surface.u_start_m(),
        surface.u_end_m(),
        tracks[0].spacing_m
    );
    Ok((tracks, note))
}

/// A scenario's road (the file `shown`) as the run's front wheel drives
/// it at its first speed, over v T (the very samples the run reads); and
/// the note printed above the table.
pub fn scenario_tracks(
    setup: &RideSetup,
    shown: &str,
) -> Result<(Vec<RoadTrack>, String), TracksError> {
    let v_kmh = setup.speeds_kmh[0];
    let v = speed_m_s(v_kmh);
    let dx = setup.road_spacing_m;
    let distance_m = (v * setup.duration_s).min(MAX_SAMPLES * dx);
    let wheelbase_m = setup.vehicle.wheelbase_m().unwrap_or(0.0);
    let z = setup
        .road
        .front_track(v, dx, setup.seed, wheelbase_m, distance_m)
        .map_err(|e| with_chain(&format!("{shown}: generating the road"), &e))?;
    let track = RoadTrack::new("front", 0.0, dx, z).map_err(|e| {
        with_chain(
            &format!("{shown}: the roughness of the road over the run"),
            &e,
        )
    })?;
    let note = format!(
        "{}: the front wheel's road at {v_kmh} km/h over {} s ({:.2} m), sampled every {dx} m",
        setup.road_description(),
        setup.duration_s,
        distance_m
    );
    Ok((vec![track], note))
}
