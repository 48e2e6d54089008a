//! A design-coupled corner's kinematics as tables over travel s (mm, +
//! bump), solved once before a ride run (CONVENTIONS §7): coil-over length
//! L(s), camber(s), toe(s), half-track change(s) and wheelbase change(s).
//! The motion ratio is MR(s) = -dL/ds, read as the derivative of the
//! interpolated L, so that the spring's work and its force on the wheel
//! agree exactly (energy is conserved in a run without damping).
//!
//! Each quantity is a cubic Hermite interpolant through its solved values
//! and slopes on a uniform grid: L's slope is -MR from the solver's own
//! derivative, the others' slopes are central differences over
//! [`SLOPE_STEP_MM`]. On a 1 mm grid the interpolation error at the cell
//! midpoints is below 1e-8 deg and 1e-7 mm for the paper's designs.

use super::{KinematicsError, Linkage, SolverState};

/// Grid spacing of a table (mm): at most this, the range split evenly.
pub const TABLE_STEP_MM: f64 = 1.0;
/// The default tabulated range: as far as the linkage assembles within it.
pub const DEFAULT_TRAVEL_RANGE_MM: (f64, f64) = (-150.0, 150.0);
/// The step of the central differences that give the slopes (mm).
pub const SLOPE_STEP_MM: f64 = 1e-3;

/// A tabulated quantity.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CornerColumn {
    /// Coil-over length L = |spring_upper - spring_lower| (mm).
    CoiloverLength = 0,
    Camber = 1,
    Toe = 2,
    HalfTrackChange = 3,
    WheelbaseChange = 4,
}

const COLUMNS: usize = 5;

/// A corner at one travel, read from its table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CornerSample {
    pub travel_mm: f64,
    pub coilover_length_mm: f64,
    /// MR = -dL/ds (dimensionless).
    pub motion_ratio: f64,
    pub camber_deg: f64,
    pub toe_deg: f64,
    pub half_track_change_mm: f64,
    pub wheelbase_change_mm: f64,
}

/// Why a corner cannot be tabulated.
#[derive(Debug, thiserror::Error)]
pub enum CornerTableError {
    #[error("the design has no spring_lower / spring_upper points: a coupled corner needs its coil-over's end points")]
    NoSpring,
    #[error("travel range {min_mm}..{max_mm} mm: expected min < 0 < max (the design position, travel 0, inside)")]
    BadRange { min_mm: f64, max_mm: f64 },
    #[error("the linkage does not assemble over the travel range {min_mm}..{max_mm} mm: {source}")]
    Assembly {
        min_mm: f64,
        max_mm: f64,
        #[source]
        source: KinematicsError,
    },
    #[error("the linkage assembles only from {min_mm} to {max_mm} mm of travel: expected at least +-{TABLE_STEP_MM} mm about the design position")]
    TooShort { min_mm: f64, max_mm: f64 },
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
}

/// A corner's kinematics against travel (see the module doc).
#[derive(Debug, Clone, PartialEq)]
pub struct CornerTable {
    min_mm: f64,
    max_mm: f64,
    step_mm: f64,
    inv_step: f64,
    /// Per node: the values, then the slopes (per mm), of each column.
    nodes: Vec<[[f64; COLUMNS]; 2]>,
    /// Per cell: L's Hermite cubic in the cell's u as power series, the
    /// hot path's form ([`LengthCubic`]).
    length_cells: Vec<LengthCubic>,
    /// 1e3 / step_mm, min_mm / step_mm and the number of cells, for
    /// [`CornerTable::length_and_motion_ratio_m`].
    cells_per_m: f64,
    min_cells: f64,
    last_cell: f64,
}

/// One cell's coil-over length as L(u) = l0 + l1 u + l2 u^2 + l3 u^3 and
/// its travel derivative dL/ds = d1 + d2 u + d3 u^2 (per mm): the same
/// Hermite cubic as [`CornerTable::value_and_slope`] gives (to rounding),
/// in fewer operations.
#[derive(Debug, Clone, Copy, PartialEq)]
struct LengthCubic {
    l: [f64; 4],
    d: [f64; 3],
}

