//! Running sweeps: points solved in grid order, each from the state the one
//! before ended in, handed out as they are done.

use super::steady::Steady;
use super::{Direction, DownStart, Start, Status, SweepPoint, SweepSettings, solve_sampled};
use crate::model::Params;
use std::ops::ControlFlow;

/// What the caller of a long run asks and hears: `cancel`, asked every
/// period, stops it; `seen` hears each point as it is done (a progress
/// count).
#[derive(Clone, Copy)]
pub struct Until<'a> {
    pub cancel: &'a (dyn Fn() -> bool + Sync),
    pub seen: &'a (dyn Fn() + Sync),
}

impl Until<'_> {
    /// To the end, unheard.
    pub const NEVER: Until<'static> = Until {
        cancel: &|| false,
        seen: &|| (),
    };
}

/// A point and, when they were asked for, its steady state's samples.
pub type OnSampled<'a> = dyn FnMut(SweepPoint, Option<Steady>) -> ControlFlow<()> + 'a;

/// Runs one sweep, handing every point to `on_point` as soon as it is done.
/// `on_point` may stop the sweep; `cancel` is asked every period.
/// Returns the number of points completed. A down sweep chained to the up
/// sweep ([`DownStart::UpEnd`]) solves the up sweep first, unreported.
pub fn run(
    params: &Params,
    settings: &SweepSettings,
    dir: Direction,
    cancel: &dyn Fn() -> bool,
    on_point: &mut dyn FnMut(SweepPoint) -> ControlFlow<()>,
) -> usize {
    run_sampled(params, settings, dir, (cancel, None), &mut |p, _| {
        on_point(p)
    })
}

/// [`run`], each point handed out with `per_period` uniform samples a
/// period of its steady state when that is `Some` (the order waterfall's
/// input, taken by the measurement itself).
pub fn run_sampled(
    params: &Params,
    settings: &SweepSettings,
    dir: Direction,
    (cancel, per_period): (&dyn Fn() -> bool, Option<usize>),
    on_point: &mut OnSampled,
) -> usize {
    let Some(start) = first_start(params, settings, dir, cancel) else {
        return 0;
    };
    run_from(
        params,
        settings,
        (dir, start),
        (cancel, per_period),
        on_point,
    )
}

/// Where a sweep in `dir` starts: from rest, or for a down sweep chained to
/// the up sweep ([`DownStart::UpEnd`]) from the end of the up sweep, solved
/// here; `None` if that was cancelled.
fn first_start(
    params: &Params,
    settings: &SweepSettings,
    dir: Direction,
    cancel: &dyn Fn() -> bool,
) -> Option<Start> {
    match (dir, settings.down_start) {
        (Direction::Down, DownStart::UpEnd) => {
            let up = (Direction::Up, Start::Rest);
            let up = gather(params, settings, up, (cancel, &|| (), None), |p, _| p);
            (!cancel()).then(|| end_start(&up))
        }
        _ => Some(Start::Rest),
    }
}

/// Where a sweep continuing `points` starts: from the state its last point
/// ended in if that point was solved, else from rest.
pub fn end_start(points: &[SweepPoint]) -> Start {
    match points.last() {
        Some(p) if p.status == Status::Ok => Start::Continue {
            state: p.end,
            period: p.period,
        },
        _ => Start::Rest,
    }
}

/// [`run`] with the first point starting at `start`.
fn run_from(
    params: &Params,
    settings: &SweepSettings,
    (dir, mut start): (Direction, Start),
    (cancel, per_period): (&dyn Fn() -> bool, Option<usize>),
    on_point: &mut OnSampled,
) -> usize {
    let mut done = 0;
    for (index, omega) in settings.grid.omegas(dir).into_iter().enumerate() {
        let at = (index, dir, omega);
        let (point, steady) = solve_sampled(params, settings, at, start, cancel, per_period);
        if point.status == Status::Cancelled {
            break;
        }
        // A failed point is flagged; the next one starts again from rest.
        start = if point.status == Status::Ok {
            Start::Continue {
                state: point.end,
                period: point.period,
            }
        } else {
            Start::Rest
        };
        done += 1;
        if on_point(point, steady).is_break() {
            break;
        }
    }
    done
}

/// Runs a sweep to completion and collects its points.
/// A down sweep chained to the up sweep ([`DownStart::UpEnd`]) runs the up
/// sweep first, as [`run`] does.
pub fn collect(params: &Params, settings: &SweepSettings, dir: Direction) -> Vec<SweepPoint> {
    collect_until(params, settings, dir, Until::NEVER)
}

/// [`collect`], until `until.cancel` says stop (then the points solved so
/// far), each point told to `until.seen`.
pub fn collect_until(
    params: &Params,
    settings: &SweepSettings,
    dir: Direction,
    until: Until,
) -> Vec<SweepPoint> {
    first_start(params, settings, dir, until.cancel).map_or_else(Vec::new, |start| {
        let how = (
            until.cancel as &dyn Fn() -> bool,
            until.seen as &dyn Fn(),
            None,
        );
        gather(params, settings, (dir, start), how, |p, _| p)
    })
}

