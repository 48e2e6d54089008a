//! The linear 7-DOF full car (CONVENTIONS §9) against independent
//! physics: CHECK-VALUES' full-car section (natural frequencies, FRF
//! magnitudes), a hand-written roll model, the half car it reduces to in
//! phase, and the symmetry that keeps anti-phase input out of heave and
//! pitch.

use nalgebra::{Complex, DMatrix};
use ridesim::kinematics::Axle;
use ridesim::vehicle::frf::response_to;
use ridesim::vehicle::full_car::mode_name;
use ridesim::vehicle::{
    natural_modes, AxleParams, Channel, Corner, FullCar, HalfCar, LinearModel, TrackInput,
    WheelQuantity,
};

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

fn out(model: &LinearModel, c: Channel) -> usize {
    model.channel_index(c).unwrap()
}

/// The response to `input` at `f` Hz, 60 km/h.
fn response(model: &LinearModel, f: f64, kmh: f64, input: TrackInput) -> Vec<Complex<f64>> {
    let delays = model.input_delays_s(kmh / 3.6);
    let u = input.phasors(&model.wheels, &delays, TWO_PI * f);
    response_to(model, f, &u).unwrap().outputs
}

#[test]
fn natural_frequencies_and_their_names_match_check_values() {
    // CHECK-VALUES "Full car": heave 1.1822, pitch 1.2861, roll 1.9171,
    // front hop in phase 11.9172, anti-phase 12.5529, rear hop in phase
    // 12.6827, anti-phase 12.9112 Hz (to the table's 4 decimals).
    let model = FullCar::check_values_car().linear_model();
    let modes = natural_modes(&model).unwrap();
    let expect = [
        (1.1822, "heave"),
        (1.2861, "pitch"),
        (1.9171, "roll"),
        (11.9172, "front hop in phase"),
        (12.5529, "front hop anti-phase"),
        (12.6827, "rear hop in phase"),
        (12.9112, "rear hop anti-phase"),
    ];
    assert_eq!(modes.len(), 7);
    for (m, (f, name)) in modes.iter().zip(expect) {
        assert!(
            (m.frequency_hz - f).abs() < 6e-5,
            "{name}: {} Hz, expected {f}",
            m.frequency_hz
        );
        assert_eq!(mode_name(&model, m), name, "{} Hz", m.frequency_hz);
    }
}

#[test]
fn clamped_roll_stiffness_is_the_springs_and_bars() {
    // CHECK-VALUES: K_phi = (k_f/2 + k_arb,f) t_f^2 + (k_r/2 + k_arb,r) t_r^2
    // = (12000 + 12000) 2.25 + (11000 + 4000) 2.25 = 87750 N m/rad with the
    // wheels clamped: the (phi, phi) entry of K without the tyres.
    let model = FullCar::check_values_car().linear_model();
    assert!((model.stiffness[(2, 2)] - 87_750.0).abs() < 1e-6);
    // 2.1084 Hz on I_x = 500 kg m^2.
    let f = (87_750.0f64 / 500.0).sqrt() / TWO_PI;
    assert!((f - 2.1084).abs() < 5e-5, "{f}");
    assert_eq!(model.stiffness, model.stiffness.transpose());
    assert_eq!(model.damping, model.damping.transpose());
}

