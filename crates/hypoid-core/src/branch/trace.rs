//! Tracing one boundary curve both ways from its seed: the predictor and
//! step control around [`System::correct`], the curve's ends landed on the
//! range's edges, and its codimension-2 points located on the way.

use super::codim2::{self, Codim2Point, Node};
use super::two::{Boundary, BoundaryPoint, BoundaryStart, Corrected, System, null4};
use super::{ContinuationSettings, End};
use crate::integrate::Work;
use crate::model::{Gear, Params};

/// One way along a curve from its seed.
struct Half {
    points: Vec<BoundaryPoint>,
    codim2: Vec<Codim2Point>,
    end: End,
}

/// The ω where the curve crosses each of `marks` of μ (the curves already
/// traced through a seed's μ, so that the seed is not traced twice).
pub(super) type Crossings = Vec<(f64, f64)>;

/// Where the segment from `a` to `b` crosses coordinate `k` = `bound`,
/// corrected there with that coordinate fixed.
fn land(
    sys: &System,
    a: &Node,
    b: &Corrected,
    (k, bound): (usize, f64),
    work: &mut Work,
) -> Option<Corrected> {
    let (za, zb) = (a.z(), b.z());
    let theta = (bound - za[k]) / (zb[k] - za[k]);
    if !theta.is_finite() {
        return None;
    }
    let mut pred = [0, 1, 2, 3].map(|i| za[i] + theta * (zb[i] - za[i]));
    pred[k] = bound;
    let mut e = [0.0; 4];
    e[k] = 1.0;
    sys.correct(pred, e, work).ok().flatten()
}

/// The range edge `c` has left: the coordinate (ω 2, μ 3) and its bound.
fn outside(c: &BoundaryPoint, (lo, hi): (f64, f64), omega: (f64, f64)) -> Option<(usize, f64)> {
    let edge = |x: f64, (l, h): (f64, f64)| (x < l).then_some(l).or((x > h).then_some(h));
    edge(c.mu, (lo, hi))
        .map(|b| (3, b))
        .or_else(|| edge(c.omega, omega).map(|b| (2, b)))
}

/// Traces from `first` with the tangent's μ component along `dir`.
#[allow(clippy::too_many_arguments)]
fn half(
    sys: &System,
    first: &Corrected,
    dir: f64,
    omega: (f64, f64),
    marks: &[f64],
    crossings: &mut Crossings,
    work: &mut Work,
    cancel: &dyn Fn() -> bool,
) -> Half {
    let s = sys.s;
    let mut t = null4(&first.j);
    if t[3] * dir < 0.0 {
        t = t.map(|c| -c);
    }
    let mut a = Node { c: *first, t };
    let mut out = Half {
        points: vec![first.point],
        codim2: Vec::new(),
        end: End::Range,
    };
    let mut h = s.initial_step;
    let range = (s.from.min(s.to), s.from.max(s.to));
    loop {
        if out.points.len() >= s.max_points {
            out.end = End::MaxPoints;
            break;
        }
        if cancel() {
            out.end = End::Cancelled;
            break;
        }
        if s.spent(work) {
            out.end = End::Budget;
            break;
        }
        let za = a.z();
        let pred = [0, 1, 2, 3].map(|i| za[i] + h * a.t[i]);
        let Ok(next) = sys.correct(pred, a.t, work) else {
            out.end = End::Diverged;
            break;
        };
        let mut done = false;
        let next = match next {
            Some(c) => match outside(&c.point, range, omega) {
                // the curve's end on the edge, or a shorter step to it
                Some((k, bound)) if (a.z()[k] - bound).abs() < 1e-12 => break,
                Some(edge) => land(sys, &a, &c, edge, work).inspect(|_| done = true),
                None => Some(c),
            },
            None => None,
        };
        let Some(c) = next else {
            h *= 0.5;
            if h < s.min_step {
                out.end = End::NewtonFailed;
                break;
            }
            continue;
        };
        let b = Node {
            t: codim2::tangent(&c, a.t),
            c,
        };
        out.codim2.extend(codim2::between(sys, &a, &b, work));
        let (ma, mb) = (a.c.point.mu, b.c.point.mu);
        for &m in marks.iter().filter(|&&m| (ma - m) * (mb - m) < 0.0) {
            if let Some(x) = land(sys, &a, &b.c, (3, m), work) {
                crossings.push((m, x.point.omega));
            }
        }
        out.points.push(b.c.point);
        let back = (0..4)
            .map(|i| (b.z()[i] - first.z()[i]).powi(2))
            .sum::<f64>()
            .sqrt();
        a = b;
        if done {
            break;
        }
        if out.points.len() > 3 && back < h {
            out.end = End::Closed;
            break;
        }
        h = (h * 1.5).min(s.max_step);
    }
    if matches!(out.end, End::NewtonFailed | End::Diverged)
        && let Some(p) = codim2::at_end(sys, &a)
    {
        out.codim2.push(p);
        out.end = End::Codim2;
    }
    out
}

