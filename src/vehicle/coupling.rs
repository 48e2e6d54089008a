//! Coupling of the ride model to the kinematics: an axle's wheel rates
//! derived from a suspension design and its coil-over's own rates.
//!
//! The coil-over (spring and damper coaxial, along spring_lower ->
//! spring_upper) has the motion ratio MR = -dL/d(travel) at the design
//! position (CONVENTIONS §1; [`crate::kinematics::BumpPoint::motion_ratio`]).
//! By virtual work, a spring force F_s along the axis and the vertical
//! wheel force F_w at the contact point do the same work over a small
//! travel: F_w d(travel) = F_s (-dL) = F_s MR d(travel), so F_w = MR F_s.
//! With F_s = k_coil (-dL) = k_coil MR travel, the wheel rate is
//! k_w = dF_w/d(travel) = k_coil MR^2; with F_s = c_damper (-dL/dt) =
//! c_damper MR travel', the wheel damping is c_w = c_damper MR^2
//! (e.g. Milliken & Milliken, *Race Car Vehicle Dynamics*, ch. 21,
//! "installation ratio"). The linear ride model uses them at the design
//! position (small motion about static equilibrium).

use crate::kinematics::{Design, KinematicsError, Linkage};

/// A coil-over's own rates, along its axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoilOver {
    /// Spring rate along the spring axis (N/m).
    pub coil_spring_rate_n_per_m: f64,
    /// Damper rate along the spring axis (N s/m).
    pub damper_rate_n_s_per_m: f64,
}

/// Wheel rates of a coil-over installed in a design, at the design position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoilOverWheelRates {
    /// MR = -dL/d(travel) at travel 0 (dimensionless).
    pub motion_ratio: f64,
    /// k_w = k_coil MR^2 (N/m).
    pub wheel_rate_n_per_m: f64,
    /// c_w = c_damper MR^2 (N s/m).
    pub wheel_damping_n_s_per_m: f64,
}

/// Why a design cannot give wheel rates.
#[derive(Debug, thiserror::Error)]
pub enum CouplingError {
    /// The design has no spring points (no coil-over axis).
    #[error("the design has no spring_lower / spring_upper points: expected a design with the coil-over's two end points")]
    NoSpring,
    /// The spring does not change length with travel: no wheel rate.
    #[error("the motion ratio at the design position is {0}: expected a spring whose length changes with travel (|MR| > 1e-6)")]
    ZeroMotionRatio(f64),
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
}

/// The motion ratio MR = -dL/d(travel) of `design`'s spring at the design
/// position (travel 0, rack 0).
pub fn design_motion_ratio(design: &Design) -> Result<f64, CouplingError> {
    if !design.has_spring() {
        return Err(CouplingError::NoSpring);
    }
    let linkage = Linkage::new(design)?;
    let point = linkage.bump_point(&linkage.design_state());
    let mr = point.motion_ratio.ok_or(CouplingError::NoSpring)?;
    if !(mr.is_finite() && mr.abs() > 1e-6) {
        return Err(CouplingError::ZeroMotionRatio(mr));
    }
    Ok(mr)
}

/// Wheel rate and damping of `coil` installed in `design`:
/// k_w = k_coil MR^2, c_w = c_damper MR^2 (virtual work, see the module doc).
pub fn coil_over_wheel_rates(
    design: &Design,
    coil: CoilOver,
) -> Result<CoilOverWheelRates, CouplingError> {
    let mr = design_motion_ratio(design)?;
    Ok(CoilOverWheelRates {
        motion_ratio: mr,
        wheel_rate_n_per_m: coil.coil_spring_rate_n_per_m * mr * mr,
        wheel_damping_n_s_per_m: coil.damper_rate_n_s_per_m * mr * mr,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::design::load_design;

    /// The wheel rate from MR^2 equals the virtual-work rate from a central
    /// finite difference of the spring length: with F_s = k (L0 - L),
    /// F_w = F_s (-dL/dt) and k_w = dF_w/dt at t = 0 = k (dL/dt)^2, and
    /// dL/dt = (L(+h) - L(-h)) / 2h (error O(h^2), ~1e-8 relative at h = 0.01 mm).
    #[test]
    fn wheel_rate_matches_finite_difference_virtual_work() {
        for file in [
            "scenarios/designs/paper-original.toml",
            "scenarios/designs/paper-optimized.toml",
        ] {
            let design = load_design(file).unwrap();
            let linkage = Linkage::new(&design).unwrap();
            let h = 0.01; // mm
            let len = |t: f64| {
                let s = linkage.solve(t, 0.0).unwrap();
                linkage.bump_point(&s).spring_travel_mm.unwrap()
            };
            let dl_dt = (len(h) - len(-h)) / (2.0 * h);
            let coil = CoilOver {
                coil_spring_rate_n_per_m: 30_000.0,
                damper_rate_n_s_per_m: 2_500.0,
            };
            let r = coil_over_wheel_rates(&design, coil).unwrap();
            let k_fd = 30_000.0 * dl_dt * dl_dt;
            let c_fd = 2_500.0 * dl_dt * dl_dt;
            assert!(
                (r.wheel_rate_n_per_m / k_fd - 1.0).abs() < 1e-6,
                "{file}: {} vs {k_fd}",
                r.wheel_rate_n_per_m
            );
            assert!((r.wheel_damping_n_s_per_m / c_fd - 1.0).abs() < 1e-6);
            // A coil-over on the lower arm: 0.6-0.8 (CONVENTIONS §1).
            assert!((0.6..0.8).contains(&r.motion_ratio), "{}", r.motion_ratio);
        }
    }

    #[test]
    fn design_without_spring_is_an_error() {
        let design = load_design("tests/data/designs/no_spring.toml").unwrap();
        assert!(matches!(
            design_motion_ratio(&design),
            Err(CouplingError::NoSpring)
        ));
    }
}
