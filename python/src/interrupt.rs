//! Long calls without the GIL, stopped by Ctrl-C: the work runs on its own
//! thread while the calling thread, the GIL released, wakes every
//! [`POLL`] to take the GIL for a moment and run Python's signal handlers
//! (which run only on the main thread). A KeyboardInterrupt raised there
//! sets the flag the library's loops poll through
//! [`Progress::cancelled`]; the work then ends within a step of its loop
//! and the KeyboardInterrupt is raised to the caller.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Condvar, Mutex};
use std::time::Duration;

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use ridesim::progress::Progress;

/// How often the waiting thread checks Python's signals.
pub const POLL: Duration = Duration::from_millis(50);

/// The library's progress sink for a Python call: draws nothing; reports
/// cancelled once the caller's KeyboardInterrupt has arrived.
#[derive(Debug, Default)]
pub struct Cancel {
    flag: AtomicBool,
}

impl Progress for Cancel {
    fn start(&self, _total: u64, _what: &str) {}
    fn advance(&self, _done: u64) {}
    fn cancelled(&self) -> bool {
        self.flag.load(Ordering::Relaxed)
    }
}

/// Runs `work` without the GIL on a thread of its own, checking Python's
/// signals every [`POLL`]: a KeyboardInterrupt (or any exception a signal
/// handler raises) cancels the work and is returned once it has stopped.
pub fn interruptible<T, F>(py: Python<'_>, work: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce(&dyn Progress) -> T + Send,
{
    let cancel = Cancel::default();
    let done = (Mutex::new(false), Condvar::new());
    std::thread::scope(|s| {
        let cancel = &cancel;
        let done = &done;
        let handle = s.spawn(move || {
            // Signals the waiting thread however the work ends (a panic too).
            struct Done<'a>(&'a (Mutex<bool>, Condvar));
            impl Drop for Done<'_> {
                fn drop(&mut self) {
                    let (flag, cv) = self.0;
                    *flag.lock().unwrap_or_else(|e| e.into_inner()) = true;
                    cv.notify_all();
                }
            }
            let _done = Done(done);
            work(cancel)
        });
        let mut raised: Option<PyErr> = None;
        loop {
            let finished = py.detach(|| {
                let (flag, cv) = done;
                let guard = flag.lock().unwrap_or_else(|e| e.into_inner());
                let (guard, _) = cv
                    .wait_timeout_while(guard, POLL, |finished| !*finished)
                    .unwrap_or_else(|e| e.into_inner());
                *guard
            });
            if finished {
                break;
            }
            if raised.is_none() {
                if let Err(e) = py.check_signals() {
                    cancel.flag.store(true, Ordering::Relaxed);
                    raised = Some(e);
                }
            }
        }
        let out = py.detach(|| handle.join());
        if let Some(e) = raised {
            return Err(e);
        }
        out.map_err(|panic| {
            let what = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "unknown panic".into());
            PyRuntimeError::new_err(format!("ridesim: internal error: {what}"))
        })
    })
}
