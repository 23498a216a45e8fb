//! Frequency sweeps with continuation (MODEL.md, "Frequency sweep").
//!
//! Each point starts from the state the previous one ended in, at a whole
//! number of periods, so the forcing phase stays continuous; the first point
//! starts from the static deflection. Where the response is multi-valued the
//! up and down sweeps therefore follow different branches: the jumps.
//!
//! The down sweep starts from rest at the top of the range, unless
//! [`DownStart::UpEnd`] chains it to the up sweep's end state (a run-down
//! test after a run-up): the paper does not say which it used.
//!
//! Points are handed out one at a time through a callback, and a cancel check
//! runs every period, so the CLI and the TUI drive the very same code.

mod affine;
mod assign;
pub mod chaos01;
mod classify;
pub mod grid;
pub mod kind;
mod least;
pub mod lyapunov;
pub mod measure;
pub(crate) mod period;
pub(crate) mod point;
mod run;
pub mod settle;
pub mod shoot;
mod solve;
pub mod steady;
pub mod trace;

pub use grid::{Direction, Grid};
pub use kind::{Kind, Lyapunov};
pub use measure::{Impact, Metrics};

pub use run::{
    Sampled, Until, collect, collect_both, collect_both_sampled, collect_both_until, collect_from,
    collect_in, collect_sampled, collect_until, end_start, run, run_sampled,
};
pub use solve::{Start, solve_point, solve_sampled};

use crate::integrate::{Failure, FailureKind, State, Tolerances, Work};
use crate::linalg::{Mat2, Mat2Ops};
use crate::model::{Gear, Params};
use crate::violation::{self, Violation};
use serde::{Deserialize, Serialize};
use strum::VariantArray;

/// How long each point settles before it is measured.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Settle {
    /// Until the stroboscopic map has converged for some period m ≤ 8.
    Auto,
    /// A fixed number of periods.
    Fixed(u32),
}

/// How each point reaches its steady state.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default, VariantArray)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Time-marching until the stroboscopic map settles.
    March,
    /// Newton shooting on the period map, checked against marching; with
    /// `Settle::Auto` only (a fixed settling length means marching).
    #[default]
    Shoot,
}

/// Where the down sweep starts. Multi-valued ranges make it matter: fig09c's
/// period-2 band at high ω is reached from rest, not from the up sweep's end.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default, VariantArray)]
#[serde(rename_all = "snake_case")]
pub enum DownStart {
    /// At rest at the static deflection, at the top ω: both directions are
    /// independent, and run at once.
    #[default]
    Rest,
    /// From the up sweep's last solved state, at the same top ω: the down
    /// sweep waits for the up sweep.
    UpEnd,
}

impl DownStart {
    /// From a flag's value: the serde name with `-` for `_` (`up-end`), as
    /// clap spells every other choice.
    pub fn from_flag(s: &str) -> Option<DownStart> {
        crate::names::Named::parse(&s.replace('-', "_"))
    }

    /// The choices as flags take them: "rest or up-end".
    pub fn flag_choices() -> String {
        <DownStart as crate::names::Named>::choices().replace('_', "-")
    }
}

/// How a point was solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, VariantArray)]
#[serde(rename_all = "snake_case")]
pub enum SolvedBy {
    /// Newton from the previous point's state.
    Newton,
    /// Marching first (the branch ended or Newton failed), then Newton.
    MarchNewton,
    /// Marching only.
    March,
}

/// Largest Floquet multiplier modulus above which an orbit counts as close to
/// a bifurcation: shooting then checks it by marching, and the explorer marks it.
pub const NEAR_BIFURCATION: f64 = 0.95;

/// Floquet stability of a periodic steady state.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Floquet {
    /// The two multipliers (eigenvalues of the monodromy matrix of the
    /// m-period map), as (re, im).
    pub multipliers: [(f64, f64); 2],
}

impl Floquet {
    pub fn from_monodromy(phi: Mat2) -> Floquet {
        let (tr, det) = (phi.trace(), phi.det());
        let disc = tr * tr - 4.0 * det;
        let multipliers = if disc >= 0.0 {
            let r = disc.sqrt();
            [(f64::midpoint(tr, r), 0.0), ((tr - r) / 2.0, 0.0)]
        } else {
            let i = (-disc).sqrt() / 2.0;
            [(tr / 2.0, i), (tr / 2.0, -i)]
        };
        Floquet { multipliers }
    }

    /// Largest modulus: below 1 the orbit is stable.
    pub fn max_modulus(&self) -> f64 {
        self.multipliers
            .iter()
            .map(|(re, im)| re.hypot(*im))
            .fold(0.0, f64::max)
    }

    pub fn stable(&self) -> bool {
        self.max_modulus() < 1.0
    }

    /// Close to a fold or a period doubling: the branch may end nearby.
    pub fn near_bifurcation(&self) -> bool {
        self.max_modulus() > NEAR_BIFURCATION
    }
}

/// The integration tolerances a sweep accepts.
pub const MIN_TOL: f64 = 1e-14;
pub const MAX_TOL: f64 = 1e-3;

