//! [`Linkage`]: the one solver type every caller uses, for any suspension
//! type. It holds the type's closed-form solver (a double wishbone's in
//! [`super::double_wishbone`], a MacPherson strut's in [`super::strut`])
//! and dispatches to it; nothing outside the solvers and the linkage
//! drawing asks which type a design is.
//!
//! Per solved state ([`SolverState`], stepped by continuation in travel
//! and rack) it gives the pose (every point by id, the spin axis, the
//! contact point K: [`Linkage::pose`]), the kingpin axis as two points
//! ([`Pose::kingpin_axis`]), the upright's instantaneous twist per mm of
//! travel with the rack held ([`Linkage::upright_twist`]: the velocity of
//! any point fixed in the upright), the spring's length, travel and
//! motion ratio ([`Linkage::spring`]), a strut's own length, travel,
//! motion ratio and inclination ([`Linkage::strut`]) and every CONVENTIONS
//! §1 metric ([`Linkage::bump_point`]).
//!
//! Bump travel is defined at the contact point K (CONVENTIONS §1): each
//! solver poses the linkage in closed form at a lower-arm angle theta, and
//! theta is found by Newton's method on K_z(theta) = K0_z + travel with
//! the analytic derivative from the linkage's velocity
//! ([`super::assembly`]). The assembly branch of the design position is
//! kept for the whole life of a [`Linkage`].

// `!(x > limit)` is deliberate: a NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use nalgebra::Vector3;

use super::alignment::{
    camber_deg, caster_deg, contact_point, contact_point_along, ground_offsets_mm, kpi_deg,
    mechanical_trail_mm, roll_center_height_ground_mm, toe_deg, BumpPoint,
};
use super::assembly::ArmSolver;
use super::assembly::{advance, Solved};
use super::double_wishbone::{self, DoubleWishbone};
use super::hardpoint::Hardpoint;
use super::hardpoints::{Axle, Design, Hardpoints};
use super::strut::{self, Strut};
use super::suspension::SuspensionKind;
use super::KinematicsError;

pub use super::assembly::AssemblyFailure;
pub use super::pose::Pose;

type V3 = Vector3<f64>;

/// A type's prepared closed-form solver.
#[derive(Debug, Clone)]
enum Solver {
    DoubleWishbone(DoubleWishbone),
    MacPherson(Strut),
}

/// A type's solved pose.
#[derive(Debug, Clone, Copy)]
enum Eval {
    DoubleWishbone(double_wishbone::Eval),
    MacPherson(strut::Eval),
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
        match &self.ev {
            Eval::DoubleWishbone(ev) => ev.theta,
            Eval::MacPherson(ev) => ev.theta,
        }
    }
}

/// The upright's instantaneous motion per mm of bump travel (the contact
/// point's rise), rack held: a point fixed in the upright that is at `p`
/// now moves by [`UprightTwist::velocity_of`]`(p)` mm per mm of travel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UprightTwist {
    /// A point of the upright now (the lower ball joint B), mm.
    pub origin: V3,
    /// The velocity of the upright's point at `origin`, mm per mm.
    pub origin_velocity: V3,
    /// The upright's angular velocity, rad per mm.
    pub angular_velocity: V3,
}

impl UprightTwist {
    /// The velocity (mm per mm of travel) of the upright's material point
    /// that is at `p` now.
    pub fn velocity_of(&self, p: &V3) -> V3 {
        self.origin_velocity + self.angular_velocity.cross(&(p - self.origin))
    }
}

/// The spring at a solved state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpringState {
    /// Its length L between the seats, mm.
    pub length_mm: f64,
    /// L - L0, + = extension, mm.
    pub travel_mm: f64,
    /// MR = -dL/d(travel) (the ride's, CONVENTIONS §7).
    pub motion_ratio: f64,
}

