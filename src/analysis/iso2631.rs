//! ISO 2631-1 whole-body vibration (CONVENTIONS §6, §9): the frequency
//! weightings Wk (vertical, seated), Wd (horizontal, x and y) and We
//! (rotational, rx, ry, rz; on angular acceleration) of ISO 2631-1 Annex A,
//! weighted rms, VDV, the point vibration total value a_v and the comfort
//! scale.
//!
//! W(s) = H_h H_l H_t H_s (Annex A, eqs. A.1-A.4), w_i = 2 pi f_i:
//! - band limit, high-pass, f1 = 0.4 Hz: H_h = s^2 / (s^2 + w1 s / Q1 + w1^2), Q1 = 1/sqrt2;
//! - band limit, low-pass, f2 = 100 Hz: H_l = w2^2 / (s^2 + w2 s / Q1 + w2^2);
//! - a-v transition: H_t = (1 + s / w3) / (1 + s / (Q4 w4) + s^2 / w4^2),
//!   Wk f3 = f4 = 12.5 Hz, Wd f3 = f4 = 2 Hz, We f3 = f4 = 1 Hz, Q4 = 0.63;
//! - upward step (Wk only), f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91:
//!   H_s = (1 + s / (Q5 w5) + s^2 / w5^2) / (1 + s / (Q6 w6) + s^2 / w6^2) (w5 / w6)^2.

use super::{invalid, AnalysisError, Complex};
use std::f64::consts::{PI, SQRT_2};

const F1_HZ: f64 = 0.4;
const F2_HZ: f64 = 100.0;
const Q1: f64 = 1.0 / SQRT_2;
const Q4: f64 = 0.63;
const F5_HZ: f64 = 2.37;
const Q5: f64 = 0.91;
const F6_HZ: f64 = 3.35;
const Q6: f64 = 0.91;

/// An ISO 2631-1 Annex A frequency weighting.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Weighting {
    /// Vertical (z), seated: f3 = f4 = 12.5 Hz with the upward step H_s.
    Wk,
    /// Horizontal (x, y), seated: f3 = f4 = 2 Hz, no H_s.
    Wd,
    /// Rotational (rx, ry, rz) on angular acceleration: f3 = f4 = 1 Hz, no H_s.
    We,
}

impl Weighting {
    /// f3 = f4 of the a-v transition (Hz).
    fn transition_hz(self) -> f64 {
        match self {
            Weighting::Wk => 12.5,
            Weighting::Wd => 2.0,
            Weighting::We => 1.0,
        }
    }
}

/// ISO 2631-1 Table 3 / §8.2.2: the multiplying factors of the seat
/// surface's axes in the point vibration total value a_v (CONVENTIONS §9):
/// k_x = k_y = k_z = 1, k_rx = 0.63, k_ry = 0.40 (m/rad).
pub const K_RX_M_PER_RAD: f64 = 0.63;
pub const K_RY_M_PER_RAD: f64 = 0.40;

/// The point vibration total value a_v = sqrt(a_wx^2 + a_wy^2 + a_wz^2 +
/// (0.63 a_wrx)^2 + (0.40 a_wry)^2) (m/s^2) of the weighted rms values at
/// the seat surface (CONVENTIONS §9; no yaw).
pub fn point_vibration_total_m_s2(
    wd_x_m_s2: f64,
    wd_y_m_s2: f64,
    wk_z_m_s2: f64,
    we_rx_rad_s2: f64,
    we_ry_rad_s2: f64,
) -> f64 {
    (wd_x_m_s2.powi(2)
        + wd_y_m_s2.powi(2)
        + wk_z_m_s2.powi(2)
        + (K_RX_M_PER_RAD * we_rx_rad_s2).powi(2)
        + (K_RY_M_PER_RAD * we_ry_rad_s2).powi(2))
    .sqrt()
}

/// Analog second-order section (c0 + c1 s + c2 s^2) / (d0 + d1 s + d2 s^2),
/// with the frequency (rad/s) at which its bilinear transform is pre-warped.
#[derive(Debug, Clone, Copy)]
struct AnalogSection {
    num: [f64; 3],
    den: [f64; 3],
    prewarp_rad_s: f64,
}

fn w(f_hz: f64) -> f64 {
    2.0 * PI * f_hz
}

