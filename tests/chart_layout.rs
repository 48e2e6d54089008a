//! Where the charts put their text, checked on the layouts they are drawn
//! with ([`Figure::layouts`]): legends clear of the data (tested by
//! sampling every drawn segment pixel by pixel, not by the placement's own
//! test), notes clear of the members they name, titles as large as the
//! labels or larger, and on the panel.

use std::path::PathBuf;

use ridesim::config::design::load_design;
use ridesim::kinematics::{BumpPoint, Linkage, SweepRange};
use ridesim::report::chart::glyphs::text_width_px;
use ridesim::report::chart::layout::{ChartLayout, Marks, Rect};
use ridesim::report::chart::{Figure, LineChart, Panels, Series};
use ridesim::report::road::{psd_chart, RoadTrack};

fn manifest() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Whether any drawn segment of `marks` passes through the inside of `r`
/// (shrunk by half a pixel): each segment sampled every 0.5 px.
fn crossed(r: &Rect, marks: &Marks) -> bool {
    let inner = r.inflate(-0.5);
    let inside =
        |p: (f64, f64)| p.0 > inner.x0 && p.0 < inner.x1 && p.1 > inner.y0 && p.1 < inner.y1;
    marks.series.iter().any(|s| {
        s.windows(2).any(|w| {
            let (a, b) = (w[0], w[1]);
            let n = ((b.0 - a.0).hypot(b.1 - a.1) * 2.0).ceil().max(1.0) as usize;
            (0..=n).any(|k| {
                let t = k as f64 / n as f64;
                inside((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)))
            })
        }) || (s.len() == 1 && inside(s[0]))
    }) || marks.bars.iter().any(|b| b.overlaps(&inner))
}

fn one(chart: &LineChart) -> ChartLayout {
    Figure::Chart(chart.clone()).layouts().unwrap().remove(0)
}

#[test]
fn the_psd_legend_and_class_names_lie_clear_of_the_lines() {
    // A random walk (seeded LCG steps of +-1 mm every 0.05 m over 1 km):
    // a displacement PSD falling as n^-2, like the ISO 8608 class lines,
    // which cross the whole chart.
    let mut state: u64 = 12345;
    let mut z = 0.0;
    let elevation: Vec<f64> = (0..20_000)
        .map(|_| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            z += if state >> 63 == 1 { 1e-3 } else { -1e-3 };
            z
        })
        .collect();
    let track = RoadTrack::new("front", 0.0, 0.05, elevation).unwrap();
    let chart = psd_chart(&track);
    let layout = one(&chart);
    let legend = layout.legend.expect("a legend");
    assert!(
        !crossed(&legend, &layout.marks),
        "legend over a line: {legend:?}"
    );
    // Inside the plot (the corner under class A's line), not beside it.
    assert!(!layout.legend_outside);
    // One legend entry for the eight class lines, each named on the chart.
    let labelled = chart.series.iter().filter(|s| !s.label.is_empty()).count();
    assert_eq!(labelled, 3);
    assert_eq!(chart.notes.len(), 8);
    for n in &layout.marks.notes {
        assert!(!n.overlaps(&legend), "a class name under the legend");
    }
}

#[test]
fn linkage_names_sit_beside_the_members_and_the_legend_clear_of_them() {
    use ridesim::report::kinematics::linkage_figure;
    let d = load_design(manifest().join("scenarios/designs/paper-original.toml")).unwrap();
    let linkage = Linkage::new(&d).unwrap();
    let poses: Vec<(String, _)> = [
        ("design", 0.0),
        ("bump +30 mm", 30.0),
        ("rebound -30 mm", -30.0),
    ]
    .iter()
    .map(|(l, s)| {
        (
            l.to_string(),
            linkage.pose(&linkage.solve(*s, 0.0).unwrap()),
        )
    })
    .collect();
    let fig = Figure::Panels(linkage_figure(
        &d.name,
        linkage.hardpoints(),
        d.wheel.loaded_radius_mm,
        &poses,
    ));
    let layouts = fig.layouts().unwrap();
    assert_eq!(layouts.len(), 2, "front and side view");
    for (l, chart) in layouts.iter().zip(fig.charts()) {
        assert_eq!(l.marks.notes.len(), chart.notes.len());
        for (n, note) in l.marks.notes.iter().zip(&chart.notes) {
            assert!(
                !crossed(n, &l.marks),
                "{}: '{}' over a member",
                chart.title,
                note.text
            );
        }
        let legend = l.legend.unwrap();
        assert!(!crossed(&legend, &l.marks), "{}", chart.title);
        // The same mm per pixel on both axes, wherever the legend went: the
        // wheel's outline (its 73 points in the view's axes) spans as many
        // pixels across as up in the side view (a circle, not an ellipse).
        if chart.title.ends_with("side view") {
            let wheel = &l.marks.series[5];
            let (x0, x1, y0, y1) = wheel
                .iter()
                .fold((f64::MAX, f64::MIN, f64::MAX, f64::MIN), |a, p| {
                    (a.0.min(p.0), a.1.max(p.0), a.2.min(p.1), a.3.max(p.1))
                });
            assert!(
                ((x1 - x0) - (y1 - y0)).abs() <= 3.0,
                "{} x {} px",
                x1 - x0,
                y1 - y0
            );
        }
    }
}

