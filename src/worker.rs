//! Background solver: one thread per sweep direction plus one for traces.
//!
//! Every job carries a generation. Submitting a job makes it the newest one;
//! older jobs notice within one integration period (the core asks `cancel`
//! every period) and stop, and every report is tagged with its generation so
//! that the receiver can drop stale ones. Panics inside a job are caught and
//! reported as [`Report::Failed`]: the threads survive them.

use crate::integrate::State;
use crate::model::Params;
use crate::sweep::trace::{Trace, trace};
use crate::sweep::{self, Direction, SweepPoint, SweepSettings};
use crossbeam_channel::{Receiver, Sender, unbounded};
use std::ops::ControlFlow;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::thread;
use std::time::Instant;

/// Threads of the worker are named with this prefix, so that a panic hook can
/// tell a (caught) solver panic from a UI panic.
pub const THREAD_PREFIX: &str = "hypoid-solver";

/// Which curve of the chart a sweep computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Curve {
    /// The case being explored.
    Main,
    /// Its linear time-varying counterpart (Fig. 12's dashed line).
    Ltv,
}

/// The signature of [`sweep::run`]; tests substitute a synthetic solver.
pub type SolverFn = dyn Fn(
        &Params,
        &SweepSettings,
        Direction,
        &dyn Fn() -> bool,
        &mut dyn FnMut(SweepPoint) -> ControlFlow<()>,
    ) -> usize
    + Send
    + Sync;

/// Sweeps to run, in order, in both directions.
#[derive(Clone, Debug)]
pub struct SweepJob {
    pub generation: u64,
    pub settings: SweepSettings,
    /// An empty list only cancels what is running.
    pub curves: Vec<(Curve, Params)>,
}

/// A time history at one frequency, started on a chosen branch.
#[derive(Clone, Debug)]
pub struct TraceJob {
    pub generation: u64,
    pub params: Params,
    pub settings: SweepSettings,
    pub omega: f64,
    /// Which sweep the start state came from (only labels the result).
    pub direction: Direction,
    /// The `end` state of that sweep's point at `omega`.
    pub start: State,
    pub periods: u32,
    pub per_period: usize,
}

/// What the worker sends back.
#[derive(Clone, Debug)]
pub enum Report {
    Point {
        generation: u64,
        curve: Curve,
        point: SweepPoint,
    },
    Finished {
        generation: u64,
        curve: Curve,
        direction: Direction,
        points: usize,
        elapsed_ms: u64,
    },
    Failed {
        generation: u64,
        curve: Curve,
        direction: Direction,
        message: String,
    },
    Trace {
        generation: u64,
        omega: f64,
        direction: Direction,
        result: Result<Trace, String>,
    },
}

/// Handle to the solver threads. Dropping it lets them finish and exit.
pub struct Worker {
    generation: Arc<AtomicU64>,
    trace_generation: Arc<AtomicU64>,
    sweeps: Vec<Sender<SweepJob>>,
    traces: Sender<TraceJob>,
    reports: Receiver<Report>,
}

impl Default for Worker {
    fn default() -> Self {
        Worker::spawn()
    }
}

impl Worker {
    /// Threads driving the real sweep core.
    pub fn spawn() -> Worker {
        Worker::with_solver(Arc::new(sweep::run))
    }

    pub fn with_solver(solver: Arc<SolverFn>) -> Worker {
        let generation = Arc::new(AtomicU64::new(0));
        let trace_generation = Arc::new(AtomicU64::new(0));
        let (report_tx, reports) = unbounded();
        let mut sweeps = Vec::new();
        for dir in [Direction::Up, Direction::Down] {
            let (tx, rx) = unbounded();
            sweeps.push(tx);
            let (gen_, out, solver) = (generation.clone(), report_tx.clone(), solver.clone());
            thread::Builder::new()
                .name(format!("{THREAD_PREFIX}-{}", dir.name()))
                .spawn(move || sweep_loop(dir, &rx, &gen_, &out, &*solver))
                .expect("spawn solver thread");
        }
        let (traces, rx) = unbounded();
        let gen_ = trace_generation.clone();
        thread::Builder::new()
            .name(format!("{THREAD_PREFIX}-trace"))
            .spawn(move || trace_loop(&rx, &gen_, &report_tx))
            .expect("spawn trace thread");
        Worker {
            generation,
            trace_generation,
            sweeps,
            traces,
            reports,
        }
    }

