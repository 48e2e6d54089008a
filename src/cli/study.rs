//! `ridesim study`: the seed paper's whole study in one command (also what
//! `ridesim` does without a subcommand): the kinematics of the original and
//! the paper-optimized designs and their comparison (Figures 9-10), the
//! hardpoint sensitivity (Table 2), the GA optimization (sections 3.1-3.2)
//! and the kinematics of its result, and the half-car ride at 40 and
//! 80 km/h with the front-to-rear delay (section 3.3, Figures 6-8), a
//! speed sweep, and the ride of the three designs through the kinematic
//! coupling of their coil-over (scenarios/paper-coil.toml).

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::Context;
use clap::Args;
use ridesim::config::design::load_design;
use ridesim::kinematics::{Axle, SweepRange};
use ridesim::report::{write_design_comparison, ScenarioOutcome};
use ridesim::vehicle::Channel;

use super::kinematics::{CompareArgs, KinematicsArgs};
use super::optimize::OptimizeArgs;
use super::run::RunArgs;
use super::sensitivity::SensitivityArgs;

/// Arguments of `ridesim study`.
#[derive(Debug, Clone, Args)]
pub struct StudyArgs {
    /// The folder holding `designs/`, `optimize-paper.toml`, `paper.toml`
    /// and `speed-sweep.toml`.
    #[arg(long, default_value = "scenarios")]
    pub scenarios: PathBuf,
    /// Output folder; each step writes to its own subfolder.
    #[arg(long, default_value = "results")]
    pub out: PathBuf,
    /// No progress bars.
    #[arg(long)]
    pub quiet: bool,
}

impl Default for StudyArgs {
    fn default() -> Self {
        StudyArgs {
            scenarios: PathBuf::from("scenarios"),
            out: PathBuf::from("results"),
            quiet: false,
        }
    }
}

/// Prints a step's heading.
fn heading(n: usize, what: &str) {
    println!("\n=== {n}. {what}\n");
}

/// The design's `name` (its output folder name).
fn design_name(path: &Path) -> anyhow::Result<String> {
    Ok(load_design(path)?.name)
}

