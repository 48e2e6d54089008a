//! The study as one self-contained HTML page: its tables (numbers to 4
//! significant digits), its charts as inline SVG drawn by the same code as
//! the PNGs ([`super::chart::svg`]) with their font embedded. Inline CSS,
//! no script, nothing outside the page; sections break into pages in print.
//!
//! The page is built from data: the CSV files as [`Table`]s of text cells
//! (read by the command line through `config::results`) and the designs.
//! A section whose files are absent says which, and the rest is rendered.

mod folders;
mod full_car;
mod ride;
mod sensitivity;
mod summary;

pub use folders::{
    frf_overlays, is_png, render_folders, unrecorded_text, FolderPage, FolderReport, InputState,
    OVERLAID_GAINS, SHOWN_ROWS, UNFOLDED_SPEEDS,
};
pub use sensitivity::sensitivity_block;

use std::fmt::Write as _;

use crate::kinematics::{Design, Hardpoint};

use super::chart::svg::line_chart_svg;
use super::chart::{LegendPosition, LineChart, PlotError, Series};

/// One CSV file's header and rows, as text cells.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Table {
    pub headers: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

impl Table {
    /// A table of the text `headers` and `rows` (the tests' tables).
    #[cfg(test)]
    pub(crate) fn of_text(headers: &[&str], rows: &[&[&str]]) -> Table {
        Table {
            headers: headers.iter().map(|h| h.to_string()).collect(),
            rows: rows
                .iter()
                .map(|r| r.iter().map(|c| c.to_string()).collect())
                .collect(),
        }
    }

    /// The index of column `name`.
    pub fn col(&self, name: &str) -> Option<usize> {
        self.headers.iter().position(|h| h == name)
    }

    /// Column `name` as numbers (unparseable cells are NaN); empty when absent.
    pub fn numbers(&self, name: &str) -> Vec<f64> {
        match self.col(name) {
            Some(i) => self
                .rows
                .iter()
                .map(|r| r.get(i).and_then(|c| c.parse().ok()).unwrap_or(f64::NAN))
                .collect(),
            None => Vec::new(),
        }
    }

    /// Points (x, y) of two columns, non-finite pairs dropped.
    pub fn xy(&self, x: &str, y: &str, scale: f64) -> Vec<(f64, f64)> {
        self.numbers(x)
            .into_iter()
            .zip(self.numbers(y))
            .filter(|(a, b)| a.is_finite() && b.is_finite())
            .map(|(a, b)| (a, b * scale))
            .collect()
    }
}

/// One speed of a ride run: its folder name (e.g. `40kmh`) and files.
#[derive(Debug, Clone, Default)]
pub struct SpeedFiles {
    pub name: String,
    pub time_history: Option<Table>,
    pub frf: Option<Table>,
}

/// Everything the page shows; `None` / empty = not in the results folder.
#[derive(Debug, Clone, Default)]
pub struct ReportInput {
    pub version: String, // the header's lines:
    pub command: String,
    /// The study's seed and where it is from (its recorded file); `None`
    /// when no record leads to it, and the header gives none.
    pub seed: Option<(u64, String)>,
    pub date: String,
    pub designs: Vec<Design>, // paper-original, paper-optimized, the GA design(s)
    pub bump: Vec<(String, Table)>, // each design's kinematics/<design>/bump.csv
    /// Each design's kinematics/<design>/summary.csv (CONVENTIONS §11).
    pub summaries: Vec<(String, Table)>,
    pub sensitivity: Option<Table>,
    /// The GA's `optimize/<design>/convergence.csv` and `archive.csv`.
    pub convergence: Option<Table>,
    pub ga_archive: Option<Table>,
    /// NSGA-II's `pareto.csv` (from `optimize/` or `optimize-nsga2/`) and
    /// `optimize-nsga2/<design>/convergence.csv`.
    pub pareto: Option<Table>,
    pub nsga2_convergence: Option<Table>,
    /// `paper/summary.csv` and its speeds' folders.
    pub paper_summary: Option<Table>,
    pub paper_speeds: Vec<SpeedFiles>,
    pub speed_sweep: Option<Table>,
    pub ride_compare: Option<Table>,
    pub ride_delta: Option<Table>,
    /// `full-car-designs/compare.csv` (the study's step 9).
    pub full_car_compare: Option<Table>,
    /// `optimize-ride/<design>/alignment_in_ride.csv` and `ride_check.csv`.
    pub alignment_in_ride: Option<Table>,
    pub ride_check: Option<Table>,
    /// The paper run's road (what it is, and its front track), for its PSD
    /// against the ISO 8608 classes.
    pub road: Option<(String, super::road::RoadTrack)>,
    /// Sections whose results folder was not made from the input the page
    /// shows for it (see [`super::inputs_check`]), one sentence each.
    pub input_disagreements: Vec<String>,
}

