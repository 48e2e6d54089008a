//! The ride models' typed identifiers: their outputs ([`Channel`], each
//! named once, the CSV column derived from it) and their wheels ([`Wheel`],
//! one road input each), so that a run reads a model's road inputs and
//! outputs by what they are, whatever the model. A wheel of the quarter
//! or half car sits on its axle's centre line; the full car's four wheels
//! are [`Corner`]s (an axle and a [`Side`]), their outputs
//! [`Channel::AtCorner`].

use crate::kinematics::Axle;

/// A side of the car (CONVENTIONS §9: y + left).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    Left,
    Right,
}

impl Side {
    pub fn name(self) -> &'static str {
        match self {
            Side::Left => "left",
            Side::Right => "right",
        }
    }
    /// +1 on the left, -1 on the right: the sign of the wheel's y.
    pub fn sign(self) -> f64 {
        match self {
            Side::Left => 1.0,
            Side::Right => -1.0,
        }
    }
}

/// A corner of the full car: an axle and a side.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Corner {
    pub axle: Axle,
    pub side: Side,
}

impl Corner {
    pub const FRONT_LEFT: Corner = Corner {
        axle: Axle::Front,
        side: Side::Left,
    };
    pub const FRONT_RIGHT: Corner = Corner {
        axle: Axle::Front,
        side: Side::Right,
    };
    pub const REAR_LEFT: Corner = Corner {
        axle: Axle::Rear,
        side: Side::Left,
    };
    pub const REAR_RIGHT: Corner = Corner {
        axle: Axle::Rear,
        side: Side::Right,
    };
    /// The four corners in the order of the full car's coordinates and
    /// inputs (CONVENTIONS §9): FL, FR, RL, RR.
    pub const ALL: [Corner; 4] = [
        Corner::FRONT_LEFT,
        Corner::FRONT_RIGHT,
        Corner::REAR_LEFT,
        Corner::REAR_RIGHT,
    ];

    /// Its place in [`Corner::ALL`].
    pub fn index(self) -> usize {
        match (self.axle, self.side) {
            (Axle::Front, Side::Left) => 0,
            (Axle::Front, Side::Right) => 1,
            (Axle::Rear, Side::Left) => 2,
            (Axle::Rear, Side::Right) => 3,
        }
    }

    /// `front_left`, as column names carry it.
    pub fn name(self) -> &'static str {
        ["front_left", "front_right", "rear_left", "rear_right"][self.index()]
    }

    /// `front left`, for text.
    pub fn label(self) -> &'static str {
        ["front left", "front right", "rear left", "rear right"][self.index()]
    }
}

/// A per-wheel output of the full car, at a [`Corner`]: the quantities
/// the quarter and half car name per axle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WheelQuantity {
    Travel,
    TyreForce,
    Camber,
    Toe,
    HalfTrackChange,
    MotionRatio,
    CoiloverLength,
    SpringForce,
    DamperForce,
    BumpStopForce,
    ReboundStopForce,
    TyreLoad,
}

impl WheelQuantity {
    /// The design-coupled corner's quantities of a nonlinear run, in the
    /// time-history order of [`Channel::corner_channels`].
    pub const CORNER: [WheelQuantity; 9] = [
        WheelQuantity::Camber,
        WheelQuantity::Toe,
        WheelQuantity::HalfTrackChange,
        WheelQuantity::MotionRatio,
        WheelQuantity::CoiloverLength,
        WheelQuantity::SpringForce,
        WheelQuantity::DamperForce,
        WheelQuantity::BumpStopForce,
        WheelQuantity::ReboundStopForce,
    ];

    /// The channel of this quantity at an axle's centre-line wheel (the
    /// quarter and half car's).
    pub fn at_axle(self, axle: Axle) -> Channel {
        match self {
            WheelQuantity::Travel => Channel::Travel(axle),
            WheelQuantity::TyreForce => Channel::TyreForce(axle),
            WheelQuantity::Camber => Channel::Camber(axle),
            WheelQuantity::Toe => Channel::Toe(axle),
            WheelQuantity::HalfTrackChange => Channel::HalfTrackChange(axle),
            WheelQuantity::MotionRatio => Channel::MotionRatio(axle),
            WheelQuantity::CoiloverLength => Channel::CoiloverLength(axle),
            WheelQuantity::SpringForce => Channel::SpringForce(axle),
            WheelQuantity::DamperForce => Channel::DamperForce(axle),
            WheelQuantity::BumpStopForce => Channel::BumpStopForce(axle),
            WheelQuantity::ReboundStopForce => Channel::ReboundStopForce(axle),
            WheelQuantity::TyreLoad => Channel::TyreLoad(axle),
        }
    }

