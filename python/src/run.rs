//! Long calls: the work on a thread of its own with the GIL released, while
//! the calling thread looks for signals every 50 ms, so that Ctrl-C stops
//! the work at its next check (every excitation period) and raises
//! KeyboardInterrupt.

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::Duration;

/// How often the calling thread looks for a signal.
const POLL: Duration = Duration::from_millis(50);

/// `work(cancel)` to its end, or to a signal's exception.
pub fn interruptible<T: Send>(
    py: Python<'_>,
    work: impl FnOnce(&(dyn Fn() -> bool + Sync)) -> T + Send,
) -> PyResult<T> {
    let stop = AtomicBool::new(false);
    let cancel = || stop.load(Ordering::Relaxed);
    py.detach(|| {
        std::thread::scope(|s| {
            let (done, finished) = mpsc::channel::<()>();
            let worker = s.spawn(move || {
                let out = work(&cancel);
                // (the receiver may be gone only if this thread's caller is)
                let _ = done.send(());
                out
            });
            let mut raised = None;
            // a finished (or panicked) worker drops its sender: no wait
            while let Err(mpsc::RecvTimeoutError::Timeout) = finished.recv_timeout(POLL) {
                if raised.is_none()
                    && let Err(e) = Python::attach(|py| py.check_signals())
                {
                    stop.store(true, Ordering::Relaxed);
                    raised = Some(e);
                }
            }
            let out = worker.join().map_err(|payload| {
                let what = payload
                    .downcast_ref::<&str>()
                    .map(ToString::to_string)
                    .or_else(|| payload.downcast_ref::<String>().cloned())
                    .unwrap_or_default();
                PyRuntimeError::new_err(format!("the solver panicked: {what}"))
            })?;
            match raised {
                Some(e) => Err(e),
                None => Ok(out),
            }
        })
    })
}
