//! The full car's `[vehicle]` table (CONVENTIONS §9): the body with its
//! roll inertia, and each axle's table with the per-wheel keys the half
//! car takes (wheel rates or a design coupling both the axle's corners)
//! plus `track_m` and `anti_roll_bar_n_per_m`; and the `[seat]` table.

use serde::Deserialize;

use crate::kinematics::Axle;
use crate::simulate::DynamicsKind;
use crate::vehicle::{FullAxle, FullCar, Seat, Vehicle, VehicleKeys, GRAVITY_M_S2};

use super::raw::{RawAxle, Written};
use super::vehicle::{AxleTable, VehicleRead};
use super::{ScenarioError, Source};

/// The full car's body in `[vehicle]`, and its axle tables.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFullBody {
    pub sprung_mass_kg: Option<Written<f64>>,
    pub pitch_inertia_kg_m2: Option<Written<f64>>,
    pub roll_inertia_kg_m2: Option<Written<f64>>,
    pub cg_to_front_axle_m: Option<Written<f64>>,
    pub cg_to_rear_axle_m: Option<Written<f64>>,
    pub front: Option<Written<toml::Table>>,
    pub rear: Option<Written<toml::Table>>,
}

/// The full car's own keys of an axle table, beside [`RawAxle`]'s.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFullAxle {
    pub track_m: Option<Written<f64>>,
    pub anti_roll_bar_n_per_m: Option<Written<f64>>,
}

/// `[seat]`: the seat surface's point from the CG (m).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSeat {
    pub forward_of_cg_m: Option<Written<f64>>,
    pub left_of_centre_m: Option<Written<f64>>,
    pub height_above_cg_m: Option<Written<f64>>,
}

