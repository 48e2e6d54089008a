//! `ridesim optimize DESIGN [--config FILE] [--seed N] [--population N]
//! [--generations N] [--method ga|nsga2] [--pick INDEX] [--out DIR]`: the
//! paper's GA (or NSGA-II) over hardpoint coordinates, with the optimized
//! design file, convergence history, archive, comparison and Pareto plots.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::Context;
use clap::Args;

use ridesim::config::design::{design_to_toml, load_design};
use ridesim::config::optimize::load_study_config;
use ridesim::io::{record_inputs, Provenance};
use ridesim::kinematics::{BumpSweep, Design, Linkage, SweepRange};
use ridesim::optimize::config::{StudyConfig, StudyOverrides};
use ridesim::optimize::settings::Method;
use ridesim::optimize::suspension::{coordinate, optimize_design, StudyError};
use ridesim::report::optimize::{
    listed_files, method_label, outputs, summary, OptimizeReport, ShownDesign,
};
use ridesim::report::output::{write_folder, Output};
use ridesim::report::ride_check::{ride_check, ride_check_table, ride_check_text};

use super::{OutDir, TerminalProgress};

#[derive(Args, Debug, Clone)]
pub struct OptimizeArgs {
    /// Design file to start from (TOML, scenarios/designs/*.toml).
    pub design: PathBuf,
    /// Study configuration (variables, bounds, bits, objectives, sweeps, GA
    /// settings); default: the paper's setup (scenarios/optimize-paper.toml).
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Random seed (overrides the config).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Population size (overrides the config).
    #[arg(long)]
    pub population: Option<usize>,
    /// Generations, the initial one included (overrides the config).
    #[arg(long)]
    pub generations: Option<usize>,
    /// Search method: ga (the paper's) or nsga2.
    #[arg(long)]
    pub method: Option<String>,
    /// NSGA-II: index into pareto.csv of the design written to optimized.toml.
    #[arg(long)]
    pub pick: Option<usize>,
    /// Output folder; default results/optimize/<design name>; replaced as
    /// a whole on success (no file of an earlier run is kept).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

fn bump_of(design: &Design, bump: &SweepRange) -> anyhow::Result<BumpSweep> {
    let sweep = Linkage::new(design)
        .and_then(|l| l.bump_sweep(bump))
        .with_context(|| format!("design `{}`", design.name))?;
    Ok(sweep)
}

/// A study error as the user reads it ([`StudyError::message`]), the design
/// named by its file (`design_file`), not by its `name` key.
pub(crate) fn study_error(
    config: Option<&Path>,
    design_file: &Path,
    design: &Design,
    e: StudyError,
) -> anyhow::Error {
    anyhow::anyhow!("{}", e.message_naming(config, design_file, &design.name))
}

/// Notes, on stderr, each variable whose bounds leave out the design's
/// own value (the original is then not in the search space).
fn note_bounds_without_the_design(design: &Design, config: &StudyConfig, file: &str) {
    for (i, v) in config.variables.iter().enumerate() {
        if let Some(value) = coordinate(design, v) {
            let (lo, hi) = v.bounds(value);
            if !(lo..=hi).contains(&value) {
                eprintln!(
                    "note: {file}: variables[{i}] ({}): bounds {lo}..{hi} mm do not contain the design's value {value} mm; the original design is outside the search space",
                    v.name()
                );
            }
        }
    }
}

/// The variables (name, "lower"/"upper", the bound in mm) at which the
/// optimized design sits on a bound of the search space: within half a
/// step of the eq. (5) grid, (max - min) / (2^bits - 1) / 2.
pub(crate) fn variables_on_bounds(
    original: &Design,
    optimized: &Design,
    config: &StudyConfig,
) -> Vec<(String, &'static str, f64)> {
    let mut out = Vec::new();
    for v in &config.variables {
        let (Some(start), Some(value)) = (coordinate(original, v), coordinate(optimized, v)) else {
            continue;
        };
        let (lo, hi) = v.bounds(start);
        let half_step = (hi - lo) / ((2f64.powi(v.bits as i32) - 1.0).max(1.0)) / 2.0;
        if (value - lo).abs() <= half_step {
            out.push((v.name(), "lower", lo));
        } else if (hi - value).abs() <= half_step {
            out.push((v.name(), "upper", hi));
        }
    }
    out
}

pub fn run(args: OptimizeArgs) -> anyhow::Result<()> {
    let (loaded, inputs) = record_inputs(|| -> anyhow::Result<_> {
        let design = load_design(&args.design)?;
        let config = match &args.config {
            Some(p) => load_study_config(p)?,
            None => StudyConfig::paper(),
        };
        Ok((design, config))
    });
    let (design, mut config) = loaded?;
    config
        .apply(
            &StudyOverrides {
                seed: args.seed,
                population: args.population,
                generations: args.generations,
                method: args.method.clone(),
                pick: args.pick,
            },
            args.config.as_deref(),
        )
        .map_err(anyhow::Error::msg)?;
    let out = OutDir::direct(
        args.out
            .clone()
            .unwrap_or_else(|| PathBuf::from("results/optimize").join(&design.name)),
    );
    let provenance = super::provenance("optimize", inputs);
    super::prepare_output(&out.path, &provenance)?;
    run_loaded(&design, &config, &[], &args, &out, &provenance)
}

/// The name of the design the built-in configuration's reference
/// (paper-optimized, the paper's Table 3) is the optimization of.
const PAPER_ORIGINAL: &str = "paper-original";

/// The configuration's reference designs that apply to `design`: those
/// present are loaded (and must be valid), the others noted on stderr. A
/// reference at the path of one of `loaded` is taken from there instead
/// of read again. A reference for the other axle, the design itself, or
/// (with the built-in configuration, `default_config`) the paper's
/// optimized design for any design but the paper's original is noted and
/// not drawn.
fn load_references(
    config: &StudyConfig,
    loaded: &[(&Path, &Design)],
    design: &Design,
    default_config: bool,
) -> anyhow::Result<Vec<Design>> {
    let mut references = Vec::new();
    for p in &config.reference_designs {
        if default_config && design.name != PAPER_ORIGINAL {
            eprintln!(
                "note: reference design {} not drawn: the built-in configuration's reference is the paper's optimization of {PAPER_ORIGINAL}, not of {}",
                p.display(),
                design.name
            );
            continue;
        }
        let reference = if let Some((_, d)) = loaded.iter().find(|(path, _)| *path == p.as_path()) {
            (*d).clone()
        } else if p.exists() {
            load_design(p)?
        } else {
            eprintln!(
                "note: reference design {} not found; not drawn",
                p.display()
            );
            continue;
        };
        if reference.axle != design.axle {
            eprintln!(
                "note: reference design {} not drawn: it is a {} design and {} a {} one",
                p.display(),
                reference.axle.name(),
                design.name,
                design.axle.name()
            );
        } else if reference.name == design.name {
            eprintln!(
                "note: reference design {} not drawn: it is the design being optimized",
                p.display()
            );
        } else {
            references.push(reference);
        }
    }
    Ok(references)
}

/// [`run`] on a design and a configuration (with `args`' overrides
/// applied) already loaded, written to `out` with the record `provenance`
/// (plus the files this reads: reference designs, the ride check's
/// scenario); reference designs found in `loaded` are not read again.
pub fn run_loaded(
    design: &Design,
    config: &StudyConfig,
    loaded: &[(&Path, &Design)],
    args: &OptimizeArgs,
    out: &OutDir,
    provenance: &Provenance,
) -> anyhow::Result<()> {
    let mut provenance = provenance.clone();
    let (references, inputs) =
        record_inputs(|| load_references(config, loaded, design, args.config.is_none()));
    let references = references?;
    provenance.add_inputs(inputs);

    let progress = TerminalProgress::new(args.quiet);
    let started = Instant::now();
    note_bounds_without_the_design(
        design,
        config,
        &args
            .config
            .as_ref()
            .map_or("default config".to_string(), |p| p.display().to_string()),
    );
    let o = optimize_design(design, config, &progress)
        .map_err(|e| study_error(args.config.as_deref(), &args.design, design, e))?;
    let elapsed_s = started.elapsed().as_secs_f64();
    let method = config.settings.method;
    // With [ride]: the prediction checked against nonlinear runs of the
    // original and the optimized design (ride_check.csv).
    let checked = match &config.ride {
        Some(ride) => {
            let (base, inputs) =
                record_inputs(|| ridesim::config::scenario::load_scenario(&ride.scenario_file));
            let base = base?;
            provenance.add_inputs(inputs);
            let ctx = &ride.context;
            let nodes = ctx.quadrature();
            let original_ride = ctx.evaluate(design, &nodes)?;
            let optimized_ride = ctx.evaluate(&o.design, &nodes)?;
            Some(ride_check(
                &base,
                &[
                    ("original", design, &original_ride),
                    ("optimized", &o.design, &optimized_ride),
                ],
                &progress,
            )?)
        }
        None => None,
    };

    // Everything computed before anything is written.
    let mut shown = vec![ShownDesign {
        label: format!("{} (original)", design.name),
        sweep: bump_of(design, &config.bump)?,
    }];
    for r in &references {
        shown.push(ShownDesign {
            label: r.name.clone(),
            sweep: bump_of(r, &config.bump)?,
        });
    }
    shown.push(ShownDesign {
        label: format!("{} ({})", o.design.name, method_label(method)),
        sweep: bump_of(&o.design, &config.bump)?,
    });
    // The same designs through `ridesim compare`: compare/compare.csv with
    // every quantity's static value, min, max and range, and its own plots.
    let mut designs = vec![(args.design.display().to_string(), design.clone())];
    designs.extend(references.iter().map(|r| (r.name.clone(), r.clone())));
    designs.push(("optimized.toml".to_string(), o.design.clone()));
    let solved =
        super::kinematics::solve_designs(&designs, &config.bump, &ridesim::progress::NoProgress)?;
    let front_sweeps = match method {
        Method::Nsga2 => o
            .run
            .front
            .iter()
            .map(|m| bump_of(&o.problem.design_at(&m.x), &config.bump))
            .collect::<anyhow::Result<Vec<_>>>()?,
        Method::Ga => Vec::new(),
    };
    let report = OptimizeReport {
        config,
        optimized: &o,
        original_name: &design.name,
        shown: &shown,
        compared: &super::kinematics::compared(&solved),
        front_sweeps: &front_sweeps,
        optimized_toml: design_to_toml(&o.design),
        elapsed_s,
    };
    let mut files = outputs(&report);
    if let Some(rows) = &checked {
        files.push(Output::table("ride_check.csv", ride_check_table(rows)));
    }
    write_folder(&out.path, &files, &provenance)?;

    let (text, summary_objective) = summary(&report);
    print!("{text}");
    if let Some(rows) = &checked {
        print!("\n{}", ride_check_text(rows));
    }
    if summary_objective >= 1.0 {
        super::warn(&format!(
            "the written design's summary objective {summary_objective:.4} is not better than the original's (1): try more generations or a larger population"
        ));
    }
    let on_bounds = variables_on_bounds(design, &o.design, config);
    if !on_bounds.is_empty() {
        let list: Vec<String> = on_bounds
            .iter()
            .map(|(name, side, mm)| format!("{name} at its {side} bound {mm} mm"))
            .collect();
        super::warn(&format!(
            "{}: the optimized design lies on the bounds of {} of {} variables ({}): the best design may lie outside the search space; widen those bounds (min_mm, max_mm or half_width_mm)",
            out.shown.join("optimized.toml").display(),
            on_bounds.len(),
            config.variables.len(),
            list.join(", ")
        ));
    }
    for f in listed_files(method) {
        println!("wrote {}", out.shown.join(f).display());
    }
    if checked.is_some() {
        println!("wrote {}", out.shown.join("ride_check.csv").display());
    }
    Ok(())
}
