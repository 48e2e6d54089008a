//! Bump and steer sweeps: grids of travel / rack values solved by
//! continuation from the design position, and the quantities read from
//! them.

// `!(x > limit)` is deliberate: a NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::str::FromStr;

pub use super::quantity::{Quantity, BUMP_CSV_COLUMNS};
use super::solver::{Linkage, SolverState};
use super::{Axle, BumpPoint, Design, KinematicsError, SuspensionKind};

/// Most points a sweep may have.
pub const MAX_SWEEP_POINTS: usize = 1_000_000;

/// A bad sweep specification.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SweepError {
    #[error("sweep `{text}`: expected MIN:MAX:STEP, three numbers in mm separated by ':' (e.g. -30:30:1)")]
    Format { text: String },
    #[error("sweep {min}:{max}:{step}: expected finite numbers")]
    NonFinite { min: f64, max: f64, step: f64 },
    #[error("sweep {min}:{max}:{step}: step {step} mm: expected a step > 0 mm")]
    Step { min: f64, max: f64, step: f64 },
    #[error("sweep {min}:{max}:{step}: expected MIN < MAX")]
    Order { min: f64, max: f64, step: f64 },
    #[error("sweep {min}:{max}:{step}: MIN = MAX is a single point; expected MIN < MAX (a sweep needs at least two points)")]
    SinglePoint { min: f64, max: f64, step: f64 },
    #[error("sweep {min}:{max}:{step}: step {step} mm does not end the grid at MAX {max} mm (MAX - MIN = {span} mm is not a whole number of steps); expected a step that divides MAX - MIN")]
    Uneven {
        min: f64,
        max: f64,
        step: f64,
        span: f64,
    },
    #[error("sweep {min}:{max}:{step}: {count} points, expected at most {MAX_SWEEP_POINTS}")]
    TooMany {
        min: f64,
        max: f64,
        step: f64,
        count: f64,
    },
}

/// A grid of travel (or rack) values: MIN, MIN + STEP, ... up to MAX, mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepRange {
    pub min_mm: f64,
    pub max_mm: f64,
    pub step_mm: f64,
}

impl SweepRange {
    /// A checked range: finite numbers, step > 0, min < max, a step that
    /// divides max - min (so the grid ends exactly at max, never short of
    /// it), at most [`MAX_SWEEP_POINTS`] points.
    pub fn new(min_mm: f64, max_mm: f64, step_mm: f64) -> Result<SweepRange, SweepError> {
        let (min, max, step) = (min_mm, max_mm, step_mm);
        if !(min.is_finite() && max.is_finite() && step.is_finite()) {
            return Err(SweepError::NonFinite { min, max, step });
        }
        if !(step > 0.0) {
            return Err(SweepError::Step { min, max, step });
        }
        if min > max {
            return Err(SweepError::Order { min, max, step });
        }
        if min == max {
            return Err(SweepError::SinglePoint { min, max, step });
        }
        let steps = (max - min) / step;
        // Whole within round-off of the decimal inputs (e.g. 0.1 steps).
        if (steps - steps.round()).abs() > 1e-9 * steps.max(1.0) {
            return Err(SweepError::Uneven {
                min,
                max,
                step,
                span: max - min,
            });
        }
        let count = ((max - min) / step + 1e-9).floor() + 1.0;
        if !(count <= MAX_SWEEP_POINTS as f64) {
            return Err(SweepError::TooMany {
                min,
                max,
                step,
                count,
            });
        }
        Ok(SweepRange {
            min_mm,
            max_mm,
            step_mm,
        })
    }

    /// The paper's bump sweep, -30..30 mm in 1 mm steps (61 points).
    pub fn paper_bump() -> SweepRange {
        SweepRange {
            min_mm: -30.0,
            max_mm: 30.0,
            step_mm: 1.0,
        }
    }

    /// The default steer sweep, rack -30..30 mm in 2.5 mm steps.
    pub fn default_steer() -> SweepRange {
        SweepRange {
            min_mm: -30.0,
            max_mm: 30.0,
            step_mm: 2.5,
        }
    }

    /// The number of grid points.
    pub fn len(&self) -> usize {
        ((self.max_mm - self.min_mm) / self.step_mm + 1e-9).floor() as usize + 1
    }

