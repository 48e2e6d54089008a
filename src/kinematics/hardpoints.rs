//! A double-wishbone corner as data: hardpoints (CONVENTIONS §2), wheel,
//! axle and spring, and the geometric checks a design must pass before the
//! linkage can be solved.

// `!(x > limit)` is deliberate: a NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use nalgebra::Vector3;

use crate::config::design::DesignError;

/// The required hardpoints, by design-file key (paper letters A, C, B, D,
/// F, E, G, I, H, J).
pub const HARDPOINT_KEYS: [&str; 10] = [
    "lower_front_pivot",
    "lower_rear_pivot",
    "lower_ball_joint",
    "upper_front_pivot",
    "upper_rear_pivot",
    "upper_ball_joint",
    "tie_rod_outer",
    "tie_rod_inner",
    "wheel_center",
    "spindle_point",
];

/// The optional spring hardpoints (both or neither).
pub const SPRING_KEYS: [&str; 2] = ["spring_lower", "spring_upper"];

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

/// The arm that carries `spring_lower`.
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
/// z up (CONVENTIONS §1-2). Field names are the design-file keys.
#[derive(Debug, Clone, PartialEq)]
pub struct Hardpoints {
    /// A, body.
    pub lower_front_pivot: Vector3<f64>,
    /// C, body.
    pub lower_rear_pivot: Vector3<f64>,
    /// B, lower arm / upright.
    pub lower_ball_joint: Vector3<f64>,
    /// D, body.
    pub upper_front_pivot: Vector3<f64>,
    /// F, body.
    pub upper_rear_pivot: Vector3<f64>,
    /// E, upper arm / upright.
    pub upper_ball_joint: Vector3<f64>,
    /// G, upright.
    pub tie_rod_outer: Vector3<f64>,
    /// I, rack (front) or body (rear toe link).
    pub tie_rod_inner: Vector3<f64>,
    /// H, upright.
    pub wheel_center: Vector3<f64>,
    /// J, upright: an inboard point on the spin axis (H - J gives s).
    pub spindle_point: Vector3<f64>,
    /// Spring (coil-over) end on the arm named by [`Design::spring_arm`].
    pub spring_lower: Option<Vector3<f64>>,
    /// Spring end on the body.
    pub spring_upper: Option<Vector3<f64>>,
}

impl Hardpoints {
    /// The point named by a design-file key (required or spring key);
    /// `None` for an unknown key or an absent spring point.
    pub fn get(&self, key: &str) -> Option<&Vector3<f64>> {
        Some(match key {
            "lower_front_pivot" => &self.lower_front_pivot,
            "lower_rear_pivot" => &self.lower_rear_pivot,
            "lower_ball_joint" => &self.lower_ball_joint,
            "upper_front_pivot" => &self.upper_front_pivot,
            "upper_rear_pivot" => &self.upper_rear_pivot,
            "upper_ball_joint" => &self.upper_ball_joint,
            "tie_rod_outer" => &self.tie_rod_outer,
            "tie_rod_inner" => &self.tie_rod_inner,
            "wheel_center" => &self.wheel_center,
            "spindle_point" => &self.spindle_point,
            "spring_lower" => return self.spring_lower.as_ref(),
            "spring_upper" => return self.spring_upper.as_ref(),
            _ => return None,
        })
    }

    /// Mutable access by design-file key, as [`Hardpoints::get`].
    pub fn get_mut(&mut self, key: &str) -> Option<&mut Vector3<f64>> {
        Some(match key {
            "lower_front_pivot" => &mut self.lower_front_pivot,
            "lower_rear_pivot" => &mut self.lower_rear_pivot,
            "lower_ball_joint" => &mut self.lower_ball_joint,
            "upper_front_pivot" => &mut self.upper_front_pivot,
            "upper_rear_pivot" => &mut self.upper_rear_pivot,
            "upper_ball_joint" => &mut self.upper_ball_joint,
            "tie_rod_outer" => &mut self.tie_rod_outer,
            "tie_rod_inner" => &mut self.tie_rod_inner,
            "wheel_center" => &mut self.wheel_center,
            "spindle_point" => &mut self.spindle_point,
            "spring_lower" => return self.spring_lower.as_mut(),
            "spring_upper" => return self.spring_upper.as_mut(),
            _ => return None,
        })
    }