/// Continues the event `start.kind` found on an ω-branch at the orbit
/// (x, ω) of period m, at μ = the value of `start.param` in `params`, both
/// ways through μ from `s.from` to `s.to` (and ω within `omega`): the
/// curve's points run from its end towards `s.from` to its end towards
/// `s.to`.
pub fn boundary(
    params: &Params,
    start: BoundaryStart,
    omega: (f64, f64),
    s: &ContinuationSettings,
    work: &mut Work,
    cancel: &dyn Fn() -> bool,
) -> Boundary {
    boundary_marked(params, start, omega, s, &[], work, cancel).0
}

/// [`boundary`], with the ω where the curve crosses each of `marks`.
pub(super) fn boundary_marked(
    params: &Params,
    start: BoundaryStart,
    omega: (f64, f64),
    s: &ContinuationSettings,
    marks: &[f64],
    work: &mut Work,
    cancel: &dyn Fn() -> bool,
) -> (Boundary, Crossings) {
    let BoundaryStart { param, kind, orbit } = start;
    let (x, w, m) = (orbit.x, orbit.mu, orbit.m);
    let mu0 = params.get(param);
    let failed = |end| Boundary {
        kind,
        param,
        period: m,
        located: w,
        seed: mu0,
        points: Vec::new(),
        codim2: Vec::new(),
        begin: end,
        end,
    };
    // the grazing's surface: the one nearest the orbit's lowest p
    let d = Gear::new(params, w).d;
    let sys0 = System {
        params,
        param,
        m,
        kind,
        surface: 0.0,
        s,
    };
    let surface = match sys0.value(&[x[0], x[1], w, mu0], work) {
        Ok(v) if (v.p_min - d).abs() < (v.p_min + d).abs() => d,
        Ok(_) => -d,
        Err(_) => return (failed(End::Diverged), Vec::new()),
    };
    let sys = System { surface, ..sys0 };
    let first = match sys.correct([x[0], x[1], w, mu0], [0.0, 0.0, 0.0, 1.0], work) {
        Ok(Some(r)) => r,
        Ok(None) => return (failed(End::NewtonFailed), Vec::new()),
        Err(_) => return (failed(End::Diverged), Vec::new()),
    };
    let mut crossings = vec![(mu0, first.point.omega)];
    let dir = if s.to < s.from { -1.0 } else { 1.0 };
    let fwd = half(
        &sys,
        &first,
        dir,
        omega,
        marks,
        &mut crossings,
        work,
        cancel,
    );
    // the two halves share the cap on points
    let rest = (s.max_points + 1).saturating_sub(fwd.points.len());
    let back = if rest >= 2 && fwd.end != End::Closed && !(cancel() || s.spent(work)) {
        let capped = ContinuationSettings {
            max_points: rest,
            ..*s
        };
        let sys = System { s: &capped, ..sys };
        half(
            &sys,
            &first,
            -dir,
            omega,
            marks,
            &mut crossings,
            work,
            cancel,
        )
    } else {
        Half {
            points: vec![first.point],
            codim2: Vec::new(),
            end: fwd.end,
        }
    };
    let mut points: Vec<BoundaryPoint> = back.points.iter().rev().copied().collect();
    points.extend(fwd.points.iter().skip(1).copied());
    // the backward half's points in the curve's order: before and after swap
    let mut codim2: Vec<Codim2Point> = back
        .codim2
        .iter()
        .rev()
        .map(|p| Codim2Point {
            stable_before: p.stable_after,
            stable_after: p.stable_before,
            ..*p
        })
        .collect();
    codim2.extend(fwd.codim2.iter().copied());
    let curve = Boundary {
        points,
        codim2,
        begin: back.end,
        end: fwd.end,
        ..failed(End::Range)
    };
    (curve, crossings)
}
