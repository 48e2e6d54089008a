//! A scenario's files: per speed `DIR/<v>kmh/` with time_history.csv,
//! frf.csv, body_accel.png, frf_body_accel.png, frf_travel.png; in `DIR`
//! the speeds overlaid (body_accel.png, frf_body_accel.png,
//! frf_travel.png: the seed paper's Figures 6-8) and summary.csv.
//!
//! Speeds run in parallel (rayon), each from the scenario's seed, so every
//! speed sees the same road in space and the files are byte-identical
//! whatever the thread count. Every file is written to a temporary file and
//! renamed into place; the time histories are renamed only once every
//! speed has finished.

use crate::simulate::RideSetup;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use rayon::prelude::*;

use crate::io::{ensure_dir, temp_file_in, write_csv, IoError};
use crate::kinematics::Axle;
use crate::progress::Progress;
use crate::report::chart::{
    write_line_chart, write_panels, LegendPosition, LineChart, LineStyle, Series,
};
use crate::road::RoadSpec;
use crate::simulate::setup::{speed_folder_name, AxleDesign, ModelKind};
use crate::vehicle::{AxleParams, Channel, Vehicle};

use crate::simulate::run::{run_speed, HistorySink, RunError, SpeedResult, PLOT_WINDOW_S};

/// Writes CSV rows `t_s, inputs..., outputs...` to a writer.
pub struct CsvHistory<W: Write> {
    out: W,
    time_decimals: usize,
    line: String,
}

impl<W: Write> CsvHistory<W> {
    /// A sink writing `header` first; times printed with enough decimals
    /// for `step_s`.
    pub fn new(mut out: W, header: &[&str], step_s: f64) -> std::io::Result<Self> {
        writeln!(out, "{}", header.join(","))?;
        Ok(CsvHistory {
            out,
            time_decimals: decimals_of(step_s),
            line: String::with_capacity(256),
        })
    }

    pub fn into_inner(self) -> W {
        self.out
    }
}

/// A number for CSV: shortest round-trip form, plain for magnitudes in
/// [1e-3, 1e7) and zero, scientific (`1.5e-5`) otherwise; empty if not
/// finite.
pub fn csv_field(v: f64) -> String {
    let mut s = String::new();
    push_field(&mut s, v);
    s
}

fn push_field(s: &mut String, v: f64) {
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

/// The fewest decimals (<= 12) that print `step` exactly as a decimal.
fn decimals_of(step: f64) -> usize {
    (0..=12)
        .find(|&p| {
            let s = step * 10f64.powi(p as i32);
            (s - s.round()).abs() < 1e-6
        })
        .unwrap_or(12)
}

impl<W: Write> HistorySink for CsvHistory<W> {
    fn row(&mut self, t_s: f64, inputs: &[f64], outputs: &[f64]) -> std::io::Result<()> {
        use std::fmt::Write as _;
        self.line.clear();
        let _ = write!(self.line, "{t_s:.*}", self.time_decimals);
        for v in inputs.iter().chain(outputs) {
            self.line.push(',');
            push_field(&mut self.line, *v);
        }
        self.line.push('\n');
        self.out.write_all(self.line.as_bytes())
    }
}

/// Everything a run produced, for the summary table.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioOutcome {
    pub out_dir: PathBuf,
    pub speeds: Vec<SpeedResult>,
    /// The files written, in order.
    pub files: Vec<PathBuf>,
}

/// Column names of summary.csv for a model.
pub fn summary_header(model: ModelKind) -> Vec<&'static str> {
    match model {
        ModelKind::HalfCar => vec![
            "speed_kmh",
            "tau_s",
            "rms_body_accel_m_s2",
            "rms_pitch_accel_rad_s2",
            "rms_travel_front_m",
            "rms_travel_rear_m",
            "rms_tyre_load_over_static_front",
            "rms_tyre_load_over_static_rear",
            "wk_rms_body_accel_m_s2",
            "vdv_body_accel_m_s1_75",
            "comfort",
            "tyre_lift_off_fraction_front",
            "tyre_lift_off_fraction_rear",
        ],
        ModelKind::QuarterCar => vec![
            "speed_kmh",
            "rms_body_accel_m_s2",
            "rms_travel_front_m",
            "rms_tyre_load_over_static_front",
            "wk_rms_body_accel_m_s2",
            "vdv_body_accel_m_s1_75",
            "comfort",
            "tyre_lift_off_fraction_front",
        ],
    }
}

