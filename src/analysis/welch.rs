//! Streaming Welch estimates (CONVENTIONS §6): periodic Hann window, 50 %
//! overlap, segment mean removed before windowing; one input, N outputs.
//!
//! For segment m with windowed, mean-removed DFTs X_m(k), Y_m(k):
//! P_xx = C sum_m |X_m|^2, P_yy = C sum_m |Y_m|^2, P_xy = C sum_m conj(X_m) Y_m,
//! C = 2 / (f_s sum_i w_i^2 M) (one-sided density; the factor 2 is left out
//! at DC and, for even N, at Nyquist). H1 = P_xy / P_xx and the coherence
//! gamma^2 = |P_xy|^2 / (P_xx P_yy). Only one segment of samples is held.

use super::{invalid, AnalysisError, Complex};
use rustfft::{Fft, FftPlanner};
use std::sync::Arc;

/// One output's frequency response estimate against the input.
#[derive(Debug, Clone, PartialEq)]
pub struct FrfEstimate {
    /// Bin frequencies k f_s / N, k = 1..=N/2 (DC left out: the mean is removed).
    pub frequency_hz: Vec<f64>,
    /// H1 = P_xy / P_xx (output units per input unit); NaN where the input has no power.
    pub h1: Vec<Complex<f64>>,
    /// |H1|.
    pub gain: Vec<f64>,
    /// Magnitude-squared coherence |P_xy|^2 / (P_xx P_yy), in [0, 1].
    pub coherence: Vec<f64>,
    /// Number of averaged segments.
    pub segments: usize,
    /// One-sided input PSD P_xx (input units^2 / Hz) at `frequency_hz`.
    pub input_psd: Vec<f64>,
    /// One-sided output PSD P_yy (output units^2 / Hz) at `frequency_hz`.
    pub output_psd: Vec<f64>,
}

impl FrfEstimate {
    /// The bins with frequency <= `max_frequency_hz` (e.g. the scenario's
    /// `frf.max_frequency_hz`).
    pub fn up_to(&self, max_frequency_hz: f64) -> FrfEstimate {
        let n = self
            .frequency_hz
            .iter()
            .take_while(|&&f| f <= max_frequency_hz)
            .count();
        FrfEstimate {
            frequency_hz: self.frequency_hz[..n].to_vec(),
            h1: self.h1[..n].to_vec(),
            gain: self.gain[..n].to_vec(),
            coherence: self.coherence[..n].to_vec(),
            segments: self.segments,
            input_psd: self.input_psd[..n].to_vec(),
            output_psd: self.output_psd[..n].to_vec(),
        }
    }
}

/// One-sided power spectral density estimate.
#[derive(Debug, Clone, PartialEq)]
pub struct PsdEstimate {
    /// Bin frequencies k f_s / N, k = 0..=N/2.
    pub frequency_hz: Vec<f64>,
    /// Density (units^2 / Hz); sum(density) * f_s / N approximates the variance.
    pub density: Vec<f64>,
    /// Number of averaged segments.
    pub segments: usize,
}

/// The segmenting both Welch estimators share: the periodic Hann window of
/// N samples, hop N/2, the FFT plan, and the one-sided density scale
/// 1 / (f_s sum(w^2) K), doubled off the DC and Nyquist bins.
pub(crate) struct HannSegments {
    pub(crate) sample_rate_hz: f64,
    pub(crate) segment_len: usize,
    pub(crate) hop: usize,
    window: Vec<f64>,
    window_power: f64,
    fft: Arc<dyn Fft<f64>>,
    scratch: Vec<Complex<f64>>,
}

