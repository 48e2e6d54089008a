//! The suspension summary of CONVENTIONS §11: one design's bump
//! gradients, roll coefficients, anti-features and steering geometry, by
//! the metric names of §11 and CHECK-VALUES, each with its unit and
//! definition (`summary.csv`). A metric whose vehicle input is missing is
//! left out, with the inputs it needs ([`MissingMetric`]).
//!
//! Everything is read through the [`Linkage`] interface (solved states,
//! poses, the kingpin axis, the upright's twist, the contact point along
//! a normal), for every suspension type alike.

use super::hardpoints::Axle;
use super::roll::roll_point_of;
use super::solver::{Linkage, SolverState};
use super::steering::{
    ackermann_lotus_pct, ackermann_pct, inner_outer_deg, turning_circle_kerb_mm,
    turning_radius_lotus_mm,
};
use super::sweep::{BumpSweep, SweepRange};
use super::vehicle_inputs::{ForcePath, VehicleInputs};
use super::{BumpPoint, KinematicsError};

/// The half-step of the central differences in travel, mm (§11).
const TRAVEL_DIFF_MM: f64 = 0.01;

/// The half-step of the central differences in roll, deg.
const ROLL_DIFF_DEG: f64 = 0.01;

/// The least-squares windows, +-mm on a 1 mm grid.
const FIT_WINDOWS_MM: [f64; 2] = [10.0, 30.0];

/// One metric of the summary.
#[derive(Debug, Clone, PartialEq)]
pub struct SummaryMetric {
    /// The §11 / CHECK-VALUES name, its unit last (`camber_gain_deg_per_mm`).
    pub name: &'static str,
    pub value: f64,
    /// "deg/mm", "mm", "%", "-", ...
    pub unit: &'static str,
    /// What it is, in one line.
    pub definition: &'static str,
}

/// A metric left out for a missing vehicle input.
#[derive(Debug, Clone, PartialEq)]
pub struct MissingMetric {
    pub name: &'static str,
    /// The `[vehicle]` keys (and `kinematics` flags) it needs.
    pub needs: Vec<&'static str>,
}

impl std::fmt::Display for MissingMetric {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} left out: needs the vehicle input{} {} ([vehicle] in the design file, or --{})",
            self.name,
            if self.needs.len() > 1 { "s" } else { "" },
            self.needs.join(", "),
            self.needs
                .iter()
                .map(|k| k.replace('_', "-"))
                .collect::<Vec<_>>()
                .join(", --")
        )
    }
}

/// A design's summary.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Summary {
    /// The metrics computed, in summary.csv order.
    pub metrics: Vec<SummaryMetric>,
    /// The metrics left out, each with the inputs it needs.
    pub missing: Vec<MissingMetric>,
}

impl Summary {
    /// A metric's value by its name, with or without its unit suffix
    /// (`roll_steer_axle_deg_per_deg` or `roll_steer_axle`).
    pub fn value(&self, name: &str) -> Option<f64> {
        self.metric(name).map(|m| m.value)
    }

    /// A metric by its name, with or without its unit suffix.
    pub fn metric(&self, name: &str) -> Option<&SummaryMetric> {
        self.metrics
            .iter()
            .find(|m| m.name == name)
            .or_else(|| self.metrics.iter().find(|m| base_name(m.name) == name))
    }

    fn push(
        &mut self,
        name: &'static str,
        value: f64,
        unit: &'static str,
        definition: &'static str,
    ) {
        self.metrics.push(SummaryMetric {
            name,
            value,
            unit,
            definition,
        });
    }
}

