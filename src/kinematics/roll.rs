//! The roll sweep of CONVENTIONS §11 (Lotus's roll): the body rolls by
//! phi (+ right side down) about the longitudinal axis through the design
//! roll centre (y = 0, height h_RC0 above the ground); the ground stays
//! put; each wheel, on its own degree of freedom, keeps its lowest point
//! along the ground normal on the ground.
//!
//! The left wheel is the right one's mirror image, so the left wheel at
//! phi is the right wheel at -phi, mirrored (y -> -y). Everything is read
//! through the [`Linkage`] interface (the contact point along a normal,
//! the upright's twist), never from a type's solver.

use nalgebra::Vector3;

use super::alignment::{camber_deg, toe_deg};
use super::solver::{Linkage, SolverState};
use super::sweep::SweepRange;
use super::KinematicsError;

type V3 = Vector3<f64>;

/// The residual of the ground condition a roll solve meets, mm.
const GROUND_TOLERANCE_MM: f64 = 1e-10;

/// The default roll sweep, -3..3 deg in 0.5 deg steps.
pub fn default_roll() -> SweepRange {
    SweepRange {
        min_mm: -3.0,
        max_mm: 3.0,
        step_mm: 0.5,
    }
}

/// One wheel at one roll angle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollWheel {
    /// Bump travel of the wheel's own degree of freedom (§1), mm.
    pub travel_mm: f64,
    /// Camber to the ground (world frame), deg, + top outboard.
    pub camber_ground_deg: f64,
    /// Camber to the body, deg.
    pub camber_body_deg: f64,
    /// Toe to the body, deg, + toe-in.
    pub toe_deg: f64,
    /// Outboard displacement of the ground contact point in the world
    /// frame from the design K0, mm.
    pub half_track_change_mm: f64,
}

/// One row of the roll sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollPoint {
    pub roll_deg: f64,
    pub right: RollWheel,
    pub left: RollWheel,
    /// Mean steer of the two wheels, deg, + left (steer_right = toe_right,
    /// steer_left = -toe_left).
    pub steer_mean_deg: f64,
    /// The roll centre in the world frame: lateral, + right, mm; `None`
    /// where the two front-view lines are parallel.
    pub rc_y_mm: Option<f64>,
    /// Its height above the ground, mm.
    pub rc_z_mm: Option<f64>,
}

/// A solved roll sweep.
#[derive(Debug, Clone)]
pub struct RollSweep {
    /// The design roll-centre height above the ground, the roll axis, mm.
    pub roll_axis_height_mm: f64,
    /// One row per grid value, ascending roll.
    pub points: Vec<RollPoint>,
}

/// The `roll.csv` columns.
pub const ROLL_CSV_COLUMNS: [&str; 14] = [
    "roll_deg",
    "travel_right_mm",
    "travel_left_mm",
    "camber_ground_right_deg",
    "camber_ground_left_deg",
    "camber_body_right_deg",
    "camber_body_left_deg",
    "toe_right_deg",
    "toe_left_deg",
    "half_track_change_right_mm",
    "half_track_change_left_mm",
    "steer_mean_deg",
    "rc_y_mm",
    "rc_z_mm",
];

impl RollPoint {
    /// A `roll.csv` row, in [`ROLL_CSV_COLUMNS`] order.
    pub fn csv_values(&self) -> [Option<f64>; 14] {
        let (r, l) = (&self.right, &self.left);
        [
            Some(self.roll_deg),
            Some(r.travel_mm),
            Some(l.travel_mm),
            Some(r.camber_ground_deg),
            Some(l.camber_ground_deg),
            Some(r.camber_body_deg),
            Some(l.camber_body_deg),
            Some(r.toe_deg),
            Some(l.toe_deg),
            Some(r.half_track_change_mm),
            Some(l.half_track_change_mm),
            Some(self.steer_mean_deg),
            self.rc_y_mm,
            self.rc_z_mm,
        ]
    }
}

/// The right wheel solved on a ground rolled by phi against the body
/// (body frame).
#[derive(Debug, Clone, Copy)]
pub(super) struct WheelOnGround {
    pub state: SolverState,
    /// The ground contact point, mm.
    pub contact: V3,
    /// Velocity of the upright's material point there per mm of travel.
    pub contact_velocity: V3,
    /// Unit spin axis.
    pub spin: V3,
}

/// The body-to-world rotation of a roll by `phi` rad (+ right side down:
/// rot_x(-phi)).
fn to_world(phi: f64, v: &V3) -> V3 {
    let (s, c) = phi.sin_cos();
    V3::new(v.x, v.y * c + v.z * s, -v.y * s + v.z * c)
}

fn mirror(v: &V3) -> V3 {
    V3::new(v.x, -v.y, v.z)
}

