//! `ridesim report` on a folder that is not the study's (issue 16, item
//! 3): every output folder ridesim made at or below it (each holding its
//! `provenance.toml`) read back as a section of the page, by what its
//! record says produced it. The designs shown are the record's own
//! inputs, read again only when their bytes are still the recorded ones
//! (and the designs the folder wrote); the seed is its scenario's, read
//! the same way. The page is built by `report::html::render_folders`.

use std::path::{Path, PathBuf};

use ridesim::config::design::load_design;
use ridesim::config::optimize::load_study_config;
use ridesim::config::results::{folders_with, read_csv};
use ridesim::config::scenario::load_scenario;
use ridesim::io::{read_provenance, record_inputs, sha256_hex, InputFile, Provenance};
use ridesim::report::html::{
    is_png, unrecorded_text, FolderPage, FolderReport, InputState, SpeedFiles, Table,
};

/// The file whose `settings.seed` is the study's seed (its GA's), as
/// `ridesim study` reads it from its scenarios folder.
pub const STUDY_CONFIG: &str = "optimize-paper.toml";

/// The seed of the study below `results` (its GA's), from the study's own
/// record: the [`STUDY_CONFIG`] that its optimization folder
/// (`study: optimize`, else `study: optimize-nsga2`) records, read again
/// only when its bytes are still the recorded ones (SHA-256). With it,
/// where it is from (the file, and the folder whose record names it).
/// `None` when no such record names the file, or the file is gone or
/// changed since: the page then gives no seed.
pub fn recorded_study_seed(
    results: &Path,
    found: &[(PathBuf, Provenance)],
) -> Option<(u64, String)> {
    for step in ["study: optimize", "study: optimize-nsga2"] {
        for (dir, record) in found.iter().filter(|(_, r)| r.produced_by == step) {
            let Some(recorded) = record.input_named(STUDY_CONFIG) else {
                continue;
            };
            let at = located(recorded, record);
            let (config, read) = record_inputs(|| load_study_config(&at));
            // The bytes just loaded are the recorded ones.
            let same = read
                .iter()
                .find(|r| r.path == at)
                .is_some_and(|r| r.sha256 == recorded.sha256);
            if let (true, Ok(config)) = (same, config) {
                return Some((
                    config.settings.seed,
                    format!(
                        "{}, as {}/provenance.toml records it",
                        recorded.path.display(),
                        shown(results, dir)
                    ),
                ));
            }
        }
    }
    None
}

/// Whether the output folders at or below `root` are the study's (a
/// folder `ridesim study` made): the study's page is drawn for them.
///
/// That is a tree holding the study's folders below a root that is none
/// of them (the study's `--out`, or a part of it: `results/` with only
/// `paper/` says what else is missing), unless they are all of one
/// per-design step just below the root (`results/kinematics/`: four
/// designs' kinematics): that folder, like one of the study's own, is
/// reported as what it holds.
pub fn is_study_tree(root: &Path, found: &[(PathBuf, Provenance)]) -> bool {
    if found.iter().any(|(dir, _)| dir == root) {
        return false;
    }
    let steps: Vec<(usize, &str)> = found
        .iter()
        .filter_map(|(dir, p)| {
            let step = p.produced_by.strip_prefix("study: ")?;
            let depth = dir.strip_prefix(root).map_or(0, |r| r.components().count());
            Some((depth, step))
        })
        .collect();
    let Some(&(_, first)) = steps.first() else {
        return false;
    };
    let per_design = [
        "kinematics",
        "sensitivity",
        "optimize",
        "optimize-nsga2",
        "optimize-ride",
    ];
    let one_step_of_designs = per_design.contains(&first)
        && steps
            .iter()
            .all(|&(depth, step)| depth == 1 && step == first);
    !one_step_of_designs
}

/// The command a folder's record names: a study's step as the command it
/// runs (`study: kinematics` is a kinematics folder, `study:
/// optimize-nsga2` an optimize folder).
fn command_of(produced_by: &str) -> &str {
    match produced_by.strip_prefix("study: ") {
        Some("optimize-nsga2" | "optimize-ride") => "optimize",
        Some(step) => step,
        None => produced_by,
    }
}

fn csv(path: &Path) -> anyhow::Result<Option<Table>> {
    Ok(read_csv(path)?.map(|f| Table {
        headers: f.headers,
        rows: f.rows,
    }))
}

/// Where the recorded input `i` is now: its absolute path if still there,
/// else its path against the run's working folder.
fn located(i: &InputFile, record: &Provenance) -> PathBuf {
    if let Some(a) = i.absolute.as_ref().filter(|a| a.exists()) {
        return a.clone();
    }
    match &record.working_dir {
        Some(w) if i.path.is_relative() => w.join(&i.path),
        _ => i.path.clone(),
    }
}

/// The input `i` as it is now: unchanged (`None`), changed since or gone.
fn input_change(at: &Path, i: &InputFile) -> Option<String> {
    if !at.is_file() {
        return Some("no longer there: what it held is not shown".into());
    }
    match ridesim::io::read_input(at) {
        Ok(bytes) if sha256_hex(&bytes) == i.sha256 => None,
        Ok(_) => Some(
            "changed since this folder was made (another SHA-256): what it holds now is not shown"
                .into(),
        ),
        Err(e) => Some(format!("not readable now ({e})")),
    }
}

