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

#[test]
fn impossible_values_are_refused_by_their_key_not_by_the_step_rule() {
    // Issue 16's slips, each caught where the scenario is read, naming the
    // key as the file gives it (the step rule used to answer with step_s).
    for (from, to, key) in [
        (
            "sprung_mass_kg = 480.0",
            "sprung_mass_kg = 0.48",
            "vehicle.sprung_mass_kg = 0.48",
        ),
        (
            "cg_to_front_axle_m = 1.2",
            "cg_to_front_axle_m = 1200.0",
            "vehicle.cg_to_front_axle_m = 1200",
        ),
        (
            "[vehicle]\n",
            "[vehicle]\npitch_inertia_kg_m2 = 1.0\n",
            "vehicle.pitch_inertia_kg_m2 = 1",
        ),
        // 16 N/m: a body frequency of 0.04 Hz, 150 m of static sag.
        (
            "spring_rate_n_per_m = 16000.0",
            "spring_rate_n_per_m = 16.0",
            "vehicle.spring_rate_n_per_m = 16",
        ),
        (
            "unsprung_mass_kg = 36.0",
            "unsprung_mass_kg = 1e6",
            "vehicle.unsprung_mass_kg = 1000000",
        ),
        // 1000 m^3: 4e6 times class C.
        ("class = \"C\"", "gd_n0_m3 = 1000.0", "road.gd_n0_m3 = 1000"),
    ] {
        let text = PAPER.replace(from, to);
        assert_ne!(text, PAPER, "{from}");
        let m = message(&text);
        assert!(m.starts_with(&format!("test.toml: {key}: expected")), "{m}");
        assert!(!m.contains("step_s"), "{m}");
    }
    // A per-axle value is named in the table that gives it.
    let m = message(&PAPER.replace(
        "[road]",
        "[vehicle.rear]\nspring_rate_n_per_m = 16.0\ndamping_n_s_per_m = 1400.0\n[road]",
    ));
    assert!(
        m.starts_with("test.toml: vehicle.rear.spring_rate_n_per_m = 16: expected"),
        "{m}"
    );
    // A coil-over's own rate, as written, behind a design-coupled axle.
    let t = PAPER.replace(
        "spring_rate_n_per_m = 16000.0\ndamping_n_s_per_m = 1400.0\n",
        "",
    )
    .replace(
        "[road]",
        &format!(
            "[vehicle.front]\n{}[vehicle.rear]\nspring_rate_n_per_m = 16000.0\ndamping_n_s_per_m = 1400.0\n[road]",
            COUPLED.replace("30000.0", "30.0")
        ),
    );
    let m = parse_in_scenarios(&t).unwrap_err().to_string();
    assert!(
        m.contains("vehicle.front.coil_spring_rate_n_per_m = 30.0: expected"),
        "{m}"
    );
    // The unusual is kept and warned about: 1.4 N s/m (N s/mm meant).
    let s = parse(&PAPER.replace("damping_n_s_per_m = 1400.0", "damping_n_s_per_m = 1.4")).unwrap();
    let w = s.warnings();
    assert!(
        w.iter()
            .any(|w| w.starts_with("vehicle.damping_n_s_per_m = 1.4: expected a damping ratio")),
        "{w:?}"
    );
    // The paper's own scenario has nothing to warn about.
    assert!(parse(PAPER).unwrap().warnings().is_empty());
}

#[test]
fn the_plausibility_messages_docs_ride_md_quotes_are_the_loaders() {
    // docs/ride.md quotes, under "Plausibility", the errors of four slips
    // (`error: s.toml: KEY = VALUE: ...`): each line is what the loader
    // says when the paper scenario gets that value.
    let docs = include_str!("../../../docs/ride.md");
    let quoted: Vec<&str> = docs
        .lines()
        .filter(|l| {
            (l.starts_with("error: s.toml: ") && l.contains("possible for a road vehicle"))
                || l.starts_with("error: s.toml: road.gd_n0_m3")
        })
        .collect();
    assert_eq!(quoted.len(), 4, "{quoted:?}");
    for line in quoted {
        let message = line.trim_start_matches("error: ");
        let (key, rest) = message["s.toml: ".len()..].split_once(" = ").unwrap();
        let value = rest.split(':').next().unwrap();
        let name = key.rsplit('.').next().unwrap();
        // As a TOML float.
        let value = if value.contains('.') {
            value.to_string()
        } else {
            format!("{value}.0")
        };
        let text = if name == "gd_n0_m3" {
            PAPER.replace("class = \"C\"", &format!("gd_n0_m3 = {value}"))
        } else {
            let old = PAPER
                .lines()
                .find(|l| l.starts_with(&format!("{name} = ")))
                .unwrap();
            PAPER.replace(old, &format!("{name} = {value}"))
        };
        let got = parse_scenario(&text, Path::new("s.toml"))
            .unwrap_err()
            .to_string();
        assert_eq!(got, message);
    }
}
