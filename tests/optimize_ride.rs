//! `ridesim optimize` on ride objectives (issue 10): the shipped
//! scenarios/optimize-ride.toml end to end, its ride check against the
//! nonlinear time-domain runs, and broken `[ride]` tables failing clearly
//! before any evaluation, with nothing written.

mod common;

use common::{ridesim, temp_dir};

/// ride_check.csv as (header, rows).
fn csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let split = |l: &str| l.split(',').map(str::to_string).collect::<Vec<_>>();
    (split(lines.next().unwrap()), lines.map(split).collect())
}

/// The shipped ride optimization: the GA lowers both ride objectives
/// below the original's (normalized < 1), and ride_check.csv holds the
/// original and the optimized design at 40 and 80 km/h, each simulated
/// value (1200 s nonlinear runs through the design's tables) within 5 % of
/// its Gauss-Hermite prediction (the bound: the Gaussian travel of
/// the linear model against the driven one, plus the sampling error of an
/// rms over 1200 s, about 1.5 %). paper-original's predictions are
/// CHECK-VALUES' 0.1507 / 0.2108 deg toe and 0.1139 / 0.1597 deg camber.
#[test]
fn shipped_ride_optimization_checks_its_prediction_against_nonlinear_runs() {
    let tmp = temp_dir();
    let out = tmp.path().join("opt");
    let assert = ridesim()
        .args([
            "optimize",
            "scenarios/designs/paper-original.toml",
            "--config",
            "scenarios/optimize-ride.toml",
            "--quiet",
            "--out",
        ])
        .arg(&out)
        .assert()
        .success();
    let stdout = String::from_utf8(assert.get_output().stdout.clone()).unwrap();
    assert!(stdout.contains("Ride check: predicted"), "{stdout}");
    assert!(stdout.contains("wrote"), "{stdout}");
    let (header, rows) = csv(&out.join("ride_check.csv"));
    assert_eq!(
        header,
        [
            "design",
            "speed_kmh",
            "travel_rms_front_mm",
            "toe_ride_rms_deg",
            "camber_ride_rms_deg",
            "toe_ride_rms_simulated_deg",
            "camber_ride_rms_simulated_deg"
        ]
    );
    let labels: Vec<(&str, &str)> = rows
        .iter()
        .map(|r| (r[0].as_str(), r[1].as_str()))
        .collect();
    assert_eq!(
        labels,
        [
            ("original", "40"),
            ("original", "80"),
            ("optimized", "40"),
            ("optimized", "80")
        ]
    );
    let num = |r: &Vec<String>, i: usize| r[i].parse::<f64>().unwrap();
    for r in &rows {
        for (pred, sim) in [(3, 5), (4, 6)] {
            let (p, s) = (num(r, pred), num(r, sim));
            assert!(
                (s / p - 1.0).abs() < 0.05,
                "{r:?}: {} {p} vs simulated {s}",
                header[pred]
            );
        }
    }
    let original: Vec<[f64; 3]> = rows[..2]
        .iter()
        .map(|r| [num(r, 2), num(r, 3), num(r, 4)])
        .collect();
    for (got, want) in original
        .iter()
        .zip([[7.535, 0.1507, 0.1139], [10.533, 0.2108, 0.1597]])
    {
        for (g, w) in got.iter().zip(want) {
            assert!(
                (g / w - 1.0).abs() < 5e-4,
                "original {got:?} vs CHECK-VALUES {want:?}"
            );
        }
    }
    // The optimized design's alignment in ride is lower at every speed.
    for (o, x) in rows[..2].iter().zip(&rows[2..]) {
        assert!(
            num(x, 3) < num(o, 3) && num(x, 4) < num(o, 4),
            "{o:?} -> {x:?}"
        );
    }
    let design = std::fs::read_to_string(out.join("optimized.toml")).unwrap();
    assert!(design.contains("toe_ride_rms_deg x1"), "{design}");
}

/// A broken `[ride]` exits 1 with the file, the key, the value and what
/// is expected, before any evaluation, and writes nothing.
fn fails(config: &str, expect: &[&str]) {
    let tmp = temp_dir();
    let file = tmp.path().join("config.toml");
    let base = common::project_dir().join("scenarios");
    // The config lives in a temp folder: its [ride] scenario path is made
    // absolute (relative paths resolve against the config's folder).
    let text = config.replace("SCENARIOS/", &format!("{}/", base.display()));
    std::fs::write(&file, text).unwrap();
    let out = tmp.path().join("out");
    let assert = ridesim()
        .args([
            "optimize",
            "scenarios/designs/paper-original.toml",
            "--quiet",
            "--config",
        ])
        .arg(&file)
        .arg("--out")
        .arg(&out)
        .assert()
        .failure()
        .code(1);
    let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
    assert!(stderr.contains("config.toml"), "{stderr}");
    for e in expect {
        assert!(stderr.contains(e), "expected {e:?} in\n{stderr}");
    }
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(!out.exists(), "nothing may be written");
}

const RIDE_OBJECTIVE: &str = "[[objectives]]\nname = \"toe_ride_rms_deg\"\n";

#[test]
fn broken_ride_tables_fail_before_any_evaluation() {
    fails(
        RIDE_OBJECTIVE,
        &[
            "key `objectives[0].name` = \"toe_ride_rms_deg\"",
            "expected a [ride] table",
        ],
    );
    fails(
        &format!("{RIDE_OBJECTIVE}[ride]\nscenario = \"SCENARIOS/missing.toml\"\n"),
        &["key `ride.scenario` = ", "missing.toml", "is not a file"],
    );
    fails(
        &format!("{RIDE_OBJECTIVE}[ride]\nscenario = \"SCENARIOS/paper-quarter.toml\"\n"),
        &["key `ride.scenario` = ", "is a quarter-car"],
    );
    fails(
        &format!("{RIDE_OBJECTIVE}[ride]\nscenario = \"SCENARIOS/paper.toml\"\n"),
        &[
            "key `ride.scenario` = ",
            "front axle of",
            "gives its wheel rates directly",
        ],
    );
    fails(
        &format!("{RIDE_OBJECTIVE}[ride]\nscenario = \"SCENARIOS/paper-coil.toml\"\nspeeds_kmh = [0.0]\n"),
        &["key `ride.speeds_kmh` = [0.0]", "speeds > 0"],
    );
    fails(
        &format!("{RIDE_OBJECTIVE}[ride]\nscenario = \"SCENARIOS/paper-coil.toml\"\nspeed = 40\n"),
        &[
            "unknown key `ride.speed`",
            "expected scenario or speeds_kmh",
        ],
    );
    fails(
        "[[objectives]]\nname = \"toe_ride_deg\"\n",
        &[
            "key `objectives[0].name` = \"toe_ride_deg\"",
            "toe_ride_rms_deg, camber_ride_rms_deg, wk_rms_body_accel_m_s2",
        ],
    );
}
