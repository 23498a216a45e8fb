//! The explorer's basin map (`B`): `hypoid_core::basin::basins` at one ω
//! on a grid sized to the chart, each batch's snapshot sent as it comes
//! (coarse nodes first, refined live). A newer job makes it stale, and the
//! core's cancel is that staleness check.

use super::{Env, Failure, Job, Lane, Output, panic_message};
use hypoid_core::basin::{
    BasinSettings, Basins, Progress, basins, orbits_at_omega, unstable_orbits,
};
use hypoid_core::{Branch, ContinuationSettings, Grid, Params};
use std::ops::ControlFlow;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::Instant;

/// Threads the basin map and the stability strip run their trajectories
/// on (the result does not depend on it).
pub const BASIN_THREADS: usize = 2;

#[derive(Clone, Debug)]
pub struct BasinJob {
    pub generation: u64,
    pub params: Params,
    pub settings: BasinSettings,
    pub omega: f64,
    pub p: Grid,
    pub v: Grid,
    /// The continued branches, where the explorer has them: their unstable
    /// orbits at ω are listed beside the attractors.
    pub branches: Vec<Branch>,
}

impl Job for BasinJob {
    const LANE: Lane = Lane::Basin;
    const THREADS: &'static [&'static str] = &["basin"];

    fn generation(&self) -> u64 {
        self.generation
    }

    fn run(self, _: usize, env: &Env<'_>) {
        let started = Instant::now();
        let ms = || started.elapsed().as_millis() as u64;
        let run = catch_unwind(AssertUnwindSafe(|| {
            let cs = ContinuationSettings::over(&self.settings.sweep);
            let others = if self.branches.is_empty() {
                Vec::new()
            } else {
                unstable_orbits(&orbits_at_omega(
                    &self.branches,
                    &self.params,
                    self.omega,
                    &cs,
                ))
            };
            let mut on_batch = |b: &Basins| {
                if env.stale() {
                    return ControlFlow::Break(());
                }
                let mut b = b.clone();
                b.set_fractions();
                env.out.send(Output::Basins {
                    basins: b,
                    done: false,
                    elapsed_ms: ms(),
                });
                ControlFlow::Continue(())
            };
            let mut progress = Progress {
                cancel: env.stale,
                on_batch: &mut on_batch,
            };
            basins(
                &self.params,
                &self.settings,
                self.omega,
                (self.p, self.v),
                &others,
                &mut progress,
            )
        }));
        if env.stale() {
            return;
        }
        match run {
            Ok(basins) => env.out.send(Output::Basins {
                basins,
                done: true,
                elapsed_ms: ms(),
            }),
            Err(payload) => env.out.send(Output::BasinsFailed(Failure::Panicked {
                what: "basins",
                message: panic_message(&*payload),
            })),
        }
    }
}
