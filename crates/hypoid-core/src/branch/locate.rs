//! Events located on the branch itself: the test function is followed along
//! the arclength between the two points that bracket its sign change, each
//! trial point corrected onto the branch, until μ and the arclength move
//! less than `MU_TOL`;
//! the last corrected point is the event's orbit.

use super::bracket::Bracket;
use super::corrector::{Linear, Problem};
use super::events::{Event, test_value};
use crate::integrate::Work;

/// Where a located event may still be off in μ.
pub const MU_TOL: f64 = 1e-7;
const MAX_TRIALS: usize = 40;

/// The test function of `event` at a corrected point (`None` if it cannot
/// be evaluated there).
fn value(
    problem: &Problem,
    event: Event,
    lin: &Linear,
    surfaces: Option<f64>,
    work: &mut Work,
) -> Option<f64> {
    let p_min = match event {
        Event::Grazing => problem.measured(lin, work).ok()?.metrics.p_min,
        _ => f64::NAN,
    };
    test_value(event, lin.phi, p_min, surfaces)
}

/// The orbit on the branch where `event` is, between `a` (with its tangent
/// `t`) and `b`, whose test values bracket zero; `None` where a trial point
/// cannot be corrected or its test function evaluated before any is.
/// `guess`, the linear estimate of μ, is the first trial's reference.
pub(crate) fn locate(
    problem: &Problem,
    event: Event,
    (a, t): (&Linear, [f64; 3]),
    b: &Linear,
    surfaces: Option<f64>,
    guess: f64,
    work: &mut Work,
) -> Option<Linear> {
    let sb: f64 = (0..3).map(|i| t[i] * (b.u[i] - a.u[i])).sum();
    let fa = value(problem, event, a, surfaces, work)?;
    let fb = value(problem, event, b, surfaces, work)?;
    // Illinois on the arclength σ ∈ [0, sb]
    let mut bracket = Bracket::new((0.0, fa), (sb, fb));
    let mut last: Option<Linear> = None;
    let mut prev_s = f64::INFINITY;
    for _ in 0..MAX_TRIALS {
        let Some(s) = bracket.trial() else {
            break;
        };
        let pred = [0, 1, 2].map(|i| a.u[i] + s * t[i]);
        let Ok(Some((lin, _))) = problem.correct(pred, t, work) else {
            break;
        };
        let Some(f) = value(problem, event, &lin, surfaces, work) else {
            break;
        };
        // at a fold μ is stationary along the arc: it settles long before
        // the orbit does, so the arclength's move is the test too
        let moved = (lin.u[2] - last.map_or(guess, |l| l.u[2])).abs();
        let slid = (s - prev_s).abs();
        (last, prev_s) = (Some(lin), s);
        if (moved < MU_TOL && slid < MU_TOL) || f == 0.0 {
            return last;
        }
        bracket.narrow(s, f);
    }
    last
}
