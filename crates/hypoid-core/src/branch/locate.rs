//! Events located on the branch itself: the test function is followed along
//! the arclength between the two points that bracket its sign change, each
//! trial point corrected onto the branch, until μ moves less than `MU_TOL`.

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

/// μ of `event` between `a` (with its tangent `t`) and `b`, whose test
/// values bracket zero; the linear estimate `guess` where that fails.
pub(crate) fn locate(
    problem: &Problem,
    event: Event,
    (a, t): (&Linear, [f64; 3]),
    b: &Linear,
    surfaces: Option<f64>,
    guess: f64,
    work: &mut Work,
) -> f64 {
    let sb: f64 = (0..3).map(|i| t[i] * (b.u[i] - a.u[i])).sum();
    let (Some(fa), Some(fb)) = (
        value(problem, event, a, surfaces, work),
        value(problem, event, b, surfaces, work),
    ) else {
        return guess;
    };
    // Illinois on the arclength σ ∈ [0, sb]
    let (mut lo, mut flo, mut hi, mut fhi) = (0.0, fa, sb, fb);
    let (mut mu, mut side) = (guess, 0);
    for _ in 0..MAX_TRIALS {
        let s = (lo * fhi - hi * flo) / (fhi - flo);
        if !s.is_finite() {
            break;
        }
        let pred = [0, 1, 2].map(|i| a.u[i] + s * t[i]);
        let Ok(Some((lin, _))) = problem.correct(pred, t, work) else {
            break;
        };
        let Some(f) = value(problem, event, &lin, surfaces, work) else {
            break;
        };
        let moved = (lin.u[2] - mu).abs();
        mu = lin.u[2];
        if moved < MU_TOL || f == 0.0 {
            return mu;
        }
        if (f < 0.0) == (flo < 0.0) {
            (lo, flo) = (s, f);
            if side == -1 {
                fhi *= 0.5;
            }
            side = -1;
        } else {
            (hi, fhi) = (s, f);
            if side == 1 {
                flo *= 0.5;
            }
            side = 1;
        }
    }
    mu
}
