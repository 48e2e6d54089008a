//! `ridesim study`: the seed paper's whole study in one command (also what
//! `ridesim` does without a subcommand): the kinematics of the original and
//! the paper-optimized designs and their comparison (Figures 9-10), the
//! hardpoint sensitivity (Table 2), the GA optimization (sections 3.1-3.2)
//! and the kinematics of its result (and the same problem by NSGA-II, for
//! GA against NSGA-II), and the half-car ride at 40 and
//! 80 km/h with the front-to-rear delay (section 3.3, Figures 6-8), a
//! speed sweep, the ride of the designs through their kinematics
//! (scenarios/paper-coil-nonlinear.toml: the nonlinear run, each design's
//! coil-over length, motion ratio and alignment followed over travel), and
//! the hardpoints optimized for the ride (scenarios/optimize-ride.toml: the
//! alignment change on the road driven, with the delay), compared with the
//! original, the paper's and the range-optimized GA design.
//!
//! Every input is loaded once, before anything is written (the GA design,
//! which the study itself writes, once it exists), and the steps take the
//! loaded values. The steps write into one staging tree beside the output
//! folder; only when every step has succeeded are the study's folders
//! swapped in (each replacing its previous version as a whole; other
//! folders below `--out`, such as other commands' runs, are left alone).
//! A failure at any step leaves the previous results as they were and
//! nothing new.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::Context;
use clap::Args;
use ridesim::config::design::load_design;
use ridesim::config::optimize::load_study_config;
use ridesim::config::scenario::{load_scenario, load_scenario_with, DesignOverrides};
use ridesim::io::{record_inputs, InputFile, StagedDir};
use ridesim::kinematics::{Design, SweepRange};
use ridesim::optimize::config::StudyConfig;
use ridesim::report::ride::ScenarioOutcome;
use ridesim::report::study::{design_comparison_text, write_design_comparison};
use ridesim::simulate::RideSetup;

use super::kinematics::{CompareArgs, KinematicsArgs};
use super::optimize::OptimizeArgs;
use super::sensitivity::SensitivityArgs;
use super::OutDir;

