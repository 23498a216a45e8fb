//! The trace panel's job: a time history at one frequency, started from a
//! chosen sweep's steady state.

use super::{Env, Failure, Job, Lane, Output, caught};
use hypoid_core::{Direction, Params, State, SweepSettings, trace};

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

impl Job for TraceJob {
    const LANE: Lane = Lane::Trace;
    const THREADS: &'static [&'static str] = &["trace"];

    fn generation(&self) -> u64 {
        self.generation
    }

    fn run(self, _: usize, env: &Env<'_>) {
        let Some(run) = caught("trace", env.stale, || {
            trace(
                &self.params,
                &self.settings,
                self.omega,
                Some(self.start),
                self.periods,
                self.per_period,
                env.stale,
            )
        }) else {
            return;
        };
        let result = run.and_then(|r| r.map(|(_, tr)| tr).map_err(Failure::Trace));
        env.out.send(Output::Trace {
            omega: self.omega,
            direction: self.direction,
            result,
        });
    }
}
