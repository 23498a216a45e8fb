//! Codimension-2 points on a boundary curve, found between two neighbouring
//! corrected points by a test function that changes sign there and located
//! on the curve itself (Illinois on the arclength, each trial corrected):
//! - a turn: the curve's tangent reverses in μ, dμ/ds = 0; on a fold curve
//!   with dω/ds = 0 as well it is a cusp, where a fold pair is born;
//! - fold_grazing / pd_grazing: on a fold or period-doubling curve the
//!   orbit's lowest p reaches a contact surface; on a grazing curve the
//!   fold or period-doubling test function vanishes.

use super::bracket::Bracket;
use super::events::Event;
use super::two::{Corrected, System, null4};
use crate::integrate::Work;
use crate::linalg::Mat2Ops;
use crate::model::Gear;
use serde::{Deserialize, Serialize};

/// A cusp's tangent has no more than this of its unit length in ω (the
/// fold curve's projection onto the (ω, μ) plane stops there).
const CUSP_OMEGA: f64 = 0.1;
const MAX_TRIALS: usize = 40;
/// Located once a trial moves (ω, μ) by less than this.
const TOL: f64 = 1e-10;

/// The kind of a codimension-2 point of a boundary curve.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, strum::VariantArray)]
#[serde(rename_all = "snake_case")]
pub enum Codim2 {
    /// Two fold curves meet with a common tangent: a fold pair is born.
    Cusp,
    /// The curve turns back in μ (not a cusp): a pair of its events is
    /// born or dies on the ω-branches there.
    Turn,
    /// A fold curve meets a grazing curve.
    FoldGrazing,
    /// A period-doubling curve meets a grazing curve.
    PdGrazing,
}

/// A located codimension-2 point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Codim2Point {
    pub kind: Codim2,
    pub omega: f64,
    pub mu: f64,
    /// The multiplier on the unit circle there (none at a grazing turn).
    pub multiplier: Option<(f64, f64)>,
    pub p_min: f64,
    /// On a grazing curve, the grazing orbit's stability on either side
    /// (in the curve's order); elsewhere the orbit is neutral: `None`.
    pub stable_before: Option<bool>,
    pub stable_after: Option<bool>,
}

/// A corrected curve point with its oriented unit tangent.
pub(super) struct Node {
    pub(super) c: Corrected,
    pub(super) t: [f64; 4],
}

impl Node {
    pub(super) fn z(&self) -> [f64; 4] {
        self.c.z()
    }

    fn stable(&self) -> bool {
        // a grazing point's other multiplier is its largest modulus
        self.c.point.other_multiplier < 1.0
    }
}

/// The tangent at `c`, oriented along `t`.
pub(super) fn tangent(c: &Corrected, t: [f64; 4]) -> [f64; 4] {
    let tn = null4(&c.j);
    let dot: f64 = (0..4).map(|i| tn[i] * t[i]).sum();
    if dot < 0.0 { tn.map(|x| -x) } else { tn }
}

/// The surface nearest the orbit's lowest p.
fn surface(sys: &System, c: &Corrected) -> f64 {
    let mut p = sys.params.clone();
    p.set(sys.param, c.point.mu);
    let d = Gear::new(&p, c.point.omega).d;
    let pm = c.point.p_min;
    if (pm - d).abs() < (pm + d).abs() {
        d
    } else {
        -d
    }
}

/// The test functions of `sys`'s curve, each with the kind it locates.
fn tests(sys: &System, a: &Node) -> Vec<(Codim2, Test)> {
    let mut out = vec![(Codim2::Turn, Test::Turn)];
    match sys.kind {
        Event::Fold => out.push((Codim2::FoldGrazing, Test::Graze(surface(sys, &a.c)))),
        Event::PeriodDoubling => out.push((Codim2::PdGrazing, Test::Graze(surface(sys, &a.c)))),
        Event::Grazing => {
            out.push((Codim2::FoldGrazing, Test::Fold));
            out.push((Codim2::PdGrazing, Test::Pd));
        }
        _ => {}
    }
    out
}

#[derive(Clone, Copy)]
enum Test {
    Turn,
    Graze(f64),
    Fold,
    Pd,
}

impl Test {
    fn value(self, c: &Corrected, t: [f64; 4]) -> f64 {
        let (tr, det) = (c.phi.trace(), c.phi.det());
        match self {
            Test::Turn => tangent(c, t)[3],
            Test::Graze(s) => c.point.p_min - s,
            Test::Fold => 1.0 - tr + det,
            Test::Pd => 1.0 + tr + det,
        }
    }
}

