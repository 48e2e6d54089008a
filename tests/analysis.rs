//! Signal analysis: statistics, Welch PSD/FRF and ISO 2631-1 (CONVENTIONS §6).

use rand::{RngExt, SeedableRng};
use rand_distr::StandardNormal;
use rand_pcg::Pcg64;
use ridesim::analysis::*;
use std::f64::consts::PI;

fn white(n: usize, sigma: f64, seed: u64) -> Vec<f64> {
    let mut rng = Pcg64::seed_from_u64(seed);
    (0..n)
        .map(|_| sigma * rng.sample::<f64, _>(StandardNormal))
        .collect()
}

fn db(x: f64) -> f64 {
    20.0 * x.log10()
}

#[test]
fn rms_and_running_stats() {
    assert!((rms(&[3.0, 4.0]) - 12.5f64.sqrt()).abs() < 1e-15);
    assert_eq!(rms(&[]), 0.0);
    let x: Vec<f64> = white(10_000, 2.0, 1).iter().map(|v| v + 5.0).collect();
    let mut s = RunningStats::new();
    s.extend(&x);
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let std = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n).sqrt();
    assert_eq!(s.count(), 10_000);
    assert!((s.mean() - mean).abs() < 1e-12);
    assert!((s.std() - std).abs() < 1e-12);
    assert!((s.rms() - rms(&x)).abs() < 1e-12);
    // rms^2 = mean^2 + std^2 (population moments).
    assert!((s.rms().powi(2) - mean * mean - std * std).abs() < 1e-9);
    assert_eq!(s.min(), x.iter().cloned().fold(f64::INFINITY, f64::min));
    assert_eq!(s.max(), x.iter().cloned().fold(f64::NEG_INFINITY, f64::max));
}

#[test]
fn white_noise_psd_level_is_two_sigma_squared_over_fs() {
    // sigma = 2, f_s = 100 Hz: one-sided level 2 sigma^2 / f_s = 0.08 m^2/Hz.
    // 200k samples, N = 256: K = 1561 segments x 127 interior bins; the mean
    // level has relative std ~ 1/sqrt(K x 127 / 1.5) = 0.3 %, tolerance 1.5 %.
    let x = white(200_000, 2.0, 2);
    let psd = welch_psd(&x, 100.0, 256).unwrap();
    assert_eq!(psd.frequency_hz.len(), 129);
    assert!((psd.frequency_hz[128] - 50.0).abs() < 1e-12);
    let interior = &psd.density[1..128];
    let level = interior.iter().sum::<f64>() / interior.len() as f64;
    assert!((level / 0.08 - 1.0).abs() < 0.015, "level {level}");
    // Parseval: sum(PSD) df = variance 4 (DC is ~0 after mean removal).
    let var: f64 = psd.density.iter().sum::<f64>() * 100.0 / 256.0;
    assert!((var / 4.0 - 1.0).abs() < 0.015, "variance {var}");
}

#[test]
fn sine_psd_integrates_to_half_amplitude_squared() {
    // A = 1.5: mean square A^2/2 = 1.125, on a bin (10 Hz) and between bins (10.37 Hz).
    let fs = 1000.0;
    for &f in &[10.0, 10.37] {
        let x: Vec<f64> = (0..60_000)
            .map(|i| 1.5 * (2.0 * PI * f * i as f64 / fs + 0.3).sin())
            .collect();
        let psd = welch_psd(&x, fs, 1000).unwrap();
        let power: f64 = psd.density.iter().sum::<f64>() * fs / 1000.0;
        assert!((power / 1.125 - 1.0).abs() < 0.01, "f = {f}: {power}");
        let peak = psd
            .density
            .iter()
            .cloned()
            .enumerate()
            .fold((0, 0.0), |m, (i, p)| if p > m.1 { (i, p) } else { m });
        assert!((psd.frequency_hz[peak.0] - f).abs() <= 1.0);
    }
}

