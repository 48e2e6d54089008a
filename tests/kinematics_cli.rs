//! The `ridesim kinematics` and `ridesim compare` binaries on the shipped
//! designs and on broken ones (tests/data/designs/).

mod common;

use common::{fails_writing_nothing, project_dir, read_csv, ridesim, temp_dir};

const BUMP_HEADER: &str = "travel_mm,wheel_center_travel_mm,camber_deg,toe_deg,caster_deg,kpi_deg,scrub_radius_mm,caster_offset_mm,mechanical_trail_mm,half_track_change_mm,wheelbase_change_mm,roll_center_height_ground_mm,roll_center_height_body_mm,spring_travel_mm,motion_ratio";

#[test]
fn paper_designs_write_csvs_pngs_and_a_table() {
    for name in ["paper-original", "paper-optimized"] {
        let dir = temp_dir();
        let out = dir.path().join("k");
        let res = ridesim()
            .args([
                "kinematics",
                &format!("scenarios/designs/{name}.toml"),
                "--out",
            ])
            .arg(&out)
            .assert()
            .success();
        let stdout = String::from_utf8(res.get_output().stdout.clone()).unwrap();
        for col in [
            "camber_deg",
            "toe_deg",
            "caster_deg",
            "kpi_deg",
            "range",
            "static",
        ] {
            assert!(stdout.contains(col), "{stdout}");
        }
        let (header, rows) = read_csv(&out.join("bump.csv"));
        assert_eq!(header.join(","), BUMP_HEADER);
        // -30..30 step 1: 61 rows, travel 0 at row 30 with zero camber
        // and toe (J is straight inboard of H).
        assert_eq!(rows.len(), 61);
        assert_eq!(rows[0][0], "-30");
        assert_eq!(rows[30][0], "0");
        assert!(rows[30][2].parse::<f64>().unwrap().abs() < 1e-9);
        assert!(rows[30][3].parse::<f64>().unwrap().abs() < 1e-9);
        assert!(rows.iter().all(|r| r.len() == 15 && !r[14].is_empty()));
        let (header, rows) = read_csv(&out.join("steer.csv"));
        assert_eq!(
            header.join(","),
            "rack_mm,toe_right_deg,toe_left_deg,camber_right_deg,camber_left_deg,\
             steer_mean_deg,ackermann_pct,ackermann_lotus_pct,steering_ratio,turning_radius_lotus_mm"
        );
        // -30..30 step 2.5: 25 rows; the mirror image gives
        // toe_left(r) = toe_right(-r).
        assert_eq!(rows.len(), 25);
        for (a, b) in rows.iter().zip(rows.iter().rev()) {
            assert_eq!(a[2], b[1]);
            assert_eq!(a[4], b[3]);
        }
        for png in [
            "camber.png",
            "toe.png",
            "caster.png",
            "kpi.png",
            "roll_center.png",
            "half_track.png",
            "steer.png",
            "linkage.png",
            "roll.png",
        ] {
            let bytes = std::fs::read(out.join(png)).unwrap();
            assert_eq!(&bytes[1..4], b"PNG", "{png}");
        }
        // Nothing but the outputs (summary.csv, roll.csv and roll.png of
        // the suspension summary among them) and the folder's
        // provenance.toml (no temp files left).
        assert!(out.join("summary.csv").is_file() && out.join("roll.csv").is_file());
        assert_eq!(std::fs::read_dir(&out).unwrap().count(), 14);
        assert!(out.join("provenance.toml").is_file());
    }
}

#[test]
fn custom_sweeps_and_the_default_folder_name() {
    let dir = temp_dir();
    let root = project_dir();
    ridesim()
        .current_dir(dir.path())
        .args(["kinematics"])
        .arg(root.join("scenarios/designs/paper-original.toml"))
        .args(["--bump", "-10:20:5", "--steer=-5:5:5"])
        .assert()
        .success();
    let out = dir.path().join("results/kinematics/paper-original");
    assert_eq!(read_csv(&out.join("bump.csv")).1.len(), 7);
    assert_eq!(read_csv(&out.join("steer.csv")).1.len(), 3);
}

