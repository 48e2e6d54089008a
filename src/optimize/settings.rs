//! Settings of the optimization engine (GA and NSGA-II), with the paper's
//! defaults (section 3.1) and validation.

use crate::field::FieldError;

/// The search method.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// The paper's GA: tournament of three, crossover, bit mutation, elitism,
    /// objectives scalarized with weights drawn anew each generation.
    Ga,
    /// NSGA-II (Deb et al. 2002) on the same binary encoding and operators.
    Nsga2,
}

impl Method {
    pub fn name(self) -> &'static str {
        match self {
            Method::Ga => "ga",
            Method::Nsga2 => "nsga2",
        }
    }

    pub fn from_name(name: &str) -> Option<Method> {
        match name {
            "ga" => Some(Method::Ga),
            "nsga2" => Some(Method::Nsga2),
            _ => None,
        }
    }
}

/// How two parent chromosomes are recombined.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Crossover {
    /// One cut point, uniform over the chromosome's interior bit boundaries;
    /// the tails are exchanged (the paper's default).
    SinglePoint,
    /// Two cut points; the middle part is exchanged.
    TwoPoint,
    /// Each bit exchanged with probability 1/2.
    Uniform,
}

impl Crossover {
    pub fn name(self) -> &'static str {
        match self {
            Crossover::SinglePoint => "single-point",
            Crossover::TwoPoint => "two-point",
            Crossover::Uniform => "uniform",
        }
    }

    pub fn from_name(name: &str) -> Option<Crossover> {
        match name {
            "single-point" => Some(Crossover::SinglePoint),
            "two-point" => Some(Crossover::TwoPoint),
            "uniform" => Some(Crossover::Uniform),
            _ => None,
        }
    }
}

/// How the GA turns several objectives into one fitness.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Weighting {
    /// The paper's Step 2: each generation draws `r_j ~ U(0, 1)` per
    /// objective; the weights are `c_j r_j / sum_k c_k r_k` (`c` = the
    /// objective weights of [`Settings::objective_weights`]).
    Random,
    /// Constant weights `c_j / sum_k c_k`.
    Fixed,
}

impl Weighting {
    pub fn name(self) -> &'static str {
        match self {
            Weighting::Random => "random",
            Weighting::Fixed => "fixed",
        }
    }

    pub fn from_name(name: &str) -> Option<Weighting> {
        match name {
            "random" => Some(Weighting::Random),
            "fixed" => Some(Weighting::Fixed),
            _ => None,
        }
    }
}

/// Engine settings. [`Settings::default`] is the paper's GA.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    pub method: Method,
    /// Members per generation (>= 2).
    pub population: usize,
    /// Generations evaluated, the random initial one included (>= 1): a run
    /// asks for at most `population * generations` evaluations.
    pub generations: usize,
    pub crossover: Crossover,
    /// Probability that a selected pair is recombined (else copied), 0..=1.
    pub crossover_probability: f64,
    /// Probability that each bit of a child flips, 0..=1.
    pub mutation_probability: f64,
    /// GA tournament size (the paper: 3). NSGA-II always uses binary tournaments.
    pub tournament_size: usize,
    /// GA stop: the run ends after a generation in which every member is
    /// feasible and every member's fitness `F_i` satisfies
    /// `|F_i - F_best| <= tol * |F_best|` (the paper's "within 4 %").
    /// `None` disables it. Not used by NSGA-II.
    pub convergence_tolerance: Option<f64>,
    pub weighting: Weighting,
    /// Importance `c_j > 0` of each objective; empty = all 1.
    pub objective_weights: Vec<f64>,
    /// Seed of the run's single `Pcg64` stream.
    pub seed: u64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            method: Method::Ga,
            population: 100,
            generations: 200,
            crossover: Crossover::SinglePoint,
            crossover_probability: 0.8,
            mutation_probability: 0.01,
            tournament_size: 3,
            convergence_tolerance: Some(0.04),
            weighting: Weighting::Random,
            objective_weights: Vec::new(),
            seed: 1,
        }
    }
}

/// The largest population accepted (members per generation).
pub const MAX_POPULATION: usize = 100_000;
/// The largest number of generations accepted.
pub const MAX_GENERATIONS: usize = 1_000_000;
/// The largest number of evaluations a run may request,
/// `population * generations`.
pub const MAX_EVALUATIONS: u128 = 100_000_000;

fn bad(key: &str, value: impl ToString, expected: &str) -> FieldError {
    FieldError::new(key, value.to_string(), expected)
}

