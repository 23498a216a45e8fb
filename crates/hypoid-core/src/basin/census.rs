//! What the basins at any ω of a case are read against: its two sweeps
//! and every branch they seed. From them come the unstable orbits listed
//! beside the attractors, the branch each attractor lies on, and the
//! default box of initial states. One source for every caller (the
//! commands, the figures, the report, the explorer).

use super::orbits::{BranchOrbit, match_branches, orbits_at_omega, unstable_orbits};
use super::run::{Progress, basins, samples};
use super::stability::{StabilityRow, stability};
use super::{BasinSettings, Basins, default_box};
use crate::branch::{Branch, ContinuationSettings, Family, branches, seeds_of};
use crate::model::Params;
use crate::sweep::{Grid, Metrics, SweepPoint, SweepSettings, Until, collect_both_until};
use std::ops::ControlFlow;

/// A case's sweeps and branches over a grid.
#[derive(Clone, Debug)]
pub struct Census {
    pub params: Params,
    pub up: Vec<SweepPoint>,
    pub down: Vec<SweepPoint>,
    pub branches: Vec<Branch>,
    pub cs: ContinuationSettings,
    /// The sweeps' grid step: how near a point must be to count at an ω.
    pub step: f64,
}

impl Census {
    /// Both sweeps over `s`'s grid and every branch they seed; `cancel` is
    /// asked every period of the sweeps and at every continued point.
    pub fn new(params: &Params, s: &SweepSettings, cancel: &(dyn Fn() -> bool + Sync)) -> Census {
        let until = Until {
            cancel,
            seen: &|| (),
        };
        let (up, down) = collect_both_until(params, s, until);
        let cs = ContinuationSettings::over(s);
        let seeds = seeds_of(up.iter().chain(&down));
        let found = branches(&Family::in_omega(params, cs), s, &seeds, cancel).0;
        Census {
            params: params.clone(),
            up,
            down,
            branches: found,
            cs,
            step: s.grid.step,
        }
    }

    /// The branches' orbits at `omega`.
    pub fn orbits_at(&self, omega: f64) -> Vec<BranchOrbit> {
        orbits_at_omega(&self.branches, &self.params, omega, &self.cs)
    }

    /// The motions known over `lo..=hi`: the sweeps' points within a grid
    /// step of it, and `orbits`.
    pub fn known(&self, (lo, hi): (f64, f64), orbits: &[BranchOrbit]) -> Vec<Metrics> {
        let step = self.step * 1.001;
        self.up
            .iter()
            .chain(&self.down)
            .filter(|p| p.omega >= lo - step && p.omega <= hi + step)
            .map(|p| p.metrics)
            .chain(orbits.iter().map(|o| o.point.metrics))
            .collect()
    }

    /// The default box at `omega`: around the orbits there and the sweeps'
    /// points within a grid step.
    pub fn box_at(&self, omega: f64) -> (Grid, Grid) {
        default_box(&self.known((omega, omega), &self.orbits_at(omega)), omega)
    }

    /// The default box of a run along ω: around every point of both
    /// sweeps, its speeds those at the top of the range.
    pub fn box_over(&self, top: f64) -> (Grid, Grid) {
        default_box(&self.known((f64::NEG_INFINITY, f64::INFINITY), &[]), top)
    }

    /// The basins at `omega` on the grid `boxes` (or, with `draw = Some((n,
    /// seed))`, of `n` random states of the box), the unstable orbits
    /// there listed and the attractors matched to their branches.
    pub fn basins_at(
        &self,
        settings: &BasinSettings,
        (omega, boxes): (f64, (Grid, Grid)),
        draw: Option<(usize, u64)>,
        progress: &mut Progress,
    ) -> Basins {
        let orbits = self.orbits_at(omega);
        self.basins_among(settings, (omega, boxes), &orbits, draw, progress)
    }

    /// [`Census::basins_at`] with the orbits at ω already found.
    pub fn basins_among(
        &self,
        settings: &BasinSettings,
        (omega, boxes): (f64, (Grid, Grid)),
        orbits: &[BranchOrbit],
        draw: Option<(usize, u64)>,
        progress: &mut Progress,
    ) -> Basins {
        let others = unstable_orbits(orbits);
        let p = &self.params;
        let mut b = match draw {
            Some(d) => samples(p, settings, omega, boxes, d, &others, progress),
            None => basins(p, settings, omega, boxes, &others, progress),
        };
        match_branches(&mut b.attractors, orbits);
        b
    }

    /// Basin stability at every ω of `omegas`, `n` samples of `boxes`
    /// drawn with `seed` at each; `on_omega` hears each ω's basins.
    pub fn stability(
        &self,
        settings: &BasinSettings,
        (omegas, boxes): (&[f64], (Grid, Grid)),
        (n, seed): (usize, u64),
        cancel: &(dyn Fn() -> bool + Sync),
        on_omega: &mut dyn FnMut(&Basins) -> ControlFlow<()>,
    ) -> Vec<StabilityRow> {
        stability(
            &self.params,
            settings,
            omegas,
            boxes,
            (n, seed),
            (&self.branches, &self.cs),
            cancel,
            on_omega,
        )
    }
}
