//! Frequency sweeps with continuation (MODEL.md, "Frequency sweep").
//!
//! Each point starts from the state the previous one ended in, at a whole
//! number of periods, so the forcing phase stays continuous; the first point
//! starts from the static deflection. Where the response is multi-valued the
//! up and down sweeps therefore follow different branches: the jumps.
//!
//! Points are handed out one at a time through a callback, and a cancel check
//! runs every period, so the CLI and the TUI drive the very same code.

pub mod grid;
pub mod measure;
pub mod settle;
pub mod trace;

pub use grid::{Direction, Grid};
pub use measure::{Impact, Metrics};

use crate::integrate::{self, Failure, Observer, State, Tolerances, Work};
use crate::model::{Gear, Params};
use measure::Measure;
use serde::{Deserialize, Serialize};
use settle::Strobe;
use std::ops::ControlFlow;

/// How long each point settles before it is measured.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Settle {
    /// Until the stroboscopic map has converged for some period m ≤ 8.
    Auto,
    /// A fixed number of periods.
    Fixed(u32),
}

/// Everything about a sweep but the model parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepSettings {
    pub grid: Grid,
    pub settle: Settle,
    /// Periods the first point of a sweep settles, in both modes (at least).
    pub settle_first: u32,
    /// Cap on settling periods per point in auto mode.
    pub max_periods: u32,
    /// Convergence tolerance of the stroboscopic map (relative to the state's size).
    pub settle_tol: f64,
    /// Periods measured (rounded up to a multiple of the detected period).
    pub measure: u32,
    /// Periods measured where no period was found.
    pub measure_unsettled: u32,
    pub tol: Tolerances,
}

impl Default for SweepSettings {
    fn default() -> Self {
        SweepSettings {
            grid: Grid::default(),
            settle: Settle::Auto,
            settle_first: 300,
            max_periods: 400,
            settle_tol: 1e-8,
            measure: 1,
            measure_unsettled: 32,
            tol: Tolerances::default(),
        }
    }
}

impl SweepSettings {
    pub fn validate(&self) -> Result<(), Vec<String>> {
        let mut errs = self.grid.validate().err().unwrap_or_default();
        if self.measure == 0 {
            errs.push("measure = 0: at least one period must be measured".into());
        }
        if let Settle::Fixed(0) = self.settle {
            errs.push("settle = 0: at least one period must settle".into());
        }
        if !(self.settle_tol > 0.0 && self.settle_tol.is_finite()) {
            errs.push(format!(
                "settle tolerance = {}: must be > 0",
                self.settle_tol
            ));
        }
        if !(self.tol.rtol > 0.0 && self.tol.atol > 0.0) {
            errs.push("integration tolerances must be > 0".into());
        }
        if errs.is_empty() { Ok(()) } else { Err(errs) }
    }
}

/// Whether a point was solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    Ok,
    /// The solution grew without bound; the sweep restarts from rest.
    Diverged,
    /// The step size collapsed; the sweep restarts from rest.
    StepCollapse,
    /// The job was cancelled while this point was being solved.
    Cancelled,
}

impl Status {
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "ok",
            Status::Diverged => "diverged",
            Status::StepCollapse => "step_collapse",
            Status::Cancelled => "cancelled",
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
}

