//! A measured road profile (CONVENTIONS §8): elevation at increasing
//! distances, linear between points, and its stream onto the simulation's
//! fixed spatial grid.
//!
//! A [`Profile`] is what a profile CSV holds and what one wheel track of an
//! OpenCRG surface is ([`super::surface::RoadSurface::track`]); both are
//! sampled the same way.

use super::ProfileGenerator;
use crate::field::FieldError;

/// Elevation z (m) at strictly increasing distances x (m), linear between
/// the points. Outside [first x, last x] the end elevations are held (the
/// ASAM C API's default border mode, "keep the edge value"); callers that
/// must not drive off the road check [`Profile::start_m`] / [`Profile::end_m`].
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    distance_m: Vec<f64>,
    elevation_m: Vec<f64>,
}

impl Profile {
    /// A profile of at least two points, all finite, distances strictly
    /// increasing. Errors name the first offending point (`distance_m[i]`,
    /// `elevation_m[i]`).
    pub fn new(distance_m: Vec<f64>, elevation_m: Vec<f64>) -> Result<Self, FieldError> {
        if distance_m.len() != elevation_m.len() {
            return Err(FieldError::new(
                "elevation_m",
                format!("{} values", elevation_m.len()),
                format!("one elevation per distance ({})", distance_m.len()),
            ));
        }
        if distance_m.len() < 2 {
            return Err(FieldError::new(
                "distance_m",
                format!("{} points", distance_m.len()),
                "at least 2 points",
            ));
        }
        for (i, (&x, &z)) in distance_m.iter().zip(&elevation_m).enumerate() {
            if !x.is_finite() {
                return Err(FieldError::new(
                    format!("distance_m[{i}]"),
                    x.to_string(),
                    "a finite distance in m",
                ));
            }
            if !z.is_finite() {
                return Err(FieldError::new(
                    format!("elevation_m[{i}]"),
                    z.to_string(),
                    format!("a finite elevation in m (at distance {x} m)"),
                ));
            }
            if i > 0 && x <= distance_m[i - 1] {
                return Err(FieldError::new(
                    format!("distance_m[{i}]"),
                    x.to_string(),
                    format!(
                        "a distance greater than the previous one ({} m): distances must increase",
                        distance_m[i - 1]
                    ),
                ));
            }
        }
        Ok(Self {
            distance_m,
            elevation_m,
        })
    }

    /// A profile sampled every `spacing_m` from `start_m`: point k at
    /// start_m + k spacing_m.
    pub fn uniform(
        start_m: f64,
        spacing_m: f64,
        elevation_m: Vec<f64>,
    ) -> Result<Self, FieldError> {
        if !(spacing_m.is_finite() && spacing_m > 0.0) {
            return Err(FieldError::new(
                "spacing_m",
                spacing_m.to_string(),
                "a finite spacing > 0 in m",
            ));
        }
        if !start_m.is_finite() {
            return Err(FieldError::new(
                "start_m",
                start_m.to_string(),
                "a finite distance in m",
            ));
        }
        let distance_m = (0..elevation_m.len())
            .map(|k| start_m + k as f64 * spacing_m)
            .collect();
        Self::new(distance_m, elevation_m)
    }

    /// The distances x_i (m), strictly increasing.
    pub fn distance_m(&self) -> &[f64] {
        &self.distance_m
    }

    /// The elevations z_i (m).
    pub fn elevation_m(&self) -> &[f64] {
        &self.elevation_m
    }

    /// First distance (m).
    pub fn start_m(&self) -> f64 {
        self.distance_m[0]
    }

    /// Last distance (m).
    pub fn end_m(&self) -> f64 {
        self.distance_m[self.distance_m.len() - 1]
    }

    /// Length covered, last minus first distance (m).
    pub fn length_m(&self) -> f64 {
        self.end_m() - self.start_m()
    }