/// Every metric name a summary can hold, in summary.csv order (which of
/// them a design has depends on its axle and its inputs).
pub const SUMMARY_METRIC_NAMES: [&str; 36] = [
    "camber_gain_deg_per_mm",
    "bump_steer_deg_per_mm",
    "camber_gain_fit10_deg_per_mm",
    "camber_gain_fit30_deg_per_mm",
    "bump_steer_fit10_deg_per_mm",
    "bump_steer_fit30_deg_per_mm",
    "caster_gain_deg_per_mm",
    "kpi_gain_deg_per_mm",
    "half_track_rate_mm_per_mm",
    "rc_height_ground_mm",
    "rc_migration_mm_per_mm",
    "travel_per_roll_mm_per_deg",
    "roll_camber_ground_outer_deg_per_deg",
    "roll_camber_body_outer_deg_per_deg",
    "roll_toe_outer_deg_per_deg",
    "roll_toe_inner_deg_per_deg",
    "roll_steer_axle_deg_per_deg",
    "rc_lateral_per_roll_mm_per_deg",
    "slope_k",
    "slope_h",
    "anti_dive_pct",
    "anti_lift_drive_pct",
    "anti_lift_pct",
    "anti_squat_pct",
    "steering_ratio_on_centre",
    "ackermann_on_centre_pct",
    "steering_ratio_lock",
    "steer_inner_lock_deg",
    "steer_outer_lock_deg",
    "ackermann_lock_pct",
    "ackermann_lotus_lock_pct",
    "scrub_radius_mm",
    "turning_circle_kerb_mm",
    "turning_radius_lotus_mm",
    "track_mm",
    "wheelbase_mm",
];

/// A metric name without its unit suffix (`anti_dive` of
/// `anti_dive_pct`, `roll_steer_axle` of `roll_steer_axle_deg_per_deg`).
pub fn base_name(name: &str) -> &str {
    for suffix in [
        "_deg_per_mm",
        "_mm_per_mm",
        "_deg_per_deg",
        "_mm_per_deg",
        "_pct",
        "_deg",
        "_mm",
    ] {
        if let Some(base) = name.strip_suffix(suffix) {
            return base;
        }
    }
    name
}

/// The full name of a metric given as itself (`anti_dive_pct`) or without
/// its unit suffix (`roll_steer_axle`) where exactly one metric has that
/// name; `None` for any other name.
pub fn metric_name(name: &str) -> Option<&'static str> {
    if let Some(m) = SUMMARY_METRIC_NAMES.into_iter().find(|m| *m == name) {
        return Some(m);
    }
    let mut by_base = SUMMARY_METRIC_NAMES
        .into_iter()
        .filter(|m| base_name(m) == name);
    match (by_base.next(), by_base.next()) {
        (Some(m), None) => Some(m),
        _ => None,
    }
}

/// Least-squares slope of (x, y) pairs.
fn fit_slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let (mx, my) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, y)| (a + x / n, b + y / n));
    let (sxy, sxx) = points.iter().fold((0.0, 0.0), |(a, b), (x, y)| {
        (a + (x - mx) * (y - my), b + (x - mx) * (x - mx))
    });
    sxy / sxx
}

/// The anti-features' side-view slopes at a state: slope_K = v_K,x / v_K,z
/// and slope_H = v_H,x / v_H,z of the upright's material points at K and H.
pub fn anti_slopes(linkage: &Linkage, state: &SolverState) -> (f64, f64) {
    let twist = linkage.upright_twist(state);
    let pose = linkage.pose(state);
    let vk = twist.velocity_of(&pose.contact_point);
    let vh = twist.velocity_of(&pose[super::Hardpoint::WheelCenter]);
    (vk.x / vk.z, vh.x / vh.z)
}