/// A strut's own outputs at a solved state (CONVENTIONS §10).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StrutState {
    /// L = |T - S|, mm.
    pub length_mm: f64,
    /// L - L0, + = extension, mm.
    pub travel_mm: f64,
    /// -dL/d(travel) (about 0.9-1.0).
    pub motion_ratio: f64,
    /// atan2(-u_y, u_z) of the strut axis u = unit(T - S), + = top inboard, deg.
    pub inclination_deg: f64,
}

/// A prepared solver for one design: every constant length, axis and
/// local coordinate is computed once, so that a solved point costs well
/// under a microsecond.
#[derive(Debug, Clone)]
pub struct Linkage {
    axle: Axle,
    hardpoints: Hardpoints,
    solver: Solver,
    k0: V3,
    h0: V3,
    wheel_radius_mm: f64,
    design: SolverState,
}

/// The geometry every metric is read from, for any type.
struct Corner<'a> {
    /// Lower and upper point of the kingpin axis.
    kingpin: (&'a V3, &'a V3),
    h: &'a V3,
    s: &'a V3,
    k: &'a V3,
    /// Velocity of the wheel's material point at K per unit theta.
    k_rate: &'a V3,
}

impl Linkage {
    /// Prepares the solver; fails (never panics) for a design that does not
    /// validate or does not assemble at its own design position.
    pub fn new(design: &Design) -> Result<Linkage, KinematicsError> {
        use Hardpoint::*;
        design.validate()?;
        let fail = |reason| KinematicsError::CannotAssemble {
            travel_mm: 0.0,
            rack_mm: 0.0,
            last_travel_mm: None,
            last_rack_mm: None,
            reason,
        };
        let hp = &design.hardpoints;
        let (solver, ev) = match hp.kind() {
            SuspensionKind::DoubleWishbone => {
                let (s, ev) = DoubleWishbone::new(design).map_err(fail)?;
                (Solver::DoubleWishbone(s), Eval::DoubleWishbone(ev))
            }
            SuspensionKind::MacPherson => {
                let (s, ev) = Strut::new(design).map_err(fail)?;
                (Solver::MacPherson(s), Eval::MacPherson(ev))
            }
        };
        let spin = (hp[WheelCenter] - hp[SpindlePoint]).normalize();
        Ok(Linkage {
            axle: design.axle,
            hardpoints: *hp,
            solver,
            k0: contact_point(&hp[WheelCenter], &spin, design.wheel.loaded_radius_mm),
            h0: hp[WheelCenter],
            wheel_radius_mm: design.wheel.loaded_radius_mm,
            design: SolverState {
                travel_mm: 0.0,
                rack_mm: 0.0,
                ev,
            },
        })
    }

    /// The axle the design belongs to.
    pub fn axle(&self) -> Axle {
        self.axle
    }

    /// The design's suspension type.
    pub fn suspension(&self) -> SuspensionKind {
        self.hardpoints.kind()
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
        let fail = |reason| KinematicsError::CannotAssemble {
            travel_mm,
            rack_mm,
            last_travel_mm: Some(from.travel_mm),
            last_rack_mm: Some(from.rack_mm),
            reason,
        };
        if !(travel_mm.is_finite() && rack_mm.is_finite()) {
            return Err(fail(AssemblyFailure::Degenerate));
        }
        let k0_z = self.k0.z;
        match (&self.solver, &from.ev) {
            (Solver::DoubleWishbone(solver), Eval::DoubleWishbone(ev)) => {
                continue_from(solver, k0_z, from, ev, travel_mm, rack_mm)
                    .map(|(t, r, ev)| SolverState {
                        travel_mm: t,
                        rack_mm: r,
                        ev: Eval::DoubleWishbone(ev),
                    })
                    .map_err(fail)
            }
            (Solver::MacPherson(solver), Eval::MacPherson(ev)) => {
                continue_from(solver, k0_z, from, ev, travel_mm, rack_mm)
                    .map(|(t, r, ev)| SolverState {
                        travel_mm: t,
                        rack_mm: r,
                        ev: Eval::MacPherson(ev),
                    })
                    .map_err(fail)
            }
            // A state of another linkage (another type).
            _ => Err(fail(AssemblyFailure::Degenerate)),
        }
    }

