//! Library tests of the kinematics: the fast path against the independent
//! Newton solve, constraint residuals, finite differences, symmetry and
//! closed-form cases.

use nalgebra::{Matrix3, Vector3};
use ridesim::config::design::{load_design, parse_design};
use ridesim::kinematics::newton::NewtonSolver;
use ridesim::kinematics::*;

type V3 = Vector3<f64>;

fn paper(name: &str) -> Design {
    load_design(format!("scenarios/designs/{name}.toml")).unwrap()
}

/// Every fixed length of the linkage (paper eqs. 2-4) and of the rigid
/// upright, at a pose.
fn lengths(hp: &Hardpoints, p: &Pose) -> Vec<(&'static str, f64)> {
    let (b, e, g, i, h, j) = (
        p[Hardpoint::LowerBallJoint],
        p[Hardpoint::UpperBallJoint],
        p[Hardpoint::TieRodOuter],
        p[Hardpoint::TieRodInner],
        p[Hardpoint::WheelCenter],
        p[Hardpoint::SpindlePoint],
    );
    vec![
        ("A-B", (b - hp[Hardpoint::LowerFrontPivot]).norm()),
        ("C-B", (b - hp[Hardpoint::LowerRearPivot]).norm()),
        ("D-E", (e - hp[Hardpoint::UpperFrontPivot]).norm()),
        ("F-E", (e - hp[Hardpoint::UpperRearPivot]).norm()),
        ("I-G", (g - i).norm()),
        ("B-E", (e - b).norm()),
        ("B-G", (g - b).norm()),
        ("E-G", (g - e).norm()),
        ("B-H", (h - b).norm()),
        ("E-H", (h - e).norm()),
        ("G-H", (h - g).norm()),
        ("B-J", (j - b).norm()),
        ("E-J", (j - e).norm()),
        ("G-J", (j - g).norm()),
        ("H-J", (j - h).norm()),
    ]
}

fn design_pose(d: &Design) -> Pose {
    let l = Linkage::new(d).unwrap();
    l.pose(&l.design_state())
}

#[test]
fn fast_path_holds_every_length_and_agrees_with_newton() {
    for name in ["paper-original", "paper-optimized"] {
        let d = paper(name);
        let linkage = Linkage::new(&d).unwrap();
        let newton = NewtonSolver::new(&d).unwrap();
        let reference = lengths(&d.hardpoints, &design_pose(&d));
        // Bump -30..30 (rack 0) and rack -30..30 at a few travels.
        let mut cases: Vec<(f64, f64)> = (-30..=30).map(|t| (t as f64, 0.0)).collect();
        for t in [-20.0, 0.0, 25.0] {
            cases.extend((-12..=12).map(|r| (t, r as f64 * 2.5)));
        }
        let mut checked = 0;
        for (t, r) in cases {
            let state = linkage.solve(t, r).unwrap();
            let fast = linkage.pose(&state);
            // Constraint lengths held to 1e-9 mm.
            for ((n, l0), (_, l)) in reference.iter().zip(lengths(&d.hardpoints, &fast)) {
                assert!((l - l0).abs() < 1e-9, "{name} t={t} r={r}: {n} {l} vs {l0}");
            }
            // Travel at K met.
            let k0 = linkage.design_contact_point();
            assert!((fast.contact_point.z - k0.z - t).abs() < 1e-9);
            // The independent Newton solve, started from the design pose
            // (a nearby, not identical point), agrees to 1e-6 deg.
            let slow = newton.solve(t, r, &newton.design_pose()).unwrap();
            for (what, a, b) in [
                ("camber", fast.camber_deg(), slow.camber_deg()),
                ("toe", fast.toe_deg(), slow.toe_deg()),
                ("caster", fast.caster_deg(), slow.caster_deg()),
                ("kpi", fast.kpi_deg(), slow.kpi_deg()),
            ] {
                assert!(
                    (a - b).abs() < 1e-6,
                    "{name} t={t} r={r}: {what} {a} vs {b}"
                );
            }
            assert!((fast[Hardpoint::WheelCenter] - slow[Hardpoint::WheelCenter]).norm() < 1e-7);
            checked += 1;
        }
        assert_eq!(checked, 61 + 3 * 25);
    }
}

