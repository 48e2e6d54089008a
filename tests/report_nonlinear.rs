//! The report of a nonlinear ride run (issue 9): summary.csv's alignment
//! and stop columns, frf.csv's alignment gains, alignment.png,
//! alignment_distribution.png and frf_alignment.png (as files and as chart
//! data), the printed tables, the static equilibrium text and the design
//! comparison of runs through the kinematics. Runs are 20 s (Welch
//! segments of 5 s) of scenarios/paper-coil-nonlinear.toml, in process.

mod common;

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use ridesim::config::scenario::{load_scenario, load_scenario_with, DesignOverrides};
use ridesim::kinematics::Axle;
use ridesim::progress::NoProgress;
use ridesim::report::chart::{Figure, LineChart, LineStyle};
use ridesim::report::output::find;
use ridesim::report::ride::alignment::{Angle, DISTRIBUTION_QUANTILES};
use ridesim::report::ride::tables::{ALIGNMENT_COLUMNS_FRONT, FRF_ALIGNMENT_COLUMNS, FRF_HEADER};
use ridesim::report::ride::text::{run_table, run_warning, static_equilibrium_text};
use ridesim::report::ride::{outputs, ScenarioOutcome};
use ridesim::report::run_scenario;
use ridesim::report::study::{
    design_comparison_figure, design_comparison_table, design_comparison_text, design_delta_table,
    write_design_comparison, DESIGN_COMPARISON_HEADER, NONLINEAR_COMPARISON_COLUMNS,
};
use ridesim::simulate::{DynamicsKind, RideSetup, SpeedResult};

/// Every column of a design-coupled half car's summary.csv before this
/// issue (scenarios/paper-coil.toml): a linear run must keep exactly these.
const LINEAR_COUPLED_HEADER: [&str; 23] = [
    "speed_kmh",
    "tau_s",
    "rms_body_accel_m_s2",
    "rms_pitch_accel_rad_s2",
    "rms_travel_front_m",
    "rms_travel_rear_m",
    "rms_tyre_load_over_static_front",
    "rms_tyre_load_over_static_rear",
    "wk_rms_body_accel_m_s2",
    "vdv_body_accel_m_s1_75",
    "comfort",
    "tyre_lift_off_fraction_front",
    "tyre_lift_off_fraction_rear",
    "crest_factor_body_accel",
    "mtvv_body_accel_m_s2",
    "iri_front_m_per_km",
    "iso8608_class_front",
    "front_design",
    "front_wheel_rate_n_per_m",
    "front_wheel_damping_n_s_per_m",
    "rear_design",
    "rear_wheel_rate_n_per_m",
    "rear_wheel_damping_n_s_per_m",
];

fn scenario(name: &str) -> PathBuf {
    common::project_dir().join("scenarios").join(name)
}

/// `setup` shortened to 20 s with Welch segments of 5 s (several
/// segments to average), so that a run takes well under 1 s.
fn shortened(mut setup: RideSetup) -> RideSetup {
    setup.duration_s = 20.0;
    setup.frf.segment_s = 5.0;
    setup.validate().unwrap();
    setup
}

fn nonlinear_setup() -> RideSetup {
    let s = shortened(load_scenario(&scenario("paper-coil-nonlinear.toml")).unwrap());
    assert_eq!(s.dynamics, DynamicsKind::Nonlinear);
    s
}

/// A CSV file as its header and rows of named fields.
fn read_csv(path: &Path) -> (Vec<String>, Vec<HashMap<String, String>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|rec| {
            header
                .iter()
                .cloned()
                .zip(rec.unwrap().iter().map(String::from))
                .collect()
        })
        .collect();
    (header, rows)
}

fn num(row: &HashMap<String, String>, col: &str) -> f64 {
    row[col]
        .parse()
        .unwrap_or_else(|_| panic!("{col}: {:?}", row[col]))
}

fn png_size(path: &Path) -> (u32, u32) {
    image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgb8()
        .dimensions()
}

fn labels(chart: &LineChart) -> Vec<&str> {
    chart.series.iter().map(|s| s.label.as_str()).collect()
}

