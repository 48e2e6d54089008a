//! The hardpoint optimization problem (the paper's section 3.2): design
//! variables are hardpoint coordinates, objectives are measures of the bump
//! curves, each normalized by the original design's value, and a design is
//! feasible when it assembles over the whole bump sweep and, on a front
//! axle, the whole steer sweep, and meets the `[constraints]` limits
//! ([`super::constraints`]).

use crate::field::FieldError;
use crate::kinematics::{Axle, BumpSweep, Design, KinematicsError, Linkage, Summary, SweepRange};
use crate::progress::Progress;

use super::config::{DesignVariable, StudyConfig, VariableSpec};
use super::constraints::{static_alignment, Constraints};
use super::encoding::{Encoding, Variable};
use super::engine::{summary_objective, Individual, RunResult};
use super::method::optimize;
use super::objectives::{ObjectiveKind, ObjectiveSpec};
use super::problem::{Evaluation, Problem};
use super::ride::{RideContext, RideQuadrature, RideValues};
use super::settings::Method;
pub use super::study_error::StudyError;
use super::summary_metrics::unavailable;

/// The most bump + steer points one design evaluation of an optimization
/// may take: each of the `population * generations` evaluations sweeps
/// them all (the paper's 61 + 25 points are far below).
pub const MAX_OPTIMIZE_SWEEP_POINTS: usize = 10_000;

/// Checks that the sweeps of one evaluation stay within
/// [`MAX_OPTIMIZE_SWEEP_POINTS`]; the error names the larger sweep's key.
pub fn check_optimize_sweeps(config: &StudyConfig, axle: Axle) -> Result<(), StudyError> {
    let bump = config.bump.len();
    let steer = if axle == Axle::Front {
        config.steer.len()
    } else {
        0
    };
    if bump + steer <= MAX_OPTIMIZE_SWEEP_POINTS {
        return Ok(());
    }
    let (key, range, points, other) = if bump >= steer {
        ("bump", &config.bump, bump, format!("steer {steer}"))
    } else {
        ("steer", &config.steer, steer, format!("bump {bump}"))
    };
    Err(StudyError::Invalid(FieldError::new(
        format!("[sweep] {key}"),
        format!("\"{range}\" ({points} points, {other})"),
        format!(
            "at most {MAX_OPTIMIZE_SWEEP_POINTS} bump + steer points per design evaluation of an optimization (a coarser step)"
        ),
    )))
}

/// The value of `point.axis` in `design`, if the design has that point.
pub fn coordinate(design: &Design, spec: &VariableSpec) -> Option<f64> {
    spec.variable.value_in(&design.hardpoints)
}

/// The value of variable `index` (`spec`) in `design`, or an error naming
/// the configuration key when the design lacks that point.
pub(crate) fn variable_value(
    design: &Design,
    spec: &VariableSpec,
    index: usize,
) -> Result<f64, StudyError> {
    coordinate(design, spec).ok_or_else(|| {
        StudyError::Invalid(FieldError::new(
            format!("variables[{index}].name"),
            format!("\"{}\"", spec.name()),
            format!(
                "a hardpoint that design `{}` has (it has no {}; a {} design's points are {})",
                design.name,
                spec.variable.point,
                design.suspension().label(),
                design.suspension().keys().join(", ")
            ),
        ))
    })
}

/// Checks that each variable's point exists in `design` and its bounds are
/// ordered; the encoding of the variables over their bounds.
pub fn encoding_for(design: &Design, variables: &[VariableSpec]) -> Result<Encoding, StudyError> {
    let mut vars = Vec::with_capacity(variables.len());
    for (i, v) in variables.iter().enumerate() {
        let value = variable_value(design, v, i)?;
        let (lo, hi) = v.bounds(value);
        if lo.partial_cmp(&hi) != Some(std::cmp::Ordering::Less) {
            return Err(StudyError::Invalid(FieldError::new(
                format!("variables[{i}] ({}) bounds", v.name()),
                format!("min {lo} mm, max {hi} mm"),
                "min < max (a given min_mm or max_mm on the wrong side of the design value?)",
            )));
        }
        vars.push(Variable::new(v.name(), lo, hi, v.bits)?);
    }
    Ok(Encoding::new(vars)?)
}