    /// Makes `job` the newest: whatever runs with an older generation stops.
    pub fn submit(&self, job: SweepJob) {
        self.generation.store(job.generation, Ordering::SeqCst);
        for tx in &self.sweeps {
            // A send fails only if the thread is gone, which catch_unwind prevents.
            let _ = tx.send(job.clone());
        }
    }

    pub fn submit_trace(&self, job: TraceJob) {
        self.trace_generation
            .store(job.generation, Ordering::SeqCst);
        let _ = self.traces.send(job);
    }

    pub fn reports(&self) -> &Receiver<Report> {
        &self.reports
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        // Stops running jobs; the threads exit when their channels close.
        self.generation.store(u64::MAX, Ordering::SeqCst);
        self.trace_generation.store(u64::MAX, Ordering::SeqCst);
    }
}

/// The newest job waiting, skipping any that were overtaken while queued.
fn newest<T>(rx: &Receiver<T>) -> Option<T> {
    let mut job = rx.recv().ok()?;
    while let Ok(next) = rx.try_recv() {
        job = next;
    }
    Some(job)
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

fn sweep_loop(
    dir: Direction,
    rx: &Receiver<SweepJob>,
    generation: &AtomicU64,
    out: &Sender<Report>,
    solver: &SolverFn,
) {
    while let Some(job) = newest(rx) {
        let g = job.generation;
        let stale = || generation.load(Ordering::SeqCst) != g;
        for (curve, params) in &job.curves {
            if stale() {
                break;
            }
            let started = Instant::now();
            let run = catch_unwind(AssertUnwindSafe(|| {
                solver(params, &job.settings, dir, &stale, &mut |point| {
                    if stale() {
                        return ControlFlow::Break(());
                    }
                    let _ = out.send(Report::Point {
                        generation: g,
                        curve: *curve,
                        point,
                    });
                    // Two solver threads fill a 2-core machine: without a
                    // yield the UI thread, woken by this point, waited a time
                    // slice to draw it (first point 2.5 ms median, 5 ms max,
                    // against 0.25 ms / 0.6 ms with it: `hypoid bench --latency`).
                    thread::yield_now();
                    ControlFlow::Continue(())
                })
            }));
            let report = match run {
                Ok(_) if stale() => break,
                Ok(points) => Report::Finished {
                    generation: g,
                    curve: *curve,
                    direction: dir,
                    points,
                    elapsed_ms: started.elapsed().as_millis() as u64,
                },
                Err(payload) => Report::Failed {
                    generation: g,
                    curve: *curve,
                    direction: dir,
                    message: format!("solver panicked: {}", panic_message(&*payload)),
                },
            };
            let _ = out.send(report);
        }
    }
}

fn trace_loop(rx: &Receiver<TraceJob>, generation: &AtomicU64, out: &Sender<Report>) {
    while let Some(job) = newest(rx) {
        if generation.load(Ordering::SeqCst) != job.generation {
            continue;
        }
        let run = catch_unwind(AssertUnwindSafe(|| {
            trace(
                &job.params,
                &job.settings,
                job.omega,
                Some(job.start),
                job.periods,
                job.per_period,
            )
        }));
        let result = match run {
            Ok(Ok((_, tr))) => Ok(tr),
            Ok(Err(status)) => Err(format!("trace {}", status.name())),
            Err(payload) => Err(format!("trace panicked: {}", panic_message(&*payload))),
        };
        let _ = out.send(Report::Trace {
            generation: job.generation,
            omega: job.omega,
            direction: job.direction,
            result,
        });
    }
}
