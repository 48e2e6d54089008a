//! The ride CSV tables: summary.csv (one row per speed, with the design
//! columns of design-coupled axles) and frf.csv (one speed's FRF).
//!
//! summary.csv's columns, in order: the ride measures
//! ([`summary_header`]), the road ([`ROAD_COLUMNS`]), the designs
//! ([`design_columns`], coupled runs), then for a nonlinear run the
//! alignment and stop columns of each design-coupled axle, front then rear
//! ([`alignment_columns`]). Each group is appended, so a linear run's
//! table is unchanged and the nonlinear run of a scenario extends the
//! table of its linear run column for column. tyre_lift_off_fraction_*
//! keeps its place: the simulated fraction of time at zero tyre load in a
//! nonlinear run, the linear model's would-be lift-off in a linear one.
//! frf.csv appends the front alignment's gains ([`FRF_ALIGNMENT_COLUMNS`])
//! when the run has them (a nonlinear run with a coupled front axle).

use crate::kinematics::Axle;
use crate::report::table::{csv_field, Table};
use crate::simulate::result::CornerInRide;
use crate::simulate::{AxleDesign, DynamicsKind, ModelKind, RideSetup, SpeedResult};
use crate::vehicle::{AxleParams, Corner, Side, Vehicle};

use super::measures::{body_accel_rms, pitch_accel_rms, travel_rms, tyre_load_ratio};

/// Column names of summary.csv for a model.
pub fn summary_header(model: ModelKind) -> Vec<&'static str> {
    match model {
        ModelKind::FullCar => super::full_car::summary_header(),
        ModelKind::HalfCar => vec![
            "speed_kmh",
            "tau_s",
            "rms_body_accel_m_s2",
            "rms_pitch_accel_rad_s2",
            "rms_travel_front_m",
            "rms_travel_rear_m",
            "rms_tyre_load_over_static_front",
            "rms_tyre_load_over_static_rear",
            "wk_rms_body_accel_m_s2",
            "vdv_body_accel_m_s1_75",
            "comfort",
            "tyre_lift_off_fraction_front",
            "tyre_lift_off_fraction_rear",
            "crest_factor_body_accel",
            "mtvv_body_accel_m_s2",
        ],
        ModelKind::QuarterCar => vec![
            "speed_kmh",
            "rms_body_accel_m_s2",
            "rms_travel_front_m",
            "rms_tyre_load_over_static_front",
            "wk_rms_body_accel_m_s2",
            "vdv_body_accel_m_s1_75",
            "comfort",
            "tyre_lift_off_fraction_front",
            "crest_factor_body_accel",
            "mtvv_body_accel_m_s2",
        ],
    }
}

/// A measure for CSV: empty when the model has none.
fn num(v: Option<f64>) -> String {
    v.map(csv_field).unwrap_or_default()
}

/// summary.csv fields of one speed, in [`summary_header`] order.
pub fn summary_row(model: ModelKind, r: &SpeedResult) -> Vec<String> {
    if model == ModelKind::FullCar {
        return super::full_car::summary_row(r);
    }
    let mut row = vec![csv_field(r.speed_kmh)];
    match model {
        ModelKind::FullCar => {}
        ModelKind::HalfCar => {
            row.push(num(r.delay_s));
            row.push(num(body_accel_rms(r)));
            row.push(num(pitch_accel_rms(r)));
            row.push(num(travel_rms(r, Axle::Front)));
            row.push(num(travel_rms(r, Axle::Rear)));
            row.push(num(tyre_load_ratio(r, Axle::Front)));
            row.push(num(tyre_load_ratio(r, Axle::Rear)));
        }
        ModelKind::QuarterCar => {
            row.push(num(body_accel_rms(r)));
            row.push(num(travel_rms(r, Axle::Front)));
            row.push(num(tyre_load_ratio(r, Axle::Front)));
        }
    }
    row.push(num(r.wk_rms_m_s2));
    row.push(num(r.vdv_m_s1_75));
    row.push(r.comfort.to_string());
    row.extend(r.tyre_lift_off_fraction.iter().map(|f| csv_field(*f)));
    // ISO 2631-1 §6.3: the shock measures beside the rms.
    row.push(num(r.crest_factor));
    row.push(num(r.mtvv_m_s2));
    row
}

