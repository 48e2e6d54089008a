//! `ridesim optimize` and `ridesim sensitivity` end to end: outputs, bad
//! configurations (clear error, non-zero exit, nothing written), and
//! byte-identical outputs for one and two threads.

use std::path::Path;

use assert_cmd::Command;

const PAPER: &str = "scenarios/designs/paper-original.toml";

fn ridesim() -> Command {
    Command::cargo_bin("ridesim").unwrap()
}

fn stderr_of(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stderr).to_string()
}

#[test]
fn bad_configs_fail_with_file_key_and_value_and_write_nothing() {
    let cases = [
        (
            "unknown_point.toml",
            "variables[0].name",
            "lower_front_pivott",
        ),
        ("unknown_axis.toml", "variables[0].name", "`w` is unknown"),
        ("min_ge_max.toml", "variables[0].min_mm", "-90"),
        ("bits_zero.toml", "variables[0].bits", "= 0"),
        ("bits_too_many.toml", "encoding.bits", "40"),
        ("population_one.toml", "ga.population", "= 1"),
        (
            "unknown_objective.toml",
            "objectives[0].name",
            "toe_variation_deg",
        ),
        ("unknown_key.toml", "populaton", "unknown field"),
        ("not_toml.toml", "not_toml.toml", "TOML"),
    ];
    for command in ["optimize", "sensitivity"] {
        for (file, key, value) in cases {
            let dir = tempfile::tempdir().unwrap();
            let out_dir = dir.path().join("out");
            let config = format!("tests/data/optimize/{file}");
            let out = ridesim()
                .args([command, PAPER, "--config", &config, "--out"])
                .arg(&out_dir)
                .output()
                .unwrap();
            let err = stderr_of(&out);
            assert!(!out.status.success(), "{command} {file}: must fail");
            assert!(
                err.contains(&config),
                "{command} {file}: names the file: {err}"
            );
            assert!(
                err.contains(key) && err.contains(value),
                "{command} {file}: {err}"
            );
            assert!(!err.contains("panicked"), "{err}");
            assert!(!out_dir.exists(), "{command} {file}: nothing written");
        }
    }
}

#[test]
fn bad_command_line_values_fail() {
    for args in [
        vec!["--population", "1"],
        vec!["--generations", "0"],
        vec!["--method", "pso"],
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out = ridesim()
            .args(["optimize", PAPER, "--out"])
            .arg(dir.path().join("o"))
            .args(&args)
            .output()
            .unwrap();
        let err = stderr_of(&out);
        assert!(!out.status.success(), "{args:?}");
        assert!(
            err.contains(args[0].trim_start_matches("--")) || err.contains(args[1]),
            "{args:?}: {err}"
        );
        assert!(!dir.path().join("o").exists());
    }
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn ga_run_writes_its_files_and_the_design_loads_in_kinematics() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("ga");
    let o = ridesim()
        .args([
            "optimize",
            PAPER,
            "--population",
            "24",
            "--generations",
            "12",
            "--seed",
            "3",
            "--quiet",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr_of(&o));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("toe_range_deg") && stdout.contains("paper-optimized"),
        "{stdout}"
    );
    for f in [
        "optimized.toml",
        "convergence.csv",
        "convergence.png",
        "archive.csv",
        "compare.png",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
    assert!(
        !out.join("pareto.csv").exists(),
        "pareto files only for nsga2"
    );
    let conv = read(&out.join("convergence.csv"));
    let mut lines = conv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "generation,unique_evaluations,feasible,best_objective,mean_objective,best_so_far_objective"
    );
    assert!(lines.count() <= 12);
    let archive = read(&out.join("archive.csv"));
    let header = archive.lines().next().unwrap();
    assert!(
        header.starts_with("index,lower_front_pivot_y_mm,"),
        "{header}"
    );
    assert!(header.ends_with("tie_rod_outer_z_mm,toe_range_deg,camber_range_deg,toe_range_deg_normalized,camber_range_deg_normalized,objective"), "{header}");
    // The optimized design is a design file the kinematics command accepts.
    let kin = dir.path().join("kin");
    let k = ridesim()
        .args(["kinematics"])
        .arg(out.join("optimized.toml"))
        .arg("--out")
        .arg(&kin)
        .output()
        .unwrap();
    assert!(k.status.success(), "{}", stderr_of(&k));
    assert!(read(&out.join("optimized.toml")).contains("seed 3"));
}

