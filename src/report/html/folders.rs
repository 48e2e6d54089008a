//! The page of any output folder, or of a tree of them (issue 16, item
//! 3): each folder ridesim made is a section, titled from its own record
//! (`provenance.toml`: what produced it, the command line, the inputs)
//! and drawn from the files it holds by the study page's own renderers
//! (hardpoints, bump curves, sensitivity, convergence and front, the
//! ride's speeds, the comfort against speed, the comparison of designs).
//! Nothing on it comes from elsewhere: no study title, no seed and no
//! hardpoints that the folder's record does not lead to. A run of several
//! speeds adds the FRF of every speed on one chart ([`overlay`]); a road
//! folder, and a folder of a kind the page does not know, show the files
//! they hold as they are ([`files`]).

mod files;
mod overlay;

pub use files::{is_png, SHOWN_ROWS};
pub use overlay::{frf_overlays, OVERLAID_GAINS};

use std::fmt::Write as _;

use crate::kinematics::Design;

use super::super::chart::PlotError;
use super::{
    bump_block, chart_font_css, convergence_block, csv_table, escape, hardpoints_table,
    pareto_block, ride, sensitivity_block, SpeedFiles, Table, CSS,
};

/// Past this many speeds a run's per-speed charts are folded away
/// (the comfort-against-speed charts carry the sweep).
pub const UNFOLDED_SPEEDS: usize = 4;

/// One input a folder's record names, as it is now.
#[derive(Debug, Clone, PartialEq)]
pub struct InputState {
    /// The path as recorded (relative to the run's working folder).
    pub path: String,
    /// The first 12 hex digits of its recorded SHA-256.
    pub sha256: String,
    /// `None` when the file is still there with the same bytes; else why
    /// it is not (changed since, or gone).
    pub changed: Option<String>,
}

/// What one output folder holds, read back for its section. `None` /
/// empty = the folder does not hold it.
#[derive(Debug, Clone, Default)]
pub struct FolderReport {
    /// The folder relative to the page's folder (`.` for itself).
    pub path: String,
    /// The command that made it (`run`, `kinematics`, ...): the record's
    /// `produced_by`, a study's step (`study: kinematics`) as its command.
    pub produced_by: String,
    /// The record's command line and ridesim version.
    pub command: String,
    pub version: String,
    pub inputs: Vec<InputState>,
    /// Settings sourced from the folder's own files or its unchanged
    /// inputs (e.g. "seed 1, from scenario x.toml"), one sentence each.
    pub settings: Vec<String>,
    /// The designs whose hardpoints the folder's record leads to: its
    /// unchanged design inputs, then a design it wrote (optimized.toml).
    pub designs: Vec<Design>,
    /// `bump.csv` (a kinematics folder), by design name.
    pub bump: Vec<(String, Table)>,
    /// `steer.csv` of a kinematics folder.
    pub steer: Option<Table>,
    /// A kinematics folder's suspension summary and roll sweep
    /// (`summary.csv`, `roll.csv`).
    pub kinematic_summary: Option<Table>,
    pub roll: Option<Table>,
    /// A `compare` folder's compare.csv (ranges per design and quantity).
    pub kinematic_compare: Option<Table>,
    pub sensitivity: Option<Table>,
    /// An optimize folder: convergence, archive, NSGA-II's front, and its
    /// method as the convergence chart names it.
    pub convergence: Option<Table>,
    pub archive: Option<Table>,
    pub pareto: Option<Table>,
    pub method: String,
    /// A run: summary.csv and its speeds' files.
    pub summary: Option<Table>,
    pub speeds: Vec<SpeedFiles>,
    /// A run of several designs: compare.csv and compare_delta.csv.
    pub ride_compare: Option<Table>,
    pub ride_delta: Option<Table>,
    /// A road folder's roughness.csv.
    pub roughness: Option<Table>,
    /// CSV files shown as they are (first [`SHOWN_ROWS`] rows): every CSV
    /// of a folder of a kind the page does not know, by its path in the
    /// folder.
    pub tables: Vec<(String, Table)>,
    /// PNG files shown as they are (embedded): a road's psd.png and
    /// profile.png, every PNG of a folder of a kind the page does not
    /// know; (path in the folder, bytes).
    pub images: Vec<(String, Vec<u8>)>,
    /// Files meant to be shown as they are that could not be (not CSV, not
    /// PNG), one sentence each.
    pub unreadable: Vec<String>,
    /// The files of the folder the sections above do not draw (its PNGs
    /// and the like), as its record lists them.
    pub other_files: Vec<String>,
}

