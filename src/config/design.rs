//! Design files (TOML, keys and units of CONVENTIONS §2): load, validate,
//! save. Saving then loading gives back the identical [`Design`].
//!
//! Two stages: the file's grammar (`RawDesign`, unknown keys rejected),
//! then [`Design::try_from`] with the design's own checks
//! ([`Design::validate`]); the loader adds the file name to the error.

use std::fmt;
use std::path::Path;

use nalgebra::Vector3;
use serde::de::{self, Deserializer, MapAccess, SeqAccess, Visitor};
use serde::Deserialize;

use crate::field::FieldError;
use crate::kinematics::hardpoints::foreign_point;
use crate::kinematics::{
    Axle, Design, ForcePath, Hardpoint, Hardpoints, SpringArm, SuspensionKind, VehicleInputs, Wheel,
};

use super::{parse_toml, InputError, TomlSyntax};

/// The grammar of a design file.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDesign {
    name: String,
    #[serde(default)]
    description: String,
    axle: String,
    /// The suspension type; absent: a double wishbone.
    suspension: Option<String>,
    hardpoints: RawHardpoints,
    wheel: RawWheel,
    spring: Option<RawSpring>,
    vehicle: Option<RawVehicle>,
}

/// `[vehicle]`: the suspension summary's vehicle inputs (CONVENTIONS §11),
/// each optional.
#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawVehicle {
    wheelbase_mm: Option<f64>,
    cg_height_mm: Option<f64>,
    brake_front_fraction: Option<f64>,
    drive_front_fraction: Option<f64>,
    brakes: Option<String>,
    drive: Option<String>,
    rack_mm_per_rev: Option<f64>,
    rack_lock_mm: Option<f64>,
}

/// A force path (`brakes`, `drive`) from its key value.
pub fn force_path(key: &str, value: &str) -> Result<ForcePath, FieldError> {
    ForcePath::from_name(value).ok_or_else(|| {
        FieldError::new(
            key,
            format!("{value:?}"),
            "\"outboard\" (at the contact point) or \"inboard\" (through half-shafts, at the wheel centre)",
        )
    })
}

impl TryFrom<RawVehicle> for VehicleInputs {
    type Error = FieldError;

    /// The inputs of `[vehicle]`, checked ([`VehicleInputs::validate`]);
    /// the error's key is within `vehicle`.
    fn try_from(raw: RawVehicle) -> Result<VehicleInputs, FieldError> {
        let path = |key: &str, v: &Option<String>| {
            v.as_deref()
                .map(|v| force_path(key, v))
                .transpose()
                .map_err(|e| e.within("vehicle"))
        };
        let inputs = VehicleInputs {
            wheelbase_mm: raw.wheelbase_mm,
            cg_height_mm: raw.cg_height_mm,
            brake_front_fraction: raw.brake_front_fraction,
            drive_front_fraction: raw.drive_front_fraction,
            brakes: path("brakes", &raw.brakes)?,
            drive: path("drive", &raw.drive)?,
            rack_mm_per_rev: raw.rack_mm_per_rev,
            rack_lock_mm: raw.rack_lock_mm,
        };
        inputs.validate().map_err(|e| e.within("vehicle"))?;
        Ok(inputs)
    }
}

/// `[hardpoints]`: one `[x, y, z]` per key of [`Hardpoint`]'s name table,
/// by [`Hardpoint`] index. Unknown keys are rejected (as by
/// `deny_unknown_fields`), the table's keys expected; which keys a design
/// must give and may give follows from its `suspension` (checked in
/// [`Design::try_from`]).
struct RawHardpoints([Option<Vec<f64>>; Hardpoint::COUNT]);

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawWheel {
    loaded_radius_mm: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSpring {
    arm: String,
}

/// A `[hardpoints]` key.
struct HardpointKey(Hardpoint);

impl<'de> Deserialize<'de> for HardpointKey {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct KeyVisitor;
        impl Visitor<'_> for KeyVisitor {
            type Value = HardpointKey;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("field identifier")
            }
            fn visit_str<E: de::Error>(self, key: &str) -> Result<HardpointKey, E> {
                Hardpoint::from_name(key)
                    .map(HardpointKey)
                    .ok_or_else(|| E::unknown_field(key, &Hardpoint::NAMES))
            }
        }
        deserializer.deserialize_identifier(KeyVisitor)
    }
}

