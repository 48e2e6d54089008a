//! The MacPherson strut (CONVENTIONS §10) against numbers derived
//! independently: CHECK-VALUES' MacPherson section (two independent pose
//! solvers), the Newton check solve, constraint residuals, finite
//! differences, the kingpin axis's definition and mirror symmetry.

use nalgebra::Vector3;
use ridesim::config::design::load_design;
use ridesim::kinematics::newton::NewtonSolver;
use ridesim::kinematics::*;

type V3 = Vector3<f64>;

const STRUT: &str = "scenarios/designs/macpherson-front.toml";

fn strut() -> Design {
    load_design(STRUT).unwrap()
}

/// `got` rounds to the printed `want` (given to `decimals`): the table is
/// rounded, so the tightest honest test is that rounding ours to the same
/// digits gives the same number, |got - want| <= half a unit of the last
/// digit (plus 1e-9 for a value printed exactly at a half).
fn rounds_to(got: f64, want: f64, decimals: i32) -> bool {
    (got - want).abs() <= 0.5 * 10f64.powi(-decimals) + 1e-9
}

/// CHECK-VALUES, "MacPherson strut": the design position's values.
#[test]
fn the_design_position_matches_the_check_values() {
    let l = Linkage::new(&strut()).unwrap();
    let s = l.design_state();
    let p = l.bump_point(&s);
    let spring = l.spring(&s).unwrap();
    for (what, got, want, decimals) in [
        ("camber", p.camber_deg, -0.5000, 4),
        ("toe", p.toe_deg, 0.1000, 4),
        ("caster", p.caster_deg, 4.0253, 4),
        ("KPI", p.kpi_deg, 13.0334, 4),
        ("scrub", p.scrub_radius_mm, 14.301, 3),
        ("trail", p.mechanical_trail_mm, 19.797, 3),
        (
            "strut inclination",
            p.strut_inclination_deg.unwrap(),
            9.462,
            3,
        ),
        ("strut length", p.strut_length_mm.unwrap(), 334.984, 3),
        ("spring length", spring.length_mm, 210.528, 3),
    ] {
        assert!(rounds_to(got, want, decimals), "{what}: {got} vs {want}");
    }
}

/// CHECK-VALUES' bump table, every column, solved by continuation from the
/// design position as a sweep does.
#[test]
fn the_bump_table_matches_the_check_values() {
    // travel, camber, toe, caster, KPI, half-track, strut L, strut MR,
    // spring MR, RC (ground).
    let table: [[f64; 10]; 7] = [
        [
            -60.0, 1.1369, 0.2333, 3.4623, 11.0576, -11.979, 390.711, 0.91393, 0.91247, 222.98,
        ],
        [
            -40.0, 0.5145, 0.1808, 3.6427, 11.7850, -6.622, 372.346, 0.92291, 0.92122, 173.42,
        ],
        [
            -20.0, -0.0328, 0.1386, 3.8300, 12.4447, -2.632, 353.782, 0.93374, 0.93173, 123.61,
        ],
        [
            0.0, -0.5000, 0.1000, 4.0253, 13.0334, 0.000, 334.984, 0.94645, 0.94404, 73.06,
        ],
        [
            20.0, -0.8795, 0.0581, 4.2296, 13.5451, 1.262, 315.911, 0.96114, 0.95818, 21.25,
        ],
        [
            40.0, -1.1607, 0.0059, 4.4442, 13.9717, 1.118, 296.524, 0.97794, 0.97421, -32.43,
        ],
        [
            60.0, -1.3295, -0.0643, 4.6705, 14.3017, -0.491, 276.778, 0.99703, 0.99218, -88.71,
        ],
    ];
    let l = Linkage::new(&strut()).unwrap();
    let sweep = l.bump_sweep(&"-60:60:20".parse().unwrap()).unwrap();
    assert_eq!(sweep.points.len(), table.len());
    let digits = [4, 4, 4, 4, 3, 3, 5, 5, 2];
    for (p, row) in sweep.points.iter().zip(&table) {
        assert_eq!(p.travel_mm, row[0]);
        let got = [
            p.camber_deg,
            p.toe_deg,
            p.caster_deg,
            p.kpi_deg,
            p.half_track_change_mm,
            p.strut_length_mm.unwrap(),
            p.strut_motion_ratio.unwrap(),
            p.motion_ratio.unwrap(),
            p.roll_center_height_ground_mm,
        ];
        for ((g, w), d) in got.iter().zip(&row[1..]).zip(digits) {
            assert!(rounds_to(*g, *w, d), "travel {}: {g} vs {w}", row[0]);
        }
    }
}

