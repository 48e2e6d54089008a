//! The `ridesim` command line: a thin layer over the library.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod cli;

/// Double-wishbone kinematics, hardpoint optimization and half-car ride
/// simulation with the front-to-rear delay tau = (a+b)/v.
#[derive(Parser)]
#[command(name = "ridesim", version, about)]
struct Cli {
    /// Without a subcommand, ridesim runs the whole paper study (`ridesim study`).
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    // Each subcommand: a variant here, its arguments and `run` in src/cli/<name>.rs.
    /// Bump and steer sweeps of a design: bump.csv, steer.csv, PNGs, a table.
    Kinematics(cli::kinematics::KinematicsArgs),
    /// Compare designs' bump curves (camber and toe, as the paper's Figs. 9-10).
    Compare(cli::kinematics::CompareArgs),
    /// Hardpoint sensitivity (the paper's Table 2): sensitivity.csv, table, heat maps.
    Sensitivity(cli::sensitivity::SensitivityArgs),
    /// Optimize hardpoints with the paper's GA or NSGA-II.
    Optimize(cli::optimize::OptimizeArgs),
    /// The seed paper's whole study: kinematics, comparison, sensitivity, GA, ride (the default).
    Study(cli::study::StudyArgs),
    /// Simulate a ride scenario (quarter or half car, with the front-to-rear delay) at each of its speeds.
    Run(cli::run::RunArgs),
    /// Road roughness (IRI, ISO 8608 class) of an OpenCRG file, a profile CSV or a scenario's road.
    Road(cli::road::RoadArgs),
    /// The study's results folder as one self-contained HTML page (report.html).
    Report(cli::report::ReportArgs),
}

/// Restores the default SIGPIPE action, so that `ridesim ... | head` ends
/// quietly like any Unix tool instead of panicking in `println!`.
#[cfg(unix)]
fn default_sigpipe() {
    // SAFETY: setting a signal's disposition to SIG_DFL at start-up, before
    // any thread exists, has no preconditions.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

#[cfg(not(unix))]
fn default_sigpipe() {}

impl Default for Command {
    fn default() -> Self {
        Command::Study(cli::study::StudyArgs::default())
    }
}

/// A command-line error as one line, as every other error (help and
/// version texts are printed whole): clap's lines (the error, its tip, the
/// usage) joined with "; ".
fn one_line(rendered: &str) -> String {
    let parts: Vec<&str> = rendered
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    let text = parts.join("; ");
    let text = text.strip_prefix("error: ").unwrap_or(&text);
    format!("error: {}", text.replace("Usage: ", "usage: "))
}

/// Prints a clap error or a help text and returns clap's exit code.
fn clap_exit(e: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = e.print();
            ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(2))
        }
        _ => {
            eprintln!("{}", one_line(&e.render().to_string()));
            ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(2))
        }
    }
}

fn main() -> ExitCode {
    default_sigpipe();
    cli::install_interrupt_handler();
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return clap_exit(e),
    };
    let result: anyhow::Result<()> = match cli.command.unwrap_or_default() {
        Command::Study(a) => cli::study::run(a),
        Command::Kinematics(a) => cli::kinematics::run(a),
        Command::Compare(a) => cli::kinematics::run_compare(a),
        Command::Sensitivity(a) => cli::sensitivity::run(a),
        Command::Optimize(a) => cli::optimize::run(a),
        Command::Run(a) => cli::run::run(a),
        Command::Road(a) => cli::road::run(a),
        Command::Report(a) => cli::report::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            if cli::interrupted() {
                ExitCode::from(130)
            } else {
                ExitCode::FAILURE
            }
        }
    }
}
