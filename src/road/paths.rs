//! The road under each wheel of a ride model: one track for the quarter
//! and half car, the wheel paths of the full car (CONVENTIONS §9), as the
//! generator the axle delay line reads and each wheel's track in it.

use super::spec::{MeasuredRoad, TrackPlace};
use super::two_track::{
    CorrelatedTracks, InputSide, ParallelProfiles, RoadTracks, Scaled, TrackCoherence,
    TrackGenerator,
};
use super::{AxleInputs, ProfileGenerator, RoadError, RoadSpec};
use crate::road::profile::ProfileRoad;

/// Wheels closer than this laterally (m) run in one track.
const SAME_TRACK_M: f64 = 1e-9;

/// A run's road as it reads it: the delay line of its tracks and each
/// wheel's distance behind the front axle and track.
pub struct WheelRoad {
    pub inputs: AxleInputs,
    pub behind_front_axle_m: Vec<f64>,
    pub track_of_wheel: Vec<usize>,
}

impl std::fmt::Debug for WheelRoad {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("WheelRoad")
            .field("inputs", &self.inputs)
            .field("track_of_wheel", &self.track_of_wheel)
            .finish()
    }
}

impl WheelRoad {
    /// The road under each wheel at front-axle position `x_front_m` into
    /// `out` (one per wheel).
    #[inline]
    pub fn read(&mut self, x_front_m: f64, out: &mut [f64]) -> Result<(), RoadError> {
        self.inputs.try_at_tracks(
            x_front_m,
            &self.behind_front_axle_m,
            &self.track_of_wheel,
            out,
        )
    }
}

/// The distinct lateral positions of `lateral_m` and each one's index.
fn distinct(lateral_m: &[f64]) -> (Vec<f64>, Vec<usize>) {
    let mut places: Vec<f64> = Vec::new();
    let index = lateral_m
        .iter()
        .map(
            |&y| match places.iter().position(|p| (p - y).abs() < SAME_TRACK_M) {
                Some(i) => i,
                None => {
                    places.push(y);
                    places.len() - 1
                }
            },
        )
        .collect();
    (places, index)
}

impl RoadSpec {
    /// The road under wheels `behind_front_axle_m` behind the front axle
    /// at lateral positions `lateral_m` (m, + left; all 0: the quarter or
    /// half car, one track), laid by `tracks` (CONVENTIONS §9): a random
    /// ISO 8608 road's tracks at the wheels' distinct lateral positions
    /// (two with equal front and rear tracks: the rear wheels read the
    /// front ones' a + b behind; four otherwise), a deterministic input on
    /// its side, a measured road's track per wheel. `identical` tracks and
    /// a road with one track give every wheel the one track of the half
    /// car.
    pub fn wheel_road(
        &self,
        tracks: &RoadTracks,
        speed_m_s: f64,
        spacing_m: f64,
        seed: u64,
        behind_front_axle_m: &[f64],
        lateral_m: &[f64],
    ) -> Result<WheelRoad, RoadError> {
        let wheelbase_m = behind_front_axle_m.iter().copied().fold(0.0, f64::max);
        let single = |spec: &RoadSpec| -> Result<WheelRoad, RoadError> {
            let g = spec.axle_generator(speed_m_s, spacing_m, seed, wheelbase_m)?;
            Ok(WheelRoad {
                inputs: AxleInputs::new(g, wheelbase_m)?,
                behind_front_axle_m: behind_front_axle_m.to_vec(),
                track_of_wheel: vec![0; behind_front_axle_m.len()],
            })
        };
        let sided = lateral_m.iter().any(|y| *y != 0.0);
        if !sided {
            return single(self);
        }
        let side_index: Vec<usize> = lateral_m.iter().map(|y| usize::from(*y < 0.0)).collect();
        let (generator, track_of_wheel): (Box<dyn TrackGenerator>, Vec<usize>) = match self {
            RoadSpec::Iso8608 { class, gd_n0_m3 } => {
                if tracks.coherence == TrackCoherence::Identical {
                    return single(self);
                }
                let gd = RoadSpec::iso_gd_n0_m3(class, gd_n0_m3)?;
                let (places, index) = distinct(lateral_m);
                (
                    Box::new(CorrelatedTracks::new(
                        gd,
                        spacing_m,
                        seed,
                        &places,
                        tracks.coherence,
                    )?),
                    index,
                )
            }
            RoadSpec::Bump { .. } | RoadSpec::Step { .. } | RoadSpec::Sine { .. } => {
                if tracks.side == InputSide::Both {
                    return single(self);
                }
                let (left, right) = tracks.side.factors();
                let track = |factor: f64| -> Result<Box<dyn ProfileGenerator>, RoadError> {
                    Ok(Box::new(Scaled {
                        profile: self.axle_generator(speed_m_s, spacing_m, seed, wheelbase_m)?,
                        factor,
                    }))
                };
                (
                    Box::new(ParallelProfiles::new(vec![track(left)?, track(right)?])?),
                    side_index,
                )
            }
            RoadSpec::Measured(m) if !m.tracks.is_empty() => {
                measured_tracks(m, spacing_m, wheelbase_m, lateral_m)?
            }
            _ => return single(self),
        };
        Ok(WheelRoad {
            inputs: AxleInputs::with_tracks(generator, wheelbase_m)?,
            behind_front_axle_m: behind_front_axle_m.to_vec(),
            track_of_wheel,
        })
    }
}

/// A measured road's tracks under the wheels at `lateral_m`: each wheel
/// the track placed at its lateral position, or on its side.
fn measured_tracks(
    m: &MeasuredRoad,
    spacing_m: f64,
    wheelbase_m: f64,
    lateral_m: &[f64],
) -> Result<(Box<dyn TrackGenerator>, Vec<usize>), RoadError> {
    let mut used: Vec<usize> = Vec::new();
    let mut index = Vec::new();
    for &y in lateral_m {
        let found = m
            .tracks
            .iter()
            .position(|t| match t.place {
                TrackPlace::Lateral(v) => (v - y).abs() < SAME_TRACK_M,
                TrackPlace::Left => y > 0.0,
                TrackPlace::Right => y < 0.0,
            })
            .ok_or_else(|| {
                super::invalid(
                    "lateral_offset_m",
                    y,
                    format!("a wheel on one of the tracks read from {}", m.file),
                )
            })?;
        let i = match used.iter().position(|u| *u == found) {
            Some(i) => i,
            None => {
                used.push(found);
                used.len() - 1
            }
        };
        index.push(i);
    }
    let generators = used
        .iter()
        .map(|&t| -> Result<Box<dyn ProfileGenerator>, RoadError> {
            Ok(Box::new(ProfileRoad::new(
                (*m.tracks[t].profile).clone(),
                m.start_u_m + wheelbase_m,
                spacing_m,
            )?))
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok((Box::new(ParallelProfiles::new(generators)?), index))
}
