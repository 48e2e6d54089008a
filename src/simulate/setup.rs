//! The domain ride setup: everything a ride run needs (model, vehicle,
//! per-axle corner data, road, speeds, steps, FRF settings), as plain data,
//! with the rules that make it runnable ([`RideSetup::validate`]).
//! `config::scenario` builds it from a scenario file; `simulate` runs it.

use std::path::PathBuf;

use crate::field::FieldError;
use crate::road::RoadSpec;
use crate::vehicle::coupling::{CoilOver, CoilOverWheelRates};
use crate::vehicle::Vehicle;

use super::significant;

/// km/h per m/s.
pub const KMH_PER_M_S: f64 = 3.6;

/// A setup's speed (km/h) in m/s: the one conversion of the ride code.
pub fn speed_m_s(speed_kmh: f64) -> f64 {
    speed_kmh / KMH_PER_M_S
}

/// The fastest speed a setup may run (km/h).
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

/// Which ride model a scenario runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelKind {
    HalfCar,
    QuarterCar,
}

impl ModelKind {
    /// The model names, as `model` gives them.
    pub const EXPECTED: &'static str = "\"half-car\" or \"quarter-car\"";

    pub fn as_str(&self) -> &'static str {
        match self {
            ModelKind::HalfCar => "half-car",
            ModelKind::QuarterCar => "quarter-car",
        }
    }

    pub fn from_name(name: &str) -> Option<ModelKind> {
        match name {
            "half-car" => Some(ModelKind::HalfCar),
            "quarter-car" => Some(ModelKind::QuarterCar),
            _ => None,
        }
    }
}

/// The Welch FRF estimate's settings (`[frf]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrfSettings {
    /// Welch segment length (s); the frequency resolution is 1 / segment_s.
    pub segment_s: f64,
    /// Highest frequency written to frf.csv and plotted.
    pub max_frequency_hz: f64,
}

impl FrfSettings {
    /// The band within the Nyquist frequency of `step_s`, at least 2
    /// frequency bins, a segment of at least 16 steps (keys within `[frf]`).
    pub fn validate(&self, step_s: f64) -> Result<(), FieldError> {
        let FrfSettings {
            segment_s,
            max_frequency_hz,
        } = *self;
        let nyquist = 0.5 / step_s;
        if max_frequency_hz > nyquist {
            return Err(FieldError::new(
                "max_frequency_hz",
                max_frequency_hz.to_string(),
                format!("<= {nyquist} Hz (half the sample rate 1/step_s)"),
            ));
        }
        if segment_s * max_frequency_hz < 2.0 {
            return Err(FieldError::new(
                "segment_s",
                segment_s.to_string(),
                format!(
                    ">= {} s: at least 2 frequency bins up to max_frequency_hz",
                    2.0 / max_frequency_hz
                ),
            ));
        }
        if (segment_s / step_s).round() < 16.0 {
            return Err(FieldError::new(
                "segment_s",
                segment_s.to_string(),
                format!(">= {} s (16 steps of step_s)", 16.0 * step_s),
            ));
        }
        Ok(())
    }
}

/// A validated ride setup (a scenario file, loaded).
#[derive(Debug, Clone, PartialEq)]
pub struct RideSetup {
    /// The file it was read from (for messages).
    pub source: PathBuf,
    /// Folder-safe name: letters, digits, `-`, `_`, `.`.
    pub name: String,
    pub model: ModelKind,
    pub vehicle: Vehicle,
    /// Speeds (km/h), each > 0, distinct folder names.
    pub speeds_kmh: Vec<f64>,
    pub duration_s: f64,
    pub step_s: f64,
    /// Time-history CSV row interval: a whole multiple of `step_s`.
    pub output_step_s: f64,
    pub seed: u64,
    pub road: RoadSpec,
    /// Road profile grid spacing (m), `[road] spacing_m`, default 0.01.
    pub road_spacing_m: f64,
    pub frf: FrfSettings,
    /// The front axle's design when its wheel rates come from one (the
    /// quarter car's one axle is the "front").
    pub front_design: Option<AxleDesign>,
    /// The rear axle's design when its wheel rates come from one.
    pub rear_design: Option<AxleDesign>,
}