/// Columns appended to summary.csv when a design gives an axle's wheel
/// rates: per axle (half car: front then rear; quarter car: front) the
/// design file (empty when the axle gives its wheel rates directly), the
/// wheel rate and the wheel damping used. None when no axle is coupled.
pub fn design_columns(scenario: &RideSetup) -> Vec<&'static str> {
    if scenario.front_design.is_none() && scenario.rear_design.is_none() {
        return Vec::new();
    }
    let mut cols = vec![
        "front_design",
        "front_wheel_rate_n_per_m",
        "front_wheel_damping_n_s_per_m",
    ];
    // Both axles of the half and the full car (a full car's wheel rates
    // are per wheel).
    if scenario.model != ModelKind::QuarterCar {
        cols.extend([
            "rear_design",
            "rear_wheel_rate_n_per_m",
            "rear_wheel_damping_n_s_per_m",
        ]);
    }
    cols
}

/// Each axle's wheel rates and, when coupled, its design (front first).
pub fn axles(scenario: &RideSetup) -> Vec<(&AxleParams, &Option<AxleDesign>)> {
    match &scenario.vehicle {
        Vehicle::Half(h) => vec![
            (&h.front, &scenario.front_design),
            (&h.rear, &scenario.rear_design),
        ],
        Vehicle::Quarter(q) => vec![(&q.axle, &scenario.front_design)],
        Vehicle::Full(f) => vec![
            (&f.front.wheel, &scenario.front_design),
            (&f.rear.wheel, &scenario.rear_design),
        ],
    }
}

/// The [`design_columns`] fields (the same on every row).
pub fn design_fields(scenario: &RideSetup) -> Vec<String> {
    if design_columns(scenario).is_empty() {
        return Vec::new();
    }
    let mut fields = Vec::new();
    for (axle, design) in axles(scenario) {
        fields.push(
            design
                .as_ref()
                .map(|d| d.design_file.display().to_string())
                .unwrap_or_default(),
        );
        fields.push(csv_field(axle.spring_rate_n_per_m));
        fields.push(csv_field(axle.damping_n_s_per_m));
    }
    fields
}

/// summary.csv: one row per speed, the [`ROAD_COLUMNS`] appended, then
/// the design columns (those of a design-coupled axle only, so that a
/// coupled run's table extends an uncoupled one's), then a nonlinear run's
/// [`alignment_columns`] (last, so that it extends its linear run's).
pub fn summary_table(scenario: &RideSetup, results: &[&SpeedResult]) -> Table {
    let mut header = summary_header(scenario.model);
    header.extend(ROAD_COLUMNS);
    header.extend(design_columns(scenario));
    let alignment = alignment_wheels(scenario);
    for &(axle, side) in &alignment {
        header.extend(alignment_columns_of_wheel(axle, side));
    }
    let mut t = Table::new(&header);
    let design = design_fields(scenario);
    t.rows = results
        .iter()
        .map(|r| {
            let mut row = summary_row(scenario.model, r);
            row.extend(road_fields(scenario, r.speed_kmh));
            row.extend(design.iter().cloned());
            for &(axle, side) in &alignment {
                row.extend(alignment_fields(r, axle, side));
            }
            row
        })
        .collect();
    t
}

/// The front axle's [`alignment_columns`]: the rms (about the static
/// position) and max |.| of the camber and toe change, the stop contact,
/// then the means from static of the travel, camber and toe (the rms about
/// static holds them: the rms about the mean is sqrt(rms^2 - mean^2)).
pub const ALIGNMENT_COLUMNS_FRONT: [&str; 9] = [
    "rms_camber_change_front_deg",
    "rms_toe_change_front_deg",
    "max_abs_camber_change_front_deg",
    "max_abs_toe_change_front_deg",
    "bump_stop_contact_fraction_front",
    "rebound_stop_contact_fraction_front",
    "mean_travel_front_m",
    "mean_camber_change_front_deg",
    "mean_toe_change_front_deg",
];

/// The rear axle's [`alignment_columns`].
pub const ALIGNMENT_COLUMNS_REAR: [&str; 9] = [
    "rms_camber_change_rear_deg",
    "rms_toe_change_rear_deg",
    "max_abs_camber_change_rear_deg",
    "max_abs_toe_change_rear_deg",
    "bump_stop_contact_fraction_rear",
    "rebound_stop_contact_fraction_rear",
    "mean_travel_rear_m",
    "mean_camber_change_rear_deg",
    "mean_toe_change_rear_deg",
];

