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
    /// Nonlinear runs (CONVENTIONS §7), per design-coupled axle: camber
    /// (deg), toe (deg), half-track change (mm), motion ratio, coil-over
    /// length (mm), and the forces along the coil-over axis (N, + pushing
    /// it longer) of the spring, the damper, the bump and the rebound stop.
    Camber(Axle),
    Toe(Axle),
    HalfTrackChange(Axle),
    MotionRatio(Axle),
    CoiloverLength(Axle),
    SpringForce(Axle),
    DamperForce(Axle),
    BumpStopForce(Axle),
    ReboundStopForce(Axle),
    /// Nonlinear runs, every axle: the absolute tyre load (N, >= 0: zero
    /// while the tyre is off the road).
    TyreLoad(Axle),
}

impl Channel {
    /// The design-coupled corner's channels of a nonlinear run, in the
    /// time-history order (issue 9): alignment, geometry, axis forces.
    pub fn corner_channels(axle: Axle) -> [Channel; 9] {
        [
            Channel::Camber(axle),
            Channel::Toe(axle),
            Channel::HalfTrackChange(axle),
            Channel::MotionRatio(axle),
            Channel::CoiloverLength(axle),
            Channel::SpringForce(axle),
            Channel::DamperForce(axle),
            Channel::BumpStopForce(axle),
            Channel::ReboundStopForce(axle),
        ]
    }

    /// The CSV column name, with its unit: `body_accel_m_s2`.
    pub fn name(self) -> &'static str {
        match self {
            Channel::BodyAccel => "body_accel_m_s2",
            Channel::PitchAccel => "pitch_accel_rad_s2",
            Channel::Travel(Axle::Front) => "travel_front_m",
            Channel::Travel(Axle::Rear) => "travel_rear_m",
            Channel::TyreForce(Axle::Front) => "tyre_force_front_n",
            Channel::TyreForce(Axle::Rear) => "tyre_force_rear_n",
            Channel::Camber(Axle::Front) => "camber_front_deg",
            Channel::Camber(Axle::Rear) => "camber_rear_deg",
            Channel::Toe(Axle::Front) => "toe_front_deg",
            Channel::Toe(Axle::Rear) => "toe_rear_deg",
            Channel::HalfTrackChange(Axle::Front) => "half_track_change_front_mm",
            Channel::HalfTrackChange(Axle::Rear) => "half_track_change_rear_mm",
            Channel::MotionRatio(Axle::Front) => "motion_ratio_front",
            Channel::MotionRatio(Axle::Rear) => "motion_ratio_rear",
            Channel::CoiloverLength(Axle::Front) => "coilover_length_front_mm",
            Channel::CoiloverLength(Axle::Rear) => "coilover_length_rear_mm",
            Channel::SpringForce(Axle::Front) => "spring_force_front_n",
            Channel::SpringForce(Axle::Rear) => "spring_force_rear_n",
            Channel::DamperForce(Axle::Front) => "damper_force_front_n",
            Channel::DamperForce(Axle::Rear) => "damper_force_rear_n",
            Channel::BumpStopForce(Axle::Front) => "bump_stop_force_front_n",
            Channel::BumpStopForce(Axle::Rear) => "bump_stop_force_rear_n",
            Channel::ReboundStopForce(Axle::Front) => "rebound_stop_force_front_n",
            Channel::ReboundStopForce(Axle::Rear) => "rebound_stop_force_rear_n",
            Channel::TyreLoad(Axle::Front) => "tyre_load_front_n",
            Channel::TyreLoad(Axle::Rear) => "tyre_load_rear_n",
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
