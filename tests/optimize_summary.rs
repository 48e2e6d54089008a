//! The suspension summary in the optimizer (issue 19): any summary metric
//! (CONVENTIONS §11) as an objective or, bounded, as a constraint
//! (`[constraints] summary = ["anti_dive_pct >= 0"]`), in the GA and
//! NSGA-II, and the configuration's errors.

mod common;

use std::path::Path;

use common::check_values::{check_inputs, PAPER};
use common::{ridesim, temp_dir};
use ridesim::config::design::{design_to_toml, load_design, parse_design};
use ridesim::config::optimize::parse_study_config;
use ridesim::kinematics::{Design, Linkage, Summary};
use ridesim::optimize::config::StudyConfig;
use ridesim::optimize::suspension::{needs_summary, optimize_design, SuspensionProblem};
use ridesim::optimize::{Evaluation, Method, Problem};
use ridesim::progress::NoProgress;

/// paper-original with CHECK-VALUES' inputs in its `[vehicle]`.
fn paper_with_inputs() -> Design {
    let mut d = load_design(PAPER).unwrap();
    d.vehicle = check_inputs();
    d
}

fn summary_of(d: &Design) -> Summary {
    Linkage::new(d).unwrap().summary(&d.vehicle).unwrap()
}

fn config(text: &str) -> StudyConfig {
    parse_study_config(text, "study.toml", Path::new(".")).unwrap()
}

/// A short run: 40 members, 20 generations (800 evaluations at most).
fn short(mut c: StudyConfig, method: Method) -> StudyConfig {
    c.settings.method = method;
    c.settings.population = 40;
    c.settings.generations = 20;
    c
}

#[test]
fn a_bound_the_original_breaks_is_reached_by_both_methods() {
    // paper-original's anti-dive is -4.0674 % (CHECK-VALUES): pro-dive.
    // The bound asks for at least 0 %, i.e. slope_K <= 0: a side-view
    // swing of the wheel's contact point forward in bump, which the ten
    // paper variables reach by tilting the arms' pivot axes (the z of the
    // front and rear pivots move apart).
    let d = paper_with_inputs();
    let original = summary_of(&d).value("anti_dive_pct").unwrap();
    assert!((original - -4.0674).abs() < 1e-4, "{original}");
    for method in [Method::Ga, Method::Nsga2] {
        let c = short(
            config("[constraints]\nsummary = [\"anti_dive_pct >= 0\"]\n"),
            method,
        );
        assert!(needs_summary(&c));
        let o = optimize_design(&d, &c, &NoProgress).unwrap();
        // The written file, read back, has a summary that meets the bound,
        // equal to the one the optimizer took of the design it chose.
        let text = design_to_toml(&o.design);
        assert!(text.contains("[vehicle]"), "{text}");
        let back = parse_design(&text, "optimized.toml").unwrap();
        let (chosen, reread) = (summary_of(&o.design), summary_of(&back));
        let a = reread.value("anti_dive_pct").unwrap();
        assert!(a >= 0.0, "{method:?}: anti_dive_pct {a}");
        assert!(
            (a - chosen.value("anti_dive_pct").unwrap()).abs() < 1e-9,
            "{method:?}"
        );
        // Every member of NSGA-II's front meets it too (constrained
        // domination ranks every feasible member above every infeasible one).
        for m in &o.run.front {
            let s = summary_of(&o.problem.design_at(&m.x));
            assert!(s.value("anti_dive_pct").unwrap() >= 0.0, "{method:?}");
        }
        assert!(o
            .design
            .description
            .contains("summary bounds anti_dive_pct >= 0"));
    }
}

#[test]
fn a_candidate_beyond_a_bound_is_infeasible_below_every_assembly_failure() {
    // The original itself, against a bound of >= 10 %: 14.0674 % short,
    // scaled by the larger of |10| and 14.0674, summed excess 1; the
    // violation is 1e-3 * 1 / (1 + 1) = 5e-4, in (0, 1e-3).
    let d = paper_with_inputs();
    let c = config("[constraints]\nsummary = [\"anti_dive_pct >= 10\"]\n");
    let p = SuspensionProblem::new(&d, &c).unwrap();
    let x: Vec<f64> = c
        .variables
        .iter()
        .map(|v| v.variable.value_in(&d.hardpoints).unwrap())
        .collect();
    match p.evaluate(&x) {
        Evaluation::Infeasible { violation, reason } => {
            assert!((violation - 5e-4).abs() < 1e-9, "{violation}");
            assert!(
                reason.contains("constraints.summary: anti_dive_pct = -4.067 %, not >= 10"),
                "{reason}"
            );
        }
        e => panic!("feasible: {e:?}"),
    }
    // A bound it meets: feasible, with the paper objectives (both 1).
    let c = config("[constraints]\nsummary = [\"anti_dive_pct <= 0\", \"roll_steer_axle <= 0\"]\n");
    let p = SuspensionProblem::new(&d, &c).unwrap();
    assert_eq!(p.evaluate(&x), Evaluation::Feasible(vec![1.0, 1.0]));
}

