//! A double-wishbone corner as data: hardpoints (CONVENTIONS §2), wheel,
//! axle and spring, and the geometric checks a design must pass before the
//! linkage can be solved.

// `!(x > limit)` is deliberate: a NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::ops::{Index, IndexMut};

use nalgebra::Vector3;

use super::hardpoint::{Axis, Hardpoint};
use super::suspension::SuspensionKind;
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
/// z up (CONVENTIONS §1-2), of one suspension type and indexed by
/// [`Hardpoint`]: `hardpoints[Hardpoint::UpperBallJoint]`. The type's
/// required points are always there; its optional ones (the spring seats)
/// may be absent, and another type's never are ([`Hardpoints::get`] says
/// so; indexing an absent one panics, as indexing a map by a missing key).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hardpoints {
    kind: SuspensionKind,
    /// By [`Hardpoint`] index; `None` where absent.
    points: [Option<Vector3<f64>>; Hardpoint::COUNT],
}

impl Hardpoints {
    /// A double wishbone's points: the required ones (A..J) in
    /// [`Hardpoint::ALL`] order and the optional spring ends, lower then
    /// upper.
    pub fn new(
        required: [Vector3<f64>; Hardpoint::REQUIRED_COUNT],
        spring: [Option<Vector3<f64>>; 2],
    ) -> Hardpoints {
        let mut points = [None; Hardpoint::COUNT];
        for (slot, p) in points.iter_mut().zip(required) {
            *slot = Some(p);
        }
        points[Hardpoint::SpringLower as usize] = spring[0];
        points[Hardpoint::SpringUpper as usize] = spring[1];
        Hardpoints {
            kind: SuspensionKind::DoubleWishbone,
            points,
        }
    }

    /// The points of a design of type `kind`, from (point, position)
    /// pairs in any order. The error names the first point of another
    /// type, or the first required point missing (key, value, expected).
    pub fn from_points(
        kind: SuspensionKind,
        given: impl IntoIterator<Item = (Hardpoint, Vector3<f64>)>,
    ) -> Result<Hardpoints, FieldError> {
        let mut points = [None; Hardpoint::COUNT];
        for (point, at) in given {
            if !kind.has_point(point) {
                return Err(foreign_point(kind, point, &fmt_point(&at)));
            }
            points[point as usize] = Some(at);
        }
        if let Some(missing) = kind
            .points()
            .iter()
            .find(|r| r.required && points[r.point as usize].is_none())
        {
            return Err(FieldError::new(
                missing.point.name(),
                "missing",
                format!(
                    "a point [x, y, z] mm, {}: every {} design gives {}",
                    missing.point.description(),
                    kind.label(),
                    kind.points()
                        .iter()
                        .filter(|r| r.required)
                        .map(|r| r.point.name())
                        .collect::<Vec<_>>()
                        .join(", "),
                ),
            ));
        }
        Ok(Hardpoints { kind, points })
    }

    /// The suspension type whose points these are.
    pub fn kind(&self) -> SuspensionKind {
        self.kind
    }

    /// The point, or `None` for an absent one (an optional spring seat, or
    /// a point of another suspension type).
    pub fn get(&self, point: Hardpoint) -> Option<&Vector3<f64>> {
        self.points[point as usize].as_ref()
    }

    /// Mutable access, as [`Hardpoints::get`].
    pub fn get_mut(&mut self, point: Hardpoint) -> Option<&mut Vector3<f64>> {
        self.points[point as usize].as_mut()
    }

    /// Sets a point of the type (an optional one is present afterwards).
    ///
    /// Panics for a point the suspension type does not have (a
    /// programming error, as indexing an absent point; a design variable
    /// sets through [`Hardpoints::get_mut`]).
    pub fn set(&mut self, point: Hardpoint, position: Vector3<f64>) {
        assert!(
            self.kind.has_point(point),
            "a {} design has no {point}",
            self.kind.label()
        );
        self.points[point as usize] = Some(position);
    }

    /// Removes both spring ends (a design without a spring).
    pub fn remove_spring(&mut self) {
        self.points[Hardpoint::SpringLower as usize] = None;
        self.points[Hardpoint::SpringUpper as usize] = None;
    }

