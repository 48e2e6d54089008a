//! Hardpoint sensitivity (the paper's section 2.4, Table 2): for each
//! design variable and response, the derivative per mm by a central
//! difference, `(R(x + h) - R(x - h)) / 2h` (h = 0.5 mm by default), and the
//! effect in percent, `100 * (dR/dx * 1 mm) / R_nominal`, the linearized
//! change for +1 mm relative to the nominal value.
//!
//! A range (max - min over the sweep) is not differentiable where the
//! sweep point holding its max or min changes (a V-shaped kink), and there
//! the central difference is the mean of two unrelated slopes. So each
//! entry also keeps the two one-sided differences, `(R(x) - R(x - h)) / h`
//! and `(R(x + h) - R(x)) / h` (the secants over each half step), and is
//! flagged not differentiable when they disagree by more than
//! [`KINK_REL_TOL`] of the larger plus [`KINK_ABS_TOL`] (see [`classify`]).
//!
//! Where `|R_nominal| < NEAR_ZERO` (the static toe and camber of the paper
//! design are 0 by construction) the percentage is undefined and reported
//! as `None`, not as a huge number.

use crate::field::FieldError;
use crate::kinematics::{BumpSweep, Design, Linkage, SweepRange};
use crate::progress::Progress;

use super::config::VariableSpec;
use super::objectives::Response;
use super::suspension::{variable_value, StudyError};

/// Nominal values smaller than this (deg or mm) get no percentage.
pub const NEAR_ZERO: f64 = 1e-3;

/// A difference below this (response unit per mm) is round-off, not a
/// change: the bound under which sensitivity.csv writes 0
/// (`report::table::CSV_ZERO_BELOW`), far above the ~1e-14 the solver
/// leaves on a response that does not move and far below the smallest
/// real derivative of the paper design (~1e-6 deg/mm).
pub const UNMOVED_PER_MM: f64 = 1e-10;

/// The smallest step: the kinematic solver converges to ~1e-10 mm, so a
/// response carries ~1e-10 deg of noise; over 1e-3 mm that is ~1e-7 deg/mm,
/// far below the derivatives of interest (1e-4..1e-1 deg/mm). At 1e-12 mm
/// the noise is the whole answer (-986 %).
pub const MIN_STEP_MM: f64 = 1e-3;
/// The largest step: the table is a linearization ("effect of +1 mm"),
/// and hardpoint bounds are +-10 mm in the paper (Table 3 moves points by
/// <= 9 mm); a difference over more than 10 mm is no longer a derivative.
pub const MAX_STEP_MM: f64 = 10.0;

/// Two one-sided differences agree (the response is differentiable there)
/// when `|d+ - d-| <= KINK_REL_TOL * max(|d+|, |d-|) + KINK_ABS_TOL`.
/// For a smooth response `d+ - d- = R'' h` (O(h)); 0.5 allows a curvature
/// that changes the slope by half over one step, and a V-kink (slopes of
/// opposite sign, `|d+ - d-| >= max(|d+|, |d-|)`) always fails.
pub const KINK_REL_TOL: f64 = 0.5;
/// Absolute floor of the agreement test, response unit per mm: slopes below
/// it (both ~0, e.g. a static angle that does not depend on the variable)
/// count as agreeing.
pub const KINK_ABS_TOL: f64 = 1e-6;

/// The central-difference step: MIN_STEP_MM..=MAX_STEP_MM (1e-3..10 mm).
/// The error's key is `step_mm`.
pub fn check_step(step_mm: f64) -> Result<f64, FieldError> {
    if step_mm.is_finite() && (MIN_STEP_MM..=MAX_STEP_MM).contains(&step_mm) {
        Ok(step_mm)
    } else {
        Err(FieldError::new(
            "step_mm",
            step_mm.to_string(),
            format!(
                "a step from {MIN_STEP_MM} to {MAX_STEP_MM} mm (smaller drowns the derivative in solver round-off, larger is no longer a derivative)"
            ),
        ))
    }
}

