//! A double-wishbone corner as data: hardpoints (CONVENTIONS §2), wheel,
//! axle and spring, and the geometric checks a design must pass before the
//! linkage can be solved.

// `!(x > limit)` is deliberate: a NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::ops::{Index, IndexMut};

use nalgebra::Vector3;

use super::hardpoint::{Axis, Hardpoint};
use crate::field::FieldError;

/// Distances below this (mm) count as coincident points.
pub const COINCIDENT_MM: f64 = 1e-3;

/// Front or rear axle. A rear corner's tie rod is a toe link to the body:
/// no steering sweep, and wheelbase change has the opposite sign.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axle {
    Front,
    Rear,
}

impl Axle {
    pub fn name(self) -> &'static str {
        match self {
            Axle::Front => "front",
            Axle::Rear => "rear",
        }
    }

    pub fn from_name(name: &str) -> Option<Axle> {
        match name {
            "front" => Some(Axle::Front),
            "rear" => Some(Axle::Rear),
            _ => None,
        }
    }
}

/// The arm that carries the spring's lower end.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpringArm {
    Lower,
    Upper,
}

impl SpringArm {
    pub fn name(self) -> &'static str {
        match self {
            SpringArm::Lower => "lower",
            SpringArm::Upper => "upper",
        }
    }

    pub fn from_name(name: &str) -> Option<SpringArm> {
        match name {
            "lower" => Some(SpringArm::Lower),
            "upper" => Some(SpringArm::Upper),
            _ => None,
        }
    }
}

/// The hardpoints of a front-right corner, mm, x rearward, y outboard,
/// z up (CONVENTIONS §1-2), indexed by [`Hardpoint`]:
/// `hardpoints[Hardpoint::UpperBallJoint]`. The required points are always
/// there; the spring ends may be absent ([`Hardpoints::get`] says so;
/// indexing an absent one panics, as indexing a map by a missing key).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hardpoints {
    /// A..J, in [`Hardpoint`] order.
    required: [Vector3<f64>; Hardpoint::REQUIRED_COUNT],
    /// The spring ends, lower (on the arm named by [`Design::spring_arm`])
    /// then upper (on the body).
    spring: [Option<Vector3<f64>>; Hardpoint::COUNT - Hardpoint::REQUIRED_COUNT],
}

impl Hardpoints {
    /// The required points in [`Hardpoint::ALL`] order and the optional
    /// spring ends, lower then upper.
    pub fn new(
        required: [Vector3<f64>; Hardpoint::REQUIRED_COUNT],
        spring: [Option<Vector3<f64>>; 2],
    ) -> Hardpoints {
        Hardpoints { required, spring }
    }

    /// The point, or `None` for an absent spring end.
    pub fn get(&self, point: Hardpoint) -> Option<&Vector3<f64>> {
        let i = point as usize;
        match i.checked_sub(Hardpoint::REQUIRED_COUNT) {
            None => Some(&self.required[i]),
            Some(s) => self.spring[s].as_ref(),
        }
    }

    /// Mutable access, as [`Hardpoints::get`].
    pub fn get_mut(&mut self, point: Hardpoint) -> Option<&mut Vector3<f64>> {
        let i = point as usize;
        match i.checked_sub(Hardpoint::REQUIRED_COUNT) {
            None => Some(&mut self.required[i]),
            Some(s) => self.spring[s].as_mut(),
        }
    }

    /// Sets a point (a spring end is present afterwards).
    pub fn set(&mut self, point: Hardpoint, position: Vector3<f64>) {
        let i = point as usize;
        match i.checked_sub(Hardpoint::REQUIRED_COUNT) {
            None => self.required[i] = position,
            Some(s) => self.spring[s] = Some(position),
        }
    }

    /// Removes both spring ends (a design without a spring).
    pub fn remove_spring(&mut self) {
        self.spring = [None, None];
    }

