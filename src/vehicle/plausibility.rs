//! Physical plausibility of a ride model's numbers: values each within
//! [`super::PARAMETER_RANGE_SI`] that together describe no road vehicle
//! (a spring rate in N/mm under an N/m key, a mass in t, a length in mm).
//! Each rule looks at what the numbers mean (a mass an axle carries, a
//! static sag, a natural frequency, a mass ratio, a dynamic index) and
//! names the key the slip most likely sits in, with its value as the file
//! wrote it ([`VehicleKeys`]).
//!
//! Two tiers: outside the *possible* range the value is refused (the model
//! would run, but its numbers could not describe a vehicle: a body
//! frequency of 0.04 Hz is a spring compressed 150 m by its load); outside
//! the *usual* range it is a warning (a race car's 5 Hz body, a truck's
//! dynamic index of 1.4 are real). The ranges are [`Range`]s below.
//!
//! The rules are per axle ([`check_axle`]: the sprung mass it carries, its
//! unsprung mass, spring, damper and tyre) and per body ([`check_body`]:
//! wheelbase, load split, pitch inertia), so a model with more axles or
//! wheels calls the same functions once per axle or wheel.
//!
//! Per axle, with m_s the sprung mass the axle carries (the quarter car's
//! corner mass; the half car's M b/(a+b) front, M a/(a+b) rear), k_s, c_s
//! the spring and damper wheel rates, k_t the tyre rate, m_u the unsprung
//! mass (Gillespie, *Fundamentals of Vehicle Dynamics*, ch. 5-6):
//! - body (ride) frequency f_s = sqrt(k_r / m_s) / 2 pi with the ride rate
//!   k_r = k_s k_t / (k_s + k_t); its static sag m_s g / k_s;
//! - wheel-hop frequency f_u = sqrt((k_s + k_t) / m_u) / 2 pi;
//! - mass ratio m_u / m_s; damping ratio c_s / (2 sqrt(k_s m_s)).

use crate::field::{significant, FieldError};

use super::{AxleParams, HalfCar, QuarterCar, Vehicle, GRAVITY_M_S2};

/// A quantity's possible and usual ranges: refused outside `possible`,
/// warned about outside `usual`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub possible: (f64, f64),
    pub usual: (f64, f64),
}

/// The sprung mass one axle carries (kg): from a 5 kg test-rig corner to a
/// 50 t axle group; usually a 50 kg microcar corner to a 20 t truck axle.
pub const SPRUNG_MASS_PER_AXLE_KG: Range = Range {
    possible: (5.0, 5e4),
    usual: (50.0, 2e4),
};
/// A half car's body mass (kg).
pub const BODY_MASS_KG: Range = Range {
    possible: (10.0, 1e5),
    usual: (100.0, 4e4),
};
/// An axle's unsprung mass (kg).
pub const UNSPRUNG_MASS_KG: Range = Range {
    possible: (0.5, 5000.0),
    usual: (5.0, 1500.0),
};
/// Unsprung over sprung mass per axle: passenger cars 0.1-0.2.
pub const MASS_RATIO: Range = Range {
    possible: (1e-3, 2.0),
    usual: (0.03, 0.5),
};
/// Wheelbase a + b (m).
pub const WHEELBASE_M: Range = Range {
    possible: (0.5, 30.0),
    usual: (1.0, 10.0),
};
/// The share of the body one axle carries (b/(a+b) front, a/(a+b) rear).
pub const AXLE_LOAD_SHARE: Range = Range {
    possible: (0.02, 0.98),
    usual: (0.2, 0.8),
};
/// Dynamic index I_y / (M a b): passenger cars 0.8-1.2.
pub const DYNAMIC_INDEX: Range = Range {
    possible: (0.1, 10.0),
    usual: (0.5, 1.5),
};
/// Body (ride) frequency per axle (Hz): cars 1-1.5, race cars up to ~5.
pub const BODY_FREQUENCY_HZ: Range = Range {
    possible: (0.3, 30.0),
    usual: (0.5, 5.0),
};
/// Wheel-hop frequency (Hz): cars 10-15.
pub const WHEEL_HOP_FREQUENCY_HZ: Range = Range {
    possible: (0.3, 30.0),
    usual: (5.0, 25.0),
};
/// Damping ratio of the body on the spring: cars 0.2-0.4. Never refused
/// (a model may leave the damper out), only warned about.
pub const DAMPING_RATIO: Range = Range {
    possible: (0.0, f64::INFINITY),
    usual: (0.05, 1.5),
};

