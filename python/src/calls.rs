//! The API's calls: each loads nothing the caller did not give, calls the
//! library function the binary calls, and returns its tables.

use std::path::PathBuf;

use numpy::PyReadonlyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use ridesim::config::optimize::load_study_config;
use ridesim::config::scenario::{parse_scenario_from, DesignOverrides};
use ridesim::optimize::config::{StudyConfig, StudyOverrides};
use ridesim::optimize::settings::Method;
use ridesim::optimize::suspension::optimize_design;
use ridesim::report::optimize::{convergence_table, design_table};
use ridesim::report::ride::memory::run_scenario_in_memory;
use ridesim::report::ride::tables::{frf_table, summary_table};
use ridesim::report::road::{roughness_table, RoadTrack};
use ridesim::report::road_tracks::{
    profile_tracks, road_file_kind, scenario_tracks, surface_tracks, RoadFileKind,
};
use ridesim::report::run_scenario;
use ridesim::road::profile::Profile;
use ridesim::simulate::setup::speed_folder_name;
use ridesim::simulate::{RideSetup, RunError, SpeedResult};

use crate::design::PyDesign;
use crate::interrupt::interruptible;
use crate::scenario::PyScenario;
use crate::tables::{fields_to_py, history_to_py, table_to_py};
use crate::{input_error, input_error_of};

/// The scenario's setup with the given designs on its design-coupled
/// axles (as `--front-design` / `--rear-design`: each held in memory
/// under its file, or `<in memory: name>`).
fn setup_with(
    scenario: &PyScenario,
    front: Option<&PyDesign>,
    rear: Option<&PyDesign>,
) -> PyResult<RideSetup> {
    if front.is_none() && rear.is_none() {
        return Ok(scenario.setup.clone());
    }
    let mut files = scenario.files.clone();
    let mut overrides = DesignOverrides::default();
    for (design, slot) in [(front, &mut overrides.front), (rear, &mut overrides.rear)] {
        if let Some(d) = design {
            let path = PathBuf::from(d.shown());
            files.insert(path.clone(), d.to_toml_text().into_bytes());
            *slot = Some(path);
        }
    }
    parse_scenario_from(&scenario.text()?, &scenario.path, &overrides, &files)
        .map_err(|e| input_error_of(&e))
}

/// A run's error as the binary prints it: `running FILE: ...`; an
/// interrupted run as KeyboardInterrupt.
fn run_error(scenario: &PyScenario, e: &(dyn std::error::Error + 'static)) -> PyErr {
    input_error(format!(
        "running {}: {}",
        scenario.path.display(),
        ridesim::field::error_chain_text(e)
    ))
}

/// What one run gives Python: the speeds, summary.csv, each speed's
/// frf.csv and (when kept) time history.
fn run_result<'py>(
    py: Python<'py>,
    setup: &RideSetup,
    speeds: &[SpeedResult],
    histories: Vec<Option<Bound<'py, PyDict>>>,
) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    let all: Vec<&SpeedResult> = speeds.iter().collect();
    out.set_item("speeds_kmh", setup.speeds_kmh.clone())?;
    out.set_item("summary", table_to_py(py, &summary_table(setup, &all))?)?;
    let frf = speeds
        .iter()
        .map(|r| table_to_py(py, &frf_table(r)))
        .collect::<PyResult<Vec<_>>>()?;
    out.set_item("frf", frf)?;
    out.set_item("time_history", histories)?;
    Ok(out)
}

/// Runs `work` on a rayon pool of `threads` threads (the global pool when
/// `None`).
fn on_threads<T: Send>(threads: Option<usize>, work: impl FnOnce() -> T + Send) -> T {
    match threads.and_then(|n| rayon::ThreadPoolBuilder::new().num_threads(n).build().ok()) {
        Some(pool) => pool.install(work),
        None => work(),
    }
}