/// The nine alignment and stop columns of one axle.
pub fn alignment_columns_of(axle: Axle) -> [&'static str; 9] {
    match axle {
        Axle::Front => ALIGNMENT_COLUMNS_FRONT,
        Axle::Rear => ALIGNMENT_COLUMNS_REAR,
    }
}

/// The full car's [`alignment_columns_of_wheel`], per corner (FL, FR,
/// RL, RR).
const ALIGNMENT_COLUMNS_CORNERS: [[&str; 9]; 4] = {
    macro_rules! corner {
        ($c:literal) => {
            [
                concat!("rms_camber_change_", $c, "_deg"),
                concat!("rms_toe_change_", $c, "_deg"),
                concat!("max_abs_camber_change_", $c, "_deg"),
                concat!("max_abs_toe_change_", $c, "_deg"),
                concat!("bump_stop_contact_fraction_", $c),
                concat!("rebound_stop_contact_fraction_", $c),
                concat!("mean_travel_", $c, "_m"),
                concat!("mean_camber_change_", $c, "_deg"),
                concat!("mean_toe_change_", $c, "_deg"),
            ]
        };
    }
    [
        corner!("front_left"),
        corner!("front_right"),
        corner!("rear_left"),
        corner!("rear_right"),
    ]
};

/// The nine alignment, stop and mean columns of one wheel: its axle's
/// (quarter and half car) or its corner's (full car:
/// `rms_camber_change_front_left_deg`).
pub fn alignment_columns_of_wheel(axle: Axle, side: Option<Side>) -> [&'static str; 9] {
    match side {
        Some(side) => ALIGNMENT_COLUMNS_CORNERS[Corner { axle, side }.index()],
        None => alignment_columns_of(axle),
    }
}

/// The design-coupled wheels of a nonlinear run, in the model's order:
/// the axles (quarter and half car) or both corners of each coupled axle
/// (full car); none for a linear run.
pub fn alignment_wheels(scenario: &RideSetup) -> Vec<(Axle, Option<Side>)> {
    let axles = alignment_axles(scenario);
    match scenario.model {
        ModelKind::FullCar => Corner::ALL
            .iter()
            .filter(|c| axles.contains(&c.axle))
            .map(|c| (c.axle, Some(c.side)))
            .collect(),
        _ => axles.into_iter().map(|a| (a, None)).collect(),
    }
}

/// The design-coupled axles of a nonlinear run, front first (the quarter
/// car's one corner is the front); none for a linear run.
pub fn alignment_axles(scenario: &RideSetup) -> Vec<Axle> {
    if scenario.dynamics != DynamicsKind::Nonlinear {
        return Vec::new();
    }
    super::measures::axles_of(scenario.model)
        .iter()
        .copied()
        .filter(|a| scenario.axle_design(*a).is_some())
        .collect()
}

/// Columns appended to summary.csv by a nonlinear run: per design-coupled
/// axle (front, then rear) the rms and max |.| of the camber and toe
/// change about the static value (deg), the fractions of the time steps
/// in contact with the bump and the rebound stop, and the means from
/// static of the travel (m), camber and toe (deg). None for a linear run.
pub fn alignment_columns(scenario: &RideSetup) -> Vec<&'static str> {
    alignment_wheels(scenario)
        .into_iter()
        .flat_map(|(axle, side)| alignment_columns_of_wheel(axle, side))
        .collect()
}

/// The [`alignment_columns_of_wheel`] fields of the wheel on `axle` and
/// `side` (`None`: the axle's one wheel of the quarter and half car;
/// empty without its corner).
pub fn alignment_fields(r: &SpeedResult, axle: Axle, side: Option<Side>) -> Vec<String> {
    let corner = r.corners.iter().find(|c| c.axle == axle && c.side == side);
    let values = corner.map(|c: &CornerInRide| {
        [
            c.rms_camber_change_deg,
            c.rms_toe_change_deg,
            c.max_abs_camber_change_deg,
            c.max_abs_toe_change_deg,
            c.bump_stop_contact_fraction,
            c.rebound_stop_contact_fraction,
            super::measures::travel_mean_of_wheel(r, axle, side).unwrap_or(f64::NAN),
            c.mean_camber_change_deg,
            c.mean_toe_change_deg,
        ]
    });
    (0..9)
        .map(|i| values.map(|v| csv_field(v[i])).unwrap_or_default())
        .collect()
}