impl<'de> Deserialize<'de> for RawHardpoints {
    /// As a derived struct of the table's fields would: a table (or,
    /// positionally, an array of all twelve) of points.
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct PointsVisitor;
        impl<'de> Visitor<'de> for PointsVisitor {
            type Value = RawHardpoints;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("struct RawHardpoints")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<RawHardpoints, A::Error> {
                let mut points: [Option<Vec<f64>>; Hardpoint::COUNT] = Default::default();
                while let Some(HardpointKey(point)) = map.next_key()? {
                    if points[point as usize].is_some() {
                        return Err(de::Error::duplicate_field(point.name()));
                    }
                    points[point as usize] = Some(map.next_value()?);
                }
                Ok(RawHardpoints(points))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<RawHardpoints, A::Error> {
                let mut points: [Option<Vec<f64>>; Hardpoint::COUNT] = Default::default();
                for slot in points.iter_mut() {
                    match seq.next_element::<Option<Vec<f64>>>()? {
                        Some(v) => *slot = v,
                        None => break,
                    }
                }
                Ok(RawHardpoints(points))
            }
        }
        deserializer.deserialize_struct("RawHardpoints", &Hardpoint::NAMES, PointsVisitor)
    }
}

/// A point from its `[x, y, z]`.
fn point(key: Hardpoint, v: &[f64]) -> Result<Vector3<f64>, FieldError> {
    if v.len() != 3 || !v.iter().all(|c| c.is_finite()) {
        return Err(FieldError::new(
            format!("hardpoints.{key}"),
            format!("{v:?}"),
            "three finite numbers [x, y, z] in mm",
        ));
    }
    Ok(Vector3::new(v[0], v[1], v[2]))
}

impl TryFrom<RawDesign> for Design {
    type Error = FieldError;

    /// The design of a file's grammar, checked by [`Design::validate`]
    /// (its field error, without the design's name).
    fn try_from(raw: RawDesign) -> Result<Design, FieldError> {
        use Hardpoint::{SpringLower, SpringUpper};
        let axle = Axle::from_name(&raw.axle).ok_or_else(|| {
            FieldError::new("axle", format!("{:?}", raw.axle), "\"front\" or \"rear\"")
        })?;
        let kind = match &raw.suspension {
            None => SuspensionKind::DoubleWishbone,
            Some(name) => SuspensionKind::from_name(name).ok_or_else(|| {
                FieldError::new(
                    "suspension",
                    format!("{name:?}"),
                    SuspensionKind::ALL
                        .map(|k| format!("\"{}\"", k.name()))
                        .join(" or "),
                )
            })?,
        };
        let mut points = Vec::new();
        for p in Hardpoint::ALL {
            if let Some(v) = &raw.hardpoints.0[p as usize] {
                if !kind.has_point(p) {
                    return Err(foreign_point(kind, p, &format!("{v:?}")).within("hardpoints"));
                }
                points.push((p, point(p, v)?));
            }
        }
        let hardpoints =
            Hardpoints::from_points(kind, points).map_err(|e| e.within("hardpoints"))?;
        let spring_arm = match &raw.spring {
            None => SpringArm::Lower,
            Some(sp) => {
                let arm = format!("{:?}", sp.arm);
                if !kind.takes_spring_arm() {
                    return Err(FieldError::new(
                        "spring.arm",
                        arm,
                        format!(
                            "no [spring] table in a {} design (suspension = \"{}\"): its spring seats need no arm",
                            kind.label(),
                            kind.name()
                        ),
                    ));
                }
                if hardpoints.get(SpringLower).is_none() || hardpoints.get(SpringUpper).is_none() {
                    return Err(FieldError::new(
                        "spring.arm",
                        arm,
                        format!("[spring] only together with hardpoints.{SpringLower} and hardpoints.{SpringUpper}"),
                    ));
                }
                SpringArm::from_name(&sp.arm).ok_or_else(|| {
                    FieldError::new(
                        "spring.arm",
                        arm,
                        format!("\"lower\" or \"upper\" (the arm carrying {SpringLower})"),
                    )
                })?
            }
        };
        let design = Design {
            name: raw.name,
            description: raw.description,
            axle,
            hardpoints,
            wheel: Wheel {
                loaded_radius_mm: raw.wheel.loaded_radius_mm,
            },
            spring_arm,
            vehicle: match raw.vehicle {
                Some(v) => VehicleInputs::try_from(v)?,
                None => VehicleInputs::default(),
            },
        };
        design.validate().map_err(|e| e.field)?;
        Ok(design)
    }
}

