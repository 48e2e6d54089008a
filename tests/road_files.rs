//! Roads from files and their roughness (CONVENTIONS §8): OpenCRG round
//! trips through the project's writer and reader, profile CSVs, the IRI
//! (against the IRI check values of issue 11, meant for CHECK-VALUES.md,
//! and against the golden car's analytic gain) and the ISO 8608 class fit,
//! and parsers that never panic.

use rand::{RngExt, SeedableRng};
use ridesim::analysis::roughness::{fit_iso8608, iri, road_roughness};
use ridesim::analysis::Complex;
use ridesim::config::crg::{
    crg_bytes, parse_crg, read_crg, write_crg, CrgError, CrgErrorKind, CrgFormat, CrgPlace,
};
use ridesim::config::profile::{parse_profile_csv, read_profile_csv};
use ridesim::road::profile::Profile;
use ridesim::road::surface::{RoadSurface, UAxis};
use ridesim::road::RoadSpec;
use std::f64::consts::PI;

const FORMATS: [CrgFormat; 4] = [
    CrgFormat::Krbi,
    CrgFormat::Kdbi,
    CrgFormat::Lrfi,
    CrgFormat::Ldfi,
];

/// `n` samples of A sin(2 pi x / L) every `dx`, from x = 0.
fn sine(amplitude_m: f64, wavelength_m: f64, length_m: f64, dx: f64) -> Vec<f64> {
    let n = (length_m / dx).round() as usize + 1;
    (0..n)
        .map(|k| amplitude_m * (2.0 * PI * k as f64 * dx / wavelength_m).sin())
        .collect()
}

/// 1 km of the crate's own ISO 8608 class C road at 1 cm, seeded.
fn class_c_km() -> Vec<f64> {
    let mut g = RoadSpec::iso_class("C").generator(20.0, 0.01, 7).unwrap();
    (0..100_001).map(|_| g.next_sample()).collect()
}

#[test]
fn iri_of_a_flat_road_is_zero() {
    // No slope anywhere: the golden car never moves relative to the road.
    let r = iri(&vec![0.123; 50_001], 0.01).unwrap();
    assert_eq!(r.iri_m_per_km, 0.0);
    assert!((r.length_m - 500.0).abs() < 1e-9);
    // A constant grade is flat too: both masses ride along it from the
    // 11 m initial slope on, so the stroke never changes.
    let grade: Vec<f64> = (0..50_001).map(|k| 0.03 * k as f64 * 0.01).collect();
    assert!(iri(&grade, 0.01).unwrap().iri_m_per_km < 1e-9);
}

#[test]
fn iri_of_the_check_value_sines() {
    // The IRI check values (issue 11, CHECK-VALUES "IRI"): 500 m sine
    // profiles sampled every 0.01 m, IRI within 0.5 %.
    for &(wavelength, amplitude, expected) in &[
        (2.0, 0.002, 5.964),
        (5.0, 0.005, 4.655),
        (15.0, 0.010, 4.032),
    ] {
        let got = iri(&sine(amplitude, wavelength, 500.0, 0.01), 0.01)
            .unwrap()
            .iri_m_per_km;
        assert!(
            (got / expected - 1.0).abs() < 0.005,
            "L = {wavelength} m, A = {amplitude} m: IRI {got}, expected {expected}"
        );
    }
}

/// The golden car's stroke response H_s(s) = S(s) / Y(s) to the profile Y
/// under the tyre (s = Laplace variable; K1 = k_t/m_s = 653, K2 = k_s/m_s =
/// 63.3, C = c_s/m_s = 6, mu = m_u/m_s = 0.15). With P = C s + K2 the
/// equations z_s'' = -K2 (z_s - z_u) - C (z_s' - z_u') and
/// mu z_u'' = K2 (z_s - z_u) + C (z_s' - z_u') - K1 (z_u - y) give
///   (s^2 + P) Z_s = P Z_u, so S = Z_s - Z_u = -s^2 Z_u / (s^2 + P), and
///   mu s^2 Z_u = P S - K1 Z_u + K1 Y, so
///   H_s = S / Y = -K1 s^2 / ((s^2 + P)(mu s^2 + K1) + P s^2).
/// In slope form (every signal differentiated in x) the same H_s maps the
/// profile slope to the stroke slope ds/dx.
fn golden_car_stroke_gain(omega_rad_s: f64) -> f64 {
    let (k1, k2, c, mu) = (653.0, 63.3, 6.0, 0.15);
    let s = Complex::new(0.0, omega_rad_s);
    let p = s * c + k2;
    let h = -(s * s * k1) / ((s * s + p) * (s * s * mu + k1) + p * s * s);
    h.norm()
}

#[test]
fn iri_of_a_long_sine_is_the_golden_cars_analytic_gain() {
    // For y = A sin(2 pi x / L): the 0.25 m moving average (base b) has the
    // slope (y(x + b) - y(x)) / b = A k cos(k (x + b/2)) G_b, k = 2 pi / L,
    // G_b = sin(pi b / L) / (pi b / L). At 80 km/h the wavenumber k is the
    // frequency w = k v, so in steady state ds/dx = |H_s(j w)| A k G_b
    // cos(k x + const), whose mean magnitude is 2/pi of its amplitude:
    //   IRI = 1000 (2/pi) |H_s(j w)| A (2 pi / L) G_b  (m/km).
    // A 5 km sine makes the start transient (decaying within ~30 m) and the
    // partial last period negligible (< 0.1 %); the step-wise constant slope
    // input at 1 cm is exact to (pi dx / L)^2 / 6, < 1e-4 here.
    let v = 80.0 / 3.6;
    let b = 0.25;
    for &(wavelength, amplitude) in &[(1.5, 0.001), (3.0, 0.003), (8.0, 0.004), (25.0, 0.02)] {
        let k = 2.0 * PI / wavelength;
        let g_b = (PI * b / wavelength).sin() / (PI * b / wavelength);
        let expected = 1000.0 * 2.0 / PI * golden_car_stroke_gain(k * v) * amplitude * k * g_b;
        let got = iri(&sine(amplitude, wavelength, 5000.0, 0.01), 0.01)
            .unwrap()
            .iri_m_per_km;
        assert!(
            (got / expected - 1.0).abs() < 0.001,
            "L = {wavelength} m: IRI {got}, analytic {expected}"
        );
    }
}

