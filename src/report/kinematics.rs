//! `ridesim kinematics` and `ridesim compare` as data: bump.csv and
//! steer.csv, the curves against bump and rack travel, the linkage drawing,
//! the designs' comparison (compare.csv, camber.png, toe.png) and the
//! printed tables.

use std::path::Path;

use crate::kinematics::steering::SteerGeometry;
use crate::kinematics::summary::AntiSweep;
use crate::kinematics::Summary;
use crate::kinematics::{
    Axle, BumpSweep, Design, Hardpoints, KinematicsError, Linkage, Pose, Quantity, SteerPoint,
    SteerSweep, SweepRange, STEER_CSV_COLUMNS,
};
use crate::report::chart::linkage::linkage_views;
use crate::report::chart::{Figure, LegendPosition, LineChart, LineStyle, Panels, Series};
use crate::report::output::Output;
use crate::report::summary::{
    roll_figure, roll_numbers, summary_comparison_table, summary_comparison_text, summary_table,
    summary_text, with_anti, with_steer_geometry, DesignSummary,
};
use crate::report::table::{csv_number, NumberTable, Table};
use crate::report::text::{fmt_opt, outln};

/// Pixel size of one linkage view.
pub const LINKAGE_PANEL_PX: (u32, u32) = (900, 800);

/// Pixel size of steer.png (toe and camber against rack travel).
pub const STEER_FIGURE_PX: (u32, u32) = (1800, 650);

/// A design's solved kinematics, as `ridesim kinematics` reports them.
pub struct DesignKinematics<'a> {
    pub design: &'a Design,
    /// The linkage's hardpoints (drawn in linkage.png).
    pub hardpoints: &'a Hardpoints,
    pub bump_range: &'a SweepRange,
    pub bump: &'a BumpSweep,
    pub steer_range: &'a SweepRange,
    /// `None` for a rear axle (its tie rod is a toe link).
    pub steer: Option<&'a SteerSweep>,
    /// The poses drawn in linkage.png, (legend label, pose), the first solid.
    pub poses: &'a [(String, Pose)],
    /// The suspension summary (CONVENTIONS §11) with its roll sweep and
    /// the columns it adds to bump.csv and steer.csv.
    pub summary: Option<&'a DesignSummary>,
}

/// A design's solved linkage and sweeps, as `ridesim kinematics` (and
/// the Python API's `kinematics`) compute them.
pub struct DesignSweeps {
    pub linkage: Linkage,
    pub bump: BumpSweep,
    /// The steer sweep's range (the default when none was asked for).
    pub steer_range: SweepRange,
    /// `None` for a rear axle (its tie rod is a toe link).
    pub steer: Option<SteerSweep>,
}

/// Why a design's sweeps failed, each naming the design's `origin` (its
/// file, or a label) and the sweep; the cause follows in the chain.
#[derive(Debug, thiserror::Error)]
pub enum SweepsError {
    #[error("{origin}: design does not solve")]
    Assembly {
        origin: String,
        #[source]
        source: Box<KinematicsError>,
    },
    #[error("{origin}: bump sweep {range}")]
    Bump {
        origin: String,
        range: SweepRange,
        #[source]
        source: Box<KinematicsError>,
    },
    #[error("{origin}: steer sweep {range}")]
    Steer {
        origin: String,
        range: SweepRange,
        #[source]
        source: Box<KinematicsError>,
    },
    #[error("--steer {range}: {origin} is a rear design (axle = \"rear\"), which has no steering; leave out --steer")]
    RearSteer { origin: String, range: SweepRange },
}

/// The linkage of `design` (from `origin`), assembled at the design
/// position.
pub fn assemble(design: &Design, origin: &str) -> Result<Linkage, SweepsError> {
    Linkage::new(design).map_err(|source| SweepsError::Assembly {
        origin: origin.to_string(),
        source: Box::new(source),
    })
}

/// The linkage of `design` (from `origin`) and its bump sweep over `range`.
pub fn solve_bump(
    design: &Design,
    origin: &str,
    range: &SweepRange,
) -> Result<(Linkage, BumpSweep), SweepsError> {
    let linkage = assemble(design, origin)?;
    let bump = linkage
        .bump_sweep(range)
        .map_err(|source| SweepsError::Bump {
            origin: origin.to_string(),
            range: *range,
            source: Box::new(source),
        })?;
    Ok((linkage, bump))
}