/// The anti metrics of an axle (§11), each a value or the inputs it
/// lacks, at travel `travel_mm` with the slopes (slope_K, slope_H).
pub fn anti_metrics(
    axle: Axle,
    inputs: &VehicleInputs,
    travel_mm: f64,
    (slope_k, slope_h): (f64, f64),
) -> Vec<(&'static str, Result<f64, Vec<&'static str>>)> {
    let pick = |path: ForcePath| match path {
        ForcePath::Outboard => slope_k,
        ForcePath::Inboard => slope_h,
    };
    let one = |fraction: Option<f64>,
               fraction_key: &'static str,
               path: Option<ForcePath>,
               path_key: &'static str,
               sign: f64,
               front: bool| {
        let mut needs = Vec::new();
        for (given, key) in [
            (inputs.wheelbase_mm.is_some(), "wheelbase_mm"),
            (inputs.cg_height_mm.is_some(), "cg_height_mm"),
            (fraction.is_some(), fraction_key),
            (path.is_some(), path_key),
        ] {
            if !given {
                needs.push(key);
            }
        }
        match (inputs.wheelbase_mm, inputs.cg_height_mm, fraction, path) {
            (Some(l), Some(h), Some(p), Some(path)) => {
                let share = if front { p } else { 1.0 - p };
                Ok(sign * 100.0 * share * l / (h - travel_mm) * pick(path))
            }
            _ => Err(needs),
        }
    };
    let (bf, df) = (inputs.brake_front_fraction, inputs.drive_front_fraction);
    match axle {
        Axle::Front => vec![
            (
                "anti_dive_pct",
                one(
                    bf,
                    "brake_front_fraction",
                    inputs.brakes,
                    "brakes",
                    -1.0,
                    true,
                ),
            ),
            (
                "anti_lift_drive_pct",
                one(
                    df,
                    "drive_front_fraction",
                    inputs.drive,
                    "drive",
                    -1.0,
                    true,
                ),
            ),
        ],
        Axle::Rear => vec![
            (
                "anti_lift_pct",
                one(
                    bf,
                    "brake_front_fraction",
                    inputs.brakes,
                    "brakes",
                    1.0,
                    false,
                ),
            ),
            (
                "anti_squat_pct",
                one(
                    df,
                    "drive_front_fraction",
                    inputs.drive,
                    "drive",
                    1.0,
                    false,
                ),
            ),
        ],
    }
}

/// The definitions of summary.csv, by metric.
fn definition(name: &str) -> &'static str {
    match name {
        "anti_dive_pct" => {
            "-100 p_bf (L / h) slope at design (slope_K outboard brakes, slope_H inboard)"
        }
        "anti_lift_drive_pct" => {
            "-100 p_df (L / h) slope at design (slope_H inboard drive, slope_K hub motors)"
        }
        "anti_lift_pct" => {
            "+100 (1 - p_bf) (L / h) slope at design (slope_K outboard brakes, slope_H inboard)"
        }
        "anti_squat_pct" => {
            "+100 (1 - p_df) (L / h) slope at design (slope_H inboard drive, slope_K hub motors)"
        }
        _ => "",
    }
}

/// The anti-percentages against bump travel (the `bump.csv` columns
/// they add): the ones whose inputs are all given, h_s = h - s.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AntiSweep {
    /// The column names (`anti_dive_pct`, ...).
    pub columns: Vec<&'static str>,
    /// One row per travel point of the sweep, in column order.
    pub rows: Vec<Vec<f64>>,
}

impl Linkage {
    /// The anti-percentages at every travel of `range` (rack 0).
    pub fn anti_sweep(
        &self,
        range: &SweepRange,
        inputs: &VehicleInputs,
    ) -> Result<AntiSweep, KinematicsError> {
        let columns: Vec<&'static str> = anti_metrics(self.axle(), inputs, 0.0, (0.0, 0.0))
            .into_iter()
            .filter(|(_, v)| v.is_ok())
            .map(|(name, _)| name)
            .collect();
        if columns.is_empty() {
            return Ok(AntiSweep::default());
        }
        let range = SweepRange::new(range.min_mm, range.max_mm, range.step_mm)?;
        let rows = super::sweep::walk(
            self,
            &range.values(),
            |t| (t, 0.0),
            |state| {
                anti_metrics(
                    self.axle(),
                    inputs,
                    state.travel_mm(),
                    anti_slopes(self, state),
                )
                .into_iter()
                .filter_map(|(_, v)| v.ok())
                .collect()
            },
        )?;
        Ok(AntiSweep { columns, rows })
    }

    /// The anti-percentages at the design position whose inputs are all
    /// given (the summary's values, the anti columns' static values).
    pub fn anti_at_design(&self, inputs: &VehicleInputs) -> Vec<(&'static str, f64)> {
        let slopes = anti_slopes(self, &self.design_state());
        anti_metrics(self.axle(), inputs, 0.0, slopes)
            .into_iter()
            .filter_map(|(name, v)| v.ok().map(|v| (name, v)))
            .collect()
    }