/// The key path (`hardpoints.lower_front_pivot`) of the statement holding
/// line `line` (1-based) of `text`: the nearest `key = ...` line at or
/// above it (a multi-line array's value lines name no key themselves),
/// under the nearest `[table]` header above that. `None` when no key
/// precedes the line within its table.
fn key_path_at(text: &str, line: usize) -> Option<String> {
    let lines: Vec<&str> = text.lines().take(line).collect();
    let mut key = None;
    for l in lines.iter().rev() {
        let l = l.trim();
        if l.starts_with('[') {
            let header = l
                .trim_start_matches('[')
                .split(']')
                .next()
                .unwrap_or("")
                .trim();
            return key.map(|k: String| {
                if header.is_empty() {
                    k
                } else {
                    format!("{header}.{k}")
                }
            });
        }
        if key.is_none() {
            if let Some((k, _)) = l.split_once('=') {
                let k = k.trim().trim_matches('"');
                let plain = !k.is_empty()
                    && k.chars()
                        .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'));
                if plain && !l.starts_with('#') {
                    key = Some(k.to_string());
                }
            }
        }
    }
    key
}

/// A TOML error of a design file: the parser's message, its line and the
/// key path of the statement there, then what a design file holds.
fn syntax_message(text: &str, syntax: &TomlSyntax, e: &toml::de::Error) -> String {
    let mut msg = e.message().trim_end().to_string();
    if syntax.line > 0 {
        let line_no = syntax.line;
        match key_path_at(text, line_no) {
            Some(key) => msg += &format!(" (line {line_no}, key `{key}`)"),
            None => msg += &format!(" (line {line_no})"),
        }
    }
    msg + "; expected the keys and values of docs/kinematics.md (name, description, axle, optional suspension, [hardpoints] points as [x, y, z] mm, [wheel] loaded_radius_mm, optional [spring] arm, optional [vehicle] summary inputs)"
}

/// Parses and validates a design from TOML text; `source_name` (usually
/// the file name) prefixes every error message.
pub fn parse_design(text: &str, source_name: &str) -> Result<Design, InputError> {
    let raw: RawDesign = parse_toml(text).map_err(|(syntax, e)| InputError::Parse {
        file: source_name.to_string(),
        message: syntax_message(text, &syntax, &e),
    })?;
    Design::try_from(raw).map_err(|field| InputError::invalid(source_name, field))
}

/// Reads, parses and validates a design file.
pub fn load_design(path: impl AsRef<Path>) -> Result<Design, InputError> {
    let path = path.as_ref();
    let text = crate::io::read_input_text(path).map_err(|e| InputError::read("design", path, e))?;
    parse_design(&text, &path.display().to_string())
}

