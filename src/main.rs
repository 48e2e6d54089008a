//! The `ridesim` command line: a thin layer over the library.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod cli;

/// Double-wishbone kinematics, hardpoint optimization and half-car ride
/// simulation with the front-to-rear delay tau = (a+b)/v.
#[derive(Parser)]
#[command(name = "ridesim", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    // Each subcommand: a variant here, its arguments and `run` in src/cli/<name>.rs.
    /// Simulate a ride scenario (quarter or half car, with the front-to-rear delay) at each of its speeds.
    Run(cli::run::RunArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result: anyhow::Result<()> = match cli.command {
        Command::Run(a) => cli::run::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
