//! Road profiles q(x) in space (CONVENTIONS §5), generated lazily and
//! streamed sample by sample, and the front/rear axle delay line
//! (CONVENTIONS §4).
//!
//! A road is never held whole in memory: a [`ProfileGenerator`] yields
//! q at the grid points x_k = k * spacing (k = start index, start + 1, ...),
//! and [`AxleInputs`] keeps only the wheelbase's worth of samples in a ring
//! buffer so the rear wheel reads the profile a + b behind the front one.

mod axle;
mod band_limited;
pub mod cobblestone;
mod deterministic;
mod iso8608;
mod paths;
pub mod profile;
mod spec;
pub mod surface;
pub mod two_track;

pub use axle::AxleInputs;
pub use band_limited::BandLimitedWhiteNoiseRoad;
pub use deterministic::{HalfSineBump, Sine, Step};
pub use iso8608::{
    iso8608_class_gd_n0_m3, iso8608_psd_m3, iso8608_stationary_rms_m, Iso8608Road, ISO8608_CLASSES,
    ISO8608_N00_CYCLE_PER_M, ISO8608_N0_CYCLE_PER_M,
};
pub use paths::WheelRoad;
pub use spec::{MeasuredRoad, MeasuredTrack, RoadSpec, RoadTable, TrackPlace, DEFAULT_SPACING_M};
pub use two_track::{
    bessel_k1, isotropic_coherency, CorrelatedTracks, InputSide, ParallelProfiles, RoadTracks,
    Scaled, TrackCoherence, TrackGenerator,
};

use crate::field::FieldError;

/// km/h per m/s.
pub const KMH_PER_M_S: f64 = 3.6;

/// A speed (km/h) in m/s: the one conversion of the ride code (the ride
/// setup and the ride objectives both read speeds in km/h).
pub fn speed_m_s(speed_kmh: f64) -> f64 {
    speed_kmh / KMH_PER_M_S
}

/// Errors from road definitions and the axle delay line. A value that
/// cannot be used is a [`FieldError`] naming the key as in the scenario's
/// `[road]` table (`road.spacing_m`), the value and what is expected; the
/// caller adds the file name.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RoadError {
    #[error(transparent)]
    Field(#[from] FieldError),
    /// Both or neither of `class` and `gd_n0_m3` given for an ISO 8608 road.
    #[error("road: {0}")]
    Ambiguous(String),
    /// The axle delay line was asked for a position behind what it still holds.
    #[error("axle inputs: front position {x_front_m} m is behind the oldest buffered road sample (expected positions non-decreasing, >= {oldest_m} m)")]
    PositionBehindBuffer { x_front_m: f64, oldest_m: f64 },
}

impl RoadError {
    /// The error as a field error of the `[road]` table: the value's own,
    /// or the road of `kind` as a whole.
    pub fn into_field_error(self, kind: &str) -> FieldError {
        match self {
            RoadError::Field(e) => e,
            other => FieldError::new("road.kind", format!("{kind:?}"), other.to_string()),
        }
    }
}

/// A road profile sampled on a fixed spatial grid.
///
/// `next_sample` returns q (m) at x = (i0 + k) * `spacing_m()` on its k-th
/// call (k = 0, 1, 2, ...), where i0 is the start index (0 unless
/// [`ProfileGenerator::start_at_index`] moved it). The grid is anchored at
/// x = 0 and does not depend on speed, so the same seed gives the same
/// profile in space at every speed (CONVENTIONS §5).
pub trait ProfileGenerator: Send {
    /// Grid spacing dx (m).
    fn spacing_m(&self) -> f64;
    /// The next sample q(x_k) (m).
    fn next_sample(&mut self) -> f64;
    /// Place the first sample at grid index `first_index` (x = first_index * dx).
    /// Must be called before the first `next_sample`. Generators whose profile
    /// is anchored in space (deterministic shapes, the ISO 8608 road) honour
    /// it so q(x) for x >= 0 does not depend on where the stream starts; the
    /// default (for translation-invariant generators) ignores it.
    fn start_at_index(&mut self, first_index: i64) {
        let _ = first_index;
    }
}

impl<G: ProfileGenerator + ?Sized> ProfileGenerator for Box<G> {
    fn spacing_m(&self) -> f64 {
        (**self).spacing_m()
    }
    fn next_sample(&mut self) -> f64 {
        (**self).next_sample()
    }
    fn start_at_index(&mut self, first_index: i64) {
        (**self).start_at_index(first_index)
    }
}

/// `road.key = value: expected ...`: a `[road]` value that cannot be used.
pub(crate) fn invalid(key: &str, value: f64, expected: impl Into<String>) -> RoadError {
    RoadError::Field(FieldError::new(
        format!("road.{key}"),
        value.to_string(),
        expected,
    ))
}

/// Check `value` is finite and > 0, naming `key` otherwise.
pub(crate) fn require_positive(key: &str, value: f64) -> Result<f64, RoadError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(invalid(key, value, "a finite number > 0"))
    }
}

/// Check `value` is finite, naming `key` otherwise.
pub(crate) fn require_finite(key: &str, value: f64) -> Result<f64, RoadError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(invalid(key, value, "a finite number"))
    }
}

/// Two independent PCG64 streams derived from one user seed: the forward
/// stream (x >= 0) and the backward one (x < 0). SplitMix64 finaliser so the
/// backward seed is unrelated to nearby user seeds.
pub(crate) fn seeded_streams(seed: u64) -> (rand_pcg::Pcg64, rand_pcg::Pcg64) {
    use rand::SeedableRng;
    let mut z = seed ^ 0x9E37_79B9_7F4A_7C15;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (
        rand_pcg::Pcg64::seed_from_u64(seed),
        rand_pcg::Pcg64::seed_from_u64(z),
    )
}