/// CHECK-VALUES' steer rows at travel 0 (the rack behind the axle: + rack
/// toes the right wheel in); the left wheel is the mirror image under the
/// rigid rack (left at r is right at -r).
#[test]
fn the_steer_rows_match_the_check_values() {
    let l = Linkage::new(&strut()).unwrap();
    let sweep = l.steer_sweep(&"-30:30:30".parse().unwrap()).unwrap();
    let want = [
        (-30.0, -12.0215, 12.0716, 0.6224),
        (0.0, 0.1000, 0.1000, -0.5000),
        (30.0, 12.0716, -12.0215, -1.0476),
    ];
    for (p, (rack, toe_r, toe_l, camber_r)) in sweep.points.iter().zip(want) {
        assert_eq!(p.rack_mm, rack);
        assert!(rounds_to(p.toe_right_deg, toe_r, 4), "{p:?}");
        assert!(rounds_to(p.toe_left_deg, toe_l, 4), "{p:?}");
        assert!(rounds_to(p.camber_right_deg, camber_r, 4), "{p:?}");
    }
}

/// The upright's rotation between two poses, from its B, S, G frames.
fn rotation_between(from: &Pose, to: &Pose) -> nalgebra::Matrix3<f64> {
    use Hardpoint::*;
    let frame = |p: &Pose| {
        let x = (p[StrutLowerMount] - p[LowerBallJoint]).normalize();
        let g = p[TieRodOuter] - p[LowerBallJoint];
        let y = (g - x * g.dot(&x)).normalize();
        nalgebra::Matrix3::from_columns(&[x, y, x.cross(&y)])
    };
    frame(to) * frame(from).transpose()
}

/// The distance from `p` to the line through `a` along `u` (unit).
fn off_line(p: &V3, a: &V3, u: &V3) -> f64 {
    let r = p - a;
    (r - u * r.dot(u)).norm()
}

