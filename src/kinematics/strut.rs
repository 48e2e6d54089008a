//! The closed-form solver of the MacPherson strut (CONVENTIONS §10).
//!
//! Joints: the lower arm turns about A-C (B on its circle); the strut tube
//! is rigid with the upright and its rod slides and turns in it, spherical
//! at the top mount T on the body, so the upright-fixed strut line (through
//! S, direction u) passes through T; the tie rod keeps |G - I|. One degree
//! of freedom (travel), the rack an input. The chain of closed forms:
//! 1. the lower arm's angle theta puts B on its circle about A-C;
//! 2. the strut line keeps B at its fixed offset d_B from the axis, so in
//!    the upright's own frame T lies on that line at lambda from B's foot,
//!    lambda^2 = |T - B|^2 - d_B^2 (the strut cone about w = unit(T - B),
//!    sin(alpha) = d_B / |T - B|; two branches, the design's kept): this
//!    gives the kingpin direction B -> T in the upright's frame;
//! 3. with B and the direction B -> T fixed, the upright can only turn by
//!    phi about the kingpin axis B-T; the tie rod gives phi in closed form,
//!    P cos(phi) + Q sin(phi) = M (two branches, the design's kept);
//! 4. the upright's points follow rigidly; the strut length |T - S| is an
//!    output, never a constraint.
//!
//! Newton's method on theta then meets the requested travel at K
//! ([`super::assembly`]). Velocities per unit theta: B's from the arm; the
//! upright's point at T moves only along the strut axis (the rod slides),
//! v_T = v_B + omega x (T - B) = sigma u, which gives omega off the kingpin
//! axis and sigma = -dL/dtheta; the tie rod's length gives omega along it.

// `!(x > limit)` is deliberate: a NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use nalgebra::{Matrix3, Vector3};

use super::alignment::contact_point;
use super::assembly::{
    circle_sphere, design_branch, upright_angular_rate, ArmSolver, AssemblyFailure, Circle,
    MovingPoints,
};
use super::double_wishbone::SpringAt;
use super::hardpoint::Hardpoint;
use super::hardpoints::{Design, Hardpoints};

type V3 = Vector3<f64>;

/// One solved pose with everything the outputs need.
#[derive(Debug, Clone, Copy)]
pub(super) struct Eval {
    pub theta: f64,
    pub moving: MovingPoints,
    pub s: V3,
    pub k: V3,
    /// The strut's lower mount S now.
    strut_lower: V3,
    /// The strut axis u = unit(T - S) now.
    pub axis: V3,
    /// The strut length L = |T - S|, mm.
    pub length: f64,
    /// The upright's rotation from the design position.
    rot: Matrix3<f64>,
    /// Velocity of the wheel's material point at K, of B, the upright's
    /// angular velocity, and dL/dtheta, per unit theta.
    pub k_rate: V3,
    pub b_rate: V3,
    pub omega: V3,
    length_rate: f64,
}

/// The spring seats: the lower one fixed in the upright, the upper one
/// carried by the top mount, so that relative to the upright it slides
/// along the strut axis by the strut's extension (CONVENTIONS §10).
#[derive(Debug, Clone, Copy)]
struct Seats {
    /// P_l0 - B0.
    lower_rel: V3,
    /// P_u0 - P_l0.
    upper_from_lower: V3,
    length0: f64,
}

/// The prepared strut solver.
#[derive(Debug, Clone)]
pub(super) struct Strut {
    radius: f64,
    lower: Circle,
    /// The top mount T (body).
    top: V3,
    /// The strut axis at design u0, the unit offset n0 from B0 to its foot
    /// on the axis, and e_b = u0 x n0, normal to both: an upright-fixed
    /// frame in which the kingpin direction B -> T is (lambda u0 + d_B n0) / |T - B|.
    u0: V3,
    n0: V3,
    e_b: V3,
    /// B0's distance from the strut axis, mm.
    d_b: f64,
    /// (B0 - S0).u0: L = lambda + f0.
    f0: f64,
    lambda_sign: f64,
    /// Design positions relative to B0: G, H, J, S; the spin axis.
    g_rel: V3,
    h_rel: V3,
    j_rel: V3,
    s_rel: V3,
    spin0: V3,
    /// g_rel . e_b (constant, e_b being fixed in the upright).
    g_b: f64,
    tie_rod_length: f64,
    tie_rod_sign: f64,
    i0: V3,
    length0: f64,
    seats: Option<Seats>,
}

