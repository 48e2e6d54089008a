//! `ridesim road`'s outputs (docs/roads.md): the roughness of each wheel
//! track of a road (CONVENTIONS §8) as roughness.csv, the displacement PSD
//! against the ISO 8608 class lines (psd.png) and the elevation profile
//! (profile.png), built as data, and the printed table.

use std::path::Path;

use crate::analysis::roughness::{road_roughness, RoadRoughness, ISO8608_FIT_BAND_CYCLE_PER_M};
use crate::analysis::AnalysisError;
use crate::report::chart::{
    Figure, LegendPosition, LineChart, LineStyle, Note, Panels, Series, CHART_SIZE,
};
use crate::report::output::Output;
use crate::report::table::{csv_field, Table};
use crate::report::text::outln;
use crate::road::{ISO8608_CLASSES, ISO8608_N0_CYCLE_PER_M};

/// One wheel track of a road, uniformly sampled, with its roughness.
#[derive(Debug, Clone)]
pub struct RoadTrack {
    /// The track's name in the table and the legends (e.g. `left v=+0.75m`).
    pub name: String,
    /// Distance of the first sample (m).
    pub start_m: f64,
    /// Sample spacing (m).
    pub spacing_m: f64,
    /// Elevation samples (m).
    pub elevation_m: Vec<f64>,
    pub roughness: RoadRoughness,
}

impl RoadTrack {
    /// The track `name` sampled every `spacing_m` from `start_m`, its IRI,
    /// rms and ISO 8608 class fit computed ([`road_roughness`]).
    pub fn new(
        name: impl Into<String>,
        start_m: f64,
        spacing_m: f64,
        elevation_m: Vec<f64>,
    ) -> Result<RoadTrack, AnalysisError> {
        let roughness = road_roughness(&elevation_m, spacing_m)?;
        Ok(RoadTrack {
            name: name.into(),
            start_m,
            spacing_m,
            elevation_m,
            roughness,
        })
    }
}

/// Columns of roughness.csv: the roughness, then the class fit's quality
/// (the band it used, its R^2 in log-log, the free-slope waviness).
pub const ROUGHNESS_HEADER: [&str; 10] = [
    "track",
    "length_m",
    "rms_elevation_mm",
    "iri_m_per_km",
    "gd_n0_m3",
    "iso8608_class",
    "fit_band_low_cycle_per_m",
    "fit_band_high_cycle_per_m",
    "fit_r_squared",
    "waviness",
];

/// roughness.csv: one row per track.
pub fn roughness_table(tracks: &[RoadTrack]) -> Table {
    let mut t = Table::new(&ROUGHNESS_HEADER);
    t.rows = tracks
        .iter()
        .map(|tr| {
            let r = &tr.roughness;
            vec![
                tr.name.clone(),
                csv_field(r.length_m),
                csv_field(1e3 * r.rms_elevation_m),
                csv_field(r.iri_m_per_km),
                csv_field(r.iso8608.gd_n0_m3),
                r.iso8608.class.to_string(),
                csv_field(r.iso8608.fit_band_cycle_per_m.0),
                csv_field(r.iso8608.fit_band_cycle_per_m.1),
                csv_field(r.iso8608.r_squared),
                r.iso8608.waviness.map_or(String::new(), csv_field),
            ]
        })
        .collect();
    t
}

/// Colours of a track's band PSD and of its fit (past the eight class
/// colours).
const BAND_COLOUR: usize = 8;
const FIT_COLOUR: usize = 9;

/// The PSD chart's unit, 1e-6 m^3 (ISO 8608 tabulates G_d(n0) in it).
const PSD_UNIT_M3: f64 = 1e-6;

/// G_d(n) = G_d(n0) (n / n0)^-2 at the ends of `band` (cycle/m), in
/// 1e-6 m^3.
fn class_line(gd_n0_m3: f64, (lo, hi): (f64, f64)) -> Vec<(f64, f64)> {
    [lo, hi]
        .iter()
        .map(|&n| {
            (
                n,
                gd_n0_m3 * (n / ISO8608_N0_CYCLE_PER_M).powi(-2) / PSD_UNIT_M3,
            )
        })
        .collect()
}

