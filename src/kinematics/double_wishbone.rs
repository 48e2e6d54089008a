//! The closed-form solver of the double-wishbone linkage.
//!
//! The paper's constraints (eqs. 1-4) are solved in a chain of closed
//! forms, with one scalar Newton iteration on top ([`super::assembly`]):
//! 1. the lower arm turns by theta about its pivot axis A-C, so B moves on
//!    a circle (|A-B|, |C-B| held);
//! 2. E lies on the upper arm's circle about D-F at the distance |E-B| from
//!    B: a circle/sphere intersection (|D-E|, |F-E|, |B-E| held);
//! 3. the upright's rotation about the kingpin axis B-E puts G on a circle
//!    about that axis at |I-G| from I: a second circle/sphere intersection
//!    (the tie rod; the rack moves I by +y);
//! 4. the upright's other points (H, J, the spin axis) follow rigidly.
//!
//! Each circle/sphere intersection has two solutions; the one of the
//! design position is kept (the assembly branch) for the whole life of the
//! solver.

// `!(x > limit)` is deliberate: a NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use nalgebra::Vector3;

use super::alignment::contact_point;
use super::assembly::{
    circle_sphere, design_branch, upright_angular_rate, ArmSolver, AssemblyFailure, Circle,
    MovingPoints,
};
use super::hardpoint::Hardpoint;
use super::hardpoints::{Design, Hardpoints, SpringArm};

type V3 = Vector3<f64>;

/// The spring's geometry: its arm end turns with the named arm.
#[derive(Debug, Clone, Copy)]
struct SpringLink {
    arm: SpringArm,
    circle: Circle,
    upper: V3,
    length0: f64,
}

/// One solved pose with everything the metrics need.
#[derive(Debug, Clone, Copy)]
pub(super) struct Eval {
    pub theta: f64,
    cos_phi: f64,
    sin_phi: f64,
    /// d(phi)/d(theta).
    phi_rate: f64,
    pub moving: MovingPoints,
    pub e: V3,
    pub s: V3,
    pub k: V3,
    /// Velocity of the wheel's material point at K per unit theta.
    pub k_rate: V3,
    /// Velocity of B and the upright's angular velocity, per unit theta.
    pub b_rate: V3,
    pub omega: V3,
}

/// The prepared double-wishbone solver: every constant length, axis and
/// local coordinate computed once.
#[derive(Debug, Clone)]
pub(super) struct DoubleWishbone {
    radius: f64,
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
}

/// A spring's state at a pose: its length, travel L - L0 (+ extension)
/// and motion ratio -dL/d(travel).
pub(super) struct SpringAt {
    pub length_mm: f64,
    pub travel_mm: f64,
    pub motion_ratio: f64,
}

impl DoubleWishbone {
    /// The solver of a validated design and its design pose (theta 0,
    /// rack 0), on the branches that reproduce the design's E and G.
    pub fn new(design: &Design) -> Result<(DoubleWishbone, Eval), AssemblyFailure> {
        use Hardpoint::*;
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
            (Some(l), Some(u)) => Some(SpringLink {
                arm: design.spring_arm,
                circle: match design.spring_arm {
                    SpringArm::Lower => {
                        Circle::of_or_fixed(l, &hp[LowerFrontPivot], &hp[LowerRearPivot])
                    }
                    SpringArm::Upper => {
                        Circle::of_or_fixed(l, &hp[UpperFrontPivot], &hp[UpperRearPivot])
                    }
                },
                upper: *u,
                length0: (u - l).norm(),
            }),
            _ => None,
        };
        let mut solver = DoubleWishbone {
            radius: design.wheel.loaded_radius_mm,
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
        };
        // The branches of the design position (upper arm, tie rod): the
        // pair whose solution reproduces the design's E and G.
        let ev = design_branch(
            &mut solver,
            &[(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)],
            |solver, (upper_sign, tie_rod_sign)| {
                solver.upper_sign = upper_sign;
                solver.tie_rod_sign = tie_rod_sign;
            },
            |ev| (ev.e - e0).norm() + (ev.moving.g - hp[TieRodOuter]).norm(),
            1e-6 * (1.0 + kingpin_length),
        )?;
        Ok((solver, ev))
    }

    /// The moving points of a pose, set into `points` (a copy of the
    /// design's).
    pub fn place(&self, ev: &Eval, points: &mut Hardpoints) {
        ev.moving.place((Hardpoint::UpperBallJoint, ev.e), points);
        if let Some(sp) = &self.spring {
            points.set(Hardpoint::SpringLower, self.spring_point(sp, ev));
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

    /// Whether the design has a spring.
    pub fn has_spring(&self) -> bool {
        self.spring.is_some()
    }

    /// The spring's length, travel and motion ratio; `None` without one.
    pub fn spring(&self, ev: &Eval) -> Option<SpringAt> {
        let sp = self.spring.as_ref()?;
        let sl = self.spring_point(sp, ev);
        let along = sl - sp.upper;
        let len = along.norm();
        let rate = match sp.arm {
            SpringArm::Lower => 1.0,
            SpringArm::Upper => ev.phi_rate,
        };
        let sl_rate = sp.circle.axis.cross(&(sl - sp.circle.center)) * rate;
        let dl_dtheta = along.dot(&sl_rate) / len;
        Some(SpringAt {
            length_mm: len,
            travel_mm: len - sp.length0,
            motion_ratio: -dl_dtheta / ev.k_rate.z,
        })
    }
}

impl ArmSolver for DoubleWishbone {
    type Eval = Eval;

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
        let omega = upright_angular_rate(&khat, omega_perp, &b, &b_rate, &g, &i)?;
        let k_rate = b_rate + omega.cross(&(k - b));
        Ok(Eval {
            theta,
            cos_phi,
            sin_phi,
            phi_rate,
            moving: MovingPoints { b, g, i, h, j },
            e,
            s,
            k,
            k_rate,
            b_rate,
            omega,
        })
    }

    fn theta(ev: &Eval) -> f64 {
        ev.theta
    }

    fn contact_z(ev: &Eval) -> f64 {
        ev.k.z
    }

    fn contact_rate_z(ev: &Eval) -> f64 {
        ev.k_rate.z
    }
}
