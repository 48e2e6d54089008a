//! The domain ride setup: everything a ride run needs (model, vehicle,
//! per-axle corner data, road, speeds, steps, FRF settings), as plain data.
//! `config::scenario` builds it from a scenario file; `simulate` runs it.

use std::path::PathBuf;

use crate::road::RoadSpec;
use crate::vehicle::coupling::{CoilOver, CoilOverWheelRates};
use crate::vehicle::Vehicle;

/// Which ride model a scenario runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelKind {
    HalfCar,
    QuarterCar,
}

impl ModelKind {
    pub fn as_str(&self) -> &'static str {
        match self {
            ModelKind::HalfCar => "half-car",
            ModelKind::QuarterCar => "quarter-car",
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
        }
    }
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
