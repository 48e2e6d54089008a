//! The nonlinear full car (CONVENTIONS §7 per corner, §9) against
//! independent physics: its static equilibrium (the bars unloaded on a
//! flat road, the weight carried on an uneven start), small motion against
//! the linear full car linearized at the design position, energy
//! conservation without damping, the roll of a left-only bump, and the
//! mirror symmetry of the left corners (the right-hand design mirrored,
//! travel, camber and toe in the wheel's own signs).

use std::path::Path;
use std::sync::Arc;

use ridesim::config::design::load_design;
use ridesim::config::scenario::parse_scenario;
use ridesim::kinematics::{CornerTable, Linkage};
use ridesim::progress::NoProgress;
use ridesim::simulate::nonlinear::Rk4Stepper;
use ridesim::simulate::run::{run_speed, MemoryHistory};
use ridesim::simulate::RideSetup;
use ridesim::vehicle::curve::Curve;
use ridesim::vehicle::nonlinear::Suspension;
use ridesim::vehicle::{Channel, Corner, WheelQuantity, GRAVITY_M_S2};

const SCENARIO: &str = "scenarios/full-car-nonlinear.toml";

/// scenarios/full-car-nonlinear.toml at `kmh` for `duration_s`, its
/// `[road]` replaced by `road`, and `edit` applied to its text.
fn car(road: &str, duration_s: f64, kmh: f64, edit: impl Fn(String) -> String) -> RideSetup {
    let text = std::fs::read_to_string(SCENARIO).unwrap();
    let text = text
        .replace(
            "speeds_kmh = [40.0, 80.0]",
            &format!("speeds_kmh = [{kmh}]"),
        )
        .replace("duration_s = 120.0", &format!("duration_s = {duration_s}"))
        .replace(
            "segment_s = 20.0",
            &format!("segment_s = {}", (duration_s / 2.0).min(20.0)),
        )
        .replace("output_step_s = 0.005", "output_step_s = 0.001");
    let start = text.find("[road]").unwrap();
    let end = text.find("[frf]").unwrap();
    let text = edit(format!(
        "{}[road]\n{road}\n\n{}",
        &text[..start],
        &text[end..]
    ));
    parse_scenario(&text, Path::new(SCENARIO)).unwrap()
}

/// The front coil-over with a linear damper of the curve's slope at rest
/// (2600 N s/m) and no stops: the nonlinear corner whose only
/// nonlinearity is its geometry.
fn linear_damper(text: String) -> String {
    let a = text.find("damper_curve = [").unwrap();
    let b = text.find("track_m = 1.5").unwrap();
    format!(
        "{}damper_rate_n_s_per_m = 2600.0\n{}",
        &text[..a],
        &text[b..]
    )
}

fn bump(side: &str, height_m: f64) -> String {
    format!(
        "kind = \"bump\"\nheight_m = {height_m}\nlength_m = 0.5\nstart_m = 3.0\nside = \"{side}\""
    )
}

fn column(r: &ridesim::simulate::SpeedResult, c: Channel) -> usize {
    r.channels.iter().position(|x| *x == c).unwrap()
}

