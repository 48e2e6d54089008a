//! Suspension objectives and sensitivity responses: a bump-sweep quantity
//! (CONVENTIONS §1) and a measure of it, the range (max - min over the
//! sweep, the paper's "variation") or the static value (at the design
//! position). Named like the bump.csv column with the measure inserted
//! before the unit: `toe_range_deg`, `camber_static_deg`, `motion_ratio_range`.

use crate::field::FieldError;
use crate::kinematics::{BumpSweep, Quantity, Summary};

use super::ride::RideValues;
use super::summary_metrics::resolve_metric;

/// Which number of a quantity's bump curve.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Measure {
    /// max - min over the bump sweep.
    Range,
    /// The value at the design position (travel 0).
    Static,
}

impl Measure {
    pub const ALL: [Measure; 2] = [Measure::Range, Measure::Static];

    pub fn name(self) -> &'static str {
        match self {
            Measure::Range => "range",
            Measure::Static => "static",
        }
    }
}

/// A quantity and a measure of it: one number per bump sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Response {
    pub quantity: Quantity,
    pub measure: Measure,
}

impl Response {
    pub const fn new(quantity: Quantity, measure: Measure) -> Response {
        Response { quantity, measure }
    }

    /// `toe_deg` + range -> `toe_range_deg`; a name without a unit gets the
    /// measure appended (`motion_ratio_range`).
    pub fn name(&self) -> String {
        let q = self.quantity.name();
        let m = self.measure.name();
        for unit in ["_deg", "_mm"] {
            if let Some(stem) = q.strip_suffix(unit) {
                return format!("{stem}_{m}{unit}");
            }
        }
        format!("{q}_{m}")
    }

    /// The response named `name`, if any.
    pub fn from_name(name: &str) -> Option<Response> {
        Self::all().into_iter().find(|r| r.name() == name)
    }

    /// Every response: each bump quantity with each measure.
    pub fn all() -> Vec<Response> {
        Quantity::ALL
            .iter()
            .flat_map(|&q| Measure::ALL.iter().map(move |&m| Response::new(q, m)))
            .collect()
    }

    /// The value over a sweep; `None` where the quantity is not defined
    /// (spring quantities of a design without a spring).
    pub fn value(&self, sweep: &BumpSweep) -> Option<f64> {
        match self.measure {
            Measure::Range => sweep.range(self.quantity),
            Measure::Static => sweep.static_value(self.quantity),
        }
    }

    /// A short header for tables and plots, e.g. `toe range (deg)`: the
    /// quantity's label without its sign note, the measure, the unit.
    pub fn label(&self) -> String {
        format!(
            "{} {} ({})",
            self.quantity.title(),
            self.measure.name(),
            self.quantity.unit()
        )
    }
}

/// A ride objective (issue 10, [`super::ride`]): the mean over the ride
/// speeds of a measure on the road actually driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum RideMeasure {
    /// rms toe change over the Gaussian front travel (deg).
    ToeRideRms,
    /// rms camber change over the Gaussian front travel (deg).
    CamberRideRms,
    /// The analytic ISO 2631-1 Wk-weighted body acceleration (m/s^2).
    WkRmsBodyAccel,
}

impl RideMeasure {
    pub const ALL: [RideMeasure; 3] = [
        RideMeasure::ToeRideRms,
        RideMeasure::CamberRideRms,
        RideMeasure::WkRmsBodyAccel,
    ];

    pub fn name(self) -> &'static str {
        match self {
            RideMeasure::ToeRideRms => "toe_ride_rms_deg",
            RideMeasure::CamberRideRms => "camber_ride_rms_deg",
            RideMeasure::WkRmsBodyAccel => "wk_rms_body_accel_m_s2",
        }
    }

    pub fn from_name(name: &str) -> Option<RideMeasure> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }

    pub fn label(self) -> &'static str {
        match self {
            RideMeasure::ToeRideRms => "toe change in ride, rms (deg)",
            RideMeasure::CamberRideRms => "camber change in ride, rms (deg)",
            RideMeasure::WkRmsBodyAccel => "Wk-weighted body acceleration (m/s²)",
        }
    }

    /// The value of a design's ride values: the mean over the speeds.
    pub fn value(self, ride: &RideValues) -> f64 {
        match self {
            RideMeasure::ToeRideRms => ride.toe_ride_rms_deg(),
            RideMeasure::CamberRideRms => ride.camber_ride_rms_deg(),
            RideMeasure::WkRmsBodyAccel => ride.wk_rms_body_accel_m_s2(),
        }
    }
}

