//! Background solver: every kind of job is a [`Job`], run on threads of its
//! own, each fed by a newest-wins slot ([`crate::lane::Lane`]).
//!
//! Every job carries a generation. Submitting a job makes it the newest one
//! on its threads; older jobs there notice within one integration period
//! (the core asks `stale` every period) and stop, and every report carries
//! the job's [`Ticket`] so that the receiver can drop stale ones, in one
//! place. Panics inside a job are caught and reported as failures: the
//! threads survive them.
//!
//! A new kind of job is one file with its `impl Job` and one line in
//! [`jobs!`] below; the compiler then asks for its outputs' handling.

mod basin;
mod continuation;
mod job;
mod map;
mod spectra;
mod stability;
mod strobe;
mod sweep;
mod trace;

pub use basin::{BASIN_THREADS, BasinJob};
pub use continuation::{ContinuationJob, Through};
pub use job::{Env, Failure, Job, Lane, Sink, Ticket};
pub(crate) use job::{caught, panic_message};
pub use map::MapJob;
pub use spectra::Spectra;
pub use stability::StabilityJob;
pub use strobe::{STROBE_POINTS, Strobe, StrobeJob};
pub use sweep::SweepJob;
pub use trace::TraceJob;

use crate::lane::Lane as Slot;
use crossbeam_channel::{Receiver, Sender, unbounded};
use hypoid_core::Trace;
use hypoid_core::basin::{Attractor, Basins};
use hypoid_core::{
    self as core, Boundary, Branch, Direction, Params, Steady, SweepPoint, SweepSettings,
};
use std::ops::ControlFlow;
use std::sync::Arc;
use std::thread;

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

/// The signature of [`hypoid_core::run_sampled`]: the sweep, each point
/// with the samples its measurement took when asked (`Some(per period)`);
/// tests substitute a synthetic solver.
pub type SolverFn = dyn Fn(
        &Params,
        &SweepSettings,
        Direction,
        (&dyn Fn() -> bool, Option<usize>),
        &mut dyn FnMut(SweepPoint, Option<Steady>) -> ControlFlow<()>,
    ) -> usize
    + Send
    + Sync;

/// What the worker sends back: an output of the job that `ticket` names.
#[derive(Clone, Debug)]
pub struct Report {
    pub ticket: Ticket,
    pub output: Output,
}

/// What a job finds.
#[derive(Clone, Debug)]
pub enum Output {
    Point {
        curve: Curve,
        point: SweepPoint,
        /// Its spectra (`None` for a failed point), from its own samples.
        spectra: Option<Arc<Spectra>>,
    },
    Finished {
        curve: Curve,
        direction: Direction,
        points: usize,
        elapsed_ms: u64,
    },
    Failed {
        curve: Curve,
        direction: Direction,
        message: String,
    },
    Trace {
        omega: f64,
        direction: Direction,
        result: Result<Trace, Failure>,
    },
    Continuation {
        result: Result<Vec<Branch>, Failure>,
        elapsed_ms: u64,
    },
    Strobe {
        result: Result<Vec<Strobe>, Failure>,
    },
    MapRow {
        row: usize,
        up: Vec<SweepPoint>,
        down: Vec<SweepPoint>,
    },
    MapDone {
        coarse_ms: u64,
        done_ms: u64,
    },
    MapBoundaries {
        result: Result<Vec<Boundary>, Failure>,
    },
    /// A snapshot of the basin map (`done`: the last, complete one).
    Basins {
        basins: Basins,
        done: bool,
        elapsed_ms: u64,
    },
    BasinsFailed(Failure),
    /// The attractors at one ω of the stability strip, with their
    /// fractions and branches.
    StabilityAt {
        omega: f64,
        attractors: Vec<Attractor>,
    },
    StabilityDone {
        result: Result<(), Failure>,
    },
}

/// The kinds of job: `Effect` (what the explorer asks for), and the
/// threads the worker starts, from one list.
macro_rules! jobs {
    ($($kind:ident($job:ty)),* $(,)?) => {
        /// Work for the solver threads, one variant a kind of job.
        #[derive(Clone, Debug)]
        pub enum Effect {
            $($kind($job)),*
        }

        $(impl From<$job> for Effect {
            fn from(job: $job) -> Effect {
                Effect::$kind(job)
            }
        })*

        impl Worker {
            /// Hands the job to the threads of its kind.
            pub fn dispatch(&self, effect: Effect) {
                match effect {
                    $(Effect::$kind(job) => self.submit(job)),*
                }
            }

            /// Every kind's threads, in the order of the list.
            fn threads() -> Vec<&'static str> {
                [$(<$job as Job>::THREADS),*].concat()
            }
        }
    };
}

jobs! {
    Sweep(SweepJob),
    Trace(TraceJob),
    Continuation(ContinuationJob),
    Strobe(StrobeJob),
    Map(MapJob),
    Basin(BasinJob),
    Stability(StabilityJob),
}

/// A job handed to one thread, given what the thread has: its staleness
/// check, the report channel, the sweep core.
type Task = Box<dyn FnOnce(&(dyn Fn() -> bool + Sync), &Sender<Report>, &SolverFn) + Send>;

/// Handle to the solver threads. Dropping it stops them.
pub struct Worker {
    /// One slot per thread, by its name, in the order they were started.
    slots: Vec<(&'static str, Arc<Slot<Task>>)>,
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
        Worker::with_solver(Arc::new(core::run_sampled))
    }

    pub fn with_solver(solver: Arc<SolverFn>) -> Worker {
        let (report_tx, reports) = unbounded();
        let slots = Worker::threads()
            .into_iter()
            .map(|name| {
                let slot: Arc<Slot<Task>> = Arc::default();
                let (s, out, solver) = (slot.clone(), report_tx.clone(), solver.clone());
                thread::Builder::new()
                    .name(format!("{THREAD_PREFIX}-{name}"))
                    .spawn(move || serve(&s, &out, &*solver))
                    .expect("spawn solver thread");
                (name, slot)
            })
            .collect();
        Worker { slots, reports }
    }

    /// Makes `job` the newest on its threads: whatever runs there with an
    /// older generation stops.
    pub fn submit<J: Job>(&self, job: J) {
        let ticket = job.ticket();
        for (i, name) in J::THREADS.iter().enumerate() {
            let job = job.clone();
            let task: Task = Box::new(move |stale, reports, solver| {
                let out = Sink { ticket, reports };
                job.run(i, &Env { stale, out, solver });
            });
            self.slot(name).submit(ticket.generation, task);
        }
    }

    fn slot(&self, name: &str) -> &Slot<Task> {
        let (_, slot) = self
            .slots
            .iter()
            .find(|(n, _)| *n == name)
            .expect("every job's threads are started with the worker");
        slot
    }

    pub fn reports(&self) -> &Receiver<Report> {
        &self.reports
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        for (_, slot) in &self.slots {
            slot.close();
        }
    }
}

/// Runs every task the slot hands out until it closes; a task gets a check
/// that says when a newer one has come. Panics are caught by the jobs.
fn serve(slot: &Slot<Task>, reports: &Sender<Report>, solver: &SolverFn) {
    while let Some((generation, task)) = slot.take() {
        task(&|| !slot.is_current(generation), reports, solver);
    }
}