/// How a scenario names one value: its key path and, where the file gives
/// the value in another form (a coil-over's own rate behind a wheel rate),
/// the value as written.
#[derive(Debug, Clone, PartialEq)]
pub struct KeyName {
    pub key: String,
    pub written: Option<String>,
}

impl KeyName {
    /// A key whose value is the model's own.
    pub fn plain(key: impl Into<String>) -> Self {
        KeyName {
            key: key.into(),
            written: None,
        }
    }

    /// A key whose file value `written` differs from the model's value.
    pub fn written(key: impl Into<String>, written: impl Into<String>) -> Self {
        KeyName {
            key: key.into(),
            written: Some(written.into()),
        }
    }

    fn error(&self, model_value: f64, expected: String) -> FieldError {
        let value = self
            .written
            .clone()
            .unwrap_or_else(|| model_value.to_string());
        FieldError::new(&self.key, value, expected)
    }
}

/// The keys of one axle's values.
#[derive(Debug, Clone, PartialEq)]
pub struct AxleKeys {
    pub unsprung_mass: KeyName,
    /// The spring wheel rate's key (a design-coupled axle: the coil rate).
    pub spring: KeyName,
    /// The damper wheel rate's key (a design-coupled axle: the damper's).
    pub damping: KeyName,
    pub tyre: KeyName,
}

impl AxleKeys {
    /// The wheel-rate keys below the table `at` (`vehicle`, `vehicle.front`).
    pub fn wheel_rates(at: &str) -> Self {
        let k = |name: &str| KeyName::plain(format!("{at}.{name}"));
        AxleKeys {
            unsprung_mass: k("unsprung_mass_kg"),
            spring: k("spring_rate_n_per_m"),
            damping: k("damping_n_s_per_m"),
            tyre: k("tyre_rate_n_per_m"),
        }
    }
}

/// The keys of a vehicle's values, as its scenario gives them: the body's,
/// then each axle's, front first (as [`Vehicle::static_sprung_loads_n`]).
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleKeys {
    pub sprung_mass: KeyName,
    pub pitch_inertia: KeyName,
    pub cg_to_front_axle: KeyName,
    pub cg_to_rear_axle: KeyName,
    pub axles: Vec<AxleKeys>,
}

impl VehicleKeys {
    /// The keys a scenario of `vehicle`'s model uses when each axle has its
    /// own table of wheel rates (`vehicle.front.spring_rate_n_per_m`; the
    /// quarter car's in `vehicle`).
    pub fn of(vehicle: &Vehicle) -> Self {
        let axles = match vehicle {
            Vehicle::Quarter(_) => vec![AxleKeys::wheel_rates("vehicle")],
            Vehicle::Half(_) | Vehicle::Full(_) => vec![
                AxleKeys::wheel_rates("vehicle.front"),
                AxleKeys::wheel_rates("vehicle.rear"),
            ],
        };
        VehicleKeys {
            sprung_mass: KeyName::plain("vehicle.sprung_mass_kg"),
            pitch_inertia: KeyName::plain("vehicle.pitch_inertia_kg_m2"),
            cg_to_front_axle: KeyName::plain("vehicle.cg_to_front_axle_m"),
            cg_to_rear_axle: KeyName::plain("vehicle.cg_to_rear_axle_m"),
            axles,
        }
    }
}

/// What the rules found short of a refusal: each a value with what is
/// usual (printed as `warning: ...`).
pub type Warnings = Vec<FieldError>;

/// What one rule judges: the quantity as named in messages (`a body
/// frequency on the front axle`), its unit, and what was found (the value
/// and how it follows from the file's numbers).
struct Quantity<'a> {
    what: String,
    unit: &'a str,
    found: String,
}

