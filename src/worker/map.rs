//! The explorer's map job: its rows over the cores (the pool of
//! `hypoid map`), the coarse pass first, then the boundary curves.

use super::{Env, Failure, Job, Lane, Output, Sink, caught, panic_message};
use hypoid_core::{ContinuationSettings, Event, boundaries};
use std::ops::ControlFlow;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::Instant;

/// The explorer's map: rows solved in `order`, the first `coarse` of them
/// the coarse pass, then the boundary curves over the map's y range.
#[derive(Clone, Debug)]
pub struct MapJob {
    pub generation: u64,
    pub map: hypoid_core::map::Map,
    pub order: Vec<usize>,
    pub coarse: usize,
}

impl Job for MapJob {
    const LANE: Lane = Lane::Map;
    const THREADS: &'static [&'static str] = &["map"];

    fn generation(&self) -> u64 {
        self.generation
    }

    fn run(self, _: usize, env: &Env<'_>) {
        run(self, env.stale, &env.out);
    }
}

fn run(job: MapJob, stale: &(dyn Fn() -> bool + Sync), out: &Sink<'_>) {
    let started = Instant::now();
    let ms = || started.elapsed().as_millis() as u64;
    let threads = std::thread::available_parallelism().map_or(2, std::num::NonZero::get);
    let (mut solved, mut coarse_ms) = (0, 0);
    let run = catch_unwind(AssertUnwindSafe(|| {
        hypoid_core::map::pool::solve_rows(
            &job.map,
            &job.order,
            threads,
            &format!("{}-map", super::THREAD_PREFIX),
            stale,
            &mut |row, (up, down)| {
                if stale() {
                    return ControlFlow::Break(());
                }
                solved += 1;
                if solved == job.coarse {
                    coarse_ms = ms();
                }
                out.send(Output::MapRow { row, up, down });
                ControlFlow::Continue(())
            },
        );
    }));
    if stale() {
        return;
    }
    if let Err(payload) = run {
        out.send(Output::MapBoundaries {
            result: Err(Failure::Panicked {
                what: "map",
                message: panic_message(&*payload),
            }),
        });
        return;
    }
    out.send(Output::MapDone {
        coarse_ms,
        done_ms: ms(),
    });
    let (y, grid) = (job.map.y, job.map.settings.grid);
    let kinds = [Event::Fold, Event::PeriodDoubling, Event::Grazing];
    let Some(result) = caught("boundaries", stale, || {
        boundaries(
            &job.map.params,
            y.param,
            &kinds,
            (y.from, y.to),
            (grid.from, grid.to),
            ContinuationSettings::default().max_step,
            stale,
        )
    }) else {
        return;
    };
    out.send(Output::MapBoundaries { result });
}
