//! The scenario loader against its messages: file, key, value, expectation.

use super::*;
use crate::vehicle::{HalfCar, Vehicle};

const PAPER: &str = r#"
name = "paper"
model = "half-car"
speeds_kmh = [40.0, 80.0]
duration_s = 120.0
step_s = 0.001
output_step_s = 0.005
seed = 1
[vehicle]
sprung_mass_kg = 480.0
cg_to_front_axle_m = 1.2
cg_to_rear_axle_m = 1.3
unsprung_mass_kg = 36.0
spring_rate_n_per_m = 16000.0
damping_n_s_per_m = 1400.0
tyre_rate_n_per_m = 160000.0
[road]
kind = "iso8608"
class = "C"
[frf]
segment_s = 20.0
max_frequency_hz = 30.0
"#;

fn parse(text: &str) -> Result<RideSetup, ScenarioError> {
    parse_scenario(text, Path::new("test.toml"))
}

#[test]
fn paper_scenario_parses_with_default_inertia() {
    let s = parse(PAPER).unwrap();
    assert_eq!(s.vehicle, Vehicle::Half(HalfCar::paper()));
    assert_eq!(s.steps(), 120_000);
    assert_eq!(s.output_every(), 5);
    assert_eq!(s.segment_len(), 20_000);
    assert_eq!(s.road_spacing_m, 0.01);
}

#[test]
fn per_axle_override_applies_to_one_axle() {
    let t = PAPER.replace(
        "[road]",
        "[vehicle.rear]\nspring_rate_n_per_m = 20000.0\n[road]",
    );
    let Vehicle::Half(h) = parse(&t).unwrap().vehicle else {
        panic!("half car expected")
    };
    assert_eq!(h.rear.spring_rate_n_per_m, 20000.0);
    assert_eq!(h.front.spring_rate_n_per_m, 16000.0);
}

fn message(text: &str) -> String {
    parse(text).unwrap_err().to_string()
}

#[test]
fn errors_name_file_key_value_and_expectation() {
    let m = message(&PAPER.replace("damping_n_s_per_m = 1400.0", "damping_n_s_per_m = -5.0"));
    assert!(
        m.starts_with("test.toml: vehicle.damping_n_s_per_m = -5: expected"),
        "{m}"
    );
    let m = message(&PAPER.replace("speeds_kmh = [40.0, 80.0]", "speeds_kmh = [40.0, 0.0]"));
    assert!(
        m.contains("speeds_kmh = [40.0, 0.0]") && m.contains("> 0"),
        "{m}"
    );
    let m = message(&PAPER.replace("step_s = 0.001", "step_s = 0.01"));
    assert!(m.contains("step_s = 0.01: expected <= 0.00916"), "{m}");
    let m = message(&PAPER.replace("duration_s = 120.0", "duration_s = 10.0"));
    assert!(
        m.contains("duration_s = 10: expected >= frf.segment_s = 20"),
        "{m}"
    );
    let m = message(&PAPER.replace("class = \"C\"", "class = \"Q\""));
    assert!(
        m.contains("road.class = \"Q\": expected an ISO 8608 class"),
        "{m}"
    );
    let m = message(&PAPER.replace("kind = \"iso8608\"", "kind = \"gravel\""));
    assert!(
        m.contains("road.kind = \"gravel\": expected \"iso8608\""),
        "{m}"
    );
    let m = message(&PAPER.replace("seed = 1\n", ""));
    assert!(m.contains("missing key `seed`"), "{m}");
    let m = message(&PAPER.replace("seed = 1\n", "seed = 1\nsed = 2\n"));
    assert!(m.contains("unknown key `sed`"), "{m}");
    let m = message(&PAPER.replace("[vehicle]\n", "[vehicle]\nsprung_mas_kg = 3.0\n"));
    assert!(m.contains("unknown key `vehicle.sprung_mas_kg`"), "{m}");
    let m = message(&PAPER.replace("output_step_s = 0.005", "output_step_s = 0.0025"));
    assert!(
        m.contains("output_step_s = 0.0025: expected a whole multiple"),
        "{m}"
    );
    let m = message(&PAPER.replace("output_step_s = 0.005", "output_step_s = 200.0"));
    assert!(
        m.contains("output_step_s = 200: expected <= duration_s = 120 s"),
        "{m}"
    );
    let quarter = PAPER
        .replace("\"half-car\"", "\"quarter-car\"")
        .replace("cg_to_front_axle_m = 1.2\ncg_to_rear_axle_m = 1.3\n", "");
    assert!(parse(&quarter).is_ok());
    let m = message(&quarter.replace(
        "[road]",
        "[vehicle.front]\nspring_rate_n_per_m = 1.0\n[road]",
    ));
    assert!(m.contains("unknown key `vehicle.front`"), "{m}");
    let m = message(&PAPER.replace("[vehicle]\n", "[vehicle]\npitch_inertia_kg_m2 = -1.0\n"));
    assert!(
        m.contains("vehicle.pitch_inertia_kg_m2 = -1: expected"),
        "{m}"
    );
    let m = message(&PAPER.replace("class = \"C\"", "class = \"C\"\ngd_n0_m3 = 1e-6"));
    assert!(
        m.contains("road.gd_n0_m3 = 0.000001: expected either class or gd_n0_m3"),
        "{m}"
    );
    let m = message("name = ");
    assert!(
        m.starts_with("test.toml: not valid TOML at line 1, column 8 (`name =`)"),
        "{m}"
    );
}

