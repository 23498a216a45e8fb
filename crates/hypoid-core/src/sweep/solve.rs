//! One frequency point: settle by marching (or shooting), detect the period,
//! measure the steady state.

use super::point::{PointSolver, Stop, march_point};
use super::steady::Steady;
use super::{
    Direction, Impact, Kind, Lyapunov, Method, Metrics, Settle, SolvedBy, Status, SweepPoint,
    SweepSettings, shoot,
};
use crate::integrate::State;
use crate::model::{Gear, Params};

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
    at: (usize, Direction, f64),
    start: Start,
    cancel: &dyn Fn() -> bool,
) -> SweepPoint {
    solve_sampled(params, settings, at, start, cancel, None).0
}

/// [`solve_point`], with `per_period` uniform samples a period of the
/// point's steady state if asked for ([`Steady`]): `None` for a failed
/// point (and, as a safeguard, wherever the samples are not of the window
/// the result was measured on).
pub fn solve_sampled(
    params: &Params,
    settings: &SweepSettings,
    (index, direction, omega): (usize, Direction, f64),
    start: Start,
    cancel: &dyn Fn() -> bool,
    per_period: Option<usize>,
) -> (SweepPoint, Option<Steady>) {
    let (state, first, hint) = match start {
        Start::Rest => (
            super::static_state(params, &Gear::new(params, omega)),
            true,
            None,
        ),
        Start::Continue { state, period } => (state, false, period),
    };
    let mut ps = PointSolver::new(params, settings, omega, state, cancel);
    ps.capture = per_period;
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
            while !ps.at.phase.is_multiple_of(m as u32) {
                ps.period(&mut ())?;
            }
        }
        Ok(o)
    });
    let period_of = |o: &super::point::Outcome| o.period.map(|m| m as u32);
    let t = ps.gear.period();
    let (metrics, status, o) = match result {
        Ok(o) => (o.metrics, Status::Ok, Some(o)),
        Err(Stop::Cancelled) => (Metrics::NAN, Status::Cancelled, None),
        Err(Stop::OverBudget) => (Metrics::NAN, Status::OverBudget, None),
        Err(Stop::Failed(f)) => (Metrics::NAN, f.into(), None),
    };
    let steady = match (&o, ps.steady.take()) {
        (Some(o), Some((m, mut s))) if m == metrics => {
            if let Some(m) = o.period {
                s.keep_last(m);
            }
            Some(s)
        }
        _ => None,
    };
    let point = SweepPoint {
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
        period: o.as_ref().and_then(period_of),
        work: ps.work,
        status,
        end: ps.at.x,
        solved_by: o.as_ref().map_or(SolvedBy::March, |o| o.solved_by),
        newton_iterations: o.as_ref().map_or(0, |o| o.newton_iterations),
        kind: match &o {
            Some(o) if o.period.is_some() => Kind::Periodic,
            Some(o) => o.verdict.map_or(Kind::Unsettled, |v| v.kind),
            None => Kind::Unsettled,
        },
        lyapunov: o.as_ref().and_then(|o| match o.verdict {
            Some(v) => Some(v.lyapunov),
            None => {
                let (f, m) = (o.floquet?, period_of(o)?);
                Some(Lyapunov::of_orbit(&f, m, t))
            }
        }),
        chaos01: o.as_ref().and_then(|o| o.verdict?.chaos01),
        floquet: o.and_then(|o| o.floquet),
    };
    (point, steady)
}
