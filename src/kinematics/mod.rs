//! Suspension kinematics from hardpoints: the double wishbone (paper
//! section 2, eqs. 1-4) and the MacPherson strut (CONVENTIONS §10), one
//! [`Linkage`] solved over bump and rack travel, with the wheel-alignment
//! metrics of CONVENTIONS §1.
//!
//! Typical use, e.g. in an optimizer evaluating many designs:
//! ```
//! use ridesim::kinematics::{Linkage, Quantity, SweepRange};
//! let design = ridesim::config::design::load_design("scenarios/designs/paper-original.toml").unwrap();
//! let linkage = Linkage::new(&design).unwrap();          // precomputes lengths and axes
//! let bump = linkage.bump_sweep(&SweepRange::paper_bump()).unwrap();
//! let camber_range = bump.range(Quantity::Camber).unwrap();
//! assert!(camber_range > 0.5 && camber_range < 2.0);
//! ```

pub mod alignment;
mod assembly;
pub mod corner_table;
mod double_wishbone;
pub mod hardpoint;
pub mod hardpoints;
pub mod newton;
mod pose;
pub mod quantity;
pub mod roll;
pub mod solver;
pub mod steering;
mod strut;
pub mod summary;
pub mod suspension;
pub mod sweep;
pub mod vehicle_inputs;

pub use alignment::BumpPoint;
pub use corner_table::{CornerColumn, CornerSample, CornerTable, CornerTableError};
pub use hardpoint::{Axis, Hardpoint};
pub use hardpoints::{Axle, Design, DesignError, Hardpoints, SpringArm, Wheel, COINCIDENT_MM};
pub use roll::{RollPoint, RollSweep, RollWheel, ROLL_CSV_COLUMNS};
pub use solver::{
    AssemblyFailure, Linkage, Pose, SolverState, SpringState, StrutState, UprightTwist,
};
pub use summary::{MissingMetric, Summary, SummaryMetric, SUMMARY_METRIC_NAMES};
pub use suspension::{PointRow, SuspensionKind};
pub use sweep::{
    bump_sweep, steer_sweep, BumpSweep, Quantity, SteerPoint, SteerSweep, SweepError, SweepRange,
    BUMP_CSV_COLUMNS, MAX_SWEEP_POINTS, STEER_CSV_COLUMNS,
};
pub use vehicle_inputs::{ForcePath, VehicleInputs};

fn fmt_last(t: &Option<f64>, r: &Option<f64>) -> String {
    match (t, r) {
        (Some(t), Some(r)) => format!(" (last assembled at travel {t} mm, rack {r} mm)"),
        _ => String::new(),
    }
}

/// Why a design cannot be solved: never a panic, whatever the hardpoints.
#[derive(Debug, thiserror::Error)]
pub enum KinematicsError {
    /// The design fails validation (degenerate geometry, non-finite values).
    #[error(transparent)]
    Design(#[from] DesignError),
    #[error(transparent)]
    Sweep(#[from] SweepError),
    /// The linkage cannot assemble at the named point.
    #[error(
        "the linkage cannot assemble at travel {travel_mm} mm, rack {rack_mm} mm{}: {reason}",
        fmt_last(last_travel_mm, last_rack_mm)
    )]
    CannotAssemble {
        travel_mm: f64,
        rack_mm: f64,
        last_travel_mm: Option<f64>,
        last_rack_mm: Option<f64>,
        reason: AssemblyFailure,
    },
    /// The mirror-image (left) corner cannot assemble at the named rack
    /// value (the right corner at the opposite rack value).
    #[error(
        "the left corner cannot assemble at travel {travel_mm} mm, rack {rack_mm} mm{}: {reason}",
        fmt_last(last_travel_mm, last_rack_mm)
    )]
    CannotAssembleLeft {
        travel_mm: f64,
        rack_mm: f64,
        last_travel_mm: Option<f64>,
        last_rack_mm: Option<f64>,
        reason: AssemblyFailure,
    },
    /// The roll solve's Newton iteration did not meet the ground.
    #[error("the roll solve at {roll_deg} deg did not converge (the wheel cannot keep its contact point on the rolled ground)")]
    RollNotSolved { roll_deg: f64 },
    /// The rack lock cannot assemble (past the tie rod's dead centre).
    #[error("rack_lock_mm = {rack_lock_mm}: the linkage does not assemble at that rack travel (past the tie rod's dead centre?), so the lock metrics are not computed; expected a rack lock the steering reaches")]
    RackLock {
        rack_lock_mm: f64,
        #[source]
        source: Box<KinematicsError>,
    },
    /// A steer sweep was asked of a rear corner (its tie rod is a toe link).
    #[error("a rear-axle design has no steering rack: no steer sweep")]
    NotSteered,
}