    /// Index i of the segment [x_i, x_i+1] holding `distance_m` (clamped to
    /// the first / last segment).
    fn segment_of(&self, distance_m: f64) -> usize {
        let above = self.distance_m.partition_point(|&x| x <= distance_m);
        above.clamp(1, self.distance_m.len() - 1) - 1
    }

    /// Linear interpolation on segment i, the fraction clamped to [0, 1].
    #[inline]
    fn on_segment(&self, i: usize, distance_m: f64) -> f64 {
        let (x0, x1) = (self.distance_m[i], self.distance_m[i + 1]);
        let fraction = ((distance_m - x0) / (x1 - x0)).clamp(0.0, 1.0);
        let (z0, z1) = (self.elevation_m[i], self.elevation_m[i + 1]);
        z0 + fraction * (z1 - z0)
    }

    /// Elevation (m) at `distance_m`, linear between points, end values held
    /// outside the profile. NaN in, NaN out.
    pub fn elevation_at_m(&self, distance_m: f64) -> f64 {
        if distance_m.is_nan() {
            return f64::NAN;
        }
        self.on_segment(self.segment_of(distance_m), distance_m)
    }

    /// A cursor for reading the profile at non-decreasing distances in O(1)
    /// amortised time per read (it walks forward instead of searching).
    pub fn sampler(&self) -> ProfileSampler<'_> {
        ProfileSampler {
            profile: self,
            segment: 0,
        }
    }

    /// The elevations at start_m + k `spacing_m`, k = 0, 1, ... while the
    /// point lies within the profile (to 1e-9 of a spacing, so a profile
    /// already on that grid keeps its last point): the uniformly sampled
    /// input the roughness measures take.
    pub fn resample(&self, spacing_m: f64) -> Result<Vec<f64>, FieldError> {
        if !(spacing_m.is_finite() && spacing_m > 0.0) {
            return Err(FieldError::new(
                "spacing_m",
                spacing_m.to_string(),
                "a finite spacing > 0 in m",
            ));
        }
        let steps = (self.length_m() / spacing_m + 1e-9).floor();
        if steps > 1e9 {
            return Err(FieldError::new(
                "spacing_m",
                spacing_m.to_string(),
                format!(
                    "a coarser spacing: {steps} samples over {} m, at most 1e9",
                    self.length_m()
                ),
            ));
        }
        let mut sampler = self.sampler();
        let start = self.start_m();
        Ok((0..=steps as usize)
            .map(|k| sampler.elevation_at_m(start + k as f64 * spacing_m))
            .collect())
    }
}

/// The base over which a road's slope is judged (m): the IRI's moving
/// average (ASTM E1926), so texture finer than a tyre's footprint does not
/// count.
pub const SLOPE_BASE_M: f64 = 0.25;
/// The rms slope over [`SLOPE_BASE_M`] beyond which a profile is no road
/// (an average 45 degrees: the elevations of a mm profile read as m give
/// 1000 times a road's, e.g. 14 for class C) and beyond which it is rougher
/// than ISO 8608 class G ([`iso8608_rms_slope`]: 0.23; class H 0.46).
pub const RMS_SLOPE_POSSIBLE: f64 = 1.0;
pub const RMS_SLOPE_USUAL: f64 = 0.3;

/// The rms slope over [`SLOPE_BASE_M`], (z(x + b) - z(x)) / b, of an ISO
/// 8608 road of `gd_n0_m3` (G_d(n) = G_d(n0) (n0/n)^2): the integral of
/// G_d(n) 4 sin^2(pi n b) / b^2 over n is 2 pi^2 G_d(n0) n0^2 / b
/// (0.0142 for class C).
pub fn iso8608_rms_slope(gd_n0_m3: f64) -> f64 {
    let n0 = super::ISO8608_N0_CYCLE_PER_M;
    (2.0 * std::f64::consts::PI.powi(2) * gd_n0_m3 * n0 * n0 / SLOPE_BASE_M).sqrt()
}

