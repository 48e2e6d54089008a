//! `ridesim run` end to end: the shipped scenarios, the files and columns
//! the issue lists, byte-identical reruns, and broken scenarios that must
//! fail with a clear message and write nothing.

mod common;

use std::path::Path;

use common::{project_dir, ridesim, temp_dir, tree};
use ridesim::config::scenario::load_scenario;

fn header(path: &Path) -> String {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .next()
        .unwrap()
        .to_string()
}

#[test]
fn shipped_scenarios_load() {
    for name in [
        "paper",
        "paper-quarter",
        "paper-band-limited",
        "speed-sweep",
        "paper-coil",
        "paper-coil-nonlinear",
        "rough-road-nonlinear",
        "single-bump-nonlinear",
    ] {
        let s = load_scenario(&project_dir().join(format!("scenarios/{name}.toml"))).unwrap();
        assert_eq!(s.name, name);
    }
    let sweep = load_scenario(&project_dir().join("scenarios/speed-sweep.toml")).unwrap();
    let expect: Vec<f64> = (2..=14).map(|k| 10.0 * k as f64).collect();
    assert_eq!(sweep.speeds_kmh, expect);
}

#[test]
fn default_run_writes_the_paper_outputs_with_the_issue_columns() {
    // `ridesim run` with no scenario runs scenarios/paper.toml.
    let out = temp_dir();
    let assert = ridesim()
        .args(["run", "--quiet", "--out"])
        .arg(out.path())
        .assert()
        .success();
    let stdout = String::from_utf8(assert.get_output().stdout.clone()).unwrap();
    assert!(
        stdout.starts_with("paper (half-car, ISO 8608 class C"),
        "{stdout}"
    );
    // tau = 2.5 m / v.
    assert!(
        stdout.contains("0.2250") && stdout.contains("0.1125"),
        "{stdout}"
    );
    // docs/ride.md quotes this run's table: its heading (the comfort label
    // is for the CG's vertical axis) and rows are the run's, line for line.
    let doc = std::fs::read_to_string(project_dir().join("docs/ride.md")).unwrap();
    let block: Vec<&str> = doc
        .lines()
        .skip_while(|l| !l.starts_with("paper (half-car, ISO 8608 class C"))
        .skip(1)
        .take_while(|l| !l.starts_with("```"))
        .collect();
    assert_eq!(block.len(), 4, "docs/ride.md's table: {block:?}");
    for line in block {
        assert!(
            stdout.lines().any(|l| l == line),
            "docs/ride.md quotes a line the run does not print:\n{line}\n{stdout}"
        );
    }
    assert!(stdout.contains("CG vertical only"), "{stdout}");
    let files: Vec<String> = tree(out.path())
        .iter()
        .map(|p| p.display().to_string())
        .collect();
    let mut expect = vec![
        "body_accel.png".to_string(),
        "comfort.png".into(),
        "frf_body_accel.png".into(),
        "frf_travel.png".into(),
        "summary.csv".into(),
    ];
    for v in ["40kmh", "80kmh"] {
        for f in [
            "body_accel.png",
            "frf.csv",
            "frf_body_accel.png",
            "frf_travel.png",
            "time_history.csv",
        ] {
            expect.push(format!("{v}/{f}"));
        }
    }
    expect.push("provenance.toml".into());
    expect.sort();
    assert_eq!(files, expect, "exactly these files, no temporaries left");
    let d = out.path().join("40kmh");
    assert_eq!(
        header(&d.join("time_history.csv")),
        "t_s,road_front_m,road_rear_m,body_accel_m_s2,pitch_accel_rad_s2,travel_front_m,travel_rear_m,tyre_force_front_n,tyre_force_rear_n"
    );
    assert_eq!(
        header(&d.join("frf.csv")),
        "frequency_hz,body_accel_gain_1_s2,body_accel_gain_analytic_1_s2,travel_front_gain_m_per_m,travel_front_gain_analytic_m_per_m,coherence"
    );
    // 120 s at 5 ms rows, plus the t = 0 row and the header.
    let rows = std::fs::read_to_string(d.join("time_history.csv"))
        .unwrap()
        .lines()
        .count();
    assert_eq!(rows, 24_002);
    // FRF rows every 1/20 s = 0.05 Hz up to 30 Hz.
    let rows = std::fs::read_to_string(d.join("frf.csv"))
        .unwrap()
        .lines()
        .count();
    assert_eq!(rows, 601);
    let summary = std::fs::read_to_string(out.path().join("summary.csv")).unwrap();
    let lines: Vec<&str> = summary.lines().collect();
    assert_eq!(lines.len(), 3);
    assert!(lines[0].starts_with("speed_kmh,tau_s,rms_body_accel_m_s2,"));
    assert!(lines[1].starts_with("40,0.225,") && lines[2].starts_with("80,0.1125,"));
    for png in ["body_accel.png", "40kmh/frf_travel.png"] {
        let bytes = std::fs::read(out.path().join(png)).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
    }
}

