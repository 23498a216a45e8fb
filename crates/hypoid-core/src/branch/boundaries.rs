//! Every boundary curve of a range of a second parameter: the events of the
//! ω-branches at its first value, each continued through the range. What
//! `hypoid boundaries` writes and the explorer's map draws.

use super::two::{Boundary, BoundaryStart, boundary};
use super::{ContParam, ContinuationSettings, Event, Family, Seed, branches};
use crate::integrate::Work;
use crate::model::Params;
use crate::param::ParamId;
use crate::sweep::SweepSettings;

/// The curves of `kinds` events in the (ω, `id`) plane, for ω in
/// `omega` and `id` from `from` to `to` (either way). `params` is taken at
/// `id = from`.
pub fn boundaries(
    params: &Params,
    id: ParamId,
    kinds: &[Event],
    range: (f64, f64),
    omega: (f64, f64),
    max_step: f64,
    cancel: &dyn Fn() -> bool,
) -> Vec<Boundary> {
    let s = ContinuationSettings {
        max_step,
        ..ContinuationSettings::default()
    };
    boundaries_within(params, id, kinds, range, omega, &s, cancel).0
}

/// [`boundaries`] with the largest step, the cap on points per curve, the
/// tolerances and the run's budget of `s` (its range is replaced by the
/// ω range and the `id` range), and the work it took.
pub fn boundaries_within(
    params: &Params,
    id: ParamId,
    kinds: &[Event],
    (from, to): (f64, f64),
    omega: (f64, f64),
    s: &ContinuationSettings,
    cancel: &dyn Fn() -> bool,
) -> (Vec<Boundary>, Work) {
    let mut params = params.clone();
    params.set(id, from);
    let in_omega = ContinuationSettings {
        from: omega.0,
        to: omega.1,
        initial_step: s.initial_step.min(s.max_step),
        ..*s
    };
    let family = Family {
        params: &params,
        param: ContParam::Omega,
        omega: 1.0,
        settings: in_omega,
    };
    let (found, mut work) = branches(
        &family,
        &SweepSettings {
            tol: s.tol,
            ..SweepSettings::default()
        },
        &[],
        cancel,
    );
    let along = ContinuationSettings {
        from,
        to,
        initial_step: 0.02f64.min(s.max_step),
        ..*s
    };
    let mut curves = Vec::new();
    let mut started: Vec<(Event, f64)> = Vec::new();
    for b in &found {
        for e in b.events.iter().filter(|e| kinds.contains(&e.event)) {
            if cancel() || s.spent(&work) {
                return (curves, work);
            }
            // a period-m branch passes its events once per phase copy
            if started
                .iter()
                .any(|(k, w)| *k == e.event && (w - e.mu).abs() < 1e-6)
            {
                continue;
            }
            started.push((e.event, e.mu));
            let q = &b.points[e.index];
            let start = BoundaryStart {
                param: id,
                kind: e.event,
                orbit: Seed {
                    x: q.x,
                    mu: e.mu,
                    m: q.period,
                },
            };
            curves.push(boundary(&params, start, omega, &along, &mut work, cancel));
        }
    }
    (curves, work)
}
