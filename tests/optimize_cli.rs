//! `ridesim optimize` and `ridesim sensitivity` end to end: outputs, bad
//! configurations (clear error, non-zero exit, nothing written), and
//! byte-identical outputs for one and two threads.

mod common;

use std::path::Path;

use common::{ridesim, temp_dir};

const PAPER: &str = "scenarios/designs/paper-original.toml";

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
        ("unknown_key.toml", "populaton", "unknown key"),
        ("not_toml.toml", "not_toml.toml", "TOML"),
    ];
    for command in ["optimize", "sensitivity"] {
        for (file, key, value) in cases {
            let dir = temp_dir();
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
        let dir = temp_dir();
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
    let dir = temp_dir();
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
    let dir = temp_dir();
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
    // A pick past the population (so past any front) is refused before
    // the run, naming `--pick`, with nothing written.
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
    assert!(
        stderr_of(&o).contains("--pick 500: expected an index below the population (8)"),
        "{}",
        stderr_of(&o)
    );
    assert!(!bad.exists());
}

#[test]
fn outputs_are_byte_identical_for_one_and_two_threads() {
    let dir = temp_dir();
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
    let dir = temp_dir();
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
        "variable,response,derivative_per_mm,effect_pct,derivative_minus_per_mm,\
         derivative_plus_per_mm,effect_minus_pct,effect_plus_pct,differentiable"
    );
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 10 * 8, "ten variables x eight responses");
    // Static toe is 0 by design: its effect is empty, not a huge number.
    let toe_static = rows
        .iter()
        .find(|r| r.starts_with("lower_front_pivot.z,toe_static_deg,"))
        .unwrap();
    let f: Vec<&str> = toe_static.split(',').collect();
    // effect_pct, effect_minus_pct and effect_plus_pct empty; differentiable.
    assert!(
        f[3].is_empty() && f[6].is_empty() && f[7].is_empty() && f[8] == "true",
        "{toe_static}"
    );
    assert!(
        out.join("sensitivity.png").exists() && out.join("sensitivity_derivative.png").exists()
    );
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        stdout.contains("Table 2") && stdout.contains("n/a"),
        "{stdout}"
    );
}

/// Runs `ridesim <command> PAPER --config <text in a file> ARGS` expecting
/// failure: the one-line error (returned) names the file; nothing is written.
fn fails_with_config(command: &str, config: &str, args: &[&str]) -> String {
    let dir = temp_dir();
    let file = dir.path().join("study.toml");
    std::fs::write(&file, config).unwrap();
    let out_dir = dir.path().join("out");
    let out = ridesim()
        .args([command, PAPER, "--quiet", "--config"])
        .arg(&file)
        .args(args)
        .arg("--out")
        .arg(&out_dir)
        .output()
        .unwrap();
    let err = stderr_of(&out);
    assert!(!out.status.success(), "{config:?}: must fail");
    assert!(!err.contains("panicked"), "{err}");
    assert!(!out_dir.exists(), "{config:?}: nothing written");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    assert!(
        err.starts_with(&format!("error: {}: ", file.display())),
        "names the file: {err}"
    );
    err
}

