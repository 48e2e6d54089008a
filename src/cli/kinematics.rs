//! `ridesim kinematics` and `ridesim compare`: bump and steer sweeps of
//! design files, written as CSV and PNG, summarized as tables.
//!
//! Everything is computed before the first file is written, and the
//! folder is built beside its destination and swapped in on success, so a
//! design that fails part-way leaves no output behind.

use std::path::PathBuf;

use anyhow::Context;
use clap::Args;

use ridesim::config::design::load_design;
use ridesim::io::{record_inputs, Provenance};
use ridesim::kinematics::{BumpSweep, Design, SweepRange};
use ridesim::progress::Progress;
use ridesim::report::kinematics::{
    comparison_outputs, comparison_summary, design_sweeps, outputs, pose_label, pose_travels,
    solve_bump, summary, Compared, DesignKinematics,
};
use ridesim::report::output::write_folder;

use super::OutDir;

fn parse_range(text: &str) -> Result<SweepRange, String> {
    text.parse::<SweepRange>().map_err(|e| e.to_string())
}

/// Arguments of `ridesim kinematics`.
#[derive(Args, Debug, Clone)]
pub struct KinematicsArgs {
    /// Design file (TOML, e.g. scenarios/designs/paper-original.toml).
    pub design: PathBuf,
    /// Bump travel sweep MIN:MAX:STEP, mm at the contact point (+ = bump).
    #[arg(long, default_value = "-30:30:1", value_name = "MIN:MAX:STEP",
          value_parser = parse_range, allow_hyphen_values = true)]
    pub bump: SweepRange,
    /// Rack travel sweep MIN:MAX:STEP, mm (+ = inner tie-rod points toward
    /// +y); front designs only [default: -30:30:2.5].
    #[arg(long, value_name = "MIN:MAX:STEP",
          value_parser = parse_range, allow_hyphen_values = true)]
    pub steer: Option<SweepRange>,
    /// Output folder [default: results/kinematics/<design name>]; replaced
    /// as a whole on success.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// No progress bar (kinematics draws none; taken as every command takes it).
    #[arg(long)]
    pub quiet: bool,
}

/// Arguments of `ridesim compare`.
#[derive(Args, Debug, Clone)]
pub struct CompareArgs {
    /// Two or more design files.
    #[arg(required = true, num_args = 2..)]
    pub designs: Vec<PathBuf>,
    /// Bump travel sweep MIN:MAX:STEP, mm.
    #[arg(long, default_value = "-30:30:1", value_name = "MIN:MAX:STEP",
          value_parser = parse_range, allow_hyphen_values = true)]
    pub bump: SweepRange,
    /// Output folder; replaced as a whole on success.
    #[arg(long, default_value = "results/compare")]
    pub out: PathBuf,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// A design (from a file or from memory) and its solved bump sweep.
pub(crate) struct Solved {
    /// The file it came from, or the design's name.
    origin: String,
    design: Design,
    bump: BumpSweep,
}

fn solve_design(design: Design, origin: String, range: &SweepRange) -> anyhow::Result<Solved> {
    let (_, bump) = solve_bump(&design, &origin, range)?;
    Ok(Solved {
        origin,
        design,
        bump,
    })
}

/// Prints a report to stdout; a closed pipe (e.g. `| head`) is not an error.
fn emit(text: &str) -> anyhow::Result<()> {
    use std::io::Write;
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|_| stdout.flush())
    {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(e.into()),
        _ => Ok(()),
    }
}

/// `ridesim kinematics DESIGN`: bump.csv, steer.csv, PNGs and a table.
pub fn run(args: KinematicsArgs) -> anyhow::Result<()> {
    let (design, inputs) = record_inputs(|| load_design(&args.design));
    let design = design?;
    let out = OutDir::direct(
        args.out
            .clone()
            .unwrap_or_else(|| PathBuf::from("results/kinematics").join(&design.name)),
    );
    let provenance = super::provenance("kinematics", inputs);
    super::prepare_output(&out.path, &provenance)?;
    run_loaded(&design, &args, &out, &provenance)
}

