//! Two-track roads (CONVENTIONS §9): the isotropic coherency against its
//! check values, a generated road's coherency and per-track PSD estimated
//! back, and the reproducibility of a road in space.

use ridesim::analysis::WelchFrf;
use ridesim::road::{
    bessel_k1, iso8608_psd_m3, isotropic_coherency, CorrelatedTracks, Iso8608Road,
    ProfileGenerator, RoadSpec, RoadTracks, TrackCoherence, TrackGenerator,
};

#[test]
fn isotropic_coherency_matches_check_values() {
    // CHECK-VALUES "Full car": B = 1.5 m, pure power law (kappa = 2 pi n B):
    // rho = 0.8415, 0.6264, 0.3071, 0.02628, 0.000322 at n = 0.05, 0.1,
    // 0.2, 0.5, 1 cycle/m (to the table's digits); with n00 = 0.011 the
    // values move by < 0.006.
    let pi = std::f64::consts::PI;
    for (n, rho) in [
        (0.05, 0.8415),
        (0.1, 0.6264),
        (0.2, 0.3071),
        (0.5, 0.02628),
        (1.0, 0.000322),
    ] {
        let kappa = 2.0 * pi * 1.5 * n;
        let pure = kappa * bessel_k1(kappa);
        assert!(
            (pure - rho).abs() < 6e-5 * rho.max(1.0) + 5e-7,
            "{n}: {pure} vs {rho}"
        );
        let with_n00 = isotropic_coherency(n, 1.5);
        assert!((with_n00 - rho).abs() < 0.006, "{n}: {with_n00} vs {rho}");
    }
    // K1 itself: K1(1) = 0.601907230, K1(2) = 0.139865882, K1(5) =
    // 0.004044613 (Abramowitz and Stegun Table 9.8), to 3e-7 relative.
    for (x, k) in [
        (1.0, 0.601_907_230),
        (2.0, 0.139_865_882),
        (5.0, 0.004_044_613),
    ] {
        assert!(
            (bessel_k1(x) / k - 1.0).abs() < 3e-7,
            "K1({x}) = {}",
            bessel_k1(x)
        );
    }
    assert_eq!(isotropic_coherency(0.3, 0.0), 1.0);
}

/// `n` samples of each track of `g` from grid index `first`.
fn samples(g: &mut dyn TrackGenerator, first: i64, n: usize) -> Vec<Vec<f64>> {
    g.start_at_index(first);
    let k = g.tracks();
    let mut out = vec![Vec::with_capacity(n); k];
    let mut row = vec![0.0; k];
    for _ in 0..n {
        g.next_samples(&mut row);
        for (o, v) in out.iter_mut().zip(&row) {
            o.push(*v);
        }
    }
    out
}

/// Welch estimates of a track pair on a grid of `dx`: per bin (n, coherency
/// Re(G_LR) / sqrt(G_LL G_RR), G_LL, G_RR).
fn cross_spectrum(l: &[f64], r: &[f64], dx: f64, segment: usize) -> Vec<(f64, f64, f64, f64)> {
    let mut w = WelchFrf::new(1.0 / dx, segment, 1).unwrap();
    for (a, b) in l.iter().zip(r) {
        w.push(*a, &[*b]);
    }
    let e = &w.finish().unwrap()[0];
    (0..e.frequency_hz.len())
        .map(|k| {
            let (pxx, pyy) = (e.input_psd[k], e.output_psd[k]);
            (
                e.frequency_hz[k],
                e.h1[k].re * pxx / (pxx * pyy).sqrt(),
                pxx,
                pyy,
            )
        })
        .collect()
}

/// The mean of `f` over the bins from 0.8 n to 1.25 n.
fn band(bins: &[(f64, f64, f64, f64)], n: f64, f: impl Fn(&(f64, f64, f64, f64)) -> f64) -> f64 {
    let v: Vec<f64> = bins
        .iter()
        .filter(|b| b.0 >= 0.8 * n && b.0 <= 1.25 * n)
        .map(f)
        .collect();
    v.iter().sum::<f64>() / v.len() as f64
}

#[test]
fn a_generated_two_track_road_has_the_isotropic_coherency_and_the_single_track_psd() {
    // 20 km of class C road, tracks 1.5 m apart, on a 5 cm grid; Welch
    // segments of 102.4 m (0.0098 cycle/m bins), 390 of them, averaged over
    // the bins from 0.8 n to 1.25 n: the coherency estimate's spread is
    // (1 - rho^2) / sqrt(bins x segments) < 0.03. Expected: the bins' mean
    // of kappa K1(kappa) within the absolute 0.05, and each track's
    // PSD within 12 % of G(n) = G_d n0^2 / (n^2 + n00^2) (chi-square spread
    // of a few hundred averages, plus the Hann window's bias at the lowest
    // band).
    let (dx, gd) = (0.05, 256e-6);
    let n_samples = (20_000.0 / dx) as usize;
    let mut g =
        CorrelatedTracks::new(gd, dx, 7, &[0.75, -0.75], TrackCoherence::Isotropic).unwrap();
    let t = samples(&mut g, 0, n_samples);
    let bins = cross_spectrum(&t[0], &t[1], dx, 2048);
    for n in [0.05, 0.1, 0.2, 0.5, 1.0] {
        let got = band(&bins, n, |b| b.1);
        let expect = band(&bins, n, |b| isotropic_coherency(b.0, 1.5));
        assert!(
            (got - expect).abs() < 0.05,
            "coherency at {n} cycle/m: {got} vs {expect}"
        );
        for (track, pick) in [("left", 2usize), ("right", 3usize)] {
            let psd = band(&bins, n, |b| if pick == 2 { b.2 } else { b.3 });
            let target = band(&bins, n, |b| iso8608_psd_m3(gd, b.0));
            assert!(
                (psd / target - 1.0).abs() < 0.12,
                "{track} PSD at {n}: {psd} vs {target}"
            );
        }
    }
    // Each track's variance: the first-order road's pi n0^2 G_d / (2 n00)
    // (19.12 mm rms, CHECK-VALUES), within 10 % over 20 km (about 200
    // correlation lengths 1/(2 pi n00) = 14.5 m of the slowest content).
    for track in &t {
        let rms = (track.iter().map(|q| q * q).sum::<f64>() / track.len() as f64).sqrt();
        assert!((rms / 19.12e-3 - 1.0).abs() < 0.10, "rms {rms}");
    }
}

