//! Road definitions as a scenario's `[road]` table gives them: the serde
//! form of [`RoadTable`] (the road kind with its parameters, and the grid
//! spacing) is the one grammar of that table.

use super::{
    iso8608_class_gd_n0_m3, require_finite, require_positive, BandLimitedWhiteNoiseRoad,
    HalfSineBump, Iso8608Road, ProfileGenerator, RoadError, Sine, Step,
};
use crate::field::FieldError;
use serde::{Deserialize, Serialize};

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
}

impl RoadTable {
    /// The keys the table takes beside `kind` and the kind's own.
    pub const GRID_KEYS: [&'static str; 1] = ["spacing_m"];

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
        }
    }

    /// G_d(n0) (m^3) of an ISO 8608 road, validated.
    fn iso_gd_n0_m3(class: &Option<String>, gd: &Option<f64>) -> Result<f64, RoadError> {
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
        }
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
        })
    }
}
