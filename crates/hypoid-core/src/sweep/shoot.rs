//! Newton shooting on the stroboscopic map, with Floquet multipliers.
//!
//! Marching to a steady state pays for the whole transient; Newton on
//! x = P^m(x), with the monodromy matrix from the variational equations
//! (saltation at every contact switch), needs a few periods. The answer must
//! be the very branch marching reaches, so an orbit is taken only if Newton
//! converged, it is stable, and the march from the starting state really heads
//! into it; otherwise the point marches (this is how a sweep jumps) and tries
//! Newton again from the marched state.

use super::Metrics;
use super::affine::Recorder;
use super::classify::{Resume, finish_unsettled};
use super::least::least_period;
use super::period::period_map;
use super::point::{Outcome, PointSolver, Stop};
use super::settle::dist;
use super::{Floquet, SolvedBy};
use crate::integrate::State;
use crate::linalg::{Mat2, Mat2Ops, Vec2};
use crate::model::contact_surfaces;

/// A first residual below this (relative to the state) makes the next
/// iteration likely the last; far from an orbit (chaos) it rarely is.
const LIKELY_LAST: f64 = 0.01;
/// Newton corrections at most per attempt.
const MAX_NEWTON: u32 = 8;
/// Periods marched after the first failed attempt, doubling up to the most.
const MARCH_BETWEEN: u32 = 6;
const MAX_MARCH_BETWEEN: u32 = 24;
/// An orbit whose motion comes within this many start distances of a contact
/// surface may lose or gain a contact on the way in: check by marching.
const GRAZING_SAFETY: f64 = 4.0;
/// After a jump, how much nearer the march must come to an orbit (relative to
/// where Newton started) before the orbit is believed.
const JUMP_SETTLED: f64 = 0.5;
/// From rest, how much nearer the march must come to an orbit, and in how
/// many periods at most.
const FROM_REST_SETTLED: f64 = 0.05;
const FROM_REST_CYCLES: u32 = 40;
/// Periods marched toward a slowly attracting orbit, in units of its period.
const SLOW_CHECK: u32 = 4;
/// Cycles (of m periods) a doubtful orbit is marched toward before it is
/// given up.
const MAX_VALIDATE_CYCLES: u32 = 8;

/// A converged periodic orbit.
#[derive(Clone, Copy)]
struct Orbit {
    x: [f64; 2],
    /// Its least period: a divisor of the m Newton ran with.
    period: usize,
    /// Of the least period's map.
    floquet: Floquet,
    phi: Mat2,
    iterations: u32,
    /// P^m(x0): the march from the starting state, m periods on.
    first_image: [f64; 2],
    /// The steady state measured along the converging iteration, when the
    /// measured window is one cycle.
    metrics: Option<Metrics>,
}

fn max_norm(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).abs().max((a[1] - b[1]).abs())
}

/// The correction δ with (Φ − I)·δ = −r for the residual r = P(x) − x;
/// `None` where Φ − I is singular (a multiplier at +1).
pub(super) fn newton_step(phi: &Mat2, r: Vec2) -> Option<Vec2> {
    let d = phi.shifted(-1.0).solve(r, 1e-12)?;
    Some([-d[0], -d[1]])
}