/// The speed folders of a run folder (`40kmh`, ...), by speed.
fn speeds(dir: &Path) -> anyhow::Result<Vec<SpeedFiles>> {
    let mut names = folders_with(dir, "frf.csv");
    for s in folders_with(dir, "time_history.csv") {
        if !names.contains(&s) {
            names.push(s);
        }
    }
    names.sort_by(|a, b| {
        let v = |s: &str| s.trim_end_matches("kmh").parse::<f64>().unwrap_or(f64::MAX);
        v(a).total_cmp(&v(b))
    });
    names
        .into_iter()
        .map(|name| {
            let d = dir.join(&name);
            Ok(SpeedFiles {
                time_history: csv(&d.join("time_history.csv"))?,
                frf: csv(&d.join("frf.csv"))?,
                name,
            })
        })
        .collect()
}

/// The files this page draws from a folder (the rest are listed).
const DRAWN: [&str; 13] = [
    "bump.csv",
    "steer.csv",
    "compare.csv",
    "compare_delta.csv",
    "sensitivity.csv",
    "convergence.csv",
    "pareto.csv",
    "summary.csv",
    "roll.csv",
    "roll.png",
    "roughness.csv",
    "optimized.toml",
    "archive.csv",
];

/// One output folder `dir` (shown as `rel`) with its record, read back.
fn folder(dir: &Path, rel: String, record: &Provenance) -> anyhow::Result<FolderReport> {
    let mut f = FolderReport {
        path: rel,
        produced_by: command_of(&record.produced_by).to_string(),
        command: record.command_line(),
        version: record.version.clone(),
        ..FolderReport::default()
    };
    // The record's inputs as they are now; the unchanged ones are read.
    let mut scenario: Option<(PathBuf, String)> = None;
    for i in &record.inputs {
        let at = located(i, record);
        let changed = input_change(&at, i);
        let toml = i.path.extension().is_some_and(|e| e == "toml");
        if changed.is_none() && toml {
            match load_design(&at) {
                Ok(d) => f.designs.push(d),
                Err(_) if scenario.is_none() => {
                    scenario = Some((at.clone(), i.path.display().to_string()))
                }
                Err(_) => {}
            }
        }
        f.inputs.push(InputState {
            path: i.path.display().to_string(),
            sha256: i.sha256.chars().take(12).collect(),
            changed,
        });
    }
    let own = |name: &str| dir.join(name);
    match f.produced_by.as_str() {
        "run" => {
            f.summary = csv(&own("summary.csv"))?;
            f.speeds = speeds(dir)?;
            f.ride_compare = csv(&own("compare.csv"))?;
            f.ride_delta = csv(&own("compare_delta.csv"))?;
            // A design's own run inside a comparison: that design only.
            let name = dir.file_name().map(|n| n.to_string_lossy().to_string());
            if f.ride_compare.is_none() && f.designs.iter().any(|d| Some(&d.name) == name.as_ref())
            {
                f.designs.retain(|d| Some(&d.name) == name.as_ref());
            }
            if let Some((at, shown)) = &scenario {
                if let Ok(setup) = load_scenario(at) {
                    f.settings.push(format!(
                        "Scenario {:?} ({shown}, unchanged): {}, seed {}.",
                        setup.name,
                        setup.road_description(),
                        setup.seed
                    ));
                }
            }
        }
        "kinematics" => {
            if let Some(t) = csv(&own("bump.csv"))? {
                let name = f
                    .designs
                    .first()
                    .map(|d| d.name.clone())
                    .or_else(|| dir.file_name().map(|n| n.to_string_lossy().to_string()))
                    .unwrap_or_default();
                f.bump.push((name, t));
            }
            f.steer = csv(&own("steer.csv"))?;
            f.kinematic_summary = csv(&own("summary.csv"))?;
            f.roll = csv(&own("roll.csv"))?;
        }
        "compare" => f.kinematic_compare = csv(&own("compare.csv"))?,
        "sensitivity" => f.sensitivity = csv(&own("sensitivity.csv"))?,
        "optimize" => {
            f.convergence = csv(&own("convergence.csv"))?;
            f.archive = csv(&own("archive.csv"))?;
            f.pareto = csv(&own("pareto.csv"))?;
            f.method = if f.pareto.is_some() { "NSGA-II" } else { "GA" }.into();
            let written = own("optimized.toml");
            if written.is_file() {
                let d = load_design(&written)?;
                f.settings.push(format!(
                    "Its optimized.toml: {}.",
                    d.description.trim_end_matches('.')
                ));
                f.designs.push(d);
            }
        }
        "road" => {
            f.roughness = csv(&own("roughness.csv"))?;
            let charts = ["psd.png", "profile.png"].map(PathBuf::from);
            let listed: Vec<PathBuf> = record
                .files
                .iter()
                .filter(|p| charts.contains(p))
                .cloned()
                .collect();
            as_written(dir, &listed, &mut f);
        }
        // A command this page does not know: what it wrote, as written.
        _ => {
            let own_files: Vec<PathBuf> = record
                .files
                .iter()
                .filter(|p| !in_an_inner_output_folder(dir, p))
                .cloned()
                .collect();
            as_written(dir, &own_files, &mut f);
        }
    }
    let shown: Vec<&String> = f
        .tables
        .iter()
        .map(|t| &t.0)
        .chain(f.images.iter().map(|i| &i.0))
        .collect();
    f.other_files = record
        .files
        .iter()
        .filter(|p| p.components().count() == 1)
        .map(|p| p.display().to_string())
        .filter(|p| !DRAWN.contains(&p.as_str()) && p != "report.html" && !shown.contains(&p))
        // A file said not to read (a `.png` that is none) is named once, there.
        .filter(|p| {
            !f.unreadable
                .iter()
                .any(|u| u.starts_with(&format!("{p}: ")))
        })
        .collect();
    Ok(f)
}

