//! The explorer's map job: its rows over the cores (the pool of
//! `hypoid map`), the coarse pass first, then the boundary curves.

use super::{MapJob, Report, caught, panic_message};
use crossbeam_channel::Sender;
use hypoid_core::{ContinuationSettings, Event, boundaries};
use std::ops::ControlFlow;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::Instant;

pub fn run(g: u64, job: MapJob, stale: &(dyn Fn() -> bool + Sync), out: &Sender<Report>) {
    let started = Instant::now();
    let ms = || started.elapsed().as_millis() as u64;
    let threads = std::thread::available_parallelism().map_or(2, |n| n.get());
    let (mut solved, mut coarse_ms) = (0, 0);
    let run = catch_unwind(AssertUnwindSafe(|| {
        crate::map::pool::solve_rows(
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
                let _ = out.send(Report::MapRow {
                    generation: g,
                    row,
                    up,
                    down,
                });
                ControlFlow::Continue(())
            },
        )
    }));
    if stale() {
        return;
    }
    if let Err(payload) = run {
        let _ = out.send(Report::MapBoundaries {
            generation: g,
            result: Err(format!("map panicked: {}", panic_message(&*payload))),
        });
        return;
    }
    let _ = out.send(Report::MapDone {
        generation: g,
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
    let _ = out.send(Report::MapBoundaries {
        generation: g,
        result,
    });
}