/// Newton on x = P^m(x) from x0. None if it does not converge.
fn newton(ps: &mut PointSolver, x0: [f64; 2], m: usize) -> Result<Option<Orbit>, Stop> {
    let mut x = x0;
    let mut first_image = None;
    let mut last_residual = f64::INFINITY;
    let gear = ps.gear;
    // (not where the branch came out of chaos: Newton rarely converges there)
    let one_cycle = ps.window(Some(m)) == m as u32 && ps.period_hint.is_some();
    for it in 0..=MAX_NEWTON {
        ps.go_on()?;
        ps.periods += m as u32;
        // After one correction the map is nearly linear (the next residual
        // ~1e-10 after a first of ~1e-2), so this iteration is likely the
        // last: its trajectory is the orbit, measured on the way.
        let likely_last = it > 0 && last_residual < LIKELY_LAST * (1.0 + x[0].abs());
        let mut meas = (one_cycle && likely_last).then(|| ps.measurer(&gear));
        // The first map is kept, to measure the orbit by superposition.
        let mut record = (one_cycle && it == 0).then(Recorder::default);
        let tol = ps.settings.tol;
        let mapped = match (meas.as_mut(), record.as_mut()) {
            (Some(obs), _) => period_map(&gear, tol, (x, m), true, &mut ps.work, obs),
            (None, Some(obs)) => period_map(&gear, tol, (x, m), true, &mut ps.work, obs),
            (None, None) => period_map(&gear, tol, (x, m), true, &mut ps.work, &mut ()),
        };
        let Ok(pm) = mapped else {
            return Ok(None);
        };
        let first = *first_image.get_or_insert(pm.end);
        let tol = ps.settings.settle_tol;
        if dist(&pm.end, &x) <= tol {
            let (period, phi) = least_period(&pm, x, [0.0, 0.0], tol);
            return Ok(Some(Orbit {
                x: pm.end,
                period,
                floquet: Floquet::from_monodromy(phi),
                phi: pm.phi,
                iterations: it,
                first_image: first,
                metrics: meas.map(|m| ps.keep(m)),
            }));
        }
        let r = [pm.end[0] - x[0], pm.end[1] - x[1]];
        // Newton near its root shrinks the residual every step; growth after
        // the first steps means there is no orbit here to converge to.
        let residual = r[0].abs().max(r[1].abs());
        if it >= 2 && residual > last_residual {
            return Ok(None);
        }
        last_residual = residual;
        let Some(d) = newton_step(&pm.phi, r) else {
            return Ok(None);
        };
        x = [x[0] + d[0], x[1] + d[1]];
        // Without a contact switch the map is affine: x is the orbit.
        let shifted = record.and_then(|r| r.shifted(&gear, ps.measurer(&gear), d));
        if let Some(metrics) = shifted.map(|m| ps.keep(m)) {
            let (period, phi) = least_period(&pm, x0, d, tol);
            return Ok(Some(Orbit {
                x,
                period,
                floquet: Floquet::from_monodromy(phi),
                phi: pm.phi,
                iterations: 1,
                first_image: first,
                metrics: Some(metrics),
            }));
        }
    }
    Ok(None)
}

/// Puts the point on the orbit and measures it, unless Newton's last
/// iteration already did.
fn on_orbit(ps: &mut PointSolver, o: &Orbit, m: usize) -> Result<Metrics, Stop> {
    ps.at.x = State {
        p: o.x[0],
        v: o.x[1],
        mode: ps.gear.mode_of(o.x[0], o.x[1]),
    };
    match o.metrics {
        Some(metrics) => Ok(metrics),
        None => ps.measure(ps.window(Some(m))),
    }
}

/// Closest approach of the orbit's extremes to a contact surface it might
/// cross or stop crossing.
fn contact_margin(p_min: f64, p_max: f64, d: f64) -> f64 {
    contact_surfaces(d)
        .flat_map(|s| [(p_min - s).abs(), (p_max - s).abs()])
        .fold(f64::INFINITY, f64::min)
}

/// Marches from `from` toward the orbit until `judge(periods, distance)` says
/// it is clearly inside the orbit's basin (`Some(true)`) or clearly not.
/// Returns the verdict, the last state and the periods marched.
fn march_toward(
    ps: &mut PointSolver,
    from: [f64; 2],
    orbit: &Orbit,
    (m, max_cycles): (usize, u32),
    judge: &dyn Fn(u32, f64) -> Option<bool>,
) -> Result<(bool, State, u32), Stop> {
    let e0 = max_norm(from, orbit.x);
    let mut x = State {
        p: from[0],
        v: from[1],
        mode: ps.gear.mode_of(from[0], from[1]),
    };
    let mut k = 0;
    while k < max_cycles * m as u32 {
        for _ in 0..m {
            x = ps.period_from(x, &mut ())?;
            k += 1;
        }
        let e = max_norm([x.p, x.v], orbit.x);
        if e > 2.0 * e0 {
            return Ok((false, x, k));
        }
        if let Some(verdict) = judge(k, e) {
            return Ok((verdict, x, k));
        }
    }
    Ok((false, x, k))
}