/// The strut's own outputs at a pose (CONVENTIONS §10).
pub(super) struct StrutAt {
    pub length_mm: f64,
    pub travel_mm: f64,
    pub motion_ratio: f64,
    pub inclination_deg: f64,
}

impl Strut {
    /// The solver of a validated strut design and its design pose (theta
    /// 0, rack 0), on the tie-rod branch that reproduces the design's G.
    pub fn new(design: &Design) -> Result<(Strut, Eval), AssemblyFailure> {
        use Hardpoint::*;
        let hp = &design.hardpoints;
        let b0 = hp[LowerBallJoint];
        let top = hp[StrutTopMount];
        let s0 = hp[StrutLowerMount];
        let u0 = (top - s0).normalize();
        let f0 = (b0 - s0).dot(&u0);
        // B0's foot on the strut axis, F0 = S0 + u0 ((B0 - S0).u0).
        let to_foot = (s0 + u0 * f0) - b0;
        let d_b = to_foot.norm();
        let g_rel = hp[TieRodOuter] - b0;
        let n0 = if d_b > 1e-9 * (1.0 + f0.abs()) {
            to_foot / d_b
        } else {
            // B on the strut axis (kingpin = strut axis): any direction
            // normal to u0 fixed in the upright serves; G's offset is one.
            (g_rel - u0 * g_rel.dot(&u0)).normalize()
        };
        let e_b = u0.cross(&n0);
        let lambda0 = (top - b0).dot(&u0);
        let seats = match (hp.get(SpringLower), hp.get(SpringUpper)) {
            (Some(l), Some(u)) => Some(Seats {
                lower_rel: l - b0,
                upper_from_lower: u - l,
                length0: (u - l).norm(),
            }),
            _ => None,
        };
        let mut solver = Strut {
            radius: design.wheel.loaded_radius_mm,
            lower: Circle::of(&b0, &hp[LowerFrontPivot], &hp[LowerRearPivot]),
            top,
            u0,
            n0,
            e_b,
            d_b,
            f0,
            lambda_sign: if lambda0 < 0.0 { -1.0 } else { 1.0 },
            g_rel,
            h_rel: hp[WheelCenter] - b0,
            j_rel: hp[SpindlePoint] - b0,
            s_rel: s0 - b0,
            spin0: (hp[WheelCenter] - hp[SpindlePoint]).normalize(),
            g_b: g_rel.dot(&e_b),
            tie_rod_length: (hp[TieRodOuter] - hp[TieRodInner]).norm(),
            tie_rod_sign: 1.0,
            i0: hp[TieRodInner],
            length0: (top - s0).norm(),
            seats,
        };
        // The tie-rod branch of the design position: the one that
        // reproduces G (and H) at theta = 0, rack = 0.
        let tolerance_mm = 1e-6 * (1.0 + solver.length0);
        let ev = design_branch(
            &mut solver,
            &[1.0, -1.0],
            |solver, tie_rod_sign| solver.tie_rod_sign = tie_rod_sign,
            |ev| (ev.moving.g - hp[TieRodOuter]).norm() + (ev.moving.h - hp[WheelCenter]).norm(),
            tolerance_mm,
        )?;
        Ok((solver, ev))
    }

    /// The moving points of a pose, set into `points` (a copy of the
    /// design's; T stays on the body).
    pub fn place(&self, ev: &Eval, points: &mut Hardpoints) {
        use Hardpoint::*;
        ev.moving.place((StrutLowerMount, ev.strut_lower), points);
        if let Some(seats) = &self.seats {
            let lower = ev.moving.b + ev.rot * seats.lower_rel;
            let upper = lower + ev.rot * self.spring_vector(seats, ev);
            points.set(SpringLower, lower);
            points.set(SpringUpper, upper);
        }
    }

    /// The spring from its lower to its upper seat in the upright's design
    /// frame: (P_u0 - P_l0) + (L - L0) u0.
    fn spring_vector(&self, seats: &Seats, ev: &Eval) -> V3 {
        seats.upper_from_lower + self.u0 * (ev.length - self.length0)
    }

    /// The strut length, travel, motion ratio and inclination.
    pub fn strut(&self, ev: &Eval) -> StrutAt {
        StrutAt {
            length_mm: ev.length,
            travel_mm: ev.length - self.length0,
            motion_ratio: -ev.length_rate / ev.k_rate.z,
            inclination_deg: (-ev.axis.y).atan2(ev.axis.z).to_degrees(),
        }
    }

