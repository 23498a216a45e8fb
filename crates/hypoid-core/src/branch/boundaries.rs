//! Every boundary curve of a range of a second parameter: the events of the
//! ω-branches at its first value, each continued through the range. What
//! `hypoid boundaries` writes and the explorer's map draws.

use super::two::{Boundary, boundary};
use super::{ContParam, ContinuationSettings, Event, branches};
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
    (from, to): (f64, f64),
    omega: (f64, f64),
    max_step: f64,
    cancel: &dyn Fn() -> bool,
) -> Vec<Boundary> {
    let mut params = params.clone();
    params.set(id, from);
    let s = ContinuationSettings {
        from: omega.0,
        to: omega.1,
        max_step,
        ..ContinuationSettings::default()
    };
    let (found, _) = branches(
        &params,
        ContParam::Omega,
        1.0,
        &s,
        &SweepSettings::default(),
        &[],
        cancel,
    );
    let along = ContinuationSettings {
        from,
        to,
        initial_step: 0.02,
        max_step,
        ..ContinuationSettings::default()
    };
    let mut curves = Vec::new();
    let mut started: Vec<(Event, f64)> = Vec::new();
    for b in &found {
        for e in b.events.iter().filter(|e| kinds.contains(&e.event)) {
            if cancel() {
                return curves;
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
            let mut work = Work::default();
            curves.push(boundary(
                &params,
                id,
                e.event,
                (q.x, e.mu, q.period),
                omega,
                &along,
                &mut work,
                cancel,
            ));
        }
    }
    curves
}