impl RideSetup {
    /// Checks the setup is runnable: a folder-safe name, speeds up to
    /// [`MAX_SPEED_KMH`] with distinct folders, a valid vehicle, a step that
    /// resolves its fastest mode, whole steps per duration and history row,
    /// a valid road that generates at every speed, the FRF settings, and a
    /// run of bounded size. The error names the key as a scenario file does.
    pub fn validate(&self) -> Result<(), FieldError> {
        check_name(&self.name)?;
        self.check_speeds()?;
        self.vehicle.validate().map_err(|e| e.within("vehicle"))?;
        super::check_step_s(&self.vehicle, self.step_s)?;
        self.check_steps()?;
        self.road
            .validate_on_grid(self.road_spacing_m)
            .map_err(|e| e.into_field_error(self.road.kind()))?;
        for &v in &self.speeds_kmh {
            self.road
                .generator(speed_m_s(v), self.road_spacing_m, self.seed)
                .map_err(|e| {
                    FieldError::new(
                        "road",
                        self.road.kind(),
                        format!("a usable road at {v} km/h: {e}"),
                    )
                })?;
        }
        self.check_road_length()?;
        self.frf
            .validate(self.step_s)
            .map_err(|e| e.within("frf"))?;
        if self.duration_s + 0.5 * self.step_s < self.frf.segment_s {
            return Err(FieldError::new(
                "duration_s",
                self.duration_s.to_string(),
                format!(
                    ">= frf.segment_s = {} s (one Welch segment for the FRF estimate)",
                    self.frf.segment_s
                ),
            ));
        }
        self.check_run_size()
    }

    fn check_speeds(&self) -> Result<(), FieldError> {
        let speeds = &self.speeds_kmh;
        let invalid =
            |expected: String| FieldError::new("speeds_kmh", format!("{speeds:?}"), expected);
        if let Some(&v) = speeds.iter().find(|&&v| v > MAX_SPEED_KMH) {
            return Err(invalid(format!(
                "speeds up to {MAX_SPEED_KMH} km/h ({v} is not)"
            )));
        }
        let mut folders: Vec<String> = Vec::new();
        for &v in speeds {
            let f = speed_folder_name(v);
            if folders.contains(&f) {
                return Err(invalid(format!(
                    "distinct speeds (two give the output folder name '{f}')"
                )));
            }
            folders.push(f);
        }
        Ok(())
    }

    /// A road read from a file is long enough for the run at its fastest
    /// speed: the rear axle at u0, the front at u0 + a + b, then v T
    /// driven (CONVENTIONS §8).
    fn check_road_length(&self) -> Result<(), FieldError> {
        let RoadSpec::Measured(m) = &self.road else {
            return Ok(());
        };
        let wheelbase_m = self.vehicle.wheelbase_m().unwrap_or(0.0);
        let v_max = self.speeds_kmh.iter().copied().fold(0.0, f64::max);
        let driven = speed_m_s(v_max) * self.duration_s;
        m.check_run(
            wheelbase_m,
            driven,
            &format!("the run at {v_max} km/h for {} s", self.duration_s),
        )
    }

    /// The duration and the history row interval are whole steps.
    fn check_steps(&self) -> Result<(), FieldError> {
        let (duration_s, step_s, output_step_s) =
            (self.duration_s, self.step_s, self.output_step_s);
        if !is_multiple(duration_s, step_s) {
            return Err(FieldError::new(
                "duration_s",
                duration_s.to_string(),
                format!("a whole multiple of step_s = {step_s}"),
            ));
        }
        if output_step_s > duration_s {
            return Err(FieldError::new(
                "output_step_s",
                output_step_s.to_string(),
                format!("<= duration_s = {duration_s} s"),
            ));
        }
        if !is_multiple(output_step_s, step_s) {
            return Err(FieldError::new(
                "output_step_s",
                output_step_s.to_string(),
                format!("a whole multiple of step_s = {step_s} (>= step_s)"),
            ));
        }
        Ok(())
    }

    /// Rejects a run that would not end in reasonable time or would fill the
    /// disk or memory (the `MAX_*` limits), naming the key to change.
    fn check_run_size(&self) -> Result<(), FieldError> {
        let (duration_s, step_s, output_step_s) =
            (self.duration_s, self.step_s, self.output_step_s);
        let steps = duration_s / step_s;
        if steps > MAX_STEPS_PER_SPEED {
            return Err(FieldError::new(
                "duration_s",
                duration_s.to_string(),
                format!(
                    "at most {MAX_STEPS_PER_SPEED:e} steps of step_s = {step_s} s per speed ({} asked)",
                    significant(steps)
                ),
            ));
        }
        let rows = duration_s / output_step_s;
        if rows > MAX_HISTORY_ROWS_PER_SPEED {
            return Err(FieldError::new(
                "output_step_s",
                output_step_s.to_string(),
                format!(
                    ">= {} s: at most {MAX_HISTORY_ROWS_PER_SPEED:e} time-history rows per speed (about 4 GB); {} asked",
                    significant(duration_s / MAX_HISTORY_ROWS_PER_SPEED),
                    significant(rows)
                ),
            ));
        }
        let segment_s = self.frf.segment_s;
        if segment_s / step_s > MAX_SEGMENT_SAMPLES {
            return Err(FieldError::new(
                "frf.segment_s",
                segment_s.to_string(),
                format!(
                    "<= {} s: at most {MAX_SEGMENT_SAMPLES} samples of step_s per Welch segment",
                    significant(MAX_SEGMENT_SAMPLES * step_s)
                ),
            ));
        }
        let wheelbase_m = self.vehicle.wheelbase_m().unwrap_or(0.0);
        let spacing_m = self.road_spacing_m;
        if wheelbase_m / spacing_m > MAX_DELAY_SAMPLES {
            return Err(FieldError::new(
                "road.spacing_m",
                spacing_m.to_string(),
                format!(
                    ">= {} m: at most {MAX_DELAY_SAMPLES:e} road samples between the axles ({wheelbase_m} m)",
                    significant(wheelbase_m / MAX_DELAY_SAMPLES)
                ),
            ));
        }
        if let RoadSpec::BandLimitedWhiteNoise { sample_time_s, .. } = self.road {
            for &v in &self.speeds_kmh {
                let held = wheelbase_m / speed_m_s(v) / sample_time_s;
                if held > MAX_DELAY_SAMPLES {
                    return Err(FieldError::new(
                        "speeds_kmh",
                        format!("{:?}", self.speeds_kmh),
                        format!(
                            "speeds of at least {} km/h on the band-limited road: tau / sample_time_s = {} held values behind the rear wheel, at most {MAX_DELAY_SAMPLES:e}",
                            significant(KMH_PER_M_S * wheelbase_m / (MAX_DELAY_SAMPLES * sample_time_s)),
                            significant(held)
                        ),
                    ));
                }
            }
        }
        Ok(())
    }

