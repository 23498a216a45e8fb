//! Batches of trajectories (1, 1, 2, 4, … 2048; a grid's nodes coarse to
//! fine): each followed on the worker threads against the labels of the
//! batches before, then merged in a fixed order, so the result does not
//! depend on the thread count.

use super::follow::{Ending, Followed, Known, Neighbourhood, follow};
use super::identify::{Identified, identify, same};
use super::par::par_map;
use super::rng::SplitMix64;
use super::store::Store;
use super::{Attractor, AttractorKind, BasinSettings, Basins, Cell, NO_ATTRACTOR, NOT_DONE};
use crate::integrate::{State, Tolerances, Work};
use crate::model::{Gear, Params};
use crate::sweep::Grid;
use crate::sweep::settle::dist;
use std::ops::ControlFlow;

/// A stable orbit's neighbourhood is this times (1 − |μ|max) wide
/// (relative): contracting fast, wide; near a fold, thin.
const NEAR: f64 = 0.05;
/// And at most this share of the distance to the nearest other orbit.
const NEAR_SHARE: f64 = 0.25;
/// Trajectories per batch at most: a batch sees the labels of the ones
/// before, so smaller batches terminate earlier; each is a progress report.
const BATCH: usize = 2048;
/// The coarsest level of a grid has at least this many nodes.
const FIRST_LEVEL: usize = 16;

/// Trajectories are followed to this tolerance at least (the sweep's
/// when tighter): a label needs the trajectory only to a cell's size, and
/// what reaches nothing known is identified at the sweep's tolerance.
/// Measured against every node solved alone at 1e-8 on 0.25 grids: 2009
/// of 2009 labels equal (fig03, 0.85) and 2006 of 2009 (table1-heavy,
/// 0.91), as at 1e-6; 1e-6 took 0.46 times the evaluations of 1e-8 (1,000
/// samples of fig03), 1e-5 0.73 times those of 1e-6.
const FOLLOW_TOL: f64 = 1e-5;

fn follow_tol(t: Tolerances) -> Tolerances {
    Tolerances {
        rtol: t.rtol.max(FOLLOW_TOL),
        atol: t.atol.max(FOLLOW_TOL),
    }
}

/// What a long run reports to and asks of its caller.
pub struct Progress<'a> {
    pub cancel: &'a (dyn Fn() -> bool + Sync),
    /// After every batch, with the cells so far; `Break` stops the run.
    pub on_batch: &'a mut dyn FnMut(&Basins) -> ControlFlow<()>,
}

struct Run<'a> {
    params: &'a Params,
    settings: &'a BasinSettings,
    gear: Gear,
    store: Store,
    /// Unstable orbits known (listed, and kept out of the neighbourhoods).
    others: &'a [Attractor],
    near: Vec<Neighbourhood>,
    out: Basins,
}

/// The basins on the grid `p` × `v` at `omega`; `others` are unstable
/// orbits known at this ω (from continuation), appended to the list.
pub fn basins(
    params: &Params,
    settings: &BasinSettings,
    omega: f64,
    (p, v): (Grid, Grid),
    others: &[Attractor],
    progress: &mut Progress,
) -> Basins {
    let (np, nv) = (p.len(), v.len());
    let cells = (0..nv)
        .flat_map(|j| (0..np).map(move |i| (i, j)))
        .map(|(i, j)| cell(p.omega(i), v.omega(j)))
        .collect();
    let mut run = Run::new(params, settings, omega, (p, v), others, cells);
    let order = coarse_to_fine(np, nv);
    run.all(&order, progress);
    run.finish()
}

/// `n` initial states drawn uniformly from the box of `p` × `v` (their
/// steps the label cells' size) with `seed`.
pub fn samples(
    params: &Params,
    settings: &BasinSettings,
    omega: f64,
    (p, v): (Grid, Grid),
    (n, seed): (usize, u64),
    others: &[Attractor],
    progress: &mut Progress,
) -> Basins {
    let mut rng = SplitMix64::new(seed);
    let cells = (0..n)
        .map(|_| {
            let a = p.from + rng.unit() * (p.to - p.from);
            cell(a, v.from + rng.unit() * (v.to - v.from))
        })
        .collect();
    let mut run = Run::new(params, settings, omega, (p, v), others, cells);
    run.all(&(0..n).collect::<Vec<_>>(), progress);
    run.finish()
}