#[test]
fn static_equilibrium_unloads_the_bars_on_a_flat_road() {
    let s = car(&bump("both", 0.01), 2.0, 30.0, |t| t);
    let model = s.nonlinear_model().unwrap();
    // Level start: both front corners at the same static travel, the body
    // level, every acceleration zero, the bars unloaded.
    let x = model.static_state(&[0.0; 4]);
    let mut dx = [0.0; 14];
    model.derivative(&x, &[0.0; 4], &mut dx).unwrap();
    assert!(dx[7..].iter().all(|a| a.abs() < 1e-9), "{dx:?}");
    assert!(x[2].abs() < 1e-15, "roll {}", x[2]);
    let st = model.static_travel_m();
    assert_eq!(st[0], st[1]);
    assert_eq!(st[2], st[3]);
    assert_eq!(model.anti_roll_bars().len(), 2);
    // Each tyre at its static load: front W + m_u g = 0.5 1400 g 1.4 / 2.5
    // + 40 g = 4236.47 N, rear 0.5 1400 g 1.1 / 2.5 + 35 g = 3363.68 N.
    for (i, a) in model.axles.iter().enumerate() {
        let expect = if i < 2 {
            (0.5 * 1400.0 * 1.4 / 2.5 + 40.0) * GRAVITY_M_S2
        } else {
            (0.5 * 1400.0 * 1.1 / 2.5 + 35.0) * GRAVITY_M_S2
        };
        assert!((a.tyre_load_n(0.0, x[3 + i]) - expect).abs() < 1e-6);
    }
    // An uneven start (the road under the wheels out of plane by 10 mm of
    // warp): still at rest, the tyres carrying the whole weight (1400 + 2
    // 40 + 2 35 kg) g = 15200.31 N, the body's moments balanced, the
    // bars loaded.
    let road = [0.01, -0.01, 0.0, 0.0];
    let x = model.static_state(&road);
    model.derivative(&x, &road, &mut dx).unwrap();
    assert!(dx[7..].iter().all(|a| a.abs() < 1e-8), "{dx:?}");
    let total: f64 = (0..4)
        .map(|i| model.axles[i].tyre_load_n(road[i], x[3 + i]))
        .sum();
    assert!((total - 1550.0 * GRAVITY_M_S2).abs() < 1e-6, "{total}");
    let s_fl = x[3] - (x[0] + 1.1 * x[1] + 0.75 * x[2]);
    let s_fr = x[4] - (x[0] + 1.1 * x[1] - 0.75 * x[2]);
    assert!(
        (s_fl - s_fr).abs() > 1e-4,
        "front bar unloaded: {s_fl} {s_fr}"
    );
}

#[test]
fn small_motion_follows_the_linear_full_car() {
    // A 2 mm left-only bump at 30 km/h with a linear damper: the travel
    // stays within +-2 mm, where the corner's MR(s), camber and geometric
    // stiffness change by < 1 %. The nonlinear run about its static
    // equilibrium then follows the linear full car linearized at the design
    // position (CONVENTIONS §7: wheel rate k_coil MR^2 + F_s0 dMR/ds,
    // damping c MR^2): within 2 % of each output's peak.
    let road = bump("left", 0.002);
    let nonlinear = car(&road, 2.0, 30.0, linear_damper);
    let linear = car(&road, 2.0, 30.0, |t| {
        linear_damper(t).replace("dynamics = \"nonlinear\"", "dynamics = \"linear\"")
    });
    let (mut hn, mut hl) = (MemoryHistory::default(), MemoryHistory::default());
    let rn = run_speed(&nonlinear, 30.0, &mut hn, &NoProgress).unwrap();
    let rl = run_speed(&linear, 30.0, &mut hl, &NoProgress).unwrap();
    assert_eq!(hn.rows.len(), hl.rows.len());
    for c in [
        Channel::SeatAccelZ,
        Channel::RollAngle,
        Channel::PitchAccel,
        Channel::AtCorner(Corner::FRONT_LEFT, WheelQuantity::Travel),
        Channel::AtCorner(Corner::FRONT_RIGHT, WheelQuantity::Travel),
        Channel::AtCorner(Corner::REAR_LEFT, WheelQuantity::Travel),
        Channel::AtCorner(Corner::FRONT_LEFT, WheelQuantity::TyreForce),
    ] {
        let (i, j) = (column(&rn, c), column(&rl, c));
        let peak = hl.rows.iter().map(|r| r.2[j].abs()).fold(0.0, f64::max);
        let worst = hn
            .rows
            .iter()
            .zip(&hl.rows)
            .map(|(a, b)| (a.2[i] - b.2[j]).abs())
            .fold(0.0, f64::max);
        assert!(peak > 0.0, "{}", c.name());
        assert!(
            worst < 0.02 * peak,
            "{}: worst {worst} of peak {peak}",
            c.name()
        );
    }
}

