//! A road surface grid (CONVENTIONS §8): elevations z over (u, v), u along
//! a reference line, v to its left (+), as an OpenCRG file describes it.
//!
//! The elevation is evaluated as the ASAM OpenCRG C API's `crgEvaluv2z`
//! (`c-api/baselib/src/crgEvalz.c`, OpenCRG 1.2): bilinear interpolation
//! in the grid cell holding (u, v), plus the reference line's elevation
//! (its slope integrated along u, see [`reference_elevation_from_slope`]),
//! interpolated linearly in u, plus banking(u) * v with v clipped to the
//! grid's v range. Outside the grid the edge value is kept, the C API's
//! default border modes (`BORDER_MODE_U = BORDER_MODE_V = 2`, "keep").
//!
//! Differences from the C API, none of which changes a value inside the
//! grid by more than rounding: the grid is held in f64 (the C API narrows
//! z to f32 even from double files); u and v positions are used as given
//! (the C API treats u, and v when spaced within 0.1 %, as uniform); the
//! reference line's x/y course is not built (z(u, v) does not depend on it).

use super::profile::Profile;
use crate::field::FieldError;

/// The u positions of the grid's cross sections (rows).
#[derive(Debug, Clone, PartialEq)]
pub enum UAxis {
    /// u_i = start_m + i increment_m, i = 0 .. count - 1.
    Uniform {
        start_m: f64,
        increment_m: f64,
        count: usize,
    },
    /// Strictly increasing u_i (a file's explicit reference-line u channel).
    Explicit(Vec<f64>),
}

impl UAxis {
    /// Number of cross sections.
    pub fn len(&self) -> usize {
        match self {
            UAxis::Uniform { count, .. } => *count,
            UAxis::Explicit(u) => u.len(),
        }
    }

    /// Whether the axis has no cross section.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// u of cross section i (m).
    #[inline]
    pub fn at(&self, i: usize) -> f64 {
        match self {
            UAxis::Uniform {
                start_m,
                increment_m,
                ..
            } => start_m + i as f64 * increment_m,
            UAxis::Explicit(u) => u[i],
        }
    }

    /// All u positions (m).
    pub fn positions_m(&self) -> Vec<f64> {
        (0..self.len()).map(|i| self.at(i)).collect()
    }

    /// The cell [u_i, u_i+1] holding `u` and the fraction within it, both as
    /// the C API computes them: clamped to the first / last cell, fraction
    /// clipped to [0, 1] (the edge value is kept outside).
    #[inline]
    fn cell(&self, u: f64) -> (usize, f64) {
        let n = self.len();
        match self {
            UAxis::Uniform {
                start_m,
                increment_m,
                ..
            } => {
                let f = ((u - start_m) / increment_m).max(0.0);
                let i = f as usize;
                if i >= n - 1 {
                    (n - 2, 1.0)
                } else {
                    (i, f - i as f64)
                }
            }
            UAxis::Explicit(positions) => cell_in(positions, u),
        }
    }

    fn check(&self) -> Result<(), FieldError> {
        match self {
            UAxis::Uniform {
                start_m,
                increment_m,
                count,
            } => {
                if !start_m.is_finite() {
                    return Err(FieldError::new(
                        "u_m.start_m",
                        start_m.to_string(),
                        "a finite u in m",
                    ));
                }
                if !(increment_m.is_finite() && *increment_m > 0.0) {
                    return Err(FieldError::new(
                        "u_m.increment_m",
                        increment_m.to_string(),
                        "a finite increment > 0 in m",
                    ));
                }
                if *count < 2 {
                    return Err(FieldError::new(
                        "u_m.count",
                        count.to_string(),
                        "at least 2 cross sections",
                    ));
                }
                Ok(())
            }
            UAxis::Explicit(u) => check_increasing("u_m", u, "cross sections"),
        }
    }
}

/// Cell of `x` in strictly increasing `positions` (>= 2), C-API clamped.
#[inline]
fn cell_in(positions: &[f64], x: f64) -> (usize, f64) {
    let n = positions.len();
    let above = positions.partition_point(|&p| p <= x);
    if above == 0 {
        return (0, 0.0);
    }
    if above >= n {
        return (n - 2, 1.0);
    }
    let i = above - 1;
    (i, (x - positions[i]) / (positions[i + 1] - positions[i]))
}

