//! `ridesim road FILE [--lateral-offset M] [--out DIR]`: the roughness of
//! a road (docs/roads.md): IRI (ASTM E1926) and the ISO 8608 class fit of
//! each wheel track of an OpenCRG file, of a profile CSV, or of a
//! scenario's road as its run drives it; roughness.csv, psd.png,
//! profile.png and a printed table.

use std::path::{Path, PathBuf};

use anyhow::{bail, Context};
use clap::Args;

use ridesim::config::crg::read_crg;
use ridesim::config::profile::read_profile_csv;
use ridesim::config::scenario::load_scenario;
use ridesim::report::output::write_outputs;
use ridesim::report::road::{outputs, summary, warnings, RoadTrack};
use ridesim::road::profile::Profile;
use ridesim::road::DEFAULT_SPACING_M;
use ridesim::simulate::speed_m_s;

/// Arguments of `ridesim road`.
#[derive(Debug, Clone, Args)]
pub struct RoadArgs {
    /// The road: an OpenCRG file (.crg), a profile CSV (.csv: distance_m and
    /// elevation_m or elevation_mm) or a scenario (.toml: its road as the
    /// run's front wheel drives it, over the run's distance at its first
    /// speed).
    pub file: PathBuf,
    /// OpenCRG only: the one wheel track to analyse, at v = M metres (+ left
    /// of the reference line). Without it: the wheel paths v = +0.75 m
    /// (left) and -0.75 m (right) and the reference line v = 0, those the
    /// road's width holds.
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub lateral_offset: Option<f64>,
    /// Output folder [default: results/road/<file stem>].
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Lateral positions of the wheel paths analysed on an OpenCRG road when
/// no `--lateral-offset` is given: half a passenger car's track (1.5 m)
/// either side of the reference line, and the line itself.
pub const WHEEL_PATHS_M: [(&str, f64); 3] = [("left", 0.75), ("centre", 0.0), ("right", -0.75)];

/// Most samples a track is resampled into; longer tracks are resampled
/// coarser than [`DEFAULT_SPACING_M`].
const MAX_SAMPLES: f64 = 1e7;

pub fn run(args: RoadArgs) -> anyhow::Result<()> {
    let file = &args.file;
    let shown = file.display().to_string();
    let ext = file
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if args.lateral_offset.is_some() && ext.as_deref() != Some("crg") {
        bail!("{shown}: --lateral-offset applies to an OpenCRG (.crg) file only");
    }
    let (tracks, note) = match ext.as_deref() {
        Some("crg") => crg_tracks(file, args.lateral_offset)?,
        Some("csv") => {
            let profile = read_profile_csv(file)?;
            let track = profile_track("profile", &profile)
                .with_context(|| format!("{shown}: the roughness of the profile"))?;
            (vec![track], String::new())
        }
        Some("toml") => scenario_track(file)?,
        _ => bail!(
            "{shown}: not a road file: expected an OpenCRG file (.crg), a profile CSV (.csv) or a scenario (.toml)"
        ),
    };
    let out = args.out.clone().unwrap_or_else(|| {
        let stem = file.file_stem().map(|s| s.to_string_lossy().into_owned());
        PathBuf::from("results/road").join(stem.unwrap_or_else(|| "road".into()))
    });
    write_outputs(&out, &outputs(&shown, &tracks))?;
    print!("{}", summary(&shown, &note, &tracks, &out));
    for w in warnings(&shown, &tracks) {
        super::warn(&w);
    }
    Ok(())
}

/// A profile resampled at [`DEFAULT_SPACING_M`] (coarser past
/// [`MAX_SAMPLES`]), linear between its points as CONVENTIONS §8 reads it.
fn profile_track(name: &str, profile: &Profile) -> anyhow::Result<RoadTrack> {
    let dx = DEFAULT_SPACING_M.max(profile.length_m() / MAX_SAMPLES);
    let z = profile.resample(dx)?;
    Ok(RoadTrack::new(name, profile.start_m(), dx, z)?)
}

/// The tracks of an OpenCRG file: the one asked for, or the wheel paths
/// the road is wide enough for.
fn crg_tracks(file: &Path, offset: Option<f64>) -> anyhow::Result<(Vec<RoadTrack>, String)> {
    let shown = file.display();
    let surface = read_crg(file)?;
    let v = surface.v_m();
    let (v_min, v_max) = (v[0], v[v.len() - 1]);
    let wanted: Vec<(String, f64)> = match offset {
        Some(m) => vec![(format!("v={m}m"), m)],
        None => WHEEL_PATHS_M
            .iter()
            .filter(|(_, m)| *m >= v_min && *m <= v_max)
            .map(|(name, m)| (format!("{name} v={m:+}m"), *m))
            .collect(),
    };
    if wanted.is_empty() {
        bail!("{shown}: none of the wheel paths v = +0.75, 0, -0.75 m lies within the road's v = {v_min} to {v_max} m: give --lateral-offset");
    }
    let mut tracks = Vec::new();
    for (name, m) in wanted {
        let profile = surface
            .track(m)
            .map_err(|e| anyhow::anyhow!("{shown}: --lateral-offset {m}: {e}"))?;
        tracks.push(
            profile_track(&name, &profile)
                .with_context(|| format!("{shown}: the roughness of the track at v = {m} m"))?,
        );
    }
    let note = format!(
        "OpenCRG road, u = {} to {} m, v = {v_min} to {v_max} m; tracks resampled every {} m",
        surface.u_start_m(),
        surface.u_end_m(),
        tracks[0].spacing_m
    );
    Ok((tracks, note))
}

/// A scenario's road as the run's front wheel drives it at its first
/// speed, over v T (the very samples the run reads).
pub(crate) fn scenario_track(file: &Path) -> anyhow::Result<(Vec<RoadTrack>, String)> {
    let setup = load_scenario(file)?;
    let v_kmh = setup.speeds_kmh[0];
    let v = speed_m_s(v_kmh);
    let dx = setup.road_spacing_m;
    let distance_m = (v * setup.duration_s).min(MAX_SAMPLES * dx);
    let wheelbase_m = setup.vehicle.wheelbase_m().unwrap_or(0.0);
    let shown = file.display();
    let z = setup
        .road
        .front_track(v, dx, setup.seed, wheelbase_m, distance_m)
        .with_context(|| format!("{shown}: generating the road"))?;
    let track = RoadTrack::new("front", 0.0, dx, z)
        .with_context(|| format!("{shown}: the roughness of the road over the run"))?;
    let note = format!(
        "{}: the front wheel's road at {v_kmh} km/h over {} s ({:.2} m), sampled every {dx} m",
        setup.road_description(),
        setup.duration_s,
        distance_m
    );
    Ok((vec![track], note))
}
