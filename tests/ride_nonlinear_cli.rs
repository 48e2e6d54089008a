//! `ridesim run` of nonlinear scenarios (`dynamics = "nonlinear"`, issue
//! 9): the static equilibrium printed before the table, several designs of
//! one axle run and compared in one folder, the shipped rough-road and
//! single-bump scenarios meeting their stops, bad nonlinear input failing
//! with the file, the key, the value and what is expected and writing
//! nothing, a run leaving its table stopping cleanly, and a linear run
//! warned of the keys only a nonlinear run uses.

mod common;

use std::path::Path;

use common::{project_dir, ridesim, temp_dir, tree};
use ridesim::config::scenario::load_scenario;
use ridesim::kinematics::Axle;
use ridesim::progress::NoProgress;
use ridesim::simulate::run::{run_speed, NoHistory};
use ridesim::vehicle::{Channel, GRAVITY_M_S2};

const NONLINEAR: &str = "scenarios/paper-coil-nonlinear.toml";
const ORIGINAL: &str = "scenarios/designs/paper-original.toml";
const OPTIMIZED: &str = "scenarios/designs/paper-optimized.toml";

fn stdout_of(a: &assert_cmd::assert::Assert) -> String {
    String::from_utf8_lossy(&a.get_output().stdout).to_string()
}

fn stderr_of(a: &assert_cmd::assert::Assert) -> String {
    String::from_utf8_lossy(&a.get_output().stderr).to_string()
}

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

/// The number after `label` in `line` (`travel 0.000 mm` -> 0.0).
fn number_after(line: &str, label: &str) -> f64 {
    let rest = &line[line
        .find(label)
        .unwrap_or_else(|| panic!("{label}: {line}"))
        + label.len()..];
    rest.split_whitespace().next().unwrap().parse().unwrap()
}

/// paper-original.toml with its `name` replaced by `name`, written in `dir`
/// (the same kinematics under another name).
fn renamed_original(dir: &Path, name: &str) -> std::path::PathBuf {
    let text = std::fs::read_to_string(project_dir().join(ORIGINAL)).unwrap();
    let line = text
        .lines()
        .find(|l| l.starts_with("name = "))
        .expect("a name line");
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text.replace(line, &format!("name = \"{name}\""))).unwrap();
    path
}

