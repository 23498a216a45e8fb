//! Has the stroboscopic map x(kT) settled, and with which period m?
//!
//! Pitfalls measured on this model shape the test:
//! - complex Floquet multipliers make x(kT) − x((k−3)T) small before the
//!   one-period difference is, so m > 1 is reported only when the one-period
//!   difference is clearly larger than the tolerance;
//! - near folds the contraction rate approaches 1, and a difference understates
//!   the remaining error by 1/(1 − rate): the rate is estimated from successive
//!   differences and the estimate corrected by it.

use std::collections::VecDeque;

/// Largest period m looked for.
pub const MAX_M: usize = 8;
/// How much larger than the tolerance the one-period difference must be
/// before a longer period is believed.
const CLEARLY_NOT_PERIOD_ONE: f64 = 100.0;
/// How close a divisor period must repeat, relative to the tolerance.
const DIVISOR_SLACK: f64 = 10.0;
/// Rates above this are treated as this: the correction stays finite near a fold.
const MAX_RATE: f64 = 0.999;

/// The recent stroboscopic states.
#[derive(Clone, Debug, Default)]
pub struct Strobe {
    states: VecDeque<[f64; 2]>,
}

pub(crate) fn dist(a: &[f64; 2], b: &[f64; 2]) -> f64 {
    // relative to the size of the motion, absolute near zero
    let scale = 1.0f64.max(a[0].abs()).max(a[1].abs());
    (a[0] - b[0]).abs().max((a[1] - b[1]).abs()) / scale
}

impl Strobe {
    pub fn push(&mut self, x: [f64; 2]) {
        if self.states.len() == 3 * MAX_M + 1 {
            self.states.pop_front();
        }
        self.states.push_back(x);
    }

    /// ||x_k − x_{k−m}|| for the newest k, `back` m-steps ago (0 = newest).
    fn diff(&self, m: usize, back: usize) -> Option<f64> {
        let n = self.states.len();
        let k = n.checked_sub(1 + back * m)?;
        let j = k.checked_sub(m)?;
        Some(dist(&self.states[k], &self.states[j]))
    }

    /// The smallest period m whose map has converged to within `tol`, with the
    /// difference corrected for the estimated contraction rate.
    pub fn converged(&self, tol: f64) -> Option<usize> {
        let d1 = self.diff(1, 0)?;
        for m in 1..=MAX_M {
            if m > 1 && d1 < CLEARLY_NOT_PERIOD_ONE * tol {
                return None;
            }
            let (Some(a), Some(b), Some(c)) = (self.diff(m, 0), self.diff(m, 1), self.diff(m, 2))
            else {
                return None;
            };
            // Two successive ratios: one can be small by accident when the
            // differences rotate (complex multipliers).
            let rate = if b > 0.0 && c > 0.0 {
                (a / b).max(b / c).min(MAX_RATE)
            } else {
                0.0
            };
            if a / (1.0 - rate) <= tol {
                return Some(self.least_divisor_period(m, tol));
            }
        }
        None
    }

    /// A converged m-periodic state may repeat after a divisor of m already: a
    /// rotating approach (complex multipliers of the m-map) can defeat the rate
    /// estimate for the true period while a multiple of it passes.
    fn least_divisor_period(&self, m: usize, tol: f64) -> usize {
        (1..m)
            .filter(|d| m.is_multiple_of(*d))
            .find(|&d| self.diff(d, 0).is_some_and(|x| x <= DIVISOR_SLACK * tol))
            .unwrap_or(m)
    }

    /// The period the newest states come closest to repeating with, long
    /// before they have converged: a guess for Newton on the m-period map.
    pub fn likely_period(&self) -> usize {
        let d: Vec<(usize, f64)> = (1..=MAX_M)
            .filter_map(|m| Some((m, self.diff(m, 0)?)))
            .collect();
        let best = d.iter().map(|x| x.1).fold(f64::INFINITY, f64::min);
        d.iter().find(|x| x.1 <= 2.0 * best).map_or(1, |x| x.0)
    }

    /// The period seen in the newest states without the rate correction, for
    /// a fixed settling length that was not chosen by convergence.
    pub fn apparent_period(&self, tol: f64) -> Option<usize> {
        let d1 = self.diff(1, 0)?;
        if d1 <= tol {
            return Some(1);
        }
        if d1 < CLEARLY_NOT_PERIOD_ONE * tol {
            return None;
        }
        (2..=MAX_M).find(|&m| self.diff(m, 0).is_some_and(|d| d <= tol))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn geometric_convergence_is_judged_by_the_remaining_error() {
        // x_k = 0.95^k: each difference is 0.05·0.95^k, but the distance to
        // the limit is 20 times that.
        let mut s = Strobe::default();
        let mut k = 0;
        loop {
            s.push([0.95f64.powi(k), 0.0]);
            if s.converged(1e-6).is_some() {
                break;
            }
            k += 1;
        }
        let remaining = 0.95f64.powi(k);
        assert!(remaining <= 1.05e-6, "stopped with {remaining} left");
        assert!(remaining > 0.5e-6, "kept going too long: {remaining}");
    }

    #[test]
    fn finds_period_two_and_not_a_false_period_three() {
        let mut s = Strobe::default();
        for k in 0..30 {
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            s.push([1.0 + 0.3 * sign, 0.2 * sign]);
        }
        assert_eq!(s.converged(1e-8), Some(2));
        assert_eq!(s.apparent_period(1e-8), Some(2));
        // A decaying rotation by 120°: the three-step difference is small
        // while the one-step difference is not yet clearly large.
        let mut s = Strobe::default();
        for k in 0..30 {
            let a = 1e-7 * 0.99f64.powi(k);
            let ang = f64::from(k) * 2.0 * std::f64::consts::PI / 3.0;
            s.push([a * ang.cos(), a * ang.sin()]);
        }
        assert_eq!(s.converged(1e-8), None);
    }

    #[test]
    fn a_period_two_orbit_approached_by_rotation_is_reported_as_period_two() {
        // x(kT) alternates between two points; the error of the two-period map
        // rotates by 120° and shrinks by 0.9 each time, so the six-period
        // difference falls first.
        let mut s = Strobe::default();
        let mut found = None;
        for k in 0..400 {
            let j = f64::from(k / 2);
            let e = 1e-5 * 0.9f64.powf(j);
            let ang = j * 2.0 * std::f64::consts::PI / 3.0;
            let c = if k % 2 == 0 { [1.0, 0.5] } else { [-1.0, -0.5] };
            s.push([c[0] + e * ang.cos(), c[1] + e * ang.sin()]);
            found = s.converged(1e-8);
            if found.is_some() {
                break;
            }
        }
        assert_eq!(found, Some(2));
    }

    #[test]
    fn likely_period_guesses_a_slowly_settling_cycle() {
        // period 2 with an error of 1e-2 that shrinks slowly (rate 0.95)
        let mut s = Strobe::default();
        for k in 0..20 {
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            let e = 1e-2 * 0.95f64.powi(k);
            s.push([1.0 + 0.5 * sign + e, 0.3 * sign]);
        }
        assert_eq!(s.converged(1e-8), None);
        assert_eq!(s.likely_period(), 2);
    }
}
