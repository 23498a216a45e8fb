//! The periodic orbits continuation finds at one frequency: the unstable
//! ones are listed beside the attractors (a saddle's stable manifold is
//! the basin boundary), and each attractor is matched to the branch it
//! lies on, which is how attractors are followed along ω.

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
    for (i, b) in branches.iter().enumerate() {
        for point in orbits_at(b, params, 1.0, omega, s) {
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
                    point,
                    cycle,
                });
            }
        }
    }
    out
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
                .filter(|(re, im)| re.hypot(*im) > 1.0)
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
                branch: Some(o.branch),
            }
        })
        .collect()
}

/// Sets each periodic attractor's branch: the branch whose orbit at this ω
/// is the same orbit (a point of one cycle on the other).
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
            .map(|o| o.branch);
    }
}