#[test]
fn a_summary_objective_decreases_from_the_original() {
    // |roll steer| (target 0): paper-original's axle roll steer is
    // -0.216997 deg/deg (CHECK-VALUES), = bump_steer K_y pi/180; the outer
    // tie-rod point's y and z (variables) set the bump steer.
    let d = paper_with_inputs();
    let c = short(
        config("[[objectives]]\nname = \"roll_steer_axle\"\n"),
        Method::Ga,
    );
    assert_eq!(c.objectives[0].name(), "roll_steer_axle_deg_per_deg");
    let o = optimize_design(&d, &c, &NoProgress).unwrap();
    let before = o.problem.original_raw()[0];
    assert!((before - 0.216997).abs() < 1e-5, "{before}");
    let after = summary_of(&o.design)
        .value("roll_steer_axle_deg_per_deg")
        .unwrap()
        .abs();
    assert!((after - o.raw_objectives[0]).abs() < 1e-12);
    assert!(after < 0.5 * before, "{after} vs {before}");
}

#[test]
fn the_plain_setup_takes_no_summary() {
    // The paper's objectives and limits: no candidate's summary is taken,
    // so a design without [vehicle] runs as before.
    assert!(!needs_summary(&StudyConfig::paper()));
    assert!(!needs_summary(&config(
        "[constraints]\nmax_kpi_range_deg = 2.0\n"
    )));
}

#[test]
fn bad_summary_names_operators_and_bounds_name_the_key_and_the_valid_names() {
    let cases = [
        (
            "[constraints]\nsummary = [\"anti_dive > 10\"]",
            "key `constraints.summary[0]` = \"anti_dive > 10\"",
            "one >= or <=",
        ),
        (
            "[constraints]\nsummary = [\"anti_div_pct >= 10\"]",
            "`anti_div_pct` is not one",
            "roll_steer_axle_deg_per_deg",
        ),
        (
            "[constraints]\nsummary = [\"anti_dive_pct >= 1e999\"]",
            "constraints.summary[0]",
            "a finite number",
        ),
        (
            "[constraints]\nsummary = [\"wheelbase_mm >= 2000\"]",
            "`wheelbase_mm` is not one",
            "anti_dive_pct",
        ),
        (
            "[[objectives]]\nname = \"roll_steer_axl\"",
            "key `objectives[0].name` = \"roll_steer_axl\"",
            "suspension-summary metric: camber_gain_deg_per_mm",
        ),
    ];
    for (text, key, hint) in cases {
        let e = parse_study_config(text, "study.toml", Path::new("."))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("study.toml: "), "{e}");
        assert!(e.contains(key) && e.contains(hint), "{text:?}: {e}");
        assert!(!e.contains('\n'), "{e}");
    }
}

#[test]
fn a_metric_without_its_input_or_axle_is_a_config_error_naming_both() {
    // paper-original has no [vehicle]: anti_dive_pct needs four inputs.
    let plain = load_design(PAPER).unwrap();
    let c = config(
        "[[objectives]]\nname = \"toe_range_deg\"\n[[objectives]]\nname = \"anti_dive_pct\"\n",
    );
    let e = SuspensionProblem::new(&plain, &c).unwrap_err();
    assert!(e.is_config_error());
    let m = e.to_string();
    assert!(
        m.contains("objectives[1].name = \"anti_dive_pct\"")
            && m.contains(
                "anti_dive_pct needs the vehicle inputs wheelbase_mm, cg_height_mm, brake_front_fraction, brakes"
            )
            && m.contains("[vehicle]"),
        "{m}"
    );
    // A rear axle's metric on a front design: not in its summary.
    let c = config("[constraints]\nsummary = [\"anti_squat_pct >= 20\"]\n");
    let m = SuspensionProblem::new(&paper_with_inputs(), &c)
        .unwrap_err()
        .to_string();
    assert!(
        m.contains("constraints.summary[0] = \"anti_squat_pct >= 20\"")
            && m.contains("a front axle's summary holds")
            && m.contains("anti_dive_pct"),
        "{m}"
    );
}

#[test]
fn optimize_reaches_a_bound_end_to_end_and_refuses_a_missing_input() {
    let dir = temp_dir();
    let design = dir.path().join("paper-vehicle.toml");
    std::fs::write(&design, design_to_toml(&paper_with_inputs())).unwrap();
    let cfg = dir.path().join("study.toml");
    std::fs::write(
        &cfg,
        "[ga]\npopulation = 30\ngenerations = 10\n[constraints]\nsummary = [\"anti_dive_pct >= 0\"]\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    let run = ridesim()
        .args(["optimize", "--quiet", "--config"])
        .arg(&cfg)
        .arg("--out")
        .arg(&out)
        .arg(&design)
        .assert()
        .success();
    let written = load_design(out.join("optimized.toml")).unwrap();
    assert_eq!(written.vehicle, check_inputs());
    let reached = summary_of(&written).value("anti_dive_pct").unwrap();
    assert!(reached >= 0.0);
    // It prints the bound with the original's value and the written one's.
    let stdout = String::from_utf8_lossy(&run.get_output().stdout).to_string();
    let line = format!("{:<40} -4.0674 -> {reached:.4}", "anti_dive_pct >= 0");
    assert!(stdout.contains(&line), "{line:?} in\n{stdout}");
    // The same configuration on a design without [vehicle]: one line
    // naming the file, the key, the metric and its inputs; nothing written.
    let out = dir.path().join("refused");
    let run = ridesim()
        .args(["optimize", PAPER, "--config"])
        .arg(&cfg)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(!run.status.success());
    assert!(
        err.contains(&format!("{}: constraints.summary[0]", cfg.display()))
            && err.contains("anti_dive_pct needs the vehicle inputs wheelbase_mm"),
        "{err}"
    );
    assert!(!out.exists());
}