impl FolderReport {
    /// What the folder is, in a few words, from its record and files: "a
    /// speed sweep, 3 speeds (30-90 km/h)", "kinematics of paper-original".
    pub fn what(&self) -> String {
        match self.produced_by.as_str() {
            "run" if self.ride_compare.is_some() => {
                let n = self.ride_compare.as_ref().map_or(0, |t| {
                    let mut names: Vec<&String> = t
                        .col("design")
                        .map(|i| t.rows.iter().filter_map(|r| r.get(i)).collect())
                        .unwrap_or_default();
                    names.dedup();
                    names.len()
                });
                format!("a ride comparison of {n} designs (`ridesim run` with several designs)")
            }
            "run" => {
                let speeds = self
                    .summary
                    .as_ref()
                    .map(|t| t.numbers("speed_kmh"))
                    .unwrap_or_default();
                let list = speeds.iter().map(|v| format!("{v}")).collect::<Vec<_>>();
                match speeds.len() {
                    0 => "a ride run (no summary.csv)".into(),
                    1 => format!("a ride run at {} km/h", list[0]),
                    n => format!(
                        "a speed sweep, {n} speeds ({}-{} km/h)",
                        list[0],
                        list[n - 1]
                    ),
                }
            }
            "kinematics" => match self.bump.first() {
                Some((name, _)) => format!("kinematics of {name}"),
                None => "kinematics".into(),
            },
            "compare" => "a kinematic comparison of designs".into(),
            "sensitivity" => "a hardpoint sensitivity".into(),
            "optimize" => format!("an optimization ({})", self.method),
            "road" => "a road's roughness".into(),
            other => format!("made by `{other}`"),
        }
    }
}

/// The page of one folder or a tree: its folders, and the folders that
/// hold files but no record.
#[derive(Debug, Clone, Default)]
pub struct FolderPage {
    /// This ridesim's version, the report's command line, the UTC date.
    pub version: String,
    pub command: String,
    pub date: String,
    /// The folder the page is of, as given.
    pub root: String,
    pub folders: Vec<FolderReport>,
    /// Sub-folders holding files but no provenance.toml (not made by
    /// ridesim, or by an older one), relative to the root.
    pub unrecorded: Vec<String>,
}

/// The sentence that says a folder has no record, used on the page and by
/// the command line's error.
pub fn unrecorded_text(folder: &str) -> String {
    format!(
        "{folder}: no provenance.toml (ridesim did not make this folder, or a ridesim older than the record made it): nothing is shown from it, since what produced it cannot be told; re-run the command that made it"
    )
}

/// The page's title: the folder and what it is, or how many folders.
fn title(page: &FolderPage) -> String {
    match page.folders.as_slice() {
        [one] if one.path == "." => format!("{}: {}", page.root, one.what()),
        all => format!("{}: {} output folders", page.root, all.len()),
    }
}

/// The whole page.
pub fn render_folders(page: &FolderPage) -> Result<String, PlotError> {
    let title = title(page);
    let mut s = format!("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<meta name=\"generator\" content=\"ridesim\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>ridesim report: {}</title>\n<style>", escape(&title));
    s.push_str(CSS);
    s.push_str(&chart_font_css());
    let _ = write!(
        s,
        "</style></head><body>\n<header><h1>ridesim report: {}</h1>\n<p>ridesim {} &middot; command <code>{}</code> &middot; date {} (UTC)</p>\n",
        escape(&title),
        escape(&page.version),
        escape(&page.command),
        escape(&page.date)
    );
    if page.folders.len() > 1 {
        s.push_str(
            "<p>The output folders below this one, each from its own provenance.toml:</p><ul>",
        );
        for (i, f) in page.folders.iter().enumerate() {
            let shown = if f.path == "." { &page.root } else { &f.path };
            let _ = write!(
                s,
                "<li>section {}: <code>{}</code>, {}</li>",
                i + 1,
                escape(shown),
                escape(&f.what())
            );
        }
        s.push_str("</ul>\n");
    }
    s.push_str("</header>\n");
    for u in &page.unrecorded {
        let _ = writeln!(
            s,
            "<p class=\"missing\" id=\"unrecorded\">{}</p>",
            escape(&unrecorded_text(u))
        );
    }
    for (i, f) in page.folders.iter().enumerate() {
        // The renderers' table ids, made unique per folder.
        let section = folder_section(f, &page.root)?.replace(" id=\"", &format!(" id=\"f{i}-"));
        let _ = write!(s, "<section id=\"f{i}\">");
        s.push_str(&section);
        s.push_str("</section>\n");
    }
    s.push_str("</body></html>\n");
    Ok(s)
}

/// The record of a folder: its command, version and inputs.
fn record_block(f: &FolderReport) -> String {
    let mut s = format!(
        "<p class=\"record\">Made by <code>{}</code> (ridesim {}, produced_by <code>{}</code>).",
        escape(&f.command),
        escape(&f.version),
        escape(&f.produced_by)
    );
    if f.inputs.is_empty() {
        s.push_str(" It recorded no input file.");
    } else {
        s.push_str(" Inputs:</p><ul>");
        for i in &f.inputs {
            let _ = write!(
                s,
                "<li><code>{}</code> (SHA-256 {}){}</li>",
                escape(&i.path),
                escape(&i.sha256),
                i.changed
                    .as_ref()
                    .map(|c| format!(": <b>{}</b>", escape(c)))
                    .unwrap_or_default()
            );
        }
        s.push_str("</ul><p>");
    }
    for line in &f.settings {
        let _ = write!(s, " {}", escape(line));
    }
    s.push_str("</p>\n");
    s
}