#[test]
fn sweep_points_equal_single_solves() {
    // Continuation along the sweep and a direct solve from the design land
    // on the same pose (one assembly branch).
    let d = paper("paper-original");
    let l = Linkage::new(&d).unwrap();
    let sweep = l.bump_sweep(&SweepRange::paper_bump()).unwrap();
    assert_eq!(sweep.points.len(), 61);
    for p in &sweep.points {
        let direct = l.bump_point(&l.solve(p.travel_mm, 0.0).unwrap());
        assert!((direct.camber_deg - p.camber_deg).abs() < 1e-9);
        assert!((direct.toe_deg - p.toe_deg).abs() < 1e-9);
    }
}

#[test]
fn static_values_of_the_paper_design_by_hand() {
    // B = (-10.2, 571.2, -129.3), E = (7.8, 555.2, 99.5): k = (18, -16, 228.8).
    // J = (0, 522, 0), H = (0, 622, 0): s = +y, camber = toe = 0, K = (0, 622, -300).
    // Kingpin meets z = -300 at 170.7/228.8 of k below B:
    // g = (-10.2 - 18 q, 571.2 + 16 q), q = 170.7/228.8.
    let d = paper("paper-original");
    let sweep = bump_sweep(&d, &SweepRange::paper_bump()).unwrap();
    let q = 170.7 / 228.8;
    let expect = [
        (Quantity::Camber, 0.0),
        (Quantity::Toe, 0.0),
        (Quantity::Caster, (18.0f64 / 228.8).atan().to_degrees()),
        (Quantity::Kpi, (16.0f64 / 228.8).atan().to_degrees()),
        (Quantity::ScrubRadius, 622.0 - (571.2 + 16.0 * q)),
        (Quantity::CasterOffset, 0.0 - (-10.2 - 18.0 * q)),
        (
            Quantity::MechanicalTrail,
            (10.2 + 18.0 * q) * (18.0f64 / 228.8).atan().cos(),
        ),
        (Quantity::HalfTrackChange, 0.0),
        (Quantity::WheelbaseChange, 0.0),
        (Quantity::SpringTravel, 0.0),
        (Quantity::WheelCenterTravel, 0.0),
    ];
    for (q, v) in expect {
        let got = sweep.static_value(q).unwrap();
        assert!((got - v).abs() < 1e-9, "{}: {got} vs {v}", q.name());
    }
    // At travel 0 on the grid the static value is that grid point.
    let p0 = sweep.points[30];
    assert_eq!(p0.travel_mm, 0.0);
    assert!((p0.camber_deg - sweep.static_value(Quantity::Camber).unwrap()).abs() < 1e-12);
}

/// The upright's rotation between two poses, from the B, E, G frames.
fn rotation_between(from: &Pose, to: &Pose) -> Matrix3<f64> {
    let frame = |p: &Pose| {
        let x = (p[Hardpoint::UpperBallJoint] - p[Hardpoint::LowerBallJoint]).normalize();
        let g = p[Hardpoint::TieRodOuter] - p[Hardpoint::LowerBallJoint];
        let y = (g - x * g.dot(&x)).normalize();
        Matrix3::from_columns(&[x, y, x.cross(&y)])
    };
    frame(to) * frame(from).transpose()
}

#[test]
fn roll_centre_velocity_matches_finite_differences() {
    // The analytic velocity of the wheel's material point at K, per unit
    // travel, equals the central difference of that point carried by the
    // solved poses at travel +-h (h = 1e-3 mm; error O(h^2) ~ 1e-8).
    for name in ["paper-original", "paper-optimized"] {
        let d = paper(name);
        let l = Linkage::new(&d).unwrap();
        for t in [-30.0, -10.0, 0.0, 15.0, 30.0] {
            let s = l.solve(t, 0.0).unwrap();
            let p = l.pose(&s);
            let h = 1e-3;
            let carried = |tt: f64| {
                let q = l.pose(&l.step(&s, tt, 0.0).unwrap());
                q[Hardpoint::LowerBallJoint]
                    + rotation_between(&p, &q) * (p.contact_point - p[Hardpoint::LowerBallJoint])
            };
            let fd: V3 = (carried(t + h) - carried(t - h)) / (2.0 * h);
            let v = l.contact_velocity_per_travel(&s);
            assert!((v.z - 1.0).abs() < 1e-12);
            assert!((fd - v).norm() < 1e-6, "{name} t={t}: fd {fd:?} vs {v:?}");
            // Roll-centre height from the finite-difference velocity.
            let pt = l.bump_point(&s);
            let rc_fd = p.contact_point.y * fd.y / fd.z;
            assert!((pt.roll_center_height_ground_mm - rc_fd).abs() < 1e-3);
            assert!(
                (pt.roll_center_height_body_mm - pt.roll_center_height_ground_mm - t).abs() < 1e-12
            );
        }
    }
}

