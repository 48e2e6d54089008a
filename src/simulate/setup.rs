//! The domain ride setup: everything a ride run needs (model, vehicle,
//! per-axle corner data, road, speeds, steps, FRF settings), as plain data,
//! with the rules that make it runnable ([`RideSetup::validate`]).
//! `config::scenario` builds it from a scenario file; `simulate` runs it.

use std::path::PathBuf;

use crate::field::FieldError;
use crate::kinematics::Axle;
use crate::road::{RoadSpec, RoadTracks};
use crate::vehicle::nonlinear::NonlinearModel;
use crate::vehicle::{Channel, Vehicle, VehicleKeys};

use super::coupled::{self, AxleDesign};

use super::significant;

pub use crate::road::{speed_m_s, KMH_PER_M_S};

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
/// Road samples required per period of the model's fastest mode at each
/// speed (`road.spacing_m <= v / (k f_fast)`): 10, as the step rule asks
/// of time steps, so that a mode sees its input as a curve, not a
/// staircase (the default 0.01 m grid allows 4 km/h on the paper car,
/// whose fastest mode is the 10.91 Hz wheel hop).
pub const ROAD_SAMPLES_PER_FASTEST_PERIOD: f64 = 10.0;

/// Which ride model a scenario runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelKind {
    HalfCar,
    QuarterCar,
    /// The 7-DOF full car (CONVENTIONS §9).
    FullCar,
}

impl ModelKind {
    /// The model names, as `model` gives them.
    pub const EXPECTED: &'static str = "\"half-car\", \"quarter-car\" or \"full-car\"";

    pub fn as_str(&self) -> &'static str {
        match self {
            ModelKind::HalfCar => "half-car",
            ModelKind::QuarterCar => "quarter-car",
            ModelKind::FullCar => "full-car",
        }
    }

    pub fn from_name(name: &str) -> Option<ModelKind> {
        match name {
            "half-car" => Some(ModelKind::HalfCar),
            "quarter-car" => Some(ModelKind::QuarterCar),
            "full-car" => Some(ModelKind::FullCar),
            _ => None,
        }
    }
}

/// How a run integrates the ride (`dynamics`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DynamicsKind {
    /// The linear model about static equilibrium, stepped exactly.
    #[default]
    Linear,
    /// The nonlinear model through the kinematics (CONVENTIONS §7), RK4.
    Nonlinear,
}

