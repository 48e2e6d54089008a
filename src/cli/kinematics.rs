//! `ridesim kinematics` and `ridesim compare`: bump and steer sweeps of
//! design files, written as CSV and PNG, summarized as tables.
//!
//! Everything is computed before the first file is written, so a design
//! that fails part-way leaves no output behind.

use std::path::{Path, PathBuf};

use anyhow::Context;
use clap::Args;

use ridesim::config::design::load_design;
use ridesim::io::{csv_number, ensure_dir, write_csv};
use ridesim::kinematics::{
    Axle, BumpSweep, Design, Linkage, Quantity, SteerSweep, SweepRange, BUMP_CSV_COLUMNS,
    STEER_CSV_COLUMNS,
};
use ridesim::progress::Progress;
use ridesim::report::chart::linkage::linkage_views;
use ridesim::report::chart::{
    write_line_chart, write_panels, LegendPosition, LineChart, LineStyle, Series,
};

/// Pixel size of one linkage view.
const LINKAGE_PANEL_PX: (u32, u32) = (900, 800);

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
    /// Rack travel sweep MIN:MAX:STEP, mm (+ = inner tie-rod points toward +y).
    #[arg(long, default_value = "-30:30:2.5", value_name = "MIN:MAX:STEP",
          value_parser = parse_range, allow_hyphen_values = true)]
    pub steer: SweepRange,
    /// Output folder [default: results/kinematics/<design name>].
    #[arg(long)]
    pub out: Option<PathBuf>,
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
    /// Output folder.
    #[arg(long, default_value = "results/compare")]
    pub out: PathBuf,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// A design (from a file or from memory) and its solved bump sweep.
struct Solved {
    /// The file it came from, or the design's name.
    origin: String,
    design: Design,
    linkage: Linkage,
    bump: BumpSweep,
}

fn solve_design(design: Design, origin: String, range: &SweepRange) -> anyhow::Result<Solved> {
    let linkage =
        Linkage::new(&design).with_context(|| format!("{origin}: design does not solve"))?;
    let bump = linkage
        .bump_sweep(range)
        .with_context(|| format!("{origin}: bump sweep {range}"))?;
    Ok(Solved {
        origin,
        design,
        linkage,
        bump,
    })
}

fn solve_bump(path: &Path, range: &SweepRange) -> anyhow::Result<Solved> {
    let design = load_design(path)?;
    solve_design(design, path.display().to_string(), range)
}

fn bump_rows(bump: &BumpSweep) -> Vec<Vec<String>> {
    bump.points
        .iter()
        .map(|p| {
            let mut row = vec![csv_number(Some(p.travel_mm))];
            row.extend(Quantity::ALL.iter().map(|q| csv_number(q.value(p))));
            row
        })
        .collect()
}

fn steer_rows(steer: &SteerSweep) -> Vec<Vec<String>> {
    steer
        .points
        .iter()
        .map(|p| {
            p.csv_values()
                .iter()
                .map(|v| csv_number(Some(*v)))
                .collect()
        })
        .collect()
}

/// Puts the legend in a corner the curves leave free (a box of 40 % of
/// the width and 25 % of the height); where none is free, adds headroom
/// above the curves for it.
fn place_legend(chart: &mut LineChart) {
    let pts: Vec<(f64, f64)> = chart
        .series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect();
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (x, y) in &pts {
        x0 = x0.min(*x);
        x1 = x1.max(*x);
        y0 = y0.min(*y);
        y1 = y1.max(*y);
    }
    if pts.is_empty() {
        return;
    }
    let (w, h) = ((x1 - x0).max(1e-12), (y1 - y0).max(1e-12));
    let free = |left: bool, top: bool| {
        !pts.iter().any(|(x, y)| {
            let fx = (x - x0) / w;
            let fy = (y - y0) / h;
            (if left { fx < 0.4 } else { fx > 0.6 }) && (if top { fy > 0.75 } else { fy < 0.25 })
        })
    };
    chart.legend = if free(true, true) {
        LegendPosition::UpperLeft
    } else if free(false, true) {
        LegendPosition::UpperRight
    } else if free(true, false) {
        LegendPosition::LowerLeft
    } else if free(false, false) {
        LegendPosition::LowerRight
    } else {
        let pad = 0.05 * h;
        chart.y_range = Some((y0 - pad, y1 + 0.1 * h + 0.1 * h * chart.series.len() as f64));
        LegendPosition::UpperLeft
    };
}

