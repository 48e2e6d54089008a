//! An independent reference solver: a general Newton iteration on the
//! whole constraint set, used to check the closed-form fast path of each
//! suspension type.
//!
//! Unknowns: the upright's six degrees of freedom (the position of B and
//! an incremental rotation). Equations: the constant lengths |A-B|, |C-B|,
//! |I-G| and the travel of K, found from eq. (1), K_z - K0_z = travel;
//! then per type two more: a double wishbone's upper arm (the paper's eqs.
//! 2-4) |D-E|, |F-E|; a strut's top mount T on the upright's strut line
//! (CONVENTIONS §10), (T - S).n1 = (T - S).n2 = 0 for two directions n1, n2
//! normal to the strut axis and carried by the upright. The upright's own
//! lengths hold by construction, it being moved rigidly. The Jacobian is
//! taken by central differences: no use is made of the arms' rotation
//! axes, the circle intersections or the analytic velocities of the fast
//! path.

use nalgebra::{Matrix3, Rotation3, SMatrix, SVector, Vector3};

use super::solver::Pose;
use super::{AssemblyFailure, Design, Hardpoint, Hardpoints, KinematicsError, SuspensionKind};

type V3 = Vector3<f64>;

/// The type's two equations besides the lower arm, the tie rod and the
/// travel.
#[derive(Debug, Clone)]
enum Upper {
    /// |D-E|, |F-E| of a double wishbone's upper arm.
    Arm { d: V3, f: V3, lengths: [f64; 2] },
    /// A strut's top mount T on the upright's strut line: (T - S).n = 0
    /// for the two design directions `normals` normal to the strut axis.
    Strut { top: V3, normals: [V3; 2] },
}

/// The reference solver for one design.
#[derive(Debug, Clone)]
pub struct NewtonSolver {
    /// The design's points without the spring (it does not follow it).
    design: Hardpoints,
    a: V3,
    c: V3,
    upper: Upper,
    i0: V3,
    /// The upright's points: B, the type's second point (E of a double
    /// wishbone, S of a strut), G, H, J; their design positions.
    upright: [Hardpoint; 5],
    body0: [V3; 5],
    /// |A-B|, |C-B|, |I-G|.
    lengths: [f64; 3],
    radius: f64,
    k0_z: f64,
}

/// K from eq. (1): the point of the wheel circle (centre H, axis H - J)
/// lowest in z, written as H - R unit(s x (z x s)).
fn contact_from_points(h: &V3, j: &V3, radius: f64) -> V3 {
    let s = (h - j).normalize();
    let down = s.cross(&V3::z().cross(&s)).normalize();
    h - down * radius
}

/// An orthonormal frame of the upright from B, its second point (E or S)
/// and the tie-rod arm (columns).
fn frame(b: &V3, e: &V3, g: &V3) -> Matrix3<f64> {
    let x = (e - b).normalize();
    let y = ((g - b) - x * (g - b).dot(&x)).normalize();
    Matrix3::from_columns(&[x, y, x.cross(&y)])
}

impl NewtonSolver {
    /// The reference solver of a validated design.
    pub fn new(design: &Design) -> Result<NewtonSolver, KinematicsError> {
        design.validate()?;
        Ok(Self::from_hardpoints(
            &design.hardpoints,
            design.wheel.loaded_radius_mm,
        ))
    }

    /// The reference solver of any hardpoint set, unchecked: e.g. the
    /// mirror-image (left) corner, which is not a valid right-corner design.
    pub fn from_hardpoints(hp: &Hardpoints, radius: f64) -> NewtonSolver {
        use Hardpoint::*;
        let (second, upper) = match hp.kind() {
            SuspensionKind::DoubleWishbone => (
                UpperBallJoint,
                Upper::Arm {
                    d: hp[UpperFrontPivot],
                    f: hp[UpperRearPivot],
                    lengths: [
                        (hp[UpperBallJoint] - hp[UpperFrontPivot]).norm(),
                        (hp[UpperBallJoint] - hp[UpperRearPivot]).norm(),
                    ],
                },
            ),
            SuspensionKind::MacPherson => {
                let axis = (hp[StrutTopMount] - hp[StrutLowerMount]).normalize();
                // Any two directions normal to the axis: from the world
                // axis least aligned with it.
                let helper = if axis.x.abs() < 0.5 { V3::x() } else { V3::y() };
                let n1 = axis.cross(&helper).normalize();
                (
                    StrutLowerMount,
                    Upper::Strut {
                        top: hp[StrutTopMount],
                        normals: [n1, axis.cross(&n1)],
                    },
                )
            }
        };
        let upright = [
            LowerBallJoint,
            second,
            TieRodOuter,
            WheelCenter,
            SpindlePoint,
        ];
        let body0 = upright.map(|p| hp[p]);
        let lengths = [
            (hp[LowerBallJoint] - hp[LowerFrontPivot]).norm(),
            (hp[LowerBallJoint] - hp[LowerRearPivot]).norm(),
            (hp[TieRodOuter] - hp[TieRodInner]).norm(),
        ];
        let k0 = contact_from_points(&hp[WheelCenter], &hp[SpindlePoint], radius);
        let mut design = *hp;
        design.remove_spring();
        NewtonSolver {
            design,
            a: hp[LowerFrontPivot],
            c: hp[LowerRearPivot],
            upper,
            i0: hp[TieRodInner],
            upright,
            body0,
            lengths,
            radius,
            k0_z: k0.z,
        }
    }

