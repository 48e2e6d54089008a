//! The `ridesim` subcommands: each parses its arguments, loads its inputs
//! (`config`), calls the library and the report builders (`report`, which
//! also writes the files) and prints the text they return. No science and
//! no chart lives here.

pub mod kinematics;
pub mod optimize;
pub mod report;
pub mod report_folders;
pub mod road;
pub mod run;
pub mod sensitivity;
pub mod study;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use ridesim::io::{InputFile, Notice, Provenance};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

/// A command's output folder: where it writes (`path`) and the folder its
/// messages name (`shown`). The same for a command on its own; in the
/// study, a place in the study's staging tree and its final place.
#[derive(Debug, Clone)]
pub struct OutDir {
    pub path: PathBuf,
    pub shown: PathBuf,
}

impl OutDir {
    /// A folder written where it is shown.
    pub fn direct(path: PathBuf) -> OutDir {
        OutDir {
            shown: path.clone(),
            path,
        }
    }

    /// `rel` below this folder.
    pub fn join(&self, rel: impl AsRef<Path>) -> OutDir {
        OutDir {
            path: self.path.join(rel.as_ref()),
            shown: self.shown.join(rel.as_ref()),
        }
    }

    /// `p` (below `path`) as shown.
    pub fn show(&self, p: &Path) -> PathBuf {
        match p.strip_prefix(&self.path) {
            Ok(rel) if rel.as_os_str().is_empty() => self.shown.clone(),
            Ok(rel) => self.shown.join(rel),
            Err(_) => p.to_path_buf(),
        }
    }
}

/// This process's command line, the program as `ridesim`.
pub fn command_line() -> Vec<String> {
    let mut args: Vec<String> = std::env::args_os()
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    if let Some(first) = args.first_mut() {
        *first = "ridesim".to_string();
    }
    args
}

/// The record of a command's output folder (its `provenance.toml`):
/// `produced_by` (the subcommand), this command line, the `inputs` read.
pub fn provenance(produced_by: &str, inputs: Vec<InputFile>) -> Provenance {
    Provenance::new(produced_by, command_line(), inputs)
}

/// Prepares the output folder `dest` before a run starts
/// ([`ridesim::io::prepare_output`]): a folder that may not be replaced is
/// refused now, not after the run; stale staging folders are removed and
/// a folder made from another input is warned about, each on stderr.
pub fn prepare_output(dest: &Path, provenance: &Provenance) -> anyhow::Result<()> {
    for notice in ridesim::io::prepare_output(dest, provenance)? {
        print_notice(&notice);
    }
    Ok(())
}

/// A library notice on stderr: `warning: ...` or `note: ...`.
pub fn print_notice(notice: &Notice) {
    match notice {
        Notice::Warning(w) => warn(w),
        Notice::Note(n) => eprintln!("note: {n}"),
    }
}

/// Prints a warning on stderr, as every command does: `warning: ...`.
pub fn warn(text: &str) {
    eprintln!("warning: {text}");
}

/// Set by the first Ctrl-C / SIGTERM; long library loops see it through
/// [`TerminalProgress`] and stop with an "interrupted" error.
pub static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Installs the Ctrl-C / SIGTERM handler: the first signal asks the running
/// computation to stop cleanly (its temporary files are removed), a second
/// one exits at once (code 130).
pub fn install_interrupt_handler() {
    // Failing to install it (e.g. a handler already set) only loses the
    // clean stop; the default action remains.
    let _ = ctrlc::set_handler(|| {
        if INTERRUPTED.swap(true, Ordering::SeqCst) {
            std::process::exit(130);
        }
    });
}

/// Whether the user interrupted the run.
pub fn interrupted() -> bool {
    INTERRUPTED.load(Ordering::SeqCst)
}

/// A terminal progress bar behind the library's [`ridesim::progress::Progress`];
/// hidden when stderr is not a terminal or `--quiet` is given.
pub struct TerminalProgress {
    bar: ProgressBar,
}

impl TerminalProgress {
    pub fn new(quiet: bool) -> Self {
        let bar = ProgressBar::hidden();
        if !quiet && std::io::stderr().is_terminal() {
            bar.set_draw_target(ProgressDrawTarget::stderr());
        }
        bar.set_style(
            ProgressStyle::with_template("{msg:>24} [{bar:40}] {pos}/{len} ({eta})")
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
        );
        TerminalProgress { bar }
    }
}

impl ridesim::progress::Progress for TerminalProgress {
    fn start(&self, total: u64, what: &str) {
        self.bar.reset();
        self.bar.set_length(total);
        self.bar.set_position(0);
        self.bar.set_message(what.to_string());
    }
    fn advance(&self, done: u64) {
        self.bar.inc(done);
    }
    fn finish(&self) {
        self.bar.finish_and_clear();
    }
    fn cancelled(&self) -> bool {
        interrupted()
    }
}