/// The closed form against the independent Newton solve over -80..80 mm of
/// travel and -30..30 mm of rack (every 10 mm, by continuation from the
/// design position as a sweep does): camber, toe, caster and KPI within
/// 1e-9 deg. The closed form's pose holds every joint: |A-B|, |C-B|,
/// |I-G| and the upright's own distances to 1e-9 mm, T on the strut line
/// through S to 1e-9 mm, K at the requested travel.
#[test]
fn the_closed_form_agrees_with_the_newton_solve() {
    use Hardpoint::*;
    let d = strut();
    let hp = &d.hardpoints;
    let l = Linkage::new(&d).unwrap();
    let newton = NewtonSolver::new(&d).unwrap();
    let upright = [
        LowerBallJoint,
        StrutLowerMount,
        TieRodOuter,
        WheelCenter,
        SpindlePoint,
        SpringLower,
    ];
    let fixed = |p: &Pose| {
        let mut v = vec![
            (p[LowerBallJoint] - hp[LowerFrontPivot]).norm(),
            (p[LowerBallJoint] - hp[LowerRearPivot]).norm(),
            (p[TieRodOuter] - p[TieRodInner]).norm(),
        ];
        for (i, a) in upright.iter().enumerate() {
            for b in &upright[i + 1..] {
                v.push((p[*a] - p[*b]).norm());
            }
        }
        v
    };
    let reference = fixed(&l.pose(&l.design_state()));
    let u0 = (hp[StrutTopMount] - hp[StrutLowerMount]).normalize();
    let mut worst = 0.0f64;
    let mut checked = 0;
    for rack in [-30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0] {
        // Out from the design position in rack at travel 0, then in travel.
        let at_rack = l.solve(0.0, rack).unwrap();
        let slow_at_rack = newton.solve(0.0, rack, &newton.design_pose()).unwrap();
        for dir in [1.0, -1.0] {
            let (mut state, mut slow) = (at_rack, slow_at_rack);
            for i in 0..=8 {
                let t = dir * 10.0 * i as f64;
                state = l.step(&state, t, rack).unwrap();
                let fast = l.pose(&state);
                slow = newton.solve(t, rack, &slow).unwrap();
                for (what, a, b) in [
                    ("camber", fast.camber_deg(), slow.camber_deg()),
                    ("toe", fast.toe_deg(), slow.toe_deg()),
                    ("caster", fast.caster_deg(), slow.caster_deg()),
                    ("kpi", fast.kpi_deg(), slow.kpi_deg()),
                ] {
                    worst = worst.max((a - b).abs());
                    assert!((a - b).abs() < 1e-9, "t={t} r={rack}: {what} {a} vs {b}");
                }
                for (a, b) in reference.iter().zip(fixed(&fast)) {
                    assert!((a - b).abs() < 1e-9, "t={t} r={rack}: {a} vs {b}");
                }
                // T on the upright's strut line: through S along u0 carried
                // by the upright's rotation; the strut's reported length and
                // inclination are those of that line.
                let u = rotation_between(&l.pose(&l.design_state()), &fast) * u0;
                let s_now = fast[StrutLowerMount];
                assert!(
                    off_line(&hp[StrutTopMount], &s_now, &u) < 1e-9,
                    "t={t} r={rack}"
                );
                let st = l.strut(&state).unwrap();
                assert!((st.length_mm - (hp[StrutTopMount] - s_now).dot(&u)).abs() < 1e-9);
                let incl = (-u.y).atan2(u.z).to_degrees();
                assert!((st.inclination_deg - incl).abs() < 1e-9);
                let k0 = l.design_contact_point();
                assert!((fast.contact_point.z - k0.z - t).abs() < 1e-9);
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 7 * 18);
    // The strut turns with the upright: its direction at design differs
    // from the one now (the test above is not vacuous).
    let bumped = l.pose(&l.solve(60.0, 0.0).unwrap());
    let u60 = (hp[StrutTopMount] - bumped[StrutLowerMount]).normalize();
    assert!((u60 - u0).norm() > 1e-2);
    eprintln!("closed form vs Newton: worst angle difference {worst:e} deg");
}

/// CONVENTIONS §10: the kingpin axis is B-T, not the strut axis. With the
/// lower arm held (the same lower-arm angle) a rack move turns the upright
/// about the line through B and T: both stay where they are (the
/// upright's material point at T maps onto T), while the strut axis turns.
#[test]
fn with_the_arm_held_a_steer_rotation_keeps_b_and_t_fixed() {
    use Hardpoint::*;
    let d = strut();
    let l = Linkage::new(&d).unwrap();
    let top = d.hardpoints[StrutTopMount];
    let start = l.solve(15.0, 0.0).unwrap();
    let theta = start.lower_arm_angle_rad();
    // The travel at rack 25 mm with the same lower-arm angle: a secant
    // root of theta(travel) - theta0, by continuation.
    let rack = 25.0;
    let theta_at = |t: f64| l.solve(t, rack).unwrap().lower_arm_angle_rad() - theta;
    let (mut a, mut b) = (10.0, 20.0);
    let (mut fa, mut fb) = (theta_at(a), theta_at(b));
    for _ in 0..30 {
        if fb.abs() < 1e-15 {
            break;
        }
        let c = b - fb * (b - a) / (fb - fa);
        (a, fa) = (b, fb);
        b = c;
        fb = theta_at(b);
    }
    assert!(fb.abs() < 1e-13, "{fb}");
    let (p0, p1) = (l.pose(&start), l.pose(&l.solve(b, rack).unwrap()));
    // The arm held: B has not moved.
    assert!((p1[LowerBallJoint] - p0[LowerBallJoint]).norm() < 1e-9);
    // The upright's rigid motion: X -> B + R (X - B).
    let r = rotation_between(&p0, &p1);
    let carried = |x: &V3| p1[LowerBallJoint] + r * (x - p0[LowerBallJoint]);
    assert!(
        (carried(&top) - top).norm() < 1e-8,
        "{:?}",
        carried(&top) - top
    );
    // The pose's kingpin axis is B-T, and the motion did steer the wheel.
    assert_eq!(p1.kingpin_axis(), (p1[LowerBallJoint], top));
    assert!((p1.toe_deg() - p0.toe_deg()).abs() > 5.0);
    // The strut axis is not that axis: its direction turns by degrees.
    let u0 = (top - p0[StrutLowerMount]).normalize();
    let u1 = (top - p1[StrutLowerMount]).normalize();
    assert!((r * u0 - u1).norm() < 1e-9);
    assert!(
        u0.angle(&u1).to_degrees() > 0.5,
        "{}",
        u0.angle(&u1).to_degrees()
    );
}

/// The left corner is the mirror image (y -> -y) under the rigid rack:
/// the independent Newton solve of the mirrored hardpoints, its inner
/// tie-rod point moved by the same +r, gives the steer sweep's left values.
#[test]
fn the_left_corner_is_the_mirror_of_the_right() {
    let d = strut();
    let sweep = steer_sweep(&d, &"-30:30:5".parse().unwrap()).unwrap();
    let left = NewtonSolver::from_hardpoints(&d.hardpoints.mirrored(), d.wheel.loaded_radius_mm);
    for half in [
        sweep
            .points
            .iter()
            .filter(|p| p.rack_mm >= 0.0)
            .collect::<Vec<_>>(),
        sweep
            .points
            .iter()
            .rev()
            .filter(|p| p.rack_mm <= 0.0)
            .collect(),
    ] {
        let mut start = left.design_pose();
        for p in half {
            let pose = left.solve(0.0, p.rack_mm, &start).unwrap();
            let s = pose.spin_axis;
            let back = V3::new(s.x, -s.y, s.z);
            let toe = (-back.x / back.y).atan().to_degrees();
            let camber = (-back.z / back.y).atan().to_degrees();
            assert!((toe - p.toe_left_deg).abs() < 1e-9, "rack {}", p.rack_mm);
            assert!(
                (camber - p.camber_left_deg).abs() < 1e-9,
                "rack {}",
                p.rack_mm
            );
            start = pose;
        }
    }
}

/// Rates against finite differences of the lengths (central, h = 1e-3 mm,
/// O(h^2)): the strut's motion ratio -dL/ds of L = |T - S|, the spring's
/// of |spring_upper - spring_lower| of the posed seats; both near 0.9-1.0
/// (CONVENTIONS §10). Without seats the spring is the strut.
#[test]
fn strut_and_spring_motion_ratios_match_finite_differences() {
    use Hardpoint::*;
    let d = strut();
    let l = Linkage::new(&d).unwrap();
    let top = d.hardpoints[StrutTopMount];
    let h = 1e-3;
    for t in [-60.0, -25.0, 0.0, 30.0, 60.0] {
        for rack in [0.0, 20.0] {
            let s = l.solve(t, rack).unwrap();
            let strut_len = |st: &SolverState| (top - l.pose(st)[StrutLowerMount]).norm();
            let spring_len =
                |st: &SolverState| (l.pose(st)[SpringUpper] - l.pose(st)[SpringLower]).norm();
            let (up, down) = (
                l.step(&s, t + h, rack).unwrap(),
                l.step(&s, t - h, rack).unwrap(),
            );
            let strut_fd = -(strut_len(&up) - strut_len(&down)) / (2.0 * h);
            let spring_fd = -(spring_len(&up) - spring_len(&down)) / (2.0 * h);
            let p = l.bump_point(&s);
            let (mr_strut, mr_spring) = (p.strut_motion_ratio.unwrap(), p.motion_ratio.unwrap());
            assert!(
                (mr_strut - strut_fd).abs() < 1e-7,
                "t={t}: {mr_strut} vs {strut_fd}"
            );
            assert!(
                (mr_spring - spring_fd).abs() < 1e-7,
                "t={t}: {mr_spring} vs {spring_fd}"
            );
            assert!(mr_strut > 0.9 && mr_strut < 1.0 && mr_spring > 0.9 && mr_spring < 1.0);
            // The posed seats are those of CONVENTIONS §10's spring length.
            assert!((l.spring(&s).unwrap().length_mm - spring_len(&s)).abs() < 1e-9);
            assert!((p.strut_length_mm.unwrap() - strut_len(&s)).abs() < 1e-9);
        }
    }
    let mut bare = d.clone();
    bare.hardpoints.remove_spring();
    let l = Linkage::new(&bare).unwrap();
    let p = l.bump_point(&l.solve(20.0, 0.0).unwrap());
    assert_eq!(p.motion_ratio, p.strut_motion_ratio);
    assert_eq!(p.spring_travel_mm, p.strut_travel_mm);
}

/// CONVENTIONS §7 on a strut corner: the linearized wheel rate is k_coil
/// MR0^2 + F_s0 dMR/ds (F_s0 = W / MR0). Against an independent finite
/// difference of the static wheel force F_w(s) = MR(s) k_coil (L_free -
/// L(s)): L(s) the distance of the posed spring seats, MR(s) its central
/// difference (1e-3 mm), L_free the length that holds W at s = 0, F_w
/// differenced over +-0.1 mm. W is the paper half car's front static load,
/// 480 g 1.3 / 2.5 = 2447.74 N (CHECK-VALUES).
#[test]
fn the_geometric_stiffness_matches_a_difference_of_the_static_wheel_force() {
    use ridesim::vehicle::coupling::{coil_over_wheel_rates, CoilOver};
    use Hardpoint::*;
    let d = strut();
    let l = Linkage::new(&d).unwrap();
    let w = 480.0 * 9.80665 * 1.3 / 2.5;
    let k = 16030.0;
    let coil = CoilOver {
        coil_spring_rate_n_per_m: k,
        damper_rate_n_s_per_m: 1600.0,
    };
    let rates = coil_over_wheel_rates(&d, coil, w).unwrap();
    let len = |t: f64| {
        let p = l.pose(&l.solve(t, 0.0).unwrap());
        (p[SpringUpper] - p[SpringLower]).norm()
    };
    let mr = |t: f64| -(len(t + 1e-3) - len(t - 1e-3)) / 2e-3;
    let mr0 = mr(0.0);
    let free_mm = len(0.0) + w / (mr0 * k) * 1e3;
    let wheel_force = |t: f64| mr(t) * k * (free_mm - len(t)) * 1e-3;
    assert!((wheel_force(0.0) - w).abs() < 1e-6);
    let h = 0.1;
    let rate_fd = (wheel_force(h) - wheel_force(-h)) / (2.0 * h) * 1e3;
    let geometric_fd = rate_fd - k * mr0 * mr0;
    eprintln!(
        "strut: MR0 {} (fd {mr0}), dMR/ds {} per m, F_s0 dMR/ds {} N/m (fd {geometric_fd}), wheel rate {} N/m (fd {rate_fd})",
        rates.motion_ratio,
        rates.motion_ratio_slope_per_m,
        rates.geometric_stiffness_n_per_m,
        rates.wheel_rate_n_per_m
    );
    assert!((rates.motion_ratio - mr0).abs() < 1e-8);
    assert!(
        (rates.geometric_stiffness_n_per_m - geometric_fd).abs() < 1e-3 * geometric_fd.abs(),
        "{} vs {geometric_fd}",
        rates.geometric_stiffness_n_per_m
    );
    assert!((rates.wheel_rate_n_per_m - rate_fd).abs() < 1e-4 * rate_fd);
    // The strut's motion ratio rises in bump about 15 times faster than
    // paper-original's (0.044 per m, CHECK-VALUES): its preloaded spring
    // adds a tenth of the wheel rate.
    assert!(rates.motion_ratio_slope_per_m > 0.5);
    assert!(geometric_fd > 0.1 * rate_fd);
}

/// The GA and the sensitivity on the shipped strut with its shipped
/// configuration (scenarios/optimize-macpherson.toml, the paper's GA and
/// objectives on y, z of A, C, T and G): the GA's design beats the
/// original on the GA's own objective (the original scores 1 on each
/// normalized objective, so below 1 on both), it meets the constraints,
/// and the sensitivity tables are finite with every flag equal to the
/// one-sided rule. The optimized strut's toe curve is flat with an
/// interior extremum, so there the toe range has kinks that are flagged.
#[test]
fn the_ga_and_the_sensitivity_run_on_the_strut() {
    use ridesim::config::optimize::load_study_config;
    use ridesim::optimize::sensitivity::{classify, sensitivity};
    use ridesim::optimize::suspension::optimize_design;
    use ridesim::progress::NoProgress;
    let d = strut();
    let config = load_study_config("scenarios/optimize-macpherson.toml").unwrap();
    let out = optimize_design(&d, &config, &NoProgress).unwrap();
    assert_eq!(out.design.suspension(), SuspensionKind::MacPherson);
    let original = out.problem.normalize(out.problem.original_raw());
    assert_eq!(original, [1.0, 1.0]);
    let optimized = out.problem.normalize(&out.raw_objectives);
    assert!(optimized.iter().all(|v| *v < 1.0), "{optimized:?}");
    // Toe range 0.125 deg -> below a fifth of it.
    assert!(out.raw_objectives[0] < 0.2 * out.problem.original_raw()[0]);
    assert!(out.problem.raw_objectives(&out.design).is_ok());

    for (design, expect_kink) in [(&d, false), (&out.design, true)] {
        let t = sensitivity(
            design,
            &config.variables,
            &config.sensitivity_responses,
            &config.bump,
            config.sensitivity_step_mm,
            &NoProgress,
        )
        .unwrap();
        assert_eq!(t.variables.len(), 8);
        let mut kinks = 0;
        for (i, row) in t.derivative_per_mm.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                let (dm, dp) = (
                    t.derivative_minus_per_mm[i][j],
                    t.derivative_plus_per_mm[i][j],
                );
                assert!(v.is_finite() && dm.is_finite() && dp.is_finite());
                assert!(t.effect_pct[i][j].is_none_or(f64::is_finite));
                // The flag is the rule on the one-sided values: d+ and d-
                // as differences of R about the nominal.
                let h = t.step_mm;
                let n = t.nominal[j];
                let (_, _, ok) = classify(n - dm * h, n, n + dp * h, h);
                assert_eq!(ok, t.differentiable[i][j], "{} {}", t.variables[i], j);
                kinks += usize::from(!ok);
            }
        }
        assert_eq!(kinks > 0, expect_kink, "{}: {kinks} kinks", design.name);
    }
}

