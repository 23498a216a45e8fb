//! Pseudo-arclength continuation: a tangent predictor, the bordered Newton
//! corrector, and a step that grows where Newton converges at once and
//! shrinks where it struggles or the branch turns. Folds are passed like any
//! other point: the tangent turns back in μ there.

use std::collections::VecDeque;
use std::ops::ControlFlow::{self, Break, Continue};

use super::corrector::{Linear, Problem};
use super::events::{Event, EventAt, between};
use super::locate::locate;
use super::{Branch, BranchPoint, ContinuationSettings, End, Family, Seed};
use crate::integrate::Work;
use crate::model::Params;

/// Newton converging this fast lets the step grow; this slow makes it shrink.
const FAST: usize = 2;
const SLOW: usize = 5;
const GROW: f64 = 1.5;
const SHRINK: f64 = 0.5;
/// Successive tangents must agree this well (cosine), or the step was too
/// long for the predictor and may have jumped to another branch.
const TURN: f64 = 0.9;
/// Beyond this |p| (backlash half-widths) an orbit counts as unbounded.
const UNBOUNDED: f64 = 100.0;
/// Points over which a branch that hardly moves is given up.
const STALL_POINTS: usize = 50;

/// One branch being traced: the corrected point it is at, its tangent and
/// step, and the points so far. Each [`Continuer::step`] takes one
/// arclength step (or shortens a step that failed) and says whether the
/// branch goes on.
pub struct Continuer<'a> {
    problem: Problem<'a>,
    s: ContinuationSettings,
    /// The switching surfaces grazings are tested against, if any.
    surfaces: Option<f64>,
    branch: Branch,
    here: Linear,
    /// The unit tangent at `here`, oriented the way the branch is traced.
    t: [f64; 3],
    h: f64,
    /// The last steps taken, for the stall test.
    recent: VecDeque<f64>,
}

impl<'a> Continuer<'a> {
    /// Corrects `seed` at its own μ and sets out from it, first toward
    /// increasing μ if `direction` > 0; the end if it cannot.
    pub fn new(
        family: &Family<'a>,
        seed: Seed,
        direction: f64,
        work: &mut Work,
    ) -> Result<Self, End> {
        let problem = family.problem(seed.m);
        let gear = family.param.gear(family.params, family.omega, seed.mu);
        let surfaces = (!gear.symmetric_without_backlash()).then_some(gear.d);
        let first = match problem.correct([seed.x[0], seed.x[1], seed.mu], [0.0, 0.0, 1.0], work) {
            Ok(Some((lin, _))) => lin,
            Ok(None) => return Err(End::NewtonFailed),
            Err(_) => return Err(End::Diverged),
        };
        let mut t = first.tangent();
        if t[2] * direction < 0.0 {
            t = t.map(|c| -c);
        }
        let p0 = problem.measured(&first, work).map_err(|_| End::Diverged)?;
        Ok(Continuer {
            problem,
            s: family.settings,
            surfaces,
            branch: Branch {
                param: family.param,
                points: vec![p0],
                events: Vec::new(),
                end: End::Range,
            },
            here: first,
            t,
            h: family.settings.initial_step,
            recent: VecDeque::with_capacity(STALL_POINTS + 1),
        })
    }

    /// One step along the branch: `Break` with the reason it ends.
    pub fn step(&mut self, work: &mut Work) -> ControlFlow<End> {
        if self.branch.points.len() >= self.s.max_points {
            return Break(End::MaxPoints);
        }
        if self.s.spent(work) {
            return Break(End::Budget);
        }
        let Some((lin, iterations, tn)) = self.corrected(work)? else {
            self.h *= SHRINK;
            return if self.h < self.s.min_step {
                Break(End::NewtonFailed)
            } else {
                Continue(())
            };
        };
        let (lin, leaving) = self.within_range(lin, work)?;
        self.add_point(&lin, work)?;
        if leaving {
            return Break(End::Range);
        }
        self.closed_or_stalled(&lin)?;
        self.here = lin;
        self.t = tn;
        self.h = if iterations <= FAST {
            (self.h * GROW).min(self.s.max_step)
        } else if iterations >= SLOW {
            self.h * SHRINK
        } else {
            self.h
        };
        Continue(())
    }

