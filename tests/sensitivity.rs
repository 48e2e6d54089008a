//! Hardpoint sensitivity of the paper design: finite-difference
//! consistency, structural zeros, undefined percentages, and the signs of
//! the paper's Table 2.

use ridesim::config::design::load_design;
use ridesim::kinematics::{Design, Hardpoint, Linkage, Quantity, SweepRange};
use ridesim::optimize::config::paper_variables;
use ridesim::optimize::objectives::{default_sensitivity_responses, Measure, Response};
use ridesim::optimize::sensitivity::{sensitivity, SensitivityTable};
use ridesim::progress::NoProgress;

fn paper() -> Design {
    load_design("scenarios/designs/paper-original.toml").unwrap()
}

fn table(step: f64) -> SensitivityTable {
    sensitivity(
        &paper(),
        &paper_variables(),
        &default_sensitivity_responses(),
        &SweepRange::paper_bump(),
        step,
        &NoProgress,
    )
    .unwrap()
}

fn col(t: &SensitivityTable, name: &str) -> usize {
    t.responses.iter().position(|r| r.name() == name).unwrap()
}

fn row(t: &SensitivityTable, name: &str) -> usize {
    t.variables.iter().position(|v| v == name).unwrap()
}

#[test]
fn central_difference_agrees_with_a_ten_times_finer_one() {
    // The responses are smooth in the hardpoints (a range only changes
    // which sweep points hold the max/min at isolated values), so the
    // +-0.5 mm central difference, O(h^2) accurate, must match a +-0.05 mm
    // one to 0.1 % of the derivative or 1e-6 deg/mm, whichever is larger.
    //
    // Not the caster range: the paper design's caster barely moves over
    // travel (range 0.006 deg), its linear part nearly cancels, and a range
    // |max - min| of a nearly flat curve has a kink where the slope changes
    // sign, so the two steps straddle different slopes there (checked below).
    let coarse = table(0.5);
    let fine = table(0.05);
    let mut worst: f64 = 0.0;
    for i in 0..coarse.variables.len() {
        for j in 0..coarse.responses.len() {
            if coarse.responses[j].name() == "caster_range_deg" {
                continue;
            }
            let (a, b) = (coarse.derivative_per_mm[i][j], fine.derivative_per_mm[i][j]);
            let tol = (1e-3 * b.abs()).max(1e-6);
            worst = worst.max((a - b).abs() / tol);
            assert!(
                (a - b).abs() <= tol,
                "{} / {}: {a} vs {b}",
                coarse.variables[i],
                coarse.responses[j].name()
            );
        }
    }
    eprintln!("worst |coarse - fine| / tolerance: {worst}");
}

#[test]
fn the_caster_range_of_the_paper_design_sits_at_a_kink() {
    // The paper design's caster is nearly constant over travel (range
    // 0.0056 deg); its slope changes sign when z_A rises by ~0.1 mm, so the
    // range, |slope| * 60 mm to first order, has a V-shaped kink there: the
    // forward difference over +0.5 mm is positive and the backward one
    // negative. The central difference reports their mean; the docs say so.
    let d0 = paper();
    let caster_range = |dz: f64| {
        let mut d = d0.clone();
        d.hardpoints[Hardpoint::LowerFrontPivot].z += dz;
        let s = Linkage::new(&d)
            .unwrap()
            .bump_sweep(&SweepRange::paper_bump())
            .unwrap();
        s.range(Quantity::Caster).unwrap()
    };
    let (minus, zero, plus) = (caster_range(-0.5), caster_range(0.0), caster_range(0.5));
    assert!(zero < 0.01, "{zero}");
    assert!(plus > zero && minus > zero, "a V: {minus} {zero} {plus}");
    let t = table(0.5);
    let d = t.derivative_per_mm[row(&t, "lower_front_pivot.z")][col(&t, "caster_range_deg")];
    assert!(
        (d - (plus - minus) / 1.0).abs() < 1e-12,
        "the table's entry is the central difference"
    );
}

