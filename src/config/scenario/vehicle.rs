//! The `[vehicle]` table: the body of the model, and each axle from its
//! own table or the keys `[vehicle]` gives both, its spring and damper as
//! wheel rates or as a design's coil-over (the coupling to the kinematics).

use std::path::Path;

use std::sync::Arc;

use crate::kinematics::{Axle, CornerTable, CornerTableError, Linkage};
use crate::simulate::{AxleDesign, DynamicsKind, ModelKind};
use crate::vehicle::coupling::{coil_over_wheel_rates, CoilOver, CouplingError};
use crate::vehicle::curve::{points_text, Curve};
use crate::vehicle::nonlinear::Stop;
use crate::vehicle::{
    AxleKeys, AxleParams, HalfCar, KeyName, QuarterCar, Vehicle, VehicleKeys, GRAVITY_M_S2,
};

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

/// A curve's own checks (`Curve::damper`, `Curve::stop`).
type CurveRule = fn(&str, &[(f64, f64)]) -> Result<Curve, crate::field::FieldError>;

/// The nonlinear corner's keys of a design-coupled axle (CONVENTIONS §7).
const CORNER_KEYS: [&str; 7] = [
    "damper_curve",
    "spring_free_length_mm",
    "bump_stop_length_mm",
    "bump_stop_curve",
    "rebound_stop_length_mm",
    "rebound_stop_curve",
    "travel_range_mm",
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
        "damper_curve" => "the damper's force against its velocity along the axis, [[velocity_m_s, force_n], ...] (+ compression) through [0, 0]",
        "spring_free_length_mm" => "the coil spring's free length > 0 in mm",
        "bump_stop_length_mm" => "the coil-over length (mm) at which the bump stop is met",
        "bump_stop_curve" => "the bump stop's force against its compression, [[compression_mm, force_n], ...] from [0, 0]",
        "rebound_stop_length_mm" => "the coil-over length (mm) at which the rebound stop is met",
        "rebound_stop_curve" => "the rebound stop's force against its extension, [[extension_mm, force_n], ...] from [0, 0]",
        "travel_range_mm" => "the tabulated travel [min, max] in mm, min < 0 < max, where the linkage assembles",
        _ => "the tyre vertical rate, > 0 in N/m",
    }
}

/// What a nonlinear corner's key `k` found on an axle given by wheel rates
/// expects; `why` says where the wheel rates come from.
fn corner_key_expected(k: &str, why: &str) -> String {
    format!(
        "no {k} on an axle given by wheel rates: the nonlinear corner's keys ({}) act through a design's coil-over (design, coil_spring_rate_n_per_m, and damper_rate_n_s_per_m or damper_curve); {why}",
        CORNER_KEYS.join(", ")
    )
}

/// How an axle's spring and damper are given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum RateKind {
    Wheel,
    Design,
}

/// An axle's keys as one table gives them: `[vehicle]` (inherited by both
/// axles) or `[vehicle.front]` / `[vehicle.rear]`.
pub(super) struct AxleTable<'a> {
    pub(super) raw: &'a RawAxle,
    /// The table's key path: `vehicle`, `vehicle.front`.
    pub(super) at: String,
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
            "spring_free_length_mm" => r.spring_free_length_mm.as_ref(),
            "bump_stop_length_mm" => r.bump_stop_length_mm.as_ref(),
            "rebound_stop_length_mm" => r.rebound_stop_length_mm.as_ref(),
            _ => None,
        }
    }

    /// The value the table gives for `k`, as written.
    fn written(&self, k: &str) -> Option<&toml::Value> {
        let r = self.raw;
        match k {
            "design" => r.design.as_ref().map(|w| &w.value),
            "damper_curve" => r.damper_curve.as_ref().map(|w| &w.value),
            "bump_stop_curve" => r.bump_stop_curve.as_ref().map(|w| &w.value),
            "rebound_stop_curve" => r.rebound_stop_curve.as_ref().map(|w| &w.value),
            "travel_range_mm" => r.travel_range_mm.as_ref().map(|w| &w.value),
            _ => self.number(k).map(|w| &w.value),
        }
    }

    /// The curve the table gives for `k` (`damper_curve`, ...), as points.
    fn curve(&self, k: &str) -> Option<&Written<Vec<[f64; 2]>>> {
        let r = self.raw;
        match k {
            "damper_curve" => r.damper_curve.as_ref(),
            "bump_stop_curve" => r.bump_stop_curve.as_ref(),
            "rebound_stop_curve" => r.rebound_stop_curve.as_ref(),
            _ => None,
        }
    }
}