#[test]
fn motion_ratio_matches_finite_differences_of_spring_length() {
    // motion ratio = -dL/d(travel), spring travel = L - L0 (CONVENTIONS §1).
    let d = paper("paper-original");
    let l = Linkage::new(&d).unwrap();
    let hp = &d.hardpoints;
    let l0 = (hp[Hardpoint::SpringUpper] - hp[Hardpoint::SpringLower]).norm();
    for t in [-25.0, 0.0, 20.0] {
        let s = l.solve(t, 0.0).unwrap();
        let len = |st: &SolverState| {
            (hp[Hardpoint::SpringUpper] - l.pose(st)[Hardpoint::SpringLower]).norm()
        };
        let h = 1e-3;
        let fd = -(len(&l.step(&s, t + h, 0.0).unwrap()) - len(&l.step(&s, t - h, 0.0).unwrap()))
            / (2.0 * h);
        let p = l.bump_point(&s);
        assert!((p.motion_ratio.unwrap() - fd).abs() < 1e-7, "t={t}");
        assert!((p.spring_travel_mm.unwrap() - (len(&s) - l0)).abs() < 1e-12);
        // The spring end stays on its arm: |A-S| and |C-S| constant.
        let sl = l.pose(&s)[Hardpoint::SpringLower];
        let sl0 = hp[Hardpoint::SpringLower];
        assert!(
            ((sl - hp[Hardpoint::LowerFrontPivot]).norm()
                - (sl0 - hp[Hardpoint::LowerFrontPivot]).norm())
            .abs()
                < 1e-9
        );
        assert!(
            ((sl - hp[Hardpoint::LowerRearPivot]).norm()
                - (sl0 - hp[Hardpoint::LowerRearPivot]).norm())
            .abs()
                < 1e-9
        );
    }
    // A coil-over on the lower arm, inboard of the ball joint: 0.6-0.8.
    let mr = bump_sweep(&d, &SweepRange::paper_bump())
        .unwrap()
        .static_value(Quantity::MotionRatio)
        .unwrap();
    assert!(mr > 0.6 && mr < 0.8, "{mr}");
}

/// A parallel, equal-arm linkage: both arms 300 mm long pivoting on
/// x-parallel axes straight above each other, the tie rod parallel and
/// equal to them. The upright translates without turning: camber, toe,
/// caster and KPI stay at their design values over the whole sweep.
fn parallelogram() -> Design {
    let mut d = paper("paper-original");
    let hp = &mut d.hardpoints;
    hp[Hardpoint::LowerFrontPivot] = V3::new(-150.0, 250.0, -130.0);
    hp[Hardpoint::LowerRearPivot] = V3::new(150.0, 250.0, -130.0);
    hp[Hardpoint::LowerBallJoint] = V3::new(0.0, 550.0, -130.0);
    hp[Hardpoint::UpperFrontPivot] = V3::new(-150.0, 250.0, 100.0);
    hp[Hardpoint::UpperRearPivot] = V3::new(150.0, 250.0, 100.0);
    hp[Hardpoint::UpperBallJoint] = V3::new(0.0, 550.0, 100.0);
    hp[Hardpoint::TieRodOuter] = V3::new(-70.0, 560.0, -100.0);
    hp[Hardpoint::TieRodInner] = V3::new(-70.0, 260.0, -100.0);
    d
}

#[test]
fn parallel_equal_arms_keep_the_wheel_upright() {
    let d = parallelogram();
    let sweep = bump_sweep(&d, &SweepRange::paper_bump()).unwrap();
    for q in [
        Quantity::Camber,
        Quantity::Toe,
        Quantity::Caster,
        Quantity::Kpi,
    ] {
        assert!(sweep.range(q).unwrap() < 1e-9, "{}", q.name());
    }
    // The wheel moves on a 300 mm circle: at travel t the half track
    // changes by sqrt(300^2 - t^2) - 300 (B starts level with its pivots).
    for p in &sweep.points {
        let t = p.travel_mm;
        let expect = (300.0f64 * 300.0 - t * t).sqrt() - 300.0;
        assert!((p.half_track_change_mm - expect).abs() < 1e-9, "t={t}");
        assert!((p.wheel_center_travel_mm - t).abs() < 1e-9);
        // Roll centre: v is tangent to the circle, v_y/v_z = -t/sqrt(..),
        // so the height above ground is K_y v_y / v_z.
        let ky = 622.0 + p.half_track_change_mm;
        let rc = ky * (-t / (300.0f64 * 300.0 - t * t).sqrt());
        assert!((p.roll_center_height_ground_mm - rc).abs() < 1e-6, "t={t}");
    }
}

