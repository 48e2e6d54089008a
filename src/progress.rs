//! Progress reporting from long library computations, without printing:
//! the binary passes an implementation (a terminal progress bar), tests and
//! library users pass [`NoProgress`].

/// Receives progress of a long computation. Implementations must be cheap
/// and thread-safe: `advance` may be called from worker threads.
pub trait Progress: Sync {
    /// Announces the total amount of work (in the computation's own units)
    /// and what is being done.
    fn start(&self, total: u64, what: &str);
    /// Reports `done` more units finished.
    fn advance(&self, done: u64);
    /// The computation has finished.
    fn finish(&self) {}
    /// Whether the user asked to stop (Ctrl-C): long loops poll this and
    /// return an "interrupted" error, so that their temporary files are
    /// removed instead of left behind.
    fn cancelled(&self) -> bool {
        false
    }
}

/// Discards all progress.
#[derive(Debug, Default, Clone, Copy)]
pub struct NoProgress;

impl Progress for NoProgress {
    fn start(&self, _total: u64, _what: &str) {}
    fn advance(&self, _done: u64) {}
}
