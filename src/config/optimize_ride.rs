//! The `[ride]` table of a study configuration (issue 10): the ride
//! scenario the ride objectives are taken on, read through the scenario
//! loader into the plain ride data of [`crate::optimize::ride::RideContext`].
//!
//! ```toml
//! [ride]
//! scenario = "paper-coil.toml"   # relative to the config's folder
//! speeds_kmh = [40.0, 80.0]      # optional; default: the scenario's
//! ```

use std::path::Path;

use serde::Deserialize;

use crate::field::FieldError;
use crate::optimize::config::RideSetting;
use crate::optimize::ride::{FullCarRide, RideContext};
use crate::road::{iso8608_class_gd_n0_m3, RoadSpec};
use crate::vehicle::{HalfCar, Vehicle};

use super::scenario::load_scenario;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawRide {
    scenario: Option<String>,
    speeds_kmh: Option<Vec<f64>>,
}

const SCENARIO_EXPECTED: &str =
    "a ride scenario file (relative to this file's folder): a half or full car on an ISO 8608 road whose front axle is design-coupled";

impl RawRide {
    /// The resolved `[ride]` table; `base_dir` is the config file's folder.
    pub(super) fn into_setting(self, base_dir: &Path) -> Result<RideSetting, FieldError> {
        let written = self
            .scenario
            .ok_or_else(|| FieldError::new("ride.scenario", "(missing)", SCENARIO_EXPECTED))?;
        let value = format!("{written:?}");
        let invalid = |why: String| FieldError::new("ride.scenario", value.clone(), why);
        let path = base_dir.join(&written);
        if !path.is_file() {
            return Err(invalid(format!(
                "{SCENARIO_EXPECTED}; {} is not a file",
                path.display()
            )));
        }
        let setup =
            load_scenario(&path).map_err(|e| invalid(format!("{SCENARIO_EXPECTED}: {e}")))?;
        let (vehicle, full_car) = match setup.vehicle {
            Vehicle::Half(h) => (h, None),
            // The full car's objectives come from its two-track response;
            // its in-phase half car is kept beside it.
            Vehicle::Full(f) => (
                HalfCar {
                    sprung_mass_kg: 0.5 * f.sprung_mass_kg,
                    pitch_inertia_kg_m2: 0.5 * f.pitch_inertia_kg_m2,
                    cg_to_front_axle_m: f.cg_to_front_axle_m,
                    cg_to_rear_axle_m: f.cg_to_rear_axle_m,
                    front: f.front.wheel,
                    rear: f.rear.wheel,
                },
                Some(FullCarRide {
                    car: f,
                    track_coherence: setup.road_tracks.coherence,
                }),
            ),
            Vehicle::Quarter(_) => {
                return Err(invalid(format!(
                    "{SCENARIO_EXPECTED}; {} is a {} (the ride objectives take the front travel with the rear input delayed by (a+b)/v)",
                    path.display(),
                    setup.model.as_str()
                )))
            }
        };
        let Some(front) = setup.front_design else {
            return Err(invalid(format!(
                "{SCENARIO_EXPECTED}; the front axle of {} gives its wheel rates directly (it needs design, coil_spring_rate_n_per_m and a damper)",
                path.display()
            )));
        };
        let road_gd_n0_m3 = match &setup.road {
            RoadSpec::Iso8608 {
                gd_n0_m3: Some(g), ..
            } => Some(*g),
            RoadSpec::Iso8608 {
                class: Some(c), ..
            } => iso8608_class_gd_n0_m3(c),
            _ => None,
        }
        .ok_or_else(|| {
            invalid(format!(
                "{SCENARIO_EXPECTED}; the road of {} is {} (the ride objectives integrate the ISO 8608 road's PSD)",
                path.display(),
                setup.road.kind()
            ))
        })?;
        let speeds_kmh = match self.speeds_kmh {
            None => setup.speeds_kmh.clone(),
            Some(v) => {
                if v.is_empty() || !v.iter().all(|x| x.is_finite() && *x > 0.0 && *x <= 1000.0) {
                    return Err(FieldError::new(
                        "ride.speeds_kmh",
                        format!("{v:?}"),
                        "a list of speeds > 0 up to 1000 km/h, e.g. [40.0, 80.0]",
                    ));
                }
                v
            }
        };
        Ok(RideSetting {
            scenario_file: path,
            context: RideContext {
                vehicle,
                full_car,
                coil: front.coil,
                road_gd_n0_m3,
                speeds_kmh,
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::TrackCoherence;

    #[test]
    fn a_full_car_scenario_gives_the_full_cars_ride_objectives() {
        // scenarios/full-car-nonlinear.toml: both front corners through
        // paper-original on the isotropic class C road. The ride context
        // keeps the full car and its coherence; evaluating paper-original
        // gives the wheel rate the scenario's coupling linearizes (k_coil
        // MR^2 + F_s0 dMR/ds at the corner load m_s g b / (2 (a+b))) and
        // the front-left travel spread of the full car's two-track
        // response with that rate.
        let raw: RawRide = toml::from_str("scenario = \"full-car-nonlinear.toml\"").unwrap();
        let setting = raw.into_setting(Path::new("scenarios")).unwrap();
        let ctx = &setting.context;
        let fc = ctx.full_car.expect("a full-car context");
        assert_eq!(fc.track_coherence, TrackCoherence::Isotropic);
        assert_eq!(ctx.speeds_kmh, [40.0, 80.0]);
        let setup = load_scenario(Path::new("scenarios/full-car-nonlinear.toml")).unwrap();
        let Vehicle::Full(linearized) = setup.vehicle else {
            panic!("a full car")
        };
        let design =
            crate::config::design::load_design(Path::new("scenarios/designs/paper-original.toml"))
                .unwrap();
        let q = ctx.quadrature();
        let values = ctx.evaluate(&design, &q).unwrap();
        let rate = linearized.front.wheel.spring_rate_n_per_m;
        assert!((values.wheel_rate_n_per_m / rate - 1.0).abs() < 1e-12);
        let expect =
            crate::optimize::ride::full_car::spectra(&linearized, fc.track_coherence, &q).unwrap();
        for (s, e) in values.speeds.iter().zip(&expect) {
            assert!((s.travel_rms_front_m / e.0 - 1.0).abs() < 1e-12);
            assert!((s.wk_rms_body_accel_m_s2 / e.1 - 1.0).abs() < 1e-12);
            assert!(s.toe_ride_rms_deg > 0.0 && s.toe_ride_rms_deg.is_finite());
        }
    }
}