/// One track's PSD chart: the eight ISO 8608 class lines (each named by
/// its letter on the line) over the fit band 0.011-2.83 cycle/m, the
/// track's third-octave band PSD (the fit's data) and its fitted line over
/// the frequencies the fit used (a short road has no data at the band's low
/// end), log-log.
pub fn psd_chart(track: &RoadTrack) -> LineChart {
    let fit = &track.roughness.iso8608;
    let mut chart = LineChart::new(
        format!(
            "Displacement PSD, {} (ISO 8608 class {})",
            track.name, fit.class
        ),
        "spatial frequency n (cycle/m)",
        "displacement PSD G_d (1e-6 m^3)",
    );
    chart.log_x = true;
    chart.log_y = true;
    // The class lines cross the whole chart: each is named on the line,
    // near its right end, and the legend (in the empty corner under class
    // A's line) carries one entry for the eight.
    chart.legend = LegendPosition::LowerLeft;
    chart.series.push(
        Series::new(
            "ISO 8608 classes A (k = 0) to H (k = 7): G_d(n0) = 16e-6 m^3 x 4^k",
            Vec::new(),
        )
        .color(7)
        .style(LineStyle::Dashed)
        .width(1),
    );
    for (i, (class, gd)) in ISO8608_CLASSES.iter().enumerate().rev() {
        let line = class_line(*gd, ISO8608_FIT_BAND_CYCLE_PER_M);
        chart.series.push(
            Series::new("", line.clone())
                .color(i)
                .style(LineStyle::Dashed)
                .width(1),
        );
        // The class's letter just right of its line's end (the lines stop
        // at the fit band's 2.83 cycle/m; the axis runs on to 4), its box
        // about centred on the line (its top a fifth of a decade up).
        let end = line[line.len() - 1];
        chart.notes.push(Note {
            x: end.0 * 1.03,
            y: end.1 * 1.6,
            text: class.to_string(),
        });
    }
    let band: Vec<(f64, f64)> = fit
        .band_centre_cycle_per_m
        .iter()
        .copied()
        .zip(fit.band_psd_m3.iter().map(|g| g / PSD_UNIT_M3))
        .collect();
    chart.series.push(
        Series::new(format!("{}: third-octave band PSD", track.name), band)
            .color(BAND_COLOUR)
            .style(LineStyle::LineMarkers)
            .width(3),
    );
    // The fitted line only over the frequencies the fit used.
    let (f_lo, f_hi) = fit.fit_band_cycle_per_m;
    chart.series.push(
        Series::new(
            format!(
                "fit over {}-{} cycle/m: G_d(n0) = {:.1}e-6 m^3 (n/n0)^-2, class {}, R^2 = {:.2}",
                sig(f_lo),
                sig(f_hi),
                fit.gd_n0_m3 * 1e6,
                fit.class,
                fit.r_squared
            ),
            class_line(fit.gd_n0_m3, fit.fit_band_cycle_per_m),
        )
        .color(FIT_COLOUR)
        .width(2),
    );
    let (lo, hi) = ISO8608_FIT_BAND_CYCLE_PER_M;
    // To 4 cycle/m: room right of the lines' ends for the class letters.
    chart.x_range = Some((0.01, 4.0));
    // Class A's line at 2.83 cycle/m to class H's at 0.011, and the data.
    let mut y_lo = ISO8608_CLASSES[0].1 * (hi / ISO8608_N0_CYCLE_PER_M).powi(-2) / PSD_UNIT_M3;
    let mut y_hi = ISO8608_CLASSES[ISO8608_CLASSES.len() - 1].1
        * (lo / ISO8608_N0_CYCLE_PER_M).powi(-2)
        / PSD_UNIT_M3;
    for g in fit
        .band_psd_m3
        .iter()
        .map(|g| g / PSD_UNIT_M3)
        .filter(|g| *g > 0.0)
    {
        y_lo = y_lo.min(g);
        y_hi = y_hi.max(g);
    }
    // Whole decades, so that the log ticks stay legible.
    chart.y_range = Some((
        10f64.powf(y_lo.log10().floor()),
        10f64.powf(y_hi.log10().ceil()),
    ));
    chart
}

/// At most this many points per profile curve: longer tracks are drawn as
/// the min and max of each of this many / 2 stretches (every peak kept).
pub const MAX_PROFILE_POINTS: usize = 20_000;

/// The points (distance m, elevation mm) of a track for the profile chart.
fn profile_points(track: &RoadTrack) -> Vec<(f64, f64)> {
    let z = &track.elevation_m;
    let at = |k: usize| (track.start_m + k as f64 * track.spacing_m, 1e3 * z[k]);
    if z.len() <= MAX_PROFILE_POINTS {
        return (0..z.len()).map(at).collect();
    }
    let buckets = MAX_PROFILE_POINTS / 2;
    let mut points = Vec::with_capacity(MAX_PROFILE_POINTS);
    for b in 0..buckets {
        let (i0, i1) = (b * z.len() / buckets, (b + 1) * z.len() / buckets);
        let (mut lo, mut hi) = (i0, i0);
        for k in i0..i1 {
            if z[k] < z[lo] {
                lo = k;
            }
            if z[k] > z[hi] {
                hi = k;
            }
        }
        points.push(at(lo.min(hi)));
        points.push(at(lo.max(hi)));
    }
    points
}