#[test]
fn left_corner_is_the_mirror_image_under_the_rigid_rack() {
    // Independently: the mirrored hardpoints (y -> -y) solved by the Newton
    // reference with the left inner tie-rod point moved by the same +r as
    // the right one. Its toe and camber, read with the left corner's
    // outboard spin axis mirrored back (the same definitions), equal the
    // steer sweep's left values.
    let d = paper("paper-original");
    let sweep = steer_sweep(&d, &SweepRange::default_steer()).unwrap();
    let left = NewtonSolver::from_hardpoints(&d.hardpoints.mirrored(), d.wheel.loaded_radius_mm);
    let mut start = left.design_pose();
    // Walk outward from 0 in both directions.
    let mut order: Vec<&SteerPoint> = sweep.points.iter().filter(|p| p.rack_mm >= 0.0).collect();
    let mut neg: Vec<&SteerPoint> = sweep.points.iter().filter(|p| p.rack_mm < 0.0).collect();
    neg.reverse();
    order.extend(neg);
    for p in order {
        if p.rack_mm == -2.5 {
            start = left.design_pose();
        }
        let pose = left.solve(0.0, p.rack_mm, &start).unwrap();
        let s = pose.spin_axis;
        let back = V3::new(s.x, -s.y, s.z);
        let toe = (-back.x / back.y).atan().to_degrees();
        let camber = (-back.z / back.y).atan().to_degrees();
        assert!((toe - p.toe_left_deg).abs() < 1e-6, "rack {}", p.rack_mm);
        assert!(
            (camber - p.camber_left_deg).abs() < 1e-6,
            "rack {}",
            p.rack_mm
        );
        start = pose;
    }
    // A +y rack move pushes the right corner's steering arm (ahead of the
    // axle) outboard: toe-out on the right, toe-in on the left; the car
    // steers right and the inner (right) wheel turns more.
    let last = sweep.points.last().unwrap();
    assert_eq!(last.rack_mm, 30.0);
    assert!(last.toe_right_deg < 0.0 && last.toe_left_deg > 0.0);
    assert!(last.toe_right_deg.abs() > last.toe_left_deg.abs());
}

#[test]
fn rear_axle_flips_wheelbase_sign_and_has_no_steer() {
    let front = paper("paper-original");
    let mut rear = front.clone();
    rear.axle = Axle::Rear;
    let f = bump_sweep(&front, &SweepRange::paper_bump()).unwrap();
    let r = bump_sweep(&rear, &SweepRange::paper_bump()).unwrap();
    for (a, b) in f.points.iter().zip(&r.points) {
        assert_eq!(a.wheelbase_change_mm, -b.wheelbase_change_mm);
        assert_eq!(a.camber_deg, b.camber_deg);
    }
    assert!(f.range(Quantity::WheelbaseChange).unwrap() > 0.1);
    assert!(matches!(
        steer_sweep(&rear, &SweepRange::default_steer()),
        Err(KinematicsError::NotSteered)
    ));
}

#[test]
fn lock_up_and_unreachable_rack_are_errors_with_the_value() {
    let d = paper("paper-original");
    let l = Linkage::new(&d).unwrap();
    // The lower ball joint is 375 mm from its pivot axis: it cannot lift
    // the wheel 800 mm.
    match l.bump_sweep(&"-10:800:10".parse().unwrap()) {
        Err(KinematicsError::CannotAssemble {
            travel_mm,
            last_travel_mm,
            ..
        }) => {
            assert!(travel_mm > 300.0 && travel_mm <= 800.0, "{travel_mm}");
            assert_eq!(last_travel_mm, Some(travel_mm - 10.0));
        }
        other => panic!("expected a lock-up, got {:?}", other.map(|_| ())),
    }
    // A 364 mm tie rod cannot follow a 300 mm rack move.
    let e = match l.steer_sweep(&"-300:300:10".parse().unwrap()) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("expected an error"),
    };
    assert!(e.contains("cannot assemble") && e.contains("rack"), "{e}");
    match l.steer_sweep(&"0:300:10".parse().unwrap()) {
        Err(KinematicsError::CannotAssemble { rack_mm, .. })
        | Err(KinematicsError::CannotAssembleLeft { rack_mm, .. }) => {
            assert!(rack_mm.abs() > 30.0 && rack_mm.abs() <= 300.0)
        }
        other => panic!("expected an assembly error, got {:?}", other.map(|_| ())),
    }
}

