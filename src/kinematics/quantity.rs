//! The quantities of a bump sweep, one table: every `bump.csv` column but
//! travel, with its unit, its label and the one suspension type that
//! reports it (a strut's own four; the rest every type's).

use super::{BumpPoint, SuspensionKind};

/// A quantity of a bump sweep (every `bump.csv` column but travel).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Quantity {
    WheelCenterTravel,
    Camber,
    Toe,
    Caster,
    Kpi,
    ScrubRadius,
    CasterOffset,
    MechanicalTrail,
    HalfTrackChange,
    WheelbaseChange,
    RollCenterHeightGround,
    RollCenterHeightBody,
    SpringTravel,
    MotionRatio,
    StrutLength,
    StrutTravel,
    StrutMotionRatio,
    StrutInclination,
}

/// One row of the quantity table.
struct QuantityNames {
    quantity: Quantity,
    /// The `bump.csv` column.
    column: &'static str,
    /// "deg", "mm" or "-" (a ratio).
    unit: &'static str,
    /// A human label with unit, for tables and plots.
    label: &'static str,
    /// The one suspension type that reports it (`None`: every type).
    only: Option<SuspensionKind>,
}

/// The one quantity table, in [`Quantity`] (and `bump.csv` column) order.
const QUANTITIES: [QuantityNames; Quantity::COUNT] = [
    QuantityNames {
        quantity: Quantity::WheelCenterTravel,
        column: "wheel_center_travel_mm",
        unit: "mm",
        label: "wheel-centre travel (mm)",
        only: None,
    },
    QuantityNames {
        quantity: Quantity::Camber,
        column: "camber_deg",
        unit: "deg",
        label: "camber (deg, + top out)",
        only: None,
    },
    QuantityNames {
        quantity: Quantity::Toe,
        column: "toe_deg",
        unit: "deg",
        label: "toe (deg, + toe-in)",
        only: None,
    },
    QuantityNames {
        quantity: Quantity::Caster,
        column: "caster_deg",
        unit: "deg",
        label: "caster (deg, + top rearward)",
        only: None,
    },
    QuantityNames {
        quantity: Quantity::Kpi,
        column: "kpi_deg",
        unit: "deg",
        label: "KPI (deg, + top inboard)",
        only: None,
    },
    QuantityNames {
        quantity: Quantity::ScrubRadius,
        column: "scrub_radius_mm",
        unit: "mm",
        label: "scrub radius (mm, + axis inboard of K)",
        only: None,
    },
    QuantityNames {
        quantity: Quantity::CasterOffset,
        column: "caster_offset_mm",
        unit: "mm",
        label: "caster offset (mm)",
        only: None,
    },
    QuantityNames {
        quantity: Quantity::MechanicalTrail,
        column: "mechanical_trail_mm",
        unit: "mm",
        label: "mechanical trail (mm)",
        only: None,
    },
    QuantityNames {
        quantity: Quantity::HalfTrackChange,
        column: "half_track_change_mm",
        unit: "mm",
        label: "half-track change (mm)",
        only: None,
    },
    QuantityNames {
        quantity: Quantity::WheelbaseChange,
        column: "wheelbase_change_mm",
        unit: "mm",
        label: "wheelbase change (mm)",
        only: None,
    },
    QuantityNames {
        quantity: Quantity::RollCenterHeightGround,
        column: "roll_center_height_ground_mm",
        unit: "mm",
        label: "roll-centre height to ground (mm)",
        only: None,
    },
    QuantityNames {
        quantity: Quantity::RollCenterHeightBody,
        column: "roll_center_height_body_mm",
        unit: "mm",
        label: "roll-centre height to body (mm)",
        only: None,
    },
    QuantityNames {
        quantity: Quantity::SpringTravel,
        column: "spring_travel_mm",
        unit: "mm",
        label: "spring travel (mm)",
        only: None,
    },
    QuantityNames {
        quantity: Quantity::MotionRatio,
        column: "motion_ratio",
        unit: "-",
        label: "motion ratio (-)",
        only: None,
    },
    QuantityNames {
        quantity: Quantity::StrutLength,
        column: "strut_length_mm",
        unit: "mm",
        label: "strut length (mm, |T - S|)",
        only: Some(SuspensionKind::MacPherson),
    },
    QuantityNames {
        quantity: Quantity::StrutTravel,
        column: "strut_travel_mm",
        unit: "mm",
        label: "strut travel (mm, + extension)",
        only: Some(SuspensionKind::MacPherson),
    },
    QuantityNames {
        quantity: Quantity::StrutMotionRatio,
        column: "strut_motion_ratio",
        unit: "-",
        label: "strut motion ratio (-)",
        only: Some(SuspensionKind::MacPherson),
    },
    QuantityNames {
        quantity: Quantity::StrutInclination,
        column: "strut_inclination_deg",
        unit: "deg",
        label: "strut inclination (deg, + top inboard)",
        only: Some(SuspensionKind::MacPherson),
    },
];