/// summary.csv fields of one speed, in [`summary_header`] order.
pub fn summary_row(model: ModelKind, r: &SpeedResult) -> Vec<String> {
    let num = |v: Option<f64>| v.map(csv_field).unwrap_or_default();
    let o = |c: Channel| num(r.output_rms_of(c));
    let mut row = vec![csv_field(r.speed_kmh)];
    match model {
        ModelKind::HalfCar => {
            row.push(num(r.delay_s));
            row.push(o(Channel::BodyAccel));
            row.push(o(Channel::PitchAccel));
            row.push(o(Channel::Travel(Axle::Front)));
            row.push(o(Channel::Travel(Axle::Rear)));
            row.push(num(r.tyre_load_ratio.first().copied()));
            row.push(num(r.tyre_load_ratio.get(1).copied()));
        }
        ModelKind::QuarterCar => {
            row.push(o(Channel::BodyAccel));
            row.push(o(Channel::Travel(Axle::Front)));
            row.push(num(r.tyre_load_ratio.first().copied()));
        }
    }
    row.push(num(r.wk_rms_m_s2));
    row.push(num(r.vdv_m_s1_75));
    row.push(r.comfort.to_string());
    row.extend(r.tyre_lift_off_fraction.iter().map(|f| csv_field(*f)));
    row
}

/// Columns appended to summary.csv when a design gives an axle's wheel
/// rates: per axle (half car: front then rear; quarter car: front) the
/// design file (empty when the axle gives its wheel rates directly), the
/// wheel rate and the wheel damping used. None when no axle is coupled.
pub fn design_columns(scenario: &RideSetup) -> Vec<&'static str> {
    if scenario.front_design.is_none() && scenario.rear_design.is_none() {
        return Vec::new();
    }
    let mut cols = vec![
        "front_design",
        "front_wheel_rate_n_per_m",
        "front_wheel_damping_n_s_per_m",
    ];
    if scenario.model == ModelKind::HalfCar {
        cols.extend([
            "rear_design",
            "rear_wheel_rate_n_per_m",
            "rear_wheel_damping_n_s_per_m",
        ]);
    }
    cols
}

/// The [`design_columns`] fields (the same on every row).
pub fn design_fields(scenario: &RideSetup) -> Vec<String> {
    if design_columns(scenario).is_empty() {
        return Vec::new();
    }
    let axles: Vec<(&AxleParams, &Option<AxleDesign>)> = match &scenario.vehicle {
        Vehicle::Half(h) => vec![
            (&h.front, &scenario.front_design),
            (&h.rear, &scenario.rear_design),
        ],
        Vehicle::Quarter(q) => vec![(&q.axle, &scenario.front_design)],
    };
    let mut fields = Vec::new();
    for (axle, design) in axles {
        fields.push(
            design
                .as_ref()
                .map(|d| d.design_file.display().to_string())
                .unwrap_or_default(),
        );
        fields.push(csv_field(axle.spring_rate_n_per_m));
        fields.push(csv_field(axle.damping_n_s_per_m));
    }
    fields
}

/// Header of frf.csv.
pub const FRF_HEADER: [&str; 6] = [
    "frequency_hz",
    "body_accel_gain",
    "body_accel_gain_analytic",
    "travel_front_gain",
    "travel_front_gain_analytic",
    "coherence",
];

struct SpeedFiles {
    dir: PathBuf,
    history: tempfile::NamedTempFile,
}