impl DynamicsKind {
    pub const EXPECTED: &'static str = "\"linear\" (default) or \"nonlinear\"";
    pub fn as_str(&self) -> &'static str {
        match self {
            DynamicsKind::Linear => "linear",
            DynamicsKind::Nonlinear => "nonlinear",
        }
    }
    pub fn from_name(name: &str) -> Option<DynamicsKind> {
        match name {
            "linear" => Some(DynamicsKind::Linear),
            "nonlinear" => Some(DynamicsKind::Nonlinear),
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
                format!(
                    "<= {} Hz (half the sample rate 1/step_s)",
                    significant(nyquist)
                ),
            ));
        }
        if segment_s * max_frequency_hz < 2.0 {
            return Err(FieldError::new(
                "segment_s",
                segment_s.to_string(),
                format!(
                    ">= {} s: at least 2 frequency bins up to max_frequency_hz",
                    significant(2.0 / max_frequency_hz)
                ),
            ));
        }
        if (segment_s / step_s).round() < 16.0 {
            return Err(FieldError::new(
                "segment_s",
                segment_s.to_string(),
                format!(">= {} s (16 steps of step_s)", significant(16.0 * step_s)),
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
    /// Linear (exact stepper) or nonlinear (through the kinematics).
    pub dynamics: DynamicsKind,
    /// The linear model's vehicle: for a design-coupled axle, the wheel
    /// rates linearized at the design position (CONVENTIONS §7).
    pub vehicle: Vehicle,
    /// Speeds (km/h), each > 0, distinct folder names.
    pub speeds_kmh: Vec<f64>,
    pub duration_s: f64,
    pub step_s: f64,
    /// Time-history CSV row interval: a whole multiple of `step_s`.
    pub output_step_s: f64,
    pub seed: u64,
    pub road: RoadSpec,
    /// How the road is laid under a full car's wheel paths (`[road]
    /// track_coherence`, `side`); a quarter or half car reads one track.
    pub road_tracks: RoadTracks,
    /// Road profile grid spacing (m), `[road] spacing_m`, default 0.01.
    pub road_spacing_m: f64,
    pub frf: FrfSettings,
    /// The front axle's design when its wheel rates come from one (the
    /// quarter car's one axle is the "front").
    pub front_design: Option<AxleDesign>,
    /// The rear axle's design when its wheel rates come from one.
    pub rear_design: Option<AxleDesign>,
    /// Where the scenario gives each vehicle value (for the plausibility
    /// messages, [`Vehicle::check_plausible`]).
    pub vehicle_keys: VehicleKeys,
}

impl RideSetup {
    /// Checks the setup is runnable: a folder-safe name, speeds up to
    /// [`MAX_SPEED_KMH`] with distinct folders, a valid and physically
    /// possible vehicle and road (the plausibility rules, before the step
    /// rule, so a slip is named by its key), a step that
    /// resolves its fastest mode, whole steps per duration and history row,
    /// a valid road that generates at every speed, the FRF settings, and a
    /// run of bounded size. The error names the key as a scenario file does.
    pub fn validate(&self) -> Result<(), FieldError> {
        check_name(&self.name)?;
        self.check_speeds()?;
        self.vehicle.validate().map_err(|e| e.within("vehicle"))?;
        self.vehicle.check_plausible(&self.vehicle_keys)?;
        self.road.check_plausible()?;
        super::check_step_s(&self.stiffest_vehicle()?, self.step_s)?;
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
        self.check_run_size()?;
        self.check_meaningful()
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

    /// The model's fastest mode (Hz), the step rule's: the largest
    /// |eigenvalue| of the linear model over 2 pi; for the paper half car
    /// the wheel hop, 10.91 Hz (the uncoupled sqrt((k_s + k_t) / m_u) / 2 pi
    /// is 11.13 Hz).
    fn fastest_mode_hz(&self) -> Option<f64> {
        let ss = crate::vehicle::StateSpace::from_model(&self.vehicle.linear_model())?;
        Some(ss.fastest_mode_rad_s() / (2.0 * std::f64::consts::PI))
    }

    /// The grid spacing the road must have at least at `speed_kmh`:
    /// [`ROAD_SAMPLES_PER_FASTEST_PERIOD`] road samples per period of the
    /// model's fastest mode, dx <= v / (k f_fast); `None` if the model has
    /// no mode.
    pub fn max_road_spacing_m(&self, speed_kmh: f64) -> Option<f64> {
        let f = self.fastest_mode_hz()?;
        (f > 0.0).then(|| speed_m_s(speed_kmh) / (ROAD_SAMPLES_PER_FASTEST_PERIOD * f))
    }

    /// Refuses runs whose numbers could not mean anything: a road grid too
    /// coarse for the model at a speed (the road is a staircase the
    /// vehicle's fastest mode sees as flat), an axle delay tau = (a+b)/v
    /// longer than the run (the rear wheel never meets the front wheel's
    /// road), and a bump or step the front wheel never meets during the run
    /// (all outputs would be zero).
    fn check_meaningful(&self) -> Result<(), FieldError> {
        let speeds = || format!("{:?}", self.speeds_kmh);
        for &v in &self.speeds_kmh {
            if let Some(tau) = self.vehicle.delay_s(speed_m_s(v)) {
                if tau > self.duration_s {
                    let wheelbase = self.vehicle.wheelbase_m().unwrap_or(0.0);
                    return Err(FieldError::new(
                        "speeds_kmh",
                        speeds(),
                        format!(
                            "speeds whose axle delay tau = (a+b)/v is at most duration_s = {} s, i.e. >= {} km/h ({v} km/h gives tau = {} s)",
                            self.duration_s,
                            significant(KMH_PER_M_S * wheelbase / self.duration_s),
                            significant(tau)
                        ),
                    ));
                }
            }
            if let Some(max) = self.max_road_spacing_m(v) {
                if self.road_spacing_m > max {
                    return Err(FieldError::new(
                        "road.spacing_m",
                        self.road_spacing_m.to_string(),
                        format!(
                            "<= {} m at {v} km/h: at least {ROAD_SAMPLES_PER_FASTEST_PERIOD} road samples per period of the model's fastest mode ({} Hz), dx <= v / ({ROAD_SAMPLES_PER_FASTEST_PERIOD} f)",
                            significant(max),
                            significant(self.fastest_mode_hz().unwrap_or(0.0))
                        ),
                    ));
                }
            }
        }
        if let Some((start, end)) = self.deterministic_span_m() {
            let slowest = self
                .speeds_kmh
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min);
            let reach = speed_m_s(slowest) * self.duration_s;
            if start >= reach {
                return Err(FieldError::new(
                    "road.start_m",
                    start.to_string(),
                    format!(
                        "< {} m: the front wheel covers v duration_s = {} m at {slowest} km/h, so the input would never be met",
                        significant(reach),
                        significant(reach)
                    ),
                ));
            }
            if end <= 0.0 {
                return Err(FieldError::new(
                    "road.start_m",
                    start.to_string(),
                    "an input ahead of the front wheel's start (x = 0): this one lies wholly behind it, so it would never be met",
                ));
            }
        }
        Ok(())
    }

    /// Where a bump or step lies on the road, (start, end) in m (a step
    /// ends at its start); `None` for a random or periodic road.
    fn deterministic_span_m(&self) -> Option<(f64, f64)> {
        match self.road {
            RoadSpec::Bump {
                start_m, length_m, ..
            } => Some((start_m, start_m + length_m)),
            RoadSpec::Step { start_m, .. } => Some((start_m, start_m)),
            _ => None,
        }
    }

    /// What is merely odd about a valid setup, one sentence each (the cli
    /// prints them as `warning: ...`): unusual vehicle and road values
    /// ([`Vehicle::check_plausible`], [`RoadSpec::check_plausible`]), a bump or step the rear wheel never
    /// meets at some speed, a step the front wheel starts on (it is part of
    /// the initial equilibrium), a bump covered by fewer than 4 road
    /// samples, and a road grid too coarse for the FRF band (above
    /// v / (2 dx) the road holds nothing, so the estimate there is noise).
    pub fn warnings(&self) -> Vec<String> {
        let mut out: Vec<String> = self
            .vehicle
            .check_plausible(&self.vehicle_keys)
            .unwrap_or_default()
            .into_iter()
            .chain(self.road.check_plausible().unwrap_or_default())
            .map(|w| w.to_string())
            .collect();
        let dx = self.road_spacing_m;
        if let Some((start, _)) = self.deterministic_span_m() {
            if start <= 0.0 && matches!(self.road, RoadSpec::Step { .. }) {
                out.push(format!(
                    "road.start_m = {start}: the front wheel starts on the step, which the run takes as its initial equilibrium (no response)"
                ));
            }
            if let Some(l) = self.vehicle.wheelbase_m() {
                for &v in &self.speeds_kmh {
                    let reach = speed_m_s(v) * self.duration_s - l;
                    if start >= reach {
                        out.push(format!(
                            "at {v} km/h the rear wheel never reaches the input at road.start_m = {start} (it covers {} m of road in duration_s)",
                            significant(reach.max(0.0))
                        ));
                    }
                }
            }
        }
        if let RoadSpec::Measured(m) = &self.road {
            if self.model == ModelKind::FullCar && m.kind == "profile" && m.tracks.is_empty() {
                out.push(format!(
                    "road.file = {:?} has one track (elevation_m): it drives both sides of the full car, which then does not roll from the road (give elevation_left_m and elevation_right_m for two wheel paths)",
                    m.file
                ));
            }
        }
        if let RoadSpec::Bump { length_m, .. } = self.road {
            if length_m < 4.0 * dx {
                out.push(format!(
                    "road.length_m = {length_m}: the bump spans fewer than 4 samples of road.spacing_m = {dx} m, so its shape is lost"
                ));
            }
        }
        for &v in &self.speeds_kmh {
            let f_road = speed_m_s(v) / (2.0 * dx);
            if f_road < self.frf.max_frequency_hz {
                out.push(format!(
                    "at {v} km/h the road grid (spacing_m = {dx} m) holds no input above v / (2 dx) = {} Hz, below frf.max_frequency_hz = {} Hz: the FRF above it is noise",
                    significant(f_road),
                    self.frf.max_frequency_hz
                ));
            }
        }
        out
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

/// A name usable as a folder (the run writes below `results/<name>`).
fn check_name(name: &str) -> Result<(), FieldError> {
    crate::field::check_folder_name("name", name)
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

impl RideSetup {
    /// The outputs of a run, in the time-history order: the linear model's,
    /// or the nonlinear model's (with the corners' and the tyre loads).
    pub fn output_channels(&self) -> Vec<Channel> {
        match (self.dynamics, self.nonlinear_model()) {
            (DynamicsKind::Nonlinear, Ok(m)) => m.channels().to_vec(),
            _ => self.vehicle.linear_model().channels,
        }
    }

    /// The design of `axle`, if coupled.
    pub fn axle_design(&self, axle: Axle) -> Option<&AxleDesign> {
        match axle {
            Axle::Front => self.front_design.as_ref(),
            Axle::Rear => self.rear_design.as_ref(),
        }
    }

    /// The static sprung load W of each axle (N), front first.
    pub fn static_sprung_loads_n(&self) -> Vec<f64> {
        self.vehicle.static_sprung_loads_n()
    }

    /// The nonlinear model of this setup ([`coupled::nonlinear_model`]).
    pub fn nonlinear_model(&self) -> Result<NonlinearModel, FieldError> {
        coupled::nonlinear_model(
            &self.vehicle,
            self.front_design.as_ref(),
            self.rear_design.as_ref(),
        )
    }

    /// The vehicle whose fastest mode the step rule checks: the linear one,
    /// or for a nonlinear run its stiffest ([`coupled::stiffest_vehicle`]).
    pub fn stiffest_vehicle(&self) -> Result<Vehicle, FieldError> {
        match self.dynamics {
            DynamicsKind::Linear => Ok(self.vehicle),
            DynamicsKind::Nonlinear => Ok(coupled::stiffest_vehicle(
                &self.vehicle,
                &self.nonlinear_model()?,
            )),
        }
    }
}
