//! Road definitions as a scenario's `[road]` table gives them: the serde
//! form of [`RoadTable`] (the road kind with its parameters, and the grid
//! spacing) is the one grammar of that table.

use super::profile::{Profile, ProfileRoad};
use super::{
    iso8608_class_gd_n0_m3, require_finite, require_positive, BandLimitedWhiteNoiseRoad,
    HalfSineBump, Iso8608Road, ProfileGenerator, RoadError, Sine, Step, ISO8608_CLASSES,
};
use crate::field::FieldError;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

fn default_sample_time_s() -> f64 {
    0.01
}

/// The profile grid spacing (m) when `[road] spacing_m` is not given.
pub const DEFAULT_SPACING_M: f64 = 0.01;

fn default_spacing_m() -> f64 {
    DEFAULT_SPACING_M
}

/// A scenario's `[road]` table: the road, tagged by `kind`, and the grid
/// its profile is sampled on (the same in space at every speed).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RoadTable {
    #[serde(flatten)]
    pub spec: RoadSpec,
    /// Profile grid spacing dx (m), default [`DEFAULT_SPACING_M`].
    #[serde(default = "default_spacing_m")]
    pub spacing_m: f64,
    /// A full car's random road: `"isotropic"`, `"identical"` or
    /// `"independent"` tracks (CONVENTIONS §9; ISO 8608 only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub track_coherence: Option<String>,
    /// A full car's deterministic input: on `"both"` tracks, `"left"`,
    /// `"right"` or `"opposite"` (bump, step and sine only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub side: Option<String>,
}

impl RoadTable {
    /// The keys the table takes beside `kind` and the kind's own.
    pub const GRID_KEYS: [&'static str; 1] = ["spacing_m"];

    /// The full car's keys a road `kind` takes besides: `track_coherence`
    /// (ISO 8608), `side` (bump, step, sine).
    pub fn track_keys(kind: &str) -> &'static [&'static str] {
        match kind {
            "iso8608" => &["track_coherence"],
            "bump" | "step" | "sine" => &["side"],
            _ => &[],
        }
    }

    /// [`RoadSpec::validate_on_grid`] of the table's road and spacing.
    pub fn validate(&self) -> Result<(), RoadError> {
        self.spec.validate_on_grid(self.spacing_m)
    }
}

/// A road kind with its parameters (SI). Serde form: internally tagged by
/// `kind`, e.g. `kind = "iso8608"`, `class = "C"`; the kinds in the order
/// messages list them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", deny_unknown_fields)]
pub enum RoadSpec {
    /// ISO 8608 first-order road by class letter or by G_d(n0) (exactly one of the two).
    #[serde(rename = "iso8608")]
    Iso8608 {
        /// Class "A".."H".
        #[serde(default, skip_serializing_if = "Option::is_none")]
        class: Option<String>,
        /// G_d(n0) in m^3 (e.g. 256e-6 for class C).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        gd_n0_m3: Option<f64>,
    },
    /// The paper's band-limited white noise (P, Te) through the time-domain filter.
    #[serde(rename = "band-limited-white-noise")]
    BandLimitedWhiteNoise {
        /// Noise power P (two-sided PSD height, m^3); the paper's 256e-6.
        noise_power_m3: f64,
        /// Hold time Te (s), default 0.01.
        #[serde(default = "default_sample_time_s")]
        sample_time_s: f64,
    },
    /// Half-sine bump.
    #[serde(rename = "bump")]
    Bump {
        height_m: f64,
        length_m: f64,
        start_m: f64,
    },
    /// Sine of `amplitude_m` and `wavelength_m`, phase 0 at x = 0.
    #[serde(rename = "sine")]
    Sine { amplitude_m: f64, wavelength_m: f64 },
    /// Step of `height_m` at `start_m`.
    #[serde(rename = "step")]
    Step { height_m: f64, start_m: f64 },
    /// An ASAM OpenCRG surface file (`file` relative to the scenario's
    /// folder), driven along the track v = `lateral_offset_m` (+ left,
    /// default 0), the rear axle starting at u = `start_u_m` (default the
    /// file's first u). The grammar only: the scenario loader reads the
    /// file and hands the run a [`RoadSpec::Measured`] road.
    #[serde(rename = "opencrg")]
    OpenCrg {
        file: String,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        lateral_offset_m: Option<f64>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        start_u_m: Option<f64>,
    },
    /// A measured profile CSV (`distance_m`, `elevation_m` or
    /// `elevation_mm`; `file` relative to the scenario's folder), the rear
    /// axle starting at its first distance. The grammar only, as
    /// [`RoadSpec::OpenCrg`].
    #[serde(rename = "profile")]
    Profile { file: String },
    /// A road read from a file (an OpenCRG track or a profile CSV): the
    /// data the loader hands over for [`RoadSpec::OpenCrg`] and
    /// [`RoadSpec::Profile`]. Not a `kind` of the grammar.
    #[serde(skip)]
    Measured(MeasuredRoad),
}

