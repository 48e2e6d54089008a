//! Ride scenario files (TOML, SI units): loading and validation.
//!
//! Every error names the file, the key (with its table, e.g.
//! `vehicle.front.spring_rate_n_per_m`), the value found and what is
//! expected. A scenario that loads is runnable: the step is checked
//! against the model's fastest mode, the duration against the FRF segment,
//! the road against its kind, and the road generator is built once per
//! speed to prove it can be.
//!
//! ```toml
//! name = "paper"
//! model = "half-car"              # "half-car" | "quarter-car"
//! speeds_kmh = [40.0, 80.0]
//! duration_s = 120.0
//! step_s = 0.001
//! output_step_s = 0.005           # time-history CSV decimation
//! seed = 1
//! [vehicle]
//! sprung_mass_kg = 480.0          # quarter car: the corner's 240
//! pitch_inertia_kg_m2 = 748.8     # optional; default M*a*b
//! cg_to_front_axle_m = 1.2
//! cg_to_rear_axle_m = 1.3
//! unsprung_mass_kg = 36.0         # each axle
//! spring_rate_n_per_m = 16000.0   # wheel rate
//! damping_n_s_per_m = 1400.0
//! tyre_rate_n_per_m = 160000.0
//! # [vehicle.front] / [vehicle.rear] may override the last four per axle
//! # An axle may give, instead of the two wheel rates, a design coupling:
//! # design = "designs/paper-original.toml"  # relative to this file's folder
//! # coil_spring_rate_n_per_m = 28819.7      # the coil-over's own rates,
//! # damper_rate_n_s_per_m = 2521.7          # along its axis
//! # giving wheel rates k_coil MR^2, c_damper MR^2 (MR: the design's motion
//! # ratio at the design position; crate::vehicle::coupling).
//! [road]
//! kind = "iso8608"
//! class = "C"                     # or gd_n0_m3 = 256e-6
//! [frf]
//! segment_s = 20.0
//! max_frequency_hz = 30.0
//! ```

use std::path::{Path, PathBuf};

use crate::config::design::load_design;
use crate::config::InputError;
use crate::road::{RoadError, RoadSpec};
use crate::simulate;
pub use crate::simulate::setup::{
    speed_folder_name, AxleDesign, FrfSettings, ModelKind, RideSetup,
};
use crate::vehicle::coupling::{coil_over_wheel_rates, CoilOver, CouplingError};
use crate::vehicle::{AxleParams, HalfCar, QuarterCar, StateSpace, Vehicle};

/// A scenario that cannot be used, with where and why.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The OS error is part of the message, not chained as a source
    /// (which would print it twice).
    #[error("{file}: cannot read the scenario file: {error}")]
    Read { file: String, error: std::io::Error },
    #[error("{file}: not valid TOML{message}")]
    Syntax { file: String, message: String },
    #[error("{file}: missing key `{key}`: expected {expected}")]
    Missing {
        file: String,
        key: String,
        expected: String,
    },
    #[error("{file}: unknown key `{key}`: expected one of {expected}")]
    Unknown {
        file: String,
        key: String,
        expected: String,
    },
    #[error("{file}: {key} = {value}: expected {expected}")]
    Invalid {
        file: String,
        key: String,
        value: String,
        expected: String,
    },
    /// The design file an axle names cannot be used; `source` names the
    /// design file, the key and the value.
    #[error("{file}: {key} = {value}: {design_error}")]
    Design {
        file: String,
        key: String,
        value: String,
        design_error: Box<InputError>,
    },
}

/// The fastest speed a scenario may run (km/h).
pub const MAX_SPEED_KMH: f64 = 1000.0;
/// Limits that keep a run's time, memory and files bounded: simulation
/// steps per speed, time-history rows per speed (about 200 bytes each),
/// samples in a Welch segment, and samples in the axle delay line (the road
/// between the wheels, or the band-limited road's held values behind the
/// rear wheel at start-up).
pub const MAX_STEPS_PER_SPEED: f64 = 1e9;
pub const MAX_HISTORY_ROWS_PER_SPEED: f64 = 2e7;
pub const MAX_SEGMENT_SAMPLES: f64 = 16_777_216.0;
pub const MAX_DELAY_SAMPLES: f64 = 1e7;