    /// Solves one point from the design position.
    pub fn solve(&self, travel_mm: f64, rack_mm: f64) -> Result<SolverState, KinematicsError> {
        self.step(&self.design, travel_mm, rack_mm)
    }

    /// The pose of a solved state (of a state of another type's linkage:
    /// the design pose).
    pub fn pose(&self, state: &SolverState) -> Pose {
        let mut points = self.hardpoints;
        let (s, k) = match (&self.solver, &state.ev, &self.design.ev) {
            (Solver::DoubleWishbone(solver), Eval::DoubleWishbone(ev), _)
            | (Solver::DoubleWishbone(solver), _, Eval::DoubleWishbone(ev)) => {
                solver.place(ev, &mut points);
                (ev.s, ev.k)
            }
            (Solver::MacPherson(solver), Eval::MacPherson(ev), _)
            | (Solver::MacPherson(solver), _, Eval::MacPherson(ev)) => {
                solver.place(ev, &mut points);
                (ev.s, ev.k)
            }
            // The design state is always the linkage's own type.
            _ => (V3::y(), self.k0),
        };
        Pose {
            travel_mm: state.travel_mm,
            rack_mm: state.rack_mm,
            points,
            spin_axis: s,
            contact_point: k,
        }
    }

    /// The geometry of a state that every metric reads.
    fn corner<'a>(&'a self, state: &'a SolverState) -> Corner<'a> {
        match &state.ev {
            Eval::DoubleWishbone(ev) => Corner {
                kingpin: (&ev.moving.b, &ev.e),
                h: &ev.moving.h,
                s: &ev.s,
                k: &ev.k,
                k_rate: &ev.k_rate,
            },
            Eval::MacPherson(ev) => Corner {
                kingpin: (&ev.moving.b, &self.hardpoints[Hardpoint::StrutTopMount]),
                h: &ev.moving.h,
                s: &ev.s,
                k: &ev.k,
                k_rate: &ev.k_rate,
            },
        }
    }

    /// Velocity of the wheel's material point at K per mm of bump travel
    /// (its z component is 1), rack held: the input of the roll-centre
    /// construction.
    pub fn contact_velocity_per_travel(&self, state: &SolverState) -> V3 {
        let k_rate = self.corner(state).k_rate;
        k_rate / k_rate.z
    }

    /// The wheel's lowest point along the unit ground normal `normal`
    /// (body frame) at a state, mm: the contact point on a ground tilted
    /// against the body (CONVENTIONS §11's roll); K itself for n = z.
    pub fn contact_point_along(&self, state: &SolverState, normal: &V3) -> V3 {
        let c = self.corner(state);
        contact_point_along(c.h, c.s, self.wheel_radius_mm, normal)
    }

    /// The upright's instantaneous twist per mm of travel, rack held.
    pub fn upright_twist(&self, state: &SolverState) -> UprightTwist {
        let (origin, b_rate, omega, kz) = match &state.ev {
            Eval::DoubleWishbone(ev) => (ev.moving.b, ev.b_rate, ev.omega, ev.k_rate.z),
            Eval::MacPherson(ev) => (ev.moving.b, ev.b_rate, ev.omega, ev.k_rate.z),
        };
        UprightTwist {
            origin,
            origin_velocity: b_rate / kz,
            angular_velocity: omega / kz,
        }
    }

    /// Whether the design has a spring: a double wishbone's seats given;
    /// always for a strut (without seats its spring is the strut,
    /// CONVENTIONS §10).
    pub fn has_spring(&self) -> bool {
        match &self.solver {
            Solver::DoubleWishbone(s) => s.has_spring(),
            Solver::MacPherson(_) => true,
        }
    }