/// Solves a point that continues from the previous one (never the first of a
/// sweep). Shooting runs with `Settle::Auto` only, so `ps.march` here stops
/// once the stroboscopic map has converged.
pub(super) fn solve(ps: &mut PointSolver) -> Result<Outcome, Stop> {
    let m = ps.period_hint.unwrap_or(1);
    match shoot_until(ps, m, ps.settings.shoot_max_periods, 0)? {
        Some(o) => Ok(o),
        None => finish_unsettled(ps, Resume::Shoot),
    }
}

/// Newton from the current state, marching between failed attempts, until
/// an orbit is taken or the point has taken `cap` periods (then `None`).
/// Attempts from `first_attempt` on count as after a jump.
pub(super) fn shoot_until(
    ps: &mut PointSolver,
    mut m: usize,
    cap: u32,
    first_attempt: u32,
) -> Result<Option<Outcome>, Stop> {
    let mut gap = MARCH_BETWEEN;
    for attempt in first_attempt.. {
        let x0 = [ps.at.x.p, ps.at.x.v];
        let orbit = newton(ps, x0, m)?;
        // Where the march from x0 has got to, whatever Newton found.
        // (state, periods it lies ahead of x0 along the march)
        let mut frontier = None;
        if let Some(o) = orbit.filter(|o| o.floquet.stable()) {
            frontier = Some((o.first_image, m as u32));
            let e0 = max_norm(x0, o.x);
            // The march from x0 must behave as the linearisation predicts.
            let pred = o.phi.apply([x0[0] - o.x[0], x0[1] - o.x[1]]);
            let e1 = [o.first_image[0] - o.x[0], o.first_image[1] - o.x[1]];
            let linear = max_norm(e1, pred) <= 0.25 * e0 + 1e-9;
            if linear {
                // o.x continues x0's phase: it is the orbit point the march
                // from x0 approaches every m periods.
                let saved = ps.at.clone();
                let metrics = on_orbit(ps, &o, m)?;
                let margin = contact_margin(metrics.p_min, metrics.p_max, ps.gear.d);
                let grazing = margin < GRAZING_SAFETY * e0;
                let rho = o.floquet.max_modulus();
                // the basin may be narrow near a fold
                let near_fold = o.floquet.near_bifurcation();
                // After a failed attempt the state is somewhere in a transient,
                // not near a continued orbit: only marching says where it goes.
                let jumping = attempt > 0;
                // A grazing orbit must be approached until the contacts can no
                // longer change; a slowly attracting one need only be seen
                // coming nearer.
                let judge = |k: u32, e: f64| {
                    if grazing {
                        (e <= margin / GRAZING_SAFETY).then_some(true)
                    } else if jumping {
                        // closing in as the multipliers say it should
                        let cycles = k / m as u32;
                        let expected = rho.powi(cycles as i32) * e0;
                        (cycles >= 3 && e <= JUMP_SETTLED * e0 && e <= 2.0 * expected)
                            .then_some(true)
                    } else {
                        (k >= SLOW_CHECK * m as u32).then_some(e < e0)
                    }
                };
                // (one steady state in a linear system: see solve_from_rest)
                let unique = ps.gear.symmetric_without_backlash();
                let reached = if !unique && (grazing || near_fold || jumping) {
                    let (ok, last, k) =
                        march_toward(ps, o.first_image, &o, (m, MAX_VALIDATE_CYCLES), &judge)?;
                    if !ok {
                        frontier = Some(([last.p, last.v], m as u32 + k));
                    }
                    ok
                } else {
                    true
                };
                if reached {
                    return Ok(Some(Outcome {
                        metrics,
                        period: Some(o.period),
                        solved_by: if attempt == 0 {
                            SolvedBy::Newton
                        } else {
                            SolvedBy::MarchNewton
                        },
                        newton_iterations: o.iterations,
                        floquet: Some(o.floquet),
                        verdict: None,
                    }));
                }
                ps.at = saved;
            }
        } else if let Some(o) = orbit {
            frontier = Some((o.first_image, m as u32));
        }
        // Not taken: march on from where the march from x0 has got to, and
        // let marching itself say whether it settles (the sweep may be jumping).
        if let Some((f, ahead)) = frontier {
            ps.at.x = State {
                p: f[0],
                v: f[1],
                mode: ps.gear.mode_of(f[0], f[1]),
            };
            ps.at.phase += ahead;
            ps.reached(ps.at.x);
        }
        if let Some(mm) = ps.march(0, ps.periods + gap)?
            && let Some(o) = finish_marched(ps, mm)?
        {
            return Ok(Some(o));
        }
        if ps.periods >= cap {
            break;
        }
        // A long transient (after a jump) is tried ever less often.
        gap = (2 * gap).min(MAX_MARCH_BETWEEN);
        m = ps.at.strobe.likely_period();
    }
    Ok(None)
}

