//! `ridesim run [SCENARIO] [--front-design FILE]... [--rear-design FILE]...
//! [--out DIR] [--quiet]`: simulates a ride scenario at each of its speeds
//! and writes time histories, FRFs, PNGs and a summary (docs/ride.md). The
//! design options replace the design of a design-coupled axle, so one
//! scenario compares designs: with two or more designs on an axle the
//! scenario runs once per design into DIR/<design name>/ and the designs'
//! ride is compared in DIR (compare.csv, compare_delta.csv, compare.png).

use std::path::{Path, PathBuf};

use anyhow::Context;
use clap::Args;
use ridesim::config::scenario::{load_scenario_with, DesignOverrides};
use ridesim::io::{record_inputs, Provenance, StagedDir};
use ridesim::kinematics::Axle;
use ridesim::report::ride::text::{run_table, run_warning, static_equilibrium_text};
use ridesim::report::study::{design_comparison_text, write_design_comparison};
use ridesim::report::{run_scenario, ScenarioOutcome};
use ridesim::simulate::{DynamicsKind, RideSetup};

use super::{OutDir, TerminalProgress};

/// Arguments of `ridesim run`.
///
/// A nonlinear scenario (`dynamics = "nonlinear"`) prints its static
/// equilibrium (per axle: the static travel from the design position, the
/// spring force, the tyre load) after the header lines. With two or more
/// `--front-design` (or `--rear-design`) files the scenario runs once per
/// design into DIR/<design name>/, and DIR gets the comparison
/// (compare.csv, compare_delta.csv, compare.png; DIR is --out or
/// results/<scenario name>); the designs' names must differ, and DIR is
/// replaced as a whole only once every design has run.
#[derive(Debug, Clone, Args)]
#[command(
    after_help = "A nonlinear scenario (dynamics = \"nonlinear\") prints its static equilibrium \
(per axle: static travel from the design position, spring force, tyre load) before the table.\n\
With two or more --front-design (or --rear-design) files the scenario runs once per design into \
DIR/<design name>/ and DIR gets compare.csv, compare_delta.csv and compare.png (DIR: --out or \
results/<scenario name>); the designs' names must differ, and DIR is replaced only once every \
design has run.\n\
Example: ridesim run scenarios/paper-coil-nonlinear.toml --front-design \
scenarios/designs/paper-original.toml --front-design scenarios/designs/paper-optimized.toml \
--out results/paper-coil-designs"
)]
pub struct RunArgs {
    /// Scenario file (TOML).
    #[arg(default_value = "scenarios/paper.toml")]
    pub scenario: PathBuf,
    /// Design file for the front axle (the quarter car's axle), replacing
    /// the scenario's `design`; only for a design-coupled axle. Repeat it
    /// to run and compare several designs: each runs into
    /// DIR/<design name>/, and DIR gets compare.csv, compare_delta.csv and
    /// compare.png.
    #[arg(long, value_name = "FILE")]
    pub front_design: Vec<PathBuf>,
    /// Design file for the rear axle, replacing the scenario's `design`;
    /// only for a design-coupled axle. Repeat it to compare designs, as
    /// --front-design (designs are compared on one axle at a time).
    #[arg(long, value_name = "FILE")]
    pub rear_design: Vec<PathBuf>,
    /// Output folder [default: results/<scenario name>]; replaced as a
    /// whole on success (no speed or design folder of an earlier run is
    /// kept).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

pub fn run(args: RunArgs) -> anyhow::Result<()> {
    let (front, rear) = (args.front_design.len(), args.rear_design.len());
    if front > 1 && rear > 1 {
        anyhow::bail!(
            "--front-design and --rear-design: designs are compared on one axle at a time ({front} front and {rear} rear designs given); give several designs for one axle and at most one for the other"
        );
    }
    if front <= 1 && rear <= 1 {
        let overrides = DesignOverrides {
            front: args.front_design.first().cloned(),
            rear: args.rear_design.first().cloned(),
        };
        let (scenario, inputs) = record_inputs(|| load_scenario_with(&args.scenario, &overrides));
        let scenario = scenario?;
        let out = OutDir::direct(args.out.clone().unwrap_or_else(|| default_out(&scenario)));
        let provenance = super::provenance("run", inputs);
        super::prepare_output(&out.path, &provenance)?;
        run_loaded(&scenario, &args.scenario, &out, args.quiet, &provenance)?;
        println!("wrote {}", out.shown.display());
        return Ok(());
    }
    let axle = if front > 1 { Axle::Front } else { Axle::Rear };
    let (runs, inputs) = record_inputs(|| load_designs(&args, axle));
    let runs = runs?;
    let dir = args.out.clone().unwrap_or_else(|| default_out(&runs[0].1));
    let provenance = super::provenance("run", inputs);
    super::prepare_output(&dir, &provenance)?;
    run_designs(&runs, &args.scenario, &dir, args.quiet, &provenance)?;
    println!("wrote {}", dir.display());
    Ok(())
}

/// The scenario once per design given for `axle` (the other axle's one
/// design, if given, in each), labelled with the design's name; two
/// designs of one name are refused before anything runs (each names its
/// output folder).
fn load_designs(args: &RunArgs, axle: Axle) -> anyhow::Result<Vec<(String, RideSetup)>> {
    let option = format!("--{}-design", axle.name());
    let (many, other) = match axle {
        Axle::Front => (&args.front_design, args.rear_design.first()),
        Axle::Rear => (&args.rear_design, args.front_design.first()),
    };
    let mut runs: Vec<(String, RideSetup, &PathBuf)> = Vec::new();
    for design in many {
        let overrides = match axle {
            Axle::Front => DesignOverrides {
                front: Some(design.clone()),
                rear: other.cloned(),
            },
            Axle::Rear => DesignOverrides {
                front: other.cloned(),
                rear: Some(design.clone()),
            },
        };
        let setup = load_scenario_with(&args.scenario, &overrides)?;
        let name = setup
            .axle_design(axle)
            .map(|d| d.design_name.clone())
            .with_context(|| {
                format!(
                    "{}: {option} = {:?}: the {} axle takes no design",
                    args.scenario.display(),
                    design.display().to_string(),
                    axle.name()
                )
            })?;
        if let Some((_, _, first)) = runs.iter().find(|(n, _, _)| *n == name) {
            anyhow::bail!(
                "{}: {option} = {:?}: two designs named {name:?} ({} and {}): each design runs into <out>/<design name>/, so the designs' names (their `name` keys) must differ",
                args.scenario.display(),
                design.display().to_string(),
                first.display(),
                design.display()
            );
        }
        runs.push((name, setup, design));
    }
    Ok(runs.into_iter().map(|(n, s, _)| (n, s)).collect())
}

/// Runs each (design name, setup) of `runs` into `dir`/<design name>/ and
/// writes their comparison in `dir`: the whole folder built beside `dir`
/// and swapped in only once every run has succeeded, so a failure leaves
/// the previous `dir` as it was and nothing new.
fn run_designs(
    runs: &[(String, RideSetup)],
    file: &Path,
    dir: &Path,
    quiet: bool,
    provenance: &Provenance,
) -> anyhow::Result<()> {
    let staged = StagedDir::beside(dir, provenance)?;
    let tree = OutDir {
        path: staged.path().to_path_buf(),
        shown: dir.to_path_buf(),
    };
    let steps = (|| -> anyhow::Result<()> {
        let mut outcomes = Vec::new();
        for (name, setup) in runs {
            outcomes.push((
                name.clone(),
                run_loaded(setup, file, &tree.join(name), quiet, provenance)?,
            ));
            println!();
        }
        let labelled: Vec<(String, &ScenarioOutcome)> =
            outcomes.iter().map(|(n, o)| (n.clone(), o)).collect();
        let files = write_design_comparison(&tree.path, &labelled)?;
        print!("{}", design_comparison_text(&labelled));
        for f in files {
            println!("wrote {}", tree.show(&f).display());
        }
        Ok(())
    })();
    // Errors name the staging folder; the user named `dir`.
    if let Err(e) = steps {
        let stage = staged.path().display().to_string();
        anyhow::bail!(
            "{}",
            format!("{e:#}").replace(&stage, &dir.display().to_string())
        );
    }
    staged.commit()?;
    Ok(())
}

/// The output folder without `--out`: results/<scenario name>.
fn default_out(scenario: &RideSetup) -> PathBuf {
    PathBuf::from("results").join(&scenario.name)
}

/// Runs a scenario already loaded from `file` into `out` and prints its
/// summary (its warnings on stderr): the header lines, a nonlinear run's
/// static equilibrium (before the first step), then the table once every
/// speed has run. Returns the outcome, its files named as shown (for
/// commands that compare runs). The folder's record is `provenance`.
pub fn run_loaded(
    scenario: &RideSetup,
    file: &Path,
    out: &OutDir,
    quiet: bool,
    provenance: &Provenance,
) -> anyhow::Result<ScenarioOutcome> {
    for w in scenario
        .warnings()
        .into_iter()
        .chain(nonlinear_only_warnings(scenario))
    {
        eprintln!("warning: {}: {w}", file.display());
    }
    // The header lines are those of the table of a run with no speed yet.
    let before = ScenarioOutcome {
        out_dir: out.shown.clone(),
        speeds: Vec::new(),
        files: Vec::new(),
    };
    let header = run_table(scenario, &before);
    let (header, _) = split_header(&header);
    print!("{header}");
    if let Some(text) = static_equilibrium_text(scenario) {
        print!("{text}");
    }
    let progress = TerminalProgress::new(quiet);
    let mut outcome = run_scenario(scenario, &out.path, &progress, provenance)
        .with_context(|| format!("running {}", file.display()))?;
    outcome.rebase(&out.path, &out.shown);
    let table = run_table(scenario, &outcome);
    print!("{}", split_header(&table).1);
    if let Some(w) = run_warning(scenario, &outcome) {
        // Which design(s) the run drove: in a comparison of designs the
        // note would otherwise read the same for every design.
        let designs: Vec<String> = [Axle::Front, Axle::Rear]
            .iter()
            .filter_map(|&a| {
                scenario
                    .axle_design(a)
                    .map(|d| format!("{} design {}", a.name(), d.design_name))
            })
            .collect();
        let prefix = format!("{}: ", scenario.name);
        let w = match w.strip_prefix(&prefix) {
            Some(rest) if !designs.is_empty() => {
                format!("{} ({}): {rest}", scenario.name, designs.join(", "))
            }
            _ => w,
        };
        // A nonlinear run simulates the lift-off: information, not a warning.
        if scenario.dynamics == DynamicsKind::Nonlinear {
            eprintln!("note: {w}");
        } else {
            super::warn(&w);
        }
    }
    Ok(outcome)
}

/// [`run_table`]'s text split before its column heading (`speed  tau
/// ...`): the header lines (the run, the axles' designs), then the table.
fn split_header(table: &str) -> (&str, &str) {
    let mut at = 0;
    for line in table.split_inclusive('\n') {
        if line.trim_start().starts_with("speed ") {
            break;
        }
        at += line.len();
    }
    table.split_at(at)
}

/// A linear run's design-coupled axle that gives keys only the nonlinear
/// run uses (CONVENTIONS §7): the spring's free length and the stops act
/// only with `dynamics = "nonlinear"`, and a damper curve enters the
/// linear run only through its slope at rest. One sentence each.
pub fn nonlinear_only_warnings(scenario: &RideSetup) -> Vec<String> {
    if scenario.dynamics != DynamicsKind::Linear {
        return Vec::new();
    }
    let mut out = Vec::new();
    for axle in [Axle::Front, Axle::Rear] {
        let Some(d) = scenario.axle_design(axle) else {
            continue;
        };
        let mut unused = Vec::new();
        if d.spring_free_length_mm.is_some() {
            unused.push("spring_free_length_mm");
        }
        if d.bump_stop.is_some() {
            unused.push("bump_stop_length_mm and bump_stop_curve");
        }
        if d.rebound_stop.is_some() {
            unused.push("rebound_stop_length_mm and rebound_stop_curve");
        }
        let curve = d.damper_curve.is_some();
        let name = axle.name();
        if !unused.is_empty() {
            out.push(format!(
                "the {name} axle's {} act only with dynamics = \"nonlinear\": this linear run ignores them (its spring holds the static load at the design position, with no stop)",
                unused.join(", ")
            ));
        }
        if curve {
            out.push(format!(
                "the {name} axle's damper_curve enters this linear run only as its slope at rest, {:.1} N s/m along the axis (dynamics = \"nonlinear\" follows the curve)",
                d.coil.damper_rate_n_s_per_m
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_prints_no_negative_zero() {
        // -4.5e-13 mm is the front static travel of paper-coil-nonlinear
        // with the default free length: printed 0.000, as is -0.0.
        assert_eq!(ridesim::report::text::fixed(-4.547e-13, 3), "0.000");
        assert_eq!(ridesim::report::text::fixed(-0.0, 1), "0.0");
        assert_eq!(ridesim::report::text::fixed(-0.0004, 3), "0.000");
        // A real negative value keeps its sign.
        assert_eq!(ridesim::report::text::fixed(-0.0006, 3), "-0.001");
        assert_eq!(ridesim::report::text::fixed(3285.1106, 1), "3285.1");
    }

    #[test]
    fn split_header_cuts_before_the_column_heading() {
        let text = "name (half-car) -> out\n  front: design d\n  speed     tau\n   km/h  s\n     40  0.2250\n";
        let (h, t) = split_header(text);
        assert_eq!(h, "name (half-car) -> out\n  front: design d\n");
        assert_eq!(t, "  speed     tau\n   km/h  s\n     40  0.2250\n");
    }
}
