//! Pseudo-arclength continuation: a tangent predictor, the bordered Newton
//! corrector, and a step that grows where Newton converges at once and
//! shrinks where it struggles or the branch turns. Folds are passed like any
//! other point: the tangent turns back in μ there.

use super::corrector::{Linear, Problem};
use super::events::{Event, EventAt, between};
use super::locate::locate;
use super::{Branch, BranchPoint, ContParam, End};
use crate::integrate::{Tolerances, Work};
use crate::model::Params;
use crate::sweep::measure::Measure;
use crate::sweep::point::march_periods;
use crate::sweep::{Floquet, Impact};
use crate::violation::{Violation, short};

/// The range and the steps of a continuation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContinuationSettings {
    /// The parameter's range.
    pub from: f64,
    pub to: f64,
    /// Arclength steps in (p, v, μ).
    pub initial_step: f64,
    pub max_step: f64,
    pub min_step: f64,
    pub max_points: usize,
    pub tol: Tolerances,
    pub settle_tol: f64,
    /// Right-hand-side evaluations of the whole run (every branch, and
    /// every boundary curve, shares one count); past it the branch being
    /// traced ends with [`End::Budget`] and no other starts.
    pub max_evals: u64,
}

/// Most points a branch may be given.
pub const MAX_BRANCH_POINTS: usize = 100_000;
/// The largest step must be at least this fraction of the range (and the
/// smallest step): below it a branch cannot get anywhere and its points
/// all coincide.
pub const MIN_STEP_OF_RANGE: f64 = 1e-6;
/// The default total budget: about 15 minutes of work, ten times what the
/// longest runs of the paper's presets take (fig05d's and fig02c's
/// boundaries in rk, under 2e9).
pub const MAX_EVALS: u64 = 20_000_000_000;

impl ContinuationSettings {
    /// The smallest `max_step` these settings accept.
    pub fn least_max_step(&self) -> f64 {
        (MIN_STEP_OF_RANGE * (self.to - self.from).abs()).max(self.min_step)
    }

    /// Every setting out of its bounds, by field: `max_step`, `max_points`,
    /// `rtol`, `max_evals` (the range is the caller's: each command has its
    /// own).
    pub fn validate(&self) -> Result<(), Vec<Violation>> {
        let mut errs = Vec::new();
        let least = self.least_max_step();
        if !(self.max_step.is_finite() && self.max_step >= least) {
            errs.push(Violation::new(
                "max_step",
                format!(
                    "largest step = {}: must be finite and at least {} (a millionth of the range, and no less than the smallest step, {})",
                    short(self.max_step),
                    short(least),
                    short(self.min_step)
                ),
            ));
        }
        if !(2..=MAX_BRANCH_POINTS).contains(&self.max_points) {
            errs.push(Violation::new(
                "max_points",
                format!(
                    "points per branch = {}: must be from 2 to {MAX_BRANCH_POINTS}",
                    self.max_points
                ),
            ));
        }
        errs.extend(crate::sweep::tolerance_violation(self.tol));
        if self.max_evals == 0 {
            errs.push(Violation::new(
                "max_evals",
                "evaluation budget = 0: must be at least 1",
            ));
        }
        crate::violation::result(errs)
    }

    /// Whether `work` has spent the run's budget.
    pub(crate) fn spent(&self, work: &Work) -> bool {
        work.rhs_evals >= self.max_evals
    }
}

impl Default for ContinuationSettings {
    fn default() -> Self {
        ContinuationSettings {
            from: 0.2,
            to: 2.0,
            initial_step: 0.01,
            max_step: 0.5,
            min_step: 1e-6,
            max_points: 5_000,
            tol: Tolerances::default(),
            settle_tol: 1e-8,
            max_evals: MAX_EVALS,
        }
    }
}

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

/// Measures the orbit at a converged u.
pub(crate) fn measured(
    problem: &Problem,
    lin: &Linear,
    work: &mut Work,
) -> Result<BranchPoint, crate::integrate::Failure> {
    let [p, v, mu] = lin.u;
    let gear = problem.param.gear(problem.params, problem.omega, mu);
    let metrics = match lin.metrics {
        Some(m) => m,
        None => {
            let mut meas = Measure::new(&gear, &problem.params_at(mu));
            march_periods(&gear, problem.tol, ([p, v], problem.m), &mut meas, work)?;
            meas.metrics()
        }
    };
    Ok(BranchPoint {
        mu,
        x: [p, v],
        period: problem.m,
        metrics,
        impact: Impact::classify(metrics.p_min, gear.d),
        floquet: Floquet::from_monodromy(lin.phi),
        event: None,
    })
}

