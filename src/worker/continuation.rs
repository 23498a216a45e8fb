//! The continued branches over the chart: every branch of periodic orbits
//! through the grid's range of ω, or the one through a given orbit.

use super::{Env, Job, Lane, Output, caught};
use hypoid_core::{
    ContParam, ContinuationSettings, Family, Params, Seed, SweepSettings, branch_through,
    branches_complete,
};
use std::time::Instant;

/// Every branch of periodic orbits through the grid's range of ω, seeded
/// as `continue` seeds them: from the range's ends and every periodic
/// point of the up and down sweeps.
#[derive(Clone, Debug)]
pub struct ContinuationJob {
    pub generation: u64,
    pub params: Params,
    pub settings: SweepSettings,
    /// Only the branch through this orbit, instead of every branch.
    pub through: Option<Through>,
}

/// One orbit to continue from, in ω or a parameter over `from..to` (at the
/// fixed frequency `omega` when the parameter is not ω).
#[derive(Clone, Copy, Debug)]
pub struct Through {
    pub param: ContParam,
    pub seed: Seed,
    pub omega: f64,
    pub from: f64,
    pub to: f64,
}

impl Job for ContinuationJob {
    const LANE: Lane = Lane::Solve;
    const THREADS: &'static [&'static str] = &["continuation"];

    fn generation(&self) -> u64 {
        self.generation
    }

    fn run(self, _: usize, env: &Env<'_>) {
        let started = Instant::now();
        let s = ContinuationSettings::over(&self.settings);
        let Some(result) = caught("continuation", env.stale, || match self.through {
            None => {
                branches_complete(
                    &Family::in_omega(&self.params, s),
                    &self.settings,
                    env.stale,
                )
                .0
            }
            Some(t) => {
                let family = Family {
                    params: &self.params,
                    param: t.param,
                    omega: t.omega,
                    settings: ContinuationSettings {
                        from: t.from,
                        to: t.to,
                        ..s
                    },
                };
                vec![branch_through(&family, t.seed, env.stale).0]
            }
        }) else {
            return;
        };
        env.out.send(Output::Continuation {
            result,
            elapsed_ms: started.elapsed().as_millis() as u64,
        });
    }
}
