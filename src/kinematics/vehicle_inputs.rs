//! The vehicle inputs of the suspension summary (CONVENTIONS §11): the
//! optional `[vehicle]` table of a design file, overridden key by key by
//! the `kinematics` flags of the same names. Every input is optional: a
//! summary metric whose input is missing is left out (and says which
//! input it needs); no default is invented.

// `!(x > limit)` is deliberate: a NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::field::FieldError;

/// Where a braking or drive force enters the upright (CONVENTIONS §11).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ForcePath {
    /// At the contact point K (outboard brakes, hub motors): slope_K.
    Outboard,
    /// Through the half-shafts, at the wheel centre H: slope_H.
    Inboard,
}

impl ForcePath {
    /// The key value: "outboard" or "inboard".
    pub fn name(self) -> &'static str {
        match self {
            ForcePath::Outboard => "outboard",
            ForcePath::Inboard => "inboard",
        }
    }

    /// The path of a key value.
    pub fn from_name(name: &str) -> Option<ForcePath> {
        match name {
            "outboard" => Some(ForcePath::Outboard),
            "inboard" => Some(ForcePath::Inboard),
            _ => None,
        }
    }
}

/// The summary's vehicle inputs, each `None` when not given.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VehicleInputs {
    /// Wheelbase L, mm.
    pub wheelbase_mm: Option<f64>,
    /// CG height h above the design ground, mm.
    pub cg_height_mm: Option<f64>,
    /// The front axle's share p_bf of the braking force, 0..1.
    pub brake_front_fraction: Option<f64>,
    /// The front axle's share p_df of the drive force, 0..1.
    pub drive_front_fraction: Option<f64>,
    /// Where the brakes act.
    pub brakes: Option<ForcePath>,
    /// Where the drive acts.
    pub drive: Option<ForcePath>,
    /// Rack gain c: mm of rack per pinion revolution.
    pub rack_mm_per_rev: Option<f64>,
    /// Rack travel at full lock, mm (> 0; the lock is +-this).
    pub rack_lock_mm: Option<f64>,
}

/// The keys of the inputs, in `[vehicle]` order.
pub const VEHICLE_INPUT_KEYS: [&str; 8] = [
    "wheelbase_mm",
    "cg_height_mm",
    "brake_front_fraction",
    "drive_front_fraction",
    "brakes",
    "drive",
    "rack_mm_per_rev",
    "rack_lock_mm",
];

fn positive(key: &str, v: Option<f64>, what: &str) -> Result<(), FieldError> {
    match v {
        Some(x) if !(x.is_finite() && x > 0.0) => {
            Err(FieldError::new(key, format!("{x}"), format!("{what} > 0")))
        }
        _ => Ok(()),
    }
}

fn fraction(key: &str, v: Option<f64>) -> Result<(), FieldError> {
    match v {
        Some(x) if !(0.0..=1.0).contains(&x) => Err(FieldError::new(
            key,
            format!("{x}"),
            "a fraction from 0 to 1 (the front axle's share)",
        )),
        _ => Ok(()),
    }
}

impl VehicleInputs {
    /// Checks every given input; the error names its key (without the
    /// `vehicle.` table: the caller adds where it came from).
    pub fn validate(&self) -> Result<(), FieldError> {
        positive("wheelbase_mm", self.wheelbase_mm, "a wheelbase in mm")?;
        positive("cg_height_mm", self.cg_height_mm, "a CG height in mm")?;
        fraction("brake_front_fraction", self.brake_front_fraction)?;
        fraction("drive_front_fraction", self.drive_front_fraction)?;
        positive(
            "rack_mm_per_rev",
            self.rack_mm_per_rev,
            "mm of rack per pinion revolution",
        )?;
        positive("rack_lock_mm", self.rack_lock_mm, "a rack travel in mm")?;
        Ok(())
    }

    /// These inputs with every input `over` gives replacing its own
    /// (the `kinematics` flags over the design file's `[vehicle]`).
    pub fn overridden_by(&self, over: &VehicleInputs) -> VehicleInputs {
        VehicleInputs {
            wheelbase_mm: over.wheelbase_mm.or(self.wheelbase_mm),
            cg_height_mm: over.cg_height_mm.or(self.cg_height_mm),
            brake_front_fraction: over.brake_front_fraction.or(self.brake_front_fraction),
            drive_front_fraction: over.drive_front_fraction.or(self.drive_front_fraction),
            brakes: over.brakes.or(self.brakes),
            drive: over.drive.or(self.drive),
            rack_mm_per_rev: over.rack_mm_per_rev.or(self.rack_mm_per_rev),
            rack_lock_mm: over.rack_lock_mm.or(self.rack_lock_mm),
        }
    }

    /// Whether no input is given.
    pub fn is_empty(&self) -> bool {
        *self == VehicleInputs::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_inputs_are_refused_by_their_key() {
        let bad = |f: fn(&mut VehicleInputs)| {
            let mut v = VehicleInputs::default();
            f(&mut v);
            v.validate().unwrap_err()
        };
        assert_eq!(bad(|v| v.wheelbase_mm = Some(-2500.0)).key, "wheelbase_mm");
        assert_eq!(bad(|v| v.cg_height_mm = Some(0.0)).key, "cg_height_mm");
        assert_eq!(
            bad(|v| v.brake_front_fraction = Some(1.2)).key,
            "brake_front_fraction"
        );
        assert_eq!(
            bad(|v| v.drive_front_fraction = Some(f64::NAN)).key,
            "drive_front_fraction"
        );
        assert_eq!(
            bad(|v| v.rack_mm_per_rev = Some(0.0)).key,
            "rack_mm_per_rev"
        );
        assert_eq!(bad(|v| v.rack_lock_mm = Some(-40.0)).key, "rack_lock_mm");
        let e = bad(|v| v.brake_front_fraction = Some(1.2));
        assert_eq!(e.value, "1.2");
        // The limits themselves are inputs a car can have.
        let edge = VehicleInputs {
            brake_front_fraction: Some(1.0),
            drive_front_fraction: Some(0.0),
            ..Default::default()
        };
        assert!(edge.validate().is_ok());
    }

    #[test]
    fn flags_override_the_file_key_by_key() {
        let file = VehicleInputs {
            wheelbase_mm: Some(2500.0),
            cg_height_mm: Some(500.0),
            ..Default::default()
        };
        let flags = VehicleInputs {
            cg_height_mm: Some(450.0),
            brakes: Some(ForcePath::Inboard),
            ..Default::default()
        };
        let v = file.overridden_by(&flags);
        assert_eq!(v.wheelbase_mm, Some(2500.0));
        assert_eq!(v.cg_height_mm, Some(450.0));
        assert_eq!(v.brakes, Some(ForcePath::Inboard));
        assert_eq!(v.drive, None);
    }
}