    /// The summary of the design with the vehicle inputs `inputs` (their
    /// own checks first). Fails only where the linkage cannot be solved
    /// (a bump sweep of +-30 mm, the roll coefficients, the rack lock).
    pub fn summary(&self, inputs: &VehicleInputs) -> Result<Summary, KinematicsError> {
        self.summary_with(inputs, None)
    }

    /// [`Linkage::summary`], its fits taken from `paper_bump` when given:
    /// this linkage's sweep over [`SweepRange::paper_bump`], already solved
    /// (the optimizer's own bump sweep, when it is over that range).
    pub fn summary_with(
        &self,
        inputs: &VehicleInputs,
        paper_bump: Option<&BumpSweep>,
    ) -> Result<Summary, KinematicsError> {
        let mut out = Summary::default();
        let design = self.design_state();
        let at0 = self.bump_point(&design);
        let up = self.bump_point(&self.step(&design, TRAVEL_DIFF_MM, 0.0)?);
        let down = self.bump_point(&self.step(&design, -TRAVEL_DIFF_MM, 0.0)?);
        let rate = |f: fn(&BumpPoint) -> f64| (f(&up) - f(&down)) / (2.0 * TRAVEL_DIFF_MM);
        let camber_gain = rate(|p| p.camber_deg);
        let bump_steer = rate(|p| p.toe_deg);
        out.push(
            "camber_gain_deg_per_mm",
            camber_gain,
            "deg/mm",
            "d camber / d travel at design (central difference, 0.01 mm)",
        );
        out.push(
            "bump_steer_deg_per_mm",
            bump_steer,
            "deg/mm",
            "d toe / d travel at design, + toe-in in bump",
        );
        let solved;
        let bump = match paper_bump {
            Some(b) => b,
            None => {
                solved = self.bump_sweep(&SweepRange::paper_bump())?;
                &solved
            }
        };
        let fit = |w: f64, f: fn(&BumpPoint) -> f64| {
            let pts: Vec<(f64, f64)> = bump
                .points
                .iter()
                .filter(|p| p.travel_mm.abs() <= w + 1e-9)
                .map(|p| (p.travel_mm, f(p)))
                .collect();
            fit_slope(&pts)
        };
        let [w10, w30] = FIT_WINDOWS_MM;
        out.push(
            "camber_gain_fit10_deg_per_mm",
            fit(w10, |p| p.camber_deg),
            "deg/mm",
            "least-squares slope of camber over travel -10..10 mm, 1 mm grid",
        );
        out.push(
            "camber_gain_fit30_deg_per_mm",
            fit(w30, |p| p.camber_deg),
            "deg/mm",
            "least-squares slope of camber over travel -30..30 mm, 1 mm grid",
        );
        out.push(
            "bump_steer_fit10_deg_per_mm",
            fit(w10, |p| p.toe_deg),
            "deg/mm",
            "least-squares slope of toe over travel -10..10 mm, 1 mm grid",
        );
        out.push(
            "bump_steer_fit30_deg_per_mm",
            fit(w30, |p| p.toe_deg),
            "deg/mm",
            "least-squares slope of toe over travel -30..30 mm, 1 mm grid",
        );
        out.push(
            "caster_gain_deg_per_mm",
            rate(|p| p.caster_deg),
            "deg/mm",
            "d caster / d travel at design",
        );
        out.push(
            "kpi_gain_deg_per_mm",
            rate(|p| p.kpi_deg),
            "deg/mm",
            "d KPI / d travel at design",
        );
        out.push(
            "half_track_rate_mm_per_mm",
            rate(|p| p.half_track_change_mm),
            "mm/mm",
            "d K_y / d travel at design",
        );
        let h_rc = at0.roll_center_height_ground_mm;
        out.push(
            "rc_height_ground_mm",
            h_rc,
            "mm",
            "kinematic roll-centre height above ground at design (CONVENTIONS §1)",
        );
        out.push(
            "rc_migration_mm_per_mm",
            rate(|p| p.roll_center_height_ground_mm),
            "mm/mm",
            "d (roll-centre height to ground) / d travel at design",
        );
        self.roll_metrics(&mut out, h_rc)?;
        let slopes = anti_slopes(self, &design);
        out.push(
            "slope_k",
            slopes.0,
            "-",
            "side-view slope v_x / v_z of the upright's material point at K, per unit travel",
        );
        out.push(
            "slope_h",
            slopes.1,
            "-",
            "side-view slope v_x / v_z of the upright's material point at H, per unit travel",
        );
        for (name, value) in anti_metrics(self.axle(), inputs, 0.0, slopes) {
            match value {
                Ok(v) => out.push(name, v, "%", definition(name)),
                Err(needs) => out.missing.push(MissingMetric { name, needs }),
            }
        }
        if self.axle() == Axle::Front {
            self.steering_metrics(&mut out, inputs, at0.scrub_radius_mm)?;
        }
        Ok(out)
    }