/// The static equilibrium of paper-coil-nonlinear.toml, printed after the
/// header lines and before the table. With the default free length the
/// spring alone holds the front load at the design position: travel
/// 0.000 mm and F_s0 = W / MR(0) = 2447.74 / 0.7451012 = 3285.11 N
/// (CHECK-VALUES). The tyre loads are W + m_u g: front (480 x 1.3 / 2.5 +
/// 36) g = 2800.78 N, rear (480 x 1.2 / 2.5 + 36) g = 2612.49 N; the rear,
/// given by wheel rates, carries W = 480 g 1.2 / 2.5 = 2259.45 N at 0 mm.
#[test]
fn a_nonlinear_run_prints_its_static_equilibrium_before_the_table() {
    let out = temp_dir();
    let a = ridesim()
        .args(["run", NONLINEAR, "--quiet", "--out"])
        .arg(out.path().join("pcn"))
        .assert()
        .success();
    let stdout = stdout_of(&a);
    let lines: Vec<&str> = stdout.lines().collect();
    let at = |start: &str| {
        lines
            .iter()
            .position(|l| l.trim_start().starts_with(start))
            .unwrap_or_else(|| panic!("no line starting {start:?}: {stdout}"))
    };
    assert!(lines[0].starts_with("paper-coil-nonlinear (half-car, ISO 8608 class C"));
    let (design, heading, front, rear, table) = (
        at("front: design"),
        at("static equilibrium"),
        at("front: travel"),
        at("rear: travel"),
        at("speed "),
    );
    assert!(design < heading && heading < front && front < rear && rear < table);
    let g = GRAVITY_M_S2;
    let f = lines[front];
    // Printed to 0.001 mm, 0.1 N and 0.01 N: within half the last digit.
    assert!(f.contains("travel 0.000 mm"), "{f}");
    assert!(
        (number_after(f, "spring force") - 3285.11).abs() <= 0.05,
        "{f}"
    );
    let front_tyre = (480.0 * 1.3 / 2.5 + 36.0) * g;
    assert!((front_tyre - 2800.78f64).abs() < 0.005);
    assert!(
        (number_after(f, "tyre load") - front_tyre).abs() <= 0.005,
        "{f}"
    );
    let r = lines[rear];
    assert!(r.contains("travel 0.000 mm"), "{r}");
    assert!(
        (number_after(r, "spring force") - 480.0 * g * 1.2 / 2.5).abs() <= 0.05,
        "{r}"
    );
    let rear_tyre = (480.0 * 1.2 / 2.5 + 36.0) * g;
    assert!((rear_tyre - 2612.49f64).abs() < 0.005);
    assert!(
        (number_after(r, "tyre load") - rear_tyre).abs() <= 0.005,
        "{r}"
    );
    // The nonlinear keys are used here: no warning that they are not.
    assert!(
        !stderr_of(&a).contains("act only with"),
        "{}",
        stderr_of(&a)
    );
    // A linear run prints no equilibrium (it is stated about it).
    let a = ridesim()
        .args(["run", "scenarios/paper-coil.toml", "--quiet", "--out"])
        .arg(out.path().join("pc"))
        .assert()
        .success();
    assert!(!stdout_of(&a).contains("static equilibrium"));
}

/// Three front designs: one run per design into DIR/<design name>/ and the
/// comparison in DIR: compare.csv with 3 designs x 2 speeds rows. A copy of
/// paper-original under another name has the same kinematics, so its rows
/// must equal the original's (the runs are deterministic); paper-optimized
/// has another motion ratio (0.7315 against 0.7451), so its rows differ.
#[test]
fn three_front_designs_run_into_their_folders_and_are_compared() {
    let dir = temp_dir();
    let copy = renamed_original(dir.path(), "original-copy");
    let out = dir.path().join("cmp");
    let a = ridesim()
        .args(["run", NONLINEAR, "--quiet", "--front-design", ORIGINAL])
        .args(["--front-design", OPTIMIZED, "--front-design"])
        .arg(&copy)
        .arg("--out")
        .arg(&out)
        .assert()
        .success();
    let stdout = stdout_of(&a);
    let mut expect = vec![
        "compare.csv".to_string(),
        "compare.png".into(),
        "compare_delta.csv".into(),
        "provenance.toml".into(),
    ];
    for name in ["original-copy", "paper-optimized", "paper-original"] {
        assert!(out.join(name).join("summary.csv").is_file(), "{name}");
        assert!(out.join(name).join("40kmh/time_history.csv").is_file());
        // Each run says where it went, as the user named it.
        assert!(
            stdout.contains(&format!("-> {}", out.join(name).display())),
            "{stdout}"
        );
        expect.push(format!("{name}/summary.csv"));
    }
    let top: Vec<String> = tree(&out)
        .iter()
        .map(|p| p.display().to_string())
        .filter(|p| !p.contains('/') || p.ends_with("/summary.csv"))
        .collect();
    expect.sort();
    assert_eq!(top, expect, "only these at the top, no staging left");
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        2,
        "the design copy and cmp: nothing else beside"
    );
    let rows = csv_rows(&out.join("compare.csv"));
    assert_eq!(rows[0][0], "design");
    assert_eq!(rows[0][1], "speed_kmh");
    assert_eq!(rows.len(), 1 + 3 * 2, "3 designs x 2 speeds: {rows:?}");
    let keys: Vec<(&str, &str)> = rows[1..]
        .iter()
        .map(|r| (r[0].as_str(), r[1].as_str()))
        .collect();
    assert_eq!(
        keys,
        [
            ("paper-original", "40"),
            ("paper-original", "80"),
            ("paper-optimized", "40"),
            ("paper-optimized", "80"),
            ("original-copy", "40"),
            ("original-copy", "80"),
        ]
    );
    for i in 1..=2 {
        assert_eq!(rows[i][1..], rows[i + 4][1..], "copy = original");
        assert_ne!(rows[i][2..], rows[i + 2][2..], "optimized differs");
    }
    assert!(stdout.contains(&format!("wrote {}", out.join("compare.csv").display())));
    // The printed comparison lists each design at each speed.
    assert!(stdout.contains("design                   km/h"), "{stdout}");
}