#[test]
fn rear_axle_skips_the_steer_sweep_with_a_note() {
    let dir = temp_dir();
    let res = ridesim()
        .args(["kinematics", "tests/data/designs/rear.toml", "--out"])
        .arg(dir.path())
        .assert()
        .success();
    let stdout = String::from_utf8(res.get_output().stdout.clone()).unwrap();
    assert!(stdout.contains("no steer sweep"), "{stdout}");
    assert!(dir.path().join("bump.csv").exists());
    assert!(!dir.path().join("steer.csv").exists());
    assert!(!dir.path().join("steer.png").exists());
}

#[test]
fn design_without_spring_leaves_spring_columns_empty() {
    let dir = temp_dir();
    ridesim()
        .args(["kinematics", "tests/data/designs/no_spring.toml", "--out"])
        .arg(dir.path())
        .assert()
        .success();
    let (_, rows) = read_csv(&dir.path().join("bump.csv"));
    assert!(rows.iter().all(|r| r[13].is_empty() && r[14].is_empty()));
}

#[test]
fn broken_designs_fail_with_file_key_and_expectation() {
    let d = |f: &str| format!("tests/data/designs/{f}.toml");
    let cases: [(&str, &[&str]); 10] = [
        (
            "unknown_key",
            &["unknown_key.toml", "upper_strut_mount", "unknown field"],
        ),
        (
            "missing_key",
            &["missing_key.toml", "tie_rod_inner", "missing"],
        ),
        (
            "two_numbers",
            &[
                "two_numbers.toml",
                "hardpoints.wheel_center",
                "three finite numbers",
            ],
        ),
        (
            "nan_point",
            &[
                "nan_point.toml",
                "hardpoints.upper_ball_joint",
                "NaN",
                "three finite numbers",
            ],
        ),
        (
            "text_point",
            &["text_point.toml", "string", "line 8", "lower_ball_joint"],
        ),
        (
            "coincident_pivots",
            &[
                "coincident_pivots.toml",
                "lower_rear_pivot",
                "coincides with lower_front_pivot",
            ],
        ),
        (
            "zero_upper_axis",
            &["zero_upper_axis.toml", "upper_rear_pivot", "zero length"],
        ),
        (
            "bad_axle",
            &["bad_axle.toml", "axle", "middle", "\"front\" or \"rear\""],
        ),
        // A 15 mm tie rod cannot follow the steering arm far: the error names
        // the travel where it fails.
        (
            "short_tie_rod",
            &[
                "short_tie_rod.toml",
                "tie rod cannot reach",
                "at travel 18 mm",
            ],
        ),
        ("does_not_exist", &["does_not_exist.toml", "cannot read"]),
    ];
    for (file, needles) in cases {
        fails_writing_nothing(&["kinematics", &d(file)], needles);
    }
}

#[test]
fn bad_sweeps_and_lock_up_fail_without_output() {
    let paper = "scenarios/designs/paper-original.toml";
    fails_writing_nothing(
        &["kinematics", paper, "--bump", "0:30:0"],
        &["--bump", "step 0 mm", "> 0"],
    );
    fails_writing_nothing(&["kinematics", paper, "--bump", "30:-30:1"], &["MIN < MAX"]);
    fails_writing_nothing(&["kinematics", paper, "--steer", "0:nan:1"], &["finite"]);
    fails_writing_nothing(
        &["kinematics", paper, "--bump", "-30:30"],
        &["MIN:MAX:STEP"],
    );
    // Part-way lock-up and a rack the tie rod cannot follow: the failing
    // value and the last one that assembled are named.
    fails_writing_nothing(
        &["kinematics", paper, "--bump=-30:800:10"],
        &[
            "paper-original.toml",
            "cannot assemble at travel",
            "last assembled at travel",
        ],
    );
    fails_writing_nothing(
        &["kinematics", paper, "--steer", "-200:200:10"],
        &["steer sweep", "rack 70 mm", "tie rod cannot reach"],
    );
    fails_writing_nothing(
        &["compare", paper, "tests/data/designs/nan_point.toml"],
        &["nan_point.toml", "upper_ball_joint"],
    );
}

