//! Why a sensitivity study or an optimization cannot run on a design and
//! configuration, and the one line the binary prints for it.

use crate::field::FieldError;
use crate::kinematics::KinematicsError;

use super::OptimizeError;

/// A study that cannot run on the given design and configuration.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    #[error(transparent)]
    Invalid(FieldError),
    // The kinematics error is part of the message, not chained as a
    // source (which would print it twice).
    #[error("design `{design}` cannot be analysed: {error}")]
    Design {
        design: String,
        error: Box<KinematicsError>,
    },
    /// The original design fails over the configured `[sweep] bump` or
    /// `[sweep] steer` range (`key` = "bump" or "steer").
    #[error("[sweep] {key} = \"{range}\": design `{design}` cannot be analysed over it: {error}")]
    Sweep {
        key: &'static str,
        range: String,
        design: String,
        error: Box<KinematicsError>,
    },
    #[error("[sensitivity] step_mm = {step_mm}: the design with `{variable}` moved by {offset_mm:+} mm cannot be analysed over the bump sweep (a smaller step?): {error}")]
    Perturbed {
        variable: String,
        step_mm: f64,
        offset_mm: f64,
        error: Box<KinematicsError>,
    },
    #[error("response `{response}` is not defined for design `{design}` (a spring quantity of a design without a spring?)")]
    Undefined { response: String, design: String },
    #[error(transparent)]
    Optimize(#[from] OptimizeError),
    #[error("no feasible design found in {evaluations} evaluations: every candidate failed to assemble over the sweeps or broke a [constraints] limit; narrow the variable bounds or widen the limits")]
    NoFeasible { evaluations: usize },
}

impl StudyError {
    /// The one line `ridesim optimize` prints for this error: an error
    /// about a configuration key prefixed by the configuration file
    /// `config`; without a file, a sweep error names the default sweep.
    pub fn message(&self, config: Option<&std::path::Path>) -> String {
        match (config, self) {
            (Some(p), e) if e.is_config_error() => {
                format!("{}: {}", p.display(), crate::field::error_chain_text(e))
            }
            (
                None,
                StudyError::Sweep {
                    key,
                    range,
                    design,
                    error,
                },
            ) => format!(
                "the default sweep {range} ([sweep] {key}): design `{design}` cannot be analysed over it: {error}"
            ),
            (_, e) => crate::field::error_chain_text(e),
        }
    }

    /// [`StudyError::message`] with the design named by its file
    /// (`design_file`) instead of its `name` key (`design_name`).
    pub fn message_naming(
        &self,
        config: Option<&std::path::Path>,
        design_file: &std::path::Path,
        design_name: &str,
    ) -> String {
        self.message(config).replace(
            &format!("design `{design_name}`"),
            &format!("the design {}", design_file.display()),
        )
    }

    /// Whether the error is about a key of the study configuration (a
    /// variable, an objective, a sweep, the step, the pick) rather than
    /// about the design file or the run.
    pub fn is_config_error(&self) -> bool {
        matches!(
            self,
            StudyError::Invalid(_)
                | StudyError::Sweep { .. }
                | StudyError::Perturbed { .. }
                | StudyError::Undefined { .. }
        )
    }
}
