//! The hardpoint optimization on the paper design: the properties of
//! issue 4 (reproducible for any thread count, reported ranges equal to a
//! reload's, infeasible designs penalized) and its result (better than both
//! the original and the paper's optimized design).

use ridesim::config::design::{design_to_toml, load_design, parse_design};
use ridesim::config::optimize::load_study_config;
use ridesim::kinematics::{Axis, Design, Hardpoint, Linkage, Quantity, SweepRange};
use ridesim::optimize::config::{DesignVariable, StudyConfig, VariableSpec};
use ridesim::optimize::objectives::{Measure, ObjectiveSpec, Response};
use ridesim::optimize::suspension::{optimize_design, StudyError, SuspensionProblem};
use ridesim::optimize::{Evaluation, Method, Problem};
use ridesim::progress::NoProgress;

fn paper() -> Design {
    load_design("scenarios/designs/paper-original.toml").unwrap()
}

fn ranges(d: &Design) -> (f64, f64) {
    let s = Linkage::new(d)
        .unwrap()
        .bump_sweep(&SweepRange::paper_bump())
        .unwrap();
    (
        s.range(Quantity::Toe).unwrap(),
        s.range(Quantity::Camber).unwrap(),
    )
}

fn small(method: Method, seed: u64) -> StudyConfig {
    let mut c = StudyConfig::paper();
    c.settings.method = method;
    c.settings.population = 30;
    c.settings.generations = 15;
    c.settings.seed = seed;
    c
}

#[test]
fn the_shipped_config_is_the_paper_default() {
    let mut c = load_study_config("scenarios/optimize-paper.toml").unwrap();
    assert_eq!(
        c.reference_designs,
        vec![std::path::PathBuf::from(
            "scenarios/designs/paper-optimized.toml"
        )]
    );
    c.reference_designs = StudyConfig::paper().reference_designs;
    assert_eq!(c, StudyConfig::paper());
}

#[test]
fn the_original_design_scores_one_and_the_caster_normalizer_is_floored() {
    // Each range is divided by the original's, so the original itself
    // scores exactly 1; the paper design's caster range (0.0056 deg) is
    // below the 0.1 deg floor, so it is divided by 0.1 instead.
    let d = paper();
    let mut c = StudyConfig::paper();
    c.objectives.push(ObjectiveSpec::new(Response::new(
        Quantity::Caster,
        Measure::Range,
    )));
    c.settings.objective_weights = vec![1.0; 3];
    let p = SuspensionProblem::new(&d, &c).unwrap();
    let x: Vec<f64> = c
        .variables
        .iter()
        .map(|v| ridesim::optimize::suspension::coordinate(&d, v).unwrap())
        .collect();
    let f = match p.evaluate(&x) {
        Evaluation::Feasible(f) => f,
        e => panic!("{e:?}"),
    };
    assert_eq!(&f[..2], &[1.0, 1.0]);
    assert_eq!(p.normalizers()[2], 0.1);
    assert!((f[2] - p.original_raw()[2] / 0.1).abs() < 1e-15);
    assert!(p.original_raw()[2] < 0.01);
}

#[test]
fn optimized_design_reloads_to_the_reported_ranges() {
    for method in [Method::Ga, Method::Nsga2] {
        let o = optimize_design(&paper(), &small(method, 4), &NoProgress).unwrap();
        let text = design_to_toml(&o.design);
        let back = parse_design(&text, "optimized.toml").unwrap();
        assert_eq!(back, o.design, "{method:?}: the design file round-trips");
        let (toe, camber) = ranges(&back);
        // Reported = recomputed, to the last bit.
        assert_eq!(o.raw_objectives, vec![toe, camber], "{method:?}");
        // And equal to the engine's own (normalized) evaluation of the member.
        let f = o.chosen.evaluation.objectives().unwrap();
        let n = o.problem.normalizers();
        assert_eq!(f, &[toe / n[0], camber / n[1]][..]);
        assert!(o
            .design
            .description
            .contains(&format!("method {}", method.name())));
        assert!(o.design.description.contains("seed 4"));
    }
}

fn run_text(threads: usize, method: Method) -> (String, Vec<Vec<u64>>) {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    let o = pool.install(|| optimize_design(&paper(), &small(method, 11), &NoProgress).unwrap());
    let archive = o
        .run
        .archive
        .iter()
        .map(|i| {
            i.x.iter()
                .chain(i.evaluation.objectives().unwrap())
                .map(|v| v.to_bits())
                .collect()
        })
        .collect();
    (design_to_toml(&o.design), archive)
}