/// Runs every speed of `scenario` and writes its files below `out_dir`.
/// On failure nothing is left: temporary files are removed, and so are the
/// folders this run created (when they are empty).
pub fn run_scenario(
    scenario: &RideSetup,
    out_dir: &Path,
    progress: &dyn Progress,
) -> Result<ScenarioOutcome, RunError> {
    // The folders that do not exist yet, deepest last.
    let mut new_dirs: Vec<PathBuf> = out_dir
        .ancestors()
        .take_while(|d| !d.as_os_str().is_empty() && !d.exists())
        .map(Path::to_path_buf)
        .collect();
    new_dirs.reverse();
    for &v in &scenario.speeds_kmh {
        let dir = out_dir.join(speed_folder_name(v));
        if !dir.exists() {
            new_dirs.push(dir);
        }
    }
    let result = run_scenario_into(scenario, out_dir, progress);
    if result.is_err() {
        for dir in new_dirs.iter().rev() {
            // Only empty folders go: remove_dir refuses anything else.
            let _ = std::fs::remove_dir(dir);
        }
    }
    result
}

fn run_scenario_into(
    scenario: &RideSetup,
    out_dir: &Path,
    progress: &dyn Progress,
) -> Result<ScenarioOutcome, RunError> {
    let total = (scenario.steps() * scenario.speeds_kmh.len()) as u64;
    progress.start(total, &format!("{}: simulating", scenario.name));
    let model = scenario.vehicle.linear_model();
    let mut header = vec!["t_s"];
    header.extend(model.input_names());
    header.extend(model.output_names());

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
        .map(|(v, files)| -> Result<_, RunError> {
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

    // Per-speed frf.csv and charts, then the overlays and the summary.
    let mut jobs: Vec<(PathBuf, Job)> = Vec::new();
    for (r, files) in &results {
        jobs.push((files.dir.join("frf.csv"), Job::FrfCsv(r)));
        jobs.push((
            files.dir.join("body_accel.png"),
            Job::Chart(time_chart(scenario, &[r])),
        ));
        jobs.push((
            files.dir.join("frf_body_accel.png"),
            Job::Chart(frf_chart(scenario, &[r], FrfKind::BodyAccel)),
        ));
        jobs.push((
            files.dir.join("frf_travel.png"),
            Job::Chart(frf_chart(scenario, &[r], FrfKind::Travel)),
        ));
    }
    let all: Vec<&SpeedResult> = results.iter().map(|(r, _)| r).collect();
    if all.len() <= MAX_OVERLAID_SPEEDS {
        jobs.push((
            out_dir.join("body_accel.png"),
            Job::Chart(time_chart(scenario, &all)),
        ));
        jobs.push((
            out_dir.join("frf_body_accel.png"),
            Job::Chart(frf_chart(scenario, &all, FrfKind::BodyAccel)),
        ));
        jobs.push((
            out_dir.join("frf_travel.png"),
            Job::Chart(frf_chart(scenario, &all, FrfKind::Travel)),
        ));
    } else {
        // Too many speeds to overlay legibly: one panel per speed.
        let panels = |f: &dyn Fn(&SpeedResult) -> LineChart| {
            let mut charts: Vec<LineChart> = all.iter().map(|r| f(r)).collect();
            share_y_range(&mut charts);
            Job::Panels(charts)
        };
        jobs.push((
            out_dir.join("body_accel.png"),
            panels(&|r| time_chart(scenario, &[r])),
        ));
        jobs.push((
            out_dir.join("frf_body_accel.png"),
            panels(&|r| frf_chart(scenario, &[r], FrfKind::BodyAccel)),
        ));
        jobs.push((
            out_dir.join("frf_travel.png"),
            panels(&|r| frf_chart(scenario, &[r], FrfKind::Travel)),
        ));
    }
    if all.len() >= 2 {
        jobs.push((
            out_dir.join("comfort.png"),
            Job::Panels3(speed_report_charts(scenario, &all)),
        ));
    }
    jobs.push((out_dir.join("summary.csv"), Job::Summary(all.clone())));
    jobs.par_iter()
        .map(|(path, job)| job.write(scenario, path))
        .collect::<Result<Vec<()>, RunError>>()?;

    let job_paths: Vec<PathBuf> = jobs.into_iter().map(|(p, _)| p).collect();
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
    files.extend(job_paths);
    Ok(ScenarioOutcome {
        out_dir: out_dir.to_path_buf(),
        speeds,
        files,
    })
}

/// Up to this many speeds are overlaid in one chart; more get a panel each.
pub const MAX_OVERLAID_SPEEDS: usize = 4;

/// Columns and panel size of the per-speed panel grids.
const PANEL_COLUMNS: usize = 3;
const PANEL_SIZE: (u32, u32) = (800, 520);

enum Job<'a> {
    FrfCsv(&'a SpeedResult),
    Chart(LineChart),
    Panels(Vec<LineChart>),
    /// Three panels side by side (the ride-comfort report against speed).
    Panels3(Vec<LineChart>),
    Summary(Vec<&'a SpeedResult>),
}

impl Job<'_> {
    fn write(&self, scenario: &RideSetup, path: &Path) -> Result<(), RunError> {
        match self {
            Job::FrfCsv(r) => {
                let rows = r.frf.iter().map(|f| {
                    vec![
                        f.frequency_hz,
                        f.body_accel_gain,
                        f.body_accel_gain_analytic,
                        f.travel_front_gain,
                        f.travel_front_gain_analytic,
                        f.coherence,
                    ]
                    .into_iter()
                    .map(csv_field)
                    .collect::<Vec<_>>()
                });
                write_csv(path, &FRF_HEADER, rows)?;
            }
            Job::Chart(c) => write_line_chart(c, path)?,
            Job::Panels(charts) => {
                let rows = charts.len().div_ceil(PANEL_COLUMNS) as u32;
                let size = (PANEL_SIZE.0 * PANEL_COLUMNS as u32, PANEL_SIZE.1 * rows);
                write_panels(charts, PANEL_COLUMNS, size, path)?
            }
            Job::Panels3(charts) => write_panels(charts, 3, SPEED_REPORT_SIZE, path)?,
            Job::Summary(all) => {
                let mut header = summary_header(scenario.model);
                header.extend(design_columns(scenario));
                let rows = all.iter().map(|r| {
                    let mut row = summary_row(scenario.model, r);
                    row.extend(design_fields(scenario));
                    row
                });
                write_csv(path, &header, rows)?;
            }
        }
        Ok(())
    }
}

/// Gives every chart the y range spanning all of them (panels of one
/// figure compare at a glance), padded by 5 % (in decades on a log axis).
fn share_y_range(charts: &mut [LineChart]) {
    let log = charts.iter().any(|c| c.log_y);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for c in charts.iter() {
        let x_range = c.x_range;
        for s in &c.series {
            for &(x, y) in &s.points {
                let in_x = x_range.is_none_or(|(a, b)| x >= a && x <= b);
                if in_x && y.is_finite() && (!log || y > 0.0) {
                    lo = lo.min(y);
                    hi = hi.max(y);
                }
            }
        }
    }
    if !(lo.is_finite() && hi.is_finite() && hi > lo) {
        return;
    }
    let range = if log {
        let (l, h) = (lo.log10(), hi.log10());
        let pad = (h - l) * 0.05;
        (10f64.powf(l - pad), 10f64.powf(h + pad))
    } else {
        let pad = (hi - lo) * 0.05;
        (lo - pad, hi + pad)
    };
    for c in charts.iter_mut() {
        c.y_range = Some(range);
    }
}

/// Column names of the design comparison (`compare.csv` of
/// [`write_design_comparison`]).
pub const DESIGN_COMPARISON_HEADER: [&str; 7] = [
    "design",
    "speed_kmh",
    "rms_body_accel_m_s2",
    "wk_rms_body_accel_m_s2",
    "rms_travel_front_m",
    "rms_tyre_load_over_static_front",
    "comfort",
];

/// Compares runs of one scenario with different designs (e.g. the front
/// design of a design-coupled axle): `compare.csv`
/// ([`DESIGN_COMPARISON_HEADER`], one row per design and speed) and
/// `compare.png` (Wk-weighted body acceleration, front travel and front
/// dynamic tyre load against speed, one curve per design) in `out_dir`.
pub fn write_design_comparison(
    out_dir: &Path,
    runs: &[(String, &ScenarioOutcome)],
) -> Result<Vec<PathBuf>, RunError> {
    let csv_path = out_dir.join("compare.csv");
    let png_path = out_dir.join("compare.png");
    let num = |v: Option<f64>| v.map(csv_field).unwrap_or_default();
    let rows = runs.iter().flat_map(|(label, o)| {
        o.speeds.iter().map(move |r| {
            vec![
                label.clone(),
                csv_field(r.speed_kmh),
                num(r.output_rms_of(Channel::BodyAccel)),
                num(r.wk_rms_m_s2),
                num(r.output_rms_of(Channel::Travel(Axle::Front))),
                num(r.tyre_load_ratio.first().copied()),
                r.comfort.to_string(),
            ]
        })
    });
    write_csv(&csv_path, &DESIGN_COMPARISON_HEADER, rows)?;

    let panel = |title: &str, y_label: &str, value: &dyn Fn(&SpeedResult) -> Option<f64>| {
        let mut c = LineChart::new(title, "speed (km/h)", y_label);
        c.legend = LegendPosition::UpperLeft;
        for (i, (label, o)) in runs.iter().enumerate() {
            let pts = o
                .speeds
                .iter()
                .filter_map(|r| value(r).map(|v| (r.speed_kmh, v)))
                .collect();
            c.series.push(
                Series::new(label.clone(), pts)
                    .style(LineStyle::LineMarkers)
                    .color(i),
            );
        }
        c
    };
    let charts = vec![
        panel(
            "ISO 2631-1 Wk-weighted body acceleration",
            "acceleration (m/s², Wk rms)",
            &|r| r.wk_rms_m_s2,
        ),
        panel("Front suspension travel", "travel (mm rms)", &|r| {
            r.output_rms_of(Channel::Travel(Axle::Front))
                .map(|v| v * 1e3)
        }),
        panel(
            "Front dynamic tyre load",
            "rms dynamic tyre load / static load (-)",
            &|r| r.tyre_load_ratio.first().copied(),
        ),
    ];
    write_panels(&charts, 3, SPEED_REPORT_SIZE, &png_path)?;
    Ok(vec![csv_path, png_path])
}

/// Size of the three-panel ride-comfort report (comfort.png).
const SPEED_REPORT_SIZE: (u32, u32) = (2100, 650);

/// The ride-comfort report against speed (comfort.png, two or more
/// speeds): rms and ISO 2631-1 Wk-weighted rms body acceleration with the
/// standard's comfort bands, rms suspension travel, and rms dynamic tyre
/// load over static load (road holding), per axle.
fn speed_report_charts(scenario: &RideSetup, results: &[&SpeedResult]) -> Vec<LineChart> {
    let points = |f: &dyn Fn(&SpeedResult) -> Option<f64>, scale: f64| -> Vec<(f64, f64)> {
        results
            .iter()
            .filter_map(|r| f(r).map(|v| (r.speed_kmh, v * scale)))
            .collect()
    };
    let what = match scenario.model {
        ModelKind::HalfCar => "CG body acceleration",
        ModelKind::QuarterCar => "Body acceleration",
    };
    let mut accel = LineChart::new(
        format!(
            "{}: {what} ({})",
            scenario.name,
            scenario.road_description()
        ),
        "speed (km/h)",
        "acceleration (m/s², rms)",
    );
    accel.legend = LegendPosition::UpperLeft;
    accel.series.push(
        Series::new("rms", points(&|r| r.output_rms_of(Channel::BodyAccel), 1.0))
            .style(LineStyle::LineMarkers)
            .color(0),
    );
    let weighted = points(&|r| r.wk_rms_m_s2, 1.0);
    if !weighted.is_empty() {
        accel.series.push(
            Series::new("ISO 2631-1 Wk-weighted rms", weighted)
                .style(LineStyle::LineMarkers)
                .color(1),
        );
    }
    // The comfort bands as horizontal lines, up to the first band above the data.
    let top = accel
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .fold(0.0_f64, f64::max);
    let (v0, v1) = results
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), r| {
            (a.min(r.speed_kmh), b.max(r.speed_kmh))
        });
    let mut below = 0.0_f64;
    let mut limits = Vec::new();
    for (limit, _) in crate::analysis::COMFORT_BANDS {
        if below > top {
            break;
        }
        limits.push(limit);
        below = limit;
    }
    let legend = format!(
        "ISO 2631-1 comfort limits ({} m/s²)",
        limits
            .iter()
            .map(|l| l.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );
    for (i, limit) in limits.iter().enumerate() {
        let label = if i == 0 {
            legend.clone()
        } else {
            String::new()
        };
        accel.series.push(
            Series::new(label, vec![(v0, *limit), (v1, *limit)])
                .style(LineStyle::Dashed)
                .color(7)
                .width(1),
        );
    }
    accel.y_range = Some((0.0, top.max(below) * 1.08));

    let mut travel = LineChart::new("Suspension travel", "speed (km/h)", "travel (mm rms)");
    travel.legend = LegendPosition::UpperLeft;
    let mut tyre = LineChart::new(
        "Road holding: dynamic tyre load",
        "speed (km/h)",
        "rms dynamic tyre load / static load (-)",
    );
    tyre.legend = LegendPosition::UpperLeft;
    let axles: &[(&str, Channel, usize)] = match scenario.model {
        ModelKind::HalfCar => &[
            ("front", Channel::Travel(Axle::Front), 0),
            ("rear", Channel::Travel(Axle::Rear), 1),
        ],
        ModelKind::QuarterCar => &[("corner", Channel::Travel(Axle::Front), 0)],
    };
    for (i, &(axle, travel_name, tyre_index)) in axles.iter().enumerate() {
        travel.series.push(
            Series::new(axle, points(&|r| r.output_rms_of(travel_name), 1e3))
                .style(LineStyle::LineMarkers)
                .color(i + 2),
        );
        tyre.series.push(
            Series::new(
                axle,
                points(&|r| r.tyre_load_ratio.get(tyre_index).copied(), 1.0),
            )
            .style(LineStyle::LineMarkers)
            .color(i + 2),
        );
    }
    for c in [&mut travel, &mut tyre] {
        let top = c
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1))
            .fold(0.0_f64, f64::max);
        c.y_range = Some((0.0, top * 1.1));
    }
    vec![accel, travel, tyre]
}

