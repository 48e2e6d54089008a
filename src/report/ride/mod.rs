//! A scenario's files: per speed `DIR/<v>kmh/` with time_history.csv,
//! frf.csv, body_accel.png, frf_body_accel.png, frf_travel.png (each FRF
//! over its coherence); in `DIR` the speeds in stacked panels on one y
//! range (body_accel.png, frf_body_accel.png, frf_travel.png: the seed
//! paper's Figures 6-8), comfort.png (two or more speeds) and summary.csv.
//!
//! A nonlinear run with design-coupled corners adds (see [`alignment`]):
//! per speed frf_alignment.png (the front toe and camber change per road
//! input, Welch beside the linearized analytic gain, over the coherence),
//! and in `DIR` frf_alignment.png (the speeds stacked), alignment.png
//! (camber and toe change against time, a cell per speed) and
//! alignment_distribution.png (their distributions, speeds overlaid);
//! summary.csv and frf.csv gain columns ([`tables`]). A linear run's files
//! are unchanged.
//!
//! Speeds run in parallel (rayon), each from the scenario's seed, so every
//! speed sees the same road in space and the files are byte-identical
//! whatever the thread count. The simulation is `simulate::run::run_speed`;
//! this module only gives each speed its time-history file and writes the
//! rest from the results. The whole folder is built beside its
//! destination and swapped in only on success (see [`run_scenario`]).

pub mod alignment;
pub mod charts;
pub mod full_car;
pub mod full_car_charts;
pub mod history;
pub mod measures;
pub mod memory;
pub mod overlay;
pub mod tables;
pub mod text;

use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use rayon::prelude::*;

use crate::io::{ensure_dir, ensure_free_space, temp_file_in, IoError, Provenance, StagedDir};
use crate::progress::Progress;
use crate::report::chart::{Figure, LineChart, Panels, Stacked};
use crate::report::output::{Output, ReportError};
use crate::simulate::run::{run_speed, SpeedResult};
use crate::simulate::setup::speed_folder_name;
use crate::simulate::RideSetup;

use alignment::{
    alignment_frf_cells, alignment_time_cells, distribution_charts, has_alignment_frf, has_corners,
    ALIGNMENT_CELL_PX, DISTRIBUTION_SIZE,
};
use charts::{frf_cells, speed_report_charts, time_charts, FrfKind};
use history::CsvHistory;
use overlay::{alignment_frf_overlay, frf_overlay, OVERLAY_SIZE_PX};
use tables::{frf_table, summary_table};

/// Everything a run produced, for the summary table.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioOutcome {
    pub out_dir: PathBuf,
    pub speeds: Vec<SpeedResult>,
    /// The files written, in order.
    pub files: Vec<PathBuf>,
}

/// Up to this many speeds are stacked in one column (one panel, or one
/// FRF and its coherence, per speed); past it the time histories fill a
/// grid and the FRFs are overlaid (a chart per output, a line per speed:
/// [`overlay`]).
pub const MAX_ONE_COLUMN_SPEEDS: usize = 4;

/// Columns of the grid for more than [`MAX_ONE_COLUMN_SPEEDS`] speeds.
pub const GRID_COLUMNS: usize = 3;

/// Pixel size of one speed's time-history panel.
pub const TIME_PANEL_PX: (u32, u32) = (1000, 400);

/// Pixel size of one speed's FRF cell: the FRF over its coherence, in
/// heights 5 : 2.
pub const FRF_CELL_PX: (u32, u32) = (1000, 770);
pub const FRF_HEIGHTS: [u32; 2] = [5, 2];

/// Size of a three-panel report against speed (comfort.png, compare.png).
pub const SPEED_REPORT_SIZE: (u32, u32) = (2100, 650);