#[test]
fn same_seed_same_result_with_one_or_two_threads() {
    for method in [Method::Ga, Method::Nsga2] {
        let one = run_text(1, method);
        let two = run_text(2, method);
        assert_eq!(one, two, "{method:?}");
        assert!(!one.1.is_empty());
    }
}

#[test]
fn the_paper_scale_ga_beats_the_original_and_the_papers_design() {
    // Population 100 x 200 generations, seed 1 (the shipped setup).
    // Measured (with the default [constraints]): toe 1.2028 -> 0.0012 deg,
    // camber 0.9066 -> 0.3174 deg;
    // the paper's optimized design (as read, CONVENTIONS §3) has 2.5230
    // and 1.4322 deg in this model. Required: both ranges below half the
    // original's and below the paper design's.
    let o = optimize_design(&paper(), &StudyConfig::paper(), &NoProgress).unwrap();
    let (toe0, camber0) = ranges(&paper());
    let (toe_p, camber_p) = ranges(&load_design("scenarios/designs/paper-optimized.toml").unwrap());
    let (toe, camber) = ranges(&o.design);
    assert!(
        toe < 0.5 * toe0 && camber < 0.5 * camber0,
        "{toe} {camber} vs {toe0} {camber0}"
    );
    assert!(
        toe < toe_p && camber < camber_p,
        "{toe} {camber} vs paper {toe_p} {camber_p}"
    );
    // The history's best-so-far is the chosen design's summary objective.
    let s = o.run.summary(o.chosen.evaluation.objectives().unwrap());
    assert_eq!(o.run.history.last().unwrap().best_so_far, Some(s));
}

#[test]
fn designs_that_cannot_assemble_are_penalized_not_fatal() {
    // Upper-arm pivots moved 220-290 mm outboard, nearly under the upper
    // ball joint (y 555.2): an arm this short locks up within the bump
    // sweep (measured: both pivots at y 530 lock at 23 mm bump, at 550 at
    // 3 mm), so much of the box is infeasible; yet the run completes and
    // returns a feasible design.
    let mut c = small(Method::Ga, 2);
    for v in c.variables.iter_mut().filter(|v| {
        [Hardpoint::UpperFrontPivot, Hardpoint::UpperRearPivot].contains(&v.variable.point)
            && v.variable.axis == Axis::Y
    }) {
        v.min_mm = Some(480.0);
        v.max_mm = Some(552.0);
    }
    let o = optimize_design(&paper(), &c, &NoProgress).unwrap();
    let first = &o.run.history[0];
    assert!(
        first.feasible < 30,
        "some of the first population is infeasible: {}",
        first.feasible
    );
    let infeasible = o
        .run
        .final_population
        .iter()
        .filter(|i| !i.evaluation.is_feasible())
        .count();
    assert!(infeasible < 30);
    assert!(o.chosen.evaluation.is_feasible());
    assert!(o.raw_objectives.iter().all(|v| v.is_finite()));
}

#[test]
fn study_errors_name_the_problem() {
    // A spring point on a design without a spring.
    let mut d = paper();
    d.hardpoints.remove_spring();
    let mut c = small(Method::Ga, 1);
    c.variables.push(VariableSpec::new(DesignVariable::new(
        Hardpoint::SpringLower,
        Axis::Z,
    )));
    let e = SuspensionProblem::new(&d, &c).unwrap_err().to_string();
    assert!(e.contains("spring_lower.z"), "{e}");
    // A given bound on the wrong side of the design value.
    let mut c = small(Method::Ga, 1);
    c.variables[0].min_mm = Some(300.0); // y_A = 196.2, so max = 206.2 < 300
    let e = SuspensionProblem::new(&paper(), &c)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("lower_front_pivot.y") && e.contains("min 300"),
        "{e}"
    );
    // An NSGA-II pick beyond the front.
    let mut c = small(Method::Nsga2, 1);
    c.pick = Some(10_000);
    match optimize_design(&paper(), &c, &NoProgress) {
        Err(StudyError::Invalid(e)) => assert_eq!(e.key, "pick"),
        other => panic!("{other:?}"),
    }
}
