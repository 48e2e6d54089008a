//! A scenario run to its result tables in memory, without writing a file
//! (the Python API): the same speeds in parallel, the same run loop
//! ([`run_speed`]) and the same tables ([`summary_table`], [`frf_table`])
//! as [`super::run_scenario`] writes, and each speed's time history as the
//! columns time_history.csv holds ([`ColumnHistory`]).

use rayon::prelude::*;

use crate::progress::Progress;
use crate::report::table::Table;
use crate::simulate::result::NoHistory;
use crate::simulate::run::{run_speed, SpeedResult};
use crate::simulate::{RideSetup, RunError};

use super::history::ColumnHistory;
use super::tables::{frf_table, summary_table};

/// The columns of time_history.csv: `t_s`, the road inputs, the outputs.
pub fn history_header(scenario: &RideSetup) -> Vec<&'static str> {
    let model = scenario.vehicle.linear_model();
    let mut header = vec!["t_s"];
    header.extend(model.input_names());
    header.extend(scenario.output_channels().iter().map(|c| c.name()));
    header
}

/// What a run in memory produced: per speed (in the scenario's order) its
/// result and, when kept, its time history.
#[derive(Debug, Clone)]
pub struct ScenarioTables {
    pub speeds: Vec<SpeedResult>,
    pub histories: Vec<Option<ColumnHistory>>,
}

impl ScenarioTables {
    /// summary.csv of the run.
    pub fn summary(&self, scenario: &RideSetup) -> Table {
        let all: Vec<&SpeedResult> = self.speeds.iter().collect();
        summary_table(scenario, &all)
    }

    /// frf.csv of the speed at index `i`.
    pub fn frf(&self, i: usize) -> Table {
        frf_table(&self.speeds[i])
    }
}

/// Runs every speed of `scenario` (in parallel, each from the scenario's
/// seed, so the results do not depend on the thread count) and keeps the
/// results in memory; with `keep_history` each speed's time history too.
pub fn run_scenario_in_memory(
    scenario: &RideSetup,
    progress: &dyn Progress,
    keep_history: bool,
) -> Result<ScenarioTables, RunError> {
    let total = (scenario.steps() * scenario.speeds_kmh.len()) as u64;
    progress.start(total, &format!("{}: simulating", scenario.name));
    let header = history_header(scenario);
    let runs: Vec<(SpeedResult, Option<ColumnHistory>)> = scenario
        .speeds_kmh
        .par_iter()
        .map(|&v| {
            if keep_history {
                let mut sink = ColumnHistory::new(&header, scenario.step_s);
                let r = run_speed(scenario, v, &mut sink, progress)?;
                Ok((r, Some(sink)))
            } else {
                Ok((run_speed(scenario, v, &mut NoHistory, progress)?, None))
            }
        })
        .collect::<Result<_, RunError>>()?;
    progress.finish();
    let (speeds, histories) = runs.into_iter().unzip();
    Ok(ScenarioTables { speeds, histories })
}
