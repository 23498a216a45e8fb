//! Attractors and their basins at one frequency (MODEL.md §9b): which
//! steady state the gear settles on from each initial state (p0, p0') at
//! phase 0 of the excitation, and how likely each one is.
//!
//! Cell mapping with early termination: a trajectory of the stroboscopic
//! map stops as soon as it enters a cell already labelled, or the Floquet
//! neighbourhood of a known stable orbit, and every cell it passed through
//! takes its label. What reaches neither within its budget is identified
//! as the sweeps identify a point (Newton shooting, Lyapunov exponents) and
//! becomes a new attractor.
//!
//! Work is done in batches of 1, 1, 2, 4, … 2048 trajectories (a grid's
//! nodes coarse to fine): the trajectories of one batch see only the
//! labels of the batches before, so the result is the same for any number
//! of threads.

mod bounds;
mod census;
mod follow;
mod identify;
mod orbits;
mod par;
mod request;
mod rng;
mod run;
mod stability;
mod store;

pub use bounds::{MAX_NODES, check_span, default_box, parse_span};
pub use census::Census;
pub use identify::same_attractor;
pub use orbits::{BranchOrbit, match_branches, orbits_at_omega, unstable_orbits};
pub use request::{
    FOLLOW_PERIODS, MAX_CELLS, Refused, SAMPLES, THREADS, attractors_extra, basins_extra,
    check_omega, omega_grid, span_text, stability_extra, sweep_of, the_box, too_many_cells,
};
pub use rng::SplitMix64;
pub use run::{Progress, basins, samples};
pub use stability::{StabilityRow, stability};

use crate::integrate::Work;
use crate::sweep::{Floquet, Grid, Impact, Lyapunov, Metrics, SweepSettings};
use serde::{Deserialize, Serialize};
use strum::VariantArray;

/// The label of a cell whose trajectory reached no attractor within its
/// budget.
pub const NO_ATTRACTOR: i32 = -1;
/// The label of a cell whose trajectory diverged (or whose step collapsed).
pub const DIVERGED: i32 = -2;

/// What an attractor (or a listed unstable orbit) is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, VariantArray)]
#[serde(rename_all = "snake_case")]
pub enum AttractorKind {
    /// A stable periodic orbit, Newton-refined.
    Periodic,
    /// A chaotic attractor: largest Lyapunov exponent positive.
    Chaotic,
    /// An attracting torus of the strobe map.
    QuasiPeriodic,
    /// An unstable orbit with one multiplier outside the unit circle: its
    /// stable manifold is the basin boundary (fraction 0).
    Saddle,
    /// An unstable orbit with both multipliers outside (fraction 0).
    Unstable,
}

impl AttractorKind {
    /// Whether trajectories settle on it (the others are listed with
    /// fraction 0, to name what organises the basin boundary).
    pub fn attracts(self) -> bool {
        matches!(
            self,
            AttractorKind::Periodic | AttractorKind::Chaotic | AttractorKind::QuasiPeriodic
        )
    }
}

/// One attractor of the stroboscopic map at phase 0.
#[derive(Clone, Debug, PartialEq)]
pub struct Attractor {
    /// Its label in the cells (0, 1, …, in the order found).
    pub id: usize,
    pub kind: AttractorKind,
    /// Least period, in excitation periods (periodic orbits only).
    pub period: Option<u32>,
    pub impact: Impact,
    /// Over one cycle of an orbit; averaged over the measured window of a
    /// chaotic or quasi-periodic attractor.
    pub metrics: Metrics,
    /// A state on it at phase 0 (an orbit's: a point of its cycle).
    pub x0: [f64; 2],
    /// Multipliers of the period map (orbits only).
    pub floquet: Option<Floquet>,
    pub lyapunov: Option<Lyapunov>,
    /// Its strobe points: the m points of an orbit's cycle, a cloud of a
    /// chaotic attractor's.
    pub strobe: Vec<[f64; 2]>,
    /// Share of the initial states that settle on it, and its standard
    /// error √(f(1−f)/N).
    pub fraction: f64,
    pub fraction_se: f64,
    /// The piece of continuation branch it lies on (between changes of
    /// stability, [`BranchOrbit::piece`]), where branches were traced: two
    /// attractors on one S-shaped branch are told apart, and one attractor
    /// keeps its piece along ω.
    pub branch: Option<usize>,
}

impl Attractor {
    /// Largest multiplier modulus, for orbits.
    pub fn max_multiplier(&self) -> Option<f64> {
        self.floquet.map(|f| f.max_modulus())
    }
}

/// How basins are computed.
#[derive(Clone, Debug, PartialEq)]
pub struct BasinSettings {
    /// Tolerances, budget and shooting of the identification (as a sweep's).
    pub sweep: SweepSettings,
    /// Periods a trajectory follows the map before it is identified.
    pub max_periods: u32,
    /// Worker threads (the result does not depend on them).
    pub threads: usize,
    /// Whether early termination is used (off: every trajectory is
    /// identified on its own, the reference the early-terminated map is
    /// tested against).
    pub early: bool,
}

impl Default for BasinSettings {
    fn default() -> Self {
        BasinSettings {
            sweep: SweepSettings::default(),
            max_periods: 120,
            threads: 1,
            early: true,
        }
    }
}

/// One initial state and where it went.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    pub p0: f64,
    pub v0: f64,
    /// The attractor's id, [`NO_ATTRACTOR`] or [`DIVERGED`].
    pub attractor: i32,
    /// Periods its trajectory took before it was labelled (0: its cell was
    /// labelled already by a trajectory passing through).
    pub periods: u32,
}

impl Cell {
    /// Whether its trajectory has been followed (a progress report has
    /// cells not yet done).
    pub fn is_done(&self) -> bool {
        self.periods != NOT_DONE
    }
}

/// The basins at one frequency: the attractors found and every initial
/// state's label. For a grid, cells run v outer, p inner.
#[derive(Clone, Debug, PartialEq)]
pub struct Basins {
    pub omega: f64,
    /// The grid of initial states (for random samples: the box, its step
    /// the label cells' size).
    pub p: Grid,
    pub v: Grid,
    pub attractors: Vec<Attractor>,
    pub cells: Vec<Cell>,
    /// Cells done so far (all of them once finished; fewer in a progress
    /// report or after a cancel).
    pub done: usize,
    pub work: Work,
}

impl Basins {
    /// Each attractor's fraction and its standard error, from the cells
    /// done: f = n/N, se = √(f(1−f)/N).
    pub fn set_fractions(&mut self) {
        let labelled: Vec<i32> = self
            .cells
            .iter()
            .filter(|c| c.is_done())
            .map(|c| c.attractor)
            .collect();
        let n = labelled.len().max(1) as f64;
        for a in &mut self.attractors {
            let k = labelled.iter().filter(|&&l| l == a.id as i32).count() as f64;
            a.fraction = k / n;
            a.fraction_se = (a.fraction * (1.0 - a.fraction) / n).sqrt();
        }
    }

    /// The attractor a label names.
    pub fn attractor(&self, label: i32) -> Option<&Attractor> {
        usize::try_from(label)
            .ok()
            .and_then(|i| self.attractors.get(i))
    }
}

/// A cell not yet done (in a progress report).
pub(crate) const NOT_DONE: u32 = u32::MAX;