    /// The spring's length, travel and motion ratio at a state; `None`
    /// without a spring.
    pub fn spring(&self, state: &SolverState) -> Option<SpringState> {
        let at = match (&self.solver, &state.ev) {
            (Solver::DoubleWishbone(solver), Eval::DoubleWishbone(ev)) => solver.spring(ev)?,
            (Solver::MacPherson(solver), Eval::MacPherson(ev)) => solver.spring(ev),
            _ => return None,
        };
        Some(SpringState {
            length_mm: at.length_mm,
            travel_mm: at.travel_mm,
            motion_ratio: at.motion_ratio,
        })
    }

    /// A strut's length, travel, motion ratio and inclination; `None` for
    /// a type without a strut.
    pub fn strut(&self, state: &SolverState) -> Option<StrutState> {
        match (&self.solver, &state.ev) {
            (Solver::MacPherson(solver), Eval::MacPherson(ev)) => {
                let at = solver.strut(ev);
                Some(StrutState {
                    length_mm: at.length_mm,
                    travel_mm: at.travel_mm,
                    motion_ratio: at.motion_ratio,
                    inclination_deg: at.inclination_deg,
                })
            }
            _ => None,
        }
    }

    /// Every CONVENTIONS §1 metric of a solved state (travel is the
    /// requested value, met to 1e-11 mm).
    pub fn bump_point(&self, state: &SolverState) -> BumpPoint {
        let c = self.corner(state);
        let (b, upper) = c.kingpin;
        let kvec = upper - b;
        let camber = camber_deg(c.s);
        let toe = toe_deg(c.s);
        let caster = caster_deg(&kvec);
        let kpi = kpi_deg(&kvec);
        let (scrub, caster_offset) = ground_offsets_mm(b, &kvec, c.k);
        let dx = c.k.x - self.k0.x;
        let rc_ground = roll_center_height_ground_mm(c.k, c.k_rate);
        let spring = self.spring(state);
        let strut = self.strut(state);
        BumpPoint {
            travel_mm: state.travel_mm,
            wheel_center_travel_mm: c.h.z - self.h0.z,
            camber_deg: camber,
            toe_deg: toe,
            caster_deg: caster,
            kpi_deg: kpi,
            scrub_radius_mm: scrub,
            caster_offset_mm: caster_offset,
            mechanical_trail_mm: mechanical_trail_mm(caster_offset, caster),
            half_track_change_mm: c.k.y - self.k0.y,
            wheelbase_change_mm: match self.axle {
                Axle::Front => -dx,
                Axle::Rear => dx,
            },
            roll_center_height_ground_mm: rc_ground,
            roll_center_height_body_mm: rc_ground + state.travel_mm,
            spring_travel_mm: spring.map(|s| s.travel_mm),
            motion_ratio: spring.map(|s| s.motion_ratio),
            strut_length_mm: strut.map(|s| s.length_mm),
            strut_travel_mm: strut.map(|s| s.travel_mm),
            strut_motion_ratio: strut.map(|s| s.motion_ratio),
            strut_inclination_deg: strut.map(|s| s.inclination_deg),
        }
    }
}

/// One continuation step of a type's solver from `from` (whose pose is
/// `ev`): (travel, rack, pose).
fn continue_from<S: ArmSolver>(
    solver: &S,
    k0_z: f64,
    from: &SolverState,
    ev: &S::Eval,
    travel_mm: f64,
    rack_mm: f64,
) -> Result<(f64, f64, S::Eval), AssemblyFailure> {
    let from = Solved {
        travel_mm: from.travel_mm,
        rack_mm: from.rack_mm,
        ev: *ev,
    };
    advance(solver, k0_z, &from, travel_mm, rack_mm, 0).map(|s| (s.travel_mm, s.rack_mm, s.ev))
}
