//! sin ωt and cos ωt for the stage times of one step from a single libm call.
//!
//! `sin_cos` was half of all instructions of a sweep (perf). Within a step the
//! stage times lie close to the step's start t0, so sin/cos of ω(t − t0) is a
//! short Taylor series, and angle addition gives the phase at t.

use crate::model::Phase;
use std::cell::Cell;

/// Beyond this |ω(t − t0)| the series is not used (its error there is ~1e-17).
const SERIES_LIMIT: f64 = 0.5;

pub struct Clock {
    omega: f64,
    anchor: Cell<(f64, f64, f64)>,
}

impl Clock {
    pub fn new(omega: f64) -> Clock {
        Clock {
            omega,
            anchor: Cell::new((0.0, 0.0, 1.0)),
        }
    }

    /// Sets the reference time, at the start of each step.
    #[inline(always)]
    pub fn anchor(&self, t0: f64) {
        let (s, c) = (self.omega * t0).sin_cos();
        self.anchor.set((t0, s, c));
    }

    #[inline(always)]
    pub fn phase(&self, t: f64) -> Phase {
        let (t0, s0, c0) = self.anchor.get();
        let x = self.omega * (t - t0);
        if x.abs() > SERIES_LIMIT {
            let (sin, cos) = (self.omega * t).sin_cos();
            return Phase { sin, cos };
        }
        let x2 = x * x;
        // Horner forms with reciprocal factorial ratios (multiplications only)
        let sx = x
            * (1.0
                - x2 * (1.0 / 6.0)
                    * (1.0
                        - x2 * (1.0 / 20.0)
                            * (1.0
                                - x2 * (1.0 / 42.0)
                                    * (1.0
                                        - x2 * (1.0 / 72.0)
                                            * (1.0
                                                - x2 * (1.0 / 110.0)
                                                    * (1.0 - x2 * (1.0 / 156.0)))))));
        let cx = 1.0
            - x2 * 0.5
                * (1.0
                    - x2 * (1.0 / 12.0)
                        * (1.0
                            - x2 * (1.0 / 30.0)
                                * (1.0
                                    - x2 * (1.0 / 56.0)
                                        * (1.0
                                            - x2 * (1.0 / 90.0)
                                                * (1.0
                                                    - x2 * (1.0 / 132.0)
                                                        * (1.0 - x2 * (1.0 / 182.0)))))));
        Phase {
            sin: s0 * cx + c0 * sx,
            cos: c0 * cx - s0 * sx,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agrees_with_libm_near_and_far_from_the_anchor() {
        let clock = Clock::new(1.7);
        clock.anchor(3.2);
        for dt in [0.0, 1e-9, 0.01, 0.1, 0.29, 0.3, -0.2, 1.0, 5.0] {
            let t = 3.2 + dt;
            let ph = clock.phase(t);
            let (s, c) = (1.7 * t).sin_cos();
            let err = (ph.sin - s).abs().max((ph.cos - c).abs());
            assert!(err < 1e-15, "dt = {dt}: {err:e}");
        }
    }
}
