//! Events between neighbouring points of a branch, from test functions that
//! change sign there, located by linear interpolation of the test function:
//! - fold: a real multiplier through +1, det(Φ − I) changes sign;
//! - period doubling: a real multiplier through −1, det(Φ + I) changes sign;
//! - Neimark–Sacker: a complex pair through |μ| = 1, det Φ − 1 changes sign
//!   while the pair is complex (never here: damping keeps det Φ < 1);
//! - grazing: the orbit's lowest p crosses a contact surface, so the impact
//!   class and the contact sequence change.

use super::BranchPoint;
use crate::linalg::{Mat2, Mat2Ops};
use crate::sweep::{Floquet, Impact};
use serde::{Deserialize, Serialize};

/// What happens on a branch between two of its points.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, strum::VariantArray)]
#[serde(rename_all = "snake_case")]
pub enum Event {
    Fold,
    PeriodDoubling,
    NeimarkSacker,
    Grazing,
    /// A branch of period 2m meets the branch of period m it doubled from.
    BranchPoint,
    /// The branch's last point.
    End,
}

/// An event, where the parameter has it, and the index of the branch point
/// after it (of the point itself for a branch point, which is a point of
/// the branch).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventAt {
    pub event: Event,
    pub mu: f64,
    pub index: usize,
    /// The orbit at the event, corrected onto the branch at `mu` and
    /// measured there; `None` only where no correction converged (then
    /// `mu` is the linear estimate).
    pub point: Option<BranchPoint>,
}

impl Event {
    /// The multiplier of `f` that crosses the unit circle at this event, as
    /// (re, im): the one nearest +1 at a fold or a branch point, nearest −1
    /// at a period doubling, the one of positive imaginary part at a
    /// Neimark–Sacker point; at a grazing (no multiplier crosses: the map
    /// is not smooth there) and an end, the largest in modulus.
    pub fn crossing(self, f: &Floquet) -> (f64, f64) {
        let [a, b] = f.multipliers;
        let nearest = |to: f64| {
            if (a.0 - to).hypot(a.1) <= (b.0 - to).hypot(b.1) {
                a
            } else {
                b
            }
        };
        match self {
            Event::Fold | Event::BranchPoint => nearest(1.0),
            Event::PeriodDoubling => nearest(-1.0),
            Event::NeimarkSacker => {
                if a.1 >= b.1 {
                    a
                } else {
                    b
                }
            }
            Event::Grazing | Event::End => {
                if a.0.hypot(a.1) >= b.0.hypot(b.1) {
                    a
                } else {
                    b
                }
            }
        }
    }
}

/// The test functions of a point's period map: fold, period doubling,
/// Neimark–Sacker (`None` while the multipliers are real).
fn tests(phi: Mat2) -> (f64, f64, Option<f64>) {
    let (tr, det) = (phi.trace(), phi.det());
    let complex = tr * tr < 4.0 * det;
    (1.0 - tr + det, 1.0 + tr + det, complex.then_some(det - 1.0))
}

/// Where a function of μ that is `fa` at `a` and `fb` at `b` crosses zero.
fn cross(a: f64, fa: f64, b: f64, fb: f64) -> f64 {
    a + (b - a) * fa / (fa - fb)
}

/// The surface between two impact classes: p_min = d or p_min = −d.
fn surface(a: Impact, b: Impact, d: f64) -> f64 {
    if matches!((a, b), (Impact::None, _) | (_, Impact::None)) && d > 0.0 {
        d
    } else {
        -d
    }
}

/// The value of one event's test function: of the period map's monodromy,
/// or for a grazing of the orbit's lowest p (between the classes it
/// separates, from `surfaces`).
pub(crate) fn test_value(
    event: Event,
    phi: Mat2,
    p_min: f64,
    surfaces: Option<f64>,
) -> Option<f64> {
    let (fold, pd, ns) = tests(phi);
    match event {
        Event::Fold => Some(fold),
        Event::PeriodDoubling => Some(pd),
        Event::NeimarkSacker => ns,
        // the surface nearest to p_min
        Event::Grazing => surfaces.map(|d| {
            let s = if (p_min - d).abs() < (p_min + d).abs() {
                d
            } else {
                -d
            };
            p_min - s
        }),
        Event::BranchPoint | Event::End => None,
    }
}

/// The events between `a` and `b` (the monodromies of their period maps).
/// `surfaces`: the contact surfaces' half-spacing d, or `None` where the
/// law does not switch (the linear model), so that no grazing is reported.
pub(crate) fn between(
    a: (&BranchPoint, Mat2),
    b: (&BranchPoint, Mat2),
    surfaces: Option<f64>,
) -> Vec<(Event, f64)> {
    let ((pa, phia), (pb, phib)) = (a, b);
    let (fa, pda, nsa) = tests(phia);
    let (fb, pdb, nsb) = tests(phib);
    let mut out = Vec::new();
    let at = |ta: f64, tb: f64| cross(pa.mu, ta, pb.mu, tb);
    if fa * fb < 0.0 {
        out.push((Event::Fold, at(fa, fb)));
    }
    if pda * pdb < 0.0 {
        out.push((Event::PeriodDoubling, at(pda, pdb)));
    }
    if let (Some(x), Some(y)) = (nsa, nsb)
        && x * y < 0.0
    {
        out.push((Event::NeimarkSacker, at(x, y)));
    }
    if let Some(d) = surfaces
        && pa.impact != pb.impact
    {
        let s = surface(pa.impact, pb.impact, d);
        out.push((
            Event::Grazing,
            at(pa.metrics.p_min - s, pb.metrics.p_min - s),
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn test_functions_vanish_at_their_multipliers() {
        // diagonal maps with multipliers (1, 0.5), (−1, 0.5) and a rotation
        // of modulus 1
        let (f, _, _) = tests([[1.0, 0.0], [0.0, 0.5]]);
        let (_, pd, _) = tests([[-1.0, 0.0], [0.0, 0.5]]);
        let (c, s) = (0.3f64.cos(), 0.3f64.sin());
        let (_, _, ns) = tests([[c, -s], [s, c]]);
        assert!(f.abs() < 1e-15 && pd.abs() < 1e-15);
        assert!(ns.unwrap().abs() < 1e-15);
        assert_eq!(tests([[0.5, 0.0], [0.0, 0.2]]).2, None);
        assert_eq!(cross(1.0, -1.0, 2.0, 3.0), 1.25);
    }
}
