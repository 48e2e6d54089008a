//! Hardpoint sensitivity (the paper's section 2.4, Table 2): for each
//! design variable and response, the derivative per mm by a central
//! difference, `(R(x + h) - R(x - h)) / 2h` (h = 0.5 mm by default), and the
//! effect in percent, `100 * (dR/dx * 1 mm) / R_nominal`, the linearized
//! change for +1 mm relative to the nominal value.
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

/// The central-difference step: > 0 mm. The error's key is `step_mm`.
pub fn check_step(step_mm: f64) -> Result<f64, FieldError> {
    if step_mm.is_finite() && step_mm > 0.0 {
        Ok(step_mm)
    } else {
        Err(FieldError::new(
            "step_mm",
            step_mm.to_string(),
            "a step > 0 mm",
        ))
    }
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
        derivative_per_mm.push(d);
        effect_pct.push(e);
        progress.advance(1);
    }
    progress.finish();
    Ok(SensitivityTable {
        variables: variables.iter().map(|v| v.name()).collect(),
        responses: responses.to_vec(),
        nominal,
        derivative_per_mm,
        effect_pct,
        step_mm,
    })
}
