//! Every boundary curve of a range of a second parameter: the events of the
//! ω-branches at the range's ends, the case's own value and a scan between,
//! each traced both ways unless a curve already traced passes through it.
//! What `hypoid boundaries` writes and the explorer's map draws.

use super::trace::boundary_marked;
use super::two::{Boundary, BoundaryStart};
use super::{ContParam, ContinuationSettings, Event, Family, Seed, branches};
use crate::integrate::Work;
use crate::model::Params;
use crate::param::ParamId;
use crate::sweep::SweepSettings;

/// The curves of `kinds` events in the (ω, `id`) plane, for ω in
/// `omega` and `id` from `from` to `to` (either way).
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

/// Seeds: the range's two ends, the case's own value of the parameter and
/// this many equal parts of the range, so that a curve born inside the
/// range (at a cusp) is seeded where it exists. Few: each costs the
/// ω-branches, and a curve that fails early is seeded again at every part
/// it would have crossed (eight parts took fig02c's rk run from 0.05 s to
/// about twice what four take).
const SCAN: usize = 4;
/// Two events of a kind at one μ are one where their ω agree this well (a
/// period-m branch passes its events once per phase copy; a curve's landed
/// crossing of a seed's μ is corrected to far better than this).
const SAME: f64 = 1e-5;

/// Where the curves are seeded: `from`, `to`, the case's `own` value if
/// inside, and the scan between.
fn seeds_at((from, to): (f64, f64), own: f64) -> Vec<f64> {
    let mut at = vec![from, to];
    if (from.min(to)..=from.max(to)).contains(&own) && own != from && own != to {
        at.push(own);
    }
    #[allow(clippy::cast_precision_loss)]
    at.extend((1..SCAN).map(|k| from + (to - from) * k as f64 / SCAN as f64));
    at
}

/// Whether a curve already traced passes through the event (`kind`,
/// period `m`) at (ω, μ).
fn traced(
    curves: &[(Boundary, Vec<(f64, f64)>)],
    kind: Event,
    m: usize,
    (w, mu): (f64, f64),
) -> bool {
    curves.iter().any(|(c, crossings)| {
        c.kind == kind
            && c.period == m
            && (crossings
                .iter()
                .any(|&(cm, cw)| cm == mu && (cw - w).abs() < SAME)
                || c.points
                    .iter()
                    .any(|p| p.mu == mu && (p.omega - w).abs() < SAME)
                || (c.seed == mu && (c.located - w).abs() < SAME))
    })
}

/// [`boundaries`] with the largest step, the cap on points per curve, the
/// tolerances and the run's budget of `s` (its range is replaced by the
/// ω range and the `id` range), and the work it took. Every curve is
/// seeded at the first of [`seeds_at`] where the ω-branches have its event
/// and traced both ways.
pub fn boundaries_within(
    params: &Params,
    id: ParamId,
    kinds: &[Event],
    (from, to): (f64, f64),
    omega: (f64, f64),
    s: &ContinuationSettings,
    cancel: &dyn Fn() -> bool,
) -> (Vec<Boundary>, Work) {
    let at = seeds_at((from, to), params.get(id));
    let in_omega = ContinuationSettings {
        from: omega.0,
        to: omega.1,
        initial_step: s.initial_step.min(s.max_step),
        ..*s
    };
    let along = ContinuationSettings {
        from,
        to,
        initial_step: 0.02f64.min(s.max_step),
        ..*s
    };
    let mut curves: Vec<(Boundary, Vec<(f64, f64)>)> = Vec::new();
    let mut work = Work::default();
    'seeds: for &mu in &at {
        let mut params = params.clone();
        params.set(id, mu);
        let family = Family {
            params: &params,
            param: ContParam::Omega,
            omega: 1.0,
            settings: in_omega,
        };
        let sweep = SweepSettings {
            tol: s.tol,
            ..SweepSettings::default()
        };
        let (found, w) = branches(&family, &sweep, &[], cancel);
        work += w;
        for b in &found {
            for e in b.events.iter().filter(|e| kinds.contains(&e.event)) {
                if cancel() || s.spent(&work) {
                    break 'seeds;
                }
                let q = &b.points[e.index];
                if traced(&curves, e.event, q.period, (e.mu, mu)) {
                    continue;
                }
                let start = BoundaryStart {
                    param: id,
                    kind: e.event,
                    orbit: Seed {
                        x: q.x,
                        mu: e.mu,
                        m: q.period,
                    },
                };
                curves.push(boundary_marked(
                    &params, start, omega, &along, &at, &mut work, cancel,
                ));
            }
        }
    }
    // a seed that could not be corrected, on a curve traced from another
    let traced_ones: Vec<_> = curves
        .iter()
        .filter(|(c, _)| !c.points.is_empty())
        .cloned()
        .collect();
    let kept = curves
        .into_iter()
        .map(|(c, _)| c)
        .filter(|c| {
            !c.points.is_empty() || !traced(&traced_ones, c.kind, c.period, (c.located, c.seed))
        })
        .collect();
    (kept, work)
}
