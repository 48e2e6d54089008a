//! `ridesim optimize` as data: the optimized design file, the convergence
//! history (convergence.csv, convergence.png), the archive and the Pareto
//! front (archive.csv, pareto.csv, pareto.png), the designs' toe and camber
//! curves (compare.png, the paper's Figs. 9-10) with a comparison below
//! compare/, and the printed summary.

use std::path::{Path, PathBuf};

use crate::kinematics::{BumpSweep, Quantity, SweepRange};
use crate::optimize::config::StudyConfig;
use crate::optimize::engine::Individual;
use crate::optimize::settings::Method;
use crate::optimize::suspension::Optimized;
use crate::optimize::{GenerationStats, RunResult, StopReason};
use crate::report::chart::{Figure, LegendPosition, LineChart, LineStyle, Panels, Series};
use crate::report::kinematics::{comparison_outputs, Compared};
use crate::report::output::Output;
use crate::report::table::{csv_number, Table};
use crate::report::text::{fixed, outln};

/// A design shown in compare.png, pareto.png and the ranges table: its
/// label and bump sweep. The first is the original, the last the optimized.
pub struct ShownDesign {
    pub label: String,
    pub sweep: BumpSweep,
}

/// Everything `ridesim optimize` reports.
pub struct OptimizeReport<'a> {
    pub config: &'a StudyConfig,
    pub optimized: &'a Optimized,
    /// The original's name (the first shown design is labelled with it).
    pub original_name: &'a str,
    /// The original, the reference designs, the optimized design.
    pub shown: &'a [ShownDesign],
    /// The same designs for compare/ (labels by origin).
    pub compared: &'a [Compared<'a>],
    /// The bump sweep of each member of the Pareto front (NSGA-II).
    pub front_sweeps: &'a [BumpSweep],
    /// The optimized design as a design file (optimized.toml).
    pub optimized_toml: String,
    /// Wall time of the optimization (s).
    pub elapsed_s: f64,
}

/// The method as written in titles and legends.
pub fn method_label(m: Method) -> &'static str {
    match m {
        Method::Ga => "GA",
        Method::Nsga2 => "NSGA-II",
    }
}