    /// One coordinate of a point, or `None` for an absent spring end.
    pub fn coordinate(&self, point: Hardpoint, axis: Axis) -> Option<f64> {
        self.get(point).map(|p| p[axis.index()])
    }

    /// The points present, in [`Hardpoint::ALL`] order.
    pub fn iter(&self) -> impl Iterator<Item = (Hardpoint, &Vector3<f64>)> {
        Hardpoint::ALL
            .into_iter()
            .filter_map(|p| self.get(p).map(|v| (p, v)))
    }

    /// The mirror image (y -> -y), e.g. the front-left corner.
    pub fn mirrored(&self) -> Hardpoints {
        let m = |v: Vector3<f64>| Vector3::new(v.x, -v.y, v.z);
        Hardpoints {
            required: self.required.map(m),
            spring: self.spring.map(|s| s.map(m)),
        }
    }
}

impl Index<Hardpoint> for Hardpoints {
    type Output = Vector3<f64>;

    /// Panics for an absent spring end (use [`Hardpoints::get`] there).
    fn index(&self, point: Hardpoint) -> &Vector3<f64> {
        match self.get(point) {
            Some(p) => p,
            None => panic!("the design has no {point}"),
        }
    }
}

impl IndexMut<Hardpoint> for Hardpoints {
    /// Panics for an absent spring end (use [`Hardpoints::get_mut`] there).
    fn index_mut(&mut self, point: Hardpoint) -> &mut Vector3<f64> {
        match self.get_mut(point) {
            Some(p) => p,
            None => panic!("the design has no {point}"),
        }
    }
}

/// The wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wheel {
    /// Loaded radius R, mm: the contact point K lies R below the wheel
    /// centre in the wheel plane (CONVENTIONS §1).
    pub loaded_radius_mm: f64,
}

/// One suspension corner design, as read from a design file.
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    pub name: String,
    pub description: String,
    pub axle: Axle,
    pub hardpoints: Hardpoints,
    pub wheel: Wheel,
    /// The arm carrying the spring's lower end; meaningful only when the
    /// spring points are given.
    pub spring_arm: SpringArm,
}

/// A design that fails [`Design::validate`]: the design's name and the
/// offending field (key, value, expectation). A file loader reports the
/// field under the file's name instead.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("design '{design}': key `{}` = {}: expected {}", .field.key, .field.value, .field.expected)]
pub struct DesignError {
    pub design: String,
    pub field: FieldError,
}

/// Distance from `p` to the line through `a` and `b` (|b - a| > 0).
fn distance_to_line(p: &Vector3<f64>, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    let axis = (b - a).normalize();
    let r = p - a;
    (r - axis * r.dot(&axis)).norm()
}

fn fmt_point(v: &Vector3<f64>) -> String {
    format!("[{}, {}, {}]", v.x, v.y, v.z)
}

impl Design {
    /// Checks that the design describes a linkage that can be solved:
    /// finite numbers, no coincident pivots, non-zero axes, ball joints off
    /// their arms' pivot axes, a steerable upright, an outboard spin axis
    /// and the kingpin's upper end above its lower end.
    ///
    /// The error names the design, the offending key and value and what is
    /// expected.
    pub fn validate(&self) -> Result<(), DesignError> {
        self.check().map_err(|field| DesignError {
            design: self.name.clone(),
            field,
        })
    }