    /// Number of simulation steps: duration_s / step_s.
    pub fn steps(&self) -> usize {
        (self.duration_s / self.step_s).round() as usize
    }

    /// Steps per time-history row: output_step_s / step_s.
    pub fn output_every(&self) -> usize {
        ((self.output_step_s / self.step_s).round() as usize).max(1)
    }

    /// Welch segment length in samples of step_s.
    pub fn segment_len(&self) -> usize {
        (self.frf.segment_s / self.step_s).round() as usize
    }

    /// A human-readable road description, e.g. `ISO 8608 class C`.
    pub fn road_description(&self) -> String {
        match &self.road {
            RoadSpec::Iso8608 {
                class: Some(c),
                gd_n0_m3: _,
            } => format!("ISO 8608 class {c}"),
            RoadSpec::Iso8608 {
                class: None,
                gd_n0_m3: Some(g),
            } => format!("ISO 8608 G_d(n0) = {g} m^3"),
            RoadSpec::Iso8608 { .. } => "ISO 8608".to_string(),
            RoadSpec::BandLimitedWhiteNoise {
                noise_power_m3,
                sample_time_s,
            } => format!("band-limited white noise P = {noise_power_m3}, Te = {sample_time_s} s"),
            RoadSpec::Bump {
                height_m, length_m, ..
            } => format!("half-sine bump {height_m} m x {length_m} m"),
            RoadSpec::Step { height_m, .. } => format!("step {height_m} m"),
            RoadSpec::Sine {
                amplitude_m,
                wavelength_m,
            } => format!("sine {amplitude_m} m, wavelength {wavelength_m} m"),
            RoadSpec::OpenCrg { file, .. } => format!("OpenCRG {file}"),
            RoadSpec::Profile { file } => format!("profile {file}"),
            RoadSpec::Measured(m) => match m.lateral_offset_m {
                Some(v) => format!("OpenCRG {} at v = {v} m", m.file),
                None => format!("profile {}", m.file),
            },
        }
    }
}

/// A name usable as a folder: letters, digits, `-`, `_`, `.`, not starting
/// with `.` (the run writes below `results/<name>`).
fn check_name(name: &str) -> Result<(), FieldError> {
    if name.is_empty()
        || name.starts_with('.')
        || !name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c))
    {
        return Err(FieldError::new(
            "name",
            format!("{name:?}"),
            "a folder-safe name: letters, digits, '-', '_', '.' (not starting with '.')",
        ));
    }
    Ok(())
}

/// `value` is a whole multiple (>= 1) of `step` within rounding.
fn is_multiple(value: f64, step: f64) -> bool {
    let n = (value / step).round();
    n >= 1.0 && (n * step - value).abs() <= 1e-9 * value.max(step)
}

/// The output folder name of a speed: `40kmh`, `42.5kmh`.
pub fn speed_folder_name(speed_kmh: f64) -> String {
    if (speed_kmh - speed_kmh.round()).abs() < 1e-9 {
        format!("{}kmh", speed_kmh.round() as i64)
    } else {
        format!("{speed_kmh}kmh")
    }
}

/// An axle whose wheel rates come from a design's kinematics: the
/// coupling of the ride model to the kinematic module.
#[derive(Debug, Clone, PartialEq)]
pub struct AxleDesign {
    /// The design file as read (scenario folder joined with `design`, or
    /// the `--front-design` / `--rear-design` path).
    pub design_file: PathBuf,
    /// The design's `name`.
    pub design_name: String,
    /// The coil-over's own rates.
    pub coil: CoilOver,
    /// Motion ratio and the wheel rates k_coil MR^2, c_damper MR^2.
    pub rates: CoilOverWheelRates,
}