    /// The branch, ended for `end`: its last point marked as the end.
    pub fn finish(mut self, end: End) -> Branch {
        self.branch.end = end;
        if let Some(last) = self.branch.points.last_mut() {
            last.event.get_or_insert(Event::End);
        }
        self.branch
    }

    /// The predictor corrected onto the branch, with the new tangent
    /// oriented along the old one and the iterations Newton took; `None`
    /// where Newton failed or the tangent turned so sharply that the step
    /// was too long for the predictor.
    fn corrected(&self, work: &mut Work) -> ControlFlow<End, Option<(Linear, usize, [f64; 3])>> {
        let (here, t, h) = (&self.here, self.t, self.h);
        let pred = [0, 1, 2].map(|i| here.u[i] + h * t[i]);
        let Ok(next) = self.problem.correct(pred, t, work) else {
            return Break(End::Diverged);
        };
        Continue(next.and_then(|(lin, iterations)| {
            let tn = lin.tangent();
            let dot: f64 = (0..3).map(|i| tn[i] * t[i]).sum();
            let tn = if dot < 0.0 { tn.map(|c| -c) } else { tn };
            (dot.abs() >= TURN || h <= self.s.min_step).then_some((lin, iterations, tn))
        }))
    }

    /// `lin`, or past the range the orbit at its end (and `true`: the last
    /// point).
    fn within_range(&self, lin: Linear, work: &mut Work) -> ControlFlow<End, (Linear, bool)> {
        let (lo, hi) = (self.s.from.min(self.s.to), self.s.from.max(self.s.to));
        if lin.u[2] >= lo && lin.u[2] <= hi {
            return Continue((lin, false));
        }
        let here = &self.here;
        let bound = if lin.u[2] > hi { hi } else { lo };
        let f = (bound - here.u[2]) / (lin.u[2] - here.u[2]);
        let pred = [0, 1, 2].map(|i| here.u[i] + f * (lin.u[i] - here.u[i]));
        match self
            .problem
            .correct([pred[0], pred[1], bound], [0.0, 0.0, 1.0], work)
        {
            Ok(Some((at_end, _))) => Continue((at_end, true)),
            _ => Break(End::Range),
        }
    }

    /// Measures the orbit at `lin` and adds it; the events since the last
    /// point are located, each with its own orbit; the end if it is unbounded or back on the
    /// branch of a shorter period.
    fn add_point(&mut self, lin: &Linear, work: &mut Work) -> ControlFlow<End> {
        let Ok(mut point) = self.problem.measured(lin, work) else {
            return Break(End::Diverged);
        };
        let index = self.branch.points.len();
        // back on the branch of a shorter period: a branch point, and the end
        if lin.least < self.problem.m {
            point.event = Some(Event::BranchPoint);
            self.branch.events.push(EventAt {
                event: Event::BranchPoint,
                mu: lin.u[2],
                index,
                point: Some(point),
            });
            self.branch.points.push(point);
            return Break(End::Rejoined);
        }
        // a response growing without bound (toward a parametric resonance
        // of the linear part) is not followed to the cap on points
        if point.metrics.p_max.abs().max(point.metrics.p_min.abs()) > UNBOUNDED {
            return Break(End::Diverged);
        }
        let prev = self.branch.points[index - 1];
        let (here, t) = (&self.here, self.t);
        for (event, guess) in between((&prev, here.phi), (&point, lin.phi), self.surfaces) {
            let at = locate(
                &self.problem,
                event,
                (here, t),
                lin,
                self.surfaces,
                guess,
                work,
            )
            .or_else(|| self.at_mu(lin, guess, work));
            // the event's own orbit, measured where it is
            let orbit = at
                .and_then(|l| self.problem.measured(&l, work).ok())
                .map(|p| BranchPoint {
                    event: Some(event),
                    ..p
                });
            let mu = orbit.map_or(guess, |p| p.mu);
            self.branch.events.push(EventAt {
                event,
                mu,
                index,
                point: orbit,
            });
        }
        self.branch.points.push(point);
        Continue(())
    }

    /// The orbit at μ = `mu` between `here` and `lin`, corrected at that μ
    /// from the chord: where following the test function failed.
    fn at_mu(&self, lin: &Linear, mu: f64, work: &mut Work) -> Option<Linear> {
        let here = &self.here;
        let f = (mu - here.u[2]) / (lin.u[2] - here.u[2]);
        if !f.is_finite() {
            return None;
        }
        let x = [0, 1].map(|i| here.u[i] + f * (lin.u[i] - here.u[i]));
        match self
            .problem
            .correct([x[0], x[1], mu], [0.0, 0.0, 1.0], work)
        {
            Ok(Some((l, _))) => Some(l),
            _ => None,
        }
    }

