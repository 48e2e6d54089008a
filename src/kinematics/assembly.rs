//! What the closed-form solvers of every suspension type share: the
//! assembly failures, the circle/sphere intersection of the closed forms,
//! and the continuation that meets a requested travel at the contact
//! point K (CONVENTIONS §1) by Newton's method on the lower arm's angle
//! theta, splitting a step where a direct solve fails.
//!
//! A type's solver ([`ArmSolver`]) poses the linkage in closed form at
//! (theta, rack) and gives K's height and its rate per unit theta; the
//! continuation here is the same for all.

// `!(x > limit)` is deliberate: a NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use nalgebra::Vector3;

use super::hardpoint::Hardpoint;
use super::hardpoints::Hardpoints;

type V3 = Vector3<f64>;

/// Why the linkage cannot assemble at a requested travel / rack value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AssemblyFailure {
    /// The upper arm's ball-joint circle does not reach the sphere of
    /// radius |B-E| about B (the arms have locked up).
    UpperArmCannotReach,
    /// The tie rod cannot reach the upright's steering-arm circle.
    TieRodCannotReach,
    /// A strut's axis cannot pass through its top mount: the top mount is
    /// nearer the lower ball joint than the ball joint's offset from the
    /// strut axis.
    StrutCannotReach,
    /// The linkage sits at a toggle (dead-centre) position, where travel no
    /// longer changes with the arm angle.
    LockUp,
    /// The kingpin axis has turned parallel to the upright's reference
    /// direction (a degenerate pose far outside any usable range).
    Degenerate,
}

impl std::fmt::Display for AssemblyFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        use Hardpoint::*;
        match self {
            AssemblyFailure::UpperArmCannotReach => write!(
                f,
                "the upper arm cannot reach the upright (upper ball-joint circle misses the sphere |{LowerBallJoint} - {UpperBallJoint}| about the lower ball joint): the arms lock up"
            ),
            AssemblyFailure::TieRodCannotReach => write!(
                f,
                "the tie rod cannot reach the upright ({TieRodOuter} circle about the kingpin axis misses the sphere |{TieRodInner} - {TieRodOuter}| about {TieRodInner})"
            ),
            AssemblyFailure::StrutCannotReach => write!(
                f,
                "the strut cannot reach its top mount (|{StrutTopMount} - {LowerBallJoint}| is less than the lower ball joint's offset from the strut axis)"
            ),
            AssemblyFailure::LockUp => f.write_str(
                "the linkage locks up (toggle position: the contact point no longer moves vertically with the arms)",
            ),
            AssemblyFailure::Degenerate => {
                f.write_str("the upright has turned into a degenerate pose")
            }
        }
    }
}

/// The two intersection points of a circle with a sphere, written as
/// P cos(phi) + Q sin(phi) = S; returns (cos phi, sin phi) of branch
/// `sign` (+1 or -1), or `None` where they do not meet.
#[inline]
pub(super) fn circle_sphere(p: f64, q: f64, s: f64, sign: f64) -> Option<(f64, f64)> {
    let r2 = p * p + q * q;
    if !(r2 > 1e-18) {
        return None;
    }
    let inv_r = 1.0 / r2.sqrt();
    let mut c = s * inv_r;
    if !(c.abs() <= 1.0) {
        // Allow rounding at an exact tangency; anything beyond is a miss.
        if (c.abs() - 1.0) < 1e-12 {
            c = c.signum();
        } else {
            return None;
        }
    }
    let sb = sign * (1.0 - c * c).sqrt();
    let (ca, sa) = (p * inv_r, q * inv_r);
    Some((ca * c - sa * sb, sa * c + ca * sb))
}

/// A circle of a point turning about an axis: centre, radius and the
/// in-plane basis (u at angle 0, w = axis x u).
#[derive(Debug, Clone, Copy)]
pub(super) struct Circle {
    pub axis: V3,
    pub center: V3,
    pub radius: f64,
    pub u: V3,
    pub w: V3,
}