#[test]
fn iri_does_not_depend_on_the_sample_interval() {
    // The class C kilometre at 1 cm, resampled at 5, 10 and 25 cm: the IRI
    // agrees within 1 % (ASTM E1926's smoothing base is 0.25 m, so every
    // interval up to it sees the same smoothed road; the exact step makes
    // the golden car's response independent of the step size).
    let fine = class_c_km();
    let reference = iri(&fine, 0.01).unwrap().iri_m_per_km;
    let profile = Profile::uniform(0.0, 0.01, fine).unwrap();
    for &dx in &[0.05, 0.1, 0.25] {
        let coarse = profile.resample(dx).unwrap();
        let got = iri(&coarse, dx).unwrap().iri_m_per_km;
        assert!(
            (got / reference - 1.0).abs() < 0.01,
            "dx = {dx} m: IRI {got}, at 1 cm {reference}"
        );
    }
}

#[test]
fn a_generated_class_c_road_is_classed_c() {
    // The crate's ISO 8608 generator, class C (G_d(n0) = 256e-6 m^3), 1 km
    // at 1 cm. Its PSD is G_d(n0) n0^2 / (n^2 + n00^2), n00 = 0.011, the
    // ISO line (n/n0)^-2 except below ~0.05 cycle/m, which holds ~7 of the
    // fit's ~460 PSD bins (ln-ratio about -0.3 each): -0.5 % on G_d(n0). The
    // fit's scatter on 1 km is about 2 % (12 seeds: 244e-6 to 262e-6), so
    // 256e-6 within 15 % and class C (128e-6 to 512e-6) hold with margin.
    let road = class_c_km();
    let fit = fit_iso8608(&road, 0.01).unwrap();
    assert_eq!(fit.class, "C", "G_d(n0) = {}", fit.gd_n0_m3);
    assert!(
        (fit.gd_n0_m3 / 256e-6 - 1.0).abs() < 0.15,
        "G_d(n0) = {}",
        fit.gd_n0_m3
    );
    // Segments of 16384 samples (163.84 m, bins every 0.0061 cycle/m): the
    // lowest third-octave band, 0.0110-0.0139, holds the bin at 0.0122; the
    // next, 0.0139-0.0175, falls between the bins at 0.0122 and 0.0183; all
    // others hold bins: 23 of the 24 bands take part.
    assert_eq!(fit.band_centre_cycle_per_m.len(), 23);
    let all = road_roughness(&road, 0.01).unwrap();
    assert_eq!(all.iso8608.class, "C");
    // rms of the AR(1) road: 19.12 mm stationary (CHECK-VALUES "Road"); one
    // kilometre is ~11 correlation lengths, so within 25 %.
    assert!((all.rms_elevation_m / 0.01912 - 1.0).abs() < 0.25);
}

#[test]
fn the_class_fit_gives_its_band_and_quality_and_says_when_not_to_trust_it() {
    // 1 km of class C at 1 cm: segments of 163.84 m, bins every 0.0061035
    // cycle/m; the fit uses bin 2 (0.012207) up to the last below 2.83
    // (bin 463, 2.8259). The first-order road is the ISO line but for its
    // roll-off below ~0.05 cycle/m, so the slope -2 line explains nearly
    // all of the log-PSD's variance across the bands and the free slope is
    // close to 2. Nothing to warn about.
    let fit = fit_iso8608(&class_c_km(), 0.01).unwrap();
    let (lo, hi) = fit.fit_band_cycle_per_m;
    assert!((lo - 2.0 / 163.84).abs() < 1e-12, "{lo}");
    assert!((hi - 463.0 / 163.84).abs() < 1e-12, "{hi}");
    assert!(fit.r_squared > 0.98, "R^2 = {}", fit.r_squared);
    let w = fit.waviness.unwrap();
    assert!((1.8..2.1).contains(&w), "waviness {w}");
    assert!(fit.concerns().is_empty(), "{:?}", fit.concerns());

    // The first 60 m of it: 6001 samples, segments of 1024 (10.24 m), so
    // the PSD starts at 2 / 10.24 = 0.1953 cycle/m, above n0 = 0.1:
    // G_d(n0) is extrapolated (the 60 m road drawn from 0.011).
    let short = &class_c_km()[..6001];
    let fit = fit_iso8608(short, 0.01).unwrap();
    assert!((fit.fit_band_cycle_per_m.0 - 2.0 / 10.24).abs() < 1e-12);
    let c = fit.concerns();
    assert!(
        c.iter()
            .any(|c| c.contains("too short") && c.contains("0.195 cycle/m")),
        "{c:?}"
    );

    // A 10 mm x 5 m sine (the "class A", IRI 9.3 m/km): one
    // spectral line at 0.2 cycle/m, nothing like (n/n0)^-2.
    let fit = fit_iso8608(&sine(0.01, 5.0, 500.0, 0.01), 0.01).unwrap();
    assert!(fit.r_squared < 0.5, "R^2 = {}", fit.r_squared);
    let c = fit.concerns();
    assert!(c.iter().any(|c| c.contains("not ISO 8608-like")), "{c:?}");
}