/// Runs every speed of `scenario` and writes its files as the folder
/// `out_dir`: built in a staging folder beside it and swapped in only on
/// success ([`crate::io::StagedDir`]), so the folder holds this run's
/// speeds and nothing of an earlier run, and a failure leaves the previous
/// folder untouched and nothing new. A run whose time histories would not
/// fit in the free space of `out_dir`'s file system is refused before it
/// starts. The folder's `provenance.toml` records `provenance`.
pub fn run_scenario(
    scenario: &RideSetup,
    out_dir: &Path,
    progress: &dyn Progress,
    provenance: &Provenance,
) -> Result<ScenarioOutcome, ReportError> {
    let staged = StagedDir::beside(out_dir, provenance)?;
    ensure_free_space(staged.path(), out_dir, estimated_bytes(scenario))?;
    let mut outcome = run_scenario_into(scenario, staged.path(), progress)
        .map_err(|e| e.at_dest(staged.path(), out_dir, None))?;
    let stage = staged.path().to_path_buf();
    staged.commit()?;
    outcome.rebase(&stage, out_dir);
    Ok(outcome)
}

/// Bytes per time-history field, a generous bound on the text of one
/// number and its separator (`-0.0123456789012345,`).
const HISTORY_BYTES_PER_FIELD: f64 = 24.0;

/// About how many bytes a run writes: its time histories (rows x fields
/// x [`HISTORY_BYTES_PER_FIELD`]) and 1 MB per speed for the FRF table and
/// the plots; the free-space check compares this with the space free.
pub fn estimated_bytes(scenario: &RideSetup) -> u64 {
    let model = scenario.vehicle.linear_model();
    let fields = 1 + model.input_names().len() + scenario.output_channels().len();
    let rows = (scenario.steps() / scenario.output_every()) as f64 + 1.0;
    let per_speed = rows * fields as f64 * HISTORY_BYTES_PER_FIELD + 1e6;
    (per_speed * scenario.speeds_kmh.len() as f64 + 1e6) as u64
}

impl ScenarioOutcome {
    /// The same outcome with its folder and files named below `to`
    /// instead of `from` (a run written into a staging folder, shown at
    /// its final place).
    pub fn rebase(&mut self, from: &Path, to: &Path) {
        let moved = |p: &Path| match p.strip_prefix(from) {
            Ok(rel) if rel.as_os_str().is_empty() => to.to_path_buf(),
            Ok(rel) => to.join(rel),
            Err(_) => p.to_path_buf(),
        };
        self.out_dir = moved(&self.out_dir);
        for f in &mut self.files {
            *f = moved(f);
        }
    }
}

/// A speed's folder and its time history, written to a temporary file.
struct SpeedFiles {
    dir: PathBuf,
    history: tempfile::NamedTempFile,
}

fn run_scenario_into(
    scenario: &RideSetup,
    out_dir: &Path,
    progress: &dyn Progress,
) -> Result<ScenarioOutcome, ReportError> {
    let total = (scenario.steps() * scenario.speeds_kmh.len()) as u64;
    progress.start(total, &format!("{}: simulating", scenario.name));
    let header = memory::history_header(scenario);

    // Temporary time-history files, one per speed folder.
    let mut slots = Vec::new();
    for &v in &scenario.speeds_kmh {
        let dir = out_dir.join(speed_folder_name(v));
        ensure_dir(&dir)?;
        let history = temp_file_in(&dir, ".csv")?;
        slots.push((v, SpeedFiles { dir, history }));
    }

    let results: Vec<(SpeedResult, SpeedFiles)> = slots
        .into_par_iter()
        .map(|(v, files)| -> Result<_, ReportError> {
            let path = files.dir.join("time_history.csv");
            let w = BufWriter::with_capacity(1 << 16, files.history.as_file());
            let mut sink =
                CsvHistory::new(w, &header, scenario.step_s).map_err(|e| IoError::at(&path, e))?;
            let result = run_speed(scenario, v, &mut sink, progress)?;
            sink.into_inner()
                .flush()
                .map_err(|e| IoError::at(&path, e))?;
            Ok((result, files))
        })
        .collect::<Result<_, _>>()?;
    progress.finish();

    let all: Vec<&SpeedResult> = results.iter().map(|(r, _)| r).collect();
    let jobs = outputs(scenario, &all);
    let written = jobs
        .par_iter()
        .map(|o| {
            o.write(out_dir)
                .map_err(|e| e.at_dest(out_dir, out_dir, Some(&o.name)))
        })
        .collect::<Result<Vec<PathBuf>, ReportError>>()?;

    let mut files: Vec<PathBuf> = Vec::new();
    let mut speeds = Vec::new();
    for (r, f) in results {
        let path = f.dir.join("time_history.csv");
        f.history
            .persist(&path)
            .map_err(|e| IoError::at(&path, e.error))?;
        files.push(path);
        speeds.push(r);
    }
    files.extend(written);
    Ok(ScenarioOutcome {
        out_dir: out_dir.to_path_buf(),
        speeds,
        files,
    })
}