fn curve_chart(title: &str, q: Quantity, curves: &[(String, Vec<(f64, f64)>)]) -> LineChart {
    let mut chart = LineChart::new(title, "travel (mm, + bump)", q.label());
    for (i, (label, pts)) in curves.iter().enumerate() {
        let style = if i == 0 {
            LineStyle::Solid
        } else {
            LineStyle::Dashed
        };
        chart.series.push(
            Series::new(label.clone(), pts.clone())
                .style(style)
                .color(i),
        );
    }
    place_legend(&mut chart);
    chart
}

/// Appends formatted text to a report string.
macro_rules! out {
    ($buf:expr, $($arg:tt)*) => {{
        use std::fmt::Write as _;
        let _ = write!($buf, $($arg)*);
    }};
}
macro_rules! outln {
    ($buf:expr) => {{ $buf.push('\n'); }};
    ($buf:expr, $($arg:tt)*) => {{
        use std::fmt::Write as _;
        let _ = writeln!($buf, $($arg)*);
    }};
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

fn fmt_opt(v: Option<f64>, width: usize) -> String {
    match v {
        Some(v) => format!("{v:>width$.4}"),
        None => format!("{:>width$}", "-"),
    }
}

/// `ridesim kinematics DESIGN`: bump.csv, steer.csv, PNGs and a table.
pub fn run(args: KinematicsArgs) -> anyhow::Result<()> {
    let solved = solve_bump(&args.design, &args.bump)?;
    let file = args.design.display().to_string();
    let design = &solved.design;
    let linkage = &solved.linkage;
    let steer = match design.axle {
        Axle::Front => Some(
            linkage
                .steer_sweep(&args.steer)
                .with_context(|| format!("{file}: steer sweep {}", args.steer))?,
        ),
        Axle::Rear => None,
    };
    let pose_at = |t: f64| -> anyhow::Result<_> {
        let s = linkage
            .solve(t, 0.0)
            .with_context(|| format!("{file}: pose at travel {t} mm"))?;
        Ok(linkage.pose(&s))
    };
    let (t_min, t_max) = (
        args.bump.values()[0],
        *args.bump.values().last().unwrap_or(&args.bump.max_mm),
    );
    let poses = [
        ("design".to_string(), linkage.pose(&linkage.design_state())),
        (format!("full bump ({t_max} mm)"), pose_at(t_max)?),
        (format!("full rebound ({t_min} mm)"), pose_at(t_min)?),
    ];
    let name = &design.name;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("results/kinematics").join(name));

    // Charts (data only, nothing written yet).
    let one = |q: Quantity| {
        curve_chart(
            &format!("{name}: {} vs bump travel", q.title()),
            q,
            &[(name.clone(), solved.bump.curve(q))],
        )
    };
    let mut rc = LineChart::new(
        format!("{name}: roll-centre height vs bump travel"),
        "travel (mm, + bump)",
        "roll-centre height (mm)",
    );
    rc.series.push(Series::new(
        "to ground",
        solved.bump.curve(Quantity::RollCenterHeightGround),
    ));
    rc.series.push(
        Series::new("to body", solved.bump.curve(Quantity::RollCenterHeightBody))
            .style(LineStyle::Dashed),
    );
    place_legend(&mut rc);
    let charts = [
        ("camber.png", one(Quantity::Camber)),
        ("toe.png", one(Quantity::Toe)),
        ("caster.png", one(Quantity::Caster)),
        ("kpi.png", one(Quantity::Kpi)),
        ("roll_center.png", rc),
        ("half_track.png", one(Quantity::HalfTrackChange)),
    ];
    let steer_charts = steer.as_ref().map(|s| {
        let mut toe = LineChart::new(
            format!("{name}: toe vs rack travel"),
            "rack travel (mm, + toward +y)",
            "toe (deg, + toe-in)",
        );
        let mut camber = LineChart::new(
            format!("{name}: camber vs rack travel"),
            "rack travel (mm, + toward +y)",
            "camber (deg, + top out)",
        );
        let pts = |f: fn(&ridesim::kinematics::SteerPoint) -> f64| -> Vec<(f64, f64)> {
            s.points.iter().map(|p| (p.rack_mm, f(p))).collect()
        };
        toe.series
            .push(Series::new("right", pts(|p| p.toe_right_deg)));
        toe.series
            .push(Series::new("left", pts(|p| p.toe_left_deg)).style(LineStyle::Dashed));
        camber
            .series
            .push(Series::new("right", pts(|p| p.camber_right_deg)));
        camber
            .series
            .push(Series::new("left", pts(|p| p.camber_left_deg)).style(LineStyle::Dashed));
        place_legend(&mut toe);
        place_legend(&mut camber);
        [toe, camber]
    });
    let pose_refs: Vec<(&str, _)> = poses.iter().map(|(l, p)| (l.as_str(), *p)).collect();
    let views = linkage_views(
        name,
        linkage.hardpoints(),
        design.wheel.loaded_radius_mm,
        &pose_refs,
        LINKAGE_PANEL_PX,
    );

    // Write.
    ensure_dir(&out)?;
    write_csv(
        &out.join("bump.csv"),
        &BUMP_CSV_COLUMNS,
        bump_rows(&solved.bump),
    )?;
    if let Some(s) = &steer {
        write_csv(&out.join("steer.csv"), &STEER_CSV_COLUMNS, steer_rows(s))?;
    }
    for (file_name, chart) in &charts {
        write_line_chart(chart, &out.join(file_name))?;
    }
    if let Some(sc) = &steer_charts {
        write_panels(sc, 2, (1800, 650), &out.join("steer.png"))?;
    }
    write_panels(
        &views,
        2,
        (2 * LINKAGE_PANEL_PX.0, LINKAGE_PANEL_PX.1),
        &out.join("linkage.png"),
    )?;

    // Table.
    let mut t = String::new();
    outln!(
        t,
        "{name} ({}): bump {} mm, {} points",
        design.axle.name(),
        args.bump,
        solved.bump.points.len()
    );
    outln!(
        t,
        "{:<30} {:>11} {:>11} {:>11} {:>11}",
        "quantity",
        "static",
        "min",
        "max",
        "range"
    );
    for q in Quantity::ALL {
        let b = &solved.bump;
        outln!(
            t,
            "{:<30} {} {} {} {}",
            q.name(),
            fmt_opt(b.static_value(q), 11),
            fmt_opt(b.min(q), 11),
            fmt_opt(b.max(q), 11),
            fmt_opt(b.range(q), 11)
        );
    }
    match &steer {
        Some(s) => {
            let first = s.points.first();
            let last = s.points.last();
            if let (Some(a), Some(z)) = (first, last) {
                outln!(
                    t,
                    "steer {} mm: toe right {:.4} .. {:.4} deg, left {:.4} .. {:.4} deg",
                    args.steer,
                    a.toe_right_deg,
                    z.toe_right_deg,
                    a.toe_left_deg,
                    z.toe_left_deg
                );
            }
        }
        None => outln!(
            t,
            "rear axle: the tie rod is a toe link, no steer sweep (no steer.csv)"
        ),
    }
    outln!(t, "wrote {}", out.display());
    emit(&t)
}