// ---------------------------------------------------------------- OpenCRG

/// Grid part of the round-trip road (m): a few mm of waviness plus a
/// lateral tilt.
fn grid_fn(u: f64, v: f64) -> f64 {
    0.004 * (2.0 * PI * u / 1.7).sin() * (2.0 * PI * v / 2.3).cos() + 0.001 * v
}
/// Reference line elevation (m): a 3 % grade with a gentle wave.
fn reference_fn(u: f64) -> f64 {
    0.2 + 0.03 * u + 0.01 * (u / 2.0).sin()
}
/// Banking (m/m).
fn banking_fn(u: f64) -> f64 {
    0.02 + 0.01 * (u / 3.0).cos()
}

/// 10 m x 3.4 m: 201 cross sections every 0.05 m (or, explicit, spaced
/// within +-2 %), 7 unevenly spaced long sections, a varying heading, a
/// reference elevation (written as a slope channel) and banking: 10
/// channels, so text rows wrap (8 values per LRFI line, 4 per LDFI line).
fn round_trip_surface(explicit_u: bool) -> RoadSurface {
    let u = if explicit_u {
        UAxis::Explicit(
            (0..201)
                .map(|i| 2.0 + 0.05 * i as f64 + 0.0005 * (i as f64).sin())
                .collect(),
        )
    } else {
        UAxis::Uniform {
            start_m: 2.0,
            increment_m: 0.05,
            count: 201,
        }
    };
    let v = vec![-1.7, -1.2, -0.5, 0.0, 0.4, 1.1, 1.7];
    let u_m = u.positions_m();
    let z: Vec<f64> = u_m
        .iter()
        .flat_map(|&ui| v.iter().map(move |&vj| grid_fn(ui, vj)))
        .collect();
    RoadSurface::new(u, v, z)
        .unwrap()
        .with_heading(u_m.iter().map(|ui| 0.1 * ui).collect())
        .unwrap()
        .with_reference_elevation(u_m.iter().map(|&ui| reference_fn(ui)).collect())
        .unwrap()
        .with_banking(u_m.iter().map(|&ui| banking_fn(ui)).collect())
        .unwrap()
}

/// The elevation the known functions give at grid point (i, j) of `s`.
fn expected_at(s: &RoadSurface, i: usize, j: usize) -> f64 {
    let (u, v) = (s.u_axis().at(i), s.v_m()[j]);
    grid_fn(u, v) + reference_fn(u) + banking_fn(u) * v
}

/// Tolerance of each format on this road, from what it stores:
/// - KDBI: f64, exact but for the slope's integration (sums of 200 terms,
///   1e-13);
/// - KRBI: f32, |x| 2^-24 per value: grid 0.005 m -> 3e-10, banking times v
///   0.05 m -> 3e-9, the slope (<= 0.035) integrated over 10 m -> 2e-8,
///   an explicit u's rounding (<= 4.8e-7 m at 12 m) times the slope ->
///   2e-8: below 1e-7;
/// - LRFI: 10 characters, >= 7 decimals for |x| < 0.1 (grid, banking,
///   slope), so 5e-8 per value; the slope's 200 roundings of 5e-9 over
///   0.05 m steps add 5e-8, an explicit u's 7 decimals (5e-8 m) times the
///   slope 2e-9: below 3e-7;
/// - LDFI: 20 characters, >= 17 decimals: 1e-12.
fn tolerance(format: CrgFormat) -> f64 {
    match format {
        CrgFormat::Kdbi => 1e-12,
        CrgFormat::Krbi => 1e-7,
        CrgFormat::Lrfi => 3e-7,
        CrgFormat::Ldfi => 1e-12,
    }
}

#[test]
fn crg_round_trips_give_the_functions_at_grid_points_and_bilinear_between() {
    for explicit_u in [false, true] {
        let original = round_trip_surface(explicit_u);
        for format in FORMATS {
            let bytes = crg_bytes(&original, format, "round trip\n$ not a section end");
            let back = parse_crg(&bytes, "round-trip.crg")
                .unwrap_or_else(|e| panic!("{format:?}, explicit u {explicit_u}: {e}"));
            let tol = tolerance(format);
            let label = format!("{format:?}, explicit u {explicit_u}");
            assert_eq!(back.v_m(), original.v_m(), "{label}");
            assert_eq!(back.u_axis().len(), 201, "{label}");
            assert_eq!(
                matches!(back.u_axis(), UAxis::Explicit(_)),
                explicit_u,
                "{label}"
            );
            assert!(back.banking().is_some() && back.reference_elevation_m().is_some());
            for i in 0..201 {
                let (u0, u1) = (original.u_axis().at(i), back.u_axis().at(i));
                assert!((u0 - u1).abs() < 1e-6 * u0, "{label}: u[{i}] {u1} vs {u0}");
                for j in 0..7 {
                    let got = back.elevation_m(u1, back.v_m()[j]);
                    let want = expected_at(&original, i, j);
                    assert!(
                        (got - want).abs() < tol,
                        "{label}: z at ({i}, {j}) = {got}, function {want}"
                    );
                }
            }
            // Between grid points: bilinear in the cell's corner values,
            // plus the reference elevation and banking linear in u.
            for &(i, j, fu, fv) in &[(0, 0, 0.5, 0.5), (37, 2, 0.3, 0.8), (199, 5, 0.9, 0.1)] {
                let (ua, ub) = (back.u_axis().at(i), back.u_axis().at(i + 1));
                let (va, vb) = (back.v_m()[j], back.v_m()[j + 1]);
                let (u, v) = (ua + fu * (ub - ua), va + fv * (vb - va));
                let (oa, ob) = (original.u_axis().at(i), original.u_axis().at(i + 1));
                let g = |uu: f64, vv: f64| grid_fn(uu, vv);
                let bilinear = (1.0 - fu) * (1.0 - fv) * g(oa, va)
                    + fu * (1.0 - fv) * g(ob, va)
                    + (1.0 - fu) * fv * g(oa, vb)
                    + fu * fv * g(ob, vb);
                let along = |f: fn(f64) -> f64| (1.0 - fu) * f(oa) + fu * f(ob);
                let want = bilinear + along(reference_fn) + along(banking_fn) * v;
                let got = back.elevation_m(u, v);
                assert!(
                    (got - want).abs() < tol,
                    "{label}: z({u}, {v}) = {got}, bilinear {want}"
                );
                assert!((back.track(v).unwrap().elevation_at_m(u) - got).abs() < 1e-12);
            }
            // The heading channel comes back (phi_0 from START_PHI).
            assert!((back.heading_rad()[100] - original.heading_rad()[100]).abs() < 1e-6);
        }
    }
}