fn speed_label(r: &SpeedResult) -> String {
    match r.delay_s {
        Some(tau) => format!("{} km/h (tau = {:.4} s)", r.speed_kmh, tau),
        None => format!("{} km/h", r.speed_kmh),
    }
}

/// The body-acceleration time history over the first seconds (Figure 6).
fn time_chart(scenario: &RideSetup, results: &[&SpeedResult]) -> LineChart {
    let window = PLOT_WINDOW_S.min(scenario.duration_s);
    let what = match scenario.model {
        ModelKind::HalfCar => "CG body acceleration",
        ModelKind::QuarterCar => "Body acceleration",
    };
    let title = if results.len() == 1 {
        format!(
            "{what}, {}: first {window} s of {} s ({})",
            speed_label(results[0]),
            scenario.duration_s,
            scenario.road_description()
        )
    } else {
        format!(
            "{what}: first {window} s of {} s ({})",
            scenario.duration_s,
            scenario.road_description()
        )
    };
    let mut chart = LineChart::new(title, "time (s)", "body acceleration (m/s²)");
    chart.x_range = Some((0.0, window));
    chart.legend = LegendPosition::UpperRight;
    for (i, r) in results.iter().enumerate() {
        chart.series.push(
            Series::new(speed_label(r), r.body_accel_window.clone())
                .color(i)
                .width(1),
        );
    }
    chart
}