fn check_increasing(key: &str, values: &[f64], what: &str) -> Result<(), FieldError> {
    if values.len() < 2 {
        return Err(FieldError::new(
            key,
            format!("{} {what}", values.len()),
            format!("at least 2 {what}"),
        ));
    }
    for (i, &x) in values.iter().enumerate() {
        if !x.is_finite() {
            return Err(FieldError::new(
                format!("{key}[{i}]"),
                x.to_string(),
                "a finite position in m",
            ));
        }
        if i > 0 && x <= values[i - 1] {
            return Err(FieldError::new(
                format!("{key}[{i}]"),
                x.to_string(),
                format!(
                    "a position greater than the previous one ({} m): positions must increase",
                    values[i - 1]
                ),
            ));
        }
    }
    Ok(())
}

/// A road surface: elevations on a (u, v) grid plus the reference line's
/// heading, elevation and banking along u (see the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct RoadSurface {
    u: UAxis,
    v_m: Vec<f64>,
    /// Row-major: z of cross section i at long section j is z_m[i nv + j].
    z_m: Vec<f64>,
    heading_rad: Vec<f64>,
    reference_elevation_m: Option<Vec<f64>>,
    banking: Option<Vec<f64>>,
}

impl RoadSurface {
    /// A flat-referenced surface: grid `z_m` (row-major, one row of
    /// `v_m.len()` values per cross section), `v_m` strictly increasing
    /// (at least 2 long sections), every z finite. Heading 0, no reference
    /// elevation, no banking.
    pub fn new(u: UAxis, v_m: Vec<f64>, z_m: Vec<f64>) -> Result<Self, FieldError> {
        u.check()?;
        check_increasing("v_m", &v_m, "long sections")?;
        let (nu, nv) = (u.len(), v_m.len());
        if nu.checked_mul(nv) != Some(z_m.len()) {
            return Err(FieldError::new(
                "z_m",
                format!("{} values", z_m.len()),
                format!(
                    "{nu} cross sections x {nv} long sections = {} values",
                    nu * nv
                ),
            ));
        }
        if let Some(k) = z_m.iter().position(|z| !z.is_finite()) {
            let (i, j) = (k / nv, k % nv);
            return Err(FieldError::new(
                format!("z_m[{i}][{j}]"),
                z_m[k].to_string(),
                format!(
                    "a finite elevation in m (cross section {i} at u = {} m, long section {j} at v = {} m)",
                    u.at(i),
                    v_m[j]
                ),
            ));
        }
        Ok(Self {
            heading_rad: vec![0.0; nu],
            u,
            v_m,
            z_m,
            reference_elevation_m: None,
            banking: None,
        })
    }

    fn per_row(&self, key: &str, values: &[f64], unit: &str) -> Result<(), FieldError> {
        if values.len() != self.u.len() {
            return Err(FieldError::new(
                key,
                format!("{} values", values.len()),
                format!("one value per cross section ({})", self.u.len()),
            ));
        }
        if let Some(i) = values.iter().position(|x| !x.is_finite()) {
            return Err(FieldError::new(
                format!("{key}[{i}]"),
                values[i].to_string(),
                format!("a finite value in {unit} (at u = {} m)", self.u.at(i)),
            ));
        }
        Ok(())
    }

    /// The same surface with the reference line's heading phi (rad) at each
    /// cross section (its course in x/y; z(u, v) does not depend on it).
    pub fn with_heading(mut self, heading_rad: Vec<f64>) -> Result<Self, FieldError> {
        self.per_row("heading_rad", &heading_rad, "rad")?;
        self.heading_rad = heading_rad;
        Ok(self)
    }

    /// The same surface with the reference line's elevation (m) at each
    /// cross section, added to z (e.g. from [`reference_elevation_from_slope`]).
    pub fn with_reference_elevation(mut self, elevation_m: Vec<f64>) -> Result<Self, FieldError> {
        self.per_row("reference_elevation_m", &elevation_m, "m")?;
        self.reference_elevation_m = Some(elevation_m);
        Ok(self)
    }