/// The sections of `weighting`: H_h, H_l, H_t and (Wk only) H_s; Wd and
/// We have 3.
fn sections(weighting: Weighting) -> Vec<AnalogSection> {
    let (w1, w2) = (w(F1_HZ), w(F2_HZ));
    let w4 = w(weighting.transition_hz());
    let w3 = w4;
    let mut out = vec![
        AnalogSection {
            num: [0.0, 0.0, 1.0],
            den: [w1 * w1, w1 / Q1, 1.0],
            prewarp_rad_s: w1,
        },
        AnalogSection {
            num: [w2 * w2, 0.0, 0.0],
            den: [w2 * w2, w2 / Q1, 1.0],
            prewarp_rad_s: w2,
        },
        AnalogSection {
            num: [1.0, 1.0 / w3, 0.0],
            den: [1.0, 1.0 / (Q4 * w4), 1.0 / (w4 * w4)],
            prewarp_rad_s: w4,
        },
    ];
    if weighting == Weighting::Wk {
        let (w5, w6) = (w(F5_HZ), w(F6_HZ));
        let step = (w5 / w6).powi(2);
        out.push(AnalogSection {
            num: [step, step / (Q5 * w5), step / (w5 * w5)],
            den: [1.0, 1.0 / (Q6 * w6), 1.0 / (w6 * w6)],
            prewarp_rad_s: (w5 * w6).sqrt(),
        });
    }
    out
}

impl AnalogSection {
    fn response(&self, s: Complex<f64>) -> Complex<f64> {
        let n = self.num[0] + s * (self.num[1] + s * self.num[2]);
        let d = self.den[0] + s * (self.den[1] + s * self.den[2]);
        n / d
    }
}

/// Complex W(j 2 pi f) of `weighting` (ISO 2631-1 Annex A).
pub fn weighting_response(weighting: Weighting, f_hz: f64) -> Complex<f64> {
    let s = Complex::new(0.0, w(f_hz));
    sections(weighting)
        .iter()
        .map(|sec| sec.response(s))
        .product()
}

/// |W(j 2 pi f)| of `weighting` (CHECK-VALUES: Wd 1.0110, We 0.8798 at 1 Hz).
pub fn weighting_magnitude(weighting: Weighting, f_hz: f64) -> f64 {
    weighting_response(weighting, f_hz).norm()
}

/// Complex Wk(j 2 pi f) of ISO 2631-1 Annex A.
pub fn wk_response(f_hz: f64) -> Complex<f64> {
    weighting_response(Weighting::Wk, f_hz)
}

/// |Wk(j 2 pi f)| (CHECK-VALUES: 0.4825 at 1 Hz, 1.054 at 6.3 Hz).
pub fn wk_magnitude(f_hz: f64) -> f64 {
    wk_response(f_hz).norm()
}

/// Digital biquad, transposed direct form II.
#[derive(Debug, Clone, Copy)]
struct Biquad {
    b: [f64; 3],
    a1: f64,
    a2: f64,
    s1: f64,
    s2: f64,
}

impl Biquad {
    /// Bilinear transform s = K (1 - z^-1) / (1 + z^-1), K = w_p / tan(w_p T / 2),
    /// which matches the analog response exactly at w_p.
    fn bilinear(sec: &AnalogSection, sample_rate_hz: f64) -> Self {
        let k = sec.prewarp_rad_s / (sec.prewarp_rad_s / (2.0 * sample_rate_hz)).tan();
        let z = |c: &[f64; 3]| {
            let (c0, c1, c2) = (c[0], c[1] * k, c[2] * k * k);
            [c0 + c1 + c2, 2.0 * (c0 - c2), c0 - c1 + c2]
        };
        let n = z(&sec.num);
        let d = z(&sec.den);
        Self {
            b: [n[0] / d[0], n[1] / d[0], n[2] / d[0]],
            a1: d[1] / d[0],
            a2: d[2] / d[0],
            s1: 0.0,
            s2: 0.0,
        }
    }

    #[inline]
    fn process(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.s1;
        self.s1 = self.b[1] * x - self.a1 * y + self.s2;
        self.s2 = self.b[2] * x - self.a2 * y;
        y
    }
}

/// Streaming time-domain ISO 2631-1 weighting filter: the Annex A
/// sections, each mapped by the bilinear transform pre-warped at its own
/// corner frequency (H_s at sqrt(f5 f6)), as a biquad cascade. Starts at
/// rest. [`WkFilter::new`] is Wk; [`WkFilter::with_weighting`] any.
#[derive(Debug, Clone)]
pub struct WkFilter {
    sections: Vec<Biquad>,
}

/// The filter of any weighting (the type's name is Wk's, its first use).
pub type WeightingFilter = WkFilter;

