//! Study configuration files (TOML) for `ridesim sensitivity` and
//! `ridesim optimize`: every key optional, defaults = the paper's setup
//! ([`StudyConfig::paper`]). Errors name the file, the key, the value and
//! what is expected. See `scenarios/optimize-paper.toml` for every key.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::kinematics::SweepRange;
use crate::optimize::config::{StudyConfig, VariableSpec, DEFAULT_BITS, DEFAULT_HALF_WIDTH_MM};
use crate::optimize::encoding::MAX_BITS;
use crate::optimize::objectives::{ObjectiveSpec, Response};
use crate::optimize::settings::{Crossover, Method, Weighting};

use super::InputError;

/// A configuration file that cannot be used, naming the file, the key or
/// value, and what is expected.
pub type ConfigError = InputError;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawConfig {
    method: Option<String>,
    seed: Option<i64>,
    reference_designs: Option<Vec<String>>,
    pick: Option<i64>,
    sweep: Option<RawSweep>,
    ga: Option<RawGa>,
    encoding: Option<RawEncoding>,
    variables: Option<Vec<RawVariable>>,
    objectives: Option<Vec<RawObjective>>,
    sensitivity: Option<RawSensitivity>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSweep {
    bump: Option<String>,
    steer: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawGa {
    population: Option<i64>,
    generations: Option<i64>,
    crossover: Option<String>,
    crossover_probability: Option<f64>,
    mutation_probability: Option<f64>,
    tournament_size: Option<i64>,
    convergence_tolerance: Option<toml::Value>,
    weighting: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawEncoding {
    bits: Option<i64>,
    half_width_mm: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawVariable {
    name: String,
    min_mm: Option<f64>,
    max_mm: Option<f64>,
    half_width_mm: Option<f64>,
    bits: Option<i64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawObjective {
    name: String,
    weight: Option<f64>,
    target: Option<f64>,
    normalizer_floor: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSensitivity {
    step_mm: Option<f64>,
    responses: Option<Vec<String>>,
}

/// Reads and validates a study configuration file. Relative paths in
/// `reference_designs` are taken relative to the file's folder.
pub fn load_study_config(path: impl AsRef<Path>) -> Result<StudyConfig, ConfigError> {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).map_err(|e| ConfigError::Read {
        kind: "configuration",
        path: path.display().to_string(),
        message: e.to_string(),
    })?;
    let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
    parse_study_config(&text, &path.display().to_string(), &base)
}

fn response_names() -> String {
    Response::all()
        .iter()
        .map(|r| r.name())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Parses a configuration from TOML text; `file` names it in errors and
/// `base_dir` resolves relative reference-design paths.
pub fn parse_study_config(
    text: &str,
    file: &str,
    base_dir: &Path,
) -> Result<StudyConfig, ConfigError> {
    let raw: RawConfig = toml::from_str(text).map_err(|e| ConfigError::Parse {
        file: file.to_string(),
        message: one_line_toml_error(text, &e),
    })?;
    let invalid = |key: String, value: String, expected: String| ConfigError::Invalid {
        file: file.to_string(),
        key,
        value,
        expected,
    };
    let mut c = StudyConfig::paper();

    if let Some(m) = raw.method {
        c.settings.method = Method::from_name(&m).ok_or_else(|| {
            invalid(
                "method".into(),
                format!("\"{m}\""),
                "\"ga\" or \"nsga2\"".into(),
            )
        })?;
    }
    if let Some(s) = raw.seed {
        c.settings.seed = u64::try_from(s)
            .map_err(|_| invalid("seed".into(), s.to_string(), "an integer >= 0".into()))?;
    }
    if let Some(p) = raw.pick {
        c.pick = Some(
            usize::try_from(p)
                .map_err(|_| invalid("pick".into(), p.to_string(), "an index >= 0".into()))?,
        );
    }
    if let Some(refs) = raw.reference_designs {
        c.reference_designs = refs
            .into_iter()
            .map(|r| {
                let p = PathBuf::from(&r);
                if p.is_absolute() {
                    p
                } else {
                    base_dir.join(p)
                }
            })
            .collect();
    }
    if let Some(sw) = raw.sweep {
        for (key, text, slot) in [
            ("sweep.bump", sw.bump, &mut c.bump),
            ("sweep.steer", sw.steer, &mut c.steer),
        ] {
            if let Some(t) = text {
                *slot = t.parse::<SweepRange>().map_err(|e| {
                    invalid(
                        key.into(),
                        format!("\"{t}\""),
                        format!("MIN:MAX:STEP in mm ({e})"),
                    )
                })?;
            }
        }
    }
    if let Some(ga) = raw.ga {
        let s = &mut c.settings;
        if let Some(p) = ga.population {
            s.population = usize::try_from(p).unwrap_or(0);
            if p < 2 {
                return Err(invalid(
                    "ga.population".into(),
                    p.to_string(),
                    "an integer >= 2".into(),
                ));
            }
        }
        if let Some(g) = ga.generations {
            if g < 1 {
                return Err(invalid(
                    "ga.generations".into(),
                    g.to_string(),
                    "an integer >= 1".into(),
                ));
            }
            s.generations = g as usize;
        }
        if let Some(x) = ga.crossover {
            s.crossover = Crossover::from_name(&x).ok_or_else(|| {
                invalid(
                    "ga.crossover".into(),
                    format!("\"{x}\""),
                    "\"single-point\", \"two-point\" or \"uniform\"".into(),
                )
            })?;
        }
        if let Some(p) = ga.crossover_probability {
            s.crossover_probability = p;
        }
        if let Some(p) = ga.mutation_probability {
            s.mutation_probability = p;
        }
        if let Some(t) = ga.tournament_size {
            if t < 1 {
                return Err(invalid(
                    "ga.tournament_size".into(),
                    t.to_string(),
                    "an integer >= 1".into(),
                ));
            }
            s.tournament_size = t as usize;
        }
        if let Some(v) = ga.convergence_tolerance {
            s.convergence_tolerance = match v {
                toml::Value::Boolean(false) => None,
                toml::Value::Float(t) if t.is_finite() && t >= 0.0 => Some(t),
                toml::Value::Integer(t) if t >= 0 => Some(t as f64),
                other => {
                    return Err(invalid(
                        "ga.convergence_tolerance".into(),
                        other.to_string(),
                        "a fraction >= 0 (0.04 = 4 %) or false (no convergence stop)".into(),
                    ))
                }
            };
        }
        if let Some(w) = ga.weighting {
            s.weighting = Weighting::from_name(&w).ok_or_else(|| {
                invalid(
                    "ga.weighting".into(),
                    format!("\"{w}\""),
                    "\"random\" or \"fixed\"".into(),
                )
            })?;
        }
    }
    let (mut bits, mut half_width) = (DEFAULT_BITS, DEFAULT_HALF_WIDTH_MM);
    if let Some(e) = raw.encoding {
        if let Some(b) = e.bits {
            bits = check_bits("encoding.bits", b).map_err(|(k, v, x)| invalid(k, v, x))?;
        }
        if let Some(h) = e.half_width_mm {
            half_width = check_half_width("encoding.half_width_mm", h)
                .map_err(|(k, v, x)| invalid(k, v, x))?;
        }
    }
    let variables = raw.variables;
    c.variables = match variables {
        None => c
            .variables
            .into_iter()
            .map(|v| VariableSpec {
                bits,
                half_width_mm: half_width,
                ..v
            })
            .collect(),
        Some(list) => {
            if list.is_empty() {
                return Err(invalid(
                    "variables".into(),
                    "[]".into(),
                    "at least one variable".into(),
                ));
            }
            let mut out: Vec<VariableSpec> = Vec::with_capacity(list.len());
            for (i, rv) in list.into_iter().enumerate() {
                let key = |k: &str| format!("variables[{i}].{k}");
                let (point, axis) = VariableSpec::parse_name(&rv.name)
                    .map_err(|why| invalid(key("name"), format!("\"{}\"", rv.name), why))?;
                let mut v = VariableSpec::new(&point, axis);
                v.bits = match rv.bits {
                    Some(b) => check_bits(&key("bits"), b).map_err(|(k, v, x)| invalid(k, v, x))?,
                    None => bits,
                };
                v.half_width_mm = match rv.half_width_mm {
                    Some(h) => check_half_width(&key("half_width_mm"), h)
                        .map_err(|(k, v, x)| invalid(k, v, x))?,
                    None => half_width,
                };
                for (k, val) in [("min_mm", rv.min_mm), ("max_mm", rv.max_mm)] {
                    if let Some(x) = val {
                        if !x.is_finite() {
                            return Err(invalid(
                                key(k),
                                x.to_string(),
                                "a finite number (mm)".into(),
                            ));
                        }
                    }
                }
                if let (Some(lo), Some(hi)) = (rv.min_mm, rv.max_mm) {
                    if lo >= hi {
                        return Err(invalid(
                            key("min_mm"),
                            format!("{lo} (max_mm = {hi})"),
                            "min_mm < max_mm".into(),
                        ));
                    }
                }
                if rv.half_width_mm.is_some() && (rv.min_mm.is_some() || rv.max_mm.is_some()) {
                    return Err(invalid(
                        key("half_width_mm"),
                        format!(
                            "{} with min_mm/max_mm for \"{}\"",
                            rv.half_width_mm.unwrap_or_default(),
                            rv.name
                        ),
                        "either half_width_mm (bounds around the design value) or min_mm/max_mm (absolute bounds), not both".into(),
                    ));
                }
                v.min_mm = rv.min_mm;
                v.max_mm = rv.max_mm;
                if out.iter().any(|o| o.name() == v.name()) {
                    return Err(invalid(
                        key("name"),
                        format!("\"{}\"", rv.name),
                        "each variable at most once".into(),
                    ));
                }
                out.push(v);
            }
            out
        }
    };
    if let Some(list) = raw.objectives {
        if list.is_empty() {
            return Err(invalid(
                "objectives".into(),
                "[]".into(),
                "at least one objective".into(),
            ));
        }
        let mut out: Vec<ObjectiveSpec> = Vec::with_capacity(list.len());
        for (i, ro) in list.into_iter().enumerate() {
            let key = |k: &str| format!("objectives[{i}].{k}");
            let response = Response::from_name(&ro.name).ok_or_else(|| {
                invalid(
                    key("name"),
                    format!("\"{}\"", ro.name),
                    format!("one of {}", response_names()),
                )
            })?;
            let mut o = ObjectiveSpec::new(response);
            if let Some(w) = ro.weight {
                if !(w.is_finite() && w > 0.0) {
                    return Err(invalid(
                        key("weight"),
                        w.to_string(),
                        "a finite number > 0".into(),
                    ));
                }
                o.weight = w;
            }
            if let Some(t) = ro.target {
                if !t.is_finite() {
                    return Err(invalid(
                        key("target"),
                        t.to_string(),
                        "a finite number".into(),
                    ));
                }
                o.target = Some(t);
            }
            if let Some(f) = ro.normalizer_floor {
                if !(f.is_finite() && f > 0.0) {
                    return Err(invalid(
                        key("normalizer_floor"),
                        f.to_string(),
                        "a finite number > 0".into(),
                    ));
                }
                o.normalizer_floor = f;
            }
            if out.iter().any(|p| p.response == o.response) {
                return Err(invalid(
                    key("name"),
                    format!("\"{}\"", ro.name),
                    "each objective at most once".into(),
                ));
            }
            out.push(o);
        }
        c.objectives = out;
    }
    c.settings.objective_weights = c.objectives.iter().map(|o| o.weight).collect();
    if let Some(s) = raw.sensitivity {
        if let Some(h) = s.step_mm {
            if !(h.is_finite() && h > 0.0) {
                return Err(invalid(
                    "sensitivity.step_mm".into(),
                    h.to_string(),
                    "a step > 0 mm".into(),
                ));
            }
            c.sensitivity_step_mm = h;
        }
        if let Some(list) = s.responses {
            if list.is_empty() {
                return Err(invalid(
                    "sensitivity.responses".into(),
                    "[]".into(),
                    "at least one response".into(),
                ));
            }
            c.sensitivity_responses = list
                .iter()
                .enumerate()
                .map(|(i, n)| {
                    Response::from_name(n).ok_or_else(|| {
                        invalid(
                            format!("sensitivity.responses[{i}]"),
                            format!("\"{n}\""),
                            format!("one of {}", response_names()),
                        )
                    })
                })
                .collect::<Result<_, _>>()?;
        }
    }
    // The engine's own checks (probabilities, ...), under the file's key names.
    c.settings.validate(c.objectives.len()).map_err(|e| {
        invalid(
            e.key
                .split(" x ")
                .map(|k| format!("ga.{k}"))
                .collect::<Vec<_>>()
                .join(" x "),
            e.value,
            e.expected,
        )
    })?;
    Ok(c)
}

/// A TOML error on one line, as the scenario loader writes it: "not valid
/// TOML at line L, column C (`<the line, trimmed>`): <the message's first
/// line>" (the toml crate's own text spans several lines with a caret).
fn one_line_toml_error(text: &str, e: &toml::de::Error) -> String {
    let at = e
        .span()
        .map(|span| {
            let mut start = span.start.min(text.len());
            while !text.is_char_boundary(start) {
                start -= 1;
            }
            let before = &text[..start];
            let line = before.matches('\n').count() + 1;
            let column = before[before.rfind('\n').map_or(0, |i| i + 1)..]
                .chars()
                .count()
                + 1;
            let source = text.lines().nth(line - 1).unwrap_or("").trim();
            format!(" at line {line}, column {column} (`{source}`)")
        })
        .unwrap_or_default();
    let message = e.message().trim().lines().next().unwrap_or("").trim();
    format!("not valid TOML{at}: {message}")
}

type KeyError = (String, String, String);

fn check_bits(key: &str, b: i64) -> Result<u32, KeyError> {
    if (1..=MAX_BITS as i64).contains(&b) {
        Ok(b as u32)
    } else {
        Err((
            key.to_string(),
            b.to_string(),
            format!("an integer in 1..={MAX_BITS}"),
        ))
    }
}

fn check_half_width(key: &str, h: f64) -> Result<f64, KeyError> {
    if h.is_finite() && h > 0.0 {
        Ok(h)
    } else {
        Err((key.to_string(), h.to_string(), "a half-width > 0 mm".into()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<StudyConfig, ConfigError> {
        parse_study_config(text, "test.toml", Path::new("cfg"))
    }

    #[test]
    fn empty_file_is_the_paper_setup() {
        let c = parse("").unwrap();
        let mut paper = StudyConfig::paper();
        paper.reference_designs = c.reference_designs.clone();
        assert_eq!(c, paper);
    }

    #[test]
    fn keys_are_read() {
        let c = parse(
            r#"
method = "nsga2"
seed = 7
pick = 3
reference_designs = ["designs/x.toml"]
[sweep]
bump = "-20:20:2"
[ga]
population = 40
generations = 10
crossover = "uniform"
convergence_tolerance = false
weighting = "fixed"
[encoding]
bits = 10
[[variables]]
name = "tie_rod_inner.x"
min_mm = -75.0
[[variables]]
name = "spring_lower.z"
bits = 4
half_width_mm = 3.0
[[objectives]]
name = "kpi_static_deg"
weight = 2.0
target = 9.0
[[objectives]]
name = "caster_range_deg"
normalizer_floor = 0.05
[sensitivity]
step_mm = 0.25
responses = ["toe_range_deg"]
"#,
        )
        .unwrap();
        assert_eq!(c.settings.method, Method::Nsga2);
        assert_eq!((c.settings.seed, c.pick), (7, Some(3)));
        assert_eq!(
            c.reference_designs,
            vec![PathBuf::from("cfg/designs/x.toml")]
        );
        assert_eq!(c.bump.len(), 21);
        assert_eq!((c.settings.population, c.settings.generations), (40, 10));
        assert_eq!(c.settings.crossover, Crossover::Uniform);
        assert_eq!(c.settings.convergence_tolerance, None);
        assert_eq!(c.variables.len(), 2);
        assert_eq!(
            (c.variables[0].bits, c.variables[0].min_mm),
            (10, Some(-75.0))
        );
        assert_eq!(
            (c.variables[1].bits, c.variables[1].half_width_mm),
            (4, 3.0)
        );
        assert_eq!(c.objectives[0].name(), "kpi_static_deg");
        assert_eq!(c.settings.objective_weights, vec![2.0, 1.0]);
        assert_eq!(c.objectives[1].normalizer_floor, 0.05);
        assert_eq!(c.sensitivity_step_mm, 0.25);
    }

    #[test]
    fn bad_values_name_the_key_and_value() {
        let cases = [
            (
                "[[variables]]\nname = \"lower_front_pivot.w\"",
                "variables[0].name",
                "`w` is unknown",
            ),
            (
                "[[variables]]\nname = \"lower_frnt_pivot.y\"",
                "variables[0].name",
                "lower_frnt_pivot",
            ),
            (
                "[[variables]]\nname = \"tie_rod_outer.y\"\nmin_mm = 5.0\nmax_mm = 5.0",
                "variables[0].min_mm",
                "min_mm < max_mm",
            ),
            (
                "[[variables]]\nname = \"tie_rod_outer.y\"\nbits = 0",
                "variables[0].bits",
                "1..=32",
            ),
            ("[encoding]\nbits = 33", "encoding.bits", "33"),
            ("[ga]\npopulation = 1", "ga.population", ">= 2"),
            (
                "[ga]\nmutation_probability = 2.0",
                "ga.mutation_probability",
                "0..=1",
            ),
            (
                "[[objectives]]\nname = \"toe_sum_deg\"",
                "objectives[0].name",
                "toe_range_deg",
            ),
            ("method = \"pso\"", "method", "nsga2"),
            ("[sweep]\nbump = \"-30:30:0\"", "sweep.bump", "step"),
        ];
        for (text, key, hint) in cases {
            let e = parse(text).unwrap_err().to_string();
            assert!(e.starts_with("test.toml: "), "{e}");
            assert!(e.contains(key) && e.contains(hint), "{text:?}: {e}");
        }
        let e = parse("[ga]\npopulation = 10000\ngenerations = 100000")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("ga.population x ga.generations")
                && e.contains("1000000000 evaluations requested"),
            "{e}"
        );
        let e = parse("[ga]\ngenerations = 1000000000")
            .unwrap_err()
            .to_string();
        assert!(e.contains("`ga.generations` = 1000000000"), "{e}");
        let e =
            parse("[[variables]]\nname = \"tie_rod_outer.y\"\nmin_mm = 1.0\nhalf_width_mm = 3.0")
                .unwrap_err()
                .to_string();
        assert!(
            e.contains("variables[0].half_width_mm") && e.contains("tie_rod_outer.y"),
            "{e}"
        );
        let e = parse("[[variables]]\nname = \"lower_front_pivot\"")
            .unwrap_err()
            .to_string();
        assert!(!e.contains("expected expected"), "{e}");
        assert!(e.contains("expected \"hardpoint.axis\""), "{e}");
        let e = parse("[ga]\npopulaton = 5").unwrap_err().to_string();
        assert!(e.contains("populaton"), "unknown keys are named: {e}");
    }

    #[test]
    fn toml_errors_are_one_line_with_line_column_and_source() {
        // Line 2 of each text is the bad one; the column is where the value
        // (or the unknown key) starts, counted from 1.
        let cases = [
            (
                "method = \"ga\"\nseed = 1.5",
                "line 2, column 8 (`seed = 1.5`)",
            ),
            ("[ga]\npopulaton = 5", "line 2, column 1 (`populaton = 5`)"),
            ("[sweep]\n  bump = 5", "line 2, column 10 (`bump = 5`)"),
        ];
        for (text, at) in cases {
            let e = parse(text).unwrap_err().to_string();
            assert!(!e.contains('\n'), "one line: {e:?}");
            assert!(e.starts_with("test.toml: not valid TOML at "), "{e}");
            assert!(e.contains(at), "{text:?}: {e}");
        }
    }
}
