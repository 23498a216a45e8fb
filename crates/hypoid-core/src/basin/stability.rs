//! Basin stability along ω: at every frequency of a grid, the share of
//! random initial states (the same ones at every ω, so the curves are
//! smooth) that settles on each attractor, attractors matched across ω by
//! the continuation branch they lie on.

use super::orbits::{match_branches, orbits_at_omega, unstable_orbits};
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
/// `on_omega` hears each frequency's basins as they are done and may stop
/// the run.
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
    let mut rows = Vec::new();
    for &omega in omegas {
        if cancel() {
            break;
        }
        let orbits = orbits_at_omega(branches, params, omega, cs);
        let others = unstable_orbits(&orbits);
        let mut progress = Progress {
            cancel,
            on_batch: &mut |_| ControlFlow::Continue(()),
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
            break;
        }
        match_branches(&mut b.attractors, &orbits);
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
            break;
        }
    }
    rows
}
