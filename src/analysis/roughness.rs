//! Road roughness measures of a uniformly sampled profile (CONVENTIONS §8):
//! the International Roughness Index (ASTM E1926, Sayers' golden car) and
//! the ISO 8608 class estimate from the displacement PSD.

use super::{invalid, welch_psd, AnalysisError, PsdEstimate, RunningStats};
use crate::road::{ISO8608_CLASSES, ISO8608_N0_CYCLE_PER_M};
use nalgebra::{Matrix4, Matrix5, Vector4};

/// Golden car tyre rate over sprung mass k_t / m_s (1/s^2), ASTM E1926.
pub const GOLDEN_CAR_KT_PER_MS: f64 = 653.0;
/// Golden car suspension rate over sprung mass k_s / m_s (1/s^2).
pub const GOLDEN_CAR_KS_PER_MS: f64 = 63.3;
/// Golden car damping over sprung mass c_s / m_s (1/s).
pub const GOLDEN_CAR_CS_PER_MS: f64 = 6.0;
/// Golden car unsprung over sprung mass m_u / m_s.
pub const GOLDEN_CAR_MU_PER_MS: f64 = 0.15;
/// IRI simulation speed, 80 km/h (m/s).
pub const IRI_SPEED_M_S: f64 = 80.0 / 3.6;
/// Base length of the moving average applied to the profile (m).
pub const IRI_BASELINE_M: f64 = 0.25;
/// Length over which the initial slope is taken (m).
pub const IRI_INITIAL_LENGTH_M: f64 = 11.0;

/// The golden car's state equation x' = A x + B y in time, state
/// x = (z_s, z_s', z_u, z_u'), input the profile y under the tyre:
/// z_s'' = -K2 (z_s - z_u) - C (z_s' - z_u'),
/// mu z_u'' = K2 (z_s - z_u) + C (z_s' - z_u') - K1 (z_u - y),
/// K1 = k_t/m_s, K2 = k_s/m_s, C = c_s/m_s, mu = m_u/m_s (Sayers 1995).
pub fn golden_car_state_equation() -> (Matrix4<f64>, Vector4<f64>) {
    let (k1, k2, c, mu) = (
        GOLDEN_CAR_KT_PER_MS,
        GOLDEN_CAR_KS_PER_MS,
        GOLDEN_CAR_CS_PER_MS,
        GOLDEN_CAR_MU_PER_MS,
    );
    #[rustfmt::skip]
    let a = Matrix4::new(
        0.0, 1.0, 0.0, 0.0,
        -k2, -c, k2, c,
        0.0, 0.0, 0.0, 1.0,
        k2 / mu, c / mu, -(k1 + k2) / mu, -c / mu,
    );
    (a, Vector4::new(0.0, 0.0, 0.0, k1 / mu))
}

/// The IRI of one profile, with the length it was taken over.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Iri {
    /// Mean |ds/dx| of the golden car's suspension stroke s (m/km).
    pub iri_m_per_km: f64,
    /// Length of the profile, (samples - 1) * spacing (m).
    pub length_m: f64,
}

fn check_profile(elevation_m: &[f64], spacing_m: f64) -> Result<(), AnalysisError> {
    if !(spacing_m.is_finite() && spacing_m > 0.0) {
        return Err(invalid("spacing_m", spacing_m, "a finite spacing > 0 in m"));
    }
    if let Some(i) = elevation_m.iter().position(|z| !z.is_finite()) {
        return Err(invalid(
            "elevation_m",
            format!("{} at sample {i}", elevation_m[i]),
            "finite elevations in m",
        ));
    }
    Ok(())
}

