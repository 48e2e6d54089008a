//! `ridesim optimize DESIGN [--config FILE] [--seed N] [--population N]
//! [--generations N] [--method ga|nsga2] [--pick INDEX] [--out DIR]`: the
//! paper's GA (or NSGA-II) over hardpoint coordinates, with the optimized
//! design file, convergence history, archive, comparison and Pareto plots.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{bail, Context};
use clap::Args;

use ridesim::config::design::{design_to_toml, load_design};
use ridesim::config::optimize::load_study_config;
use ridesim::io::{csv_number, write_atomic, write_csv};
use ridesim::kinematics::{BumpSweep, Design, Linkage, Quantity, SweepRange};
use ridesim::optimize::config::StudyConfig;
use ridesim::optimize::engine::Individual;
use ridesim::optimize::settings::Method;
use ridesim::optimize::suspension::{coordinate, optimize_design, Optimized, StudyError};
use ridesim::report::chart::{
    write_line_chart, write_panels, LegendPosition, LineChart, LineStyle, Series,
};

use super::TerminalProgress;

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
    /// Output folder; default results/optimize/<design name>.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// A design with its bump sweep, for the comparison.
struct Shown {
    label: String,
    sweep: BumpSweep,
}

fn bump_of(design: &Design, bump: &SweepRange) -> anyhow::Result<BumpSweep> {
    let sweep = Linkage::new(design)
        .and_then(|l| l.bump_sweep(bump))
        .with_context(|| format!("design `{}`", design.name))?;
    Ok(sweep)
}

const SHOWN_RANGES: [Quantity; 4] = [
    Quantity::Toe,
    Quantity::Camber,
    Quantity::Kpi,
    Quantity::Caster,
];

fn print_ranges(shown: &[Shown], bump: &SweepRange) {
    println!("Ranges (max - min) over bump {bump} mm, deg:");
    let w0 = shown
        .iter()
        .map(|s| s.label.len())
        .max()
        .unwrap_or(8)
        .max(8);
    print!("{:<w0$}", "design");
    for q in SHOWN_RANGES {
        print!("  {:>16}", q.name().replace("_deg", "_range_deg"));
    }
    println!();
    for s in shown {
        print!("{:<w0$}", s.label);
        for q in SHOWN_RANGES {
            print!(
                "  {:>16}",
                s.sweep.range(q).map_or("-".into(), |v| format!("{v:.4}"))
            );
        }
        println!();
    }
    println!();
}

/// The method as written in titles and legends.
fn method_label(m: Method) -> &'static str {
    match m {
        Method::Ga => "GA",
        Method::Nsga2 => "NSGA-II",
    }
}

/// The chart corner whose box (40 % of the width, 35 % of the height of the
/// data's extent) holds the fewest data points: where the legend hides least.
fn least_crowded_corner(chart: &LineChart) -> LegendPosition {
    let pts: Vec<(f64, f64)> = chart
        .series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .collect();
    let (x0, x1) = chart.x_range.unwrap_or_else(|| {
        pts.iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p.0), b.max(p.0))
            })
    });
    let (y0, y1) = chart.y_range.unwrap_or_else(|| {
        pts.iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p.1), b.max(p.1))
            })
    });
    let (w, h) = ((x1 - x0).max(1e-12), (y1 - y0).max(1e-12));
    let count = |left: bool, upper: bool| {
        pts.iter()
            .filter(|p| {
                let fx = (p.0 - x0) / w;
                let fy = (p.1 - y0) / h;
                (if left { fx < 0.4 } else { fx > 0.6 })
                    && (if upper { fy > 0.65 } else { fy < 0.35 })
            })
            .count()
    };
    [
        (LegendPosition::UpperLeft, count(true, true)),
        (LegendPosition::UpperRight, count(false, true)),
        (LegendPosition::LowerLeft, count(true, false)),
        (LegendPosition::LowerRight, count(false, false)),
    ]
    .into_iter()
    .min_by_key(|c| c.1)
    .map_or(LegendPosition::UpperRight, |c| c.0)
}

/// Rows of archive.csv / pareto.csv: index, variables, raw objectives,
/// normalized objectives, summary objective.
fn design_rows(o: &Optimized, members: &[Individual]) -> (Vec<String>, Vec<Vec<String>>) {
    let cfg = o.problem.config();
    let mut header = vec!["index".to_string()];
    header.extend(cfg.variables.iter().map(|v| v.column()));
    let names: Vec<String> = cfg.objectives.iter().map(|x| x.name()).collect();
    header.extend(names.iter().cloned());
    header.extend(names.iter().map(|n| format!("{n}_normalized")));
    header.push("objective".into());
    let norms = o.problem.normalizers();
    let rows = members
        .iter()
        .enumerate()
        .map(|(i, m)| {
            let f = m.evaluation.objectives().unwrap_or(&[]);
            let mut row = vec![i.to_string()];
            row.extend(m.x.iter().map(|x| csv_number(Some(*x))));
            row.extend(f.iter().zip(norms).map(|(v, n)| csv_number(Some(v * n))));
            row.extend(f.iter().map(|v| csv_number(Some(*v))));
            row.push(csv_number(Some(o.run.summary(f))));
            row
        })
        .collect();
    (header, rows)
}