#[test]
fn degenerate_designs_are_errors_never_panics() {
    let d = paper("paper-original");
    let mut nan = d.clone();
    nan.hardpoints[Hardpoint::UpperRearPivot].z = f64::NAN;
    assert!(matches!(
        Linkage::new(&nan),
        Err(KinematicsError::Design(_))
    ));
    let mut same = d.clone();
    same.hardpoints[Hardpoint::UpperRearPivot] = same.hardpoints[Hardpoint::UpperFrontPivot];
    assert!(Linkage::new(&same).is_err());
    let mut on_axis = d.clone();
    on_axis.hardpoints[Hardpoint::LowerBallJoint] = V3::new(0.0, 196.2, -134.3);
    assert!(Linkage::new(&on_axis).is_err());
    // Random hardpoint sets far beyond a GA's bounds: +-150 mm on the
    // paper's ten coordinates (and more): every call returns.
    let keys = [
        Hardpoint::LowerFrontPivot,
        Hardpoint::LowerRearPivot,
        Hardpoint::UpperFrontPivot,
        Hardpoint::UpperRearPivot,
        Hardpoint::TieRodOuter,
        Hardpoint::UpperBallJoint,
    ];
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    let (mut ok, mut failed) = (0, 0);
    for _ in 0..3000 {
        let mut x = d.clone();
        for k in keys {
            let p = &mut x.hardpoints[k];
            p.y += 150.0 * rnd();
            p.z += 150.0 * rnd();
        }
        let r = Linkage::new(&x).and_then(|l| {
            l.bump_sweep(&SweepRange::paper_bump())?;
            l.steer_sweep(&SweepRange::default_steer())
        });
        match r {
            Ok(_) => ok += 1,
            Err(_) => failed += 1,
        }
    }
    assert!(ok > 0 && failed > 0, "ok {ok} failed {failed}");
}

#[test]
fn hardpoints_are_indexed_by_the_named_points() {
    let mut d = paper("paper-original");
    // Every point of the paper design, the spring's included, in file
    // order: the double wishbone's table; no strut mount.
    let present: Vec<Hardpoint> = d.hardpoints.iter().map(|(p, _)| p).collect();
    assert_eq!(present, Hardpoint::ALL[..12].to_vec());
    let table: Vec<Hardpoint> = SuspensionKind::DoubleWishbone
        .points()
        .iter()
        .map(|r| r.point)
        .collect();
    assert_eq!(present, table);
    assert_eq!(d.hardpoints.get(Hardpoint::StrutTopMount), None);
    // A strut's points in its own file order.
    let s = paper("macpherson-front");
    let strut: Vec<&str> = s.hardpoints.iter().map(|(p, _)| p.name()).collect();
    assert_eq!(strut, SuspensionKind::MacPherson.keys());
    assert_eq!(s.hardpoints.get(Hardpoint::UpperBallJoint), None);
    assert_eq!(d.hardpoints[Hardpoint::LowerFrontPivot].y, 196.2);
    assert_eq!(
        d.hardpoints.coordinate(Hardpoint::LowerFrontPivot, Axis::Z),
        Some(-134.3)
    );
    d.hardpoints.get_mut(Hardpoint::TieRodOuter).unwrap().z = -75.0;
    assert_eq!(d.hardpoints[Hardpoint::TieRodOuter].z, -75.0);
    d.hardpoints.remove_spring();
    assert!(d.hardpoints.get(Hardpoint::SpringLower).is_none());
    assert_eq!(
        d.hardpoints.coordinate(Hardpoint::SpringUpper, Axis::X),
        None
    );
    assert_eq!(d.hardpoints.iter().count(), Hardpoint::REQUIRED_COUNT);
    // The mirror image flips y only.
    let m = d.hardpoints.mirrored();
    assert_eq!(m[Hardpoint::WheelCenter], V3::new(0.0, -622.0, 0.0));
}

