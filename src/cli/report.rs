//! `ridesim report [DIR] [--out FILE]`: what a folder holds as one
//! self-contained HTML page (report.html): the study's results folder (a
//! tree holding a folder `ridesim study` made), or any other output
//! folder or tree of them (`super::report_folders`). The CSV files are read
//! through `config::results`, the designs through `config::design`; the
//! page is built by `report::html` and written atomically.

use std::path::{Path, PathBuf};

use anyhow::Context;
use clap::Args;
use ridesim::config::design::load_design;
use ridesim::config::results::{folders_with, read_csv, CsvFile};
use ridesim::io::{output_folders, record_inputs, InputFile, Provenance};
use ridesim::kinematics::Design;
use ridesim::report::html::{
    is_ridesim_page, render, render_folders, ReportInput, SpeedFiles, Table,
};
use ridesim::report::inputs_check::disagreement;

/// Arguments of `ridesim report`.
#[derive(Debug, Clone, Args)]
pub struct ReportArgs {
    /// The folder: the study's results, any command's output folder, or a
    /// tree of them (each output folder holds its provenance.toml).
    #[arg(default_value = "results")]
    pub results: PathBuf,
    /// The page to write; default DIR/report.html. An existing
    /// file is replaced only if it is a page ridesim wrote.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// The folder holding designs/paper-original.toml and
    /// paper-optimized.toml of the study's page [default: scenarios, if
    /// present]; not read for another folder's page (the seed is the
    /// study's recorded one).
    #[arg(long)]
    pub scenarios: Option<PathBuf>,
    /// No progress bar (report draws none; taken as every command takes it).
    #[arg(long)]
    pub quiet: bool,
}

fn table(f: CsvFile) -> Table {
    Table {
        headers: f.headers,
        rows: f.rows,
    }
}

fn csv(path: &Path) -> anyhow::Result<Option<Table>> {
    Ok(read_csv(path)?.map(table))
}

/// Today's UTC date, `YYYY-MM-DD`, from the system clock (civil date from
/// days since 1970-01-01, H. Hinnant's algorithm).
pub fn utc_date() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    civil_date((secs / 86_400) as i64)
}

/// The date `days` after 1970-01-01.
pub fn civil_date(days: i64) -> String {
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!("{y:04}-{m:02}-{d:02}")
}

/// Names of `dir`'s sub-folders holding `file`, `first` ones first.
fn ordered(dir: &Path, file: &str, first: &[&str]) -> Vec<String> {
    let mut names = folders_with(dir, file);
    names.sort_by_key(|n| {
        (
            first.iter().position(|f| f == n).unwrap_or(first.len()),
            n.clone(),
        )
    });
    names
}

