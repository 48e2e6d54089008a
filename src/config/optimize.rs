//! Study configuration files (TOML) for `ridesim sensitivity` and
//! `ridesim optimize`: every key optional, defaults = the paper's setup
//! ([`StudyConfig::paper`]). Errors name the file, the key, the value and
//! what is expected. See `scenarios/optimize-paper.toml` for every key.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::field::FieldError;
use crate::kinematics::SweepRange;
use crate::optimize::config::{
    DesignVariable, StudyConfig, VariableSpec, DEFAULT_BITS, DEFAULT_HALF_WIDTH_MM,
};
use crate::optimize::encoding::check_bits;
use crate::optimize::objectives::{ObjectiveKind, ObjectiveSpec, Response, RideMeasure};
use crate::optimize::sensitivity::check_step;
use crate::optimize::settings::{Crossover, Method, Settings, Weighting};
use crate::optimize::summary_metrics::{metric_names, SummaryBound};

use super::optimize_ride::RawRide;
use super::{parse_toml, InputError};

/// The grammar of a study configuration file.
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
    constraints: Option<RawConstraints>,
    ride: Option<RawRide>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawConstraints {
    inner_points_inboard: Option<bool>,
    min_link_length_mm: Option<f64>,
    max_wheelbase_change_mm: Option<f64>,
    max_caster_range_deg: Option<f64>,
    max_kpi_range_deg: Option<f64>,
    max_scrub_radius_mm: Option<f64>,
    static_tolerance_deg: Option<f64>,
    /// Bounds on suspension-summary metrics, `"anti_dive_pct >= 10"`.
    summary: Option<Vec<String>>,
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
pub fn load_study_config(path: impl AsRef<Path>) -> Result<StudyConfig, InputError> {
    let path = path.as_ref();
    let text =
        crate::io::read_input_text(path).map_err(|e| InputError::read("configuration", path, e))?;
    let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
    parse_study_config(&text, &path.display().to_string(), &base)
}

/// Parses a configuration from TOML text; `file` names it in errors and
/// `base_dir` resolves relative reference-design paths.
pub fn parse_study_config(
    text: &str,
    file: &str,
    base_dir: &Path,
) -> Result<StudyConfig, InputError> {
    // A TOML error on one line, as the scenario loader writes it: "not
    // valid TOML at line L, column C (`<the line>`): <the message's first
    // line>" (the toml crate's own text spans several lines with a caret).
    // An unknown key is named as such, with its table.
    let raw: RawConfig = parse_toml(text).map_err(|(syntax, _)| InputError::Parse {
        file: file.to_string(),
        message: match super::unknown_field(&syntax.message) {
            Some((key, expected)) => {
                let key = match super::table_at(text, syntax.line) {
                    Some(table) => format!("{table}.{key}"),
                    None => key,
                };
                format!("unknown key `{key}`{}: expected {expected}", syntax.at())
            }
            None => format!("not valid TOML{}: {}", syntax.at(), syntax.message),
        },
    })?;
    raw.into_study_config(base_dir)
        .map_err(|field| InputError::invalid(file, field))
}

fn response_names() -> String {
    Response::all()
        .iter()
        .map(|r| r.name())
        .collect::<Vec<_>>()
        .join(", ")
}

/// The objective names: the bump responses, the ride measures and the
/// suspension-summary metrics.
fn objective_names() -> String {
    format!(
        "{}, {}, or a suspension-summary metric: {}",
        response_names(),
        RideMeasure::ALL.map(|m| m.name()).join(", "),
        metric_names()
    )
}

/// A domain check's error with the value as the file gave it (an integer
/// the domain type cannot hold is checked as 0).
fn as_written(raw: i64) -> impl FnOnce(FieldError) -> FieldError {
    move |e| FieldError {
        value: raw.to_string(),
        ..e
    }
}

impl RawConfig {
    /// The study of the file's keys over [`StudyConfig::paper`]; each value
    /// is checked by the type it sets, in the file's order. `base_dir`
    /// resolves relative reference-design paths.
    fn into_study_config(self, base_dir: &Path) -> Result<StudyConfig, FieldError> {
        let mut c = StudyConfig::paper();
        if let Some(m) = self.method {
            c.settings.method = Method::from_name(&m).ok_or_else(|| {
                FieldError::new("method", format!("\"{m}\""), "\"ga\" or \"nsga2\"")
            })?;
        }
        if let Some(s) = self.seed {
            c.settings.seed = u64::try_from(s)
                .map_err(|_| FieldError::new("seed", s.to_string(), "an integer >= 0"))?;
        }
        if let Some(p) = self.pick {
            c.pick = Some(
                usize::try_from(p)
                    .map_err(|_| FieldError::new("pick", p.to_string(), "an index >= 0"))?,
            );
        }
        if let Some(refs) = self.reference_designs {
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
        if let Some(sw) = self.sweep {
            for (key, text, slot) in [
                ("sweep.bump", sw.bump, &mut c.bump),
                ("sweep.steer", sw.steer, &mut c.steer),
            ] {
                if let Some(t) = text {
                    *slot = t.parse::<SweepRange>().map_err(|e| {
                        FieldError::new(
                            key,
                            format!("\"{t}\""),
                            format!("MIN:MAX:STEP in mm ({e})"),
                        )
                    })?;
                }
            }
        }
        if let Some(ga) = self.ga {
            ga.apply(&mut c.settings).map_err(|e| e.within("ga"))?;
        }
        let (mut bits, mut half_width) = (DEFAULT_BITS, DEFAULT_HALF_WIDTH_MM);
        if let Some(e) = self.encoding {
            if let Some(b) = e.bits {
                bits = checked_bits(b).map_err(|e| e.within("encoding"))?;
            }
            if let Some(h) = e.half_width_mm {
                half_width = VariableSpec::check_half_width(h).map_err(|e| e.within("encoding"))?;
            }
        }
        c.variables = match self.variables {
            None => c
                .variables
                .into_iter()
                .map(|v| VariableSpec {
                    bits,
                    half_width_mm: half_width,
                    ..v
                })
                .collect(),
            Some(list) => variables(list, bits, half_width)?,
        };
        if let Some(list) = self.objectives {
            c.objectives = objectives(list)?;
        }
        if let Some(r) = self.ride {
            c.ride = Some(r.into_setting(base_dir)?);
        }
        if c.ride.is_none() {
            if let Some((i, o)) = c.objectives.iter().enumerate().find(|(_, o)| o.is_ride()) {
                return Err(FieldError::new(
                    format!("objectives[{i}].name"),
                    format!("\"{}\"", o.name()),
                    "a [ride] table (scenario = \"...\") for a ride objective: the ride scenario whose road and car it is taken on",
                ));
            }
        }
        c.settings.objective_weights = c.objectives.iter().map(|o| o.weight).collect();
        if let Some(s) = self.sensitivity {
            if let Some(h) = s.step_mm {
                c.sensitivity_step_mm = check_step(h).map_err(|e| e.within("sensitivity"))?;
            }
            if let Some(list) = s.responses {
                if list.is_empty() {
                    return Err(FieldError::new(
                        "sensitivity.responses",
                        "[]",
                        "at least one response",
                    ));
                }
                c.sensitivity_responses = list
                    .iter()
                    .enumerate()
                    .map(|(i, n)| {
                        Response::from_name(n).ok_or_else(|| {
                            FieldError::new(
                                format!("sensitivity.responses[{i}]"),
                                format!("\"{n}\""),
                                format!("one of {}", response_names()),
                            )
                        })
                    })
                    .collect::<Result<_, _>>()?;
            }
        }
        if let Some(k) = self.constraints {
            let l = &mut c.constraints;
            if let Some(v) = k.inner_points_inboard {
                l.inner_points_inboard = v;
            }
            for (value, slot) in [
                (k.min_link_length_mm, &mut l.min_link_length_mm),
                (k.max_wheelbase_change_mm, &mut l.max_wheelbase_change_mm),
                (k.max_caster_range_deg, &mut l.max_caster_range_deg),
                (k.max_kpi_range_deg, &mut l.max_kpi_range_deg),
                (k.max_scrub_radius_mm, &mut l.max_scrub_radius_mm),
                (k.static_tolerance_deg, &mut l.static_tolerance_deg),
            ] {
                if let Some(v) = value {
                    *slot = v;
                }
            }
            for (i, text) in k.summary.unwrap_or_default().iter().enumerate() {
                let bound = SummaryBound::parse(text).map_err(|why| {
                    FieldError::new(
                        format!("constraints.summary[{i}]"),
                        format!("{text:?}"),
                        why,
                    )
                })?;
                l.summary.push(bound);
            }
            c.constraints
                .validate()
                .map_err(|e| e.within("constraints"))?;
        }
        // The engine's own checks (probabilities, ...), under the file's key names.
        c.settings
            .validate(c.objectives.len())
            .map_err(|e| FieldError {
                key: e
                    .key
                    .split(" x ")
                    .map(|k| format!("ga.{k}"))
                    .collect::<Vec<_>>()
                    .join(" x "),
                ..e
            })?;
        Ok(c)
    }
}

/// A bit count as written (`bits` key).
fn checked_bits(b: i64) -> Result<u32, FieldError> {
    check_bits(u32::try_from(b).unwrap_or(0)).map_err(as_written(b))
}

impl RawGa {
    /// Sets the `[ga]` keys given, each checked by [`Settings`] (the
    /// probabilities, and the evaluation count, by [`Settings::validate`]
    /// once the whole file is read).
    fn apply(self, s: &mut Settings) -> Result<(), FieldError> {
        if let Some(p) = self.population {
            s.population = Settings::check_population(usize::try_from(p).unwrap_or(0))
                .map_err(as_written(p))?;
        }
        if let Some(g) = self.generations {
            s.generations = Settings::check_generations(usize::try_from(g).unwrap_or(0))
                .map_err(as_written(g))?;
        }
        if let Some(x) = self.crossover {
            s.crossover = Crossover::from_name(&x).ok_or_else(|| {
                FieldError::new(
                    "crossover",
                    format!("\"{x}\""),
                    "\"single-point\", \"two-point\" or \"uniform\"",
                )
            })?;
        }
        if let Some(p) = self.crossover_probability {
            s.crossover_probability = p;
        }
        if let Some(p) = self.mutation_probability {
            s.mutation_probability = p;
        }
        if let Some(t) = self.tournament_size {
            s.tournament_size = Settings::check_tournament_size(usize::try_from(t).unwrap_or(0))
                .map_err(as_written(t))?;
        }
        if let Some(v) = self.convergence_tolerance {
            let tolerance = match v {
                toml::Value::Boolean(false) => Some(None),
                toml::Value::Float(t) => Some(Some(t)),
                toml::Value::Integer(t) => Some(Some(t as f64)),
                _ => None,
            };
            s.convergence_tolerance = match tolerance {
                Some(None) => None,
                Some(Some(t)) if Settings::check_convergence_tolerance(t).is_ok() => Some(t),
                _ => {
                    return Err(FieldError::new(
                        "convergence_tolerance",
                        v.to_string(),
                        "a fraction >= 0 (0.04 = 4 %) or false (no convergence stop)",
                    ))
                }
            };
        }
        if let Some(w) = self.weighting {
            s.weighting = Weighting::from_name(&w).ok_or_else(|| {
                FieldError::new("weighting", format!("\"{w}\""), "\"random\" or \"fixed\"")
            })?;
        }
        Ok(())
    }
}

/// The `[[variables]]`: each name resolved once to its point and axis,
/// `bits` and `half_width` the defaults of those that give none.
fn variables(
    list: Vec<RawVariable>,
    bits: u32,
    half_width: f64,
) -> Result<Vec<VariableSpec>, FieldError> {
    if list.is_empty() {
        return Err(FieldError::new("variables", "[]", "at least one variable"));
    }
    let mut out: Vec<VariableSpec> = Vec::with_capacity(list.len());
    for (i, rv) in list.into_iter().enumerate() {
        let table = format!("variables[{i}]");
        let variable = DesignVariable::from_name(&rv.name).map_err(|why| {
            FieldError::new("name", format!("\"{}\"", rv.name), why).within(&table)
        })?;
        let v = VariableSpec {
            variable,
            bits: match rv.bits {
                Some(b) => checked_bits(b).map_err(|e| e.within(&table))?,
                None => bits,
            },
            half_width_mm: rv.half_width_mm.unwrap_or(half_width),
            min_mm: rv.min_mm,
            max_mm: rv.max_mm,
        };
        v.validate().map_err(|e| e.within(&table))?;
        if rv.half_width_mm.is_some() && (rv.min_mm.is_some() || rv.max_mm.is_some()) {
            return Err(FieldError::new(
                "half_width_mm",
                format!(
                    "{} with min_mm/max_mm for \"{}\"",
                    rv.half_width_mm.unwrap_or_default(),
                    rv.name
                ),
                "either half_width_mm (bounds around the design value) or min_mm/max_mm (absolute bounds), not both",
            )
            .within(&table));
        }
        if out.iter().any(|o| o.variable == v.variable) {
            return Err(FieldError::new(
                "name",
                format!("\"{}\"", rv.name),
                "each variable at most once",
            )
            .within(&table));
        }
        out.push(v);
    }
    Ok(out)
}

/// The `[[objectives]]`.
fn objectives(list: Vec<RawObjective>) -> Result<Vec<ObjectiveSpec>, FieldError> {
    if list.is_empty() {
        return Err(FieldError::new(
            "objectives",
            "[]",
            "at least one objective",
        ));
    }
    let mut out: Vec<ObjectiveSpec> = Vec::with_capacity(list.len());
    for (i, ro) in list.into_iter().enumerate() {
        let table = format!("objectives[{i}]");
        let kind = ObjectiveKind::from_name(&ro.name).ok_or_else(|| {
            FieldError::new(
                "name",
                format!("\"{}\"", ro.name),
                format!("one of {}", objective_names()),
            )
            .within(&table)
        })?;
        let mut o = ObjectiveSpec::of(kind);
        o.weight = ro.weight.unwrap_or(o.weight);
        o.target = ro.target;
        o.normalizer_floor = ro.normalizer_floor.unwrap_or(o.normalizer_floor);
        o.validate().map_err(|e| e.within(&table))?;
        if out.iter().any(|p| p.kind == o.kind) {
            return Err(FieldError::new(
                "name",
                format!("\"{}\"", ro.name),
                "each objective at most once",
            )
            .within(&table));
        }
        out.push(o);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<StudyConfig, InputError> {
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
        // Issue 16 item 18: an unknown key said "not valid TOML".
        let e = parse("[ga]\npopulaton = 5").unwrap_err().to_string();
        assert!(
            e.starts_with("test.toml: unknown key `ga.populaton` at line 2, column 1 (`populaton = 5`): expected one of ")
                && e.contains("population"),
            "unknown keys are named: {e}"
        );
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