/// Initial step of every period: fixed per frequency so that the period map is
/// a deterministic, smooth function of the state.
fn initial_step(gear: &Gear) -> f64 {
    gear.period().min(2.0 * std::f64::consts::PI) / 64.0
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

/// One period from phase 0 to phase 0 (time restarts at 0 each period: every
/// coefficient is T-periodic, and small t keeps full precision).
fn one_period(
    gear: &Gear,
    tol: Tolerances,
    x: State,
    obs: &mut impl Observer,
) -> Result<(State, Work), (Failure, Work)> {
    integrate::advance(gear, tol, 0.0, gear.period(), x, initial_step(gear), obs)
}

/// Solves one frequency point from `start`: settle, detect the period, measure.
/// `index` and `direction` only label the result.
pub fn solve_point(
    params: &Params,
    settings: &SweepSettings,
    (index, direction, omega): (usize, Direction, f64),
    start: State,
    first: bool,
    cancel: &dyn Fn() -> bool,
) -> SweepPoint {
    let gear = Gear::new(params, omega);
    let tol = settings.tol;
    let mut work = Work::default();
    let mut x = start;
    let mut strobe = Strobe::default();
    strobe.push([x.p, x.v]);
    let min_periods = if first { settings.settle_first } else { 0 };
    let cap = match settings.settle {
        Settle::Auto => settings.max_periods.max(min_periods),
        Settle::Fixed(n) => {
            if first {
                n.max(settings.settle_first)
            } else {
                n
            }
        }
    };
    let point = |metrics, impact, periods, period: Option<usize>, work, status, end| SweepPoint {
        index,
        omega,
        direction,
        metrics,
        impact,
        periods,
        period: period.map(|m| m as u32),
        work,
        status,
        end,
    };
    let fail = |status, work, x, periods| {
        point(Metrics::NAN, Impact::None, periods, None, work, status, x)
    };
    let mut periods = 0u32;
    let mut period: Option<usize> = None;
    while periods < cap {
        if cancel() {
            return fail(Status::Cancelled, work, x, periods);
        }
        match one_period(&gear, tol, x, &mut ()) {
            Ok((nx, w)) => {
                work += w;
                x = nx;
            }
            Err((f, w)) => {
                work += w;
                return fail(status_of(f), work, x, periods + 1);
            }
        }
        periods += 1;
        strobe.push([x.p, x.v]);
        if settings.settle == Settle::Auto && periods >= min_periods {
            period = strobe.converged(settings.settle_tol);
            if period.is_some() {
                break;
            }
        }
    }
    if let Settle::Fixed(_) = settings.settle {
        period = strobe.apparent_period(settings.settle_tol);
    }
    let window = match period {
        Some(m) => settings.measure.div_ceil(m as u32) * m as u32,
        None => settings.measure.max(settings.measure_unsettled),
    };
    let f_ref = (1.0 + params.eta) * params.tp;
    let mut meas = Measure::new(&gear, f_ref, params.static_deflection());
    for _ in 0..window {
        if cancel() {
            return fail(Status::Cancelled, work, x, periods);
        }
        match one_period(&gear, tol, x, &mut meas) {
            Ok((nx, w)) => {
                work += w;
                x = nx;
            }
            Err((f, w)) => {
                work += w;
                return fail(status_of(f), work, x, periods + 1);
            }
        }
        periods += 1;
    }
    let m = meas.metrics();
    let impact = Impact::classify(m.p_min, gear.d);
    point(m, impact, periods, period, work, Status::Ok, x)
}

fn status_of(f: Failure) -> Status {
    match f {
        Failure::Diverged => Status::Diverged,
        Failure::StepCollapse => Status::StepCollapse,
    }
}

/// Runs one sweep, handing every point to `on_point` as soon as it is done.
/// `on_point` may stop the sweep; `cancel` is asked every period.
/// Returns the number of points completed.
pub fn run(
    params: &Params,
    settings: &SweepSettings,
    dir: Direction,
    cancel: &dyn Fn() -> bool,
    on_point: &mut dyn FnMut(SweepPoint) -> ControlFlow<()>,
) -> usize {
    let mut state: Option<State> = None;
    let mut done = 0;
    for (index, omega) in settings.grid.omegas(dir).into_iter().enumerate() {
        let first = state.is_none();
        let start = state.unwrap_or_else(|| static_state(params, &Gear::new(params, omega)));
        let point = solve_point(params, settings, (index, dir, omega), start, first, cancel);
        if point.status == Status::Cancelled {
            break;
        }
        // A failed point is flagged; the next one starts again from rest.
        state = (point.status == Status::Ok).then_some(point.end);
        done += 1;
        if on_point(point).is_break() {
            break;
        }
    }
    done
}

/// Runs a sweep to completion and collects its points.
pub fn collect(params: &Params, settings: &SweepSettings, dir: Direction) -> Vec<SweepPoint> {
    let mut pts = Vec::with_capacity(settings.grid.len());
    run(params, settings, dir, &|| false, &mut |p| {
        pts.push(p);
        ControlFlow::Continue(())
    });
    pts
}

/// Both directions, on two threads.
pub fn collect_both(
    params: &Params,
    settings: &SweepSettings,
) -> (Vec<SweepPoint>, Vec<SweepPoint>) {
    std::thread::scope(|s| {
        let down = s.spawn(|| collect(params, settings, Direction::Down));
        let up = collect(params, settings, Direction::Up);
        (up, down.join().expect("down sweep panicked"))
    })
}

#[cfg(test)]
mod tests;
