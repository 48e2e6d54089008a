//! Runs of the linear full car (CONVENTIONS §9) against independent
//! physics: the half car it reduces to on identical tracks, CHECK-VALUES'
//! class C seat values, the two-input FRF estimates on their analytic
//! lines, and the sign of roll on a left-only bump.

use std::path::Path;

use ridesim::config::scenario::parse_scenario;
use ridesim::progress::NoProgress;
use ridesim::simulate::run::{run_speed, MemoryHistory, NoHistory};
use ridesim::simulate::RideSetup;
use ridesim::vehicle::{Channel, TrackInput};

/// The CHECK-VALUES car (scenarios/full-car.toml) with `road` and the
/// given duration, at `kmh`.
fn car(road: &str, duration_s: f64, kmh: f64) -> RideSetup {
    let text = std::fs::read_to_string("scenarios/full-car.toml").unwrap();
    let text = text
        .replace(
            "speeds_kmh = [40.0, 80.0, 120.0]",
            &format!("speeds_kmh = [{kmh}]"),
        )
        .replace("duration_s = 120.0", &format!("duration_s = {duration_s}"))
        .replace(
            "segment_s = 20.0",
            &format!("segment_s = {}", (duration_s / 2.0).min(20.0)),
        );
    let start = text.find("[road]").unwrap();
    let end = text.find("[frf]").unwrap();
    let text = format!("{}[road]\n{road}\n\n{}", &text[..start], &text[end..]);
    parse_scenario(&text, Path::new("scenarios/full-car.toml")).unwrap()
}

#[test]
fn identical_tracks_reproduce_the_half_car_with_half_the_body() {
    // A symmetric full car on identical tracks is two half cars side by
    // side, each with half the body's mass and pitch inertia, on the half
    // car's road (same seed): CG heave, pitch, travels and tyre forces
    // equal the half car's to 1e-9, and the body does not roll.
    let full = car(
        "kind = \"iso8608\"\nclass = \"C\"\ntrack_coherence = \"identical\"",
        20.0,
        60.0,
    );
    let half_text = r#"name = "half"
model = "half-car"
speeds_kmh = [60.0]
duration_s = 20.0
step_s = 0.001
output_step_s = 0.005
seed = 1
[vehicle]
sprung_mass_kg = 700.0
pitch_inertia_kg_m2 = 1050.0
cg_to_front_axle_m = 1.1
cg_to_rear_axle_m = 1.4
tyre_rate_n_per_m = 200000.0
[vehicle.front]
unsprung_mass_kg = 40.0
spring_rate_n_per_m = 24000.0
damping_n_s_per_m = 1500.0
[vehicle.rear]
unsprung_mass_kg = 35.0
spring_rate_n_per_m = 22000.0
damping_n_s_per_m = 1400.0
[road]
kind = "iso8608"
class = "C"
[frf]
segment_s = 20.0
max_frequency_hz = 30.0
"#;
    let half = parse_scenario(half_text, Path::new("half.toml")).unwrap();
    let (mut fh, mut hh) = (MemoryHistory::default(), MemoryHistory::default());
    let rf = run_speed(&full, 60.0, &mut fh, &NoProgress).unwrap();
    run_speed(&half, 60.0, &mut hh, &NoProgress).unwrap();
    assert_eq!(fh.rows.len(), hh.rows.len());
    // Full: body, pitch, roll acc, roll, seat z, x, y, travels FL FR RL RR,
    // tyre forces FL FR RL RR; half: body, pitch, travel f, r, tyre f, r.
    let pairs = [
        (0, 0),
        (1, 1),
        (7, 2),
        (8, 2),
        (9, 3),
        (10, 3),
        (11, 4),
        (14, 5),
    ];
    for ((_, fu, fy), (_, hu, hy)) in fh.rows.iter().zip(&hh.rows) {
        assert_eq!([fu[0], fu[2]], [hu[0], hu[1]]);
        for (i, j) in pairs {
            let scale = hy[j].abs().max(1e-3);
            assert!(
                (fy[i] - hy[j]).abs() < 1e-9 * scale,
                "{}: {} vs {}",
                rf.channels[i].name(),
                fy[i],
                hy[j]
            );
        }
        assert!(
            fy[2].abs() < 1e-9 && fy[3].abs() < 1e-9,
            "roll {} {}",
            fy[2],
            fy[3]
        );
    }
}