impl Linkage {
    /// The right wheel on the ground rolled by `phi_deg` (body rolled
    /// about the axis at `axis_height_mm` above the design ground),
    /// Newton in travel from `from`: the residual n.(K_n - P0) + h_RC0
    /// falls by n.v_K per mm (the contact point slides along the rim
    /// normal to n, so only the material velocity counts).
    pub(super) fn wheel_on_ground(
        &self,
        from: &SolverState,
        phi_deg: f64,
        axis_height_mm: f64,
    ) -> Result<WheelOnGround, KinematicsError> {
        let phi = phi_deg.to_radians();
        let n = V3::new(0.0, -phi.sin(), phi.cos());
        let axis = V3::new(0.0, 0.0, self.design_contact_point().z + axis_height_mm);
        let mut state = *from;
        for _ in 0..40 {
            let contact = self.contact_point_along(&state, &n);
            let residual = n.dot(&(contact - axis)) + axis_height_mm;
            let contact_velocity = self.upright_twist(&state).velocity_of(&contact);
            if residual.abs() < GROUND_TOLERANCE_MM {
                return Ok(WheelOnGround {
                    state,
                    contact,
                    contact_velocity,
                    spin: self.pose(&state).spin_axis,
                });
            }
            let rate = n.dot(&contact_velocity);
            let travel = state.travel_mm() - residual / rate;
            state = self.step(&state, travel, state.rack_mm())?;
        }
        Err(KinematicsError::RollNotSolved { roll_deg: phi_deg })
    }

    /// The roll sweep over `range` (deg) about the design roll centre.
    pub fn roll_sweep(&self, range: &SweepRange) -> Result<RollSweep, KinematicsError> {
        let range = SweepRange::new(range.min_mm, range.max_mm, range.step_mm)?;
        let design = self.bump_point(&self.design_state());
        let h = design.roll_center_height_ground_mm;
        let grid = range.values();
        let mut angles: Vec<f64> = grid.iter().flat_map(|p| [*p, -*p]).collect();
        angles.sort_by(f64::total_cmp);
        angles.dedup();
        let wheels = self.walk_roll(&angles, h)?;
        let find = |phi: f64| &wheels[angles.partition_point(|v| *v < phi)];
        let points = grid
            .iter()
            .map(|phi| roll_point_of(self, *phi, h, find(*phi), find(-*phi)))
            .collect();
        Ok(RollSweep {
            roll_axis_height_mm: h,
            points,
        })
    }

    /// The right wheel at each of `angles` (ascending), by continuation
    /// from phi = 0 outward.
    pub(super) fn walk_roll(
        &self,
        angles: &[f64],
        axis_height_mm: f64,
    ) -> Result<Vec<WheelOnGround>, KinematicsError> {
        let split = angles.partition_point(|v| *v < 0.0);
        let mut out = Vec::with_capacity(angles.len());
        let mut state = self.design_state();
        for phi in angles[..split].iter().rev() {
            let w = self.wheel_on_ground(&state, *phi, axis_height_mm)?;
            state = w.state;
            out.push(w);
        }
        out.reverse();
        let mut state = self.design_state();
        for phi in &angles[split..] {
            let w = self.wheel_on_ground(&state, *phi, axis_height_mm)?;
            state = w.state;
            out.push(w);
        }
        Ok(out)
    }
}

/// The wheel's own quantities at roll `phi_deg` of its own side (the
/// left wheel is the right one at -phi), with its world-frame contact
/// point's outboard coordinate `outboard_y_mm`.
fn roll_wheel(linkage: &Linkage, phi_deg: f64, w: &WheelOnGround, outboard_y_mm: f64) -> RollWheel {
    let spin_world = to_world(phi_deg.to_radians(), &w.spin);
    RollWheel {
        travel_mm: w.state.travel_mm(),
        camber_ground_deg: camber_deg(&spin_world),
        camber_body_deg: camber_deg(&w.spin),
        toe_deg: toe_deg(&w.spin),
        half_track_change_mm: outboard_y_mm - linkage.design_contact_point().y,
    }
}

/// One row from the right wheel at phi and at -phi.
pub(super) fn roll_point_of(
    linkage: &Linkage,
    phi_deg: f64,
    axis_height_mm: f64,
    right: &WheelOnGround,
    right_at_minus: &WheelOnGround,
) -> RollPoint {
    let phi = phi_deg.to_radians();
    let k0 = linkage.design_contact_point();
    let h = axis_height_mm;
    let axis = V3::new(0.0, 0.0, k0.z + h);
    // World-frame contact points and velocities of both wheels.
    let world = |p: &V3| axis + to_world(phi, &(p - axis));
    let k_r = world(&right.contact);
    let v_r = to_world(phi, &right.contact_velocity);
    let k_l = world(&mirror(&right_at_minus.contact));
    let v_l = to_world(phi, &mirror(&right_at_minus.contact_velocity));
    let r = roll_wheel(linkage, phi_deg, right, k_r.y);
    let l = roll_wheel(linkage, -phi_deg, right_at_minus, -k_l.y);
    // Front-view lines (p - K).v = 0 of both wheels, met.
    let det = v_r.y * v_l.z - v_r.z * v_l.y;
    let (b_r, b_l) = (k_r.y * v_r.y + k_r.z * v_r.z, k_l.y * v_l.y + k_l.z * v_l.z);
    let scale = v_r.yz().norm() * v_l.yz().norm();
    let rc = (det.abs() > 1e-12 * scale).then(|| {
        let y = (b_r * v_l.z - b_l * v_r.z) / det;
        let z = (v_r.y * b_l - v_l.y * b_r) / det;
        (y, z - k0.z)
    });
    RollPoint {
        roll_deg: phi_deg,
        right: r,
        left: l,
        steer_mean_deg: (r.toe_deg - l.toe_deg) / 2.0,
        rc_y_mm: rc.map(|p| p.0),
        rc_z_mm: rc.map(|p| p.1),
    }
}
