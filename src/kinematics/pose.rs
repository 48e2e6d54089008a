//! One solved pose of a corner, of any suspension type: every hardpoint
//! where it is now, the spin axis and the contact point, and the
//! alignment angles read from them (CONVENTIONS §1).

use nalgebra::Vector3;

use super::alignment::{camber_deg, caster_deg, kpi_deg, toe_deg};
use super::hardpoint::Hardpoint;
use super::hardpoints::Hardpoints;

type V3 = Vector3<f64>;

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

    /// Panics for an absent point, as [`Hardpoints`] does.
    fn index(&self, point: Hardpoint) -> &V3 {
        &self.points[point]
    }
}

impl Pose {
    /// The kingpin (steering) axis as its two points, lower then upper:
    /// the lower ball joint B and the type's upper point (the upper ball
    /// joint E of a double wishbone).
    pub fn kingpin_axis(&self) -> (V3, V3) {
        (
            self[Hardpoint::LowerBallJoint],
            self[self.points.kind().kingpin_upper()],
        )
    }

    /// The kingpin axis k = upper - lower (not unit).
    fn kingpin(&self) -> V3 {
        let (lower, upper) = self.kingpin_axis();
        upper - lower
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