impl Circle {
    /// The circle of `p` turning about the axis through `a` and `b`.
    pub fn of(p: &V3, a: &V3, b: &V3) -> Circle {
        let axis = (b - a).normalize();
        let center = a + axis * (p - a).dot(&axis);
        let radial = p - center;
        let radius = radial.norm();
        let u = radial / radius;
        Circle {
            axis,
            center,
            radius,
            u,
            w: axis.cross(&u),
        }
    }

    /// The circle of `p` about the axis a-b, a point on the axis (which
    /// does not move) given radius 0.
    pub fn of_or_fixed(p: &V3, a: &V3, b: &V3) -> Circle {
        let circle = Circle::of(p, a, b);
        if circle.radius > 0.0 {
            circle
        } else {
            Circle {
                radius: 0.0,
                u: V3::zeros(),
                w: V3::zeros(),
                ..circle
            }
        }
    }

    #[inline]
    pub fn at(&self, c: f64, s: f64) -> V3 {
        self.center + (self.u * c + self.w * s) * self.radius
    }
}

/// A type's closed-form pose at a lower-arm angle, the input of the
/// continuation.
pub(super) trait ArmSolver {
    /// One solved pose with what the type's outputs need.
    type Eval: Copy;
    /// The linkage posed in closed form at lower-arm angle `theta` (rad,
    /// about A -> C from the design position) and `rack_mm`.
    fn eval(&self, theta: f64, rack_mm: f64) -> Result<Self::Eval, AssemblyFailure>;
    /// The pose's theta.
    fn theta(ev: &Self::Eval) -> f64;
    /// The contact point's height K_z, mm.
    fn contact_z(ev: &Self::Eval) -> f64;
    /// dK_z/dtheta (the wheel's material point at K, rack held), mm/rad.
    fn contact_rate_z(ev: &Self::Eval) -> f64;
}

/// The upright's angular velocity per unit theta, from its part
/// `omega_perp` normal to the kingpin axis (unit `axis` through B, B
/// moving at `b_rate`) and the tie rod's fixed length: the upright's
/// point G moves normal to G - I (I held: rack held), which gives the
/// part along the axis. At the tie rod's dead centre (G - I normal to
/// G's motion about the axis) there is none.
#[inline]
pub(super) fn upright_angular_rate(
    axis: &V3,
    omega_perp: V3,
    b: &V3,
    b_rate: &V3,
    g: &V3,
    i: &V3,
) -> Result<V3, AssemblyFailure> {
    let gi = g - i;
    let gb = g - b;
    let den = gi.dot(&axis.cross(&gb));
    let num = gi.dot(&(b_rate + omega_perp.cross(&gb)));
    if !(den.abs() > 1e-9 * (num.abs() + 1e-3 * gi.norm() * gb.norm())) {
        return Err(AssemblyFailure::TieRodCannotReach);
    }
    Ok(omega_perp - axis * (num / den))
}

/// The points every type's pose moves (CONVENTIONS §2): the lower ball
/// joint B, the tie rod's outer end G and inner end I (I moved by the
/// rack), the wheel centre H and the spindle point J.
#[derive(Debug, Clone, Copy)]
pub(super) struct MovingPoints {
    pub b: V3,
    pub g: V3,
    pub i: V3,
    pub h: V3,
    pub j: V3,
}

impl MovingPoints {
    /// Sets them, with the type's own moving point `own` (the upper ball
    /// joint E, a strut's lower mount S), into `points` (a copy of the
    /// design's; the body points stay).
    pub fn place(&self, own: (Hardpoint, V3), points: &mut Hardpoints) {
        use Hardpoint::*;
        for (point, at) in [
            (LowerBallJoint, self.b),
            own,
            (TieRodOuter, self.g),
            (TieRodInner, self.i),
            (WheelCenter, self.h),
            (SpindlePoint, self.j),
        ] {
            points.set(point, at);
        }
    }
}