#[test]
fn energy_is_conserved_without_damping() {
    // Dampers off, a flat road: the mechanical energy (kinetic, gravity,
    // coils, bars, tyres) of a body released from 15 mm heave, 0.01 rad
    // roll and a front-left wheel moving at 0.2 m/s stays constant to
    // RK4's error: 1e-6 of the energy put in over 2 s at 1 ms steps.
    let s = car(&bump("both", 0.01), 2.0, 30.0, |t| t);
    let mut model = s.nonlinear_model().unwrap();
    for a in model.axles.iter_mut() {
        match &mut a.suspension {
            Suspension::CoilOver(c) => c.damper = Curve::linear(0.0),
            Suspension::WheelRates {
                damping_n_s_per_m, ..
            } => *damping_n_s_per_m = 0.0,
        }
    }
    let road = [0.0; 4];
    let rest = model.static_state(&road);
    let e_rest = model.energy_j(&rest, &road).unwrap();
    let mut x = rest.clone();
    x[0] += 0.015;
    x[2] += 0.01;
    x[7 + 3] = 0.2;
    let e0 = model.energy_j(&x, &road).unwrap();
    let put_in = e0 - e_rest;
    assert!(put_in > 1.0, "{put_in} J");
    let mut stepper = Rk4Stepper::<14>::new(&model, &x, 0.001);
    let mut worst: f64 = 0.0;
    let mut max_roll: f64 = 0.0;
    for _ in 0..2000 {
        stepper.step(&road, &road, &road).unwrap();
        let e = model.energy_j(stepper.state(), &road).unwrap();
        worst = worst.max((e - e0).abs());
        max_roll = max_roll.max(stepper.state()[2].abs());
    }
    assert!(worst < 1e-6 * put_in, "drift {worst} J of {put_in} J");
    // It moved (undamped): the roll swings through its release value.
    assert!(max_roll > 0.009, "{max_roll}");
}

#[test]
fn a_left_bump_rolls_the_body_left_side_up_and_a_right_bump_mirrors_it() {
    // A 30 mm bump under the left wheels lifts the left side first: roll
    // (+ right side down, left side up, CONVENTIONS §9) turns positive.
    // The same bump under the right wheels is its mirror image: roll
    // opposite, and each left corner's travel, camber and toe (in the
    // wheel's own signs) equal the right corner's of the other run: to
    // 1e-9 of their peaks (the order of the sums over the wheels differs).
    let left = car(&bump("left", 0.03), 2.0, 30.0, |t| t);
    let right = car(&bump("right", 0.03), 2.0, 30.0, |t| t);
    let (mut hl, mut hr) = (MemoryHistory::default(), MemoryHistory::default());
    let rl = run_speed(&left, 30.0, &mut hl, &NoProgress).unwrap();
    run_speed(&right, 30.0, &mut hr, &NoProgress).unwrap();
    let roll = column(&rl, Channel::RollAngle);
    let first = hl
        .rows
        .iter()
        .map(|r| r.2[roll])
        .find(|v| v.abs() > 1e-3)
        .unwrap();
    assert!(first > 0.0, "first roll {first} deg");
    let mirrored = |q: WheelQuantity, axle_left: Corner, axle_right: Corner| {
        let (i, j) = (
            column(&rl, Channel::AtCorner(axle_left, q)),
            column(&rl, Channel::AtCorner(axle_right, q)),
        );
        let peak = hl.rows.iter().map(|r| r.2[i].abs()).fold(0.0, f64::max);
        let worst = hl
            .rows
            .iter()
            .zip(&hr.rows)
            .map(|(a, b)| (a.2[i] - b.2[j]).abs().max((a.2[j] - b.2[i]).abs()))
            .fold(0.0, f64::max);
        (worst, peak)
    };
    for q in [
        WheelQuantity::Travel,
        WheelQuantity::Camber,
        WheelQuantity::Toe,
        WheelQuantity::TyreLoad,
    ] {
        for (l, r) in [
            (Corner::FRONT_LEFT, Corner::FRONT_RIGHT),
            (Corner::REAR_LEFT, Corner::REAR_RIGHT),
        ] {
            if q != WheelQuantity::Travel && q != WheelQuantity::TyreLoad && l.axle.name() == "rear"
            {
                continue; // the rear corners have no design
            }
            let (worst, peak) = mirrored(q, l, r);
            let design = if q == WheelQuantity::Camber || q == WheelQuantity::Toe {
                // Alignment at rest is the design value, not zero.
                peak.max(1.0)
            } else {
                peak
            };
            assert!(worst <= 1e-9 * design, "{q:?} {l:?}: {worst} of {peak}");
        }
    }
    let worst_roll = hl
        .rows
        .iter()
        .zip(&hr.rows)
        .map(|(a, b)| (a.2[roll] + b.2[roll]).abs())
        .fold(0.0, f64::max);
    let peak_roll = hl.rows.iter().map(|r| r.2[roll].abs()).fold(0.0, f64::max);
    assert!(peak_roll > 0.05, "{peak_roll} deg");
    assert!(worst_roll <= 1e-9 * peak_roll, "{worst_roll}");
}

