//! One design's kinematics as tables, in memory: the work of the Python
//! API's `kinematics(design, bump, steer)` (python/src/calls.rs), which
//! `benches/kinematics.rs` measures without Python. The tables are those
//! `ridesim kinematics` writes: bump.csv and steer.csv with the anti and
//! steering columns, summary.csv and roll.csv (the default roll sweep),
//! and the static value of every bump.csv quantity.

use crate::kinematics::roll::default_roll;
use crate::kinematics::{Design, KinematicsError, SweepRange};
use crate::report::kinematics::{
    design_sweeps, solve_bump, static_values, sweep_tables, SweepsError,
};
use crate::report::summary::{design_summary, roll_table, summary_table};
use crate::report::table::Table;

/// A design's kinematics tables ([`kinematics_tables`]).
#[derive(Debug, Clone)]
pub struct KinematicsTables {
    /// bump.csv, with the anti-percentages against travel.
    pub bump: Table,
    /// steer.csv with the steering geometry's columns (when asked).
    pub steer: Option<Table>,
    /// Each bump.csv quantity's value at the design position, then the
    /// anti-percentages'.
    pub statics: Vec<(&'static str, Option<f64>)>,
    /// summary.csv.
    pub summary: Table,
    /// roll.csv over [`default_roll`].
    pub roll: Table,
}

/// Why [`kinematics_tables`] failed: a sweep, or the summary (naming the
/// design's `origin`; the cause follows in the chain).
#[derive(Debug, thiserror::Error)]
pub enum KinematicsTablesError {
    #[error(transparent)]
    Sweeps(#[from] SweepsError),
    #[error("{origin}: suspension summary")]
    Summary {
        origin: String,
        #[source]
        source: KinematicsError,
    },
}

/// The bump sweep over `bump` (and the steer sweep over `steer`, if
/// given) of `design`, with its summary and roll sweep from the design's
/// own `[vehicle]` inputs, as the tables `ridesim kinematics` writes.
pub fn kinematics_tables(
    design: &Design,
    origin: &str,
    bump: &SweepRange,
    steer: Option<&SweepRange>,
) -> Result<KinematicsTables, KinematicsTablesError> {
    let (linkage, bump_sweep, steer_sweep) = match steer {
        None => {
            let (linkage, b) = solve_bump(design, origin, bump)?;
            (linkage, b, None)
        }
        Some(s) => {
            let d = design_sweeps(design, origin, bump, Some(s))?;
            (d.linkage, d.bump, d.steer)
        }
    };
    let steer_range = steer_sweep.as_ref().and(steer);
    let sum = design_summary(
        &linkage,
        &design.vehicle,
        bump,
        steer_range,
        &default_roll(),
    )
    .map_err(|source| KinematicsTablesError::Summary {
        origin: origin.to_string(),
        source,
    })?;
    let mut statics = static_values(&bump_sweep);
    statics.extend(sum.anti.columns.iter().map(|&c| (c, sum.summary.value(c))));
    let (bump, steer) = sweep_tables(&bump_sweep, steer_sweep.as_ref(), Some(&sum));
    Ok(KinematicsTables {
        bump,
        steer,
        statics,
        summary: summary_table(&sum.summary),
        roll: roll_table(&sum.roll),
    })
}
