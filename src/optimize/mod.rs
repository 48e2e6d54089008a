//! Hardpoint optimization (the paper's sections 3.1-3.2) and beyond.
//!
//! A generic engine over an objective callback ([`Problem`]): the binary
//! encoding of eq. (5) ([`encoding`]), the paper's GA ([`Method::Ga`]) and
//! NSGA-II ([`Method::Nsga2`]), an evaluation cache, parallel evaluation with
//! rayon (reproducible for any thread count: every random draw comes from one
//! `Pcg64` in the calling thread) and an archive of every non-dominated design
//! found.

pub mod config;
pub mod constraints;
pub mod encoding;
pub mod engine;
mod ga;
mod method;
mod nsga2;
pub mod objectives;
pub mod operators;
pub mod pareto;
pub mod problem;
pub mod ride;
pub mod sensitivity;
pub mod settings;
mod study_error;
pub mod summary_metrics;
pub mod suspension;

pub use encoding::{Chromosome, Encoding, Variable};
pub use engine::{summary_objective, GenerationStats, Individual, RunResult, StopReason};
pub use method::optimize;
pub use pareto::hypervolume_2d;
pub use problem::{Evaluation, Problem};
pub use settings::{Crossover, Method, Settings, Weighting};

use crate::field::FieldError;

/// A bad optimization setting or design variable.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OptimizeError {
    /// A setting or variable with a bad value: key, value, what is accepted.
    #[error(transparent)]
    Setting(#[from] FieldError),
    /// The user asked to stop (Ctrl-C); nothing is written.
    #[error("interrupted")]
    Interrupted,
}
