//! What the basin figures solve from a case: its two sweeps and its
//! branches (seeded as `continue` seeds them), then at one ω the basins
//! with the unstable orbits there listed and each attractor matched to its
//! branch, or along ω the basin stability. The box of initial states, when
//! none is given, is `default_box`'s around the motions known at ω.

use super::continuation_settings;
use hypoid_core::basin::{
    BasinSettings, Basins, Progress, StabilityRow, basins, default_box, match_branches,
    orbits_at_omega, stability, unstable_orbits,
};
use hypoid_core::{
    Branch, ContinuationSettings, Family, Grid, Metrics, Params, SweepPoint, SweepSettings,
    branches, collect_both, seeds_of,
};
use std::ops::ControlFlow;

/// A case's sweeps and branches over its grid.
pub struct Known {
    pub params: Params,
    pub up: Vec<SweepPoint>,
    pub down: Vec<SweepPoint>,
    pub branches: Vec<Branch>,
    pub cs: ContinuationSettings,
    /// The sweeps' grid step.
    pub step: f64,
}

/// Both sweeps over `s`'s grid and every branch they seed.
pub fn known(params: &Params, s: &SweepSettings, cancel: &dyn Fn() -> bool) -> Known {
    let (up, down) = collect_both(params, s);
    let cs = continuation_settings(s);
    let seeds = seeds_of(up.iter().chain(&down));
    let found = branches(&Family::in_omega(params, cs), s, &seeds, cancel).0;
    Known {
        params: params.clone(),
        up,
        down,
        branches: found,
        cs,
        step: s.grid.step,
    }
}

impl Known {
    /// The default box at `omega`: around the branches' orbits there and
    /// the sweeps' points within a grid step of it (as `attractors` and
    /// `basins` draw it).
    pub fn box_at(&self, omega: f64) -> (Grid, Grid) {
        let orbits = orbits_at_omega(&self.branches, &self.params, omega, &self.cs);
        let step = self.step * 1.001;
        let m: Vec<Metrics> = self
            .up
            .iter()
            .chain(&self.down)
            .filter(|p| (p.omega - omega).abs() <= step)
            .map(|p| p.metrics)
            .chain(orbits.iter().map(|o| o.point.metrics))
            .collect();
        default_box(&m, omega)
    }

    /// The default box of a run along ω: around every solved point of both
    /// sweeps, its speeds those at the top of the range.
    pub fn box_over(&self, top: f64) -> (Grid, Grid) {
        let m: Vec<Metrics> = self
            .up
            .iter()
            .chain(&self.down)
            .map(|p| p.metrics)
            .collect();
        default_box(&m, top)
    }

    /// The basins at `omega` on the grid `boxes`, the unstable orbits there
    /// listed and the attractors matched to their branches.
    pub fn basins_at(
        &self,
        settings: &BasinSettings,
        omega: f64,
        boxes: (Grid, Grid),
        cancel: &(dyn Fn() -> bool + Sync),
    ) -> Basins {
        let orbits = orbits_at_omega(&self.branches, &self.params, omega, &self.cs);
        let others = unstable_orbits(&orbits);
        let mut progress = Progress {
            cancel,
            on_batch: &mut |_| ControlFlow::Continue(()),
        };
        let mut b = basins(&self.params, settings, omega, boxes, &others, &mut progress);
        match_branches(&mut b.attractors, &orbits);
        b
    }

    /// Basin stability at every ω of `omegas`, `n` samples of `boxes` drawn
    /// with `seed` at each; `on_omega` hears each ω's basins when done.
    pub fn stability(
        &self,
        settings: &BasinSettings,
        omegas: &[f64],
        boxes: (Grid, Grid),
        (n, seed): (usize, u64),
        cancel: &(dyn Fn() -> bool + Sync),
        on_omega: &mut dyn FnMut(&Basins),
    ) -> Vec<StabilityRow> {
        stability(
            &self.params,
            settings,
            omegas,
            boxes,
            (n, seed),
            (&self.branches, &self.cs),
            cancel,
            &mut |b| {
                on_omega(b);
                ControlFlow::Continue(())
            },
        )
    }
}