impl WkFilter {
    /// The Wk filter for `sample_rate_hz`, which must exceed 200 Hz (twice
    /// the 100 Hz band limit, so every section is representable).
    pub fn new(sample_rate_hz: f64) -> Result<Self, AnalysisError> {
        Self::with_weighting(Weighting::Wk, sample_rate_hz)
    }

    /// The filter of `weighting` for `sample_rate_hz` (> 200 Hz).
    pub fn with_weighting(
        weighting: Weighting,
        sample_rate_hz: f64,
    ) -> Result<Self, AnalysisError> {
        if !(sample_rate_hz.is_finite() && sample_rate_hz > 2.0 * F2_HZ) {
            return Err(invalid(
                "sample_rate_hz",
                sample_rate_hz,
                "a finite rate > 200 Hz (twice ISO 2631-1's 100 Hz band limit)",
            ));
        }
        Ok(Self {
            sections: sections(weighting)
                .iter()
                .map(|s| Biquad::bilinear(s, sample_rate_hz))
                .collect(),
        })
    }

    /// Weighted sample a_w for input sample a.
    #[inline]
    pub fn process(&mut self, a: f64) -> f64 {
        self.sections.iter_mut().fold(a, |x, s| s.process(x))
    }

    /// Back to rest.
    pub fn reset(&mut self) {
        for s in &mut self.sections {
            s.s1 = 0.0;
            s.s2 = 0.0;
        }
    }
}

/// Wk-weighted rms (m/s^2) of acceleration `signal` (m/s^2) at `sample_rate_hz`,
/// filtering from rest over the whole signal (ISO 2631-1 eq. 1).
pub fn weighted_rms(signal: &[f64], sample_rate_hz: f64) -> Result<f64, AnalysisError> {
    let mut f = WkFilter::new(sample_rate_hz)?;
    let mut sum = 0.0;
    for &a in signal {
        let y = f.process(a);
        sum += y * y;
    }
    Ok(if signal.is_empty() {
        0.0
    } else {
        (sum / signal.len() as f64).sqrt()
    })
}

/// Wk-weighted rms from a one-sided acceleration PSD: sqrt(integral |Wk(f)|^2 G(f) df),
/// trapezoidal rule over the given bins (sorted by frequency).
pub fn weighted_rms_from_psd(frequency_hz: &[f64], psd: &[f64]) -> f64 {
    let g: Vec<f64> = frequency_hz
        .iter()
        .zip(psd)
        .map(|(&f, &p)| wk_magnitude(f).powi(2) * p)
        .collect();
    let integral: f64 = frequency_hz
        .windows(2)
        .zip(g.windows(2))
        .map(|(f, g)| 0.5 * (g[0] + g[1]) * (f[1] - f[0]))
        .sum();
    integral.max(0.0).sqrt()
}

/// Streaming vibration dose value VDV = (integral a_w^4 dt)^(1/4) (m/s^1.75,
/// ISO 2631-1 eq. 6), rectangle rule.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vdv {
    dt_s: f64,
    sum4: f64,
}

impl Vdv {
    /// Accumulator for samples `1 / sample_rate_hz` apart.
    pub fn new(sample_rate_hz: f64) -> Result<Self, AnalysisError> {
        if !(sample_rate_hz.is_finite() && sample_rate_hz > 0.0) {
            return Err(invalid(
                "sample_rate_hz",
                sample_rate_hz,
                "a finite number > 0",
            ));
        }
        Ok(Self {
            dt_s: 1.0 / sample_rate_hz,
            sum4: 0.0,
        })
    }

    /// Add one weighted sample a_w (m/s^2).
    #[inline]
    pub fn push(&mut self, a_w: f64) {
        let a2 = a_w * a_w;
        self.sum4 += a2 * a2 * self.dt_s;
    }

    /// VDV so far (m/s^1.75).
    pub fn value(&self) -> f64 {
        self.sum4.powf(0.25)
    }
}

/// VDV (m/s^1.75) of an already Wk-weighted signal.
pub fn vdv(weighted_signal: &[f64], sample_rate_hz: f64) -> Result<f64, AnalysisError> {
    let mut v = Vdv::new(sample_rate_hz)?;
    for &a in weighted_signal {
        v.push(a);
    }
    Ok(v.value())
}

/// ISO 2631-1 §6.3.1: the basic rms method suffices for crest factors up
/// to 9; above, it may underestimate shocks.
pub const CREST_FACTOR_LIMIT: f64 = 9.0;
/// ISO 2631-1 §6.3.3 eq. (8): MTVV / a_w above 1.5 means the rms method
/// underestimates.
pub const MTVV_RATIO_LIMIT: f64 = 1.5;
/// ISO 2631-1 §6.3.3 eq. (9): VDV / (a_w T^(1/4)) above 1.75 means the rms
/// method underestimates.
pub const VDV_RATIO_LIMIT: f64 = 1.75;
/// The running-rms integration time of the MTVV, s (ISO 2631-1 §6.3.1).
pub const MTVV_INTEGRATION_S: f64 = 1.0;

