//! The raw grammar of a scenario file: which keys each table takes (serde
//! structs with `deny_unknown_fields`; the `[road]` table's is
//! [`crate::road::RoadTable`]), every value kept as written until the
//! conversion reads it, so that a message shows it as the file gave it.
//!
//! serde's own messages name neither the table nor the expectation in the
//! words of the scenario files, so the key lists are taken from the
//! grammar ([`keys_of`]) and the conversion words the errors itself.

use std::marker::PhantomData;

use serde::de::value::MapDeserializer;
use serde::de::{self, DeserializeOwned, IntoDeserializer, Visitor};
use serde::{Deserialize, Deserializer};

/// A value as the file wrote it, read as `T` by [`Written::get`]: a value
/// of another type is reported as written (`duration_s = "10"`).
pub struct Written<T> {
    pub value: toml::Value,
    kind: PhantomData<T>,
}

impl<'de, T> Deserialize<'de> for Written<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        Ok(Written {
            value: toml::Value::deserialize(deserializer)?,
            kind: PhantomData,
        })
    }
}

impl<T: DeserializeOwned> Written<T> {
    /// The value as `T` (an integer is a number too), `None` when it is of
    /// another type.
    pub fn get(&self) -> Option<T> {
        T::deserialize(self.value.clone()).ok()
    }
}

/// The top level of a scenario file.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawScenario {
    pub name: Option<Written<String>>,
    pub model: Option<Written<String>>,
    /// `"linear"` (default) or `"nonlinear"`.
    pub dynamics: Option<Written<String>>,
    pub speeds_kmh: Option<Written<Vec<f64>>>,
    pub duration_s: Option<Written<f64>>,
    pub step_s: Option<Written<f64>>,
    pub output_step_s: Option<Written<f64>>,
    pub seed: Option<Written<u64>>,
    /// `[vehicle]`: the body's keys ([`RawHalfBody`] or [`RawQuarterBody`],
    /// by `model`) and the [`RawAxle`] keys both axles take from it.
    pub vehicle: Option<Written<toml::Table>>,
    /// `[road]`: a [`crate::road::RoadTable`].
    pub road: Option<Written<toml::Table>>,
    pub frf: Option<Written<RawFrf>>,
    /// `[seat]` (full car): the seat surface's point from the CG.
    pub seat: Option<Written<toml::Table>>,
}

/// The half car's body in `[vehicle]`, and its axle tables.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawHalfBody {
    pub sprung_mass_kg: Option<Written<f64>>,
    pub pitch_inertia_kg_m2: Option<Written<f64>>,
    pub cg_to_front_axle_m: Option<Written<f64>>,
    pub cg_to_rear_axle_m: Option<Written<f64>>,
    pub front: Option<Written<RawAxle>>,
    pub rear: Option<Written<RawAxle>>,
}

/// The quarter car's body (its corner) in `[vehicle]`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawQuarterBody {
    pub sprung_mass_kg: Option<Written<f64>>,
}

/// An axle: its masses and tyre, and either the wheel rates or a design
/// with its coil-over's own rates. `[vehicle]` gives them to both axles;
/// `[vehicle.front]` / `[vehicle.rear]` override them per axle.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawAxle {
    pub unsprung_mass_kg: Option<Written<f64>>,
    pub spring_rate_n_per_m: Option<Written<f64>>,
    pub damping_n_s_per_m: Option<Written<f64>>,
    pub tyre_rate_n_per_m: Option<Written<f64>>,
    pub design: Option<Written<String>>,
    pub coil_spring_rate_n_per_m: Option<Written<f64>>,
    pub damper_rate_n_s_per_m: Option<Written<f64>>,
    /// `[[velocity_m_s, force_n], ...]` along the axis, + compression.
    pub damper_curve: Option<Written<Vec<[f64; 2]>>>,
    pub spring_free_length_mm: Option<Written<f64>>,
    pub bump_stop_length_mm: Option<Written<f64>>,
    /// `[[compression_mm, force_n], ...]`.
    pub bump_stop_curve: Option<Written<Vec<[f64; 2]>>>,
    pub rebound_stop_length_mm: Option<Written<f64>>,
    /// `[[extension_mm, force_n], ...]`.
    pub rebound_stop_curve: Option<Written<Vec<[f64; 2]>>>,
    /// `[min, max]` (mm) of the corner's tables.
    pub travel_range_mm: Option<Written<Vec<f64>>>,
}

/// `[frf]`: the Welch estimate's settings.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawFrf {
    pub segment_s: Option<Written<f64>>,
    pub max_frequency_hz: Option<Written<f64>>,
}

/// An error of a grammar read through [`MapDeserializer`], kept as data.
#[derive(Debug)]
pub enum GrammarError {
    /// The key list of a struct, or the variant list of a tagged enum,
    /// that met a key or kind it does not know.
    Expected(&'static [&'static str]),
    /// A key the grammar requires.
    Missing(&'static str),
    Other(String),
}

