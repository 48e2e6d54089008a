//! Road generators and the axle delay line (CONVENTIONS §4-5, CHECK-VALUES "Road").

use ridesim::analysis::welch_psd;
use ridesim::road::*;
use std::f64::consts::PI;

const CLASS_C: f64 = 256e-6;

fn samples(g: &mut dyn ProfileGenerator, n: usize) -> Vec<f64> {
    (0..n).map(|_| g.next_sample()).collect()
}

fn mean_square(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64
}

#[test]
fn class_table_and_stationary_rms_match_check_values() {
    assert_eq!(iso8608_class_gd_n0_m3("A"), Some(16e-6));
    assert_eq!(iso8608_class_gd_n0_m3("C"), Some(256e-6));
    assert_eq!(iso8608_class_gd_n0_m3("c"), Some(256e-6));
    assert_eq!(iso8608_class_gd_n0_m3("H"), Some(262144e-6));
    assert_eq!(iso8608_class_gd_n0_m3("I"), None);
    assert_eq!(iso8608_class_gd_n0_m3(""), None);
    // CHECK-VALUES: sqrt(pi n0^2 G_d / (2 n00)) = 19.12 mm (C), 38.24 mm (D).
    assert!((iso8608_stationary_rms_m(CLASS_C) * 1e3 - 19.12).abs() < 0.005);
    assert!((iso8608_stationary_rms_m(1024e-6) * 1e3 - 38.24).abs() < 0.01);
    // ISO 8608's G_d(n) = G_d(n0) (n/n0)^-2: the first-order model is within
    // n00^2/n0^2 = 1.2 % of it at n0 and equals G_d(n0) n0^2/(n^2 + n00^2).
    let ratio = iso8608_psd_m3(CLASS_C, 0.1) / CLASS_C;
    assert!((ratio - 1.0 / (1.0 + 0.0121)).abs() < 1e-12);
}

#[test]
fn long_class_c_road_has_19_12_mm_rms() {
    // 40 km at the default 0.01 m (4e6 samples). The sample variance of this
    // AR(1) road (correlation e^(-a|dx|), a = 2 pi n00) has relative std
    // sqrt(2 / (a L)) = 2.7 %, so the rms has 1.35 %: 5 % is 3.7 sigma.
    let mut road = Iso8608Road::new(CLASS_C, 0.01, 1).unwrap();
    let q = samples(&mut road, 4_000_000);
    let rms_mm = mean_square(&q).sqrt() * 1e3;
    eprintln!("class C, 40 km at 0.01 m: rms {rms_mm:.3} mm");
    assert!((rms_mm / 19.12 - 1.0).abs() < 0.05, "rms {rms_mm} mm");
    // 400 km at 0.1 m (same samples count, variance exact at any spacing):
    // relative std of the rms 0.43 %, assert within 4 sigma = 1.7 %.
    let mut road = Iso8608Road::new(CLASS_C, 0.1, 2).unwrap();
    let q = samples(&mut road, 4_000_000);
    let rms_mm = mean_square(&q).sqrt() * 1e3;
    eprintln!("class C, 400 km at 0.1 m: rms {rms_mm:.3} mm");
    assert!((rms_mm / 19.12 - 1.0).abs() < 0.017, "rms {rms_mm} mm");
}