/// Runs a ride scenario at each of its speeds; with `out`, writes exactly
/// the files `ridesim run` writes there.
#[pyfunction]
#[pyo3(signature = (scenario, front_design=None, rear_design=None, out=None, time_history=true, threads=None))]
pub fn run<'py>(
    py: Python<'py>,
    scenario: &PyScenario,
    front_design: Option<&PyDesign>,
    rear_design: Option<&PyDesign>,
    out: Option<PathBuf>,
    time_history: bool,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    let setup = setup_with(scenario, front_design, rear_design)?;
    match out {
        None => {
            let tables = interruptible(py, |progress| {
                on_threads(threads, || {
                    run_scenario_in_memory(&setup, progress, time_history)
                })
            })?;
            let tables = match tables {
                Ok(t) => t,
                Err(RunError::Interrupted) => return Err(interrupted()),
                Err(e) => return Err(run_error(scenario, &e)),
            };
            let histories = tables
                .histories
                .into_iter()
                .map(|h| h.map(|h| history_to_py(py, h)).transpose())
                .collect::<PyResult<Vec<_>>>()?;
            run_result(py, &setup, &tables.speeds, histories)
        }
        Some(dir) => {
            let provenance = run_provenance(scenario, front_design, rear_design);
            let outcome = interruptible(py, |progress| {
                on_threads(threads, || {
                    run_scenario(&setup, &dir, progress, &provenance)
                })
            })?;
            let outcome = match outcome {
                Ok(o) => o,
                Err(ridesim::report::output::ReportError::Run(RunError::Interrupted)) => {
                    return Err(interrupted())
                }
                Err(e) => return Err(run_error(scenario, &e)),
            };
            // The time histories are the files written, read when asked for
            // (`read_csv_table`): a run with `out` costs what the CLI's does.
            let histories: Vec<Option<Bound<'py, PyDict>>> =
                setup.speeds_kmh.iter().map(|_| None).collect();
            let out_dict = run_result(py, &setup, &outcome.speeds, histories)?;
            let files: Vec<Option<String>> = setup
                .speeds_kmh
                .iter()
                .map(|v| {
                    time_history.then(|| {
                        dir.join(speed_folder_name(*v))
                            .join("time_history.csv")
                            .display()
                            .to_string()
                    })
                })
                .collect();
            out_dict.set_item("time_history_files", files)?;
            Ok(out_dict)
        }
    }
}

/// A CSV file the binary wrote (e.g. a time_history.csv) as a table.
#[pyfunction]
pub fn read_csv_table(py: Python<'_>, path: PathBuf) -> PyResult<Bound<'_, PyDict>> {
    let csv = py
        .detach(|| ridesim::config::results::read_csv(&path))
        .map_err(|e| input_error_of(&e))?
        .ok_or_else(|| input_error(format!("{}: no such file", path.display())))?;
    fields_to_py(py, &csv.headers, &csv.rows)
}

fn interrupted() -> PyErr {
    pyo3::exceptions::PyKeyboardInterrupt::new_err("interrupted")
}

/// Optimizes a design's hardpoints as `ridesim optimize` does; returns the
/// optimized design, convergence.csv and (NSGA-II) pareto.csv.
#[pyfunction]
#[pyo3(signature = (design, config_path=None, method="ga", seed=1, population=None, generations=None))]
pub fn optimize<'py>(
    py: Python<'py>,
    design: &PyDesign,
    config_path: Option<PathBuf>,
    method: &str,
    seed: u64,
    population: Option<usize>,
    generations: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut config = match &config_path {
        Some(p) => {
            ridesim::io::ensure_regular_file(p).map_err(|e| input_error_of(&e))?;
            load_study_config(p).map_err(|e| input_error_of(&e))?
        }
        None => StudyConfig::paper(),
    };
    config
        .apply(
            &StudyOverrides {
                seed: Some(seed),
                population,
                generations,
                method: Some(method.to_string()),
                pick: None,
            },
            config_path.as_deref(),
        )
        .map_err(input_error)?;
    let optimized = interruptible(py, |progress| {
        optimize_design(&design.design, &config, progress)
    })?
    .map_err(|e| {
        if matches!(
            e,
            ridesim::optimize::suspension::StudyError::Optimize(
                ridesim::optimize::OptimizeError::Interrupted
            )
        ) {
            interrupted()
        } else {
            input_error(e.message(config_path.as_deref()))
        }
    })?;
    let out = PyDict::new(py);
    out.set_item(
        "design",
        PyDesign {
            design: optimized.design.clone(),
            origin: None,
        },
    )?;
    out.set_item(
        "history",
        table_to_py(py, &convergence_table(&optimized.run))?,
    )?;
    match config.settings.method {
        Method::Nsga2 => out.set_item(
            "front",
            table_to_py(py, &design_table(&optimized, &optimized.run.front))?,
        )?,
        Method::Ga => out.set_item("front", py.None())?,
    }
    Ok(out)
}

