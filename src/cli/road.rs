//! `ridesim road FILE [--lateral-offset M] [--out DIR]`: the roughness of
//! a road (docs/roads.md): IRI (ASTM E1926) and the ISO 8608 class fit of
//! each wheel track of an OpenCRG file, of a profile CSV, or of a
//! scenario's road as its run drives it; roughness.csv, psd.png,
//! profile.png and a printed table.

use std::path::{Path, PathBuf};

use clap::Args;

use ridesim::config::crg::read_crg;
use ridesim::config::profile::read_profile_csv;
use ridesim::config::scenario::load_scenario;
use ridesim::io::record_inputs;
use ridesim::report::output::write_folder;
use ridesim::report::road::{outputs, summary, RoadTrack};
use ridesim::report::road_tracks::{
    profile_tracks, road_file_kind, scenario_tracks, surface_tracks, RoadFileKind,
};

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
    /// Output folder [default: results/road/<file stem>]; replaced as a
    /// whole on success.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// No progress bar (road draws none; taken as every command takes it).
    #[arg(long)]
    pub quiet: bool,
}

pub fn run(args: RoadArgs) -> anyhow::Result<()> {
    let file = &args.file;
    let shown = file.display().to_string();
    // A folder, a FIFO, a device: the uniform message, before the name's
    // extension is looked at.
    ridesim::io::ensure_regular_file(file)?;
    let kind = road_file_kind(file, &shown, args.lateral_offset)?;
    let (tracks, inputs) = record_inputs(|| -> anyhow::Result<_> {
        Ok(match kind {
            RoadFileKind::Crg => surface_tracks(&read_crg(file)?, &shown, args.lateral_offset)?,
            RoadFileKind::Profile => (
                profile_tracks(&shown, &read_profile_csv(file)?)?,
                String::new(),
            ),
            RoadFileKind::Scenario => scenario_track(file)?,
        })
    });
    let (tracks, note) = tracks?;
    let out = args.out.clone().unwrap_or_else(|| {
        let stem = file.file_stem().map(|s| s.to_string_lossy().into_owned());
        PathBuf::from("results/road").join(stem.unwrap_or_else(|| "road".into()))
    });
    let provenance = super::provenance("road", inputs);
    super::prepare_output(&out, &provenance)?;
    write_folder(&out, &outputs(&shown, &tracks), &provenance)?;
    print!("{}", summary(&shown, &note, &tracks, &out));
    Ok(())
}

/// A scenario's road as the run's front wheel drives it at its first
/// speed, over v T (the very samples the run reads).
pub(crate) fn scenario_track(file: &Path) -> anyhow::Result<(Vec<RoadTrack>, String)> {
    let setup = load_scenario(file)?;
    Ok(scenario_tracks(&setup, &file.display().to_string())?)
}