pub fn run(args: StudyArgs) -> anyhow::Result<()> {
    let started = Instant::now();
    let s = &args.scenarios;
    let original = s.join("designs/paper-original.toml");
    let paper_optimized = s.join("designs/paper-optimized.toml");
    let optimize_config = s.join("optimize-paper.toml");
    for needed in [
        &original,
        &paper_optimized,
        &optimize_config,
        &s.join("paper.toml"),
        &s.join("speed-sweep.toml"),
        &s.join("paper-coil.toml"),
    ] {
        anyhow::ensure!(
            needed.is_file(),
            "{}: not found (the study needs the shipped scenarios; run it from the project folder or give --scenarios)",
            needed.display()
        );
    }
    // Check every input before writing anything, so that a bad file late
    // in the study does not leave the earlier steps' outputs half done.
    use ridesim::config::scenario::{load_scenario, load_scenario_with, DesignOverrides};
    load_design(&paper_optimized)?;
    ridesim::config::optimize::load_study_config(&optimize_config)?;
    for scenario in ["paper.toml", "speed-sweep.toml", "paper-coil.toml"] {
        load_scenario(&s.join(scenario))?;
    }
    load_scenario_with(
        &s.join("paper-coil.toml"),
        &DesignOverrides {
            front: Some(paper_optimized.clone()),
            rear: None,
        },
    )?;
    let original_name = design_name(&original)?;
    let kinematics = |design: &Path, name: &str| -> anyhow::Result<()> {
        super::kinematics::run(KinematicsArgs {
            design: design.to_path_buf(),
            bump: SweepRange::paper_bump(),
            steer: SweepRange::default_steer(),
            out: Some(args.out.join("kinematics").join(name)),
        })
    };

    heading(
        1,
        "Kinematics of the paper's designs (Table 1; Table 3 applied)",
    );
    kinematics(&original, &original_name)?;
    println!();
    kinematics(&paper_optimized, &design_name(&paper_optimized)?)?;

    heading(2, "Original against paper-optimized (Figures 9-10)");
    super::kinematics::run_compare(CompareArgs {
        designs: vec![original.clone(), paper_optimized.clone()],
        bump: SweepRange::paper_bump(),
        out: args.out.join("compare"),
        quiet: args.quiet,
    })?;

    heading(3, "Hardpoint sensitivity (Table 2)");
    super::sensitivity::run(SensitivityArgs {
        design: original.clone(),
        config: Some(optimize_config.clone()),
        out: Some(args.out.join("sensitivity").join(&original_name)),
        quiet: args.quiet,
    })?;

    heading(4, "GA optimization of the hardpoints (sections 3.1-3.2)");
    let optimize_out = args.out.join("optimize").join(&original_name);
    super::optimize::run(OptimizeArgs {
        design: original.clone(),
        config: Some(optimize_config),
        seed: None,
        population: None,
        generations: None,
        method: None,
        pick: None,
        out: Some(optimize_out.clone()),
        quiet: args.quiet,
    })?;
    let ga_design = optimize_out.join("optimized.toml");
    println!();
    kinematics(&ga_design, &design_name(&ga_design)?)
        .with_context(|| format!("kinematics of {}", ga_design.display()))?;

    heading(
        5,
        "Half-car ride with the front-to-rear delay, 40 and 80 km/h (Figures 6-8)",
    );
    let ride = |scenario: &str| -> anyhow::Result<()> {
        super::run::run(
            RunArgs {
                scenario: s.join(scenario),
                front_design: None,
                rear_design: None,
                out: None,
                quiet: args.quiet,
            }
            .with_out_below(&args.out)?,
        )
    };
    ride("paper.toml")?;

    heading(6, "Ride-comfort report against speed, 20-140 km/h");
    ride("speed-sweep.toml")?;

    heading(
        7,
        "Ride of the original, paper-optimized and GA designs (front coil-over of paper-coil.toml)",
    );
    let designs_out = args.out.join("ride-designs");
    let mut runs = Vec::new();
    for design in [&original, &paper_optimized, &ga_design] {
        let name = design_name(design)?;
        let (_, outcome) = super::run::run_and_report(RunArgs {
            scenario: s.join("paper-coil.toml"),
            front_design: Some(design.clone()),
            rear_design: None,
            out: Some(designs_out.join(&name)),
            quiet: args.quiet,
        })?;
        runs.push((name, outcome));
        println!();
    }
    let labelled: Vec<(String, &ScenarioOutcome)> =
        runs.iter().map(|(n, o)| (n.clone(), o)).collect();
    let files = write_design_comparison(&designs_out, &labelled)?;
    print!("{}", design_comparison_table(&labelled));
    for f in files {
        println!("wrote {}", f.display());
    }

    println!(
        "\nstudy done in {:.1} s: outputs below {}",
        started.elapsed().as_secs_f64(),
        args.out.display()
    );
    Ok(())
}

/// The designs' ride side by side: per design and speed, the Wk-weighted
/// and plain rms body acceleration, front travel and front tyre load.
fn design_comparison_table(runs: &[(String, &ScenarioOutcome)]) -> String {
    let mut t = format!(
        "{:<22} {:>6} {:>10} {:>9} {:>9} {:>9}  {}\n",
        "design", "km/h", "body acc", "Wk acc", "travel f", "tyre f", "comfort"
    );
    t.push_str(&format!(
        "{:<22} {:>6} {:>10} {:>9} {:>9} {:>9}\n",
        "", "", "m/s^2 rms", "m/s^2", "mm rms", "rms/stat"
    ));
    let f = |v: Option<f64>, scale: f64, prec: usize| {
        v.map_or("-".to_string(), |x| format!("{:.*}", prec, x * scale))
    };
    for (name, o) in runs {
        for r in &o.speeds {
            t.push_str(&format!(
                "{:<22} {:>6} {:>10} {:>9} {:>9} {:>9}  {}\n",
                name,
                r.speed_kmh,
                f(r.output_rms_of(Channel::BodyAccel), 1.0, 3),
                f(r.wk_rms_m_s2, 1.0, 3),
                f(r.output_rms_of(Channel::Travel(Axle::Front)), 1e3, 2),
                f(r.tyre_load_ratio.first().copied(), 1.0, 3),
                r.comfort
            ));
        }
    }
    t
}

impl RunArgs {
    /// The same run with its output in `root/<scenario name>`.
    fn with_out_below(mut self, root: &Path) -> anyhow::Result<RunArgs> {
        let scenario = ridesim::config::scenario::load_scenario(&self.scenario)?;
        self.out = Some(root.join(scenario.name));
        Ok(self)
    }
}