    /// Always false: a range has at least one point.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The grid values MIN + i STEP (no accumulated rounding), ascending.
    pub fn values(&self) -> Vec<f64> {
        (0..self.len())
            .map(|i| (self.min_mm + i as f64 * self.step_mm).min(self.max_mm))
            .collect()
    }
}

impl FromStr for SweepRange {
    type Err = SweepError;

    /// Parses "MIN:MAX:STEP" (mm).
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let parts: Vec<&str> = text.split(':').collect();
        let format = || SweepError::Format {
            text: text.to_string(),
        };
        if parts.len() != 3 {
            return Err(format());
        }
        let mut v = [0.0; 3];
        for (slot, p) in v.iter_mut().zip(&parts) {
            *slot = p.trim().parse::<f64>().map_err(|_| format())?;
        }
        SweepRange::new(v[0], v[1], v[2])
    }
}

impl std::fmt::Display for SweepRange {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}:{}", self.min_mm, self.max_mm, self.step_mm)
    }
}

/// A `steer.csv` column: its name and its value at a point.
type SteerColumn = (&'static str, fn(&SteerPoint) -> f64);

/// The `steer.csv` columns, one table.
const STEER_COLUMNS: [SteerColumn; 5] = [
    ("rack_mm", |p| p.rack_mm),
    ("toe_right_deg", |p| p.toe_right_deg),
    ("toe_left_deg", |p| p.toe_left_deg),
    ("camber_right_deg", |p| p.camber_right_deg),
    ("camber_left_deg", |p| p.camber_left_deg),
];

/// The `steer.csv` header.
pub const STEER_CSV_COLUMNS: [&str; STEER_COLUMNS.len()] = {
    let mut columns = [""; STEER_COLUMNS.len()];
    let mut i = 0;
    while i < STEER_COLUMNS.len() {
        columns[i] = STEER_COLUMNS[i].0;
        i += 1;
    }
    columns
};

/// A solved bump sweep (rack at 0).
#[derive(Debug, Clone)]
pub struct BumpSweep {
    /// One point per grid value, ascending travel.
    pub points: Vec<BumpPoint>,
    /// The design position (travel 0), solved whether or not 0 is on the grid.
    pub design_point: BumpPoint,
    /// The design's suspension type (which quantities it reports).
    pub suspension: SuspensionKind,
}

impl BumpSweep {
    /// The quantities the design reports, in `bump.csv` column order.
    pub fn quantities(&self) -> Vec<Quantity> {
        Quantity::of(self.suspension)
    }

    /// The design's `bump.csv` header: travel, then its quantities.
    pub fn csv_columns(&self) -> Vec<&'static str> {
        std::iter::once("travel_mm")
            .chain(self.quantities().into_iter().map(Quantity::name))
            .collect()
    }

    /// The static value (at travel 0, the design position).
    pub fn static_value(&self, q: Quantity) -> Option<f64> {
        q.value(&self.design_point)
    }

    fn fold(&self, q: Quantity, f: fn(f64, f64) -> f64) -> Option<f64> {
        self.points.iter().filter_map(|p| q.value(p)).reduce(f)
    }

    /// The least value over the sweep.
    pub fn min(&self, q: Quantity) -> Option<f64> {
        self.fold(q, f64::min)
    }

    /// The largest value over the sweep.
    pub fn max(&self, q: Quantity) -> Option<f64> {
        self.fold(q, f64::max)
    }

    /// max - min over the sweep (the paper's "variation").
    pub fn range(&self, q: Quantity) -> Option<f64> {
        Some(self.max(q)? - self.min(q)?)
    }

    /// (travel, value) pairs, for plotting.
    pub fn curve(&self, q: Quantity) -> Vec<(f64, f64)> {
        self.points
            .iter()
            .filter_map(|p| q.value(p).map(|v| (p.travel_mm, v)))
            .collect()
    }
}

/// Toe and camber of the right corner and of its mirror image (the left)
/// at one rack displacement, travel 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteerPoint {
    pub rack_mm: f64,
    pub toe_right_deg: f64,
    pub toe_left_deg: f64,
    pub camber_right_deg: f64,
    pub camber_left_deg: f64,
}