/// What an objective measures: a bump curve's range or static value, a
/// ride measure, or a metric of the suspension summary (CONVENTIONS §11).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ObjectiveKind {
    Bump(Response),
    Ride(RideMeasure),
    /// A summary metric by its full name ([`super::summary_metrics`]).
    Summary(&'static str),
}

impl ObjectiveKind {
    pub fn name(&self) -> String {
        match self {
            ObjectiveKind::Bump(r) => r.name(),
            ObjectiveKind::Ride(m) => m.name().to_string(),
            ObjectiveKind::Summary(m) => m.to_string(),
        }
    }

    /// The objective named `name`: a bump response, a ride measure or a
    /// summary metric (by its full name, or its unambiguous short name).
    pub fn from_name(name: &str) -> Option<ObjectiveKind> {
        Response::from_name(name)
            .map(ObjectiveKind::Bump)
            .or_else(|| RideMeasure::from_name(name).map(ObjectiveKind::Ride))
            .or_else(|| resolve_metric(name).map(ObjectiveKind::Summary))
    }

    pub fn label(&self) -> String {
        match self {
            ObjectiveKind::Bump(r) => r.label(),
            ObjectiveKind::Ride(m) => m.label().to_string(),
            ObjectiveKind::Summary(m) => format!("{m} (suspension summary)"),
        }
    }

    /// The value of a design from its bump sweep and, for a ride objective,
    /// its ride values, for a summary objective its summary.
    pub fn value(
        &self,
        sweep: &BumpSweep,
        ride: Option<&RideValues>,
        summary: Option<&Summary>,
    ) -> Option<f64> {
        match self {
            ObjectiveKind::Bump(r) => r.value(sweep),
            ObjectiveKind::Ride(m) => ride.map(|v| m.value(v)),
            ObjectiveKind::Summary(m) => summary.and_then(|s| s.value(m)),
        }
    }
}

/// The default sensitivity responses: ranges and static values of toe,
/// camber, KPI and caster (the paper's Table 2 columns, as ranges and statics).
pub fn default_sensitivity_responses() -> Vec<Response> {
    let q = [
        Quantity::Toe,
        Quantity::Camber,
        Quantity::Kpi,
        Quantity::Caster,
    ];
    let mut v: Vec<Response> = q
        .iter()
        .map(|&q| Response::new(q, Measure::Range))
        .collect();
    v.extend(q.iter().map(|&q| Response::new(q, Measure::Static)));
    v
}

/// The smallest normalizer of an objective, in the quantity's unit (deg or
/// mm): the paper design's caster range is 0.006 deg, which would otherwise
/// blow its normalized objective up 170-fold.
pub const DEFAULT_NORMALIZER_FLOOR: f64 = 0.1;

/// The smallest normalizer of a summary objective, in the metric's own
/// unit: the summary's gradients are small numbers (paper-original's bump
/// steer is -0.020 deg/mm), which a floor of 0.1 would swamp; this one
/// only guards against a zero.
pub const DEFAULT_SUMMARY_NORMALIZER_FLOOR: f64 = 1e-3;

/// One objective of the optimization: minimize `|response - target|`,
/// divided by the original design's value of the same (never less than
/// `normalizer_floor`), times the importance `weight`.
///
/// Without a target a range is driven to 0 and a static value is held at
/// the original design's value (a deviation of `normalizer_floor` then
/// counts as 1); a summary metric is driven to 0 (its magnitude down).
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectiveSpec {
    pub kind: ObjectiveKind,
    /// Importance `c_j > 0` in the scalarization (default 1).
    pub weight: f64,
    /// The value to reach; `None` = 0 for a range, the original design's
    /// value for a static value.
    pub target: Option<f64>,
    pub normalizer_floor: f64,
}

impl ObjectiveSpec {
    pub fn new(response: Response) -> ObjectiveSpec {
        ObjectiveSpec::of(ObjectiveKind::Bump(response))
    }

