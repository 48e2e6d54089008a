//! The configuration of a hardpoint study (sensitivity and optimization):
//! design variables, objectives, sweeps, engine settings and reference
//! designs. [`StudyConfig::paper`] is the paper's setup (sections 2.4,
//! 3.1-3.2); `scenarios/optimize-paper.toml` spells the same out as a file
//! (read by the `config` layer).

use std::path::PathBuf;

use crate::field::FieldError;
use crate::kinematics::{Axis, Hardpoint, Hardpoints, SweepRange};

use super::constraints::Constraints;
use super::encoding::check_bits;
use super::objectives::{default_sensitivity_responses, paper_objectives, ObjectiveSpec, Response};
use super::ride::RideContext;
use super::settings::Settings;

/// Default bits per variable (the paper's eight).
pub const DEFAULT_BITS: u32 = 8;
/// Default half-width of a variable's bounds around the design value, mm.
pub const DEFAULT_HALF_WIDTH_MM: f64 = 10.0;
/// Default central-difference step of the sensitivity, mm (+- this).
pub const DEFAULT_SENSITIVITY_STEP_MM: f64 = 0.5;

/// A design variable: one coordinate of one hardpoint, resolved once from
/// its name `"hardpoint.axis"` (e.g. `"lower_front_pivot.y"`), so that
/// setting it in a design is an index, not a string match.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct DesignVariable {
    pub point: Hardpoint,
    pub axis: Axis,
}

impl DesignVariable {
    pub const fn new(point: Hardpoint, axis: Axis) -> DesignVariable {
        DesignVariable { point, axis }
    }

    /// Parses `"key.axis"`, checking that the key is a hardpoint and the
    /// axis x, y or z; the error says what is expected (without the word
    /// "expected", which the caller's message supplies).
    pub fn from_name(name: &str) -> Result<DesignVariable, String> {
        let Some((point, axis)) = name.rsplit_once('.') else {
            return Err(format!(
                "\"hardpoint.axis\", e.g. \"{}\"",
                DesignVariable::new(Hardpoint::LowerFrontPivot, Axis::Y)
            ));
        };
        let Some(point) = Hardpoint::from_name(point) else {
            return Err(format!(
                "a hardpoint key before the dot (`{point}` is unknown): one of {}",
                Hardpoint::NAMES.join(", ")
            ));
        };
        let Some(axis) = Axis::from_name(axis) else {
            return Err(format!(
                "an axis x, y or z after the dot (`{axis}` is unknown)"
            ));
        };
        Ok(DesignVariable { point, axis })
    }

    /// `"lower_front_pivot.y"`.
    pub fn name(&self) -> String {
        self.to_string()
    }

    /// The CSV column of the variable, `lower_front_pivot_y_mm`.
    pub fn column(&self) -> String {
        format!("{}_{}_mm", self.point, self.axis.name())
    }

    /// The variable's value in `hardpoints`; `None` for an absent spring end.
    pub fn value_in(&self, hardpoints: &Hardpoints) -> Option<f64> {
        hardpoints.coordinate(self.point, self.axis)
    }

    /// Sets the variable in `hardpoints` (nothing for an absent spring end).
    pub fn set_in(&self, hardpoints: &mut Hardpoints, value_mm: f64) {
        if let Some(p) = hardpoints.get_mut(self.point) {
            p[self.axis.index()] = value_mm;
        }
    }
}

impl std::fmt::Display for DesignVariable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}.{}", self.point, self.axis.name())
    }
}

/// One design variable of a study, with its bounds and bits.
#[derive(Debug, Clone, PartialEq)]
pub struct VariableSpec {
    pub variable: DesignVariable,
    /// Absolute bounds in mm; where one is `None` it is the design value
    /// -/+ `half_width_mm`.
    pub min_mm: Option<f64>,
    pub max_mm: Option<f64>,
    pub half_width_mm: f64,
    pub bits: u32,
}

