//! [`optimize`], the entry point: checks the settings, builds the search
//! method they name ([`Method`]) and runs the engine's generational loop
//! with it. The one place that maps a method's name to its implementation,
//! so that the engine knows no method and no method knows the engine's loop.

use super::encoding::Encoding;
use super::engine::{self, RunResult, SearchMethod};
use super::ga::Ga;
use super::nsga2::Nsga2;
use super::problem::Problem;
use super::settings::{Method, Settings};
use super::OptimizeError;
use crate::progress::Progress;

/// Runs the configured method on `problem` over the chromosomes of
/// `encoding`. Deterministic for a given seed, whatever rayon's thread
/// count: all random draws happen in the calling thread.
pub fn optimize<P: Problem + ?Sized>(
    problem: &P,
    encoding: &Encoding,
    settings: &Settings,
    progress: &dyn Progress,
) -> Result<RunResult, OptimizeError> {
    let names = problem.objective_names();
    settings.validate(names.len())?;
    let mut method: Box<dyn SearchMethod> = match settings.method {
        Method::Ga => Box::new(Ga::new(settings, settings.importance(names.len()))),
        Method::Nsga2 => Box::new(Nsga2::new(settings)),
    };
    let result = engine::run(
        method.as_mut(),
        problem,
        encoding,
        settings,
        names,
        progress,
    );
    progress.finish();
    if progress.cancelled() {
        return Err(OptimizeError::Interrupted);
    }
    Ok(result)
}