#[test]
fn frf_of_first_and_second_order_filters_within_1_db() {
    // y1[k] = a y1[k-1] + (1 - a) x[k]: H1(w) = (1 - a) / (1 - a e^(-jw)).
    // y2: resonator y[k] = 2 r cos(w0) y[k-1] - r^2 y[k-2] + x[k]: H2 = 1 / (1 - 2 r cos w0 e^-jw + r^2 e^-2jw).
    // Noise-free outputs: coherence ~ 1, H1 estimate = exact up to leakage.
    let fs = 1000.0;
    let x = white(200_000, 1.0, 3);
    let a = 0.95;
    let (r, w0) = (0.98, 2.0 * PI * 50.0 / fs);
    let mut frf = WelchFrf::new(fs, 2048, 2).unwrap();
    let (mut y1, mut y2, mut y2_1) = (0.0, 0.0, 0.0);
    for &xi in &x {
        y1 = a * y1 + (1.0 - a) * xi;
        let y2n = 2.0 * r * w0.cos() * y2 - r * r * y2_1 + xi;
        y2_1 = y2;
        y2 = y2n;
        frf.push(xi, &[y1, y2]);
    }
    assert_eq!(frf.segments(), (200_000 - 2048) / 1024 + 1);
    let est = frf.finish().unwrap();
    let mut worst = [0.0f64; 2];
    for (k, &f) in est[0].frequency_hz.iter().enumerate() {
        if !(1.0..=400.0).contains(&f) {
            continue;
        }
        let z = Complex::from_polar(1.0, -2.0 * PI * f / fs);
        let h1 = (1.0 - a) / (1.0 - a * z);
        let h2 = 1.0 / (1.0 - 2.0 * r * w0.cos() * z + r * r * z * z);
        for (j, h) in [h1, h2].iter().enumerate() {
            let err = (db(est[j].gain[k]) - db(h.norm())).abs();
            worst[j] = worst[j].max(err);
            assert!(
                est[j].coherence[k] > 0.99,
                "output {j} at {f} Hz: coherence {}",
                est[j].coherence[k]
            );
        }
    }
    eprintln!(
        "worst gain errors: first order {:.4} dB, resonator {:.4} dB",
        worst[0], worst[1]
    );
    assert!(worst[0] < 1.0 && worst[1] < 1.0);
}

#[test]
fn frf_of_noisy_output_has_the_closed_form_coherence() {
    // y = x + n with n independent of the same variance: H1 = 1 (unbiased),
    // coherence = S_x / (S_x + S_n) = 0.5. With K = 389 segments the bin
    // average is tight; tolerance 0.03 on the coherence, 0.05 on the gain.
    let x = white(200_000, 1.0, 4);
    let n = white(200_000, 1.0, 5);
    let mut frf = WelchFrf::new(500.0, 1024, 1).unwrap();
    for (xi, ni) in x.iter().zip(&n) {
        frf.push(*xi, &[xi + ni]);
    }
    let est = &frf.finish().unwrap()[0];
    let m = est.gain.len() as f64;
    let coh = est.coherence.iter().sum::<f64>() / m;
    let gain = est.gain.iter().sum::<f64>() / m;
    assert!((coh - 0.5).abs() < 0.03, "coherence {coh}");
    assert!((gain - 1.0).abs() < 0.05, "gain {gain}");
}

#[test]
fn pure_delay_has_unit_gain_and_linear_phase() {
    // y[k] = x[k - 7] at 1 kHz: H = e^(-j w 7 ms). With N = 4096 the Hann
    // window's overlap loss for a 7-sample shift is ~ 1e-5 in |H|.
    let fs = 1000.0;
    let d = 7;
    let x = white(100_000, 1.0, 6);
    let mut frf = WelchFrf::new(fs, 4096, 1).unwrap();
    for k in d..x.len() {
        frf.push(x[k], &[x[k - d]]);
    }
    let est = &frf.finish().unwrap()[0];
    for (k, &f) in est.frequency_hz.iter().enumerate() {
        let expected = Complex::from_polar(1.0, -2.0 * PI * f * d as f64 / fs);
        let phase_err = (est.h1[k] / expected).arg().abs();
        assert!(
            (est.gain[k] - 1.0).abs() < 0.01,
            "gain at {f}: {}",
            est.gain[k]
        );
        assert!(phase_err < 0.01, "phase at {f} Hz off by {phase_err} rad");
        assert!(est.coherence[k] > 0.98);
    }
}

