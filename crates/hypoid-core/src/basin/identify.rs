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

/// Whether `a` and `b` are one attractor (or one listed unstable orbit):
/// an orbit by its kind, period and cycle (a point of one cycle on the
/// other), a chaotic or quasi-periodic attractor by the overlap of the two
/// strobe clouds. The one rule, for runs and for merged shards.
pub fn same_attractor(a: &Attractor, b: &Attractor) -> bool {
    if a.kind != b.kind {
        return false;
    }
    if a.period.is_some() || b.period.is_some() {
        let on = |c: &[[f64; 2]], x: &[f64; 2]| c.iter().any(|y| dist(y, x) < SAME_ORBIT);
        return a.period == b.period && (on(&a.strobe, &b.x0) || on(&b.strobe, &a.x0));
    }
    covers(a, b) || covers(b, a)
}

/// Whether most of `b`'s cloud lies near `a`'s.
fn covers(a: &Attractor, b: &Attractor) -> bool {
    let near = CLOUD_NEAR * diagonal(&a.strobe);
    let close = |x: &[f64; 2]| {
        a.strobe
            .iter()
            .any(|c| (c[0] - x[0]).hypot(c[1] - x[1]) <= near)
    };
    let k = b.strobe.iter().filter(|x| close(x)).count();
    !b.strobe.is_empty() && k as f64 >= CLOUD_SHARE * b.strobe.len() as f64
}

/// The diagonal of the points' bounding box.
fn diagonal(points: &[[f64; 2]]) -> f64 {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for x in points {
        for i in 0..2 {
            lo[i] = lo[i].min(x[i]);
            hi[i] = hi[i].max(x[i]);
        }
    }
    (hi[0] - lo[0]).hypot(hi[1] - lo[1])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::Metrics;

    fn entry(
        kind: AttractorKind,
        period: Option<u32>,
        strobe: &[[f64; 2]],
        at: usize,
    ) -> Attractor {
        Attractor {
            id: 0,
            kind,
            period,
            impact: Impact::None,
            metrics: Metrics::NAN,
            x0: strobe[at],
            floquet: None,
            lyapunov: None,
            strobe: strobe.to_vec(),
            fraction: 0.0,
            fraction_se: 0.0,
            branch: None,
        }
    }

    #[test]
    fn an_orbit_is_itself_from_any_point_of_its_cycle_and_not_a_neighbour() {
        let orbit = |m, c: &[[f64; 2]]| entry(AttractorKind::Periodic, Some(m), c, 0);
        let cycle = [[1.0, 2.0], [3.0, -1.0]];
        // the same period-2 orbit, entered at its other point, converged to 1e-8
        let moved = [[3.0 + 3e-8, -1.0], [1.0, 2.0 - 2e-8]];
        assert!(same_attractor(&orbit(2, &cycle), &orbit(2, &moved)));
        // 1e-3 away (relative to |x| = 3): another orbit
        let other = [[3.003, -1.0], [1.001, 2.0]];
        assert!(!same_attractor(&orbit(2, &cycle), &orbit(2, &other)));
        // the same point as a period-1 orbit: another period
        assert!(!same_attractor(&orbit(2, &cycle), &orbit(1, &cycle[..1])));
        // a saddle at the same place is not the attractor
        let saddle = entry(AttractorKind::Saddle, Some(2), &cycle, 0);
        assert!(!same_attractor(&orbit(2, &cycle), &saddle));
    }

    #[test]
    fn clouds_are_one_attractor_when_they_overlap() {
        // two samplings of one circle (different phases), and a circle far off
        let ring = |phase: f64, centre: f64| -> Vec<[f64; 2]> {
            (0..200)
                .map(|k| {
                    let t = phase + f64::from(k) * std::f64::consts::TAU / 200.0;
                    [centre + t.cos(), t.sin()]
                })
                .collect()
        };
        let cloud = |pts: Vec<[f64; 2]>| entry(AttractorKind::Chaotic, None, &pts, 0);
        assert!(same_attractor(
            &cloud(ring(0.0, 0.0)),
            &cloud(ring(0.013, 0.0))
        ));
        assert!(!same_attractor(
            &cloud(ring(0.0, 0.0)),
            &cloud(ring(0.0, 5.0))
        ));
    }
}