/// The vehicle, its design-coupled axles (front, rear) and the keys its
/// values were read from.
pub(super) type VehicleRead = (Vehicle, Option<AxleDesign>, Option<AxleDesign>, VehicleKeys);

/// An axle as read: its wheel rates, its design if coupled, its keys.
type AxleRead = (AxleParams, Option<AxleDesign>, AxleKeys);

impl Source<'_> {
    /// The `[vehicle]` table of a `model` and the design-coupled axles.
    pub(super) fn vehicle(
        &self,
        value: &toml::Value,
        model: ModelKind,
        dynamics: DynamicsKind,
    ) -> Result<VehicleRead, ScenarioError> {
        match model {
            ModelKind::FullCar => self.full_vehicle(value, dynamics),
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
                let load = sprung_mass_kg * GRAVITY_M_S2;
                let (axle, design, axle_keys) =
                    self.axle(&shared, None, Axle::Front, false, load, dynamics)?;
                let vehicle = Vehicle::Quarter(QuarterCar {
                    sprung_mass_kg,
                    axle,
                });
                let mut keys = VehicleKeys::of(&vehicle);
                keys.axles = vec![axle_keys];
                Ok((vehicle, design, None, keys))
            }
            ModelKind::HalfCar => {
                let (body, shared): (RawHalfBody, RawAxle) = self.read_split(value, "vehicle")?;
                let shared = AxleTable {
                    raw: &shared,
                    at: "vehicle".into(),
                };
                self.rate_kind(&shared)?;
                let (m, a, b, inertia) = self.pitch_body(
                    &body.sprung_mass_kg,
                    &body.cg_to_front_axle_m,
                    &body.cg_to_rear_axle_m,
                    &body.pitch_inertia_kg_m2,
                    480.0,
                )?;
                let own =
                    |field: &Option<Written<RawAxle>>, at: &str| -> Result<_, ScenarioError> {
                        field
                            .as_ref()
                            .map(|w| self.read_table::<RawAxle>(&w.value, at))
                            .transpose()
                    };
                let front = own(&body.front, "vehicle.front")?;
                let rear = own(&body.rear, "vehicle.rear")?;
                let (front_axle, front_design, front_keys) = self.axle(
                    &shared,
                    AxleTable::of(&front, "vehicle.front").as_ref(),
                    Axle::Front,
                    true,
                    m * GRAVITY_M_S2 * b / (a + b),
                    dynamics,
                )?;
                let (rear_axle, rear_design, rear_keys) = self.axle(
                    &shared,
                    AxleTable::of(&rear, "vehicle.rear").as_ref(),
                    Axle::Rear,
                    true,
                    m * GRAVITY_M_S2 * a / (a + b),
                    dynamics,
                )?;
                let vehicle = Vehicle::Half(HalfCar {
                    sprung_mass_kg: m,
                    pitch_inertia_kg_m2: inertia,
                    cg_to_front_axle_m: a,
                    cg_to_rear_axle_m: b,
                    front: front_axle,
                    rear: rear_axle,
                });
                let mut keys = VehicleKeys::of(&vehicle);
                keys.axles = vec![front_keys, rear_keys];
                Ok((vehicle, front_design, rear_design, keys))
            }
        }
    }

    /// The kind of rate keys `t` gives, if any; both kinds in one table is
    /// an error.
    pub(super) fn rate_kind(&self, t: &AxleTable) -> Result<Option<RateKind>, ScenarioError> {
        let wheel = WHEEL_RATE_KEYS.iter().find(|k| t.written(k).is_some());
        let design = DESIGN_KEYS
            .iter()
            .chain(&CORNER_KEYS)
            .find_map(|k| t.written(k).map(|v| (k, v)));
        match (wheel, design) {
            // Only a nonlinear corner's key beside the wheel rates.
            (Some(w), Some((d, value))) if CORNER_KEYS.contains(d) => Err(self.invalid(
                &t.key(d),
                value.to_string(),
                &corner_key_expected(d, &format!("{} is given", t.key(w))),
            )),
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
    /// design of a design-coupled axle. `static_load_n` is the sprung load
    /// W the axle carries (for the geometric stiffness and the default free
    /// length); a nonlinear run tabulates the corner.
    pub(super) fn axle(
        &self,
        shared: &AxleTable,
        own: Option<&AxleTable>,
        axle: Axle,
        check_axle: bool,
        static_load_n: f64,
        dynamics: DynamicsKind,
    ) -> Result<AxleRead, ScenarioError> {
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
        let shared_kind = self.rate_kind(shared)?;
        // An axle table giving only a nonlinear corner's keys, on an axle
        // that takes [vehicle]'s wheel rates.
        if let (Some(t), Some(RateKind::Design), Some(RateKind::Wheel)) =
            (own, own_kind, shared_kind)
        {
            let design_given = DESIGN_KEYS.iter().any(|k| t.written(k).is_some());
            if let Some((k, value)) = CORNER_KEYS
                .iter()
                .find_map(|k| t.written(k).map(|v| (k, v)))
                .filter(|_| !design_given)
            {
                return Err(self.invalid(
                    &t.key(k),
                    value.to_string(),
                    &corner_key_expected(
                        k,
                        &format!(
                            "the {axle_name} axle takes the wheel rates of [vehicle] ({})",
                            WHEEL_RATE_KEYS.join(", ")
                        ),
                    ),
                ));
            }
        }
        let kind = match own_kind {
            Some(k) => Some(k),
            None => shared_kind,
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
        // The key a value was read from (as held, else where it is missing).
        let key_of = |k: &str| KeyName::plain(holder(k).unwrap_or(report).key(k));
        let written_key = |k: &str| {
            let t = holder(k).unwrap_or(report);
            match t.written(k) {
                Some(v) => KeyName::written(t.key(k), v.to_string()),
                None => KeyName::plain(t.key(k)),
            }
        };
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
            let keys = AxleKeys {
                unsprung_mass: key_of("unsprung_mass_kg"),
                spring: key_of("spring_rate_n_per_m"),
                damping: key_of("damping_n_s_per_m"),
                tyre: key_of("tyre_rate_n_per_m"),
            };
            return Ok((params, None, keys));
        }
        // The damper: a rate, or a curve (whose slope at rest is the rate).
        let damper_curve = match (holder("damper_rate_n_s_per_m"), holder("damper_curve")) {
            (Some(r), Some(c)) => {
                return Err(self.invalid(
                    &c.key("damper_curve"),
                    c.written("damper_curve")
                        .map(|v| v.to_string())
                        .unwrap_or_default(),
                    &format!(
                        "either damper_rate_n_s_per_m or damper_curve, not both: {} is also given",
                        r.key("damper_rate_n_s_per_m")
                    ),
                ))
            }
            (None, Some(c)) => Some(self.curve_of(c, "damper_curve", Curve::damper)?),
            _ => None,
        };
        let damper_rate = match &damper_curve {
            Some((curve, key)) => {
                let rate = curve.slope_at_zero();
                if !(rate.is_finite() && rate > 0.0) {
                    return Err(self.invalid(
                        key,
                        points_text(&curve.points()),
                        "a damper curve with a positive slope at rest (the linearized damper rate)",
                    ));
                }
                rate
            }
            None => get("damper_rate_n_s_per_m", report)?,
        };
        let coil = CoilOver {
            coil_spring_rate_n_per_m: get("coil_spring_rate_n_per_m", report)?,
            damper_rate_n_s_per_m: damper_rate,
        };
        let spring_free_length_mm = match holder("spring_free_length_mm") {
            Some(t) => Some(self.positive(
                t.number("spring_free_length_mm"),
                &t.key("spring_free_length_mm"),
                axle_expected("spring_free_length_mm"),
            )?),
            None => None,
        };
        let bump_stop = self.stop_of(&holder, "bump_stop")?;
        let rebound_stop = self.stop_of(&holder, "rebound_stop")?;
        let travel_range = match holder("travel_range_mm") {
            Some(t) => {
                let w = t.raw.travel_range_mm.as_ref().expect("held");
                let key = t.key("travel_range_mm");
                let range = w
                    .get()
                    .filter(|v| {
                        v.len() == 2 && v.iter().all(|x| x.is_finite()) && v[0] < 0.0 && v[1] > 0.0
                    })
                    .ok_or_else(|| {
                        self.invalid(&key, w.value.to_string(), axle_expected("travel_range_mm"))
                    })?;
                Some(((range[0], range[1]), key, w.value.to_string()))
            }
            None => None,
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
        let design =
            self.files
                .design(&design_file)
                .map_err(|design_error| ScenarioError::Design {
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
        let rates = coil_over_wheel_rates(&design, coil, static_load_n).map_err(|e| match e {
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
        // A nonlinear run tabulates the corner once, here.
        let table = match dynamics {
            DynamicsKind::Linear => None,
            DynamicsKind::Nonlinear => {
                let linkage = Linkage::new(&design).map_err(|e| {
                    invalid(format!(
                        "a design usable at its design position: {shown}: {e}"
                    ))
                })?;
                let table = CornerTable::tabulate(&linkage, travel_range.as_ref().map(|r| r.0))
                    .map_err(|e| match (&travel_range, e) {
                        (Some((_, key, value)), CornerTableError::Assembly { source, .. }) => self
                            .invalid(
                                key,
                                value.clone(),
                                &format!("a travel range over which {shown} assembles: {source}"),
                            ),
                        (_, other) => invalid(format!(
                            "a design whose corner can be tabulated: {shown}: {other}"
                        )),
                    })?;
                let (lo, hi) = table.coilover_length_range_mm();
                for (stop, key) in [
                    (&bump_stop, "bump_stop_length_mm"),
                    (&rebound_stop, "rebound_stop_length_mm"),
                ] {
                    if let Some((s, at)) = stop {
                        if !(lo..=hi).contains(&s.length_mm) {
                            let (t0, t1) = table.travel_range_mm();
                            return Err(self.invalid(
                                at,
                                s.length_mm.to_string(),
                                &format!(
                                    "a coil-over length within the table's {lo:.3}..{hi:.3} mm (travel {t0}..{t1} mm of {shown}); {key} is a length L, not a travel"
                                ),
                            ));
                        }
                    }
                }
                Some(Arc::new(table))
            }
        };
        let keys = AxleKeys {
            unsprung_mass: key_of("unsprung_mass_kg"),
            spring: written_key("coil_spring_rate_n_per_m"),
            damping: written_key(if damper_curve.is_some() {
                "damper_curve"
            } else {
                "damper_rate_n_s_per_m"
            }),
            tyre: key_of("tyre_rate_n_per_m"),
        };
        Ok((
            params,
            Some(AxleDesign {
                design_file,
                design_name: design.name.clone(),
                coil,
                rates,
                damper_curve: damper_curve.map(|(c, _)| c),
                spring_free_length_mm,
                bump_stop: bump_stop.map(|(s, _)| s),
                rebound_stop: rebound_stop.map(|(s, _)| s),
                table,
            }),
            keys,
        ))
    }

    /// The curve `k` of table `t`, checked by `make` (its key path too).
    fn curve_of(
        &self,
        t: &AxleTable,
        k: &str,
        make: CurveRule,
    ) -> Result<(Curve, String), ScenarioError> {
        let key = t.key(k);
        let w = t.curve(k).expect("the table gives the curve");
        let points: Vec<(f64, f64)> = w
            .get()
            .ok_or_else(|| self.invalid(&key, w.value.to_string(), axle_expected(k)))?
            .into_iter()
            .map(|[x, y]| (x, y))
            .collect();
        let curve = make(&key, &points).map_err(|e| self.field(e))?;
        Ok((curve, key))
    }

    /// The stop `which` (`bump_stop`, `rebound_stop`): its length and its
    /// curve, both or neither; with the length's key path.
    fn stop_of<'t>(
        &self,
        holder: &dyn Fn(&str) -> Option<&'t AxleTable<'t>>,
        which: &str,
    ) -> Result<Option<(Stop, String)>, ScenarioError> {
        let (lk, ck) = (format!("{which}_length_mm"), format!("{which}_curve"));
        match (holder(&lk), holder(&ck)) {
            (None, None) => Ok(None),
            (Some(t), None) => {
                Err(self.missing(&t.key(&ck), &format!("{} (with {lk})", axle_expected(&ck))))
            }
            (None, Some(t)) => {
                Err(self.missing(&t.key(&lk), &format!("{} (with {ck})", axle_expected(&lk))))
            }
            (Some(tl), Some(tc)) => {
                let length_mm = self.positive(tl.number(&lk), &tl.key(&lk), axle_expected(&lk))?;
                let (curve, _) = self.curve_of(tc, &ck, Curve::stop)?;
                Ok(Some((Stop { length_mm, curve }, tl.key(&lk))))
            }
        }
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