/// International Roughness Index (ASTM E1926) of `elevation_m` sampled
/// every `spacing_m`, as CONVENTIONS §8 defines it:
///
/// 1. the profile, linear between its samples, is smoothed by a moving
///    average of base b = 0.25 m; the golden car is driven by the slope of
///    the smoothed profile at each sample, (p(x_i + b) - p(x_i)) / b, held
///    over the step. E1926 takes the base as k = max(1, round(b / dx))
///    samples; that is the same whenever b / dx is whole (1, 5, 10 cm ...)
///    but 0.3 m at 10 cm, where the exact base keeps the IRI within 1 % of
///    the 1 cm value. For dx >= b the slope is the profile's own,
///    (p_i+1 - p_i) / dx, as in E1926;
/// 2. the state is taken in slope form (every state differentiated in x,
///    so the input is the profile slope and w_0 - w_2 is ds/dx directly),
///    stepped exactly over dt = dx / (80 km/h): w_i+1 = Phi w_i + Gamma y_i,
///    Phi = e^(A dt), Gamma = (integral over dt of e^(A t)) B, both from one
///    matrix exponential of [[A, B], [0, 0]] dt (Van Loan), computed once;
///    so the result does not depend on an integration step;
/// 3. the state starts with both masses on the profile's mean slope over
///    its first 11 m (w = (s0, 0, s0, 0)), and
///    IRI = 1000 * mean over the steps of |w_0 - w_2| (m/km).
pub fn iri(elevation_m: &[f64], spacing_m: f64) -> Result<Iri, AnalysisError> {
    check_profile(elevation_m, spacing_m)?;
    // x_i + b = x_(i+m) + f dx: the smoothing base in whole samples m plus
    // a fraction f of the next interval (b = dx when dx >= b).
    let base_m = IRI_BASELINE_M.max(spacing_m);
    let ratio = base_m / spacing_m;
    let mut m = (ratio + 1e-9).floor() as usize;
    let mut f = ratio - m as f64;
    if f < 1e-9 {
        f = 0.0;
    }
    if m == 0 {
        (m, f) = (1, 0.0);
    }
    let reach = m + usize::from(f > 0.0);
    let n = elevation_m.len();
    if n <= reach {
        return Err(invalid(
            "elevation_m",
            format!("{n} samples ({} m)", n.saturating_sub(1) as f64 * spacing_m),
            &format!(
                "a profile longer than the {IRI_BASELINE_M} m moving average ({} samples at {spacing_m} m)",
                reach + 1
            ),
        ));
    }
    let (phi, gamma) = golden_car_step(spacing_m / IRI_SPEED_M_S);
    let i11 = ((IRI_INITIAL_LENGTH_M / spacing_m).round() as usize).clamp(1, n - 1);
    let s0 = (elevation_m[i11] - elevation_m[0]) / (i11 as f64 * spacing_m);
    let mut w = [s0, 0.0, s0, 0.0];
    let inv_base = 1.0 / base_m;
    let steps = n - reach;
    let mut sum = 0.0;
    for i in 0..steps {
        let ahead = if f > 0.0 {
            elevation_m[i + m] + f * (elevation_m[i + m + 1] - elevation_m[i + m])
        } else {
            elevation_m[i + m]
        };
        let y = (ahead - elevation_m[i]) * inv_base;
        let mut next = [0.0; 4];
        for (r, out) in next.iter_mut().enumerate() {
            *out = phi[r][0] * w[0]
                + phi[r][1] * w[1]
                + phi[r][2] * w[2]
                + phi[r][3] * w[3]
                + gamma[r] * y;
        }
        w = next;
        sum += (w[0] - w[2]).abs();
    }
    Ok(Iri {
        iri_m_per_km: 1000.0 * sum / steps as f64,
        length_m: (n - 1) as f64 * spacing_m,
    })
}

/// Phi = e^(A dt) and Gamma = integral_0^dt e^(A t) dt B of the golden car,
/// from exp([[A, B], [0, 0]] dt) = [[Phi, Gamma], [0, 1]].
fn golden_car_step(dt_s: f64) -> ([[f64; 4]; 4], [f64; 4]) {
    let (a, b) = golden_car_state_equation();
    let mut m = Matrix5::zeros();
    m.fixed_view_mut::<4, 4>(0, 0).copy_from(&(a * dt_s));
    m.fixed_view_mut::<4, 1>(0, 4).copy_from(&(b * dt_s));
    let e = m.exp();
    let mut phi = [[0.0; 4]; 4];
    let mut gamma = [0.0; 4];
    for r in 0..4 {
        for c in 0..4 {
            phi[r][c] = e[(r, c)];
        }
        gamma[r] = e[(r, 4)];
    }
    (phi, gamma)
}

/// Lower and upper spatial frequency of the ISO 8608 fit (cycle/m),
/// 0.011-2.83: the outer edges of the third-octave bands centred on
/// 2^(j/3) cycle/m, j = -19 ..= 4 (eight octaves, 2^-6.5 to 2^1.5).
pub const ISO8608_FIT_BAND_CYCLE_PER_M: (f64, f64) = (
    0.015625 / std::f64::consts::SQRT_2,
    2.0 * std::f64::consts::SQRT_2,
);

/// An ISO 8608 class estimate of a profile.
#[derive(Debug, Clone, PartialEq)]
pub struct Iso8608Fit {
    /// Fitted G_d(n0) (m^3) of G_d(n) = G_d(n0) (n / n0)^-2, n0 = 0.1 cycle/m.
    pub gd_n0_m3: f64,
    /// The class whose band holds `gd_n0_m3` ("A".."H").
    pub class: &'static str,
    /// Centres (cycle/m) of the third-octave bands used in the fit.
    pub band_centre_cycle_per_m: Vec<f64>,
    /// Mean displacement PSD (m^3) of each band used.
    pub band_psd_m3: Vec<f64>,
    /// Number of PSD bins in each band used (the band's weight in the fit).
    pub band_bins: Vec<usize>,
    /// The Welch displacement PSD (frequency in cycle/m, density in m^3,
    /// one-sided) the bands average.
    pub psd: PsdEstimate,
}

