//! The steering geometry of CONVENTIONS §11: steer angles at travel 0
//! against rack travel (by continuation from rack 0), the steering ratio
//! (SAE J670), Ackermann (§11's own and Lotus's formula, named apart) and
//! the turning circle. The left wheel at rack r is the right wheel at
//! rack -r (the mirror image, [`Linkage::steer_sweep`]).

use super::solver::{Linkage, SolverState};
use super::KinematicsError;

/// The largest rack step of a continuation toward the lock, mm.
const RACK_STEP_MM: f64 = 5.0;

/// The half-step of a central difference in rack, mm.
pub(super) const RACK_DIFF_MM: f64 = 0.01;

/// The stencil step of the on-centre derivatives, mm (five points,
/// error O(h^4); the round-off of a second difference grows as 1/h^2).
const ON_CENTRE_STEP_MM: f64 = 0.5;

/// ackermann_pct = 100 (L/T) (cot delta_o - cot delta_i): 100 = both
/// wheels' axle lines meet on the rear-axle line, 0 = parallel steer.
pub fn ackermann_pct(wheelbase_mm: f64, track_mm: f64, inner_deg: f64, outer_deg: f64) -> f64 {
    let cot = |d: f64| 1.0 / d.to_radians().tan();
    100.0 * wheelbase_mm / track_mm * (cot(outer_deg) - cot(inner_deg))
}

/// Lotus's Ackermann, `ackermann_lotus_pct` = 100 (delta_i - delta_o) /
/// (delta_i,A - delta_o,A), the exact-Ackermann pair at the mean turn
/// radius R_m = L / tan((delta_i + delta_o) / 2).
pub fn ackermann_lotus_pct(
    wheelbase_mm: f64,
    track_mm: f64,
    inner_deg: f64,
    outer_deg: f64,
) -> f64 {
    let l = wheelbase_mm;
    let r_m = l / ((inner_deg + outer_deg) / 2.0).to_radians().tan();
    let inner_a = (l / (r_m - track_mm / 2.0)).atan().to_degrees();
    let outer_a = (l / (r_m + track_mm / 2.0)).atan().to_degrees();
    100.0 * (inner_deg - outer_deg) / (inner_a - outer_a)
}

/// Lotus's "turning circle radius" (L/2)(cot delta_i + cot delta_o), a
/// centre-line radius, mm.
pub fn turning_radius_lotus_mm(wheelbase_mm: f64, inner_deg: f64, outer_deg: f64) -> f64 {
    let cot = |d: f64| 1.0 / d.to_radians().tan();
    wheelbase_mm / 2.0 * (cot(inner_deg) + cot(outer_deg))
}

/// The kerb-to-kerb turning circle 2 (L / sin delta_o + scrub radius), mm.
pub fn turning_circle_kerb_mm(wheelbase_mm: f64, outer_deg: f64, scrub_radius_mm: f64) -> f64 {
    2.0 * (wheelbase_mm / outer_deg.to_radians().sin() + scrub_radius_mm)
}

/// The right wheel at one rack value (travel 0).
#[derive(Debug, Clone, Copy)]
pub(super) struct RackPoint {
    pub state: SolverState,
    /// Its toe = its steer angle (+ left), deg.
    pub toe_deg: f64,
    /// d toe / d rack by a central difference at [`RACK_DIFF_MM`], deg/mm.
    pub toe_rate_deg_per_mm: f64,
}

/// The on-centre derivatives of the right wheel's steer angle in rack.
#[derive(Debug, Clone, Copy)]
pub(super) struct OnCentre {
    /// delta_R'(0), rad/mm.
    pub rate_rad_per_mm: f64,
    /// delta_R''(0), rad/mm^2.
    pub curvature_rad_per_mm2: f64,
}

impl Linkage {
    /// The right wheel's toe at travel 0 and rack `rack_mm`, continuing
    /// from `from`.
    fn toe_at(
        &self,
        from: &SolverState,
        rack_mm: f64,
    ) -> Result<(SolverState, f64), KinematicsError> {
        let state = self.step(from, 0.0, rack_mm)?;
        Ok((state, self.pose(&state).toe_deg()))
    }

