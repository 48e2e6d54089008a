//! The closed-form (fast-path) solver of the double-wishbone linkage.
//!
//! The paper's constraints (eqs. 1-4) are solved in a chain of closed
//! forms, with one scalar Newton iteration on top:
//! 1. the lower arm turns by theta about its pivot axis A-C, so B moves on
//!    a circle (|A-B|, |C-B| held);
//! 2. E lies on the upper arm's circle about D-F at the distance |E-B| from
//!    B: a circle/sphere intersection (|D-E|, |F-E|, |B-E| held);
//! 3. the upright's rotation about the kingpin axis B-E puts G on a circle
//!    about that axis at |I-G| from I: a second circle/sphere intersection
//!    (the tie rod; the rack moves I by +y);
//! 4. the upright's other points (H, J, the spin axis) follow rigidly.
//!
//! Bump travel is defined at the contact point K (CONVENTIONS §1), so theta
//! is found by Newton's method on K_z(theta) = K0_z + travel, with the
//! analytic derivative from the linkage's velocity. Each circle/sphere
//! intersection has two solutions; the one of the design position is kept
//! (the assembly branch) for the whole life of a [`Linkage`].

// `!(x > limit)` is deliberate: a NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use nalgebra::Vector3;

use super::alignment::{
    camber_deg, caster_deg, contact_point, ground_offsets_mm, kpi_deg, mechanical_trail_mm,
    roll_center_height_ground_mm, toe_deg, BumpPoint,
};
use super::{Axle, Design, Hardpoint, Hardpoints, KinematicsError, SpringArm};

type V3 = Vector3<f64>;