    /// The mirror image (y -> -y), e.g. the front-left corner.
    pub fn mirrored(&self) -> Hardpoints {
        let m = |v: &Vector3<f64>| Vector3::new(v.x, -v.y, v.z);
        Hardpoints {
            lower_front_pivot: m(&self.lower_front_pivot),
            lower_rear_pivot: m(&self.lower_rear_pivot),
            lower_ball_joint: m(&self.lower_ball_joint),
            upper_front_pivot: m(&self.upper_front_pivot),
            upper_rear_pivot: m(&self.upper_rear_pivot),
            upper_ball_joint: m(&self.upper_ball_joint),
            tie_rod_outer: m(&self.tie_rod_outer),
            tie_rod_inner: m(&self.tie_rod_inner),
            wheel_center: m(&self.wheel_center),
            spindle_point: m(&self.spindle_point),
            spring_lower: self.spring_lower.as_ref().map(m),
            spring_upper: self.spring_upper.as_ref().map(m),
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
    /// The arm carrying `spring_lower`; meaningful only when the spring
    /// points are given.
    pub spring_arm: SpringArm,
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
    /// The error names the offending key and value and what is expected;
    /// its `source` is the design's name (the file loader puts the file
    /// name there).
    pub fn validate(&self) -> Result<(), DesignError> {
        let source = format!("design '{}'", self.name);
        let invalid = |key: &str, value: String, expected: &str| DesignError::Invalid {
            file: source.clone(),
            key: key.to_string(),
            value,
            expected: expected.to_string(),
        };
        if self.name.trim().is_empty()
            || self
                .name
                .chars()
                .any(|c| c == '/' || c == '\\' || c.is_control())
            || self.name == "."
            || self.name == ".."
        {
            return Err(invalid(
                "name",
                format!("{:?}", self.name),
                "a non-empty name without path separators (it names the output folder)",
            ));
        }
        let hp = &self.hardpoints;
        for key in HARDPOINT_KEYS.iter().chain(SPRING_KEYS.iter()) {
            if let Some(p) = hp.get(key) {
                if !p.iter().all(|c| c.is_finite()) {
                    return Err(invalid(key, fmt_point(p), "three finite numbers (mm)"));
                }
            }
        }
        let r = self.wheel.loaded_radius_mm;
        if !(r.is_finite() && r > 0.0) {
            return Err(invalid(
                "wheel.loaded_radius_mm",
                format!("{r}"),
                "a finite radius > 0 mm",
            ));
        }
        // Pairs that must not coincide (zero-length axes and links).
        let pairs: [(&str, &str, &str); 5] = [
            (
                "lower_rear_pivot",
                "lower_front_pivot",
                "distinct lower pivots (the lower arm's pivot axis has zero length)",
            ),
            (
                "upper_rear_pivot",
                "upper_front_pivot",
                "distinct upper pivots (the upper arm's pivot axis has zero length)",
            ),
            (
                "upper_ball_joint",
                "lower_ball_joint",
                "distinct ball joints (the kingpin axis has zero length)",
            ),
            (
                "tie_rod_inner",
                "tie_rod_outer",
                "distinct tie-rod ends (the tie rod has zero length)",
            ),
            (
                "spindle_point",
                "wheel_center",
                "distinct points (the spin axis has zero length)",
            ),
        ];
        for (key, other, expected) in pairs {
            if let (Some(p), Some(q)) = (hp.get(key), hp.get(other)) {
                if (p - q).norm() < COINCIDENT_MM {
                    return Err(invalid(
                        key,
                        format!("{} (coincides with {other})", fmt_point(p)),
                        expected,
                    ));
                }
            }
        }
        type OffAxis<'a> = (
            &'a str,
            &'a Vector3<f64>,
            &'a Vector3<f64>,
            &'a Vector3<f64>,
            &'a str,
        );
        let off_axis: [OffAxis; 3] = [
            (
                "lower_ball_joint",
                &hp.lower_ball_joint,
                &hp.lower_front_pivot,
                &hp.lower_rear_pivot,
                "a point off the lower pivot axis (lower_front_pivot - lower_rear_pivot)",
            ),
            (
                "upper_ball_joint",
                &hp.upper_ball_joint,
                &hp.upper_front_pivot,
                &hp.upper_rear_pivot,
                "a point off the upper pivot axis (upper_front_pivot - upper_rear_pivot)",
            ),
            (
                "tie_rod_outer",
                &hp.tie_rod_outer,
                &hp.lower_ball_joint,
                &hp.upper_ball_joint,
                "a point off the kingpin axis (lower_ball_joint - upper_ball_joint), so that the tie rod can hold the upright",
            ),
        ];
        for (key, p, a, b, expected) in off_axis {
            let d = distance_to_line(p, a, b);
            if d.is_nan() || d < COINCIDENT_MM {
                return Err(invalid(
                    key,
                    format!("{} ({d} mm from the axis)", fmt_point(p)),
                    expected,
                ));
            }
        }
        if hp.upper_ball_joint.z - hp.lower_ball_joint.z < COINCIDENT_MM {
            return Err(invalid(
                "upper_ball_joint",
                fmt_point(&hp.upper_ball_joint),
                "a point above lower_ball_joint (z larger), so the kingpin axis meets the ground",
            ));
        }
        let spin = hp.wheel_center - hp.spindle_point;
        if spin.y <= 0.5 * spin.norm() {
            return Err(invalid(
                "spindle_point",
                fmt_point(&hp.spindle_point),
                "a point inboard of wheel_center (spin axis wheel_center - spindle_point within 60 deg of +y)",
            ));
        }
        match (&hp.spring_lower, &hp.spring_upper) {
            (Some(l), Some(u)) => {
                if (l - u).norm() < COINCIDENT_MM {
                    return Err(invalid(
                        "spring_upper",
                        format!("{} (coincides with spring_lower)", fmt_point(u)),
                        "a spring of non-zero length",
                    ));
                }
            }
            (None, None) => {}
            (Some(_), None) => {
                return Err(invalid(
                    "spring_upper",
                    "missing".into(),
                    "spring_lower and spring_upper given together (or neither)",
                ))
            }
            (None, Some(_)) => {
                return Err(invalid(
                    "spring_lower",
                    "missing".into(),
                    "spring_lower and spring_upper given together (or neither)",
                ))
            }
        }
        Ok(())
    }

    /// Whether the design carries a spring (spring travel, motion ratio).
    pub fn has_spring(&self) -> bool {
        self.hardpoints.spring_lower.is_some() && self.hardpoints.spring_upper.is_some()
    }
}
