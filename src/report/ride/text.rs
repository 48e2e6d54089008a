//! The printed summary of `ridesim run`.

use crate::kinematics::Axle;
use crate::report::text::{fixed, fmt_scaled};
use crate::simulate::{AxleDesign, DynamicsKind, ModelKind, RideSetup};
use crate::vehicle::Vehicle;

use super::measures::{body_accel_rms, travel_rms, tyre_load_ratio};
use super::tables::axles;
use super::ScenarioOutcome;

/// Where the comfort label applies, in words: the body's vertical
/// acceleration at the CG, Wk-weighted. There is no seat point yet: the
/// label leaves out pitch (a wave twice the wheelbase pitches the body
/// while the CG barely moves) and any other axis.
pub const COMFORT_AXIS: &str =
    "the CG's vertical axis only (Wk-weighted body acceleration at the CG; no seat point: pitch not included)";

/// [`COMFORT_AXIS`] as a column heading.
pub const COMFORT_AXIS_SHORT: &str = "(ISO 2631-1, Wk: CG vertical only)";

/// The printed summary: per speed tau, rms body acceleration, rms travels,
/// rms dynamic tyre load over static, and the ISO 2631-1 comfort measures
/// (the tyre lift-off warning is [`run_warning`], for stderr); a nonlinear
/// run adds [`corner_table`].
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
    if s.model == ModelKind::FullCar {
        t.push_str(&super::full_car::header_lines(s));
        t.push_str(&super::full_car::speed_table(&o.speeds));
        if s.dynamics == DynamicsKind::Nonlinear {
            t.push_str(&corner_table(s, o));
        }
        return t;
    }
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
        COMFORT_AXIS_SHORT,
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
    if s.dynamics == DynamicsKind::Nonlinear {
        t.push_str(&corner_table(s, o));
    }
    t
}

/// A fraction of the time in %, to two significant digits (`0.068`,
/// `1.5`, `12`), `0` for none.
pub fn percent(fraction: f64) -> String {
    let pct = 100.0 * fraction;
    if pct == 0.0 || !pct.is_finite() {
        return format!("{pct}");
    }
    let decimals = (1 - pct.abs().log10().floor() as i32).max(0) as usize;
    fixed(pct, decimals)
}

/// A nonlinear run's corners, per speed and wheel: the mean travel from
/// static (mm), the rms and max |.| camber and toe change about the static
/// value and the toe's mean (deg; `-` for a wheel without a design; the
/// rms about static holds the mean), the time in contact with the bump and
/// rebound stop and the time the tyre was off the road (% of the run).
pub fn corner_table(_s: &RideSetup, o: &ScenarioOutcome) -> String {
    // The wheel column as wide as its longest name (`front left`).
    let width = o
        .speeds
        .iter()
        .flat_map(|r| wheel_labels(r))
        .map(str::len)
        .fold(6, usize::max);
    let line = |c: [&str; 11]| {
        format!(
            "{:>7} {:>width$} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}
",
            c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9], c[10]
        )
    };
    let mut t = String::from(
        "corners through the kinematics (change about the static position; the rms holds the mean):\n",
    );
    t.push_str(&line([
        "speed", "axle", "travel", "camber", "camber", "toe", "toe", "toe", "bump", "rebound",
        "lift-off",
    ]));
    t.push_str(&line([
        "km/h", "", "mm mean", "deg rms", "deg max", "deg rms", "deg mean", "deg max", "% time",
        "% time", "% time",
    ]));
    for r in &o.speeds {
        for (i, label) in wheel_labels(r).into_iter().enumerate() {
            let (axle, side) = (r.wheel_axles[i], r.wheel_sides[i]);
            let c = r.corners.iter().find(|c| c.axle == axle && c.side == side);
            let deg = |f: fn(&crate::simulate::result::CornerInRide) -> f64| {
                c.map(|c| fixed(f(c), 3)).unwrap_or_else(|| "-".into())
            };
            let pct = |f: fn(&crate::simulate::result::CornerInRide) -> f64| {
                c.map(|c| percent(f(c))).unwrap_or_else(|| "-".into())
            };
            let cols = [
                r.speed_kmh.to_string(),
                label.to_string(),
                c.and_then(|_| super::measures::travel_mean_of_wheel(r, axle, side))
                    .map(|m| fixed(1e3 * m, 2))
                    .unwrap_or_else(|| "-".into()),
                deg(|c| c.rms_camber_change_deg),
                deg(|c| c.max_abs_camber_change_deg),
                deg(|c| c.rms_toe_change_deg),
                deg(|c| c.mean_toe_change_deg),
                deg(|c| c.max_abs_toe_change_deg),
                pct(|c| c.bump_stop_contact_fraction),
                pct(|c| c.rebound_stop_contact_fraction),
                r.tyre_lift_off_fraction
                    .get(i)
                    .copied()
                    .map(percent)
                    .unwrap_or_else(|| "-".into()),
            ];
            t.push_str(&line(cols.each_ref().map(|c| c.as_str())));
        }
    }
    t
}

