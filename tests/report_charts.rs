//! The charts every command draws, checked as data: their series (count,
//! labels, points against the numbers they came from), axis labels with
//! units, and ranges. One test per chart kind: line chart, multi-panel,
//! heat map, linkage view, comfort/speed report, FRF chart, time history,
//! convergence and Pareto front.

use std::path::{Path, PathBuf};

use ridesim::config::design::load_design;
use ridesim::config::scenario::parse_scenario;
use ridesim::kinematics::{Axle, Design, Linkage, Quantity, SweepRange};
use ridesim::optimize::config::StudyConfig;
use ridesim::optimize::sensitivity::{sensitivity, NEAR_ZERO};
use ridesim::optimize::settings::Method;
use ridesim::optimize::suspension::optimize_design;
use ridesim::progress::NoProgress;
use ridesim::report::chart::{Figure, LegendPosition, LineChart, LineStyle, Series};
use ridesim::report::output::find;
use ridesim::report::ride::charts::{
    coherence_chart, frf_cells, frf_chart, scenario_title, speed_report_charts, time_chart,
    time_charts, FrfKind,
};
use ridesim::report::ride::{FRF_HEIGHTS, MAX_ONE_COLUMN_SPEEDS};
use ridesim::simulate::run::NoHistory;
use ridesim::simulate::{run_speed, RideSetup, SpeedResult};
use ridesim::vehicle::Channel;

fn manifest() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn design(name: &str) -> Design {
    load_design(manifest().join("scenarios/designs").join(name)).unwrap()
}

fn labels(chart: &LineChart) -> Vec<&str> {
    chart.series.iter().map(|s| s.label.as_str()).collect()
}