/// The bump sweep over `bump` and, for a front design, the steer sweep
/// over `steer` (default [`SweepRange::default_steer`]); a steer range
/// asked of a rear design is refused.
pub fn design_sweeps(
    design: &Design,
    origin: &str,
    bump: &SweepRange,
    steer: Option<&SweepRange>,
) -> Result<DesignSweeps, SweepsError> {
    let (linkage, bump) = solve_bump(design, origin, bump)?;
    let steer_range = steer.copied().unwrap_or_else(SweepRange::default_steer);
    let steer = match (design.axle, steer) {
        (Axle::Front, _) => {
            Some(
                linkage
                    .steer_sweep(&steer_range)
                    .map_err(|source| SweepsError::Steer {
                        origin: origin.to_string(),
                        range: steer_range,
                        source: Box::new(source),
                    })?,
            )
        }
        (Axle::Rear, None) => None,
        (Axle::Rear, Some(range)) => {
            return Err(SweepsError::RearSteer {
                origin: origin.to_string(),
                range: *range,
            })
        }
    };
    Ok(DesignSweeps {
        linkage,
        bump,
        steer_range,
        steer,
    })
}

/// The static value (at the design position) of every [`Quantity`] the
/// design reports, by its bump.csv column (a strut's four strut columns
/// last; a double wishbone has none); `None` where the quantity is
/// undefined there.
pub fn static_values(bump: &BumpSweep) -> Vec<(&'static str, Option<f64>)> {
    bump.quantities()
        .into_iter()
        .map(|q| (q.name(), bump.static_value(q)))
        .collect()
}

/// bump.csv: travel and every [`Quantity`] the design reports (a strut's
/// four strut columns last; a double wishbone has none), one row per
/// sweep point.
pub fn bump_numbers(bump: &BumpSweep) -> NumberTable {
    let quantities = bump.quantities();
    let mut t = NumberTable {
        header: bump.csv_columns(),
        columns: Vec::with_capacity(quantities.len() + 1),
    };
    t.columns
        .push(bump.points.iter().map(|p| Some(p.travel_mm)).collect());
    for q in quantities {
        t.columns
            .push(bump.points.iter().map(|p| q.value(p)).collect());
    }
    t
}

/// steer.csv: rack travel, toe and camber of both wheels.
pub fn steer_numbers(steer: &SteerSweep) -> NumberTable {
    NumberTable::from_rows(
        &STEER_CSV_COLUMNS,
        steer.points.iter().map(|p| p.csv_values().map(Some)),
    )
}