/// The one-sided differences of `R(x - h), R(x), R(x + h)` and whether
/// they agree: `(d-, d+, differentiable)`.
pub fn classify(minus: f64, nominal: f64, plus: f64, h: f64) -> (f64, f64, bool) {
    let dm = (nominal - minus) / h;
    let dp = (plus - nominal) / h;
    let ok = (dp - dm).abs() <= KINK_REL_TOL * dp.abs().max(dm.abs()) + KINK_ABS_TOL;
    (dm, dp, ok)
}

/// The sensitivity of every response to every variable.
#[derive(Debug, Clone, PartialEq)]
pub struct SensitivityTable {
    /// `"key.axis"` names, the rows.
    pub variables: Vec<String>,
    /// The columns.
    pub responses: Vec<Response>,
    /// Each response's value for the design itself.
    pub nominal: Vec<f64>,
    /// `derivative_per_mm[variable][response]`, response unit per mm.
    pub derivative_per_mm: Vec<Vec<f64>>,
    /// `effect_pct[variable][response]`; `None` where the nominal is ~0.
    pub effect_pct: Vec<Vec<Option<f64>>>,
    /// The backward difference `(R(x) - R(x - h)) / h`, per mm.
    pub derivative_minus_per_mm: Vec<Vec<f64>>,
    /// The forward difference `(R(x + h) - R(x)) / h`, per mm.
    pub derivative_plus_per_mm: Vec<Vec<f64>>,
    /// `false` where the one-sided differences disagree ([`classify`]): a
    /// kink, where the central value is the mean of two slopes and only the
    /// one-sided values mean anything.
    pub differentiable: Vec<Vec<bool>>,
    pub step_mm: f64,
}

fn sweep(
    design: &Design,
    bump: &SweepRange,
) -> Result<BumpSweep, crate::kinematics::KinematicsError> {
    Linkage::new(design)?.bump_sweep(bump)
}

fn values(s: &BumpSweep, responses: &[Response], design: &Design) -> Result<Vec<f64>, StudyError> {
    responses
        .iter()
        .map(|r| {
            r.value(s).ok_or_else(|| StudyError::Undefined {
                response: r.name(),
                design: design.name.clone(),
            })
        })
        .collect()
}

/// The sensitivity table of `design` over the bump sweep `bump`, with a
/// central difference of +-`step_mm`. Each perturbed design must assemble
/// over the sweep; otherwise the error names the variable and offset.
pub fn sensitivity(
    design: &Design,
    variables: &[VariableSpec],
    responses: &[Response],
    bump: &SweepRange,
    step_mm: f64,
    progress: &dyn Progress,
) -> Result<SensitivityTable, StudyError> {
    check_step(step_mm).map_err(|e| StudyError::Invalid(e.within("sensitivity")))?;
    let linkage = Linkage::new(design).map_err(|error| StudyError::Design {
        design: design.name.clone(),
        error: Box::new(error),
    })?;
    let nominal_sweep = linkage
        .bump_sweep(bump)
        .map_err(|error| StudyError::Sweep {
            key: "bump",
            range: bump.to_string(),
            design: design.name.clone(),
            error: Box::new(error),
        })?;
    let nominal = values(&nominal_sweep, responses, design)?;
    progress.start(variables.len() as u64, "sensitivity");
    let mut derivative_per_mm = Vec::with_capacity(variables.len());
    let mut effect_pct = Vec::with_capacity(variables.len());
    let mut derivative_minus_per_mm = Vec::with_capacity(variables.len());
    let mut derivative_plus_per_mm = Vec::with_capacity(variables.len());
    let mut differentiable = Vec::with_capacity(variables.len());
    for (i, v) in variables.iter().enumerate() {
        let x0 = variable_value(design, v, i)?;
        let at = |offset: f64| -> Result<Vec<f64>, StudyError> {
            let mut d = design.clone();
            v.variable.set_in(&mut d.hardpoints, x0 + offset);
            let s = sweep(&d, bump).map_err(|error| StudyError::Perturbed {
                variable: v.name(),
                step_mm,
                offset_mm: offset,
                error: Box::new(error),
            })?;
            values(&s, responses, &d)
        };
        let plus = at(step_mm)?;
        let minus = at(-step_mm)?;
        let d: Vec<f64> = plus
            .iter()
            .zip(&minus)
            .map(|(p, m)| (p - m) / (2.0 * step_mm))
            .collect();
        let e: Vec<Option<f64>> = d
            .iter()
            .zip(&nominal)
            .map(|(di, n)| (n.abs() >= NEAR_ZERO).then(|| 100.0 * di / n))
            .collect();
        let sided: Vec<(f64, f64, bool)> = (0..nominal.len())
            .map(|j| classify(minus[j], nominal[j], plus[j], step_mm))
            .collect();
        derivative_per_mm.push(d);
        effect_pct.push(e);
        derivative_minus_per_mm.push(sided.iter().map(|s| s.0).collect());
        derivative_plus_per_mm.push(sided.iter().map(|s| s.1).collect());
        differentiable.push(sided.iter().map(|s| s.2).collect());
        progress.advance(1);
    }
    progress.finish();
    Ok(SensitivityTable {
        variables: variables.iter().map(|v| v.name()).collect(),
        responses: responses.to_vec(),
        nominal,
        derivative_per_mm,
        effect_pct,
        derivative_minus_per_mm,
        derivative_plus_per_mm,
        differentiable,
        step_mm,
    })
}