    /// The same surface with the banking (cross slope, m/m, + raising the
    /// left) at each cross section: banking(u) * v is added to z.
    pub fn with_banking(mut self, banking: Vec<f64>) -> Result<Self, FieldError> {
        self.per_row("banking", &banking, "m/m")?;
        self.banking = Some(banking);
        Ok(self)
    }

    /// The same surface with every elevation moved by `dz_m` (m): the
    /// reference line's elevation when there is one, else the grid. A
    /// non-finite `dz_m` is an error (key `dz_m`).
    pub fn shifted_m(mut self, dz_m: f64) -> Result<Self, FieldError> {
        if !dz_m.is_finite() {
            return Err(FieldError::new(
                "dz_m",
                dz_m.to_string(),
                "a finite elevation shift in m",
            ));
        }
        match &mut self.reference_elevation_m {
            Some(zr) => zr.iter_mut().for_each(|z| *z += dz_m),
            None => self.z_m.iter_mut().for_each(|z| *z += dz_m),
        }
        Ok(self)
    }

    /// The u positions of the cross sections.
    pub fn u_axis(&self) -> &UAxis {
        &self.u
    }

    /// The v positions of the long sections (m, + left), increasing.
    pub fn v_m(&self) -> &[f64] {
        &self.v_m
    }

    /// The grid z (m), row-major (see [`RoadSurface::grid_z_m`]).
    pub fn grid_m(&self) -> &[f64] {
        &self.z_m
    }

    /// Grid z (m) of cross section `i`, long section `j` (without the
    /// reference line's elevation and banking).
    pub fn grid_z_m(&self, i: usize, j: usize) -> f64 {
        self.z_m[i * self.v_m.len() + j]
    }

    /// Heading phi (rad) per cross section.
    pub fn heading_rad(&self) -> &[f64] {
        &self.heading_rad
    }

    /// Reference line elevation (m) per cross section, if any.
    pub fn reference_elevation_m(&self) -> Option<&[f64]> {
        self.reference_elevation_m.as_deref()
    }

    /// Banking (m/m) per cross section, if any.
    pub fn banking(&self) -> Option<&[f64]> {
        self.banking.as_deref()
    }

    /// First u (m).
    pub fn u_start_m(&self) -> f64 {
        self.u.at(0)
    }

    /// Last u (m).
    pub fn u_end_m(&self) -> f64 {
        self.u.at(self.u.len() - 1)
    }

    /// Length along u, last minus first u (m).
    pub fn length_m(&self) -> f64 {
        self.u_end_m() - self.u_start_m()
    }

    /// Elevation z(u, v) (m) as `crgEvaluv2z` computes it (module doc): edge
    /// values kept outside the grid. NaN coordinates give NaN.
    pub fn elevation_m(&self, u: f64, v: f64) -> f64 {
        if u.is_nan() || v.is_nan() {
            return f64::NAN;
        }
        let (i, fu) = self.u.cell(u);
        let (j, fv) = cell_in(&self.v_m, v);
        let nv = self.v_m.len();
        // crgEvalz.c: z = (z11 fv + z10) fu + z01 fv + z00 with the
        // differences z10 = z(i+1, j) - z00, z01 = z(i, j+1) - z00,
        // z11 = z(i+1, j+1) - (z10 + z01) - z00.
        let z00 = self.z_m[i * nv + j];
        let z10 = self.z_m[(i + 1) * nv + j] - z00;
        let z01 = self.z_m[i * nv + j + 1] - z00;
        let z11 = self.z_m[(i + 1) * nv + j + 1] - (z10 + z01) - z00;
        let mut z = (z11 * fv + z10) * fu + z01 * fv + z00;
        if let Some(zr) = &self.reference_elevation_m {
            z += zr[i] + fu * (zr[i + 1] - zr[i]);
        }
        if let Some(b) = &self.banking {
            let v_clipped = v.clamp(self.v_m[0], self.v_m[nv - 1]);
            z += (b[i] + fu * (b[i + 1] - b[i])) * v_clipped;
        }
        z
    }