/// Whether the file `rel` of the folder `dir` lies in a folder below
/// `dir` that holds a record of its own (that folder is its own section).
fn in_an_inner_output_folder(dir: &Path, rel: &Path) -> bool {
    rel.ancestors()
        .skip(1)
        .filter(|a| !a.as_os_str().is_empty())
        .any(|a| dir.join(a).join(ridesim::io::PROVENANCE_FILE).is_file())
}

/// The CSV and PNG files among `listed` (paths in the folder `dir`, as its
/// record lists them) that are still there, into `f` as they are: each
/// CSV as a table, each PNG embedded; a file that does not read as one is
/// said so, and a file no longer there is left out.
fn as_written(dir: &Path, listed: &[PathBuf], f: &mut FolderReport) {
    for rel in listed {
        let at = dir.join(rel);
        let name = rel.display().to_string();
        let ext = rel.extension().and_then(|e| e.to_str()).unwrap_or("");
        if !at.is_file() || !matches!(ext, "csv" | "png") {
            continue;
        }
        if ext == "csv" {
            match read_csv(&at) {
                Ok(Some(t)) => f.tables.push((
                    name,
                    Table {
                        headers: t.headers,
                        rows: t.rows,
                    },
                )),
                Ok(None) => {}
                Err(e) => f.unreadable.push(format!(
                    "{name}: not readable as CSV ({}): not shown.",
                    e.message
                )),
            }
        } else {
            match ridesim::io::read_input(&at) {
                Ok(bytes) if is_png(&bytes) => f.images.push((name, bytes)),
                Ok(_) => f.unreadable.push(format!(
                    "{name}: not a PNG file (no PNG signature): not shown."
                )),
                Err(e) => f
                    .unreadable
                    .push(format!("{name}: not readable ({e}): not shown.")),
            }
        }
    }
}

/// The sub-folders at or below `root` holding a CSV file but no record,
/// and in no folder that has one (relative to `root`).
fn unrecorded(root: &Path, recorded: &[PathBuf]) -> Vec<String> {
    let mut out = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(d) = stack.pop() {
        if recorded.iter().any(|r| d.starts_with(r)) {
            continue;
        }
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        let mut has_csv = false;
        for e in entries.flatten() {
            let hidden = e.file_name().to_string_lossy().starts_with('.');
            match e.file_type() {
                Ok(t) if t.is_dir() && !hidden => stack.push(e.path()),
                Ok(t) if t.is_file() => {
                    has_csv |= e.path().extension().is_some_and(|x| x == "csv");
                }
                _ => {}
            }
        }
        if has_csv {
            out.push(shown(root, &d));
        }
    }
    out.sort();
    out
}

/// `dir` relative to `root` (`.` for `root`).
fn shown(root: &Path, dir: &Path) -> String {
    match dir.strip_prefix(root) {
        Ok(r) if r.as_os_str().is_empty() => ".".into(),
        Ok(r) => r.display().to_string(),
        Err(_) => dir.display().to_string(),
    }
}

/// The page of the output folders at or below `root`, made by `command`
/// on `date`. A folder with no record at all is refused (one line: what
/// produced it cannot be told).
pub fn gather_folders(
    root: &Path,
    found: &[(PathBuf, Provenance)],
    command: String,
    date: String,
) -> anyhow::Result<FolderPage> {
    // A record that is present but not ridesim's is named, not skipped.
    read_provenance(root)?;
    anyhow::ensure!(
        !found.is_empty(),
        "{}",
        unrecorded_text(&root.display().to_string())
    );
    let recorded: Vec<PathBuf> = found.iter().map(|(d, _)| d.clone()).collect();
    let mut page = FolderPage {
        version: env!("CARGO_PKG_VERSION").to_string(),
        command,
        date,
        root: root.display().to_string(),
        unrecorded: unrecorded(root, &recorded),
        ..FolderPage::default()
    };
    for (dir, record) in found {
        page.folders.push(folder(dir, shown(root, dir), record)?);
    }
    Ok(page)
}
