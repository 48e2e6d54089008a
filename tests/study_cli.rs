//! `ridesim study` (and `ridesim` without a subcommand): the whole paper
//! study end to end, on the shipped scenarios.

mod common;

use std::collections::HashMap;
use std::path::Path;

use common::{project_dir, ridesim, temp_dir};

/// The rows of a CSV file, header first (quoted fields read as such).
fn csv_rows(path: &Path) -> Vec<Vec<String>> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .from_path(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    reader
        .records()
        .map(|r| r.unwrap().iter().map(str::to_string).collect())
        .collect()
}

/// `range` of every (design, quantity) row of a compare.csv.
fn ranges(path: &Path) -> HashMap<(String, String), f64> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("design,quantity,static,min,max,range"),
        "{}",
        path.display()
    );
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            ((f[0].to_string(), f[1].to_string()), f[5].parse().unwrap())
        })
        .collect()
}

#[test]
fn study_writes_every_step_and_the_ga_design_beats_both_paper_designs() {
    let out = temp_dir();
    let scenarios = project_dir().join("scenarios");
    let assert = ridesim()
        .args(["study", "--quiet", "--scenarios"])
        .arg(&scenarios)
        .arg("--out")
        .arg(out.path())
        .assert()
        .success();
    let stdout = String::from_utf8_lossy(&assert.get_output().stdout).to_string();
    for step in 1..=9 {
        assert!(stdout.contains(&format!("=== {step}. ")), "{stdout}");
    }
    // Step 9: the four designs ride the full car for the same 60 s (the
    // study's run length, not the scenario file's 120 s).
    assert_eq!(
        stdout
            .matches("full-car-nonlinear (full-car, ISO 8608 class C, 60 s at 0.001 s steps)")
            .count(),
        4,
        "{stdout}"
    );
    for f in [
        "kinematics/paper-original/bump.csv",
        "kinematics/paper-optimized/steer.csv",
        "kinematics/paper-original-ga/bump.csv",
        "compare/compare.csv",
        "sensitivity/paper-original/sensitivity.csv",
        "optimize/paper-original/optimized.toml",
        "optimize/paper-original/compare.png",
        "paper/summary.csv",
        "paper/40kmh/frf.csv",
        "paper/80kmh/body_accel.png",
        "paper/frf_body_accel.png",
        "speed-sweep/comfort.png",
        "speed-sweep/140kmh/time_history.csv",
        "ride-designs/paper-original-ga/summary.csv",
        "ride-designs/paper-original-ga-ride/summary.csv",
        "optimize-nsga2/paper-original/pareto.csv",
        "optimize-nsga2/paper-original/optimized.toml",
        "optimize-ride/paper-original/optimized.toml",
        "optimize-ride/paper-original/ride_check.csv",
        "optimize-ride/paper-original/alignment_in_ride.csv",
        "optimize-ride/paper-original/alignment_in_ride.png",
        "kinematics/paper-original-ga-ride/bump.csv",
        "ride-designs/compare.png",
        "full-car-designs/compare.csv",
        "full-car-designs/compare_delta.csv",
        "full-car-designs/compare.png",
        "full-car-designs/paper-original-ga-ride/summary.csv",
    ] {
        assert!(out.path().join(f).is_file(), "{f} missing");
    }
    // The paper's headline objective, toe and camber ranges over -30..30 mm:
    // the GA's design must improve on the original at least as much as the
    // paper's own optimization did (CONVENTIONS section 3: toe 1.036 ->
    // 0.944 deg, camber 1.152 -> 1.05 deg, both -8.9 %), and beat the
    // paper-optimized design (which, in our reading of the data, is worse
    // than the original: 2.5230 / 1.4322 deg against 1.2028 / 0.9066 deg).
    let r = ranges(
        &out.path()
            .join("optimize/paper-original/compare/compare.csv"),
    );
    let get = |d: &str, q: &str| r[&(d.to_string(), q.to_string())];
    for (q, paper_ratio) in [("toe_deg", 0.944 / 1.036), ("camber_deg", 1.05 / 1.152)] {
        let ga = get("paper-original-ga", q);
        let original = get("paper-original", q);
        assert!(
            ga <= paper_ratio * original,
            "{q}: GA {ga} vs original {original} (paper's ratio {paper_ratio})"
        );
        assert!(ga < get("paper-optimized", q), "{q}: GA {ga}");
    }
    // The designs' ride is the nonlinear run of paper-coil-nonlinear.toml:
    // its time histories carry the corner's channels (the linear run's
    // have no camber, coil-over length or absolute tyre load).
    let history = std::fs::read_to_string(
        out.path()
            .join("ride-designs/paper-original/40kmh/time_history.csv"),
    )
    .unwrap();
    let history_header = history.lines().next().unwrap();
    for column in [
        "camber_front_deg",
        "coilover_length_front_mm",
        "bump_stop_force_front_n",
        "tyre_load_front_n",
    ] {
        assert!(
            history_header.split(',').any(|c| c == column),
            "{column}: {history_header}"
        );
    }
    let rows = csv_rows(&out.path().join("ride-designs/compare.csv"));
    let col = |name: &str| rows[0].iter().position(|c| c == name).unwrap();
    assert_eq!(rows.len(), 1 + 4 * 2, "4 designs x 2 speeds");
    let designs: Vec<&str> = rows[1..]
        .iter()
        .map(|r| r[col("design")].as_str())
        .collect();
    assert_eq!(
        designs,
        [
            "paper-original",
            "paper-original",
            "paper-optimized",
            "paper-optimized",
            "paper-original-ga",
            "paper-original-ga",
            "paper-original-ga-ride",
            "paper-original-ga-ride"
        ]
    );
    // paper-original's coil-over gives Table 4's wheel rates at the design
    // position, so the linear paper.toml is its linearization; but the
    // digressive damper of paper-coil-nonlinear.toml gives less force than
    // the linear 2521.7 N s/m at every bump velocity (1300 N s/m below
    // 0.1 m/s, 500 above) and above 0.235 m/s in rebound, so the
    // nonlinear front travel must be larger than paper.toml's at both
    // speeds (measured: 11.02 against 7.23 mm rms at 40 km/h, 17.10
    // against 10.64 mm at 80 km/h). Equal values would mean the study
    // still ran the linear paper-coil.toml, which reproduces paper.toml.
    let paper = csv_rows(&out.path().join("paper/summary.csv"));
    let pcol = |name: &str| paper[0].iter().position(|c| c == name).unwrap();
    for (i, speed) in ["40", "80"].iter().enumerate() {
        let (linear, nonlinear) = (&paper[1 + i], &rows[1 + i]);
        assert_eq!(linear[pcol("speed_kmh")], *speed);
        assert_eq!(nonlinear[col("speed_kmh")], *speed);
        let travel = |r: &[String], c: usize| -> f64 { r[c].parse().unwrap() };
        let lin = travel(linear, pcol("rms_travel_front_m"));
        let non = travel(nonlinear, col("rms_travel_front_m"));
        assert!(
            non > 1.2 * lin,
            "{speed} km/h: nonlinear {non} m, linear {lin} m"
        );
    }
    // The nonlinear run prints each of the four designs' static
    // equilibrium: with the default free length every design sits at the
    // design position.
    assert_eq!(
        stdout
            .matches("    front: travel 0.000 mm, spring force")
            .count(),
        4,
        "{stdout}"
    );
}