impl HannSegments {
    /// Checks `sample_rate_hz` (finite, > 0) and `segment_len` (>= 4).
    pub(crate) fn new(sample_rate_hz: f64, segment_len: usize) -> Result<Self, AnalysisError> {
        if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0) {
            return Err(invalid(
                "sample_rate_hz",
                sample_rate_hz,
                "a finite number > 0",
            ));
        }
        if segment_len < 4 {
            return Err(invalid("segment_len", segment_len, "at least 4 samples"));
        }
        let n = segment_len;
        let window: Vec<f64> = (0..n)
            .map(|i| 0.5 * (1.0 - (2.0 * std::f64::consts::PI * i as f64 / n as f64).cos()))
            .collect();
        let window_power = window.iter().map(|w| w * w).sum();
        let fft = FftPlanner::new().plan_fft_forward(n);
        let scratch = vec![Complex::new(0.0, 0.0); fft.get_inplace_scratch_len()];
        Ok(Self {
            sample_rate_hz,
            segment_len: n,
            hop: n / 2,
            window,
            window_power,
            fft,
            scratch,
        })
    }

    /// Bins 0..=N/2 of a one-sided spectrum.
    pub(crate) fn bins(&self) -> usize {
        self.segment_len / 2 + 1
    }

    /// Windowed, mean-removed DFT of `signal` (N samples) into `out`.
    pub(crate) fn transform(&mut self, signal: &[f64], out: &mut [Complex<f64>]) {
        let mean = signal.iter().sum::<f64>() / signal.len() as f64;
        for ((o, &s), &w) in out.iter_mut().zip(signal).zip(&self.window) {
            *o = Complex::new((s - mean) * w, 0.0);
        }
        self.fft.process_with_scratch(out, &mut self.scratch);
    }

    /// The windowed, mean-removed DFTs of two real signals from one complex
    /// FFT: Z = X_a + i X_b, so X_a = (Z_k + conj Z_(N-k)) / 2 and
    /// X_b = -i (Z_k - conj Z_(N-k)) / 2, on bins 0..=N/2 (the rest of
    /// `out_a` and `out_b` is not used).
    pub(crate) fn transform_pair(
        &mut self,
        a: &[f64],
        b: &[f64],
        out_a: &mut [Complex<f64>],
        out_b: &mut [Complex<f64>],
    ) {
        let mean = |s: &[f64]| s.iter().sum::<f64>() / s.len() as f64;
        let (mean_a, mean_b) = (mean(a), mean(b));
        for (((o, &sa), &sb), &w) in out_a.iter_mut().zip(a).zip(b).zip(&self.window) {
            *o = Complex::new((sa - mean_a) * w, (sb - mean_b) * w);
        }
        self.fft.process_with_scratch(out_a, &mut self.scratch);
        let n = self.segment_len;
        for k in 0..self.bins() {
            let zc = out_a[if k == 0 { 0 } else { n - k }].conj();
            out_b[k] = (out_a[k] - zc) * Complex::new(0.0, -0.5);
            out_a[k] = (out_a[k] + zc) * 0.5;
        }
    }

    /// One-sided density scale of bin k after `segments` segments.
    pub(crate) fn density_scale(&self, k: usize, segments: usize) -> f64 {
        let base = 1.0 / (self.sample_rate_hz * self.window_power * segments as f64);
        let n = self.segment_len;
        if k == 0 || (n.is_multiple_of(2) && k == n / 2) {
            base
        } else {
            2.0 * base
        }
    }

    /// Frequency of bin k, k f_s / N.
    pub(crate) fn frequency(&self, k: usize) -> f64 {
        k as f64 * self.sample_rate_hz / self.segment_len as f64
    }

    /// The error for a record of `samples` samples, shorter than a segment.
    pub(crate) fn too_short(&self, samples: usize) -> AnalysisError {
        AnalysisError::TooShort {
            samples,
            segment_len: self.segment_len,
            segment_s: self.segment_len as f64 / self.sample_rate_hz,
            sample_rate_hz: self.sample_rate_hz,
        }
    }
}

/// Streaming Welch cross-spectral estimator: one input, `n_outputs` outputs.
pub struct WelchFrf {
    seg: HannSegments,
    work_x: Vec<Complex<f64>>,
    work_y: Vec<Complex<f64>>,
    input: Vec<f64>,
    outputs: Vec<Vec<f64>>,
    fill: usize,
    total: usize,
    segments: usize,
    pxx: Vec<f64>,
    pyy: Vec<Vec<f64>>,
    pxy: Vec<Vec<Complex<f64>>>,
    mismatch: Option<(usize, usize)>,
}

impl std::fmt::Debug for WelchFrf {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("WelchFrf")
            .field("sample_rate_hz", &self.seg.sample_rate_hz)
            .field("segment_len", &self.seg.segment_len)
            .field("outputs", &self.outputs.len())
            .field("segments", &self.segments)
            .finish()
    }
}

impl WelchFrf {
    /// Estimator at `sample_rate_hz` with segments of `segment_len` samples
    /// (>= 4; hop = segment_len / 2) and `n_outputs` outputs (0 for a PSD only).
    pub fn new(
        sample_rate_hz: f64,
        segment_len: usize,
        n_outputs: usize,
    ) -> Result<Self, AnalysisError> {
        let seg = HannSegments::new(sample_rate_hz, segment_len)?;
        let n = seg.segment_len;
        let bins = seg.bins();
        Ok(Self {
            seg,
            work_x: vec![Complex::new(0.0, 0.0); n],
            work_y: vec![Complex::new(0.0, 0.0); n],
            input: vec![0.0; n],
            outputs: vec![vec![0.0; n]; n_outputs],
            fill: 0,
            total: 0,
            segments: 0,
            pxx: vec![0.0; bins],
            pyy: vec![vec![0.0; bins]; n_outputs],
            pxy: vec![vec![Complex::new(0.0, 0.0); bins]; n_outputs],
            mismatch: None,
        })
    }

    /// Segment length N (samples).
    pub fn segment_len(&self) -> usize {
        self.seg.segment_len
    }

    /// Completed segments so far.
    pub fn segments(&self) -> usize {
        self.segments
    }

    /// Samples pushed so far.
    pub fn samples(&self) -> usize {
        self.total
    }

