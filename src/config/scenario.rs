//! Ride scenario files (TOML, SI units), read in two stages: the raw
//! grammar (module `raw`: which keys each table takes, the `[road]` table's
//! being [`crate::road::RoadTable`]), then the domain
//! [`crate::simulate::RideSetup`], whose own rules
//! ([`RideSetup::validate`]: the vehicle's, the step against the model's
//! fastest mode, the road's, the FRF settings, the run size) make a
//! scenario that loads runnable.
//!
//! Every error names the file, the key (with its table, e.g.
//! `vehicle.front.spring_rate_n_per_m`), the value found and what is
//! expected: the rules return a [`FieldError`], to which the loader adds
//! the file name.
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

mod full_car;
mod raw;
mod road;
#[cfg(test)]
mod tests;
mod vehicle;

use std::path::{Path, PathBuf};

use serde::de::DeserializeOwned;

use crate::config::files::InputFiles;
use crate::config::parse_toml;
use crate::config::InputError;
use crate::field::FieldError;
use crate::simulate::{DynamicsKind, FrfSettings, ModelKind, RideSetup};

use raw::{keys_of, RawFrf, RawScenario, Written};

/// A scenario that cannot be used, with where and why.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The OS error is part of the message, not chained as a source
    /// (which would print it twice).
    #[error("{file}: cannot read the scenario file: {error}")]
    Read { file: String, error: std::io::Error },
    /// A path that is not a regular file ("is a folder", "is a FIFO").
    #[error(transparent)]
    File(crate::io::IoError),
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
    #[error("{file}: {field}")]
    Invalid { file: String, field: FieldError },
    /// The design file an axle names cannot be used; `design_error` names
    /// the design file, the key and the value.
    #[error("{file}: {key} = {value}: {design_error}")]
    Design {
        file: String,
        key: String,
        value: String,
        design_error: Box<InputError>,
    },
    /// The road file `[road] file` names cannot be used; `error` names
    /// the road file and where in it.
    #[error("{file}: {key} = {value}: {error}")]
    RoadFile {
        file: String,
        key: String,
        value: String,
        error: String,
    },
}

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
    let text = crate::io::read_input_text(path).map_err(|e| match e {
        crate::io::IoError::Io { error, .. } => ScenarioError::Read {
            file: path.display().to_string(),
            error,
        },
        other => ScenarioError::File(other),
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
    parse_scenario_from(text, path, overrides, &InputFiles::none())
}

/// [`parse_scenario_with`] reading the design and road files it names
/// from `files` where held there (else from the disk): the Python API's
/// designs built in memory, and a scenario sent with its files to a
/// worker on another machine.
pub fn parse_scenario_from(
    text: &str,
    path: &Path,
    overrides: &DesignOverrides,
    files: &InputFiles,
) -> Result<RideSetup, ScenarioError> {
    let source = Source {
        file: path.display().to_string(),
        path,
        overrides,
        files,
    };
    let table: toml::Table = parse_toml(text).map_err(|(syntax, e)| ScenarioError::Syntax {
        file: source.file.clone(),
        message: format!(
            "{}: {}",
            syntax.at(),
            e.message().trim().replace('\n', "; ")
        ),
    })?;
    let raw: RawScenario = source.read_table(&toml::Value::Table(table), "")?;
    let setup = source.setup(raw)?;
    setup.validate().map_err(|field| source.field(field))?;
    Ok(setup)
}

/// `--front-design` / `--rear-design`: a design file replacing the one a
/// design-coupled axle names (paths as given, relative to the working
/// directory).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DesignOverrides {
    pub front: Option<PathBuf>,
    pub rear: Option<PathBuf>,
}

/// Where a scenario comes from: the file named in every error (its folder
/// resolves `design` keys) and the designs that replace the ones it names.
struct Source<'a> {
    file: String,
    path: &'a Path,
    overrides: &'a DesignOverrides,
    files: &'a InputFiles,
}