/// A number with 4 significant digits, in scientific notation when very
/// small or large (for limits in messages).
fn significant(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && !(1e-3..1e6).contains(&a) {
        format!("{x:.3e}")
    } else if a == 0.0 {
        "0".to_string()
    } else {
        let decimals = (3 - a.log10().floor() as i32).max(0) as usize;
        let s = format!("{x:.decimals$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    }
}

/// Rejects a scenario whose run would not end in reasonable time or would
/// fill the disk or memory (see the `MAX_*` limits), naming the key to change.
fn check_run_size(
    root: &Reader,
    vehicle: &Vehicle,
    speeds_kmh: &[f64],
    (duration_s, step_s, output_step_s, segment_s): (f64, f64, f64, f64),
    road: &RoadSpec,
    spacing_m: f64,
) -> Result<(), ScenarioError> {
    let steps = duration_s / step_s;
    if steps > MAX_STEPS_PER_SPEED {
        return Err(root.invalid(
            "duration_s",
            duration_s.to_string(),
            &format!(
                "at most {MAX_STEPS_PER_SPEED:e} steps of step_s = {step_s} s per speed ({} asked)",
                significant(steps)
            ),
        ));
    }
    let rows = duration_s / output_step_s;
    if rows > MAX_HISTORY_ROWS_PER_SPEED {
        return Err(root.invalid(
            "output_step_s",
            output_step_s.to_string(),
            &format!(
                ">= {} s: at most {MAX_HISTORY_ROWS_PER_SPEED:e} time-history rows per speed (about 4 GB); {} asked",
                significant(duration_s / MAX_HISTORY_ROWS_PER_SPEED),
                significant(rows)
            ),
        ));
    }
    let segment = segment_s / step_s;
    if segment > MAX_SEGMENT_SAMPLES {
        return Err(root.invalid(
            "frf.segment_s",
            segment_s.to_string(),
            &format!(
                "<= {} s: at most {MAX_SEGMENT_SAMPLES} samples of step_s per Welch segment",
                significant(MAX_SEGMENT_SAMPLES * step_s)
            ),
        ));
    }
    let wheelbase_m = vehicle.wheelbase_m().unwrap_or(0.0);
    if wheelbase_m / spacing_m > MAX_DELAY_SAMPLES {
        return Err(root.invalid(
            "road.spacing_m",
            spacing_m.to_string(),
            &format!(
                ">= {} m: at most {MAX_DELAY_SAMPLES:e} road samples between the axles ({wheelbase_m} m)",
                significant(wheelbase_m / MAX_DELAY_SAMPLES)
            ),
        ));
    }
    if let RoadSpec::BandLimitedWhiteNoise { sample_time_s, .. } = road {
        for &v in speeds_kmh {
            let held = wheelbase_m / (v / 3.6) / sample_time_s;
            if held > MAX_DELAY_SAMPLES {
                return Err(root.invalid(
                    "speeds_kmh",
                    format!("{speeds_kmh:?}"),
                    &format!(
                        "speeds of at least {} km/h on the band-limited road: tau / sample_time_s = {} held values behind the rear wheel, at most {MAX_DELAY_SAMPLES:e}",
                        significant(3.6 * wheelbase_m / (MAX_DELAY_SAMPLES * sample_time_s)),
                        significant(held)
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// Default road grid spacing (m) when `[road] spacing_m` is not given.
pub const DEFAULT_ROAD_SPACING_M: f64 = 0.01;

/// Reads and validates the scenario at `path`.
pub fn load_scenario(path: &Path) -> Result<RideSetup, ScenarioError> {
    load_scenario_with(path, &DesignOverrides::default())
}

/// Reads and validates the scenario at `path`, with the designs of
/// design-coupled axles replaced by `overrides`.
pub fn load_scenario_with(
    path: &Path,
    overrides: &DesignOverrides,
) -> Result<RideSetup, ScenarioError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|error| ScenarioError::Read {
        file: file.clone(),
        error,
    })?;
    parse_scenario_with(&text, path, overrides)
}

/// Parses and validates scenario text; `path` is used in messages and
/// its folder resolves `design` keys.
pub fn parse_scenario(text: &str, path: &Path) -> Result<RideSetup, ScenarioError> {
    parse_scenario_with(text, path, &DesignOverrides::default())
}

/// [`parse_scenario`] with the designs of design-coupled axles
/// replaced by `overrides`.
pub fn parse_scenario_with(
    text: &str,
    path: &Path,
    overrides: &DesignOverrides,
) -> Result<RideSetup, ScenarioError> {
    let file = path.display().to_string();
    let table: toml::Table = text.parse().map_err(|e: toml::de::Error| {
        let at = e
            .span()
            .map(|span| {
                let before = &text[..span.start.min(text.len())];
                let line = before.matches('\n').count() + 1;
                let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
                let source = text.lines().nth(line - 1).unwrap_or("").trim();
                format!(" at line {line}, column {column} (`{source}`)")
            })
            .unwrap_or_default();
        ScenarioError::Syntax {
            file: file.clone(),
            message: format!("{at}: {}", e.message().trim().replace('\n', "; ")),
        }
    })?;
    let root = Reader::new(&file, "", &table);
    root.allow(&[
        "name",
        "model",
        "speeds_kmh",
        "duration_s",
        "step_s",
        "output_step_s",
        "seed",
        "vehicle",
        "road",
        "frf",
    ])?;
    let name = root.string("name", "a scenario name (letters, digits, -, _, .)")?;
    if name.is_empty()
        || name.starts_with('.')
        || !name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c))
    {
        return Err(root.invalid(
            "name",
            format!("{name:?}"),
            "a folder-safe name: letters, digits, '-', '_', '.' (not starting with '.')",
        ));
    }
    let model_str = root.string("model", "\"half-car\" or \"quarter-car\"")?;
    let model = match model_str.as_str() {
        "half-car" => ModelKind::HalfCar,
        "quarter-car" => ModelKind::QuarterCar,
        other => {
            return Err(root.invalid(
                "model",
                format!("{other:?}"),
                "\"half-car\" or \"quarter-car\"",
            ))
        }
    };
    let speeds_kmh = root.positive_list(
        "speeds_kmh",
        "a list of speeds > 0 in km/h, e.g. [40.0, 80.0]",
    )?;
    if let Some(&v) = speeds_kmh.iter().find(|&&v| v > MAX_SPEED_KMH) {
        return Err(root.invalid(
            "speeds_kmh",
            format!("{speeds_kmh:?}"),
            &format!("speeds up to {MAX_SPEED_KMH} km/h ({v} is not)"),
        ));
    }
    let mut folders: Vec<String> = Vec::new();
    for &v in &speeds_kmh {
        let f = speed_folder_name(v);
        if folders.contains(&f) {
            return Err(root.invalid(
                "speeds_kmh",
                format!("{speeds_kmh:?}"),
                &format!("distinct speeds (two give the output folder name '{f}')"),
            ));
        }
        folders.push(f);
    }
    let duration_s = root.positive("duration_s", "a duration > 0 in s")?;
    let step_s = root.positive("step_s", "a time step > 0 in s, e.g. 0.001")?;
    let output_step_s = root.positive("output_step_s", "a time-history row interval > 0 in s")?;
    let seed = root.seed("seed")?;
    let scenario_dir = path.parent().unwrap_or(Path::new(""));
    let (vehicle, front_design, rear_design) = read_vehicle(&root, model, overrides, scenario_dir)?;
    vehicle.validate().map_err(|e| ScenarioError::Invalid {
        file: file.clone(),
        key: format!("vehicle.{}", e.key),
        value: e.value.to_string(),
        expected: e.expected.to_string(),
    })?;
    let ss = StateSpace::from_model(&vehicle.linear_model()).ok_or_else(|| {
        root.invalid(
            "vehicle",
            "(singular mass matrix)".into(),
            "positive masses",
        )
    })?;
    simulate::check_step(&ss, step_s).map_err(|e| match e {
        simulate::SimError::StepTooLarge {
            max_step_s,
            fastest_hz,
            ..
        } => root.invalid(
            "step_s",
            step_s.to_string(),
            &format!(
                "<= {} s: at least {} steps per period of the model's fastest mode ({} Hz)",
                significant(max_step_s),
                simulate::STEPS_PER_FASTEST_PERIOD,
                significant(fastest_hz)
            ),
        ),
        other => root.invalid("step_s", step_s.to_string(), &other.to_string()),
    })?;

    if !is_multiple(duration_s, step_s) {
        return Err(root.invalid(
            "duration_s",
            duration_s.to_string(),
            &format!("a whole multiple of step_s = {step_s}"),
        ));
    }
    if output_step_s > duration_s {
        return Err(root.invalid(
            "output_step_s",
            output_step_s.to_string(),
            &format!("<= duration_s = {duration_s} s"),
        ));
    }
    if !is_multiple(output_step_s, step_s) {
        return Err(root.invalid(
            "output_step_s",
            output_step_s.to_string(),
            &format!("a whole multiple of step_s = {step_s} (>= step_s)"),
        ));
    }

    let (road, road_spacing_m) = read_road(&root)?;
    for &v in &speeds_kmh {
        road.generator(v / 3.6, road_spacing_m, seed)
            .map_err(|e| ScenarioError::Invalid {
                file: file.clone(),
                key: "road".into(),
                value: road.kind().into(),
                expected: format!("a usable road at {v} km/h: {e}"),
            })?;
    }

    let frf_table = root.table("frf", "a [frf] table with segment_s and max_frequency_hz")?;
    frf_table.allow(&["segment_s", "max_frequency_hz"])?;
    let segment_s =
        frf_table.positive("segment_s", "a Welch segment length > 0 in s, e.g. 20.0")?;
    let max_frequency_hz =
        frf_table.positive("max_frequency_hz", "a frequency > 0 in Hz, e.g. 30.0")?;
    let nyquist = 0.5 / step_s;
    if max_frequency_hz > nyquist {
        return Err(frf_table.invalid(
            "max_frequency_hz",
            max_frequency_hz.to_string(),
            &format!("<= {nyquist} Hz (half the sample rate 1/step_s)"),
        ));
    }
    if segment_s * max_frequency_hz < 2.0 {
        return Err(frf_table.invalid(
            "segment_s",
            segment_s.to_string(),
            &format!(
                ">= {} s: at least 2 frequency bins up to max_frequency_hz",
                2.0 / max_frequency_hz
            ),
        ));
    }
    if (segment_s / step_s).round() < 16.0 {
        return Err(frf_table.invalid(
            "segment_s",
            segment_s.to_string(),
            &format!(">= {} s (16 steps of step_s)", 16.0 * step_s),
        ));
    }
    if duration_s + 0.5 * step_s < segment_s {
        return Err(root.invalid(
            "duration_s",
            duration_s.to_string(),
            &format!(">= frf.segment_s = {segment_s} s (one Welch segment for the FRF estimate)"),
        ));
    }
    check_run_size(
        &root,
        &vehicle,
        &speeds_kmh,
        (duration_s, step_s, output_step_s, segment_s),
        &road,
        road_spacing_m,
    )?;
    Ok(RideSetup {
        source: path.to_path_buf(),
        name,
        model,
        vehicle,
        speeds_kmh,
        duration_s,
        step_s,
        output_step_s,
        seed,
        road,
        road_spacing_m,
        frf: FrfSettings {
            segment_s,
            max_frequency_hz,
        },
        front_design,
        rear_design,
    })
}

/// `value` is a whole multiple (>= 1) of `step` within rounding.
fn is_multiple(value: f64, step: f64) -> bool {
    let n = (value / step).round();
    n >= 1.0 && (n * step - value).abs() <= 1e-9 * value.max(step)
}

/// Keys an axle may give: its masses and tyre, and either the wheel rates
/// ([`WHEEL_RATE_KEYS`]) or a design with its coil-over ([`DESIGN_KEYS`]).
const AXLE_KEYS: [&str; 7] = [
    "unsprung_mass_kg",
    "spring_rate_n_per_m",
    "damping_n_s_per_m",
    "tyre_rate_n_per_m",
    "design",
    "coil_spring_rate_n_per_m",
    "damper_rate_n_s_per_m",
];

/// The spring and damper given directly as wheel rates.
pub const WHEEL_RATE_KEYS: [&str; 2] = ["spring_rate_n_per_m", "damping_n_s_per_m"];

/// The spring and damper given as a design (kinematics file, relative to
/// the scenario's folder) and the coil-over's own rates along its axis.
pub const DESIGN_KEYS: [&str; 3] = [
    "design",
    "coil_spring_rate_n_per_m",
    "damper_rate_n_s_per_m",
];

fn axle_expected(key: &str) -> &'static str {
    match key {
        "unsprung_mass_kg" => "the unsprung mass per axle, > 0 in kg",
        "spring_rate_n_per_m" => "the spring wheel rate, > 0 in N/m",
        "damping_n_s_per_m" => "the damper wheel rate, > 0 in N s/m",
        "coil_spring_rate_n_per_m" => {
            "the coil spring's own rate along the spring axis, > 0 in N/m"
        }
        "damper_rate_n_s_per_m" => "the damper's own rate along the spring axis, > 0 in N s/m",
        "design" => "a design file of `ridesim kinematics`, relative to the scenario's folder",
        _ => "the tyre vertical rate, > 0 in N/m",
    }
}

/// `--front-design` / `--rear-design`: a design file replacing the one a
/// design-coupled axle names (paths as given, relative to the working
/// directory).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DesignOverrides {
    pub front: Option<PathBuf>,
    pub rear: Option<PathBuf>,
}

/// How an axle's spring and damper are given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum RateKind {
    Wheel,
    Design,
}

/// The kind of rate keys `t` gives, if any; both kinds in one table is an
/// error.
fn rate_kind(t: &Reader) -> Result<Option<RateKind>, ScenarioError> {
    let wheel = WHEEL_RATE_KEYS.iter().find(|k| t.table.contains_key(**k));
    let design = DESIGN_KEYS.iter().find(|k| t.table.contains_key(**k));
    match (wheel, design) {
        (Some(w), Some(d)) => Err(t.invalid(
            d,
            t.table[*d].to_string(),
            &format!(
                "either the wheel rates ({}) or a design ({}), not both: {} is also given",
                WHEEL_RATE_KEYS.join(", "),
                DESIGN_KEYS.join(", "),
                t.key(w)
            ),
        )),
        (Some(_), None) => Ok(Some(RateKind::Wheel)),
        (None, Some(_)) => Ok(Some(RateKind::Design)),
        (None, None) => Ok(None),
    }
}

/// Reads one axle: `own` is its table ([vehicle.front] / [vehicle.rear];
/// `None` for the quarter car), `v` the [vehicle] table whose keys it
/// inherits. `axle` is "front" or "rear"; `check_axle` requires a design
/// of that axle (the half car). `override_design` replaces the design of
/// a design-coupled axle.
fn read_axle(
    v: &Reader,
    own: Option<&Reader>,
    axle: &str,
    check_axle: bool,
    override_design: Option<&Path>,
    scenario_dir: &Path,
) -> Result<(AxleParams, Option<AxleDesign>), ScenarioError> {
    if let Some(t) = own {
        t.allow(&AXLE_KEYS)?;
        rate_kind(t)?;
    }
    // The axle table's keys first, then [vehicle]'s.
    let holder = |k: &str| -> Option<&Reader> {
        own.filter(|t| t.table.contains_key(k))
            .or(Some(v).filter(|t| t.table.contains_key(k)))
    };
    // Where a missing key is reported: the axle table if it chose the
    // kind of rates, else [vehicle].
    let own_kind = match own {
        Some(t) => rate_kind(t)?,
        None => None,
    };
    let kind = match own_kind {
        Some(k) => Some(k),
        None => rate_kind(v)?,
    };
    let report = if own_kind.is_some() {
        own.unwrap_or(v)
    } else {
        v
    };
    let where_ = match own {
        _ if !check_axle => String::new(),
        Some(t) if own_kind.is_some() => {
            format!(" (in [{}] or [vehicle])", t.prefix.trim_end_matches('.'))
        }
        _ => " (in [vehicle], or in both [vehicle.front] and [vehicle.rear])".to_string(),
    };
    let get = |k: &str, missing_at: &Reader| -> Result<f64, ScenarioError> {
        match holder(k) {
            Some(t) => t.positive(k, axle_expected(k)),
            None => Err(missing_at.missing(k, &format!("{}{where_}", axle_expected(k)))),
        }
    };
    let unsprung = get("unsprung_mass_kg", v)?;
    let tyre = get("tyre_rate_n_per_m", v)?;
    let kind = match kind {
        Some(k) => k,
        None => {
            return Err(v.missing(
                "spring_rate_n_per_m",
                &format!(
                    "{}{where_}, or a design: design, coil_spring_rate_n_per_m and damper_rate_n_s_per_m",
                    axle_expected("spring_rate_n_per_m")
                ),
            ))
        }
    };
    if kind == RateKind::Wheel {
        if let Some(path) = override_design {
            return Err(override_error(
                v,
                &format!("--{axle}-design"),
                path,
                &format!(
                    "a scenario whose {axle} axle is design-coupled (design, coil_spring_rate_n_per_m, damper_rate_n_s_per_m); this one gives the wheel rates {} directly",
                    WHEEL_RATE_KEYS.join(", ")
                ),
            ));
        }
        let params = AxleParams {
            unsprung_mass_kg: unsprung,
            spring_rate_n_per_m: get("spring_rate_n_per_m", report)?,
            damping_n_s_per_m: get("damping_n_s_per_m", report)?,
            tyre_rate_n_per_m: tyre,
        };
        return Ok((params, None));
    }
    let coil = CoilOver {
        coil_spring_rate_n_per_m: get("coil_spring_rate_n_per_m", report)?,
        damper_rate_n_s_per_m: get("damper_rate_n_s_per_m", report)?,
    };
    // The design: the override, else the `design` key (relative to the
    // scenario's folder).
    let (design_file, key, value, file) = match override_design {
        Some(p) => (
            p.to_path_buf(),
            format!("--{axle}-design"),
            format!("{:?}", p.display().to_string()),
            v.file.to_string(),
        ),
        None => {
            let t = holder("design").ok_or_else(|| {
                report.missing("design", &format!("{}{where_}", axle_expected("design")))
            })?;
            let rel = t.string("design", axle_expected("design"))?;
            (
                scenario_dir.join(&rel),
                t.key("design"),
                format!("{rel:?}"),
                t.file.to_string(),
            )
        }
    };
    let shown = design_file.display().to_string();
    let invalid = |expected: String| ScenarioError::Invalid {
        file: file.clone(),
        key: key.clone(),
        value: value.clone(),
        expected,
    };
    let design = load_design(&design_file).map_err(|design_error| ScenarioError::Design {
        file: file.clone(),
        key: key.clone(),
        value: value.clone(),
        design_error: Box::new(design_error),
    })?;
    if check_axle && design.axle.name() != axle {
        return Err(invalid(format!(
            "a {axle}-axle design: {shown} has axle = {:?}",
            design.axle.name()
        )));
    }
    let rates = coil_over_wheel_rates(&design, coil).map_err(|e| match e {
        CouplingError::NoSpring => invalid(format!(
            "a design with the coil-over's end points spring_lower and spring_upper: {shown} has no spring"
        )),
        other => invalid(format!("a design usable at its design position: {shown}: {other}")),
    })?;
    let params = AxleParams {
        unsprung_mass_kg: unsprung,
        spring_rate_n_per_m: rates.wheel_rate_n_per_m,
        damping_n_s_per_m: rates.wheel_damping_n_s_per_m,
        tyre_rate_n_per_m: tyre,
    };
    Ok((
        params,
        Some(AxleDesign {
            design_file,
            design_name: design.name.clone(),
            coil,
            rates,
        }),
    ))
}

/// A design option (`--front-design`) that this scenario cannot take.
fn override_error(v: &Reader, option: &str, path: &Path, expected: &str) -> ScenarioError {
    ScenarioError::Invalid {
        file: v.file.to_string(),
        key: option.to_string(),
        value: format!("{:?}", path.display().to_string()),
        expected: expected.to_string(),
    }
}

/// The vehicle and its design-coupled axles (front, rear).
type VehicleRead = (Vehicle, Option<AxleDesign>, Option<AxleDesign>);

fn read_vehicle(
    root: &Reader,
    model: ModelKind,
    overrides: &DesignOverrides,
    scenario_dir: &Path,
) -> Result<VehicleRead, ScenarioError> {
    let v = root.table("vehicle", "a [vehicle] table")?;
    match model {
        ModelKind::QuarterCar => {
            let mut keys = vec!["sprung_mass_kg"];
            keys.extend(AXLE_KEYS);
            v.allow(&keys)?;
            if let Some(p) = &overrides.rear {
                return Err(override_error(
                    &v,
                    "--rear-design",
                    p,
                    "no rear design: a quarter car has one axle, set with --front-design",
                ));
            }
            let sprung_mass_kg = v.positive(
                "sprung_mass_kg",
                "the corner's sprung mass in kg (e.g. 240)",
            )?;
            let (axle, design) = read_axle(
                &v,
                None,
                "front",
                false,
                overrides.front.as_deref(),
                scenario_dir,
            )?;
            Ok((
                Vehicle::Quarter(QuarterCar {
                    sprung_mass_kg,
                    axle,
                }),
                design,
                None,
            ))
        }
        ModelKind::HalfCar => {
            let mut keys = vec![
                "sprung_mass_kg",
                "pitch_inertia_kg_m2",
                "cg_to_front_axle_m",
                "cg_to_rear_axle_m",
                "front",
                "rear",
            ];
            keys.extend(AXLE_KEYS);
            v.allow(&keys)?;
            rate_kind(&v)?;
            let m = v.positive("sprung_mass_kg", "the body mass in kg (e.g. 480)")?;
            let a = v.positive("cg_to_front_axle_m", "the CG to front axle distance a in m")?;
            let b = v.positive("cg_to_rear_axle_m", "the CG to rear axle distance b in m")?;
            let inertia = if v.table.contains_key("pitch_inertia_kg_m2") {
                v.positive("pitch_inertia_kg_m2", "the pitch inertia > 0 in kg m^2")?
            } else {
                m * a * b
            };
            let front = v.optional_table("front")?;
            let rear = v.optional_table("rear")?;
            let (front_axle, front_design) = read_axle(
                &v,
                front.as_ref(),
                "front",
                true,
                overrides.front.as_deref(),
                scenario_dir,
            )?;
            let (rear_axle, rear_design) = read_axle(
                &v,
                rear.as_ref(),
                "rear",
                true,
                overrides.rear.as_deref(),
                scenario_dir,
            )?;
            Ok((
                Vehicle::Half(HalfCar {
                    sprung_mass_kg: m,
                    pitch_inertia_kg_m2: inertia,
                    cg_to_front_axle_m: a,
                    cg_to_rear_axle_m: b,
                    front: front_axle,
                    rear: rear_axle,
                }),
                front_design,
                rear_design,
            ))
        }
    }
}

const ROAD_KINDS: &str = "\"iso8608\", \"band-limited-white-noise\", \"bump\", \"sine\", \"step\"";

fn read_road(root: &Reader) -> Result<(RoadSpec, f64), ScenarioError> {
    let r = root.table("road", "a [road] table with kind = ...")?;
    let kind = r.string("kind", ROAD_KINDS)?;
    let spacing = |r: &Reader| -> Result<f64, ScenarioError> {
        Ok(
            r.optional_number("spacing_m", "the road grid spacing > 0 in m, e.g. 0.01")?
                .unwrap_or(DEFAULT_ROAD_SPACING_M),
        )
    };
    let spec = match kind.as_str() {
        "iso8608" => {
            r.allow(&["kind", "class", "gd_n0_m3", "spacing_m"])?;
            RoadSpec::Iso8608 {
                class: r.optional_string("class", "an ISO 8608 class letter \"A\"..\"H\"")?,
                gd_n0_m3: r.optional_number("gd_n0_m3", "G_d(n0) > 0 in m^3, e.g. 256e-6")?,
            }
        }
        "band-limited-white-noise" => {
            r.allow(&["kind", "noise_power_m3", "sample_time_s", "spacing_m"])?;
            RoadSpec::BandLimitedWhiteNoise {
                noise_power_m3: r
                    .number("noise_power_m3", "the noise power P in m^3, e.g. 256e-6")?,
                sample_time_s: r
                    .optional_number("sample_time_s", "the hold time Te > 0 in s, e.g. 0.01")?
                    .unwrap_or(0.01),
            }
        }
        "bump" => {
            r.allow(&["kind", "height_m", "length_m", "start_m", "spacing_m"])?;
            RoadSpec::Bump {
                height_m: r.number("height_m", "the bump height in m")?,
                length_m: r.number("length_m", "the bump length > 0 in m")?,
                start_m: r.number("start_m", "where the bump starts, in m along the road")?,
            }
        }
        "step" => {
            r.allow(&["kind", "height_m", "start_m", "spacing_m"])?;
            RoadSpec::Step {
                height_m: r.number("height_m", "the step height in m")?,
                start_m: r.number("start_m", "where the step is, in m along the road")?,
            }
        }
        "sine" => {
            r.allow(&["kind", "amplitude_m", "wavelength_m", "spacing_m"])?;
            RoadSpec::Sine {
                amplitude_m: r.number("amplitude_m", "the amplitude in m")?,
                wavelength_m: r.number("wavelength_m", "the wavelength > 0 in m")?,
            }
        }
        other => return Err(r.invalid("kind", format!("{other:?}"), ROAD_KINDS)),
    };
    let spacing_m = spacing(&r)?;
    if !(spacing_m.is_finite() && spacing_m > 0.0) {
        return Err(r.invalid("spacing_m", spacing_m.to_string(), "a spacing > 0 in m"));
    }
    if let RoadSpec::Iso8608 { class, gd_n0_m3 } = &spec {
        match (class, gd_n0_m3) {
            (Some(_), Some(g)) => {
                return Err(r.invalid(
                    "gd_n0_m3",
                    g.to_string(),
                    "either class or gd_n0_m3, not both",
                ))
            }
            (None, None) => {
                return Err(r.missing(
                    "class",
                    "an ISO 8608 class \"A\"..\"H\" (or gd_n0_m3 in m^3, e.g. 256e-6)",
                ))
            }
            _ => {}
        }
    }
    spec.validate().map_err(|e| {
        let (key, value, expected) = match e {
            RoadError::NotPositive { key, value } => (
                key.to_string(),
                value.to_string(),
                "a finite number > 0".to_string(),
            ),
            RoadError::NotFinite { key, value } => (
                key.to_string(),
                value.to_string(),
                "a finite number".to_string(),
            ),
            RoadError::Negative { key, value } => (
                key.to_string(),
                value.to_string(),
                "a finite number >= 0".to_string(),
            ),
            RoadError::UnknownClass(c) => (
                "class".to_string(),
                format!("{c:?}"),
                "an ISO 8608 class: one of A, B, C, D, E, F, G, H".to_string(),
            ),
            other => ("kind".to_string(), format!("{kind:?}"), other.to_string()),
        };
        r.invalid(&key, value, &expected)
    })?;
    Ok((spec, spacing_m))
}

/// Typed access to one TOML table, with keys named in full in errors.
struct Reader<'a> {
    file: &'a str,
    prefix: String,
    table: &'a toml::Table,
}

impl<'a> Reader<'a> {
    fn new(file: &'a str, prefix: &str, table: &'a toml::Table) -> Self {
        Reader {
            file,
            prefix: prefix.to_string(),
            table,
        }
    }

    fn key(&self, k: &str) -> String {
        format!("{}{k}", self.prefix)
    }

    fn invalid(&self, k: &str, value: String, expected: &str) -> ScenarioError {
        ScenarioError::Invalid {
            file: self.file.to_string(),
            key: self.key(k),
            value,
            expected: expected.to_string(),
        }
    }

    fn missing(&self, k: &str, expected: &str) -> ScenarioError {
        ScenarioError::Missing {
            file: self.file.to_string(),
            key: self.key(k),
            expected: expected.to_string(),
        }
    }

    /// Rejects any key not in `allowed`.
    fn allow(&self, allowed: &[&str]) -> Result<(), ScenarioError> {
        for k in self.table.keys() {
            if !allowed.contains(&k.as_str()) {
                return Err(ScenarioError::Unknown {
                    file: self.file.to_string(),
                    key: self.key(k),
                    expected: allowed.join(", "),
                });
            }
        }
        Ok(())
    }

    fn optional_number(&self, k: &str, expected: &str) -> Result<Option<f64>, ScenarioError> {
        match self.table.get(k) {
            None => Ok(None),
            Some(toml::Value::Float(x)) => Ok(Some(*x)),
            Some(toml::Value::Integer(i)) => Ok(Some(*i as f64)),
            Some(other) => {
                Err(self.invalid(k, other.to_string(), &format!("a number: {expected}")))
            }
        }
    }

    fn number(&self, k: &str, expected: &str) -> Result<f64, ScenarioError> {
        self.optional_number(k, expected)?
            .ok_or_else(|| self.missing(k, expected))
    }

    fn positive(&self, k: &str, expected: &str) -> Result<f64, ScenarioError> {
        let x = self.number(k, expected)?;
        if x.is_finite() && x > 0.0 {
            Ok(x)
        } else {
            Err(self.invalid(k, x.to_string(), expected))
        }
    }

    fn positive_list(&self, k: &str, expected: &str) -> Result<Vec<f64>, ScenarioError> {
        let v = self.table.get(k).ok_or_else(|| self.missing(k, expected))?;
        let arr = v
            .as_array()
            .filter(|a| !a.is_empty())
            .ok_or_else(|| self.invalid(k, v.to_string(), expected))?;
        arr.iter()
            .map(|x| {
                let n = match x {
                    toml::Value::Float(f) => Some(*f),
                    toml::Value::Integer(i) => Some(*i as f64),
                    _ => None,
                };
                match n {
                    Some(n) if n.is_finite() && n > 0.0 => Ok(n),
                    _ => Err(self.invalid(k, v.to_string(), expected)),
                }
            })
            .collect()
    }

    fn optional_string(&self, k: &str, expected: &str) -> Result<Option<String>, ScenarioError> {
        match self.table.get(k) {
            None => Ok(None),
            Some(toml::Value::String(s)) => Ok(Some(s.clone())),
            Some(other) => {
                Err(self.invalid(k, other.to_string(), &format!("a string: {expected}")))
            }
        }
    }

    fn string(&self, k: &str, expected: &str) -> Result<String, ScenarioError> {
        self.optional_string(k, expected)?
            .ok_or_else(|| self.missing(k, expected))
    }

    fn seed(&self, k: &str) -> Result<u64, ScenarioError> {
        let expected = "a whole number >= 0 (the random road's seed)";
        match self.table.get(k) {
            None => Err(self.missing(k, expected)),
            Some(toml::Value::Integer(i)) if *i >= 0 => Ok(*i as u64),
            Some(other) => Err(self.invalid(k, other.to_string(), expected)),
        }
    }

    fn optional_table(&self, k: &str) -> Result<Option<Reader<'a>>, ScenarioError> {
        match self.table.get(k) {
            None => Ok(None),
            Some(toml::Value::Table(t)) => Ok(Some(Reader::new(
                self.file,
                &format!("{}{k}.", self.prefix),
                t,
            ))),
            Some(other) => {
                Err(self.invalid(k, other.to_string(), &format!("a table [{}]", self.key(k))))
            }
        }
    }

    fn table(&self, k: &str, expected: &str) -> Result<Reader<'a>, ScenarioError> {
        self.optional_table(k)?
            .ok_or_else(|| self.missing(k, expected))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAPER: &str = r#"
name = "paper"
model = "half-car"
speeds_kmh = [40.0, 80.0]
duration_s = 120.0
step_s = 0.001
output_step_s = 0.005
seed = 1
[vehicle]
sprung_mass_kg = 480.0
cg_to_front_axle_m = 1.2
cg_to_rear_axle_m = 1.3
unsprung_mass_kg = 36.0
spring_rate_n_per_m = 16000.0
damping_n_s_per_m = 1400.0
tyre_rate_n_per_m = 160000.0
[road]
kind = "iso8608"
class = "C"
[frf]
segment_s = 20.0
max_frequency_hz = 30.0
"#;

    fn parse(text: &str) -> Result<RideSetup, ScenarioError> {
        parse_scenario(text, Path::new("test.toml"))
    }

    #[test]
    fn paper_scenario_parses_with_default_inertia() {
        let s = parse(PAPER).unwrap();
        assert_eq!(s.vehicle, Vehicle::Half(HalfCar::paper()));
        assert_eq!(s.steps(), 120_000);
        assert_eq!(s.output_every(), 5);
        assert_eq!(s.segment_len(), 20_000);
        assert_eq!(s.road_spacing_m, 0.01);
    }

    #[test]
    fn per_axle_override_applies_to_one_axle() {
        let t = PAPER.replace(
            "[road]",
            "[vehicle.rear]\nspring_rate_n_per_m = 20000.0\n[road]",
        );
        let Vehicle::Half(h) = parse(&t).unwrap().vehicle else {
            panic!("half car expected")
        };
        assert_eq!(h.rear.spring_rate_n_per_m, 20000.0);
        assert_eq!(h.front.spring_rate_n_per_m, 16000.0);
    }

    fn message(text: &str) -> String {
        parse(text).unwrap_err().to_string()
    }

    #[test]
    fn errors_name_file_key_value_and_expectation() {
        let m = message(&PAPER.replace("damping_n_s_per_m = 1400.0", "damping_n_s_per_m = -5.0"));
        assert!(
            m.starts_with("test.toml: vehicle.damping_n_s_per_m = -5: expected"),
            "{m}"
        );
        let m = message(&PAPER.replace("speeds_kmh = [40.0, 80.0]", "speeds_kmh = [40.0, 0.0]"));
        assert!(
            m.contains("speeds_kmh = [40.0, 0.0]") && m.contains("> 0"),
            "{m}"
        );
        let m = message(&PAPER.replace("step_s = 0.001", "step_s = 0.01"));
        assert!(m.contains("step_s = 0.01: expected <= 0.00916"), "{m}");
        let m = message(&PAPER.replace("duration_s = 120.0", "duration_s = 10.0"));
        assert!(
            m.contains("duration_s = 10: expected >= frf.segment_s = 20"),
            "{m}"
        );
        let m = message(&PAPER.replace("class = \"C\"", "class = \"Q\""));
        assert!(
            m.contains("road.class = \"Q\": expected an ISO 8608 class"),
            "{m}"
        );
        let m = message(&PAPER.replace("kind = \"iso8608\"", "kind = \"gravel\""));
        assert!(
            m.contains("road.kind = \"gravel\": expected \"iso8608\""),
            "{m}"
        );
        let m = message(&PAPER.replace("seed = 1\n", ""));
        assert!(m.contains("missing key `seed`"), "{m}");
        let m = message(&PAPER.replace("seed = 1\n", "seed = 1\nsed = 2\n"));
        assert!(m.contains("unknown key `sed`"), "{m}");
        let m = message(&PAPER.replace("[vehicle]\n", "[vehicle]\nsprung_mas_kg = 3.0\n"));
        assert!(m.contains("unknown key `vehicle.sprung_mas_kg`"), "{m}");
        let m = message(&PAPER.replace("output_step_s = 0.005", "output_step_s = 0.0025"));
        assert!(
            m.contains("output_step_s = 0.0025: expected a whole multiple"),
            "{m}"
        );
        let m = message(&PAPER.replace("output_step_s = 0.005", "output_step_s = 200.0"));
        assert!(
            m.contains("output_step_s = 200: expected <= duration_s = 120 s"),
            "{m}"
        );
        let quarter = PAPER
            .replace("\"half-car\"", "\"quarter-car\"")
            .replace("cg_to_front_axle_m = 1.2\ncg_to_rear_axle_m = 1.3\n", "");
        assert!(parse(&quarter).is_ok());
        let m = message(&quarter.replace(
            "[road]",
            "[vehicle.front]\nspring_rate_n_per_m = 1.0\n[road]",
        ));
        assert!(m.contains("unknown key `vehicle.front`"), "{m}");
        let m = message(&PAPER.replace("[vehicle]\n", "[vehicle]\npitch_inertia_kg_m2 = -1.0\n"));
        assert!(
            m.contains("vehicle.pitch_inertia_kg_m2 = -1: expected"),
            "{m}"
        );
        let m = message(&PAPER.replace("class = \"C\"", "class = \"C\"\ngd_n0_m3 = 1e-6"));
        assert!(
            m.contains("road.gd_n0_m3 = 0.000001: expected either class or gd_n0_m3"),
            "{m}"
        );
        let m = message("name = ");
        assert!(
            m.starts_with("test.toml: not valid TOML at line 1, column 8 (`name =`)"),
            "{m}"
        );
    }

    /// Parsed as if the file were in scenarios/, so `design` keys resolve
    /// to scenarios/designs/ (tests run in the crate root).
    fn parse_in_scenarios(text: &str) -> Result<RideSetup, ScenarioError> {
        parse_scenario(text, Path::new("scenarios/test.toml"))
    }

    const COUPLED: &str = "design = \"designs/paper-original.toml\"\ncoil_spring_rate_n_per_m = 30000.0\ndamper_rate_n_s_per_m = 2500.0\n";

    #[test]
    fn quarter_car_axle_can_be_design_coupled() {
        // MR0 = 0.7451011958993807 (paper-original, bump.csv at travel 0):
        // k_w = 30000 MR0^2 = 16655.27 N/m, c_w = 2500 MR0^2 = 1387.94 N s/m.
        let quarter = PAPER
            .replace("\"half-car\"", "\"quarter-car\"")
            .replace("cg_to_front_axle_m = 1.2\ncg_to_rear_axle_m = 1.3\n", "")
            .replace(
                "spring_rate_n_per_m = 16000.0\ndamping_n_s_per_m = 1400.0\n",
                COUPLED,
            );
        let s = parse_in_scenarios(&quarter).unwrap();
        let Vehicle::Quarter(q) = s.vehicle else {
            panic!("quarter car expected")
        };
        let mr2 = 0.7451011958993807f64.powi(2);
        assert!((q.axle.spring_rate_n_per_m / (30000.0 * mr2) - 1.0).abs() < 1e-9);
        assert!((q.axle.damping_n_s_per_m / (2500.0 * mr2) - 1.0).abs() < 1e-9);
        let d = s.front_design.unwrap();
        assert_eq!(
            d.design_file,
            Path::new("scenarios/designs/paper-original.toml")
        );
        assert_eq!(d.design_name, "paper-original");
    }

    #[test]
    fn design_keys_follow_the_axle_tables() {
        // [vehicle] gives the design: the rear axle inherits it, and a
        // front design on the rear axle is an error naming where the key is.
        let t = PAPER.replace(
            "spring_rate_n_per_m = 16000.0\ndamping_n_s_per_m = 1400.0\n",
            COUPLED,
        );
        let m = parse_in_scenarios(&t).unwrap_err().to_string();
        assert!(
            m.contains(
                "vehicle.design = \"designs/paper-original.toml\": expected a rear-axle design"
            ),
            "{m}"
        );
        // ... unless the rear axle gives its own wheel rates.
        let t = t.replace(
            "[road]",
            "[vehicle.rear]\nspring_rate_n_per_m = 16000.0\ndamping_n_s_per_m = 1400.0\n[road]",
        );
        let s = parse_in_scenarios(&t).unwrap();
        assert!(s.front_design.is_some() && s.rear_design.is_none());
        // Both kinds in [vehicle] is an error even when the axles override.
        let t = t.replace("[vehicle]\n", "[vehicle]\nspring_rate_n_per_m = 1.0\n");
        let m = parse_in_scenarios(&t).unwrap_err().to_string();
        assert!(
            m.contains(
                "vehicle.design = \"designs/paper-original.toml\": expected either the wheel rates"
            ),
            "{m}"
        );
    }
}