    /// The pose with the upright's points `upright` (B, E or S, G, H, J)
    /// and the inner tie-rod point moved by the rack.
    fn pose(&self, travel_mm: f64, rack_mm: f64, upright: [V3; 5]) -> Pose {
        let mut points = self.design;
        for (p, at) in self.upright.into_iter().zip(upright) {
            points.set(p, at);
        }
        points.set(Hardpoint::TieRodInner, self.i0 + V3::new(0.0, rack_mm, 0.0));
        let [_, _, _, h, j] = upright;
        Pose {
            travel_mm,
            rack_mm,
            points,
            spin_axis: (h - j).normalize(),
            contact_point: contact_from_points(&h, &j, self.radius),
        }
    }

    /// The design position as a pose (start of a sweep).
    pub fn design_pose(&self) -> Pose {
        self.pose(0.0, 0.0, self.body0)
    }

    /// The upright's points for position `b` of B and rotation `r` from design.
    fn place(&self, b: &V3, r: &Matrix3<f64>) -> [V3; 5] {
        let b0 = self.body0[0];
        self.body0.map(|p| b + r * (p - b0))
    }

    /// The six equations at the upright pose (B at `b`, rotation `r`).
    fn residual(&self, b: &V3, r: &Matrix3<f64>, travel_mm: f64, rack_mm: f64) -> SVector<f64, 6> {
        let [b, x, g, h, j] = self.place(b, r);
        let i = self.i0 + V3::new(0.0, rack_mm, 0.0);
        let k = contact_from_points(&h, &j, self.radius);
        let (u1, u2) = match &self.upper {
            Upper::Arm { d, f, lengths } => {
                ((x - d).norm() - lengths[0], (x - f).norm() - lengths[1])
            }
            Upper::Strut { top, normals } => {
                let off = top - x;
                (off.dot(&(r * normals[0])), off.dot(&(r * normals[1])))
            }
        };
        SVector::<f64, 6>::from([
            (b - self.a).norm() - self.lengths[0],
            (b - self.c).norm() - self.lengths[1],
            u1,
            u2,
            (g - i).norm() - self.lengths[2],
            k.z - self.k0_z - travel_mm,
        ])
    }

    /// Solves (`travel_mm`, `rack_mm`) by Newton's method from the pose
    /// `start` (e.g. the previous point of a sweep).
    pub fn solve(
        &self,
        travel_mm: f64,
        rack_mm: f64,
        start: &Pose,
    ) -> Result<Pose, KinematicsError> {
        let fail = || KinematicsError::CannotAssemble {
            travel_mm,
            rack_mm,
            last_travel_mm: Some(start.travel_mm),
            last_rack_mm: Some(start.rack_mm),
            reason: AssemblyFailure::LockUp,
        };
        let [b0, x0, g0, _, _] = self.body0;
        let mut b = start[Hardpoint::LowerBallJoint];
        let mut r = frame(&b, &start[self.upright[1]], &start[Hardpoint::TieRodOuter])
            * frame(&b0, &x0, &g0).transpose();
        let perturbed = |b: &V3, r: &Matrix3<f64>, dx: &SVector<f64, 6>| {
            let nb = b + V3::new(dx[0], dx[1], dx[2]);
            let rot = Rotation3::new(V3::new(dx[3], dx[4], dx[5]));
            (nb, rot.matrix() * r)
        };
        for _ in 0..60 {
            let res = self.residual(&b, &r, travel_mm, rack_mm);
            if res.amax() < 1e-12 {
                return Ok(self.pose(travel_mm, rack_mm, self.place(&b, &r)));
            }
            let mut jac = SMatrix::<f64, 6, 6>::zeros();
            for col in 0..6 {
                let h = if col < 3 { 1e-5 } else { 1e-8 };
                let mut dx = SVector::<f64, 6>::zeros();
                dx[col] = h;
                let (bp, rp) = perturbed(&b, &r, &dx);
                let (bm, rm) = perturbed(&b, &r, &(-dx));
                let fp = self.residual(&bp, &rp, travel_mm, rack_mm);
                let fm = self.residual(&bm, &rm, travel_mm, rack_mm);
                jac.set_column(col, &((fp - fm) / (2.0 * h)));
            }
            let step = jac.lu().solve(&(-res)).ok_or_else(fail)?;
            if !step.iter().all(|v| v.is_finite()) {
                return Err(fail());
            }
            let (nb, nr) = perturbed(&b, &r, &step);
            b = nb;
            // Re-orthonormalize against rounding drift.
            r = Rotation3::from_matrix(&nr).into_inner();
        }
        Err(fail())
    }
}