#[test]
fn the_kink_is_flagged_with_both_one_sided_slopes() {
    // At the V of the caster range (above) the backward difference
    // (R(0) - R(-0.5)) / 0.5 is negative and the forward one positive: they
    // disagree in sign, so the entry must be flagged not differentiable and
    // carry both, each equal to its secant over the half step.
    let d0 = paper();
    let caster_range = |dz: f64| {
        let mut d = d0.clone();
        d.hardpoints[Hardpoint::LowerFrontPivot].z += dz;
        let s = Linkage::new(&d)
            .unwrap()
            .bump_sweep(&SweepRange::paper_bump())
            .unwrap();
        s.range(Quantity::Caster).unwrap()
    };
    let (minus, zero, plus) = (caster_range(-0.5), caster_range(0.0), caster_range(0.5));
    let t = table(0.5);
    let (i, j) = (row(&t, "lower_front_pivot.z"), col(&t, "caster_range_deg"));
    assert!(!t.differentiable[i][j]);
    let (dm, dp) = (
        t.derivative_minus_per_mm[i][j],
        t.derivative_plus_per_mm[i][j],
    );
    assert!(dm < 0.0 && dp > 0.0, "{dm} {dp}");
    assert!((dm - (zero - minus) / 0.5).abs() < 1e-12);
    assert!((dp - (plus - zero) / 0.5).abs() < 1e-12);
    // The csv carries the flag and both effects.
    let csv = ridesim::report::sensitivity::table(&t);
    assert_eq!(
        &csv.header[4..],
        [
            "derivative_minus_per_mm",
            "derivative_plus_per_mm",
            "effect_minus_pct",
            "effect_plus_pct",
            "differentiable"
        ]
    );
    let r = csv
        .rows
        .iter()
        .find(|r| r[0] == "lower_front_pivot.z" && r[1] == "caster_range_deg")
        .unwrap();
    assert_eq!(r[8], "false");
}

#[test]
fn smooth_responses_are_not_flagged() {
    // Every response but the caster range passes the O(h^2) test above
    // (smooth at this design), so no entry outside the caster range column
    // may be flagged.
    let t = table(0.5);
    for (i, v) in t.variables.iter().enumerate() {
        for (j, r) in t.responses.iter().enumerate() {
            if r.name() != "caster_range_deg" {
                assert!(t.differentiable[i][j], "{v} / {}", r.name());
            }
        }
    }
}

#[test]
fn steps_outside_the_stated_range_are_refused() {
    // 1e-12 mm drowns the difference in solver round-off (it gave -986 %);
    // 200 mm is no derivative. The range is 1e-3..10 mm.
    for h in [1e-12, 200.0] {
        let r = sensitivity(
            &paper(),
            &paper_variables(),
            &default_sensitivity_responses(),
            &SweepRange::paper_bump(),
            h,
            &NoProgress,
        );
        let e = r.unwrap_err().to_string();
        assert!(
            e.contains("sensitivity.step_mm") && e.contains("10 mm"),
            "{e}"
        );
    }
}

#[test]
fn static_alignment_does_not_depend_on_body_points() {
    // At the design position (travel 0) the upright sits where the design
    // file puts it, and the static alignment follows from H, J (toe,
    // camber) and B, E (KPI, caster) alone. The ten paper variables are
    // coordinates of A, C, D, F, G, none of which is H, J, B or E, so every
    // static derivative is 0 (to rounding, 1e-9 deg/mm).
    let t = table(0.5);
    for name in [
        "toe_static_deg",
        "camber_static_deg",
        "kpi_static_deg",
        "caster_static_deg",
    ] {
        let j = col(&t, name);
        for i in 0..t.variables.len() {
            assert!(
                t.derivative_per_mm[i][j].abs() < 1e-9,
                "{} / {name}: {}",
                t.variables[i],
                t.derivative_per_mm[i][j]
            );
        }
    }
}

#[test]
fn zero_nominal_values_give_no_percentage() {
    // Static toe and camber of the paper design are 0 by construction
    // (J = (0, 522, 0) on the spin axis through H = (0, 622, 0)).
    let t = table(0.5);
    for name in ["toe_static_deg", "camber_static_deg"] {
        let j = col(&t, name);
        assert!(t.nominal[j].abs() < 1e-9);
        assert!(t.effect_pct.iter().all(|r| r[j].is_none()), "{name}");
    }
    // Elsewhere effect = 100 * derivative * 1 mm / nominal.
    let j = col(&t, "camber_range_deg");
    let i = row(&t, "lower_front_pivot.z");
    let e = t.effect_pct[i][j].unwrap();
    assert!((e - 100.0 * t.derivative_per_mm[i][j] / t.nominal[j]).abs() < 1e-12);
}

