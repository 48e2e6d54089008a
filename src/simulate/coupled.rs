//! The design-coupled axles of a ride setup ([`AxleDesign`]) and the
//! models built from them: the nonlinear model through the corners'
//! tables (CONVENTIONS §7) and the stiffest linear model the step rule
//! checks.

use std::path::PathBuf;
use std::sync::Arc;

use crate::field::FieldError;
use crate::kinematics::{Axle, CornerTable};
use crate::vehicle::coupling::{CoilOver, CoilOverWheelRates};
use crate::vehicle::curve::Curve;
use crate::vehicle::nonlinear::{
    AntiRollBar, Body, CoilOverCorner, NonlinearAxle, NonlinearModel, Stop, Suspension,
};
use crate::vehicle::{Corner, HalfCar, Side, Vehicle};

/// An axle whose wheel rates come from a design's kinematics: the
/// coupling of the ride model to the kinematic module.
#[derive(Debug, Clone, PartialEq)]
pub struct AxleDesign {
    /// The design file as read (scenario folder joined with `design`, or
    /// the `--front-design` / `--rear-design` path).
    pub design_file: PathBuf,
    /// The design's `name`.
    pub design_name: String,
    /// The coil-over's own rates (the damper's: its curve's slope at rest).
    pub coil: CoilOver,
    /// Motion ratio and the linearized wheel rates k_coil MR^2 + F_s0
    /// dMR/ds and c_damper MR^2.
    pub rates: CoilOverWheelRates,
    /// The damper curve when the file gives one (else linear at `coil`'s rate).
    pub damper_curve: Option<Curve>,
    /// `spring_free_length_mm`; `None`: the spring holds W at the design position.
    pub spring_free_length_mm: Option<f64>,
    pub bump_stop: Option<Stop>,
    pub rebound_stop: Option<Stop>,
    /// The corner's tables (nonlinear runs; `None` for a linear run).
    pub table: Option<Arc<CornerTable>>,
}

impl AxleDesign {
    /// The nonlinear corner carrying `static_load_n`; `None` without a table.
    pub fn corner(&self, static_load_n: f64) -> Option<CoilOverCorner> {
        let table = self.table.clone()?;
        let k = self.coil.coil_spring_rate_n_per_m;
        let free = match self.spring_free_length_mm {
            Some(l) => l,
            None => CoilOverCorner::default_free_length_mm(&table, k, static_load_n)?,
        };
        Some(CoilOverCorner {
            table,
            coil_spring_rate_n_per_m: k,
            spring_free_length_mm: free,
            damper: self
                .damper_curve
                .clone()
                .unwrap_or_else(|| Curve::linear(self.coil.damper_rate_n_s_per_m)),
            bump_stop: self.bump_stop.clone(),
            rebound_stop: self.rebound_stop.clone(),
        })
    }
}

