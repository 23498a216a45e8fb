//! The kind of a point that found no period by its first cap: chaotic,
//! quasi-periodic, or a transient still decaying, which marches on (trying
//! Newton) until it settles or its budget is spent, and only then is
//! unsettled.
//!
//! Marching on alternates a measured window (tangent flow, exponents
//! accumulated over all windows, so their error shrinks) with a Newton try
//! and a stretch of plain marching: a chaotic point stops as soon as its
//! exponent is clear, a decaying transient as soon as it settles.

use super::chaos01::chaos01;
use super::lyapunov::{Tangent, Window, measure_window};
use super::point::{Outcome, PointSolver, Stop, Verdict, marched};
use super::shoot::shoot_until;
use super::{Kind, Lyapunov, SolvedBy};

/// How many errors above zero the largest exponent must be to be chaos
/// (with the stretch below, which keeps a transient near λ1 = 0 out).
const CHAOS_SIGMAS: f64 = 2.0;
/// How many errors within zero it must be to be quasi-periodic.
const TORUS_SIGMAS: f64 = 3.0;
/// And how little it may stretch or shrink per period (|λ1|·T): a slowly
/// attracting orbit is a transient, not a torus.
const MAX_TORUS_STRETCH: f64 = 0.01;
/// And how much it must stretch per excitation period at least (λ1·T): a
/// transient passing a saddle stretches weakly for a while (fig02b at ω =
/// 0.79 up: λ1·T ≈ 0.03 over its first window, then period 1), while the
/// chaotic bands measured stretch by 0.15 to 0.35 per period.
const MIN_CHAOS_STRETCH: f64 = 0.08;
/// Strobe samples at most the 0–1 test looks at: the newest, the least
/// transient.
const CHAOS01_SAMPLES: usize = 512;
/// Periods of reserve kept in the evaluation budget when marching on: a
/// Newton attempt, its check and the last window overshoot the cap by at
/// most this.
const RESERVE_PERIODS: u32 = 200;

/// How a point that is not clearly chaotic goes on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Resume {
    /// Marching with Newton tries from the strobe state.
    Shoot,
    /// Marching until the stroboscopic map converges.
    March,
    /// Not at all: the settling length was the caller's.
    No,
}

/// Chaotic: the largest exponent positive beyond its error, and not weakly.
fn chaotic(l: &Lyapunov, t: f64) -> bool {
    l.largest > CHAOS_SIGMAS * l.error && l.largest * t > MIN_CHAOS_STRETCH
}

/// Quasi-periodic: the largest exponent zero within its error, the second
/// clearly negative (an attracting invariant circle of the strobe map).
fn quasi_periodic(l: &Lyapunov, t: f64) -> bool {
    let zero = TORUS_SIGMAS * l.error;
    l.largest.abs() <= zero && l.largest.abs() * t <= MAX_TORUS_STRETCH && l.second < -zero
}

/// Measures a window, runs the 0–1 test, and says what the point is.
fn verdict(
    ps: &mut PointSolver,
    tangent: &mut Tangent,
    last: bool,
) -> Result<(Window, Verdict), Stop> {
    let w = measure_window(ps, ps.window(None), tangent)?;
    let s = &ps.samples;
    let k = chaos01(&s[s.len().saturating_sub(CHAOS01_SAMPLES)..]);
    let l = w.lyapunov;
    let t = ps.gear.period();
    let kind = if chaotic(&l, t) {
        Kind::Chaotic
    } else if last && quasi_periodic(&l, t) {
        Kind::QuasiPeriodic
    } else {
        Kind::Unsettled
    };
    let v = Verdict {
        kind,
        lyapunov: l,
        chaos01: k,
    };
    Ok((w, v))
}

fn without_period(w: &Window, v: Verdict) -> Outcome {
    Outcome {
        metrics: w.metrics,
        period: None,
        solved_by: SolvedBy::March,
        newton_iterations: 0,
        floquet: None,
        verdict: Some(v),
    }
}

/// The last period the point may march to: its transient cap, and what
/// its evaluation budget leaves at the rate it has spent so far.
fn transient_cap(ps: &PointSolver) -> u32 {
    let s = ps.settings;
    let per_period = ps.work.rhs_evals as f64 / f64::from(ps.periods.max(1));
    let left = s.max_evals.saturating_sub(ps.work.rhs_evals) as f64 / per_period.max(1.0);
    let reserve = RESERVE_PERIODS + ps.window(None);
    let by_budget = (left as u32).saturating_sub(reserve);
    ps.periods + s.transient_max_periods.min(by_budget)
}

/// A point that reached its cap without a period: chaotic points stop as
/// soon as they are clear; the others march on until they settle or reach
/// their cap, and are then quasi-periodic or unsettled.
pub(super) fn finish_unsettled(ps: &mut PointSolver, resume: Resume) -> Result<Outcome, Stop> {
    let mut tangent = Tangent::new(ps.gear.period());
    let cap = transient_cap(ps);
    // Plain marching between windows, doubling: a chaotic point is caught by
    // the first windows, a slow transient pays little for the tangent flow.
    let mut stretch = ps.window(None);
    loop {
        let last = resume == Resume::No || ps.periods >= cap;
        let (w, v) = verdict(ps, &mut tangent, last)?;
        if v.kind != Kind::Unsettled || last {
            return Ok(without_period(&w, v));
        }
        // (the tangent flow costs about twice a plain period)
        let until = (ps.periods + stretch).min(cap);
        stretch *= 2;
        let settled = match resume {
            Resume::Shoot => {
                let m = ps.at.strobe.likely_period();
                shoot_until(ps, m, until, 1)?
            }
            Resume::March => match ps.march(0, until)? {
                Some(m) => Some(marched(ps, m)?),
                None => None,
            },
            Resume::No => None,
        };
        if let Some(o) = settled {
            return Ok(o);
        }
    }
}
