//! The `[vehicle]` table: the body of the model, and each axle from its
//! own table or the keys `[vehicle]` gives both, its spring and damper as
//! wheel rates or as a design's coil-over (the coupling to the kinematics).

use std::path::Path;

use crate::config::design::load_design;
use crate::kinematics::Axle;
use crate::simulate::{AxleDesign, ModelKind};
use crate::vehicle::coupling::{coil_over_wheel_rates, CoilOver, CouplingError};
use crate::vehicle::{AxleParams, HalfCar, QuarterCar, Vehicle};

use super::raw::{RawAxle, RawHalfBody, RawQuarterBody, Written};
use super::{ScenarioError, Source};

/// The spring and damper given directly as wheel rates.
const WHEEL_RATE_KEYS: [&str; 2] = ["spring_rate_n_per_m", "damping_n_s_per_m"];

/// The spring and damper given as a design (kinematics file, relative to
/// the scenario's folder) and the coil-over's own rates along its axis.
const DESIGN_KEYS: [&str; 3] = [
    "design",
    "coil_spring_rate_n_per_m",
    "damper_rate_n_s_per_m",
];

/// What an axle key holds, for messages.
fn axle_expected(key: &str) -> &'static str {
    match key {
        "unsprung_mass_kg" => "the unsprung mass per axle, > 0 in kg",
        "spring_rate_n_per_m" => "the spring wheel rate, > 0 in N/m",
        "damping_n_s_per_m" => "the damper wheel rate, > 0 in N s/m",
        "coil_spring_rate_n_per_m" => {
            "the coil spring's own rate along the spring axis, > 0 in N/m"
        }
        "damper_rate_n_s_per_m" => "the damper's own rate along the spring axis, > 0 in N s/m",
        "design" => "a design file of `ridesim kinematics`, relative to the scenario's folder",
        _ => "the tyre vertical rate, > 0 in N/m",
    }
}

/// How an axle's spring and damper are given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum RateKind {
    Wheel,
    Design,
}

/// An axle's keys as one table gives them: `[vehicle]` (inherited by both
/// axles) or `[vehicle.front]` / `[vehicle.rear]`.
struct AxleTable<'a> {
    raw: &'a RawAxle,
    /// The table's key path: `vehicle`, `vehicle.front`.
    at: String,
}

impl<'a> AxleTable<'a> {
    /// The table at `at`, if the file gives it.
    fn of(raw: &'a Option<RawAxle>, at: &str) -> Option<Self> {
        raw.as_ref().map(|raw| AxleTable { raw, at: at.into() })
    }

    fn key(&self, k: &str) -> String {
        format!("{}.{k}", self.at)
    }

    /// The number the table gives for `k`, as written.
    fn number(&self, k: &str) -> Option<&Written<f64>> {
        let r = self.raw;
        match k {
            "unsprung_mass_kg" => r.unsprung_mass_kg.as_ref(),
            "spring_rate_n_per_m" => r.spring_rate_n_per_m.as_ref(),
            "damping_n_s_per_m" => r.damping_n_s_per_m.as_ref(),
            "tyre_rate_n_per_m" => r.tyre_rate_n_per_m.as_ref(),
            "coil_spring_rate_n_per_m" => r.coil_spring_rate_n_per_m.as_ref(),
            "damper_rate_n_s_per_m" => r.damper_rate_n_s_per_m.as_ref(),
            _ => None,
        }
    }

    /// The value the table gives for `k`, as written.
    fn written(&self, k: &str) -> Option<&toml::Value> {
        match k {
            "design" => self.raw.design.as_ref().map(|w| &w.value),
            _ => self.number(k).map(|w| &w.value),
        }
    }
}

/// The vehicle and its design-coupled axles (front, rear).
type VehicleRead = (Vehicle, Option<AxleDesign>, Option<AxleDesign>);

