//! The MacPherson strut through the `ridesim` binary: its outputs, its bad
//! inputs (one clear line, nothing written), and the comparison with
//! paper-original that docs/kinematics.md gives as commands.

mod common;

use std::collections::BTreeMap;
use std::path::Path;

use common::{fails_writing_nothing, read_csv, ridesim, temp_dir};

const STRUT: &str = "scenarios/designs/macpherson-front.toml";

/// A double wishbone's bump.csv header (unchanged by the strut), then the
/// strut's own four columns.
const DOUBLE_WISHBONE_BUMP: &str = "travel_mm,wheel_center_travel_mm,camber_deg,toe_deg,caster_deg,kpi_deg,scrub_radius_mm,caster_offset_mm,mechanical_trail_mm,half_track_change_mm,wheelbase_change_mm,roll_center_height_ground_mm,roll_center_height_body_mm,spring_travel_mm,motion_ratio";

#[test]
fn a_strut_writes_every_column_and_the_strut_columns() {
    let dir = temp_dir();
    let out = dir.path().join("k");
    ridesim()
        .args(["kinematics", STRUT, "--out"])
        .arg(&out)
        .assert()
        .success();
    let (header, rows) = read_csv(&out.join("bump.csv"));
    assert_eq!(
        header.join(","),
        format!("{DOUBLE_WISHBONE_BUMP},strut_length_mm,strut_travel_mm,strut_motion_ratio,strut_inclination_deg")
    );
    assert_eq!(rows.len(), 61);
    assert!(rows
        .iter()
        .all(|r| r.len() == 19 && r.iter().all(|c| !c.is_empty())));
    // At travel 0: CHECK-VALUES' strut length 334.984 mm, inclination
    // 9.462 deg, travel 0; the spring's MR 0.94404.
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let at0 = &rows[30];
    let v = |name: &str| at0[col(name)].parse::<f64>().unwrap();
    assert_eq!(at0[0], "0");
    assert!((v("strut_length_mm") - 334.984).abs() < 5e-4);
    assert!((v("strut_inclination_deg") - 9.462).abs() < 5e-4);
    assert_eq!(v("strut_travel_mm"), 0.0);
    assert!((v("motion_ratio") - 0.94404).abs() < 5e-6);
    let (steer_header, steer_rows) = read_csv(&out.join("steer.csv"));
    assert_eq!(
        steer_header.join(","),
        "rack_mm,toe_right_deg,toe_left_deg,camber_right_deg,camber_left_deg,\
         steer_mean_deg,ackermann_pct,ackermann_lotus_pct,steering_ratio,turning_radius_lotus_mm"
    );
    assert_eq!(steer_rows.len(), 25);
    // The strut's summary and roll sweep are written as the wishbone's are.
    for csv in ["summary.csv", "roll.csv"] {
        assert!(out.join(csv).is_file(), "{csv}");
    }
    for png in [
        "camber.png",
        "toe.png",
        "linkage.png",
        "steer.png",
        "roll.png",
    ] {
        let bytes = std::fs::read(out.join(png)).unwrap();
        assert_eq!(&bytes[1..4], b"PNG", "{png}");
    }
}

/// Runs `args` with `--out`, expects failure with every `needles` on one
/// line of stderr, and no output folder.
fn fails_in_one_line(args: &[&str], needles: &[&str]) {
    let stderr = fails_writing_nothing(args, needles);
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    assert!(stderr.starts_with("error: "), "{stderr}");
}

#[test]
fn bad_strut_inputs_give_one_clear_line_and_write_nothing() {
    let d = |f: &str| format!("tests/data/designs/{f}.toml");
    let cases: [(&str, &[&str]); 6] = [
        (
            "strut_missing_key",
            &[
                "strut_missing_key.toml",
                "hardpoints.strut_lower_mount",
                "missing",
                "every MacPherson strut design gives",
            ],
        ),
        (
            "strut_extra_key",
            &[
                "strut_extra_key.toml",
                "hardpoints.upper_ball_joint",
                "a double wishbone key",
                "declares suspension = \"macpherson\"",
            ],
        ),
        (
            "strut_key_in_double_wishbone",
            &[
                "strut_key_in_double_wishbone.toml",
                "hardpoints.strut_top_mount",
                "a MacPherson strut key",
                "declares suspension = \"double-wishbone\"",
            ],
        ),
        (
            "strut_spring_arm",
            &["strut_spring_arm.toml", "spring.arm", "no [spring] table"],
        ),
        (
            "strut_top_below_ball_joint",
            &[
                "strut_top_below_ball_joint.toml",
                "strut_top_mount",
                "a point above lower_ball_joint",
            ],
        ),
        // A 20 mm tie rod reaches its dead centre in bump: the travel where
        // it fails and the last one that assembled are named.
        (
            "strut_short_tie_rod",
            &[
                "strut_short_tie_rod.toml",
                "cannot assemble at travel 25 mm",
                "last assembled at travel 24 mm",
                "the tie rod cannot reach",
            ],
        ),
    ];
    for (file, needles) in cases {
        fails_in_one_line(&["kinematics", &d(file)], needles);
    }
    // A rack the shipped strut's tie rod cannot follow.
    fails_in_one_line(
        &["kinematics", STRUT, "--steer=-150:150:5"],
        &["steer sweep", "rack -115 mm", "the tie rod cannot reach"],
    );
    // The paper car's stops (coil-over lengths 335 and 412 mm) with the
    // strut swapped in: its spring (210.5 mm at design, 59-347 mm over
    // +-150 mm of travel) cannot reach the rebound stop's 412 mm.
    fails_in_one_line(
        &[
            "run",
            "scenarios/paper-coil-nonlinear.toml",
            "--front-design",
            STRUT,
        ],
        &[
            "rebound_stop_length_mm = 412",
            "a coil-over length within the table's",
            "macpherson-front.toml",
        ],
    );
}

