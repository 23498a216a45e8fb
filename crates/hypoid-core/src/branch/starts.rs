//! Where branches start: the steady states at the range's ends and the
//! periodic points of the sweeps, each continued unless a branch already
//! traced passes through it.

use super::arclength::continue_from;
use super::corrector::Problem;
use super::events::{Event, EventAt};
use super::{Branch, BranchPoint, ContParam, ContinuationSettings, End, Family, Seed};
use crate::integrate::Work;
use crate::linalg::Mat2Ops;
use crate::sweep::period::march_periods;
use crate::sweep::{Direction, Start, Status, SweepSettings, solve_point};

/// A point lies on the arc between two neighbouring branch points when its
/// distances to them add up to at most this much more than theirs: on an
/// arc that turns by the largest angle the step control allows (cos⁻¹ 0.9)
/// the sum exceeds the chord by 2.6 %; a different orbit is far off.
const ON_ARC: f64 = 1.05;

/// Distance in (p, v, μ).
fn apart(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>().sqrt()
}

/// Whether the orbit (x, μ) of period m lies on `b`.
fn lies_on(b: &Branch, m: usize, (x, mu): ([f64; 2], f64)) -> bool {
    let u = [x[0], x[1], mu];
    let at = |p: &BranchPoint| [p.x[0], p.x[1], p.mu];
    b.points.windows(2).any(|w| {
        let (a, c) = (at(&w[0]), at(&w[1]));
        w[0].period == m && apart(a, u) + apart(c, u) <= ON_ARC * apart(a, c)
    })
}

/// The m states a period-m orbit passes at phase 0: x, P(x), …, P^{m−1}(x).
fn phase_copies(problem: &Problem, seed: Seed, work: &mut Work) -> Vec<[f64; 2]> {
    let gear = problem.param.gear(problem.params, problem.omega, seed.mu);
    let mut out = vec![seed.x];
    for _ in 1..seed.m {
        let last = out[out.len() - 1];
        match march_periods(&gear, problem.tol, (last, 1), &mut (), work) {
            Ok(x) => out.push(x),
            Err(_) => break,
        }
    }
    out
}

/// Both ways from a seed inside the range, joined into one branch.
fn both_ways(family: &Family, seed: Seed, work: &mut Work, cancel: &dyn Fn() -> bool) -> Branch {
    let s = &family.settings;
    // the two halves share their start and the cap on points: the first
    // gets half, the second what the first left
    let with_cap = |max_points| Family {
        settings: ContinuationSettings { max_points, ..*s },
        ..*family
    };
    let up = continue_from(
        &with_cap(s.max_points.div_ceil(2).max(2)),
        seed,
        1.0,
        work,
        cancel,
    );
    let rest = (s.max_points + 1).saturating_sub(up.points.len().max(1));
    if rest < 2 {
        return up;
    }
    let down = continue_from(&with_cap(rest), seed, -1.0, work, cancel);
    let end = ends(up.end, down.end);
    if down.points.len() < 2 {
        return Branch { end, ..up };
    }
    // down's points reversed, then up's after their shared start
    let back = down.points.len() - 1;
    let mut points: Vec<BranchPoint> = down.points.iter().rev().copied().collect();
    for p in &mut points {
        p.event = None;
    }
    // an event found going down lay between points k−1 and k of down, that
    // is between back − k and back − k + 1 here; a branch point is point k
    // itself, back − k here
    let mut events: Vec<EventAt> = down
        .events
        .iter()
        .rev()
        .map(|e| EventAt {
            index: if e.event == Event::BranchPoint {
                back - e.index
            } else {
                back + 1 - e.index
            },
            ..*e
        })
        .collect();
    for e in events.iter().filter(|e| e.event == Event::BranchPoint) {
        points[e.index].event = Some(e.event);
    }
    points[0].event.get_or_insert(Event::End);
    let offset = back;
    points.extend(up.points.iter().skip(1).copied());
    events.extend(up.events.iter().map(|e| EventAt {
        index: e.index + offset,
        ..*e
    }));
    events.sort_by_key(|e| e.index);
    Branch {
        param: family.param,
        points,
        events,
        end,
    }
}