    /// The column names at the four corners (FL, FR, RL, RR).
    fn corner_names(self) -> [&'static str; 4] {
        match self {
            WheelQuantity::Travel => [
                "travel_front_left_m",
                "travel_front_right_m",
                "travel_rear_left_m",
                "travel_rear_right_m",
            ],
            WheelQuantity::TyreForce => [
                "tyre_force_front_left_n",
                "tyre_force_front_right_n",
                "tyre_force_rear_left_n",
                "tyre_force_rear_right_n",
            ],
            WheelQuantity::Camber => [
                "camber_front_left_deg",
                "camber_front_right_deg",
                "camber_rear_left_deg",
                "camber_rear_right_deg",
            ],
            WheelQuantity::Toe => [
                "toe_front_left_deg",
                "toe_front_right_deg",
                "toe_rear_left_deg",
                "toe_rear_right_deg",
            ],
            WheelQuantity::HalfTrackChange => [
                "half_track_change_front_left_mm",
                "half_track_change_front_right_mm",
                "half_track_change_rear_left_mm",
                "half_track_change_rear_right_mm",
            ],
            WheelQuantity::MotionRatio => [
                "motion_ratio_front_left",
                "motion_ratio_front_right",
                "motion_ratio_rear_left",
                "motion_ratio_rear_right",
            ],
            WheelQuantity::CoiloverLength => [
                "coilover_length_front_left_mm",
                "coilover_length_front_right_mm",
                "coilover_length_rear_left_mm",
                "coilover_length_rear_right_mm",
            ],
            WheelQuantity::SpringForce => [
                "spring_force_front_left_n",
                "spring_force_front_right_n",
                "spring_force_rear_left_n",
                "spring_force_rear_right_n",
            ],
            WheelQuantity::DamperForce => [
                "damper_force_front_left_n",
                "damper_force_front_right_n",
                "damper_force_rear_left_n",
                "damper_force_rear_right_n",
            ],
            WheelQuantity::BumpStopForce => [
                "bump_stop_force_front_left_n",
                "bump_stop_force_front_right_n",
                "bump_stop_force_rear_left_n",
                "bump_stop_force_rear_right_n",
            ],
            WheelQuantity::ReboundStopForce => [
                "rebound_stop_force_front_left_n",
                "rebound_stop_force_front_right_n",
                "rebound_stop_force_rear_left_n",
                "rebound_stop_force_rear_right_n",
            ],
            WheelQuantity::TyreLoad => [
                "tyre_load_front_left_n",
                "tyre_load_front_right_n",
                "tyre_load_rear_left_n",
                "tyre_load_rear_right_n",
            ],
        }
    }
}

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
    /// The full car (CONVENTIONS §9): body roll acceleration phi'' (rad/s^2,
    /// + right side down) and roll angle (deg).
    RollAccel,
    RollAngle,
    /// The seat's vertical, fore-aft and lateral acceleration (m/s^2):
    /// z'' + x_s theta'' + y_s phi'', -h theta'', -h phi''.
    SeatAccelZ,
    SeatAccelX,
    SeatAccelY,
    /// A per-wheel quantity at a full car's corner.
    AtCorner(Corner, WheelQuantity),
}

impl Channel {
    /// The design-coupled corner's channels of a nonlinear run, in the
    /// time-history order (issue 9): alignment, geometry, axis forces.
    pub fn corner_channels(axle: Axle) -> [Channel; 9] {
        WheelQuantity::CORNER.map(|q| q.at_axle(axle))
    }

    /// [`Channel::corner_channels`] of `wheel`: its axle's, or its corner's.
    pub fn wheel_corner_channels(wheel: &Wheel) -> [Channel; 9] {
        WheelQuantity::CORNER.map(|q| wheel.channel(q))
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
            Channel::RollAccel => "roll_accel_rad_s2",
            Channel::RollAngle => "roll_deg",
            Channel::SeatAccelZ => "seat_accel_z_m_s2",
            Channel::SeatAccelX => "seat_accel_x_m_s2",
            Channel::SeatAccelY => "seat_accel_y_m_s2",
            Channel::AtCorner(c, q) => q.corner_names()[c.index()],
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
    /// The full car's wheels: the side (`None` on the centre line: the
    /// quarter and half car).
    pub side: Option<Side>,
    /// Its lateral position y (m, + left; 0 on the centre line): where on
    /// the road it runs.
    pub lateral_m: f64,
}

impl Wheel {
    /// The CSV column name of its road input: `road_front_m`,
    /// `road_front_left_m`.
    pub fn input_name(&self) -> &'static str {
        match (self.axle, self.side) {
            (Axle::Front, None) => "road_front_m",
            (Axle::Rear, None) => "road_rear_m",
            (Axle::Front, Some(Side::Left)) => "road_front_left_m",
            (Axle::Front, Some(Side::Right)) => "road_front_right_m",
            (Axle::Rear, Some(Side::Left)) => "road_rear_left_m",
            (Axle::Rear, Some(Side::Right)) => "road_rear_right_m",
        }
    }

    /// The full car's corner of this wheel.
    pub fn corner(&self) -> Option<Corner> {
        self.side.map(|side| Corner {
            axle: self.axle,
            side,
        })
    }

    /// The channel of quantity `q` at this wheel.
    pub fn channel(&self, q: WheelQuantity) -> Channel {
        match self.corner() {
            Some(c) => Channel::AtCorner(c, q),
            None => q.at_axle(self.axle),
        }
    }

    /// How it is named in text: `front`, `front left`.
    pub fn label(&self) -> &'static str {
        match self.corner() {
            Some(c) => c.label(),
            None => self.axle.name(),
        }
    }
}