/// [`run`] on a design already loaded from `args.design`, written to `out`
/// with the record `provenance`.
pub fn run_loaded(
    design: &Design,
    args: &KinematicsArgs,
    out: &OutDir,
    provenance: &Provenance,
) -> anyhow::Result<()> {
    let file = args.design.display().to_string();
    let sweeps = design_sweeps(design, &file, &args.bump, args.steer.as_ref())?;
    let linkage = &sweeps.linkage;
    let (steer_range, steer) = (sweeps.steer_range, sweeps.steer);
    let pose_at = |t: f64| -> anyhow::Result<_> {
        let s = linkage
            .solve(t, 0.0)
            .with_context(|| format!("{file}: pose at travel {t} mm"))?;
        Ok(linkage.pose(&s))
    };
    let mut poses = vec![("design".to_string(), linkage.pose(&linkage.design_state()))];
    for t in pose_travels(&args.bump.values()) {
        poses.push((pose_label(t), pose_at(t)?));
    }
    let report = DesignKinematics {
        design,
        hardpoints: linkage.hardpoints(),
        bump_range: &args.bump,
        bump: &sweeps.bump,
        steer_range: &steer_range,
        steer: steer.as_ref(),
        poses: &poses,
    };
    // Everything is computed; now write.
    write_folder(&out.path, &outputs(&report), provenance)?;
    emit(&summary(&report, &out.shown))
}

/// `ridesim compare DESIGN DESIGN...`: overlaid camber and toe curves
/// (the paper's Figs. 9-10), compare.csv and ranges side by side.
pub fn run_compare(args: CompareArgs) -> anyhow::Result<()> {
    let (designs, inputs) = record_inputs(|| {
        args.designs
            .iter()
            .map(|path| Ok((path.display().to_string(), load_design(path)?)))
            .collect::<anyhow::Result<Vec<_>>>()
    });
    let designs = designs?;
    let provenance = super::provenance("compare", inputs);
    super::prepare_output(&args.out, &provenance)?;
    run_compare_loaded(
        &designs,
        &args,
        &OutDir::direct(args.out.clone()),
        &provenance,
    )
}

/// [`run_compare`] on designs already loaded, each with its file name,
/// written to `out` with the record `provenance`.
pub fn run_compare_loaded(
    designs: &[(String, Design)],
    args: &CompareArgs,
    out: &OutDir,
    provenance: &Provenance,
) -> anyhow::Result<()> {
    let progress = super::TerminalProgress::new(args.quiet);
    let solved = solve_designs(designs, &args.bump, &progress)?;
    let compared = compared(&solved);
    write_folder(&out.path, &comparison_outputs(&compared), provenance)?;
    emit(&comparison_summary(&compared, &args.bump, &out.shown))
}

/// Solves designs held in memory over the bump sweep `bump`, each with its
/// origin (a file name or a label, used in messages; e.g. an optimizer's
/// original, reference and optimized designs), for a comparison.
pub(crate) fn solve_designs(
    designs: &[(String, Design)],
    bump: &SweepRange,
    progress: &dyn Progress,
) -> anyhow::Result<Vec<Solved>> {
    progress.start(designs.len() as u64, "solving designs");
    let mut solved = Vec::with_capacity(designs.len());
    for (origin, design) in designs {
        solved.push(solve_design(design.clone(), origin.clone(), bump)?);
        progress.advance(1);
    }
    progress.finish();
    Ok(solved)
}

/// The solved designs as the comparison report takes them.
pub(crate) fn compared(solved: &[Solved]) -> Vec<Compared<'_>> {
    solved
        .iter()
        .map(|s| Compared {
            name: &s.design.name,
            origin: &s.origin,
            bump: &s.bump,
        })
        .collect()
}