/// The ISO 8608 class of G_d(n0) (m^3): the one whose band holds it, the
/// bands bounded by the geometric means of neighbouring classes'
/// G_d(n0) (32e-6 between A and B, 128e-6 between B and C, ...); A below
/// 32e-6 (a flat road, 0, is A), H from 131072e-6 up.
pub fn iso8608_class_of(gd_n0_m3: f64) -> &'static str {
    for pair in ISO8608_CLASSES.windows(2) {
        if gd_n0_m3 < (pair[0].1 * pair[1].1).sqrt() {
            return pair[0].0;
        }
    }
    ISO8608_CLASSES[ISO8608_CLASSES.len() - 1].0
}

/// ISO 8608 class estimate (CONVENTIONS §8) of `elevation_m` sampled every
/// `spacing_m`:
///
/// 1. the one-sided displacement PSD by Welch's method (Hann, 50 % overlap,
///    segment mean removed; [`welch_psd`] with the sample rate 1/dx, so
///    frequencies are in cycle/m and densities in m^3), segments of the
///    largest power of two <= a quarter of the profile; bins 0 and 1 (the
///    removed mean and its window leakage) are not used;
/// 2. G_d(n) = G_d(n0) (n/n0)^-2 is fitted over 0.011-2.83 cycle/m by least
///    squares in log-log with the slope fixed at -2, every PSD bin in the
///    range weighing the same, the log taken of third-octave band means
///    (ISO 8608's band representation) rather than of single bins, whose
///    chi-square scatter would bias a mean of logs low (by ~5 % on 1 km):
///    ln G_d(n0) = sum_b N_b r_b / sum_b N_b, r_b = ln(mean of the PSD over
///    band b's N_b bins) - ln(mean of (n/n0)^-2 over the same bins), which
///    is exact for a PSD of the fitted shape;
/// 3. the class is [`iso8608_class_of`] the fitted G_d(n0).
///
/// Equal weights per band instead would let the few, noisy bins of the
/// lowest octaves decide: on 1 km of the crate's class C road that scatters
/// by +-5 % around -7 % (the first-order model's roll-off below 0.05
/// cycle/m), against +-2 % around 0 here.
pub fn fit_iso8608(elevation_m: &[f64], spacing_m: f64) -> Result<Iso8608Fit, AnalysisError> {
    check_profile(elevation_m, spacing_m)?;
    let n = elevation_m.len();
    if n < 64 {
        return Err(invalid(
            "elevation_m",
            format!("{n} samples"),
            "at least 64 samples for a displacement PSD",
        ));
    }
    let mut segment_len = 16usize;
    while segment_len * 2 <= n / 4 {
        segment_len *= 2;
    }
    let psd = welch_psd(elevation_m, 1.0 / spacing_m, segment_len)?;
    let n0 = ISO8608_N0_CYCLE_PER_M;
    const BANDS: usize = 24;
    const FIRST_BAND: i32 = -19;
    let mut g_sum = [0.0; BANDS];
    let mut shape_sum = [0.0; BANDS];
    let mut bins = [0usize; BANDS];
    let (lo, hi) = ISO8608_FIT_BAND_CYCLE_PER_M;
    for (&f, &g) in psd.frequency_hz.iter().zip(&psd.density).skip(2) {
        if f >= lo && f < hi {
            // Band j holds 2^((j - 0.5)/3) <= f < 2^((j + 0.5)/3).
            let j = (3.0 * f.log2() + 0.5).floor() as i32 - FIRST_BAND;
            let b = j.clamp(0, BANDS as i32 - 1) as usize;
            g_sum[b] += g;
            shape_sum[b] += (f / n0).powi(-2);
            bins[b] += 1;
        }
    }
    let (mut band_centre, mut band_psd, mut band_bins) = (Vec::new(), Vec::new(), Vec::new());
    let (mut weighted_log, mut total_bins) = (0.0, 0usize);
    for b in 0..BANDS {
        if bins[b] == 0 {
            continue;
        }
        let g_mean = g_sum[b] / bins[b] as f64;
        band_centre.push(2f64.powf((b as i32 + FIRST_BAND) as f64 / 3.0));
        band_psd.push(g_mean);
        band_bins.push(bins[b]);
        weighted_log += bins[b] as f64 * (g_mean.ln() - (shape_sum[b] / bins[b] as f64).ln());
        total_bins += bins[b];
    }
    if total_bins == 0 {
        // The shortest profile at this spacing that has a bin: a segment
        // of L samples (a power of 2, at least 16, at most n/4 above 16)
        // resolves 1/(L dx) cycle/m, which must lie below the last band's
        // upper edge 2^(1.5) = 2.83 cycle/m.
        let mut l = 16usize;
        while 1.0 / (l as f64 * spacing_m) >= 2f64.powf(1.5) && l < 1 << 40 {
            l *= 2;
        }
        let n_min = if l > 16 { 4 * l } else { 64 };
        return Err(invalid(
            "elevation_m",
            format!("{n} samples at {spacing_m} m"),
            &format!(
                "a profile of at least {n_min} samples ({} m at {spacing_m} m spacing) and fine enough for PSD bins within 0.011-2.83 cycle/m",
                rounded_m((n_min - 1) as f64 * spacing_m)
            ),
        ));
    }
    let gd_n0_m3 = (weighted_log / total_bins as f64).exp();
    Ok(Iso8608Fit {
        gd_n0_m3,
        class: iso8608_class_of(gd_n0_m3),
        band_centre_cycle_per_m: band_centre,
        band_psd_m3: band_psd,
        band_bins,
        psd,
    })
}