/// The branch through the orbit `seed`, traced both ways from it (the
/// explorer's "continue from here").
pub fn branch_through(family: &Family, seed: Seed, cancel: &dyn Fn() -> bool) -> (Branch, Work) {
    let mut work = Work::default();
    let b = both_ways(family, seed, &mut work, cancel);
    (b, work)
}

/// Why a branch traced both ways ended: leaving the range is the ordinary
/// end, so the other half's reason, if it has another, is the one to tell.
fn ends(up: End, down: End) -> End {
    if up == End::Range { down } else { up }
}

/// Every branch through the range that the steady states at its two ends
/// lie on (each solved as a sweep's first point, from rest, and continued
/// inward), then through every `seed` not on a branch already found
/// (continued both ways): the periodic points of the two sweeps find the
/// isolated branches of a hysteresis region.
pub fn branches(
    family: &Family,
    sweep: &SweepSettings,
    seeds: &[Seed],
    cancel: &dyn Fn() -> bool,
) -> (Vec<Branch>, Work) {
    let mut work = Work::default();
    let mut out: Vec<Branch> = Vec::new();
    let (params, omega, s) = (family.params, family.omega, &family.settings);
    for (mu, direction) in [(s.from, 1.0), (s.to, -1.0)] {
        if cancel() || s.spent(&work) {
            break;
        }
        let (gp, w) = match family.param {
            ContParam::Omega => (params.clone(), mu),
            ContParam::Param(id) => {
                let mut p = params.clone();
                p.set(id, mu);
                (p, omega)
            }
        };
        let point = solve_point(&gp, sweep, (0, Direction::Up, w), Start::Rest, cancel);
        work += point.work;
        let (Status::Ok, Some(m)) = (point.status, point.period) else {
            continue;
        };
        let x = [point.end.p, point.end.v];
        if out.iter().any(|b| lies_on(b, m as usize, (x, mu))) {
            continue;
        }
        let seed = Seed {
            x,
            mu,
            m: m as usize,
        };
        out.push(continue_from(family, seed, direction, &mut work, cancel));
    }
    // the sweeps' orbits, then the doubled branches born at period doublings
    let mut queue: Vec<Seed> = seeds.to_vec();
    let mut doubled = 0;
    let mut next = 0;
    while next < queue.len() || doubled < out.len() {
        if cancel() || s.spent(&work) {
            break;
        }
        if next == queue.len() {
            let b = &out[doubled];
            doubled += 1;
            queue.extend(
                b.events
                    .iter()
                    .filter(|e| {
                        e.event == Event::PeriodDoubling
                            && 2 * b.points[e.index].period <= MAX_PERIOD
                    })
                    .filter_map(|e| {
                        switch(&family.problem(b.points[e.index].period), b, e, &mut work)
                    }),
            );
            continue;
        }
        let seed = queue[next];
        next += 1;
        let pr = family.problem(seed.m);
        // a period-m orbit is m fixed points of P^m: any of them may be on a branch
        let copies = phase_copies(&pr, seed, &mut work);
        if copies
            .iter()
            .any(|x| out.iter().any(|b| lies_on(b, seed.m, (*x, seed.mu))))
        {
            continue;
        }
        out.push(both_ways(family, seed, &mut work, cancel));
    }
    (out, work)
}

/// Periods the cascade of period doublings is followed to.
pub const MAX_PERIOD: usize = 16;