#[test]
fn crg_files_are_written_atomically_and_read_back() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("road.crg");
    let original = round_trip_surface(false);
    write_crg(&path, &original, CrgFormat::Kdbi, "file round trip").unwrap();
    let back = read_crg(&path).unwrap();
    assert_eq!(back.grid_m(), original.grid_m());
    let e = read_crg(&dir.path().join("missing.crg")).unwrap_err();
    assert_eq!(e.kind, CrgErrorKind::Read);
    assert!(e.to_string().contains("missing.crg"), "{e}");
}

/// A hand-written LRFI file in the style of the ASAM samples: long
/// sections by number (v = -1, 0, 1 m from V_RIGHT and V_INCREMENT),
/// `**unused**` for phi_0 and slope_0, a `*missing*` value, a 3.0 m grade
/// change through the slope channel from START_Z = 5.
fn hand_made(mods: &str) -> String {
    format!(
        "$CT                                     ! comment block\n\
         hand-made test road\n\
         $!*****************************************\n\
         $ROAD_CRG\n\
         REFERENCE_LINE_START_U   = 0.0\n\
         REFERENCE_LINE_END_U     = 3.0\n\
         REFERENCE_LINE_INCREMENT = 1.0         ! 4 cross sections\n\
         LONG_SECTION_V_RIGHT     = -1.0\n\
         LONG_SECTION_V_LEFT      =  1.0\n\
         LONG_SECTION_V_INCREMENT =  1.0\n\
         REFERENCE_LINE_START_Z   =  5.0\n\
         $!*****************************************\n\
         {mods}\
         $KD_DEFINITION\n\
         #:LRFI\n\
         U:reference line u,m,0,1.0\n\
         D:reference line phi,rad\n\
         D:reference line slope,m/m\n\
         D:long section 1,m\n\
         D:long section 2,m\n\
         D:long section 3,m\n\
         $!*****************************************\n\
         $$$$$$$$10$$$$$$$$20$$$$$$$$30$$$$$$$$40$$$$$$$$50$$$$$$$$60$$$$$$$$70$$$$$$$$80\n\
         **unused****unused** 0.0100000 0.0200000 0.0300000\n\
         \x200.1000000 0.1000000 0.0110000 0.0220000 0.0330000\n\
         \x200.1000000 0.2000000 *missing* 0.0200000 0.0300000\n\
         \x200.1000000-0.1000000 0.0100000 0.0200000 0.0300000\n"
    )
}

#[test]
fn a_hand_made_text_file_reads_as_the_c_api_reads_it() {
    // The missing value, in a file whose (empty) modifier section replaces
    // the C API's defaults: an error naming its line (the third data line)
    // and its v, unless GRID_NAN_MODE says how to replace it.
    let text = hand_made("$ROAD_CRG_MODS\n$\n");
    let missing_line = text.lines().position(|l| l.contains("*missing*")).unwrap() + 1;
    let e = parse_crg(text.as_bytes(), "hand.crg").unwrap_err();
    assert_eq!(e.place, CrgPlace::Line(missing_line), "{e}");
    assert!(
        e.what.contains("missing elevation") && e.what.contains("v = -1 m"),
        "{e}"
    );
    assert!(e.expected.contains("GRID_NAN_MODE"), "{e}");

    // GRID_NAN_MODE = 2: the rightmost value copies its left neighbour's
    // (crgLoaderHandleNaNs), 0.02 m at u = 2.
    let s = parse_crg(
        hand_made("$ROAD_CRG_MODS\nGRID_NAN_MODE = 2\n$\n").as_bytes(),
        "hand.crg",
    )
    .unwrap();
    assert_eq!(s.v_m(), &[-1.0, 0.0, 1.0]);
    // Reference elevation: z0 = START_Z = 5, z_i+1 = z_i + slope_i+1 du:
    // 5, 5.1, 5.3, 5.2 (slope_0, `**unused**`, is not used).
    let zr = s.reference_elevation_m().unwrap();
    for (got, want) in zr.iter().zip([5.0, 5.1, 5.3, 5.2]) {
        assert!((got - want).abs() < 1e-12, "{zr:?}");
    }
    assert!((s.elevation_m(2.0, -1.0) - 5.32).abs() < 1e-12);
    assert!((s.elevation_m(1.0, 1.0) - (0.033 + 5.1)).abs() < 1e-12);
    // phi_0 = START_PHI (0) replaces `**unused**`; phi_1 = 0.1 from the data.
    assert_eq!(s.heading_rad(), &[0.0, 0.1, 0.1, 0.1]);
    // Halfway between u = 1 and 2 at v = 0.5: the cell's four corners
    // (0.022, 0.033; 0.02, 0.03) average to 0.02625, the reference line
    // to 5.2.
    assert!((s.elevation_m(1.5, 0.5) - (0.02625 + 5.2)).abs() < 1e-12);

    // GRID_NAN_MODE = 1 with an offset: the missing value becomes 0.5 m;
    // SCALE_Z_GRID scales the grid (not the replacement, applied after).
    let s = parse_crg(
        hand_made("$ROAD_CRG_MODS\nGRID_NAN_MODE = 1\nGRID_NAN_OFFSET = 0.5\nSCALE_Z_GRID = 2\nREFLINE_OFFSET_Z = -5\n$\n")
            .as_bytes(),
        "hand.crg",
    )
    .unwrap();
    assert!((s.elevation_m(2.0, -1.0) - (0.5 + 5.3 - 5.0)).abs() < 1e-12);
    assert!((s.elevation_m(2.0, 0.0) - (0.04 + 5.3 - 5.0)).abs() < 1e-12);
}