    /// The roll coefficients at phi = 0 by five-point central differences
    /// in roll (error O(h^4)).
    fn roll_metrics(&self, out: &mut Summary, h_rc: f64) -> Result<(), KinematicsError> {
        let d = ROLL_DIFF_DEG;
        let w = self.walk_roll(&[-2.0 * d, -d, d, 2.0 * d], h_rc)?;
        let at = |i: usize, phi: f64| roll_point_of(self, phi, h_rc, &w[i], &w[3 - i]);
        let (m2, m1, p1, p2) = (at(0, -2.0 * d), at(1, -d), at(2, d), at(3, 2.0 * d));
        let stencil = |f: &dyn Fn(&super::RollPoint) -> f64| {
            (f(&m2) - 8.0 * f(&m1) + 8.0 * f(&p1) - f(&p2)) / (12.0 * d)
        };
        out.push(
            "travel_per_roll_mm_per_deg",
            stencil(&|p| p.right.travel_mm),
            "mm/deg",
            "d (outer wheel's travel) / d roll at 0 (= K_y pi / 180)",
        );
        out.push("roll_camber_ground_outer_deg_per_deg", stencil(&|p| p.right.camber_ground_deg), "deg/deg", "d (outer wheel's camber to ground) / d roll at 0; roll + right side down, right wheel outer");
        out.push(
            "roll_camber_body_outer_deg_per_deg",
            stencil(&|p| p.right.camber_body_deg),
            "deg/deg",
            "d (outer wheel's camber to body) / d roll at 0 (= camber_gain K_y pi / 180)",
        );
        out.push(
            "roll_toe_outer_deg_per_deg",
            stencil(&|p| p.right.toe_deg),
            "deg/deg",
            "d (outer wheel's toe) / d roll at 0",
        );
        out.push(
            "roll_toe_inner_deg_per_deg",
            stencil(&|p| p.left.toe_deg),
            "deg/deg",
            "d (inner wheel's toe) / d roll at 0",
        );
        out.push(
            "roll_steer_axle_deg_per_deg",
            stencil(&|p| p.steer_mean_deg),
            "deg/deg",
            "d (mean steer, + left) / d roll at 0; on a front axle - = roll understeer",
        );
        if [&m2, &m1, &p1, &p2].iter().all(|p| p.rc_y_mm.is_some()) {
            let rc = stencil(&|p| p.rc_y_mm.unwrap_or(f64::NAN));
            out.push(
                "rc_lateral_per_roll_mm_per_deg",
                rc,
                "mm/deg",
                "d (roll-centre lateral position, + right) / d roll at 0",
            );
        }
        Ok(())
    }

