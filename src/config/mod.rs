//! File formats read by ridesim: design files, ride scenarios and the
//! optimization configuration (TOML), each read in two stages: a raw
//! grammar, then the domain type the science takes.

pub mod crg;
pub mod design;
pub mod files;
pub mod optimize;
mod optimize_ride;
pub mod profile;
pub mod results;
pub mod scenario;

use crate::field::FieldError;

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
    #[error("{file}: key `{}` = {}: expected {}", .field.key, .field.value, .field.expected)]
    Invalid { file: String, field: FieldError },
}

impl InputError {
    /// A value of `file` that cannot be used.
    pub fn invalid(file: &str, field: FieldError) -> InputError {
        InputError::Invalid {
            file: file.to_string(),
            field,
        }
    }

    /// `path` cannot be read as a `kind` file.
    pub(crate) fn read(
        kind: &'static str,
        path: &std::path::Path,
        e: std::io::Error,
    ) -> InputError {
        InputError::Read {
            kind,
            path: path.display().to_string(),
            message: e.to_string(),
        }
    }
}

/// Where a TOML syntax error stands: line and column (1-based, columns in
/// characters), the line itself (trimmed), and the parser's message (its
/// first line). Each file kind words it in its own message.
#[derive(Debug, Clone, PartialEq)]
pub struct TomlSyntax {
    pub line: usize,
    pub column: usize,
    pub source_line: String,
    pub message: String,
}

impl TomlSyntax {
    /// " at line L, column C (`source`)", or "" when the parser gave no place.
    pub fn at(&self) -> String {
        if self.line == 0 {
            String::new()
        } else {
            format!(
                " at line {}, column {} (`{}`)",
                self.line, self.column, self.source_line
            )
        }
    }
}

/// The one TOML entry point of every loader: parses `text` into `T` (a raw
/// grammar struct, or `toml::Table`), locating a syntax error.
// The error is large but cold: each file is parsed once.
#[allow(clippy::result_large_err)]
pub fn parse_toml<T: serde::de::DeserializeOwned>(
    text: &str,
) -> Result<T, (TomlSyntax, toml::de::Error)> {
    toml::from_str(text).map_err(|e: toml::de::Error| {
        // The parser's message, first line only (it spans several with a caret).
        let message = e
            .message()
            .trim()
            .lines()
            .next()
            .unwrap_or("")
            .trim()
            .to_string();
        let syntax = match e.span() {
            Some(span) => {
                let mut start = span.start.min(text.len());
                while !text.is_char_boundary(start) {
                    start -= 1;
                }
                let before = &text[..start];
                let line = before.matches('\n').count() + 1;
                let column = before[before.rfind('\n').map_or(0, |i| i + 1)..]
                    .chars()
                    .count()
                    + 1;
                TomlSyntax {
                    line,
                    column,
                    source_line: text.lines().nth(line - 1).unwrap_or("").trim().to_string(),
                    message,
                }
            }
            None => TomlSyntax {
                line: 0,
                column: 0,
                source_line: String::new(),
                message,
            },
        };
        (syntax, e)
    })
}