/// Each wheel's name, in a result's wheel order: `front`, `front left`.
fn wheel_labels(r: &crate::simulate::SpeedResult) -> Vec<&'static str> {
    r.wheel_axles
        .iter()
        .zip(&r.wheel_sides)
        .map(|(&axle, &side)| match side {
            Some(side) => crate::vehicle::Corner { axle, side }.label(),
            None => axle.name(),
        })
        .collect()
}

/// The static equilibrium of a nonlinear run's model, per axle: the
/// static travel from the design position (mm, + bump), the spring force
/// (N: along a coil-over, or the wheel force of an axle given by its
/// wheel rates) and the tyre load (N). `None` for a linear run (or a
/// model that does not build: the run reports that).
pub fn static_equilibrium_text(setup: &RideSetup) -> Option<String> {
    if setup.dynamics != DynamicsKind::Nonlinear {
        return None;
    }
    let model = setup.nonlinear_model().ok()?;
    let mut t = "  static equilibrium (travel from the design position, + bump):\n".to_string();
    for (a, st) in model.axles.iter().zip(model.static_equilibrium()) {
        let along = if a.coil_over().is_some() {
            "along the coil-over"
        } else {
            "wheel rate"
        };
        t.push_str(&format!(
            "    {}: travel {} mm, spring force {} N ({along}), tyre load {} N\n",
            a.label(),
            fixed(st.travel_mm, 3),
            fixed(st.spring_force_n, 1),
            fixed(st.tyre_load_n, 2)
        ));
    }
    Some(t)
}

/// The run's one warning, if a tyre's load falls below zero at some
/// speed: every such speed and axle with its fraction of the time, in one
/// line (without the `warning:` prefix the command line adds). A
/// nonlinear run simulates the lift-off: its line says, as information,
/// how long each tyre left the road ([`nonlinear_lift_off`]).
pub fn run_warning(s: &RideSetup, o: &ScenarioOutcome) -> Option<String> {
    if s.dynamics == DynamicsKind::Nonlinear {
        return nonlinear_lift_off(s, o);
    }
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

/// A nonlinear run's lift-off, if any tyre left the road: e.g.
/// "paper-coil-nonlinear: the front tyre left the road 0.068 % of the time
/// at 80 km/h (simulated: the tyre lifts off and lands again)".
pub fn nonlinear_lift_off(s: &RideSetup, o: &ScenarioOutcome) -> Option<String> {
    let mut cases = Vec::new();
    for r in &o.speeds {
        for (i, &f) in r.tyre_lift_off_fraction.iter().enumerate() {
            if f > 0.0 {
                let tyre = match s.model {
                    ModelKind::QuarterCar => "the tyre".to_string(),
                    _ => format!("the {} tyre", r.wheel_label(i)),
                };
                cases.push(format!(
                    "{tyre} left the road {} % of the time at {} km/h",
                    percent(f),
                    r.speed_kmh
                ));
            }
        }
    }
    if cases.is_empty() {
        return None;
    }
    Some(format!(
        "{}: {} (simulated: the tyre lifts off and lands again)",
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
        Vehicle::Half(_) | Vehicle::Full(_) => &["front", "rear"],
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

#[cfg(test)]
mod tests {
    use super::percent;

    /// Two significant digits of the percentage: 6.8e-4 is 0.068 %,
    /// 0.015 is 1.5 %, 0.123 is 12 %; none is "0".
    #[test]
    fn fractions_print_as_percent_to_two_digits() {
        assert_eq!(percent(6.833e-4), "0.068");
        assert_eq!(percent(5.0e-5), "0.0050");
        assert_eq!(percent(0.015), "1.5");
        assert_eq!(percent(0.123), "12");
        assert_eq!(percent(0.0), "0");
    }
}