impl Settings {
    /// Members per generation: 2..=[`MAX_POPULATION`].
    pub fn check_population(population: usize) -> Result<usize, FieldError> {
        if population < 2 {
            return Err(bad("population", population, "an integer >= 2"));
        }
        if population > MAX_POPULATION {
            return Err(bad(
                "population",
                population,
                &format!("an integer in 2..={MAX_POPULATION}"),
            ));
        }
        Ok(population)
    }

    /// Generations: 1..=[`MAX_GENERATIONS`].
    pub fn check_generations(generations: usize) -> Result<usize, FieldError> {
        if generations < 1 {
            return Err(bad("generations", generations, "an integer >= 1"));
        }
        if generations > MAX_GENERATIONS {
            return Err(bad(
                "generations",
                generations,
                &format!("an integer in 1..={MAX_GENERATIONS}"),
            ));
        }
        Ok(generations)
    }

    /// The GA tournament size: >= 1.
    pub fn check_tournament_size(size: usize) -> Result<usize, FieldError> {
        if size < 1 {
            return Err(bad("tournament_size", size, "an integer >= 1"));
        }
        Ok(size)
    }

    /// The GA convergence tolerance: a finite number >= 0.
    pub fn check_convergence_tolerance(tolerance: f64) -> Result<f64, FieldError> {
        if !(tolerance.is_finite() && tolerance >= 0.0) {
            return Err(bad(
                "convergence_tolerance",
                tolerance,
                "a finite number >= 0",
            ));
        }
        Ok(tolerance)
    }

    /// Checks every setting against `objectives` objectives; the error names
    /// the setting, its value and what is expected.
    pub fn validate(&self, objectives: usize) -> Result<(), FieldError> {
        Settings::check_population(self.population)?;
        Settings::check_generations(self.generations)?;
        let requested = self.population as u128 * self.generations as u128;
        if requested > MAX_EVALUATIONS {
            return Err(bad(
                "population x generations",
                format!(
                    "{} x {} = {requested} evaluations requested",
                    self.population, self.generations
                ),
                &format!("at most {MAX_EVALUATIONS} (1e8) evaluations"),
            ));
        }
        let p = self.crossover_probability;
        if !(0.0..=1.0).contains(&p) {
            return Err(bad("crossover_probability", p, "a probability in 0..=1"));
        }
        let p = self.mutation_probability;
        if !(0.0..=1.0).contains(&p) {
            return Err(bad("mutation_probability", p, "a probability in 0..=1"));
        }
        Settings::check_tournament_size(self.tournament_size)?;
        if let Some(t) = self.convergence_tolerance {
            Settings::check_convergence_tolerance(t)?;
        }
        if objectives == 0 {
            return Err(bad("objectives", "none", "at least one objective"));
        }
        if !self.objective_weights.is_empty() {
            if self.objective_weights.len() != objectives {
                return Err(bad(
                    "objective weights",
                    self.objective_weights.len(),
                    &format!("one weight per objective ({objectives})"),
                ));
            }
            if let Some(w) = self
                .objective_weights
                .iter()
                .find(|w| !(w.is_finite() && **w > 0.0))
            {
                return Err(bad("objective weight", w, "a finite number > 0"));
            }
        }
        Ok(())
    }

    /// The importance of each of `objectives` objectives (all 1 when unset).
    pub fn importance(&self, objectives: usize) -> Vec<f64> {
        if self.objective_weights.is_empty() {
            vec![1.0; objectives]
        } else {
            self.objective_weights.clone()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with(population: usize, generations: usize) -> Settings {
        Settings {
            population,
            generations,
            ..Settings::default()
        }
    }

    #[test]
    fn sizes_have_sane_upper_limits() {
        // The limits themselves pass: 100000 x 1000 = 1e8 evaluations.
        assert!(with(MAX_POPULATION, 1000).validate(2).is_ok());
        assert!(with(100, MAX_GENERATIONS).validate(2).is_ok());
        let e = with(MAX_POPULATION + 1, 1).validate(2).unwrap_err();
        assert!(e.to_string().starts_with("population = 100001"), "{e}");
        let e = with(100, 1_000_000_000).validate(2).unwrap_err();
        assert!(e.to_string().starts_with("generations = 1000000000"), "{e}");
        // 1000 x 1000000 = 1e9 evaluations > 1e8, though each count is allowed.
        let e = with(1000, MAX_GENERATIONS).validate(2).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("1000000000 evaluations requested") && msg.contains("1e8"),
            "{msg}"
        );
    }
}
