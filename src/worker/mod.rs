//! Background solver: one thread per sweep direction plus one for traces,
//! each fed by a newest-wins [`Lane`].
//!
//! Every job carries a generation. Submitting a job makes it the newest one;
//! older jobs, sweeps and traces alike, notice within one integration period
//! (the core asks `cancel` every period) and stop, and every report is tagged
//! with its generation so that the receiver can drop stale ones. Panics inside a job are caught and
//! reported as [`Report::Failed`]: the threads survive them.

mod map;

use crate::lane::Lane;
use crossbeam_channel::{Receiver, Sender, unbounded};
use hypoid_core::Params;
use hypoid_core::State;
use hypoid_core::names::Named;
use hypoid_core::{
    self as core, Boundary, Branch, ContinuationSettings, Direction, Family, SweepPoint,
    SweepSettings, branches,
};
use hypoid_core::{Trace, strobe, trace};
use std::ops::ControlFlow;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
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

/// The signature of [`hypoid_core::run`]; tests substitute a synthetic solver.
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

/// Every branch of periodic orbits through the grid's range of ω.
#[derive(Clone, Debug)]
pub struct ContinuationJob {
    pub generation: u64,
    pub params: Params,
    pub settings: SweepSettings,
}

/// The orbit diagram of solved points: their stroboscopic states.
#[derive(Clone, Debug)]
pub struct StrobeJob {
    pub generation: u64,
    pub params: Params,
    pub settings: SweepSettings,
    pub points: Vec<SweepPoint>,
}

/// The explorer's map: rows solved in `order`, the first `coarse` of them
/// the coarse pass, then the boundary curves over the map's y range.
#[derive(Clone, Debug)]
pub struct MapJob {
    pub generation: u64,
    pub map: hypoid_core::map::Map,
    pub order: Vec<usize>,
    pub coarse: usize,
}

/// Stroboscopic points at most per steady state in the orbit diagram.
pub const STROBE_POINTS: usize = 64;

/// One point's dots of the orbit diagram: its sweep, ω, the p(kT).
pub type Strobe = (Direction, f64, Vec<f64>);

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
    Continuation {
        generation: u64,
        result: Result<Vec<Branch>, String>,
        elapsed_ms: u64,
    },
    Strobe {
        generation: u64,
        result: Result<Vec<Strobe>, String>,
    },
    MapRow {
        generation: u64,
        row: usize,
        up: Vec<SweepPoint>,
        down: Vec<SweepPoint>,
    },
    MapDone {
        generation: u64,
        coarse_ms: u64,
        done_ms: u64,
    },
    MapBoundaries {
        generation: u64,
        result: Result<Vec<Boundary>, String>,
    },
}

/// Handle to the solver threads. Dropping it stops them.
pub struct Worker {
    /// One lane per sweep direction: both get every sweep job.
    sweeps: [Arc<Lane<SweepJob>>; 2],
    traces: Arc<Lane<TraceJob>>,
    continuations: Arc<Lane<ContinuationJob>>,
    strobes: Arc<Lane<StrobeJob>>,
    maps: Arc<Lane<MapJob>>,
    reports: Receiver<Report>,
}

impl Default for Worker {
    fn default() -> Self {
        Worker::spawn()
    }
}

fn spawn_thread(name: String, body: impl FnOnce() + Send + 'static) {
    thread::Builder::new()
        .name(format!("{THREAD_PREFIX}-{name}"))
        .spawn(body)
        .expect("spawn solver thread");
}

impl Worker {
    /// Threads driving the real sweep core.
    pub fn spawn() -> Worker {
        Worker::with_solver(Arc::new(core::run))
    }

    pub fn with_solver(solver: Arc<SolverFn>) -> Worker {
        let (report_tx, reports) = unbounded();
        let sweeps: [Arc<Lane<SweepJob>>; 2] = Default::default();
        for (&dir, lane) in Direction::all().iter().zip(&sweeps) {
            let (lane, out, solver) = (lane.clone(), report_tx.clone(), solver.clone());
            spawn_thread(dir.name().into(), move || {
                serve(&lane, |g, job, stale| {
                    sweep_job(dir, g, job, stale, &out, &*solver)
                })
            });
        }
        let traces: Arc<Lane<TraceJob>> = Arc::default();
        let (lane, out) = (traces.clone(), report_tx.clone());
        spawn_thread("trace".into(), move || {
            serve(&lane, |g, job, stale| trace_job(g, job, stale, &out))
        });
        let continuations: Arc<Lane<ContinuationJob>> = Arc::default();
        let (lane, out) = (continuations.clone(), report_tx.clone());
        spawn_thread("continuation".into(), move || {
            serve(&lane, |g, job, stale| continuation_job(g, job, stale, &out))
        });
        let strobes: Arc<Lane<StrobeJob>> = Arc::default();
        let (lane, out) = (strobes.clone(), report_tx.clone());
        spawn_thread("strobe".into(), move || {
            serve(&lane, |g, job, stale| strobe_job(g, job, stale, &out))
        });
        let maps: Arc<Lane<MapJob>> = Arc::default();
        let lane = maps.clone();
        spawn_thread("map".into(), move || {
            // (its own loop: the map's threads need a check they can share)
            while let Some((g, job)) = lane.take() {
                map::run(g, job, &|| !lane.is_current(g), &report_tx);
            }
        });
        Worker {
            sweeps,
            traces,
            continuations,
            strobes,
            maps,
            reports,
        }
    }

