//! What ridesim writes and prints: every command's tables and charts built
//! as data (one module per command: [`kinematics`] (with `compare`),
//! [`sensitivity`], [`optimize`], [`ride`] (`run`), [`study`]), then
//! written as CSV and PNG, each file atomically ([`output`]). The command
//! line only loads the inputs, calls the library and these builders, and
//! prints the text they return.
//!
//! Floor 4: may use the science, `vehicle`, `simulate`, `optimize` and
//! `io`; never `config` or the command line.

pub mod chart;
pub mod html;
pub mod inputs_check;
pub mod kinematics;
pub mod kinematics_tables;
pub mod optimize;
pub mod output;
pub mod ride;
pub mod ride_alignment;
pub mod ride_check;
pub mod road;
pub mod road_tracks;
pub mod sensitivity;
pub mod study;
pub mod study_full_car;
pub mod summary;
pub mod table;
pub mod text;

pub use ride::{run_scenario, ScenarioOutcome};