/// Two designs of one name would share DIR/<name>/: refused before
/// anything runs, naming both files; nothing printed, nothing written.
#[test]
fn two_designs_of_one_name_are_refused_before_anything_runs() {
    let dir = temp_dir();
    let out = dir.path().join("cmp");
    let a = ridesim()
        .args(["run", NONLINEAR, "--quiet", "--front-design", ORIGINAL])
        .args(["--front-design", OPTIMIZED, "--front-design", ORIGINAL])
        .arg("--out")
        .arg(&out)
        .assert()
        .code(1);
    let stderr = stderr_of(&a);
    assert!(
        stderr.contains(&format!(
            "error: {NONLINEAR}: --front-design = \"{ORIGINAL}\": two designs named \"paper-original\" ({ORIGINAL} and {ORIGINAL})"
        )),
        "{stderr}"
    );
    assert!(stdout_of(&a).is_empty(), "nothing ran: {}", stdout_of(&a));
    assert!(!out.exists());
    // --help says how repeated designs run.
    let help = ridesim().args(["run", "--help"]).assert().success();
    assert!(
        stdout_of(&help).contains("runs once per design into DIR/<design name>/"),
        "{}",
        stdout_of(&help)
    );
    // Designs are compared on one axle at a time.
    let a = ridesim()
        .args(["run", NONLINEAR, "--quiet"])
        .args(["--front-design", ORIGINAL, "--front-design", OPTIMIZED])
        .args(["--rear-design", ORIGINAL, "--rear-design", OPTIMIZED])
        .arg("--out")
        .arg(&out)
        .assert()
        .code(1);
    assert!(
        stderr_of(&a).contains("designs are compared on one axle at a time (2 front and 2 rear"),
        "{}",
        stderr_of(&a)
    );
    assert!(!out.exists());
}

/// A comparison whose run fails (here the first design's travel leaves
/// the -5..5 mm table) leaves an earlier DIR exactly as it was, and no
/// staging folder beside it.
#[test]
fn a_failed_comparison_leaves_the_earlier_folder_as_it_was() {
    let dir = temp_dir();
    let copy = renamed_original(dir.path(), "original-copy");
    let out = dir.path().join("cmp");
    std::fs::create_dir_all(out.join("old")).unwrap();
    std::fs::write(out.join("old/summary.csv"), "earlier\n").unwrap();
    // An earlier run's folder: ridesim's, its provenance lists its file.
    ridesim::io::Provenance::new("run", vec!["ridesim".into()], Vec::new())
        .write_into(&out)
        .unwrap();
    let a = ridesim()
        .args([
            "run",
            "tests/data/scenarios/nl_out_of_table.toml",
            "--quiet",
        ])
        .args(["--front-design", ORIGINAL, "--front-design"])
        .arg(&copy)
        .arg("--out")
        .arg(&out)
        .assert()
        .code(1);
    let stderr = stderr_of(&a);
    assert!(stderr.contains("outside the tabulated range"), "{stderr}");
    // The message names the folder the user gave, not the staging folder.
    assert!(!stderr.contains(".ridesim-"), "{stderr}");
    assert_eq!(
        tree(&out),
        [Path::new("old/summary.csv"), Path::new("provenance.toml")]
    );
    assert_eq!(
        std::fs::read_to_string(out.join("old/summary.csv")).unwrap(),
        "earlier\n"
    );
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
}