#[test]
fn exact_ar1_step_has_the_closed_form_innovation_variance() {
    // q[k+1] - e^(-a dx) q[k] must be N(0, b^2 (1 - e^(-2 a dx)) / (4 a)).
    // With 2e6 samples the variance estimate has relative std sqrt(2/N) = 0.1 %.
    let dx = 0.05;
    let mut road = Iso8608Road::new(CLASS_C, dx, 3).unwrap();
    let phi = road.ar_coefficient();
    let a = 2.0 * PI * ISO8608_N00_CYCLE_PER_M;
    let b = 2.0 * PI * ISO8608_N0_CYCLE_PER_M * CLASS_C.sqrt();
    assert!((phi - (-a * dx).exp()).abs() < 1e-15);
    let expected = b * b * (1.0 - (-2.0 * a * dx).exp()) / (4.0 * a);
    let q = samples(&mut road, 2_000_001);
    let innov: Vec<f64> = q.windows(2).map(|w| w[1] - phi * w[0]).collect();
    let var = mean_square(&innov);
    assert!((var / expected - 1.0).abs() < 0.004, "{var} vs {expected}");
    // Innovations are white: lag-1 correlation ~ N(0, 1/N), |r| < 4/sqrt(N) = 0.0028.
    let r1 = innov.windows(2).map(|w| w[0] * w[1]).sum::<f64>() / (innov.len() as f64 * var);
    assert!(r1.abs() < 0.0028, "lag-1 correlation {r1}");
}

#[test]
fn welch_psd_of_iso_road_matches_the_model_psd() {
    // 4e6 samples at dx = 0.01 m (f_s = 100 cycle/m), segments of 16384:
    // K = 487 segments. Per bin the Hann/50 % Welch estimate has relative std
    // sqrt(1.06 / K) = 4.7 %; averaging 17 adjacent bins (about 11 independent)
    // gives 1.4 %; the tolerance 6 % is over 4 sigma.
    let dx = 0.01;
    let mut road = Iso8608Road::new(CLASS_C, dx, 4).unwrap();
    let q = samples(&mut road, 4_000_000);
    let n_seg = 16384;
    let psd = welch_psd(&q, 1.0 / dx, n_seg).unwrap();
    assert!(psd.segments >= 480);
    let phi = road.ar_coefficient();
    let sigma_e2 = road.stationary_std_m().powi(2) * (1.0 - phi * phi);
    // Exact one-sided PSD of the sampled AR(1) process (includes aliasing).
    let exact =
        |n: f64| 2.0 * dx * sigma_e2 / (1.0 - 2.0 * phi * (2.0 * PI * n * dx).cos() + phi * phi);
    let df = 1.0 / (n_seg as f64 * dx);
    for &n in &[0.1, 0.3, 1.0, 3.0, 10.0] {
        let k = (n / df).round() as usize;
        let band = k - 8..=k + 8;
        let est: f64 = band.clone().map(|i| psd.density[i]).sum::<f64>() / 17.0;
        let model: f64 = band
            .clone()
            .map(|i| exact(psd.frequency_hz[i]))
            .sum::<f64>()
            / 17.0;
        eprintln!("PSD at n = {n} cycle/m: Welch/model = {:.4}", est / model);
        assert!(
            (est / model - 1.0).abs() < 0.06,
            "n = {n}: {est} vs {model}"
        );
        if (0.3..=3.0).contains(&n) {
            // ISO 8608 G_d(n) = G_d(n0)(n/n0)^-2: the model differs by < 0.2 % (n00)
            // and < 0.4 % (aliasing) here.
            let iso: f64 = band
                .map(|i| CLASS_C * (psd.frequency_hz[i] / 0.1).powi(-2))
                .sum::<f64>()
                / 17.0;
            assert!(
                (est / iso - 1.0).abs() < 0.065,
                "n = {n}: {est} vs ISO {iso}"
            );
        }
    }
}

#[test]
fn same_seed_same_profile_different_seed_differs() {
    let a = samples(&mut Iso8608Road::new(CLASS_C, 0.01, 9).unwrap(), 1000);
    let b = samples(&mut Iso8608Road::new(CLASS_C, 0.01, 9).unwrap(), 1000);
    let c = samples(&mut Iso8608Road::new(CLASS_C, 0.01, 10).unwrap(), 1000);
    assert_eq!(a, b);
    assert!(a.iter().zip(&c).all(|(x, y)| x != y));
}

