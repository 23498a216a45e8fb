//! The solver of one frequency point: its state, budget and cancellation,
//! marching to a steady state, detecting the period, measuring; and the
//! marching way to solve a point (`shoot.rs` is the other).

use super::classify::{Resume, finish_unsettled};
use super::measure::Measure;
use super::period::one_period;
use super::settle::Strobe;
use super::steady::Steady;
use super::{Kind, Lyapunov, Metrics, Settle, SolvedBy, SweepSettings};
use crate::integrate::{Failure, Observer, State, Work};
use crate::model::{Gear, Params};

/// Why a point stopped before it was measured.
pub(super) enum Stop {
    Failed(Failure),
    Cancelled,
    /// The point used up its budget of evaluations.
    OverBudget,
}

/// Where the march from a point's start has got to. Shooting tries an
/// orbit by marching on from here and, if the orbit is refused, goes back
/// to where it was: this is all it puts back (the cost stays spent).
#[derive(Clone)]
pub(super) struct Position {
    pub x: State,
    /// The states at every period boundary so far.
    pub strobe: Strobe,
    /// Periods `x` lies from the start along the trajectory (Newton
    /// iterations do not move it), to end a period-m point in the same
    /// phase of its cycle whichever way it was solved.
    pub phase: u32,
}

/// The running state of one point's solution: where it is and what it cost.
pub(super) struct PointSolver<'a> {
    pub params: &'a Params,
    pub settings: &'a SweepSettings,
    pub gear: Gear,
    pub cancel: &'a dyn Fn() -> bool,
    pub at: Position,
    pub work: Work,
    pub periods: u32,
    /// Period of the branch being continued, if known.
    pub period_hint: Option<usize>,
    /// p at every period boundary the march reached (the 0–1 test's
    /// input), kept out of `Position`, which is saved and restored.
    pub samples: Vec<f64>,
    /// Uniform samples a period of every measured window, when asked for.
    pub capture: Option<usize>,
    /// The last measured window's samples, with the metrics measured on it
    /// (how the point's result is matched to its samples).
    pub steady: Option<(Metrics, Steady)>,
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
            at: Position {
                x: start,
                strobe,
                phase: 0,
            },
            samples: Vec::new(),
            capture: None,
            steady: None,
            work: Work::default(),
            periods: 0,
            period_hint: None,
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
        let nx = self.period_from(self.at.x, obs)?;
        self.at.x = nx;
        self.at.phase += 1;
        self.reached(nx);
        Ok(())
    }

    /// Records a state the march reached at a period boundary.
    pub fn reached(&mut self, x: State) {
        self.at.strobe.push([x.p, x.v]);
        self.samples.push(x.p);
    }

    /// Marches up to `cap` periods in all; in auto mode stops once the
    /// stroboscopic map has converged after at least `min` periods.
    pub fn march(&mut self, min: u32, cap: u32) -> Result<Option<usize>, Stop> {
        let auto = self.settings.settle == Settle::Auto;
        while self.periods < cap {
            self.period(&mut ())?;
            if auto && self.periods >= min {
                let m = self.at.strobe.converged(self.settings.settle_tol);
                if m.is_some() {
                    return Ok(m);
                }
            }
        }
        Ok(if auto {
            None
        } else {
            self.at.strobe.apparent_period(self.settings.settle_tol)
        })
    }

    /// Periods measured for a detected period (or none).
    pub fn window(&self, period: Option<usize>) -> u32 {
        let s = self.settings;
        match period {
            Some(m) => s.measure.div_ceil(m as u32) * m as u32,
            None => s.unsettled_window(),
        }
    }

    /// Measures `window` periods from the current state.
    pub fn measure(&mut self, window: u32) -> Result<Metrics, Stop> {
        let gear = self.gear;
        let mut meas = self.measurer(&gear);
        for _ in 0..window {
            self.period(&mut meas)?;
        }
        Ok(self.keep(meas))
    }

    /// A measurement of a window on `gear` (this point's), sampling if the
    /// point captures.
    pub fn measurer<'g>(&self, gear: &'g Gear) -> Measure<'g> {
        match self.capture {
            Some(n) => Measure::sampling(gear, self.params, n),
            None => Measure::new(gear, self.params),
        }
    }

    /// A finished measurement's metrics; its samples are kept with them.
    pub fn keep(&mut self, meas: Measure) -> Metrics {
        let (metrics, steady) = meas.finish();
        if let Some(s) = steady {
            self.steady = Some((metrics, s));
        }
        metrics
    }
}

/// A point's result apart from its labels.
pub(super) struct Outcome {
    pub metrics: Metrics,
    pub period: Option<usize>,
    pub solved_by: SolvedBy,
    pub newton_iterations: u32,
    pub floquet: Option<super::Floquet>,
    /// What a point without a period is (`None`: periodic).
    pub verdict: Option<Verdict>,
}

/// The kind of a point that found no period, and the evidence.
#[derive(Clone, Copy, Debug)]
pub(super) struct Verdict {
    pub kind: Kind,
    pub lyapunov: Lyapunov,
    pub chaos01: Option<f64>,
}

/// Time-marching: settle, then measure.
pub(super) fn march_point(ps: &mut PointSolver, first: bool) -> Result<Outcome, Stop> {
    let s = ps.settings;
    let min = if first { s.settle_first } else { 0 };
    let cap = match s.settle {
        Settle::Auto => s.max_periods.max(min),
        Settle::Fixed(n) => n.max(min),
    };
    let Some(period) = ps.march(min, cap)? else {
        // (a fixed settling length is the caller's: no marching on)
        let resume = match s.settle {
            Settle::Auto => Resume::March,
            Settle::Fixed(_) => Resume::No,
        };
        return finish_unsettled(ps, resume);
    };
    marched(ps, period)
}

/// A point the march settled with period `m`, measured over its window.
pub(super) fn marched(ps: &mut PointSolver, m: usize) -> Result<Outcome, Stop> {
    let metrics = ps.measure(ps.window(Some(m)))?;
    Ok(Outcome {
        metrics,
        period: Some(m),
        solved_by: SolvedBy::March,
        newton_iterations: 0,
        floquet: None,
        verdict: None,
    })
}