/// Streaming ISO 2631-1 measures of a Wk-weighted acceleration a_w (m/s^2):
/// rms (eq. 1), peak |a_w|, VDV (eq. 6, rectangle rule) and the MTVV, the
/// maximum of the running rms (eq. 4, **linear** integration over the last
/// tau = 1 s: `sqrt(sum of a_w^2 dt over the window / tau)`; before the
/// first second the window holds the rest state, a_w = 0). Memory: one
/// second of a_w^2 samples, whatever the run's duration.
#[derive(Debug, Clone)]
pub struct WeightedMeasures {
    dt_s: f64,
    count: u64,
    sum2: f64,
    peak: f64,
    vdv: Vdv,
    window: Vec<f64>,
    next: usize,
    window_sum: f64,
    max_window_sum: f64,
}

/// What [`WeightedMeasures`] found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShockSummary {
    /// Weighted rms a_w (m/s^2).
    pub rms: f64,
    /// Peak |a_w| (m/s^2).
    pub peak: f64,
    /// Crest factor peak / rms; `None` for a zero signal.
    pub crest_factor: Option<f64>,
    /// Maximum transient vibration value (m/s^2), 1 s linear running rms.
    pub mtvv: f64,
    /// Vibration dose value (m/s^1.75).
    pub vdv: f64,
    /// Measurement duration T (s): samples times the sample interval.
    pub duration_s: f64,
}

impl WeightedMeasures {
    /// Accumulator for samples `1 / sample_rate_hz` apart (the 1 s window
    /// holds `round(sample_rate_hz)` samples, at least 1).
    pub fn new(sample_rate_hz: f64) -> Result<Self, AnalysisError> {
        let vdv = Vdv::new(sample_rate_hz)?;
        let n = ((MTVV_INTEGRATION_S * sample_rate_hz).round() as usize).max(1);
        Ok(Self {
            dt_s: 1.0 / sample_rate_hz,
            count: 0,
            sum2: 0.0,
            peak: 0.0,
            vdv,
            window: vec![0.0; n],
            next: 0,
            window_sum: 0.0,
            max_window_sum: 0.0,
        })
    }

    /// Add one weighted sample a_w (m/s^2).
    #[inline]
    pub fn push(&mut self, a_w: f64) {
        let a2 = a_w * a_w;
        self.count += 1;
        self.sum2 += a2;
        self.peak = self.peak.max(a_w.abs());
        self.vdv.push(a_w);
        self.window_sum += a2 - self.window[self.next];
        self.window[self.next] = a2;
        self.next += 1;
        if self.next == self.window.len() {
            // Once per window, sum afresh so that round-off cannot drift.
            self.next = 0;
            self.window_sum = self.window.iter().sum();
        }
        self.max_window_sum = self.max_window_sum.max(self.window_sum);
    }

    /// The measures so far.
    pub fn summary(&self) -> ShockSummary {
        let rms = if self.count == 0 {
            0.0
        } else {
            (self.sum2 / self.count as f64).sqrt()
        };
        ShockSummary {
            rms,
            peak: self.peak,
            crest_factor: (rms > 0.0).then(|| self.peak / rms),
            mtvv: (self.max_window_sum * self.dt_s / MTVV_INTEGRATION_S).sqrt(),
            vdv: self.vdv.value(),
            duration_s: self.count as f64 * self.dt_s,
        }
    }
}

impl ShockSummary {
    /// MTVV / a_w (ISO 2631-1 eq. 8); `None` for a zero signal.
    pub fn mtvv_ratio(&self) -> Option<f64> {
        (self.rms > 0.0).then(|| self.mtvv / self.rms)
    }

    /// VDV / (a_w T^(1/4)) (ISO 2631-1 eq. 9); `None` for a zero signal.
    pub fn vdv_ratio(&self) -> Option<f64> {
        (self.rms > 0.0 && self.duration_s > 0.0)
            .then(|| self.vdv / (self.rms * self.duration_s.powf(0.25)))
    }

    /// Why the basic rms method is not valid for this signal (ISO 2631-1
    /// §6.2.1, §6.3.1: a crest factor above 9), or `None` when it is.
    pub fn rms_method_invalid(&self) -> Option<String> {
        self.crest_factor
            .filter(|c| *c > CREST_FACTOR_LIMIT)
            .map(|c| format!("crest factor {c:.1} > {CREST_FACTOR_LIMIT}"))
    }

