//! What every background job shares: the [`Job`] trait (run with a
//! staleness check and an output sink, as gitui's `AsyncJob`), the
//! [`Ticket`] its reports carry, and the [`Sink`] that stamps them.

use super::{Output, Report, SolverFn};
use crossbeam_channel::Sender;
use hypoid_core::Status;
use hypoid_core::names::Named;
use std::fmt;
use std::panic::{AssertUnwindSafe, catch_unwind};

/// Which generation counter a job is issued from. The branches and the
/// orbit diagram follow the main curve, so they share its counter: a new
/// sweep makes them stale too.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Lane {
    Solve,
    Trace,
    Map,
    /// The basin map at one ω (`B`).
    Basin,
    /// Basin stability along ω (`K`).
    Stability,
}

/// Who a report answers: the receiver keeps it only while this is the
/// newest ticket of its lane.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Ticket {
    pub lane: Lane,
    pub generation: u64,
}

/// A kind of background work. `Worker::submit` hands a copy to each of its
/// `THREADS`; a submitted job makes every older one of those threads stale.
pub trait Job: Clone + Send + 'static {
    /// The lane its generation is counted in.
    const LANE: Lane;
    /// The names of the threads it runs on, one copy each (a sweep runs
    /// once per direction); a name is one newest-wins slot.
    const THREADS: &'static [&'static str];

    fn generation(&self) -> u64;

    fn ticket(&self) -> Ticket {
        Ticket {
            lane: Self::LANE,
            generation: self.generation(),
        }
    }

    /// Runs on thread `THREADS[thread]`: asks `env.stale()` often (the core
    /// asks every period) and sends what it finds to `env.out`.
    fn run(self, thread: usize, env: &Env<'_>);
}

/// Where a job's outputs go: each is sent stamped with the job's ticket.
pub struct Sink<'a> {
    pub(super) ticket: Ticket,
    pub(super) reports: &'a Sender<Report>,
}

impl Sink<'_> {
    pub fn send(&self, output: Output) {
        // (a receiver that is gone has nothing left to tell)
        let _ = self.reports.send(Report {
            ticket: self.ticket,
            output,
        });
    }
}

/// What a running job is given.
pub struct Env<'a> {
    /// True once a newer job was submitted to this thread (or it closed).
    pub stale: &'a (dyn Fn() -> bool + Sync),
    pub out: Sink<'a>,
    /// The sweep core (tests substitute a synthetic one).
    pub solver: &'a SolverFn,
}

impl Env<'_> {
    pub fn stale(&self) -> bool {
        (self.stale)()
    }
}

/// Why a job found nothing: what the explorer shows in its place.
#[derive(Clone, Debug, PartialEq)]
pub enum Failure {
    /// The job panicked (caught: the thread lives on).
    Panicked { what: &'static str, message: String },
    /// The trace's integration ended with this status.
    Trace(Status),
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Failure::Panicked { what, message } => write!(f, "{what} panicked: {message}"),
            Failure::Trace(status) => write!(f, "trace {}", status.name()),
        }
    }
}

impl std::error::Error for Failure {}

pub(crate) fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(std::string::ToString::to_string)
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// Runs `f` with its panic caught: `None` when a newer job made it stale
/// (nothing is reported then), else its value or the panic's message.
pub(crate) fn caught<T>(
    what: &'static str,
    stale: &dyn Fn() -> bool,
    f: impl FnOnce() -> T,
) -> Option<Result<T, Failure>> {
    let run = catch_unwind(AssertUnwindSafe(f));
    if stale() {
        return None;
    }
    Some(run.map_err(|payload| Failure::Panicked {
        what,
        message: panic_message(&*payload),
    }))
}