/// A first orbit of the doubled branch born at a period doubling of `b`:
/// a step from the event along the eigenvector of the −1 multiplier,
/// corrected on the 2m-period map with the arclength condition across it.
fn switch(problem: &Problem, b: &Branch, e: &EventAt, work: &mut Work) -> Option<Seed> {
    let x = if let Some(p) = e.point {
        p.x
    } else {
        let (a, c) = (
            b.points.get(e.index.checked_sub(1)?)?,
            b.points.get(e.index)?,
        );
        let f = (e.mu - a.mu) / (c.mu - a.mu);
        [0, 1].map(|i| a.x[i] + f * (c.x[i] - a.x[i]))
    };
    let (at, _) = problem
        .correct([x[0], x[1], e.mu], [0.0, 0.0, 1.0], work)
        .ok()??;
    let phi = at.phi;
    // (Φ + I)·v = 0, from the larger of its two rows
    let [r0, r1] = phi.shifted(1.0);
    let r = if r0[0].hypot(r0[1]) >= r1[0].hypot(r1[1]) {
        r0
    } else {
        r1
    };
    let n = r[0].hypot(r[1]);
    if n == 0.0 {
        return None;
    }
    let v = [-r[1] / n, r[0] / n];
    let scale = 1.0f64.max(at.u[0].abs()).max(at.u[1].abs());
    let eps = SWITCH_STEP * scale;
    let doubled = Problem {
        m: 2 * problem.m,
        ..*problem
    };
    let t = [v[0], v[1], 0.0];
    let pred = [at.u[0] + eps * v[0], at.u[1] + eps * v[1], at.u[2]];
    let (lin, _) = doubled.correct(pred, t, work).ok()??;
    // landed on the doubled branch, not back on the period-m orbit
    let off = (lin.u[0] - at.u[0]).hypot(lin.u[1] - at.u[1]);
    (off > 0.5 * eps).then_some(Seed {
        x: [lin.u[0], lin.u[1]],
        mu: lin.u[2],
        m: doubled.m,
    })
}

/// How far from a period doubling the doubled branch is started, relative
/// to the state.
const SWITCH_STEP: f64 = 1e-2;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Params;
    use crate::preset::Preset;

    /// The periodic orbit of `preset` at ω from rest, as a seed.
    fn seed(preset: &str, omega: f64) -> (Params, Seed) {
        let params = Preset::load(preset).unwrap().1.params;
        let s = SweepSettings::default();
        let p = solve_point(&params, &s, (0, Direction::Up, omega), Start::Rest, &|| {
            false
        });
        let m = p.period.expect("a periodic orbit") as usize;
        let x = [p.end.p, p.end.v];
        (params, Seed { x, mu: omega, m })
    }

    /// `--max-points` is the most points of a branch: a seed in the middle
    /// of the range, traced both ways, gives at most that many, and says it
    /// stopped at the cap.
    #[test]
    fn a_branch_traced_both_ways_keeps_to_its_cap_on_points() {
        let (params, seed) = seed("table1-heavy", 1.0);
        for cap in [2, 7, 30] {
            let s = ContinuationSettings {
                max_points: cap,
                max_step: 0.01,
                ..ContinuationSettings::default()
            };
            let family = Family::in_omega(&params, s);
            let b = both_ways(&family, seed, &mut Work::default(), &|| false);
            assert!(
                b.points.len() <= cap,
                "cap {cap}: {} points",
                b.points.len()
            );
            assert_eq!(b.end, End::MaxPoints, "cap {cap}");
            // and the seed lies inside it: both halves were traced
            if cap > 2 {
                let (lo, hi) = b
                    .points
                    .iter()
                    .fold((f64::MAX, f64::MIN), |(l, h), p| (l.min(p.mu), h.max(p.mu)));
                assert!(lo < 1.0 && hi > 1.0, "cap {cap}: {lo} to {hi}");
            }
        }
    }

    /// The half that leaves the range is the ordinary end: the other's
    /// reason is told.
    #[test]
    fn the_end_told_is_the_one_that_is_not_the_range() {
        assert_eq!(ends(End::Range, End::MaxPoints), End::MaxPoints);
        assert_eq!(ends(End::Diverged, End::Range), End::Diverged);
        assert_eq!(ends(End::Range, End::Range), End::Range);
    }

    /// A run's budget stops every branch: past it no other is started and
    /// the one being traced says why it ended.
    #[test]
    fn the_budget_ends_the_run() {
        let params = Preset::load("fig03").unwrap().1.params;
        let s = ContinuationSettings {
            max_evals: 1,
            ..ContinuationSettings::default()
        };
        let family = Family::in_omega(&params, s);
        let (found, work) = branches(&family, &SweepSettings::default(), &[], &|| false);
        // the first start is solved and its branch ends at its first step
        assert_eq!(found.len(), 1);
        assert!(
            found
                .iter()
                .all(|b| b.end == End::Budget && b.points.len() == 1)
        );
        assert!(work.rhs_evals >= 1);
    }
}
