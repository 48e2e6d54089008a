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
use ridesim::kinematics::roll::default_roll;
use ridesim::kinematics::{BumpSweep, Design, ForcePath, Summary, SweepRange, VehicleInputs};
use ridesim::progress::Progress;
use ridesim::report::kinematics::{
    comparison_outputs, comparison_summary, design_sweeps, outputs, pose_label, pose_travels,
    solve_bump, summary, Compared, DesignKinematics,
};
use ridesim::report::output::write_folder;
use ridesim::report::summary::design_summary;

use super::OutDir;

fn parse_range(text: &str) -> Result<SweepRange, String> {
    text.parse::<SweepRange>().map_err(|e| e.to_string())
}

fn parse_roll(text: &str) -> Result<SweepRange, String> {
    text.parse::<SweepRange>()
        .map_err(|e| e.to_string().replace(" mm", " deg"))
}

fn parse_path(text: &str) -> Result<ForcePath, String> {
    ForcePath::from_name(text)
        .ok_or_else(|| format!("{text:?}: expected \"outboard\" or \"inboard\""))
}

/// The summary's vehicle inputs as flags (CONVENTIONS §11); each given
/// one overrides the design file's `[vehicle]` key of the same name.
#[derive(Args, Debug, Clone, Default)]
pub struct VehicleFlags {
    /// Wheelbase L, mm.
    #[arg(long, alias = "wheelbase_mm", value_name = "MM")]
    pub wheelbase_mm: Option<f64>,
    /// CG height above the design ground, mm.
    #[arg(long, alias = "cg_height_mm", value_name = "MM")]
    pub cg_height_mm: Option<f64>,
    /// Front share of the braking force, 0..1.
    #[arg(long, alias = "brake_front_fraction", value_name = "FRACTION")]
    pub brake_front_fraction: Option<f64>,
    /// Front share of the drive force, 0..1.
    #[arg(long, alias = "drive_front_fraction", value_name = "FRACTION")]
    pub drive_front_fraction: Option<f64>,
    /// Where the brakes act: outboard (at the contact point) | inboard.
    #[arg(long, value_parser = parse_path, value_name = "outboard|inboard")]
    pub brakes: Option<ForcePath>,
    /// Where the drive acts: inboard (half-shafts) | outboard (hub motors).
    #[arg(long, value_parser = parse_path, value_name = "inboard|outboard")]
    pub drive: Option<ForcePath>,
    /// Rack travel per pinion revolution, mm.
    #[arg(long, alias = "rack_mm_per_rev", value_name = "MM")]
    pub rack_mm_per_rev: Option<f64>,
    /// Rack travel at full lock, mm.
    #[arg(long, alias = "rack_lock_mm", value_name = "MM")]
    pub rack_lock_mm: Option<f64>,
}

impl VehicleFlags {
    /// The flags as inputs (`None` where not given).
    pub fn inputs(&self) -> VehicleInputs {
        VehicleInputs {
            wheelbase_mm: self.wheelbase_mm,
            cg_height_mm: self.cg_height_mm,
            brake_front_fraction: self.brake_front_fraction,
            drive_front_fraction: self.drive_front_fraction,
            brakes: self.brakes,
            drive: self.drive,
            rack_mm_per_rev: self.rack_mm_per_rev,
            rack_lock_mm: self.rack_lock_mm,
        }
    }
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
    /// Roll sweep MIN:MAX:STEP, deg (+ right side down) about the design
    /// roll centre [default: -3:3:0.5].
    #[arg(long, value_name = "MIN:MAX:STEP",
          value_parser = parse_roll, allow_hyphen_values = true)]
    pub roll: Option<SweepRange>,
    /// The summary's vehicle inputs (over the design file's [vehicle]).
    #[command(flatten)]
    pub vehicle: VehicleFlags,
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
    /// Its suspension summary with its own `[vehicle]` inputs.
    summary: Summary,
}

fn solve_design(design: Design, origin: String, range: &SweepRange) -> anyhow::Result<Solved> {
    let (linkage, bump) = solve_bump(&design, &origin, range)?;
    let summary = linkage
        .summary(&design.vehicle)
        .with_context(|| format!("{origin}: suspension summary"))?;
    Ok(Solved {
        origin,
        design,
        bump,
        summary,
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
    // The flags over the file's [vehicle], checked by their flag names.
    let inputs = design.vehicle.overridden_by(&args.vehicle.inputs());
    args.vehicle
        .inputs()
        .validate()
        .map_err(|e| anyhow::anyhow!("--{}", e.to_string().replace('_', "-")))?;
    let roll_range = args.roll.unwrap_or_else(default_roll);
    let design_summary = design_summary(
        linkage,
        &inputs,
        &args.bump,
        steer.as_ref().map(|_| &steer_range),
        &roll_range,
    )
    .with_context(|| format!("{file}: suspension summary"))?;
    let report = DesignKinematics {
        design,
        hardpoints: linkage.hardpoints(),
        bump_range: &args.bump,
        bump: &sweeps.bump,
        steer_range: &steer_range,
        steer: steer.as_ref(),
        poses: &poses,
        summary: Some(&design_summary),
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
            summary: Some(&s.summary),
        })
        .collect()
}