impl SteerPoint {
    /// The values of a `steer.csv` row, in [`STEER_CSV_COLUMNS`] order.
    pub fn csv_values(&self) -> [f64; STEER_CSV_COLUMNS.len()] {
        STEER_COLUMNS.map(|(_, value)| value(self))
    }
}

/// A solved steer sweep.
#[derive(Debug, Clone)]
pub struct SteerSweep {
    pub points: Vec<SteerPoint>,
}

/// Solves `values` (ascending) of one coordinate by continuation from the
/// design position: the values >= 0 upward from 0, the values < 0
/// downward, so every point is reached along the design's assembly branch.
/// `read` turns each solved state into the output kept.
pub(super) fn walk<T>(
    linkage: &Linkage,
    values: &[f64],
    at: impl Fn(f64) -> (f64, f64),
    read: impl Fn(&SolverState) -> T,
) -> Result<Vec<T>, KinematicsError> {
    let split = values.partition_point(|v| *v < 0.0);
    let mut upward = Vec::with_capacity(values.len() - split);
    let mut state = linkage.design_state();
    for v in &values[split..] {
        let (t, r) = at(*v);
        state = linkage.step(&state, t, r)?;
        upward.push(read(&state));
    }
    let mut out = Vec::with_capacity(values.len());
    let mut state = linkage.design_state();
    for v in values[..split].iter().rev() {
        let (t, r) = at(*v);
        state = linkage.step(&state, t, r)?;
        out.push(read(&state));
    }
    out.reverse();
    out.extend(upward);
    Ok(out)
}

impl Linkage {
    /// The bump sweep over `range`, rack at 0.
    pub fn bump_sweep(&self, range: &SweepRange) -> Result<BumpSweep, KinematicsError> {
        // The fields are public: re-check a range built without `new`.
        let range = SweepRange::new(range.min_mm, range.max_mm, range.step_mm)?;
        let values = range.values();
        let points = walk(self, &values, |t| (t, 0.0), |s| self.bump_point(s))?;
        Ok(BumpSweep {
            points,
            design_point: self.bump_point(&self.design_state()),
            suspension: self.suspension(),
        })
    }

    /// The steer sweep over rack `range` at travel 0. The left corner is
    /// the mirror image (y -> -y); the rack is one rigid body, so a +y rack
    /// move shifts the left inner tie-rod point by +y as well, which in the
    /// left corner's own (mirrored) frame is an inboard move: the left
    /// corner at rack r is the right corner at rack -r.
    pub fn steer_sweep(&self, range: &SweepRange) -> Result<SteerSweep, KinematicsError> {
        if self.axle() == Axle::Rear {
            return Err(KinematicsError::NotSteered);
        }
        let range = SweepRange::new(range.min_mm, range.max_mm, range.step_mm)?;
        let grid = range.values();
        let mut racks: Vec<f64> = grid.iter().flat_map(|r| [*r, -*r]).collect();
        racks.sort_by(f64::total_cmp);
        racks.dedup();
        let poses = walk(self, &racks, |r| (0.0, r), |s| self.pose(s)).map_err(|e| match e {
            KinematicsError::CannotAssemble {
                travel_mm,
                rack_mm,
                last_travel_mm,
                last_rack_mm,
                reason,
            } if !grid.contains(&rack_mm) => KinematicsError::CannotAssembleLeft {
                travel_mm,
                rack_mm: -rack_mm,
                last_travel_mm,
                last_rack_mm: last_rack_mm.map(|r| -r),
                reason,
            },
            other => other,
        })?;
        let find = |r: f64| {
            let idx = racks.partition_point(|v| *v < r);
            &poses[idx]
        };
        let points = grid
            .iter()
            .map(|r| {
                let right = find(*r);
                let left = find(-*r);
                SteerPoint {
                    rack_mm: *r,
                    toe_right_deg: right.toe_deg(),
                    toe_left_deg: left.toe_deg(),
                    camber_right_deg: right.camber_deg(),
                    camber_left_deg: left.camber_deg(),
                }
            })
            .collect();
        Ok(SteerSweep { points })
    }
}

/// The bump sweep of a design (prepares a [`Linkage`] first).
pub fn bump_sweep(design: &Design, range: &SweepRange) -> Result<BumpSweep, KinematicsError> {
    Linkage::new(design)?.bump_sweep(range)
}