/// The assembly branch of the design position, the tail of every type's
/// set-up: of `branches` (each put into `solver` by `set`), the one whose
/// pose at theta = 0, rack = 0 reproduces the design best (the smallest
/// `design_error`, mm; the first of equals). It is kept, and its design
/// pose returned, if that error is below `tolerance_mm`; otherwise the
/// design is degenerate (no branch reproduces it).
pub(super) fn design_branch<S: ArmSolver, B: Copy>(
    solver: &mut S,
    branches: &[B],
    set: impl Fn(&mut S, B),
    design_error: impl Fn(&S::Eval) -> f64,
    tolerance_mm: f64,
) -> Result<S::Eval, AssemblyFailure> {
    let Some(&first) = branches.first() else {
        return Err(AssemblyFailure::Degenerate);
    };
    let mut best = (f64::INFINITY, first);
    for &branch in branches {
        set(solver, branch);
        if let Ok(ev) = solver.eval(0.0, 0.0) {
            let err = design_error(&ev);
            if err < best.0 {
                best = (err, branch);
            }
        }
    }
    if !(best.0 < tolerance_mm) {
        return Err(AssemblyFailure::Degenerate);
    }
    set(solver, best.1);
    solver.eval(0.0, 0.0)
}

/// A solved point: the travel and rack requested and the pose.
#[derive(Debug, Clone, Copy)]
pub(super) struct Solved<E> {
    pub travel_mm: f64,
    pub rack_mm: f64,
    pub ev: E,
}

/// Convergence tolerance on the contact point's height, mm.
const TRAVEL_TOL_MM: f64 = 1e-11;
const MAX_NEWTON_ITERATIONS: usize = 40;
/// Substep levels (the step split in halves) before a point is declared
/// unreachable: locates the failure within 1/64 of a grid step.
const MAX_SUBSTEP_DEPTH: u32 = 6;
const MAX_STEP_HALVINGS: usize = 16;
const MAX_SLOW_STEPS: usize = 4;

/// Newton's method on theta for K_z = `k0_z` + travel at `rack_mm`,
/// started from `from`.
fn newton<S: ArmSolver>(
    solver: &S,
    k0_z: f64,
    from: &Solved<S::Eval>,
    travel_mm: f64,
    rack_mm: f64,
) -> Result<Solved<S::Eval>, AssemblyFailure> {
    let target = k0_z + travel_mm;
    // Predictor: first order in travel from the previous point.
    let slope0 = S::contact_rate_z(&from.ev);
    let mut theta = S::theta(&from.ev);
    if slope0.abs() > 1e-9 {
        let dtheta = (travel_mm - from.travel_mm) / slope0;
        if dtheta.abs() < 0.3 {
            theta += dtheta;
        }
    }
    let mut ev = match solver.eval(theta, rack_mm) {
        Ok(ev) => ev,
        Err(_) => solver.eval(S::theta(&from.ev), rack_mm)?,
    };
    let mut f = S::contact_z(&ev) - target;
    let done = |ev: S::Eval| Solved {
        travel_mm,
        rack_mm,
        ev,
    };
    // Iterations in a row that did not halve |f|: Newton converges
    // quadratically on a reachable target, so a run of slow steps
    // means the target lies beyond a fold of K_z(theta) (lock-up).
    let mut slow = 0;
    // The last assembly failure met in this solve: the reason given when
    // the target cannot be met (a tie rod at its dead centre ends the
    // poses there; only where every pose assembles is it a lock-up).
    let mut last_err = AssemblyFailure::LockUp;
    for _ in 0..MAX_NEWTON_ITERATIONS {
        if f.abs() < TRAVEL_TOL_MM {
            return Ok(done(ev));
        }
        let slope = S::contact_rate_z(&ev);
        if !(slope.abs() > 1e-6) {
            return Err(last_err);
        }
        let mut step = (-f / slope).clamp(-0.2, 0.2);
        let mut next_ev = None;
        for _ in 0..MAX_STEP_HALVINGS {
            match solver.eval(S::theta(&ev) + step, rack_mm) {
                Ok(next) if (S::contact_z(&next) - target).abs() < f.abs() => {
                    next_ev = Some(next);
                    break;
                }
                Ok(_) => {}
                Err(err) => last_err = err,
            }
            step *= 0.5;
        }
        let Some(next) = next_ev else {
            // No step reduces |f|: converged as far as rounding allows,
            // or stuck against an assembly limit.
            return if f.abs() < 1e-7 {
                Ok(done(ev))
            } else {
                Err(last_err)
            };
        };
        let f_next = S::contact_z(&next) - target;
        slow = if f_next.abs() > 0.5 * f.abs() {
            slow + 1
        } else {
            0
        };
        ev = next;
        f = f_next;
        if slow >= MAX_SLOW_STEPS && f.abs() > 1e-7 {
            return Err(last_err);
        }
    }
    if f.abs() < 1e-7 {
        Ok(done(ev))
    } else {
        Err(last_err)
    }
}