fn cell(p0: f64, v0: f64) -> Cell {
    Cell {
        p0,
        v0,
        attractor: NO_ATTRACTOR,
        periods: NOT_DONE,
    }
}

/// The grid's node indices, coarsest level first: strides of powers of two
/// halving down to 1, each level the nodes not in a coarser one.
fn coarse_to_fine(np: usize, nv: usize) -> Vec<usize> {
    let nodes = |s: usize| np.div_ceil(s) * nv.div_ceil(s);
    let mut s = 1;
    while nodes(2 * s) >= FIRST_LEVEL && 2 * s < np.max(nv) {
        s *= 2;
    }
    let mut order = Vec::with_capacity(np * nv);
    let mut stride = s;
    loop {
        for j in (0..nv).step_by(stride) {
            for i in (0..np).step_by(stride) {
                let coarser = stride < s && i % (2 * stride) == 0 && j % (2 * stride) == 0;
                if !coarser {
                    order.push(j * np + i);
                }
            }
        }
        if stride == 1 {
            return order;
        }
        stride /= 2;
    }
}

impl<'a> Run<'a> {
    fn new(
        params: &'a Params,
        settings: &'a BasinSettings,
        omega: f64,
        (p, v): (Grid, Grid),
        others: &'a [Attractor],
        cells: Vec<Cell>,
    ) -> Self {
        let store = Store::new(&p, &v);
        Run {
            params,
            settings,
            gear: Gear::new(params, omega),
            store,
            others,
            near: Vec::new(),
            out: Basins {
                omega,
                p,
                v,
                attractors: Vec::new(),
                cells,
                done: 0,
                work: Work::default(),
            },
        }
    }

    /// Every cell of `order`, in batches.
    fn all(&mut self, order: &[usize], progress: &mut Progress) {
        let mut first = 0;
        while first < order.len() {
            // Batches double from one trajectory: the first ones find the
            // attractors (one is followed to its end before the next start
            // sees its neighbourhood), the later ones mostly stop at once.
            let size = first.clamp(1, BATCH);
            let batch = &order[first..(first + size).min(order.len())];
            if !self.batch(batch, progress.cancel) {
                return;
            }
            first += batch.len();
            self.out.done = first;
            self.out.set_fractions();
            if (progress.on_batch)(&self.out).is_break() {
                return;
            }
        }
    }

    /// Follows and labels one batch; false if cancelled (and then nothing
    /// of the batch is labelled: a report holds whole batches only).
    fn batch(&mut self, batch: &[usize], cancel: &(dyn Fn() -> bool + Sync)) -> bool {
        if cancel() {
            return false;
        }
        let followed = self.follow_all(batch, cancel);
        if followed
            .iter()
            .any(|f| matches!(f.ending, Ending::Cancelled))
        {
            return false;
        }
        let found = self.identify_unknown(&followed, cancel);
        if found
            .iter()
            .any(|(id, _)| matches!(id, Identified::Cancelled))
        {
            return false;
        }
        self.merge(batch, followed, found);
        true
    }

    /// The batch's trajectories, on the worker threads, against the labels
    /// of the batches before (none without early termination: then every
    /// trajectory is identified from its start).
    fn follow_all(&self, batch: &[usize], cancel: &(dyn Fn() -> bool + Sync)) -> Vec<Followed> {
        let s = self.settings;
        let starts: Vec<[f64; 2]> = batch
            .iter()
            .map(|&k| [self.out.cells[k].p0, self.out.cells[k].v0])
            .collect();
        let empty = Store::new(&self.out.p, &self.out.v);
        let known = if s.early {
            Known {
                store: &self.store,
                near: &self.near,
            }
        } else {
            Known {
                store: &empty,
                near: &[],
            }
        };
        let max = if s.early { s.max_periods } else { 0 };
        let (gear, tol) = (self.gear, follow_tol(s.sweep.tol));
        par_map(s.threads, &starts, |x| {
            follow((&gear, tol), *x, &known, max, cancel)
        })
    }