/// linkage.png of a strut (the drawing is one of the two places that ask
/// the type): its members named on the design pose, the strut from S to
/// T, and the kingpin axis from the ground plane through K up to the top
/// mount, passing through B (CONVENTIONS §10), one per pose.
#[test]
fn the_linkage_drawing_shows_the_strut_its_top_mount_and_the_kingpin_axis() {
    use ridesim::report::chart::LineStyle;
    use ridesim::report::kinematics::linkage_figure;
    use Hardpoint::*;
    let d = strut();
    let l = Linkage::new(&d).unwrap();
    let poses = [
        ("design".to_string(), l.pose(&l.design_state())),
        (
            "bump +30 mm".to_string(),
            l.pose(&l.solve(30.0, 0.0).unwrap()),
        ),
    ];
    let fig = linkage_figure(&d.name, l.hardpoints(), d.wheel.loaded_radius_mm, &poses);
    let (front, side) = (&fig.charts[0], &fig.charts[1]);
    for view in [front, side] {
        let notes: Vec<&str> = view.notes.iter().map(|n| n.text.as_str()).collect();
        assert_eq!(
            notes,
            [
                "lower arm",
                "strut",
                "upright",
                "tie rod",
                "wheel",
                "spring",
                "top mount",
                "kingpin axis",
                "ground (design ride height)"
            ]
        );
    }
    let top = d.hardpoints[StrutTopMount];
    let axes: Vec<_> = front
        .series
        .iter()
        .filter(|s| s.style == LineStyle::LineMarkers)
        .collect();
    assert_eq!(axes.len(), 2);
    for (axis, (_, pose)) in axes.iter().zip(&poses) {
        let [(gy, gz), (ty, tz)] = axis.points[..] else {
            panic!("{:?}", axis.points)
        };
        assert_eq!((ty, tz), (top.y, top.z));
        assert!((gz - pose.contact_point.z).abs() < 1e-9);
        // B on the drawn line (front view).
        let b = pose[LowerBallJoint];
        let cross = (ty - gy) * (b.z - gz) - (tz - gz) * (b.y - gy);
        assert!(
            cross.abs() < 1e-6 * (ty - gy).hypot(tz - gz).powi(2),
            "{cross}"
        );
    }
    // The strut: S to T, of the pose.
    let s = poses[0].1[StrutLowerMount];
    assert!(front
        .series
        .iter()
        .any(|x| x.points == [(s.y, s.z), (top.y, top.z)]));
}