    /// Add one sample of the input and of each output. A push with the wrong
    /// number of outputs is not used and makes `finish` return an error.
    #[inline]
    pub fn push(&mut self, input: f64, outputs: &[f64]) {
        if outputs.len() != self.outputs.len() {
            self.mismatch
                .get_or_insert((outputs.len(), self.outputs.len()));
            return;
        }
        self.input[self.fill] = input;
        for (buf, &y) in self.outputs.iter_mut().zip(outputs) {
            buf[self.fill] = y;
        }
        self.fill += 1;
        self.total += 1;
        if self.fill == self.seg.segment_len {
            self.process_segment();
            let hop = self.seg.hop;
            let keep = self.seg.segment_len - hop;
            self.input.copy_within(hop.., 0);
            for buf in &mut self.outputs {
                buf.copy_within(hop.., 0);
            }
            self.fill = keep;
        }
    }

    /// Add a chunk: `input[i]` with `outputs[j][i]` for every output j. All
    /// slices must have the input's length (else `finish` reports the error).
    pub fn push_chunk(&mut self, input: &[f64], outputs: &[&[f64]]) {
        if outputs.len() != self.outputs.len() || outputs.iter().any(|o| o.len() != input.len()) {
            self.mismatch
                .get_or_insert((outputs.len(), self.outputs.len()));
            return;
        }
        let mut row = vec![0.0; outputs.len()];
        for (i, &x) in input.iter().enumerate() {
            for (r, o) in row.iter_mut().zip(outputs) {
                *r = o[i];
            }
            self.push(x, &row);
        }
    }

    fn process_segment(&mut self) {
        let bins = self.pxx.len();
        self.seg.transform(&self.input, &mut self.work_x);
        for (p, x) in self.pxx.iter_mut().zip(&self.work_x[..bins]) {
            *p += x.norm_sqr();
        }
        for j in 0..self.outputs.len() {
            self.seg.transform(&self.outputs[j], &mut self.work_y);
            let (pyy, pxy) = (&mut self.pyy[j], &mut self.pxy[j]);
            for k in 0..bins {
                let x = self.work_x[k];
                let y = self.work_y[k];
                pyy[k] += y.norm_sqr();
                pxy[k] += x.conj() * y;
            }
        }
        self.segments += 1;
    }

    fn check_ready(&self) -> Result<(), AnalysisError> {
        if let Some((got, expected)) = self.mismatch {
            return Err(AnalysisError::OutputCountMismatch { got, expected });
        }
        if self.segments == 0 {
            return Err(self.seg.too_short(self.total));
        }
        Ok(())
    }

    /// One-sided density scale of bin k.
    fn density_scale(&self, k: usize) -> f64 {
        self.seg.density_scale(k, self.segments)
    }

    fn frequency(&self, k: usize) -> f64 {
        self.seg.frequency(k)
    }

    /// One-sided PSD of the input, bins 0..=N/2.
    pub fn input_psd(&self) -> Result<PsdEstimate, AnalysisError> {
        self.check_ready()?;
        Ok(PsdEstimate {
            frequency_hz: (0..self.pxx.len()).map(|k| self.frequency(k)).collect(),
            density: (0..self.pxx.len())
                .map(|k| self.pxx[k] * self.density_scale(k))
                .collect(),
            segments: self.segments,
        })
    }

    /// The estimates of every output against the input (bins 1..=N/2), or an
    /// error if not one full segment was pushed.
    pub fn finish(&self) -> Result<Vec<FrfEstimate>, AnalysisError> {
        self.check_ready()?;
        let bins = 1..self.pxx.len();
        let frequency_hz: Vec<f64> = bins.clone().map(|k| self.frequency(k)).collect();
        let input_psd: Vec<f64> = bins
            .clone()
            .map(|k| self.pxx[k] * self.density_scale(k))
            .collect();
        Ok((0..self.outputs.len())
            .map(|j| {
                let h1: Vec<Complex<f64>> =
                    bins.clone().map(|k| self.pxy[j][k] / self.pxx[k]).collect();
                let coherence = bins
                    .clone()
                    .map(|k| self.pxy[j][k].norm_sqr() / (self.pxx[k] * self.pyy[j][k]))
                    .collect();
                FrfEstimate {
                    frequency_hz: frequency_hz.clone(),
                    gain: h1.iter().map(|h| h.norm()).collect(),
                    h1,
                    coherence,
                    segments: self.segments,
                    input_psd: input_psd.clone(),
                    output_psd: bins
                        .clone()
                        .map(|k| self.pyy[j][k] * self.density_scale(k))
                        .collect(),
                }
            })
            .collect())
    }
}

/// One-sided Welch PSD (units^2 / Hz) of `signal` sampled at `sample_rate_hz`,
/// Hann segments of `segment_len`, 50 % overlap. White noise of variance
/// sigma^2 gives 2 sigma^2 / f_s; a sine of amplitude A integrates to A^2 / 2.
pub fn welch_psd(
    signal: &[f64],
    sample_rate_hz: f64,
    segment_len: usize,
) -> Result<PsdEstimate, AnalysisError> {
    let mut w = WelchFrf::new(sample_rate_hz, segment_len, 0)?;
    for &x in signal {
        w.push(x, &[]);
    }
    w.input_psd()
}