    /// A ride objective ([`RideMeasure`]).
    pub fn ride(measure: RideMeasure) -> ObjectiveSpec {
        ObjectiveSpec::of(ObjectiveKind::Ride(measure))
    }

    pub fn of(kind: ObjectiveKind) -> ObjectiveSpec {
        ObjectiveSpec {
            kind,
            weight: 1.0,
            target: None,
            normalizer_floor: match kind {
                ObjectiveKind::Summary(_) => DEFAULT_SUMMARY_NORMALIZER_FLOOR,
                _ => DEFAULT_NORMALIZER_FLOOR,
            },
        }
    }

    pub fn name(&self) -> String {
        self.kind.name()
    }

    /// Whether it is a ride objective (needs the `[ride]` table).
    pub fn is_ride(&self) -> bool {
        matches!(self.kind, ObjectiveKind::Ride(_))
    }

    /// Whether it is a suspension-summary objective (needs the candidate's summary).
    pub fn is_summary(&self) -> bool {
        matches!(self.kind, ObjectiveKind::Summary(_))
    }

    /// Checks the weight (finite, > 0), the target (finite) and the
    /// normalizer floor (finite, > 0); the error's key is the setting's.
    pub fn validate(&self) -> Result<(), FieldError> {
        let w = self.weight;
        if !(w.is_finite() && w > 0.0) {
            return Err(FieldError::new(
                "weight",
                w.to_string(),
                "a finite number > 0",
            ));
        }
        if let Some(t) = self.target {
            if !t.is_finite() {
                return Err(FieldError::new("target", t.to_string(), "a finite number"));
            }
        }
        let f = self.normalizer_floor;
        if !(f.is_finite() && f > 0.0) {
            return Err(FieldError::new(
                "normalizer_floor",
                f.to_string(),
                "a finite number > 0",
            ));
        }
        Ok(())
    }

    /// The target for a design whose original response value is `original`.
    pub fn target_for(&self, original: f64) -> f64 {
        self.target.unwrap_or(match self.kind {
            ObjectiveKind::Bump(r) if r.measure == Measure::Static => original,
            _ => 0.0,
        })
    }
}

/// The paper's objectives: the ranges of toe and camber over the bump sweep.
pub fn paper_objectives() -> Vec<ObjectiveSpec> {
    vec![
        ObjectiveSpec::new(Response::new(Quantity::Toe, Measure::Range)),
        ObjectiveSpec::new(Response::new(Quantity::Camber, Measure::Range)),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_insert_the_measure_before_the_unit_and_parse_back() {
        let r = Response::new(Quantity::Toe, Measure::Range);
        assert_eq!(r.name(), "toe_range_deg");
        assert_eq!(
            Response::new(Quantity::Camber, Measure::Static).name(),
            "camber_static_deg"
        );
        assert_eq!(
            Response::new(Quantity::MotionRatio, Measure::Range).name(),
            "motion_ratio_range"
        );
        for r in Response::all() {
            assert_eq!(Response::from_name(&r.name()), Some(r));
        }
        assert_eq!(Response::from_name("toe_deg"), None);
        assert_eq!(
            Response::new(Quantity::Kpi, Measure::Range).label(),
            "KPI range (deg)"
        );
    }

    #[test]
    fn default_targets() {
        let range = ObjectiveSpec::new(Response::new(Quantity::Toe, Measure::Range));
        assert_eq!(range.target_for(1.2), 0.0);
        let stat = ObjectiveSpec::new(Response::new(Quantity::Kpi, Measure::Static));
        assert_eq!(stat.target_for(9.5), 9.5);
        let set = ObjectiveSpec {
            target: Some(7.0),
            ..stat
        };
        assert_eq!(set.target_for(9.5), 7.0);
        // A summary metric is driven to 0 unless a target is set, and its
        // floor is the summary's own.
        let roll_steer = ObjectiveSpec::of(ObjectiveKind::from_name("roll_steer_axle").unwrap());
        assert_eq!(roll_steer.name(), "roll_steer_axle_deg_per_deg");
        assert_eq!(roll_steer.target_for(-0.217), 0.0);
        assert_eq!(
            roll_steer.normalizer_floor,
            DEFAULT_SUMMARY_NORMALIZER_FLOOR
        );
        assert!(roll_steer.is_summary() && !roll_steer.is_ride());
    }
}
