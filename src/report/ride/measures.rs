//! The measures the ride report shows, read from a speed's result: the
//! one place the report names the model's output channels and axles.

use crate::simulate::{ModelKind, SpeedResult};

/// An axle of the ride model (the quarter car's one corner is the front).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RideAxle {
    Front,
    Rear,
}

impl RideAxle {
    /// The model's axles, front first.
    pub fn of(model: ModelKind) -> &'static [RideAxle] {
        match model {
            ModelKind::HalfCar => &[RideAxle::Front, RideAxle::Rear],
            ModelKind::QuarterCar => &[RideAxle::Front],
        }
    }

    /// Position in the per-axle vectors of a [`SpeedResult`].
    fn index(self) -> usize {
        match self {
            RideAxle::Front => 0,
            RideAxle::Rear => 1,
        }
    }

    /// "front" / "rear", as in column names.
    pub fn name(self) -> &'static str {
        match self {
            RideAxle::Front => "front",
            RideAxle::Rear => "rear",
        }
    }
}

/// rms body (CG) acceleration (m/s^2).
pub fn body_accel_rms(r: &SpeedResult) -> Option<f64> {
    r.output_rms_of("body_accel_m_s2")
}

/// rms pitch acceleration (rad/s^2); `None` for the quarter car.
pub fn pitch_accel_rms(r: &SpeedResult) -> Option<f64> {
    r.output_rms_of("pitch_accel_rad_s2")
}

/// rms suspension travel of an axle (m).
pub fn travel_rms(r: &SpeedResult, axle: RideAxle) -> Option<f64> {
    match axle {
        RideAxle::Front => r.output_rms_of("travel_front_m"),
        RideAxle::Rear => r.output_rms_of("travel_rear_m"),
    }
}

/// rms dynamic tyre load over the static load of an axle (-).
pub fn tyre_load_ratio(r: &SpeedResult, axle: RideAxle) -> Option<f64> {
    r.tyre_load_ratio.get(axle.index()).copied()
}