/// Every roughness measure of one profile (one row of a roughness table).
#[derive(Debug, Clone, PartialEq)]
pub struct RoadRoughness {
    /// Profile length, (samples - 1) * spacing (m).
    pub length_m: f64,
    /// Rms of the elevation about its mean (m).
    pub rms_elevation_m: f64,
    /// IRI (m/km).
    pub iri_m_per_km: f64,
    /// ISO 8608 class estimate.
    pub iso8608: Iso8608Fit,
}

/// [`iri`], [`fit_iso8608`] and the rms elevation of one profile.
pub fn road_roughness(elevation_m: &[f64], spacing_m: f64) -> Result<RoadRoughness, AnalysisError> {
    let iri = iri(elevation_m, spacing_m)?;
    let iso8608 = fit_iso8608(elevation_m, spacing_m)?;
    let mut stats = RunningStats::new();
    stats.extend(elevation_m);
    Ok(RoadRoughness {
        length_m: iri.length_m,
        rms_elevation_m: stats.std(),
        iri_m_per_km: iri.iri_m_per_km,
        iso8608,
    })
}

/// A length in metres to the millimetre, for messages.
fn rounded_m(m: f64) -> String {
    format!("{}", (m * 1e3).round() / 1e3)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn class_bounds_are_the_geometric_means() {
        assert_eq!(iso8608_class_of(0.0), "A");
        assert_eq!(iso8608_class_of(31.9e-6), "A");
        assert_eq!(iso8608_class_of(32.1e-6), "B");
        assert_eq!(iso8608_class_of(256e-6), "C");
        assert_eq!(iso8608_class_of(511e-6), "C");
        assert_eq!(iso8608_class_of(513e-6), "D");
        assert_eq!(iso8608_class_of(1.0), "H");
    }

    #[test]
    fn step_matrices_match_a_fine_euler_integration() {
        // Phi, Gamma over 1 ms against 10^4 explicit Euler substeps: agree
        // to the substeps' O(dt) error, ~1e-4 relative here.
        let dt = 1e-3;
        let (phi, gamma) = golden_car_step(dt);
        let (a, b) = golden_car_state_equation();
        let h = dt / 1e4;
        let mut x = Vector4::new(1.0, 0.0, 0.0, 0.0);
        let mut xg = Vector4::zeros();
        for _ in 0..10_000 {
            x += a * x * h;
            xg += (a * xg + b) * h;
        }
        for r in 0..4 {
            assert!((phi[r][0] - x[r]).abs() < 1e-3 * (1.0 + x[r].abs()), "{r}");
            assert!(
                (gamma[r] - xg[r]).abs() < 1e-3 * (1e-3 + xg[r].abs()),
                "{r}"
            );
        }
    }

    #[test]
    fn bad_inputs_are_errors() {
        assert!(iri(&[0.0; 10], 0.0).is_err());
        // The 0.25 m base at 0.1 m reaches 3 samples ahead: 3 are too few.
        assert!(iri(&[0.0; 3], 0.1).is_err());
        assert_eq!(iri(&[0.0; 4], 0.1).unwrap().iri_m_per_km, 0.0);
        assert!(iri(&[0.0, f64::NAN, 0.0, 0.0, 0.0], 0.1).is_err());
        assert!(fit_iso8608(&[0.0; 10], 0.1).is_err());
    }
}
