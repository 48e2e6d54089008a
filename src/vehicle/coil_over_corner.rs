//! A design-coupled corner's coil-over along its axis (CONVENTIONS §7):
//! the coil spring with its free length, the damper curve and the bump and
//! rebound stops, read through the corner's tables at a travel; the
//! nonlinear model ([`super::nonlinear`]) projects their force to the wheel.

use std::sync::Arc;

use crate::kinematics::CornerTable;

use super::curve::Curve;

/// A stop along the coil-over axis: it acts beyond `length_mm` (a bump
/// stop below it, a rebound stop above it) with its force curve against
/// the compression or extension (mm).
#[derive(Debug, Clone, PartialEq)]
pub struct Stop {
    pub length_mm: f64,
    pub curve: Curve,
}

/// A design-coupled corner's coil-over (CONVENTIONS §7).
#[derive(Debug, Clone, PartialEq)]
pub struct CoilOverCorner {
    pub table: Arc<CornerTable>,
    pub coil_spring_rate_n_per_m: f64,
    /// L_free (mm): the spring force is k_coil (L_free - L).
    pub spring_free_length_mm: f64,
    /// Damper force (N, + compression) against V = -dL/dt (m/s).
    pub damper: Curve,
    pub bump_stop: Option<Stop>,
    pub rebound_stop: Option<Stop>,
}

/// The forces along a coil-over's axis at one state (N, + pushing it longer).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AxisForces {
    pub coilover_length_mm: f64,
    pub motion_ratio: f64,
    pub spring_n: f64,
    pub damper_n: f64,
    pub bump_stop_n: f64,
    pub rebound_stop_n: f64,
}

impl AxisForces {
    /// F_axis = F_s + F_d + F_b + F_r (summed pairwise: a shorter chain).
    #[inline]
    pub fn axis_n(&self) -> f64 {
        (self.spring_n + self.damper_n) + (self.bump_stop_n + self.rebound_stop_n)
    }
    /// The vertical wheel force F_w = MR F_axis (on the body, up).
    #[inline]
    pub fn wheel_n(&self) -> f64 {
        self.motion_ratio * self.axis_n()
    }
}

impl CoilOverCorner {
    /// The default free length: the spring alone holds `static_load_n` at
    /// s = 0, L_free = L(0) + W / (MR(0) k_coil) (mm).
    pub fn default_free_length_mm(
        table: &CornerTable,
        coil_spring_rate_n_per_m: f64,
        static_load_n: f64,
    ) -> Option<f64> {
        let (l0, mr0) = table.length_and_motion_ratio(0.0)?;
        Some(l0 + 1e3 * static_load_n / (mr0 * coil_spring_rate_n_per_m))
    }

    /// The axis forces at travel `s_m` (m) and travel rate `s_rate_m_s`;
    /// `None` outside the table.
    #[inline]
    pub fn forces(&self, s_m: f64, s_rate_m_s: f64) -> Option<AxisForces> {
        let (l, mr) = self.table.length_and_motion_ratio_m(s_m)?;
        let spring_n = self.coil_spring_rate_n_per_m * 1e-3 * (self.spring_free_length_mm - l);
        let damper_n = self.damper.at(mr * s_rate_m_s);
        let bump_stop_n = match &self.bump_stop {
            Some(b) if l < b.length_mm => b.curve.at(b.length_mm - l),
            _ => 0.0,
        };
        let rebound_stop_n = match &self.rebound_stop {
            Some(r) if l > r.length_mm => -r.curve.at(l - r.length_mm),
            _ => 0.0,
        };
        Some(AxisForces {
            coilover_length_mm: l,
            motion_ratio: mr,
            spring_n,
            damper_n,
            bump_stop_n,
            rebound_stop_n,
        })
    }

    /// The stored energy of the spring and the stops at travel `s_m` (J).
    pub(super) fn potential_j(&self, s_m: f64) -> Option<f64> {
        let (l, _) = self.table.length_and_motion_ratio_m(s_m)?;
        let dl = 1e-3 * (self.spring_free_length_mm - l);
        let mut u = 0.5 * self.coil_spring_rate_n_per_m * dl * dl;
        if let Some(b) = &self.bump_stop {
            if l < b.length_mm {
                u += 1e-3 * integral(&b.curve, b.length_mm - l);
            }
        }
        if let Some(r) = &self.rebound_stop {
            if l > r.length_mm {
                u += 1e-3 * integral(&r.curve, l - r.length_mm);
            }
        }
        Some(u)
    }
}

/// The integral of a curve from 0 to `x` >= 0 (N mm), piecewise exact.
fn integral(c: &Curve, x: f64) -> f64 {
    let pts = c.points();
    let mut sum = 0.0;
    let mut prev = (0.0, c.at(0.0));
    for &(px, _) in pts.iter().filter(|p| p.0 > 0.0) {
        if px >= x {
            break;
        }
        let y = c.at(px);
        sum += 0.5 * (prev.1 + y) * (px - prev.0);
        prev = (px, y);
    }
    sum + 0.5 * (prev.1 + c.at(x)) * (x - prev.0)
}

/// dMR/ds at the design position (per m), a central difference of the
/// table's MR over +-1 mm.
pub fn motion_ratio_slope_per_m(table: &CornerTable) -> Option<f64> {
    let h = 1.0;
    let up = table.length_and_motion_ratio(h)?.1;
    let down = table.length_and_motion_ratio(-h)?.1;
    Some((up - down) / (2.0 * h) * 1e3)
}

/// The geometric stiffness ([`super::coupling::geometric_stiffness_n_per_m`])
/// of a tabulated corner carrying `static_load_n`.
pub fn table_geometric_stiffness_n_per_m(table: &CornerTable, static_load_n: f64) -> Option<f64> {
    let mr0 = table.length_and_motion_ratio(0.0)?.1;
    Some(super::coupling::geometric_stiffness_n_per_m(
        static_load_n,
        mr0,
        motion_ratio_slope_per_m(table)?,
    ))
}