/// A road read from a file, as data (CONVENTIONS §8): one wheel track's
/// profile and where the rear axle stands on it at t = 0 (u0); the front
/// axle stands at u0 + a + b.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredRoad {
    /// `"opencrg"` or `"profile"`: the kind it was read as.
    pub kind: &'static str,
    /// The file as the scenario names it (for messages and descriptions).
    pub file: String,
    /// The track's lateral position v (m, + left) on an OpenCRG surface.
    pub lateral_offset_m: Option<f64>,
    /// The track's elevation against distance u (m).
    pub profile: Arc<Profile>,
    /// u0: the rear axle's position at t = 0 (m).
    pub start_u_m: f64,
    /// A full car's wheel paths (CONVENTIONS §9), each placed on its side
    /// or at its lateral position; empty: every wheel reads `profile`.
    pub tracks: Vec<MeasuredTrack>,
}

/// Where a measured road's track lies, for the wheels that read it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TrackPlace {
    /// Under the left wheels (a profile CSV's `elevation_left_m`).
    Left,
    /// Under the right wheels.
    Right,
    /// At a lateral position y (m, + left, the car's): an OpenCRG track at
    /// v = lateral_offset_m + y.
    Lateral(f64),
}

/// One wheel path of a measured road.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredTrack {
    pub place: TrackPlace,
    pub profile: Arc<Profile>,
}

impl MeasuredRoad {
    /// The road key that names where the run starts, for messages.
    fn start_key(&self) -> &'static str {
        if self.kind == "opencrg" {
            "road.start_u_m"
        } else {
            "road.file"
        }
    }

    /// Checks that a run with axles `wheelbase_m` apart driving
    /// `distance_m` stays on the road: u0 >= the road's start and
    /// u0 + wheelbase + distance <= its end. The error states the road's
    /// length and the distance the run needs.
    pub fn check_run(
        &self,
        wheelbase_m: f64,
        distance_m: f64,
        what: &str,
    ) -> Result<(), FieldError> {
        let p = &self.profile;
        let u0 = self.start_u_m;
        let tol = 1e-9 * p.length_m().max(1.0);
        if !u0.is_finite() || u0 < p.start_m() - tol || u0 >= p.end_m() {
            return Err(FieldError::new(
                self.start_key(),
                u0.to_string(),
                format!(
                    "a start position on the road of {}: u from {} m to {} m",
                    self.file,
                    p.start_m(),
                    p.end_m()
                ),
            ));
        }
        let needed = wheelbase_m + distance_m;
        if u0 + needed > p.end_m() + tol {
            return Err(FieldError::new(
                "road.file",
                format!("{:?}", self.file),
                format!(
                    "a road long enough for the run: {what} needs {} m from u0 = {} m (the axles' {} m plus {} m driven), the road is {} m long (u from {} m to {} m, {} m left after u0)",
                    fmt_m(needed),
                    u0,
                    fmt_m(wheelbase_m),
                    fmt_m(distance_m),
                    fmt_m(p.length_m()),
                    p.start_m(),
                    p.end_m(),
                    fmt_m(p.end_m() - u0)
                ),
            ));
        }
        Ok(())
    }
}

