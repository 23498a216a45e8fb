//! The continued branches over the chart: every branch of periodic orbits
//! through the grid's range of ω.

use super::{Env, Job, Lane, Output, caught};
use hypoid_core::{ContinuationSettings, Family, Params, SweepSettings, branches_complete};
use std::time::Instant;

/// Every branch of periodic orbits through the grid's range of ω, seeded
/// as `continue` seeds them: from the range's ends and every periodic
/// point of the up and down sweeps.
#[derive(Clone, Debug)]
pub struct ContinuationJob {
    pub generation: u64,
    pub params: Params,
    pub settings: SweepSettings,
}

impl Job for ContinuationJob {
    const LANE: Lane = Lane::Solve;
    const THREADS: &'static [&'static str] = &["continuation"];

    fn generation(&self) -> u64 {
        self.generation
    }

    fn run(self, _: usize, env: &Env<'_>) {
        let started = Instant::now();
        let grid = self.settings.grid;
        let s = ContinuationSettings {
            from: grid.from,
            to: grid.to,
            tol: self.settings.tol,
            ..ContinuationSettings::default()
        };
        let Some(result) = caught("continuation", env.stale, || {
            branches_complete(
                &Family::in_omega(&self.params, s),
                &self.settings,
                env.stale,
            )
            .0
        }) else {
            return;
        };
        env.out.send(Output::Continuation {
            result,
            elapsed_ms: started.elapsed().as_millis() as u64,
        });
    }
}
