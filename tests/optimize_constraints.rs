//! The `[constraints]` of the hardpoint optimization (issue 8, item 11):
//! structural and alignment limits, enforced in the GA and NSGA-II.

use ridesim::config::design::load_design;
use ridesim::config::optimize::parse_study_config;
use ridesim::kinematics::{BumpSweep, Design, Hardpoint, Linkage, Quantity, SweepRange};
use ridesim::optimize::config::StudyConfig;
use ridesim::optimize::constraints::{static_alignment, Constraints};
use ridesim::optimize::suspension::{coordinate, optimize_design, SuspensionProblem};
use ridesim::optimize::{Evaluation, Method, Problem};
use ridesim::progress::NoProgress;

fn paper() -> Design {
    load_design("scenarios/designs/paper-original.toml").unwrap()
}

fn sweep(d: &Design) -> BumpSweep {
    Linkage::new(d)
        .unwrap()
        .bump_sweep(&SweepRange::paper_bump())
        .unwrap()
}

#[test]
fn the_paper_design_meets_the_default_limits() {
    // paper-original: links 301-400 mm (>= 100), |wheelbase change| 0.66 mm
    // (<= 5), caster range 0.006 deg (<= 1), KPI range 1.00 deg (<= 3),
    // scrub radius 38.9 mm (<= 80), static values equal to its own.
    let d = paper();
    let s = sweep(&d);
    let b = Constraints::paper().breaches(&d, &s, &static_alignment(&s));
    assert!(b.is_empty(), "{b:?}");
}

#[test]
fn an_inner_pivot_across_the_centre_line_is_infeasible() {
    // The lower arm's pivot axis moved to y = -20 mm (216 mm inboard, over
    // the centre line y = 0, CONVENTIONS §1). The linkage still assembles
    // (a longer arm), so before the constraints the engine saw a feasible
    // design; now the evaluation is infeasible, with a violation in
    // (0, 1e-3) (below every assembly failure) and the breach named.
    let d = paper();
    let mut c = StudyConfig::paper();
    for v in c.variables.iter_mut() {
        v.half_width_mm = 250.0;
    }
    let p = SuspensionProblem::new(&d, &c).unwrap();
    let x: Vec<f64> = c
        .variables
        .iter()
        .map(|v| match v.name().as_str() {
            "lower_front_pivot.y" | "lower_rear_pivot.y" => -20.0,
            _ => coordinate(&d, v).unwrap(),
        })
        .collect();
    let moved = p.design_at(&x);
    assert!(Linkage::new(&moved).unwrap().bump_sweep(&c.bump).is_ok());
    match p.evaluate(&x) {
        Evaluation::Infeasible { violation, reason } => {
            assert!(violation > 0.0 && violation < 1e-3, "{violation}");
            assert!(
                reason.contains("constraints.inner_points_inboard")
                    && reason.contains("lower_front_pivot at y = -20.0 mm"),
                "{reason}"
            );
        }
        e => panic!("feasible: {e:?}"),
    }
}

#[test]
fn each_limit_is_checked_against_its_stated_number() {
    let d0 = paper();
    let s = sweep(&d0);
    let st = static_alignment(&s);
    let keys = |d: &Design, c: &Constraints| -> Vec<&'static str> {
        c.breaches(d, &s, &st).iter().map(|b| b.key).collect()
    };
    // A lower front pivot 50 mm inboard of the ball joint: a 50 mm leg,
    // below the 100 mm minimum.
    let mut d = d0.clone();
    let b = d.hardpoints[Hardpoint::LowerBallJoint];
    d.hardpoints[Hardpoint::LowerFrontPivot] = b - nalgebra::Vector3::new(0.0, 50.0, 0.0);
    assert_eq!(keys(&d, &Constraints::paper()), ["min_link_length_mm"]);
    // An inner tie-rod point outboard of the outer one (y 580 > 571.2).
    let mut d = d0.clone();
    d.hardpoints[Hardpoint::TieRodInner].y = 580.0;
    assert!(keys(&d, &Constraints::paper()).contains(&"inner_points_inboard"));
    // The paper design against limits just below its own values: KPI
    // range 1.0012 deg > 1.0, scrub radius 38.86 mm > 38, wheelbase change
    // 0.659 mm > 0.6, caster range 0.0056 deg > 0.005.
    let tight = Constraints {
        max_kpi_range_deg: 1.0,
        max_scrub_radius_mm: 38.0,
        max_wheelbase_change_mm: 0.6,
        max_caster_range_deg: 0.005,
        ..Constraints::paper()
    };
    assert_eq!(
        keys(&d0, &tight),
        [
            "max_wheelbase_change_mm",
            "max_caster_range_deg",
            "max_kpi_range_deg",
            "max_scrub_radius_mm"
        ]
    );
    // Static values 1 deg off the reference break a 0.5 deg tolerance.
    let off: Vec<Option<f64>> = st.iter().map(|v| v.map(|v| v + 1.0)).collect();
    let n = Constraints::paper()
        .breaches(&d0, &s, &off)
        .iter()
        .filter(|b| b.key == "static_tolerance_deg")
        .count();
    assert_eq!(n, 4, "toe, camber, caster, KPI");
    assert!(s.static_value(Quantity::Kpi).is_some());
}