fn run(setup: &RideSetup, dir: &Path) -> ScenarioOutcome {
    run_scenario(
        setup,
        dir,
        &NoProgress,
        &ridesim::io::Provenance::new("test", Vec::new(), Vec::new()),
    )
    .unwrap()
}

#[test]
fn nonlinear_run_writes_alignment_columns_and_charts() {
    let setup = nonlinear_setup();
    let tmp = common::temp_dir();
    let dir = tmp.path().join("run");
    let o = run(&setup, &dir);
    assert_eq!(o.speeds.len(), 2, "speeds 40 and 80 km/h");

    // summary.csv: a linear coupled run's 23 columns, unchanged and in
    // order, then the front corner's nine (the rear axle has no design).
    let (header, rows) = read_csv(&dir.join("summary.csv"));
    let mut expected: Vec<&str> = LINEAR_COUPLED_HEADER.to_vec();
    expected.extend([
        "rms_camber_change_front_deg",
        "rms_toe_change_front_deg",
        "max_abs_camber_change_front_deg",
        "max_abs_toe_change_front_deg",
        "bump_stop_contact_fraction_front",
        "rebound_stop_contact_fraction_front",
        "mean_travel_front_m",
        "mean_camber_change_front_deg",
        "mean_toe_change_front_deg",
    ]);
    assert_eq!(header, expected);
    assert_eq!(ALIGNMENT_COLUMNS_FRONT[..], expected[23..]);
    for (row, r) in rows.iter().zip(&o.speeds) {
        let c = r.corner(Axle::Front).expect("a coupled front corner");
        assert_eq!(num(row, "speed_kmh"), r.speed_kmh);
        // The CSV prints each value in its shortest round-trip form: the
        // parsed fields equal the result's numbers exactly.
        for (col, v) in [
            ("rms_camber_change_front_deg", c.rms_camber_change_deg),
            ("rms_toe_change_front_deg", c.rms_toe_change_deg),
            (
                "max_abs_camber_change_front_deg",
                c.max_abs_camber_change_deg,
            ),
            ("max_abs_toe_change_front_deg", c.max_abs_toe_change_deg),
            (
                "bump_stop_contact_fraction_front",
                c.bump_stop_contact_fraction,
            ),
            (
                "rebound_stop_contact_fraction_front",
                c.rebound_stop_contact_fraction,
            ),
            (
                "tyre_lift_off_fraction_front",
                r.tyre_lift_off_fraction_of(Axle::Front).unwrap(),
            ),
        ] {
            assert_eq!(num(row, col), v, "{col} at {} km/h", r.speed_kmh);
        }
        // A class C road moves the front corner: a real alignment change
        // (tenths of a degree rms over the full run, see the 120 s run)
        // that stays below its peak, and fractions within 0..1.
        assert!(c.rms_camber_change_deg > 0.01 && c.rms_toe_change_deg > 0.01);
        assert!(c.max_abs_toe_change_deg > c.rms_toe_change_deg);
        assert!((0.0..=1.0).contains(&c.bump_stop_contact_fraction));
    }

    // frf.csv: the six linear columns, then the four alignment gains,
    // each the FrfRow's; the analytic ones are the linearized gains
    // |d(angle)/ds| |H_travel| at the design position.
    for r in &o.speeds {
        let c = r.corner(Axle::Front).unwrap();
        let (header, rows) = read_csv(&dir.join(format!("{}kmh", r.speed_kmh)).join("frf.csv"));
        let mut expected: Vec<&str> = FRF_HEADER.to_vec();
        expected.extend(FRF_ALIGNMENT_COLUMNS);
        assert_eq!(header, expected);
        assert_eq!(
            FRF_ALIGNMENT_COLUMNS,
            [
                "toe_front_gain_deg_per_m",
                "toe_front_gain_analytic_deg_per_m",
                "camber_front_gain_deg_per_m",
                "camber_front_gain_analytic_deg_per_m"
            ]
        );
        assert_eq!(rows.len(), r.frf.len());
        for (row, f) in rows.iter().zip(&r.frf) {
            let a = f.alignment.unwrap();
            assert_eq!(num(row, "frequency_hz"), f.frequency_hz);
            assert_eq!(num(row, "toe_front_gain_deg_per_m"), a.toe_front_gain);
            assert_eq!(num(row, "camber_front_gain_deg_per_m"), a.camber_front_gain);
            let toe = num(row, "toe_front_gain_analytic_deg_per_m");
            let camber = num(row, "camber_front_gain_analytic_deg_per_m");
            assert_eq!(toe, a.toe_front_gain_analytic);
            assert_eq!(camber, a.camber_front_gain_analytic);
            // toe analytic = |dtoe/ds| (deg/m) x |travel / q_f| analytic (m/m).
            let travel = num(row, "travel_front_gain_analytic_m_per_m");
            let want = c.toe_slope_deg_per_m.abs() * travel;
            assert!(
                (toe - want).abs() <= 1e-12 * want.max(1e-300),
                "{toe} {want}"
            );
            let want = c.camber_slope_deg_per_m.abs() * travel;
            assert!((camber - want).abs() <= 1e-12 * want.max(1e-300));
        }
    }

    // The PNGs, decoded: alignment.png a cell of 1000 x 750 px per speed
    // (camber over toe), stacked: 1000 x 1500; the distributions two
    // panels side by side, 2000 x 700; frf_alignment.png as frf_travel.png:
    // 1000 x 770 per speed, 1000 x 1540 for the two stacked.
    assert_eq!(png_size(&dir.join("alignment.png")), (1000, 1500));
    assert_eq!(
        png_size(&dir.join("alignment_distribution.png")),
        (2000, 700)
    );
    assert_eq!(png_size(&dir.join("frf_alignment.png")), (1000, 1540));
    for v in ["40kmh", "80kmh"] {
        assert_eq!(
            png_size(&dir.join(v).join("frf_alignment.png")),
            (1000, 770)
        );
    }
    let files: Vec<String> = common::tree(&dir)
        .iter()
        .map(|p| p.display().to_string())
        .collect();
    assert_eq!(
        files,
        [
            "40kmh/body_accel.png",
            "40kmh/frf.csv",
            "40kmh/frf_alignment.png",
            "40kmh/frf_body_accel.png",
            "40kmh/frf_travel.png",
            "40kmh/time_history.csv",
            "80kmh/body_accel.png",
            "80kmh/frf.csv",
            "80kmh/frf_alignment.png",
            "80kmh/frf_body_accel.png",
            "80kmh/frf_travel.png",
            "80kmh/time_history.csv",
            "alignment.png",
            "alignment_distribution.png",
            "body_accel.png",
            "comfort.png",
            "frf_alignment.png",
            "frf_body_accel.png",
            "frf_travel.png",
            "provenance.toml",
            "summary.csv",
        ]
    );

    // The printed table: the corner block, one row per speed and axle
    // (the rear without a design shows "-" for its alignment).
    let text = run_table(&setup, &o);
    assert!(text.contains("corners through the kinematics"), "{text}");
    let c40 = o.speeds[0].corner(Axle::Front).unwrap();
    let front40 = text
        .lines()
        .find(|l| l.split_whitespace().take(2).eq(["40", "front"]))
        .expect("a 40 km/h front row");
    assert!(
        front40.contains(&format!("{:.3}", c40.rms_camber_change_deg))
            && front40.contains(&format!("{:.3}", c40.max_abs_toe_change_deg)),
        "{front40}"
    );
    let rear40 = text
        .lines()
        .find(|l| l.split_whitespace().take(2).eq(["40", "rear"]))
        .unwrap();
    // The rear's mean travel, camber (rms, max) and toe (rms, mean, max)
    // and stops: 8 dashes.
    assert_eq!(rear40.split_whitespace().filter(|f| *f == "-").count(), 8);
    assert!(
        front40.contains(&format!(
            "{:.2}",
            1e3 * ridesim::report::ride::measures::travel_mean(&o.speeds[0], Axle::Front).unwrap()
        )),
        "{front40}"
    );
}

