//! `ridesim run [SCENARIO] [--out DIR] [--quiet]`: simulates a ride
//! scenario at each of its speeds and writes time histories, FRFs, PNGs and
//! a summary (docs/ride.md).

use std::path::PathBuf;

use anyhow::Context;
use clap::Args;
use ridesim::io::scenario::{ModelKind, Scenario};
use ridesim::simulate::{run_scenario, ScenarioOutcome};

use super::TerminalProgress;

/// Arguments of `ridesim run`.
#[derive(Debug, Clone, Args)]
pub struct RunArgs {
    /// Scenario file (TOML).
    #[arg(default_value = "scenarios/paper.toml")]
    pub scenario: PathBuf,
    /// Output folder [default: results/<scenario name>].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

pub fn run(args: RunArgs) -> anyhow::Result<()> {
    let scenario = Scenario::load(&args.scenario)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("results").join(&scenario.name));
    let progress = TerminalProgress::new(args.quiet);
    let outcome = run_scenario(&scenario, &out, &progress)
        .with_context(|| format!("running {}", args.scenario.display()))?;
    print!("{}", table(&scenario, &outcome));
    Ok(())
}

/// The printed summary: per speed tau, rms body acceleration, rms travels,
/// rms dynamic tyre load over static, and the ISO 2631-1 comfort measures.
fn table(s: &Scenario, o: &ScenarioOutcome) -> String {
    let mut t = format!(
        "{} ({}, {}, {} s at {} s steps) -> {}\n",
        s.name,
        s.model.as_str(),
        s.road_description(),
        s.duration_s,
        s.step_s,
        o.out_dir.display()
    );
    let num = |v: Option<f64>, scale: f64, prec: usize| match v {
        Some(x) => format!("{:.*}", prec, x * scale),
        None => "-".to_string(),
    };
    let half = s.model == ModelKind::HalfCar;
    let line = |c: [&str; 10]| {
        format!(
            "{:>7} {:>7} {:>10} {:>8} {:>9} {:>9} {:>9} {:>9} {:>9}  {}\n",
            c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9]
        )
    };
    t.push_str(&line([
        "speed", "tau", "body acc", "Wk acc", "VDV", "travel f", "travel r", "tyre f", "tyre r",
        "comfort",
    ]));
    t.push_str(&line([
        "km/h",
        "s",
        "m/s^2 rms",
        "m/s^2",
        "m/s^1.75",
        "mm rms",
        "mm rms",
        "rms/stat",
        "rms/stat",
        "(ISO 2631-1, Wk acc)",
    ]));
    for r in &o.speeds {
        let travel_r = if half {
            r.output_rms_of("travel_rear_m")
        } else {
            None
        };
        let cols = [
            r.speed_kmh.to_string(),
            num(r.delay_s, 1.0, 4),
            num(r.output_rms_of("body_accel_m_s2"), 1.0, 3),
            num(r.wk_rms_m_s2, 1.0, 3),
            num(r.vdv_m_s1_75, 1.0, 3),
            num(r.output_rms_of("travel_front_m"), 1e3, 2),
            num(travel_r, 1e3, 2),
            num(r.tyre_load_ratio.first().copied(), 1.0, 3),
            num(r.tyre_load_ratio.get(1).copied(), 1.0, 3),
            r.comfort.to_string(),
        ];
        t.push_str(&line(cols.each_ref().map(|c| c.as_str())));
    }
    t
}
