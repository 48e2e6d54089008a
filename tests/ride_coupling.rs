//! The ride model coupled to the kinematics: an axle's wheel rates from a
//! design's motion ratio and its coil-over's own rates (k_w = k_coil MR^2 +
//! F_s0 dMR/ds, c_w = c_damper MR^2), `ridesim run --front-design`, scenarios/paper-coil.toml
//! reproducing scenarios/paper.toml, and broken couplings failing clearly
//! with nothing written.

use ridesim::simulate::RideSetup;
use std::path::{Path, PathBuf};

use assert_cmd::Command;
use ridesim::config::design::load_design;
use ridesim::config::scenario::{load_scenario, load_scenario_with, DesignOverrides};
use ridesim::kinematics::Linkage;
use ridesim::vehicle::Vehicle;

fn manifest() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn ridesim() -> Command {
    let mut c = Command::cargo_bin("ridesim").unwrap();
    c.current_dir(manifest());
    c
}

const ORIGINAL: &str = "scenarios/designs/paper-original.toml";
const OPTIMIZED: &str = "scenarios/designs/paper-optimized.toml";
const COIL: &str = "scenarios/paper-coil.toml";
const STRUT: &str = "scenarios/designs/macpherson-front.toml";

/// The paper-coil scenario with the front design replaced by `design`.
fn coil_scenario(design: Option<&str>) -> RideSetup {
    let overrides = DesignOverrides {
        front: design.map(|d| manifest().join(d)),
        rear: None,
    };
    load_scenario_with(&manifest().join(COIL), &overrides).unwrap()
}

fn front_rates(s: &RideSetup) -> (f64, f64) {
    let Vehicle::Half(h) = &s.vehicle else {
        panic!("half car expected")
    };
    (h.front.spring_rate_n_per_m, h.front.damping_n_s_per_m)
}

/// dL/d(travel) at the design position by a central difference of the
/// spring length over +-0.01 mm of travel (error O(h^2), far below 1e-7).
fn spring_length_rate(design_file: &str) -> f64 {
    let design = load_design(manifest().join(design_file)).unwrap();
    let linkage = Linkage::new(&design).unwrap();
    let h = 0.01;
    let length = |t: f64| {
        let s = linkage.solve(t, 0.0).unwrap();
        linkage.bump_point(&s).spring_travel_mm.unwrap()
    };
    (length(h) - length(-h)) / (2.0 * h)
}

/// dMR/d(travel) at the design position (per m) from the second central
/// difference of the spring length over +-1 mm: MR = -dL/dt, so dMR/dt =
/// -(L(h) - 2 L(0) + L(-h)) / h^2 (error h^2/12 times the fourth derivative of L, ~6e-5 relative).
fn motion_ratio_slope_per_m(design_file: &str) -> f64 {
    let design = load_design(manifest().join(design_file)).unwrap();
    let linkage = Linkage::new(&design).unwrap();
    let length = |t: f64| {
        let s = linkage.solve(t, 0.0).unwrap();
        linkage.bump_point(&s).spring_travel_mm.unwrap()
    };
    -(length(1.0) - 2.0 * length(0.0) + length(-1.0)) * 1e3
}

/// The paper half car's front static sprung load W = M g b / (a + b) (N).
const FRONT_LOAD_N: f64 = 480.0 * 9.80665 * 1.3 / 2.5;

/// The full wheel rate of CONVENTIONS §7 from the finite differences:
/// k_coil (dL/dt)^2 + (W / MR) dMR/dt.
fn full_wheel_rate(k_coil: f64, design: &str) -> f64 {
    let dl = spring_length_rate(design);
    k_coil * dl * dl + FRONT_LOAD_N / (-dl) * motion_ratio_slope_per_m(design)
}

/// summary.csv as (header, rows of fields).
fn summary(dir: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(dir.join("summary.csv")).unwrap();
    let mut lines = text.lines();
    let split = |l: &str| l.split(',').map(str::to_string).collect::<Vec<_>>();
    let header = split(lines.next().unwrap());
    (header, lines.map(split).collect())
}

fn column(header: &[String], rows: &[Vec<String>], name: &str) -> Vec<String> {
    let i = header.iter().position(|h| h == name).unwrap();
    rows.iter().map(|r| r[i].clone()).collect()
}