#[test]
fn frf_magnitudes_match_check_values_at_60_kmh() {
    // CHECK-VALUES "Full car", 60 km/h (tau = 0.15 s), per metre of track
    // displacement, at 0.5, 1, 1.5, 2, 5, 10 Hz; to 1e-4 relative (the
    // table's digits).
    let model = FullCar::check_values_car().linear_model();
    let freqs = [0.5, 1.0, 1.5, 2.0, 5.0, 10.0];
    let seat = out(&model, Channel::SeatAccelZ);
    let pitch = out(&model, Channel::PitchAccel);
    let roll = out(&model, Channel::RollAccel);
    let table: [(TrackInput, usize, [f64; 6]); 4] = [
        (
            TrackInput::InPhase,
            seat,
            [11.5774, 83.1743, 121.5105, 75.8195, 116.5106, 146.7622],
        ),
        (
            TrackInput::InPhase,
            pitch,
            [2.1690, 26.5450, 66.5176, 76.0752, 99.7612, 385.6369],
        ),
        (
            TrackInput::AntiPhase,
            seat,
            [4.8403, 22.8707, 71.9893, 140.4432, 92.6374, 35.9967],
        ),
        (
            TrackInput::AntiPhase,
            roll,
            [13.8295, 65.3448, 205.6839, 401.2662, 264.6783, 102.8478],
        ),
    ];
    for (input, k, expect) in table {
        for (f, e) in freqs.iter().zip(expect) {
            let g = response(&model, *f, 60.0, input)[k].norm();
            assert!(
                (g / e - 1.0).abs() < 1e-4,
                "{input:?} {} at {f} Hz: {g}, expected {e}",
                model.channels[k].name()
            );
        }
    }
    // Left track only = (in-phase + anti-phase) / 2: 8.2086, 52.5802,
    // 74.8463, 102.7561, 104.5596, 86.3164; the right track alone gives
    // 30.92 at 1 Hz (a sign slip in y would swap them).
    let left = [8.2086, 52.5802, 74.8463, 102.7561, 104.5596, 86.3164];
    for (f, e) in freqs.iter().zip(left) {
        let i = response(&model, *f, 60.0, TrackInput::InPhase)[seat];
        let a = response(&model, *f, 60.0, TrackInput::AntiPhase)[seat];
        let g = ((i + a) * 0.5).norm();
        assert!((g / e - 1.0).abs() < 1e-4, "left only {f} Hz: {g} vs {e}");
    }
    let i = response(&model, 1.0, 60.0, TrackInput::InPhase)[seat];
    let a = response(&model, 1.0, 60.0, TrackInput::AntiPhase)[seat];
    assert!((((i - a) * 0.5).norm() - 30.92).abs() < 0.005);
}

#[test]
fn anti_phase_input_excites_no_heave_or_pitch_and_in_phase_no_roll() {
    // The car is symmetric left to right: anti-phase input is antisymmetric
    // and so is its response (z, theta are symmetric coordinates: zero);
    // in-phase input gives no roll. Zero to round-off (1e-9 of the
    // response's own size).
    let model = FullCar::check_values_car().linear_model();
    let (z, th, phi) = (
        out(&model, Channel::BodyAccel),
        out(&model, Channel::PitchAccel),
        out(&model, Channel::RollAccel),
    );
    for f in [0.3, 1.2, 1.9, 4.0, 12.5, 25.0] {
        let anti = response(&model, f, 60.0, TrackInput::AntiPhase);
        let scale = anti[phi].norm();
        assert!(anti[z].norm() < 1e-9 * scale && anti[th].norm() < 1e-9 * scale);
        let fl = out(
            &model,
            Channel::AtCorner(Corner::FRONT_LEFT, WheelQuantity::Travel),
        );
        let fr = out(
            &model,
            Channel::AtCorner(Corner::FRONT_RIGHT, WheelQuantity::Travel),
        );
        assert!((anti[fl] + anti[fr]).norm() < 1e-9 * anti[fl].norm());
        let inp = response(&model, f, 60.0, TrackInput::InPhase);
        assert!(inp[phi].norm() < 1e-9 * inp[z].norm());
        assert!((inp[fl] - inp[fr]).norm() < 1e-9 * inp[fl].norm());
    }
}

/// The eigenfrequencies (Hz) of M^-1 K, sorted.
fn frequencies(m: &DMatrix<f64>, k: &DMatrix<f64>) -> Vec<f64> {
    let a = m.clone().try_inverse().unwrap() * k;
    let mut f: Vec<f64> = a
        .complex_eigenvalues()
        .iter()
        .map(|l| l.re.sqrt() / TWO_PI)
        .collect();
    f.sort_by(f64::total_cmp);
    f
}