impl Source<'_> {
    /// The full car's `[vehicle]` table and the designs of its coupled
    /// axles (a design on an axle couples both its corners, each carrying
    /// the corner's static load m_s g b / (2 (a+b)) front, m_s g a / (2
    /// (a+b)) rear).
    pub(super) fn full_vehicle(
        &self,
        value: &toml::Value,
        dynamics: DynamicsKind,
    ) -> Result<VehicleRead, ScenarioError> {
        let (body, shared): (RawFullBody, RawAxle) = self.read_split(value, "vehicle")?;
        let shared = AxleTable {
            raw: &shared,
            at: "vehicle".into(),
        };
        self.rate_kind(&shared)?;
        let (m, a, b, pitch) = self.pitch_body(
            &body.sprung_mass_kg,
            &body.cg_to_front_axle_m,
            &body.cg_to_rear_axle_m,
            &body.pitch_inertia_kg_m2,
            1400.0,
        )?;
        let number = |field: &Option<Written<f64>>, key: &str, expected: &str| {
            self.positive(field.as_ref(), &format!("vehicle.{key}"), expected)
        };
        let roll = number(
            &body.roll_inertia_kg_m2,
            "roll_inertia_kg_m2",
            "the body's roll inertia I_x > 0 in kg m^2 (required for a full car)",
        )?;
        let corner_load = |axle: Axle| {
            let lever = match axle {
                Axle::Front => b,
                Axle::Rear => a,
            };
            0.5 * m * GRAVITY_M_S2 * lever / (a + b)
        };
        let mut axles = Vec::new();
        for (axle, field) in [(Axle::Front, &body.front), (Axle::Rear, &body.rear)] {
            let at = format!("vehicle.{}", axle.name());
            let table = field.as_ref().ok_or_else(|| {
                self.missing(
                    &format!("{at}.track_m"),
                    "the axle's track (m, between its two contact points) in its table [vehicle.front] / [vehicle.rear]",
                )
            })?;
            let (extra, own): (RawFullAxle, RawAxle) = self.read_split(&table.value, &at)?;
            let own_table = AxleTable {
                raw: &own,
                at: at.clone(),
            };
            let (wheel, design, keys) = self.axle(
                &shared,
                Some(&own_table),
                axle,
                true,
                corner_load(axle),
                dynamics,
            )?;
            let track_m = self.positive(
                extra.track_m.as_ref(),
                &format!("{at}.track_m"),
                "the axle's track > 0 in m (between its two contact points; required for a full car)",
            )?;
            let bar_key = format!("{at}.anti_roll_bar_n_per_m");
            let bar_expected = "the anti-roll bar as its wheel-rate equivalent k_arb >= 0 in N/m (default 0: no bar)";
            let anti_roll_bar_n_per_m = self
                .number(extra.anti_roll_bar_n_per_m.as_ref(), &bar_key, bar_expected)?
                .unwrap_or(0.0);
            if !(anti_roll_bar_n_per_m.is_finite() && anti_roll_bar_n_per_m >= 0.0) {
                return Err(self.invalid(
                    &bar_key,
                    anti_roll_bar_n_per_m.to_string(),
                    bar_expected,
                ));
            }
            axles.push((
                FullAxle {
                    wheel,
                    track_m,
                    anti_roll_bar_n_per_m,
                },
                design,
                keys,
            ));
        }
        let (rear, rear_design, rear_keys) = axles.pop().expect("two axles");
        let (front, front_design, front_keys) = axles.pop().expect("two axles");
        let vehicle = Vehicle::Full(FullCar {
            sprung_mass_kg: m,
            pitch_inertia_kg_m2: pitch,
            roll_inertia_kg_m2: roll,
            cg_to_front_axle_m: a,
            cg_to_rear_axle_m: b,
            front,
            rear,
            seat: None,
        });
        let mut keys = VehicleKeys::of(&vehicle);
        keys.axles = vec![front_keys, rear_keys];
        Ok((vehicle, front_design, rear_design, keys))
    }

    /// The `[seat]` table: every key a finite distance (m), 0 when not
    /// given.
    pub(super) fn seat(&self, value: &toml::Value) -> Result<Seat, ScenarioError> {
        let raw: RawSeat = self.read_table(value, "seat")?;
        let read = |field: &Option<Written<f64>>, key: &str, what: &str| {
            let key = format!("seat.{key}");
            let expected = format!("{what} in m, a finite number");
            let v = self.number(field.as_ref(), &key, &expected)?.unwrap_or(0.0);
            if v.is_finite() {
                Ok(v)
            } else {
                Err(self.invalid(&key, v.to_string(), &expected))
            }
        };
        Ok(Seat {
            forward_of_cg_m: read(
                &raw.forward_of_cg_m,
                "forward_of_cg_m",
                "the seat surface's point forward of the CG",
            )?,
            left_of_centre_m: read(
                &raw.left_of_centre_m,
                "left_of_centre_m",
                "the seat surface's point left of the centre line",
            )?,
            height_above_cg_m: read(
                &raw.height_above_cg_m,
                "height_above_cg_m",
                "the seat surface's height above the CG",
            )?,
        })
    }
}

impl Source<'_> {
    /// The pitch-plane body of `[vehicle]` (half and full car): its mass,
    /// a, b and pitch inertia (default M a b); `example_kg` shows a mass in
    /// the message.
    pub(super) fn pitch_body(
        &self,
        sprung_mass_kg: &Option<Written<f64>>,
        cg_to_front_axle_m: &Option<Written<f64>>,
        cg_to_rear_axle_m: &Option<Written<f64>>,
        pitch_inertia_kg_m2: &Option<Written<f64>>,
        example_kg: f64,
    ) -> Result<(f64, f64, f64, f64), ScenarioError> {
        let number = |field: &Option<Written<f64>>, key: &str, expected: &str| {
            self.positive(field.as_ref(), &format!("vehicle.{key}"), expected)
        };
        let m = number(
            sprung_mass_kg,
            "sprung_mass_kg",
            &format!("the body mass in kg (e.g. {example_kg})"),
        )?;
        let a = number(
            cg_to_front_axle_m,
            "cg_to_front_axle_m",
            "the CG to front axle distance a in m",
        )?;
        let b = number(
            cg_to_rear_axle_m,
            "cg_to_rear_axle_m",
            "the CG to rear axle distance b in m",
        )?;
        let inertia = match pitch_inertia_kg_m2 {
            Some(_) => number(
                pitch_inertia_kg_m2,
                "pitch_inertia_kg_m2",
                "the pitch inertia > 0 in kg m^2",
            )?,
            None => m * a * b,
        };
        Ok((m, a, b, inertia))
    }
}