#[test]
fn seat_values_on_class_c_match_check_values() {
    // CHECK-VALUES "Full car", class C at 60 km/h, spectral rms over
    // 0.01-100 Hz for isotropic / identical / independent tracks: seat Wk z
    // 0.6357 / 0.6958 / 0.6205, We rx 0.3316 / 0 / 0.5208, We ry 0.1985 /
    // 0.2234 / 0.1579 rad/s^2, a_v 0.6738 / 0.7015 / 0.7048 m/s^2, FL travel
    // 10.465 / 10.768 / 9.460 mm. A 300 s run estimates each rms with a
    // statistical spread of a few per cent (the slowest content, the
    // 1.2-1.9 Hz body modes, gives some 500 independent cycles): within 7 %.
    for (coherence, expect) in [
        ("isotropic", [0.6357, 0.3316, 0.1985, 0.6738, 10.465]),
        ("identical", [0.6958, 0.0, 0.2234, 0.7015, 10.768]),
        ("independent", [0.6205, 0.5208, 0.1579, 0.7048, 9.460]),
    ] {
        let s = car(
            &format!("kind = \"iso8608\"\nclass = \"C\"\ntrack_coherence = \"{coherence}\""),
            300.0,
            60.0,
        );
        let r = run_speed(&s, 60.0, &mut NoHistory, &NoProgress).unwrap();
        let seat = r.seat.unwrap();
        let fl = r
            .output_rms_of(r.wheel_channel(0, ridesim::vehicle::WheelQuantity::Travel))
            .unwrap();
        let got = [
            seat.wk_rms_seat_z_m_s2,
            seat.we_rms_roll_rad_s2,
            seat.we_rms_pitch_rad_s2,
            seat.comfort_total_m_s2,
            1e3 * fl,
        ];
        eprintln!("{coherence}: {got:?} vs {expect:?}");
        for (name, g, e) in [
            ("Wk z", got[0], expect[0]),
            ("We rx", got[1], expect[1]),
            ("We ry", got[2], expect[2]),
            ("a_v", got[3], expect[3]),
            ("FL travel", got[4], expect[4]),
        ] {
            if e == 0.0 {
                assert!(g < 1e-9, "{coherence} {name}: {g}");
            } else {
                assert!((g / e - 1.0).abs() < 0.07, "{coherence} {name}: {g} vs {e}");
            }
        }
        // Fore-aft and lateral at h = 0: none.
        assert_eq!(seat.wd_rms_seat_x_m_s2, 0.0);
    }
}