/// A TOML string literal (basic string with escapes).
fn toml_string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            '\r' => out.push_str("\\r"),
            c if c.is_control() => out.push_str(&format!("\\u{:04X}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// A float that TOML reads back bit-identically (Rust's shortest
/// round-trip form, always with a decimal point or exponent).
fn toml_float(v: f64) -> String {
    format!("{v:?}")
}

/// Writes a design as a design file; [`parse_design`] of the result gives
/// back an identical design.
pub fn design_to_toml(design: &Design) -> String {
    let mut out = String::new();
    out.push_str(&format!("name = {}\n", toml_string(&design.name)));
    out.push_str(&format!(
        "description = {}\n",
        toml_string(&design.description)
    ));
    out.push_str(&format!("axle = \"{}\"\n", design.axle.name()));
    if design.suspension() != SuspensionKind::DoubleWishbone {
        out.push_str(&format!(
            "suspension = \"{}\"\n",
            design.suspension().name()
        ));
    }
    out.push_str("\n[hardpoints]  # mm; x rearward, y outboard, z up\n");
    for (point, p) in design.hardpoints.iter() {
        out.push_str(&format!(
            "{:<18}= [{}, {}, {}]\n",
            point.name(),
            toml_float(p.x),
            toml_float(p.y),
            toml_float(p.z)
        ));
    }
    out.push_str(&format!(
        "\n[wheel]\nloaded_radius_mm = {}\n",
        toml_float(design.wheel.loaded_radius_mm)
    ));
    if design.has_spring() && design.suspension().takes_spring_arm() {
        out.push_str(&format!(
            "\n[spring]\narm = \"{}\"\n",
            design.spring_arm.name()
        ));
    }
    out.push_str(&vehicle_to_toml(&design.vehicle));
    out
}

/// The `[vehicle]` table of the inputs given (empty when none is).
fn vehicle_to_toml(v: &VehicleInputs) -> String {
    if v.is_empty() {
        return String::new();
    }
    let mut out = String::from("\n[vehicle]\n");
    let numbers = [
        ("wheelbase_mm", v.wheelbase_mm),
        ("cg_height_mm", v.cg_height_mm),
        ("brake_front_fraction", v.brake_front_fraction),
        ("drive_front_fraction", v.drive_front_fraction),
        ("rack_mm_per_rev", v.rack_mm_per_rev),
        ("rack_lock_mm", v.rack_lock_mm),
    ];
    for (key, value) in numbers {
        if let Some(x) = value {
            out.push_str(&format!("{key} = {}\n", toml_float(x)));
        }
    }
    for (key, value) in [("brakes", v.brakes), ("drive", v.drive)] {
        if let Some(p) = value {
            out.push_str(&format!("{key} = \"{}\"\n", p.name()));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAPER: &str = include_str!("../../scenarios/designs/paper-original.toml");

    /// An overflowing coordinate (1e400 is past f64's 1.8e308) is named by
    /// its full key path, also inside a multi-line array, whose value
    /// lines hold no `key =` (before: no key there, or the bare key).
    #[test]
    fn an_overflowing_coordinate_names_its_key() {
        let inline = PAPER.replace("[7.8, 555.2, 99.5]", "[7.8, 555.2, 1e400]");
        let e = parse_design(&inline, "f.toml").unwrap_err().to_string();
        assert!(e.contains("key `hardpoints.upper_ball_joint`"), "{e}");
        let multi = PAPER.replace(
            "[-10.2, 571.2, -129.3]",
            "[\n  -10.2,\n  1e400,\n  -129.3,\n]",
        );
        let e = parse_design(&multi, "f.toml").unwrap_err().to_string();
        assert!(e.contains("key `hardpoints.lower_ball_joint`"), "{e}");
        let radius = PAPER.replace("loaded_radius_mm = 300.0", "loaded_radius_mm = 1e400");
        let e = parse_design(&radius, "f.toml").unwrap_err().to_string();
        assert!(e.contains("key `wheel.loaded_radius_mm`"), "{e}");
    }

    #[test]
    fn paper_design_parses_with_table1_values() {
        let d = parse_design(PAPER, "paper-original.toml").unwrap();
        assert_eq!(d.name, "paper-original");
        assert_eq!(d.axle, Axle::Front);
        // Table 1 with E/F x exchanged (CONVENTIONS §3).
        assert_eq!(
            d.hardpoints[Hardpoint::UpperBallJoint],
            Vector3::new(7.8, 555.2, 99.5)
        );
        assert_eq!(
            d.hardpoints[Hardpoint::UpperRearPivot],
            Vector3::new(126.3, 261.5, 75.7)
        );
        assert_eq!(d.wheel.loaded_radius_mm, 300.0);
        assert_eq!(d.spring_arm, SpringArm::Lower);
        assert!(d.has_spring());
    }

    #[test]
    fn round_trip_is_exact() {
        let mut d = parse_design(PAPER, "x").unwrap();
        // Awkward values: shortest round-trip formatting must keep every bit.
        d.hardpoints[Hardpoint::TieRodOuter].y = 571.2 + 1.0 / 3.0;
        d.hardpoints[Hardpoint::LowerBallJoint].z = -1e-7;
        d.wheel.loaded_radius_mm = 300.0;
        d.description = "quote \" and backslash \\ and\nnewline".into();
        let text = design_to_toml(&d);
        let back = parse_design(&text, "round trip").unwrap();
        assert_eq!(back, d);
        assert_eq!(design_to_toml(&back), text);
    }

    #[test]
    fn the_suspension_key_names_the_type() {
        // Absent means a double wishbone: today's files keep their meaning.
        let implicit = parse_design(PAPER, "x").unwrap();
        assert_eq!(implicit.suspension(), SuspensionKind::DoubleWishbone);
        let text = PAPER.replace(
            "axle = \"front\"",
            "axle = \"front\"\nsuspension = \"double-wishbone\"",
        );
        assert_ne!(text, PAPER);
        assert_eq!(parse_design(&text, "x").unwrap(), implicit);
        // A double wishbone is written without the key (files unchanged).
        assert!(!design_to_toml(&implicit).contains("suspension"));
        let bad = PAPER.replace(
            "axle = \"front\"",
            "axle = \"front\"\nsuspension = \"trailing-arm\"",
        );
        let e = parse_design(&bad, "f.toml").unwrap_err().to_string();
        assert!(
            e.starts_with(
                "f.toml: key `suspension` = \"trailing-arm\": expected \"double-wishbone\""
            ),
            "{e}"
        );
    }

    const STRUT: &str = include_str!("../../scenarios/designs/macpherson-front.toml");

    #[test]
    fn a_strut_parses_and_round_trips_exactly() {
        let d = parse_design(STRUT, "macpherson-front.toml").unwrap();
        assert_eq!(d.suspension(), SuspensionKind::MacPherson);
        assert_eq!(
            d.hardpoints[Hardpoint::StrutTopMount],
            Vector3::new(28.0, 578.0, 680.0)
        );
        assert!(d.hardpoints.get(Hardpoint::UpperBallJoint).is_none());
        assert!(d.has_spring());
        let text = design_to_toml(&d);
        assert!(text.contains("suspension = \"macpherson\"") && !text.contains("[spring]"));
        assert_eq!(parse_design(&text, "round trip").unwrap(), d);
    }

    /// A key of the other type names it and the type the file declares;
    /// a missing one names itself; a strut takes no [spring] arm.
    #[test]
    fn keys_follow_the_declared_type() {
        let extra = STRUT.replace(
            "strut_lower_mount =",
            "upper_front_pivot = [-146.6, 261.5, 75.7]\nstrut_lower_mount =",
        );
        let e = parse_design(&extra, "f.toml").unwrap_err().to_string();
        assert!(
            e.starts_with("f.toml: key `hardpoints.upper_front_pivot` = [-146.6, 261.5, 75.7]: expected no upper_front_pivot: it is a double wishbone key, and this design declares suspension = \"macpherson\""),
            "{e}"
        );
        let dw_with_strut = PAPER.replace(
            "spindle_point",
            "strut_lower_mount = [0.0, 600.0, 300.0]\nspindle_point",
        );
        let e = parse_design(&dw_with_strut, "f.toml")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("hardpoints.strut_lower_mount")
                && e.contains("a MacPherson strut key")
                && e.contains("suspension = \"double-wishbone\""),
            "{e}"
        );
        let missing: String = STRUT
            .lines()
            .filter(|l| !l.starts_with("strut_top_mount"))
            .map(|l| format!("{l}\n"))
            .collect();
        let e = parse_design(&missing, "f.toml").unwrap_err().to_string();
        assert!(
            e.starts_with("f.toml: key `hardpoints.strut_top_mount` = missing: expected a point"),
            "{e}"
        );
        let arm = format!("{STRUT}\n[spring]\narm = \"lower\"\n");
        let e = parse_design(&arm, "f.toml").unwrap_err().to_string();
        assert!(
            e.contains("spring.arm") && e.contains("no [spring] table"),
            "{e}"
        );
        // Declared a strut, given a double wishbone's points: the first
        // double-wishbone key is named.
        let declared = PAPER.replace(
            "axle = \"front\"",
            "axle = \"front\"\nsuspension = \"macpherson\"",
        );
        let e = parse_design(&declared, "f.toml").unwrap_err().to_string();
        assert!(
            e.contains("hardpoints.upper_front_pivot") && e.contains("double wishbone key"),
            "{e}"
        );
    }

    #[test]
    fn a_strut_top_mount_below_the_ball_joint_is_refused() {
        let low = STRUT.replace("[28.0, 578.0, 680.0]", "[28.0, 578.0, 120.0]");
        let e = parse_design(&low, "f.toml").unwrap_err().to_string();
        assert!(
            e.starts_with("f.toml: key `strut_top_mount` = [28, 578, 120]: expected a point above lower_ball_joint"),
            "{e}"
        );
        let coincident = STRUT.replace("[11.0, 633.0, 350.0]", "[28.0, 578.0, 680.0]");
        let e = parse_design(&coincident, "f.toml").unwrap_err().to_string();
        assert!(
            e.contains("strut_lower_mount") && e.contains("strut axis"),
            "{e}"
        );
    }

    #[test]
    fn integers_are_accepted_as_coordinates() {
        let text = PAPER.replace("[0.0, 622.0, 0.0]", "[0, 622, 0]");
        assert_ne!(text, PAPER);
        let d = parse_design(&text, "x").unwrap();
        assert_eq!(
            d.hardpoints[Hardpoint::WheelCenter],
            Vector3::new(0.0, 622.0, 0.0)
        );
    }

    #[test]
    fn unknown_key_is_named() {
        let text = PAPER.replace("[wheel]", "[wheel]\nwidth_mm = 200.0");
        let e = parse_design(&text, "f.toml").unwrap_err().to_string();
        assert!(e.contains("f.toml") && e.contains("width_mm"), "{e}");
    }

    #[test]
    fn missing_key_is_named() {
        let text: String = PAPER
            .lines()
            .filter(|l| !l.starts_with("tie_rod_inner"))
            .map(|l| format!("{l}\n"))
            .collect();
        let e = parse_design(&text, "f.toml").unwrap_err().to_string();
        assert!(e.contains("tie_rod_inner"), "{e}");
    }

    #[test]
    fn two_numbers_or_nan_are_rejected() {
        let text = PAPER.replace("[0.0, 622.0, 0.0]", "[0.0, 622.0]");
        let e = parse_design(&text, "f.toml").unwrap_err().to_string();
        assert!(
            e.contains("hardpoints.wheel_center") && e.contains("three finite"),
            "{e}"
        );
        let text = PAPER.replace("[0.0, 622.0, 0.0]", "[0.0, nan, 0.0]");
        let e = parse_design(&text, "f.toml").unwrap_err().to_string();
        assert!(
            e.contains("hardpoints.wheel_center") && e.contains("NaN"),
            "{e}"
        );
    }

    #[test]
    fn coincident_pivots_are_rejected() {
        let mut d = parse_design(PAPER, "x").unwrap();
        d.hardpoints[Hardpoint::LowerRearPivot] = d.hardpoints[Hardpoint::LowerFrontPivot];
        let e = d.validate().unwrap_err().to_string();
        assert_eq!(
            e,
            "design 'paper-original': key `lower_rear_pivot` = [-146.6, 196.2, -134.3] (coincides with \
             lower_front_pivot): expected distinct lower pivots (the lower arm's pivot axis \
             has zero length)"
        );
        // Loaded from a file, the file names the error instead.
        let text = PAPER.replace("[126.3, 196.2, -134.3]", "[-146.6, 196.2, -134.3]");
        let e = parse_design(&text, "f.toml").unwrap_err().to_string();
        assert!(e.starts_with("f.toml: key `lower_rear_pivot` = "), "{e}");
    }

    #[test]
    fn spring_section_is_checked() {
        let text = PAPER.replace("arm = \"lower\"", "arm = \"middle\"");
        let e = parse_design(&text, "f.toml").unwrap_err().to_string();
        assert!(e.contains("spring.arm") && e.contains("middle"), "{e}");
        // [spring] without the spring points.
        let no_points: String = PAPER
            .lines()
            .filter(|l| !l.starts_with("spring_"))
            .map(|l| format!("{l}\n"))
            .collect();
        let e = parse_design(&no_points, "f.toml").unwrap_err().to_string();
        assert!(
            e.contains("spring.arm") && e.contains("only together"),
            "{e}"
        );
        // One spring point without the other.
        let one: String = PAPER
            .lines()
            .filter(|l| !l.starts_with("spring_upper"))
            .map(|l| format!("{l}\n"))
            .collect();
        let e = parse_design(&one, "f.toml").unwrap_err().to_string();
        assert!(e.contains("spring_upper") && e.contains("together"), "{e}");
        // No spring at all is fine.
        let none: String = no_points
            .lines()
            .filter(|l| !l.starts_with("[spring]") && !l.starts_with("arm"))
            .map(|l| format!("{l}\n"))
            .collect();
        assert!(!parse_design(&none, "f.toml").unwrap().has_spring());
    }
}
