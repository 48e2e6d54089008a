//! ridesim: double-wishbone suspension kinematics, hardpoint optimization
//! and quarter/half-car ride simulation with the front-to-rear input delay
//! tau = (a + b) / v (Li et al., the seed paper).
//!
//! Axes, signs and names are those of `docs/CONVENTIONS.md`. The library
//! never prints and never exits; the `ridesim` binary does both.

pub mod analysis;
pub mod config;
pub mod field;
pub mod io;
pub mod kinematics;
pub mod optimize;
pub mod progress;
pub mod report;
pub mod road;
pub mod simulate;
pub mod vehicle;