fn write_rows(path: &Path, header: &[String], rows: Vec<Vec<String>>) -> anyhow::Result<()> {
    let h: Vec<&str> = header.iter().map(String::as_str).collect();
    write_csv(path, &h, rows)?;
    Ok(())
}

/// A study error as the user reads it: an error about a configuration key
/// is prefixed by the configuration file; without a file, a sweep error
/// names the default sweep.
pub(crate) fn study_error(config: Option<&Path>, e: StudyError) -> anyhow::Error {
    match (config, e) {
        (Some(p), e) if e.is_config_error() => anyhow::anyhow!("{}: {e}", p.display()),
        (
            None,
            StudyError::Sweep {
                key,
                range,
                design,
                error,
            },
        ) => anyhow::anyhow!(
            "the default sweep {range} ([sweep] {key}): design `{design}` cannot be analysed over it: {error}"
        ),
        (_, e) => e.into(),
    }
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

pub fn run(args: OptimizeArgs) -> anyhow::Result<()> {
    let design = load_design(&args.design)?;
    let mut config = match &args.config {
        Some(p) => load_study_config(p)?,
        None => StudyConfig::paper(),
    };
    if let Some(s) = args.seed {
        config.settings.seed = s;
    }
    if let Some(p) = args.population {
        config.settings.population = p;
    }
    if let Some(g) = args.generations {
        config.settings.generations = g;
    }
    if let Some(m) = &args.method {
        config.settings.method = match Method::from_name(m) {
            Some(m) => m,
            None => bail!("--method {m}: expected ga or nsga2"),
        };
    }
    if let Some(p) = args.pick {
        config.pick = Some(p);
    }
    config
        .settings
        .validate(config.objectives.len())
        .map_err(|e| anyhow::anyhow!("command line: {e}"))?;
    // Reference designs: those present are loaded (and must be valid) before the run.
    let mut references = Vec::new();
    for p in &config.reference_designs {
        if p.exists() {
            references.push(load_design(p)?);
        } else {
            eprintln!(
                "note: reference design {} not found; not drawn",
                p.display()
            );
        }
    }
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("results/optimize").join(&design.name));

    let progress = TerminalProgress::new(args.quiet);
    let started = Instant::now();
    note_bounds_without_the_design(
        &design,
        &config,
        &args
            .config
            .as_ref()
            .map_or("default config".to_string(), |p| p.display().to_string()),
    );
    let o = optimize_design(&design, &config, &progress)
        .map_err(|e| study_error(args.config.as_deref(), e))?;
    let elapsed = started.elapsed().as_secs_f64();
    let method = config.settings.method;

    // Everything computed before anything is written.
    let mut shown = vec![Shown {
        label: format!("{} (original)", design.name),
        sweep: bump_of(&design, &config.bump)?,
    }];
    for r in &references {
        shown.push(Shown {
            label: r.name.clone(),
            sweep: bump_of(r, &config.bump)?,
        });
    }
    shown.push(Shown {
        label: format!("{} ({})", o.design.name, method_label(method)),
        sweep: bump_of(&o.design, &config.bump)?,
    });

    write_atomic(
        &out.join("optimized.toml"),
        design_to_toml(&o.design).as_bytes(),
    )?;

    let conv_rows: Vec<Vec<String>> = o
        .run
        .history
        .iter()
        .map(|h| {
            vec![
                h.generation.to_string(),
                h.unique_evaluations.to_string(),
                h.feasible.to_string(),
                csv_number(h.best),
                csv_number(h.mean),
                csv_number(h.best_so_far),
            ]
        })
        .collect();
    write_csv(
        &out.join("convergence.csv"),
        &[
            "generation",
            "unique_evaluations",
            "feasible",
            "best_objective",
            "mean_objective",
            "best_so_far_objective",
        ],
        conv_rows,
    )?;
    let pts = |f: &dyn Fn(&ridesim::optimize::GenerationStats) -> Option<f64>| -> Vec<(f64, f64)> {
        o.run
            .history
            .iter()
            .filter_map(|h| f(h).map(|v| (h.generation as f64, v)))
            .collect()
    };
    let mut conv = LineChart::new(
        format!(
            "{} convergence: mean of the normalized objectives (original design = 1)",
            method_label(method)
        ),
        "generation (-)",
        "objective (-)",
    )
    .with_series(
        Series::new("best so far", pts(&|h| h.best_so_far))
            .color(3)
            .width(5),
    )
    .with_series(Series::new("generation best", pts(&|h| h.best)).color(0))
    .with_series(
        Series::new("generation mean", pts(&|h| h.mean))
            .style(LineStyle::Dashed)
            .color(1),
    );
    conv.legend = least_crowded_corner(&conv);
    write_line_chart(&conv, &out.join("convergence.png"))?;

    let (header, rows) = design_rows(&o, &o.run.archive);
    write_rows(&out.join("archive.csv"), &header, rows)?;

    // Figures 9-10: camber and toe against travel.
    let curve_chart = |q: Quantity, title: &str| {
        let mut c = LineChart::new(title, "travel (mm)", q.label());
        for (i, s) in shown.iter().enumerate() {
            let style = if i == 0 || i + 1 == shown.len() {
                LineStyle::Solid
            } else {
                LineStyle::Dashed
            };
            let colour = if i + 1 == shown.len() { 3 } else { i };
            c.series.push(
                Series::new(s.label.clone(), s.sweep.curve(q))
                    .style(style)
                    .color(colour),
            );
        }
        c.legend = least_crowded_corner(&c);
        c
    };
    let compare_png = out.join("compare.png");
    write_panels(
        &[
            curve_chart(Quantity::Toe, "Toe vs wheel travel (paper Fig. 9)"),
            curve_chart(Quantity::Camber, "Camber vs wheel travel (paper Fig. 10)"),
        ],
        2,
        (1800, 700),
        &compare_png,
    )?;

    // The same designs through `ridesim compare`: compare.csv with every
    // quantity's static value, min, max and range, and its own plots.
    let mut compared = vec![(args.design.display().to_string(), design.clone())];
    compared.extend(references.iter().map(|r| (r.name.clone(), r.clone())));
    compared.push(("optimized.toml".to_string(), o.design.clone()));
    super::kinematics::compare_designs(
        &compared,
        &config.bump,
        &out.join("compare"),
        &ridesim::progress::NoProgress,
    )?;

    let mut written = vec![
        out.join("optimized.toml"),
        out.join("convergence.csv"),
        out.join("convergence.png"),
        out.join("archive.csv"),
        compare_png,
        out.join("compare/compare.csv"),
    ];
    if method == Method::Nsga2 {
        let (header, rows) = design_rows(&o, &o.run.front);
        write_rows(&out.join("pareto.csv"), &header, rows)?;
        let mut front_pts = Vec::new();
        for m in &o.run.front {
            let s = bump_of(&o.problem.design_at(&m.x), &config.bump)?;
            if let (Some(c), Some(t)) = (s.range(Quantity::Camber), s.range(Quantity::Toe)) {
                front_pts.push((c, t));
            }
        }
        let mut chart = LineChart::new(
            "NSGA-II Pareto front: toe range against camber range",
            "camber range (deg)",
            "toe range (deg)",
        )
        .with_series(
            Series::new("Pareto front (pareto.csv)", front_pts).style(LineStyle::LineMarkers),
        );
        for (i, s) in shown.iter().enumerate() {
            if let (Some(c), Some(t)) = (
                s.sweep.range(Quantity::Camber),
                s.sweep.range(Quantity::Toe),
            ) {
                let colour = if i + 1 == shown.len() { 3 } else { i + 1 };
                chart.series.push(
                    Series::new(s.label.clone(), vec![(c, t)])
                        .style(LineStyle::Markers)
                        .color(colour),
                );
            }
        }
        // Both axes from 0, so that the distance to a perfect corner reads true.
        let top = |f: fn(&(f64, f64)) -> f64| {
            chart
                .series
                .iter()
                .flat_map(|s| s.points.iter().map(f))
                .fold(0.0f64, f64::max)
                * 1.08
        };
        chart.x_range = Some((0.0, top(|p| p.0).max(1e-3)));
        chart.y_range = Some((0.0, top(|p| p.1).max(1e-3)));
        chart.legend = least_crowded_corner(&chart);
        write_line_chart(&chart, &out.join("pareto.png"))?;
        written.push(out.join("pareto.csv"));
        written.push(out.join("pareto.png"));
    }

    let run = &o.run;
    println!(
        "{} on `{}`: seed {}, population {}, {} generations{}, {} unique evaluations of {} requested, {:.2} s",
        method_label(method),
        design.name,
        config.settings.seed,
        config.settings.population,
        run.history.len(),
        match run.stop {
            ridesim::optimize::StopReason::Converged { generation } => format!(" (converged at {generation})"),
            _ => String::new(),
        },
        run.unique_evaluations,
        run.requested_evaluations,
        elapsed
    );
    println!(
        "archive: {} non-dominated designs; front: {}{}\n",
        run.archive.len(),
        run.front.len(),
        o.chosen_index
            .map_or(String::new(), |i| format!("; picked index {i}"))
    );
    print_ranges(&shown, &config.bump);
    let norm = o.problem.normalize(&o.raw_objectives);
    println!("Objectives of the optimized design (raw, normalized by the original's):");
    for ((ob, raw), (n, orig)) in config
        .objectives
        .iter()
        .zip(&o.raw_objectives)
        .zip(norm.iter().zip(o.problem.original_raw()))
    {
        println!(
            "  {:<24} {raw:.4} (original {orig:.4}) -> {n:.4}",
            ob.name()
        );
    }
    let summary = run.summary(&norm);
    println!("  summary objective (weighted mean): {summary:.4}\n");
    if summary >= 1.0 {
        eprintln!(
            "warning: the written design's summary objective {summary:.4} is not better than the original's (1): try more generations or a larger population"
        );
    }
    for w in written {
        println!("wrote {}", w.display());
    }
    Ok(())
}