/// The cells of `charts` (`heights.len()` charts each, one cell per
/// speed) stacked in one column for up to [`MAX_ONE_COLUMN_SPEEDS`]
/// speeds, else in a grid of [`GRID_COLUMNS`] columns; each cell
/// `cell_px` pixels.
fn speed_stack(charts: Vec<LineChart>, heights: Vec<u32>, cell_px: (u32, u32)) -> Figure {
    let cells = charts.len() / heights.len().max(1);
    let columns = if cells <= MAX_ONE_COLUMN_SPEEDS {
        1
    } else {
        GRID_COLUMNS
    };
    let rows = cells.div_ceil(columns) as u32;
    Figure::Stacked(Stacked {
        charts,
        heights,
        columns,
        size_px: (cell_px.0 * columns as u32, cell_px.1 * rows),
    })
}

/// Every file of a run but the time histories, named relative to the
/// scenario's folder, in order: per speed frf.csv and its three charts,
/// then the speeds stacked (the seed paper's Figures 6-8), comfort.png
/// (two or more speeds) and summary.csv; a nonlinear run with coupled
/// corners adds frf_alignment.png per speed (after frf_travel.png) and
/// stacked, alignment.png and alignment_distribution.png (before
/// summary.csv). Every speed's charts of one kind share one y range, in
/// its own folder and in the stack.
pub fn outputs(scenario: &RideSetup, results: &[&SpeedResult]) -> Vec<Output> {
    let mut out = Vec::new();
    let time = time_charts(scenario, results);
    let body = frf_cells(scenario, results, FrfKind::BodyAccel);
    let travel = frf_cells(scenario, results, FrfKind::Travel);
    let align_frf = has_alignment_frf(results).then(|| alignment_frf_cells(scenario, results));
    for (i, r) in results.iter().enumerate() {
        let dir = PathBuf::from(speed_folder_name(r.speed_kmh));
        out.push(Output::table(dir.join("frf.csv"), frf_table(r)));
        out.push(Output::figure(
            dir.join("body_accel.png"),
            Figure::Chart(time[i].clone()),
        ));
        for (name, cells) in [("frf_body_accel.png", &body), ("frf_travel.png", &travel)] {
            out.push(Output::figure(
                dir.join(name),
                speed_stack(
                    cells[2 * i..2 * i + 2].to_vec(),
                    FRF_HEIGHTS.to_vec(),
                    FRF_CELL_PX,
                ),
            ));
        }
        if let Some(cells) = &align_frf {
            out.push(Output::figure(
                dir.join("frf_alignment.png"),
                speed_stack(
                    cells[2 * i..2 * i + 2].to_vec(),
                    FRF_HEIGHTS.to_vec(),
                    FRF_CELL_PX,
                ),
            ));
        }
    }
    out.push(Output::figure(
        "body_accel.png",
        speed_stack(time, vec![1], TIME_PANEL_PX),
    ));
    // Past a few speeds, one chart per output with a line per speed.
    let overlaid = results.len() > MAX_ONE_COLUMN_SPEEDS;
    let overlay_of = |charts: Vec<LineChart>| {
        let mut heights = vec![5; charts.len() - 1];
        heights.push(2);
        Figure::Stacked(Stacked {
            charts,
            heights,
            columns: 1,
            size_px: OVERLAY_SIZE_PX,
        })
    };
    for (name, kind, cells) in [
        ("frf_body_accel.png", FrfKind::BodyAccel, body),
        ("frf_travel.png", FrfKind::Travel, travel),
    ] {
        out.push(Output::figure(
            name,
            if overlaid {
                overlay_of(frf_overlay(scenario, results, kind))
            } else {
                speed_stack(cells, FRF_HEIGHTS.to_vec(), FRF_CELL_PX)
            },
        ));
    }
    if let Some(cells) = align_frf {
        out.push(Output::figure(
            "frf_alignment.png",
            if overlaid {
                overlay_of(alignment_frf_overlay(scenario, results))
            } else {
                speed_stack(cells, FRF_HEIGHTS.to_vec(), FRF_CELL_PX)
            },
        ));
    }
    if results.len() >= 2 {
        out.push(Output::figure(
            "comfort.png",
            Figure::Panels(Panels {
                charts: speed_report_charts(scenario, results),
                columns: 3,
                size_px: SPEED_REPORT_SIZE,
            }),
        ));
    }
    if has_corners(results) {
        out.push(Output::figure(
            "alignment.png",
            speed_stack(
                alignment_time_cells(scenario, results),
                vec![1, 1],
                ALIGNMENT_CELL_PX,
            ),
        ));
        out.push(Output::figure(
            "alignment_distribution.png",
            Figure::Panels(Panels {
                charts: distribution_charts(scenario, results),
                columns: 2,
                size_px: DISTRIBUTION_SIZE,
            }),
        ));
    }
    if results.iter().any(|r| !r.track_frf.is_empty()) {
        full_car_outputs(scenario, results, &mut out);
    }
    out.push(Output::table(
        "summary.csv",
        summary_table(scenario, results),
    ));
    out
}

