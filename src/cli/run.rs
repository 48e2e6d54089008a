//! `ridesim run [SCENARIO] [--front-design FILE] [--rear-design FILE]
//! [--out DIR] [--quiet]`: simulates a ride scenario at each of its speeds
//! and writes time histories, FRFs, PNGs and a summary (docs/ride.md). The
//! design options replace the design of a design-coupled axle, so one
//! scenario compares designs.

use ridesim::simulate::RideSetup;
use std::path::PathBuf;

use anyhow::Context;
use clap::Args;
use ridesim::config::scenario::{load_scenario_with, DesignOverrides};
use ridesim::kinematics::Axle;
use ridesim::report::{run_scenario, ScenarioOutcome};
use ridesim::simulate::{AxleDesign, ModelKind};
use ridesim::vehicle::{Channel, Vehicle};

use super::TerminalProgress;

/// Arguments of `ridesim run`.
#[derive(Debug, Clone, Args)]
pub struct RunArgs {
    /// Scenario file (TOML).
    #[arg(default_value = "scenarios/paper.toml")]
    pub scenario: PathBuf,
    /// Design file for the front axle (the quarter car's axle), replacing
    /// the scenario's `design`; only for a design-coupled axle.
    #[arg(long, value_name = "FILE")]
    pub front_design: Option<PathBuf>,
    /// Design file for the rear axle, replacing the scenario's `design`;
    /// only for a design-coupled axle.
    #[arg(long, value_name = "FILE")]
    pub rear_design: Option<PathBuf>,
    /// Output folder [default: results/<scenario name>].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

pub fn run(args: RunArgs) -> anyhow::Result<()> {
    run_and_report(args).map(|_| ())
}

/// Runs and prints like [`run`], returning the scenario and its outcome
/// (for commands that compare runs).
pub fn run_and_report(args: RunArgs) -> anyhow::Result<(RideSetup, ScenarioOutcome)> {
    let overrides = DesignOverrides {
        front: args.front_design.clone(),
        rear: args.rear_design.clone(),
    };
    let scenario = load_scenario_with(&args.scenario, &overrides)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("results").join(&scenario.name));
    let progress = TerminalProgress::new(args.quiet);
    let outcome = run_scenario(&scenario, &out, &progress)
        .with_context(|| format!("running {}", args.scenario.display()))?;
    print!("{}", table(&scenario, &outcome));
    Ok((scenario, outcome))
}

/// The printed summary: per speed tau, rms body acceleration, rms travels,
/// rms dynamic tyre load over static, and the ISO 2631-1 comfort measures.
fn table(s: &RideSetup, o: &ScenarioOutcome) -> String {
    let mut t = format!(
        "{} ({}, {}, {} s at {} s steps) -> {}\n",
        s.name,
        s.model.as_str(),
        s.road_description(),
        s.duration_s,
        s.step_s,
        o.out_dir.display()
    );
    t.push_str(&design_lines(s));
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
            r.output_rms_of(Channel::Travel(Axle::Rear))
        } else {
            None
        };
        let cols = [
            r.speed_kmh.to_string(),
            num(r.delay_s, 1.0, 4),
            num(r.output_rms_of(Channel::BodyAccel), 1.0, 3),
            num(r.wk_rms_m_s2, 1.0, 3),
            num(r.vdv_m_s1_75, 1.0, 3),
            num(r.output_rms_of(Channel::Travel(Axle::Front)), 1e3, 2),
            num(travel_r, 1e3, 2),
            num(r.tyre_load_ratio.first().copied(), 1.0, 3),
            num(r.tyre_load_ratio.get(1).copied(), 1.0, 3),
            r.comfort.to_string(),
        ];
        t.push_str(&line(cols.each_ref().map(|c| c.as_str())));
    }
    let axles: &[&str] = if half { &["front", "rear"] } else { &["the"] };
    for r in &o.speeds {
        for (axle, fraction) in axles.iter().zip(&r.tyre_lift_off_fraction) {
            if *fraction > 0.0 {
                let pct = 100.0 * fraction;
                let pct = if pct >= 0.1 {
                    format!("{pct:.1}")
                } else {
                    format!("{pct:.1e}")
                };
                t.push_str(&format!(
                    "warning: at {} km/h {axle} tyre load falls below zero {pct} % of the time: a real tyre would leave the road, the linear model does not hold there\n",
                    r.speed_kmh,
                ));
            }
        }
    }
    t
}

/// One line per axle when a design gives an axle's wheel rates: the design,
/// its motion ratio, the coil-over's rates and the wheel rates they give
/// (direct axles show their wheel rates). Empty when no axle is coupled.
fn design_lines(s: &RideSetup) -> String {
    if s.front_design.is_none() && s.rear_design.is_none() {
        return String::new();
    }
    let line = |axle: &str, d: &Option<AxleDesign>, k: f64, c: f64| {
        match d {
        Some(d) => format!(
            "  {axle}: design {} ({}), motion ratio {:.4}: coil {:.1} N/m, damper {:.1} N s/m -> wheel rate {:.1} N/m, damping {:.1} N s/m\n",
            d.design_file.display(),
            d.design_name,
            d.rates.motion_ratio,
            d.coil.coil_spring_rate_n_per_m,
            d.coil.damper_rate_n_s_per_m,
            d.rates.wheel_rate_n_per_m,
            d.rates.wheel_damping_n_s_per_m
        ),
        None => format!("  {axle}: wheel rate {k:.1} N/m, damping {c:.1} N s/m (given)\n"),
    }
    };
    match &s.vehicle {
        Vehicle::Half(h) => {
            line(
                "front",
                &s.front_design,
                h.front.spring_rate_n_per_m,
                h.front.damping_n_s_per_m,
            ) + &line(
                "rear",
                &s.rear_design,
                h.rear.spring_rate_n_per_m,
                h.rear.damping_n_s_per_m,
            )
        }
        Vehicle::Quarter(q) => line(
            "axle",
            &s.front_design,
            q.axle.spring_rate_n_per_m,
            q.axle.damping_n_s_per_m,
        ),
    }
}