#[test]
fn alignment_charts_carry_the_corners_with_units_and_ranges() {
    let setup = nonlinear_setup();
    let results: Vec<SpeedResult> = setup
        .speeds_kmh
        .iter()
        .map(|v| {
            ridesim::simulate::run_speed(
                &setup,
                *v,
                &mut ridesim::simulate::run::NoHistory,
                &NoProgress,
            )
            .unwrap()
        })
        .collect();
    let all: Vec<&SpeedResult> = results.iter().collect();
    let out = outputs(&setup, &all);

    // alignment.png: per speed camber over toe, each the corner's window
    // (the first 10 s at the 0.005 s history rate: 2001 points, 0..10 s).
    let Some(Figure::Stacked(s)) = find(&out, "alignment.png").and_then(|o| o.as_figure()) else {
        panic!("alignment.png is a stack")
    };
    assert_eq!((s.heights.clone(), s.columns), (vec![1, 1], 1));
    assert_eq!(s.charts.len(), 4, "2 speeds x (camber, toe)");
    for (k, chart) in s.charts.iter().enumerate() {
        let r = &results[k / 2];
        let c = r.corner(Axle::Front).unwrap();
        let (angle, window, rms) = if k % 2 == 0 {
            (
                Angle::Camber,
                &c.camber_change_window,
                c.rms_camber_change_deg,
            )
        } else {
            (Angle::Toe, &c.toe_change_window, c.rms_toe_change_deg)
        };
        assert_eq!(chart.x_label, "time (s)");
        assert_eq!(chart.y_label, format!("{} change (deg)", angle.name()));
        assert!(chart.title.contains(&format!("{} km/h", r.speed_kmh)));
        assert_eq!(chart.x_range, Some((0.0, 10.0)));
        assert_eq!(
            labels(chart),
            [format!("front, rms {rms:.3} deg about static over the run")]
        );
        assert_eq!(&chart.series[0].points, window);
        assert_eq!(window.len(), 2001);
        assert_eq!(window.last().unwrap().0, 10.0);
        // The y range holds every point (shared by the speeds' panels).
        let (lo, hi) = chart.y_range.unwrap();
        assert!(window.iter().all(|p| p.1 >= lo && p.1 <= hi));
    }

    // alignment_distribution.png: camber, toe; a density per speed over
    // the 0.1..99.9 % quantiles of both speeds (padded by 5 %).
    let Some(Figure::Panels(p)) =
        find(&out, "alignment_distribution.png").and_then(|o| o.as_figure())
    else {
        panic!("alignment_distribution.png is panels")
    };
    assert_eq!(p.charts.len(), 2);
    for (chart, angle) in p.charts.iter().zip([Angle::Camber, Angle::Toe]) {
        assert_eq!(
            chart.x_label,
            format!("{} change from the design position (deg)", angle.name())
        );
        assert_eq!(chart.y_label, "probability density (1/deg)");
        assert_eq!(labels(chart), ["40 km/h", "80 km/h"]);
        let (lo, hi) = chart.x_range.unwrap();
        for (s, r) in chart.series.iter().zip(&results) {
            let c = r.corner(Axle::Front).unwrap();
            let h = match angle {
                Angle::Camber => &c.camber_change_histogram,
                Angle::Toe => &c.toe_change_histogram,
            };
            assert!(h.quantile(DISTRIBUTION_QUANTILES.0) > lo);
            assert!(h.quantile(DISTRIBUTION_QUANTILES.1) < hi);
            // Density x bin width summed: the fraction of the samples in
            // the range, which holds at least 0.1..99.9 % of each speed's
            // (to the histogram's bin): between 0.997 and 1.
            let w = s.points[1].0 - s.points[0].0;
            let mass: f64 = s.points.iter().map(|p| p.1 * w).sum();
            assert!(mass > 0.997 && mass <= 1.0 + 1e-12, "{mass}");
            assert!(s.points.iter().all(|p| p.1 >= 0.0));
            // Over the histogram's whole range (the corner table's, which
            // the run never leaves: it stops with an error instead) every
            // sample is counted: the density integrates to 1 to round-off.
            assert_eq!((h.below, h.above), (0, 0));
            let bins = 500;
            let full = h.density(h.lo, h.hi, bins);
            let w = (h.hi - h.lo) / bins as f64;
            let mass: f64 = full.iter().map(|p| p.1 * w).sum();
            assert!((mass - 1.0).abs() < 1e-9, "{mass}");
        }
        let (y0, y1) = chart.y_range.unwrap();
        let top = chart
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.1))
            .fold(0.0, f64::max);
        assert!(y0 == 0.0 && y1 > top);
    }

    // frf_alignment.png: per speed the four gains (deg/m) over the front
    // travel's coherence, the FrfRows' values on log axes.
    let Some(Figure::Stacked(s)) = find(&out, "frf_alignment.png").and_then(|o| o.as_figure())
    else {
        panic!("frf_alignment.png is a stack")
    };
    assert_eq!(s.charts.len(), 4, "2 speeds x (FRF, coherence)");
    let frf = &s.charts[0];
    assert!(frf.log_x && frf.log_y);
    assert_eq!(frf.y_label, "gain |angle change / q_f| (deg/m)");
    assert_eq!(frf.x_label, "frequency (Hz)");
    assert_eq!(
        labels(frf),
        [
            "toe, Welch H1 estimate",
            "toe, analytic |dtoe/ds| |H_travel| (linearized)",
            "camber, Welch H1 estimate",
            "camber, analytic |dcamber/ds| |H_travel| (linearized)"
        ]
    );
    assert_eq!(frf.series[1].style, LineStyle::Dashed);
    // From the second Welch bin (2 / 5 s = 0.4 Hz) to 30 Hz.
    let rows: Vec<_> = results[0]
        .frf
        .iter()
        .filter(|f| f.frequency_hz >= 0.4 * 0.999)
        .collect();
    assert_eq!(frf.series[0].points.len(), rows.len());
    assert_eq!(frf.series[0].points[0].0, 0.4);
    for (p, f) in frf.series[2].points.iter().zip(&rows) {
        assert_eq!(*p, (f.frequency_hz, f.alignment.unwrap().camber_front_gain));
    }
    assert_eq!(frf.x_range, Some((0.1, 30.0)));
    let coherence = &s.charts[1];
    assert_eq!(coherence.y_range, Some((0.0, 1.05)));
    assert_eq!(coherence.y_label, "coherence (-)");
    // Both speeds' FRFs share one y range.
    assert_eq!(s.charts[0].y_range, s.charts[2].y_range);
}