#[test]
fn welch_streaming_chunks_and_errors() {
    let x = white(10_000, 1.0, 7);
    let y: Vec<f64> = x.iter().map(|v| 2.0 * v).collect();
    let mut a = WelchFrf::new(100.0, 512, 1).unwrap();
    let mut b = WelchFrf::new(100.0, 512, 1).unwrap();
    for (xi, yi) in x.iter().zip(&y) {
        a.push(*xi, &[*yi]);
    }
    b.push_chunk(&x[..3000], &[&y[..3000]]);
    b.push_chunk(&x[3000..], &[&y[3000..]]);
    assert_eq!(a.finish().unwrap(), b.finish().unwrap());
    // Bins k f_s / N; up_to keeps f <= 10 Hz: k = 1..=51 (51 x 100/512 = 9.96 Hz).
    let cut = a.finish().unwrap()[0].up_to(10.0);
    assert_eq!(cut.frequency_hz.len(), 51);
    assert!((cut.frequency_hz[50] - 51.0 * 100.0 / 512.0).abs() < 1e-12);
    // Gain exactly 2 (y = 2x), within rounding.
    assert!(a.finish().unwrap()[0]
        .gain
        .iter()
        .all(|g| (g - 2.0).abs() < 1e-12));

    let mut short = WelchFrf::new(1000.0, 20_000, 2).unwrap();
    for _ in 0..19_999 {
        short.push(0.0, &[0.0, 0.0]);
    }
    let msg = short.finish().unwrap_err().to_string();
    assert!(
        msg.contains("19999 samples") && msg.contains("20000") && msg.contains("20 s"),
        "{msg}"
    );
    assert!(WelchFrf::new(1000.0, 2, 1).is_err());
    assert!(WelchFrf::new(0.0, 64, 1).is_err());
    let mut wrong = WelchFrf::new(100.0, 8, 2).unwrap();
    wrong.push(1.0, &[1.0]);
    assert!(matches!(
        wrong.finish(),
        Err(AnalysisError::OutputCountMismatch {
            got: 1,
            expected: 2
        })
    ));
}

#[test]
fn wk_magnitude_matches_check_values() {
    // CHECK-VALUES.md, ISO 2631-1 Wk magnitude, to 1e-3 relative.
    for &(f, w) in &[
        (0.5, 0.4182),
        (1.0, 0.4825),
        (2.0, 0.5314),
        (4.0, 0.9672),
        (6.3, 1.054),
        (8.0, 1.0364),
        (16.0, 0.7687),
    ] {
        let got = wk_magnitude(f);
        assert!(
            (got / w - 1.0).abs() < 1e-3,
            "Wk({f}) = {got}, expected {w}"
        );
    }
}

#[test]
fn wk_filter_steady_state_gain_matches_the_analog_weighting() {
    // Sines at fs = 1 kHz; after 20 s the 0.4 Hz high-pass transient has
    // decayed (time constant 1/(zeta w1) = 0.56 s); amplitude from the rms of
    // the last 10 s (integer periods) x sqrt(2). Expected: |Wk(f)| within 1.5 %
    // (bilinear warping, pre-warped per section, is < 0.1 % below 30 Hz).
    let fs = 1000.0;
    let mut worst: f64 = 0.0;
    for &f in &[0.5, 1.0, 2.0, 4.0, 6.3, 8.0, 12.5, 16.0, 25.0, 30.0] {
        let mut filt = WkFilter::new(fs).unwrap();
        let n = 30_000;
        let y: Vec<f64> = (0..n)
            .map(|i| filt.process((2.0 * PI * f * i as f64 / fs).sin()))
            .collect();
        let gain = rms(&y[20_000..]) * 2f64.sqrt();
        let rel = gain / wk_magnitude(f) - 1.0;
        worst = worst.max(rel.abs());
        assert!(rel.abs() < 0.015, "{f} Hz: {gain} vs {}", wk_magnitude(f));
    }
    eprintln!(
        "worst WkFilter gain error below 30 Hz: {:.3} %",
        worst * 100.0
    );
    assert!(WkFilter::new(200.0).is_err());
}

#[test]
fn wd_and_we_magnitudes_match_check_values() {
    // CHECK-VALUES.md "Full car", ISO 2631-1 weighting magnitudes (Annex A
    // with f3 = f4 = 2 Hz (Wd) or 1 Hz (We), Q4 = 0.63, no H_s), to 1e-3
    // relative (the table's 4 digits).
    use ridesim::analysis::{weighting_magnitude, Weighting};
    let freqs = [0.5, 1.0, 2.0, 4.0, 8.0, 16.0];
    let wd = [0.8528, 1.0110, 0.8902, 0.5119, 0.2531, 0.1254];
    let we = [0.8624, 0.8798, 0.5115, 0.2531, 0.1254, 0.0625];
    for (i, &f) in freqs.iter().enumerate() {
        for (w, expect) in [(Weighting::Wd, wd[i]), (Weighting::We, we[i])] {
            let got = weighting_magnitude(w, f);
            assert!(
                (got / expect - 1.0).abs() < 1e-3,
                "{w:?}({f}) = {got}, expected {expect}"
            );
        }
    }
    // Wk through the general weighting is the Wk of the ride runs.
    assert_eq!(weighting_magnitude(Weighting::Wk, 6.3), wk_magnitude(6.3));
}