    /// One coordinate of a point, or `None` for an absent one.
    pub fn coordinate(&self, point: Hardpoint, axis: Axis) -> Option<f64> {
        self.get(point).map(|p| p[axis.index()])
    }

    /// The points present, in the type's design-file order.
    pub fn iter(&self) -> impl Iterator<Item = (Hardpoint, &Vector3<f64>)> {
        self.kind
            .points()
            .iter()
            .filter_map(|r| self.get(r.point).map(|v| (r.point, v)))
    }

    /// The mirror image (y -> -y), e.g. the front-left corner.
    pub fn mirrored(&self) -> Hardpoints {
        let m = |v: Vector3<f64>| Vector3::new(v.x, -v.y, v.z);
        Hardpoints {
            kind: self.kind,
            points: self.points.map(|p| p.map(m)),
        }
    }
}

/// The error of a point that the declared type does not have: names the
/// type it belongs to and the declared type's keys.
pub fn foreign_point(kind: SuspensionKind, point: Hardpoint, value: &str) -> FieldError {
    let belongs = match kind.other_kind_with(point) {
        Some(other) => format!(
            "it is a {} key, and this design declares suspension = \"{}\"",
            other.label(),
            kind.name()
        ),
        None => format!("it is no point of a {} design", kind.label()),
    };
    FieldError::new(
        point.name(),
        value,
        format!(
            "no {point}: {belongs} (its keys: {})",
            kind.keys().join(", ")
        ),
    )
}

impl Index<Hardpoint> for Hardpoints {
    type Output = Vector3<f64>;

    /// Panics for an absent point (use [`Hardpoints::get`] there).
    fn index(&self, point: Hardpoint) -> &Vector3<f64> {
        match self.get(point) {
            Some(p) => p,
            None => panic!("the design has no {point}"),
        }
    }
}

impl IndexMut<Hardpoint> for Hardpoints {
    /// Panics for an absent point (use [`Hardpoints::get_mut`] there).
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
    /// The arm carrying the spring's lower end; meaningful only for a type
    /// that takes a `[spring] arm` (a double wishbone) with the spring
    /// points given.
    pub spring_arm: SpringArm,
    /// The suspension summary's vehicle inputs (the file's optional
    /// `[vehicle]`, CONVENTIONS §11); each absent one leaves its metrics out.
    pub vehicle: super::VehicleInputs,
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
        let kind = hp.kind();
        // Pairs that must not coincide (zero-length axes and links).
        for d in kind.distinct() {
            let (p, q) = (hp[d.point], hp[d.other]);
            if (p - q).norm() < COINCIDENT_MM {
                return Err(FieldError::new(
                    d.point.name(),
                    format!("{} (coincides with {})", fmt_point(&p), d.other),
                    d.expected,
                ));
            }
        }
        // Points off an axis.
        for o in kind.off_axis() {
            let p = hp[o.point];
            let d = distance_to_line(&p, &hp[o.a], &hp[o.b]);
            if d.is_nan() || d < COINCIDENT_MM {
                return Err(FieldError::new(
                    o.point.name(),
                    format!("{} ({d} mm from the axis)", fmt_point(&p)),
                    format!(
                        "a point off the {} axis ({} - {}){}",
                        o.axis, o.a, o.b, o.why
                    ),
                ));
            }
        }
        for a in kind.above() {
            if hp[a.upper].z - hp[a.lower].z < COINCIDENT_MM {
                return Err(FieldError::new(
                    a.upper.name(),
                    fmt_point(&hp[a.upper]),
                    a.expected,
                ));
            }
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

    /// The design's suspension type (its hardpoints').
    pub fn suspension(&self) -> SuspensionKind {
        self.hardpoints.kind()
    }

    /// Whether the design carries a spring (spring travel, motion ratio).
    pub fn has_spring(&self) -> bool {
        self.hardpoints.get(Hardpoint::SpringLower).is_some()
            && self.hardpoints.get(Hardpoint::SpringUpper).is_some()
    }
}
