//! What a trajectory that reached nothing known settles on: solved as a
//! sweep point from its state (Newton shooting checked by marching, the
//! Lyapunov exponents where no orbit is found), then compared with the
//! attractors known.

use super::{Attractor, AttractorKind, BasinSettings, DIVERGED, NO_ATTRACTOR};
use crate::integrate::{State, Work};
use crate::model::{Gear, Params};
use crate::sweep::period::{one_period, period_map};
use crate::sweep::settle::dist;
use crate::sweep::{Direction, Floquet, Impact, Kind, Start, Status, solve_point};

/// Strobe points kept of a chaotic or quasi-periodic attractor: its cells
/// are labelled, and a second cloud is compared with it.
const CLOUD: usize = 1024;
/// Two cycles are one orbit if a point of one lies this close (relative)
/// to a point of the other: both converged to 1e-8.
const SAME_ORBIT: f64 = 1e-4;
/// Two clouds are one attractor if this share of one's points lies within
/// [`CLOUD_NEAR`] of the other's bounding box diagonal of its points.
const CLOUD_SHARE: f64 = 0.5;
const CLOUD_NEAR: f64 = 0.05;

pub(super) enum Identified {
    Found(Box<Attractor>),
    Label(i32),
    Cancelled,
}

/// Solves the steady state the trajectory from `x` reaches.
pub(super) fn identify(
    params: &Params,
    settings: &BasinSettings,
    omega: f64,
    x: State,
    cancel: &dyn Fn() -> bool,
) -> (Identified, Work) {
    let s = &settings.sweep;
    let start = Start::Continue {
        state: x,
        period: None,
    };
    let pt = solve_point(params, s, (0, Direction::Up, omega), start, cancel);
    let mut work = pt.work;
    let failed = match pt.status {
        Status::Ok => None,
        Status::Cancelled => Some(Identified::Cancelled),
        Status::Diverged | Status::StepCollapse => Some(Identified::Label(DIVERGED)),
        Status::OverBudget => Some(Identified::Label(NO_ATTRACTOR)),
    };
    if let Some(f) = failed {
        return (f, work);
    }
    let gear = Gear::new(params, omega);
    let x0 = [pt.end.p, pt.end.v];
    let kind = match pt.kind {
        Kind::Periodic => AttractorKind::Periodic,
        Kind::Chaotic => AttractorKind::Chaotic,
        Kind::QuasiPeriodic => AttractorKind::QuasiPeriodic,
        Kind::Unsettled => return (Identified::Label(NO_ATTRACTOR), work),
    };
    let (strobe, floquet) = match pt.period {
        Some(m) => {
            let Ok(pm) = period_map(&gear, s.tol, (x0, m as usize), true, &mut work, &mut ())
            else {
                return (Identified::Label(DIVERGED), work);
            };
            let f = Floquet::from_monodromy(pm.phi);
            if !f.stable() {
                return (Identified::Label(NO_ATTRACTOR), work);
            }
            (pm.strobe.iter().map(|(x, _)| *x).collect(), Some(f))
        }
        None => match cloud(&gear, s.tol, pt.end, &mut work) {
            Some(c) => (c, None),
            None => return (Identified::Label(DIVERGED), work),
        },
    };
    let a = Attractor {
        id: 0,
        kind,
        period: pt.period,
        impact: Impact::classify(pt.metrics.p_min, gear.d),
        metrics: pt.metrics,
        x0,
        floquet,
        lyapunov: pt.lyapunov,
        strobe,
        fraction: 0.0,
        fraction_se: 0.0,
        branch: None,
    };
    (Identified::Found(Box::new(a)), work)
}

/// The strobe points of `CLOUD` periods from `x`.
fn cloud(
    gear: &Gear,
    tol: crate::integrate::Tolerances,
    mut x: State,
    work: &mut Work,
) -> Option<Vec<[f64; 2]>> {
    let mut out = Vec::with_capacity(CLOUD);
    for _ in 0..CLOUD {
        let (nx, w) = one_period(gear, tol, x, &mut ()).ok()?;
        *work += w;
        x = nx;
        out.push([x.p, x.v]);
    }
    Some(out)
}

/// Whether `a` and `b` are one attractor.
pub(super) fn same(a: &Attractor, b: &Attractor) -> bool {
    match (a.kind, b.kind) {
        (AttractorKind::Periodic, AttractorKind::Periodic) => {
            a.period == b.period && a.strobe.iter().any(|c| dist(c, &b.x0) < SAME_ORBIT)
        }
        (AttractorKind::Periodic, _) | (_, AttractorKind::Periodic) => false,
        _ => {
            let near = CLOUD_NEAR * diagonal(&a.strobe);
            let close = |x: &[f64; 2]| {
                a.strobe
                    .iter()
                    .any(|c| (c[0] - x[0]).hypot(c[1] - x[1]) <= near)
            };
            let k = b.strobe.iter().filter(|x| close(x)).count();
            k as f64 >= CLOUD_SHARE * b.strobe.len() as f64
        }
    }
}

/// The diagonal of the points' bounding box.
pub(super) fn diagonal(points: &[[f64; 2]]) -> f64 {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for x in points {
        for i in 0..2 {
            lo[i] = lo[i].min(x[i]);
            hi[i] = hi[i].max(x[i]);
        }
    }
    (hi[0] - lo[0]).hypot(hi[1] - lo[1])
}
