//! The solver of one frequency point: its state, budget and cancellation,
//! marching to a steady state, detecting the period, measuring; and the
//! marching way to solve a point (`shoot.rs` is the other).

use super::measure::Measure;
use super::period::one_period;
use super::settle::Strobe;
use super::{Metrics, Settle, SolvedBy, SweepSettings};
use crate::integrate::{Failure, Observer, State, Work};
use crate::model::{Gear, Params};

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
