//! Design files (TOML, keys and units of CONVENTIONS §2): load, validate,
//! save. Saving then loading gives back the identical [`Design`].

use std::path::Path;

use nalgebra::Vector3;
use serde::Deserialize;

use crate::kinematics::{Axle, Design, Hardpoints, SpringArm, Wheel, HARDPOINT_KEYS};

use super::InputError;

/// A design file that cannot be used, naming the file, the key or value,
/// and what is expected.
pub type DesignError = InputError;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDesign {
    name: String,
    #[serde(default)]
    description: String,
    axle: String,
    hardpoints: RawHardpoints,
    wheel: RawWheel,
    spring: Option<RawSpring>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawHardpoints {
    lower_front_pivot: Vec<f64>,
    lower_rear_pivot: Vec<f64>,
    lower_ball_joint: Vec<f64>,
    upper_front_pivot: Vec<f64>,
    upper_rear_pivot: Vec<f64>,
    upper_ball_joint: Vec<f64>,
    tie_rod_outer: Vec<f64>,
    tie_rod_inner: Vec<f64>,
    wheel_center: Vec<f64>,
    spindle_point: Vec<f64>,
    spring_lower: Option<Vec<f64>>,
    spring_upper: Option<Vec<f64>>,
}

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

fn invalid(source: &str, key: &str, value: String, expected: &str) -> DesignError {
    DesignError::Invalid {
        file: source.to_string(),
        key: key.to_string(),
        value,
        expected: expected.to_string(),
    }
}

fn point(source: &str, key: &str, v: &[f64]) -> Result<Vector3<f64>, DesignError> {
    if v.len() != 3 || !v.iter().all(|c| c.is_finite()) {
        return Err(invalid(
            source,
            &format!("hardpoints.{key}"),
            format!("{v:?}"),
            "three finite numbers [x, y, z] in mm",
        ));
    }
    Ok(Vector3::new(v[0], v[1], v[2]))
}

/// The TOML error with its line and, where the line is `key = ...`, the key.
fn parse_message(text: &str, e: &toml::de::Error) -> String {
    let mut msg = e.message().trim_end().to_string();
    if let Some(span) = e.span() {
        let start = span.start.min(text.len());
        let bytes = text.as_bytes();
        let line_no = bytes[..start].iter().filter(|b| **b == b'\n').count() + 1;
        let line_start = bytes[..start]
            .iter()
            .rposition(|b| *b == b'\n')
            .map_or(0, |i| i + 1);
        let line = String::from_utf8_lossy(&bytes[line_start..])
            .lines()
            .next()
            .unwrap_or("")
            .to_string();
        match line.split_once('=') {
            Some((key, _)) if !key.trim().is_empty() && !key.trim().starts_with('[') => {
                msg += &format!(" (line {line_no}, key `{}`)", key.trim());
            }
            _ => msg += &format!(" (line {line_no})"),
        }
    }
    msg + "; expected the keys and values of docs/kinematics.md (name, description, axle, [hardpoints] points as [x, y, z] mm, [wheel] loaded_radius_mm, optional [spring] arm)"
}

/// Parses and validates a design from TOML text; `source_name` (usually
/// the file name) prefixes every error message.
pub fn parse_design(text: &str, source_name: &str) -> Result<Design, DesignError> {
    let raw: RawDesign = toml::from_str(text).map_err(|e| DesignError::Parse {
        file: source_name.to_string(),
        message: parse_message(text, &e),
    })?;
    let s = source_name;
    let axle = Axle::from_name(&raw.axle).ok_or_else(|| {
        invalid(
            s,
            "axle",
            format!("{:?}", raw.axle),
            "\"front\" or \"rear\"",
        )
    })?;
    let h = &raw.hardpoints;
    let required: [(&str, &Vec<f64>); 10] = [
        (HARDPOINT_KEYS[0], &h.lower_front_pivot),
        (HARDPOINT_KEYS[1], &h.lower_rear_pivot),
        (HARDPOINT_KEYS[2], &h.lower_ball_joint),
        (HARDPOINT_KEYS[3], &h.upper_front_pivot),
        (HARDPOINT_KEYS[4], &h.upper_rear_pivot),
        (HARDPOINT_KEYS[5], &h.upper_ball_joint),
        (HARDPOINT_KEYS[6], &h.tie_rod_outer),
        (HARDPOINT_KEYS[7], &h.tie_rod_inner),
        (HARDPOINT_KEYS[8], &h.wheel_center),
        (HARDPOINT_KEYS[9], &h.spindle_point),
    ];
    let mut pts = [Vector3::zeros(); 10];
    for (i, (key, v)) in required.iter().enumerate() {
        pts[i] = point(s, key, v)?;
    }
    let spring_lower = h
        .spring_lower
        .as_ref()
        .map(|v| point(s, "spring_lower", v))
        .transpose()?;
    let spring_upper = h
        .spring_upper
        .as_ref()
        .map(|v| point(s, "spring_upper", v))
        .transpose()?;
    let spring_arm = match &raw.spring {
        None => SpringArm::Lower,
        Some(sp) => {
            if spring_lower.is_none() || spring_upper.is_none() {
                return Err(invalid(
                    s,
                    "spring.arm",
                    format!("{:?}", sp.arm),
                    "[spring] only together with hardpoints.spring_lower and hardpoints.spring_upper",
                ));
            }
            SpringArm::from_name(&sp.arm).ok_or_else(|| {
                invalid(
                    s,
                    "spring.arm",
                    format!("{:?}", sp.arm),
                    "\"lower\" or \"upper\" (the arm carrying spring_lower)",
                )
            })?
        }
    };
    let design = Design {
        name: raw.name,
        description: raw.description,
        axle,
        hardpoints: Hardpoints {
            lower_front_pivot: pts[0],
            lower_rear_pivot: pts[1],
            lower_ball_joint: pts[2],
            upper_front_pivot: pts[3],
            upper_rear_pivot: pts[4],
            upper_ball_joint: pts[5],
            tie_rod_outer: pts[6],
            tie_rod_inner: pts[7],
            wheel_center: pts[8],
            spindle_point: pts[9],
            spring_lower,
            spring_upper,
        },
        wheel: Wheel {
            loaded_radius_mm: raw.wheel.loaded_radius_mm,
        },
        spring_arm,
    };
    design.validate().map_err(|e| e.with_source(s))?;
    Ok(design)
}

/// Reads, parses and validates a design file.
pub fn load_design(path: impl AsRef<Path>) -> Result<Design, DesignError> {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).map_err(|e| DesignError::Read {
        kind: "design",
        path: path.display().to_string(),
        message: e.to_string(),
    })?;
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
    out.push_str("\n[hardpoints]  # mm; x rearward, y outboard, z up\n");
    let hp = &design.hardpoints;
    for key in HARDPOINT_KEYS
        .iter()
        .chain(["spring_lower", "spring_upper"].iter())
    {
        if let Some(p) = hp.get(key) {
            out.push_str(&format!(
                "{key:<18}= [{}, {}, {}]\n",
                toml_float(p.x),
                toml_float(p.y),
                toml_float(p.z)
            ));
        }
    }
    out.push_str(&format!(
        "\n[wheel]\nloaded_radius_mm = {}\n",
        toml_float(design.wheel.loaded_radius_mm)
    ));
    if design.has_spring() {
        out.push_str(&format!(
            "\n[spring]\narm = \"{}\"\n",
            design.spring_arm.name()
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAPER: &str = include_str!("../../scenarios/designs/paper-original.toml");

    #[test]
    fn paper_design_parses_with_table1_values() {
        let d = parse_design(PAPER, "paper-original.toml").unwrap();
        assert_eq!(d.name, "paper-original");
        assert_eq!(d.axle, Axle::Front);
        // Table 1 with E/F x exchanged (CONVENTIONS §3).
        assert_eq!(
            d.hardpoints.upper_ball_joint,
            Vector3::new(7.8, 555.2, 99.5)
        );
        assert_eq!(
            d.hardpoints.upper_rear_pivot,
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
        d.hardpoints.tie_rod_outer.y = 571.2 + 1.0 / 3.0;
        d.hardpoints.lower_ball_joint.z = -1e-7;
        d.wheel.loaded_radius_mm = 300.0;
        d.description = "quote \" and backslash \\ and\nnewline".into();
        let text = design_to_toml(&d);
        let back = parse_design(&text, "round trip").unwrap();
        assert_eq!(back, d);
        assert_eq!(design_to_toml(&back), text);
    }

    #[test]
    fn integers_are_accepted_as_coordinates() {
        let text = PAPER.replace("[0.0, 622.0, 0.0]", "[0, 622, 0]");
        assert_ne!(text, PAPER);
        let d = parse_design(&text, "x").unwrap();
        assert_eq!(d.hardpoints.wheel_center, Vector3::new(0.0, 622.0, 0.0));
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
        d.hardpoints.lower_rear_pivot = d.hardpoints.lower_front_pivot;
        let e = d.validate().unwrap_err().to_string();
        assert!(
            e.contains("lower_rear_pivot") && e.contains("zero length"),
            "{e}"
        );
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