    /// The right wheel at rack `rack_mm` with its toe rate, continuing
    /// from `from` in steps of at most [`RACK_STEP_MM`].
    pub(super) fn rack_point(
        &self,
        from: &SolverState,
        rack_mm: f64,
    ) -> Result<RackPoint, KinematicsError> {
        let mut state = *from;
        let n = ((rack_mm - from.rack_mm()).abs() / RACK_STEP_MM)
            .ceil()
            .max(1.0) as usize;
        for i in 1..=n {
            let r = from.rack_mm() + (rack_mm - from.rack_mm()) * i as f64 / n as f64;
            state = self.step(&state, 0.0, r)?;
        }
        let toe_deg = self.pose(&state).toe_deg();
        let (_, up) = self.toe_at(&state, rack_mm + RACK_DIFF_MM)?;
        let (_, down) = self.toe_at(&state, rack_mm - RACK_DIFF_MM)?;
        Ok(RackPoint {
            state,
            toe_deg,
            toe_rate_deg_per_mm: (up - down) / (2.0 * RACK_DIFF_MM),
        })
    }

    /// delta_R'(0) and delta_R''(0) by five-point stencils.
    pub(super) fn on_centre(&self) -> Result<OnCentre, KinematicsError> {
        let h = ON_CENTRE_STEP_MM;
        let d = self.design_state();
        let f0 = self.pose(&d).toe_deg().to_radians();
        let (s1, f1) = self.toe_at(&d, h)?;
        let (_, f2) = self.toe_at(&s1, 2.0 * h)?;
        let (s_1, f_1) = self.toe_at(&d, -h)?;
        let (_, f_2) = self.toe_at(&s_1, -2.0 * h)?;
        let (f1, f2, f_1, f_2) = (
            f1.to_radians(),
            f2.to_radians(),
            f_1.to_radians(),
            f_2.to_radians(),
        );
        Ok(OnCentre {
            rate_rad_per_mm: (f_2 - 8.0 * f_1 + 8.0 * f1 - f2) / (12.0 * h),
            curvature_rad_per_mm2: (-f2 + 16.0 * f1 - 30.0 * f0 + 16.0 * f_1 - f_2)
                / (12.0 * h * h),
        })
    }
}

/// Inner and outer steer magnitudes (deg) of a rack row from the right
/// wheel's steer `right_deg` and the left's `left_deg` (both + left):
/// the inner wheel is the one on the side the car turns to.
pub fn inner_outer_deg(right_deg: f64, left_deg: f64) -> (f64, f64) {
    if right_deg + left_deg < 0.0 {
        (right_deg.abs(), left_deg.abs())
    } else {
        (left_deg.abs(), right_deg.abs())
    }
}

/// The steering columns of one `steer.csv` row (§11): the mean steer,
/// both Ackermann formulas, the steering ratio and Lotus's radius, each
/// `None` where its input (wheelbase, rack gain) is missing or where it
/// is undefined (the radius at rack 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteerGeometry {
    pub rack_mm: f64,
    /// (delta_right + delta_left) / 2, + left, deg.
    pub steer_mean_deg: f64,
    /// At rack 0: the on-centre limit shared by both formulas.
    pub ackermann_pct: Option<f64>,
    pub ackermann_lotus_pct: Option<f64>,
    pub steering_ratio: Option<f64>,
    pub turning_radius_lotus_mm: Option<f64>,
}

/// The steer.csv columns [`SteerGeometry`] adds.
pub const STEER_GEOMETRY_COLUMNS: [&str; 5] = [
    "steer_mean_deg",
    "ackermann_pct",
    "ackermann_lotus_pct",
    "steering_ratio",
    "turning_radius_lotus_mm",
];

impl SteerGeometry {
    /// The added columns' values, in [`STEER_GEOMETRY_COLUMNS`] order.
    pub fn csv_values(&self) -> [Option<f64>; 5] {
        [
            Some(self.steer_mean_deg),
            self.ackermann_pct,
            self.ackermann_lotus_pct,
            self.steering_ratio,
            self.turning_radius_lotus_mm,
        ]
    }
}