#[derive(Clone, Copy)]
enum FrfKind {
    BodyAccel,
    Travel,
}

/// FRF estimate (solid) and analytic (dashed) on a log frequency axis.
fn frf_chart(scenario: &RideSetup, results: &[&SpeedResult], kind: FrfKind) -> LineChart {
    let (what, y_label) = match kind {
        FrfKind::BodyAccel => (
            "Body acceleration / front road input",
            "gain |z'' / q_f| (1/s²)",
        ),
        FrfKind::Travel => (
            "Front suspension travel / front road input",
            "gain |travel / q_f| (m/m)",
        ),
    };
    let title = if results.len() == 1 {
        format!("{what}, {}", speed_label(results[0]))
    } else {
        format!("{what} (solid: Welch H1, dashed: analytic)")
    };
    // Welch H1 assumes a stationary broadband input; say so on the legend
    // when the road is a bump, step or sine.
    let note = if matches!(
        scenario.road,
        RoadSpec::Bump { .. } | RoadSpec::Step { .. } | RoadSpec::Sine { .. }
    ) {
        " (deterministic road: indicative)"
    } else {
        ""
    };
    let mut chart = LineChart::new(title, "frequency (Hz)", y_label);
    chart.log_x = true;
    chart.log_y = true;
    // From the second Welch bin (the first is all leakage), on an axis
    // starting at a decade so the log ticks stay legible.
    let f_lo = (2.0 / scenario.frf.segment_s).max(0.1);
    let axis_lo = 10f64.powf(f_lo.log10().floor());
    chart.x_range = Some((axis_lo, scenario.frf.max_frequency_hz));
    chart.legend = LegendPosition::LowerRight;
    let pick = |r: &SpeedResult, analytic: bool| -> Vec<(f64, f64)> {
        r.frf
            .iter()
            .filter(|f| f.frequency_hz >= f_lo * 0.999)
            .map(|f| {
                let g = match (kind, analytic) {
                    (FrfKind::BodyAccel, false) => f.body_accel_gain,
                    (FrfKind::BodyAccel, true) => f.body_accel_gain_analytic,
                    (FrfKind::Travel, false) => f.travel_front_gain,
                    (FrfKind::Travel, true) => f.travel_front_gain_analytic,
                };
                (f.frequency_hz, g)
            })
            .collect()
    };
    for (i, r) in results.iter().enumerate() {
        let (est_label, ana_label) = if results.len() == 1 {
            (
                format!("Welch H1 estimate{note}"),
                "analytic (with delay)".to_string(),
            )
        } else {
            (format!("{} km/h{note}", r.speed_kmh), String::new())
        };
        chart
            .series
            .push(Series::new(est_label, pick(r, false)).color(i).width(2));
        chart.series.push(
            Series::new(ana_label, pick(r, true))
                .color(if results.len() == 1 { 1 } else { i })
                .style(LineStyle::Dashed)
                .width(2),
        );
    }
    chart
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

    #[test]
    fn history_rows_print_exact_times() {
        assert_eq!(decimals_of(0.001), 3);
        assert_eq!(decimals_of(0.0005), 4);
        assert_eq!(decimals_of(0.01), 2);
        let mut sink = CsvHistory::new(Vec::new(), &["t_s", "a", "b"], 0.001).unwrap();
        sink.row(0.005 * 3.0, &[1.0], &[2.5e-6]).unwrap();
        let text = String::from_utf8(sink.into_inner()).unwrap();
        assert_eq!(text, "t_s,a,b\n0.015,1,2.5e-6\n");
    }
}