#[test]
fn anti_phase_modes_are_those_of_a_hand_written_roll_model() {
    // The antisymmetric motion phi, d_f = z_FL = -z_FR, d_r = z_RL = -z_RR:
    // travel s_L = d - (t/2) phi = -s_R, so springs and bar store
    // (k + 2 k_arb) s_L^2 per axle and the tyres k_t d^2; the kinetic
    // energy is 1/2 I_x phi'^2 + m_u d'^2 per axle. Hence M = diag(I_x,
    // 2 m_uf, 2 m_ur) and K = [[sum 2 k_e (t/2)^2, -2 k_ef t_f/2, -2 k_er
    // t_r/2], [., 2 k_ef + 2 k_tf, 0], [., 0, 2 k_er + 2 k_tr]], k_e = k +
    // 2 k_arb. Its three frequencies are the full car's roll and the two
    // anti-phase hops, to 1e-9.
    let car = FullCar::check_values_car();
    let (f, r) = (&car.front, &car.rear);
    let ke = |a: &ridesim::vehicle::FullAxle| {
        a.wheel.spring_rate_n_per_m + 2.0 * a.anti_roll_bar_n_per_m
    };
    let (kf, kr) = (ke(f), ke(r));
    let (hf, hr) = (f.track_m / 2.0, r.track_m / 2.0);
    let m = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![
        car.roll_inertia_kg_m2,
        2.0 * f.wheel.unsprung_mass_kg,
        2.0 * r.wheel.unsprung_mass_kg,
    ]));
    let k = DMatrix::from_row_slice(
        3,
        3,
        &[
            2.0 * kf * hf * hf + 2.0 * kr * hr * hr,
            -2.0 * kf * hf,
            -2.0 * kr * hr,
            -2.0 * kf * hf,
            2.0 * kf + 2.0 * f.wheel.tyre_rate_n_per_m,
            0.0,
            -2.0 * kr * hr,
            0.0,
            2.0 * kr + 2.0 * r.wheel.tyre_rate_n_per_m,
        ],
    );
    let hand = frequencies(&m, &k);
    let model = car.linear_model();
    let modes = natural_modes(&model).unwrap();
    let anti: Vec<f64> = modes
        .iter()
        .filter(|m| {
            matches!(
                mode_name(&model, m),
                "roll" | "front hop anti-phase" | "rear hop anti-phase"
            )
        })
        .map(|m| m.frequency_hz)
        .collect();
    assert_eq!(anti.len(), 3);
    for (a, h) in anti.iter().zip(&hand) {
        assert!((a - h).abs() < 1e-9 * h, "{a} vs {h}");
    }
}

#[test]
fn symmetric_car_in_phase_is_the_half_car_with_half_the_body() {
    // In phase, each side of a symmetric car is the half car with half the
    // body's mass and pitch inertia and one wheel per axle: the CG heave,
    // the pitch and each wheel's travel equal the half car's to 1e-9
    // (bars unloaded: s_L = s_R).
    let car = FullCar::check_values_car();
    let half = HalfCar {
        sprung_mass_kg: car.sprung_mass_kg / 2.0,
        pitch_inertia_kg_m2: car.pitch_inertia_kg_m2 / 2.0,
        cg_to_front_axle_m: car.cg_to_front_axle_m,
        cg_to_rear_axle_m: car.cg_to_rear_axle_m,
        front: car.front.wheel,
        rear: car.rear.wheel,
    };
    let (fm, hm) = (car.linear_model(), half.linear_model());
    let pairs = [
        (Channel::BodyAccel, Channel::BodyAccel),
        (Channel::PitchAccel, Channel::PitchAccel),
        (
            Channel::AtCorner(Corner::FRONT_LEFT, WheelQuantity::Travel),
            Channel::Travel(Axle::Front),
        ),
        (
            Channel::AtCorner(Corner::REAR_RIGHT, WheelQuantity::Travel),
            Channel::Travel(Axle::Rear),
        ),
        (
            Channel::AtCorner(Corner::REAR_LEFT, WheelQuantity::TyreForce),
            Channel::TyreForce(Axle::Rear),
        ),
    ];
    for kmh in [40.0, 80.0] {
        for f in [0.4, 1.2, 3.0, 8.0, 12.0, 20.0] {
            let full = response(&fm, f, kmh, TrackInput::InPhase);
            let delays = hm.input_delays_s(kmh / 3.6);
            let h = ridesim::vehicle::frequency_response(&hm, f, &delays)
                .unwrap()
                .outputs;
            for (a, b) in pairs {
                let (x, y) = (full[out(&fm, a)], h[out(&hm, b)]);
                // (The tyre forces are per wheel: the same.)
                assert!(
                    (x - y).norm() < 1e-9 * y.norm().max(1e-12),
                    "{kmh} km/h {f} Hz {}: {x} vs {y}",
                    a.name()
                );
            }
        }
    }
}

