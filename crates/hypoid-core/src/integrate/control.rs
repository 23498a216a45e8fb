//! Step-size control of the Dormand–Prince stepper: the elementary
//! controller of Hairer's `dopri5` and scipy's `rk.py`, as a small type.

/// Fraction of the optimal step taken, against rejections.
const SAFETY: f64 = 0.9;
/// The local error is O(h⁵): the optimal factor is err^(−1/5).
const EXPONENT: f64 = -0.2;
/// Bounds of one change of the step.
const MIN_FACTOR: f64 = 0.2;
const MAX_FACTOR: f64 = 5.0;
/// Below this error norm the step grows by the largest factor (and
/// `powf` of a vanishing error is avoided).
const TINY_ERROR: f64 = 1e-10;

/// Proposes the next step from each step's error norm (≤ 1: accepted).
#[derive(Clone, Copy, Debug, Default)]
pub struct StepControl {
    /// The last step was rejected: the next accepted one may not grow, or
    /// the controller would oscillate between too large and rejected.
    after_rejection: bool,
}

impl StepControl {
    fn factor(err: f64) -> f64 {
        if err <= TINY_ERROR {
            return MAX_FACTOR;
        }
        (SAFETY * err.powf(EXPONENT)).clamp(MIN_FACTOR, MAX_FACTOR)
    }

    /// The step after an accepted step of size `h` with error norm `err`.
    pub fn accepted(&mut self, h: f64, err: f64) -> f64 {
        let mut f = Self::factor(err);
        if self.after_rejection {
            f = f.min(1.0);
        }
        self.after_rejection = false;
        h * f
    }

    /// The step to retry with after a step of size `h` failed with `err` > 1.
    pub fn rejected(&mut self, h: f64, err: f64) -> f64 {
        self.after_rejection = true;
        h * Self::factor(err).min(1.0)
    }

    /// After a non-finite step: a fifth of it.
    pub fn blew_up(&mut self, h: f64) -> f64 {
        self.after_rejection = true;
        h * MIN_FACTOR
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_growth_straight_after_a_rejection() {
        let mut c = StepControl::default();
        assert_eq!(c.accepted(1.0, 0.0), MAX_FACTOR);
        // err = 2: shrink by 0.9·2^(−1/5)
        let h = c.rejected(1.0, 2.0);
        assert!((h - 0.9 * 2f64.powf(-0.2)).abs() < 1e-15, "{h}");
        // a tiny error right after would allow ×5; it may not grow
        assert_eq!(c.accepted(h, 1e-12), h);
        // and growth returns on the next step
        assert_eq!(c.accepted(h, 1e-12), h * MAX_FACTOR);
        // the optimal factor for an error of 1/32 is 2 (the error is O(h⁵))
        assert!((c.accepted(1.0, 1.0 / 32.0) - 0.9 * 2.0).abs() < 1e-12);
        assert_eq!(c.blew_up(1.0), MIN_FACTOR);
    }
}