    /// The spring through its seats; without seats the spring is the strut.
    pub fn spring(&self, ev: &Eval) -> SpringAt {
        match &self.seats {
            Some(seats) => {
                let v = self.spring_vector(seats, ev);
                let len = v.norm();
                let dl_dtheta = v.dot(&self.u0) / len * ev.length_rate;
                SpringAt {
                    length_mm: len,
                    travel_mm: len - seats.length0,
                    motion_ratio: -dl_dtheta / ev.k_rate.z,
                }
            }
            None => {
                let s = self.strut(ev);
                SpringAt {
                    length_mm: s.length_mm,
                    travel_mm: s.travel_mm,
                    motion_ratio: s.motion_ratio,
                }
            }
        }
    }
}

impl ArmSolver for Strut {
    type Eval = Eval;

    /// Solves the strut at (`theta`, `rack_mm`) in closed form, with the
    /// velocity per unit theta.
    fn eval(&self, theta: f64, rack_mm: f64) -> Result<Eval, AssemblyFailure> {
        let (st, ct) = theta.sin_cos();
        let b = self.lower.at(ct, st);
        // 2. The kingpin direction in the upright's frame: T on the strut
        // line at lambda from B's foot.
        let r = self.top - b;
        let dist2 = r.norm_squared();
        let lambda2 = dist2 - self.d_b * self.d_b;
        if !(lambda2 > 0.0) {
            return Err(AssemblyFailure::StrutCannotReach);
        }
        let lambda = self.lambda_sign * lambda2.sqrt();
        let inv_dist = 1.0 / dist2.sqrt();
        let w = r * inv_dist;
        let w_loc = (self.u0 * lambda + self.n0 * self.d_b) * inv_dist;
        let c_loc = w_loc.cross(&self.e_b);
        // 3. The rotation phi about the kingpin axis from the tie rod: G is
        // on the circle about B-T, centre B + w g_a, radius
        // sqrt(g_b^2 + g_c^2), its offset p g_b + (w x p) g_c with p the
        // image of e_b, p = pref cos(phi) + qref sin(phi).
        let pref = self.e_b - w * self.e_b.dot(&w);
        let pn = pref.norm();
        if !(pn > 1e-9) {
            return Err(AssemblyFailure::Degenerate);
        }
        let pref = pref / pn;
        let qref = w.cross(&pref);
        let (g_a, g_b, g_c) = (self.g_rel.dot(&w_loc), self.g_b, self.g_rel.dot(&c_loc));
        let cg = b + w * g_a;
        let i = self.i0 + V3::new(0.0, rack_mm, 0.0);
        let d = cg - i;
        let (dp, dq) = (d.dot(&pref), d.dot(&qref));
        let (cp, sp) = circle_sphere(
            2.0 * (g_b * dp + g_c * dq),
            2.0 * (g_b * dq - g_c * dp),
            self.tie_rod_length * self.tie_rod_length - d.norm_squared() - (g_b * g_b + g_c * g_c),
            self.tie_rod_sign,
        )
        .ok_or(AssemblyFailure::TieRodCannotReach)?;
        let p = pref * cp + qref * sp;
        let m = w.cross(&p);
        // 4. The rigid upright: R takes (w_loc, e_b, c_loc) to (w, p, m).
        let rot = Matrix3::from_columns(&[w, p, m])
            * Matrix3::from_columns(&[w_loc, self.e_b, c_loc]).transpose();
        let g = b + rot * self.g_rel;
        let h = b + rot * self.h_rel;
        let j = b + rot * self.j_rel;
        let strut_lower = b + rot * self.s_rel;
        let s = rot * self.spin0;
        let axis = rot * self.u0;
        let k = contact_point(&h, &s, self.radius);
        // Velocities per unit theta (rack held). The upright's point at T
        // slides along u: v_B + omega x r = sigma u.
        let b_rate = self.lower.axis.cross(&(b - self.lower.center));
        let ur = axis.dot(&r);
        if !(ur.abs() > 1e-9 * dist2.sqrt()) {
            return Err(AssemblyFailure::LockUp);
        }
        let sigma = b_rate.dot(&r) / ur;
        let omega_perp = r.cross(&(axis * sigma - b_rate)) / dist2;
        let omega = upright_angular_rate(&w, omega_perp, &b, &b_rate, &g, &i)?;
        let k_rate = b_rate + omega.cross(&(k - b));
        Ok(Eval {
            theta,
            moving: MovingPoints { b, g, i, h, j },
            s,
            k,
            strut_lower,
            axis,
            length: lambda + self.f0,
            rot,
            k_rate,
            b_rate,
            omega,
            length_rate: -sigma,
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
