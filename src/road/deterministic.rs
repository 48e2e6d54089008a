//! Deterministic road shapes for tests and studies (CONVENTIONS §5).
//! Each is anchored in space: sample k is q at x = (i0 + k) dx.

use super::{require_finite, require_positive, ProfileGenerator, RoadError};
use std::f64::consts::PI;

/// Grid position counter shared by the deterministic shapes.
#[derive(Debug, Clone, Copy)]
struct Grid {
    spacing_m: f64,
    index: i64,
}

impl Grid {
    fn new(spacing_m: f64) -> Result<Self, RoadError> {
        Ok(Self {
            spacing_m: require_positive("spacing_m", spacing_m)?,
            index: 0,
        })
    }
    /// x of the current sample, then step on. x = index * dx (no drift).
    fn advance(&mut self) -> f64 {
        let x = self.index as f64 * self.spacing_m;
        self.index += 1;
        x
    }
}

/// A deterministic profile is its `height_at(x)` sampled on a [`Grid`].
macro_rules! sampled_profile {
    ($($t:ty),+) => {$(
        impl ProfileGenerator for $t {
            fn spacing_m(&self) -> f64 {
                self.grid.spacing_m
            }
            fn next_sample(&mut self) -> f64 {
                let x = self.grid.advance();
                self.height_at(x)
            }
            fn start_at_index(&mut self, first_index: i64) {
                self.grid.index = first_index;
            }
        }
    )+};
}

sampled_profile!(HalfSineBump, Step, Sine);

/// Half-sine bump: q = h sin(pi (x - x0) / l) for x0 <= x <= x0 + l, 0 elsewhere.
#[derive(Debug, Clone)]
pub struct HalfSineBump {
    /// Peak height h (m); negative for a pothole.
    pub height_m: f64,
    /// Length l along the road (m).
    pub length_m: f64,
    /// Start x0 (m).
    pub start_m: f64,
    grid: Grid,
}

impl HalfSineBump {
    /// Bump of `height_m` and `length_m` starting at `start_m`, sampled every `spacing_m`.
    pub fn new(
        height_m: f64,
        length_m: f64,
        start_m: f64,
        spacing_m: f64,
    ) -> Result<Self, RoadError> {
        Ok(Self {
            height_m: require_finite("height_m", height_m)?,
            length_m: require_positive("length_m", length_m)?,
            start_m: require_finite("start_m", start_m)?,
            grid: Grid::new(spacing_m)?,
        })
    }

    /// q(x) (m).
    pub fn height_at(&self, x_m: f64) -> f64 {
        let xi = x_m - self.start_m;
        if (0.0..=self.length_m).contains(&xi) {
            self.height_m * (PI * xi / self.length_m).sin()
        } else {
            0.0
        }
    }
}

/// Step: q = h for x >= x0, 0 before.
#[derive(Debug, Clone)]
pub struct Step {
    /// Step height h (m).
    pub height_m: f64,
    /// Position x0 of the step (m).
    pub start_m: f64,
    grid: Grid,
}

impl Step {
    /// Step of `height_m` at `start_m`, sampled every `spacing_m`.
    pub fn new(height_m: f64, start_m: f64, spacing_m: f64) -> Result<Self, RoadError> {
        Ok(Self {
            height_m: require_finite("height_m", height_m)?,
            start_m: require_finite("start_m", start_m)?,
            grid: Grid::new(spacing_m)?,
        })
    }

    /// q(x) (m).
    pub fn height_at(&self, x_m: f64) -> f64 {
        if x_m >= self.start_m {
            self.height_m
        } else {
            0.0
        }
    }
}

/// Sine road: q = A sin(2 pi x / lambda), phase 0 at x = 0. At speed v it
/// excites the frequency v / lambda.
#[derive(Debug, Clone)]
pub struct Sine {
    /// Amplitude A (m).
    pub amplitude_m: f64,
    /// Wavelength lambda (m).
    pub wavelength_m: f64,
    grid: Grid,
}

impl Sine {
    /// Sine of `amplitude_m` and `wavelength_m`, sampled every `spacing_m`.
    pub fn new(amplitude_m: f64, wavelength_m: f64, spacing_m: f64) -> Result<Self, RoadError> {
        Ok(Self {
            amplitude_m: require_finite("amplitude_m", amplitude_m)?,
            wavelength_m: require_positive("wavelength_m", wavelength_m)?,
            grid: Grid::new(spacing_m)?,
        })
    }

    /// q(x) (m).
    pub fn height_at(&self, x_m: f64) -> f64 {
        self.amplitude_m * (2.0 * PI * x_m / self.wavelength_m).sin()
    }
}