#[test]
fn static_values_come_from_the_design_position_off_the_grid() {
    // A grid 5..30 that does not contain 0: the static value is still the
    // design position's (camber 0, caster atan(18/228.8)).
    let d = paper("paper-original");
    let s = bump_sweep(&d, &"5:30:5".parse().unwrap()).unwrap();
    assert_eq!(s.points.len(), 6);
    assert!(s.static_value(Quantity::Camber).unwrap().abs() < 1e-12);
    let caster = (18.0f64 / 228.8).atan().to_degrees();
    assert!((s.static_value(Quantity::Caster).unwrap() - caster).abs() < 1e-9);
    // A range built without `new` is still checked.
    let bad = SweepRange {
        min_mm: 0.0,
        max_mm: 1.0,
        step_mm: 0.0,
    };
    assert!(matches!(
        bump_sweep(&d, &bad),
        Err(KinematicsError::Sweep(SweepError::Step { .. }))
    ));
}

#[test]
fn ga_like_designs_agree_with_newton() {
    // 20 designs with the paper's ten coordinates moved within +-10 mm
    // (the GA's default bounds): every bump point's angles agree with the
    // independent Newton solve to 1e-6 deg, lengths held to 1e-9 mm.
    let base = paper("paper-original");
    let points = [
        Hardpoint::LowerFrontPivot,
        Hardpoint::LowerRearPivot,
        Hardpoint::UpperFrontPivot,
        Hardpoint::UpperRearPivot,
        Hardpoint::TieRodOuter,
    ];
    let mut seed = 99u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    for _ in 0..20 {
        let mut d = base.clone();
        for point in points {
            for axis in [Axis::Y, Axis::Z] {
                d.hardpoints[point][axis.index()] += 10.0 * rnd();
            }
        }
        let l = Linkage::new(&d).unwrap();
        let n = NewtonSolver::new(&d).unwrap();
        let reference = lengths(&d.hardpoints, &design_pose(&d));
        let mut prev = n.design_pose();
        for t in (0..=30).chain((-30..0).rev()) {
            let t = t as f64;
            if t == -1.0 {
                prev = n.design_pose();
            }
            let fast = l.pose(&l.solve(t, 0.0).unwrap());
            let slow = n.solve(t, 0.0, &prev).unwrap();
            for ((name, l0), (_, len)) in reference.iter().zip(lengths(&d.hardpoints, &fast)) {
                assert!((len - l0).abs() < 1e-9, "{name}");
            }
            assert!((fast.camber_deg() - slow.camber_deg()).abs() < 1e-6);
            assert!((fast.toe_deg() - slow.toe_deg()).abs() < 1e-6);
            assert!((fast.kpi_deg() - slow.kpi_deg()).abs() < 1e-6);
            assert!((fast.caster_deg() - slow.caster_deg()).abs() < 1e-6);
            prev = slow;
        }
    }
}

#[test]
fn spring_on_the_upper_arm_matches_finite_differences() {
    // A spring end on the upper arm (between its pivots and E) turns with
    // the upper arm; motion ratio -dL/dtravel by central differences.
    let mut d = paper("paper-original");
    d.spring_arm = SpringArm::Upper;
    d.hardpoints
        .set(Hardpoint::SpringLower, V3::new(0.0, 450.0, 90.0));
    d.hardpoints
        .set(Hardpoint::SpringUpper, V3::new(0.0, 420.0, 400.0));
    let l = Linkage::new(&d).unwrap();
    let hp = &d.hardpoints;
    let sl0 = hp[Hardpoint::SpringLower];
    for t in [-20.0, 0.0, 20.0] {
        let s = l.solve(t, 0.0).unwrap();
        let sl = l.pose(&s)[Hardpoint::SpringLower];
        // The end keeps its distances to D and F (it rides on the upper arm)
        // and to E.
        for pivot in [
            hp[Hardpoint::UpperFrontPivot],
            hp[Hardpoint::UpperRearPivot],
        ] {
            assert!(((sl - pivot).norm() - (sl0 - pivot).norm()).abs() < 1e-9);
        }
        let e = l.pose(&s)[Hardpoint::UpperBallJoint];
        assert!(((sl - e).norm() - (sl0 - hp[Hardpoint::UpperBallJoint]).norm()).abs() < 1e-9);
        let len = |st: &SolverState| {
            (hp[Hardpoint::SpringUpper] - l.pose(st)[Hardpoint::SpringLower]).norm()
        };
        let h = 1e-3;
        let fd = -(len(&l.step(&s, t + h, 0.0).unwrap()) - len(&l.step(&s, t - h, 0.0).unwrap()))
            / (2.0 * h);
        let mr = l.bump_point(&s).motion_ratio.unwrap();
        assert!((mr - fd).abs() < 1e-7, "t={t}: {mr} vs {fd}");
        assert!(mr > 0.0);
    }
}