#[test]
fn a_sine_of_known_amplitude_reads_back_through_each_weighting() {
    // A sine of amplitude A at f, filtered from rest at 1 kHz: after the
    // 0.4 Hz high-pass transient (time constant 0.56 s) has decayed, the
    // weighted rms over whole periods is A |W(f)| / sqrt 2, within 1 %
    // (bilinear transform, pre-warped per section).
    use ridesim::analysis::{weighting_magnitude, Weighting, WkFilter};
    let fs = 1000.0;
    let amplitude = 0.7;
    for w in [Weighting::Wk, Weighting::Wd, Weighting::We] {
        for &f in &[0.5, 1.0, 2.0, 5.0, 10.0] {
            let mut filt = WkFilter::with_weighting(w, fs).unwrap();
            let n = 30_000;
            let y: Vec<f64> = (0..n)
                .map(|i| filt.process(amplitude * (2.0 * PI * f * i as f64 / fs).sin()))
                .collect();
            let got = rms(&y[20_000..]);
            let expect = amplitude * weighting_magnitude(w, f) / 2f64.sqrt();
            assert!(
                (got / expect - 1.0).abs() < 0.01,
                "{w:?} {f} Hz: rms {got} vs {expect}"
            );
        }
    }
}

#[test]
fn point_vibration_total_value_combines_the_axes_with_their_factors() {
    // a_v = sqrt(ax^2 + ay^2 + az^2 + (0.63 arx)^2 + (0.40 ary)^2): with
    // ax = ay = 0, az = 0.6, arx = 1, ary = 0.5: sqrt(0.36 + 0.3969 + 0.04)
    // = 0.89269...
    use ridesim::analysis::point_vibration_total_m_s2;
    let av = point_vibration_total_m_s2(0.0, 0.0, 0.6, 1.0, 0.5);
    assert!((av - (0.36f64 + 0.3969 + 0.04).sqrt()).abs() < 1e-15);
    assert_eq!(point_vibration_total_m_s2(0.3, 0.4, 0.0, 0.0, 0.0), 0.5);
}

#[test]
fn weighted_rms_time_domain_matches_frequency_domain() {
    // White noise sigma = 1 at 1 kHz: the time-domain Wk rms equals
    // sqrt(integral |Wk|^2 G df) of its Welch PSD, within 3 % (statistics of
    // 120 s of noise ~ 1 %, analog-vs-digital Wk above 100 Hz ~ 1 %).
    let fs = 1000.0;
    let x = white(120_000, 1.0, 8);
    let time = weighted_rms(&x, fs).unwrap();
    let psd = welch_psd(&x, fs, 4096).unwrap();
    let freq = weighted_rms_from_psd(&psd.frequency_hz, &psd.density);
    eprintln!("weighted rms of unit white noise: time {time:.4}, frequency {freq:.4}");
    assert!((time / freq - 1.0).abs() < 0.03, "{time} vs {freq}");
    // A 4 Hz sine of amplitude 1: a_w = |Wk(4)| / sqrt2 = 0.6839.
    let s: Vec<f64> = (0..60_000)
        .map(|i| (2.0 * PI * 4.0 * i as f64 / fs).sin())
        .collect();
    let aw = weighted_rms(&s, fs).unwrap();
    assert!((aw / (0.9672 / 2f64.sqrt()) - 1.0).abs() < 0.01, "{aw}");
}

#[test]
fn vdv_of_a_sine() {
    // VDV of A sin(2 pi f t) over T (integer periods) = (3/8 A^4 T)^(1/4): the
    // rectangle rule is exact for sin^4 on a uniform grid over whole periods.
    let (a, f, fs, t) = (1.2, 5.0, 1000.0, 10.0);
    let n = (t * fs) as usize;
    let s: Vec<f64> = (0..n)
        .map(|i| a * (2.0 * PI * f * i as f64 / fs).sin())
        .collect();
    let expected = (3.0 / 8.0 * a.powi(4) * t).powf(0.25);
    let got = vdv(&s, fs).unwrap();
    assert!((got / expected - 1.0).abs() < 1e-9, "{got} vs {expected}");
    let mut stream = Vdv::new(fs).unwrap();
    s.iter().for_each(|&v| stream.push(v));
    assert_eq!(stream.value(), got);
}

