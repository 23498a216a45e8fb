//! The explorer's basin stability strip (`K`): at every ω of the sweep's
//! grid (coarse first), the share of a few random initial states that
//! settles on each attractor, attractors matched across ω by the
//! continuation branch they lie on. Each ω is sent as it is done.

use super::{Env, Job, Lane, Output, caught};
use hypoid_core::basin::{BasinSettings, stability};
use hypoid_core::{ContinuationSettings, Family, Grid, Params, SweepSettings, branches_complete};
use std::ops::ControlFlow;

#[derive(Clone, Debug)]
pub struct StabilityJob {
    pub generation: u64,
    pub params: Params,
    pub settings: SweepSettings,
    pub basin: BasinSettings,
    /// The frequencies, in the order they are done (coarse first).
    pub omegas: Vec<f64>,
    pub p: Grid,
    pub v: Grid,
    pub samples: usize,
    pub seed: u64,
}

impl Job for StabilityJob {
    const LANE: Lane = Lane::Stability;
    const THREADS: &'static [&'static str] = &["stability"];

    fn generation(&self) -> u64 {
        self.generation
    }

    fn run(self, _: usize, env: &Env<'_>) {
        let cs = ContinuationSettings::over(&self.settings);
        let Some(result) = caught("stability", env.stale, || {
            let (branches, _) = branches_complete(
                &Family::in_omega(&self.params, cs),
                &self.settings,
                env.stale,
            );
            stability(
                &self.params,
                &self.basin,
                &self.omegas,
                (self.p, self.v),
                (self.samples, self.seed),
                (&branches, &cs),
                env.stale,
                &mut |b| {
                    if env.stale() {
                        return ControlFlow::Break(());
                    }
                    let attractors = b
                        .attractors
                        .iter()
                        .filter(|a| a.kind.attracts())
                        .cloned()
                        .collect();
                    env.out.send(Output::StabilityAt {
                        omega: b.omega,
                        attractors,
                    });
                    ControlFlow::Continue(())
                },
            )
            .len()
        }) else {
            return;
        };
        env.out.send(Output::StabilityDone {
            result: result.map(|_| ()),
        });
    }
}