/// The shipped nonlinear scenarios do what their comments say, run as
/// `ridesim run` runs them (the library's run of each speed, no files):
/// rough-road-nonlinear (class E at 10 and 20 km/h) meets the bump stop
/// and the rebound stop and lifts both tyres at both speeds (measured:
/// bump stop 10.5 % and 11.8 % of the time, front lift-off 2.9 % and
/// 8.4 %); single-bump-nonlinear (60 mm x 0.5 m) meets the bump stop and
/// lifts the front tyre at 20 and 40 km/h (1.1 % each, lift-off 1.8 % and
/// 3.0 %). A run that left its table would be an error; the travel stays
/// well inside -150..150 mm (measured at most 76 mm).
#[test]
fn shipped_nonlinear_scenarios_meet_their_stops_and_lift_their_tyres() {
    for (file, rebound) in [
        ("scenarios/rough-road-nonlinear.toml", true),
        ("scenarios/single-bump-nonlinear.toml", false),
    ] {
        let s = load_scenario(&project_dir().join(file)).unwrap();
        let range = s.front_design.as_ref().unwrap().table.as_ref().unwrap();
        assert_eq!(range.travel_range_mm(), (-150.0, 150.0), "{file}");
        // The default free length: at rest at the design position.
        let eq = s.nonlinear_model().unwrap().static_equilibrium();
        assert!(eq[0].travel_mm.abs() < 1e-6, "{file}: {eq:?}");
        for &v in &s.speeds_kmh {
            let r = run_speed(&s, v, &mut NoHistory, &NoProgress)
                .unwrap_or_else(|e| panic!("{file} at {v} km/h: {e}"));
            let c = r.corner(Axle::Front).unwrap();
            let at = format!("{file} at {v} km/h: {c:?}");
            assert!(c.bump_stop_contact_fraction > 0.005, "{at}");
            if rebound {
                assert!(c.rebound_stop_contact_fraction > 0.0, "{at}");
            }
            let lift = r.tyre_lift_off_fraction_of(Axle::Front).unwrap();
            assert!(lift > 0.01, "{at}: front lift-off {lift}");
            assert!(
                r.tyre_lift_off_fraction_of(Axle::Rear).unwrap() > 0.0,
                "{at}"
            );
            let travel = r.output_max_abs_of(Channel::Travel(Axle::Front)).unwrap();
            assert!(travel < 0.1, "{at}: max |travel| {travel} m");
        }
    }
}

/// The shipped scenarios through the command: both run, print their
/// equilibrium, and their summary.csv shows the tyre lift-off (> 0 at
/// every speed on the rough road).
#[test]
fn shipped_nonlinear_scenarios_run_from_the_command_line() {
    let out = temp_dir();
    for name in ["rough-road-nonlinear", "single-bump-nonlinear"] {
        let dir = out.path().join(name);
        let a = ridesim()
            .args(["run", &format!("scenarios/{name}.toml"), "--quiet", "--out"])
            .arg(&dir)
            .assert()
            .success();
        assert!(
            stdout_of(&a).contains("front: travel 0.000 mm"),
            "{}",
            stdout_of(&a)
        );
        let rows = csv_rows(&dir.join("summary.csv"));
        let col = rows[0]
            .iter()
            .position(|c| c == "tyre_lift_off_fraction_front")
            .unwrap();
        assert_eq!(rows.len(), 3, "two speeds");
        for row in &rows[1..] {
            let lift: f64 = row[col].parse().unwrap();
            assert!(lift > 0.0, "{name}: {row:?}");
        }
    }
}