/// roughness.csv of the road file at `path` (an OpenCRG file, a profile
/// CSV or a scenario), as `ridesim road` computes it.
#[pyfunction]
#[pyo3(signature = (path, lateral_offset_m=None))]
pub fn road_roughness<'py>(
    py: Python<'py>,
    path: PathBuf,
    lateral_offset_m: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let shown = path.display().to_string();
    let kind = road_file_kind(&path, &shown, lateral_offset_m).map_err(|e| input_error_of(&e))?;
    ridesim::io::ensure_regular_file(&path).map_err(|e| input_error_of(&e))?;
    let tracks = interruptible(py, |_| -> Result<Vec<RoadTrack>, String> {
        let err = |e: &(dyn std::error::Error + 'static)| ridesim::field::error_chain_text(e);
        Ok(match kind {
            RoadFileKind::Crg => {
                let surface = ridesim::config::crg::read_crg(&path).map_err(|e| err(&e))?;
                surface_tracks(&surface, &shown, lateral_offset_m)
                    .map_err(|e| err(&e))?
                    .0
            }
            RoadFileKind::Profile => {
                let profile =
                    ridesim::config::profile::read_profile_csv(&path).map_err(|e| err(&e))?;
                profile_tracks(&shown, &profile).map_err(|e| err(&e))?
            }
            RoadFileKind::Scenario => {
                let setup = ridesim::config::scenario::load_scenario(&path).map_err(|e| err(&e))?;
                scenario_tracks(&setup, &shown).map_err(|e| err(&e))?.0
            }
        })
    })?
    .map_err(input_error)?;
    table_to_py(py, &roughness_table(&tracks))
}

/// roughness.csv of a profile given as arrays: distance (m, increasing)
/// and elevation (m).
#[pyfunction]
pub fn road_roughness_arrays<'py>(
    py: Python<'py>,
    distance_m: PyReadonlyArray1<'py, f64>,
    elevation_m: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let profile = Profile::new(
        distance_m.as_slice()?.to_vec(),
        elevation_m.as_slice()?.to_vec(),
    )
    .map_err(|e| input_error(format!("profile: {e}")))?;
    let tracks = py
        .detach(|| profile_tracks("profile", &profile))
        .map_err(|e| input_error_of(&e))?;
    table_to_py(py, &roughness_table(&tracks))
}

/// What `run(out=...)` records in the folder's `provenance.toml`: the call,
/// the scenario file it names, and the design and road files the scenario
/// read (held in memory since loading, hashed as held). A design made or
/// changed in memory is named as such in the command, not as an input.
fn run_provenance(
    scenario: &PyScenario,
    front_design: Option<&PyDesign>,
    rear_design: Option<&PyDesign>,
) -> ridesim::io::Provenance {
    let mut command = vec![
        "python".to_string(),
        "ridesim.run".to_string(),
        scenario.path.display().to_string(),
    ];
    for (flag, design) in [("front_design", front_design), ("rear_design", rear_design)] {
        if let Some(d) = design {
            let origin = d
                .origin
                .clone()
                .unwrap_or_else(|| format!("<in memory: {}>", d.design.name));
            command.push(format!("{flag}={origin}"));
        }
    }
    let inputs = scenario
        .files
        .iter()
        .map(|(path, bytes)| ridesim::io::InputFile::of(path, bytes))
        .collect();
    ridesim::io::Provenance::new("run", command, inputs)
}