/// The mark in every page's head by which ridesim knows a page as its own
/// (`report --out` replaces no other file).
pub const GENERATOR_META: &str = "<meta name=\"generator\" content=\"ridesim\">";

/// Whether `head` (a file's first bytes) is the start of a page ridesim
/// wrote: it holds [`GENERATOR_META`], or (pages written before it) the
/// head every page had.
pub fn is_ridesim_page(head: &[u8]) -> bool {
    let text = String::from_utf8_lossy(head);
    text.contains(GENERATOR_META)
        || (text.starts_with("<!DOCTYPE html>")
            && text.contains("<title>ridesim study report</title>"))
}

/// The box listing [`ReportInput::input_disagreements`], or "".
fn disagreements_box(input: &ReportInput) -> String {
    if input.input_disagreements.is_empty() {
        return String::new();
    }
    let mut s = String::from(
        "<div class=\"missing\"><strong>Sections whose inputs disagree.</strong> Each results folder records the files it was made from (its provenance.toml); these do not match what the page shows beside them:<ul>",
    );
    for d in &input.input_disagreements {
        let _ = write!(s, "<li>{}</li>", escape(d));
    }
    s.push_str("</ul></div>\n");
    s
}

/// The chart size in the page (pixels of the SVG's own coordinates; the
/// CSS scales it to the column width).
pub const CHART_SIZE: (u32, u32) = (900, 460);

/// A number as the page shows it: 4 significant digits (scientific below
/// 1e-3 and from 1e6), so that it equals its CSV value to that precision;
/// text is escaped.
pub fn fmt_cell(cell: &str) -> String {
    if cell.parse::<i64>().is_ok() {
        return escape(cell);
    }
    match cell.parse::<f64>() {
        Ok(v) if v.is_finite() => fmt_num(v),
        _ => escape(cell),
    }
}

/// `v` to 4 significant digits.
pub fn fmt_num(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-3..1e6).contains(&a) {
        return format!("{v:.3e}");
    }
    let mag = a.log10().floor() as i32;
    let decimals = (3 - mag).max(0) as usize;
    format!("{v:.decimals$}")
}

/// A length in mm to 0.01 mm (a hardpoint, or its change): design files
/// carry hundredths, which 4 significant digits would drop above 100 mm.
pub fn fmt_mm(v: f64) -> String {
    let s = format!("{v:.2}");
    if s == "-0.00" {
        "0.00".into()
    } else {
        s
    }
}

/// HTML-escapes `s`.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A CSV column name as a table heading with its unit, from the unit
/// suffix the CSV columns carry (`_m_s2`, `_deg`, ...).
pub fn heading(col: &str) -> String {
    const UNITS: [(&str, &str); 17] = [
        ("_m_s1_75", "m/s^1.75"),
        ("_m_s2", "m/s²"),
        ("_rad_s2", "rad/s²"),
        ("_m_per_km", "m/km"),
        ("_per_mm", "1/mm"),
        ("_change_pct", "%"),
        ("_pct", "%"),
        ("_kmh", "km/h"),
        ("_deg", "°"),
        ("_mm", "mm"),
        ("_hz", "Hz"),
        ("_s", "s"),
        ("_m", "m"),
        ("_n", "N"),
        ("_over_static_front", "ratio to static"),
        ("_over_static_rear", "ratio to static"),
        ("_fraction_front", "fraction of time"),
    ];
    for (suffix, unit) in UNITS {
        if let Some(stem) = col.strip_suffix(suffix) {
            let extra = match suffix {
                "_over_static_front" | "_fraction_front" => " front",
                "_over_static_rear" => " rear",
                _ => "",
            };
            return format!("{}{extra} ({unit})", stem.replace('_', " "));
        }
    }
    if col.ends_with("_fraction_rear") {
        return format!(
            "{} rear (fraction of time)",
            col.trim_end_matches("_fraction_rear").replace('_', " ")
        );
    }
    col.replace('_', " ")
}