    fn check(&self) -> Result<(), FieldError> {
        use Hardpoint::*;
        crate::field::check_folder_name("name", &self.name)?;
        let hp = &self.hardpoints;
        for (point, p) in hp.iter() {
            if !p.iter().all(|c| c.is_finite()) {
                return Err(FieldError::new(
                    point.name(),
                    fmt_point(p),
                    "three finite numbers (mm)",
                ));
            }
        }
        let r = self.wheel.loaded_radius_mm;
        if !(r.is_finite() && r > 0.0) {
            return Err(FieldError::new(
                "wheel.loaded_radius_mm",
                format!("{r}"),
                "a finite radius > 0 mm",
            ));
        }
        // Pairs that must not coincide (zero-length axes and links).
        let pairs: [(Hardpoint, Hardpoint, &str); 5] = [
            (
                LowerRearPivot,
                LowerFrontPivot,
                "distinct lower pivots (the lower arm's pivot axis has zero length)",
            ),
            (
                UpperRearPivot,
                UpperFrontPivot,
                "distinct upper pivots (the upper arm's pivot axis has zero length)",
            ),
            (
                UpperBallJoint,
                LowerBallJoint,
                "distinct ball joints (the kingpin axis has zero length)",
            ),
            (
                TieRodInner,
                TieRodOuter,
                "distinct tie-rod ends (the tie rod has zero length)",
            ),
            (
                SpindlePoint,
                WheelCenter,
                "distinct points (the spin axis has zero length)",
            ),
        ];
        for (point, other, expected) in pairs {
            let (p, q) = (hp[point], hp[other]);
            if (p - q).norm() < COINCIDENT_MM {
                return Err(FieldError::new(
                    point.name(),
                    format!("{} (coincides with {other})", fmt_point(&p)),
                    expected,
                ));
            }
        }
        // A point off the axis a-b: (point, a, b, the axis, why).
        let off_axis: [(Hardpoint, Hardpoint, Hardpoint, &str, &str); 3] = [
            (
                LowerBallJoint,
                LowerFrontPivot,
                LowerRearPivot,
                "lower pivot",
                "",
            ),
            (
                UpperBallJoint,
                UpperFrontPivot,
                UpperRearPivot,
                "upper pivot",
                "",
            ),
            (
                TieRodOuter,
                LowerBallJoint,
                UpperBallJoint,
                "kingpin",
                ", so that the tie rod can hold the upright",
            ),
        ];
        for (point, a, b, axis, why) in off_axis {
            let p = hp[point];
            let d = distance_to_line(&p, &hp[a], &hp[b]);
            if d.is_nan() || d < COINCIDENT_MM {
                return Err(FieldError::new(
                    point.name(),
                    format!("{} ({d} mm from the axis)", fmt_point(&p)),
                    format!("a point off the {axis} axis ({a} - {b}){why}"),
                ));
            }
        }
        if hp[UpperBallJoint].z - hp[LowerBallJoint].z < COINCIDENT_MM {
            return Err(FieldError::new(
                UpperBallJoint.name(),
                fmt_point(&hp[UpperBallJoint]),
                format!(
                    "a point above {LowerBallJoint} (z larger), so the kingpin axis meets the ground"
                ),
            ));
        }
        let spin = hp[WheelCenter] - hp[SpindlePoint];
        if spin.y <= 0.5 * spin.norm() {
            return Err(FieldError::new(
                SpindlePoint.name(),
                fmt_point(&hp[SpindlePoint]),
                format!("a point inboard of {WheelCenter} (spin axis {WheelCenter} - {SpindlePoint} within 60 deg of +y)"),
            ));
        }
        let together = || format!("{SpringLower} and {SpringUpper} given together (or neither)");
        match (hp.get(SpringLower), hp.get(SpringUpper)) {
            (Some(l), Some(u)) => {
                if (l - u).norm() < COINCIDENT_MM {
                    return Err(FieldError::new(
                        SpringUpper.name(),
                        format!("{} (coincides with {SpringLower})", fmt_point(u)),
                        "a spring of non-zero length",
                    ));
                }
            }
            (None, None) => {}
            (Some(_), None) => {
                return Err(FieldError::new(SpringUpper.name(), "missing", together()))
            }
            (None, Some(_)) => {
                return Err(FieldError::new(SpringLower.name(), "missing", together()))
            }
        }
        Ok(())
    }

    /// Whether the design carries a spring (spring travel, motion ratio).
    pub fn has_spring(&self) -> bool {
        self.hardpoints.get(Hardpoint::SpringLower).is_some()
            && self.hardpoints.get(Hardpoint::SpringUpper).is_some()
    }
}