    /// ISO 2631-1 §6.3.3's additional check: the ratios above which the
    /// basic method may underestimate (MTVV/a_w > 1.5, VDV/(a_w T^1/4) >
    /// 1.75), or `None` when neither is exceeded.
    pub fn may_underestimate(&self) -> Option<String> {
        let mut why = Vec::new();
        if let Some(r) = self.mtvv_ratio().filter(|r| *r > MTVV_RATIO_LIMIT) {
            why.push(format!("MTVV/a_w {r:.2} > {MTVV_RATIO_LIMIT}"));
        }
        if let Some(r) = self.vdv_ratio().filter(|r| *r > VDV_RATIO_LIMIT) {
            why.push(format!("VDV/(a_w T^1/4) {r:.2} > {VDV_RATIO_LIMIT}"));
        }
        (!why.is_empty()).then(|| why.join(", "))
    }

    /// The qualifier of an rms label: the VDV ratio of §6.3.3 eq. (9) where
    /// it exceeds 1.75, or `None`. It is a statistic stable on a stationary
    /// road: VDV / (a_w T^(1/4)) = (E[a_w^4])^(1/4) / (E[a_w^2])^(1/2) is the
    /// fourth root of the kurtosis, which converges with the run's length
    /// (3^(1/4) = 1.32 for any Gaussian signal) and exceeds 1.75 for shocks
    /// (a pulse in 10 s of rest: 3.16). The MTVV ratio is not used here:
    /// the largest of T / 1 s one-second rms estimates of a narrow-band
    /// response, it grows with the run's length and changes with the
    /// response's bandwidth, so on one stationary Gaussian road it crosses
    /// 1.5 at some speeds and not at others (class C, 30-70 km/h).
    pub fn label_qualifier(&self) -> Option<String> {
        self.vdv_ratio()
            .filter(|r| *r > VDV_RATIO_LIMIT)
            .map(|r| format!("VDV/(a_w T^1/4) {r:.2} > {VDV_RATIO_LIMIT}"))
    }

    /// The comfort wording of the Wk-weighted signal (the CG's vertical
    /// axis where the signal is the body's: no seat point, no pitch):
    /// `not valid: <why>; see MTVV/VDV` where the rms method does not
    /// apply (crest factor > 9, with any of §6.3.3's exceeded ratios, the
    /// MTVV ratio among them); else the rms label of [`comfort_label`],
    /// followed by ` (may underestimate: <ratio>)` where
    /// [`ShockSummary::label_qualifier`] says so. The MTVV and its ratio
    /// stay in the outputs (summary.csv's `mtvv_body_accel_m_s2`).
    pub fn comfort(&self) -> String {
        let ratios = self.may_underestimate();
        match (self.rms_method_invalid(), ratios) {
            (Some(why), Some(r)) => format!("not valid: {why}, {r}; see MTVV/VDV"),
            (Some(why), None) => format!("not valid: {why}; see MTVV/VDV"),
            (None, _) => match self.label_qualifier() {
                Some(r) => format!("{} (may underestimate: {r})", comfort_label(self.rms)),
                None => comfort_label(self.rms).to_string(),
            },
        }
    }
}

/// ISO 2631-1 (C.2.3) comfort wording for a weighted rms (m/s^2). The
/// standard's bands overlap (less than 0.315; 0.315-0.63; 0.5-1; 0.8-1.6;
/// 1.25-2.5; more than 2); here each band runs up to its own upper limit, so the label changes
/// at 0.315, 0.63, 1.0, 1.6 and 2.5 m/s^2 (the lower label is kept
/// throughout an overlap).
pub fn comfort_label(a_w_rms_m_s2: f64) -> &'static str {
    if a_w_rms_m_s2.is_nan() {
        return "undefined";
    }
    COMFORT_BANDS
        .iter()
        .find(|(upper, _)| a_w_rms_m_s2 < *upper)
        .map_or("extremely uncomfortable", |(_, label)| label)
}

/// The comfort scale of [`comfort_label`]: each label with the weighted rms
/// (m/s^2) below which it applies; above the last, "extremely uncomfortable".
pub const COMFORT_BANDS: [(f64, &str); 5] = [
    (0.315, "not uncomfortable"),
    (0.63, "a little uncomfortable"),
    (1.0, "fairly uncomfortable"),
    (1.6, "uncomfortable"),
    (2.5, "very uncomfortable"),
];
