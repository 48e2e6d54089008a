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
//!
//! A preloaded spring adds the geometric stiffness (CONVENTIONS §7): with
//! F_w = MR(s) F_s(s), dF_w/ds = k_coil MR^2 + F_s0 dMR/ds, F_s0 = W / MR(0)
//! the static spring force. The wheel rate used is this full derivative.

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
    /// dMR/ds at travel 0 (per m).
    pub motion_ratio_slope_per_m: f64,
    /// F_s0 dMR/ds, F_s0 = W / MR(0) (N/m).
    pub geometric_stiffness_n_per_m: f64,
    /// k_w = k_coil MR^2 + F_s0 dMR/ds (N/m).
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

/// Travel step of the central difference that gives dMR/ds (mm): the
/// solver's analytic MR at +-0.1 mm (error h^2/6 times the third
/// derivative of MR: 1e-10 per m for paper-original, against 5.6e-6 at 1 mm).
pub const MOTION_RATIO_SLOPE_STEP_MM: f64 = 0.1;

/// The preloaded spring's geometric stiffness F_s0 dMR/ds (N/m), F_s0 = W /
/// MR(0) the static spring force along the axis (CONVENTIONS §7).
pub fn geometric_stiffness_n_per_m(
    static_load_n: f64,
    motion_ratio: f64,
    motion_ratio_slope_per_m: f64,
) -> f64 {
    static_load_n / motion_ratio * motion_ratio_slope_per_m
}

/// dMR/ds of `design`'s spring at the design position (per m).
pub fn design_motion_ratio_slope_per_m(design: &Design) -> Result<f64, CouplingError> {
    let linkage = Linkage::new(design)?;
    let h = MOTION_RATIO_SLOPE_STEP_MM;
    let mr = |t: f64| -> Result<f64, CouplingError> {
        let state = linkage.solve(t, 0.0)?;
        linkage
            .bump_point(&state)
            .motion_ratio
            .ok_or(CouplingError::NoSpring)
    };
    Ok((mr(h)? - mr(-h)?) / (2.0 * h) * 1e3)
}

/// Wheel rate and damping of `coil` installed in `design`, carrying the
/// static sprung load `static_load_n` (W): k_w = k_coil MR^2 + (W / MR)
/// dMR/ds, c_w = c_damper MR^2 (virtual work, see the module doc).
pub fn coil_over_wheel_rates(
    design: &Design,
    coil: CoilOver,
    static_load_n: f64,
) -> Result<CoilOverWheelRates, CouplingError> {
    let mr = design_motion_ratio(design)?;
    let slope = design_motion_ratio_slope_per_m(design)?;
    let geometric = geometric_stiffness_n_per_m(static_load_n, mr, slope);
    Ok(CoilOverWheelRates {
        motion_ratio: mr,
        motion_ratio_slope_per_m: slope,
        geometric_stiffness_n_per_m: geometric,
        wheel_rate_n_per_m: coil.coil_spring_rate_n_per_m * mr * mr + geometric,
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
            let r = coil_over_wheel_rates(&design, coil, 0.0).unwrap();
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

    /// CHECK-VALUES "Nonlinear corner": paper-original under the paper half
    /// car's front load W = 480 g 1.3 / 2.5 = 2447.74 N has dMR/ds =
    /// 0.044286 per m, F_s0 = 3285.11 N and a geometric stiffness of
    /// 145.48 N/m, so k_coil = 28557.65 N/m gives Table 4's 16000 N/m.
    #[test]
    fn full_wheel_rate_of_paper_original_matches_the_check_values() {
        let design = load_design("scenarios/designs/paper-original.toml").unwrap();
        let w = 480.0 * crate::vehicle::GRAVITY_M_S2 * 1.3 / 2.5;
        assert!((w - 2447.74).abs() < 0.005);
        let coil = CoilOver {
            coil_spring_rate_n_per_m: 28557.65,
            damper_rate_n_s_per_m: 2521.72,
        };
        let r = coil_over_wheel_rates(&design, coil, w).unwrap();
        assert!(
            (r.motion_ratio_slope_per_m - 0.044286).abs() < 5e-6,
            "{}",
            r.motion_ratio_slope_per_m
        );
        assert!((w / r.motion_ratio - 3285.11).abs() < 0.01);
        assert!(
            (r.geometric_stiffness_n_per_m - 145.48).abs() < 0.02,
            "{}",
            r.geometric_stiffness_n_per_m
        );
        assert!(
            (r.wheel_rate_n_per_m - 16000.0).abs() < 0.05,
            "{}",
            r.wheel_rate_n_per_m
        );
        assert!((r.wheel_damping_n_s_per_m - 1400.0).abs() < 0.01);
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