/// The left wheel's camber and toe from its spin axis s (unit, outboard)
/// in vehicle axes (x forward, y left, z up), in the wheel's own signs
/// (CONVENTIONS §1): camber + top outboard, toe + toe-in. `side` is +1 for
/// the left wheel, -1 for the right: outboard is +y on the left.
fn camber_toe_in_vehicle_axes(s: [f64; 3], side: f64) -> (f64, f64) {
    let outboard = side * s[1];
    // The top leans outboard when the outboard end of the axis dips; the
    // front turns in (toe-in) when the outboard end of the axis moves
    // forward: on the left the wheel's front then points to -y.
    (
        (-s[2] / outboard).atan().to_degrees(),
        (s[0] / outboard).atan().to_degrees(),
    )
}

#[test]
fn the_left_corner_is_the_mirror_image_with_the_wheels_own_signs() {
    // The right-hand design solved at travels of -40..40 mm, its pose taken
    // to vehicle axes (design frame x rearward, y outboard to the right: x_v
    // = -x, y_v = -y) and mirrored to the left (y_v -> -y_v). The left
    // wheel's camber and toe read in its own signs, and its contact
    // point's rise relative to the body, equal the right corner's table at
    // the same travel: so the left corner reads the right's tables over
    // its own travel. The model gives both front corners that one table.
    let design = load_design(Path::new("scenarios/designs/paper-original.toml")).unwrap();
    let linkage = Linkage::new(&design).unwrap();
    let table = CornerTable::tabulate(&linkage, None).unwrap();
    let k0 = linkage.pose(&linkage.design_state()).contact_point;
    for travel in [-40.0, -25.0, -10.0, 0.0, 10.0, 25.0, 40.0] {
        let pose = linkage.pose(&linkage.solve(travel, 0.0).unwrap());
        let s = pose.spin_axis;
        // Right wheel in vehicle axes, then its mirror image on the left.
        let right = [-s.x, -s.y, s.z];
        let left = [right[0], -right[1], right[2]];
        let (camber_r, toe_r) = camber_toe_in_vehicle_axes(right, -1.0);
        let (camber_l, toe_l) = camber_toe_in_vehicle_axes(left, 1.0);
        let at = table.sample(travel).unwrap();
        assert!((camber_r - at.camber_deg).abs() < 1e-7, "{travel}");
        assert!((toe_r - at.toe_deg).abs() < 1e-7, "{travel}");
        assert!(
            (camber_l - at.camber_deg).abs() < 1e-7,
            "{travel} mm: camber {camber_l} vs {}",
            at.camber_deg
        );
        assert!(
            (toe_l - at.toe_deg).abs() < 1e-7,
            "{travel} mm: toe {toe_l} vs {}",
            at.toe_deg
        );
        // Travel: the contact point's rise (z, unchanged by the mirror).
        assert!((pose.contact_point.z - k0.z - travel).abs() < 1e-6);
    }
    let s = car(&bump("both", 0.01), 2.0, 30.0, |t| t);
    let model = s.nonlinear_model().unwrap();
    let tables: Vec<Arc<CornerTable>> = model
        .axles
        .iter()
        .filter_map(|a| a.coil_over().map(|c| c.table.clone()))
        .collect();
    assert_eq!(tables.len(), 2);
    assert!(Arc::ptr_eq(&tables[0], &tables[1]));
    assert_eq!(model.axles[0].lateral_m, 0.75, "front left at y = +t/2");
    assert_eq!(model.axles[1].lateral_m, -0.75);
}