#[test]
fn an_original_that_breaks_a_limit_is_a_config_error() {
    // KPI range 1.0012 deg > 0.5 deg: no reference to optimize from.
    let mut c = StudyConfig::paper();
    c.constraints.max_kpi_range_deg = 0.5;
    let e = SuspensionProblem::new(&paper(), &c).unwrap_err();
    assert!(e.is_config_error());
    let m = e.to_string();
    assert!(
        m.contains("constraints.max_kpi_range_deg = 0.5") && m.contains("1.001"),
        "{m}"
    );
}

#[test]
fn the_constraints_table_is_read_and_checked() {
    let c = parse_study_config(
        "[constraints]\nmax_caster_range_deg = 2.0\ninner_points_inboard = false\n",
        "c.toml",
        std::path::Path::new("."),
    )
    .unwrap();
    assert_eq!(c.constraints.max_caster_range_deg, 2.0);
    assert!(!c.constraints.inner_points_inboard);
    assert_eq!(c.constraints.max_kpi_range_deg, 3.0);
    for text in [
        "[constraints]\nmax_caster_range_deg = -1.0\n",
        "[constraints]\nmax_caster_range_deg = 0.0\n",
    ] {
        let e = parse_study_config(text, "c.toml", std::path::Path::new("."))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("c.toml") && e.contains("constraints.max_caster_range_deg"),
            "{e}"
        );
    }
    let e = parse_study_config(
        "[constraints]\nmax_toe = 1\n",
        "c.toml",
        std::path::Path::new("."),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("max_toe"), "{e}");
}

#[test]
fn wide_bounds_give_only_designs_within_the_limits_in_both_methods() {
    // +-250 mm bounds reach across the centre line (y_A = 196.2 - 250 < 0)
    // and allow large wheelbase and caster changes; every design either
    // method returns (the GA's best, NSGA-II's front) must meet every limit.
    for method in [Method::Ga, Method::Nsga2] {
        let mut c = StudyConfig::paper();
        c.settings.method = method;
        c.settings.population = 40;
        c.settings.generations = 20;
        for v in c.variables.iter_mut() {
            v.half_width_mm = 250.0;
        }
        let o = optimize_design(&paper(), &c, &NoProgress).unwrap();
        let st = static_alignment(&sweep(&paper()));
        let mut designs = vec![o.design.clone()];
        designs.extend(o.run.front.iter().map(|i| o.problem.design_at(&i.x)));
        for d in &designs {
            let s = sweep(d);
            let b = c.constraints.breaches(d, &s, &st);
            assert!(b.is_empty(), "{method:?}: {b:?}");
            for p in [
                Hardpoint::LowerFrontPivot,
                Hardpoint::LowerRearPivot,
                Hardpoint::UpperFrontPivot,
                Hardpoint::UpperRearPivot,
            ] {
                assert!(d.hardpoints[p].y > 0.0);
            }
            let w = s
                .max(Quantity::WheelbaseChange)
                .unwrap()
                .abs()
                .max(s.min(Quantity::WheelbaseChange).unwrap().abs());
            assert!(w <= 5.0, "{w}");
            assert!(s.range(Quantity::Caster).unwrap() <= 1.0);
        }
    }
}