/// Continues the orbit through `start` = (x, μ) of period `m`, first
/// toward increasing μ if `direction` > 0, until it leaves the range or
/// another end comes. `cancel` is asked at every point.
#[allow(clippy::too_many_arguments)]
pub fn continue_from(
    params: &Params,
    param: ContParam,
    omega: f64,
    (x, mu, m): ([f64; 2], f64, usize),
    direction: f64,
    s: &ContinuationSettings,
    work: &mut Work,
    cancel: &dyn Fn() -> bool,
) -> Branch {
    let problem = Problem {
        params,
        param,
        omega,
        m,
        tol: s.tol,
        settle_tol: s.settle_tol,
    };
    let mut branch = Branch {
        param,
        points: Vec::new(),
        events: Vec::new(),
        end: End::Range,
    };
    let gear = param.gear(params, omega, mu);
    let surfaces = (!gear.symmetric_without_backlash()).then_some(gear.d);
    // the start, corrected at its own μ
    let first = match problem.correct([x[0], x[1], mu], [0.0, 0.0, 1.0], work) {
        Ok(Some((lin, _))) => lin,
        Ok(None) => {
            return Branch {
                end: End::NewtonFailed,
                ..branch
            };
        }
        Err(_) => {
            return Branch {
                end: End::Diverged,
                ..branch
            };
        }
    };
    let mut t = first.tangent();
    if t[2] * direction < 0.0 {
        t = t.map(|c| -c);
    }
    let Ok(p0) = measured(&problem, &first, work) else {
        return Branch {
            end: End::Diverged,
            ..branch
        };
    };
    branch.points.push(p0);
    let (mut here, mut h) = (first, s.initial_step);
    let mut recent: Vec<f64> = Vec::with_capacity(STALL_POINTS + 1);
    let inside = |mu: f64| mu >= s.from.min(s.to) && mu <= s.from.max(s.to);
    loop {
        if cancel() {
            branch.end = End::Cancelled;
            break;
        }
        if branch.points.len() >= s.max_points {
            branch.end = End::MaxPoints;
            break;
        }
        if s.spent(work) {
            branch.end = End::Budget;
            break;
        }
        let pred = [0, 1, 2].map(|i| here.u[i] + h * t[i]);
        let next = match problem.correct(pred, t, work) {
            Ok(r) => r,
            Err(_) => {
                branch.end = End::Diverged;
                break;
            }
        };
        // the new tangent, oriented along the old one; a sharp turn means
        // the step was too long for the predictor
        let accepted = next.and_then(|(lin, iterations)| {
            let tn = lin.tangent();
            let dot: f64 = (0..3).map(|i| tn[i] * t[i]).sum();
            let tn = if dot < 0.0 { tn.map(|c| -c) } else { tn };
            (dot.abs() >= TURN || h <= s.min_step).then_some((lin, iterations, tn))
        });
        let Some((lin, iterations, tn)) = accepted else {
            h *= SHRINK;
            if h < s.min_step {
                branch.end = End::NewtonFailed;
                break;
            }
            continue;
        };
        // past the range: the last point is the orbit at its end
        let (lin, leaving) = if inside(lin.u[2]) {
            (lin, false)
        } else {
            let bound = if lin.u[2] > s.from.max(s.to) {
                s.from.max(s.to)
            } else {
                s.from.min(s.to)
            };
            let f = (bound - here.u[2]) / (lin.u[2] - here.u[2]);
            let pred = [0, 1, 2].map(|i| here.u[i] + f * (lin.u[i] - here.u[i]));
            match problem.correct([pred[0], pred[1], bound], [0.0, 0.0, 1.0], work) {
                Ok(Some((at_end, _))) => (at_end, true),
                _ => {
                    branch.end = End::Range;
                    break;
                }
            }
        };
        let Ok(mut point) = measured(&problem, &lin, work) else {
            branch.end = End::Diverged;
            break;
        };
        // back on the branch of a shorter period: a branch point, and the end
        if lin.least < problem.m {
            point.event = Some(Event::BranchPoint);
            branch.events.push(EventAt {
                event: Event::BranchPoint,
                mu: lin.u[2],
                index: branch.points.len(),
            });
            branch.points.push(point);
            branch.end = End::Rejoined;
            break;
        }
        // a response growing without bound (toward a parametric resonance
        // of the linear part) is not followed to the cap on points
        if point.metrics.p_max.abs().max(point.metrics.p_min.abs()) > UNBOUNDED {
            branch.end = End::Diverged;
            break;
        }
        let index = branch.points.len();
        let prev = branch.points[index - 1];
        for (event, guess) in between((&prev, here.phi), (&point, lin.phi), surfaces) {
            let mu = locate(&problem, event, (&here, t), &lin, surfaces, guess, work);
            branch.events.push(EventAt { event, mu, index });
            point.event.get_or_insert(event);
        }
        branch.points.push(point);
        if leaving {
            branch.end = End::Range;
            break;
        }
        // back where it started: a closed curve
        let start = &branch.points[0];
        let gap = [
            lin.u[0] - start.x[0],
            lin.u[1] - start.x[1],
            lin.u[2] - start.mu,
        ]
        .iter()
        .fold(0.0f64, |g, c| g.max(c.abs()));
        if index > 10 && gap < 0.5 * h {
            branch.end = End::Closed;
            break;
        }
        // creeping: the last STALL_POINTS steps together shorter than a
        // tenth of the largest step
        recent.push(h);
        if recent.len() > STALL_POINTS {
            recent.remove(0);
            if recent.iter().sum::<f64>() < 0.1 * s.max_step {
                branch.end = End::Stalled;
                break;
            }
        }
        here = lin;
        t = tn;
        h = if iterations <= FAST {
            (h * GROW).min(s.max_step)
        } else if iterations >= SLOW {
            h * SHRINK
        } else {
            h
        };
    }
    if let Some(last) = branch.points.last_mut() {
        last.event.get_or_insert(Event::End);
    }
    branch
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
    let mut work = Work::default();
    let mut out = Vec::new();
    for w in b.points.windows(2) {
        let (a, c) = (&w[0], &w[1]);
        let (lo, hi) = (a.mu.min(c.mu), a.mu.max(c.mu));
        // (a segment across a fold or a stability change counts too: the
        // orbit found there is kept if it is stable)
        if !((a.stable() || c.stable()) && lo <= mu && mu <= hi && lo < hi) {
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
                && let Ok(p) = measured(&problem, &lin, &mut work)
                && p.stable()
            {
                out.push(p);
                break;
            }
        }
    }
    out
}