#[test]
fn linear_run_keeps_its_summary_and_files() {
    let setup = shortened(load_scenario(&scenario("paper-coil.toml")).unwrap());
    assert_eq!(setup.dynamics, DynamicsKind::Linear);
    let tmp = common::temp_dir();
    let o = run(&setup, tmp.path());
    let (header, _) = read_csv(&tmp.path().join("summary.csv"));
    assert_eq!(header, LINEAR_COUPLED_HEADER);
    let (header, _) = read_csv(&tmp.path().join("40kmh/frf.csv"));
    assert_eq!(header, FRF_HEADER);
    assert!(o.speeds.iter().all(|r| r.corners.is_empty()));
    assert!(!common::tree(tmp.path())
        .iter()
        .any(|p| p.display().to_string().contains("alignment")));
    // No corner block, and no static equilibrium (a linear run).
    assert!(!run_table(&setup, &o).contains("corners through the kinematics"));
    assert_eq!(static_equilibrium_text(&setup), None);

    // The lift-off wording: a linear run's model does not hold there; a
    // nonlinear run simulates it and says so as information.
    let mut lifted = o.clone();
    lifted.speeds[1].tyre_lift_off_fraction = vec![6.8e-4, 0.0];
    let linear = run_warning(&setup, &lifted).unwrap();
    assert!(
        linear.contains("the linear model does not hold"),
        "{linear}"
    );
    let nl = nonlinear_setup();
    let info = run_warning(&nl, &lifted).unwrap();
    assert_eq!(
        info,
        "paper-coil-nonlinear: the front tyre left the road 0.068 % of the time at 80 km/h \
         (simulated: the tyre lifts off and lands again)"
    );
    lifted.speeds[1].tyre_lift_off_fraction = vec![0.0, 0.0];
    assert_eq!(run_warning(&nl, &lifted), None);
}

