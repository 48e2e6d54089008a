//! A command's output files as data ([`Output`]: a name and its content),
//! and their writing: each file atomically, and a command's whole folder
//! staged beside its destination and swapped in on success
//! ([`write_folder`]).

use std::path::{Path, PathBuf};

use crate::io::{write_atomic, IoError, Provenance, StagedDir};
use crate::report::chart::{Figure, PlotError};
use crate::report::table::Table;
use crate::simulate::RunError;

/// A failure of a report: writing a file, drawing a figure, or the ride
/// simulation a report runs.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    #[error(transparent)]
    Io(#[from] IoError),
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// A figure that failed to draw, with what it is (e.g. "drawing the
    /// sensitivity heat map").
    #[error("{what}")]
    Drawing {
        what: &'static str,
        #[source]
        source: PlotError,
    },
    #[error(transparent)]
    Run(#[from] RunError),
    /// A file of a staged folder that could not be written, named at its
    /// final place, with the cause in one line.
    #[error("{}: cannot write: {reason}", path.display())]
    Write { path: PathBuf, reason: String },
}

/// The one-line cause of a write failure: the operating system's message
/// where the error chain carries one (e.g. "No space left on device (os
/// error 28)", also when a PNG encoder wraps it in its own types), else
/// the error's first line.
fn write_reason(e: &(dyn std::error::Error + 'static)) -> String {
    let mut chain = Vec::new();
    let mut cur: Option<&(dyn std::error::Error + 'static)> = Some(e);
    while let Some(err) = cur {
        if let Some(io) = err.downcast_ref::<std::io::Error>() {
            if io.raw_os_error().is_some() {
                return io.to_string();
            }
        }
        chain.push(err.to_string());
        cur = err.source();
    }
    let text = chain.join(": ");
    if let Some(i) = text.find("(os error ") {
        let digits: String = text[i + 10..]
            .chars()
            .take_while(char::is_ascii_digit)
            .collect();
        if let Ok(code) = digits.parse::<i32>() {
            return std::io::Error::from_raw_os_error(code).to_string();
        }
    }
    text.lines().next().unwrap_or("").to_string()
}

impl ReportError {
    /// This error with the staging folder `stage` named as `dest` (its
    /// final place) and a write failure reduced to one line naming the
    /// file `file` (relative to `dest`) when given. A simulation error
    /// is passed on as is.
    pub fn at_dest(self, stage: &Path, dest: &Path, file: Option<&Path>) -> ReportError {
        let rebase = |p: &Path| match p.strip_prefix(stage) {
            Ok(rel) => dest.join(rel),
            Err(_) => p.to_path_buf(),
        };
        let stage_text = stage.display().to_string();
        let dest_text = dest.display().to_string();
        match self {
            ReportError::Run(_) => self,
            ReportError::Write { path, reason } => ReportError::Write {
                path: rebase(&path),
                reason: reason.replace(&stage_text, &dest_text),
            },
            ReportError::Io(IoError::Io { path, error }) => ReportError::Write {
                path: rebase(&path),
                reason: error.to_string(),
            },
            ReportError::Io(IoError::Folder { path, error }) => ReportError::Write {
                path: rebase(&path),
                reason: error.to_string(),
            },
            other => {
                let reason = write_reason(&other).replace(&stage_text, &dest_text);
                ReportError::Write {
                    path: file.map_or_else(|| dest.to_path_buf(), |f| dest.join(f)),
                    reason,
                }
            }
        }
    }
}

/// What goes into one file.
#[derive(Debug, Clone)]
pub enum Content {
    Table(Table),
    Figure(Figure),
    /// Text written as is (e.g. a design file).
    Text(String),
}

/// One output file: its path relative to the command's output folder and
/// its content.
#[derive(Debug, Clone)]
pub struct Output {
    pub name: PathBuf,
    pub content: Content,
    /// What a drawing failure of this figure is reported as; `None`: the
    /// plotting error alone.
    pub drawing: Option<&'static str>,
}

impl Output {
    pub fn table(name: impl Into<PathBuf>, table: Table) -> Output {
        Output::new(name, Content::Table(table))
    }

    pub fn figure(name: impl Into<PathBuf>, figure: Figure) -> Output {
        Output::new(name, Content::Figure(figure))
    }

    pub fn text(name: impl Into<PathBuf>, text: String) -> Output {
        Output::new(name, Content::Text(text))
    }

    fn new(name: impl Into<PathBuf>, content: Content) -> Output {
        Output {
            name: name.into(),
            content,
            drawing: None,
        }
    }

    /// The same output, a drawing failure reported as `what`.
    pub fn drawing(mut self, what: &'static str) -> Output {
        self.drawing = Some(what);
        self
    }

    /// The table, if this output is one.
    pub fn as_table(&self) -> Option<&Table> {
        match &self.content {
            Content::Table(t) => Some(t),
            _ => None,
        }
    }

    /// The figure, if this output is one.
    pub fn as_figure(&self) -> Option<&Figure> {
        match &self.content {
            Content::Figure(f) => Some(f),
            _ => None,
        }
    }

    /// Writes the file at `dir/name` (atomically; folders created as needed).
    pub fn write(&self, dir: &Path) -> Result<PathBuf, ReportError> {
        let path = dir.join(&self.name);
        match &self.content {
            Content::Table(t) => t.write(&path)?,
            Content::Text(text) => write_atomic(&path, text.as_bytes())?,
            Content::Figure(f) => f.write(&path).map_err(|source| match self.drawing {
                Some(what) => ReportError::Drawing { what, source },
                None => ReportError::Plot(source),
            })?,
        }
        Ok(path)
    }
}

/// The output named `name` in `outputs` (tests, and commands that show one).
pub fn find<'a>(outputs: &'a [Output], name: &str) -> Option<&'a Output> {
    outputs.iter().find(|o| o.name == Path::new(name))
}

/// Writes `outputs` below `dir` in order, stopping at the first failure;
/// returns the paths written.
pub fn write_outputs(dir: &Path, outputs: &[Output]) -> Result<Vec<PathBuf>, ReportError> {
    outputs.iter().map(|o| o.write(dir)).collect()
}

/// Writes `outputs` as the whole folder `dest`: into a staging folder
/// beside it ([`StagedDir`]), swapped in for `dest` only once every file is
/// written. The folder then holds this run's files and nothing else (no
/// file of an earlier run survives), and a failure leaves the previous
/// folder as it was and nothing new; the folder's `provenance.toml`
/// records `provenance` (see [`crate::io::Provenance`]), and an existing
/// `dest` is replaced only if ridesim made it and it holds no input of the
/// run. Returns the paths below `dest`.
pub fn write_folder(
    dest: &Path,
    outputs: &[Output],
    provenance: &Provenance,
) -> Result<Vec<PathBuf>, ReportError> {
    let staged = StagedDir::beside(dest, provenance)?;
    for o in outputs {
        o.write(staged.path())
            .map_err(|e| e.at_dest(staged.path(), dest, Some(&o.name)))?;
    }
    staged.commit()?;
    Ok(outputs.iter().map(|o| dest.join(&o.name)).collect())
}