#[test]
fn independent_tracks_are_uncorrelated() {
    // R = I: the coherency estimate is 0 within its spread (< 0.03 at the
    // band means above), the PSD still G(n).
    let (dx, gd) = (0.05, 256e-6);
    let mut g =
        CorrelatedTracks::new(gd, dx, 3, &[0.75, -0.75], TrackCoherence::Independent).unwrap();
    let t = samples(&mut g, 0, 400_000);
    let bins = cross_spectrum(&t[0], &t[1], dx, 2048);
    for n in [0.05, 0.1, 0.5] {
        let got = band(&bins, n, |b| b.1);
        assert!(got.abs() < 0.05, "{n}: {got}");
    }
}

#[test]
fn the_road_in_space_does_not_depend_on_where_its_stream_starts() {
    // The same seed gives the same road at every grid index whether the
    // stream starts 300 m behind x = 0 (a rear axle's delay line) or at 0:
    // equal to round-off (1e-12 of the road's rms; the FFT blocks fall at
    // other places).
    let dx = 0.01;
    let mk =
        || CorrelatedTracks::new(256e-6, dx, 11, &[0.8, -0.8], TrackCoherence::Isotropic).unwrap();
    let (mut a, mut b) = (mk(), mk());
    let behind = 30_000;
    let from_back = samples(&mut a, -(behind as i64), behind + 50_000);
    let from_zero = samples(&mut b, 0, 50_000);
    for track in 0..2 {
        for i in 0..50_000 {
            let (x, y) = (from_back[track][behind + i], from_zero[track][i]);
            assert!(
                (x - y).abs() < 1e-12 * 0.02,
                "track {track} sample {i}: {x} vs {y}"
            );
        }
    }
    // Another seed, another road.
    let mut c =
        CorrelatedTracks::new(256e-6, dx, 12, &[0.8, -0.8], TrackCoherence::Isotropic).unwrap();
    let other = samples(&mut c, 0, 1000);
    assert!(other[0].iter().zip(&from_zero[0]).any(|(x, y)| x != y));
}

#[test]
fn identical_tracks_are_the_half_cars_road() {
    // track_coherence = "identical": every wheel reads §5's single track,
    // sample for sample the road of the half car of the same seed.
    let spec = RoadSpec::iso_class("C");
    let tracks = RoadTracks {
        coherence: TrackCoherence::Identical,
        ..RoadTracks::default()
    };
    let behind = [0.0, 0.0, 2.5, 2.5];
    let lateral = [0.75, -0.75, 0.75, -0.75];
    let mut road = spec
        .wheel_road(&tracks, 20.0, 0.01, 5, &behind, &lateral)
        .unwrap();
    let mut half =
        ridesim::road::AxleInputs::new(spec.axle_generator(20.0, 0.01, 5, 2.5).unwrap(), 2.5)
            .unwrap();
    let mut u = [0.0; 4];
    for k in 0..5000 {
        let x = 0.0137 * k as f64;
        road.read(x, &mut u).unwrap();
        let (f, r) = half.try_at(x).unwrap();
        assert_eq!(u, [f, f, r, r]);
    }
    // The single-track ISO road itself starts where the delay line starts it.
    let mut iso = Iso8608Road::new(256e-6, 0.01, 5).unwrap();
    assert!(iso.next_sample().is_finite());
}

#[test]
fn unequal_tracks_give_four_correlated_wheel_paths() {
    // t_f = 1.5, t_r = 1.4: four tracks at +-0.75, +-0.70; the two left
    // paths 0.05 m apart are almost the same road (rho(n) ~ 1 below 1
    // cycle/m: kappa K1(kappa) at kappa = 2 pi 0.05 n), the left and right
    // 1.45 m apart correlate as isotropy says.
    let (dx, gd) = (0.05, 256e-6);
    let mut g = CorrelatedTracks::new(
        gd,
        dx,
        9,
        &[0.75, -0.75, 0.70, -0.70],
        TrackCoherence::Isotropic,
    )
    .unwrap();
    assert_eq!(g.tracks(), 4);
    let t = samples(&mut g, 0, 400_000);
    let near = cross_spectrum(&t[0], &t[2], dx, 2048);
    let far = cross_spectrum(&t[0], &t[3], dx, 2048);
    for n in [0.1, 0.5] {
        let got = band(&near, n, |b| b.1);
        let expect = band(&near, n, |b| isotropic_coherency(b.0, 0.05));
        assert!((got - expect).abs() < 0.05, "near {n}: {got} vs {expect}");
        let got = band(&far, n, |b| b.1);
        let expect = band(&far, n, |b| isotropic_coherency(b.0, 1.45));
        assert!((got - expect).abs() < 0.05, "far {n}: {got} vs {expect}");
    }
}