/// The first point of a sweep, from rest: marching settles it (for at least
/// `settle_first` periods, as in marching), then its stability is examined.
pub(super) fn solve_from_rest(ps: &mut PointSolver) -> Result<Outcome, Stop> {
    // Newton straight from rest, believed only once the march from rest is
    // seen closing in on the orbit: a sweep's first point on screen at once.
    let x0 = [ps.at.x.p, ps.at.x.v];
    if let Some(o) = newton(ps, x0, 1)?.filter(|o| o.floquet.stable()) {
        let e0 = max_norm(x0, o.x);
        let judge = |_, e: f64| (e <= FROM_REST_SETTLED * e0).then_some(true);
        // A linear system has one periodic steady state, and every motion
        // tends to it when it is stable: nothing to check by marching (near
        // a parametric resonance it is approached too slowly to see).
        let ok = ps.gear.symmetric_without_backlash()
            || march_toward(ps, o.first_image, &o, (1, FROM_REST_CYCLES), &judge)?.0;
        if ok {
            let metrics = on_orbit(ps, &o, 1)?;
            return Ok(Outcome {
                metrics,
                period: Some(1),
                solved_by: SolvedBy::Newton,
                newton_iterations: o.iterations,
                floquet: Some(o.floquet),
                verdict: None,
            });
        }
    }
    // Otherwise marching settles it, for `settle_first` periods at least.
    let s = ps.settings;
    let cap = s.max_periods.max(s.settle_first);
    while ps.periods < s.settle_first {
        ps.period(&mut ())?;
    }
    let converged = ps.at.strobe.converged(s.settle_tol);
    match converged.map_or_else(|| ps.march(0, cap), |m| Ok(Some(m)))? {
        Some(m) => match finish_marched(ps, m)? {
            Some(o) => Ok(o),
            None => finish_unsettled(ps, Resume::Shoot),
        },
        None => finish_unsettled(ps, Resume::Shoot),
    }
}

/// A point that settled by marching: examine its stability, and measure it.
/// `None` if the orbit is unstable: a chaotic march shadowing an unstable
/// orbit for a while converges on the strobe map too, but has not settled.
fn finish_marched(ps: &mut PointSolver, m: usize) -> Result<Option<Outcome>, Stop> {
    let x = [ps.at.x.p, ps.at.x.v];
    ps.periods += m as u32;
    let floquet = period_map(
        &ps.gear,
        ps.settings.tol,
        (x, m),
        true,
        &mut ps.work,
        &mut (),
    )
    .ok()
    .map(|pm| Floquet::from_monodromy(pm.phi));
    if floquet.is_some_and(|f| !f.stable()) {
        return Ok(None);
    }
    let metrics = ps.measure(ps.window(Some(m)))?;
    Ok(Some(Outcome {
        metrics,
        period: Some(m),
        solved_by: SolvedBy::March,
        newton_iterations: 0,
        floquet,
        verdict: None,
    }))
}