impl Profile {
    /// The rms of the slope over `base_m`, (z(x + b) - z(x)) / b, taken at
    /// every point x of the profile with x + b on it; `None` for a profile
    /// shorter than `base_m`.
    pub fn rms_slope(&self, base_m: f64) -> Option<f64> {
        let end = self.end_m();
        let mut ahead = self.sampler();
        let (mut sum, mut n) = (0.0, 0usize);
        for (&x, &z) in self.distance_m.iter().zip(&self.elevation_m) {
            if x + base_m > end + 1e-12 {
                break;
            }
            let slope = (ahead.elevation_at_m(x + base_m) - z) / base_m;
            sum += slope * slope;
            n += 1;
        }
        (n > 0).then(|| (sum / n as f64).sqrt())
    }

    /// Whether this can be a road, by its rms slope over [`SLOPE_BASE_M`]:
    /// `Err(why)` above [`RMS_SLOPE_POSSIBLE`], `Ok(Some(why))` above
    /// [`RMS_SLOPE_USUAL`], else `Ok(None)`. `why` reads after "expected".
    pub fn check_plausible(&self) -> Result<Option<String>, String> {
        let Some(rms) = self.rms_slope(SLOPE_BASE_M) else {
            return Ok(None);
        };
        let classes = format!(
            "ISO 8608 class C has {:.3}, class H {:.2}",
            iso8608_rms_slope(256e-6),
            iso8608_rms_slope(262144e-6)
        );
        let found = format!(
            "an rms slope over {SLOPE_BASE_M} m of {}",
            crate::field::significant(rms)
        );
        if rms > RMS_SLOPE_POSSIBLE {
            Err(format!(
                "a road: {found}, where at most {RMS_SLOPE_POSSIBLE} (45 degrees) is possible and {classes} (elevations in mm? give them as elevation_mm)"
            ))
        } else if rms > RMS_SLOPE_USUAL {
            Ok(Some(format!(
                "a road no rougher than ISO 8608 class G: {found}, above {RMS_SLOPE_USUAL} ({classes}); is it meant?"
            )))
        } else {
            Ok(None)
        }
    }
}

/// Forward-walking reader of a [`Profile`] (see [`Profile::sampler`]).
/// Reading behind the last position is still correct, only slower.
#[derive(Debug, Clone)]
pub struct ProfileSampler<'a> {
    profile: &'a Profile,
    segment: usize,
}

impl ProfileSampler<'_> {
    /// Elevation (m) at `distance_m`, as [`Profile::elevation_at_m`].
    #[inline]
    pub fn elevation_at_m(&mut self, distance_m: f64) -> f64 {
        let x = &self.profile.distance_m;
        if distance_m.is_nan() {
            return f64::NAN;
        }
        if distance_m < x[self.segment] {
            self.segment = self.profile.segment_of(distance_m);
        } else {
            let last_segment = x.len() - 2;
            while self.segment < last_segment && distance_m > x[self.segment + 1] {
                self.segment += 1;
            }
        }
        self.profile.on_segment(self.segment, distance_m)
    }
}

/// A [`Profile`] streamed onto the simulation's grid as a
/// [`ProfileGenerator`]: grid sample k is the profile at
/// origin_m + k spacing_m (k may be negative, behind the origin). Past
/// either end the end elevation is held, as by [`Profile::elevation_at_m`];
/// the run checks beforehand that it stays on the road.
#[derive(Debug, Clone)]
pub struct ProfileRoad {
    profile: Profile,
    origin_m: f64,
    spacing_m: f64,
    index: i64,
    segment: usize,
}

impl ProfileRoad {
    /// Stream of `profile` with grid index 0 at profile distance `origin_m`.
    pub fn new(profile: Profile, origin_m: f64, spacing_m: f64) -> Result<Self, FieldError> {
        if !origin_m.is_finite() {
            return Err(FieldError::new(
                "origin_m",
                origin_m.to_string(),
                "a finite distance in m",
            ));
        }
        if !(spacing_m.is_finite() && spacing_m > 0.0) {
            return Err(FieldError::new(
                "spacing_m",
                spacing_m.to_string(),
                "a finite spacing > 0 in m",
            ));
        }
        Ok(Self {
            profile,
            origin_m,
            spacing_m,
            index: 0,
            segment: 0,
        })
    }