/// One summary.csv row per speed, by column.
fn summary(path: &Path) -> Vec<BTreeMap<String, String>> {
    let (header, rows) = read_csv(path);
    rows.into_iter()
        .map(|r| header.iter().cloned().zip(r).collect())
        .collect()
}

/// docs/kinematics.md "The MacPherson strut against paper-original": the
/// commands given there, and what the page reports from them.
#[test]
fn the_documented_comparison_with_paper_original() {
    let dir = temp_dir();
    let compare = dir.path().join("compare-macpherson");
    ridesim()
        .args([
            "compare",
            "scenarios/designs/paper-original.toml",
            STRUT,
            "--bump=-60:60:1",
            "--out",
        ])
        .arg(&compare)
        .assert()
        .success();
    let (_, rows) = read_csv(&compare.join("compare.csv"));
    // Each design its own quantities: 14 of a double wishbone, 18 of a strut.
    let count = |d: &str| rows.iter().filter(|r| r[0] == d).count();
    assert_eq!(
        (count("paper-original"), count("macpherson-front")),
        (14, 18)
    );
    let range = |d: &str, q: &str| {
        rows.iter()
            .find(|r| r[0] == d && r[1] == q)
            .map(|r| r[5].parse::<f64>().unwrap())
            .unwrap()
    };
    // Over +-60 mm: toe 2.43 deg against the strut's 0.30, camber 1.83
    // against 2.47 deg.
    assert!(range("macpherson-front", "toe_deg") < 0.2 * range("paper-original", "toe_deg"));
    assert!(range("macpherson-front", "camber_deg") > range("paper-original", "camber_deg"));

    let mut rides = Vec::new();
    for (scenario, name) in [
        ("scenarios/paper-coil-nonlinear.toml", "ride-paper-original"),
        ("scenarios/macpherson-nonlinear.toml", "ride-macpherson"),
    ] {
        let out = dir.path().join(name);
        ridesim()
            .args(["run", scenario, "--quiet", "--out"])
            .arg(&out)
            .assert()
            .success();
        rides.push(summary(&out.join("summary.csv")));
    }
    let (paper, strut) = (&rides[0], &rides[1]);
    let f = |row: &BTreeMap<String, String>, k: &str| row[k].parse::<f64>().unwrap();
    for (p, s) in paper.iter().zip(strut) {
        assert_eq!(p["speed_kmh"], s["speed_kmh"]);
        // The same coil-over at the wheel (16000 N/m, 1443 N s/m at the
        // design position): the ride within 0.5 % (measured 0.2 %), the
        // front travel within 2 % (measured 0.8 / 1.2 %: the strut's MR
        // changes faster with travel).
        for (k, tol) in [
            ("wk_rms_body_accel_m_s2", 0.005),
            ("rms_body_accel_m_s2", 0.005),
            ("rms_travel_front_m", 0.02),
        ] {
            let (a, b) = (f(p, k), f(s, k));
            assert!((a - b).abs() < tol * a, "{k}: {a} vs {b}");
        }
        // The alignment in ride differs: a tenth of the toe change, more
        // camber change (the strut's camber gain is larger).
        let toe = (
            f(p, "rms_toe_change_front_deg"),
            f(s, "rms_toe_change_front_deg"),
        );
        assert!(toe.1 < 0.15 * toe.0, "toe {toe:?}");
        let camber = (
            f(p, "rms_camber_change_front_deg"),
            f(s, "rms_camber_change_front_deg"),
        );
        assert!(camber.1 > 1.05 * camber.0, "camber {camber:?}");
        eprintln!(
            "{} km/h: Wk {:.3} / {:.3} m/s^2, travel {:.2} / {:.2} mm, toe {:.3} / {:.3} deg rms, camber {:.3} / {:.3} deg rms",
            p["speed_kmh"],
            f(p, "wk_rms_body_accel_m_s2"),
            f(s, "wk_rms_body_accel_m_s2"),
            1e3 * f(p, "rms_travel_front_m"),
            1e3 * f(s, "rms_travel_front_m"),
            toe.0,
            toe.1,
            camber.0,
            camber.1
        );
    }
}