    /// Makes `job` the newest: whatever runs with an older generation stops.
    pub fn submit(&self, job: SweepJob) {
        for lane in &self.sweeps {
            lane.submit(job.generation, job.clone());
        }
    }

    pub fn submit_trace(&self, job: TraceJob) {
        self.traces.submit(job.generation, job);
    }

    pub fn submit_continuation(&self, job: ContinuationJob) {
        self.continuations.submit(job.generation, job);
    }

    pub fn submit_strobe(&self, job: StrobeJob) {
        self.strobes.submit(job.generation, job);
    }

    pub fn submit_map(&self, job: MapJob) {
        self.maps.submit(job.generation, job);
    }

    pub fn reports(&self) -> &Receiver<Report> {
        &self.reports
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        for lane in &self.sweeps {
            lane.close();
        }
        self.traces.close();
        self.continuations.close();
        self.strobes.close();
        self.maps.close();
    }
}

pub(crate) fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Runs `f` with its panic caught: `None` when a newer job made it stale
/// (nothing is reported then), else its value or the panic's message.
fn caught<T>(
    what: &str,
    stale: &dyn Fn() -> bool,
    f: impl FnOnce() -> T,
) -> Option<Result<T, String>> {
    let run = catch_unwind(AssertUnwindSafe(f));
    if stale() {
        return None;
    }
    Some(run.map_err(|payload| format!("{what} panicked: {}", panic_message(&*payload))))
}

/// Runs every job the lane hands out until it closes; a job gets a check
/// that says when a newer one has come. Panics are caught by the jobs.
fn serve<J>(lane: &Lane<J>, mut run: impl FnMut(u64, J, &dyn Fn() -> bool)) {
    while let Some((g, job)) = lane.take() {
        run(g, job, &|| !lane.is_current(g));
    }
}

fn sweep_job(
    dir: Direction,
    g: u64,
    job: SweepJob,
    stale: &dyn Fn() -> bool,
    out: &Sender<Report>,
    solver: &SolverFn,
) {
    for (curve, params) in &job.curves {
        if stale() {
            return;
        }
        let started = Instant::now();
        let run = catch_unwind(AssertUnwindSafe(|| {
            solver(params, &job.settings, dir, stale, &mut |point| {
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
            Ok(_) if stale() => return,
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

fn trace_job(g: u64, job: TraceJob, stale: &dyn Fn() -> bool, out: &Sender<Report>) {
    let Some(run) = caught("trace", stale, || {
        trace(
            &job.params,
            &job.settings,
            job.omega,
            Some(job.start),
            job.periods,
            job.per_period,
            stale,
        )
    }) else {
        return;
    };
    let result = run.and_then(|r| {
        r.map(|(_, tr)| tr)
            .map_err(|status| format!("trace {}", status.name()))
    });
    let _ = out.send(Report::Trace {
        generation: g,
        omega: job.omega,
        direction: job.direction,
        result,
    });
}

fn continuation_job(g: u64, job: ContinuationJob, stale: &dyn Fn() -> bool, out: &Sender<Report>) {
    let started = Instant::now();
    let grid = job.settings.grid;
    let s = ContinuationSettings {
        from: grid.from,
        to: grid.to,
        tol: job.settings.tol,
        ..ContinuationSettings::default()
    };
    let Some(run) = caught("continuation", stale, || {
        branches(&Family::in_omega(&job.params, s), &job.settings, &[], stale).0
    }) else {
        return;
    };
    let result = run;
    let _ = out.send(Report::Continuation {
        generation: g,
        result,
        elapsed_ms: started.elapsed().as_millis() as u64,
    });
}

fn strobe_job(g: u64, job: StrobeJob, stale: &dyn Fn() -> bool, out: &Sender<Report>) {
    let Some(run) = caught("orbit diagram", stale, || {
        let mut dots = Vec::with_capacity(job.points.len());
        for p in &job.points {
            if stale() {
                break;
            }
            if let Ok(xs) = strobe(&job.params, &job.settings, p, STROBE_POINTS) {
                dots.push((p.direction, p.omega, xs.iter().map(|x| x[0]).collect()));
            }
        }
        dots
    }) else {
        return;
    };
    let result = run;
    let _ = out.send(Report::Strobe {
        generation: g,
        result,
    });
}