/// Checks `value` against `range`: `Err` outside the possible range,
/// a warning outside the usual one, both naming `key` (showing
/// `model_value` unless the key's value is written otherwise). `hint` is a
/// likely slip, given with a refusal.
fn judge(
    key: &KeyName,
    model_value: f64,
    value: f64,
    range: &Range,
    q: Quantity,
    hint: &str,
    warnings: &mut Warnings,
) -> Result<(), FieldError> {
    let within = |(lo, hi): (f64, f64)| value >= lo && value <= hi;
    let bounds = |(lo, hi): (f64, f64)| {
        let unit = if q.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", q.unit)
        };
        if hi.is_infinite() {
            format!("at least {}{unit}", significant(lo))
        } else {
            format!("{} to {}{unit}", significant(lo), significant(hi))
        }
    };
    if !within(range.possible) {
        let hint = if hint.is_empty() {
            String::new()
        } else {
            format!("; {hint}")
        };
        return Err(key.error(
            model_value,
            format!(
                "{} of {} (possible for a road vehicle): {}{hint}",
                q.what,
                bounds(range.possible),
                q.found
            ),
        ));
    }
    if !within(range.usual) {
        warnings.push(key.error(
            model_value,
            format!(
                "{} of {} as usual: {} (is it meant?)",
                q.what,
                bounds(range.usual),
                q.found
            ),
        ));
    }
    Ok(())
}

/// A slip of a factor 1000 that would bring `value` into `range`: `small`
/// if multiplying by 1000 does, `large` if dividing does, else "".
fn thousand_hint(value: f64, range: &Range, small: &str, large: &str) -> String {
    let (lo, hi) = range.possible;
    if (lo..=hi).contains(&(value * 1e3)) {
        small.to_string()
    } else if (lo..=hi).contains(&(value / 1e3)) {
        large.to_string()
    } else {
        String::new()
    }
}

/// The body of a half car: its mass, wheelbase, load split and pitch
/// inertia (dynamic index I_y / (M a b)).
pub fn check_body(
    car: &HalfCar,
    keys: &VehicleKeys,
    warnings: &mut Warnings,
) -> Result<(), FieldError> {
    let m = car.sprung_mass_kg;
    judge(
        &keys.sprung_mass,
        m,
        m,
        &BODY_MASS_KG,
        Quantity {
            what: "a body mass".into(),
            unit: "kg",
            found: format!("{} kg", significant(m)),
        },
        &thousand_hint(
            m,
            &BODY_MASS_KG,
            "a mass in t? kg is asked",
            "a mass in g? kg is asked",
        ),
        warnings,
    )?;
    let (a, b) = (car.cg_to_front_axle_m, car.cg_to_rear_axle_m);
    let l = a + b;
    // The longer of a and b carries a too long wheelbase, the shorter a
    // too short one.
    let front = (&keys.cg_to_front_axle, a);
    let rear = (&keys.cg_to_rear_axle, b);
    let (longer, shorter) = if a >= b { (front, rear) } else { (rear, front) };
    let (key, value) = if l > WHEELBASE_M.usual.1 {
        longer
    } else {
        shorter
    };
    judge(
        key,
        value,
        l,
        &WHEELBASE_M,
        Quantity {
            what: "a wheelbase a + b".into(),
            unit: "m",
            found: format!("{} m", significant(l)),
        },
        &thousand_hint(l, &WHEELBASE_M, "", "a length in mm? m is asked"),
        warnings,
    )?;
    // The axle nearer the CG carries more: a CG on an axle leaves the
    // other with nothing. The nearer axle's distance is the suspect.
    let (share, key, value) = if a <= b {
        (a / l, &keys.cg_to_front_axle, a)
    } else {
        (b / l, &keys.cg_to_rear_axle, b)
    };
    judge(
        key,
        value,
        share,
        &AXLE_LOAD_SHARE,
        Quantity {
            what: "a share of the body on each axle".into(),
            unit: "",
            found: format!(
                "the CG {} m from one axle, {} of the wheelbase, leaves that share to the other",
                significant(value),
                significant(share)
            ),
        },
        "",
        warnings,
    )?;
    let index = car.pitch_inertia_kg_m2 / car.unit_dynamic_index_inertia_kg_m2();
    judge(
        &keys.pitch_inertia,
        car.pitch_inertia_kg_m2,
        index,
        &DYNAMIC_INDEX,
        Quantity {
            what: "a dynamic index I_y / (M a b)".into(),
            unit: "",
            found: format!(
                "{} (M a b = {} kg m^2)",
                significant(index),
                significant(car.unit_dynamic_index_inertia_kg_m2())
            ),
        },
        "",
        warnings,
    )
}

