//! One trajectory of the stroboscopic map, followed until it enters a
//! labelled cell or the Floquet neighbourhood of a known stable orbit.

use super::DIVERGED;
use super::store::{Key, Store};
use crate::integrate::{State, Tolerances, Work};
use crate::model::Gear;
use crate::sweep::period::one_period;
use crate::sweep::settle::dist;

/// Where the trajectories of a stable orbit surely go: within `radius`
/// (relative, as the sweeps measure states) of one of its cycle points.
#[derive(Clone, Debug)]
pub(super) struct Neighbourhood {
    pub label: i32,
    pub points: Vec<[f64; 2]>,
    pub radius: f64,
}

impl Neighbourhood {
    fn holds(&self, x: [f64; 2]) -> bool {
        self.points.iter().any(|c| dist(&x, c) < self.radius)
    }
}

/// What a level's trajectories may stop on: the labels of the levels
/// before, and the known orbits' neighbourhoods.
pub(super) struct Known<'a> {
    pub store: &'a Store,
    pub near: &'a [Neighbourhood],
}

impl Known<'_> {
    fn label_of(&self, x: [f64; 2], key: Option<Key>) -> Option<i32> {
        if let Some(n) = self.near.iter().find(|n| n.holds(x)) {
            return Some(n.label);
        }
        key.and_then(|k| self.store.get(k))
    }
}

/// How a trajectory ended.
#[derive(Clone, Copy, Debug)]
pub(super) enum Ending {
    Label(i32),
    /// Its budget spent, at this state: to be identified.
    Unknown(State),
    Cancelled,
}

pub(super) struct Followed {
    pub ending: Ending,
    pub periods: u32,
    /// The cells it passed through, its start's first.
    pub path: Vec<Key>,
    pub work: Work,
}

/// Follows the trajectory from `x0` for at most `max_periods` periods.
pub(super) fn follow(
    (gear, tol): (&Gear, Tolerances),
    x0: [f64; 2],
    known: &Known,
    max_periods: u32,
    cancel: &(dyn Fn() -> bool + Sync),
) -> Followed {
    let mut path = Vec::new();
    let mut work = Work::default();
    let mut x = State {
        p: x0[0],
        v: x0[1],
        mode: gear.mode_of(x0[0], x0[1]),
    };
    let mut periods = 0;
    let ending = loop {
        let key = known.store.key([x.p, x.v]);
        if let Some(l) = known.label_of([x.p, x.v], key) {
            break Ending::Label(l);
        }
        path.extend(key);
        if periods >= max_periods {
            break Ending::Unknown(x);
        }
        if cancel() {
            break Ending::Cancelled;
        }
        match one_period(gear, tol, x, &mut ()) {
            Ok((nx, w)) => {
                work += w;
                x = nx;
            }
            Err((_, w)) => {
                work += w;
                break Ending::Label(DIVERGED);
            }
        }
        periods += 1;
    };
    Followed {
        ending,
        periods,
        path,
        work,
    }
}