impl Linkage {
    /// The steering columns at each rack value of `range` (travel 0), by
    /// continuation from rack 0; a front axle only.
    pub fn steer_geometry(
        &self,
        range: &super::SweepRange,
        wheelbase_mm: Option<f64>,
        rack_mm_per_rev: Option<f64>,
    ) -> Result<Vec<SteerGeometry>, KinematicsError> {
        if self.axle() == super::Axle::Rear {
            return Err(KinematicsError::NotSteered);
        }
        let range = super::SweepRange::new(range.min_mm, range.max_mm, range.step_mm)?;
        let grid = range.values();
        let mut racks: Vec<f64> = grid.iter().flat_map(|r| [*r, -*r]).collect();
        racks.sort_by(f64::total_cmp);
        racks.dedup();
        let split = racks.partition_point(|v| *v < 0.0);
        let mut points = Vec::with_capacity(racks.len());
        let mut state = self.design_state();
        for r in racks[..split].iter().rev() {
            let p = self.rack_point(&state, *r)?;
            state = p.state;
            points.push(p);
        }
        points.reverse();
        let mut state = self.design_state();
        for r in &racks[split..] {
            let p = self.rack_point(&state, *r)?;
            state = p.state;
            points.push(p);
        }
        let find = |r: f64| &points[racks.partition_point(|v| *v < r)];
        let track = 2.0 * self.design_contact_point().y;
        let on_centre = match wheelbase_mm {
            Some(l) => {
                let c = self.on_centre()?;
                Some(-100.0 * l / track * c.curvature_rad_per_mm2 / c.rate_rad_per_mm.powi(2))
            }
            None => None,
        };
        Ok(grid
            .iter()
            .map(|r| {
                let (right, left) = (find(*r), find(-*r));
                let (steer_r, steer_l) = (right.toe_deg, -left.toe_deg);
                let mean = (steer_r + steer_l) / 2.0;
                let mean_rate = (right.toe_rate_deg_per_mm + left.toe_rate_deg_per_mm) / 2.0;
                let (inner, outer) = inner_outer_deg(steer_r, steer_l);
                let turning = mean != 0.0;
                SteerGeometry {
                    rack_mm: *r,
                    steer_mean_deg: mean,
                    ackermann_pct: wheelbase_mm.and_then(|l| {
                        if turning {
                            Some(ackermann_pct(l, track, inner, outer))
                        } else {
                            on_centre
                        }
                    }),
                    ackermann_lotus_pct: wheelbase_mm.and_then(|l| {
                        if turning {
                            Some(ackermann_lotus_pct(l, track, inner, outer))
                        } else {
                            on_centre
                        }
                    }),
                    steering_ratio: rack_mm_per_rev.map(|c| (360.0 / c) / mean_rate.abs()),
                    turning_radius_lotus_mm: wheelbase_mm
                        .filter(|_| turning)
                        .map(|l| turning_radius_lotus_mm(l, inner, outer)),
                }
            })
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    /// An exact Ackermann pair, cot delta_o - cot delta_i = T / L (both
    /// axle lines through one point of the rear-axle line), is 100 % by
    /// ackermann_pct; parallel steer is 0 %. Lotus's formula compares with
    /// the pair at the mean-angle radius R_m = L / tan(delta_m), which is
    /// not the exact pair's radius, so it reads the exact pair a little
    /// below 100 % and tends to 100 % as the lock goes to zero: 99.91053,
    /// 98.88266 and 97.32237 % at 5, 20 and 40 deg inner (CONVENTIONS §11's
    /// formula evaluated separately, in double precision).
    #[test]
    fn an_exact_ackermann_pair_is_100_pct() {
        let (l, t) = (2500.0, 1244.0);
        for (inner, lotus) in [(5.0f64, 99.91053), (20.0, 98.88266), (40.0, 97.32237)] {
            let cot_o = 1.0 / inner.to_radians().tan() + t / l;
            let outer = (1.0 / cot_o).atan().to_degrees();
            assert_abs_diff_eq!(ackermann_pct(l, t, inner, outer), 100.0, epsilon = 1e-9);
            assert_abs_diff_eq!(
                ackermann_lotus_pct(l, t, inner, outer),
                lotus,
                epsilon = 1e-5
            );
            // The exact pair's centre-line radius: the turn centre lies on
            // the rear-axle line at L cot(delta_i) + T/2 from the car's
            // centre line.
            assert_abs_diff_eq!(
                turning_radius_lotus_mm(l, inner, outer),
                l / inner.to_radians().tan() + t / 2.0,
                epsilon = 1e-9
            );
            assert_abs_diff_eq!(ackermann_pct(l, t, inner, inner), 0.0, epsilon = 1e-12);
        }
        // A right turn (both steers -): the right wheel is the inner one.
        assert_eq!(inner_outer_deg(-40.2, -40.1), (40.2, 40.1));
        assert_eq!(inner_outer_deg(40.1, 40.2), (40.2, 40.1));
    }
}