/// [`collect_until`], every point with `per_period` samples a period of
/// its steady state (see [`run_sampled`]).
pub fn collect_sampled(
    params: &Params,
    settings: &SweepSettings,
    dir: Direction,
    per_period: usize,
    until: Until,
) -> Sampled {
    first_start(params, settings, dir, until.cancel).map_or_else(Vec::new, |start| {
        let how = (
            until.cancel as &dyn Fn() -> bool,
            until.seen as &dyn Fn(),
            Some(per_period),
        );
        gather(params, settings, (dir, start), how, |p, s| (p, s))
    })
}

/// A sweep from `start` to completion, its points.
pub fn collect_from(
    params: &Params,
    settings: &SweepSettings,
    dir: Direction,
    start: Start,
) -> Vec<SweepPoint> {
    gather(
        params,
        settings,
        (dir, start),
        (&|| false, &|| (), None),
        |p, _| p,
    )
}

/// Both directions: from rest on two threads, or chained ([`DownStart::UpEnd`]),
/// the down sweep after the up one, from its end.
pub fn collect_both(
    params: &Params,
    settings: &SweepSettings,
) -> (Vec<SweepPoint>, Vec<SweepPoint>) {
    collect_both_until(params, settings, Until::NEVER)
}

/// [`collect_both`], until `until.cancel` says stop, each point told to
/// `until.seen`.
pub fn collect_both_until(
    params: &Params,
    settings: &SweepSettings,
    until: Until,
) -> (Vec<SweepPoint>, Vec<SweepPoint>) {
    let sweep = |dir, start| {
        let how = (
            until.cancel as &dyn Fn() -> bool,
            until.seen as &dyn Fn(),
            None,
        );
        gather(params, settings, (dir, start), how, |p, _| p)
    };
    both(settings, &sweep, end_start)
}

/// The sweeps in `dirs` (one direction, or both as
/// [`collect_both_until`] runs them), the up sweep's points first.
pub fn collect_in(
    params: &Params,
    settings: &SweepSettings,
    dirs: &[Direction],
    until: Until,
) -> Vec<SweepPoint> {
    match dirs {
        [dir] => collect_until(params, settings, *dir, until),
        _ => {
            let (mut up, down) = collect_both_until(params, settings, until);
            up.extend(down);
            up
        }
    }
}

/// [`collect_both_until`], every point with `per_period` samples a period
/// of its steady state (see [`run_sampled`]).
pub fn collect_both_sampled(
    params: &Params,
    settings: &SweepSettings,
    per_period: usize,
    until: Until,
) -> (Sampled, Sampled) {
    let sweep = |dir, start| {
        let how = (
            until.cancel as &dyn Fn() -> bool,
            until.seen as &dyn Fn(),
            Some(per_period),
        );
        gather(params, settings, (dir, start), how, |p, s| (p, s))
    };
    both(
        settings,
        &sweep,
        |pts: &[(SweepPoint, Option<Steady>)]| end_start(pts.last().map(|p| p.0).as_slice()),
    )
}

/// One direction from `start`, each point (with its samples if asked) as
/// `keep` makes it, told to `seen` as it is done; `cancel` is asked every
/// period.
fn gather<T>(
    params: &Params,
    settings: &SweepSettings,
    from: (Direction, Start),
    (cancel, seen, per_period): (&dyn Fn() -> bool, &dyn Fn(), Option<usize>),
    keep: impl Fn(SweepPoint, Option<Steady>) -> T,
) -> Vec<T> {
    let mut pts = Vec::with_capacity(settings.grid.len());
    run_from(params, settings, from, (cancel, per_period), &mut |p, s| {
        seen();
        pts.push(keep(p, s));
        ControlFlow::Continue(())
    });
    pts
}

/// A sweep's points with their samples.
pub type Sampled = Vec<(SweepPoint, Option<Steady>)>;

/// Up and down by `sweep` (one direction from a start): chained when the
/// settings say so, `start_of` the up sweep's points giving the down
/// sweep's start, or from rest on two threads.
fn both<T: Send>(
    settings: &SweepSettings,
    sweep: &(dyn Fn(Direction, Start) -> Vec<T> + Sync),
    start_of: impl Fn(&[T]) -> Start,
) -> (Vec<T>, Vec<T>) {
    if settings.down_start == DownStart::UpEnd {
        let up = sweep(Direction::Up, Start::Rest);
        let down = sweep(Direction::Down, start_of(&up));
        return (up, down);
    }
    // Both on threads of their own while this one waits: a sweep on the
    // calling thread made the scheduler start the spawned one on the same
    // core, and the two shared it for milliseconds (whole `hypoid sweep`
    // 30.0 ms ± 4.9 against 23.9 ms ± 1.7 with two spawned threads, hyperfine).
    std::thread::scope(|s| {
        let down = s.spawn(|| sweep(Direction::Down, Start::Rest));
        let up = s.spawn(|| sweep(Direction::Up, Start::Rest));
        let join = |h: std::thread::ScopedJoinHandle<'_, Vec<T>>| {
            h.join().unwrap_or_else(|e| std::panic::resume_unwind(e))
        };
        (join(up), join(down))
    })
}