/// A binary KRBI file laid out as ASAM's own samples (`belgian_block.crg`,
/// `handmade_curved_banked_sloped.crg`): lower-case keys, x/y and WGS84
/// placement, a virtual u channel, a phi channel and numbered long
/// sections, no `$ROAD_CRG_MODS` section (unless `mods` gives one), and
/// NaN where the measurement did not reach: the outer long sections of the
/// first and last cross sections, as a scanned road's ragged edges. Grid
/// z(i, j) = 0.001 (i + 1) + 0.01 j on v = -1, -0.5, 0, 0.5, 1 m, u = 10..14
/// m; `start_z` adds REFERENCE_LINE_START_Z.
fn asam_style_binary(mods: &str, start_z: Option<f64>) -> Vec<u8> {
    let key = |k: &str, x: f64| format!("{k:<25}= {x:24.16e}\n");
    let mut text = String::from("$CT\nASAM-style sample with NaN at the edges\n$\n$ROAD_CRG\n");
    text += &key("reference_line_start_u", 10.0);
    text += &key("reference_line_end_u", 14.0);
    text += &key("reference_line_increment", 1.0);
    text += &key("long_section_v_right", -1.0);
    text += &key("long_section_v_left", 1.0);
    text += &key("long_section_v_increment", 0.5);
    text += &key("reference_line_start_s", 0.0);
    text += &key("reference_line_end_s", 0.0);
    text += &key("reference_line_start_x", 233.99);
    text += &key("reference_line_start_y", 77.71);
    text += &key("reference_line_start_phi", 2.65);
    text += &key("reference_line_end_phi", 2.65);
    if let Some(z) = start_z {
        text += &key("reference_line_start_z", z);
        text += &key("reference_line_end_z", z);
    }
    text += &key("reference_line_start_lon", 9.2328);
    text += &key("reference_line_start_lat", 48.7857);
    text += "$\n";
    text += mods;
    text += "* written by crg_write\n$KD_DEFINITION\n#:KRBI\n";
    text += "U:reference line u,m,10.000,1.000\nD:reference line phi,rad\n";
    for n in 1..=5 {
        text += &format!("D:long section {n},m\n");
    }
    text += "$\n";
    text += &"$".repeat(72);
    text += "\n";
    let mut bytes = text.into_bytes();
    for i in 0..5 {
        bytes.extend_from_slice(&2.65f32.to_be_bytes());
        for j in 0..5 {
            let edge = (i == 0 || i == 4) && (j == 0 || j == 4);
            let z = if edge {
                f32::NAN
            } else {
                0.001 * (i + 1) as f32 + 0.01 * j as f32
            };
            bytes.extend_from_slice(&z.to_be_bytes());
        }
    }
    // 30 values: 10 NaN to fill two 80-byte records.
    for _ in 0..10 {
        bytes.extend_from_slice(&f32::NAN.to_be_bytes());
    }
    bytes
}

