//! Scenario text builders shared by the ride tests.
#![allow(dead_code)]

use ridesim::simulate::RideSetup;
use std::path::Path;

use ridesim::config::scenario::parse_scenario;

/// Scenario settings the tests vary.
pub struct Case<'a> {
    pub model: &'a str,
    pub speeds_kmh: &'a str,
    pub duration_s: f64,
    pub step_s: f64,
    pub output_step_s: f64,
    pub seed: u64,
    pub vehicle: &'a str,
    pub road: &'a str,
    pub segment_s: f64,
}

pub const HALF_CAR: &str = r#"sprung_mass_kg = 480.0
cg_to_front_axle_m = 1.2
cg_to_rear_axle_m = 1.3
unsprung_mass_kg = 36.0
spring_rate_n_per_m = 16000.0
damping_n_s_per_m = 1400.0
tyre_rate_n_per_m = 160000.0"#;

pub const QUARTER_CAR: &str = r#"sprung_mass_kg = 240.0
unsprung_mass_kg = 36.0
spring_rate_n_per_m = 16000.0
damping_n_s_per_m = 1400.0
tyre_rate_n_per_m = 160000.0"#;

pub const CLASS_C: &str = "kind = \"iso8608\"\nclass = \"C\"";

impl Case<'_> {
    pub fn half_car() -> Case<'static> {
        Case {
            model: "half-car",
            speeds_kmh: "[40.0, 80.0]",
            duration_s: 120.0,
            step_s: 0.001,
            output_step_s: 0.005,
            seed: 1,
            vehicle: HALF_CAR,
            road: CLASS_C,
            segment_s: 20.0,
        }
    }

    pub fn quarter_car() -> Case<'static> {
        Case {
            model: "quarter-car",
            vehicle: QUARTER_CAR,
            ..Case::half_car()
        }
    }

    pub fn toml(&self) -> String {
        format!(
            "name = \"test\"\nmodel = \"{}\"\nspeeds_kmh = {}\nduration_s = {}\nstep_s = {}\n\
             output_step_s = {}\nseed = {}\n[vehicle]\n{}\n[road]\n{}\n[frf]\nsegment_s = {}\n\
             max_frequency_hz = 30.0\n",
            self.model,
            self.speeds_kmh,
            self.duration_s,
            self.step_s,
            self.output_step_s,
            self.seed,
            self.vehicle,
            self.road,
            self.segment_s
        )
    }

    pub fn scenario(&self) -> RideSetup {
        parse_scenario(&self.toml(), Path::new("test.toml")).expect("valid test scenario")
    }
}