/// Virtual work: a spring force F_s = k_coil (L0 - L) and the wheel force
/// F_w do the same work, F_w dt = F_s (-dL), so F_w = MR F_s and k_w =
/// dF_w/dt at t = 0 = k_coil (dL/dt)^2 + F_s0 dMR/dt, F_s0 = W / MR (the
/// damper: c_damper (dL/dt)^2). The scenario's wheel rates must equal
/// that, for both shipped double wishbones and the shipped MacPherson
/// strut (CONVENTIONS §10: its spring through its seats), each through
/// paper-coil.toml's coil-over (1e-6: the second difference's error on
/// the geometric term, 145 N/m of a double wishbone, 1.7 kN/m of the strut).
#[test]
fn wheel_rates_equal_finite_difference_virtual_work() {
    let s = coil_scenario(None);
    let coil = s.front_design.as_ref().unwrap().coil;
    for design in [ORIGINAL, OPTIMIZED, STRUT] {
        let s = coil_scenario(Some(design));
        let (k, c) = front_rates(&s);
        let dl = spring_length_rate(design);
        let k_fd = full_wheel_rate(coil.coil_spring_rate_n_per_m, design);
        let c_fd = coil.damper_rate_n_s_per_m * dl * dl;
        assert!((k / k_fd - 1.0).abs() < 1e-6, "{design}: k {k} vs {k_fd}");
        assert!((c / c_fd - 1.0).abs() < 1e-7, "{design}: c {c} vs {c_fd}");
        let d = s.front_design.as_ref().unwrap();
        assert!((d.rates.motion_ratio + dl).abs() < 1e-7, "MR = -dL/dt");
    }
}

/// paper-coil.toml's coil-over rates are (16000 - 145.475) / MR0^2 and
/// 1400 / MR0^2 (CHECK-VALUES: k_coil = 28557.65 N/m): with the original
/// design they give Table 4's wheel rates, and the rear axle keeps its
/// direct 16000 N/m, 1400 N s/m.
#[test]
fn paper_coil_with_the_original_design_gives_table_4_wheel_rates() {
    let s = coil_scenario(None);
    let (k, c) = front_rates(&s);
    assert!((k / 16000.0 - 1.0).abs() < 1e-6, "{k}");
    assert!((c / 1400.0 - 1.0).abs() < 1e-6, "{c}");
    let d = s.front_design.as_ref().unwrap();
    let mr0 = d.rates.motion_ratio;
    assert!((mr0 - 0.7451011959).abs() < 1e-9, "{mr0}");
    assert!((d.coil.coil_spring_rate_n_per_m - 28557.65).abs() < 0.02);
    assert!((d.rates.geometric_stiffness_n_per_m - 145.48).abs() < 0.01);
    assert!(s.rear_design.is_none());
    let Vehicle::Half(h) = &s.vehicle else {
        panic!()
    };
    assert_eq!(h.rear.spring_rate_n_per_m, 16000.0);
    assert_eq!(h.rear.damping_n_s_per_m, 1400.0);
    let paper = load_scenario(&manifest().join("scenarios/paper.toml")).unwrap();
    let Vehicle::Half(p) = &paper.vehicle else {
        panic!()
    };
    assert_eq!(p.rear, h.rear);
    assert_eq!(p.sprung_mass_kg, h.sprung_mass_kg);
    assert_eq!(p.pitch_inertia_kg_m2, h.pitch_inertia_kg_m2);
}