/// `ridesim compare DESIGN DESIGN...`: overlaid camber and toe curves
/// (the paper's Figs. 9-10), compare.csv and ranges side by side.
pub fn run_compare(args: CompareArgs) -> anyhow::Result<()> {
    let designs = args
        .designs
        .iter()
        .map(|path| Ok((path.display().to_string(), load_design(path)?)))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let progress = super::TerminalProgress::new(args.quiet);
    let report = compare_designs(&designs, &args.bump, &args.out, &progress)?;
    emit(&report)
}

/// Compares designs held in memory, each with its origin (a file name or a
/// label, used in messages; e.g. an optimizer's original, paper and
/// optimized designs): writes `compare.csv`, `camber.png` and `toe.png` to
/// `out` over the bump sweep `bump`, and returns the side-by-side range
/// table that `ridesim compare` prints. Nothing is written if any design
/// fails to solve.
pub fn compare_designs(
    designs: &[(String, Design)],
    bump: &SweepRange,
    out: &Path,
    progress: &dyn Progress,
) -> anyhow::Result<String> {
    progress.start(designs.len() as u64, "solving designs");
    let mut solved = Vec::with_capacity(designs.len());
    for (origin, design) in designs {
        solved.push(solve_design(design.clone(), origin.clone(), bump)?);
        progress.advance(1);
    }
    progress.finish();
    write_comparison(&solved, bump, out)
}