/// An HTML table of the named columns of `t` (all rows), with `id`; each
/// cell carries its CSV column in `data-col`, so a reader (or a test) can
/// match it to the file.
pub fn csv_table(id: &str, caption: &str, t: &Table, cols: &[&str]) -> String {
    let cols: Vec<(&str, usize)> = cols
        .iter()
        .filter_map(|c| t.col(c).map(|i| (*c, i)))
        .collect();
    let mut s = format!(
        "<div class=\"scroll\"><table id=\"{id}\"><caption>{}</caption><thead><tr>",
        escape(caption)
    );
    for (c, _) in &cols {
        let _ = write!(s, "<th>{}</th>", escape(&heading(c)));
    }
    s.push_str("</tr></thead><tbody>");
    for row in &t.rows {
        s.push_str("<tr>");
        for (c, i) in &cols {
            let cell = row.get(*i).map(String::as_str).unwrap_or("");
            let _ = write!(s, "<td data-col=\"{c}\">{}</td>", fmt_cell(cell));
        }
        s.push_str("</tr>");
    }
    s.push_str("</tbody></table></div>\n");
    s
}

/// A note that a section's file is not in the results folder.
pub fn missing(what: &str) -> String {
    format!(
        "<p class=\"missing\">Missing: <code>{}</code> is not in this results folder; this part is not shown.</p>\n",
        escape(what)
    )
}

/// A chart as an inline SVG figure.
pub fn figure(chart: &LineChart) -> Result<String, PlotError> {
    let svg = line_chart_svg(chart, CHART_SIZE)?;
    // The XML prolog is not needed (nor allowed) inside HTML.
    let svg = match svg.find("<svg") {
        Some(i) => &svg[i..],
        None => &svg[..],
    };
    Ok(format!("<figure>{svg}</figure>\n"))
}