impl std::fmt::Display for GrammarError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            GrammarError::Expected(keys) => write!(f, "expected one of {}", keys.join(", ")),
            GrammarError::Missing(key) => write!(f, "missing key `{key}`"),
            GrammarError::Other(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for GrammarError {}

impl de::Error for GrammarError {
    fn custom<M: std::fmt::Display>(message: M) -> Self {
        GrammarError::Other(message.to_string())
    }
    fn unknown_field(_: &str, expected: &'static [&'static str]) -> Self {
        GrammarError::Expected(expected)
    }
    fn unknown_variant(_: &str, expected: &'static [&'static str]) -> Self {
        GrammarError::Expected(expected)
    }
    fn missing_field(field: &'static str) -> Self {
        GrammarError::Missing(field)
    }
}

/// A key no grammar has: reading it makes a grammar list what it takes.
const PROBE: &str = "\u{0}";

fn listed<T: DeserializeOwned>(entries: &[(&str, &str)]) -> &'static [&'static str] {
    let map = MapDeserializer::<_, GrammarError>::new(entries.iter().copied());
    match T::deserialize(map) {
        Err(GrammarError::Expected(keys)) => keys,
        _ => &[],
    }
}

/// The keys the struct `T` takes, in declaration order.
pub fn keys_of<T: DeserializeOwned>() -> &'static [&'static str] {
    listed::<T>(&[(PROBE, "")])
}

/// The kinds of the enum `T` tagged by `tag`, in declaration order.
pub fn kinds_of<T: DeserializeOwned>(tag: &str) -> &'static [&'static str] {
    listed::<T>(&[(tag, PROBE)])
}

/// The keys, besides `tag`, of the kind `kind` of the enum `T`.
pub fn kind_keys_of<T: DeserializeOwned>(tag: &str, kind: &str) -> &'static [&'static str] {
    listed::<T>(&[(tag, kind), (PROBE, "")])
}

/// A value already checked to be a number or a string, read by a grammar
/// through [`MapDeserializer`] (whose errors are [`GrammarError`]s).
pub enum Scalar {
    Number(f64),
    Text(String),
}

pub struct ScalarDeserializer<E>(Scalar, PhantomData<E>);

impl<'de, E: de::Error> IntoDeserializer<'de, E> for Scalar {
    type Deserializer = ScalarDeserializer<E>;
    fn into_deserializer(self) -> Self::Deserializer {
        ScalarDeserializer(self, PhantomData)
    }
}

impl<'de, E: de::Error> Deserializer<'de> for ScalarDeserializer<E> {
    type Error = E;
    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, E> {
        match self.0 {
            Scalar::Number(x) => visitor.visit_f64(x),
            Scalar::Text(s) => visitor.visit_string(s),
        }
    }
    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, E> {
        visitor.visit_some(self)
    }
    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
        bytes byte_buf unit unit_struct newtype_struct seq tuple tuple_struct
        map struct enum identifier ignored_any
    }
}

/// `T` read from `entries`: the grammar's own verdict, as data.
pub fn read_entries<T: DeserializeOwned>(entries: Vec<(&str, Scalar)>) -> Result<T, GrammarError> {
    T::deserialize(MapDeserializer::<_, GrammarError>::new(entries.into_iter()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::road::{RoadSpec, RoadTable};

    #[test]
    fn grammars_list_their_keys_and_kinds_in_declaration_order() {
        assert_eq!(keys_of::<RawFrf>(), ["segment_s", "max_frequency_hz"]);
        assert_eq!(
            kinds_of::<RoadSpec>("kind"),
            [
                "iso8608",
                "band-limited-white-noise",
                "bump",
                "sine",
                "step",
                "opencrg",
                "profile"
            ]
        );
        assert_eq!(
            kind_keys_of::<RoadSpec>("kind", "iso8608"),
            ["class", "gd_n0_m3"]
        );
        assert_eq!(
            kind_keys_of::<RoadSpec>("kind", "opencrg"),
            ["file", "lateral_offset_m", "start_u_m"]
        );
        let sine = |keys: &[&'static str]| {
            let mut entries = vec![("kind", Scalar::Text("sine".into()))];
            entries.extend(keys.iter().map(|k| (*k, Scalar::Number(0.5))));
            read_entries::<RoadTable>(entries)
        };
        assert!(matches!(
            sine(&["amplitude_m"]),
            Err(GrammarError::Missing("wavelength_m"))
        ));
        let road = sine(&["amplitude_m", "wavelength_m"]).unwrap();
        assert_eq!(
            road.spec,
            RoadSpec::Sine {
                amplitude_m: 0.5,
                wavelength_m: 0.5
            }
        );
        assert_eq!(road.spacing_m, crate::road::DEFAULT_SPACING_M);
    }
}