#[test]
fn files_without_a_modifier_section_get_the_c_api_default_modifiers() {
    // ASAM's samples have NaN at the grid's edges and no $ROAD_CRG_MODS:
    // the C API starts every data set with its default modifiers
    // (crgOptionSetDefaultModifiers: GRID_NAN_MODE = 2 "keep last",
    // REFPOINT_X/Y/Z/PHI = 0), which a modifier section replaces whole.
    let expect = |s: &RoadSurface, i: usize, j: usize, want: f64| {
        let got = s.grid_z_m(i, j);
        assert!(
            (got - want).abs() < 1e-8,
            "z[{i}][{j}] = {got}, expected {want}"
        );
    };
    // START_Z given, no slope: REFPOINT_Z = 0 moves only header values
    // the C API does not use (its reference-line z is not computed), so
    // the grid is as written, the NaNs replaced by their neighbours: the
    // rightmost (v = 1) copies v = 0.5, the leftmost (v = -1) the first
    // value to its left, v = -0.5.
    let s = parse_crg(&asam_style_binary("", Some(0.0)), "belgian.crg").unwrap();
    expect(&s, 0, 4, 0.001 + 0.03);
    expect(&s, 0, 0, 0.001 + 0.01);
    expect(&s, 4, 4, 0.005 + 0.03);
    expect(&s, 4, 0, 0.005 + 0.01);
    expect(&s, 2, 2, 0.003 + 0.02);
    expect(&s, 2, 0, 0.003);
    // Without START_Z the default REFPOINT_Z = 0 moves the whole road so
    // that z(u_first, v = 0) = 0: by -(0.001 + 0.02) m.
    let s = parse_crg(&asam_style_binary("", None), "sample.crg").unwrap();
    assert!(s.elevation_m(10.0, 0.0).abs() < 1e-8);
    expect(&s, 2, 2, 0.003 + 0.02 - 0.021);
    expect(&s, 0, 4, 0.001 + 0.03 - 0.021);
    // A modifier section, even one that only scales, gets no defaults: the
    // first NaN is an error (the first cross section's v = -1, at the first
    // z value after the phi) and nothing is moved.
    let data = data_start(&asam_style_binary(
        "$ROAD_CRG_MODS\nSCALE_Z_GRID = 1\n$\n",
        None,
    ));
    let e = parse_crg(
        &asam_style_binary("$ROAD_CRG_MODS\nSCALE_Z_GRID = 1\n$\n", None),
        "mods.crg",
    )
    .unwrap_err();
    assert_eq!(e.place, CrgPlace::Byte(data + 4), "{e}");
    assert!(
        e.what.contains("missing elevation (NaN)") && e.what.contains("v = -1 m"),
        "{e}"
    );
    assert!(e.expected.contains("replaces the C API's defaults"), "{e}");
    let s = parse_crg(
        &asam_style_binary("$ROAD_CRG_MODS\nGRID_NAN_MODE = 2\n$\n", None),
        "mods.crg",
    )
    .unwrap();
    expect(&s, 2, 2, 0.003 + 0.02);
    expect(&s, 0, 4, 0.001 + 0.03);

    // The hand-made text file (START_Z = 5 and a slope channel, so the C
    // API computes its reference-line z) without a section: its missing
    // value copies its neighbour (0.02 m at u = 2, v = -1), and REFPOINT_Z
    // = 0 moves the reference line by -z(0, 0) = -(0.02 + 5) m.
    let s = parse_crg(hand_made("").as_bytes(), "hand.crg").unwrap();
    assert!(s.elevation_m(0.0, 0.0).abs() < 1e-12);
    assert!((s.elevation_m(2.0, -1.0) - (0.02 + 5.3 - 5.02)).abs() < 1e-12);
    // Files ridesim writes carry an empty section: read back unmoved.
    let written = crg_bytes(&s, CrgFormat::Kdbi, "round trip");
    assert!(String::from_utf8_lossy(&written).contains("\n$ROAD_CRG_MODS\n"));
    assert_eq!(parse_crg(&written, "w.crg").unwrap().grid_m(), s.grid_m());
}

#[test]
fn a_binary_file_as_the_asam_matlab_tools_write_it_reads() {
    // Laid out as crg_write.m / ipl_write.m write KRBI: lower-case keys in
    // %24.16e, a `*` timestamp line outside the sections, a virtual u
    // channel, NaN as the (ignored) first phi and slope, numbered long
    // sections, data padded with NaN to whole 80-byte records.
    let key = |k: &str, x: f64| format!("{k:<26}= {x:24.16e}\n");
    let mut text = String::from("$CT\nMatlab-style test road\n$\n$ROAD_CRG\n");
    text += &key("reference_line_start_u", 0.0);
    text += &key("reference_line_end_u", 4.0);
    text += &key("reference_line_increment", 1.0);
    text += &key("long_section_v_right", -1.0);
    text += &key("long_section_v_left", 1.0);
    text += &key("long_section_v_increment", 1.0);
    text += &key("reference_line_start_phi", 0.05);
    text += &key("reference_line_curv_check", 1.0);
    text += "$\n* written by crg_write at 2024-01-01 12:00:00\n$KD_DEFINITION\n#:KRBI\n";
    text += "U:reference line u,m,0.000,1.000\nD:reference line phi,rad\n";
    text += "D:reference line slope,m/m\nD:long section 1,m\nD:long section 2,m\n";
    text += "D:long section 3,m\n$\n";
    text += &"$".repeat(72);
    text += "\n";
    let mut bytes = text.into_bytes();
    let phi = [f32::NAN, 0.1, 0.1, 0.2, 0.2];
    let slope = [f32::NAN, 0.01, 0.02, 0.0, -0.01];
    for i in 0..5 {
        let row = [
            phi[i],
            slope[i],
            0.001 * i as f32,
            0.002 * i as f32,
            0.003 * i as f32,
        ];
        for x in row {
            bytes.extend_from_slice(&x.to_be_bytes());
        }
    }
    // 25 values: mod(-25, 20) = 15 NaN to fill two 80-byte records.
    for _ in 0..15 {
        bytes.extend_from_slice(&f32::NAN.to_be_bytes());
    }
    let s = parse_crg(&bytes, "matlab.crg").unwrap();
    assert_eq!(s.v_m(), &[-1.0, 0.0, 1.0]);
    assert_eq!(s.u_end_m(), 4.0);
    // phi_0 = START_PHI; the reference line z from the slope, from 0:
    // 0, 0.01, 0.03, 0.03, 0.02 (f32 data: within 1e-8).
    assert_eq!(s.heading_rad()[0], 0.05);
    let zr = s.reference_elevation_m().unwrap();
    for (got, want) in zr.iter().zip([0.0, 0.01, 0.03, 0.03, 0.02]) {
        assert!((got - want).abs() < 1e-8, "{zr:?}");
    }
    assert!((s.elevation_m(3.0, 1.0) - (0.009 + 0.03)).abs() < 1e-8);
    assert!((s.elevation_m(3.5, -1.0) - (0.0035 + 0.025)).abs() < 1e-8);
}

fn crg_error(bytes: &[u8]) -> CrgError {
    match parse_crg(bytes, "bad.crg") {
        Ok(_) => panic!("expected an error"),
        Err(e) => e,
    }
}

