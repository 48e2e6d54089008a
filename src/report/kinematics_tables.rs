//! One design's kinematics as tables of numbers, in memory: the work of
//! the Python API's `kinematics(design, bump, steer)` (python/src/kinematics.rs),
//! which `benches/kinematics.rs` measures without Python. The tables are
//! those `ridesim kinematics` writes, before formatting: bump.csv with the
//! anti columns and steer.csv with the steering geometry's, and the static
//! value of every bump.csv quantity ([`kinematics_tables`]); summary.csv
//! and roll.csv (the default roll sweep), which the call computes only
//! when they are asked for ([`summary_tables`]).

use crate::kinematics::roll::default_roll;
use crate::kinematics::{Design, KinematicsError, SweepRange};
use crate::report::kinematics::{
    assemble, design_sweeps, solve_bump, static_values, sweep_tables, SweepsError,
};
use crate::report::summary::{roll_numbers, summary_table, sweep_columns};
use crate::report::table::{NumberTable, Table};

/// A design's sweep tables ([`kinematics_tables`]).
#[derive(Debug, Clone)]
pub struct KinematicsTables {
    /// bump.csv, with the anti-percentages against travel.
    pub bump: NumberTable,
    /// steer.csv with the steering geometry's columns (when asked).
    pub steer: Option<NumberTable>,
    /// Each bump.csv quantity's value at the design position, then the
    /// anti-percentages'.
    pub statics: Vec<(&'static str, Option<f64>)>,
}

/// A design's summary.csv and roll.csv ([`summary_tables`]).
#[derive(Debug, Clone)]
pub struct SummaryTables {
    /// summary.csv: metric, value, unit, definition.
    pub summary: Table,
    /// roll.csv over [`default_roll`].
    pub roll: NumberTable,
}

/// Why [`kinematics_tables`] or [`summary_tables`] failed: a sweep, or
/// the summary (naming the design's `origin`, as `ridesim kinematics`
/// does; the cause follows in the chain).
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

fn summary_error(origin: &str) -> impl FnOnce(KinematicsError) -> KinematicsTablesError + '_ {
    move |source| KinematicsTablesError::Summary {
        origin: origin.to_string(),
        source,
    }
}

/// The bump sweep over `bump` (and the steer sweep over `steer`, if
/// given) of `design`, with the columns the design's own `[vehicle]`
/// inputs add, as `ridesim kinematics` writes them in bump.csv and
/// steer.csv.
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
    // A steer range asked of a rear design has failed above: the steer
    // sweep and its columns are there exactly when `steer` is.
    let inputs = &design.vehicle;
    let (geometry, anti) =
        sweep_columns(&linkage, inputs, bump, steer).map_err(summary_error(origin))?;
    let mut statics = static_values(&bump_sweep);
    statics.extend(
        linkage
            .anti_at_design(inputs)
            .into_iter()
            .map(|(name, v)| (name, Some(v))),
    );
    let (bump, steer) = sweep_tables(
        &bump_sweep,
        steer_sweep.as_ref(),
        Some(&anti),
        geometry.as_deref(),
    );
    Ok(KinematicsTables {
        bump,
        steer,
        statics,
    })
}

/// summary.csv and roll.csv of `design` with its own `[vehicle]` inputs,
/// as `ridesim kinematics` writes them (roll over [`default_roll`]).
pub fn summary_tables(
    design: &Design,
    origin: &str,
) -> Result<SummaryTables, KinematicsTablesError> {
    let linkage = assemble(design, origin)?;
    let summary = linkage
        .summary(&design.vehicle)
        .map_err(summary_error(origin))?;
    let roll = linkage
        .roll_sweep(&default_roll())
        .map_err(summary_error(origin))?;
    Ok(SummaryTables {
        summary: summary_table(&summary),
        roll: roll_numbers(&roll),
    })
}