#[test]
fn nsga2_run_writes_the_pareto_front_and_honours_pick() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("n");
    let o = ridesim()
        .args([
            "optimize",
            PAPER,
            "--method",
            "nsga2",
            "--population",
            "24",
            "--generations",
            "10",
            "--pick",
            "0",
            "--quiet",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr_of(&o));
    let pareto = read(&out.join("pareto.csv"));
    assert!(out.join("pareto.png").exists());
    // Pick 0 = the first row of pareto.csv (least toe range): its variables
    // are the optimized design's.
    let header: Vec<&str> = pareto.lines().next().unwrap().split(',').collect();
    let row0: Vec<&str> = pareto.lines().nth(1).unwrap().split(',').collect();
    assert_eq!(row0[0], "0");
    let col = header
        .iter()
        .position(|h| *h == "tie_rod_outer_z_mm")
        .unwrap();
    let z: f64 = row0[col].parse().unwrap();
    let design = read(&out.join("optimized.toml"));
    let line = design
        .lines()
        .find(|l| l.starts_with("tie_rod_outer "))
        .unwrap();
    assert!(line.contains(&format!("{z}")), "{line} vs {z}");
    assert!(design.contains("Pareto pick 0"));
    // A pick past the front's end is an error naming `pick`, with nothing written.
    let bad = dir.path().join("bad");
    let o = ridesim()
        .args([
            "optimize",
            PAPER,
            "--method",
            "nsga2",
            "--population",
            "8",
            "--generations",
            "2",
            "--pick",
            "500",
            "--out",
        ])
        .arg(&bad)
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(stderr_of(&o).contains("pick = 500"), "{}", stderr_of(&o));
    assert!(!bad.exists());
}

#[test]
fn outputs_are_byte_identical_for_one_and_two_threads() {
    let dir = tempfile::tempdir().unwrap();
    let run = |threads: &str, method: &str| {
        let out = dir.path().join(format!("{method}-{threads}"));
        let o = ridesim()
            .env("RAYON_NUM_THREADS", threads)
            .args([
                "optimize",
                PAPER,
                "--method",
                method,
                "--population",
                "30",
                "--generations",
                "15",
                "--seed",
                "9",
                "--quiet",
                "--out",
            ])
            .arg(&out)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", stderr_of(&o));
        out
    };
    for method in ["ga", "nsga2"] {
        let (a, b) = (run("1", method), run("2", method));
        let mut files = vec![
            "optimized.toml",
            "convergence.csv",
            "archive.csv",
            "convergence.png",
            "compare.png",
        ];
        if method == "nsga2" {
            files.extend(["pareto.csv", "pareto.png"]);
        }
        for f in files {
            assert_eq!(
                std::fs::read(a.join(f)).unwrap(),
                std::fs::read(b.join(f)).unwrap(),
                "{method} {f}"
            );
        }
    }
}

#[test]
fn sensitivity_writes_the_table_and_heat_maps() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("s");
    let o = ridesim()
        .args(["sensitivity", PAPER, "--quiet", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr_of(&o));
    let csv = read(&out.join("sensitivity.csv"));
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "variable,response,derivative_per_mm,effect_pct"
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 10 * 8, "ten variables x eight responses");
    // Static toe is 0 by design: its effect is empty, not a huge number.
    let toe_static = rows
        .iter()
        .find(|r| r.starts_with("lower_front_pivot.z,toe_static_deg,"))
        .unwrap();
    assert!(toe_static.ends_with(','), "{toe_static}");
    assert!(
        out.join("sensitivity.png").exists() && out.join("sensitivity_derivative.png").exists()
    );
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("Table 2") && stdout.contains("n/a"),
        "{stdout}"
    );
}