impl SensitivityTable {
    /// The effect in % of nominal of a derivative of row `i`, column `j`
    /// (`None` where the nominal is ~0).
    pub fn percent(&self, j: usize, derivative_per_mm: f64) -> Option<f64> {
        let n = self.nominal[j];
        (n.abs() >= NEAR_ZERO).then(|| 100.0 * derivative_per_mm / n)
    }

    /// How many entries are not differentiable.
    pub fn kinks(&self) -> usize {
        self.differentiable
            .iter()
            .flatten()
            .filter(|ok| !**ok)
            .count()
    }

    /// Per response, whether it does not move at all with any of the
    /// variables: its central and one-sided differences all stay below
    /// [`UNMOVED_PER_MM`], the solver's round-off (the static alignment
    /// against the body-side points, whose upright stays where the design
    /// file puts it at travel 0: ~1e-14 deg/mm). Such a column is zero by
    /// construction, not a finding.
    pub fn zero_by_construction(&self) -> Vec<bool> {
        let unmoved = |d: f64| d.abs() < UNMOVED_PER_MM;
        (0..self.responses.len())
            .map(|j| {
                (0..self.variables.len()).all(|i| {
                    unmoved(self.derivative_per_mm[i][j])
                        && unmoved(self.derivative_minus_per_mm[i][j])
                        && unmoved(self.derivative_plus_per_mm[i][j])
                })
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_v_kink_is_flagged_and_keeps_both_slopes() {
        // R = |x| at x = 0, h = 0.5: R(-h) = R(h) = 0.5, so d- = -1, d+ = +1
        // (the central difference would say 0).
        let (dm, dp, ok) = classify(0.5, 0.0, 0.5, 0.5);
        assert_eq!((dm, dp, ok), (-1.0, 1.0, false));
    }

    #[test]
    fn a_smooth_curve_is_differentiable() {
        // R = x^2 at x = 2, h = 0.5: d- = (4 - 2.25) / 0.5 = 3.5,
        // d+ = (6.25 - 4) / 0.5 = 4.5; |d+ - d-| = 1 <= 0.5 * 4.5.
        let (dm, dp, ok) = classify(2.25, 4.0, 6.25, 0.5);
        assert!((dm - 3.5).abs() < 1e-12 && (dp - 4.5).abs() < 1e-12 && ok);
        // A slope that vanishes on both sides (1e-9/mm) is no kink.
        assert!(classify(1.0, 1.0 + 1e-10, 1.0 + 2e-10, 0.1).2);
    }

    #[test]
    fn steps_outside_1e_3_to_10_mm_are_refused() {
        for h in [1e-12, 9.9e-4, 10.01, 200.0, 0.0, -0.5, f64::NAN] {
            let e = check_step(h).unwrap_err();
            assert_eq!(e.key, "step_mm", "{h}");
        }
        for h in [1e-3, 0.5, 10.0] {
            assert_eq!(check_step(h).unwrap(), h);
        }
    }
}