/// One axle carrying `sprung_mass_kg` of the body (`body_key` names where
/// that mass comes from): masses, mass ratio, body and wheel-hop
/// frequencies (with the static sag), damping ratio. `name` is the axle's
/// name in messages (`front`).
pub fn check_axle(
    axle: &AxleParams,
    sprung_mass_kg: f64,
    name: &str,
    body_key: &KeyName,
    body_value: f64,
    keys: &AxleKeys,
    warnings: &mut Warnings,
) -> Result<(), FieldError> {
    let ms = sprung_mass_kg;
    let AxleParams {
        unsprung_mass_kg: mu,
        spring_rate_n_per_m: ks,
        damping_n_s_per_m: cs,
        tyre_rate_n_per_m: kt,
    } = *axle;
    judge(
        body_key,
        body_value,
        ms,
        &SPRUNG_MASS_PER_AXLE_KG,
        Quantity {
            what: format!("a sprung mass on the {name} axle"),
            unit: "kg",
            found: format!("{} kg", significant(ms)),
        },
        &thousand_hint(
            ms,
            &SPRUNG_MASS_PER_AXLE_KG,
            "a mass in t? kg is asked",
            "a mass in g? kg is asked",
        ),
        warnings,
    )?;
    judge(
        &keys.unsprung_mass,
        mu,
        mu,
        &UNSPRUNG_MASS_KG,
        Quantity {
            what: format!("an unsprung mass on the {name} axle"),
            unit: "kg",
            found: format!("{} kg", significant(mu)),
        },
        &thousand_hint(
            mu,
            &UNSPRUNG_MASS_KG,
            "a mass in t? kg is asked",
            "a mass in g? kg is asked",
        ),
        warnings,
    )?;
    judge(
        &keys.unsprung_mass,
        mu,
        mu / ms,
        &MASS_RATIO,
        Quantity {
            what: format!("an unsprung over sprung mass ratio on the {name} axle"),
            unit: "",
            found: format!(
                "{} kg over {} kg, {}",
                significant(mu),
                significant(ms),
                significant(mu / ms)
            ),
        },
        "",
        warnings,
    )?;
    let two_pi = 2.0 * std::f64::consts::PI;
    let ride_rate = ks * kt / (ks + kt);
    let f_body = (ride_rate / ms).sqrt() / two_pi;
    let sag_m = ms * GRAVITY_M_S2 / ks;
    // The softer of spring and tyre sets the ride rate.
    let (soft_key, soft_value, soft_name) = if ks <= kt {
        (&keys.spring, ks, "spring")
    } else {
        (&keys.tyre, kt, "tyre")
    };
    // A rate 1000 times too small (N/mm written as N/m) whose corrected
    // value would give a possible body frequency.
    let other = ks + kt - soft_value;
    let corrected = soft_value * 1e3 * other / (soft_value * 1e3 + other);
    let corrected_hz = (corrected / ms).sqrt() / two_pi;
    let (lo, hi) = BODY_FREQUENCY_HZ.possible;
    let rate_hint = if f_body < lo && (lo..=hi).contains(&corrected_hz) {
        "a rate in N/mm? N/m is asked"
    } else {
        ""
    };
    judge(
        soft_key,
        soft_value,
        f_body,
        &BODY_FREQUENCY_HZ,
        Quantity {
            what: format!("a body frequency on the {name} axle"),
            unit: "Hz",
            found: format!(
                "{} kg on a ride rate of {} N/m give {} Hz and a static sag of {} m (the {soft_name}, {} N/m, is the softer of spring and tyre)",
                significant(ms),
                significant(ride_rate),
                significant(f_body),
                significant(sag_m),
                significant(soft_value)
            ),
        },
        rate_hint,
        warnings,
    )?;
    let f_hop = ((ks + kt) / mu).sqrt() / two_pi;
    // The stiffer of spring and tyre sets the hop rate.
    let (stiff_key, stiff_value) = if ks >= kt {
        (&keys.spring, ks)
    } else {
        (&keys.tyre, kt)
    };
    judge(
        stiff_key,
        stiff_value,
        f_hop,
        &WHEEL_HOP_FREQUENCY_HZ,
        Quantity {
            what: format!("a wheel-hop frequency on the {name} axle"),
            unit: "Hz",
            found: format!(
                "{} kg on spring plus tyre, {} N/m, give {} Hz",
                significant(mu),
                significant(ks + kt),
                significant(f_hop)
            ),
        },
        "",
        warnings,
    )?;
    let zeta = cs / (2.0 * (ks * ms).sqrt());
    judge(
        &keys.damping,
        cs,
        zeta,
        &DAMPING_RATIO,
        Quantity {
            what: format!("a damping ratio on the {name} axle"),
            unit: "",
            found: format!(
                "{} N s/m on {} kg and {} N/m give {}",
                significant(cs),
                significant(ms),
                significant(ks),
                significant(zeta)
            ),
        },
        "",
        warnings,
    )
}

