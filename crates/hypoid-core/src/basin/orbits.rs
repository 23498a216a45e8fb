//! The periodic orbits continuation finds at one frequency: the unstable
//! ones are listed beside the attractors (a saddle's stable manifold is
//! the basin boundary), and each attractor is matched to the piece of
//! branch it lies on, which is how attractors are followed along ω.
//!
//! A piece is a branch between two changes of stability (folds, period
//! doublings): one branch continued through the two folds of a hysteresis
//! loop holds both coexisting orbits and the saddle between them, each on
//! a piece of its own, and along a piece an orbit deforms continuously.

use super::{Attractor, AttractorKind};
use crate::branch::{Branch, BranchPoint, ContinuationSettings, orbits_at};
use crate::integrate::{Tolerances, Work};
use crate::model::{Gear, Params};
use crate::sweep::period::period_map;
use crate::sweep::settle::dist;

/// Two states within this (relative) are one orbit's (both converged to
/// the settle tolerance, 1e-8 by default).
const SAME_ORBIT: f64 = 1e-5;

/// An orbit at the frequency, on a branch.
#[derive(Clone, Debug, PartialEq)]
pub struct BranchOrbit {
    /// Index of its branch in the list given.
    pub branch: usize,
    /// Its piece: the pieces of every branch between changes of
    /// stability, numbered along the first branch, then the second, …
    /// (what [`Attractor::branch`] names).
    pub piece: usize,
    pub point: BranchPoint,
    /// Its m points at phase 0.
    pub cycle: Vec<[f64; 2]>,
}

/// Every orbit of `branches` (continued in ω) at `omega`, each once.
pub fn orbits_at_omega(
    branches: &[Branch],
    params: &Params,
    omega: f64,
    s: &ContinuationSettings,
) -> Vec<BranchOrbit> {
    let gear = Gear::new(params, omega);
    let mut out: Vec<BranchOrbit> = Vec::new();
    let mut first_piece = 0;
    for (i, b) in branches.iter().enumerate() {
        let pieces = pieces_of(b);
        for point in orbits_at(b, params, 1.0, omega, s) {
            let piece = first_piece + piece_at(b, &pieces, &point, omega);
            let Some(cycle) = cycle_of(&gear, s.tol, point.x, point.period) else {
                continue;
            };
            let known = out.iter().any(|o| {
                o.point.period == point.period
                    && o.cycle.iter().any(|c| dist(c, &point.x) < SAME_ORBIT)
            });
            if !known {
                out.push(BranchOrbit {
                    branch: i,
                    piece,
                    point,
                    cycle,
                });
            }
        }
        first_piece += pieces.last().map_or(0, |k| k + 1);
    }
    out
}

/// Each point's piece along the branch: how many changes of stability
/// lie before it.
fn pieces_of(b: &Branch) -> Vec<usize> {
    let mut k = 0;
    let mut out = Vec::with_capacity(b.points.len());
    for (j, p) in b.points.iter().enumerate() {
        if j > 0 && p.stable() != b.points[j - 1].stable() {
            k += 1;
        }
        out.push(k);
    }
    out
}

/// The piece of `b` an orbit corrected at `mu` lies on: the segment
/// bracketing `mu` whose chord passes closest to it (the pieces of a fold
/// bracket the same `mu` with far apart states), and of a segment across
/// a change of stability the end as stable as the orbit.
fn piece_at(b: &Branch, pieces: &[usize], orbit: &BranchPoint, mu: f64) -> usize {
    let near = (0..b.points.len().saturating_sub(1))
        .filter_map(|j| {
            let (a, c) = (&b.points[j], &b.points[j + 1]);
            let (lo, hi) = (a.mu.min(c.mu), a.mu.max(c.mu));
            if !(lo <= mu && mu <= hi && lo < hi && a.period == orbit.period) {
                return None;
            }
            let f = (mu - a.mu) / (c.mu - a.mu);
            let chord = [0, 1].map(|i| a.x[i] + f * (c.x[i] - a.x[i]));
            Some((j, dist(&orbit.x, &chord)))
        })
        .min_by(|x, y| x.1.total_cmp(&y.1));
    let Some((j, _)) = near else {
        return pieces.first().copied().unwrap_or(0);
    };
    if b.points[j].stable() == orbit.stable() {
        pieces[j]
    } else {
        pieces[j + 1]
    }
}

fn cycle_of(gear: &Gear, tol: Tolerances, x: [f64; 2], m: usize) -> Option<Vec<[f64; 2]>> {
    let mut work = Work::default();
    let pm = period_map(gear, tol, (x, m), false, &mut work, &mut ()).ok()?;
    Some(pm.strobe.iter().map(|(y, _)| *y).collect())
}

/// The unstable ones among `orbits`, as listed entries (fraction 0):
/// `saddle` with one multiplier outside the unit circle, `unstable` with
/// both.
pub fn unstable_orbits(orbits: &[BranchOrbit]) -> Vec<Attractor> {
    orbits
        .iter()
        .filter(|o| !o.point.stable())
        .map(|o| {
            let outside = o
                .point
                .floquet
                .multipliers
                .iter()
                // (≥: an orbit not stable has one at least)
                .filter(|(re, im)| re.hypot(*im) >= 1.0)
                .count();
            let p = &o.point;
            Attractor {
                id: 0,
                kind: if outside == 1 {
                    AttractorKind::Saddle
                } else {
                    AttractorKind::Unstable
                },
                period: Some(p.period as u32),
                impact: p.impact,
                metrics: p.metrics,
                x0: p.x,
                floquet: Some(p.floquet),
                lyapunov: None,
                strobe: o.cycle.clone(),
                fraction: 0.0,
                fraction_se: 0.0,
                branch: Some(o.piece),
            }
        })
        .collect()
}

/// Sets each periodic attractor's branch (the piece of branch, see
/// [`BranchOrbit::piece`]) whose orbit at this ω is the same orbit (a point
/// of one cycle on the other).
pub fn match_branches(attractors: &mut [Attractor], orbits: &[BranchOrbit]) {
    for a in attractors
        .iter_mut()
        .filter(|a| a.kind == AttractorKind::Periodic)
    {
        a.branch = orbits
            .iter()
            .find(|o| {
                Some(o.point.period as u32) == a.period
                    && o.cycle.iter().any(|c| dist(c, &a.x0) < 10.0 * SAME_ORBIT)
            })
            .map(|o| o.piece);
    }
}