/// A folder's section (its heading, record and what it holds); `root`
/// names the page's own folder.
fn folder_section(f: &FolderReport, root: &str) -> Result<String, PlotError> {
    let shown = if f.path == "." { root } else { f.path.as_str() };
    let mut s = format!(
        "<h2><code>{}</code>: {}</h2>\n",
        escape(shown),
        escape(&f.what())
    );
    s.push_str(&record_block(f));
    let dir = if f.path == "." {
        String::new()
    } else {
        format!("{}/", f.path)
    };
    if !f.designs.is_empty() {
        s.push_str("<h3>Hardpoints</h3>\n");
        s.push_str(&hardpoints_table(&f.designs));
    }
    if !f.bump.is_empty() {
        s.push_str("<h3>Kinematics over bump (bump.csv)</h3>\n");
        s.push_str(&bump_block(&f.bump)?);
    }
    if let Some(t) = &f.steer {
        let cols: Vec<&str> = t.headers.iter().map(String::as_str).collect();
        let _ = writeln!(
            s,
            "<details><summary>Steer sweep: {} rows ({dir}steer.csv)</summary>",
            t.rows.len()
        );
        s.push_str(&csv_table("steer", &format!("{dir}steer.csv"), t, &cols));
        s.push_str("</details>\n");
    }
    let design = f.bump.first().map_or("", |(name, _)| name.as_str());
    s.push_str(&super::summary::folder_summary_block(
        design,
        f.kinematic_summary.as_ref(),
        f.roll.as_ref(),
        &dir,
    )?);
    if let Some(t) = &f.kinematic_compare {
        let cols: Vec<&str> = t.headers.iter().map(String::as_str).collect();
        s.push_str(&csv_table(
            "kinematic-compare",
            &format!("{dir}compare.csv: each design's static value and range over the sweep"),
            t,
            &cols,
        ));
    }
    if let Some(t) = &f.sensitivity {
        s.push_str("<h3>Hardpoint sensitivity (sensitivity.csv)</h3>\n");
        s.push_str(&sensitivity_block(t));
    }
    if let Some(t) = &f.convergence {
        s.push_str(&convergence_block(t, &format!("{} convergence", f.method))?);
    }
    if let Some(t) = &f.pareto {
        s.push_str(&pareto_block(t, None)?);
    }
    if let Some(t) = &f.summary {
        let cols: Vec<&str> = t.headers.iter().map(String::as_str).collect();
        s.push_str(&csv_table(
            "ride-summary",
            &format!("{dir}summary.csv"),
            t,
            &cols,
        ));
        if t.rows.len() > 1 {
            s.push_str("<h3>Comfort against speed</h3>\n");
            s.push_str(&ride::sweep_block(t, None)?);
        }
    }
    if !f.speeds.is_empty() {
        let folder = if f.path == "." { "." } else { f.path.as_str() };
        s.push_str(&overlay::overlay_block(&f.speeds, folder)?);
        let blocks = ride::speeds_block(&f.speeds, folder)?;
        if f.speeds.len() > UNFOLDED_SPEEDS {
            let _ = writeln!(
                s,
                "<details><summary>Each speed's body acceleration and FRF ({} speeds)</summary>",
                f.speeds.len()
            );
            s.push_str(&blocks);
            s.push_str("</details>\n");
        } else {
            s.push_str(&blocks);
        }
    }
    if f.ride_compare.is_some() || f.ride_delta.is_some() {
        let folder = if f.path == "." { "." } else { f.path.as_str() };
        s.push_str(&ride::comparison_block(
            f.ride_compare.as_ref(),
            f.ride_delta.as_ref(),
            folder,
        ));
        s.push_str(
            "<p>Each design's own run is a section of its own (its folder below this one).</p>\n",
        );
    }
    if let Some(t) = &f.roughness {
        let cols: Vec<&str> = t.headers.iter().map(String::as_str).collect();
        s.push_str(&csv_table(
            "roughness",
            &format!("{dir}roughness.csv: IRI (ASTM E1926) and the ISO 8608 class fit per track"),
            t,
            &cols,
        ));
    }
    let heading = if f.produced_by == "road" {
        "The road's charts (its PNG files)"
    } else {
        "What the folder holds (its CSV and PNG files, as written)"
    };
    s.push_str(&files::files_block(
        heading,
        &dir,
        &f.tables,
        &f.images,
        &f.unreadable,
    ));
    if !f.other_files.is_empty() {
        let _ = writeln!(
            s,
            "<p>Also in the folder (not drawn here): {}.</p>",
            f.other_files
                .iter()
                .map(|p| format!("<code>{}</code>", escape(p)))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    Ok(s)
}