impl Source<'_> {
    fn field(&self, field: FieldError) -> ScenarioError {
        ScenarioError::Invalid {
            file: self.file.clone(),
            field,
        }
    }

    fn invalid(&self, key: &str, value: String, expected: &str) -> ScenarioError {
        self.field(FieldError::new(key, value, expected))
    }

    fn missing(&self, key: &str, expected: &str) -> ScenarioError {
        ScenarioError::Missing {
            file: self.file.clone(),
            key: key.to_string(),
            expected: expected.to_string(),
        }
    }

    /// Rejects any key of `table` (at key path `at`) not in `allowed`.
    fn allow(&self, table: &toml::Table, at: &str, allowed: &[&str]) -> Result<(), ScenarioError> {
        match table.keys().find(|k| !allowed.contains(&k.as_str())) {
            Some(k) => Err(ScenarioError::Unknown {
                file: self.file.clone(),
                key: path_of(at, k),
                expected: allowed.join(", "),
            }),
            None => Ok(()),
        }
    }

    /// `value` (the key `at`) as a table.
    fn as_table<'v>(
        &self,
        value: &'v toml::Value,
        at: &str,
    ) -> Result<&'v toml::Table, ScenarioError> {
        value
            .as_table()
            .ok_or_else(|| self.invalid(at, value.to_string(), &format!("a table [{at}]")))
    }

    /// `value` (the key `at`, "" for the top level) read as the grammar `T`.
    fn read_table<T: DeserializeOwned>(
        &self,
        value: &toml::Value,
        at: &str,
    ) -> Result<T, ScenarioError> {
        let table = self.as_table(value, at)?;
        self.allow(table, at, keys_of::<T>())?;
        T::deserialize(value.clone())
            .map_err(|e| self.invalid(at, value.to_string(), &e.to_string()))
    }

    /// The table `value` (the key `at`) read as the two grammars `A` and
    /// `B` that share it.
    fn read_split<A: DeserializeOwned, B: DeserializeOwned>(
        &self,
        value: &toml::Value,
        at: &str,
    ) -> Result<(A, B), ScenarioError> {
        let table = self.as_table(value, at)?;
        let (a_keys, b_keys) = (keys_of::<A>(), keys_of::<B>());
        let allowed: Vec<&str> = a_keys.iter().chain(b_keys).copied().collect();
        self.allow(table, at, &allowed)?;
        let part = |keys: &[&str]| {
            let part: toml::Table = table
                .iter()
                .filter(|(k, _)| keys.contains(&k.as_str()))
                .map(|(k, v)| (k.clone(), v.clone()))
                .collect();
            toml::Value::Table(part)
        };
        let invalid = |e: toml::de::Error| self.invalid(at, value.to_string(), &e.to_string());
        Ok((
            A::deserialize(part(a_keys)).map_err(invalid)?,
            B::deserialize(part(b_keys)).map_err(invalid)?,
        ))
    }

    fn number(
        &self,
        field: Option<&Written<f64>>,
        key: &str,
        expected: &str,
    ) -> Result<Option<f64>, ScenarioError> {
        match field {
            None => Ok(None),
            Some(w) => w.get().map(Some).ok_or_else(|| {
                self.invalid(key, w.value.to_string(), &format!("a number: {expected}"))
            }),
        }
    }

    /// A required number, finite and > 0.
    fn positive(
        &self,
        field: Option<&Written<f64>>,
        key: &str,
        expected: &str,
    ) -> Result<f64, ScenarioError> {
        let x = self
            .number(field, key, expected)?
            .ok_or_else(|| self.missing(key, expected))?;
        if x.is_finite() && x > 0.0 {
            Ok(x)
        } else {
            Err(self.invalid(key, x.to_string(), expected))
        }
    }

    fn string(
        &self,
        field: Option<&Written<String>>,
        key: &str,
        expected: &str,
    ) -> Result<String, ScenarioError> {
        let w = field.ok_or_else(|| self.missing(key, expected))?;
        w.get()
            .ok_or_else(|| self.invalid(key, w.value.to_string(), &format!("a string: {expected}")))
    }

    /// The domain setup of `raw`: every key read and typed, the designs
    /// of design-coupled axles loaded ([`RideSetup::validate`] follows).
    fn setup(&self, raw: RawScenario) -> Result<RideSetup, ScenarioError> {
        let name = self.string(
            raw.name.as_ref(),
            "name",
            "a scenario name (letters, digits, -, _, .)",
        )?;
        let model_name = self.string(raw.model.as_ref(), "model", ModelKind::EXPECTED)?;
        let model = ModelKind::from_name(&model_name)
            .ok_or_else(|| self.invalid("model", format!("{model_name:?}"), ModelKind::EXPECTED))?;
        let dynamics = match &raw.dynamics {
            None => DynamicsKind::Linear,
            Some(_) => {
                let name =
                    self.string(raw.dynamics.as_ref(), "dynamics", DynamicsKind::EXPECTED)?;
                DynamicsKind::from_name(&name).ok_or_else(|| {
                    self.invalid("dynamics", format!("{name:?}"), DynamicsKind::EXPECTED)
                })?
            }
        };
        let speeds_expected = "a list of speeds > 0 in km/h, e.g. [40.0, 80.0]";
        let speeds = raw
            .speeds_kmh
            .as_ref()
            .ok_or_else(|| self.missing("speeds_kmh", speeds_expected))?;
        let speeds_kmh = speeds
            .get()
            .filter(|v| !v.is_empty() && v.iter().all(|x| x.is_finite() && *x > 0.0))
            .ok_or_else(|| self.invalid("speeds_kmh", speeds.value.to_string(), speeds_expected))?;
        let duration_s =
            self.positive(raw.duration_s.as_ref(), "duration_s", "a duration > 0 in s")?;
        let step_s = self.positive(
            raw.step_s.as_ref(),
            "step_s",
            "a time step > 0 in s, e.g. 0.001",
        )?;
        let output_step_s = self.positive(
            raw.output_step_s.as_ref(),
            "output_step_s",
            "a time-history row interval > 0 in s",
        )?;
        let seed_expected = "a whole number >= 0 (the random road's seed)";
        let seed = raw
            .seed
            .as_ref()
            .ok_or_else(|| self.missing("seed", seed_expected))?;
        let seed = seed
            .get()
            .ok_or_else(|| self.invalid("seed", seed.value.to_string(), seed_expected))?;
        let vehicle = raw
            .vehicle
            .as_ref()
            .ok_or_else(|| self.missing("vehicle", "a [vehicle] table"))?;
        let (mut vehicle, front_design, rear_design, vehicle_keys) =
            self.vehicle(&vehicle.value, model, dynamics)?;
        if let Some(seat) = &raw.seat {
            match &mut vehicle {
                crate::vehicle::Vehicle::Full(car) => car.seat = Some(self.seat(&seat.value)?),
                _ => {
                    return Err(self.invalid(
                        "seat",
                        seat.value.to_string(),
                        &format!(
                            "no [seat] table for model = \"{}\": the seat (off the centre line, feeling roll) belongs to model = \"full-car\"",
                            model.as_str()
                        ),
                    ))
                }
            }
        }
        let road = raw
            .road
            .as_ref()
            .ok_or_else(|| self.missing("road", "a [road] table with kind = ..."))?;
        let road = self.road(&road.value)?;
        let road_tracks = self.road_tracks(&road, model)?;
        let lateral_m: Vec<f64> = vehicle
            .linear_model()
            .wheels
            .iter()
            .map(|w| w.lateral_m)
            .collect();
        let road_spec = self.resolve_road(road.spec, &lateral_m)?;
        let frf = raw.frf.as_ref().ok_or_else(|| {
            self.missing("frf", "a [frf] table with segment_s and max_frequency_hz")
        })?;
        let frf: RawFrf = self.read_table(&frf.value, "frf")?;
        let frf = FrfSettings {
            segment_s: self.positive(
                frf.segment_s.as_ref(),
                "frf.segment_s",
                "a Welch segment length > 0 in s, e.g. 20.0",
            )?,
            max_frequency_hz: self.positive(
                frf.max_frequency_hz.as_ref(),
                "frf.max_frequency_hz",
                "a frequency > 0 in Hz, e.g. 30.0",
            )?,
        };
        Ok(RideSetup {
            source: self.path.to_path_buf(),
            name,
            model,
            dynamics,
            vehicle,
            speeds_kmh,
            duration_s,
            step_s,
            output_step_s,
            seed,
            road: road_spec,
            road_tracks,
            road_spacing_m: road.spacing_m,
            frf,
            front_design,
            rear_design,
            vehicle_keys,
        })
    }
}

/// The design and road files a loaded scenario read (`path` is the
/// scenario's file, whose folder resolves the road's `file` key): each
/// design-coupled axle's design file, then a measured road's file.
pub fn input_files(setup: &RideSetup, path: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = [&setup.front_design, &setup.rear_design]
        .into_iter()
        .flatten()
        .map(|d| d.design_file.clone())
        .collect();
    if let crate::road::RoadSpec::Measured(m) = &setup.road {
        files.push(path.parent().unwrap_or(Path::new("")).join(&m.file));
    }
    files
}

/// The key path `at.k` (`k` at the top level).
fn path_of(at: &str, k: &str) -> String {
    if at.is_empty() {
        k.to_string()
    } else {
        format!("{at}.{k}")
    }
}