#[test]
fn same_seed_gives_byte_identical_outputs_with_any_thread_count() {
    let a = temp_dir();
    let b = temp_dir();
    for (dir, threads) in [(&a, "1"), (&b, "2")] {
        ridesim()
            .env("RAYON_NUM_THREADS", threads)
            .args(["run", "scenarios/paper.toml", "--quiet", "--out"])
            .arg(dir.path())
            .assert()
            .success();
    }
    let files = tree(a.path());
    assert_eq!(files, tree(b.path()));
    // 5 per speed, the 3 overlays, comfort.png, summary.csv and
    // provenance.toml (which names each run's own --out, so differs).
    assert_eq!(files.len(), 16);
    for f in files
        .into_iter()
        .filter(|f| f != Path::new("provenance.toml"))
    {
        let x = std::fs::read(a.path().join(&f)).unwrap();
        let y = std::fs::read(b.path().join(&f)).unwrap();
        assert!(x == y, "{} differs", f.display());
    }
}

#[test]
fn quarter_car_leaves_out_the_rear_and_pitch_columns() {
    let out = temp_dir();
    ridesim()
        .args(["run", "scenarios/paper-quarter.toml", "--quiet", "--out"])
        .arg(out.path())
        .assert()
        .success();
    assert_eq!(
        header(&out.path().join("80kmh/time_history.csv")),
        "t_s,road_front_m,body_accel_m_s2,travel_front_m,tyre_force_front_n"
    );
    assert_eq!(
        header(&out.path().join("summary.csv")),
        "speed_kmh,rms_body_accel_m_s2,rms_travel_front_m,rms_tyre_load_over_static_front,wk_rms_body_accel_m_s2,vdv_body_accel_m_s1_75,comfort,tyre_lift_off_fraction_front,crest_factor_body_accel,mtvv_body_accel_m_s2,iri_front_m_per_km,iso8608_class_front"
    );
}

#[test]
fn broken_scenarios_fail_clearly_and_write_nothing() {
    // (file, what the message must contain: file, key, value, expectation)
    let cases = [
        (
            "negative_mass.toml",
            "vehicle.unsprung_mass_kg = -36: expected",
        ),
        (
            "zero_spring_rate.toml",
            "vehicle.spring_rate_n_per_m = 0: expected",
        ),
        (
            "zero_speed.toml",
            "speeds_kmh = [40.0, 0.0]: expected a list of speeds > 0",
        ),
        ("step_too_large.toml", "step_s = 0.02: expected <= 0.00916"),
        (
            "duration_shorter_than_segment.toml",
            "duration_s = 10: expected >= frf.segment_s = 20",
        ),
        (
            "unknown_road_kind.toml",
            "road.kind = \"cobblestones\": expected \"iso8608\"",
        ),
        (
            "unknown_road_class.toml",
            "road.class = \"Z\": expected an ISO 8608 class",
        ),
        (
            "missing_tyre_rate.toml",
            "missing key `vehicle.tyre_rate_n_per_m`",
        ),
        ("unknown_key.toml", "unknown key `vehicle.dampng_n_s_per_m`"),
        (
            "unknown_model.toml",
            "model = \"bicycle-car\": expected \"half-car\", \"quarter-car\" or \"full-car\"",
        ),
        ("not_toml.toml", "not valid TOML at line 11"),
    ];
    let out = temp_dir();
    for (file, expect) in cases {
        let path = format!("tests/data/scenarios/{file}");
        let target = out.path().join(file);
        let assert = ridesim()
            .args(["run", &path, "--quiet", "--out"])
            .arg(&target)
            .assert()
            .failure();
        let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
        assert!(
            stderr.contains(&format!("{path}: {expect}")),
            "{file}: {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{file}: {stderr}");
        assert!(!target.exists(), "{file}: output folder created");
    }
}

#[test]
fn missing_scenario_file_is_named() {
    let assert = ridesim()
        .args(["run", "scenarios/nope.toml", "--quiet"])
        .assert()
        .failure();
    let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
    assert!(
        stderr.contains("scenarios/nope.toml: cannot read the scenario file"),
        "{stderr}"
    );
}