const CSS: &str = "
body{font-family:sans-serif;margin:0 auto;padding:0 16px;max-width:1200px;color:#222;line-height:1.4}
header{border-bottom:2px solid #444;margin-bottom:1em}
h1{font-size:1.6em}h2{font-size:1.3em;border-bottom:1px solid #bbb;margin-top:1.6em}
table{border-collapse:collapse;margin:0.6em 0;font-size:0.85em}
th,td{border:1px solid #ccc;padding:2px 6px;text-align:right}
th{background:#eee}td:first-child,th:first-child,.definition{text-align:left}
caption{text-align:left;font-weight:bold;padding:4px 0}
.scroll{overflow-x:auto;max-width:100%}
figure{margin:0.6em 0}
svg,img.file{max-width:100%;height:auto;display:block}
.grid{display:grid;grid-template-columns:repeat(auto-fit,minmax(420px,1fr));gap:8px}
summary{cursor:pointer;font-weight:bold;margin:0.6em 0}
.missing{background:#fff3cd;border:1px solid #e0c060;padding:6px}
.finding{background:#eef4ff;border-left:4px solid #4a7bd0;padding:6px 10px}
@media (max-width:700px){.grid{grid-template-columns:1fr}body{padding:0 6px}}
@media print{section{break-before:page}section:first-of-type{break-before:auto}figure,table{break-inside:avoid}.scroll{overflow:visible}}
";

/// The charts' font, embedded in the page (a data URL): the SVG charts'
/// text is laid out (legend boxes, label areas) with this font's measures,
/// so the browser must draw it with the same font.
pub const CHART_FONT_FAMILY: &str = "ridesim-chart";

/// The `@font-face` rule of [`CHART_FONT_FAMILY`], and the rule that gives
/// it to every chart's text.
pub fn chart_font_css() -> String {
    use base64::Engine as _;
    format!(
        "@font-face{{font-family:\"{CHART_FONT_FAMILY}\";src:url(data:font/ttf;base64,{}) format(\"truetype\")}}\nsvg text{{font-family:\"{CHART_FONT_FAMILY}\",sans-serif}}\n",
        base64::engine::general_purpose::STANDARD.encode(super::chart::glyphs::FONT_TTF)
    )
}

/// The whole page.
pub fn render(input: &ReportInput) -> Result<String, PlotError> {
    let mut s = String::from("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<meta name=\"generator\" content=\"ridesim\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>ridesim study report</title>\n<style>");
    s.push_str(CSS);
    s.push_str(&chart_font_css());
    s.push_str("</style></head><body>\n<header><h1>ridesim: the ride-comfort study</h1>\n<p>");
    let _ = write!(
        s,
        "ridesim {} &middot; command <code>{}</code>{} &middot; date {} (UTC)",
        escape(&input.version),
        escape(&input.command),
        input
            .seed
            .as_ref()
            .map(|(v, from)| format!(" &middot; seed {v} ({})", escape(from)))
            .unwrap_or_default(),
        escape(&input.date)
    );
    s.push_str("</p></header>\n");
    s.push_str(&disagreements_box(input));
    s.push_str(&designs_section(input));
    s.push_str(&kinematics_section(input)?);
    s.push_str(&sensitivity::sensitivity_section(input));
    s.push_str(&optimization_section(input)?);
    s.push_str(&ride::ride_section(input)?);
    s.push_str(&ride::speed_section(input)?);
    s.push_str(&ride::designs_ride_section(input)?);
    s.push_str(&ride::road_section(input)?);
    s.push_str(&ride::headline_section(input));
    s.push_str(&full_car::full_car_section(input)?);
    s.push_str("</body></html>\n");
    Ok(s)
}

fn designs_section(input: &ReportInput) -> String {
    let mut s = String::from("<section id=\"designs\"><h2>1. The designs</h2>\n");
    if input.designs.is_empty() {
        s.push_str(&missing("the design files"));
        s.push_str("</section>\n");
        return s;
    }
    s.push_str(&hardpoints_table(&input.designs));
    s.push_str("</section>\n");
    s
}

/// The hardpoints of `designs` (mm, to 0.01 mm), each one's change from
/// the first beside them.
pub fn hardpoints_table(designs: &[Design]) -> String {
    let mut s = String::from("<p>Hardpoints of the front-right corner in mm (x rearward, y outboard, z up; origin on the vehicle centre line).");
    if designs.len() > 1 {
        s.push_str(" &Delta; is each design's change from the first.");
    }
    s.push_str("</p>\n");
    let Some(base) = designs.first() else {
        return String::new();
    };
    s.push_str("<div class=\"scroll\"><table id=\"hardpoints\"><caption>Hardpoints (mm)</caption><thead><tr><th>point</th><th>axis</th>");
    for d in designs {
        let _ = write!(s, "<th>{} (mm)</th>", escape(&d.name));
    }
    for d in designs.iter().skip(1) {
        let _ = write!(s, "<th>&Delta; {} (mm)</th>", escape(&d.name));
    }
    s.push_str("</tr></thead><tbody>");
    for p in Hardpoint::ALL {
        let Some(b) = base.hardpoints.get(p) else {
            continue;
        };
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            let _ = write!(s, "<tr><td>{}</td><td>{axis}</td>", p.name());
            for d in designs {
                let v = d.hardpoints.get(p).map(|v| v[k]);
                let _ = write!(
                    s,
                    "<td>{}</td>",
                    v.map(fmt_mm).unwrap_or_else(|| "-".into())
                );
            }
            for d in designs.iter().skip(1) {
                let dv = d.hardpoints.get(p).map(|v| v[k] - b[k]);
                let text = match dv {
                    Some(x) if x.abs() < 1e-9 => String::new(),
                    Some(x) => format!("<b>{}</b>", fmt_mm(x)),
                    None => "-".into(),
                };
                let _ = write!(s, "<td>{text}</td>");
            }
            s.push_str("</tr>");
        }
    }
    s.push_str("</tbody></table></div>\n");
    s
}

/// The bump-sweep quantities shown: CSV column, chart title, axis label.
const KINEMATIC: [(&str, &str, &str); 6] = [
    ("camber_deg", "Camber against travel", "camber (deg)"),
    ("toe_deg", "Toe against travel", "toe (deg)"),
    ("caster_deg", "Caster against travel", "caster (deg)"),
    ("kpi_deg", "KPI against travel", "KPI (deg)"),
    (
        "roll_center_height_ground_mm",
        "Roll-centre height against travel",
        "roll-centre height above ground (mm)",
    ),
    (
        "half_track_change_mm",
        "Half-track change against travel",
        "half-track change (mm)",
    ),
];

/// (min, max) of the finite values.
pub fn min_max(v: &[f64]) -> Option<(f64, f64)> {
    v.iter().filter(|x| x.is_finite()).fold(None, |acc, &x| {
        Some(match acc {
            None => (x, x),
            Some((a, b)) => (a.min(x), b.max(x)),
        })
    })
}

fn kinematics_section(input: &ReportInput) -> Result<String, PlotError> {
    let mut s = String::from("<section id=\"kinematics\"><h2>2. Kinematics over bump</h2>\n");
    if input.bump.is_empty() {
        s.push_str(&missing("kinematics/<design>/bump.csv"));
        s.push_str("</section>\n");
        return Ok(s);
    }
    s.push_str(&bump_block(&input.bump)?);
    s.push_str(&summary::study_summary_block(&input.summaries));
    s.push_str("</section>\n");
    Ok(s)
}

/// The bump sweeps' charts (designs overlaid) and their ranges table.
pub fn bump_block(bump: &[(String, Table)]) -> Result<String, PlotError> {
    let mut s = String::from("<div class=\"grid\">");
    for (col, title, label) in KINEMATIC {
        let mut chart = LineChart::new(title, "travel (mm)", label);
        chart.legend = LegendPosition::UpperLeft;
        for (i, (name, t)) in bump.iter().enumerate() {
            chart
                .series
                .push(Series::new(name.clone(), t.xy("travel_mm", col, 1.0)).color(i));
        }
        s.push_str(&figure(&chart)?);
    }
    s.push_str("</div>\n<div class=\"scroll\"><table id=\"ranges\"><caption>Ranges over the sweep (max - min of bump.csv)</caption><thead><tr><th>design</th><th>quantity</th><th>min</th><th>max</th><th>range</th></tr></thead><tbody>");
    for (name, t) in bump {
        for (col, _, _) in KINEMATIC {
            if let Some((lo, hi)) = min_max(&t.numbers(col)) {
                let _ = write!(
                    s,
                    "<tr><td>{}</td><td data-col=\"{col}\">{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                    escape(name),
                    escape(&heading(col)),
                    fmt_num(lo),
                    fmt_num(hi),
                    fmt_num(hi - lo)
                );
            }
        }
    }
    s.push_str("</tbody></table></div>\n");
    Ok(s)
}

/// The member of least summary objective (`objective`) of an archive or a
/// front, as (toe range, camber range) of its paper objectives.
fn least_objective_member(t: &Table) -> Option<(f64, f64)> {
    let obj = t.numbers("objective");
    let toe = t.numbers("toe_range_deg");
    let camber = t.numbers("camber_range_deg");
    let i = (0..obj.len())
        .filter(|&i| obj[i].is_finite())
        .min_by(|&a, &b| obj[a].total_cmp(&obj[b]))?;
    Some((*toe.get(i)?, *camber.get(i)?))
}

/// NSGA-II's front in the paper's objectives (toe range against camber
/// range), with the GA's written design (its archive's member of least
/// summary objective) marked.
fn pareto_chart(front: &Table, ga_archive: Option<&Table>) -> Result<String, PlotError> {
    if front.col("toe_range_deg").is_none() || front.col("camber_range_deg").is_none() {
        return Ok(String::new());
    }
    let mut chart = LineChart::new(
        "NSGA-II's Pareto front and the GA's design",
        "toe range (deg)",
        "camber range (deg)",
    );
    let mut pts = front.xy("toe_range_deg", "camber_range_deg", 1.0);
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut f = Series::new(format!("NSGA-II front ({} designs)", pts.len()), pts).color(1);
    f.style = super::chart::LineStyle::LineMarkers;
    chart.series.push(f);
    if let Some((toe, camber)) = ga_archive.and_then(least_objective_member) {
        let mut g = Series::new(
            format!(
                "GA design: toe {} deg, camber {} deg",
                fmt_num(toe),
                fmt_num(camber)
            ),
            vec![(toe, camber)],
        )
        .color(0);
        g.style = super::chart::LineStyle::Markers;
        g.width = 6;
        chart.series.push(g);
    }
    chart.legend = LegendPosition::UpperRight;
    figure(&chart)
}

fn optimization_section(input: &ReportInput) -> Result<String, PlotError> {
    let mut s = String::from("<section id=\"optimization\"><h2>4. Optimization</h2>\n");
    match &input.convergence {
        None => s.push_str(&missing("optimize/<design>/convergence.csv")),
        Some(t) => s.push_str(&convergence_block(t, "GA convergence")?),
    }
    if let (Some(ga), Some(nsga2)) = (&input.convergence, &input.nsga2_convergence) {
        let mut chart = LineChart::new(
            "GA against NSGA-II: best summary objective found",
            "generation",
            "objective (weighted, dimensionless)",
        );
        chart.series.push(
            Series::new(
                "GA, best so far",
                ga.xy("generation", "best_so_far_objective", 1.0),
            )
            .color(0),
        );
        chart.series.push(
            Series::new(
                "NSGA-II, best so far",
                nsga2.xy("generation", "best_so_far_objective", 1.0),
            )
            .color(1),
        );
        s.push_str(&figure(&chart)?);
    }
    match &input.pareto {
        Some(t) => s.push_str(&pareto_block(t, input.ga_archive.as_ref())?),
        None => s.push_str("<p class=\"missing\">No <code>pareto.csv</code> (optimize/ or optimize-nsga2/): no NSGA-II front in this results folder (run <code>ridesim optimize --method nsga2</code>).</p>\n"),
    }
    s.push_str("</section>\n");
    Ok(s)
}

/// An optimizer's convergence.csv: its chart (`title`) and last generation.
pub fn convergence_block(t: &Table, title: &str) -> Result<String, PlotError> {
    let mut s = String::new();
    let mut chart = LineChart::new(title, "generation", "objective (weighted, dimensionless)");
    for (i, (col, label)) in [
        ("best_objective", "best of generation"),
        ("mean_objective", "mean of generation"),
        ("best_so_far_objective", "best so far"),
    ]
    .iter()
    .enumerate()
    {
        chart
            .series
            .push(Series::new(*label, t.xy("generation", col, 1.0)).color(i));
    }
    s.push_str(&figure(&chart)?);
    let last = Table {
        headers: t.headers.clone(),
        rows: t.rows.last().cloned().into_iter().collect(),
    };
    s.push_str(&csv_table(
        "convergence-last",
        "Last generation (convergence.csv)",
        &last,
        &[
            "generation",
            "unique_evaluations",
            "feasible",
            "best_objective",
            "mean_objective",
            "best_so_far_objective",
        ],
    ));
    Ok(s)
}

/// NSGA-II's front (pareto.csv): its chart (with the GA's design of
/// `ga_archive` marked, when given) and its table, folded away.
pub fn pareto_block(t: &Table, ga_archive: Option<&Table>) -> Result<String, PlotError> {
    let mut s = pareto_chart(t, ga_archive)?;
    let cols: Vec<&str> = t.headers.iter().map(String::as_str).collect();
    // The chart above shows the front; its table is there to look
    // up a design, folded away (no script: details/summary).
    let _ = writeln!(
        s,
        "<details id=\"pareto-details\"><summary>NSGA-II's Pareto front as a table: {} designs (pareto.csv)</summary>",
        t.rows.len()
    );
    s.push_str(&csv_table(
        "pareto",
        "NSGA-II's Pareto front (pareto.csv)",
        t,
        &cols,
    ));
    s.push_str("</details>\n");
    Ok(s)
}