#[test]
fn compare_writes_csv_overlays_and_ranges() {
    let dir = temp_dir();
    let res = ridesim()
        .args([
            "compare",
            "scenarios/designs/paper-original.toml",
            "scenarios/designs/paper-optimized.toml",
            "--out",
        ])
        .arg(dir.path())
        .assert()
        .success();
    let stdout = String::from_utf8(res.get_output().stdout.clone()).unwrap();
    assert!(stdout.contains("paper-original") && stdout.contains("paper-optimized"));
    let (header, rows) = read_csv(&dir.path().join("compare.csv"));
    assert_eq!(header.join(","), "design,quantity,static,min,max,range");
    assert_eq!(rows.len(), 2 * 14);
    // Every compare row of paper-original against the raw samples of the
    // kinematics command's bump.csv (same design, same default sweep):
    // static = the sample at travel 0 (row 30), min and max of the column,
    // range = max - min (the convention's definition), for all 14 quantities.
    let k = dir.path().join("k");
    ridesim()
        .args([
            "kinematics",
            "scenarios/designs/paper-original.toml",
            "--out",
        ])
        .arg(&k)
        .assert()
        .success();
    let (bump_header, bump) = read_csv(&k.join("bump.csv"));
    let original: Vec<&Vec<String>> = rows.iter().filter(|r| r[0] == "paper-original").collect();
    assert_eq!(original.len(), 14);
    for row in original {
        let column = bump_header
            .iter()
            .position(|h| *h == row[1])
            .unwrap_or_else(|| panic!("{} is a bump.csv column", row[1]));
        let samples: Vec<f64> = bump.iter().map(|r| r[column].parse().unwrap()).collect();
        let min = samples.iter().copied().fold(f64::INFINITY, f64::min);
        let max = samples.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let value = |i: usize| row[i].parse::<f64>().unwrap();
        assert_eq!(value(2), samples[30], "{} static", row[1]);
        assert_eq!((value(3), value(4)), (min, max), "{} min, max", row[1]);
        assert_eq!(value(5), max - min, "{} range", row[1]);
    }
    for png in ["camber.png", "toe.png"] {
        assert!(dir.path().join(png).exists());
    }
    // One design is not a comparison.
    ridesim()
        .args(["compare", "scenarios/designs/paper-original.toml"])
        .assert()
        .failure();
}

#[test]
fn compare_labels_designs_of_the_same_name_by_their_file() {
    // Two files holding designs both named `paper-original`: each is
    // labelled "name (path)" in compare.csv and the table, so 2 x 14 rows
    // under 2 distinct labels.
    let dir = temp_dir();
    let original = "scenarios/designs/paper-original.toml";
    let copy = dir.path().join("copy.toml");
    std::fs::copy(original, &copy).unwrap();
    let out = dir.path().join("out");
    let res = ridesim()
        .args(["compare", original])
        .arg(&copy)
        .arg("--out")
        .arg(&out)
        .assert()
        .success();
    let stdout = String::from_utf8(res.get_output().stdout.clone()).unwrap();
    let first = format!("paper-original ({original})");
    let second = format!("paper-original ({})", copy.display());
    assert!(
        stdout.contains(&first) && stdout.contains(&second),
        "{stdout}"
    );
    let (_, rows) = read_csv(&out.join("compare.csv"));
    assert_eq!(rows.len(), 2 * 14);
    assert_eq!(rows.iter().filter(|r| r[0] == first).count(), 14);
    assert_eq!(rows.iter().filter(|r| r[0] == second).count(), 14);
    // Distinct names keep their plain names.
    let plain = dir.path().join("plain");
    ridesim()
        .args([
            "compare",
            original,
            "scenarios/designs/paper-optimized.toml",
        ])
        .arg("--out")
        .arg(&plain)
        .assert()
        .success();
    let (_, rows) = read_csv(&plain.join("compare.csv"));
    assert!(rows
        .iter()
        .all(|r| r[0] == "paper-original" || r[0] == "paper-optimized"));
}

/// A design name becomes the output folder and is drawn in chart titles:
/// a character outside the embedded font (drawn as a box) or a path
/// separator is refused, naming the key (issue: names rendered as boxes).
#[test]
fn design_names_outside_the_font_or_folder_rules_are_refused() {
    let original =
        std::fs::read_to_string(project_dir().join("scenarios/designs/paper-original.toml"))
            .unwrap();
    let dir = temp_dir();
    for bad in ["Ω-design", "front left", "../escape"] {
        let text = original.replace("name = \"paper-original\"", &format!("name = {:?}", bad));
        assert_ne!(text, original, "the name line was replaced");
        let path = dir.path().join("bad_name.toml");
        std::fs::write(&path, text).unwrap();
        fails_writing_nothing(
            &["kinematics", path.to_str().unwrap()],
            &["bad_name.toml", "name", "a folder-safe name"],
        );
    }
}