impl Quantity {
    /// The number of quantities.
    pub const COUNT: usize = 18;

    /// Every quantity, in `bump.csv` column order.
    pub const ALL: [Quantity; Quantity::COUNT] = {
        let mut all = [Quantity::WheelCenterTravel; Quantity::COUNT];
        let mut i = 0;
        while i < Quantity::COUNT {
            all[i] = QUANTITIES[i].quantity;
            i += 1;
        }
        all
    };

    /// The `bump.csv` column name, e.g. "camber_deg".
    pub fn name(self) -> &'static str {
        QUANTITIES[self as usize].column
    }

    /// The quantity of a column name.
    pub fn from_name(name: &str) -> Option<Quantity> {
        Quantity::ALL.into_iter().find(|q| q.name() == name)
    }

    /// The unit: "deg", "mm" or "-" (a ratio).
    pub fn unit(self) -> &'static str {
        QUANTITIES[self as usize].unit
    }

    /// A human label with unit, for tables and plots.
    pub fn label(self) -> &'static str {
        QUANTITIES[self as usize].label
    }

    /// The label's name part, without unit and sign note (chart titles).
    pub fn title(self) -> &'static str {
        let l = self.label();
        l.split(" (").next().unwrap_or(l)
    }

    /// Whether a design of type `kind` reports the quantity (the strut's
    /// own quantities only a strut).
    pub fn reported_by(self, kind: SuspensionKind) -> bool {
        QUANTITIES[self as usize].only.is_none_or(|k| k == kind)
    }

    /// The quantities a design of type `kind` reports, in column order.
    pub fn of(kind: SuspensionKind) -> Vec<Quantity> {
        Quantity::ALL
            .into_iter()
            .filter(|q| q.reported_by(kind))
            .collect()
    }

    /// The value at one point (`None`: spring quantities without a spring,
    /// strut quantities of another type).
    pub fn value(self, p: &BumpPoint) -> Option<f64> {
        Some(match self {
            Quantity::WheelCenterTravel => p.wheel_center_travel_mm,
            Quantity::Camber => p.camber_deg,
            Quantity::Toe => p.toe_deg,
            Quantity::Caster => p.caster_deg,
            Quantity::Kpi => p.kpi_deg,
            Quantity::ScrubRadius => p.scrub_radius_mm,
            Quantity::CasterOffset => p.caster_offset_mm,
            Quantity::MechanicalTrail => p.mechanical_trail_mm,
            Quantity::HalfTrackChange => p.half_track_change_mm,
            Quantity::WheelbaseChange => p.wheelbase_change_mm,
            Quantity::RollCenterHeightGround => p.roll_center_height_ground_mm,
            Quantity::RollCenterHeightBody => p.roll_center_height_body_mm,
            Quantity::SpringTravel => return p.spring_travel_mm,
            Quantity::MotionRatio => return p.motion_ratio,
            Quantity::StrutLength => return p.strut_length_mm,
            Quantity::StrutTravel => return p.strut_travel_mm,
            Quantity::StrutMotionRatio => return p.strut_motion_ratio,
            Quantity::StrutInclination => return p.strut_inclination_deg,
        })
    }
}

/// Every column a `bump.csv` can have: travel, then every [`Quantity`]'s
/// column; a design's own header is [`BumpSweep::csv_columns`] (a double
/// wishbone's has no strut columns).
pub const BUMP_CSV_COLUMNS: [&str; Quantity::COUNT + 1] = {
    let mut columns = ["travel_mm"; Quantity::COUNT + 1];
    let mut i = 0;
    while i < Quantity::COUNT {
        columns[i + 1] = QUANTITIES[i].column;
        i += 1;
    }
    columns
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantity_names_round_trip_and_match_csv_columns() {
        assert_eq!(BUMP_CSV_COLUMNS[0], "travel_mm");
        for (i, (q, col)) in Quantity::ALL.iter().zip(&BUMP_CSV_COLUMNS[1..]).enumerate() {
            assert_eq!(*q as usize, i, "{q:?}");
            assert_eq!(q.name(), *col);
            assert_eq!(Quantity::from_name(col), Some(*q));
            assert!(
                col.ends_with(&format!("_{}", q.unit())) || q.unit() == "-",
                "{col}"
            );
            assert!(q.label().contains(q.unit()), "{q:?}");
        }
        for a in Quantity::ALL {
            for b in Quantity::ALL {
                assert!(a == b || a.name() != b.name());
            }
        }
        assert_eq!(Quantity::from_name("travel_mm"), None);
        // A double wishbone reports the first 14 (its bump.csv as before),
        // a strut all, its own four last.
        let dw = Quantity::of(SuspensionKind::DoubleWishbone);
        assert_eq!(dw.len(), 14);
        assert_eq!(dw.last(), Some(&Quantity::MotionRatio));
        assert_eq!(Quantity::of(SuspensionKind::MacPherson), Quantity::ALL);
    }
}