#[test]
fn iso_road_is_the_same_in_space_at_every_speed_and_wheelbase() {
    let spec = RoadSpec::iso_class("C");
    let slow = samples(spec.generator(40.0 / 3.6, 0.01, 5).unwrap().as_mut(), 2000);
    let fast = samples(spec.generator(80.0 / 3.6, 0.01, 5).unwrap().as_mut(), 2000);
    assert_eq!(slow, fast);
    // Through axle lines of different wheelbases, q_f(x) is identical for x >= 0
    // (the profile behind x = 0 is generated backward, so it does not shift x >= 0).
    let mut lines: Vec<AxleInputs> = [0.0, 2.5, 3.1]
        .iter()
        .map(|&l| AxleInputs::new(spec.generator(10.0, 0.01, 5).unwrap(), l).unwrap())
        .collect();
    for j in 0..3000 {
        let x = j as f64 * 0.0137;
        let q: Vec<f64> = lines.iter_mut().map(|l| l.at(x).0).collect();
        assert_eq!(q[0], q[1]);
        assert_eq!(q[0], q[2]);
    }
    // And the front at a grid point is the generator's own sample there.
    let mut line = AxleInputs::new(spec.generator(10.0, 0.01, 5).unwrap(), 2.5).unwrap();
    for (j, &expected) in slow.iter().enumerate().take(500) {
        let got = line.at(j as f64 * 0.01).0;
        assert!((got - expected).abs() < 1e-15, "sample {j}");
    }
}

#[test]
fn start_index_anchors_the_iso_profile() {
    let from_zero = samples(&mut Iso8608Road::new(CLASS_C, 0.02, 11).unwrap(), 300);
    let mut behind = Iso8608Road::new(CLASS_C, 0.02, 11).unwrap();
    behind.start_at_index(-120);
    let b = samples(&mut behind, 420);
    assert_eq!(&b[120..], &from_zero[..]);
    let mut ahead = Iso8608Road::new(CLASS_C, 0.02, 11).unwrap();
    ahead.start_at_index(50);
    assert_eq!(samples(&mut ahead, 250), from_zero[50..].to_vec());
}

#[test]
fn rear_input_equals_front_delayed_by_tau_at_40_kmh() {
    // tau = 2.5 m / (40/3.6 m/s) = 0.225 s = 225 steps of 1 ms: q_r[k] = q_f[k - 225].
    let v = 40.0 / 3.6;
    let h = 1e-3;
    let wheelbase: f64 = 1.2 + 1.3;
    let mut line = AxleInputs::new(
        RoadSpec::iso_class("C").generator(v, 0.01, 1).unwrap(),
        wheelbase,
    )
    .unwrap();
    assert!((line.delay_s(v) - 0.225).abs() < 1e-15);
    let (mut f, mut r) = (Vec::new(), Vec::new());
    for k in 0..1800 {
        let (qf, qr) = line.at(v * (k as f64 * h));
        f.push(qf);
        r.push(qr);
    }
    let worst = (225..1800)
        .map(|k| (r[k] - f[k - 225]).abs())
        .fold(0.0, f64::max);
    // Positions differ only by rounding (< 1e-14 m at x < 20 m) times the profile slope.
    assert!(worst < 1e-15, "worst {worst}");
    // The rear is defined from t = 0 (it reads the profile behind x = 0).
    assert!(r[..225].iter().all(|q| q.is_finite()) && r[0] != 0.0);
}

