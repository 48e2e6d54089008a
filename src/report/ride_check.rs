//! The ride check of an optimization on ride objectives (ride_check.csv):
//! the alignment change in ride that the objectives predicted (the linear
//! half car's travel spread, Gauss-Hermite through the kinematics: the rms
//! about the design position of a zero-mean travel) against the
//! time-domain run through each design's kinematics (the nonlinear model)
//! with the ride scenario's own coil-over, driven [`RIDE_CHECK_DURATION_S`]
//! per speed on its road (over 120 s the sampling error of an rms is
//! several per cent; over 600 s about 2 %). The run is nonlinear in the
//! kinematics and the tyres; its damper and stops are the scenario's (for
//! scenarios/optimize-ride.toml, paper-coil.toml's linear damper and no
//! stops, not paper-coil-nonlinear.toml's digressive damper and stops),
//! which [`RideCheckRow::simulated_with`] states.

use std::sync::Arc;

use rayon::prelude::*;

use crate::kinematics::{Axle, CornerTable, Design, Linkage};
use crate::optimize::ride::RideValues;
use crate::progress::Progress;
use crate::report::table::{csv_field, Table};
use crate::report::text::fixed;
use crate::simulate::run::{run_speed, NoHistory, RunError};
use crate::simulate::{DynamicsKind, RideSetup};
use crate::vehicle::coupling::coil_over_wheel_rates;
use crate::vehicle::Vehicle;

/// Simulated time per speed and design (s).
pub const RIDE_CHECK_DURATION_S: f64 = 1200.0;

/// Columns of ride_check.csv.
pub const RIDE_CHECK_HEADER: [&str; 7] = [
    "design",
    "speed_kmh",
    "travel_rms_front_mm",
    "toe_ride_rms_deg",
    "camber_ride_rms_deg",
    "toe_ride_rms_simulated_deg",
    "camber_ride_rms_simulated_deg",
];

/// One row: a design at a speed, predicted and simulated.
#[derive(Debug, Clone, PartialEq)]
pub struct RideCheckRow {
    /// `original` or `optimized`.
    pub design: String,
    pub speed_kmh: f64,
    /// Predicted front travel rms (mm).
    pub travel_rms_front_mm: f64,
    pub toe_ride_rms_deg: f64,
    pub camber_ride_rms_deg: f64,
    pub toe_ride_rms_simulated_deg: f64,
    pub camber_ride_rms_simulated_deg: f64,
    /// The simulated front travel rms (mm), printed beside the prediction.
    pub travel_rms_front_simulated_mm: f64,
    /// What the simulation ran ([`simulated_with`]).
    pub simulated_with: String,
}

/// The simulation of a check on `base`, in words: the run's length, the
/// scenario, its front damper (linear rate or curve) and stops.
pub fn simulated_with(base: &RideSetup) -> String {
    let file = base
        .source
        .file_name()
        .map_or_else(|| base.name.clone(), |f| f.to_string_lossy().into_owned());
    let corner = match &base.front_design {
        Some(d) => {
            let damper = match &d.damper_curve {
                Some(_) => "its damper curve".to_string(),
                None => format!(
                    "a linear damper of {} N s/m",
                    crate::report::text::fixed(d.coil.damper_rate_n_s_per_m, 0)
                ),
            };
            let stops = match (&d.bump_stop, &d.rebound_stop) {
                (None, None) => "no stops",
                (Some(_), None) => "a bump stop",
                (None, Some(_)) => "a rebound stop",
                (Some(_), Some(_)) => "bump and rebound stops",
            };
            format!("{damper}, {stops}")
        }
        None => "no coupled front corner".into(),
    };
    format!(
        "{RIDE_CHECK_DURATION_S:.0} s runs through each design's kinematics (the nonlinear model: unilateral tyres) with {file}'s coil-over ({corner})"
    )
}

/// Why the check could not run.
#[derive(Debug, thiserror::Error)]
pub enum RideCheckError {
    #[error("the ride check of design `{design}`: {reason}")]
    Setup { design: String, reason: String },
    #[error("the ride check of design `{design}`: {source}")]
    Run {
        design: String,
        #[source]
        source: RunError,
    },
}

/// `base` (the `[ride]` scenario, with a design-coupled front axle) run
/// nonlinearly for [`RIDE_CHECK_DURATION_S`] at `speeds_kmh` with `design`
/// in front (keeping the coil-over: the full wheel rate for the linear
/// parts, the design's tables for the run).
pub fn nonlinear_setup(
    base: &RideSetup,
    design: &Design,
    speeds_kmh: &[f64],
) -> Result<RideSetup, String> {
    let mut setup = base.clone();
    let mut front = base
        .front_design
        .clone()
        .ok_or("the ride scenario's front axle is not design-coupled")?;
    let w = setup.static_sprung_loads_n()[0];
    let rates = coil_over_wheel_rates(design, front.coil, w).map_err(|e| e.to_string())?;
    let linkage = Linkage::new(design).map_err(|e| e.to_string())?;
    let table = CornerTable::tabulate(&linkage, None).map_err(|e| e.to_string())?;
    front.design_name = design.name.clone();
    front.rates = rates;
    front.table = Some(Arc::new(table));
    if let Vehicle::Half(h) = &mut setup.vehicle {
        h.front.spring_rate_n_per_m = rates.wheel_rate_n_per_m;
        h.front.damping_n_s_per_m = rates.wheel_damping_n_s_per_m;
    }
    setup.front_design = Some(front);
    setup.dynamics = DynamicsKind::Nonlinear;
    setup.duration_s = RIDE_CHECK_DURATION_S;
    setup.speeds_kmh = speeds_kmh.to_vec();
    setup.validate().map_err(|e| e.to_string())?;
    Ok(setup)
}

