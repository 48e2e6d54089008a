//! `ridesim sensitivity DESIGN [--config FILE] [--out DIR]`: the paper's
//! Table 2 for any design: sensitivity.csv, a printed table and heat maps.

use std::path::PathBuf;

use clap::Args;

use ridesim::config::design::load_design;
use ridesim::config::optimize::load_study_config;
use ridesim::io::{record_inputs, Provenance};
use ridesim::kinematics::Design;
use ridesim::optimize::config::StudyConfig;
use ridesim::optimize::sensitivity::sensitivity;
use ridesim::report::output::write_folder;
use ridesim::report::sensitivity::{outputs, summary};

use super::{OutDir, TerminalProgress};

#[derive(Args, Debug, Clone)]
pub struct SensitivityArgs {
    /// Design file (TOML, scenarios/designs/*.toml).
    pub design: PathBuf,
    /// Study configuration (variables, responses, bump sweep, step);
    /// default: the paper's ten variables and eight responses.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Output folder; default results/sensitivity/<design name>; replaced
    /// as a whole on success.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

pub fn run(args: SensitivityArgs) -> anyhow::Result<()> {
    let (loaded, inputs) = record_inputs(|| -> anyhow::Result<_> {
        let design = load_design(&args.design)?;
        let config = match &args.config {
            Some(p) => load_study_config(p)?,
            None => StudyConfig::paper(),
        };
        Ok((design, config))
    });
    let (design, config) = loaded?;
    let out = OutDir::direct(
        args.out
            .clone()
            .unwrap_or_else(|| PathBuf::from("results/sensitivity").join(&design.name)),
    );
    let provenance = super::provenance("sensitivity", inputs);
    super::prepare_output(&out.path, &provenance)?;
    run_loaded(&design, &config, &args, &out, &provenance)
}

/// [`run`] on a design and configuration already loaded from the files
/// `args` names, written to `out` with the record `provenance`.
pub fn run_loaded(
    design: &Design,
    config: &StudyConfig,
    args: &SensitivityArgs,
    out: &OutDir,
    provenance: &Provenance,
) -> anyhow::Result<()> {
    let progress = TerminalProgress::new(args.quiet);
    let t = sensitivity(
        design,
        &config.variables,
        &config.sensitivity_responses,
        &config.bump,
        config.sensitivity_step_mm,
        &progress,
    )
    .map_err(|e| super::optimize::study_error(args.config.as_deref(), &args.design, design, e))?;
    write_folder(&out.path, &outputs(&design.name, &t), provenance)?;
    print!("{}", summary(&design.name, &config.bump, &t, &out.shown));
    Ok(())
}