    /// The profile streamed.
    pub fn profile(&self) -> &Profile {
        &self.profile
    }
}

impl ProfileGenerator for ProfileRoad {
    fn spacing_m(&self) -> f64 {
        self.spacing_m
    }

    fn next_sample(&mut self) -> f64 {
        let x = self.origin_m + self.index as f64 * self.spacing_m;
        self.index += 1;
        let mut sampler = ProfileSampler {
            profile: &self.profile,
            segment: self.segment,
        };
        let z = sampler.elevation_at_m(x);
        self.segment = sampler.segment;
        z
    }

    fn start_at_index(&mut self, first_index: i64) {
        self.index = first_index;
        self.segment = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn zigzag() -> Profile {
        Profile::new(vec![0.0, 1.0, 3.0, 4.0], vec![0.0, 1.0, -1.0, 0.5]).unwrap()
    }

    #[test]
    fn linear_between_points_and_end_values_held() {
        let p = zigzag();
        // Midpoints of the segments: the means of their end elevations.
        assert_eq!(p.elevation_at_m(0.5), 0.5);
        assert_eq!(p.elevation_at_m(2.0), 0.0);
        assert_eq!(p.elevation_at_m(3.5), -0.25);
        // At the points themselves, the points' values.
        assert_eq!(p.elevation_at_m(3.0), -1.0);
        // Outside: end values held.
        assert_eq!(p.elevation_at_m(-7.0), 0.0);
        assert_eq!(p.elevation_at_m(9.0), 0.5);
        assert!(p.elevation_at_m(f64::NAN).is_nan());
        assert_eq!(p.length_m(), 4.0);
    }

    #[test]
    fn sampler_and_stream_agree_with_direct_reads() {
        let p = zigzag();
        let mut s = p.sampler();
        for k in -10..60 {
            let x = k as f64 * 0.1;
            assert_eq!(s.elevation_at_m(x), p.elevation_at_m(x), "x = {x}");
        }
        // Backwards reads are still right.
        assert_eq!(s.elevation_at_m(0.5), 0.5);
        let mut road = ProfileRoad::new(p.clone(), 1.0, 0.25).unwrap();
        road.start_at_index(-6);
        for k in -6..20 {
            let x = 1.0 + k as f64 * 0.25;
            assert_eq!(road.next_sample(), p.elevation_at_m(x), "k = {k}");
        }
    }

    #[test]
    fn resample_keeps_the_last_point_on_the_grid() {
        let p = Profile::uniform(2.0, 0.1, (0..11).map(|k| k as f64).collect()).unwrap();
        let r = p.resample(0.2).unwrap();
        // 0, 0.2, ..., 1.0 m from the start: 6 points, every other one.
        assert_eq!(r.len(), 6);
        for (k, z) in r.iter().enumerate() {
            assert!((z - 2.0 * k as f64).abs() < 1e-9);
        }
    }

    #[test]
    fn invalid_profiles_name_the_point() {
        let e = Profile::new(vec![0.0, 1.0, 1.0], vec![0.0; 3]).unwrap_err();
        assert_eq!(e.key, "distance_m[2]");
        assert!(e.expected.contains("must increase"), "{e}");
        let e = Profile::new(vec![0.0, 1.0], vec![0.0, f64::NAN]).unwrap_err();
        assert_eq!(e.key, "elevation_m[1]");
        assert!(Profile::new(vec![0.0], vec![0.0]).is_err());
        assert!(Profile::new(vec![0.0, 1.0], vec![0.0]).is_err());
        assert!(p_err(Profile::uniform(0.0, 0.0, vec![0.0, 1.0])));
        assert!(p_err(zigzag().resample(f64::NAN)));
    }

    fn p_err<T>(r: Result<T, FieldError>) -> bool {
        r.is_err()
    }
}
