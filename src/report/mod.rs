//! What ridesim writes: every command's tables and charts built as data,
//! then written as CSV and PNG, atomically.

pub mod chart;
pub mod ride;

pub use ride::{run_scenario, write_design_comparison, ScenarioOutcome};
