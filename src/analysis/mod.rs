//! Signal analysis (CONVENTIONS §6): running statistics, streaming Welch
//! PSD / FRF estimates and the ISO 2631-1 comfort measures.

pub mod histogram;
pub mod iso2631;
pub mod roughness;
mod welch;
pub mod welch_mimo;

pub use histogram::Histogram;
pub use iso2631::{
    comfort_label, point_vibration_total_m_s2, vdv, weighted_rms, weighted_rms_from_psd,
    weighting_magnitude, weighting_response, wk_magnitude, wk_response, ShockSummary, Vdv,
    WeightedMeasures, Weighting, WeightingFilter, WkFilter, COMFORT_BANDS, CREST_FACTOR_LIMIT,
    K_RX_M_PER_RAD, K_RY_M_PER_RAD, MTVV_INTEGRATION_S, MTVV_RATIO_LIMIT, VDV_RATIO_LIMIT,
};
pub use rustfft::num_complex::Complex;
pub use welch::{welch_psd, FrfEstimate, PsdEstimate, WelchFrf};
pub use welch_mimo::{MimoEstimate, WelchMimo};

/// Errors of the analysis routines, with the offending value and what is expected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    /// A parameter outside its domain.
    #[error("{name} = {value}: expected {expected}")]
    InvalidParameter {
        name: &'static str,
        value: String,
        expected: String,
    },
    /// Not enough samples for one Welch segment.
    #[error("{samples} samples pushed, fewer than one Welch segment of {segment_len} samples ({segment_s} s at {sample_rate_hz} Hz); lengthen the signal or shorten the segment")]
    TooShort {
        samples: usize,
        segment_len: usize,
        segment_s: f64,
        sample_rate_hz: f64,
    },
    /// `WelchFrf::push` received the wrong number of outputs.
    #[error("WelchFrf: a push had {got} outputs, expected {expected} (the estimate is invalid)")]
    OutputCountMismatch { got: usize, expected: usize },
}

pub(crate) fn invalid(name: &'static str, value: impl ToString, expected: &str) -> AnalysisError {
    AnalysisError::InvalidParameter {
        name,
        value: value.to_string(),
        expected: expected.to_string(),
    }
}

/// Root mean square sqrt(sum x^2 / n); 0 for an empty slice.
pub fn rms(signal: &[f64]) -> f64 {
    if signal.is_empty() {
        return 0.0;
    }
    (signal.iter().map(|x| x * x).sum::<f64>() / signal.len() as f64).sqrt()
}

/// Streaming mean, rms, standard deviation, min and max of a long signal in
/// O(1) memory (Welford's update for the variance, numerically stable).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunningStats {
    count: u64,
    mean: f64,
    m2: f64,
    sum_sq: f64,
    min: f64,
    max: f64,
}

impl Default for RunningStats {
    fn default() -> Self {
        Self::new()
    }
}

impl RunningStats {
    /// Empty statistics.
    pub fn new() -> Self {
        Self {
            count: 0,
            mean: 0.0,
            m2: 0.0,
            sum_sq: 0.0,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
        }
    }

    /// Add one sample.
    #[inline]
    pub fn push(&mut self, x: f64) {
        self.count += 1;
        let delta = x - self.mean;
        self.mean += delta / self.count as f64;
        self.m2 += delta * (x - self.mean);
        self.sum_sq += x * x;
        self.min = self.min.min(x);
        self.max = self.max.max(x);
    }

    /// Add a slice of samples.
    pub fn extend(&mut self, xs: &[f64]) {
        for &x in xs {
            self.push(x);
        }
    }

    /// Number of samples.
    pub fn count(&self) -> u64 {
        self.count
    }
    /// Mean (0 if empty).
    pub fn mean(&self) -> f64 {
        self.mean
    }
    /// Root mean square about zero (0 if empty).
    pub fn rms(&self) -> f64 {
        if self.count == 0 {
            0.0
        } else {
            (self.sum_sq / self.count as f64).sqrt()
        }
    }
    /// Population standard deviation about the mean (0 if empty).
    pub fn std(&self) -> f64 {
        if self.count == 0 {
            0.0
        } else {
            (self.m2 / self.count as f64).sqrt()
        }
    }
    /// Smallest sample (+inf if empty).
    pub fn min(&self) -> f64 {
        self.min
    }
    /// Largest sample (-inf if empty).
    pub fn max(&self) -> f64 {
        self.max
    }
}