#[test]
fn static_equilibrium_text_gives_each_axle_travel_spring_force_and_tyre_load() {
    use ridesim::report::text::fixed;
    let setup = nonlinear_setup();
    let text = static_equilibrium_text(&setup).expect("a nonlinear run");
    let st = setup.nonlinear_model().unwrap().static_equilibrium();
    assert_eq!(st.len(), 2, "front and rear");
    // One line per axle, the model's numbers as printed: travel to
    // 0.001 mm, spring force to 0.1 N, tyre load to 0.01 N; the front's
    // spring is the coil-over's, the rear's (wheel rates given) the wheel
    // force.
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3, "{text}");
    assert_eq!(
        lines[0],
        "  static equilibrium (travel from the design position, + bump):"
    );
    for (line, (s, along)) in lines[1..]
        .iter()
        .zip(st.iter().zip(["along the coil-over", "wheel rate"]))
    {
        assert_eq!(
            *line,
            format!(
                "    {}: travel {} mm, spring force {} N ({along}), tyre load {} N",
                s.axle.name(),
                fixed(s.travel_mm, 3),
                fixed(s.spring_force_n, 1),
                fixed(s.tyre_load_n, 2)
            )
        );
    }
    // The rear's wheel force is its static sprung load W = m g a / (a + b)
    // = 480 x 9.8 x 1.2 / 2.5 = 2258 N (to g's digits), below the tyre's
    // load, which carries the unsprung 36 kg too.
    let w_rear = setup.static_sprung_loads_n()[1];
    assert_eq!(st[1].spring_force_n, w_rear);
    assert!((w_rear - 2258.0).abs() < 5.0, "{w_rear}");
    assert!(st[1].tyre_load_n > w_rear + 300.0, "{}", st[1].tyre_load_n);
}