/// Why the linkage cannot assemble at a requested travel / rack value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AssemblyFailure {
    /// The upper arm's ball-joint circle does not reach the sphere of
    /// radius |B-E| about B (the arms have locked up).
    UpperArmCannotReach,
    /// The tie rod cannot reach the upright's steering-arm circle.
    TieRodCannotReach,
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
fn circle_sphere(p: f64, q: f64, s: f64, sign: f64) -> Option<(f64, f64)> {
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
struct Circle {
    axis: V3,
    center: V3,
    radius: f64,
    u: V3,
    w: V3,
}

impl Circle {
    /// The circle of `p` turning about the axis through `a` and `b`.
    fn of(p: &V3, a: &V3, b: &V3) -> Circle {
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

    #[inline]
    fn at(&self, c: f64, s: f64) -> V3 {
        self.center + (self.u * c + self.w * s) * self.radius
    }
}

/// The spring's geometry: its arm end turns with the named arm.
#[derive(Debug, Clone, Copy)]
struct SpringLink {
    arm: SpringArm,
    circle: Circle,
    upper: V3,
    length0: f64,
}

/// One solved pose with everything the metrics need (internal).
#[derive(Debug, Clone, Copy)]
struct Eval {
    theta: f64,
    cos_phi: f64,
    sin_phi: f64,
    /// d(phi)/d(theta).
    phi_rate: f64,
    b: V3,
    e: V3,
    g: V3,
    i: V3,
    h: V3,
    j: V3,
    s: V3,
    k: V3,
    /// Velocity of the wheel's material point at K per unit theta.
    k_rate: V3,
}

/// The state of a solved point, from which the next point continues and
/// from which poses and metrics are read. Obtain one from
/// [`Linkage::design_state`] or [`Linkage::step`].
#[derive(Debug, Clone, Copy)]
pub struct SolverState {
    travel_mm: f64,
    rack_mm: f64,
    ev: Eval,
}

impl SolverState {
    /// The bump travel this state was solved for, mm.
    pub fn travel_mm(&self) -> f64 {
        self.travel_mm
    }
    /// The rack travel this state was solved for, mm.
    pub fn rack_mm(&self) -> f64 {
        self.rack_mm
    }
    /// The lower arm's rotation from the design position about the axis
    /// A -> C (front to rear lower pivot), rad.
    pub fn lower_arm_angle_rad(&self) -> f64 {
        self.ev.theta
    }
}

/// One solved pose, mm: every hardpoint where it is now (the body points
/// stay at their design positions), the spin axis and the contact point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    pub travel_mm: f64,
    pub rack_mm: f64,
    /// The hardpoints in this pose; also `pose[Hardpoint::WheelCenter]`.
    pub points: Hardpoints,
    /// Unit spin axis s, outboard.
    pub spin_axis: V3,
    /// Contact point K.
    pub contact_point: V3,
}

impl std::ops::Index<Hardpoint> for Pose {
    type Output = V3;

    /// Panics for an absent spring end, as [`Hardpoints`] does.
    fn index(&self, point: Hardpoint) -> &V3 {
        &self.points[point]
    }
}

impl Pose {
    /// The kingpin axis k = E - B (not unit).
    fn kingpin(&self) -> V3 {
        self[Hardpoint::UpperBallJoint] - self[Hardpoint::LowerBallJoint]
    }
    pub fn camber_deg(&self) -> f64 {
        camber_deg(&self.spin_axis)
    }
    pub fn toe_deg(&self) -> f64 {
        toe_deg(&self.spin_axis)
    }
    pub fn caster_deg(&self) -> f64 {
        caster_deg(&self.kingpin())
    }
    pub fn kpi_deg(&self) -> f64 {
        kpi_deg(&self.kingpin())
    }
}

/// Convergence tolerance on the contact point's height, mm.
const TRAVEL_TOL_MM: f64 = 1e-11;
const MAX_NEWTON_ITERATIONS: usize = 40;
/// Substep levels (the step split in halves) before a point is declared
/// unreachable: locates the failure within 1/64 of a grid step.
const MAX_SUBSTEP_DEPTH: u32 = 6;
const MAX_STEP_HALVINGS: usize = 16;
const MAX_SLOW_STEPS: usize = 4;

/// A prepared solver for one design: every constant length, axis and
/// local coordinate is computed once, so that a solved point costs well
/// under a microsecond.
#[derive(Debug, Clone)]
pub struct Linkage {
    axle: Axle,
    radius: f64,
    hardpoints: Hardpoints,
    lower: Circle,
    upper: Circle,
    kingpin_length: f64,
    inv_kingpin_length: f64,
    upper_sign: f64,
    /// Reference direction (world) for the upright's rotation about the
    /// kingpin axis: G0's offset from the axis at design, unit.
    ref_dir: V3,
    /// G's position along and off the kingpin axis.
    g_axial: f64,
    g_radius: f64,
    tie_rod_length: f64,
    tie_rod_sign: f64,
    /// I at the design position (the rack moves it by +y).
    i0: V3,
    /// Local coordinates (along k, p, m) of H, J and the spin axis.
    h_local: V3,
    j_local: V3,
    s_local: V3,
    spring: Option<SpringLink>,
    k0: V3,
    h0: V3,
    design: SolverState,
}

impl Linkage {
    /// Prepares the solver; fails (never panics) for a design that does not
    /// validate or does not assemble at its own design position.
    pub fn new(design: &Design) -> Result<Linkage, KinematicsError> {
        use Hardpoint::*;
        design.validate()?;
        let hp = &design.hardpoints;
        let lower = Circle::of(
            &hp[LowerBallJoint],
            &hp[LowerFrontPivot],
            &hp[LowerRearPivot],
        );
        let upper = Circle::of(
            &hp[UpperBallJoint],
            &hp[UpperFrontPivot],
            &hp[UpperRearPivot],
        );
        let b0 = hp[LowerBallJoint];
        let e0 = hp[UpperBallJoint];
        let kingpin_length = (e0 - b0).norm();
        let k0hat = (e0 - b0) / kingpin_length;
        let g_rel = hp[TieRodOuter] - b0;
        let g_axial = g_rel.dot(&k0hat);
        let g_perp = g_rel - k0hat * g_axial;
        let g_radius = g_perp.norm();
        let ref_dir = g_perp / g_radius;
        let m0 = k0hat.cross(&ref_dir);
        let local = |v: V3| V3::new(v.dot(&k0hat), v.dot(&ref_dir), v.dot(&m0));
        let spin = (hp[WheelCenter] - hp[SpindlePoint]).normalize();
        let spring = match (hp.get(SpringLower), hp.get(SpringUpper)) {
            (Some(l), Some(u)) => {
                let circle = match design.spring_arm {
                    SpringArm::Lower => Circle::of(l, &hp[LowerFrontPivot], &hp[LowerRearPivot]),
                    SpringArm::Upper => Circle::of(l, &hp[UpperFrontPivot], &hp[UpperRearPivot]),
                };
                Some(SpringLink {
                    arm: design.spring_arm,
                    circle: if circle.radius > 0.0 {
                        circle
                    } else {
                        // A spring end on the arm's axis does not move.
                        Circle {
                            radius: 0.0,
                            u: V3::zeros(),
                            w: V3::zeros(),
                            ..circle
                        }
                    },
                    upper: *u,
                    length0: (u - l).norm(),
                })
            }
            _ => None,
        };
        let mut linkage = Linkage {
            axle: design.axle,
            radius: design.wheel.loaded_radius_mm,
            hardpoints: *hp,
            lower,
            upper,
            kingpin_length,
            inv_kingpin_length: 1.0 / kingpin_length,
            upper_sign: 1.0,
            ref_dir,
            g_axial,
            g_radius,
            tie_rod_length: (hp[TieRodOuter] - hp[TieRodInner]).norm(),
            tie_rod_sign: 1.0,
            i0: hp[TieRodInner],
            h_local: local(hp[WheelCenter] - b0),
            j_local: local(hp[SpindlePoint] - b0),
            s_local: local(spin),
            spring,
            k0: contact_point(&hp[WheelCenter], &spin, design.wheel.loaded_radius_mm),
            h0: hp[WheelCenter],
            design: SolverState {
                travel_mm: 0.0,
                rack_mm: 0.0,
                ev: Eval {
                    theta: 0.0,
                    cos_phi: 1.0,
                    sin_phi: 0.0,
                    phi_rate: 0.0,
                    b: b0,
                    e: e0,
                    g: hp[TieRodOuter],
                    i: hp[TieRodInner],
                    h: hp[WheelCenter],
                    j: hp[SpindlePoint],
                    s: spin,
                    k: V3::zeros(),
                    k_rate: V3::zeros(),
                },
            },
        };
        // Pick the branches of the design position: the one whose solution
        // at theta = 0, rack = 0 reproduces the design's E and G.
        let fail = |reason| KinematicsError::CannotAssemble {
            travel_mm: 0.0,
            rack_mm: 0.0,
            last_travel_mm: None,
            last_rack_mm: None,
            reason,
        };
        let mut best = (f64::INFINITY, 1.0, 1.0);
        for us in [1.0, -1.0] {
            for ts in [1.0, -1.0] {
                linkage.upper_sign = us;
                linkage.tie_rod_sign = ts;
                if let Ok(ev) = linkage.eval(0.0, 0.0) {
                    let err = (ev.e - e0).norm() + (ev.g - hp[TieRodOuter]).norm();
                    if err < best.0 {
                        best = (err, us, ts);
                    }
                }
            }
        }
        if !(best.0 < 1e-6 * (1.0 + kingpin_length)) {
            return Err(fail(AssemblyFailure::Degenerate));
        }
        linkage.upper_sign = best.1;
        linkage.tie_rod_sign = best.2;
        let ev = linkage.eval(0.0, 0.0).map_err(fail)?;
        linkage.design.ev = ev;
        Ok(linkage)
    }

    /// The axle the design belongs to.
    pub fn axle(&self) -> Axle {
        self.axle
    }

    /// The design's hardpoints (body points are fixed at these).
    pub fn hardpoints(&self) -> &Hardpoints {
        &self.hardpoints
    }

    /// The design position: travel 0, rack 0.
    pub fn design_state(&self) -> SolverState {
        self.design
    }

    /// The contact point K at the design position, mm.
    pub fn design_contact_point(&self) -> V3 {
        self.k0
    }

    /// Solves the linkage at (`theta`, `rack_mm`) in closed form, with the
    /// velocity per unit theta.
    fn eval(&self, theta: f64, rack_mm: f64) -> Result<Eval, AssemblyFailure> {
        let (st, ct) = theta.sin_cos();
        let b = self.lower.at(ct, st);
        // 2. E: upper circle meets the sphere |E - B| = kingpin length.
        let up = &self.upper;
        let d = up.center - b;
        let (cos_phi, sin_phi) = circle_sphere(
            2.0 * up.radius * d.dot(&up.u),
            2.0 * up.radius * d.dot(&up.w),
            self.kingpin_length * self.kingpin_length - d.norm_squared() - up.radius * up.radius,
            self.upper_sign,
        )
        .ok_or(AssemblyFailure::UpperArmCannotReach)?;
        let e = up.at(cos_phi, sin_phi);
        let kvec = e - b;
        // |E - B| is the kingpin length by construction.
        let khat = kvec * self.inv_kingpin_length;
        // 3. Rotation about the kingpin axis from the tie rod.
        let pref = self.ref_dir - khat * self.ref_dir.dot(&khat);
        let pn = pref.norm();
        if !(pn > 1e-9) {
            return Err(AssemblyFailure::Degenerate);
        }
        let pref = pref / pn;
        let qref = khat.cross(&pref);
        let cg = b + khat * self.g_axial;
        let i = self.i0 + V3::new(0.0, rack_mm, 0.0);
        let d = cg - i;
        let (cp, sp) = circle_sphere(
            2.0 * self.g_radius * d.dot(&pref),
            2.0 * self.g_radius * d.dot(&qref),
            self.tie_rod_length * self.tie_rod_length
                - d.norm_squared()
                - self.g_radius * self.g_radius,
            self.tie_rod_sign,
        )
        .ok_or(AssemblyFailure::TieRodCannotReach)?;
        let p = pref * cp + qref * sp;
        let m = khat.cross(&p);
        // 4. The rigid upright.
        let world = |l: &V3| b + khat * l.x + p * l.y + m * l.z;
        let g = cg + p * self.g_radius;
        let h = world(&self.h_local);
        let j = world(&self.j_local);
        let s = khat * self.s_local.x + p * self.s_local.y + m * self.s_local.z;
        let k = contact_point(&h, &s, self.radius);
        // Velocities per unit theta (rack held).
        let b_rate = self.lower.axis.cross(&(b - self.lower.center));
        let e_dir = up.axis.cross(&(e - up.center));
        let den = kvec.dot(&e_dir);
        let num = kvec.dot(&b_rate);
        if !(den.abs() > 1e-9 * (num.abs() + 1e-3 * kvec.norm_squared())) {
            return Err(AssemblyFailure::LockUp);
        }
        let phi_rate = num / den;
        let e_rate = e_dir * phi_rate;
        let omega_perp = kvec.cross(&(e_rate - b_rate)) / kvec.norm_squared();
        let gi = g - i;
        let gb = g - b;
        let den = gi.dot(&khat.cross(&gb));
        let num = gi.dot(&(b_rate + omega_perp.cross(&gb)));
        if !(den.abs() > 1e-9 * (num.abs() + 1e-3 * gi.norm() * gb.norm())) {
            return Err(AssemblyFailure::TieRodCannotReach);
        }
        let omega = omega_perp - khat * (num / den);
        let k_rate = b_rate + omega.cross(&(k - b));
        Ok(Eval {
            theta,
            cos_phi,
            sin_phi,
            phi_rate,
            b,
            e,
            g,
            i,
            h,
            j,
            s,
            k,
            k_rate,
        })
    }

    /// Newton's method on theta for K_z = K0_z + travel at `rack_mm`,
    /// started from `from`.
    fn newton(
        &self,
        from: &SolverState,
        travel_mm: f64,
        rack_mm: f64,
    ) -> Result<SolverState, AssemblyFailure> {
        let target = self.k0.z + travel_mm;
        // Predictor: first order in travel from the previous point.
        let slope0 = from.ev.k_rate.z;
        let mut theta = from.ev.theta;
        if slope0.abs() > 1e-9 {
            let dtheta = (travel_mm - from.travel_mm) / slope0;
            if dtheta.abs() < 0.3 {
                theta += dtheta;
            }
        }
        let mut ev = match self.eval(theta, rack_mm) {
            Ok(ev) => ev,
            Err(_) => self.eval(from.ev.theta, rack_mm)?,
        };
        let mut f = ev.k.z - target;
        let done = |ev: Eval| SolverState {
            travel_mm,
            rack_mm,
            ev,
        };
        // Iterations in a row that did not halve |f|: Newton converges
        // quadratically on a reachable target, so a run of slow steps
        // means the target lies beyond a fold of K_z(theta) (lock-up).
        let mut slow = 0;
        for _ in 0..MAX_NEWTON_ITERATIONS {
            if f.abs() < TRAVEL_TOL_MM {
                return Ok(done(ev));
            }
            let slope = ev.k_rate.z;
            if !(slope.abs() > 1e-6) {
                return Err(AssemblyFailure::LockUp);
            }
            let mut step = (-f / slope).clamp(-0.2, 0.2);
            let mut next_ev = None;
            let mut last_err = AssemblyFailure::LockUp;
            for _ in 0..MAX_STEP_HALVINGS {
                match self.eval(ev.theta + step, rack_mm) {
                    Ok(next) if (next.k.z - target).abs() < f.abs() => {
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
            let f_next = next.k.z - target;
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
            Err(AssemblyFailure::LockUp)
        }
    }

    fn advance(
        &self,
        from: &SolverState,
        travel_mm: f64,
        rack_mm: f64,
        depth: u32,
    ) -> Result<SolverState, AssemblyFailure> {
        match self.newton(from, travel_mm, rack_mm) {
            Ok(s) => Ok(s),
            Err(err) if depth >= MAX_SUBSTEP_DEPTH => Err(err),
            Err(_) => {
                let mid_t = 0.5 * (from.travel_mm + travel_mm);
                let mid_r = 0.5 * (from.rack_mm + rack_mm);
                let mid = self.advance(from, mid_t, mid_r, depth + 1)?;
                self.advance(&mid, travel_mm, rack_mm, depth + 1)
            }
        }
    }

    /// Solves the point (`travel_mm`, `rack_mm`) continuing from `from`
    /// (a nearby solved point, on the same assembly branch); splits the
    /// step where a direct solve fails. The error names the requested
    /// point and the last assembled one.
    pub fn step(
        &self,
        from: &SolverState,
        travel_mm: f64,
        rack_mm: f64,
    ) -> Result<SolverState, KinematicsError> {
        if !(travel_mm.is_finite() && rack_mm.is_finite()) {
            return Err(KinematicsError::CannotAssemble {
                travel_mm,
                rack_mm,
                last_travel_mm: Some(from.travel_mm),
                last_rack_mm: Some(from.rack_mm),
                reason: AssemblyFailure::Degenerate,
            });
        }
        self.advance(from, travel_mm, rack_mm, 0).map_err(|reason| {
            KinematicsError::CannotAssemble {
                travel_mm,
                rack_mm,
                last_travel_mm: Some(from.travel_mm),
                last_rack_mm: Some(from.rack_mm),
                reason,
            }
        })
    }

    /// Solves one point from the design position.
    pub fn solve(&self, travel_mm: f64, rack_mm: f64) -> Result<SolverState, KinematicsError> {
        self.step(&self.design, travel_mm, rack_mm)
    }

    /// The pose of a solved state.
    pub fn pose(&self, state: &SolverState) -> Pose {
        use Hardpoint::*;
        let ev = &state.ev;
        let mut points = self.hardpoints;
        for (point, at) in [
            (LowerBallJoint, ev.b),
            (UpperBallJoint, ev.e),
            (TieRodOuter, ev.g),
            (TieRodInner, ev.i),
            (WheelCenter, ev.h),
            (SpindlePoint, ev.j),
        ] {
            points.set(point, at);
        }
        if let Some(sp) = &self.spring {
            points.set(SpringLower, self.spring_point(sp, ev));
        }
        Pose {
            travel_mm: state.travel_mm,
            rack_mm: state.rack_mm,
            points,
            spin_axis: ev.s,
            contact_point: ev.k,
        }
    }

    fn spring_point(&self, sp: &SpringLink, ev: &Eval) -> V3 {
        match sp.arm {
            SpringArm::Lower => {
                let (s, c) = ev.theta.sin_cos();
                sp.circle.at(c, s)
            }
            SpringArm::Upper => sp.circle.at(ev.cos_phi, ev.sin_phi),
        }
    }

    /// Velocity of the wheel's material point at K per mm of bump travel
    /// (its z component is 1), rack held: the input of the roll-centre
    /// construction.
    pub fn contact_velocity_per_travel(&self, state: &SolverState) -> V3 {
        state.ev.k_rate / state.ev.k_rate.z
    }

    /// Every CONVENTIONS §1 metric of a solved state (travel is the
    /// requested value, met to 1e-11 mm).
    pub fn bump_point(&self, state: &SolverState) -> BumpPoint {
        let ev = &state.ev;
        let kvec = ev.e - ev.b;
        let camber = camber_deg(&ev.s);
        let toe = toe_deg(&ev.s);
        let caster = caster_deg(&kvec);
        let kpi = kpi_deg(&kvec);
        let (scrub, caster_offset) = ground_offsets_mm(&ev.b, &kvec, &ev.k);
        let dx = ev.k.x - self.k0.x;
        let rc_ground = roll_center_height_ground_mm(&ev.k, &ev.k_rate);
        let (spring_travel, motion_ratio) = match &self.spring {
            Some(sp) => {
                let sl = self.spring_point(sp, ev);
                let along = sl - sp.upper;
                let len = along.norm();
                let rate = match sp.arm {
                    SpringArm::Lower => 1.0,
                    SpringArm::Upper => ev.phi_rate,
                };
                let sl_rate = sp.circle.axis.cross(&(sl - sp.circle.center)) * rate;
                let dl_dtheta = along.dot(&sl_rate) / len;
                (Some(len - sp.length0), Some(-dl_dtheta / ev.k_rate.z))
            }
            None => (None, None),
        };
        BumpPoint {
            travel_mm: state.travel_mm,
            wheel_center_travel_mm: ev.h.z - self.h0.z,
            camber_deg: camber,
            toe_deg: toe,
            caster_deg: caster,
            kpi_deg: kpi,
            scrub_radius_mm: scrub,
            caster_offset_mm: caster_offset,
            mechanical_trail_mm: mechanical_trail_mm(caster_offset, caster),
            half_track_change_mm: ev.k.y - self.k0.y,
            wheelbase_change_mm: match self.axle {
                Axle::Front => -dx,
                Axle::Rear => dx,
            },
            roll_center_height_ground_mm: rc_ground,
            roll_center_height_body_mm: rc_ground + state.travel_mm,
            spring_travel_mm: spring_travel,
            motion_ratio,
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
    }
}