    /// What the trajectories that reached nothing known settle on, in
    /// their order.
    fn identify_unknown(
        &self,
        followed: &[Followed],
        cancel: &(dyn Fn() -> bool + Sync),
    ) -> Vec<(Identified, Work)> {
        let unknown: Vec<State> = followed
            .iter()
            .filter_map(|f| match f.ending {
                Ending::Unknown(x) => Some(x),
                _ => None,
            })
            .collect();
        let (params, s, omega) = (self.params, self.settings, self.out.omega);
        par_map(s.threads, &unknown, |&x| {
            identify(params, s, omega, x, cancel)
        })
    }

    /// Labels the batch's cells (and the cells their trajectories passed
    /// through), in the batch's order: new attractors take the next ids.
    fn merge(&mut self, batch: &[usize], followed: Vec<Followed>, found: Vec<(Identified, Work)>) {
        let mut found = found.into_iter();
        for (f, &k) in followed.into_iter().zip(batch) {
            self.out.work += f.work;
            let label = match f.ending {
                Ending::Label(l) => l,
                Ending::Unknown(_) => {
                    let (id, w) = found.next().expect("one identification per unknown");
                    self.out.work += w;
                    match id {
                        Identified::Found(a) => self.add(*a),
                        Identified::Label(l) => l,
                        Identified::Cancelled => unreachable!("a cancelled batch is not merged"),
                    }
                }
                Ending::Cancelled => unreachable!("a cancelled batch is not merged"),
            };
            let c = &mut self.out.cells[k];
            c.attractor = label;
            c.periods = f.periods;
            if self.settings.early && label != NO_ATTRACTOR {
                for key in f.path {
                    self.store.label(key, label);
                }
            }
        }
    }

    /// The attractor's id, a new one's if it is new.
    fn add(&mut self, mut a: Attractor) -> i32 {
        if let Some(e) = self.out.attractors.iter().find(|e| same(e, &a)) {
            return e.id as i32;
        }
        a.id = self.out.attractors.len();
        let label = a.id as i32;
        if self.settings.early && a.kind != AttractorKind::Periodic {
            for x in &a.strobe {
                if let Some(k) = self.store.key(*x) {
                    self.store.label(k, label);
                }
            }
        }
        self.out.attractors.push(a);
        self.near = self.neighbourhoods();
        label
    }

    /// The stable orbits' neighbourhoods, each kept clear of the others.
    fn neighbourhoods(&self) -> Vec<Neighbourhood> {
        let all: Vec<&Attractor> = self.out.attractors.iter().chain(self.others).collect();
        self.out
            .attractors
            .iter()
            .filter(|a| a.kind == AttractorKind::Periodic)
            .filter_map(|a| {
                let rho = a.max_multiplier()?;
                let clear = all
                    .iter()
                    .filter(|b| !std::ptr::eq(**b, a))
                    .flat_map(|b| b.strobe.iter())
                    .flat_map(|y| a.strobe.iter().map(move |x| dist(x, y)))
                    .fold(f64::INFINITY, f64::min);
                let radius = (NEAR * (1.0 - rho)).min(NEAR_SHARE * clear);
                Some(Neighbourhood {
                    label: a.id as i32,
                    points: a.strobe.clone(),
                    radius,
                })
            })
            .collect()
    }

    fn finish(mut self) -> Basins {
        self.out.set_fractions();
        let n = self.out.attractors.len();
        self.out
            .attractors
            .extend(self.others.iter().cloned().enumerate().map(|(i, mut o)| {
                o.id = n + i;
                o.fraction = 0.0;
                o.fraction_se = 0.0;
                o
            }));
        self.out
    }
}

#[cfg(test)]
mod tests {
    use super::coarse_to_fine;

    #[test]
    fn the_levels_visit_every_node_once_coarsest_first() {
        for (np, nv) in [(1, 1), (5, 3), (201, 241), (64, 64), (2, 100)] {
            let order = coarse_to_fine(np, nv);
            let mut seen = order.clone();
            seen.sort_unstable();
            assert_eq!(seen, (0..np * nv).collect::<Vec<_>>(), "{np}×{nv}");
        }
        // 201 × 241: the first 16 nodes are the stride-64 lattice.
        let order = coarse_to_fine(201, 241);
        assert!(
            order[..16]
                .iter()
                .all(|k| (k % 201) % 64 == 0 && (k / 201) % 64 == 0)
        );
    }
}