/// Same seed, same wheel rates: every numeric summary.csv column of
/// paper-coil.toml equals paper.toml's to 1e-9 relative; the design
/// columns are appended after the existing ones.
#[test]
fn paper_coil_run_reproduces_paper_run() {
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("paper"), tmp.path().join("coil"));
    ridesim()
        .args(["run", "scenarios/paper.toml", "--quiet", "--out"])
        .arg(&a)
        .assert()
        .success();
    let out = ridesim()
        .args(["run", COIL, "--quiet", "--out"])
        .arg(&b)
        .assert()
        .success();
    let stdout = String::from_utf8(out.get_output().stdout.clone()).unwrap();
    assert!(
        stdout.contains(&format!("front: design {ORIGINAL} (paper-original)"))
            && stdout.contains("wheel rate 16000.0 N/m, damping 1400.0 N s/m"),
        "{stdout}"
    );
    let (ha, ra) = summary(&a);
    let (hb, rb) = summary(&b);
    assert_eq!(hb[..ha.len()], ha[..], "existing columns first, in order");
    assert_eq!(
        hb[ha.len()..],
        [
            "front_design",
            "front_wheel_rate_n_per_m",
            "front_wheel_damping_n_s_per_m",
            "rear_design",
            "rear_wheel_rate_n_per_m",
            "rear_wheel_damping_n_s_per_m"
        ]
    );
    assert_eq!(ra.len(), 2);
    for (x, y) in ra.iter().zip(&rb) {
        for (i, name) in ha.iter().enumerate() {
            match (x[i].parse::<f64>(), y[i].parse::<f64>()) {
                (Ok(u), Ok(v)) => assert!(
                    (u - v).abs() <= 1e-9 * u.abs().max(v.abs()),
                    "{name}: {u} vs {v}"
                ),
                _ => assert_eq!(x[i], y[i], "{name}"),
            }
        }
    }
    assert_eq!(column(&hb, &rb, "front_design"), [ORIGINAL, ORIGINAL]);
    assert_eq!(column(&hb, &rb, "rear_design"), ["", ""]);
    for name in ["front_wheel_rate_n_per_m", "rear_wheel_rate_n_per_m"] {
        for v in column(&hb, &rb, name) {
            assert!((v.parse::<f64>().unwrap() / 16000.0 - 1.0).abs() < 1e-6);
        }
    }
}

/// `--front-design`: the same coil-over on another design, so the front
/// wheel damping is c_damper MR^2 and the wheel rate the design's full
/// rate k_coil MR^2 + F_s0 dMR/ds (MR = -dL/dt and dMR/dt from the finite
/// differences); with I = M a b (dynamic index 1) the rear axle is
/// decoupled from the front, so the rear travel stays the same.
/// paper-optimized (MR 0.7315 < 0.7451) gives a softer front; the
/// MacPherson strut (CONVENTIONS §10, its spring through its seats, MR0
/// 0.944) a stiffer one (docs/kinematics.md: 27164 N/m, 2247 N s/m).
#[test]
fn front_design_option_gives_the_design_its_full_wheel_rate() {
    let tmp = tempfile::tempdir().unwrap();
    let run = |front: Option<&str>, name: &str| {
        let out = tmp.path().join(name);
        let mut args = vec!["run", COIL, "--quiet"];
        if let Some(d) = front {
            args.extend(["--front-design", d]);
        }
        let res = ridesim()
            .args(&args)
            .arg("--out")
            .arg(&out)
            .assert()
            .success();
        let stdout = String::from_utf8(res.get_output().stdout.clone()).unwrap();
        let (header, rows) = summary(&out);
        (stdout, header, rows)
    };
    let num = |h: &[String], r: &[Vec<String>], n: &str| -> Vec<f64> {
        column(h, r, n).iter().map(|v| v.parse().unwrap()).collect()
    };
    let (_, ha, ra) = run(None, "orig");
    let coil = coil_scenario(None).front_design.unwrap().coil;
    for (design, name, softer) in [
        (OPTIMIZED, "paper-optimized", true),
        (STRUT, "macpherson-front", false),
    ] {
        let (stdout, hb, rb) = run(Some(design), name);
        assert!(
            stdout.contains(&format!("front: design {design} ({name})")),
            "{stdout}"
        );
        assert_eq!(ha, hb);
        assert_eq!(column(&hb, &rb, "front_design"), [design, design]);
        let dl = spring_length_rate(design);
        let c_fd = coil.damper_rate_n_s_per_m * dl * dl;
        let k_fd = full_wheel_rate(coil.coil_spring_rate_n_per_m, design);
        for (k, c) in num(&hb, &rb, "front_wheel_rate_n_per_m").iter().zip(num(
            &hb,
            &rb,
            "front_wheel_damping_n_s_per_m",
        )) {
            assert!((k / k_fd - 1.0).abs() < 1e-6, "{name} rate: {k} vs {k_fd}");
            assert!(
                (c / c_fd - 1.0).abs() < 1e-7,
                "{name} damping: {c} vs {c_fd}"
            );
        }
        let (fa, fb) = (
            num(&ha, &ra, "rms_travel_front_m"),
            num(&hb, &rb, "rms_travel_front_m"),
        );
        if softer {
            // MR ratio^2 0.95-0.97: a softer front travels more.
            let ratio = (dl / spring_length_rate(ORIGINAL)).powi(2);
            assert!(ratio < 0.97 && ratio > 0.95, "{ratio}");
            assert!(fb[0] > fa[0] * 1.01, "softer front travels more");
        } else {
            assert!((k_fd - 27164.0).abs() < 0.5 && (c_fd - 2247.0).abs() < 0.5);
            assert!(
                fb[0] < fa[0],
                "a stiffer front travels less: {fb:?} vs {fa:?}"
            );
        }
        let (ta, tb) = (
            num(&ha, &ra, "rms_travel_rear_m"),
            num(&hb, &rb, "rms_travel_rear_m"),
        );
        for (x, y) in ta.iter().zip(&tb) {
            assert!((x - y).abs() <= 1e-9 * x, "{name} rear travel {x} vs {y}");
        }
    }
}