/// The check of each `(label, design, predicted)` at the predicted speeds:
/// every run in parallel, each from the scenario's seed (the same road).
pub fn ride_check(
    base: &RideSetup,
    designs: &[(&str, &Design, &RideValues)],
    progress: &dyn Progress,
) -> Result<Vec<RideCheckRow>, RideCheckError> {
    let mut jobs = Vec::new();
    let with = simulated_with(base);
    for (label, design, predicted) in designs {
        let speeds: Vec<f64> = predicted.speeds.iter().map(|s| s.speed_kmh).collect();
        let setup =
            nonlinear_setup(base, design, &speeds).map_err(|reason| RideCheckError::Setup {
                design: design.name.clone(),
                reason,
            })?;
        for p in &predicted.speeds {
            jobs.push((label.to_string(), design.name.clone(), setup.clone(), *p));
        }
    }
    let total: u64 = jobs.iter().map(|j| j.2.steps() as u64).sum();
    progress.start(total, "ride check: nonlinear runs");
    let rows = jobs
        .par_iter()
        .map(|(label, name, setup, p)| {
            let r = run_speed(setup, p.speed_kmh, &mut NoHistory, progress).map_err(|source| {
                RideCheckError::Run {
                    design: name.clone(),
                    source,
                }
            })?;
            let corner = r.corner(Axle::Front).ok_or_else(|| RideCheckError::Setup {
                design: name.clone(),
                reason: "no coupled front corner in the run".into(),
            })?;
            Ok(RideCheckRow {
                design: label.clone(),
                speed_kmh: p.speed_kmh,
                travel_rms_front_mm: p.travel_rms_front_m * 1e3,
                toe_ride_rms_deg: p.toe_ride_rms_deg,
                camber_ride_rms_deg: p.camber_ride_rms_deg,
                toe_ride_rms_simulated_deg: corner.rms_toe_change_deg,
                camber_ride_rms_simulated_deg: corner.rms_camber_change_deg,
                travel_rms_front_simulated_mm: r
                    .output_rms_of(crate::vehicle::Channel::Travel(Axle::Front))
                    .unwrap_or(f64::NAN)
                    * 1e3,
                simulated_with: with.clone(),
            })
        })
        .collect::<Result<Vec<_>, RideCheckError>>();
    progress.finish();
    rows
}

/// ride_check.csv.
pub fn ride_check_table(rows: &[RideCheckRow]) -> Table {
    let mut t = Table::new(&RIDE_CHECK_HEADER);
    t.rows = rows
        .iter()
        .map(|r| {
            let mut row = vec![r.design.clone()];
            row.extend(
                [
                    r.speed_kmh,
                    r.travel_rms_front_mm,
                    r.toe_ride_rms_deg,
                    r.camber_ride_rms_deg,
                    r.toe_ride_rms_simulated_deg,
                    r.camber_ride_rms_simulated_deg,
                ]
                .map(csv_field),
            );
            row
        })
        .collect();
    t
}

/// The check as printed: predicted against simulated, with the deviation.
pub fn ride_check_text(rows: &[RideCheckRow]) -> String {
    let mut s = format!(
        "Ride check: predicted (the linear half car's travel spread, Gauss-Hermite through the kinematics; rms about the design position) against {} (rms about the static position):\n",
        rows.first().map_or_else(
            || format!("{RIDE_CHECK_DURATION_S:.0} s runs"),
            |r| r.simulated_with.clone()
        )
    );
    s.push_str(
        "design       speed   travel rms mm      toe rms deg                camber rms deg\n",
    );
    s.push_str(
        "              km/h   pred.   sim.     pred.    sim.   dev.      pred.    sim.   dev.\n",
    );
    let dev = |sim: f64, pred: f64| format!("{:+.1} %", (sim / pred - 1.0) * 100.0);
    for r in rows {
        s.push_str(&format!(
            "{:<11} {:>6} {:>7} {:>6}   {:>7} {:>7} {:>7}   {:>7} {:>7} {:>7}\n",
            r.design,
            fixed(r.speed_kmh, 0),
            fixed(r.travel_rms_front_mm, 2),
            fixed(r.travel_rms_front_simulated_mm, 2),
            fixed(r.toe_ride_rms_deg, 4),
            fixed(r.toe_ride_rms_simulated_deg, 4),
            dev(r.toe_ride_rms_simulated_deg, r.toe_ride_rms_deg),
            fixed(r.camber_ride_rms_deg, 4),
            fixed(r.camber_ride_rms_simulated_deg, 4),
            dev(r.camber_ride_rms_simulated_deg, r.camber_ride_rms_deg),
        ));
    }
    s
}