#[test]
fn two_input_estimates_lie_on_the_analytic_lines_where_coherent() {
    // 300 s at 80 km/h on isotropic class C: where an output's multiple
    // coherence with q_avg and q_hd exceeds 0.9, its two-input H1 gains lie
    // within 1 dB of the analytic in-phase and anti-phase gains (where the
    // input carries at least POOR_ANTI_PHASE_SHARE = 10 % of the road power:
    // below, the estimate of that input's gain is known to be poor and the
    // chart says so), and where that input gives most (>= 50 %) of the
    // output's power (|H|^2 G_input from the analytic gains). A minor
    // contributor's gain is estimated less well: the seat's anti-phase gain
    // near 1.4 Hz, where q_hd gives a fifth of the seat's power, lies 1.0-1.1
    // dB above its line in 300 s (not asserted here).
    let s = car("kind = \"iso8608\"\nclass = \"C\"", 300.0, 80.0);
    let r = run_speed(&s, 80.0, &mut NoHistory, &NoProgress).unwrap();
    let mut checked = 0;
    for row in &r.track_frf {
        if row.frequency_hz < 0.5 || row.frequency_hz > 20.0 {
            continue;
        }
        for channel in [Channel::SeatAccelZ, Channel::RollAccel, Channel::PitchAccel] {
            let g = row.of(channel).unwrap();
            if g.coherence <= 0.9 {
                continue;
            }
            // The road's own anti-phase share (1 - rho) / 2 at n = f / v.
            let rho = ridesim::road::isotropic_coherency(row.frequency_hz / (80.0 / 3.6), 1.5);
            let share = 0.5 * (1.0 - rho);
            for (input, est, ana, power) in [
                (
                    TrackInput::InPhase,
                    g.in_phase_gain,
                    g.in_phase_gain_analytic,
                    1.0 - share,
                ),
                (
                    TrackInput::AntiPhase,
                    g.anti_phase_gain,
                    g.anti_phase_gain_analytic,
                    share,
                ),
            ] {
                // Skip a gain that is nothing (pitch anti-phase, roll in
                // phase) and a minor contributor.
                let own = ana * ana * power;
                let total = g.in_phase_gain_analytic.powi(2) * (1.0 - share)
                    + g.anti_phase_gain_analytic.powi(2) * share;
                if own < 0.5 * total
                    || power < ridesim::report::ride::full_car_charts::POOR_ANTI_PHASE_SHARE
                {
                    continue;
                }
                let db = 20.0 * (est / ana).log10();
                assert!(
                    db.abs() < 1.0,
                    "{} {input:?} at {} Hz: {est} vs {ana} ({db:.2} dB, coherence {})",
                    channel.name(),
                    row.frequency_hz,
                    g.coherence
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 200, "only {checked} gains checked");
}

#[test]
fn a_left_only_bump_rolls_the_body_left_side_up_first() {
    // A 50 mm half-sine bump under the left wheels only: the front-left
    // wheel climbs first and pushes its body corner up, so the body rolls
    // left side up, phi > 0 (CONVENTIONS §9: + right side down); the right
    // wheels see no road, so the right travel stays far below the left.
    let s = car(
        "kind = \"bump\"\nheight_m = 0.05\nlength_m = 0.5\nstart_m = 5.0\nside = \"left\"",
        3.0,
        30.0,
    );
    let mut h = MemoryHistory::default();
    let r = run_speed(&s, 30.0, &mut h, &NoProgress).unwrap();
    let roll = r
        .channels
        .iter()
        .position(|c| *c == Channel::RollAngle)
        .unwrap();
    let first = h
        .rows
        .iter()
        .map(|(_, _, y)| y[roll])
        .find(|v| v.abs() > 1e-3)
        .unwrap();
    assert!(first > 0.0, "first roll {first} deg");
    // Inputs: the left tracks carry the bump, the right ones nothing.
    let peak = |i: usize| {
        h.rows
            .iter()
            .map(|(_, u, _)| u[i].abs())
            .fold(0.0, f64::max)
    };
    assert!((peak(0) - 0.05).abs() < 1e-3 && peak(1) == 0.0 && peak(3) == 0.0);
    let travel = |i: usize| r.output_max_abs[7 + i];
    assert!(
        travel(0) > 5.0 * travel(1),
        "{} vs {}",
        travel(0),
        travel(1)
    );
}

#[test]
fn bad_full_car_keys_get_one_line_errors_naming_the_key() {
    // Each message names the file, the key, the value and what is expected.
    let text = std::fs::read_to_string("scenarios/full-car.toml").unwrap();
    let err = |t: String| {
        parse_scenario(&t, Path::new("scenarios/full-car.toml"))
            .unwrap_err()
            .to_string()
    };
    let e = err(text.replace(
        "track_m = 1.5\nanti_roll_bar_n_per_m = 12000.0",
        "anti_roll_bar_n_per_m = 12000.0",
    ));
    assert!(
        e.contains("vehicle.front.track_m") && e.contains("required"),
        "{e}"
    );
    let e = err(text.replace(
        "anti_roll_bar_n_per_m = 4000.0",
        "anti_roll_bar_n_per_m = -1.0",
    ));
    assert!(e.contains("vehicle.rear.anti_roll_bar_n_per_m = -1"), "{e}");
    let e = err(text.replace("roll_inertia_kg_m2 = 500.0\n", ""));
    assert!(e.contains("vehicle.roll_inertia_kg_m2"), "{e}");
    let e = err(text.replace(
        "track_coherence = \"isotropic\"",
        "track_coherence = \"random\"",
    ));
    assert!(
        e.contains("road.track_coherence = \"random\"") && e.contains("identical"),
        "{e}"
    );
    let e = err(text.replace("left_of_centre_m = 0.35", "left_of_centre_m = \"x\""));
    assert!(e.contains("seat.left_of_centre_m"), "{e}");
    // A half car takes neither a seat nor a track layout.
    let paper = std::fs::read_to_string("scenarios/paper.toml").unwrap();
    let e = err(format!("{paper}\n[seat]\nforward_of_cg_m = 0.3\n"));
    assert!(e.contains("seat") && e.contains("full-car"), "{e}");
    let e = err(paper.replace(
        "class = \"C\"",
        "class = \"C\"\ntrack_coherence = \"independent\"",
    ));
    assert!(
        e.contains("road.track_coherence") && e.contains("one track"),
        "{e}"
    );
}

#[test]
fn a_two_track_profile_drives_each_side_and_a_one_track_profile_warns() {
    // A profile CSV with elevation_left_m and elevation_right_m: a 20 mm
    // triangle under the left track at 10-10.5 m, the right track flat. The
    // left wheels read the left track (peak 0.02 m), the right ones
    // nothing, and the body rolls left side up first (CONVENTIONS §9).
    let dir = tempfile::tempdir().unwrap();
    let two = dir.path().join("two.csv");
    std::fs::write(
        &two,
        "distance_m,elevation_left_m,elevation_right_m\n0,0,0\n10,0,0\n10.25,0.02,0\n10.5,0,0\n200,0,0\n",
    )
    .unwrap();
    let s = car(
        &format!("kind = \"profile\"\nfile = {:?}", two.display().to_string()),
        3.0,
        36.0,
    );
    assert!(s.warnings().iter().all(|w| !w.contains("one track")));
    let mut h = MemoryHistory::default();
    let r = run_speed(&s, 36.0, &mut h, &NoProgress).unwrap();
    let peak = |i: usize| {
        h.rows
            .iter()
            .map(|(_, u, _)| u[i].abs())
            .fold(0.0, f64::max)
    };
    assert!((peak(0) - 0.02).abs() < 1e-9 && (peak(2) - 0.02).abs() < 1e-9);
    assert_eq!((peak(1), peak(3)), (0.0, 0.0));
    let roll = r
        .channels
        .iter()
        .position(|c| *c == Channel::RollAngle)
        .unwrap();
    let first = h
        .rows
        .iter()
        .map(|(_, _, y)| y[roll])
        .find(|v| v.abs() > 1e-4)
        .unwrap();
    assert!(first > 0.0, "first roll {first} deg");
    // A one-track profile drives both sides, with a warning.
    let one = dir.path().join("one.csv");
    std::fs::write(&one, "distance_m,elevation_m\n0,0\n200,0.01\n").unwrap();
    let s = car(
        &format!("kind = \"profile\"\nfile = {:?}", one.display().to_string()),
        3.0,
        36.0,
    );
    assert!(
        s.warnings().iter().any(|w| w.contains("one track")),
        "{:?}",
        s.warnings()
    );
    // A half car refuses a two-track profile, naming the file.
    let half = std::fs::read_to_string("scenarios/paper.toml").unwrap();
    let start = half.find("[road]").unwrap();
    let end = half.find("[frf]").unwrap();
    let text = format!(
        "{}[road]\nkind = \"profile\"\nfile = {:?}\n\n{}",
        &half[..start],
        two.display().to_string(),
        &half[end..]
    );
    let e = parse_scenario(&text, Path::new("scenarios/paper.toml"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("two-track") && e.contains("two.csv"), "{e}");
}