/// The steer sweep of a design (front axle only).
pub fn steer_sweep(design: &Design, range: &SweepRange) -> Result<SteerSweep, KinematicsError> {
    Linkage::new(design)?.steer_sweep(range)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// -30:30:100 once gave one point (-30) with MAX ignored, and 0:0:1 a
    /// one-point "sweep" whose ranges are all 0 (every design optimal):
    /// both are refused; steps that divide the span pass, decimal ones too.
    #[test]
    fn a_sweep_must_end_at_max_and_have_two_points() {
        for bad in ["-30:30:100", "-30:30:7", "0:0:1", "5:5:0.5"] {
            assert!(bad.parse::<SweepRange>().is_err(), "{bad}");
        }
        let e = "-30:30:100".parse::<SweepRange>().unwrap_err().to_string();
        assert!(e.contains("does not end the grid at MAX 30 mm"), "{e}");
        let e = "0:0:1".parse::<SweepRange>().unwrap_err().to_string();
        assert!(e.contains("single point"), "{e}");
        for (good, n, last) in [
            ("-30:30:1", 61, 30.0),
            ("-30:30:2.5", 25, 30.0),
            ("-30:30:60", 2, 30.0),
            ("0:0.3:0.1", 4, 0.3),
        ] {
            let r: SweepRange = good.parse().unwrap();
            assert_eq!(r.len(), n, "{good}");
            assert_eq!(*r.values().last().unwrap(), last, "{good}");
        }
    }

    #[test]
    fn parses_and_rejects_ranges() {
        let r: SweepRange = "-30:30:1".parse().unwrap();
        assert_eq!(r.len(), 61);
        let v = r.values();
        assert_eq!(v[0], -30.0);
        assert_eq!(v[30], 0.0);
        assert_eq!(v[60], 30.0);
        let r: SweepRange = "-30:30:2.5".parse().unwrap();
        assert_eq!(r.len(), 25);
        // 0.1 steps: 0, 0.1, ..., 1.0 is 11 points despite rounding.
        assert_eq!("0:1:0.1".parse::<SweepRange>().unwrap().len(), 11);
        // A step that does not divide the span would stop short of MAX
        // (0, 3, 6, 9 for 0:10:3): refused.
        assert!(matches!(
            "0:10:3".parse::<SweepRange>(),
            Err(SweepError::Uneven { .. })
        ));
        assert!(matches!(
            "0:1:0".parse::<SweepRange>(),
            Err(SweepError::Step { .. })
        ));
        assert!(matches!(
            "0:1:-1".parse::<SweepRange>(),
            Err(SweepError::Step { .. })
        ));
        assert!(matches!(
            "2:1:1".parse::<SweepRange>(),
            Err(SweepError::Order { .. })
        ));
        assert!(matches!(
            "0:nan:1".parse::<SweepRange>(),
            Err(SweepError::NonFinite { .. })
        ));
        assert!(matches!(
            "0:inf:1".parse::<SweepRange>(),
            Err(SweepError::NonFinite { .. })
        ));
        assert!(matches!(
            "0:1".parse::<SweepRange>(),
            Err(SweepError::Format { .. })
        ));
        assert!(matches!(
            "a:1:1".parse::<SweepRange>(),
            Err(SweepError::Format { .. })
        ));
        assert!(matches!(
            "0:1e9:1e-3".parse::<SweepRange>(),
            Err(SweepError::TooMany { .. })
        ));
        let e = "0:1:0".parse::<SweepRange>().unwrap_err().to_string();
        assert!(e.contains("step 0 mm") && e.contains("> 0"), "{e}");
    }

    #[test]
    fn steer_columns_name_the_values_of_a_row() {
        let p = SteerPoint {
            rack_mm: 1.0,
            toe_right_deg: 2.0,
            toe_left_deg: 3.0,
            camber_right_deg: 4.0,
            camber_left_deg: 5.0,
        };
        assert_eq!(STEER_CSV_COLUMNS[2], "toe_left_deg");
        assert_eq!(p.csv_values(), [1.0, 2.0, 3.0, 4.0, 5.0]);
    }
}