impl VariableSpec {
    /// The variable with the default bits and half-width.
    pub fn new(variable: DesignVariable) -> VariableSpec {
        VariableSpec {
            variable,
            min_mm: None,
            max_mm: None,
            half_width_mm: DEFAULT_HALF_WIDTH_MM,
            bits: DEFAULT_BITS,
        }
    }

    /// `"lower_front_pivot.y"`.
    pub fn name(&self) -> String {
        self.variable.name()
    }

    /// The CSV column of the variable, `lower_front_pivot_y_mm`.
    pub fn column(&self) -> String {
        self.variable.column()
    }

    /// The bounds for a design whose coordinate is `design_value`.
    pub fn bounds(&self, design_value: f64) -> (f64, f64) {
        (
            self.min_mm.unwrap_or(design_value - self.half_width_mm),
            self.max_mm.unwrap_or(design_value + self.half_width_mm),
        )
    }

    /// A half-width of the bounds around the design value: > 0 mm. The
    /// error's key is `half_width_mm`.
    pub fn check_half_width(half_width_mm: f64) -> Result<f64, FieldError> {
        if half_width_mm.is_finite() && half_width_mm > 0.0 {
            Ok(half_width_mm)
        } else {
            Err(FieldError::new(
                "half_width_mm",
                half_width_mm.to_string(),
                "a half-width > 0 mm",
            ))
        }
    }

    /// Checks the bits, the half-width and the absolute bounds (finite,
    /// `min_mm < max_mm`); the error's key is the setting's (`bits`,
    /// `half_width_mm`, `min_mm`, `max_mm`).
    pub fn validate(&self) -> Result<(), FieldError> {
        check_bits(self.bits)?;
        VariableSpec::check_half_width(self.half_width_mm)?;
        for (key, bound) in [("min_mm", self.min_mm), ("max_mm", self.max_mm)] {
            if let Some(x) = bound {
                if !x.is_finite() {
                    return Err(FieldError::new(key, x.to_string(), "a finite number (mm)"));
                }
            }
        }
        if let (Some(lo), Some(hi)) = (self.min_mm, self.max_mm) {
            if lo >= hi {
                return Err(FieldError::new(
                    "min_mm",
                    format!("{lo} (max_mm = {hi})"),
                    "min_mm < max_mm",
                ));
            }
        }
        Ok(())
    }
}

/// The paper's ten variables: y and z of A, C, D, F and G (section 3.2).
pub fn paper_variables() -> Vec<VariableSpec> {
    [
        Hardpoint::LowerFrontPivot,
        Hardpoint::LowerRearPivot,
        Hardpoint::UpperFrontPivot,
        Hardpoint::UpperRearPivot,
        Hardpoint::TieRodOuter,
    ]
    .into_iter()
    .flat_map(|p| [Axis::Y, Axis::Z].map(|a| VariableSpec::new(DesignVariable::new(p, a))))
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
    /// The structural and alignment limits every candidate must meet.
    pub constraints: Constraints,
    /// The ride the ride objectives are taken on (`[ride]`), with the ride
    /// scenario's file for messages and the ride check.
    pub ride: Option<RideSetting>,
}

/// The `[ride]` table, resolved: the scenario file and the plain ride data.
#[derive(Debug, Clone, PartialEq)]
pub struct RideSetting {
    /// The ride scenario (as resolved against the config's folder).
    pub scenario_file: PathBuf,
    pub context: RideContext,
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
            constraints: Constraints::paper(),
            ride: None,
        }
    }
}

impl Default for StudyConfig {
    fn default() -> Self {
        StudyConfig::paper()
    }
}

/// The run settings a command line (or the Python API) sets over a
/// configuration: seed, population, generations, method, NSGA-II's pick.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StudyOverrides {
    pub seed: Option<u64>,
    pub population: Option<usize>,
    pub generations: Option<usize>,
    /// `ga` or `nsga2`.
    pub method: Option<String>,
    pub pick: Option<usize>,
}