#[test]
fn huge_run_sizes_are_refused_before_any_allocation() {
    // Before the fix, --generations 1e9 aborted with "memory allocation of
    // 72 GB failed"; now each count and their product have a limit.
    for (args, needle) in [
        (
            vec!["--generations", "1000000000"],
            "generations = 1000000000: expected an integer in 1..=1000000",
        ),
        (
            vec!["--population", "200000"],
            "population = 200000: expected an integer in 2..=100000",
        ),
        (
            vec!["--population", "1000", "--generations", "1000000"],
            "1000000000 evaluations requested",
        ),
    ] {
        let dir = temp_dir();
        let out = ridesim()
            .args(["optimize", PAPER, "--quiet", "--out"])
            .arg(dir.path().join("o"))
            .args(&args)
            .output()
            .unwrap();
        let err = stderr_of(&out);
        assert!(!out.status.success(), "{args:?}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!dir.path().join("o").exists());
    }
    let err = fails_with_config("optimize", "[ga]\ngenerations = 1000000000\n", &[]);
    assert!(
        err.contains("`ga.generations` = 1000000000: expected an integer in 1..=1000000"),
        "{err}"
    );
    let err = fails_with_config(
        "optimize",
        "[ga]\npopulation = 100000\ngenerations = 1001\n",
        &[],
    );
    assert!(
        err.contains("ga.population x ga.generations")
            && err.contains("100100000 evaluations requested"),
        "{err}"
    );
}

#[test]
fn sweep_errors_name_the_config_key_and_value() {
    // 60 / 0.0001 + 1 = 600001 bump points per evaluation: refused for an
    // optimization (limit 10000), named as [sweep] bump.
    let err = fails_with_config("optimize", "[sweep]\nbump = \"-30:30:0.0001\"\n", &[]);
    assert!(
        err.contains("[sweep] bump = \"-30:30:0.0001\" (600001 points")
            && err.contains("at most 10000"),
        "{err}"
    );
    // The linkage locks up before +500 mm of travel.
    let lock = "[sweep]\nbump = \"-500:500:1\"\n";
    for command in ["optimize", "sensitivity"] {
        let err = fails_with_config(command, lock, &[]);
        assert!(
            err.contains(
                "[sweep] bump = \"-500:500:1\": the design scenarios/designs/paper-original.toml cannot be analysed over it: "
            ),
            "{command}: {err}"
        );
    }
    let err = fails_with_config("optimize", "[sweep]\nsteer = \"-500:500:1\"\n", &[]);
    assert!(
        err.contains(
            "[sweep] steer = \"-500:500:1\": the design scenarios/designs/paper-original.toml cannot be analysed over it: "
        ),
        "{err}"
    );
    // A step outside 1e-3..10 mm is refused when the file is read.
    let err = fails_with_config("sensitivity", "[sensitivity]\nstep_mm = 1e6\n", &[]);
    assert!(
        err.contains("key `sensitivity.step_mm` = 1000000: expected a step from 0.001 to 10 mm"),
        "{err}"
    );
}

#[test]
fn default_sweep_is_named_when_no_config_is_given() {
    // short_tie_rod.toml loses its tie rod at 18 mm of bump, inside the
    // paper's -30:30:1.
    for command in ["optimize", "sensitivity"] {
        let dir = temp_dir();
        let out = ridesim()
            .args([
                command,
                "tests/data/designs/short_tie_rod.toml",
                "--quiet",
                "--out",
            ])
            .arg(dir.path().join("o"))
            .output()
            .unwrap();
        let err = stderr_of(&out);
        assert!(!out.status.success());
        assert!(
            err.contains("the default sweep -30:30:1 ([sweep] bump): the design tests/data/designs/short_tie_rod.toml cannot be analysed over it"),
            "{command}: {err}"
        );
        assert!(!dir.path().join("o").exists());
    }
}

#[test]
fn config_syntax_errors_are_one_line() {
    for (text, needle) in [
        (
            "seed = 1.5\n",
            "not valid TOML at line 1, column 8 (`seed = 1.5`): ",
        ),
        (
            "[ga]\npopulaton = 5\n",
            "unknown key `ga.populaton` at line 2, column 1 (`populaton = 5`): expected one of population, ",
        ),
        ("[sweep]\nbump = 5\n", "line 2, column 8 (`bump = 5`): "),
    ] {
        let err = fails_with_config("optimize", text, &[]);
        assert!(err.contains(needle), "{text:?}: {err}");
    }
    let err = fails_with_config(
        "optimize",
        "[[variables]]\nname = \"lower_front_pivot\"\n",
        &[],
    );
    assert!(
        err.contains("expected \"hardpoint.axis\"") && !err.contains("expected expected"),
        "{err}"
    );
    let err = fails_with_config(
        "optimize",
        "[[variables]]\nname = \"lower_front_pivot.y\"\nmin_mm = 190.0\nmax_mm = 200.0\nhalf_width_mm = 5.0\n",
        &[],
    );
    assert!(
        err.contains("variables[0].half_width_mm") && err.contains("lower_front_pivot.y"),
        "{err}"
    );
}

#[test]
fn warnings_for_a_design_no_better_and_bounds_without_the_design() {
    // Seed 1, 2 members, 1 generation: the best random design has summary
    // objective 1.026 > 1 (worse than the original): a warning.
    let dir = temp_dir();
    let o = ridesim()
        .args([
            "optimize",
            PAPER,
            "--quiet",
            "--population",
            "2",
            "--generations",
            "1",
            "--seed",
            "1",
            "--out",
        ])
        .arg(dir.path().join("w"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr_of(&o));
    let err = stderr_of(&o);
    assert!(
        err.contains("warning: the written design's summary objective 1.0260 is not better than the original's"),
        "{err}"
    );
    // Bounds 5000..6000 mm leave out the design's lower_front_pivot.y = 196.2 mm.
    let file = dir.path().join("b.toml");
    std::fs::write(
        &file,
        "[[variables]]\nname = \"lower_front_pivot.y\"\nmin_mm = 5000.0\nmax_mm = 6000.0\n",
    )
    .unwrap();
    let o = ridesim()
        .args([
            "optimize",
            PAPER,
            "--quiet",
            "--population",
            "4",
            "--generations",
            "2",
            "--config",
        ])
        .arg(&file)
        .arg("--out")
        .arg(dir.path().join("b"))
        .output()
        .unwrap();
    let err = stderr_of(&o);
    assert!(
        err.contains("variables[0] (lower_front_pivot.y): bounds 5000..6000 mm do not contain the design's value 196.2 mm"),
        "{err}"
    );
    // A good run (the paper-sized test above reaches < 1) has no warning:
    // population 24 x 12 generations, seed 3.
    let o = ridesim()
        .args([
            "optimize",
            PAPER,
            "--quiet",
            "--population",
            "24",
            "--generations",
            "12",
            "--seed",
            "3",
            "--out",
        ])
        .arg(dir.path().join("g"))
        .output()
        .unwrap();
    assert!(o.status.success());
    assert!(!stderr_of(&o).contains("warning"), "{}", stderr_of(&o));
}