#[test]
fn kinematic_curves_of_four_designs_keep_the_legend_off_the_data() {
    // The page's charts: four designs' camber, toe and caster over bump
    // (two pairs on top of each other, as the GA designs nearly are).
    let sweep = |name: &str| {
        let d = load_design(manifest().join("scenarios/designs").join(name)).unwrap();
        Linkage::new(&d)
            .unwrap()
            .bump_sweep(&SweepRange::paper_bump())
            .unwrap()
    };
    let (a, b) = (sweep("paper-original.toml"), sweep("paper-optimized.toml"));
    for (what, f) in [
        (
            "camber",
            (|p: &BumpPoint| p.camber_deg) as fn(&BumpPoint) -> f64,
        ),
        ("toe", |p| p.toe_deg),
        ("caster", |p| p.caster_deg),
    ] {
        let mut chart = LineChart::new(format!("{what} against travel"), "travel (mm)", what);
        for (i, (name, s, dy)) in [
            ("paper-original", &a, 0.0),
            ("paper-optimized", &b, 0.0),
            ("copy", &a, 0.0),
            ("copy-2", &b, 0.0),
        ]
        .iter()
        .enumerate()
        {
            let pts = s.points.iter().map(|p| (p.travel_mm, f(p) + dy)).collect();
            chart.series.push(Series::new(*name, pts).color(i));
        }
        let svg = Figure::Panels(Panels {
            charts: vec![chart.clone()],
            columns: 1,
            size_px: (900, 460),
        });
        let l = &svg.layouts().unwrap()[0];
        let legend = l.legend.unwrap();
        assert!(!crossed(&legend, &l.marks), "{what}: {legend:?}");
        // The copies lie on their originals: drawn dashed, and said so.
        assert_eq!(l.coincident, [(0, 2), (1, 3)], "{what}");
    }
}

#[test]
fn titles_are_at_least_as_large_as_the_labels_and_fit_their_panel() {
    // A body_accel.png panel (1000 x 400 px) and a coherence panel under
    // an FRF (1000 x 220 px) with the study's long titles: 18 px at the
    // least (an em of 14.5 px), never smaller than the tick labels, on at
    // most two lines that each fit the panel.
    let title = "paper-coil-nonlinear (front design paper-original): coherence of the front travel with q_f, 40 km/h";
    for (h, t) in [
        (
            400,
            "paper: CG body acceleration, 40 km/h, first 10 s of 120 s (ISO 8608 class C)",
        ),
        (220, title),
    ] {
        let chart = LineChart::new(t, "time (s)", "y (-)")
            .with_series(Series::new("s", vec![(0.0, 0.0), (1.0, 1.0)]));
        let fig = Figure::Panels(Panels {
            charts: vec![chart],
            columns: 1,
            size_px: (1000, h),
        });
        let l = &fig.layouts().unwrap()[0];
        assert!(l.title_size >= 18.0, "{h}: {}", l.title_size);
        assert!(
            l.title_size >= l.label_size,
            "{h}: {} < {}",
            l.title_size,
            l.label_size
        );
        assert!(l.title_lines.len() <= 2);
        for line in &l.title_lines {
            assert!(text_width_px(line, l.title_size) <= 1000.0 - 24.0, "{line}");
        }
        assert_eq!(l.title_lines.join(" "), t);
    }
}