impl Source<'_> {
    /// The `[vehicle]` table of a `model` and the design-coupled axles.
    pub(super) fn vehicle(
        &self,
        value: &toml::Value,
        model: ModelKind,
    ) -> Result<VehicleRead, ScenarioError> {
        match model {
            ModelKind::QuarterCar => {
                let (body, shared): (RawQuarterBody, RawAxle) =
                    self.read_split(value, "vehicle")?;
                if let Some(p) = &self.overrides.rear {
                    return Err(self.override_error(
                        "--rear-design",
                        p,
                        "no rear design: a quarter car has one axle, set with --front-design",
                    ));
                }
                let sprung_mass_kg = self.positive(
                    body.sprung_mass_kg.as_ref(),
                    "vehicle.sprung_mass_kg",
                    "the corner's sprung mass in kg (e.g. 240)",
                )?;
                let shared = AxleTable {
                    raw: &shared,
                    at: "vehicle".into(),
                };
                let (axle, design) = self.axle(&shared, None, Axle::Front, false)?;
                Ok((
                    Vehicle::Quarter(QuarterCar {
                        sprung_mass_kg,
                        axle,
                    }),
                    design,
                    None,
                ))
            }
            ModelKind::HalfCar => {
                let (body, shared): (RawHalfBody, RawAxle) = self.read_split(value, "vehicle")?;
                let shared = AxleTable {
                    raw: &shared,
                    at: "vehicle".into(),
                };
                self.rate_kind(&shared)?;
                let number = |field: &Option<Written<f64>>, key: &str, expected: &str| {
                    self.positive(field.as_ref(), &format!("vehicle.{key}"), expected)
                };
                let m = number(
                    &body.sprung_mass_kg,
                    "sprung_mass_kg",
                    "the body mass in kg (e.g. 480)",
                )?;
                let a = number(
                    &body.cg_to_front_axle_m,
                    "cg_to_front_axle_m",
                    "the CG to front axle distance a in m",
                )?;
                let b = number(
                    &body.cg_to_rear_axle_m,
                    "cg_to_rear_axle_m",
                    "the CG to rear axle distance b in m",
                )?;
                let inertia = match &body.pitch_inertia_kg_m2 {
                    Some(_) => number(
                        &body.pitch_inertia_kg_m2,
                        "pitch_inertia_kg_m2",
                        "the pitch inertia > 0 in kg m^2",
                    )?,
                    None => m * a * b,
                };
                let own =
                    |field: &Option<Written<RawAxle>>, at: &str| -> Result<_, ScenarioError> {
                        field
                            .as_ref()
                            .map(|w| self.read_table::<RawAxle>(&w.value, at))
                            .transpose()
                    };
                let front = own(&body.front, "vehicle.front")?;
                let rear = own(&body.rear, "vehicle.rear")?;
                let (front_axle, front_design) = self.axle(
                    &shared,
                    AxleTable::of(&front, "vehicle.front").as_ref(),
                    Axle::Front,
                    true,
                )?;
                let (rear_axle, rear_design) = self.axle(
                    &shared,
                    AxleTable::of(&rear, "vehicle.rear").as_ref(),
                    Axle::Rear,
                    true,
                )?;
                Ok((
                    Vehicle::Half(HalfCar {
                        sprung_mass_kg: m,
                        pitch_inertia_kg_m2: inertia,
                        cg_to_front_axle_m: a,
                        cg_to_rear_axle_m: b,
                        front: front_axle,
                        rear: rear_axle,
                    }),
                    front_design,
                    rear_design,
                ))
            }
        }
    }

    /// The kind of rate keys `t` gives, if any; both kinds in one table is
    /// an error.
    fn rate_kind(&self, t: &AxleTable) -> Result<Option<RateKind>, ScenarioError> {
        let wheel = WHEEL_RATE_KEYS.iter().find(|k| t.written(k).is_some());
        let design = DESIGN_KEYS
            .iter()
            .find_map(|k| t.written(k).map(|v| (k, v)));
        match (wheel, design) {
            (Some(w), Some((d, value))) => Err(self.invalid(
                &t.key(d),
                value.to_string(),
                &format!(
                    "either the wheel rates ({}) or a design ({}), not both: {} is also given",
                    WHEEL_RATE_KEYS.join(", "),
                    DESIGN_KEYS.join(", "),
                    t.key(w)
                ),
            )),
            (Some(_), None) => Ok(Some(RateKind::Wheel)),
            (None, Some(_)) => Ok(Some(RateKind::Design)),
            (None, None) => Ok(None),
        }
    }

    /// Reads one axle: `own` is its table ([vehicle.front] / [vehicle.rear];
    /// `None` for the quarter car), `shared` the [vehicle] table whose keys
    /// it inherits. `check_axle` requires a design of that axle (the half
    /// car). The `--front-design` / `--rear-design` override replaces the
    /// design of a design-coupled axle.
    fn axle(
        &self,
        shared: &AxleTable,
        own: Option<&AxleTable>,
        axle: Axle,
        check_axle: bool,
    ) -> Result<(AxleParams, Option<AxleDesign>), ScenarioError> {
        let axle_name = axle.name();
        let override_design = match axle {
            Axle::Front => self.overrides.front.as_deref(),
            Axle::Rear => self.overrides.rear.as_deref(),
        };
        // The axle table's keys first, then [vehicle]'s.
        let holder = |k: &str| -> Option<&AxleTable> {
            own.filter(|t| t.written(k).is_some())
                .or(Some(shared).filter(|t| t.written(k).is_some()))
        };
        // Where a missing key is reported: the axle table if it chose the
        // kind of rates, else [vehicle].
        let own_kind = match own {
            Some(t) => self.rate_kind(t)?,
            None => None,
        };
        let kind = match own_kind {
            Some(k) => Some(k),
            None => self.rate_kind(shared)?,
        };
        let report = if own_kind.is_some() {
            own.unwrap_or(shared)
        } else {
            shared
        };
        let where_ = match own {
            _ if !check_axle => String::new(),
            Some(t) if own_kind.is_some() => format!(" (in [{}] or [vehicle])", t.at),
            _ => " (in [vehicle], or in both [vehicle.front] and [vehicle.rear])".to_string(),
        };
        let get = |k: &str, missing_at: &AxleTable| -> Result<f64, ScenarioError> {
            match holder(k) {
                Some(t) => self.positive(t.number(k), &t.key(k), axle_expected(k)),
                None => {
                    Err(self.missing(&missing_at.key(k), &format!("{}{where_}", axle_expected(k))))
                }
            }
        };
        let unsprung = get("unsprung_mass_kg", shared)?;
        let tyre = get("tyre_rate_n_per_m", shared)?;
        let kind = match kind {
            Some(k) => k,
            None => {
                return Err(self.missing(
                    &shared.key("spring_rate_n_per_m"),
                    &format!(
                        "{}{where_}, or a design: design, coil_spring_rate_n_per_m and damper_rate_n_s_per_m",
                        axle_expected("spring_rate_n_per_m")
                    ),
                ))
            }
        };
        if kind == RateKind::Wheel {
            if let Some(path) = override_design {
                return Err(self.override_error(
                    &format!("--{axle_name}-design"),
                    path,
                    &format!(
                        "a scenario whose {axle_name} axle is design-coupled (design, coil_spring_rate_n_per_m, damper_rate_n_s_per_m); this one gives the wheel rates {} directly",
                        WHEEL_RATE_KEYS.join(", ")
                    ),
                ));
            }
            let params = AxleParams {
                unsprung_mass_kg: unsprung,
                spring_rate_n_per_m: get("spring_rate_n_per_m", report)?,
                damping_n_s_per_m: get("damping_n_s_per_m", report)?,
                tyre_rate_n_per_m: tyre,
            };
            return Ok((params, None));
        }
        let coil = CoilOver {
            coil_spring_rate_n_per_m: get("coil_spring_rate_n_per_m", report)?,
            damper_rate_n_s_per_m: get("damper_rate_n_s_per_m", report)?,
        };
        // The design: the override, else the `design` key (relative to the
        // scenario's folder).
        let (design_file, key, value) = match override_design {
            Some(p) => (
                p.to_path_buf(),
                format!("--{axle_name}-design"),
                format!("{:?}", p.display().to_string()),
            ),
            None => {
                let t = holder("design").ok_or_else(|| {
                    self.missing(
                        &report.key("design"),
                        &format!("{}{where_}", axle_expected("design")),
                    )
                })?;
                let rel = self.string(
                    t.raw.design.as_ref(),
                    &t.key("design"),
                    axle_expected("design"),
                )?;
                (
                    self.path.parent().unwrap_or(Path::new("")).join(&rel),
                    t.key("design"),
                    format!("{rel:?}"),
                )
            }
        };
        let shown = design_file.display().to_string();
        let invalid = |expected: String| self.invalid(&key, value.clone(), &expected);
        let design = load_design(&design_file).map_err(|design_error| ScenarioError::Design {
            file: self.file.clone(),
            key: key.clone(),
            value: value.clone(),
            design_error: Box::new(design_error),
        })?;
        if check_axle && design.axle != axle {
            return Err(invalid(format!(
                "a {axle_name}-axle design: {shown} has axle = {:?}",
                design.axle.name()
            )));
        }
        let rates = coil_over_wheel_rates(&design, coil).map_err(|e| match e {
            CouplingError::NoSpring => invalid(format!(
                "a design with the coil-over's end points spring_lower and spring_upper: {shown} has no spring"
            )),
            other => invalid(format!("a design usable at its design position: {shown}: {other}")),
        })?;
        let params = AxleParams {
            unsprung_mass_kg: unsprung,
            spring_rate_n_per_m: rates.wheel_rate_n_per_m,
            damping_n_s_per_m: rates.wheel_damping_n_s_per_m,
            tyre_rate_n_per_m: tyre,
        };
        Ok((
            params,
            Some(AxleDesign {
                design_file,
                design_name: design.name.clone(),
                coil,
                rates,
            }),
        ))
    }

    /// A design option (`--front-design`) that this scenario cannot take.
    fn override_error(&self, option: &str, path: &Path, expected: &str) -> ScenarioError {
        self.invalid(
            option,
            format!("{:?}", path.display().to_string()),
            expected,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::scenario::raw::keys_of;

    #[test]
    fn every_axle_key_of_the_grammar_is_read() {
        let text = keys_of::<RawAxle>()
            .iter()
            .map(|k| match *k {
                "design" => format!("{k} = \"d.toml\""),
                _ => format!("{k} = 1.0"),
            })
            .collect::<Vec<_>>()
            .join("\n");
        let raw: RawAxle = toml::from_str(&text).unwrap();
        let table = AxleTable {
            raw: &raw,
            at: "vehicle".into(),
        };
        for k in keys_of::<RawAxle>() {
            assert!(table.written(k).is_some(), "{k}");
        }
        assert!(WHEEL_RATE_KEYS
            .iter()
            .chain(&DESIGN_KEYS)
            .all(|k| keys_of::<RawAxle>().contains(k)));
    }
}