#[test]
fn rear_input_is_interpolated_front_profile_at_80_kmh() {
    // tau = 0.1125 s is 112.5 steps of 1 ms: check against an independent linear
    // interpolation of the generator samples at x - (a + b).
    let v = 80.0 / 3.6;
    let dx = 0.01;
    let wheelbase = 2.5;
    let spec = RoadSpec::iso_class("C");
    let mut raw = spec.generator(v, dx, 2).unwrap();
    let first = -((wheelbase / dx).ceil() as i64) - 1;
    raw.start_at_index(first);
    let stored: Vec<f64> = samples(raw.as_mut(), 6000);
    let interp = |x: f64| {
        let u = x / dx - first as f64;
        let i = u.floor() as usize;
        stored[i] + (u - i as f64) * (stored[i + 1] - stored[i])
    };
    let mut line = AxleInputs::new(spec.generator(v, dx, 2).unwrap(), wheelbase).unwrap();
    for k in 0..2000 {
        let x = v * (k as f64 * 1e-3);
        let (qf, qr) = line.at(x);
        assert!((qf - interp(x)).abs() < 1e-14, "front at k = {k}");
        assert!(
            (qr - interp(x - wheelbase)).abs() < 1e-14,
            "rear at k = {k}"
        );
    }
    // Delay a multiple of the spacing, read at grid points: q_r(x_j) = q_f(x_{j-250}).
    let mut line = AxleInputs::new(spec.generator(v, dx, 3).unwrap(), 250.0 * dx).unwrap();
    let pairs: Vec<(f64, f64)> = (0..1000).map(|j| line.at(j as f64 * dx)).collect();
    for j in 250..1000 {
        assert!(
            (pairs[j].1 - pairs[j - 250].0).abs() < 1e-15,
            "grid point {j}"
        );
    }
}

#[test]
fn rear_input_is_stationary_from_the_start() {
    // Across 2000 seeds, q_r at x_front = 0 (= q(-2.5 m), generated backward)
    // and q_f(0) both have variance pi n0^2 G_d / (2 n00). The variance
    // estimate over 2000 independent draws has relative std sqrt(2/2000) = 3.2 %;
    // tolerance 13 % (4 sigma).
    let expected = iso8608_stationary_rms_m(CLASS_C).powi(2);
    let (mut sf, mut sr) = (0.0, 0.0);
    let n = 2000;
    for seed in 0..n {
        let mut line = AxleInputs::new(
            Box::new(Iso8608Road::new(CLASS_C, 0.01, seed).unwrap()),
            2.5,
        )
        .unwrap();
        let (qf, qr) = line.at(0.0);
        sf += qf * qf;
        sr += qr * qr;
    }
    for s in [sf, sr] {
        let var = s / n as f64;
        assert!((var / expected - 1.0).abs() < 0.13, "{var} vs {expected}");
    }
}

#[test]
fn axle_line_memory_is_bounded_and_misuse_is_an_error() {
    let line = AxleInputs::new(Box::new(Iso8608Road::new(CLASS_C, 0.01, 1).unwrap()), 2.5).unwrap();
    // ceil(2.5 / 0.01) + 4 = 255 (or 256) rounded up to a power of two.
    assert_eq!(line.capacity(), 256);
    assert!(AxleInputs::new(Box::new(Iso8608Road::new(CLASS_C, 0.01, 1).unwrap()), -1.0).is_err());
    assert!(AxleInputs::new(
        Box::new(Iso8608Road::new(CLASS_C, 0.01, 1).unwrap()),
        f64::NAN
    )
    .is_err());
    let mut line =
        AxleInputs::new(Box::new(Iso8608Road::new(CLASS_C, 0.01, 1).unwrap()), 2.5).unwrap();
    // A 1 km run keeps the same buffer.
    for k in 0..100_000 {
        line.at(k as f64 * 0.01);
    }
    assert_eq!(line.capacity(), 256);
    let err = line.try_at(500.0).unwrap_err();
    assert!(
        matches!(err, RoadError::PositionBehindBuffer { .. }),
        "{err}"
    );
    assert!(line.at(500.0).0.is_nan());
    assert!(line.try_at(f64::NAN).is_err());
}