/// Each bad nonlinear input exits with code 1, its message naming the
/// file, the key, the value and what is expected; the out folder (two
/// levels below a fresh folder) does not exist afterwards.
#[test]
fn bad_nonlinear_input_fails_clearly_and_writes_nothing() {
    let cases: &[(&str, &[&str])] = &[
        (
            "nl_damper_no_origin.toml",
            &["vehicle.front.damper_curve = [[-0.1, -390], [0.05, 20], [0.1, 130]]: expected a damper curve through [0, 0]"],
        ),
        (
            "nl_damper_falling.toml",
            &["vehicle.front.damper_curve = [[-0.1, -390], [0, 0], [0.1, 130], [0.3, 100]]: expected a force that never falls as the velocity rises (130 N at 0.1 m/s, then 100 N at 0.3 m/s)"],
        ),
        (
            "nl_stop_not_origin.toml",
            &["vehicle.front.bump_stop_curve = [[2, 100], [10, 1000]]: expected a stop curve starting at [0, 0]"],
        ),
        (
            "nl_unsorted_points.toml",
            &["vehicle.front.rebound_stop_curve = [[0, 0], [10, 8000], [5, 2000]]: expected points sorted by strictly increasing first value (10 is followed by 5)"],
        ),
        (
            // 350 mm < L(0) = 367.185 mm: the bump stop (met at 370 mm)
            // carries the load, the spring pulls.
            "nl_free_length_tension.toml",
            &[
                "vehicle.front.spring_free_length_mm = 350 mm: expected a free length that keeps the spring in compression at rest",
                "in tension",
            ],
        ),
        (
            "nl_free_length_no_equilibrium.toml",
            &["vehicle.front.spring_free_length_mm = 300 mm: expected a free length with which the suspension carries its static load of 2447.7 N within the tabulated travel -150..150 mm"],
        ),
        (
            // paper-original locks up at -268 mm of travel.
            "nl_travel_range_unassembled.toml",
            &[
                "vehicle.front.travel_range_mm = [-400.0, 400.0]: expected a travel range over which",
                "paper-original.toml assembles: the linkage cannot assemble at travel -268 mm",
            ],
        ),
        (
            // The coil-over's length spans 255.755..479.301 mm over -150..150 mm.
            "nl_bump_stop_outside_table.toml",
            &["vehicle.front.bump_stop_length_mm = 200: expected a coil-over length within the table's 255.755..479.301 mm"],
        ),
        (
            "nl_damper_rate_and_curve.toml",
            &["vehicle.front.damper_curve = [[-0.1, -390.0], [0.0, 0.0], [0.1, 130.0]]: expected either damper_rate_n_s_per_m or damper_curve, not both: vehicle.front.damper_rate_n_s_per_m is also given"],
        ),
        (
            "nl_stop_length_without_curve.toml",
            &["missing key `vehicle.front.bump_stop_curve`: expected the bump stop's force against its compression", "(with bump_stop_length_mm)"],
        ),
        (
            "nl_unknown_dynamics.toml",
            &["dynamics = \"foo\": expected \"linear\" (default) or \"nonlinear\""],
        ),
        (
            "nl_corner_key_on_wheel_rates.toml",
            &[
                "vehicle.rear.bump_stop_length_mm = 335.0: expected no bump_stop_length_mm on an axle given by wheel rates",
                "vehicle.rear.spring_rate_n_per_m is given",
            ],
        ),
        (
            "nl_corner_key_on_inherited_wheel_rates.toml",
            &[
                "vehicle.rear.bump_stop_length_mm = 335.0: expected no bump_stop_length_mm on an axle given by wheel rates",
                "the rear axle takes the wheel rates of [vehicle] (spring_rate_n_per_m, damping_n_s_per_m)",
            ],
        ),
    ];
    for (file, expected) in cases {
        let dir = temp_dir();
        let out = dir.path().join("a/out");
        let path = format!("tests/data/scenarios/{file}");
        let a = ridesim()
            .args(["run", &path, "--quiet", "--out"])
            .arg(&out)
            .assert()
            .code(1);
        let stderr = stderr_of(&a);
        assert!(
            stderr.starts_with(&format!("error: {path}: ")),
            "{file}: {stderr}"
        );
        for e in *expected {
            assert!(stderr.contains(e), "{file}: {e:?} not in\n{stderr}");
        }
        assert!(stdout_of(&a).is_empty(), "{file}: {}", stdout_of(&a));
        assert_eq!(
            std::fs::read_dir(dir.path()).unwrap().count(),
            0,
            "{file}: nothing written"
        );
    }
}