#[test]
fn no_subcommand_runs_the_study_and_says_what_is_missing_elsewhere() {
    // Run where there is no scenarios/ folder: a clear error, exit code 1,
    // and nothing written.
    let dir = temp_dir();
    let assert = ridesim().current_dir(dir.path()).assert().code(1);
    let stderr = String::from_utf8_lossy(&assert.get_output().stderr).to_string();
    assert!(
        stderr.contains("scenarios/designs/paper-original.toml: not found"),
        "{stderr}"
    );
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

#[test]
fn a_bad_file_late_in_the_study_is_found_before_anything_is_written() {
    // speed-sweep.toml is step 6; its error must come before step 1 writes.
    let root = project_dir().join("scenarios");
    let dir = temp_dir();
    let scenarios = dir.path().join("scenarios");
    std::fs::create_dir_all(scenarios.join("designs")).unwrap();
    for f in [
        "designs/paper-original.toml",
        "designs/paper-optimized.toml",
        "optimize-paper.toml",
        "optimize-ride.toml",
        "paper.toml",
        "paper-coil.toml",
        "paper-coil-nonlinear.toml",
        "full-car-nonlinear.toml",
        "speed-sweep.toml",
    ] {
        std::fs::copy(root.join(f), scenarios.join(f)).unwrap();
    }
    let sweep = scenarios.join("speed-sweep.toml");
    let text = std::fs::read_to_string(&sweep).unwrap();
    assert!(text.contains("duration_s = 60.0"));
    std::fs::write(
        &sweep,
        text.replace("duration_s = 60.0", "duration_s = 60.0005"),
    )
    .unwrap();
    let out = dir.path().join("out");
    let assert = ridesim()
        .args(["study", "--quiet", "--scenarios"])
        .arg(&scenarios)
        .arg("--out")
        .arg(&out)
        .assert()
        .code(1);
    let stderr = String::from_utf8_lossy(&assert.get_output().stderr).to_string();
    assert!(
        stderr.contains(
            "speed-sweep.toml: duration_s = 60.0005: expected a whole multiple of step_s"
        ),
        "{stderr}"
    );
    assert!(!out.exists(), "nothing written");
}