/// Parsed as if the file were in scenarios/, so `design` keys resolve
/// to scenarios/designs/ (tests run in the crate root).
fn parse_in_scenarios(text: &str) -> Result<RideSetup, ScenarioError> {
    parse_scenario(text, Path::new("scenarios/test.toml"))
}

const COUPLED: &str = "design = \"designs/paper-original.toml\"\ncoil_spring_rate_n_per_m = 30000.0\ndamper_rate_n_s_per_m = 2500.0\n";

#[test]
fn quarter_car_axle_can_be_design_coupled() {
    // MR0 = 0.7451011958993807 (paper-original, bump.csv at travel 0),
    // dMR/ds = 0.0442832 per m (CHECK-VALUES: 0.044286): the corner of
    // 480 kg carries W = 480 g, so k_w = 30000 MR0^2 + (W / MR0) dMR/ds =
    // 16655.27 + 279.60 N/m (CONVENTIONS §7), c_w = 2500 MR0^2 = 1387.94 N s/m.
    let quarter = PAPER
        .replace("\"half-car\"", "\"quarter-car\"")
        .replace("cg_to_front_axle_m = 1.2\ncg_to_rear_axle_m = 1.3\n", "")
        .replace(
            "spring_rate_n_per_m = 16000.0\ndamping_n_s_per_m = 1400.0\n",
            COUPLED,
        );
    let s = parse_in_scenarios(&quarter).unwrap();
    let Vehicle::Quarter(q) = s.vehicle else {
        panic!("quarter car expected")
    };
    let mr2 = 0.7451011958993807f64.powi(2);
    let geometric = 480.0 * 9.80665 / 0.7451011958993807 * 0.0442832;
    assert!(
        (q.axle.spring_rate_n_per_m / (30000.0 * mr2 + geometric) - 1.0).abs() < 1e-7,
        "{}",
        q.axle.spring_rate_n_per_m
    );
    assert!((q.axle.damping_n_s_per_m / (2500.0 * mr2) - 1.0).abs() < 1e-9);
    let d = s.front_design.unwrap();
    assert_eq!(
        d.design_file,
        Path::new("scenarios/designs/paper-original.toml")
    );
    assert_eq!(d.design_name, "paper-original");
}

#[test]
fn design_keys_follow_the_axle_tables() {
    // [vehicle] gives the design: the rear axle inherits it, and a
    // front design on the rear axle is an error naming where the key is.
    let t = PAPER.replace(
        "spring_rate_n_per_m = 16000.0\ndamping_n_s_per_m = 1400.0\n",
        COUPLED,
    );
    let m = parse_in_scenarios(&t).unwrap_err().to_string();
    assert!(
        m.contains("vehicle.design = \"designs/paper-original.toml\": expected a rear-axle design"),
        "{m}"
    );
    // ... unless the rear axle gives its own wheel rates.
    let t = t.replace(
        "[road]",
        "[vehicle.rear]\nspring_rate_n_per_m = 16000.0\ndamping_n_s_per_m = 1400.0\n[road]",
    );
    let s = parse_in_scenarios(&t).unwrap();
    assert!(s.front_design.is_some() && s.rear_design.is_none());
    // Both kinds in [vehicle] is an error even when the axles override.
    let t = t.replace("[vehicle]\n", "[vehicle]\nspring_rate_n_per_m = 1.0\n");
    let m = parse_in_scenarios(&t).unwrap_err().to_string();
    assert!(
        m.contains(
            "vehicle.design = \"designs/paper-original.toml\": expected either the wheel rates"
        ),
        "{m}"
    );
}
