//! Long calls: the work on a thread of its own with the GIL released, while
//! the calling thread looks for signals every 50 ms, so that Ctrl-C stops
//! the work at its next check (every excitation period) and raises
//! KeyboardInterrupt. The same thread draws the progress bar, when asked,
//! from the counts the work leaves in its `Watch`.

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc;
use std::time::Duration;

/// How often the calling thread looks for a signal.
const POLL: Duration = Duration::from_millis(50);

/// What the work and the calling thread share: the stop flag the work
/// asks, and how far it is (for the progress bar).
#[derive(Default)]
pub struct Watch {
    stop: AtomicBool,
    done: AtomicU64,
    total: AtomicU64,
}

impl Watch {
    /// Whether the work should stop (a signal arrived): the core's
    /// `cancel`.
    pub fn stopped(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }

    /// How many units (points, cells, rows) the work has in all.
    pub fn total(&self, n: u64) {
        self.total.store(n, Ordering::Relaxed);
    }

    /// How many units are done.
    pub fn done(&self, n: u64) {
        self.done.store(n, Ordering::Relaxed);
    }

    /// One more unit done.
    pub fn tick(&self) {
        self.done.fetch_add(1, Ordering::Relaxed);
    }

    fn counts(&self) -> (u64, u64) {
        (
            self.done.load(Ordering::Relaxed),
            self.total.load(Ordering::Relaxed),
        )
    }
}

/// The progress bar of `hypoid._progress`, labelled `what`, if asked for.
fn bar<'py>(py: Python<'py>, what: Option<&str>) -> PyResult<Option<Bound<'py, PyAny>>> {
    what.map(|w| py.import("hypoid._progress")?.getattr("Bar")?.call1((w,)))
        .transpose()
}

/// `work(watch)` to its end, or to a signal's exception; with a progress
/// bar labelled `progress` where that is given.
pub fn interruptible<T: Send>(
    py: Python<'_>,
    progress: Option<&str>,
    work: impl FnOnce(&Watch) -> T + Send,
) -> PyResult<T> {
    let shown = bar(py, progress)?.map(Bound::unbind);
    let watch = Watch::default();
    let draw = |py: Python<'_>, method: &str| -> PyResult<()> {
        if let Some(b) = &shown {
            b.bind(py).call_method1(method, watch.counts())?;
        }
        Ok(())
    };
    // (drawn at once, as tqdm draws: a bar asked for shows however short
    // the call)
    draw(py, "update")?;
    let out = py.detach(|| {
        std::thread::scope(|s| {
            let (done, finished) = mpsc::channel::<()>();
            let watch = &watch;
            let worker = s.spawn(move || {
                let out = work(watch);
                // (the receiver may be gone only if this thread's caller is)
                let _ = done.send(());
                out
            });
            let mut raised = None;
            // a finished (or panicked) worker drops its sender: no wait
            while let Err(mpsc::RecvTimeoutError::Timeout) = finished.recv_timeout(POLL) {
                if raised.is_some() {
                    continue;
                }
                let checked = Python::attach(|py| {
                    py.check_signals()?;
                    draw(py, "update")
                });
                if let Err(e) = checked {
                    watch.stop.store(true, Ordering::Relaxed);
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
    });
    // the bar is closed however the work ended; its error only if the
    // work's did not come first
    let closed = draw(py, "close");
    let out = out?;
    closed?;
    Ok(out)
}