impl LengthCubic {
    /// From the end values `p0`, `p1` and end slopes per cell `m0`, `m1`
    /// of a cell of `inv_step` cells per mm.
    fn new(p0: f64, p1: f64, m0: f64, m1: f64, inv_step: f64) -> LengthCubic {
        let dp = p1 - p0;
        let l2 = 3.0 * dp - 2.0 * m0 - m1;
        let l3 = -2.0 * dp + m0 + m1;
        LengthCubic {
            l: [p0, m0, l2, l3],
            d: [m0 * inv_step, 2.0 * l2 * inv_step, 3.0 * l3 * inv_step],
        }
    }

    /// (L, dL/ds) at `u` in [0, 1].
    #[inline(always)]
    fn at(&self, u: f64) -> (f64, f64) {
        let [l0, l1, l2, l3] = self.l;
        let [d1, d2, d3] = self.d;
        // Estrin's split: shorter dependency chains than Horner's.
        let u2 = u * u;
        ((l0 + u * l1) + u2 * (l2 + u * l3), (d1 + u * d2) + u2 * d3)
    }
}

impl CornerTable {
    /// Tabulates `linkage` (rack 0) over `range_mm`, which must assemble
    /// throughout; `None` takes [`DEFAULT_TRAVEL_RANGE_MM`] as far as the
    /// linkage assembles (to whole [`TABLE_STEP_MM`] from 0).
    pub fn tabulate(
        linkage: &Linkage,
        range_mm: Option<(f64, f64)>,
    ) -> Result<CornerTable, CornerTableError> {
        if !linkage.has_spring() {
            return Err(CornerTableError::NoSpring);
        }
        let (min_mm, max_mm) = match range_mm {
            Some((lo, hi)) => {
                if !(lo.is_finite() && hi.is_finite() && lo < 0.0 && hi > 0.0) {
                    return Err(CornerTableError::BadRange {
                        min_mm: lo,
                        max_mm: hi,
                    });
                }
                // The whole range must assemble: walk it from 0 both ways.
                for end in [lo, hi] {
                    let mut state = linkage.design_state();
                    let n = (end.abs() / TABLE_STEP_MM).ceil() as usize;
                    for i in 1..=n {
                        let t = end * i as f64 / n as f64;
                        state = linkage.step(&state, t, 0.0).map_err(|source| {
                            CornerTableError::Assembly {
                                min_mm: lo,
                                max_mm: hi,
                                source,
                            }
                        })?;
                    }
                }
                (lo, hi)
            }
            None => {
                let reach = |dir: f64, limit: f64| {
                    let mut state = linkage.design_state();
                    let mut last = 0.0;
                    let n = (limit.abs() / TABLE_STEP_MM).round() as usize;
                    for i in 1..=n {
                        let t = dir * TABLE_STEP_MM * i as f64;
                        match linkage.step(&state, t, 0.0) {
                            Ok(s) => {
                                state = s;
                                last = t;
                            }
                            Err(_) => break,
                        }
                    }
                    last
                };
                let lo = reach(-1.0, DEFAULT_TRAVEL_RANGE_MM.0);
                let hi = reach(1.0, DEFAULT_TRAVEL_RANGE_MM.1);
                if lo >= 0.0 || hi <= 0.0 {
                    return Err(CornerTableError::TooShort {
                        min_mm: lo,
                        max_mm: hi,
                    });
                }
                (lo, hi)
            }
        };
        let cells = ((max_mm - min_mm) / TABLE_STEP_MM).ceil().max(1.0) as usize;
        let step_mm = (max_mm - min_mm) / cells as f64;
        let travels: Vec<f64> = (0..=cells)
            .map(|i| {
                if i == cells {
                    max_mm
                } else {
                    min_mm + step_mm * i as f64
                }
            })
            .collect();
        // Solve the nodes by continuation from the design position.
        let split = travels.partition_point(|t| *t < 0.0);
        let mut states: Vec<Option<SolverState>> = vec![None; travels.len()];
        let mut state = linkage.design_state();
        for i in split..travels.len() {
            state = linkage.step(&state, travels[i], 0.0)?;
            states[i] = Some(state);
        }
        let mut state = linkage.design_state();
        for i in (0..split).rev() {
            state = linkage.step(&state, travels[i], 0.0)?;
            states[i] = Some(state);
        }
        let mut nodes = Vec::with_capacity(travels.len());
        for (t, s) in travels.iter().zip(states) {
            let s = s.expect("every node solved");
            let here = columns(linkage, &s);
            let up = columns(linkage, &linkage.step(&s, t + SLOPE_STEP_MM, 0.0)?);
            let down = columns(linkage, &linkage.step(&s, t - SLOPE_STEP_MM, 0.0)?);
            let mut slope: [f64; COLUMNS] =
                std::array::from_fn(|c| (up.0[c] - down.0[c]) / (2.0 * SLOPE_STEP_MM));
            // L's slope is the solver's own -MR (exact, not differenced).
            slope[CornerColumn::CoiloverLength as usize] = -here.1;
            nodes.push([here.0, slope]);
        }
        let inv_step = 1.0 / step_mm;
        let c = CornerColumn::CoiloverLength as usize;
        let length_cells = nodes
            .windows(2)
            .map(|w| {
                LengthCubic::new(
                    w[0][0][c],
                    w[1][0][c],
                    w[0][1][c] * step_mm,
                    w[1][1][c] * step_mm,
                    inv_step,
                )
            })
            .collect();
        let last_cell = (max_mm - min_mm) * inv_step;
        Ok(CornerTable {
            min_mm,
            max_mm,
            step_mm,
            inv_step,
            nodes,
            length_cells,
            cells_per_m: 1e3 * inv_step,
            min_cells: min_mm * inv_step,
            last_cell,
        })
    }