/// A small valid binary file to break.
fn small_binary(format: CrgFormat) -> Vec<u8> {
    let u = UAxis::Uniform {
        start_m: 0.0,
        increment_m: 0.125,
        count: 30,
    };
    let z = (0..30 * 4).map(|k| 0.001 * k as f64).collect();
    crg_bytes(
        &RoadSurface::new(u, vec![-1.0, 0.0, 0.5, 1.0], z).unwrap(),
        format,
        "",
    )
}

/// `bytes` with the first `from` in its text header replaced by `to` (the
/// binary data after it kept byte for byte).
fn edit_header(bytes: &[u8], from: &str, to: &str) -> Vec<u8> {
    let start = data_start(bytes);
    let header = std::str::from_utf8(&bytes[..start]).unwrap();
    assert!(header.contains(from), "`{from}` not in the header");
    let mut out = header.replacen(from, to, 1).into_bytes();
    out.extend_from_slice(&bytes[start..]);
    out
}

fn data_start(bytes: &[u8]) -> usize {
    let text = String::from_utf8_lossy(bytes);
    text.find("$$$$")
        .map(|i| i + text[i..].find('\n').unwrap() + 1)
        .unwrap()
}

#[test]
fn broken_files_are_clear_errors() {
    let good = small_binary(CrgFormat::Krbi);
    assert!(parse_crg(&good, "good.crg").is_ok());
    let start = data_start(&good);

    // Truncated: the header declares 30 x 4 f32 = 480 bytes.
    let e = crg_error(&good[..good.len() - 100]);
    assert_eq!(e.place, CrgPlace::Byte(start));
    assert!(
        e.what
            .contains("declares 30 cross sections of 4 KRBI values (480 bytes)"),
        "{e}"
    );
    assert!(e.expected.contains("truncated"), "{e}");

    // 200 bytes too many: more than the 79 bytes of padding allowed.
    let mut long = good.clone();
    long.extend_from_slice(&[0u8; 200]);
    let e = crg_error(&long);
    assert_eq!(e.place, CrgPlace::Byte(start + 480));
    assert!(e.what.contains("200 bytes follow"), "{e}");

    // A number where the NaN padding should be.
    let mut padded = good.clone();
    padded.extend_from_slice(&1.0f32.to_be_bytes());
    let e = crg_error(&padded);
    assert!(
        e.what.contains("bytes follow") || e.what.contains("a number after"),
        "{e}"
    );

    // A NaN in the binary grid: named by byte offset and v.
    let mut nan = good.clone();
    nan[start + 4 * 6..start + 4 * 7].copy_from_slice(&f32::NAN.to_be_bytes());
    let e = crg_error(&nan);
    assert_eq!(e.place, CrgPlace::Byte(start + 24));
    assert!(
        e.what.contains("data row 2") && e.what.contains("v = 0.5 m"),
        "{e}"
    );

    // Huge declared sizes: refused from the header before any allocation.
    for end_u in ["1e15", "1e300", "1e308"] {
        let huge = edit_header(
            &good,
            "REFERENCE_LINE_END_U     = 3.625",
            &format!("REFERENCE_LINE_END_U     = {end_u}"),
        );
        let e = crg_error(&huge);
        assert_eq!(e.kind, CrgErrorKind::Invalid, "{e}");
        assert!(
            e.what.contains("cross sections") && e.to_string().len() < 300,
            "{e}"
        );
    }
    let tiny_increment = edit_header(
        &good,
        "REFERENCE_LINE_INCREMENT = 0.125",
        "REFERENCE_LINE_INCREMENT = 1e-300",
    );
    let e = crg_error(&tiny_increment);
    assert!(
        e.what.contains("declares") || e.what.contains("give"),
        "{e}"
    );

    // Garbage.
    let e = crg_error(b"\x00\x01\x02garbage\xff\xfe");
    assert!(e.what.contains("no data section"), "{e}");
    assert!(crg_error(b"").what.contains("no data section"));
}

#[test]
fn unsupported_features_are_named() {
    let file = small_binary(CrgFormat::Kdbi);
    let cases = [
        (
            "$ROAD_CRG\n",
            "$ROAD_CRG_FILE\nother.crg\n$\n$ROAD_CRG\n",
            "$ROAD_CRG_FILE",
        ),
        (
            "$ROAD_CRG\n",
            "$ROAD_CRG_MODS\nREFPOINT_X = 3\n$\n$ROAD_CRG\n",
            "REFPOINT_X",
        ),
        (
            "$ROAD_CRG\n",
            "$ROAD_CRG_MODS\nSCALE_LENGTH = 2\n$\n$ROAD_CRG\n",
            "SCALE_LENGTH",
        ),
        (
            "$ROAD_CRG\n",
            "$ROAD_CRG_OPTS\nBORDER_SMOOTH_UBEG = 1\n$\n$ROAD_CRG\n",
            "BORDER_SMOOTH_UBEG",
        ),
        (
            "#:KDBI\n",
            "#:KDBI\nD:reference line x,m\n",
            "reference line x",
        ),
        ("#:KDBI\n", "#:KDBI\nD:friction,-\n", "friction"),
        ("#:KDBI", "#:XYZW", "#:XYZW"),
        (
            "$ROAD_CRG\n",
            "$ROAD_CRG\nREFERENCE_LINE_FOO = 1\n",
            "REFERENCE_LINE_FOO",
        ),
        (
            "$ROAD_CRG\n",
            "$ROAD_CRG\nREFERENCE_LINE_END_B = 0.1\n",
            "REFERENCE_LINE_END_B",
        ),
        (
            "$ROAD_CRG\n",
            "$ROAD_CRG\nREFERENCE_LINE_OFFSET_Z = 100\n",
            "REFERENCE_LINE_OFFSET_Z",
        ),
        ("$ROAD_CRG\n", "$ROAD_SOMETHING\n", "$ROAD_SOMETHING"),
    ];
    for (from, to, named) in cases {
        let e = crg_error(&edit_header(&file, from, to));
        assert_eq!(e.kind, CrgErrorKind::Unsupported, "{named}: {e}");
        assert!(e.to_string().contains(named), "{named}: {e}");
    }
    // x/y-only modifiers and the map projection do not change z: accepted.
    let placed = edit_header(
        &file,
        "$ROAD_CRG\n",
        "$ROAD_CRG_MODS\nREFLINE_OFFSET_X = 100\nREFLINE_OFFSET_PHI = 0.3\n$\n$ROAD_CRG_MPRO\nPROJ_NM = x\n$\n$ROAD_CRG\nREFERENCE_LINE_START_X = 7\n",
    );
    assert_eq!(
        parse_crg(&placed, "p.crg").unwrap(),
        parse_crg(&file, "p.crg").unwrap()
    );
}

