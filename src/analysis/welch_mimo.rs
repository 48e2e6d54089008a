//! Streaming Welch estimates with several inputs (CONVENTIONS §9): the
//! full car's two independent track inputs q_avg and q_hd. Periodic Hann
//! window, 50 % overlap, segment mean removed, as [`super::WelchFrf`].
//!
//! Per bin, with the inputs' spectral matrix G_xx (p x p), the cross
//! spectra G_xy (p per output) and the output's G_yy, the H1 estimate is
//! H = G_yx G_xx^-1 (one gain per input) and the multiple coherence
//! gamma^2 = G_yx G_xx^-1 G_xy / G_yy, the share of the output's power the
//! inputs explain linearly (Bendat and Piersol, *Random Data*, ch. 7).

use nalgebra::DMatrix;

use super::welch::HannSegments;
use super::{invalid, AnalysisError, Complex};

/// One output's estimate against every input.
#[derive(Debug, Clone, PartialEq)]
pub struct MimoEstimate {
    /// Bin frequencies k f_s / N, k = 1..=N/2.
    pub frequency_hz: Vec<f64>,
    /// Per bin, one H1 gain per input (output units per input unit).
    pub h1: Vec<Vec<Complex<f64>>>,
    /// Per bin, the multiple coherence in [0, 1].
    pub coherence: Vec<f64>,
    /// Per bin, each input's one-sided PSD (input units^2 / Hz).
    pub input_psd: Vec<Vec<f64>>,
    pub segments: usize,
}

/// The estimator: `inputs` inputs, `outputs` outputs, segments of
/// `segment_len` samples.
pub struct WelchMimo {
    seg: HannSegments,
    /// The inputs' then the outputs' samples of the current segment.
    signals: Vec<Vec<f64>>,
    spectra: Vec<Vec<Complex<f64>>>,
    inputs: usize,
    fill: usize,
    total: usize,
    segments: usize,
    /// Per bin: G_xx (row-major p x p), G_xy (p x outputs), G_yy.
    gxx: Vec<Vec<Complex<f64>>>,
    gxy: Vec<Vec<Complex<f64>>>,
    gyy: Vec<Vec<f64>>,
}

impl WelchMimo {
    /// The estimator of `inputs` inputs and `outputs` outputs, segments of
    /// `segment_len` samples at `sample_rate_hz`.
    ///
    /// Only the bins up to `max_frequency_hz` are accumulated and
    /// estimated (bins 1..=k with k f_s / N <= the limit; all of them for
    /// `None`): a model's FRF is wanted below its wheel hop, not to the
    /// Nyquist frequency.
    pub fn new(
        sample_rate_hz: f64,
        segment_len: usize,
        inputs: usize,
        outputs: usize,
        max_frequency_hz: Option<f64>,
    ) -> Result<Self, AnalysisError> {
        let seg = HannSegments::new(sample_rate_hz, segment_len)?;
        if inputs == 0 {
            return Err(invalid("inputs", inputs, "at least one input"));
        }
        let n = seg.segment_len;
        let bins = match max_frequency_hz {
            Some(f) => {
                let last = (f / seg.frequency(1) + 1e-9).floor().max(1.0) as usize;
                (last + 1).min(seg.bins())
            }
            None => seg.bins(),
        };
        let signals = inputs + outputs;
        Ok(WelchMimo {
            seg,
            signals: vec![vec![0.0; n]; signals],
            spectra: vec![vec![Complex::new(0.0, 0.0); n]; signals],
            inputs,
            fill: 0,
            total: 0,
            segments: 0,
            gxx: vec![vec![Complex::new(0.0, 0.0); inputs * inputs]; bins],
            gxy: vec![vec![Complex::new(0.0, 0.0); inputs * outputs]; bins],
            gyy: vec![vec![0.0; outputs]; bins],
        })
    }

    /// One sample of every input and output (as many as `new` was given).
    #[inline]
    pub fn push(&mut self, inputs: &[f64], outputs: &[f64]) {
        let at = self.fill;
        for (buf, &v) in self.signals.iter_mut().zip(inputs.iter().chain(outputs)) {
            buf[at] = v;
        }
        self.fill += 1;
        self.total += 1;
        if self.fill == self.seg.segment_len {
            self.process_segment();
            let hop = self.seg.hop;
            for buf in &mut self.signals {
                buf.copy_within(hop.., 0);
            }
            self.fill = self.seg.segment_len - hop;
        }
    }