/// `design` with each variable's coordinate set to `x`.
fn apply(design: &Design, variables: &[DesignVariable], x: &[f64]) -> Design {
    let mut d = design.clone();
    for (v, &value) in variables.iter().zip(x) {
        v.set_in(&mut d.hardpoints, value);
    }
    d
}

/// How far from feasible a failed design is: 3 when the linkage cannot even
/// be built, 1..2 when the bump sweep breaks (less the farther it got), 0..1
/// when only the steer sweep breaks.
fn violation(e: &KinematicsError, bump_reach: f64, steer_reach: f64, in_steer: bool) -> f64 {
    match e {
        KinematicsError::CannotAssemble {
            travel_mm, rack_mm, ..
        }
        | KinematicsError::CannotAssembleLeft {
            travel_mm, rack_mm, ..
        } => {
            let (reached, reach) = if in_steer {
                (rack_mm.abs(), steer_reach)
            } else {
                (travel_mm.abs(), bump_reach)
            };
            let missing = if reach > 0.0 {
                (1.0 - reached / reach).clamp(0.0, 1.0)
            } else {
                1.0
            };
            (if in_steer { 0.0 } else { 1.0 }) + missing.max(1e-3)
        }
        _ => 3.0,
    }
}

/// A limit's value as written, for messages.
fn constraint_value(c: &Constraints, key: &str) -> String {
    match key {
        "inner_points_inboard" => c.inner_points_inboard.to_string(),
        "min_link_length_mm" => c.min_link_length_mm.to_string(),
        "max_wheelbase_change_mm" => c.max_wheelbase_change_mm.to_string(),
        "max_caster_range_deg" => c.max_caster_range_deg.to_string(),
        "max_kpi_range_deg" => c.max_kpi_range_deg.to_string(),
        "max_scrub_radius_mm" => c.max_scrub_radius_mm.to_string(),
        _ => c.static_tolerance_deg.to_string(),
    }
}

/// The raw (unnormalized) objective values of a bump sweep and, for ride
/// objectives, the design's ride values, for summary objectives its summary.
fn raw_values(
    objectives: &[ObjectiveSpec],
    targets: &[f64],
    sweep: &BumpSweep,
    ride: Option<&RideValues>,
    summary: Option<&Summary>,
) -> Option<Vec<f64>> {
    objectives
        .iter()
        .zip(targets)
        .map(|(o, t)| o.kind.value(sweep, ride, summary).map(|v| (v - t).abs()))
        .collect()
}

/// Whether the configuration takes each candidate's suspension summary: a
/// summary objective or a `[constraints] summary` bound.
pub fn needs_summary(config: &StudyConfig) -> bool {
    config.objectives.iter().any(ObjectiveSpec::is_summary)
        || !config.constraints.summary.is_empty()
}

/// The study's bump sweep `sweep` when it is over the summary's own range
/// ([`SweepRange::paper_bump`]), for the summary to take its fits from
/// rather than solve the same points again.
fn paper_bump<'a>(config: &StudyConfig, sweep: &'a BumpSweep) -> Option<&'a BumpSweep> {
    (config.bump == SweepRange::paper_bump()).then_some(sweep)
}

