//! CHECK-VALUES' "Suspension summary" inputs and the designs it speaks
//! of, for the tests and the kinematics bench (which includes this file
//! by its path: it needs nothing of the command-line helpers).

use ridesim::kinematics::{ForcePath, VehicleInputs};

/// The seed paper's original design (CHECK-VALUES' front axle).
pub const PAPER: &str = "scenarios/designs/paper-original.toml";
/// The shipped MacPherson strut (CONVENTIONS §10).
pub const STRUT: &str = "scenarios/designs/macpherson-front.toml";

/// CHECK-VALUES' inputs: L 2500, h 500, p_bf 0.6, outboard brakes,
/// c 50 mm/rev, lock 40 mm.
pub fn check_inputs() -> VehicleInputs {
    VehicleInputs {
        wheelbase_mm: Some(2500.0),
        cg_height_mm: Some(500.0),
        brake_front_fraction: Some(0.6),
        brakes: Some(ForcePath::Outboard),
        rack_mm_per_rev: Some(50.0),
        rack_lock_mm: Some(40.0),
        ..Default::default()
    }
}