/// profile.png: each track's elevation (mm) against distance (m).
pub fn profile_chart(source: &str, tracks: &[RoadTrack]) -> LineChart {
    let mut chart = LineChart::new(
        format!("Road profile, {source}"),
        "distance along the road u (m)",
        "elevation (mm)",
    );
    for (i, t) in tracks.iter().enumerate() {
        chart.series.push(
            Series::new(t.name.clone(), profile_points(t))
                .color(i)
                .width(1),
        );
    }
    chart
}

/// psd.png: one chart for one track, panels one above the other for
/// several.
pub fn psd_figure(tracks: &[RoadTrack]) -> Figure {
    if tracks.len() == 1 {
        return Figure::Chart(psd_chart(&tracks[0]));
    }
    Figure::Panels(Panels {
        charts: tracks.iter().map(psd_chart).collect(),
        columns: 1,
        size_px: (CHART_SIZE.0, CHART_SIZE.1 * tracks.len() as u32),
    })
}

/// The files of `ridesim road`: roughness.csv, psd.png, profile.png.
pub fn outputs(source: &str, tracks: &[RoadTrack]) -> Vec<Output> {
    vec![
        Output::table("roughness.csv", roughness_table(tracks)),
        Output::figure("psd.png", psd_figure(tracks)).drawing("drawing the road PSD chart"),
        Output::figure("profile.png", Figure::Chart(profile_chart(source, tracks)))
            .drawing("drawing the road profile chart"),
    ]
}

/// Why a track's class should not be taken at its word
/// ([`crate::analysis::roughness::Iso8608Fit::concerns`]), one line per
/// concern, naming the track (printed as `warning: ...`).
pub fn warnings(source: &str, tracks: &[RoadTrack]) -> Vec<String> {
    tracks
        .iter()
        .flat_map(|t| {
            t.roughness
                .iso8608
                .concerns()
                .into_iter()
                .map(move |c| format!("{source}: {}: {c}", t.name))
        })
        .collect()
}

/// A spatial frequency for labels: 3 significant digits.
fn sig(n: f64) -> String {
    let digits = (2 - n.abs().log10().floor() as i32).max(0) as usize;
    format!("{n:.digits$}")
}