/// Reads the results folder and the designs into the page's input; the
/// seed is the one the study's own record leads to
/// ([`super::report_folders::recorded_study_seed`]), or none.
pub fn gather(
    results: &Path,
    found: &[(PathBuf, Provenance)],
    scenarios: &Path,
    command: String,
) -> anyhow::Result<ReportInput> {
    anyhow::ensure!(
        results.is_dir(),
        "{}: not a results folder (expected the folder a study wrote)",
        results.display()
    );
    let mut input = ReportInput {
        version: env!("CARGO_PKG_VERSION").to_string(),
        command,
        seed: super::report_folders::recorded_study_seed(results, found),
        date: utc_date(),
        ..ReportInput::default()
    };
    // Each design with the file (and its hash) it was read from, to check
    // the sections drawn for it against (their folders' provenance).
    let mut design_files: Vec<(String, InputFile)> = Vec::new();
    let mut load = |p: &Path, what: &str| -> anyhow::Result<Design> {
        let (design, read) = record_inputs(|| load_design(p));
        let design = design.with_context(|| format!("{what} {}", p.display()))?;
        if let Some(file) = read.into_iter().next() {
            design_files.push((design.name.clone(), file));
        }
        Ok(design)
    };
    let order = ["paper-original", "paper-optimized"];
    for name in order {
        let p = scenarios.join("designs").join(format!("{name}.toml"));
        if p.is_file() {
            input.designs.push(load(&p, "the design")?);
        }
    }
    let opt_dir = results.join("optimize");
    let optimize = ordered(&opt_dir, "convergence.csv", &order);
    for o in &optimize {
        let p = opt_dir.join(o).join("optimized.toml");
        if p.is_file() {
            input.designs.push(load(&p, "the GA design")?);
        }
    }
    if let Some(o) = optimize.first() {
        input.convergence = csv(&opt_dir.join(o).join("convergence.csv"))?;
        input.pareto = csv(&opt_dir.join(o).join("pareto.csv"))?;
    }
    // The same problem by NSGA-II (the study's step 4), and the GA's archive.
    if let Some(o) = optimize.first() {
        input.ga_archive = csv(&opt_dir.join(o).join("archive.csv"))?;
    }
    let nsga2_dir = results.join("optimize-nsga2");
    if let Some(o) = ordered(&nsga2_dir, "convergence.csv", &order).first() {
        input.nsga2_convergence = csv(&nsga2_dir.join(o).join("convergence.csv"))?;
        if input.pareto.is_none() {
            input.pareto = csv(&nsga2_dir.join(o).join("pareto.csv"))?;
        }
    }
    // The hardpoints optimized for the ride (the study's step 8).
    let ride_dir = results.join("optimize-ride");
    if let Some(o) = ordered(&ride_dir, "convergence.csv", &order).first() {
        let p = ride_dir.join(o).join("optimized.toml");
        if p.is_file() {
            input.designs.push(load(&p, "the ride design")?);
        }
        input.alignment_in_ride = csv(&ride_dir.join(o).join("alignment_in_ride.csv"))?;
        input.ride_check = csv(&ride_dir.join(o).join("ride_check.csv"))?;
    }
    let kin = results.join("kinematics");
    for d in ordered(&kin, "bump.csv", &order) {
        if let Some(t) = csv(&kin.join(&d).join("summary.csv"))? {
            input.summaries.push((d.clone(), t));
        }
        if let Some(t) = csv(&kin.join(&d).join("bump.csv"))? {
            input.bump.push((d, t));
        }
    }
    let sens = results.join("sensitivity");
    if let Some(d) = ordered(&sens, "sensitivity.csv", &order).first() {
        input.sensitivity = csv(&sens.join(d).join("sensitivity.csv"))?;
    }
    let paper = results.join("paper");
    input.paper_summary = csv(&paper.join("summary.csv"))?;
    let mut speeds = folders_with(&paper, "frf.csv");
    for s in folders_with(&paper, "time_history.csv") {
        if !speeds.contains(&s) {
            speeds.push(s);
        }
    }
    speeds.sort_by_key(|s| s.trim_end_matches("kmh").parse::<u64>().unwrap_or(u64::MAX));
    for name in speeds {
        let d = paper.join(&name);
        input.paper_speeds.push(SpeedFiles {
            time_history: csv(&d.join("time_history.csv"))?,
            frf: csv(&d.join("frf.csv"))?,
            name,
        });
    }
    input.speed_sweep = csv(&results.join("speed-sweep").join("summary.csv"))?;
    // The paper run's road as its front wheel drove it (the same seed, the
    // same samples), for its PSD against the ISO 8608 class lines.
    let paper_scenario = scenarios.join("paper.toml");
    let mut scenario_files: Vec<InputFile> = Vec::new();
    if input.paper_summary.is_some() && paper_scenario.is_file() {
        let (track, read) = record_inputs(|| super::road::scenario_track(&paper_scenario));
        let (mut tracks, note) = track?;
        input.road = tracks.pop().map(|t| (note, t));
        scenario_files.extend(read.into_iter().take(1));
    }
    input.ride_compare = csv(&results.join("ride-designs").join("compare.csv"))?;
    input.ride_delta = csv(&results.join("ride-designs").join("compare_delta.csv"))?;
    input.full_car_compare = csv(&results.join("full-car-designs").join("compare.csv"))?;

    // Each section's folder against the input the page shows for it.
    let mut checks: Vec<(PathBuf, &InputFile)> = Vec::new();
    for (name, file) in &design_files {
        for section in [
            "kinematics",
            "sensitivity",
            "optimize",
            "optimize-nsga2",
            "optimize-ride",
            "ride-designs",
            "full-car-designs",
        ] {
            checks.push((Path::new(section).join(name), file));
        }
    }
    for file in &scenario_files {
        checks.push((PathBuf::from("paper"), file));
    }
    for (rel, file) in checks {
        let shown = results.join(&rel).display().to_string();
        if let Some(text) = disagreement(&results.join(&rel), &shown, file) {
            input.input_disagreements.push(text);
        }
    }
    Ok(input)
}

/// Builds the page of `results` and writes it to `out`, atomically: an
/// existing `out` is replaced only if it is a page ridesim wrote and no
/// input of the page. Each section whose folder disagrees with the input
/// the page shows for it is said on the page and warned about.
pub fn write_report(results: &Path, scenarios: &Path, out: &Path) -> anyhow::Result<()> {
    let command =
        ridesim::io::Provenance::new("report", super::command_line(), Vec::new()).command_line();
    anyhow::ensure!(
        results.is_dir(),
        "{}: {} (expected a folder ridesim wrote: the study's results, or any command's output folder)",
        results.display(),
        if results.exists() { "not a folder" } else { "no such folder" }
    );
    let (page, inputs) = record_inputs(|| -> anyhow::Result<String> {
        // Every record below the results, read once for the whole page.
        let found = output_folders(results);
        if !super::report_folders::is_study_tree(results, &found) {
            let page = super::report_folders::gather_folders(results, &found, command, utc_date())?;
            for u in &page.unrecorded {
                super::warn(&ridesim::report::html::unrecorded_text(u));
            }
            return Ok(render_folders(&page)?);
        }
        let input = gather(results, &found, scenarios, command)?;
        for d in &input.input_disagreements {
            super::warn(d);
        }
        Ok(render(&input)?)
    });
    let page = page?;
    ridesim::io::write_output_file(out, page.as_bytes(), is_ridesim_page, &inputs)?;
    Ok(())
}

pub fn run(args: ReportArgs) -> anyhow::Result<()> {
    let scenarios = match &args.scenarios {
        Some(dir) => {
            anyhow::ensure!(
                dir.is_dir(),
                "--scenarios {}: {}: expected the folder holding designs/paper-original.toml",
                dir.display(),
                if dir.exists() {
                    "not a folder"
                } else {
                    "no such folder"
                }
            );
            dir.clone()
        }
        None => PathBuf::from("scenarios"),
    };
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| args.results.join("report.html"));
    write_report(&args.results, &scenarios, &out)?;
    println!("wrote {}", out.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::civil_date;

    #[test]
    fn civil_dates() {
        // Known calendar dates: the epoch; 2000-02-29, 30 years of 365
        // days plus 7 leap days plus 59 = 11016; 2026-12-15, 56 years plus
        // 14 leap days plus 348 = 20802.
        assert_eq!(civil_date(0), "1970-01-01");
        assert_eq!(civil_date(11_016), "2000-02-29");
        assert_eq!(civil_date(20_802), "2026-12-15");
    }
}