/// The nonlinear model of `vehicle` (CONVENTIONS §7): each axle with a
/// tabulated design (`front`, `rear`) through its corner, the others with
/// their linear wheel rates; its static equilibrium solved. The error
/// names the key within `[vehicle]` (`vehicle.front.spring_free_length_mm`).
pub fn nonlinear_model(
    vehicle: &Vehicle,
    front: Option<&AxleDesign>,
    rear: Option<&AxleDesign>,
) -> Result<NonlinearModel, FieldError> {
    let loads = vehicle.static_sprung_loads_n();
    let axle = |axle: Axle,
                design: Option<&AxleDesign>,
                p: &crate::vehicle::AxleParams,
                (arm_m, lateral_m): (f64, f64),
                behind_m: f64,
                w: f64,
                side: Option<Side>| {
        let suspension = match design.and_then(|d| d.corner(w)) {
            Some(c) => Suspension::CoilOver(c),
            None => Suspension::WheelRates {
                spring_rate_n_per_m: p.spring_rate_n_per_m,
                damping_n_s_per_m: p.damping_n_s_per_m,
            },
        };
        NonlinearAxle {
            axle,
            unsprung_mass_kg: p.unsprung_mass_kg,
            tyre_rate_n_per_m: p.tyre_rate_n_per_m,
            static_sprung_load_n: w,
            arm_m,
            behind_front_axle_m: behind_m,
            lateral_m,
            side,
            suspension,
        }
    };
    let mut bars = Vec::new();
    let (body, axles) = match vehicle {
        // Each corner in Corner::ALL order; a design on an axle couples
        // both its corners, the left one its mirror image reading the same
        // tables over its own travel (CONVENTIONS §9).
        Vehicle::Full(f) => {
            let axles = Corner::ALL
                .iter()
                .map(|&c| {
                    let design = match c.axle {
                        Axle::Front => front,
                        Axle::Rear => rear,
                    };
                    let behind = match c.axle {
                        Axle::Front => 0.0,
                        Axle::Rear => f.wheelbase_m(),
                    };
                    axle(
                        c.axle,
                        design,
                        &f.axle(c.axle).wheel,
                        f.corner_position_m(c),
                        behind,
                        loads[c.index()],
                        Some(c.side),
                    )
                })
                .collect();
            for (a, left) in [(&f.front, 0), (&f.rear, 2)] {
                if a.anti_roll_bar_n_per_m > 0.0 {
                    bars.push(AntiRollBar {
                        left,
                        right: left + 1,
                        rate_n_per_m: a.anti_roll_bar_n_per_m,
                    });
                }
            }
            (
                Body::Full {
                    sprung_mass_kg: f.sprung_mass_kg,
                    pitch_inertia_kg_m2: f.pitch_inertia_kg_m2,
                    roll_inertia_kg_m2: f.roll_inertia_kg_m2,
                    seat: f.seat_or_cg(),
                },
                axles,
            )
        }
        Vehicle::Quarter(q) => (
            Body::Quarter {
                sprung_mass_kg: q.sprung_mass_kg,
            },
            vec![axle(
                Axle::Front,
                front,
                &q.axle,
                (0.0, 0.0),
                0.0,
                loads[0],
                None,
            )],
        ),
        Vehicle::Half(h) => (
            Body::Half {
                sprung_mass_kg: h.sprung_mass_kg,
                pitch_inertia_kg_m2: h.pitch_inertia_kg_m2,
            },
            vec![
                axle(
                    Axle::Front,
                    front,
                    &h.front,
                    (h.cg_to_front_axle_m, 0.0),
                    0.0,
                    loads[0],
                    None,
                ),
                axle(
                    Axle::Rear,
                    rear,
                    &h.rear,
                    (-h.cg_to_rear_axle_m, 0.0),
                    h.wheelbase_m(),
                    loads[1],
                    None,
                ),
            ],
        ),
    };
    NonlinearModel::new(body, axles)
        .and_then(|m| m.with_anti_roll_bars(bars))
        .map_err(|e| e.within("vehicle"))
}

/// `vehicle` with each axle at `model`'s stiffest rates (steepest stop and
/// damper slopes through MR^2): the model whose fastest mode the step rule
/// checks for a nonlinear run.
pub fn stiffest_vehicle(vehicle: &Vehicle, model: &NonlinearModel) -> Vehicle {
    let rates = model.stiffest_rates();
    let mut v = *vehicle;
    match &mut v {
        Vehicle::Quarter(q) => {
            q.axle.spring_rate_n_per_m = rates[0].0;
            q.axle.damping_n_s_per_m = rates[0].1;
        }
        Vehicle::Half(HalfCar { front, rear, .. }) => {
            front.spring_rate_n_per_m = rates[0].0;
            front.damping_n_s_per_m = rates[0].1;
            rear.spring_rate_n_per_m = rates[1].0;
            rear.damping_n_s_per_m = rates[1].1;
        }
        // Per corner (FL, FR, RL, RR): each axle at its stiffer wheel's.
        Vehicle::Full(f) => {
            for (axle, (l, r)) in [(&mut f.front, (0, 1)), (&mut f.rear, (2, 3))] {
                axle.wheel.spring_rate_n_per_m = rates[l].0.max(rates[r].0);
                axle.wheel.damping_n_s_per_m = rates[l].1.max(rates[r].1);
            }
        }
    }
    v
}