/// The smallest and largest x and y of every point of `chart`.
fn extent(chart: &LineChart) -> (f64, f64, f64, f64) {
    chart.series.iter().flat_map(|s| s.points.iter()).fold(
        (f64::MAX, f64::MIN, f64::MAX, f64::MIN),
        |(a, b, c, d), (x, y)| (a.min(*x), b.max(*x), c.min(*y), d.max(*y)),
    )
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn bump_line_charts_carry_the_sweep_with_units_and_a_legend_clear_of_the_curves() {
    use ridesim::report::kinematics::bump_charts;
    let d = design("paper-original.toml");
    let bump = Linkage::new(&d)
        .unwrap()
        .bump_sweep(&SweepRange::paper_bump())
        .unwrap();
    let charts = bump_charts(&d.name, &bump);
    let names: Vec<&str> = charts.iter().map(|c| c.0).collect();
    assert_eq!(
        names,
        [
            "camber.png",
            "toe.png",
            "caster.png",
            "kpi.png",
            "roll_center.png",
            "half_track.png"
        ]
    );

    let camber = &charts[0].1;
    assert_eq!(camber.title, "paper-original: camber vs bump travel");
    assert_eq!(camber.x_label, "travel (mm, + bump)");
    assert_eq!(camber.y_label, "camber (deg, + top out)");
    assert_eq!(labels(camber), ["paper-original"]);
    let pts = &camber.series[0].points;
    assert_eq!(pts.len(), 61, "-30..30 mm in 1 mm steps");
    assert_eq!((pts[0].0, pts[60].0), (-30.0, 30.0));
    for (p, b) in pts.iter().zip(&bump.points) {
        assert_eq!(*p, (b.travel_mm, b.camber_deg));
    }
    // At the design position the camber is the design's (0: J is level with H).
    assert!(close(pts[30].1, 0.0, 1e-9), "{}", pts[30].1);
    // No fixed ranges: the axes fit the data. The legend's corner (40 % x
    // 25 % of the data's extent) holds no point of the curve.
    assert_eq!((camber.x_range, camber.y_range), (None, None));
    let (x0, x1, y0, y1) = extent(camber);
    let in_corner = |(x, y): (f64, f64)| {
        let (fx, fy) = ((x - x0) / (x1 - x0), (y - y0) / (y1 - y0));
        match camber.legend {
            LegendPosition::UpperLeft => fx < 0.4 && fy > 0.75,
            LegendPosition::UpperRight => fx > 0.6 && fy > 0.75,
            LegendPosition::LowerLeft => fx < 0.4 && fy < 0.25,
            LegendPosition::LowerRight => fx > 0.6 && fy < 0.25,
        }
    };
    assert!(!pts.iter().any(|p| in_corner(*p)), "{:?}", camber.legend);

    // Roll-centre height to body = to ground + travel (docs/CONVENTIONS.md).
    let rc = &charts[4].1;
    assert_eq!(labels(rc), ["to ground", "to body"]);
    assert_eq!(rc.y_label, "roll-centre height (mm)");
    assert_eq!(rc.series[1].style, LineStyle::Dashed);
    for (g, b) in rc.series[0].points.iter().zip(&rc.series[1].points) {
        assert_eq!(g.0, b.0);
        assert!(close(b.1, g.1 + g.0, 1e-9), "{g:?} {b:?}");
    }
}

#[test]
fn comparison_overlays_each_design_and_names_shared_names_by_file() {
    use ridesim::report::kinematics::{compare_labels, comparison_outputs, Compared};
    let (a, b) = (
        design("paper-original.toml"),
        design("paper-optimized.toml"),
    );
    let range = SweepRange::paper_bump();
    let sweep = |d: &Design| Linkage::new(d).unwrap().bump_sweep(&range).unwrap();
    let (sa, sb) = (sweep(&a), sweep(&b));
    let designs = [
        Compared {
            name: &a.name,
            origin: "a.toml",
            bump: &sa,
            summary: None,
        },
        Compared {
            name: &b.name,
            origin: "b.toml",
            bump: &sb,
            summary: None,
        },
    ];
    let out = comparison_outputs(&designs);
    let names: Vec<String> = out.iter().map(|o| o.name.display().to_string()).collect();
    assert_eq!(names, ["compare.csv", "camber.png", "toe.png"]);

    let toe = find(&out, "toe.png").unwrap().as_figure().unwrap().charts()[0].clone();
    assert_eq!(toe.title, "toe vs bump travel (cf. paper Fig. 9)");
    assert_eq!(toe.y_label, "toe (deg, + toe-in)");
    assert_eq!(labels(&toe), ["paper-original", "paper-optimized"]);
    assert_eq!(toe.series[0].style, LineStyle::Solid);
    assert_eq!(toe.series[1].style, LineStyle::Dashed);
    assert_eq!(toe.series[1].points, sb.curve(Quantity::Toe));

    // compare.csv: one row per design and quantity it reports (a double
    // wishbone's 14, no strut quantities); `range` is max - min.
    let csv = find(&out, "compare.csv").unwrap().as_table().unwrap();
    assert_eq!(csv.rows.len(), 2 * 14);
    assert_eq!(sa.quantities().len(), 14);
    let row = csv
        .rows
        .iter()
        .find(|r| r[0] == "paper-optimized" && r[1] == "toe_deg")
        .unwrap();
    let num = |i: usize| row[i].parse::<f64>().unwrap();
    assert!(close(num(5), num(4) - num(3), 1e-12));
    let toe_b: Vec<f64> = sb.curve(Quantity::Toe).iter().map(|p| p.1).collect();
    assert_eq!(num(4), toe_b.iter().cloned().fold(f64::MIN, f64::max));

    // Two designs of one name are told apart by their origin.
    let same = [
        Compared {
            name: "x",
            origin: "one.toml",
            bump: &sa,
            summary: None,
        },
        Compared {
            name: "x",
            origin: "two.toml",
            bump: &sb,
            summary: None,
        },
    ];
    assert_eq!(compare_labels(&same), ["x (one.toml)", "x (two.toml)"]);
}

#[test]
fn steer_panels_show_both_wheels_side_by_side() {
    use ridesim::report::kinematics::{steer_figure, STEER_FIGURE_PX};
    let d = design("paper-original.toml");
    let steer = Linkage::new(&d)
        .unwrap()
        .steer_sweep(&SweepRange::default_steer())
        .unwrap();
    let fig = steer_figure(&d.name, &steer);
    assert_eq!((fig.columns, fig.size_px), (2, STEER_FIGURE_PX));
    assert_eq!(fig.charts.len(), 2);
    let (toe, camber) = (&fig.charts[0], &fig.charts[1]);
    assert_eq!(toe.x_label, "rack travel (mm, + toward +y)");
    assert_eq!(toe.y_label, "toe (deg, + toe-in)");
    assert_eq!(camber.y_label, "camber (deg, + top out)");
    assert_eq!(labels(toe), ["right", "left"]);
    let (right, left) = (&toe.series[0].points, &toe.series[1].points);
    assert_eq!(right.len(), 25, "-30..30 mm in 2.5 mm steps");
    for (r, p) in right.iter().zip(&steer.points) {
        assert_eq!(*r, (p.rack_mm, p.toe_right_deg));
    }
    // The left corner mirrors the right one and the rack moves both inner
    // tie-rod points by the same +y: left at +d is right at -d.
    for (l, r) in left.iter().zip(right.iter().rev()) {
        assert_eq!(l.0, -r.0);
        assert!(close(l.1, r.1, 1e-9), "{l:?} {r:?}");
    }
}

#[test]
fn linkage_views_draw_each_pose_at_equal_scale() {
    use ridesim::report::kinematics::{linkage_figure, LINKAGE_PANEL_PX};
    let d = design("paper-original.toml");
    let linkage = Linkage::new(&d).unwrap();
    let poses = [
        ("design".to_string(), linkage.pose(&linkage.design_state())),
        (
            "full bump (30 mm)".to_string(),
            linkage.pose(&linkage.solve(30.0, 0.0).unwrap()),
        ),
    ];
    let fig = linkage_figure(
        &d.name,
        linkage.hardpoints(),
        d.wheel.loaded_radius_mm,
        &poses,
    );
    assert_eq!(fig.size_px, (2 * LINKAGE_PANEL_PX.0, LINKAGE_PANEL_PX.1));
    let (front, side) = (&fig.charts[0], &fig.charts[1]);
    assert_eq!(front.title, "paper-original: front view");
    assert_eq!(
        (front.x_label.as_str(), front.y_label.as_str()),
        ("y (mm, outboard)", "z (mm, up)")
    );
    assert_eq!(side.x_label, "x (mm, rearward)");
    // Per pose: two arms, upright, tie rod, spin axis, wheel, spring, and
    // the contact point; the pose's label on its first series only; then
    // the ground line.
    assert_eq!(front.series.len(), 2 * 8 + 1);
    let named: Vec<&str> = labels(front)
        .into_iter()
        .filter(|l| !l.is_empty())
        .collect();
    assert_eq!(named, ["design", "full bump (30 mm)"]);
    let markers: Vec<&Series> = front
        .series
        .iter()
        .filter(|s| s.style == LineStyle::Markers)
        .collect();
    assert_eq!(markers.len(), 2);
    for (m, (_, pose)) in markers.iter().zip(&poses) {
        let k = pose.contact_point;
        assert_eq!(m.points, [(k.y, k.z)]);
    }
    // Bump travel is the contact point's rise: 30 mm.
    assert!(close(
        markers[1].points[0].1 - markers[0].points[0].1,
        30.0,
        1e-6
    ));
    // The second pose is dashed, in its own colour.
    assert!(front.series[8..16]
        .iter()
        .all(|s| s.color == Some(1) && s.style != LineStyle::Solid));
    // The ground: a grey line through the design's contact point, across
    // the view; the members named on the design pose (the spindle, a stub
    // inside the wheel, is not).
    let k = poses[0].1.contact_point;
    for view in [front, side] {
        let ground = view.series.last().unwrap();
        let xr = view.x_range.unwrap();
        assert_eq!(ground.points, [(xr.0, k.z), (xr.1, k.z)]);
        assert_eq!(ground.color, Some(7));
        let notes: Vec<&str> = view.notes.iter().map(|n| n.text.as_str()).collect();
        assert_eq!(
            notes,
            [
                "lower arm",
                "upper arm",
                "upright",
                "tie rod",
                "wheel",
                "spring",
                "ground (design ride height)"
            ]
        );
    }
    // The tie rod's name sits at its middle (front view: y, z).
    use ridesim::kinematics::Hardpoint;
    let design = &poses[0].1;
    let mid = (design[Hardpoint::TieRodInner] + design[Hardpoint::TieRodOuter]) / 2.0;
    let tie = &front.notes[3];
    assert!(close(tie.x, mid.y, 1e-9) && close(tie.y, mid.z, 1e-9));
    // Equal scale: the ranges have the plot area's aspect ratio (the panel
    // less 110 px each way) and hold every point.
    for view in [front, side] {
        assert!(view.equal_aspect);
        let (xr, yr) = (view.x_range.unwrap(), view.y_range.unwrap());
        let ratio = (LINKAGE_PANEL_PX.0 as f64 - 110.0) / (LINKAGE_PANEL_PX.1 as f64 - 110.0);
        assert!(close((xr.1 - xr.0) / (yr.1 - yr.0), ratio, 1e-9));
        let mut drawing = view.clone();
        drawing.series.pop(); // the ground spans the view
        let (x0, x1, y0, y1) = extent(&drawing);
        assert!(xr.0 < x0 && x1 < xr.1 && yr.0 < y0 && y1 < yr.1);
    }
}

#[test]
fn linkage_poses_are_captioned_by_the_sign_of_their_travel() {
    use ridesim::report::kinematics::{pose_label, pose_travels};
    // CONVENTIONS: + travel is bump (the wheel up towards the body).
    assert_eq!(pose_label(30.0), "bump +30 mm");
    assert_eq!(pose_label(-30.0), "rebound -30 mm");
    assert_eq!(pose_label(0.0), "design (0 mm)");
    assert_eq!(
        pose_travels(&SweepRange::paper_bump().values()),
        [30.0, -30.0]
    );
    // A sweep wholly in bump has no rebound pose (it was captioned
    // "full rebound (10 mm)" for its +10 mm end).
    assert_eq!(pose_travels(&[10.0, 30.0, 50.0]), [50.0]);
    assert_eq!(pose_travels(&[-50.0, -10.0]), [-10.0, -50.0][1..]);
    assert!(pose_travels(&[0.0]).is_empty());
}

#[test]
fn sensitivity_heat_maps_hold_the_table() {
    use ridesim::report::sensitivity::{derivative_heatmap, effect_heatmap, outputs};
    let d = design("paper-original.toml");
    let c = StudyConfig::paper();
    let t = sensitivity(
        &d,
        &c.variables,
        &c.sensitivity_responses,
        &c.bump,
        c.sensitivity_step_mm,
        &NoProgress,
    )
    .unwrap();
    let effect = effect_heatmap(&d.name, &t);
    assert_eq!(effect.row_labels, t.variables);
    assert_eq!(effect.row_labels.len(), 10);
    // The static responses no variable moves (zero by construction) are
    // left out of the maps; sensitivity.csv keeps every response.
    let shown = ridesim::report::sensitivity::shown_responses(&t);
    let moved = t.zero_by_construction();
    assert_eq!(
        shown,
        (0..t.responses.len())
            .filter(|&j| !moved[j])
            .collect::<Vec<_>>()
    );
    assert!(
        shown.len() < t.responses.len(),
        "the paper's static responses are unmoved"
    );
    assert_eq!(effect.column_labels.len(), shown.len());
    for (col, r) in effect
        .column_labels
        .iter()
        .zip(shown.iter().map(|&j| &t.responses[j]))
    {
        assert_eq!(col.replacen('\n', " ", 1), r.label(), "two-line header");
    }
    assert_eq!(effect.value_label, "effect (%)");
    assert!(effect.title.contains(&format!("+-{} mm", t.step_mm)));
    // The effect of +1 mm in % of nominal is 100 x derivative / nominal,
    // and n/a where the nominal is about 0, as the note says.
    let mut undefined = Vec::new();
    for (i, row) in effect.values.iter().enumerate() {
        for (k, v) in row.iter().enumerate() {
            let j = shown[k];
            let nominal = t.nominal[j];
            match v {
                Some(v) => assert!(
                    close(
                        *v,
                        100.0 * t.derivative_per_mm[i][j] / nominal,
                        1e-9 * v.abs().max(1.0)
                    ),
                    "{} / {}",
                    t.variables[i],
                    t.responses[j].name()
                ),
                None => {
                    assert!(nominal.abs() < NEAR_ZERO);
                    undefined.push(t.responses[j].name());
                }
            }
        }
    }
    for name in &undefined {
        assert!(effect.note.contains(name.as_str()), "{}", effect.note);
    }
    if !undefined.is_empty() {
        assert!(!effect.note.is_empty());
    }

    let derivative = derivative_heatmap(&d.name, &t);
    assert_eq!(derivative.value_label, "deg/mm");
    assert_eq!(
        derivative.values[3][1],
        Some(t.derivative_per_mm[3][shown[1]])
    );

    let out = outputs(&d.name, &t);
    let csv = find(&out, "sensitivity.csv").unwrap().as_table().unwrap();
    assert_eq!(csv.rows.len(), 10 * t.responses.len());
    match find(&out, "sensitivity.png").unwrap().as_figure() {
        Some(Figure::HeatMap(h)) => assert_eq!(h.values, effect.values),
        other => panic!("{other:?}"),
    }
}

/// A short half-car run on class C at `speeds` (25 s, Welch segments of 10 s).
fn short_run(speeds: &str) -> (RideSetup, Vec<SpeedResult>) {
    let text = format!(
        "name = \"short\"\nmodel = \"half-car\"\nspeeds_kmh = {speeds}\nduration_s = 25.0\n\
         step_s = 0.001\noutput_step_s = 0.005\nseed = 1\n[vehicle]\nsprung_mass_kg = 480.0\n\
         cg_to_front_axle_m = 1.2\ncg_to_rear_axle_m = 1.3\nunsprung_mass_kg = 36.0\n\
         spring_rate_n_per_m = 16000.0\ndamping_n_s_per_m = 1400.0\ntyre_rate_n_per_m = 160000.0\n\
         [road]\nkind = \"iso8608\"\nclass = \"C\"\n[frf]\nsegment_s = 10.0\nmax_frequency_hz = 30.0\n"
    );
    let setup = parse_scenario(&text, Path::new("short.toml")).unwrap();
    let results = setup
        .speeds_kmh
        .iter()
        .map(|v| run_speed(&setup, *v, &mut NoHistory, &NoProgress).unwrap())
        .collect();
    (setup, results)
}

#[test]
fn ride_charts_show_each_speed_with_its_delay_gains_and_comfort_bands() {
    let (setup, results) = short_run("[40.0, 80.0]");
    let all: Vec<&SpeedResult> = results.iter().collect();

    // Time history (Figure 6): one panel per speed, the first 10 s,
    // labelled with tau = (a + b) / v and the run's rms (the summary's).
    let times = time_charts(&setup, &all);
    assert_eq!(times.len(), 2);
    let time = &times[0];
    assert_eq!(time.x_label, "time (s)");
    assert_eq!(time.y_label, "body acceleration (m/s²)");
    assert_eq!(time.x_range, Some((0.0, 10.0)));
    for (c, r) in times.iter().zip(&results) {
        let rms = r.output_rms_of(Channel::BodyAccel).unwrap();
        let tau = 2.5 / (r.speed_kmh / 3.6);
        assert_eq!(
            labels(c),
            [format!(
                "{} km/h (tau = {tau:.4} s), rms {rms:.3} m/s²",
                r.speed_kmh
            )]
        );
        assert_eq!(c.series[0].points, r.body_accel_window);
    }
    assert_eq!(
        labels(&times[0])[0].split(", rms").next(),
        Some("40 km/h (tau = 0.2250 s)")
    );
    let last_t = time.series[0].points.last().unwrap().0;
    assert!(last_t <= 10.0 && last_t > 9.9, "{last_t}");
    // One y range for every speed, symmetric about 0, holding both.
    let shared = times[0].y_range.unwrap();
    assert_eq!(times[1].y_range, Some(shared));
    assert_eq!(shared.0, -shared.1);
    for c in &times {
        let (_, _, lo, hi) = extent(c);
        assert!(shared.0 < lo && hi < shared.1, "{shared:?} vs {lo}..{hi}");
    }
    assert_eq!(time_chart(&setup, &results[0]).series, times[0].series);

    // FRF (Figures 7-8): log axes from the decade below the second Welch
    // bin (2 / 10 s = 0.2 Hz) to max_frequency_hz.
    let frf = frf_chart(&setup, &results[0], FrfKind::BodyAccel);
    assert!(frf.log_x && frf.log_y);
    assert_eq!(frf.x_label, "frequency (Hz)");
    assert_eq!(frf.y_label, "gain |z'' / q_f| (1/s²)");
    assert_eq!(frf.x_range, Some((0.1, 30.0)));
    // The estimate / analytic key is in the legend, not only the title.
    assert_eq!(labels(&frf), ["Welch H1 estimate", "analytic (with delay)"]);
    assert_eq!(frf.series[0].style, LineStyle::Solid);
    assert_eq!(frf.series[1].style, LineStyle::Dashed);
    let analytic = &frf.series[1].points;
    assert!(close(analytic[0].0, 0.2, 1e-9), "{:?}", analytic[0]);
    assert_eq!(analytic.last().unwrap().0, 30.0);
    // Well below the body mode (about 1 Hz) the body follows the road:
    // |z'' / q_f| is about (2 pi f)^2.
    let (f, g) = analytic[0];
    let w2 = (2.0 * std::f64::consts::PI * f).powi(2);
    assert!(close(g / w2, 1.0, 0.1), "{g} vs {w2}");
    let estimate: Vec<(f64, f64)> = results[0]
        .frf
        .iter()
        .filter(|r| r.frequency_hz >= 0.2 * 0.999)
        .map(|r| (r.frequency_hz, r.body_accel_gain))
        .collect();
    assert_eq!(frf.series[0].points, estimate);
    // Per speed its FRF over its coherence; the FRFs on one y range, so
    // the 40 km/h curve is not hidden under the 80 km/h one.
    let cells = frf_cells(&setup, &all, FrfKind::Travel);
    assert_eq!(cells.len(), 2 * FRF_HEIGHTS.len());
    assert_eq!(cells[0].y_label, "gain |travel / q_f| (m/m)");
    assert!(cells[0].title.contains("40 km/h") && cells[2].title.contains("80 km/h"));
    assert_eq!(cells[0].y_range, cells[2].y_range);
    for c in [&cells[0], &cells[2]] {
        let (lo, hi) = c.y_range.unwrap();
        let (_, _, dlo, dhi) = extent(c);
        assert!(lo < dlo && dhi < hi);
    }
    // Coherence: 0..1 on the FRF's frequency axis, from the FRF rows.
    let coh = &cells[1];
    assert_eq!(coh.y_label, "coherence (-)");
    assert!(coh.log_x && !coh.log_y);
    assert_eq!(coh.x_range, frf.x_range);
    let (c0, c1) = coh.y_range.unwrap();
    assert!(c0 == 0.0 && (1.0..1.1).contains(&c1));
    let travel_coherence: Vec<(f64, f64)> = results[0]
        .frf
        .iter()
        .filter(|r| r.frequency_hz >= 0.2 * 0.999)
        .map(|r| (r.frequency_hz, r.travel_front_coherence))
        .collect();
    assert_eq!(coh.series[0].points, travel_coherence);
    assert!(travel_coherence
        .iter()
        .all(|p| (0.0..=1.0 + 1e-9).contains(&p.1)));
    let body_coh = coherence_chart(&setup, &results[1], FrfKind::BodyAccel);
    assert_eq!(body_coh.series[0].points[0].1, results[1].frf[1].coherence);

    // The comfort report against speed: accelerations with the ISO 2631-1
    // bands up to the first above the data, travels in mm, tyre loads.
    let charts = speed_report_charts(&setup, &all);
    assert_eq!(charts.len(), 3);
    assert_eq!(scenario_title(&setup), "short", "no design coupled");
    let accel = &charts[0];
    assert_eq!(
        accel.title,
        "short: CG body acceleration (ISO 8608 class C)"
    );
    assert_eq!(accel.x_label, "speed (km/h)");
    assert_eq!(accel.y_label, "acceleration (m/s², rms)");
    let body: Vec<(f64, f64)> = results
        .iter()
        .map(|r| (r.speed_kmh, r.output_rms_of(Channel::BodyAccel).unwrap()))
        .collect();
    assert_eq!(accel.series[0].label, "rms");
    assert_eq!(accel.series[0].points, body);
    assert_eq!(accel.series[1].label, "ISO 2631-1 Wk-weighted rms");
    let top = accel.series[..2]
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .fold(0.0, f64::max);
    let bands: Vec<&Series> = accel.series[2..].iter().collect();
    assert!(bands[0]
        .label
        .starts_with("ISO 2631-1 comfort limits (0.315"));
    let limits: Vec<f64> = bands.iter().map(|s| s.points[0].1).collect();
    for s in &bands {
        assert_eq!(s.points.len(), 2);
        assert_eq!((s.points[0].0, s.points[1].0), (40.0, 80.0));
        assert_eq!(s.points[0].1, s.points[1].1, "horizontal");
    }
    let known = [0.315, 0.63, 1.0, 1.6, 2.5];
    assert_eq!(limits, known[..limits.len()]);
    let last = *limits.last().unwrap();
    assert!(last > top || limits.len() == known.len());
    assert!(limits.len() == 1 || limits[limits.len() - 2] <= top);
    assert_eq!(accel.y_range, Some((0.0, top.max(last) * 1.08)));

    let travel = &charts[1];
    assert_eq!(travel.y_label, "travel (mm rms)");
    assert_eq!(labels(travel), ["front", "rear"]);
    let rear_mm = results[1]
        .output_rms_of(Channel::Travel(Axle::Rear))
        .unwrap()
        * 1e3;
    assert_eq!(travel.series[1].points[1], (80.0, rear_mm));
    let travel_top = travel
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .fold(0.0, f64::max);
    assert_eq!(travel.y_range, Some((0.0, travel_top * 1.1)));
    let tyre = &charts[2];
    assert_eq!(tyre.y_label, "rms dynamic tyre load / static load (-)");
    assert_eq!(
        tyre.series[0].points[0],
        (40.0, results[0].tyre_load_ratio[0])
    );
}

#[test]
fn many_speeds_get_a_panel_each_on_one_y_range() {
    use ridesim::report::chart::Stacked;
    use ridesim::report::ride::outputs;
    let (setup, results) = short_run("[20.0, 40.0, 60.0, 80.0, 100.0]");
    let all: Vec<&SpeedResult> = results.iter().collect();
    assert!(all.len() > MAX_ONE_COLUMN_SPEEDS);
    let out = outputs(&setup, &all);
    let names: Vec<String> = out.iter().map(|o| o.name.display().to_string()).collect();
    assert_eq!(names.len(), 5 * 4 + 3 + 2);
    assert_eq!(
        names[..4],
        [
            "20kmh/frf.csv",
            "20kmh/body_accel.png",
            "20kmh/frf_body_accel.png",
            "20kmh/frf_travel.png"
        ]
    );
    assert_eq!(names[names.len() - 2..], ["comfort.png", "summary.csv"]);
    let stacked = |name: &str| -> Stacked {
        match find(&out, name).unwrap().as_figure() {
            Some(Figure::Stacked(s)) => s.clone(),
            _ => panic!("{name}: stacked panels expected"),
        }
    };
    // Five speeds: past four, the FRFs are overlaid (a 3 x 2 grid of
    // cells was 3000 x 1540 px, and 20 speeds 3000 x 5390): one chart
    // with a line per speed over one chart of the coherences.
    let p = stacked("frf_body_accel.png");
    assert_eq!(p.charts.len(), 2);
    assert_eq!(p.heights, [5, 2]);
    assert_eq!(p.columns, 1);
    let (gains, coherences) = (&p.charts[0], &p.charts[1]);
    assert_eq!(gains.series.len(), 5);
    assert_eq!(coherences.series.len(), 5);
    assert_eq!(coherences.y_label, "coherence (-)");
    // A line per speed, each the speed's own Welch estimate, in its own
    // colour along the ramp (as its coherence).
    let own = stacked("40kmh/frf_body_accel.png");
    assert_eq!((own.charts.len(), own.columns), (2, 1));
    assert_eq!(gains.series[1].points, own.charts[0].series[0].points);
    assert!(gains.series[1].label.starts_with("40 km/h"));
    let colours: Vec<_> = gains.series.iter().map(|s| s.rgb.unwrap()).collect();
    for k in 1..5 {
        assert_ne!(colours[k], colours[k - 1]);
        assert_eq!(coherences.series[k].rgb, Some(colours[k]));
    }
    // Each speed's own FRF figures share one y range.
    let shared = own.charts[0].y_range;
    let own80 = stacked("80kmh/frf_body_accel.png");
    assert_eq!(own80.charts[0].y_range, shared);
    // The overlay's legend (five speeds) lies clear of every line.
    let layout = &Figure::Stacked(p.clone()).layouts().unwrap()[0];
    let legend = layout.legend.unwrap();
    assert_eq!(layout.marks.hits(&legend), 0);
    // The time histories: one panel per speed on one range, each speed's
    // own body_accel.png on that range too.
    let time = stacked("body_accel.png");
    assert_eq!(time.charts.len(), 5);
    let t_range = time.charts[0].y_range;
    assert!(time.charts.iter().all(|c| c.y_range == t_range));
    let Some(Figure::Chart(t40)) = find(&out, "40kmh/body_accel.png").unwrap().as_figure() else {
        panic!("one chart expected");
    };
    assert_eq!(t40.y_range, t_range);
    let summary = find(&out, "summary.csv").unwrap().as_table().unwrap();
    assert_eq!(summary.rows.len(), 5);
    assert_eq!(
        summary.column("tau_s").unwrap()[0].parse::<f64>().unwrap(),
        2.5 / (20.0 / 3.6)
    );
}

#[test]
fn convergence_and_pareto_charts_show_the_run() {
    use ridesim::report::kinematics::Compared;
    use ridesim::report::optimize::{
        convergence_chart, listed_files, outputs, pareto_chart, summary, OptimizeReport,
        ShownDesign,
    };
    let d = design("paper-original.toml");
    let mut c = StudyConfig::paper();
    c.settings.method = Method::Nsga2;
    c.settings.population = 16;
    c.settings.generations = 4;
    let o = optimize_design(&d, &c, &NoProgress).unwrap();

    let conv = convergence_chart(Method::Nsga2, &o.run);
    assert!(conv.title.starts_with("NSGA-II convergence"));
    assert_eq!(
        (conv.x_label.as_str(), conv.y_label.as_str()),
        ("generation (-)", "objective (-)")
    );
    assert_eq!(
        labels(&conv),
        ["best so far", "generation best", "generation mean"]
    );
    let best_so_far = &conv.series[0].points;
    assert_eq!(best_so_far.len(), o.run.history.len());
    for (p, h) in best_so_far.iter().zip(&o.run.history) {
        assert_eq!(*p, (h.generation as f64, h.best_so_far.unwrap()));
    }
    assert!(
        best_so_far.windows(2).all(|w| w[1].1 <= w[0].1),
        "best so far never worsens"
    );
    // Each generation's best is no better than the best so far.
    for (b, s) in conv.series[1].points.iter().zip(best_so_far) {
        assert!(b.1 >= s.1 - 1e-12);
    }

    let sweep = |d: &Design| {
        Linkage::new(d)
            .unwrap()
            .bump_sweep(&SweepRange::paper_bump())
            .unwrap()
    };
    let front: Vec<_> = o
        .run
        .front
        .iter()
        .map(|m| sweep(&o.problem.design_at(&m.x)))
        .collect();
    let shown = [
        ShownDesign {
            label: "original".into(),
            sweep: sweep(&d),
        },
        ShownDesign {
            label: "optimized".into(),
            sweep: sweep(&o.design),
        },
    ];
    let chart = pareto_chart(&front, &shown);
    assert_eq!(chart.x_label, "camber range (deg)");
    assert_eq!(chart.y_label, "toe range (deg)");
    assert_eq!(
        labels(&chart),
        ["Pareto front (pareto.csv)", "original", "optimized"]
    );
    let pts = &chart.series[0].points;
    assert_eq!(pts.len(), front.len());
    // No member of the front is beaten on both ranges by another.
    for a in pts {
        assert!(
            !pts.iter().any(|b| b.0 < a.0 && b.1 < a.1),
            "{a:?} dominated"
        );
    }
    // The original's marker: camber range 0.9066, toe range 1.2028 deg
    // over -30..30 mm (x is camber, y is toe).
    let original = chart.series[1].points[0];
    assert!(
        close(original.0, 0.9066, 1e-3) && close(original.1, 1.2028, 1e-3),
        "{original:?}"
    );
    assert_eq!(chart.series[1].style, LineStyle::Markers);
    assert_eq!(
        chart.series[2].color,
        Some(3),
        "the optimized design in red"
    );
    // Both axes from 0, 8 % above the largest value.
    let (_, x1, _, y1) = extent(&chart);
    assert_eq!(chart.x_range, Some((0.0, x1 * 1.08)));
    assert_eq!(chart.y_range, Some((0.0, y1 * 1.08)));

    // The files, in writing order; the printed list leaves out compare/'s plots.
    let compared = [Compared {
        name: &d.name,
        origin: "original.toml",
        bump: &shown[0].sweep,
        summary: None,
    }];
    let report = OptimizeReport {
        config: &c,
        optimized: &o,
        original_name: &d.name,
        shown: &shown,
        compared: &compared,
        front_sweeps: &front,
        optimized_toml: "name = \"x\"\n".into(),
        elapsed_s: 0.5,
    };
    let out = outputs(&report);
    let names: Vec<String> = out.iter().map(|o| o.name.display().to_string()).collect();
    assert_eq!(
        names,
        [
            "optimized.toml",
            "convergence.csv",
            "convergence.png",
            "archive.csv",
            "compare.png",
            "compare/compare.csv",
            "compare/camber.png",
            "compare/toe.png",
            "pareto.csv",
            "pareto.png"
        ]
    );
    let listed = listed_files(Method::Nsga2);
    assert!(listed.iter().all(|f| out.iter().any(|o| &o.name == f)));
    let pareto = find(&out, "pareto.csv").unwrap().as_table().unwrap();
    assert_eq!(pareto.rows.len(), o.run.front.len());
    assert_eq!(pareto.header.last().unwrap(), "objective");
    let (text, summary_objective) = summary(&report);
    assert!(text.starts_with("NSGA-II on `paper-original`: seed "));
    assert!(text.contains(&format!(
        "summary objective (weighted mean): {summary_objective:.4}"
    )));
}

#[test]
fn ride_titles_name_the_coupled_design() {
    // paper-coil couples the front axle to a design: every ride chart says
    // which (the study runs it once per design).
    let path = manifest().join("scenarios/paper-coil.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let coil = parse_scenario(&text, &path).unwrap();
    let name = &coil.front_design.as_ref().unwrap().design_name;
    let expected = format!("paper-coil (front design {name})");
    assert_eq!(scenario_title(&coil), expected);
    let (_, results) = short_run("[40.0, 80.0]");
    let all: Vec<&SpeedResult> = results.iter().collect();
    let mut titles: Vec<String> = speed_report_charts(&coil, &all)
        .into_iter()
        .map(|c| c.title)
        .collect();
    titles.extend(time_charts(&coil, &all).into_iter().map(|c| c.title));
    for kind in [FrfKind::BodyAccel, FrfKind::Travel] {
        titles.extend(frf_cells(&coil, &all, kind).into_iter().map(|c| c.title));
    }
    assert_eq!(titles.len(), 3 + 2 + 2 * 4);
    for t in &titles {
        assert!(t.starts_with(&expected), "{t}");
    }
}

#[test]
fn design_comparison_shows_changes_from_the_reference() {
    use ridesim::report::ride::ScenarioOutcome;
    use ridesim::report::study::{design_comparison_figure, design_delta_table};
    let (_, results) = short_run("[40.0, 80.0]");
    // The second design: the same run with every measure 10 % higher, the
    // third 5 % lower; the changes must read +10 % and -5 %.
    let scaled = |k: f64| -> Vec<SpeedResult> {
        results
            .iter()
            .map(|r| {
                let mut r = r.clone();
                r.wk_rms_m_s2 = r.wk_rms_m_s2.map(|v| v * k);
                r.tyre_load_ratio.iter_mut().for_each(|v| *v *= k);
                r.output_rms.iter_mut().for_each(|v| *v *= k);
                r
            })
            .collect()
    };
    let outcome = |speeds: Vec<SpeedResult>| ScenarioOutcome {
        out_dir: PathBuf::new(),
        speeds,
        files: Vec::new(),
    };
    let (a, b, c) = (
        outcome(results.clone()),
        outcome(scaled(1.1)),
        outcome(scaled(0.95)),
    );
    let runs = vec![
        ("ref".to_string(), &a),
        ("up".to_string(), &b),
        ("down".to_string(), &c),
    ];
    let t = design_delta_table(&runs);
    assert_eq!(
        t.header,
        [
            "design",
            "reference_design",
            "speed_kmh",
            "rms_body_accel_change_pct",
            "wk_rms_body_accel_change_pct",
            "rms_travel_front_change_pct",
            "rms_tyre_load_over_static_front_change_pct"
        ]
    );
    assert_eq!(t.rows.len(), 3 * 2);
    for (row, pct) in t.rows.iter().zip([0.0, 0.0, 10.0, 10.0, -5.0, -5.0]) {
        assert_eq!(row[1], "ref");
        for v in &row[3..] {
            let v: f64 = v.parse().unwrap();
            assert!(close(v, pct, 1e-9), "{row:?}");
        }
    }
    let fig = design_comparison_figure(&runs);
    assert_eq!(fig.charts.len(), 3);
    let wk = &fig.charts[0];
    assert_eq!(wk.y_label, "change from the reference (%)");
    assert!(wk.title.ends_with("change from ref"), "{}", wk.title);
    assert_eq!(wk.x_ticks, Some(vec![40.0, 80.0]));
    // The reference: its zero line, its absolute values in the legend.
    let reference = &wk.series[0];
    assert!(reference.points.iter().all(|p| p.1 == 0.0));
    let v40 = results[0].wk_rms_m_s2.unwrap();
    assert!(
        reference
            .label
            .starts_with(&format!("ref (reference, m/s²): {v40:.3} at 40 km/h, ")),
        "{}",
        reference.label
    );
    // The others as bars, in %.
    assert_eq!(labels(wk)[1..], ["up", "down"]);
    for (s, pct) in wk.series[1..].iter().zip([10.0, -5.0]) {
        assert_eq!(s.style, LineStyle::Bars);
        assert_eq!(s.points.len(), 2);
        assert!(s.points.iter().all(|p| close(p.1, pct, 1e-9)));
    }
    assert_eq!(wk.series[1].points[1].0, 80.0);
    let (lo, hi) = wk.y_range.unwrap();
    assert!(lo < -5.0 && hi > 10.0);
}