/// Each design's label in the legends, the table and compare.csv: its
/// name, or, where two designs share a name, "name (origin)" (the file path).
fn compare_labels(solved: &[Solved]) -> Vec<String> {
    solved
        .iter()
        .map(|s| {
            let shared = solved
                .iter()
                .filter(|o| o.design.name == s.design.name)
                .count()
                > 1;
            if shared {
                format!("{} ({})", s.design.name, s.origin)
            } else {
                s.design.name.clone()
            }
        })
        .collect()
}

fn write_comparison(solved: &[Solved], bump: &SweepRange, out: &Path) -> anyhow::Result<String> {
    let labels = compare_labels(solved);
    let overlay = |q: Quantity, fig: &str| {
        let curves: Vec<(String, Vec<(f64, f64)>)> = solved
            .iter()
            .zip(&labels)
            .map(|(s, l)| (l.clone(), s.bump.curve(q)))
            .collect();
        curve_chart(&format!("{} vs bump travel ({fig})", q.title()), q, &curves)
    };
    let camber = overlay(Quantity::Camber, "cf. paper Fig. 10");
    let toe = overlay(Quantity::Toe, "cf. paper Fig. 9");
    let mut rows = Vec::new();
    for (s, label) in solved.iter().zip(&labels) {
        for q in Quantity::ALL {
            rows.push(vec![
                label.clone(),
                q.name().to_string(),
                csv_number(s.bump.static_value(q)),
                csv_number(s.bump.min(q)),
                csv_number(s.bump.max(q)),
                csv_number(s.bump.range(q)),
            ]);
        }
    }
    ensure_dir(out)?;
    write_csv(
        &out.join("compare.csv"),
        &["design", "quantity", "static", "min", "max", "range"],
        rows,
    )?;
    write_line_chart(&camber, &out.join("camber.png"))?;
    write_line_chart(&toe, &out.join("toe.png"))?;

    let mut t = String::new();
    outln!(t, "range (max - min) over bump {} mm:", bump);
    let width = labels.iter().map(String::len).max().unwrap_or(0).max(11);
    out!(t, "{:<30}", "quantity");
    for label in &labels {
        out!(t, " {label:>width$}");
    }
    outln!(t);
    for q in Quantity::ALL {
        out!(t, "{:<30}", q.name());
        for s in solved {
            out!(t, " {}", fmt_opt(s.bump.range(q), width));
        }
        outln!(t);
    }
    for (s, label) in solved.iter().zip(&labels) {
        outln!(t, "  {label} = {}", s.origin);
    }
    outln!(t, "wrote {}", out.display());
    Ok(t)
}
