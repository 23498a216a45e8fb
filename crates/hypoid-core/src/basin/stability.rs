//! Basin stability along ω: at every frequency of a grid, the share of
//! random initial states (the same ones at every ω, so the curves are
//! smooth) that settles on each attractor, attractors matched across ω by
//! the continuation branch they lie on.

use super::orbits::{match_branches, orbits_at_omega, unstable_orbits};
use super::par::par_map;
use super::run::{Progress, samples};
use super::{Attractor, BasinSettings, Basins};
use crate::branch::{Branch, ContinuationSettings};
use crate::model::Params;
use crate::sweep::Grid;
use std::ops::ControlFlow;

/// One attractor at one ω.
#[derive(Clone, Debug, PartialEq)]
pub struct StabilityRow {
    pub omega: f64,
    pub attractor: Attractor,
}

/// The attractors and their fractions at every ω of `omegas` (in the
/// order given), from `n` samples of the box `p` × `v` drawn with `seed`.
/// `on_omega` hears each frequency's basins as they are done, in order, and
/// may stop the run. The frequencies are shared out over the threads (each
/// one's samples on one thread: its first trajectories, followed one at a
/// time, would leave the others idle); the result is the same for any
/// thread count.
#[allow(clippy::too_many_arguments)]
pub fn stability(
    params: &Params,
    settings: &BasinSettings,
    omegas: &[f64],
    (p, v): (Grid, Grid),
    (n, seed): (usize, u64),
    (branches, cs): (&[Branch], &ContinuationSettings),
    cancel: &(dyn Fn() -> bool + Sync),
    on_omega: &mut dyn FnMut(&Basins) -> ControlFlow<()>,
) -> Vec<StabilityRow> {
    let threads = settings.threads.max(1);
    let one = BasinSettings {
        threads: 1,
        ..settings.clone()
    };
    let mut rows = Vec::new();
    for chunk in omegas.chunks(threads) {
        if cancel() {
            break;
        }
        let done = par_map(threads, chunk, |&omega| {
            at_omega(
                params,
                &one,
                omega,
                (p, v),
                (n, seed),
                (branches, cs),
                cancel,
            )
        });
        for (&omega, b) in chunk.iter().zip(done) {
            let Some(b) = b else {
                return rows;
            };
            rows.extend(
                b.attractors
                    .iter()
                    .filter(|a| a.kind.attracts())
                    .map(|a| StabilityRow {
                        omega,
                        attractor: a.clone(),
                    }),
            );
            if on_omega(&b).is_break() {
                return rows;
            }
        }
    }
    rows
}

/// The samples' basins at one ω, their attractors matched to the pieces
/// of branch; `None` if cancelled.
fn at_omega(
    params: &Params,
    settings: &BasinSettings,
    omega: f64,
    (p, v): (Grid, Grid),
    (n, seed): (usize, u64),
    (branches, cs): (&[Branch], &ContinuationSettings),
    cancel: &(dyn Fn() -> bool + Sync),
) -> Option<Basins> {
    let orbits = orbits_at_omega(branches, params, omega, cs);
    let others = unstable_orbits(&orbits);
    let mut quiet = |_: &Basins| ControlFlow::Continue(());
    let mut progress = Progress {
        cancel,
        on_batch: &mut quiet,
    };
    let mut b = samples(
        params,
        settings,
        omega,
        (p, v),
        (n, seed),
        &others,
        &mut progress,
    );
    if b.done < b.cells.len() {
        return None;
    }
    match_branches(&mut b.attractors, &orbits);
    Some(b)
}