/// The quarter car: its corner ([`check_axle`]).
fn check_quarter(q: &QuarterCar, keys: &VehicleKeys) -> Result<Warnings, FieldError> {
    let mut warnings = Warnings::new();
    let axle_keys = keys
        .axles
        .first()
        .cloned()
        .unwrap_or_else(|| AxleKeys::wheel_rates("vehicle"));
    check_axle(
        &q.axle,
        q.sprung_mass_kg,
        "front",
        &keys.sprung_mass,
        q.sprung_mass_kg,
        &axle_keys,
        &mut warnings,
    )?;
    Ok(warnings)
}

/// The half car: its body ([`check_body`]), then each axle.
fn check_half(h: &HalfCar, keys: &VehicleKeys) -> Result<Warnings, FieldError> {
    let mut warnings = Warnings::new();
    check_body(h, keys, &mut warnings)?;
    let l = h.wheelbase_m();
    let shares = [h.cg_to_rear_axle_m / l, h.cg_to_front_axle_m / l];
    let defaults = VehicleKeys::of(&Vehicle::Half(*h)).axles;
    for (i, (axle, name)) in [(&h.front, "front"), (&h.rear, "rear")]
        .into_iter()
        .enumerate()
    {
        let axle_keys = keys.axles.get(i).unwrap_or(&defaults[i]);
        check_axle(
            axle,
            h.sprung_mass_kg * shares[i],
            name,
            &keys.sprung_mass,
            h.sprung_mass_kg,
            axle_keys,
            &mut warnings,
        )?;
    }
    Ok(warnings)
}