/// Arguments of `ridesim study`.
#[derive(Debug, Clone, Args)]
pub struct StudyArgs {
    /// The folder holding `designs/` (paper-original.toml,
    /// paper-optimized.toml), `optimize-paper.toml`, `optimize-ride.toml`
    /// (with the `paper-coil.toml` its `[ride]` names), `paper.toml`,
    /// `speed-sweep.toml` and `paper-coil-nonlinear.toml`.
    #[arg(long, default_value = "scenarios")]
    pub scenarios: PathBuf,
    /// Output folder; each step writes to its own subfolder, and the
    /// study's subfolders are replaced together, only once every step has
    /// succeeded.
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

/// The length of the study's full-car runs (s): full-car-nonlinear.toml's
/// 120 s halved, so that its four designs add about a quarter to the
/// study's time rather than half (a full-car run costs about twice the
/// half car's); 60 s is 667 m of road at 40 km/h, the rms values within a
/// few % of the 120 s run's.
pub const FULL_CAR_STUDY_DURATION_S: f64 = 60.0;

/// Prints a step's heading.
fn heading(n: usize, what: &str) {
    println!("\n=== {n}. {what}\n");
}

/// The design-coupled scenario at `path` (`plain`, as loaded) with its
/// front design replaced by the one at `design`: `plain` itself when it
/// already names that file (spelled the same, so every message and output
/// is the same too), else the scenario loaded with the override.
fn with_front_design(plain: &RideSetup, path: &Path, design: &Path) -> anyhow::Result<RideSetup> {
    if plain
        .front_design
        .as_ref()
        .is_some_and(|d| d.design_file.as_os_str() == design.as_os_str())
    {
        return Ok(plain.clone());
    }
    let overrides = DesignOverrides {
        front: Some(design.to_path_buf()),
        rear: None,
    };
    Ok(load_scenario_with(path, &overrides)?)
}

pub fn run(args: StudyArgs) -> anyhow::Result<()> {
    let started = Instant::now();
    let s = &args.scenarios;
    let original = s.join("designs/paper-original.toml");
    let paper_optimized = s.join("designs/paper-optimized.toml");
    let optimize_config = s.join(super::report_folders::STUDY_CONFIG);
    let optimize_ride = s.join("optimize-ride.toml");
    let paper = s.join("paper.toml");
    let speed_sweep = s.join("speed-sweep.toml");
    let paper_coil = s.join("paper-coil-nonlinear.toml");
    let full_car = s.join("full-car-nonlinear.toml");
    for needed in [
        &original,
        &paper_optimized,
        &optimize_config,
        &optimize_ride,
        &paper,
        &speed_sweep,
        &paper_coil,
        &full_car,
    ] {
        ridesim::io::ensure_regular_file(needed)?;
        anyhow::ensure!(
            needed.is_file(),
            "{}: not found (the study needs the shipped scenarios; run it from the project folder or give --scenarios)",
            needed.display()
        );
    }
    // Load every input once, before writing anything, so that a bad file
    // late in the study does not leave the earlier steps' outputs half
    // done; the steps take the loaded values.
    // Each with the files it read (with their hashes), for the provenance
    // of the folders the steps write.
    let (paper_optimized_design, popt_in) = record_inputs(|| load_design(&paper_optimized));
    let paper_optimized_design = paper_optimized_design?;
    let (config, config_in) = record_inputs(|| load_study_config(&optimize_config));
    let config = config?;
    let (ride_config, ride_in) = record_inputs(|| load_study_config(&optimize_ride));
    let ride_config = ride_config?;
    let (paper_setup, paper_in) = record_inputs(|| load_scenario(&paper));
    let paper_setup = paper_setup?;
    let (speed_sweep_setup, sweep_in) = record_inputs(|| load_scenario(&speed_sweep));
    let speed_sweep_setup = speed_sweep_setup?;
    let (original_design, orig_in) = record_inputs(|| load_design(&original));
    let original_design = original_design?;
    let (coil, coil_in) = record_inputs(|| -> anyhow::Result<_> {
        let coil_setup = load_scenario(&paper_coil)?;
        let coil_paper_optimized = with_front_design(&coil_setup, &paper_coil, &paper_optimized)?;
        let coil_original = with_front_design(&coil_setup, &paper_coil, &original)?;
        Ok((coil_setup, coil_paper_optimized, coil_original))
    });
    let (coil_setup, coil_paper_optimized, coil_original) = coil?;
    let (car, car_in) = record_inputs(|| -> anyhow::Result<_> {
        let car_setup = load_scenario(&full_car)?;
        let car_paper_optimized = with_front_design(&car_setup, &full_car, &paper_optimized)?;
        let car_original = with_front_design(&car_setup, &full_car, &original)?;
        Ok((car_setup, car_paper_optimized, car_original))
    });
    let (mut car_setup, mut car_paper_optimized, mut car_original) = car?;
    for setup in [&mut car_setup, &mut car_paper_optimized, &mut car_original] {
        setup.duration_s = FULL_CAR_STUDY_DURATION_S;
    }
    let study = super::provenance(
        "study",
        [
            &orig_in, &popt_in, &config_in, &ride_in, &paper_in, &sweep_in, &coil_in, &car_in,
        ]
        .into_iter()
        .flatten()
        .cloned()
        .collect(),
    );
    // A step's record: the study's command line, the step's own inputs.
    let step = |what: &str, inputs: &[&Vec<InputFile>]| {
        study.step(
            &format!("study: {what}"),
            inputs.iter().copied().flatten().cloned().collect(),
        )
    };

    // The study's own folders below --out, each replaced as a whole.
    let mut parts: Vec<PathBuf> = vec![
        Path::new("kinematics").join(&original_design.name),
        Path::new("kinematics").join(&paper_optimized_design.name),
        PathBuf::from("compare"),
        Path::new("sensitivity").join(&original_design.name),
        Path::new("optimize").join(&original_design.name),
        PathBuf::from(&paper_setup.name),
        PathBuf::from(&speed_sweep_setup.name),
        PathBuf::from("ride-designs"),
        PathBuf::from("full-car-designs"),
        Path::new("optimize-ride").join(&original_design.name),
        Path::new("optimize-nsga2").join(&original_design.name),
    ];
    // The study's own stage goes beside --out; each part's check cleans
    // beside the part.
    for notice in ridesim::io::clean_stale_beside(&args.out) {
        super::print_notice(&notice);
    }
    for part in &parts {
        super::prepare_output(&args.out.join(part), &study)?;
    }
    let staged = StagedDir::beside_parts(&args.out, &parts, &study)?;
    let tree = OutDir {
        path: staged.path().to_path_buf(),
        shown: args.out.clone(),
    };
    // The steps, into the staging tree; their errors name the staging
    // tree, so they are given the folder the user named instead.
    let steps = (|| -> anyhow::Result<()> {
        let kinematics =
            |design: &Design, path: &Path, inputs: &[&Vec<InputFile>]| -> anyhow::Result<()> {
                super::kinematics::run_loaded(
                    design,
                    &KinematicsArgs {
                        design: path.to_path_buf(),
                        bump: SweepRange::paper_bump(),
                        steer: None,
                        roll: None,
                        vehicle: Default::default(),
                        out: Some(args.out.join("kinematics").join(&design.name)),
                        quiet: args.quiet,
                    },
                    &tree.join("kinematics").join(&design.name),
                    &step("kinematics", inputs),
                )
            };

        heading(
            1,
            "Kinematics of the paper's designs (Table 1; Table 3 applied)",
        );
        kinematics(&original_design, &original, &[&orig_in])?;
        println!();
        kinematics(&paper_optimized_design, &paper_optimized, &[&popt_in])?;

        heading(2, "Original against paper-optimized (Figures 9-10)");
        super::kinematics::run_compare_loaded(
            &[
                (original.display().to_string(), original_design.clone()),
                (
                    paper_optimized.display().to_string(),
                    paper_optimized_design.clone(),
                ),
            ],
            &CompareArgs {
                designs: vec![original.clone(), paper_optimized.clone()],
                bump: SweepRange::paper_bump(),
                out: args.out.join("compare"),
                quiet: args.quiet,
            },
            &tree.join("compare"),
            &step("compare", &[&orig_in, &popt_in]),
        )?;

        heading(3, "Hardpoint sensitivity (Table 2)");
        super::sensitivity::run_loaded(
            &original_design,
            &config,
            &SensitivityArgs {
                design: original.clone(),
                config: Some(optimize_config.clone()),
                out: Some(args.out.join("sensitivity").join(&original_design.name)),
                quiet: args.quiet,
            },
            &tree.join("sensitivity").join(&original_design.name),
            &step("sensitivity", &[&orig_in, &config_in]),
        )?;

        // An optimization of the original into `folder` (below --out) with
        // `study` (read from `file`; `method` as the command line names it):
        // its output folder in the staging tree.
        let optimize = |folder: &str,
                        study: &StudyConfig,
                        file: &Path,
                        method: Option<&str>|
         -> anyhow::Result<OutDir> {
            let out = tree.join(folder).join(&original_design.name);
            super::optimize::run_loaded(
                &original_design,
                study,
                &[(&paper_optimized, &paper_optimized_design)],
                &OptimizeArgs {
                    design: original.clone(),
                    config: Some(file.to_path_buf()),
                    seed: None,
                    population: None,
                    generations: None,
                    method: method.map(str::to_string),
                    pick: None,
                    out: Some(out.shown.clone()),
                    quiet: args.quiet,
                },
                &out,
                &step(folder, &[&orig_in, &popt_in, &config_in, &ride_in]),
            )?;
            Ok(out)
        };
        // An optimization's design, read from the staging tree (every
        // message and output names it at its final place): the design, its
        // staged file and its file as shown.
        // The design's input record names it as shown, too.
        let read_back =
            |out: &OutDir| -> anyhow::Result<(Design, PathBuf, PathBuf, Vec<InputFile>)> {
                let staged = out.path.join("optimized.toml");
                let shown = out.shown.join("optimized.toml");
                let (design, inputs) = record_inputs(|| load_design(&staged));
                let design = design.with_context(|| format!("reading back {}", shown.display()))?;
                let inputs = inputs
                    .into_iter()
                    .map(|i| InputFile {
                        path: shown.clone(),
                        absolute: None,
                        ..i
                    })
                    .collect();
                Ok((design, staged, shown, inputs))
            };

        heading(4, "GA optimization of the hardpoints (sections 3.1-3.2)");
        let optimize_out = optimize("optimize", &config, &optimize_config, None)?;
        // The same problem by NSGA-II (same population, generations and
        // seed), for GA against NSGA-II on the report's page.
        println!();
        let mut nsga2 = config.clone();
        nsga2.settings.method = ridesim::optimize::settings::Method::Nsga2;
        optimize("optimize-nsga2", &nsga2, &optimize_config, Some("nsga2"))?;
        println!();
        let (ga_design, ga_staged, ga_file, ga_in) = read_back(&optimize_out)?;
        parts.push(Path::new("kinematics").join(&ga_design.name));
        kinematics(&ga_design, &ga_file, &[&ga_in])
            .with_context(|| format!("kinematics of {}", ga_file.display()))?;

        heading(
            5,
            "Half-car ride with the front-to-rear delay, 40 and 80 km/h (Figures 6-8)",
        );
        let ride = |setup: &RideSetup,
                    file: &Path,
                    inputs: &Vec<InputFile>|
         -> anyhow::Result<ScenarioOutcome> {
            super::run::run_loaded(
                setup,
                file,
                &tree.join(&setup.name),
                args.quiet,
                &step("run", &[inputs]),
            )
        };
        ride(&paper_setup, &paper, &paper_in)?;

        heading(6, "Ride-comfort report against speed, 20-140 km/h");
        ride(&speed_sweep_setup, &speed_sweep, &sweep_in)?;

        heading(
            7,
            "Ride of the original, paper-optimized and GA designs (nonlinear, through each design's kinematics: paper-coil-nonlinear.toml)",
        );
        let designs_out = tree.join("ride-designs");
        let mut runs = Vec::new();
        // The ride of `design` in the design-coupled scenario `setup`
        // (read from `file`) into `folder`/<design>: its label and outcome.
        let ride_design = |folder: &OutDir,
                           file: &Path,
                           design: &Design,
                           setup: &RideSetup,
                           inputs: &[&Vec<InputFile>]|
         -> anyhow::Result<(String, ScenarioOutcome)> {
            let outcome = super::run::run_loaded(
                setup,
                file,
                &folder.join(&design.name),
                args.quiet,
                &step("run", inputs),
            )?;
            println!();
            Ok((design.name.clone(), outcome))
        };
        // The scenario `plain` (read from `file`) with an optimized design
        // in front, loaded from the staging tree and named by its file as
        // shown.
        let coupled_to = |plain: &RideSetup,
                          file: &Path,
                          staged: &Path,
                          shown: &Path|
         -> anyhow::Result<RideSetup> {
            let mut setup = with_front_design(plain, file, staged)?;
            if let Some(d) = setup.front_design.as_mut() {
                d.design_file = shown.to_path_buf();
            }
            Ok(setup)
        };
        // The runs of one scenario with several designs side by side in
        // `folder` (compare.csv, compare_delta.csv, compare.png), printed.
        // Its record is a run's (as `ridesim run` with several designs).
        let compare = |folder: &OutDir,
                       runs: &[(String, ScenarioOutcome)],
                       inputs: &[&Vec<InputFile>]|
         -> anyhow::Result<()> {
            let labelled: Vec<(String, &ScenarioOutcome)> =
                runs.iter().map(|(n, o)| (n.clone(), o)).collect();
            let files = write_design_comparison(&folder.path, &labelled)?;
            print!("{}", design_comparison_text(&labelled));
            for f in files {
                println!("wrote {}", folder.show(&f).display());
            }
            step("run", inputs).write_into(&folder.path)?;
            Ok(())
        };
        let coil = |design: &Design, setup: &RideSetup, inputs: &[&Vec<InputFile>]| {
            ride_design(&designs_out, &paper_coil, design, setup, inputs)
        };
        runs.push(coil(&original_design, &coil_original, &[&coil_in])?);
        runs.push(coil(
            &paper_optimized_design,
            &coil_paper_optimized,
            &[&coil_in],
        )?);
        // The GA design's ride setup is loaded at its turn: its file is new.
        let ga_coil = coupled_to(&coil_setup, &paper_coil, &ga_staged, &ga_file)?;
        runs.push(coil(&ga_design, &ga_coil, &[&coil_in, &ga_in])?);

        heading(
            8,
            "Hardpoints optimized for the ride (scenarios/optimize-ride.toml: toe and camber change on the road driven, with the delay)",
        );
        let ride_out = optimize("optimize-ride", &ride_config, &optimize_ride, None)?;
        let (ride_optimized, ride_staged, ride_file, ride_opt_in) = read_back(&ride_out)?;
        println!();
        parts.push(Path::new("kinematics").join(&ride_optimized.name));
        kinematics(&ride_optimized, &ride_file, &[&ride_opt_in])
            .with_context(|| format!("kinematics of {}", ride_file.display()))?;
        println!();
        let ride_coil = coupled_to(&coil_setup, &paper_coil, &ride_staged, &ride_file)?;
        runs.push(coil(
            &ride_optimized,
            &ride_coil,
            &[&coil_in, &ride_opt_in],
        )?);
        // The alignment change in ride of the four designs against the
        // speed sweep's speeds (the ride objectives' analytic values).
        let mut context = ride_config
            .ride
            .as_ref()
            .context("optimize-ride.toml has no [ride] table")?
            .context
            .clone();
        context.speeds_kmh = speed_sweep_setup.speeds_kmh.clone();
        let quadrature = context.quadrature();
        let mut in_ride = Vec::new();
        for d in [
            &original_design,
            &paper_optimized_design,
            &ga_design,
            &ride_optimized,
        ] {
            in_ride.push((d.name.clone(), context.evaluate(d, &quadrature)?));
        }
        let files = ridesim::report::output::write_outputs(
            &ride_out.path,
            &ridesim::report::ride_alignment::alignment_in_ride_outputs(&in_ride),
        )?;
        for f in files {
            println!("wrote {}", ride_out.show(&f).display());
        }
        println!();
        compare(&designs_out, &runs, &[&coil_in, &ga_in, &ride_opt_in])?;

        heading(
            9,
            "Full-car ride of the four designs, 40 and 80 km/h (nonlinear, both front corners through each design's kinematics: full-car-nonlinear.toml, 60 s runs)",
        );
        let cars_out = tree.join("full-car-designs");
        let car = |design: &Design, setup: &RideSetup, inputs: &[&Vec<InputFile>]| {
            ride_design(&cars_out, &full_car, design, setup, inputs)
        };
        // coupled_to reloads the scenario: the study's run length again.
        let mut ga_car = coupled_to(&car_setup, &full_car, &ga_staged, &ga_file)?;
        let mut ride_car = coupled_to(&car_setup, &full_car, &ride_staged, &ride_file)?;
        for setup in [&mut ga_car, &mut ride_car] {
            setup.duration_s = FULL_CAR_STUDY_DURATION_S;
        }
        let cars = [
            car(&original_design, &car_original, &[&car_in])?,
            car(&paper_optimized_design, &car_paper_optimized, &[&car_in])?,
            car(&ga_design, &ga_car, &[&car_in, &ga_in])?,
            car(&ride_optimized, &ride_car, &[&car_in, &ride_opt_in])?,
        ];
        compare(&cars_out, &cars, &[&car_in, &ga_in, &ride_opt_in])?;
        Ok(())
    })();
    if let Err(e) = steps {
        let stage = staged.path().display().to_string();
        anyhow::bail!(
            "{}",
            format!("{e:#}").replace(&stage, &args.out.display().to_string())
        );
    }
    // Every step succeeded: swap the study's folders in.
    staged.commit_parts(&parts)?;
    // The page of the whole study, from the folders just swapped in.
    let page = args.out.join("report.html");
    super::report::write_report(&args.out, s, &page)?;
    println!("wrote {}", page.display());

    println!(
        "\nstudy done in {:.1} s: outputs below {}",
        started.elapsed().as_secs_f64(),
        args.out.display()
    );
    Ok(())
}