    /// The end if the branch is back where it started (a closed curve) or
    /// creeping: its last `STALL_POINTS` steps together shorter than a
    /// tenth of the largest step.
    fn closed_or_stalled(&mut self, lin: &Linear) -> ControlFlow<End> {
        let index = self.branch.points.len() - 1;
        let start = &self.branch.points[0];
        let gap = [
            lin.u[0] - start.x[0],
            lin.u[1] - start.x[1],
            lin.u[2] - start.mu,
        ]
        .iter()
        .fold(0.0f64, |g, c| g.max(c.abs()));
        if index > 10 && gap < 0.5 * self.h {
            return Break(End::Closed);
        }
        self.recent.push_back(self.h);
        if self.recent.len() > STALL_POINTS {
            self.recent.pop_front();
            if self.recent.iter().sum::<f64>() < 0.1 * self.s.max_step {
                return Break(End::Stalled);
            }
        }
        Continue(())
    }
}

/// Continues the orbit `seed` of `family`, first toward increasing μ if
/// `direction` > 0, until it leaves the range or another end comes.
/// `cancel` is asked at every point.
pub fn continue_from(
    family: &Family,
    seed: Seed,
    direction: f64,
    work: &mut Work,
    cancel: &dyn Fn() -> bool,
) -> Branch {
    let mut c = match Continuer::new(family, seed, direction, work) {
        Ok(c) => c,
        Err(end) => {
            return Branch {
                param: family.param,
                points: Vec::new(),
                events: Vec::new(),
                end,
            };
        }
    };
    let end = loop {
        if cancel() {
            break End::Cancelled;
        }
        if let Break(end) = c.step(work) {
            break end;
        }
    };
    c.finish(end)
}

/// The orbits on the stable parts of `b` at parameter value `mu`: each
/// stable segment that brackets `mu` is corrected there from the chord.
pub fn stable_orbits_at(
    b: &Branch,
    params: &Params,
    omega: f64,
    mu: f64,
    s: &ContinuationSettings,
) -> Vec<BranchPoint> {
    crossing(b, (params, omega), mu, s, true)
}

/// Every orbit of `b` at parameter value `mu`, stable or not: each segment
/// that brackets `mu`, corrected there (the basins' saddles).
pub fn orbits_at(
    b: &Branch,
    params: &Params,
    omega: f64,
    mu: f64,
    s: &ContinuationSettings,
) -> Vec<BranchPoint> {
    crossing(b, (params, omega), mu, s, false)
}

fn crossing(
    b: &Branch,
    (params, omega): (&Params, f64),
    mu: f64,
    s: &ContinuationSettings,
    stable_only: bool,
) -> Vec<BranchPoint> {
    let mut work = Work::default();
    let mut out = Vec::new();
    for w in b.points.windows(2) {
        let (a, c) = (&w[0], &w[1]);
        let (lo, hi) = (a.mu.min(c.mu), a.mu.max(c.mu));
        // (a segment across a fold or a stability change counts too: the
        // orbit found there is kept if it is stable)
        let wanted = !stable_only || a.stable() || c.stable();
        if !(wanted && lo <= mu && mu <= hi && lo < hi) {
            continue;
        }
        let problem = Problem {
            params,
            param: b.param,
            omega,
            m: a.period,
            tol: s.tol,
            settle_tol: s.settle_tol,
        };
        let f = (mu - a.mu) / (c.mu - a.mu);
        let chord = [0, 1].map(|i| a.x[i] + f * (c.x[i] - a.x[i]));
        // near a fold two orbits are close: start from the stable end too
        let stable_end = if a.stable() { a.x } else { c.x };
        for x in [chord, stable_end] {
            if let Ok(Some((lin, _))) =
                problem.correct([x[0], x[1], mu], [0.0, 0.0, 1.0], &mut work)
                && let Ok(p) = problem.measured(&lin, &mut work)
                && (p.stable() || !stable_only)
            {
                out.push(p);
                break;
            }
        }
    }
    out
}