#[test]
fn comfort_labels_follow_iso_2631_wording() {
    assert_eq!(comfort_label(0.2), "not uncomfortable");
    assert_eq!(comfort_label(0.315), "a little uncomfortable");
    assert_eq!(comfort_label(0.55), "a little uncomfortable"); // overlap 0.5-0.63: lower kept
    assert_eq!(comfort_label(0.7), "fairly uncomfortable");
    assert_eq!(comfort_label(0.9), "fairly uncomfortable");
    // CHECK-VALUES quarter car class C: 1.007 (40 km/h) and 1.423 (80 km/h).
    assert_eq!(comfort_label(1.007), "uncomfortable");
    assert_eq!(comfort_label(1.423), "uncomfortable");
    assert_eq!(comfort_label(2.0), "very uncomfortable");
    assert_eq!(comfort_label(3.0), "extremely uncomfortable");
    assert_eq!(comfort_label(f64::NAN), "undefined");
}

#[test]
fn a_sines_crest_factor_is_sqrt2_and_its_mtvv_its_rms() {
    // a_w = A sin(2 pi 5 t) at 1 kHz over 10 s: 200 samples a period, one
    // on each crest, so peak = A and rms = A / sqrt 2 (whole periods):
    // crest factor sqrt 2. Every full 1 s window holds 5 whole periods, so
    // the running rms there is A / sqrt 2 exactly and the earlier partial
    // windows are smaller: MTVV = rms. VDV = (A^4 T 3/8)^(1/4) (mean of
    // sin^4 = 3/8). The rms method is valid (1.41 <= 9, 1.0 <= 1.5,
    // (3/8)^(1/4) / (1/sqrt 2) = 1.107 <= 1.75).
    let (fs, a) = (1000.0, 2.0);
    let mut m = WeightedMeasures::new(fs).unwrap();
    for k in 0..10_000 {
        m.push(a * (2.0 * PI * 5.0 * k as f64 / fs).sin());
    }
    let s = m.summary();
    assert!((s.rms - a / 2f64.sqrt()).abs() < 1e-12, "{}", s.rms);
    assert!((s.crest_factor.unwrap() - 2f64.sqrt()).abs() < 1e-12);
    assert!((s.mtvv - s.rms).abs() < 1e-12, "{} {}", s.mtvv, s.rms);
    let vdv = (a.powi(4) * 10.0 * 3.0 / 8.0).powf(0.25);
    assert!((s.vdv - vdv).abs() < 1e-9, "{} {vdv}", s.vdv);
    assert_eq!(s.rms_method_invalid(), None);
    assert_eq!(s.may_underestimate(), None);
    assert_eq!(s.comfort(), comfort_label(s.rms));
}

#[test]
fn an_isolated_pulse_is_a_shock_the_rms_method_underrates() {
    // 10 s at 1 kHz, at rest but for a rectangular pulse a_w = 2 m/s^2 for
    // 0.1 s (100 samples). By hand: rms = sqrt(4 * 0.1 / 10) = 0.2;
    // peak 2, crest factor 10 > 9; MTVV = sqrt(4 * 0.1 / 1 s) = 0.6325
    // (the 1 s window holding the whole pulse), MTVV/a_w = 3.16 > 1.5;
    // VDV = (2^4 * 0.1)^(1/4) = 1.6^(1/4) = 1.1247, VDV / (a_w T^1/4) =
    // 1.1247 / (0.2 * 10^0.25) = 3.16 > 1.75. The rms label would say
    // "not uncomfortable" (0.2 < 0.315); it must say "not valid".
    let fs = 1000.0;
    let mut m = WeightedMeasures::new(fs).unwrap();
    for k in 0..10_000 {
        m.push(if (5000..5100).contains(&k) { 2.0 } else { 0.0 });
    }
    let s = m.summary();
    assert!((s.rms - 0.2).abs() < 1e-12);
    assert!((s.crest_factor.unwrap() - 10.0).abs() < 1e-9);
    assert!((s.mtvv - 0.4f64.sqrt()).abs() < 1e-12, "{}", s.mtvv);
    assert!((s.vdv - 1.6f64.powf(0.25)).abs() < 1e-12, "{}", s.vdv);
    assert!((s.vdv_ratio().unwrap() - 1.6f64.powf(0.25) / (0.2 * 10f64.powf(0.25))).abs() < 1e-9);
    let c = s.comfort();
    assert_eq!(
        c,
        "not valid: crest factor 10.0 > 9, MTVV/a_w 3.16 > 1.5, VDV/(a_w T^1/4) 3.16 > 1.75; see MTVV/VDV"
    );
    assert_eq!(comfort_label(s.rms), "not uncomfortable");
}

#[test]
fn weighted_measures_of_nothing_are_zero_and_valid() {
    let s = WeightedMeasures::new(1000.0).unwrap().summary();
    assert_eq!((s.rms, s.peak, s.mtvv, s.vdv), (0.0, 0.0, 0.0, 0.0));
    assert_eq!(s.crest_factor, None);
    assert_eq!(s.comfort(), "not uncomfortable");
}