impl StudyConfig {
    /// This configuration with `o` applied and the settings checked again;
    /// an error is the one line `ridesim optimize` prints (naming the
    /// option, its value and what is expected).
    /// `config_file` is the file the configuration was read from (it names
    /// a `pick` that the file set).
    pub fn apply(
        &mut self,
        o: &StudyOverrides,
        config_file: Option<&std::path::Path>,
    ) -> Result<(), String> {
        use super::settings::Method;
        if let Some(s) = o.seed {
            self.settings.seed = s;
        }
        if let Some(p) = o.population {
            self.settings.population = p;
        }
        if let Some(g) = o.generations {
            self.settings.generations = g;
        }
        if let Some(m) = &o.method {
            self.settings.method = Method::from_name(m)
                .ok_or_else(|| format!("--method {m}: expected ga or nsga2"))?;
        }
        if let Some(p) = o.pick {
            if self.settings.method != Method::Nsga2 {
                return Err(format!(
                    "--pick {p}: only with --method nsga2 (the GA writes its single best design; there is no Pareto front to pick from)"
                ));
            }
            self.pick = Some(p);
        }
        self.settings
            .validate(self.objectives.len())
            .map_err(|e| format!("command line: {e}"))?;
        // The front holds at most a population of designs: an index past
        // it is refused now, not after the whole run.
        if let Some(p) = self.pick {
            let population = self.settings.population;
            if p >= population {
                let source = match (o.pick, config_file) {
                    (Some(_), _) | (None, None) => format!("--pick {p}"),
                    (None, Some(file)) => format!("{}: pick = {p}", file.display()),
                };
                return Err(format!(
                    "{source}: expected an index below the population ({population}): the Pareto front holds at most that many designs"
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_point_and_axis_parses_back_from_its_name() {
        for point in Hardpoint::ALL {
            for axis in Axis::ALL {
                let v = DesignVariable::new(point, axis);
                let name = format!("{}.{}", point.name(), axis.name());
                assert_eq!(v.name(), name);
                assert_eq!(DesignVariable::from_name(&name), Ok(v));
                assert_eq!(v.column(), format!("{}_{}_mm", point.name(), axis.name()));
            }
        }
        let v = DesignVariable::from_name("tie_rod_outer.z").unwrap();
        assert_eq!(v, DesignVariable::new(Hardpoint::TieRodOuter, Axis::Z));
        let spec = VariableSpec::new(DesignVariable::new(Hardpoint::TieRodOuter, Axis::Y));
        assert_eq!(spec.bounds(571.2), (561.2, 581.2));
        assert_eq!(spec.column(), "tie_rod_outer_y_mm");
    }

    #[test]
    fn variable_name_errors_say_what_is_expected_word_for_word() {
        assert_eq!(
            DesignVariable::from_name("tie_rod_outer"),
            Err("\"hardpoint.axis\", e.g. \"lower_front_pivot.y\"".to_string())
        );
        assert_eq!(
            DesignVariable::from_name("tie_rod_outr.z"),
            Err(
                "a hardpoint key before the dot (`tie_rod_outr` is unknown): one of \
                 lower_front_pivot, lower_rear_pivot, lower_ball_joint, upper_front_pivot, \
                 upper_rear_pivot, upper_ball_joint, tie_rod_outer, tie_rod_inner, \
                 wheel_center, spindle_point, spring_lower, spring_upper"
                    .to_string()
            )
        );
        assert_eq!(
            DesignVariable::from_name("tie_rod_outer.w"),
            Err("an axis x, y or z after the dot (`w` is unknown)".to_string())
        );
        // The axis is after the last dot; a paper letter is not a key.
        assert!(DesignVariable::from_name("tie_rod_outer.y.z").is_err());
        assert!(DesignVariable::from_name("G.y").is_err());
        assert!(DesignVariable::from_name("tie_rod_outer.Y").is_err());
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