/// The codimension-2 points between neighbouring nodes `a` and `b`.
pub(super) fn between(sys: &System, a: &Node, b: &Node, work: &mut Work) -> Vec<Codim2Point> {
    let mut out = Vec::new();
    for (kind, test) in tests(sys, a) {
        let (fa, fb) = (test.value(&a.c, a.t), test.value(&b.c, a.t));
        // (a NaN is no sign change)
        if (fa * fb).partial_cmp(&0.0) != Some(std::cmp::Ordering::Less) {
            continue;
        }
        let Some(c) = locate(sys, test, a, b, (fa, fb), work) else {
            continue;
        };
        let t = tangent(&c, a.t);
        let kind = match (kind, sys.kind) {
            (Codim2::Turn, Event::Fold) if t[2].abs() < CUSP_OMEGA => Codim2::Cusp,
            (k, _) => k,
        };
        let multiplier = match (kind, sys.kind) {
            (Codim2::PdGrazing, _) | (_, Event::PeriodDoubling) => Some((-1.0, 0.0)),
            (Codim2::FoldGrazing, _) | (_, Event::Fold) => Some((1.0, 0.0)),
            _ => None,
        };
        let grazing = sys.kind == Event::Grazing;
        out.push(Codim2Point {
            kind,
            omega: c.point.omega,
            mu: c.point.mu,
            multiplier,
            p_min: c.point.p_min,
            stable_before: grazing.then(|| a.stable()),
            stable_after: grazing.then(|| b.stable()),
        });
    }
    out
}

/// The point between `a` and `b` where `test` vanishes (its values there
/// `fa`, `fb`), corrected onto the curve.
fn locate(
    sys: &System,
    test: Test,
    a: &Node,
    b: &Node,
    (fa, fb): (f64, f64),
    work: &mut Work,
) -> Option<Corrected> {
    let (za, zb) = (a.z(), b.z());
    let sb: f64 = (0..4).map(|i| a.t[i] * (zb[i] - za[i])).sum();
    let mut bracket = Bracket::new((0.0, fa), (sb, fb));
    let (mut best, mut last) = (None, [f64::NAN; 2]);
    for _ in 0..MAX_TRIALS {
        let Some(s) = bracket.trial() else {
            break;
        };
        let pred = [0, 1, 2, 3].map(|i| za[i] + s * a.t[i]);
        let Ok(Some(c)) = sys.correct(pred, a.t, work) else {
            break;
        };
        let f = test.value(&c, a.t);
        let at = [c.point.omega, c.point.mu];
        let moved = (at[0] - last[0]).abs().max((at[1] - last[1]).abs());
        last = at;
        best = Some(c);
        if moved < TOL || f == 0.0 {
            break;
        }
        bracket.narrow(s, f);
    }
    best
}

/// Whether a curve that failed at `a` ended at a codimension-2 point: a
/// fold or period-doubling curve at a contact surface, a grazing curve at a
/// fold or period doubling (within `NEAR`); that point if so.
pub(super) fn at_end(sys: &System, a: &Node) -> Option<Codim2Point> {
    const NEAR: f64 = 1e-4;
    let (kind, multiplier) = match sys.kind {
        Event::Fold => (Codim2::FoldGrazing, (1.0, 0.0)),
        Event::PeriodDoubling => (Codim2::PdGrazing, (-1.0, 0.0)),
        _ => {
            let near = |t: Test| t.value(&a.c, a.t).abs() < NEAR;
            return [
                (Codim2::FoldGrazing, Test::Fold, 1.0),
                (Codim2::PdGrazing, Test::Pd, -1.0),
            ]
            .into_iter()
            .find(|(_, t, _)| near(*t))
            .map(|(kind, _, m)| Codim2Point {
                kind,
                omega: a.c.point.omega,
                mu: a.c.point.mu,
                multiplier: Some((m, 0.0)),
                p_min: a.c.point.p_min,
                stable_before: Some(a.stable()),
                stable_after: None,
            });
        }
    };
    (Test::Graze(surface(sys, &a.c)).value(&a.c, a.t).abs() < NEAR).then_some(Codim2Point {
        kind,
        omega: a.c.point.omega,
        mu: a.c.point.mu,
        multiplier: Some(multiplier),
        p_min: a.c.point.p_min,
        stable_before: None,
        stable_after: None,
    })
}