/// The original design's summary, with every summary objective and bound
/// checked against it: a metric it lacks is an error naming the
/// configuration key, the metric and the vehicle input it needs.
fn original_summary(
    design: &Design,
    linkage: &Linkage,
    sweep: &BumpSweep,
    config: &StudyConfig,
) -> Result<Summary, StudyError> {
    let summary = linkage
        .summary_with(&design.vehicle, paper_bump(config, sweep))
        .map_err(|error| StudyError::Design {
            design: design.name.clone(),
            error: Box::new(error),
        })?;
    let objectives = config.objectives.iter().enumerate().filter_map(|(i, o)| {
        let ObjectiveKind::Summary(m) = o.kind else {
            return None;
        };
        Some((format!("objectives[{i}].name"), format!("\"{m}\""), m))
    });
    let bounds = config.constraints.summary.iter().enumerate().map(|(i, b)| {
        (
            format!("constraints.summary[{i}]"),
            format!("\"{b}\""),
            b.metric,
        )
    });
    for (key, value, metric) in objectives.chain(bounds) {
        if let Some(why) = unavailable(design, &summary, metric) {
            return Err(StudyError::Invalid(FieldError::new(key, value, why)));
        }
    }
    Ok(summary)
}

/// The optimization problem over one design.
#[derive(Debug, Clone)]
pub struct SuspensionProblem {
    original: Design,
    config: StudyConfig,
    /// The variables in encoding order, resolved once.
    variables: Vec<DesignVariable>,
    encoding: Encoding,
    targets: Vec<f64>,
    normalizers: Vec<f64>,
    original_raw: Vec<f64>,
    bump_reach: f64,
    steer_reach: f64,
    /// The original's static toe, camber, caster and KPI.
    original_static: Vec<Option<f64>>,
    /// The ride objectives' context and Gauss-Hermite nodes, when any
    /// objective is a ride objective.
    ride: Option<(RideContext, RideQuadrature)>,
    /// When a summary objective or bound is configured: each bound's
    /// excess scale ([`super::summary_metrics::SummaryBound::scale`] of the
    /// original's value). `None`: no candidate's summary is taken.
    summary_scales: Option<Vec<f64>>,
}

