//! The ride models' typed identifiers: their outputs ([`Channel`], each
//! named once, the CSV column derived from it) and their wheels ([`Wheel`],
//! one road input each), so that a run reads a model's road inputs and
//! outputs by what they are, whatever the model.

use crate::kinematics::Axle;

/// A model output (a row of the output map, a time-history column).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Channel {
    /// Body vertical acceleration at the CG, z'' (m/s^2).
    BodyAccel,
    /// Body pitch acceleration theta'' (rad/s^2).
    PitchAccel,
    /// Suspension travel at the axle, z_u - z_body (m, + bump).
    Travel(Axle),
    /// Dynamic tyre force at the axle, k_t (q - z_u) (N, + compression).
    TyreForce(Axle),
}

impl Channel {
    /// The CSV column name, with its unit: `body_accel_m_s2`.
    pub fn name(self) -> &'static str {
        match self {
            Channel::BodyAccel => "body_accel_m_s2",
            Channel::PitchAccel => "pitch_accel_rad_s2",
            Channel::Travel(Axle::Front) => "travel_front_m",
            Channel::Travel(Axle::Rear) => "travel_rear_m",
            Channel::TyreForce(Axle::Front) => "tyre_force_front_n",
            Channel::TyreForce(Axle::Rear) => "tyre_force_rear_n",
        }
    }
}

/// A wheel of a ride model: one road input (a column of the forcing
/// matrix), the road read where the wheel meets it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wheel {
    pub axle: Axle,
    /// How far behind the front axle the wheel meets the road (m): its
    /// input is the front one delayed by this distance over the speed
    /// (CONVENTIONS §4, paper eqs. 6-7).
    pub behind_front_axle_m: f64,
    /// The static tyre load (N): the tyre keeps contact while the dynamic
    /// tyre force stays above minus this.
    pub static_tyre_load_n: f64,
}

impl Wheel {
    /// The CSV column name of its road input: `road_front_m`.
    pub fn input_name(&self) -> &'static str {
        match self.axle {
            Axle::Front => "road_front_m",
            Axle::Rear => "road_rear_m",
        }
    }
}