    /// The wheel track along v = `v_m`: a [`Profile`] over the cross
    /// sections' u, z(u_i, v) at each, linear in u between them. Since every
    /// term of `crgEvaluv2z` is linear in u within a cell at fixed v, the
    /// track equals [`RoadSurface::elevation_m`] at every u (to rounding).
    /// `v_m` must lie within the long sections (key `lateral_offset_m`).
    pub fn track(&self, v_m: f64) -> Result<Profile, FieldError> {
        let (v_min, v_max) = (self.v_m[0], self.v_m[self.v_m.len() - 1]);
        if !(v_m >= v_min && v_m <= v_max) {
            return Err(FieldError::new(
                "lateral_offset_m",
                v_m.to_string(),
                format!("a v within the road's long sections, {v_min} to {v_max} m (+ left)"),
            ));
        }
        let (j, fv) = cell_in(&self.v_m, v_m);
        let nv = self.v_m.len();
        let elevation = (0..self.u.len())
            .map(|i| {
                let z0 = self.z_m[i * nv + j];
                let z1 = self.z_m[i * nv + j + 1];
                let mut z = z0 + fv * (z1 - z0);
                if let Some(zr) = &self.reference_elevation_m {
                    z += zr[i];
                }
                if let Some(b) = &self.banking {
                    z += b[i] * v_m;
                }
                z
            })
            .collect();
        Profile::new(self.u.positions_m(), elevation)
    }
}

/// The reference line's elevation at each cross section from its slope,
/// as the C API's `calcRefLineZ` (`crgLoader.c`) integrates it:
/// z_0 = `start_z_m`, z_i+1 = z_i + slope_i+1 (u_i+1 - u_i) (so slope_0 is
/// not used). With an end elevation (`REFERENCE_LINE_END_Z`) the C API
/// integrates backward from it (z_i-1 = z_i - slope_i du) and then forward
/// again, blending with weight i / (n - 1) towards the backward result:
/// z_i+1 = (1 - w_i)(z_i + slope_i+1 du) + w_i z_back,i+1, w_i = i / (n - 1),
/// the last value staying `end_z_m`.
pub fn reference_elevation_from_slope(
    u: &UAxis,
    slope_at: impl Fn(usize) -> f64,
    start_z_m: f64,
    end_z_m: Option<f64>,
) -> Vec<f64> {
    let n = u.len();
    let du = |i: usize| u.at(i) - u.at(i - 1);
    let mut z = vec![0.0; n];
    if n == 0 {
        return z;
    }
    match end_z_m {
        None => {
            z[0] = start_z_m;
            for i in 1..n {
                z[i] = z[i - 1] + slope_at(i) * du(i);
            }
        }
        Some(end) => {
            z[n - 1] = end;
            for i in (1..n).rev() {
                z[i - 1] = z[i] - slope_at(i) * du(i);
            }
            z[0] = start_z_m;
            for i in 0..n.saturating_sub(2) {
                let w = i as f64 / (n - 1) as f64;
                z[i + 1] = (1.0 - w) * (z[i] + slope_at(i + 1) * du(i + 1)) + w * z[i + 1];
            }
        }
    }
    z
}

#[cfg(test)]
mod tests {
    use super::*;

    /// z = 1 + 2u + 3v + 4uv on a 3 x 3 grid: bilinear, so reproduced
    /// exactly everywhere inside.
    fn bilinear_surface() -> RoadSurface {
        let u = UAxis::Uniform {
            start_m: 10.0,
            increment_m: 0.5,
            count: 3,
        };
        let v = vec![-1.0, 0.0, 2.0];
        let mut z = Vec::new();
        for i in 0..3 {
            for &vj in &v {
                let ui = u.at(i);
                z.push(1.0 + 2.0 * ui + 3.0 * vj + 4.0 * ui * vj);
            }
        }
        RoadSurface::new(u, v, z).unwrap()
    }

