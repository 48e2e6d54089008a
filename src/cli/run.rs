//! `ridesim run [SCENARIO] [--front-design FILE] [--rear-design FILE]
//! [--out DIR] [--quiet]`: simulates a ride scenario at each of its speeds
//! and writes time histories, FRFs, PNGs and a summary (docs/ride.md). The
//! design options replace the design of a design-coupled axle, so one
//! scenario compares designs.

use std::path::{Path, PathBuf};

use anyhow::Context;
use clap::Args;
use ridesim::config::scenario::{load_scenario_with, DesignOverrides};
use ridesim::report::ride::text::{run_table, run_warning};
use ridesim::report::{run_scenario, ScenarioOutcome};
use ridesim::simulate::RideSetup;

use super::{OutDir, TerminalProgress};

/// Arguments of `ridesim run`.
#[derive(Debug, Clone, Args)]
pub struct RunArgs {
    /// Scenario file (TOML).
    #[arg(default_value = "scenarios/paper.toml")]
    pub scenario: PathBuf,
    /// Design file for the front axle (the quarter car's axle), replacing
    /// the scenario's `design`; only for a design-coupled axle.
    #[arg(long, value_name = "FILE")]
    pub front_design: Option<PathBuf>,
    /// Design file for the rear axle, replacing the scenario's `design`;
    /// only for a design-coupled axle.
    #[arg(long, value_name = "FILE")]
    pub rear_design: Option<PathBuf>,
    /// Output folder [default: results/<scenario name>]; replaced as a
    /// whole on success (no speed folder of an earlier run is kept).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

pub fn run(args: RunArgs) -> anyhow::Result<()> {
    super::input_file(&args.scenario)?;
    for design in [&args.front_design, &args.rear_design]
        .into_iter()
        .flatten()
    {
        super::input_file(design)?;
    }
    let scenario = load(&args)?;
    let out = OutDir::direct(args.out.clone().unwrap_or_else(|| default_out(&scenario)));
    run_loaded(&scenario, &args.scenario, &out, args.quiet).map(|_| ())
}

/// Loads the scenario `args` names, with its design options.
fn load(args: &RunArgs) -> anyhow::Result<RideSetup> {
    let overrides = DesignOverrides {
        front: args.front_design.clone(),
        rear: args.rear_design.clone(),
    };
    Ok(load_scenario_with(&args.scenario, &overrides)?)
}

/// The output folder without `--out`: results/<scenario name>.
fn default_out(scenario: &RideSetup) -> PathBuf {
    PathBuf::from("results").join(&scenario.name)
}

/// Runs a scenario already loaded from `file` into `out` and prints its
/// summary (its warning, if any, on stderr); returns the outcome, its
/// files named as shown (for commands that compare runs).
pub fn run_loaded(
    scenario: &RideSetup,
    file: &Path,
    out: &OutDir,
    quiet: bool,
) -> anyhow::Result<ScenarioOutcome> {
    for w in scenario.warnings() {
        eprintln!("warning: {}: {w}", file.display());
    }
    let progress = TerminalProgress::new(quiet);
    let mut outcome = run_scenario(scenario, &out.path, &progress)
        .with_context(|| format!("running {}", file.display()))?;
    outcome.rebase(&out.path, &out.shown);
    print!("{}", run_table(scenario, &outcome));
    if let Some(w) = run_warning(scenario, &outcome) {
        super::warn(&w);
    }
    Ok(outcome)
}