    /// The steering metrics of a front axle (§11).
    fn steering_metrics(
        &self,
        out: &mut Summary,
        inputs: &VehicleInputs,
        scrub_radius_mm: f64,
    ) -> Result<(), KinematicsError> {
        let track = 2.0 * self.design_contact_point().y;
        out.push("track_mm", track, "mm", "T = 2 K0_y");
        let c = self.on_centre()?;
        let missing = |out: &mut Summary, name, needs: Vec<&'static str>| {
            out.missing.push(MissingMetric { name, needs })
        };
        match inputs.rack_mm_per_rev {
            Some(gain) => out.push(
                "steering_ratio_on_centre",
                (360.0 / gain) / c.rate_rad_per_mm.to_degrees().abs(),
                "-",
                "|d theta / d delta_m| at rack 0, theta = 360 r / c (SAE J670)",
            ),
            None => missing(out, "steering_ratio_on_centre", vec!["rack_mm_per_rev"]),
        }
        match inputs.wheelbase_mm {
            Some(l) => {
                out.push("wheelbase_mm", l, "mm", "L, the vehicle input");
                out.push("ackermann_on_centre_pct", -100.0 * l / track * c.curvature_rad_per_mm2 / c.rate_rad_per_mm.powi(2), "%", "-100 (L/T) delta_R''(0) / delta_R'(0)^2 (rad, derivatives in rack): the limit of both Ackermann formulas");
            }
            None => missing(out, "ackermann_on_centre_pct", vec!["wheelbase_mm"]),
        }
        let Some(lock) = inputs.rack_lock_mm else {
            for name in [
                "steering_ratio_lock",
                "steer_inner_lock_deg",
                "steer_outer_lock_deg",
                "ackermann_lock_pct",
                "ackermann_lotus_lock_pct",
                "turning_circle_kerb_mm",
                "turning_radius_lotus_mm",
            ] {
                missing(out, name, vec!["rack_lock_mm"]);
            }
            return Ok(());
        };
        let lock_error = |e| KinematicsError::RackLock {
            rack_lock_mm: lock,
            source: Box::new(e),
        };
        let design = self.design_state();
        let right = self.rack_point(&design, lock).map_err(lock_error)?;
        let left = self.rack_point(&design, -lock).map_err(lock_error)?;
        // At rack +lock: the right wheel steers by its toe, the left by
        // minus the right wheel's toe at -lock.
        let (inner, outer) = inner_outer_deg(right.toe_deg, -left.toe_deg);
        out.push(
            "steer_inner_lock_deg",
            inner,
            "deg",
            "inner wheel's steer magnitude at the rack lock",
        );
        out.push(
            "steer_outer_lock_deg",
            outer,
            "deg",
            "outer wheel's steer magnitude at the rack lock",
        );
        match inputs.rack_mm_per_rev {
            Some(gain) => {
                let mean_rate = (right.toe_rate_deg_per_mm + left.toe_rate_deg_per_mm) / 2.0;
                out.push(
                    "steering_ratio_lock",
                    (360.0 / gain) / mean_rate.abs(),
                    "-",
                    "|d theta / d delta_m| at the rack lock",
                );
            }
            None => missing(out, "steering_ratio_lock", vec!["rack_mm_per_rev"]),
        }
        let Some(l) = inputs.wheelbase_mm else {
            for name in [
                "ackermann_lock_pct",
                "ackermann_lotus_lock_pct",
                "turning_circle_kerb_mm",
                "turning_radius_lotus_mm",
            ] {
                missing(out, name, vec!["wheelbase_mm"]);
            }
            return Ok(());
        };
        out.push(
            "ackermann_lock_pct",
            ackermann_pct(l, track, inner, outer),
            "%",
            "100 (L/T) (cot delta_o - cot delta_i) at the rack lock",
        );
        out.push(
            "ackermann_lotus_lock_pct",
            ackermann_lotus_pct(l, track, inner, outer),
            "%",
            "Lotus: 100 (delta_i - delta_o) / (delta_i,A - delta_o,A) at the rack lock",
        );
        out.push(
            "scrub_radius_mm",
            scrub_radius_mm,
            "mm",
            "scrub radius at design (CONVENTIONS §1)",
        );
        out.push(
            "turning_circle_kerb_mm",
            turning_circle_kerb_mm(l, outer, scrub_radius_mm),
            "mm",
            "2 (L / sin delta_o + scrub radius) at the rack lock, kerb to kerb",
        );
        out.push("turning_radius_lotus_mm", turning_radius_lotus_mm(l, inner, outer), "mm", "Lotus's turning circle radius (L/2)(cot delta_i + cot delta_o), centre line, at the rack lock");
        Ok(())
    }
}