    /// The tabulated travel range (mm).
    pub fn travel_range_mm(&self) -> (f64, f64) {
        (self.min_mm, self.max_mm)
    }

    /// Whether `travel_mm` lies within the table.
    #[inline]
    pub fn contains(&self, travel_mm: f64) -> bool {
        travel_mm >= self.min_mm && travel_mm <= self.max_mm
    }

    /// The cell of `travel_mm` and the position in it, (i, u in [0, 1]);
    /// `None` outside the table (or NaN).
    #[inline]
    fn cell(&self, travel_mm: f64) -> Option<(usize, f64)> {
        if !self.contains(travel_mm) {
            return None;
        }
        let x = (travel_mm - self.min_mm) * self.inv_step;
        let i = (x as usize).min(self.nodes.len() - 2);
        Some((i, x - i as f64))
    }

    /// Hermite value and derivative (per mm) of column `c` in cell `i` at `u`.
    #[inline]
    fn hermite(&self, c: usize, i: usize, u: f64) -> (f64, f64) {
        let [v0, d0] = self.nodes[i];
        let [v1, d1] = self.nodes[i + 1];
        let (p0, p1) = (v0[c], v1[c]);
        let (m0, m1) = (d0[c] * self.step_mm, d1[c] * self.step_mm);
        let u2 = u * u;
        let u3 = u2 * u;
        let h00 = 2.0 * u3 - 3.0 * u2 + 1.0;
        let h10 = u3 - 2.0 * u2 + u;
        let h01 = -2.0 * u3 + 3.0 * u2;
        let h11 = u3 - u2;
        let value = h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1;
        let dh00 = 6.0 * u2 - 6.0 * u;
        let dh10 = 3.0 * u2 - 4.0 * u + 1.0;
        let dh01 = -dh00;
        let dh11 = 3.0 * u2 - 2.0 * u;
        let du = dh00 * p0 + dh10 * m0 + dh01 * p1 + dh11 * m1;
        (value, du * self.inv_step)
    }

