//! One frequency point: settle by marching (or shooting), detect the period,
//! measure the steady state.

use super::measure::Measure;
use super::settle::Strobe;
use super::{
    Direction, Impact, Method, Metrics, Settle, SolvedBy, Status, SweepPoint, SweepSettings, shoot,
};
use crate::integrate::{self, Failure, Observer, State, Work};
use crate::model::{Gear, Params};

/// Initial step of every period: fixed per frequency so that the period map is
/// a deterministic, smooth function of the state.
pub(crate) fn initial_step(gear: &Gear) -> f64 {
    gear.period().min(2.0 * std::f64::consts::PI) / 64.0
}

/// One period from phase 0 to phase 0 (time restarts at 0 each period: every
/// coefficient is T-periodic, and small t keeps full precision).
pub(crate) fn one_period(
    gear: &Gear,
    tol: integrate::Tolerances,
    x: State,
    obs: &mut impl Observer,
) -> Result<(State, Work), (Failure, Work)> {
    integrate::advance(gear, tol, 0.0, gear.period(), x, initial_step(gear), obs)
}

/// `m` periods from the state x, the work added to `work`: the plain
/// m-period map, with `obs` watching.
pub(crate) fn march_periods(
    gear: &Gear,
    tol: integrate::Tolerances,
    (x, m): ([f64; 2], usize),
    obs: &mut impl Observer,
    work: &mut Work,
) -> Result<[f64; 2], Failure> {
    let mut s = State {
        p: x[0],
        v: x[1],
        mode: gear.mode_of(x[0], x[1]),
    };
    for _ in 0..m {
        let (ns, w) = one_period(gear, tol, s, obs).map_err(|(f, w)| {
            *work += w;
            f
        })?;
        *work += w;
        s = ns;
    }
    Ok([s.p, s.v])
}

/// Why a point stopped before it was measured.
pub(super) enum Stop {
    Failed(Failure),
    Cancelled,
    /// The point used up its budget of evaluations.
    OverBudget,
}

/// The running state of one point's solution: where it is and what it cost.
pub(super) struct PointSolver<'a> {
    pub params: &'a Params,
    pub settings: &'a SweepSettings,
    pub gear: Gear,
    pub cancel: &'a dyn Fn() -> bool,
    pub x: State,
    pub work: Work,
    pub periods: u32,
    pub strobe: Strobe,
    /// Period of the branch being continued, if known.
    pub period_hint: Option<usize>,
    /// Periods the current state lies from the start along the trajectory
    /// (Newton iterations do not move it), to end a period-m point in the
    /// same phase of its cycle whichever way it was solved.
    pub phase: u32,
}

impl<'a> PointSolver<'a> {
    pub fn new(
        params: &'a Params,
        settings: &'a SweepSettings,
        omega: f64,
        start: State,
        cancel: &'a dyn Fn() -> bool,
    ) -> Self {
        let mut strobe = Strobe::default();
        strobe.push([start.p, start.v]);
        PointSolver {
            params,
            settings,
            gear: Gear::new(params, omega),
            cancel,
            x: start,
            work: Work::default(),
            periods: 0,
            strobe,
            period_hint: None,
            phase: 0,
        }
    }

    /// One period from any state, counted in this point's cost; the point's
    /// own state is left as it is.
    pub fn period_from(&mut self, x: State, obs: &mut impl Observer) -> Result<State, Stop> {
        self.go_on()?;
        let r = one_period(&self.gear, self.settings.tol, x, obs);
        self.periods += 1;
        match r {
            Ok((nx, w)) => {
                self.work += w;
                Ok(nx)
            }
            Err((f, w)) => {
                self.work += w;
                Err(Stop::Failed(f))
            }
        }
    }

    /// Whether the point may go on: not cancelled, not over its budget.
    pub fn go_on(&self) -> Result<(), Stop> {
        if (self.cancel)() {
            Err(Stop::Cancelled)
        } else if self.work.rhs_evals > self.settings.max_evals {
            Err(Stop::OverBudget)
        } else {
            Ok(())
        }
    }

    /// One period of marching, with `obs` watching.
    pub fn period(&mut self, obs: &mut impl Observer) -> Result<(), Stop> {
        let nx = self.period_from(self.x, obs)?;
        self.x = nx;
        self.phase += 1;
        self.strobe.push([nx.p, nx.v]);
        Ok(())
    }

