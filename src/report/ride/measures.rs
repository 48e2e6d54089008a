//! The measures the ride report shows, read from a speed's result by the
//! model's typed channels and axles.

use crate::kinematics::Axle;
use crate::simulate::{ModelKind, SpeedResult};
use crate::vehicle::{Channel, Corner, Side, WheelQuantity};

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

/// rms suspension travel of an axle (m), about the static position (a
/// nonlinear run's includes the travel's mean, [`travel_mean`]).
pub fn travel_rms(r: &SpeedResult, axle: Axle) -> Option<f64> {
    r.output_rms_of(Channel::Travel(axle))
}

/// mean suspension travel of an axle from the static position (m, + bump):
/// a rebound-heavy damper jacks a nonlinear run's corner into bump.
pub fn travel_mean(r: &SpeedResult, axle: Axle) -> Option<f64> {
    r.output_mean_of(Channel::Travel(axle))
}

/// The mean travel from static of the wheel on `axle` and `side` (m;
/// `None` for side: the quarter and half car's one wheel of the axle).
pub fn travel_mean_of_wheel(r: &SpeedResult, axle: Axle, side: Option<Side>) -> Option<f64> {
    match side {
        None => travel_mean(r, axle),
        Some(side) => r.output_mean_of(Channel::AtCorner(
            Corner { axle, side },
            WheelQuantity::Travel,
        )),
    }
}

/// The rms about the mean from the rms about a reference and the mean
/// from it: sqrt(rms^2 - mean^2) (0 if rounding makes it negative).
pub fn rms_about_mean(rms: f64, mean: f64) -> f64 {
    (rms * rms - mean * mean).max(0.0).sqrt()
}

/// rms dynamic tyre load over the static load of an axle (-).
pub fn tyre_load_ratio(r: &SpeedResult, axle: Axle) -> Option<f64> {
    r.tyre_load_ratio_of(axle)
}

/// rms suspension travel of wheel `i` (m).
pub fn wheel_travel_rms(r: &SpeedResult, i: usize) -> Option<f64> {
    r.output_rms_of(r.wheel_channel(i, WheelQuantity::Travel))
}