/// The chart corner whose box (40 % of the width, 35 % of the height of the
/// data's extent) holds the fewest data points: where the legend hides least.
pub fn least_crowded_corner(chart: &LineChart) -> LegendPosition {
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

/// convergence.csv: per generation the unique evaluations so far, the
/// feasible members, and the best, mean and best-so-far objective.
pub fn convergence_table(run: &RunResult) -> Table {
    let mut t = Table::new(&[
        "generation",
        "unique_evaluations",
        "feasible",
        "best_objective",
        "mean_objective",
        "best_so_far_objective",
    ]);
    t.rows = run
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
    t
}

/// convergence.png: best so far, generation best and generation mean of
/// the summary objective against the generation.
pub fn convergence_chart(method: Method, run: &RunResult) -> LineChart {
    let pts = |f: &dyn Fn(&GenerationStats) -> Option<f64>| -> Vec<(f64, f64)> {
        run.history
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
    conv
}

/// Rows of archive.csv / pareto.csv: index, variables, raw objectives,
/// normalized objectives, summary objective.
pub fn design_table(o: &Optimized, members: &[Individual]) -> Table {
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
    Table { header, rows }
}

/// compare.png: toe and camber against travel (the paper's Figs. 9 and
/// 10); the original and the optimized design solid, references dashed.
pub fn comparison_figure(shown: &[ShownDesign]) -> Panels {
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
    Panels {
        charts: vec![
            curve_chart(Quantity::Toe, "Toe vs wheel travel (paper Fig. 9)"),
            curve_chart(Quantity::Camber, "Camber vs wheel travel (paper Fig. 10)"),
        ],
        columns: 2,
        size_px: (1800, 700),
    }
}

/// pareto.png: the toe range against the camber range of each front
/// member, with the shown designs as single markers; both axes from 0.
pub fn pareto_chart(front_sweeps: &[BumpSweep], shown: &[ShownDesign]) -> LineChart {
    let ranges = |s: &BumpSweep| match (s.range(Quantity::Camber), s.range(Quantity::Toe)) {
        (Some(c), Some(t)) => Some((c, t)),
        _ => None,
    };
    let front_pts: Vec<(f64, f64)> = front_sweeps.iter().filter_map(ranges).collect();
    let mut chart = LineChart::new(
        "NSGA-II Pareto front: toe range against camber range",
        "camber range (deg)",
        "toe range (deg)",
    )
    .with_series(Series::new("Pareto front (pareto.csv)", front_pts).style(LineStyle::LineMarkers));
    for (i, s) in shown.iter().enumerate() {
        if let Some(point) = ranges(&s.sweep) {
            let colour = if i + 1 == shown.len() { 3 } else { i + 1 };
            chart.series.push(
                Series::new(s.label.clone(), vec![point])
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
    chart
}

/// The files of `ridesim optimize`, in writing order.
pub fn outputs(r: &OptimizeReport) -> Vec<Output> {
    let o = r.optimized;
    let method = r.config.settings.method;
    let mut out = vec![
        Output::text("optimized.toml", r.optimized_toml.clone()),
        Output::table("convergence.csv", convergence_table(&o.run)),
        Output::figure(
            "convergence.png",
            Figure::Chart(convergence_chart(method, &o.run)),
        ),
        Output::table("archive.csv", design_table(o, &o.run.archive)),
        Output::figure("compare.png", Figure::Panels(comparison_figure(r.shown))),
    ];
    // The same designs as `ridesim compare` shows them, below compare/.
    for mut c in comparison_outputs(r.compared) {
        c.name = Path::new("compare").join(&c.name);
        out.push(c);
    }
    if method == Method::Nsga2 {
        out.push(Output::table("pareto.csv", design_table(o, &o.run.front)));
        out.push(Output::figure(
            "pareto.png",
            Figure::Chart(pareto_chart(r.front_sweeps, r.shown)),
        ));
    }
    out
}

/// The files the printed summary lists (compare/'s plots go unlisted).
pub fn listed_files(method: Method) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = [
        "optimized.toml",
        "convergence.csv",
        "convergence.png",
        "archive.csv",
        "compare.png",
        "compare/compare.csv",
    ]
    .iter()
    .map(PathBuf::from)
    .collect();
    if method == Method::Nsga2 {
        files.push("pareto.csv".into());
        files.push("pareto.png".into());
    }
    files
}

/// The designs' toe, camber, KPI and caster ranges.
fn push_ranges(t: &mut String, shown: &[ShownDesign], bump: &SweepRange) {
    const SHOWN_RANGES: [Quantity; 4] = [
        Quantity::Toe,
        Quantity::Camber,
        Quantity::Kpi,
        Quantity::Caster,
    ];
    outln!(t, "Ranges (max - min) over bump {bump} mm, deg:");
    let w0 = shown
        .iter()
        .map(|s| s.label.len())
        .max()
        .unwrap_or(8)
        .max(8);
    t.push_str(&format!("{:<w0$}", "design"));
    for q in SHOWN_RANGES {
        t.push_str(&format!("  {:>16}", q.name().replace("_deg", "_range_deg")));
    }
    outln!(t);
    for s in shown {
        t.push_str(&format!("{:<w0$}", s.label));
        for q in SHOWN_RANGES {
            t.push_str(&format!(
                "  {:>16}",
                s.sweep.range(q).map_or("-".into(), |v| fixed(v, 4))
            ));
        }
        outln!(t);
    }
    outln!(t);
}

/// The printed summary (the run, the archive, the ranges, the optimized
/// design's objectives) and the optimized design's summary objective
/// (below 1: better than the original).
pub fn summary(r: &OptimizeReport) -> (String, f64) {
    let (o, config) = (r.optimized, r.config);
    let run = &o.run;
    let mut t = String::new();
    outln!(
        t,
        "{} on `{}`: seed {}, population {}, {} generations{}, {} unique evaluations of {} requested, {:.2} s",
        method_label(config.settings.method),
        r.original_name,
        config.settings.seed,
        config.settings.population,
        run.history.len(),
        match run.stop {
            StopReason::Converged { generation } => format!(" (converged at {generation})"),
            _ => String::new(),
        },
        run.unique_evaluations,
        run.requested_evaluations,
        r.elapsed_s
    );
    outln!(
        t,
        "archive: {} non-dominated designs; front: {}{}\n",
        run.archive.len(),
        run.front.len(),
        o.chosen_index
            .map_or(String::new(), |i| format!("; picked index {i}"))
    );
    push_ranges(&mut t, r.shown, &config.bump);
    let norm = o.problem.normalize(&o.raw_objectives);
    outln!(
        t,
        "Objectives of the optimized design (raw, normalized by the original's):"
    );
    for ((ob, raw), (n, orig)) in config
        .objectives
        .iter()
        .zip(&o.raw_objectives)
        .zip(norm.iter().zip(o.problem.original_raw()))
    {
        outln!(
            t,
            "  {:<24} {} (original {}) -> {}",
            ob.name(),
            fixed(*raw, 4),
            fixed(*orig, 4),
            fixed(*n, 4)
        );
    }
    let summary = run.summary(&norm);
    outln!(
        t,
        "  summary objective (weighted mean): {}\n",
        fixed(summary, 4)
    );
    push_summary_bounds(&mut t, config, r.compared);
    (t, summary)
}

/// The `[constraints] summary` bounds with the original's value (the first
/// compared design) and the optimized design's (the last).
fn push_summary_bounds(t: &mut String, config: &StudyConfig, compared: &[Compared]) {
    let bounds = &config.constraints.summary;
    if bounds.is_empty() {
        return;
    }
    outln!(
        t,
        "Summary bounds ([constraints] summary), original -> optimized:"
    );
    for b in bounds {
        let value = |c: Option<&Compared>| {
            c.and_then(|c| c.summary)
                .and_then(|s| s.value(b.metric))
                .map_or("-".to_string(), |v| fixed(v, 4))
        };
        outln!(
            t,
            "  {:<40} {} -> {}",
            b.to_string(),
            value(compared.first()),
            value(compared.last())
        );
    }
    outln!(t);
}
