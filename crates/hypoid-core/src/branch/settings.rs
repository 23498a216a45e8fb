//! The range, steps, caps and budget of a continuation, and their bounds.

use crate::integrate::{Tolerances, Work};
use crate::violation::{Violation, short};

/// The range and the steps of a continuation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContinuationSettings {
    /// The parameter's range.
    pub from: f64,
    pub to: f64,
    /// Arclength steps in (p, v, μ).
    pub initial_step: f64,
    pub max_step: f64,
    pub min_step: f64,
    pub max_points: usize,
    pub tol: Tolerances,
    pub settle_tol: f64,
    /// Right-hand-side evaluations of the whole run (every branch, and
    /// every boundary curve, shares one count); past it the branch being
    /// traced ends with [`End::Budget`] and no other starts.
    pub max_evals: u64,
}

/// Most points a branch may be given.
pub const MAX_BRANCH_POINTS: usize = 100_000;
/// The largest step must be at least this fraction of the range (and the
/// smallest step): below it a branch cannot get anywhere and its points
/// all coincide.
pub const MIN_STEP_OF_RANGE: f64 = 1e-6;
/// The default total budget: about 15 minutes of work, ten times what the
/// longest runs of the paper's presets take (fig05d's and fig02c's
/// boundaries in rk, under 2e9).
pub const MAX_EVALS: u64 = 20_000_000_000;

impl ContinuationSettings {
    /// Branches over a sweep's ω range at its integration tolerance, the
    /// rest the defaults: what every run seeded by a sweep continues with
    /// (`figure --branches`, `reproduce`, the basins, the explorer's `C`
    /// and basin stability, `bench`).
    pub fn over(s: &crate::sweep::SweepSettings) -> ContinuationSettings {
        ContinuationSettings {
            from: s.grid.from,
            to: s.grid.to,
            tol: s.tol,
            ..ContinuationSettings::default()
        }
    }

    /// The smallest `max_step` these settings accept.
    pub fn least_max_step(&self) -> f64 {
        (MIN_STEP_OF_RANGE * (self.to - self.from).abs()).max(self.min_step)
    }

    /// Every setting out of its bounds, by field: `max_step`, `max_points`,
    /// `rtol`, `max_evals` (the range is the caller's: each command has its
    /// own).
    pub fn validate(&self) -> Result<(), Vec<Violation>> {
        let mut errs = Vec::new();
        let least = self.least_max_step();
        if !(self.max_step.is_finite() && self.max_step >= least) {
            errs.push(Violation::new(
                "max_step",
                format!(
                    "largest step = {}: must be finite and at least {} (a millionth of the range, and no less than the smallest step, {})",
                    short(self.max_step),
                    short(least),
                    short(self.min_step)
                ),
            ));
        }
        if !(2..=MAX_BRANCH_POINTS).contains(&self.max_points) {
            errs.push(Violation::new(
                "max_points",
                format!(
                    "points per branch = {}: must be from 2 to {MAX_BRANCH_POINTS}",
                    self.max_points
                ),
            ));
        }
        errs.extend(crate::sweep::tolerance_violation(self.tol));
        if self.max_evals == 0 {
            errs.push(Violation::new(
                "max_evals",
                "evaluation budget = 0: must be at least 1",
            ));
        }
        crate::violation::result(errs)
    }

    /// Whether `work` has spent the run's budget.
    pub(crate) fn spent(&self, work: &Work) -> bool {
        work.rhs_evals >= self.max_evals
    }
}

impl Default for ContinuationSettings {
    fn default() -> Self {
        ContinuationSettings {
            from: 0.2,
            to: 2.0,
            initial_step: 0.01,
            max_step: 0.5,
            min_step: 1e-6,
            max_points: 5_000,
            tol: Tolerances::default(),
            settle_tol: 1e-8,
            max_evals: MAX_EVALS,
        }
    }
}
