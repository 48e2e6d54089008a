//! File formats read by ridesim: design files, ride scenarios and the
//! optimization configuration (TOML), each read in two stages: a raw
//! grammar, then the domain type the science takes.

pub mod design;
pub mod optimize;
pub mod scenario;

/// An input file (a design, a study configuration) that cannot be used,
/// naming the file, the key or value, and what is expected.
#[derive(Debug, thiserror::Error)]
pub enum InputError {
    #[error("{path}: cannot read {kind} file: {message}")]
    Read {
        /// What the file is ("design", "configuration").
        kind: &'static str,
        path: String,
        message: String,
    },
    #[error("{file}: {message}")]
    Parse { file: String, message: String },
    #[error("{file}: key `{key}` = {value}: expected {expected}")]
    Invalid {
        file: String,
        key: String,
        value: String,
        expected: String,
    },
}

impl InputError {
    /// The same error attributed to `source` (e.g. a file name).
    pub(crate) fn with_source(self, new_source: &str) -> InputError {
        match self {
            InputError::Invalid {
                key,
                value,
                expected,
                ..
            } => InputError::Invalid {
                file: new_source.to_string(),
                key,
                value,
                expected,
            },
            InputError::Parse { message, .. } => InputError::Parse {
                file: new_source.to_string(),
                message,
            },
            other => other,
        }
    }
}
