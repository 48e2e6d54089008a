//! `ridesim report [RESULTS_DIR] [--out FILE]`: the study's results folder
//! as one self-contained HTML page (report.html). The CSV files are read
//! through `config::results`, the designs through `config::design`; the
//! page is built by `report::html` and written atomically.

use std::path::{Path, PathBuf};

use anyhow::Context;
use clap::Args;
use ridesim::config::design::load_design;
use ridesim::config::optimize::load_study_config;
use ridesim::config::results::{folders_with, read_csv, CsvFile};
use ridesim::report::html::{render, ReportInput, SpeedFiles, Table};

/// Arguments of `ridesim report`.
#[derive(Debug, Clone, Args)]
pub struct ReportArgs {
    /// The results folder a study wrote.
    #[arg(default_value = "results")]
    pub results: PathBuf,
    /// The page to write; default RESULTS_DIR/report.html.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// The folder holding designs/paper-original.toml, paper-optimized.toml
    /// and optimize-paper.toml (the seed).
    #[arg(long, default_value = "scenarios")]
    pub scenarios: PathBuf,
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

/// Reads the results folder and the designs into the page's input.
pub fn gather(
    results: &Path,
    scenarios: &Path,
    seed: Option<u64>,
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
        seed,
        date: utc_date(),
        ..ReportInput::default()
    };
    if input.seed.is_none() {
        let cfg = scenarios.join("optimize-paper.toml");
        if cfg.is_file() {
            input.seed = Some(load_study_config(&cfg)?.settings.seed);
        }
    }
    let order = ["paper-original", "paper-optimized"];
    for name in order {
        let p = scenarios.join("designs").join(format!("{name}.toml"));
        if p.is_file() {
            input.designs.push(load_design(&p)?);
        }
    }
    let opt_dir = results.join("optimize");
    let optimize = ordered(&opt_dir, "convergence.csv", &order);
    for o in &optimize {
        let p = opt_dir.join(o).join("optimized.toml");
        if p.is_file() {
            input
                .designs
                .push(load_design(&p).with_context(|| format!("the GA design {}", p.display()))?);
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
            input
                .designs
                .push(load_design(&p).with_context(|| format!("the ride design {}", p.display()))?);
        }
        input.alignment_in_ride = csv(&ride_dir.join(o).join("alignment_in_ride.csv"))?;
        input.ride_check = csv(&ride_dir.join(o).join("ride_check.csv"))?;
    }
    let kin = results.join("kinematics");
    for d in ordered(&kin, "bump.csv", &order) {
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
    if input.paper_summary.is_some() && paper_scenario.is_file() {
        let (mut tracks, note) = super::road::scenario_track(&paper_scenario)?;
        input.road = tracks.pop().map(|t| (note, t));
    }
    input.ride_compare = csv(&results.join("ride-designs").join("compare.csv"))?;
    input.ride_delta = csv(&results.join("ride-designs").join("compare_delta.csv"))?;
    Ok(input)
}

/// Builds the page of `results` and writes it to `out`, atomically.
pub fn write_report(
    results: &Path,
    scenarios: &Path,
    seed: Option<u64>,
    out: &Path,
) -> anyhow::Result<()> {
    let command: Vec<String> = std::env::args().collect();
    let mut command = command.join(" ");
    if command.is_empty() {
        command = "ridesim".into();
    }
    let input = gather(results, scenarios, seed, command)?;
    let page = render(&input)?;
    ridesim::io::write_atomic(out, page.as_bytes())?;
    Ok(())
}

pub fn run(args: ReportArgs) -> anyhow::Result<()> {
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| args.results.join("report.html"));
    write_report(&args.results, &args.scenarios, None, &out)?;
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
