//! The objective callback the engine optimizes, and what one evaluation returns.

/// The outcome of evaluating one design. All objectives are minimized.
#[derive(Debug, Clone, PartialEq)]
pub enum Evaluation {
    /// The design is feasible; one value per objective.
    Feasible(Vec<f64>),
    /// The design is infeasible. `violation > 0` measures how badly (smaller
    /// is closer to feasible, e.g. the fraction of a sweep that does not
    /// assemble); `reason` says why, for reports.
    Infeasible { violation: f64, reason: String },
}

impl Evaluation {
    pub fn is_feasible(&self) -> bool {
        matches!(self, Evaluation::Feasible(_))
    }

    /// The objective values of a feasible design.
    pub fn objectives(&self) -> Option<&[f64]> {
        match self {
            Evaluation::Feasible(f) => Some(f),
            Evaluation::Infeasible { .. } => None,
        }
    }

    /// The constraint violation: 0 for a feasible design.
    pub fn violation(&self) -> f64 {
        match self {
            Evaluation::Feasible(_) => 0.0,
            Evaluation::Infeasible { violation, .. } => *violation,
        }
    }

    /// Guards the engine against a callback's bad numbers: a feasible result
    /// with the wrong count or a non-finite objective becomes infeasible, and
    /// a violation that is not a positive finite number becomes 1.
    pub(crate) fn sanitized(self, objectives: usize) -> Evaluation {
        match self {
            Evaluation::Feasible(f) if f.len() != objectives => Evaluation::Infeasible {
                violation: 1.0,
                reason: format!("{} objective values, expected {objectives}", f.len()),
            },
            Evaluation::Feasible(f) if f.iter().any(|v| !v.is_finite()) => Evaluation::Infeasible {
                violation: 1.0,
                reason: "non-finite objective value".into(),
            },
            Evaluation::Infeasible { violation, reason }
                if !(violation.is_finite() && violation > 0.0) =>
            {
                Evaluation::Infeasible {
                    violation: 1.0,
                    reason,
                }
            }
            other => other,
        }
    }
}

/// A minimization problem over real design variables: the engine decodes a
/// chromosome into `x` (one value per encoded variable, in order) and calls
/// [`Problem::evaluate`], possibly from several threads at once. It must be
/// a pure function of `x` for the run to be reproducible.
pub trait Problem: Sync {
    /// One name per objective (used for CSV columns).
    fn objective_names(&self) -> Vec<String>;
    /// Evaluates the design `x`. Must not panic on any `x` within the bounds.
    fn evaluate(&self, x: &[f64]) -> Evaluation;
}