impl Vehicle {
    /// The plausibility rules of this module: `Err` names the first value
    /// no road vehicle has (by `keys`), `Ok` the unusual ones.
    pub fn check_plausible(&self, keys: &VehicleKeys) -> Result<Warnings, FieldError> {
        match self {
            Vehicle::Quarter(q) => check_quarter(q, keys),
            Vehicle::Half(h) => check_half(h, keys),
            // Its pitch-plane half (M/2, I_y/2, one wheel per axle) carries
            // the same corner loads, frequencies and mass ratios; the
            // roll-plane values (track, bars, I_x) are checked where read.
            Vehicle::Full(c) => check_half(
                &HalfCar {
                    sprung_mass_kg: 0.5 * c.sprung_mass_kg,
                    pitch_inertia_kg_m2: 0.5 * c.pitch_inertia_kg_m2,
                    cg_to_front_axle_m: c.cg_to_front_axle_m,
                    cg_to_rear_axle_m: c.cg_to_rear_axle_m,
                    front: c.front.wheel,
                    rear: c.rear.wheel,
                },
                keys,
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn half(edit: impl Fn(&mut HalfCar)) -> Result<Warnings, FieldError> {
        let mut h = HalfCar::paper();
        edit(&mut h);
        let v = Vehicle::Half(h);
        v.check_plausible(&VehicleKeys::of(&v))
    }

    #[test]
    fn the_paper_cars_are_plausible_and_usual() {
        // Table 4: front axle 249.6 kg, body 1.22 Hz, hop 11.1 Hz, mass
        // ratio 0.144, damping ratio 0.35, dynamic index 1.
        assert_eq!(half(|_| {}).unwrap(), Warnings::new());
        let q = Vehicle::Quarter(QuarterCar::paper());
        assert_eq!(
            q.check_plausible(&VehicleKeys::of(&q)).unwrap(),
            Warnings::new()
        );
    }

    #[test]
    fn slips_are_refused_naming_their_key() {
        // A body of 0.48 kg: 0.2496 kg on the front axle.
        let e = half(|h| h.sprung_mass_kg = 0.48).unwrap_err();
        assert_eq!(e.key, "vehicle.sprung_mass_kg", "{e}");
        assert!(e.expected.contains("a mass in t?"), "{e}");
        // a = 1200 m: a wheelbase of 1201.3 m, a length in mm.
        let e = half(|h| h.cg_to_front_axle_m = 1200.0).unwrap_err();
        assert_eq!(e.key, "vehicle.cg_to_front_axle_m", "{e}");
        assert_eq!(e.value, "1200");
        assert!(e.expected.contains(": 1201 m; a length in mm?"), "{e}");
        // I_y = 1 kg m^2: dynamic index 1 / 748.8 = 0.001335.
        let e = half(|h| h.pitch_inertia_kg_m2 = 1.0).unwrap_err();
        assert_eq!(e.key, "vehicle.pitch_inertia_kg_m2", "{e}");
        assert!(e.expected.contains("0.001335"), "{e}");
        // 16 N/m (16 N/mm meant): sqrt(15.998 / 249.6) / 2 pi = 0.04029
        // Hz, a static sag of 249.6 g / 16 = 153 m.
        let e = half(|h| h.front.spring_rate_n_per_m = 16.0).unwrap_err();
        assert_eq!(e.key, "vehicle.front.spring_rate_n_per_m", "{e}");
        assert!(
            e.expected
                .contains("give 0.04029 Hz and a static sag of 153 m")
                && e.expected.contains("N/mm?"),
            "{e}"
        );
        // A tonne-sized wheel: 1e6 kg.
        let e = half(|h| h.rear.unsprung_mass_kg = 1e6).unwrap_err();
        assert_eq!(e.key, "vehicle.rear.unsprung_mass_kg", "{e}");
        assert!(e.expected.contains("in g?"), "{e}");
        // A tyre of 160 N/m is the softer: it is named.
        let e = half(|h| h.front.tyre_rate_n_per_m = 160.0).unwrap_err();
        assert_eq!(e.key, "vehicle.front.tyre_rate_n_per_m", "{e}");
        // A spring of 16e6 N/m: body still 4 Hz on the tyre, but the wheel
        // hops at sqrt(16.16e6 / 36) / 2 pi = 106.6 Hz.
        let e = half(|h| h.front.spring_rate_n_per_m = 16e6).unwrap_err();
        assert_eq!(e.key, "vehicle.front.spring_rate_n_per_m", "{e}");
        assert!(e.expected.contains("give 106.6 Hz"), "{e}");
        // The CG 1 mm behind the front axle: the rear carries 0.08 %.
        let e = half(|h| h.cg_to_front_axle_m = 0.001).unwrap_err();
        assert_eq!(e.key, "vehicle.cg_to_front_axle_m", "{e}");
    }

    #[test]
    fn the_unusual_is_a_warning() {
        // 1.4 N s/m (N s/mm meant) on the rear axle's 230.4 kg: damping
        // ratio 1.4 / (2 sqrt(16000 * 230.4)) = 1.4 / 3840 = 3.646e-4.
        let w = half(|h| h.rear.damping_n_s_per_m = 1.4).unwrap();
        assert_eq!(w.len(), 1, "{w:?}");
        assert_eq!(w[0].key, "vehicle.rear.damping_n_s_per_m");
        assert!(w[0].expected.contains("3.646e-4"), "{}", w[0]);
        // A dynamic index of 2 is possible, not usual.
        let w = half(|h| h.pitch_inertia_kg_m2 = 2.0 * 748.8).unwrap();
        assert_eq!(w[0].key, "vehicle.pitch_inertia_kg_m2");
    }

    #[test]
    fn a_coupled_axle_names_its_coil_rate_as_written() {
        let mut h = HalfCar::paper();
        h.front.spring_rate_n_per_m = 16.0;
        let v = Vehicle::Half(h);
        let mut keys = VehicleKeys::of(&v);
        keys.axles[0].spring = KeyName::written("vehicle.front.coil_spring_rate_n_per_m", "28.56");
        let e = v.check_plausible(&keys).unwrap_err();
        assert_eq!(
            (e.key.as_str(), e.value.as_str()),
            ("vehicle.front.coil_spring_rate_n_per_m", "28.56")
        );
    }
}