impl SuspensionProblem {
    /// Sets the problem up: the encoding, the original design's responses,
    /// the targets and normalizers. The original design must itself be
    /// feasible.
    pub fn new(design: &Design, config: &StudyConfig) -> Result<SuspensionProblem, StudyError> {
        check_optimize_sweeps(config, design.axle)?;
        let encoding = encoding_for(design, &config.variables)?;
        let linkage = Linkage::new(design).map_err(|error| StudyError::Design {
            design: design.name.clone(),
            error: Box::new(error),
        })?;
        let sweep_err = |key: &'static str, range: &SweepRange| {
            let design = design.name.clone();
            let range = range.to_string();
            move |error| StudyError::Sweep {
                key,
                range,
                design,
                error: Box::new(error),
            }
        };
        let sweep = linkage
            .bump_sweep(&config.bump)
            .map_err(sweep_err("bump", &config.bump))?;
        if design.axle == Axle::Front {
            linkage
                .steer_sweep(&config.steer)
                .map_err(sweep_err("steer", &config.steer))?;
        }
        let ride = if config.objectives.iter().any(|o| o.is_ride()) {
            let setting = config.ride.as_ref().ok_or_else(|| {
                StudyError::Invalid(FieldError::new(
                    "ride",
                    "(none)",
                    "a [ride] table with the scenario the ride objectives are taken on",
                ))
            })?;
            let q = setting.context.quadrature();
            Some((setting.context.clone(), q))
        } else {
            None
        };
        let original_ride = match &ride {
            Some((ctx, nodes)) => Some(ctx.evaluate(design, nodes).map_err(|e| {
                StudyError::Invalid(FieldError::new(
                    "ride.scenario",
                    config
                        .ride
                        .as_ref()
                        .map(|r| r.scenario_file.display().to_string())
                        .unwrap_or_default(),
                    format!(
                        "a ride the original design `{}` can be evaluated on: {e}",
                        design.name
                    ),
                ))
            })?),
            None => None,
        };
        let summary = if needs_summary(config) {
            Some(original_summary(design, &linkage, &sweep, config)?)
        } else {
            None
        };
        let mut targets = Vec::new();
        for o in &config.objectives {
            let v = o
                .kind
                .value(&sweep, original_ride.as_ref(), summary.as_ref())
                .ok_or_else(|| StudyError::Undefined {
                    response: o.name(),
                    design: design.name.clone(),
                })?;
            targets.push(o.target_for(v));
        }
        let original_raw = raw_values(
            &config.objectives,
            &targets,
            &sweep,
            original_ride.as_ref(),
            summary.as_ref(),
        )
        .ok_or_else(|| StudyError::Undefined {
            response: "objectives".into(),
            design: design.name.clone(),
        })?;
        config
            .constraints
            .validate()
            .map_err(|e| StudyError::Invalid(e.within("constraints")))?;
        let original_static = static_alignment(&sweep);
        let breaches = config
            .constraints
            .breaches(design, &sweep, &original_static);
        if let Some(b) = breaches.first() {
            return Err(StudyError::Invalid(FieldError::new(
                format!("constraints.{}", b.key),
                constraint_value(&config.constraints, b.key),
                format!(
                    "a limit the original design `{}` meets (it has {}; widen the limit)",
                    design.name, b.found
                ),
            )));
        }
        let normalizers = config
            .objectives
            .iter()
            .zip(&original_raw)
            .map(|(o, r)| r.abs().max(o.normalizer_floor))
            .collect();
        Ok(SuspensionProblem {
            original: design.clone(),
            config: config.clone(),
            variables: config.variables.iter().map(|v| v.variable).collect(),
            encoding,
            targets,
            normalizers,
            original_raw,
            bump_reach: config.bump.min_mm.abs().max(config.bump.max_mm.abs()),
            steer_reach: config.steer.min_mm.abs().max(config.steer.max_mm.abs()),
            original_static,
            ride,
            summary_scales: summary.map(|s| {
                let bounds = &config.constraints.summary;
                bounds
                    .iter()
                    .map(|b| b.scale(s.value(b.metric).unwrap_or(b.bound)))
                    .collect()
            }),
        })
    }

    /// The ride values of `design` (when a ride objective is configured):
    /// `None` without ride objectives, an error string when the design's
    /// ride cannot be evaluated (a node outside its assembly).
    pub fn ride_values(&self, design: &Design) -> Option<Result<RideValues, String>> {
        self.ride
            .as_ref()
            .map(|(ctx, nodes)| ctx.evaluate(design, nodes).map_err(|e| e.to_string()))
    }

    pub fn encoding(&self) -> &Encoding {
        &self.encoding
    }

    pub fn original(&self) -> &Design {
        &self.original
    }

    pub fn config(&self) -> &StudyConfig {
        &self.config
    }

    /// The objectives' targets (0 for ranges unless set).
    pub fn targets(&self) -> &[f64] {
        &self.targets
    }

    /// Each objective's divisor: the original design's value, at least the floor.
    pub fn normalizers(&self) -> &[f64] {
        &self.normalizers
    }

    /// The original design's raw objective values.
    pub fn original_raw(&self) -> &[f64] {
        &self.original_raw
    }

    /// The original design with the variables set to `x`.
    pub fn design_at(&self, x: &[f64]) -> Design {
        apply(&self.original, &self.variables, x)
    }

    /// The design's raw objective values (deg or mm), or why it is infeasible.
    pub fn raw_objectives(&self, design: &Design) -> Result<Vec<f64>, (f64, String)> {
        let fail = |e: KinematicsError, in_steer| {
            let v = violation(&e, self.bump_reach, self.steer_reach, in_steer);
            (v, e.to_string())
        };
        let linkage = Linkage::new(design).map_err(|e| fail(e, false))?;
        let sweep = linkage
            .bump_sweep(&self.config.bump)
            .map_err(|e| fail(e, false))?;
        if design.axle == Axle::Front {
            linkage
                .steer_sweep(&self.config.steer)
                .map_err(|e| fail(e, true))?;
        }
        let mut breaches = self
            .config
            .constraints
            .breaches(design, &sweep, &self.original_static);
        let summary = match &self.summary_scales {
            None => None,
            Some(scales) => {
                match linkage.summary_with(&design.vehicle, paper_bump(&self.config, &sweep)) {
                    Ok(s) => {
                        let bounds = self.config.constraints.summary_breaches(&s, scales);
                        breaches.extend(bounds);
                        Some(s)
                    }
                    // Assembles over the sweeps, but its summary cannot be
                    // taken (its rack lock, the +-30 mm of the fits):
                    // infeasible, graded as a failed ride node.
                    Err(e) => return Err((0.5, format!("suspension summary: {e}"))),
                }
            }
        };
        if let Some(v) = Constraints::violation(&breaches) {
            return Err(v);
        }
        let ride = match self.ride_values(design) {
            None => None,
            Some(Ok(v)) => Some(v),
            // Assembles over the sweeps but not at a quadrature node (far
            // out in travel): infeasible, graded below a failed bump sweep.
            Some(Err(reason)) => return Err((0.5, format!("ride objectives: {reason}"))),
        };
        raw_values(
            &self.config.objectives,
            &self.targets,
            &sweep,
            ride.as_ref(),
            summary.as_ref(),
        )
        .ok_or_else(|| (3.0, "an objective is undefined for this design".to_string()))
    }

    /// Raw objective values divided by the normalizers.
    pub fn normalize(&self, raw: &[f64]) -> Vec<f64> {
        raw.iter()
            .zip(&self.normalizers)
            .map(|(r, n)| r / n)
            .collect()
    }
}