    #[test]
    fn bilinear_inside_and_edge_values_kept_outside() {
        let s = bilinear_surface();
        let f = |u: f64, v: f64| 1.0 + 2.0 * u + 3.0 * v + 4.0 * u * v;
        for &(u, v) in &[(10.0, -1.0), (10.2, 0.5), (10.9, 1.7), (11.0, 2.0)] {
            assert!((s.elevation_m(u, v) - f(u, v)).abs() < 1e-9, "({u}, {v})");
        }
        // Outside: clamped to the grid's edge (C API default border modes).
        assert!((s.elevation_m(9.0, -5.0) - f(10.0, -1.0)).abs() < 1e-9);
        assert!((s.elevation_m(12.0, 3.0) - f(11.0, 2.0)).abs() < 1e-9);
        assert_eq!(s.length_m(), 1.0);
    }

    #[test]
    fn track_equals_the_surface_along_v() {
        let zr = vec![0.0, 0.01, 0.03];
        let b = vec![0.02, -0.01, 0.0];
        let s = bilinear_surface()
            .with_reference_elevation(zr)
            .unwrap()
            .with_banking(b)
            .unwrap();
        for &v in &[-1.0, -0.3, 0.0, 1.25, 2.0] {
            let t = s.track(v).unwrap();
            for k in 0..=20 {
                let u = 10.0 + k as f64 * 0.05;
                assert!(
                    (t.elevation_at_m(u) - s.elevation_m(u, v)).abs() < 1e-12,
                    "u = {u}, v = {v}"
                );
            }
        }
        let e = s.track(2.5).unwrap_err();
        assert_eq!(e.key, "lateral_offset_m");
        assert!(s.track(f64::NAN).is_err());
    }

    #[test]
    fn slope_integrates_forward_and_end_z_blend_keeps_both_ends() {
        let u = UAxis::Uniform {
            start_m: 0.0,
            increment_m: 2.0,
            count: 4,
        };
        // Constant slope 0.1 over 2 m steps: 0, 0.2, 0.4, 0.6 from z0 = 0.
        let z = reference_elevation_from_slope(&u, |_| 0.1, 0.0, None);
        for (i, zi) in z.iter().enumerate() {
            assert!((zi - 0.2 * i as f64).abs() < 1e-12);
        }
        // Consistent end z: the blend changes nothing.
        let z = reference_elevation_from_slope(&u, |_| 0.1, 0.0, Some(0.6));
        for (i, zi) in z.iter().enumerate() {
            assert!((zi - 0.2 * i as f64).abs() < 1e-12);
        }
        // Inconsistent end z (1.0, not 0.6): start and end both kept; the
        // middle: backward gives 0.6, 0.8 at i = 1, 2; forward blend w = 0,
        // 1/3: z1 = 0.2, z2 = (2/3)(0.4) + (1/3)(0.8) = 0.5333.
        let z = reference_elevation_from_slope(&u, |_| 0.1, 0.0, Some(1.0));
        assert_eq!(z[0], 0.0);
        assert_eq!(z[3], 1.0);
        assert!((z[1] - 0.2).abs() < 1e-12);
        assert!((z[2] - 1.6 / 3.0).abs() < 1e-12);
    }

    #[test]
    fn invalid_grids_name_the_value() {
        let u = UAxis::Explicit(vec![0.0, 1.0]);
        let e =
            RoadSurface::new(u.clone(), vec![0.0, 1.0], vec![0.0, 1.0, f64::NAN, 0.0]).unwrap_err();
        assert_eq!(e.key, "z_m[1][0]");
        assert!(e.expected.contains("u = 1 m"), "{e}");
        let e = RoadSurface::new(u.clone(), vec![0.0, 0.0], vec![0.0; 4]).unwrap_err();
        assert_eq!(e.key, "v_m[1]");
        let e = RoadSurface::new(u.clone(), vec![0.0, 1.0], vec![0.0; 3]).unwrap_err();
        assert_eq!(e.key, "z_m");
        let s = RoadSurface::new(u, vec![0.0, 1.0], vec![0.0; 4]).unwrap();
        assert!(s.clone().with_banking(vec![0.0]).is_err());
        let e = s
            .with_reference_elevation(vec![0.0, f64::INFINITY])
            .unwrap_err();
        assert_eq!(e.key, "reference_elevation_m[1]");
        let one_row = UAxis::Uniform {
            start_m: 0.0,
            increment_m: 1.0,
            count: 1,
        };
        assert!(RoadSurface::new(one_row, vec![0.0, 1.0], vec![0.0; 2]).is_err());
    }
}
