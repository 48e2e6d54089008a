//! The printed summary of `ridesim run`.

use crate::kinematics::Axle;
use crate::report::text::fmt_scaled;
use crate::simulate::{AxleDesign, ModelKind, RideSetup};
use crate::vehicle::Vehicle;

use super::measures::{body_accel_rms, travel_rms, tyre_load_ratio};
use super::tables::axles;
use super::ScenarioOutcome;

/// The printed summary: per speed tau, rms body acceleration, rms travels,
/// rms dynamic tyre load over static, and the ISO 2631-1 comfort measures
/// (the tyre lift-off warning is [`run_warning`], for stderr).
pub fn run_table(s: &RideSetup, o: &ScenarioOutcome) -> String {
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
            travel_rms(r, Axle::Rear)
        } else {
            None
        };
        let cols = [
            r.speed_kmh.to_string(),
            fmt_scaled(r.delay_s, 1.0, 4),
            fmt_scaled(body_accel_rms(r), 1.0, 3),
            fmt_scaled(r.wk_rms_m_s2, 1.0, 3),
            fmt_scaled(r.vdv_m_s1_75, 1.0, 3),
            fmt_scaled(travel_rms(r, Axle::Front), 1e3, 2),
            fmt_scaled(travel_r, 1e3, 2),
            fmt_scaled(tyre_load_ratio(r, Axle::Front), 1.0, 3),
            fmt_scaled(tyre_load_ratio(r, Axle::Rear), 1.0, 3),
            r.comfort.to_string(),
        ];
        t.push_str(&line(cols.each_ref().map(|c| c.as_str())));
    }
    t
}

/// The run's one warning, if a tyre's load falls below zero at some
/// speed: every such speed and axle with its fraction of the time, in one
/// line (without the `warning:` prefix the command line adds).
pub fn run_warning(s: &RideSetup, o: &ScenarioOutcome) -> Option<String> {
    let half = s.model == ModelKind::HalfCar;
    let axle_names: &[&str] = if half { &["front", "rear"] } else { &["tyre"] };
    let mut cases = Vec::new();
    for r in &o.speeds {
        for (axle, fraction) in axle_names.iter().zip(&r.tyre_lift_off_fraction) {
            if *fraction > 0.0 {
                let pct = 100.0 * fraction;
                let pct = if pct >= 0.1 {
                    format!("{pct:.1}")
                } else {
                    format!("{pct:.1e}")
                };
                cases.push(format!("{} km/h {axle} {pct} %", r.speed_kmh));
            }
        }
    }
    if cases.is_empty() {
        return None;
    }
    Some(format!(
        "{}: tyre load falls below zero part of the time ({}): a real tyre would leave the road; the linear model does not hold there",
        s.name,
        cases.join(", ")
    ))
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
    let names: &[&str] = match s.vehicle {
        Vehicle::Half(_) => &["front", "rear"],
        Vehicle::Quarter(_) => &["axle"],
    };
    names
        .iter()
        .zip(axles(s))
        .map(|(name, (params, design))| {
            line(
                name,
                design,
                params.spring_rate_n_per_m,
                params.damping_n_s_per_m,
            )
        })
        .collect()
}