#[test]
fn camber_and_kpi_ranges_follow_the_signs_of_the_papers_table_2() {
    // Table 2: camber +17.7 (zA), +17.41 (zC), -16.51 (zD), -16.1 (zF);
    // SAI +13.5, +13.65, -16.84, -17.07: raising the lower arm's pivots
    // increases the camber and KPI change over travel, raising the upper
    // arm's decreases it. Our model must agree in sign.
    let t = table(0.5);
    for resp in ["camber_range_deg", "kpi_range_deg"] {
        let j = col(&t, resp);
        for (var, s) in [
            ("lower_front_pivot.z", 1.0),
            ("lower_rear_pivot.z", 1.0),
            ("upper_front_pivot.z", -1.0),
            ("upper_rear_pivot.z", -1.0),
        ] {
            let d = t.derivative_per_mm[row(&t, var)][j];
            assert!(d * s > 0.0, "{var} / {resp}: {d}, Table 2 sign {s}");
        }
    }
}

#[test]
fn a_spring_response_of_a_design_without_spring_is_an_error() {
    let mut d = paper();
    d.hardpoints.remove_spring();
    let r = sensitivity(
        &d,
        &paper_variables(),
        &[Response::new(Quantity::MotionRatio, Measure::Range)],
        &SweepRange::paper_bump(),
        0.5,
        &NoProgress,
    );
    let e = r.unwrap_err().to_string();
    assert!(e.contains("motion_ratio_range"), "{e}");
}

#[test]
fn the_report_leaves_out_what_is_zero_by_construction_and_marks_the_kinks() {
    use ridesim::report::sensitivity::{
        derivative_heatmap, effect_heatmap, shown_responses, summary, EFFECT_DEFINITION,
    };
    // The four static responses do not move with the ten body-side
    // variables at all (the test above): exactly 0, by construction, so
    // the tables and heat maps show the four ranges only, and say so.
    let t = table(0.5);
    assert_eq!(
        t.zero_by_construction(),
        [false, false, false, false, true, true, true, true]
    );
    assert_eq!(shown_responses(&t), [0, 1, 2, 3]);
    let map = effect_heatmap("paper-original", &t);
    assert_eq!(map.column_labels.len(), 4);
    assert!(map.values.iter().all(|r| r.len() == 4));
    assert!(
        map.title
            .contains("effect of +1 mm, % of the nominal value"),
        "{}",
        map.title
    );
    assert!(
        map.note.starts_with(
            "Effect of +1 mm, % of the nominal value: 100 x derivative x 1 mm / nominal"
        ),
        "{}",
        map.note
    );
    assert!(EFFECT_DEFINITION.starts_with("effect of +1 mm, % of the nominal value: "));
    // The caster range's kinks (4 of the 80 entries, all in the shown
    // columns) carry their `*` in both heat maps, as in the printed table.
    let marked: usize = map.marked.iter().flatten().filter(|m| **m).count();
    assert_eq!(marked, t.kinks());
    assert_eq!(marked, 4);
    let j = col(&t, "caster_range_deg");
    for i in 0..t.variables.len() {
        assert_eq!(map.is_marked(i, j), !t.differentiable[i][j]);
    }
    assert_eq!(derivative_heatmap("paper-original", &t).marked, map.marked);
    assert!(
        map.note.contains("*: not differentiable (4 cells)"),
        "{}",
        map.note
    );
    assert!(
        map.note.contains("left out, zero by construction")
            && map
                .note
                .contains("toe_static_deg, camber_static_deg, kpi_static_deg, caster_static_deg"),
        "{}",
        map.note
    );
    let text = summary(
        "paper-original",
        &SweepRange::paper_bump(),
        &t,
        std::path::Path::new("out"),
    );
    assert!(
        text.contains("Effect of +1 mm, % of the nominal value: 100 x derivative x 1 mm / nominal"),
        "{text}"
    );
    let header = text.lines().find(|l| l.starts_with("variable")).unwrap();
    assert!(
        header.contains("caster_range_deg") && !header.contains("toe_static_deg"),
        "{header}"
    );
}