/// A travel range of -5..5 mm on class C at 40 km/h (the front travel is
/// about 11 mm rms): the run stops with an error naming the file, the
/// speed, the time, the travel and the range, once; exit code 1; the
/// folders it made (two levels below a fresh folder) are removed.
#[test]
fn a_run_leaving_its_table_stops_and_removes_its_folders() {
    let dir = temp_dir();
    let out = dir.path().join("a/b/out");
    let path = "tests/data/scenarios/nl_out_of_table.toml";
    let a = ridesim()
        .args(["run", path, "--quiet", "--out"])
        .arg(&out)
        .assert()
        .code(1);
    let stderr = stderr_of(&a);
    let error = stderr
        .lines()
        .find(|l| l.starts_with("error: "))
        .unwrap_or_else(|| panic!("{stderr}"));
    assert!(
        error.starts_with(&format!(
            "error: running {path}: the run at 40 km/h stopped at t = "
        )),
        "{error}"
    );
    let t = number_after(error, "t = ");
    assert!(t > 0.0 && t < 2.0, "{error}");
    let travel = number_after(error, "the front travel reached");
    assert!(travel.abs() > 5.0 && travel.abs() < 6.0, "{error}");
    assert!(
        error.contains("mm, outside the tabulated range -5.000..5.000 mm (widen travel_range_mm"),
        "{error}"
    );
    assert_eq!(
        error.matches("outside the tabulated range").count(),
        1,
        "{error}"
    );
    // The header and the equilibrium were printed before the first step.
    assert!(
        stdout_of(&a).contains("front: travel 0.000 mm"),
        "{}",
        stdout_of(&a)
    );
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}

/// A linear run (the default dynamics) whose coupled axle gives a free
/// length and stops: they act only with dynamics = "nonlinear", so the run
/// warns (stderr, `warning: FILE: ...`), naming them; its damper curve
/// enters only as its slope at rest, (1300 + 3900) / 2 = 2600 N s/m (the
/// file's curve: -390 N at -0.1 m/s, 130 N at 0.1 m/s), also warned. The
/// run itself succeeds.
#[test]
fn a_linear_run_warns_of_the_keys_only_a_nonlinear_run_uses() {
    let dir = temp_dir();
    let path = "tests/data/scenarios/nl_linear_with_nonlinear_keys.toml";
    let a = ridesim()
        .args(["run", path, "--quiet", "--out"])
        .arg(dir.path().join("out"))
        .assert()
        .success();
    let stderr = stderr_of(&a);
    let warnings: Vec<&str> = stderr
        .lines()
        .filter(|l| l.starts_with(&format!("warning: {path}: the front axle's")))
        .collect();
    assert_eq!(warnings.len(), 2, "{stderr}");
    for key in [
        "spring_free_length_mm",
        "bump_stop_length_mm and bump_stop_curve",
        "rebound_stop_length_mm and rebound_stop_curve",
        "act only with dynamics = \"nonlinear\"",
    ] {
        assert!(warnings[0].contains(key), "{key}: {}", warnings[0]);
    }
    assert!(
        warnings[1].contains(
            "damper_curve enters this linear run only as its slope at rest, 2600.0 N s/m"
        ),
        "{}",
        warnings[1]
    );
    assert!(!stdout_of(&a).contains("static equilibrium"));
}
