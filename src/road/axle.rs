//! Front/rear axle road inputs through a ring buffer (CONVENTIONS §4,
//! paper eqs. 6-7: q_r(t) = q_f(t - tau), tau = (a + b) / v).

use super::two_track::{ParallelProfiles, TrackGenerator};
use super::{require_finite, ProfileGenerator, RoadError};

/// Delay line of one road profile (or of several parallel tracks, each a
/// wheel path: [`AxleInputs::with_tracks`]) read at the front axle x and at
/// the rear axle x - (a + b), both with linear interpolation on the
/// generator's grid.
///
/// The generator is started at grid index -(ceil(L / dx) + 1), one sample
/// behind x = -L, so the rear input exists (and, for a stationary road, is
/// stationary) from x_front = 0. The ring buffer holds
/// next_power_of_two(ceil(L / dx) + 4) samples, allocated once; memory does
/// not grow with the length of the run.
pub struct AxleInputs {
    generator: Box<dyn TrackGenerator>,
    /// Tracks per grid point (the buffer holds them side by side).
    tracks: usize,
    /// One grid point's samples, as the generator gives them.
    row: Vec<f64>,
    wheelbase_m: f64,
    spacing_m: f64,
    inv_spacing: f64,
    first_index: i64,
    /// Highest grid index loaded so far (first_index - 1 before any).
    loaded_to: i64,
    mask: usize,
    buffer: Vec<f64>,
}

impl std::fmt::Debug for AxleInputs {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("AxleInputs")
            .field("wheelbase_m", &self.wheelbase_m)
            .field("spacing_m", &self.spacing_m)
            .field("capacity", &self.buffer.len())
            .finish()
    }
}

impl AxleInputs {
    /// Delay line for axles `wheelbase_m` = a + b apart (0 for a quarter car:
    /// the rear reads the front). Positions refer to the front axle.
    pub fn new(generator: Box<dyn ProfileGenerator>, wheelbase_m: f64) -> Result<Self, RoadError> {
        Self::with_tracks(
            Box::new(ParallelProfiles::new(vec![generator])?),
            wheelbase_m,
        )
    }

    /// Delay line of the parallel tracks of `generator` (a road for the
    /// full car's wheel paths): [`AxleInputs::try_at_tracks`] reads each
    /// wheel on its own track.
    pub fn with_tracks(
        mut generator: Box<dyn TrackGenerator>,
        wheelbase_m: f64,
    ) -> Result<Self, RoadError> {
        require_finite("wheelbase_m", wheelbase_m)?;
        if wheelbase_m < 0.0 {
            return Err(super::invalid(
                "wheelbase_m",
                wheelbase_m,
                "a finite number >= 0",
            ));
        }
        let spacing_m = generator.spacing_m();
        super::require_positive("spacing_m", spacing_m)?;
        let delay_samples = (wheelbase_m / spacing_m).ceil();
        if delay_samples > 1e8 {
            return Err(super::invalid(
                "spacing_m",
                spacing_m,
                format!("a coarser grid: {delay_samples} samples between the axles, at most 1e8"),
            ));
        }
        let delay_samples = delay_samples as usize;
        let capacity = (delay_samples + 4).next_power_of_two();
        let first_index = -(delay_samples as i64) - 1;
        generator.start_at_index(first_index);
        let tracks = generator.tracks().max(1);
        Ok(Self {
            generator,
            tracks,
            row: vec![0.0; tracks],
            wheelbase_m,
            spacing_m,
            inv_spacing: 1.0 / spacing_m,
            first_index,
            loaded_to: first_index - 1,
            mask: capacity - 1,
            buffer: vec![0.0; capacity * tracks],
        })
    }

    /// Axle distance a + b (m).
    pub fn wheelbase_m(&self) -> f64 {
        self.wheelbase_m
    }

    /// Front-to-rear delay tau = (a + b) / v (s) at `speed_m_s` (paper eq. 7).
    pub fn delay_s(&self, speed_m_s: f64) -> f64 {
        self.wheelbase_m / speed_m_s
    }

    /// Road grid spacing (m).
    pub fn spacing_m(&self) -> f64 {
        self.spacing_m
    }

    /// Ring buffer length (samples per track).
    pub fn capacity(&self) -> usize {
        self.buffer.len() / self.tracks
    }

    /// Tracks read side by side (1 for a single profile).
    pub fn tracks(&self) -> usize {
        self.tracks
    }

    /// Lowest front position (m) still readable: the rear sample it needs is buffered.
    pub fn oldest_front_m(&self) -> f64 {
        let oldest = (self.loaded_to - self.mask as i64).max(self.first_index);
        oldest as f64 * self.spacing_m + self.wheelbase_m
    }