#[test]
fn band_limited_noise_variance_matches_closed_form() {
    // Paper's source at 40 km/h, P = 256e-6, Te = 0.01 s, grid 0.1 m (dt = 9 ms).
    // Closed form (derived in BandLimitedWhiteNoiseRoad::mean_variance_m2):
    // (beta/alpha)^2 (P/Te) [1 - (1 - e^(-alpha Te))/(alpha Te)]
    // = pi n0^2 P / n00 (1 - alpha Te / 3 + ...) = 2 x class C variance x 0.9974.
    let v = 40.0 / 3.6;
    let mut road = BandLimitedWhiteNoiseRoad::new(v, 256e-6, 0.01, 0.1, 1).unwrap();
    let closed = road.mean_variance_m2();
    let limit = road.white_noise_limit_variance_m2();
    let iso_c = iso8608_stationary_rms_m(CLASS_C).powi(2);
    assert!(
        (limit / (2.0 * iso_c) - 1.0).abs() < 1e-12,
        "P = 256e-6 is twice class C's variance"
    );
    let alpha_te = 2.0 * PI * 0.011 * v * 0.01;
    assert!((closed / limit - (1.0 - alpha_te / 3.0)).abs() < alpha_te * alpha_te);
    // 400 km (4e6 samples): relative std of the rms sqrt(2/(a L))/2 = 0.43 %; 4 sigma = 1.7 %.
    let q = samples(&mut road, 4_000_000);
    let var = mean_square(&q);
    eprintln!(
        "band-limited P = 256e-6 at 40 km/h: rms {:.3} mm, closed form {:.3} mm",
        var.sqrt() * 1e3,
        closed.sqrt() * 1e3
    );
    assert!(
        (var.sqrt() / closed.sqrt() - 1.0).abs() < 0.017,
        "{var} vs {closed}"
    );
    // sqrt(2) rougher than class C (19.12 mm): 27.0 mm.
    assert!((var.sqrt() / (2.0f64.sqrt() * 19.12e-3) - 1.0).abs() < 0.02);
}

#[test]
fn band_limited_noise_at_hold_boundaries_and_iso_mapping() {
    // Sampled exactly at the hold boundaries (dx = v Te), the process is AR(1)
    // with variance V0 = (beta/alpha)^2 (P/Te)(1 - phi)/(1 + phi).
    let v = 80.0 / 3.6;
    let te = 0.01;
    let mut road = BandLimitedWhiteNoiseRoad::new(v, 128e-6, te, v * te, 7).unwrap();
    let v0 = road.boundary_variance_m2();
    let q = samples(&mut road, 3_000_000);
    // Correlation length in samples 1/(alpha Te) = 65: relative std of the
    // variance sqrt(2 x 65 x 2 / N) ~ 0.9 %, 4 sigma 3.7 %.
    let var = mean_square(&q);
    assert!((var / v0 - 1.0).abs() < 0.037, "{var} vs {v0}");
    // P = G_d(n0)/2 matches ISO: as Te -> 0 the variance is the ISO one.
    let fine = BandLimitedWhiteNoiseRoad::new(v, CLASS_C / 2.0, 1e-7, 0.01, 1).unwrap();
    let iso = iso8608_stationary_rms_m(CLASS_C).powi(2);
    assert!((fine.mean_variance_m2() / iso - 1.0).abs() < 1e-5);
    assert!((fine.white_noise_limit_variance_m2() / iso - 1.0).abs() < 1e-12);
}

#[test]
fn deterministic_shapes() {
    let dx = 0.01;
    let mut bump = HalfSineBump::new(0.05, 0.5, 1.0, dx).unwrap();
    let q = samples(&mut bump, 200);
    assert_eq!(q[99], 0.0); // x = 0.99, before the bump
    assert!((q[125] - 0.05).abs() < 1e-12); // x = 1.25 = mid-bump: the peak h
    assert!((q[110] - 0.05 * (PI * 0.1 / 0.5).sin()).abs() < 1e-12);
    assert_eq!(q[160], 0.0);
    let mut step = Step::new(0.02, 0.5, dx).unwrap();
    step.start_at_index(-10);
    let q = samples(&mut step, 100);
    assert_eq!(q[0], 0.0); // x = -0.1
    assert_eq!(q[59], 0.0); // x = 0.49
    assert_eq!(q[61], 0.02); // x = 0.51
    let mut sine = Sine::new(0.01, 4.0, dx).unwrap();
    let q = samples(&mut sine, 401);
    assert_eq!(q[0], 0.0); // phase 0 at x = 0
    assert!((q[100] - 0.01).abs() < 1e-15); // quarter wavelength
    assert!(q[400].abs() < 1e-15); // one wavelength
    assert!(HalfSineBump::new(0.05, 0.0, 1.0, dx).is_err());
    assert!(Sine::new(0.01, 4.0, 0.0).is_err());
}