#[test]
fn roll_centre_equals_the_front_view_instant_centre_construction() {
    // A planar linkage: pivot axes along x, B, E, H, J at x = 0, so the
    // upright moves in the y-z plane about the instant centre IC where the
    // arm lines meet (front view). The tie rod points at the IC, so at the
    // design position it does not turn the upright (zero bump steer rate).
    // Then the roll centre is where the line K-IC crosses y = 0.
    let mut d = paper("paper-original");
    let hp = &mut d.hardpoints;
    hp[Hardpoint::LowerFrontPivot] = V3::new(-150.0, 200.0, -130.0);
    hp[Hardpoint::LowerRearPivot] = V3::new(150.0, 200.0, -130.0);
    hp[Hardpoint::LowerBallJoint] = V3::new(0.0, 580.0, -120.0);
    hp[Hardpoint::UpperFrontPivot] = V3::new(-150.0, 260.0, 80.0);
    hp[Hardpoint::UpperRearPivot] = V3::new(150.0, 260.0, 80.0);
    hp[Hardpoint::UpperBallJoint] = V3::new(0.0, 560.0, 110.0);
    // Arm lines (y, z): lower through (200, -130) and (580, -120), upper
    // through (260, 80) and (560, 110).
    let (sl, su) = (10.0 / 380.0, 30.0 / 300.0);
    let ic_y = (80.0 - 260.0 * su - (-130.0 - 200.0 * sl)) / (sl - su);
    let ic_z = -130.0 + sl * (ic_y - 200.0);
    let g = V3::new(-70.0, 575.0, -100.0);
    let to_ic = V3::new(0.0, ic_y - g.y, ic_z - g.z).normalize();
    hp[Hardpoint::TieRodOuter] = g;
    hp[Hardpoint::TieRodInner] = g + to_ic * 350.0;
    let l = Linkage::new(&d).unwrap();
    let p = l.bump_point(&l.design_state());
    // K = (0, 622, -300): the line K-IC at y = 0.
    let rc = (ic_z + 300.0) * (0.0 - 622.0) / (ic_y - 622.0);
    assert!(ic_y < 0.0 && rc > 0.0, "ic ({ic_y}, {ic_z}), rc {rc}");
    assert!(
        (p.roll_center_height_ground_mm - rc).abs() < 1e-9,
        "{} vs {rc}",
        p.roll_center_height_ground_mm
    );
    // Zero bump-steer rate at design: toe changes only to second order.
    let toe = |t: f64| l.bump_point(&l.solve(t, 0.0).unwrap()).toe_deg;
    let rate = (toe(0.01) - toe(-0.01)) / 0.02;
    assert!(rate.abs() < 1e-6, "toe rate {rate} deg/mm");
}

const PAPER: &str = include_str!("../scenarios/designs/paper-original.toml");

#[test]
fn newton_holds_every_constraint_and_the_travel() {
    let d = parse_design(PAPER, "paper").unwrap();
    let n = NewtonSolver::new(&d).unwrap();
    let start = n.design_pose();
    // At the design point the design pose itself is the solution.
    let p0 = n.solve(0.0, 0.0, &start).unwrap();
    assert!((p0[Hardpoint::UpperBallJoint] - start[Hardpoint::UpperBallJoint]).norm() < 1e-12);
    for (t, r) in [(15.0, 0.0), (-25.0, 0.0), (0.0, 10.0), (20.0, -10.0)] {
        use Hardpoint::*;
        let p = n.solve(t, r, &start).unwrap();
        let hp = &d.hardpoints;
        let pairs = [
            (LowerBallJoint, LowerFrontPivot),
            (LowerBallJoint, LowerRearPivot),
            (UpperBallJoint, UpperFrontPivot),
            (UpperBallJoint, UpperRearPivot),
        ];
        for (moving, fixed) in pairs {
            let (moved, design) = (p[moving], hp[moving]);
            assert!(((moved - hp[fixed]).norm() - (design - hp[fixed]).norm()).abs() < 1e-10);
        }
        let tie = (p[TieRodOuter] - p[TieRodInner]).norm();
        assert!((tie - (hp[TieRodOuter] - hp[TieRodInner]).norm()).abs() < 1e-10);
        assert_eq!(p[TieRodInner].y, hp[TieRodInner].y + r);
        // Travel at K: 300 mm below H at design, K_z = -300 + t.
        assert!((p.contact_point.z - (-300.0 + t)).abs() < 1e-10);
        // Eq. (1): (H - J).(K - H) = 0.
        let eq1 = (p[WheelCenter] - p[SpindlePoint]).dot(&(p.contact_point - p[WheelCenter]));
        assert!(eq1.abs() < 1e-9);
    }
}

