//! The configuration of a hardpoint study (sensitivity and optimization):
//! design variables, objectives, sweeps, engine settings and reference
//! designs. [`StudyConfig::paper`] is the paper's setup (sections 2.4,
//! 3.1-3.2); `scenarios/optimize-paper.toml` spells the same out as a file
//! (loaded by `crate::config::optimize`).

use std::path::PathBuf;

use crate::kinematics::{SweepRange, HARDPOINT_KEYS, SPRING_KEYS};

use super::objectives::{default_sensitivity_responses, paper_objectives, ObjectiveSpec, Response};
use super::settings::Settings;

/// A coordinate axis (CONVENTIONS §1: x rearward, y outboard, z up).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    pub fn name(self) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Y => "y",
            Axis::Z => "z",
        }
    }

    pub fn from_name(s: &str) -> Option<Axis> {
        match s {
            "x" => Some(Axis::X),
            "y" => Some(Axis::Y),
            "z" => Some(Axis::Z),
            _ => None,
        }
    }

    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }
}

/// Default bits per variable (the paper's eight).
pub const DEFAULT_BITS: u32 = 8;
/// Default half-width of a variable's bounds around the design value, mm.
pub const DEFAULT_HALF_WIDTH_MM: f64 = 10.0;
/// Default central-difference step of the sensitivity, mm (+- this).
pub const DEFAULT_SENSITIVITY_STEP_MM: f64 = 0.5;

/// One design variable: a coordinate of a hardpoint, `"key.axis"`.
#[derive(Debug, Clone, PartialEq)]
pub struct VariableSpec {
    /// A hardpoint key (CONVENTIONS §2), e.g. `lower_front_pivot`.
    pub point: String,
    pub axis: Axis,
    /// Absolute bounds in mm; where one is `None` it is the design value
    /// -/+ `half_width_mm`.
    pub min_mm: Option<f64>,
    pub max_mm: Option<f64>,
    pub half_width_mm: f64,
    pub bits: u32,
}

impl VariableSpec {
    pub fn new(point: &str, axis: Axis) -> VariableSpec {
        VariableSpec {
            point: point.to_string(),
            axis,
            min_mm: None,
            max_mm: None,
            half_width_mm: DEFAULT_HALF_WIDTH_MM,
            bits: DEFAULT_BITS,
        }
    }

    /// `"lower_front_pivot.y"`.
    pub fn name(&self) -> String {
        format!("{}.{}", self.point, self.axis.name())
    }

    /// The CSV column of the variable, `lower_front_pivot_y_mm`.
    pub fn column(&self) -> String {
        format!("{}_{}_mm", self.point, self.axis.name())
    }

    /// Splits `"key.axis"`, checking that the key is a hardpoint and the axis
    /// x, y or z; the error says what is expected (without the word
    /// "expected", which the caller's message supplies).
    pub fn parse_name(name: &str) -> Result<(String, Axis), String> {
        let Some((point, axis)) = name.rsplit_once('.') else {
            return Err("\"hardpoint.axis\", e.g. \"lower_front_pivot.y\"".into());
        };
        if !HARDPOINT_KEYS.contains(&point) && !SPRING_KEYS.contains(&point) {
            let known: Vec<&str> = HARDPOINT_KEYS
                .iter()
                .chain(SPRING_KEYS.iter())
                .copied()
                .collect();
            return Err(format!(
                "a hardpoint key before the dot (`{point}` is unknown): one of {}",
                known.join(", ")
            ));
        }
        let Some(axis) = Axis::from_name(axis) else {
            return Err(format!(
                "an axis x, y or z after the dot (`{axis}` is unknown)"
            ));
        };
        Ok((point.to_string(), axis))
    }

    /// The bounds for a design whose coordinate is `design_value`.
    pub fn bounds(&self, design_value: f64) -> (f64, f64) {
        (
            self.min_mm.unwrap_or(design_value - self.half_width_mm),
            self.max_mm.unwrap_or(design_value + self.half_width_mm),
        )
    }
}

