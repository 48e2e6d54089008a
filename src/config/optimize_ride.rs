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
use crate::optimize::ride::RideContext;
use crate::road::{iso8608_class_gd_n0_m3, RoadSpec};
use crate::vehicle::Vehicle;

use super::scenario::load_scenario;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawRide {
    scenario: Option<String>,
    speeds_kmh: Option<Vec<f64>>,
}

const SCENARIO_EXPECTED: &str =
    "a ride scenario file (relative to this file's folder): a half car on an ISO 8608 road whose front axle is design-coupled";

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
        let Vehicle::Half(vehicle) = setup.vehicle else {
            return Err(invalid(format!(
                "{SCENARIO_EXPECTED}; {} is a {} (the ride objectives take the half car's front travel with the rear input delayed by (a+b)/v)",
                path.display(),
                setup.model.as_str()
            )));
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
                coil: front.coil,
                road_gd_n0_m3,
                speeds_kmh,
            },
        })
    }
}
