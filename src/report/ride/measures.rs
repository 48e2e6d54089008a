//! The measures the ride report shows, read from a speed's result by the
//! model's typed channels and axles.

use crate::kinematics::Axle;
use crate::simulate::{ModelKind, SpeedResult};
use crate::vehicle::{Channel, WheelQuantity};

/// The model's axles, front first (the quarter car's one corner is the
/// front).
pub fn axles_of(model: ModelKind) -> &'static [Axle] {
    match model {
        ModelKind::HalfCar | ModelKind::FullCar => &[Axle::Front, Axle::Rear],
        ModelKind::QuarterCar => &[Axle::Front],
    }
}

/// rms body (CG) acceleration (m/s^2).
pub fn body_accel_rms(r: &SpeedResult) -> Option<f64> {
    r.output_rms_of(Channel::BodyAccel)
}

/// rms pitch acceleration (rad/s^2); `None` for the quarter car.
pub fn pitch_accel_rms(r: &SpeedResult) -> Option<f64> {
    r.output_rms_of(Channel::PitchAccel)
}

/// rms suspension travel of an axle (m).
pub fn travel_rms(r: &SpeedResult, axle: Axle) -> Option<f64> {
    r.output_rms_of(Channel::Travel(axle))
}

/// rms dynamic tyre load over the static load of an axle (-).
pub fn tyre_load_ratio(r: &SpeedResult, axle: Axle) -> Option<f64> {
    r.tyre_load_ratio_of(axle)
}

/// rms suspension travel of wheel `i` (m).
pub fn wheel_travel_rms(r: &SpeedResult, i: usize) -> Option<f64> {
    r.output_rms_of(r.wheel_channel(i, WheelQuantity::Travel))
}