/// Everything about a sweep but the model parameters.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepSettings {
    pub grid: Grid,
    pub settle: Settle,
    /// Periods the first point of a sweep settles, in both modes (at least).
    pub settle_first: u32,
    /// Cap on settling periods per point in auto mode.
    pub max_periods: u32,
    /// Periods a point shoots (Newton, marching between tries) before one
    /// that found no orbit is examined for chaos: Newton handles the slowly
    /// settling points, so what still marches is mostly chaos. 60: every
    /// table1-heavy point is periodic by then (the slowest takes 63 in all,
    /// measuring included), so none pays for the tangent flow.
    pub shoot_max_periods: u32,
    /// Periods more that a point not clearly chaotic then marches on
    /// (trying Newton) before it is quasi-periodic or unsettled. 400: the
    /// slow transients of the figures settle within it (fig06d at ω = 1.00
    /// up after 390 in all), and fig05d's sweep stays as fast as before.
    pub transient_max_periods: u32,
    /// Convergence tolerance of the stroboscopic map (relative to the state's size).
    pub settle_tol: f64,
    /// Periods measured (rounded up to a multiple of the detected period).
    pub measure: u32,
    /// Periods measured where no period was found.
    pub measure_unsettled: u32,
    pub tol: Tolerances,
    pub method: Method,
    /// Most right-hand-side evaluations one point may take (about a second):
    /// no point stalls a sweep or the explorer.
    pub max_evals: u64,
    /// Where the down sweep starts.
    pub down_start: DownStart,
}

impl Default for SweepSettings {
    fn default() -> Self {
        SweepSettings {
            grid: Grid::default(),
            settle: Settle::Auto,
            settle_first: 300,
            max_periods: 400,
            shoot_max_periods: 60,
            transient_max_periods: 400,
            settle_tol: 1e-8,
            measure: 1,
            measure_unsettled: 32,
            tol: Tolerances::default(),
            method: Method::default(),
            max_evals: 20_000_000,
            down_start: DownStart::Rest,
        }
    }
}

impl SweepSettings {
    /// Periods measured where no period was found.
    pub fn unsettled_window(&self) -> u32 {
        self.measure.max(self.measure_unsettled)
    }

    pub fn validate(&self) -> Result<(), Vec<Violation>> {
        let mut errs = self.grid.validate().err().unwrap_or_default();
        if self.measure == 0 {
            errs.push(Violation::new(
                "measure",
                "measure = 0: at least one period must be measured",
            ));
        }
        if let Settle::Fixed(0) = self.settle {
            errs.push(Violation::new(
                "settle",
                "settle = 0: at least one period must settle",
            ));
        }
        if !(self.settle_tol > 0.0 && self.settle_tol.is_finite()) {
            errs.push(Violation::new(
                "settle_tol",
                format!("settle tolerance = {}: must be > 0", self.settle_tol),
            ));
        }
        errs.extend(tolerance_violation(self.tol));
        violation::result(errs)
    }
}

/// The integration tolerances out of their bounds, if they are: beyond them
/// the double's precision, or the step control, fails. Every command that
/// takes a tolerance checks it here.
pub fn tolerance_violation(tol: Tolerances) -> Option<Violation> {
    let tol_ok = |x: f64| (MIN_TOL..=MAX_TOL).contains(&x);
    (!(tol_ok(tol.rtol) && tol_ok(tol.atol))).then(|| {
        Violation::new(
            "rtol",
            format!(
                "integration tolerance rtol = {}, atol = {}: each must be from {MIN_TOL:e} to {MAX_TOL:e}",
                violation::short(tol.rtol),
                violation::short(tol.atol)
            ),
        )
    })
}

/// Whether a point was solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, VariantArray)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    Ok,
    /// The solution grew without bound; the sweep restarts from rest.
    Diverged,
    /// The step size collapsed; the sweep restarts from rest.
    StepCollapse,
    /// The job was cancelled while this point was being solved.
    Cancelled,
    /// The point needed more evaluations than `max_evals` (a frequency far
    /// below the natural one, or a stiff damping); the sweep restarts from rest.
    OverBudget,
}

impl From<Failure> for Status {
    fn from(f: Failure) -> Status {
        match f.kind {
            FailureKind::Diverged => Status::Diverged,
            FailureKind::StepCollapse => Status::StepCollapse,
        }
    }
}

/// One solved frequency point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepPoint {
    /// Position in sweep order (0 = first point solved).
    pub index: usize,
    pub omega: f64,
    pub direction: Direction,
    pub metrics: Metrics,
    pub impact: Impact,
    /// Periods integrated: settling plus measuring.
    pub periods: u32,
    /// Detected period of the steady state, in excitation periods.
    pub period: Option<u32>,
    pub work: Work,
    pub status: Status,
    /// State at the end of the point (phase 0 of the excitation).
    pub end: State,
    pub solved_by: SolvedBy,
    /// Newton corrections taken (0 when marched only).
    pub newton_iterations: u32,
    /// Stability of the periodic orbit, where one was found and examined.
    pub floquet: Option<Floquet>,
    /// What the steady state is; `Unsettled` for a failed point too.
    pub kind: Kind,
    /// Its Lyapunov exponents, where they were measured.
    pub lyapunov: Option<Lyapunov>,
    /// The 0–1 test for chaos on the strobe samples (near 1 chaotic, near
    /// 0 regular), where it was run.
    pub chaos01: Option<f64>,
}

/// At rest at the static deflection, in drive contact.
pub fn static_state(params: &Params, gear: &Gear) -> State {
    let p = params.static_deflection();
    State {
        p,
        v: 0.0,
        mode: gear.mode_of(p, 0.0),
    }
}

#[cfg(test)]
mod kind_tests;
#[cfg(test)]
mod tests;