    fn process_segment(&mut self) {
        // Two real signals per complex FFT (HannSegments::transform_pair).
        for (signals, spectra) in self.signals.chunks(2).zip(self.spectra.chunks_mut(2)) {
            match (signals, spectra) {
                ([a, b], [za, zb]) => self.seg.transform_pair(a, b, za, zb),
                ([a], [za]) => self.seg.transform(a, za),
                _ => unreachable!("signals and spectra have the same length"),
            }
        }
        let p = self.inputs;
        let q = self.signals.len() - p;
        for k in 0..self.gxx.len() {
            for i in 0..p {
                let xi = self.spectra[i][k].conj();
                for j in 0..p {
                    self.gxx[k][i * p + j] += xi * self.spectra[j][k];
                }
                for o in 0..q {
                    self.gxy[k][i * q + o] += xi * self.spectra[p + o][k];
                }
            }
            for o in 0..q {
                self.gyy[k][o] += self.spectra[p + o][k].norm_sqr();
            }
        }
        self.segments += 1;
    }

    /// The estimates of every output (bins 1..=N/2, or to the limit given
    /// to [`WelchMimo::new`]), or an error when not one segment was pushed.
    pub fn finish(&self) -> Result<Vec<MimoEstimate>, AnalysisError> {
        if self.segments == 0 {
            return Err(self.seg.too_short(self.total));
        }
        let p = self.inputs;
        let q = self.signals.len() - p;
        let scale = |k: usize| self.seg.density_scale(k, self.segments);
        let bins = 1..self.gxx.len();
        let mut out: Vec<MimoEstimate> = (0..q)
            .map(|_| MimoEstimate {
                frequency_hz: bins.clone().map(|k| self.seg.frequency(k)).collect(),
                h1: Vec::new(),
                coherence: Vec::new(),
                input_psd: Vec::new(),
                segments: self.segments,
            })
            .collect();
        for k in bins {
            let gxx = DMatrix::from_fn(p, p, |i, j| self.gxx[k][i * p + j]);
            let inverse = gxx.clone().try_inverse();
            let psd: Vec<f64> = (0..p)
                .map(|i| self.gxx[k][i * p + i].re * scale(k))
                .collect();
            for (o, est) in out.iter_mut().enumerate() {
                let gxy = |i: usize| self.gxy[k][i * q + o];
                let (h, coherence) = match &inverse {
                    Some(inv) => {
                        // H^T = G_xx^-1 G_xy (G_xx Hermitian).
                        let h: Vec<Complex<f64>> = (0..p)
                            .map(|i| (0..p).map(|j| inv[(i, j)] * gxy(j)).sum())
                            .collect();
                        let explained: Complex<f64> =
                            h.iter().enumerate().map(|(i, h)| h * gxy(i).conj()).sum();
                        let c = explained.re / self.gyy[k][o];
                        (h, c.clamp(0.0, 1.0))
                    }
                    None => (vec![Complex::new(f64::NAN, f64::NAN); p], f64::NAN),
                };
                est.h1.push(h);
                est.coherence.push(coherence);
                est.input_psd.push(psd.clone());
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bins_up_to_a_frequency_are_the_full_estimates_first_bins() {
        // Two inputs, one output y = 2 x0 - x1 plus a little of neither:
        // 100 Hz sampling, segments of 64 (df = 1.5625 Hz); up to 20 Hz
        // keeps bins 1..=12 (12 x 1.5625 = 18.75 Hz).
        let signal = |n: usize| {
            let t = n as f64;
            let x0 = (0.37 * t).sin() + (1.91 * t).cos();
            let x1 = (0.73 * t).cos() - 0.5 * (2.63 * t).sin();
            (x0, x1, 2.0 * x0 - x1 + 0.01 * (3.01 * t).sin())
        };
        let mut all = WelchMimo::new(100.0, 64, 2, 1, None).unwrap();
        let mut low = WelchMimo::new(100.0, 64, 2, 1, Some(20.0)).unwrap();
        for n in 0..1000 {
            let (x0, x1, y) = signal(n);
            all.push(&[x0, x1], &[y]);
            low.push(&[x0, x1], &[y]);
        }
        let (all, low) = (&all.finish().unwrap()[0], &low.finish().unwrap()[0]);
        assert_eq!(all.frequency_hz.len(), 32);
        assert_eq!(low.frequency_hz.len(), 12);
        assert_eq!(low.frequency_hz[11], 18.75);
        assert_eq!(low.frequency_hz[..], all.frequency_hz[..12]);
        assert_eq!(low.h1[..], all.h1[..12]);
        assert_eq!(low.coherence[..], all.coherence[..12]);
        assert_eq!(low.input_psd[..], all.input_psd[..12]);
        assert_eq!(low.segments, all.segments);
    }
}
