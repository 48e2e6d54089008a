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
    /// A path that is not a regular file ("is a folder", "is a FIFO").
    #[error(transparent)]
    File(crate::io::IoError),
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
        e: crate::io::IoError,
    ) -> InputError {
        match e {
            crate::io::IoError::Io { error, .. } => InputError::Read {
                kind,
                path: path.display().to_string(),
                message: error.to_string(),
            },
            other => InputError::File(other),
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

/// serde's "unknown field `k`, expected one of `a`, `b`" (or "expected
/// `a`", or "there are no fields") as the key `k` and what is expected
/// ("one of a, b"); `None` for any other message.
pub(crate) fn unknown_field(message: &str) -> Option<(String, String)> {
    let rest = message.strip_prefix("unknown field `")?;
    let (key, rest) = rest.split_once('`')?;
    let rest = rest.trim_start_matches(',').trim();
    let expected = if let Some(list) = rest.strip_prefix("expected one of ") {
        format!("one of {}", list.replace('`', ""))
    } else if let Some(one) = rest.strip_prefix("expected ") {
        one.replace('`', "")
    } else {
        "no key here".to_string()
    };
    Some((key.to_string(), expected))
}

/// The name of the `[table]` or `[[array]]` header nearest above line
/// `line` (1-based) of `text`; `None` at the top level.
pub(crate) fn table_at(text: &str, line: usize) -> Option<String> {
    text.lines()
        .take(line)
        .collect::<Vec<_>>()
        .iter()
        .rev()
        .find_map(|l| {
            let l = l.trim();
            l.starts_with('[').then(|| {
                l.trim_start_matches('[')
                    .split(']')
                    .next()
                    .unwrap_or("")
                    .trim()
                    .to_string()
            })
        })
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