/// Puts the legend in a corner the curves leave free (a box of 40 % of
/// the width and 25 % of the height); where none is free, adds headroom
/// above the curves for it.
pub(crate) fn place_legend(chart: &mut LineChart) {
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

/// One quantity against bump travel, a curve per (label, points); the
/// first solid, the others dashed.
pub fn curve_chart(title: &str, q: Quantity, curves: &[(String, Vec<(f64, f64)>)]) -> LineChart {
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

/// The charts against bump travel, with their file names: camber, toe,
/// caster, KPI, roll-centre height (to ground and to body), half-track.
pub fn bump_charts(name: &str, bump: &BumpSweep) -> Vec<(&'static str, LineChart)> {
    let one = |q: Quantity| {
        curve_chart(
            &format!("{name}: {} vs bump travel", q.title()),
            q,
            &[(name.to_string(), bump.curve(q))],
        )
    };
    let mut rc = LineChart::new(
        format!("{name}: roll-centre height vs bump travel"),
        "travel (mm, + bump)",
        "roll-centre height (mm)",
    );
    rc.series.push(Series::new(
        "to ground",
        bump.curve(Quantity::RollCenterHeightGround),
    ));
    rc.series.push(
        Series::new("to body", bump.curve(Quantity::RollCenterHeightBody)).style(LineStyle::Dashed),
    );
    place_legend(&mut rc);
    vec![
        ("camber.png", one(Quantity::Camber)),
        ("toe.png", one(Quantity::Toe)),
        ("caster.png", one(Quantity::Caster)),
        ("kpi.png", one(Quantity::Kpi)),
        ("roll_center.png", rc),
        ("half_track.png", one(Quantity::HalfTrackChange)),
    ]
}

/// steer.png: toe and camber of both wheels against rack travel.
pub fn steer_figure(name: &str, steer: &SteerSweep) -> Panels {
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
    let pts = |f: fn(&SteerPoint) -> f64| -> Vec<(f64, f64)> {
        steer.points.iter().map(|p| (p.rack_mm, f(p))).collect()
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
    Panels {
        charts: vec![toe, camber],
        columns: 2,
        size_px: STEER_FIGURE_PX,
    }
}

/// The caption of a pose at `travel_mm` of wheel travel (+ is bump, see
/// CONVENTIONS): "design (0 mm)", "bump +30 mm", "rebound -30 mm".
pub fn pose_label(travel_mm: f64) -> String {
    if travel_mm > 0.0 {
        format!("bump +{travel_mm} mm")
    } else if travel_mm < 0.0 {
        format!("rebound {travel_mm} mm")
    } else {
        "design (0 mm)".to_string()
    }
}

/// The travels drawn besides the design pose in linkage.png: the sweep's
/// largest bump and its largest rebound, each when the sweep reaches it
/// (a sweep of 10..50 mm has no rebound pose), in that order.
pub fn pose_travels(sweep: &[f64]) -> Vec<f64> {
    let max = sweep.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = sweep.iter().copied().fold(f64::INFINITY, f64::min);
    let mut out = Vec::new();
    if max > 0.0 {
        out.push(max);
    }
    if min < 0.0 {
        out.push(min);
    }
    out
}

/// linkage.png: the front and side views of `poses`, side by side.
pub fn linkage_figure(
    name: &str,
    hardpoints: &Hardpoints,
    radius_mm: f64,
    poses: &[(String, Pose)],
) -> Panels {
    let pose_refs: Vec<(&str, Pose)> = poses.iter().map(|(l, p)| (l.as_str(), *p)).collect();
    let views = linkage_views(name, hardpoints, radius_mm, &pose_refs, LINKAGE_PANEL_PX);
    Panels {
        charts: views.to_vec(),
        columns: 2,
        size_px: (2 * LINKAGE_PANEL_PX.0, LINKAGE_PANEL_PX.1),
    }
}

/// bump.csv and steer.csv as `kinematics` writes them: with the vehicle
/// inputs, bump.csv gains the anti-percentages against travel (`anti`)
/// and steer.csv the steering geometry's columns (`steer_geometry`).
pub fn sweep_tables(
    bump: &BumpSweep,
    steer: Option<&SteerSweep>,
    anti: Option<&AntiSweep>,
    steer_geometry: Option<&[SteerGeometry]>,
) -> (NumberTable, Option<NumberTable>) {
    let mut bump = bump_numbers(bump);
    if let Some(anti) = anti {
        with_anti(&mut bump, anti);
    }
    let steer = steer.map(|s| {
        let mut t = steer_numbers(s);
        if let Some(geometry) = steer_geometry {
            with_steer_geometry(&mut t, geometry);
        }
        t
    });
    (bump, steer)
}

/// The files of `ridesim kinematics`, in writing order: bump.csv,
/// steer.csv (front axle), the bump charts, steer.png (front), linkage.png.
pub fn outputs(k: &DesignKinematics) -> Vec<Output> {
    let name = &k.design.name;
    let (bump, steer) = sweep_tables(
        k.bump,
        k.steer,
        k.summary.map(|sum| &sum.anti),
        k.summary.and_then(|sum| sum.steer.as_deref()),
    );
    let mut out = vec![Output::table("bump.csv", bump.to_table())];
    if let Some(steer) = steer {
        out.push(Output::table("steer.csv", steer.to_table()));
    }
    if let Some(sum) = k.summary {
        out.push(Output::table("summary.csv", summary_table(&sum.summary)));
        out.push(Output::table(
            "roll.csv",
            roll_numbers(&sum.roll).to_table(),
        ));
        out.push(Output::figure(
            "roll.png",
            Figure::Panels(roll_figure(name, &sum.roll)),
        ));
    }
    for (file_name, chart) in bump_charts(name, k.bump) {
        out.push(Output::figure(file_name, Figure::Chart(chart)));
    }
    if let Some(s) = k.steer {
        out.push(Output::figure(
            "steer.png",
            Figure::Panels(steer_figure(name, s)),
        ));
    }
    out.push(Output::figure(
        "linkage.png",
        Figure::Panels(linkage_figure(
            name,
            k.hardpoints,
            k.design.wheel.loaded_radius_mm,
            k.poses,
        )),
    ));
    out
}

/// The printed table of `ridesim kinematics`: static value, min, max and
/// range of every quantity, the steer sweep's ends, and the output folder.
pub fn summary(k: &DesignKinematics, out: &Path) -> String {
    let design = k.design;
    let b = k.bump;
    let mut t = String::new();
    outln!(
        t,
        "{} ({}): bump {} mm, {} points",
        design.name,
        design.axle.name(),
        k.bump_range,
        b.points.len()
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
    for q in b.quantities() {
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
    match k.steer {
        Some(s) => {
            if let (Some(a), Some(z)) = (s.points.first(), s.points.last()) {
                outln!(
                    t,
                    "steer {} mm: toe right {:.4} .. {:.4} deg, left {:.4} .. {:.4} deg",
                    k.steer_range,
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
    if let Some(sum) = k.summary {
        t.push_str(&summary_text(&sum.summary));
    }
    outln!(t, "wrote {}", out.display());
    t
}

/// One design of a comparison: its name, where it came from (a file or a
/// label) and its bump sweep.
pub struct Compared<'a> {
    pub name: &'a str,
    pub origin: &'a str,
    pub bump: &'a BumpSweep,
    /// Its suspension summary (CONVENTIONS §11), with its own inputs.
    pub summary: Option<&'a Summary>,
}

/// Each design's label in the legends, the table and compare.csv: its
/// name, or, where two designs share a name, "name (origin)".
pub fn compare_labels(designs: &[Compared]) -> Vec<String> {
    designs
        .iter()
        .map(|s| {
            let shared = designs.iter().filter(|o| o.name == s.name).count() > 1;
            if shared {
                format!("{} ({})", s.name, s.origin)
            } else {
                s.name.to_string()
            }
        })
        .collect()
}

/// The files of a comparison, in writing order: compare.csv (static value,
/// min, max and range of every quantity per design), camber.png and
/// toe.png (the curves overlaid, as the paper's Figs. 10 and 9).
pub fn comparison_outputs(designs: &[Compared]) -> Vec<Output> {
    let labels = compare_labels(designs);
    let overlay = |q: Quantity, fig: &str| {
        let curves: Vec<(String, Vec<(f64, f64)>)> = designs
            .iter()
            .zip(&labels)
            .map(|(s, l)| (l.clone(), s.bump.curve(q)))
            .collect();
        curve_chart(&format!("{} vs bump travel ({fig})", q.title()), q, &curves)
    };
    let mut table = Table::new(&["design", "quantity", "static", "min", "max", "range"]);
    for (s, label) in designs.iter().zip(&labels) {
        for q in s.bump.quantities() {
            table.rows.push(vec![
                label.clone(),
                q.name().to_string(),
                csv_number(s.bump.static_value(q)),
                csv_number(s.bump.min(q)),
                csv_number(s.bump.max(q)),
                csv_number(s.bump.range(q)),
            ]);
        }
    }
    let summaries: Vec<&Summary> = designs.iter().filter_map(|d| d.summary).collect();
    let mut out = Vec::new();
    if summaries.len() == designs.len() {
        out.push(Output::table(
            "summary.csv",
            summary_comparison_table(&labels, &summaries),
        ));
    }
    out.extend([
        Output::table("compare.csv", table),
        Output::figure(
            "camber.png",
            Figure::Chart(overlay(Quantity::Camber, "cf. paper Fig. 10")),
        ),
        Output::figure(
            "toe.png",
            Figure::Chart(overlay(Quantity::Toe, "cf. paper Fig. 9")),
        ),
    ]);
    out
}

/// The printed table of a comparison: each quantity's range per design,
/// the designs' origins and the output folder.
pub fn comparison_summary(designs: &[Compared], bump: &SweepRange, out: &Path) -> String {
    let labels = compare_labels(designs);
    let mut t = String::new();
    outln!(t, "range (max - min) over bump {} mm:", bump);
    let width = labels.iter().map(String::len).max().unwrap_or(0).max(11);
    t.push_str(&format!("{:<30}", "quantity"));
    for label in &labels {
        t.push_str(&format!(" {label:>width$}"));
    }
    outln!(t);
    // Every quantity some design reports (a strut's own beside a double
    // wishbone's shown as "-" there).
    let shown = Quantity::ALL
        .into_iter()
        .filter(|q| designs.iter().any(|s| s.bump.quantities().contains(q)));
    for q in shown {
        t.push_str(&format!("{:<30}", q.name()));
        for s in designs {
            t.push_str(&format!(" {}", fmt_opt(s.bump.range(q), width)));
        }
        outln!(t);
    }
    let summaries: Vec<&Summary> = designs.iter().filter_map(|d| d.summary).collect();
    if summaries.len() == designs.len() {
        t.push_str(&summary_comparison_text(&labels, &summaries));
    }
    for (s, label) in designs.iter().zip(&labels) {
        outln!(t, "  {label} = {}", s.origin);
    }
    outln!(t, "wrote {}", out.display());
    t
}