#[test]
fn nonlinear_design_comparison_adds_alignment_columns_and_panels() {
    // Three designs of one scenario: the front corner of paper-original,
    // of paper-optimized, and paper-original with its bump stop met 5 mm
    // earlier (at a coil-over length of 340 mm instead of 335 mm).
    let tmp = common::temp_dir();
    let base = nonlinear_setup();
    let optimized = shortened(
        load_scenario_with(
            &scenario("paper-coil-nonlinear.toml"),
            &DesignOverrides {
                front: Some(scenario("designs/paper-optimized.toml")),
                rear: None,
            },
        )
        .unwrap(),
    );
    let text = std::fs::read_to_string(scenario("paper-coil-nonlinear.toml"))
        .unwrap()
        .replace(
            "\"designs/paper-original.toml\"",
            &format!("{:?}", scenario("designs/paper-original.toml")),
        )
        .replace("bump_stop_length_mm = 335.0", "bump_stop_length_mm = 340.0");
    let early_file = tmp.path().join("early-stop.toml");
    std::fs::write(&early_file, text).unwrap();
    let early = shortened(load_scenario(&early_file).unwrap());

    let a = run(&base, &tmp.path().join("a"));
    let b = run(&optimized, &tmp.path().join("b"));
    let c = run(&early, &tmp.path().join("c"));
    let runs = vec![
        ("paper-original".to_string(), &a),
        ("paper-optimized".to_string(), &b),
        ("early-stop".to_string(), &c),
    ];
    let dir = tmp.path().join("compare");
    let files = write_design_comparison(&dir, &runs).unwrap();
    assert_eq!(files.len(), 3);

    // compare.csv: the linear comparison's 7 columns, then the 9 of the
    // front corner, per design and speed (3 x 2 rows), the runs' values.
    let (header, rows) = read_csv(&dir.join("compare.csv"));
    let mut expected: Vec<&str> = DESIGN_COMPARISON_HEADER.to_vec();
    expected.extend([
        "rms_toe_change_front_deg",
        "max_abs_toe_change_front_deg",
        "rms_camber_change_front_deg",
        "max_abs_camber_change_front_deg",
        "bump_stop_contact_fraction_front",
        "tyre_lift_off_fraction_front",
        "mean_travel_front_m",
        "mean_toe_change_front_deg",
        "mean_camber_change_front_deg",
    ]);
    assert_eq!(header, expected);
    assert_eq!(NONLINEAR_COMPARISON_COLUMNS[..], expected[7..]);
    assert_eq!(rows.len(), 6);
    for (row, (label, r)) in rows.iter().zip(
        runs.iter()
            .flat_map(|(l, o)| o.speeds.iter().map(move |r| (l, r))),
    ) {
        let cf = r.corner(Axle::Front).unwrap();
        assert_eq!(&row["design"], label);
        assert_eq!(num(row, "rms_toe_change_front_deg"), cf.rms_toe_change_deg);
        assert_eq!(
            num(row, "max_abs_camber_change_front_deg"),
            cf.max_abs_camber_change_deg
        );
        assert_eq!(
            num(row, "bump_stop_contact_fraction_front"),
            cf.bump_stop_contact_fraction
        );
        assert_eq!(
            num(row, "tyre_lift_off_fraction_front"),
            r.tyre_lift_off_fraction_of(Axle::Front).unwrap()
        );
        assert_eq!(
            num(row, "mean_toe_change_front_deg"),
            cf.mean_toe_change_deg
        );
    }
    // A bump stop met 5 mm earlier is touched at least as often (more
    // travel in contact); the designs' toe differ (other kinematics).
    for (ra, rc) in a.speeds.iter().zip(&c.speeds) {
        let (fa, fc) = (
            ra.corner(Axle::Front).unwrap().bump_stop_contact_fraction,
            rc.corner(Axle::Front).unwrap().bump_stop_contact_fraction,
        );
        assert!(fc >= fa, "{fc} {fa}");
    }
    let t = design_comparison_table(&runs);
    assert_eq!(t.header, header);

    // compare_delta.csv: the reference at 0 % / 0, the others' changes.
    let d = design_delta_table(&runs);
    assert_eq!(
        d.header[7..],
        [
            "rms_toe_change_front_change_pct",
            "max_abs_toe_change_front_change_pct",
            "rms_camber_change_front_change_pct",
            "max_abs_camber_change_front_change_pct",
            "bump_stop_contact_fraction_front_difference",
            "tyre_lift_off_fraction_front_difference"
        ]
    );
    let toe =
        |o: &ScenarioOutcome, i: usize| o.speeds[i].corner(Axle::Front).unwrap().rms_toe_change_deg;
    let pct: f64 = d.rows[2][7].parse().unwrap();
    let want = (toe(&b, 0) - toe(&a, 0)) / toe(&a, 0) * 100.0;
    assert!((pct - want).abs() < 1e-9, "{pct} {want}");
    assert_eq!(d.rows[0][7], "0");
    assert_eq!(d.rows[0][11], "0");

    // compare.png: the three linear panels, then toe and camber change
    // and the stop contact / lift-off, two rows of three: 2400 x 1300 px
    // (three 800 px panels, wide enough for each legend's reference line).
    let fig = design_comparison_figure(&runs);
    assert_eq!(fig.charts.len(), 6);
    assert_eq!(fig.size_px, (2400, 1300));
    assert_eq!(png_size(&dir.join("compare.png")), (2400, 1300));
    assert!(fig.charts[3]
        .title
        .starts_with("front toe change: change from paper-original"));
    assert!(fig.charts[4]
        .title
        .starts_with("front camber change: change from paper-original"));
    // The toe panel: the reference's zero line and two designs' bars.
    assert_eq!(
        labels(&fig.charts[3])[1..],
        ["paper-optimized", "early-stop"]
    );
    let bars = &fig.charts[3].series[1];
    assert!((bars.points[0].1 - want).abs() < 1e-9);
    // The stop panel: per design its contact bar (labelled with the
    // design, in its colour) beside its lift-off bar (a light tint,
    // unlabelled), on a log axis so that 0.003 % shows beside 1.5 %: three
    // legend entries, not six.
    let stops = &fig.charts[5];
    assert_eq!(stops.y_label, "time (% of the run, log)");
    assert!(stops.log_y);
    assert_eq!(stops.series.len(), 6, "3 designs x (bump stop, lift-off)");
    assert_eq!(
        labels(stops),
        [
            "paper-original",
            "",
            "paper-optimized",
            "",
            "early-stop",
            ""
        ]
    );
    for (k, o) in [&a, &b, &c].iter().enumerate() {
        let (contact, lift) = (&stops.series[2 * k], &stops.series[2 * k + 1]);
        assert_eq!(
            (contact.style, lift.style),
            (LineStyle::Bars, LineStyle::Bars)
        );
        for ((p, q), r) in contact.points.iter().zip(&lift.points).zip(&o.speeds) {
            let f = r.corner(Axle::Front).unwrap();
            assert_eq!(*p, (r.speed_kmh, 100.0 * f.bump_stop_contact_fraction));
            assert_eq!(q.0, r.speed_kmh);
        }
    }
    // Whole decades from under the smallest positive value to a decade
    // above the largest.
    let (lo, hi) = stops.y_range.unwrap();
    let positive: Vec<f64> = stops
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .filter(|v| *v > 0.0)
        .collect();
    assert!(positive.iter().all(|v| *v >= lo && *v * 10.0 <= hi));
    assert!((lo.log10() - lo.log10().round()).abs() < 1e-9, "{lo}");

    // The printed comparison: its second block, a row per design and speed.
    let text = design_comparison_text(&runs);
    let block: Vec<&str> = text
        .lines()
        .skip_while(|l| !l.starts_with("front corner through the kinematics"))
        .collect();
    assert_eq!(block.len(), 1 + 2 + 6, "{text}");
    assert!(block[3].starts_with("paper-original"));
    assert!(
        block[3].contains(&format!("{:.3}", toe(&a, 0))),
        "{}",
        block[3]
    );
}