/// A distance for messages, to the millimetre.
fn fmt_m(x: f64) -> String {
    let r = (x * 1000.0).round() / 1000.0;
    format!("{r}")
}

impl RoadSpec {
    /// ISO 8608 road of a class letter.
    pub fn iso_class(class: &str) -> Self {
        RoadSpec::Iso8608 {
            class: Some(class.to_string()),
            gd_n0_m3: None,
        }
    }

    /// The `kind` string as written in a scenario.
    pub fn kind(&self) -> &'static str {
        match self {
            RoadSpec::Iso8608 { .. } => "iso8608",
            RoadSpec::BandLimitedWhiteNoise { .. } => "band-limited-white-noise",
            RoadSpec::Bump { .. } => "bump",
            RoadSpec::Step { .. } => "step",
            RoadSpec::Sine { .. } => "sine",
            RoadSpec::OpenCrg { .. } => "opencrg",
            RoadSpec::Profile { .. } => "profile",
            RoadSpec::Measured(m) => m.kind,
        }
    }

    /// G_d(n0) (m^3) of an ISO 8608 road, validated.
    pub(crate) fn iso_gd_n0_m3(class: &Option<String>, gd: &Option<f64>) -> Result<f64, RoadError> {
        match (class, gd) {
            (Some(c), None) => iso8608_class_gd_n0_m3(c).ok_or_else(|| {
                RoadError::Field(FieldError::new(
                    "road.class",
                    format!("{c:?}"),
                    "an ISO 8608 class: one of A, B, C, D, E, F, G, H",
                ))
            }),
            (None, Some(g)) => require_positive("gd_n0_m3", *g),
            (Some(c), Some(g)) => Err(RoadError::Ambiguous(format!(
                "both class = \"{c}\" and gd_n0_m3 = {g} given for kind = \"iso8608\"; give exactly one"
            ))),
            (None, None) => Err(RoadError::Ambiguous(
                "kind = \"iso8608\" needs class (\"A\"..\"H\") or gd_n0_m3 (m^3, e.g. 256e-6)".into(),
            )),
        }
    }

    /// Checks a grid of `spacing_m` (> 0), then [`RoadSpec::validate`].
    pub fn validate_on_grid(&self, spacing_m: f64) -> Result<(), RoadError> {
        if !(spacing_m.is_finite() && spacing_m > 0.0) {
            return Err(super::invalid("spacing_m", spacing_m, "a spacing > 0 in m"));
        }
        self.validate()
    }

    /// Check every parameter (class known, values finite, lengths and powers > 0).
    pub fn validate(&self) -> Result<(), RoadError> {
        match self {
            RoadSpec::Iso8608 { class, gd_n0_m3 } => {
                Self::iso_gd_n0_m3(class, gd_n0_m3).map(|_| ())
            }
            RoadSpec::BandLimitedWhiteNoise {
                noise_power_m3,
                sample_time_s,
            } => {
                require_positive("noise_power_m3", *noise_power_m3)?;
                require_positive("sample_time_s", *sample_time_s)?;
                Ok(())
            }
            RoadSpec::Bump {
                height_m,
                length_m,
                start_m,
            } => {
                require_finite("height_m", *height_m)?;
                require_positive("length_m", *length_m)?;
                require_finite("start_m", *start_m)?;
                Ok(())
            }
            RoadSpec::Step { height_m, start_m } => {
                require_finite("height_m", *height_m)?;
                require_finite("start_m", *start_m)?;
                Ok(())
            }
            RoadSpec::Sine {
                amplitude_m,
                wavelength_m,
            } => {
                require_finite("amplitude_m", *amplitude_m)?;
                require_positive("wavelength_m", *wavelength_m)?;
                Ok(())
            }
            RoadSpec::OpenCrg { .. } | RoadSpec::Profile { .. } => Err(self.file_kind_error()),
            RoadSpec::Measured(m) => {
                require_finite("start_u_m", m.start_u_m)?;
                Ok(())
            }
        }
    }

    /// The plausibility of the road's size (the rule beside the parameter
    /// checks of [`RoadSpec::validate`]): `Err` for no road at all, `Ok`
    /// with warnings for an unusual one. Keys as in a scenario (`road.`):
    /// - `gd_n0_m3` above twice class H's (524288e-6 m^3, where H's band
    ///   ends) is refused, above class E's band (8192e-6) or 16 times below
    ///   class A's (1e-6) a warning (a class letter is taken as meant);
    /// - a measured road by its rms slope ([`Profile::check_plausible`]);
    /// - a sine or bump steeper than 1 (45 degrees) at its steepest, a step
    ///   higher than 0.3 m (a high kerb), a warning.
    pub fn check_plausible(&self) -> Result<Vec<FieldError>, FieldError> {
        let mut warnings = Vec::new();
        let h = ISO8608_CLASSES[ISO8608_CLASSES.len() - 1].1;
        match self {
            RoadSpec::Iso8608 {
                class: None,
                gd_n0_m3: Some(g),
            } => {
                let key = "road.gd_n0_m3";
                let classes =
                    "ISO 8608's classes run from A, 16e-6, to H, 262144e-6 m^3 (class C is 256e-6)";
                if *g > 2.0 * h {
                    return Err(FieldError::new(
                        key,
                        g.to_string(),
                        format!("a road: G_d(n0) at most {}e-6 m^3, where class H's band ends; {classes} (given in 1e-6 m^3?)", 2.0 * h * 1e6),
                    ));
                }
                if *g > 8192e-6 || *g < 1e-6 {
                    warnings.push(FieldError::new(
                        key,
                        g.to_string(),
                        format!("a road between 1e-6 and 8192e-6 m^3 (class E's band ends there); {classes}: is it meant?"),
                    ));
                }
            }
            RoadSpec::Measured(m) => match m.profile.check_plausible() {
                Err(why) => return Err(FieldError::new("road.file", format!("{:?}", m.file), why)),
                Ok(Some(why)) => {
                    warnings.push(FieldError::new("road.file", format!("{:?}", m.file), why))
                }
                Ok(None) => {}
            },
            RoadSpec::Sine {
                amplitude_m,
                wavelength_m,
            } => {
                let slope = 2.0 * std::f64::consts::PI * amplitude_m.abs() / wavelength_m;
                if slope > 1.0 {
                    warnings.push(FieldError::new(
                        "road.amplitude_m",
                        amplitude_m.to_string(),
                        format!("a road no steeper than 1 (45 degrees): this sine's steepest slope is 2 pi amplitude / wavelength = {} (amplitude in mm? m is asked)", crate::field::significant(slope)),
                    ));
                }
            }
            RoadSpec::Bump {
                height_m, length_m, ..
            } => {
                let slope = std::f64::consts::PI * height_m.abs() / (2.0 * length_m);
                if slope > 1.0 {
                    warnings.push(FieldError::new(
                        "road.height_m",
                        height_m.to_string(),
                        format!("a road no steeper than 1 (45 degrees): this half-sine bump's steepest slope is pi height / (2 length) = {} (height in mm? m is asked)", crate::field::significant(slope)),
                    ));
                }
            }
            RoadSpec::Step { height_m, .. } if height_m.abs() > 0.3 => {
                warnings.push(FieldError::new(
                    "road.height_m",
                    height_m.to_string(),
                    "a step no higher than 0.3 m (a high kerb; height in mm? m is asked)",
                ));
            }
            _ => {}
        }
        Ok(warnings)
    }

    /// A file kind used before its file was read.
    fn file_kind_error(&self) -> RoadError {
        RoadError::Ambiguous(format!(
            "kind = \"{}\" reads a file: load the scenario through its loader, which reads it",
            self.kind()
        ))
    }

    /// Whether the road is a random one (ISO 8608, band-limited noise) or
    /// read from a file, for which an ISO 8608 class fit means something;
    /// not for the deterministic bump, step and sine.
    pub fn is_random_or_measured(&self) -> bool {
        !matches!(
            self,
            RoadSpec::Bump { .. } | RoadSpec::Step { .. } | RoadSpec::Sine { .. }
        )
    }

    /// The generator the run reads through the axle delay line, whose
    /// grid index 0 is the front axle at t = 0: [`RoadSpec::generator`],
    /// except a measured road, which there stands at u0 + `wheelbase_m`
    /// (the rear axle at u0, CONVENTIONS §8).
    pub fn axle_generator(
        &self,
        speed_m_s: f64,
        spacing_m: f64,
        seed: u64,
        wheelbase_m: f64,
    ) -> Result<Box<dyn ProfileGenerator>, RoadError> {
        match self {
            RoadSpec::Measured(m) => {
                require_positive("spacing_m", spacing_m)?;
                require_finite("wheelbase_m", wheelbase_m)?;
                Ok(Box::new(ProfileRoad::new(
                    (*m.profile).clone(),
                    m.start_u_m + wheelbase_m,
                    spacing_m,
                )?))
            }
            _ => self.generator(speed_m_s, spacing_m, seed),
        }
    }

    /// The front wheel's road over a run, as the run reads it: the
    /// samples at x = 0, dx, .., `distance_m` (front axle positions) of
    /// [`RoadSpec::axle_generator`], started where the axle delay line
    /// starts it (ceil((a + b)/dx) + 1 samples behind x = 0), so a random
    /// road's samples are the very ones the run drove over.
    pub fn front_track(
        &self,
        speed_m_s: f64,
        spacing_m: f64,
        seed: u64,
        wheelbase_m: f64,
        distance_m: f64,
    ) -> Result<Vec<f64>, RoadError> {
        let mut g = self.axle_generator(speed_m_s, spacing_m, seed, wheelbase_m)?;
        let behind = (wheelbase_m / spacing_m).ceil() as i64 + 1;
        g.start_at_index(-behind);
        for _ in 0..behind {
            g.next_sample();
        }
        let n = (distance_m / spacing_m).floor() as usize + 1;
        Ok((0..n).map(|_| g.next_sample()).collect())
    }

    /// The generator of this road on a grid of `spacing_m`. `speed_m_s` is
    /// used only by the time-defined band-limited white noise (must be > 0
    /// there); the spatial roads are the same at every speed.
    pub fn generator(
        &self,
        speed_m_s: f64,
        spacing_m: f64,
        seed: u64,
    ) -> Result<Box<dyn ProfileGenerator>, RoadError> {
        self.validate()?;
        require_positive("spacing_m", spacing_m)?;
        Ok(match self {
            RoadSpec::Iso8608 { class, gd_n0_m3 } => Box::new(Iso8608Road::new(
                Self::iso_gd_n0_m3(class, gd_n0_m3)?,
                spacing_m,
                seed,
            )?),
            RoadSpec::BandLimitedWhiteNoise {
                noise_power_m3,
                sample_time_s,
            } => Box::new(BandLimitedWhiteNoiseRoad::new(
                speed_m_s,
                *noise_power_m3,
                *sample_time_s,
                spacing_m,
                seed,
            )?),
            RoadSpec::Bump {
                height_m,
                length_m,
                start_m,
            } => Box::new(HalfSineBump::new(
                *height_m, *length_m, *start_m, spacing_m,
            )?),
            RoadSpec::Step { height_m, start_m } => {
                Box::new(Step::new(*height_m, *start_m, spacing_m)?)
            }
            RoadSpec::Sine {
                amplitude_m,
                wavelength_m,
            } => Box::new(Sine::new(*amplitude_m, *wavelength_m, spacing_m)?),
            RoadSpec::OpenCrg { .. } | RoadSpec::Profile { .. } => {
                return Err(self.file_kind_error())
            }
            RoadSpec::Measured(m) => Box::new(ProfileRoad::new(
                (*m.profile).clone(),
                m.start_u_m,
                spacing_m,
            )?),
        })
    }
}