#[test]
fn road_spec_validation_messages() {
    let unknown = RoadSpec::iso_class("Z").validate().unwrap_err().to_string();
    assert!(
        unknown.contains("road.class") && unknown.contains("\"Z\"") && unknown.contains("A, B"),
        "{unknown}"
    );
    let neg = RoadSpec::Iso8608 {
        class: None,
        gd_n0_m3: Some(-1e-6),
    }
    .validate()
    .unwrap_err()
    .to_string();
    assert!(
        neg.contains("road.gd_n0_m3 = -0.000001") && neg.contains("> 0"),
        "{neg}"
    );
    let both = RoadSpec::Iso8608 {
        class: Some("C".into()),
        gd_n0_m3: Some(1e-6),
    }
    .validate()
    .unwrap_err();
    assert!(both.to_string().contains("exactly one"), "{both}");
    let none = RoadSpec::Iso8608 {
        class: None,
        gd_n0_m3: None,
    }
    .validate()
    .unwrap_err();
    assert!(none.to_string().contains("class"), "{none}");
    let nan = RoadSpec::Sine {
        amplitude_m: f64::NAN,
        wavelength_m: 1.0,
    }
    .validate()
    .unwrap_err();
    assert!(nan.to_string().contains("road.amplitude_m = NaN"), "{nan}");
    let blwn = RoadSpec::BandLimitedWhiteNoise {
        noise_power_m3: 256e-6,
        sample_time_s: 0.01,
    };
    assert!(blwn.validate().is_ok());
    let err = blwn.generator(0.0, 0.01, 1).err().unwrap().to_string();
    assert!(err.contains("speed_m_s = 0"), "{err}");
    let err = RoadSpec::iso_class("C")
        .generator(10.0, -0.01, 1)
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("spacing_m = -0.01"), "{err}");
}

#[test]
fn road_spec_reads_scenario_tables() {
    // The [road] table of every shipped scenario, read through the grammar
    // the loader uses (RoadTable: the RoadSpec tagged by `kind`, and
    // spacing_m), gives the values written in the file; so does the loader.
    let class_c = RoadTable {
        spec: RoadSpec::iso_class("C"),
        spacing_m: 0.01,
        track_coherence: None,
        side: None,
    };
    let paper_noise = RoadTable {
        spec: RoadSpec::BandLimitedWhiteNoise {
            noise_power_m3: 256e-6,
            sample_time_s: 0.01,
        },
        spacing_m: 0.01,
        track_coherence: None,
        side: None,
    };
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    for (file, expected) in [
        ("paper", &class_c),
        ("paper-quarter", &class_c),
        ("paper-coil", &class_c),
        ("speed-sweep", &class_c),
        ("paper-band-limited", &paper_noise),
    ] {
        let path = root.join(format!("scenarios/{file}.toml"));
        let text = std::fs::read_to_string(&path).unwrap();
        let table: toml::Table = toml::from_str(&text).unwrap();
        let road: RoadTable = table["road"].clone().try_into().unwrap();
        assert_eq!(&road, expected, "{file}");
        let setup = ridesim::config::scenario::load_scenario(&path).unwrap();
        assert_eq!(
            (&setup.road, setup.road_spacing_m),
            (&expected.spec, expected.spacing_m),
            "{file}"
        );
    }
    // spacing_m is part of the grammar; other kinds read as written.
    let road: RoadTable = toml::from_str(
        "kind = \"bump\"\nheight_m = 0.05\nlength_m = 0.5\nstart_m = 2.0\nspacing_m = 0.005\n",
    )
    .unwrap();
    assert_eq!(
        road,
        RoadTable {
            spec: RoadSpec::Bump {
                height_m: 0.05,
                length_m: 0.5,
                start_m: 2.0
            },
            spacing_m: 0.005,
            track_coherence: None,
            side: None,
        }
    );
    assert!(toml::from_str::<RoadTable>("kind = \"gravel\"\n").is_err());
    assert!(toml::from_str::<RoadTable>("kind = \"iso8608\"\nclas = \"C\"\n").is_err());
    // Round trip.
    let text = toml::to_string(&road).unwrap();
    assert_eq!(toml::from_str::<RoadTable>(&text).unwrap(), road);
}

