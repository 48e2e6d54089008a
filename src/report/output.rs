//! A command's output files as data ([`Output`]: a name and its content),
//! and their writing: each file atomically, and a command's whole folder
//! staged beside its destination and swapped in on success
//! ([`write_folder`]).

use std::path::{Path, PathBuf};

use crate::io::{write_atomic, IoError, StagedDir};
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
/// folder as it was and nothing new. Returns the paths below `dest`.
pub fn write_folder(dest: &Path, outputs: &[Output]) -> Result<Vec<PathBuf>, ReportError> {
    let staged = StagedDir::beside(dest)?;
    write_outputs(staged.path(), outputs)?;
    staged.commit()?;
    Ok(outputs.iter().map(|o| dest.join(&o.name)).collect())
}
