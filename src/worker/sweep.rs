//! The sweeps of the chart: every curve of a job, in order, once per
//! direction, each point sent as it is solved, with its spectra.

use super::{Curve, Env, Job, Lane, Output, Spectra, panic_message};
use hypoid_core::names::Named;
use hypoid_core::waterfall::SAMPLES_PER_PERIOD;
use hypoid_core::{Direction, Params, SweepSettings};
use std::ops::ControlFlow;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::thread;
use std::time::Instant;

/// Sweeps to run, in order, in both directions.
#[derive(Clone, Debug)]
pub struct SweepJob {
    pub generation: u64,
    pub settings: SweepSettings,
    /// An empty list only cancels what is running.
    pub curves: Vec<(Curve, Params)>,
    /// Each point with its spectra (for the order waterfall and `F`):
    /// sampling adds about 1 % to a point's solve, so only when shown.
    pub sampled: bool,
}

impl Job for SweepJob {
    const LANE: Lane = Lane::Solve;
    /// One thread per direction, in the order of [`Direction::all`].
    const THREADS: &'static [&'static str] = &["up", "down"];

    fn generation(&self) -> u64 {
        self.generation
    }

    fn run(self, thread: usize, env: &Env<'_>) {
        let dir = Direction::all()[thread];
        for (curve, params) in &self.curves {
            if env.stale() {
                return;
            }
            let started = Instant::now();
            let run = catch_unwind(AssertUnwindSafe(|| {
                let per_period = self.sampled.then_some(SAMPLES_PER_PERIOD);
                let sampled = (env.stale as &dyn Fn() -> bool, per_period);
                (env.solver)(
                    params,
                    &self.settings,
                    dir,
                    sampled,
                    &mut |point, steady| {
                        if env.stale() {
                            return ControlFlow::Break(());
                        }
                        // (two FFTs of at most 32 periods: tens of µs beside
                        // the point's own solve)
                        let spectra = if self.sampled {
                            Spectra::of(params, &self.settings, &point, steady.as_ref())
                        } else {
                            None
                        };
                        env.out.send(Output::Point {
                            curve: *curve,
                            point,
                            spectra,
                        });
                        // Two solver threads fill a 2-core machine: without a
                        // yield the UI thread, woken by this point, waited a time
                        // slice to draw it (first point 2.5 ms median, 5 ms max,
                        // against 0.25 ms / 0.6 ms with it: `hypoid bench --latency`).
                        thread::yield_now();
                        ControlFlow::Continue(())
                    },
                )
            }));
            let output = match run {
                Ok(_) if env.stale() => return,
                Ok(points) => Output::Finished {
                    curve: *curve,
                    direction: dir,
                    points,
                    elapsed_ms: started.elapsed().as_millis() as u64,
                },
                Err(payload) => Output::Failed {
                    curve: *curve,
                    direction: dir,
                    message: format!("solver panicked: {}", panic_message(&*payload)),
                },
            };
            env.out.send(output);
        }
    }
}