/// The full car's charts (see [`full_car_charts`]): per speed and stacked,
/// seat_accel.png, frf_seat.png and travel_corners.png.
fn full_car_outputs(scenario: &RideSetup, results: &[&SpeedResult], out: &mut Vec<Output>) {
    use full_car_charts::{corner_travel_charts, seat_frf_cells, seat_time_charts};
    let seat = seat_time_charts(scenario, results);
    let frf = seat_frf_cells(scenario, results);
    let travel = corner_travel_charts(scenario, results);
    let frf_heights = vec![5, 5, 5, 3];
    let frf_cell = (FRF_CELL_PX.0, 1800);
    for (i, r) in results.iter().enumerate() {
        let dir = PathBuf::from(speed_folder_name(r.speed_kmh));
        out.push(Output::figure(
            dir.join("seat_accel.png"),
            Figure::Chart(seat[i].clone()),
        ));
        out.push(Output::figure(
            dir.join("frf_seat.png"),
            speed_stack(
                frf[4 * i..4 * i + 4].to_vec(),
                frf_heights.clone(),
                frf_cell,
            ),
        ));
        out.push(Output::figure(
            dir.join("travel_corners.png"),
            Figure::Chart(travel[i].clone()),
        ));
    }
    out.push(Output::figure(
        "seat_accel.png",
        speed_stack(seat, vec![1], TIME_PANEL_PX),
    ));
    out.push(Output::figure(
        "frf_seat.png",
        speed_stack(frf, frf_heights, frf_cell),
    ));
    out.push(Output::figure(
        "travel_corners.png",
        speed_stack(travel, vec![1], TIME_PANEL_PX),
    ));
}