/// The printed table: what was analysed, one line per track, the files.
pub fn summary(source: &str, note: &str, tracks: &[RoadTrack], out: &Path) -> String {
    let mut s = String::new();
    outln!(s, "Road roughness of {source}");
    if !note.is_empty() {
        outln!(s, "{note}");
    }
    outln!(
        s,
        "{:<24} {:>10} {:>10} {:>10} {:>12} {:>6} {:>15} {:>6}",
        "track",
        "length m",
        "rms mm",
        "IRI m/km",
        "Gd(n0) 1e-6",
        "class",
        "fit band c/m",
        "R^2"
    );
    for t in tracks {
        let r = &t.roughness;
        let (lo, hi) = r.iso8608.fit_band_cycle_per_m;
        outln!(
            s,
            "{:<24} {:>10.2} {:>10.3} {:>10.3} {:>12.1} {:>6} {:>15} {:>6.2}",
            t.name,
            r.length_m,
            1e3 * r.rms_elevation_m,
            r.iri_m_per_km,
            1e6 * r.iso8608.gd_n0_m3,
            r.iso8608.class,
            format!("{}-{}", sig(lo), sig(hi)),
            r.iso8608.r_squared
        );
    }
    outln!(
        s,
        "IRI: ASTM E1926 golden car at 80 km/h; class: ISO 8608 fit of G_d(n0) (n/n0)^-2 over the band shown (within 0.011-2.83 cycle/m), R^2 of the fit in log-log."
    );
    outln!(s, "wrote {}", out.display());
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sine_track(name: &str, amplitude_m: f64, wavelength_m: f64, length_m: f64) -> RoadTrack {
        let dx = 0.01;
        let n = (length_m / dx).round() as usize + 1;
        let z = (0..n)
            .map(|k| amplitude_m * (std::f64::consts::TAU * k as f64 * dx / wavelength_m).sin())
            .collect();
        RoadTrack::new(name, 0.0, dx, z).unwrap()
    }

    #[test]
    fn table_has_the_issue_columns_in_mm_and_m_per_km() {
        let t = sine_track("profile", 0.002, 2.0, 500.0);
        let table = roughness_table(&[t]);
        assert_eq!(table.header, ROUGHNESS_HEADER);
        assert_eq!(table.column("track").unwrap(), ["profile"]);
        assert_eq!(table.column("length_m").unwrap(), ["500"]);
        // rms of a 2 mm sine over whole periods: 2 / sqrt 2 mm.
        let rms: f64 = table.column("rms_elevation_mm").unwrap()[0]
            .parse()
            .unwrap();
        assert!((rms - 2.0 / 2f64.sqrt()).abs() < 1e-3, "{rms}");
        // CHECK-VALUES: IRI of the 2 m, 2 mm sine is 5.964 m/km.
        let iri: f64 = table.column("iri_m_per_km").unwrap()[0].parse().unwrap();
        assert!((iri - 5.964).abs() < 5e-3, "{iri}");
    }

    #[test]
    fn psd_chart_shows_the_eight_class_lines_the_bands_and_the_fit() {
        let t = sine_track("centre v=0m", 0.01, 5.0, 200.0);
        let c = psd_chart(&t);
        assert!(c.log_x && c.log_y);
        assert_eq!(c.x_label, "spatial frequency n (cycle/m)");
        assert_eq!(c.y_label, "displacement PSD G_d (1e-6 m^3)");
        // One legend entry for the eight class lines (each drawn unlabelled
        // and named by its letter on the chart, H first), then the bands
        // and the fit.
        assert_eq!(c.series.len(), 11);
        let labels: Vec<&str> = c.series.iter().map(|s| s.label.as_str()).collect();
        assert_eq!(
            labels[0],
            "ISO 8608 classes A (k = 0) to H (k = 7): G_d(n0) = 16e-6 m^3 x 4^k"
        );
        assert!(labels[1..9].iter().all(|l| l.is_empty()));
        let letters: Vec<&str> = c.notes.iter().map(|n| n.text.as_str()).collect();
        assert_eq!(letters, ["H", "G", "F", "E", "D", "C", "B", "A"]);
        assert_eq!(labels[9], "centre v=0m: third-octave band PSD");
        assert!(labels[10].starts_with("fit over "), "{}", labels[10]);
        // The fitted line runs over the frequencies the fit used only: a
        // 200 m road's segments of 40.96 m give bins from 2 / 40.96 =
        // 0.0488 cycle/m, not the band's 0.011.
        let fit_line = &c.series[10].points;
        let (f_lo, f_hi) = t.roughness.iso8608.fit_band_cycle_per_m;
        assert!((f_lo - 2.0 / 40.96).abs() < 1e-12, "{f_lo}");
        assert_eq!((fit_line[0].0, fit_line[1].0), (f_lo, f_hi));
        assert!(
            labels[10].contains("0.0488-2.81 cycle/m") && labels[10].contains("R^2 = "),
            "{}",
            labels[10]
        );
        // Each class line: G_d(n0) (in 1e-6 m^3) at n0 = 0.1 on the
        // (n/n0)^-2 line, over
        // the fit band 2^-6.5 .. 2^1.5 cycle/m.
        let c_line = &c.series[6].points;
        let (lo, hi) = (2f64.powf(-6.5), 2f64.powf(1.5));
        assert!((c_line[0].0 - lo).abs() < 1e-15 && (c_line[1].0 - hi).abs() < 1e-15);
        assert!((c_line[0].1 - 256.0 * (lo / 0.1).powi(-2)).abs() < 1e-9);
        // The y range holds every class line and every band value.
        let (lo, hi) = c.y_range.unwrap();
        for s in &c.series {
            for &(_, y) in &s.points {
                assert!(y >= lo && y <= hi, "{y} outside {lo}..{hi}");
            }
        }
        // To 4 cycle/m: room right of the lines' ends for the letters.
        assert_eq!(c.x_range, Some((0.01, 4.0)));
    }

    #[test]
    fn profile_chart_in_mm_and_metres_and_envelope_keeps_peaks() {
        let t = sine_track("left", 0.003, 1.0, 300.0);
        assert!(t.elevation_m.len() > MAX_PROFILE_POINTS);
        let c = profile_chart("road.csv", &[t]);
        assert_eq!(c.x_label, "distance along the road u (m)");
        assert_eq!(c.y_label, "elevation (mm)");
        let p = &c.series[0].points;
        assert_eq!(p.len(), MAX_PROFILE_POINTS);
        let max = p.iter().map(|q| q.1).fold(f64::MIN, f64::max);
        let min = p.iter().map(|q| q.1).fold(f64::MAX, f64::min);
        assert!((max - 3.0).abs() < 1e-9 && (min + 3.0).abs() < 1e-9);
        assert!(p.windows(2).all(|w| w[1].0 >= w[0].0));
        assert!(p.last().unwrap().0 > 299.9);
    }

    #[test]
    fn several_tracks_are_panels_one_is_a_chart() {
        let a = sine_track("a", 0.01, 5.0, 100.0);
        let b = sine_track("b", 0.01, 5.0, 100.0);
        assert!(matches!(
            psd_figure(std::slice::from_ref(&a)),
            Figure::Chart(_)
        ));
        match psd_figure(&[a, b]) {
            Figure::Panels(p) => assert_eq!(p.charts.len(), 2),
            _ => panic!("panels expected"),
        }
    }
}