/// Bytes changed at random: flipped, cut, inserted, or set to characters
/// the parsers react to.
fn mutate(rng: &mut rand_pcg::Pcg64, input: &mut Vec<u8>) {
    const SPECIAL: &[u8] = b"$*=!.-+eD0123456789 \n\r,#:";
    for _ in 0..rng.random_range(1..5) {
        if input.is_empty() {
            input.push(rng.random());
            continue;
        }
        let at = rng.random_range(0..input.len());
        match rng.random_range(0..6) {
            0 => input[at] = rng.random(),
            1 => input[at] = SPECIAL[rng.random_range(0..SPECIAL.len())],
            2 => input.truncate(at),
            3 => {
                let n = rng.random_range(1..40);
                let bytes: Vec<u8> = (0..n).map(|_| rng.random()).collect();
                input.splice(at..at, bytes);
            }
            4 => {
                let end = (at + rng.random_range(1..200)).min(input.len());
                input.drain(at..end);
            }
            _ => {
                let end = (at + rng.random_range(1..60)).min(input.len());
                let copy = input[at..end].to_vec();
                input.splice(at..at, copy);
            }
        }
    }
}

#[test]
fn parsers_never_panic_on_random_input() {
    // 4000 inputs: mutations of valid files in all four formats (with and
    // without reference-line channels) and pure random bytes after a valid
    // header. Every one must give Ok or a CrgError, never a panic; seeded,
    // so a failure is reproducible (the iteration is in the message).
    let mut rng = rand_pcg::Pcg64::seed_from_u64(11);
    let mut seeds: Vec<Vec<u8>> = FORMATS.iter().map(|&f| small_binary(f)).collect();
    let small = {
        let u = UAxis::Explicit(vec![0.0, 0.1, 0.2, 0.3, 0.4]);
        RoadSurface::new(u, vec![-0.5, 0.5], vec![0.01; 10])
            .unwrap()
            .with_reference_elevation(vec![0.0, 0.01, 0.02, 0.01, 0.0])
            .unwrap()
            .with_banking(vec![0.02; 5])
            .unwrap()
            .with_heading(vec![0.0, 0.1, 0.2, 0.3, 0.4])
            .unwrap()
    };
    seeds.extend(FORMATS.iter().map(|&f| crg_bytes(&small, f, "fuzz")));
    seeds.push(hand_made("$ROAD_CRG_MODS\nGRID_NAN_MODE = 2\n$\n").into_bytes());
    let (mut ok, mut errors) = (0, 0);
    for iteration in 0..4000 {
        let mut input = seeds[iteration % seeds.len()].clone();
        if iteration % 8 == 7 {
            let start = data_start(&input);
            input.truncate(start);
            let n = rng.random_range(0..600);
            input.extend((0..n).map(|_| rng.random::<u8>()));
        } else {
            mutate(&mut rng, &mut input);
        }
        let result = std::panic::catch_unwind(|| parse_crg(&input, "fuzz.crg"));
        match result {
            Ok(Ok(_)) => ok += 1,
            Ok(Err(e)) => {
                assert!(!e.what.is_empty() && !e.expected.is_empty());
                errors += 1;
            }
            Err(_) => panic!(
                "parse_crg panicked on iteration {iteration} ({} bytes)",
                input.len()
            ),
        }
    }
    assert!(errors > 1000 && ok > 50, "{ok} parsed, {errors} errors");

    // The profile CSV parser, likewise.
    let csv = b"distance_m,elevation_mm\n0,1\n0.5,2\n1.0,-3\n1.5,0.25\n".to_vec();
    for iteration in 0..1000 {
        let mut input = csv.clone();
        mutate(&mut rng, &mut input);
        let result = std::panic::catch_unwind(|| parse_profile_csv(&input, "fuzz.csv"));
        assert!(
            result.is_ok(),
            "parse_profile_csv panicked on iteration {iteration}"
        );
    }
}

#[test]
fn profile_csv_files_read_into_profiles() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("p.csv");
    std::fs::write(&path, "distance_m,elevation_mm\n0,1\n0.5,2\n2,-3\n").unwrap();
    let p = read_profile_csv(&path).unwrap();
    // Linear between points: halfway from 0.5 m (2 mm) to 2 m (-3 mm).
    assert!((p.elevation_at_m(1.25) + 0.0005).abs() < 1e-15);
    assert_eq!(p.length_m(), 2.0);
    let e = read_profile_csv(&dir.path().join("none.csv")).unwrap_err();
    assert!(
        e.to_string().contains("none.csv: cannot read the file"),
        "{e}"
    );
}