#[test]
fn newton_reports_an_unreachable_point() {
    let d = parse_design(PAPER, "paper").unwrap();
    let n = NewtonSolver::new(&d).unwrap();
    assert!(n.solve(2000.0, 0.0, &n.design_pose()).is_err());
}

/// The upright's twist per mm of travel (the interface the suspension
/// summary builds on): the velocity it gives every upright point equals
/// the central difference of that point over the solved poses at travel
/// +-1e-3 mm (O(h^2) ~ 1e-8), rack held, also off centre (rack 15 mm);
/// at K it is the contact velocity the roll centre uses.
fn twist_matches_finite_differences(d: &Design, upright: &[Hardpoint]) {
    let l = Linkage::new(d).unwrap();
    for (t, r) in [(-30.0, 0.0), (0.0, 0.0), (25.0, 0.0), (10.0, 15.0)] {
        let s = l.solve(t, r).unwrap();
        let twist = l.upright_twist(&s);
        let h = 1e-3;
        let up = l.pose(&l.step(&s, t + h, r).unwrap());
        let down = l.pose(&l.step(&s, t - h, r).unwrap());
        let now = l.pose(&s);
        for p in upright {
            let fd = (up[*p] - down[*p]) / (2.0 * h);
            let v = twist.velocity_of(&now[*p]);
            assert!(
                (fd - v).norm() < 1e-6,
                "{} t={t} r={r} {p}: {fd:?} vs {v:?}",
                d.name
            );
        }
        let vk = twist.velocity_of(&now.contact_point);
        let vk_ref = l.contact_velocity_per_travel(&s);
        assert!((vk - vk_ref).norm() < 1e-12, "{vk:?} vs {vk_ref:?}");
        assert!((vk.z - 1.0).abs() < 1e-12);
    }
}

#[test]
fn the_upright_twist_gives_every_upright_point_its_velocity() {
    use Hardpoint::*;
    for name in ["paper-original", "paper-optimized"] {
        twist_matches_finite_differences(
            &paper(name),
            &[
                LowerBallJoint,
                UpperBallJoint,
                TieRodOuter,
                WheelCenter,
                SpindlePoint,
            ],
        );
    }
}

#[test]
fn the_kingpin_axis_and_spring_state_of_a_double_wishbone() {
    // CONVENTIONS §1: k = E - B; the spring's length is |spring_upper -
    // spring_lower| of the pose, its travel L - L0 and MR bump.csv's.
    let d = paper("paper-original");
    let l = Linkage::new(&d).unwrap();
    assert_eq!(l.suspension(), SuspensionKind::DoubleWishbone);
    assert!(l.has_spring());
    let l0 = (d.hardpoints[Hardpoint::SpringUpper] - d.hardpoints[Hardpoint::SpringLower]).norm();
    for t in [-20.0, 0.0, 20.0] {
        let s = l.solve(t, 5.0).unwrap();
        let pose = l.pose(&s);
        let (lower, upper) = pose.kingpin_axis();
        assert_eq!(lower, pose[Hardpoint::LowerBallJoint]);
        assert_eq!(upper, pose[Hardpoint::UpperBallJoint]);
        let spring = l.spring(&s).unwrap();
        let len = (pose[Hardpoint::SpringUpper] - pose[Hardpoint::SpringLower]).norm();
        assert!((spring.length_mm - len).abs() < 1e-12);
        assert!((spring.travel_mm - (len - l0)).abs() < 1e-12);
        assert_eq!(Some(spring.motion_ratio), l.bump_point(&s).motion_ratio);
    }
    let mut bare = d.clone();
    bare.hardpoints.remove_spring();
    let l = Linkage::new(&bare).unwrap();
    assert!(!l.has_spring() && l.spring(&l.design_state()).is_none());
}