impl Problem for SuspensionProblem {
    fn objective_names(&self) -> Vec<String> {
        self.config.objectives.iter().map(|o| o.name()).collect()
    }

    fn evaluate(&self, x: &[f64]) -> Evaluation {
        match self.raw_objectives(&self.design_at(x)) {
            Ok(raw) => Evaluation::Feasible(self.normalize(&raw)),
            Err((violation, reason)) => Evaluation::Infeasible { violation, reason },
        }
    }
}

/// The outcome of `ridesim optimize`.
#[derive(Debug, Clone)]
pub struct Optimized {
    pub problem: SuspensionProblem,
    pub run: RunResult,
    /// The member written as the optimized design.
    pub chosen: Individual,
    /// NSGA-II: its index in `run.front`.
    pub chosen_index: Option<usize>,
    /// The optimized design (name `<original>-<method>`, description with
    /// the method, settings and seed).
    pub design: Design,
    /// Its raw objective values (deg or mm), recomputed from the design.
    pub raw_objectives: Vec<f64>,
}

/// Runs the configured optimization on `design`. The written design is, for
/// the GA, the feasible design of least summary objective (the
/// importance-weighted mean of the normalized objectives) among all
/// evaluated; for NSGA-II the front member `config.pick` (an index into the
/// front sorted by the first objective) or, by default, the front member of
/// least summary objective.
pub fn optimize_design(
    design: &Design,
    config: &StudyConfig,
    progress: &dyn Progress,
) -> Result<Optimized, StudyError> {
    let problem = SuspensionProblem::new(design, config)?;
    let run = optimize(&problem, problem.encoding(), &config.settings, progress)?;
    let no_feasible = || StudyError::NoFeasible {
        evaluations: run.unique_evaluations,
    };
    let (chosen, chosen_index) = match config.settings.method {
        Method::Ga => (run.best.clone().ok_or_else(no_feasible)?, None),
        Method::Nsga2 => {
            if run.front.is_empty() {
                return Err(no_feasible());
            }
            let index = match config.pick {
                Some(i) if i >= run.front.len() => {
                    return Err(StudyError::Invalid(FieldError::new(
                        "pick",
                        i.to_string(),
                        format!(
                            "an index into the Pareto front, 0..={}",
                            run.front.len() - 1
                        ),
                    )))
                }
                Some(i) => i,
                None => {
                    let s = |i: &Individual| {
                        i.evaluation
                            .objectives()
                            .map_or(f64::INFINITY, |f| summary_objective(&run.importance, f))
                    };
                    (0..run.front.len())
                        .reduce(|a, b| {
                            if s(&run.front[b]) < s(&run.front[a]) {
                                b
                            } else {
                                a
                            }
                        })
                        .unwrap_or(0)
                }
            };
            (run.front[index].clone(), Some(index))
        }
    };
    let mut optimized = problem.design_at(&chosen.x);
    // On ride objectives `<original>-<method>-ride`, so that a study can hold
    // both optimized designs side by side.
    let ride = if config.objectives.iter().any(|o| o.is_ride()) {
        "-ride"
    } else {
        ""
    };
    optimized.name = format!("{}-{}{ride}", design.name, config.settings.method.name());
    optimized.description = describe(design, config, &run, chosen_index);
    let raw_objectives = problem
        .raw_objectives(&optimized)
        .map_err(|_| no_feasible())?;
    Ok(Optimized {
        problem,
        run,
        chosen,
        chosen_index,
        design: optimized,
        raw_objectives,
    })
}