/// Solves (`travel_mm`, `rack_mm`) continuing from `from`, splitting the
/// step in halves where a direct solve fails.
pub(super) fn advance<S: ArmSolver>(
    solver: &S,
    k0_z: f64,
    from: &Solved<S::Eval>,
    travel_mm: f64,
    rack_mm: f64,
    depth: u32,
) -> Result<Solved<S::Eval>, AssemblyFailure> {
    match newton(solver, k0_z, from, travel_mm, rack_mm) {
        Ok(s) => Ok(s),
        Err(err) if depth >= MAX_SUBSTEP_DEPTH => Err(err),
        Err(_) => {
            let mid_t = 0.5 * (from.travel_mm + travel_mm);
            let mid_r = 0.5 * (from.rack_mm + rack_mm);
            let mid = advance(solver, k0_z, from, mid_t, mid_r, depth + 1)?;
            advance(solver, k0_z, &mid, travel_mm, rack_mm, depth + 1)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circle_sphere_solutions_lie_on_both() {
        // Circle: centre 0, radius 2 in the x-y plane (u = x, w = y);
        // sphere: centre (3, 0, 1), radius 2. |p - c|^2 = 4 + 10 - 12 cos phi
        // = 4 gives cos phi = 10/12 -> phi = +-33.557 deg.
        let c = V3::new(3.0, 0.0, 1.0);
        let (p, q, s) = (
            2.0 * 2.0 * (-c).dot(&V3::x()),
            2.0 * 2.0 * (-c).dot(&V3::y()),
            4.0 - c.norm_squared() - 4.0,
        );
        let mut sines = Vec::new();
        for sign in [1.0, -1.0] {
            let (cp, sp) = circle_sphere(p, q, s, sign).unwrap();
            assert!((cp - 10.0 / 12.0).abs() < 1e-15);
            assert!((sp.abs() - (1.0 - (10.0f64 / 12.0).powi(2)).sqrt()).abs() < 1e-15);
            sines.push(sp);
            let pt = V3::new(2.0 * cp, 2.0 * sp, 0.0);
            assert!(((pt - c).norm() - 2.0).abs() < 1e-14);
        }
        // The two branches are the two distinct intersections.
        assert!((sines[0] + sines[1]).abs() < 1e-15 && sines[0] != 0.0);
        // A sphere of radius 0.5 there misses the circle; a degenerate
        // circle (P = Q = 0) has no solution either.
        assert!(circle_sphere(p, q, 0.25 - c.norm_squared() - 4.0, 1.0).is_none());
        assert!(circle_sphere(0.0, 0.0, 1.0, 1.0).is_none());
        assert!(circle_sphere(f64::NAN, 1.0, 1.0, 1.0).is_none());
    }

    #[test]
    fn circle_of_a_point_about_an_axis() {
        let c = Circle::of(
            &V3::new(1.0, 5.0, 0.0),
            &V3::new(0.0, 0.0, 0.0),
            &V3::new(2.0, 0.0, 0.0),
        );
        assert_eq!(c.center, V3::new(1.0, 0.0, 0.0));
        assert_eq!(c.radius, 5.0);
        // Quarter turn about +x takes +y to +z.
        assert!((c.at(0.0, 1.0) - V3::new(1.0, 0.0, 5.0)).norm() < 1e-15);
        // A point on the axis stays put.
        let fixed = Circle::of_or_fixed(
            &V3::new(1.0, 0.0, 0.0),
            &V3::new(0.0, 0.0, 0.0),
            &V3::new(2.0, 0.0, 0.0),
        );
        assert_eq!(fixed.at(0.3, 0.9), V3::new(1.0, 0.0, 0.0));
    }
}