/// The columns of summary.csv after the ride measures: the IRI (m/km) and the fitted ISO
/// 8608 class of the road the front wheel drove over the run
/// (CONVENTIONS §8).
pub const ROAD_COLUMNS: [&str; 2] = ["iri_front_m_per_km", "iso8608_class_front"];

/// Front-track samples at most taken for [`road_fields`] (100 km at 1 cm).
pub const MAX_ROAD_SAMPLES: f64 = 1e7;

/// The [`ROAD_COLUMNS`] fields of one speed: the front wheel's road over
/// the run (0 to v T, the very samples the run read, [`RoadSpec::front_track`],
/// at most the first [`MAX_ROAD_SAMPLES`]); the class only for a random or
/// measured road (a bump, step or sine has no ISO 8608 class: empty);
/// each empty where the run is too short for the measure (IRI: more than
/// its 0.25 m base; class: 64 samples).
///
/// [`RoadSpec::front_track`]: crate::road::RoadSpec::front_track
pub fn road_fields(scenario: &RideSetup, speed_kmh: f64) -> [String; 2] {
    let dx = scenario.road_spacing_m;
    let v = crate::simulate::speed_m_s(speed_kmh);
    let distance_m = (v * scenario.duration_s).min(MAX_ROAD_SAMPLES * dx);
    let wheelbase_m = scenario.vehicle.wheelbase_m().unwrap_or(0.0);
    let Ok(z) = scenario
        .road
        .front_track(v, dx, scenario.seed, wheelbase_m, distance_m)
    else {
        return Default::default();
    };
    let iri = crate::analysis::roughness::iri(&z, dx)
        .map(|i| csv_field(i.iri_m_per_km))
        .unwrap_or_default();
    let class = if scenario.road.is_random_or_measured() {
        crate::analysis::roughness::fit_iso8608(&z, dx)
            .map(|f| f.class.to_string())
            .unwrap_or_default()
    } else {
        String::new()
    };
    [iri, class]
}

/// Header of frf.csv.
pub const FRF_HEADER: [&str; 6] = [
    "frequency_hz",
    "body_accel_gain_1_s2",
    "body_accel_gain_analytic_1_s2",
    "travel_front_gain_m_per_m",
    "travel_front_gain_analytic_m_per_m",
    "coherence",
];

/// Columns appended to frf.csv when the run has the front alignment's
/// FRF (deg per m of front road input): Welch H1 and the linearized
/// analytic gain |d(angle)/ds| |H_travel| at the design position.
pub const FRF_ALIGNMENT_COLUMNS: [&str; 4] = [
    "toe_front_gain_deg_per_m",
    "toe_front_gain_analytic_deg_per_m",
    "camber_front_gain_deg_per_m",
    "camber_front_gain_analytic_deg_per_m",
];

/// frf.csv of one speed: the Welch H1 and analytic gains and the
/// coherence, and the [`FRF_ALIGNMENT_COLUMNS`] when every row has them.
pub fn frf_table(r: &SpeedResult) -> Table {
    if !r.track_frf.is_empty() {
        return super::full_car::frf_table(r);
    }
    let alignment = !r.frf.is_empty() && r.frf.iter().all(|f| f.alignment.is_some());
    let mut header = FRF_HEADER.to_vec();
    if alignment {
        header.extend(FRF_ALIGNMENT_COLUMNS);
    }
    let mut t = Table::new(&header);
    t.rows = r
        .frf
        .iter()
        .map(|f| {
            let mut row: Vec<String> = [
                f.frequency_hz,
                f.body_accel_gain,
                f.body_accel_gain_analytic,
                f.travel_front_gain,
                f.travel_front_gain_analytic,
                f.coherence,
            ]
            .into_iter()
            .map(csv_field)
            .collect();
            if let (true, Some(a)) = (alignment, f.alignment) {
                row.extend(
                    [
                        a.toe_front_gain,
                        a.toe_front_gain_analytic,
                        a.camber_front_gain,
                        a.camber_front_gain_analytic,
                    ]
                    .map(csv_field),
                );
            }
            row
        })
        .collect();
    t
}