    /// (L (mm), MR = -dL/ds) at `travel_mm`: the hot path of a ride run.
    #[inline]
    pub fn length_and_motion_ratio(&self, travel_mm: f64) -> Option<(f64, f64)> {
        let (i, u) = self.cell(travel_mm)?;
        let (l, dl) = self.length_cells[i].at(u);
        Some((l, -dl))
    }

    /// (L (mm), MR) at a travel given in m, `None` outside the table: the
    /// ride model's form of [`Self::length_and_motion_ratio`] (the cell
    /// position in one multiply-add from metres).
    #[inline]
    pub fn length_and_motion_ratio_m(&self, travel_m: f64) -> Option<(f64, f64)> {
        let x = travel_m * self.cells_per_m - self.min_cells;
        if !(x >= 0.0 && x <= self.last_cell) {
            return None;
        }
        // i64 (not usize): its conversion back to f64 is one instruction.
        let i = (x as i64).min(self.length_cells.len() as i64 - 1);
        let (l, dl) = self.length_cells[i as usize].at(x - i as f64);
        Some((l, -dl))
    }

    /// Column `column` at `travel_mm` and its slope per mm.
    pub fn value_and_slope(&self, column: CornerColumn, travel_mm: f64) -> Option<(f64, f64)> {
        let (i, u) = self.cell(travel_mm)?;
        Some(match column {
            CornerColumn::CoiloverLength => self.length_cells[i].at(u),
            _ => self.hermite(column as usize, i, u),
        })
    }

    /// Every quantity at `travel_mm`; `None` outside the table.
    pub fn sample(&self, travel_mm: f64) -> Option<CornerSample> {
        let (i, u) = self.cell(travel_mm)?;
        let v = |c: CornerColumn| self.hermite(c as usize, i, u);
        let (l, dl) = self.length_cells[i].at(u);
        Some(CornerSample {
            travel_mm,
            coilover_length_mm: l,
            motion_ratio: -dl,
            camber_deg: v(CornerColumn::Camber).0,
            toe_deg: v(CornerColumn::Toe).0,
            half_track_change_mm: v(CornerColumn::HalfTrackChange).0,
            wheelbase_change_mm: v(CornerColumn::WheelbaseChange).0,
        })
    }

    /// The least and greatest coil-over length over the table (mm): the
    /// lengths a stop may be placed within.
    pub fn coilover_length_range_mm(&self) -> (f64, f64) {
        let c = CornerColumn::CoiloverLength as usize;
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for n in &self.nodes {
            lo = lo.min(n[0][c]);
            hi = hi.max(n[0][c]);
        }
        (lo, hi)
    }

    /// The largest |MR| over the table (at the nodes and cell midpoints).
    pub fn max_abs_motion_ratio(&self) -> f64 {
        let mut m: f64 = 0.0;
        for i in 0..self.nodes.len() - 1 {
            for u in [0.0, 0.5, 1.0] {
                let (_, dl) = self.length_cells[i].at(u);
                m = m.max(dl.abs());
            }
        }
        m
    }

    /// The tabulated travels (mm), the grid nodes.
    pub fn travels_mm(&self) -> Vec<f64> {
        (0..self.nodes.len())
            .map(|i| {
                if i + 1 == self.nodes.len() {
                    self.max_mm
                } else {
                    self.min_mm + self.step_mm * i as f64
                }
            })
            .collect()
    }
}