/// The paper's ten variables: y and z of A, C, D, F and G (section 3.2).
pub fn paper_variables() -> Vec<VariableSpec> {
    [
        "lower_front_pivot",
        "lower_rear_pivot",
        "upper_front_pivot",
        "upper_rear_pivot",
        "tie_rod_outer",
    ]
    .iter()
    .flat_map(|p| [VariableSpec::new(p, Axis::Y), VariableSpec::new(p, Axis::Z)])
    .collect()
}

/// Everything a sensitivity study or an optimization run needs besides the design.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyConfig {
    /// The variables (sensitivity: the rows; optimization: the chromosome).
    pub variables: Vec<VariableSpec>,
    pub objectives: Vec<ObjectiveSpec>,
    /// The bump sweep the responses and objectives are taken over.
    pub bump: SweepRange,
    /// The steer sweep a front design must assemble over to be feasible.
    pub steer: SweepRange,
    /// Engine settings; `objective_weights` mirror the objectives' weights.
    pub settings: Settings,
    /// Designs drawn beside the original and the optimized one in the
    /// comparison plot (missing files are skipped with a note).
    pub reference_designs: Vec<PathBuf>,
    /// NSGA-II: the index into the front written to `optimized.toml`;
    /// `None` = the member with the least summary objective.
    pub pick: Option<usize>,
    pub sensitivity_step_mm: f64,
    pub sensitivity_responses: Vec<Response>,
}

impl StudyConfig {
    /// The paper's setup: ten variables of 8 bits over +-10 mm, toe and camber
    /// ranges over bump -30..30 mm in 1 mm steps, steer -30..30 mm in 2.5 mm
    /// steps, population 100 x 200 generations, tournament 3, single-point
    /// crossover 0.8, mutation 1 %, random weights, 4 % stop; the shipped
    /// paper-optimized design as reference.
    pub fn paper() -> StudyConfig {
        let objectives = paper_objectives();
        let settings = Settings {
            objective_weights: objectives.iter().map(|o| o.weight).collect(),
            ..Settings::default()
        };
        StudyConfig {
            variables: paper_variables(),
            objectives,
            bump: SweepRange::paper_bump(),
            steer: SweepRange::default_steer(),
            settings,
            reference_designs: vec![PathBuf::from("scenarios/designs/paper-optimized.toml")],
            pick: None,
            sensitivity_step_mm: DEFAULT_SENSITIVITY_STEP_MM,
            sensitivity_responses: default_sensitivity_responses(),
        }
    }
}

impl Default for StudyConfig {
    fn default() -> Self {
        StudyConfig::paper()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variable_names_parse_and_name_errors_say_what_is_wrong() {
        assert_eq!(
            VariableSpec::parse_name("tie_rod_outer.z"),
            Ok(("tie_rod_outer".to_string(), Axis::Z))
        );
        assert!(VariableSpec::parse_name("tie_rod_outr.z")
            .unwrap_err()
            .contains("tie_rod_outr"));
        assert!(VariableSpec::parse_name("tie_rod_outer.w")
            .unwrap_err()
            .contains("`w`"));
        assert!(VariableSpec::parse_name("tie_rod_outer").is_err());
        let v = VariableSpec::new("tie_rod_outer", Axis::Y);
        assert_eq!(v.bounds(571.2), (561.2, 581.2));
        assert_eq!(v.column(), "tie_rod_outer_y_mm");
    }

    #[test]
    fn paper_setup_has_the_ten_variables_of_table_3() {
        let names: Vec<String> = paper_variables().iter().map(|v| v.name()).collect();
        assert_eq!(names.len(), 10);
        assert_eq!(names[0], "lower_front_pivot.y");
        assert_eq!(names[9], "tie_rod_outer.z");
        let c = StudyConfig::paper();
        assert_eq!(c.settings.objective_weights, vec![1.0, 1.0]);
        assert_eq!(c.sensitivity_responses.len(), 8);
    }
}