#[test]
fn the_rms_about_static_holds_the_mean_a_rebound_heavy_damper_jacks_in() {
    // paper-coil-nonlinear's front damper pulls 3 times harder in rebound
    // than in bump: averaged over the road's cycles the net damper force
    // pulls the body down, the corner sits in bump on average ("jacking
    // down"), and its travel rms about the static position holds that mean:
    // rms^2 = mean^2 + (rms about the mean)^2. The paper-coil [ride]
    // scenario's linear damper, run through the same kinematics, does not
    // jack: its mean travel is a sampling wobble, under a tenth of its rms.
    let setup = nonlinear_setup();
    let tmp = common::temp_dir();
    let o = run(&setup, &tmp.path().join("digressive"));
    let (header, rows) = read_csv(&tmp.path().join("digressive").join("summary.csv"));
    assert!(header.iter().any(|h| h == "mean_travel_front_m"));
    for (row, r) in rows.iter().zip(&o.speeds) {
        let mean = num(row, "mean_travel_front_m");
        let rms = num(row, "rms_travel_front_m");
        assert!(
            mean > 0.2 * rms && mean < rms,
            "{mean} of {rms} at {} km/h",
            r.speed_kmh
        );
        let c = r.corner(Axle::Front).unwrap();
        assert_eq!(num(row, "mean_toe_change_front_deg"), c.mean_toe_change_deg);
        assert!(c.mean_toe_change_deg.abs() < c.rms_toe_change_deg);
    }
    let mut linear = shortened(load_scenario(&scenario("paper-coil.toml")).unwrap());
    linear.dynamics = DynamicsKind::Nonlinear;
    linear.validate().unwrap();
    let o = run(&linear, &tmp.path().join("linear-damper"));
    for r in &o.speeds {
        let mean = ridesim::report::ride::measures::travel_mean(r, Axle::Front).unwrap();
        let rms = ridesim::report::ride::measures::travel_rms(r, Axle::Front).unwrap();
        assert!(
            mean.abs() < 0.1 * rms,
            "{mean} of {rms} at {} km/h",
            r.speed_kmh
        );
    }
}