/// The tabulated values of a solved state, and its MR.
fn columns(linkage: &Linkage, state: &SolverState) -> ([f64; COLUMNS], f64) {
    let p = linkage.bump_point(state);
    let length = linkage.spring(state).map_or(f64::NAN, |s| s.length_mm);
    (
        [
            length,
            p.camber_deg,
            p.toe_deg,
            p.half_track_change_mm,
            p.wheelbase_change_mm,
        ],
        p.motion_ratio.unwrap_or(f64::NAN),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::design::load_design;

    fn original() -> Linkage {
        Linkage::new(&load_design("scenarios/designs/paper-original.toml").unwrap()).unwrap()
    }

    /// CHECK-VALUES "Nonlinear corner": MR(0) = 0.7451011959, L(0) =
    /// 367.185 mm, dMR/ds = 0.044286 per m.
    #[test]
    fn paper_original_matches_the_check_values() {
        let t = CornerTable::tabulate(&original(), None).unwrap();
        let s = t.sample(0.0).unwrap();
        assert!(
            (s.motion_ratio - 0.7451011959).abs() < 1e-9,
            "{}",
            s.motion_ratio
        );
        assert!((s.coilover_length_mm - 367.185).abs() < 5e-4);
        let h = 1.0;
        let slope_per_m = (t.sample(h).unwrap().motion_ratio - t.sample(-h).unwrap().motion_ratio)
            / (2.0 * h)
            * 1e3;
        assert!((slope_per_m - 0.044286).abs() < 2e-5, "{slope_per_m}");
        assert!((t.sample(-60.0).unwrap().motion_ratio - 0.7441).abs() < 1e-4);
        assert!((t.sample(60.0).unwrap().motion_ratio - 0.7470).abs() < 1e-4);
    }

    /// At the cell midpoints (worst for interpolation) the table agrees with
    /// a direct solve to 1e-6 deg and 1e-5 mm (issue 9), and MR with the
    /// solver's analytic MR to 1e-6.
    #[test]
    fn interpolation_matches_direct_solves_at_midpoints() {
        for file in [
            "scenarios/designs/paper-original.toml",
            "scenarios/designs/paper-optimized.toml",
            "scenarios/designs/macpherson-front.toml",
        ] {
            let linkage = Linkage::new(&load_design(file).unwrap()).unwrap();
            let t = CornerTable::tabulate(&linkage, Some((-80.0, 80.0))).unwrap();
            let nodes = t.travels_mm();
            let mut worst = [0.0f64; 4];
            for w in nodes.windows(2) {
                let mid = 0.5 * (w[0] + w[1]);
                let direct = linkage.bump_point(&linkage.solve(mid, 0.0).unwrap());
                let (l_direct, _) = columns(&linkage, &linkage.solve(mid, 0.0).unwrap());
                let s = t.sample(mid).unwrap();
                worst[0] = worst[0].max((s.camber_deg - direct.camber_deg).abs());
                worst[0] = worst[0].max((s.toe_deg - direct.toe_deg).abs());
                worst[1] =
                    worst[1].max((s.half_track_change_mm - direct.half_track_change_mm).abs());
                worst[1] = worst[1].max((s.wheelbase_change_mm - direct.wheelbase_change_mm).abs());
                worst[1] = worst[1].max((s.coilover_length_mm - l_direct[0]).abs());
                worst[2] = worst[2].max((s.motion_ratio - direct.motion_ratio.unwrap()).abs());
            }
            assert!(worst[0] <= 1e-6, "{file}: {} deg", worst[0]);
            assert!(worst[1] <= 1e-5, "{file}: {} mm", worst[1]);
            assert!(worst[2] <= 1e-6, "{file}: MR {}", worst[2]);
        }
    }

    #[test]
    fn outside_the_table_is_none_and_bad_ranges_are_errors() {
        let t = CornerTable::tabulate(&original(), Some((-50.0, 40.0))).unwrap();
        assert_eq!(t.travel_range_mm(), (-50.0, 40.0));
        assert!(t.sample(40.0).is_some() && t.sample(-50.0).is_some());
        assert!(t.sample(40.001).is_none() && t.sample(f64::NAN).is_none());
        assert!(matches!(
            CornerTable::tabulate(&original(), Some((10.0, 40.0))),
            Err(CornerTableError::BadRange { .. })
        ));
        assert!(matches!(
            CornerTable::tabulate(&original(), Some((-50.0, 5000.0))),
            Err(CornerTableError::Assembly { .. })
        ));
    }
}