    /// Marches up to `cap` periods in all; in auto mode stops once the
    /// stroboscopic map has converged after at least `min` periods.
    pub fn march(&mut self, min: u32, cap: u32) -> Result<Option<usize>, Stop> {
        let auto = self.settings.settle == Settle::Auto;
        while self.periods < cap {
            self.period(&mut ())?;
            if auto && self.periods >= min {
                let m = self.strobe.converged(self.settings.settle_tol);
                if m.is_some() {
                    return Ok(m);
                }
            }
        }
        Ok(if auto {
            None
        } else {
            self.strobe.apparent_period(self.settings.settle_tol)
        })
    }

    /// Periods measured for a detected period (or none).
    pub fn window(&self, period: Option<usize>) -> u32 {
        let s = self.settings;
        match period {
            Some(m) => s.measure.div_ceil(m as u32) * m as u32,
            None => s.measure.max(s.measure_unsettled),
        }
    }

    /// Measures `window` periods from the current state.
    pub fn measure(&mut self, window: u32) -> Result<Metrics, Stop> {
        let gear = self.gear;
        let mut meas = Measure::new(&gear, self.params);
        for _ in 0..window {
            self.period(&mut meas)?;
        }
        Ok(meas.metrics())
    }
}

/// A point's result apart from its labels.
pub(super) struct Outcome {
    pub metrics: Metrics,
    pub period: Option<usize>,
    pub solved_by: SolvedBy,
    pub newton_iterations: u32,
    pub floquet: Option<super::Floquet>,
}

/// Where a point starts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    /// At rest at the static deflection: the first point of a sweep.
    Rest,
    /// From the previous point's final state, whose period is a hint for
    /// the branch being continued.
    Continue { state: State, period: Option<u32> },
}

/// Solves one frequency point: settle, detect the period, measure.
/// `index` and `direction` only label the result.
pub fn solve_point(
    params: &Params,
    settings: &SweepSettings,
    (index, direction, omega): (usize, Direction, f64),
    start: Start,
    cancel: &dyn Fn() -> bool,
) -> SweepPoint {
    let (state, first, hint) = match start {
        Start::Rest => (
            super::static_state(params, &Gear::new(params, omega)),
            true,
            None,
        ),
        Start::Continue { state, period } => (state, false, period),
    };
    let mut ps = PointSolver::new(params, settings, omega, state, cancel);
    ps.period_hint = hint.map(|m| m as usize);
    // The first point of a sweep comes from rest: marching settles it.
    // A fixed number of settling periods is a marching request.
    let shooting = settings.method == Method::Shoot && settings.settle == Settle::Auto;
    let result = match (shooting, first) {
        (true, true) => shoot::solve_from_rest(&mut ps),
        (true, false) => shoot::solve(&mut ps),
        (false, _) => march_point(&mut ps, first),
    }
    .and_then(|o| {
        // A period-m orbit ends on the point of its cycle that a whole number
        // of cycles from the start reaches: the next point's start, and so
        // its branch, does not depend on how many periods this one took.
        if let Some(m) = o.period {
            while !ps.phase.is_multiple_of(m as u32) {
                ps.period(&mut ())?;
            }
        }
        Ok(o)
    });
    let (metrics, status, o) = match result {
        Ok(o) => (o.metrics, Status::Ok, Some(o)),
        Err(Stop::Cancelled) => (Metrics::NAN, Status::Cancelled, None),
        Err(Stop::OverBudget) => (Metrics::NAN, Status::OverBudget, None),
        Err(Stop::Failed(f)) => (Metrics::NAN, f.into(), None),
    };
    SweepPoint {
        index,
        omega,
        direction,
        metrics,
        impact: if status == Status::Ok {
            Impact::classify(metrics.p_min, ps.gear.d)
        } else {
            Impact::None
        },
        periods: ps.periods,
        period: o.as_ref().and_then(|o| o.period).map(|m| m as u32),
        work: ps.work,
        status,
        end: ps.x,
        solved_by: o.as_ref().map_or(SolvedBy::March, |o| o.solved_by),
        newton_iterations: o.as_ref().map_or(0, |o| o.newton_iterations),
        floquet: o.and_then(|o| o.floquet),
    }
}

/// Time-marching: settle, then measure.
pub(super) fn march_point(ps: &mut PointSolver, first: bool) -> Result<Outcome, Stop> {
    let s = ps.settings;
    let min = if first { s.settle_first } else { 0 };
    let cap = match s.settle {
        Settle::Auto => s.max_periods.max(min),
        Settle::Fixed(n) => n.max(min),
    };
    let period = ps.march(min, cap)?;
    let metrics = ps.measure(ps.window(period))?;
    Ok(Outcome {
        metrics,
        period,
        solved_by: SolvedBy::March,
        newton_iterations: 0,
        floquet: None,
    })
}