fn describe(design: &Design, config: &StudyConfig, run: &RunResult, pick: Option<usize>) -> String {
    let s = &config.settings;
    let vars: Vec<String> = config.variables.iter().map(|v| v.name()).collect();
    let objs: Vec<String> = config
        .objectives
        .iter()
        .map(|o| format!("{} x{}", o.name(), o.weight))
        .collect();
    let stop = match run.stop {
        super::engine::StopReason::GenerationLimit => format!("{} generations", run.history.len()),
        super::engine::StopReason::Converged { generation } => {
            format!("converged at generation {generation}")
        }
    };
    let tol = s
        .convergence_tolerance
        .map_or("off".to_string(), |t| format!("{t}"));
    let pick = pick.map_or(String::new(), |i| format!(", Pareto pick {i}"));
    let bounds: Vec<String> = config
        .constraints
        .summary
        .iter()
        .map(|b| b.to_string())
        .collect();
    let bounds = if bounds.is_empty() {
        String::new()
    } else {
        format!("; summary bounds {}", bounds.join(", "))
    };
    format!(
        "ridesim optimize of `{}`: method {}, seed {}, population {}, generations {} ({stop}, {} unique evaluations), \
         crossover {} p={}, mutation {}, tournament {}, weighting {}, convergence tolerance {tol}; \
         bump {} mm, steer {} mm; variables {}; objectives {}{bounds}{pick}",
        design.name,
        s.method.name(),
        s.seed,
        s.population,
        s.generations,
        run.unique_evaluations,
        s.crossover.name(),
        s.crossover_probability,
        s.mutation_probability,
        s.tournament_size,
        s.weighting.name(),
        config.bump,
        config.steer,
        vars.join(", "),
        objs.join(", "),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::AssemblyFailure;

    fn fail(travel_mm: f64, rack_mm: f64) -> KinematicsError {
        KinematicsError::CannotAssemble {
            travel_mm,
            rack_mm,
            last_travel_mm: None,
            last_rack_mm: None,
            reason: AssemblyFailure::LockUp,
        }
    }

    #[test]
    fn violation_grades_how_far_a_design_assembles() {
        // Bump sweep to +-30 mm, steer to +-30 mm: a bump failure at 24 mm
        // misses 20 % of the reach (1.2), one at 6 mm misses 80 % (1.8);
        // a steer-only failure at 15 mm is 0.5; an unbuildable design 3.
        let v = |e: &KinematicsError, steer| violation(e, 30.0, 30.0, steer);
        assert!((v(&fail(24.0, 0.0), false) - 1.2).abs() < 1e-12);
        assert!((v(&fail(-6.0, 0.0), false) - 1.8).abs() < 1e-12);
        assert!((v(&fail(0.0, 15.0), true) - 0.5).abs() < 1e-12);
        assert_eq!(v(&KinematicsError::NotSteered, false), 3.0);
        // Never 0: an infeasible design is never mistaken for a feasible one.
        assert!(v(&fail(0.0, 30.0), true) > 0.0);
    }
}