    #[inline]
    fn slot(&self, index: i64) -> usize {
        ((index - self.first_index) as usize) & self.mask
    }

    /// floor(u) as an integer without a libm call (u finite, |u| < 2^62).
    #[inline]
    fn floor_index(u: f64) -> i64 {
        let i = u as i64;
        if (i as f64) > u {
            i - 1
        } else {
            i
        }
    }

    /// Linear interpolation of `track` at grid coordinate u = x / dx with
    /// i = floor(u).
    #[inline]
    fn interpolate(&self, u: f64, i: i64, track: usize) -> f64 {
        let frac = u - i as f64;
        let q0 = self.buffer[self.slot(i) * self.tracks + track];
        let q1 = self.buffer[self.slot(i + 1) * self.tracks + track];
        q0 + frac * (q1 - q0)
    }

    /// (q_f, q_r) = (q(x_front), q(x_front - (a + b))) in m, or an error when
    /// `x_front_m` is not finite or so far behind earlier calls that the rear
    /// sample has left the buffer (positions must be non-decreasing, a step
    /// back of up to a few samples is tolerated).
    pub fn try_at(&mut self, x_front_m: f64) -> Result<(f64, f64), RoadError> {
        let mut q = [0.0; 2];
        self.try_at_wheels(x_front_m, &[0.0, self.wheelbase_m], &mut q)?;
        Ok((q[0], q[1]))
    }

    /// The road under each wheel of a model, `out[i]` = q(x_front -
    /// `behind_front_axle_m[i]`) (m), each `behind_front_axle_m[i]` in
    /// [0, a + b]: the front/rear reading of [`AxleInputs::try_at`] for any
    /// number of wheels on this road, with the same errors.
    pub fn try_at_wheels(
        &mut self,
        x_front_m: f64,
        behind_front_axle_m: &[f64],
        out: &mut [f64],
    ) -> Result<(), RoadError> {
        self.read(x_front_m, behind_front_axle_m, |_| 0, out)
    }

    /// As [`AxleInputs::try_at_wheels`], wheel i on track `track_of_wheel[i]`
    /// (its own wheel path).
    pub fn try_at_tracks(
        &mut self,
        x_front_m: f64,
        behind_front_axle_m: &[f64],
        track_of_wheel: &[usize],
        out: &mut [f64],
    ) -> Result<(), RoadError> {
        if let Some(&t) = track_of_wheel.iter().find(|&&t| t >= self.tracks) {
            return Err(super::invalid(
                "track",
                t as f64,
                format!("a track from 0 to {}", self.tracks - 1),
            ));
        }
        self.read(x_front_m, behind_front_axle_m, |i| track_of_wheel[i], out)
    }

    #[inline]
    fn read(
        &mut self,
        x_front_m: f64,
        behind_front_axle_m: &[f64],
        track: impl Fn(usize) -> usize,
        out: &mut [f64],
    ) -> Result<(), RoadError> {
        require_finite("x_front_m", x_front_m)?;
        let u_front = x_front_m * self.inv_spacing;
        if u_front.abs() >= 4e18 {
            return Err(super::invalid("x_front_m", x_front_m, "a finite number"));
        }
        let i_front = Self::floor_index(u_front);
        while self.loaded_to <= i_front {
            self.loaded_to += 1;
            let slot = self.slot(self.loaded_to) * self.tracks;
            self.generator.next_samples(&mut self.row);
            self.buffer[slot..slot + self.tracks].copy_from_slice(&self.row);
        }
        let oldest = (self.loaded_to - self.mask as i64).max(self.first_index);
        for (w, (q, &behind_m)) in out.iter_mut().zip(behind_front_axle_m).enumerate() {
            if !(0.0..=self.wheelbase_m).contains(&behind_m) {
                return Err(super::invalid(
                    "behind_front_axle_m",
                    behind_m,
                    format!(
                        "a wheel from 0 to {} m behind the front axle",
                        self.wheelbase_m
                    ),
                ));
            }
            let u = (x_front_m - behind_m) * self.inv_spacing;
            let i = Self::floor_index(u);
            if i < oldest {
                return Err(RoadError::PositionBehindBuffer {
                    x_front_m,
                    oldest_m: self.oldest_front_m(),
                });
            }
            *q = self.interpolate(u, i, track(w));
        }
        Ok(())
    }

    /// As [`AxleInputs::try_at`], for the simulation loop where x_front is
    /// v t with t increasing from 0: cannot fail there. On a position the
    /// buffer cannot serve (NaN, or far behind) it returns (NaN, NaN), which
    /// propagates visibly instead of panicking.
    #[inline]
    pub fn at(&mut self, x_front_m: f64) -> (f64, f64) {
        self.try_at(x_front_m).unwrap_or((f64::NAN, f64::NAN))
    }
}