/// A broken coupling exits non-zero with the file, the key, the value and
/// what is expected, and writes nothing.
fn fails(args: &[&str], expect: &[&str]) {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let assert = ridesim()
        .args(["run", "--quiet"])
        .args(args)
        .arg("--out")
        .arg(&out)
        .assert()
        .failure()
        .code(1);
    let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
    for e in expect {
        assert!(stderr.contains(e), "{args:?}: expected {e:?} in\n{stderr}");
    }
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(!out.exists(), "{args:?}: nothing may be written");
}

#[test]
fn broken_couplings_fail_with_file_key_value_and_write_nothing() {
    let data = "tests/data/scenarios/";
    fails(
        &[&format!("{data}coupled_both_rate_kinds.toml")],
        &[
            "coupled_both_rate_kinds.toml: vehicle.front.design = \"../../../scenarios/designs/paper-original.toml\"",
            "either the wheel rates",
            "not both: vehicle.front.spring_rate_n_per_m is also given",
        ],
    );
    fails(
        &[&format!("{data}coupled_missing_coil_rate.toml")],
        &[
            "coupled_missing_coil_rate.toml: missing key `vehicle.front.coil_spring_rate_n_per_m`",
            "coil spring's own rate",
        ],
    );
    fails(
        &[&format!("{data}coupled_no_spring.toml")],
        &[
            "coupled_no_spring.toml: vehicle.front.design = \"../designs/no_spring.toml\"",
            "expected a design with the coil-over's end points spring_lower and spring_upper",
            "designs/no_spring.toml has no spring",
        ],
    );
    fails(
        &[&format!("{data}coupled_rear_design_on_front.toml")],
        &[
            "vehicle.front.design = \"../designs/rear.toml\"",
            "expected a front-axle design",
            "designs/rear.toml has axle = \"rear\"",
        ],
    );
    // Design-file errors come through with the design file's name.
    fails(
        &[&format!("{data}coupled_bad_design.toml")],
        &[
            "vehicle.front.design = \"../designs/nan_point.toml\"",
            "designs/nan_point.toml: key `hardpoints.upper_ball_joint`",
        ],
    );
    fails(
        &[&format!("{data}coupled_missing_design_file.toml")],
        &["designs/does_not_exist.toml: cannot read design file"],
    );
    // Overrides: only for a design-coupled axle, of the right axle.
    fails(
        &["scenarios/paper.toml", "--front-design", OPTIMIZED],
        &[
            "scenarios/paper.toml: --front-design = \"scenarios/designs/paper-optimized.toml\"",
            "expected a scenario whose front axle is design-coupled",
        ],
    );
    fails(
        &[COIL, "--rear-design", OPTIMIZED],
        &[
            "--rear-design = \"scenarios/designs/paper-optimized.toml\"",
            "rear axle is design-coupled",
        ],
    );
    fails(
        &[COIL, "--front-design", "tests/data/designs/rear.toml"],
        &[
            "paper-coil.toml: --front-design = \"tests/data/designs/rear.toml\"",
            "expected a front-axle design: tests/data/designs/rear.toml has axle = \"rear\"",
        ],
    );
    fails(
        &[COIL, "--front-design", "tests/data/designs/no_spring.toml"],
        &["tests/data/designs/no_spring.toml has no spring"],
    );
    fails(
        &["scenarios/paper-quarter.toml", "--rear-design", OPTIMIZED],
        &["--rear-design", "a quarter car has one axle"],
    );
}