#[test]
fn band_limited_noise_is_anchored_and_its_backward_past_is_stationary() {
    let v = 40.0 / 3.6;
    let spec = RoadSpec::BandLimitedWhiteNoise {
        noise_power_m3: 256e-6,
        sample_time_s: 0.01,
    };
    // q_f(x >= 0) is the same through axle lines of any wheelbase.
    let mut lines: Vec<AxleInputs> = [0.0, 2.5, 3.1]
        .iter()
        .map(|&l| AxleInputs::new(spec.generator(v, 0.01, 5).unwrap(), l).unwrap())
        .collect();
    for j in 0..3000 {
        let q: Vec<f64> = lines
            .iter_mut()
            .map(|l| l.at(j as f64 * 0.0137).0)
            .collect();
        assert_eq!(q[0], q[1]);
        assert_eq!(q[0], q[2]);
    }
    // 1e6 samples generated backward (x < 0) and 1e6 forward: same variance
    // (closed form mean variance; 100 km each, rms relative std 0.6 %, tolerance
    // 2.5 %) and same one-step increment statistics.
    let mut road = BandLimitedWhiteNoiseRoad::new(v, 256e-6, 0.01, 0.1, 8).unwrap();
    road.start_at_index(-1_000_000);
    let q = samples(&mut road, 2_000_000);
    let (past, future) = q.split_at(1_000_000);
    let closed = road.mean_variance_m2();
    for part in [past, future] {
        let rel = (mean_square(part) / closed).sqrt() - 1.0;
        assert!(rel.abs() < 0.025, "rms off by {rel}");
    }
    let inc = |p: &[f64]| mean_square(&p.windows(2).map(|w| w[1] - w[0]).collect::<Vec<_>>());
    // On a fine grid (dx = 0.01 m, 11 samples per hold) the increments are
    // mostly beta u dt, so they test the reconstructed held inputs u_n (a
    // wrong u_n gives a ratio far from 1; halving it gives 3.4). Increments
    // share u over a hold, so ~9e4 independent ones per half: the ratio has
    // std ~0.7 %, tolerance 2 %.
    let mut fine = BandLimitedWhiteNoiseRoad::new(v, 256e-6, 0.01, 0.01, 9).unwrap();
    fine.start_at_index(-1_000_000);
    let qf = samples(&mut fine, 2_000_000);
    let ratio = inc(&qf[..1_000_000]) / inc(&qf[1_000_000..]);
    eprintln!("backward/forward increment variance ratio {ratio}");
    assert!(
        (ratio - 1.0).abs() < 0.02,
        "increment variance ratio {ratio}"
    );
    // Continuity at x = 0 and agreement with a stream started at 0.
    let mut from_zero = BandLimitedWhiteNoiseRoad::new(v, 256e-6, 0.01, 0.1, 8).unwrap();
    assert_eq!(samples(&mut from_zero, 1000), future[..1000].to_vec());
    let jump = (future[0] - past[past.len() - 1]).abs();
    assert!(jump < 10.0 * inc(future).sqrt(), "jump {jump} at x = 0");
}