#[test]
fn the_full_car_names_its_columns_and_sizes() {
    // The time-history columns of issue 18, in order.
    let model = FullCar::check_values_car().linear_model();
    assert_eq!(
        model.input_names(),
        [
            "road_front_left_m",
            "road_front_right_m",
            "road_rear_left_m",
            "road_rear_right_m"
        ]
    );
    assert_eq!(
        model.output_names(),
        [
            "body_accel_m_s2",
            "pitch_accel_rad_s2",
            "roll_accel_rad_s2",
            "roll_deg",
            "seat_accel_z_m_s2",
            "seat_accel_x_m_s2",
            "seat_accel_y_m_s2",
            "travel_front_left_m",
            "travel_front_right_m",
            "travel_rear_left_m",
            "travel_rear_right_m",
            "tyre_force_front_left_n",
            "tyre_force_front_right_n",
            "tyre_force_rear_left_n",
            "tyre_force_rear_right_n"
        ]
    );
    let ss = ridesim::vehicle::StateSpace::from_model(&model).unwrap();
    assert_eq!(
        (ss.n_states(), ss.n_inputs(), ss.n_outputs()),
        (FullCar::STATES, FullCar::INPUTS, FullCar::OUTPUTS)
    );
    // The corners at (x forward, y left): FL (a, +t/2), RR (-b, -t/2).
    let car = FullCar::check_values_car();
    assert_eq!(car.corner_position_m(Corner::FRONT_LEFT), (1.1, 0.75));
    assert_eq!(car.corner_position_m(Corner::REAR_RIGHT), (-1.4, -0.75));
    // Static loads: 1400 g 1.4 / 5 per front wheel, 1400 g 1.1 / 5 rear.
    let w = car.static_sprung_loads_n();
    let g = ridesim::vehicle::GRAVITY_M_S2;
    assert!((w[0] - 1400.0 * g * 1.4 / 5.0).abs() < 1e-9);
    assert!((w[3] - 1400.0 * g * 1.1 / 5.0).abs() < 1e-9);
    let _ = AxleParams::paper();
}

#[test]
fn a_bar_adds_two_k_arb_per_wheel_in_pure_roll_and_nothing_in_heave() {
    // CONVENTIONS §9: in pure roll each wheel feels k + 2 k_arb; in heave
    // (s_L = s_R) the bar is unloaded. The (phi, phi) entry grows by
    // k_arb t^2 for a bar of k_arb, the (z, z) entry not at all.
    let mut car = FullCar::check_values_car();
    let base = car.linear_model().stiffness;
    car.front.anti_roll_bar_n_per_m += 1000.0;
    let more = car.linear_model().stiffness;
    assert!((more[(2, 2)] - base[(2, 2)] - 1000.0 * 1.5 * 1.5).abs() < 1e-6);
    assert_eq!(more[(0, 0)], base[(0, 0)]);
    assert_eq!(more[(1, 1)], base[(1, 1)]);
}
