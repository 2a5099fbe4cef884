//! Ctrl-C during a long call: the computation runs with the GIL released, and between steps
//! (every [`trackride::transient::integrate::PROGRESS_EVERY`] integration steps, between
//! frequency points, between sweep cases) it takes the GIL back for a moment to let Python
//! check its signals; a pending `KeyboardInterrupt` stops the computation and is raised.

use pyo3::prelude::*;
use std::ops::ControlFlow;
use std::sync::Mutex;

/// The first exception a signal handler raised during a computation.
#[derive(Default)]
pub struct Interrupt {
    raised: Mutex<Option<PyErr>>,
}

impl Interrupt {
    /// Checks Python's signals (on the thread that holds the computation: Python runs its
    /// handlers on the main thread only); `Break` once a handler has raised.
    pub fn check(&self) -> ControlFlow<()> {
        let Ok(mut raised) = self.raised.lock() else { return ControlFlow::Break(()) };
        if raised.is_some() {
            return ControlFlow::Break(());
        }
        match Python::with_gil(|py| py.check_signals()) {
            Ok(()) => ControlFlow::Continue(()),
            Err(e) => {
                *raised = Some(e);
                ControlFlow::Break(())
            }
        }
    }

    /// The exception raised by a signal handler, if any.
    pub fn take(&self) -> Option<PyErr> {
        self.raised.lock().ok().and_then(|mut r| r.take())
    }
}
