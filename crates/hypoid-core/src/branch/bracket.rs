//! The Illinois bracket on the arclength that both event locations use
//! (an event on an ω-branch, a codimension-2 point on a boundary curve):
//! the secant through the two ends, the end kept twice in a row halved so
//! the bracket shrinks from both sides.

/// An arclength interval [lo, hi] whose test values have opposite signs.
pub(super) struct Bracket {
    lo: f64,
    flo: f64,
    hi: f64,
    fhi: f64,
    /// Which end moved last: −1 the low one, 1 the high one.
    side: i8,
}

impl Bracket {
    pub fn new((lo, flo): (f64, f64), (hi, fhi): (f64, f64)) -> Bracket {
        Bracket {
            lo,
            flo,
            hi,
            fhi,
            side: 0,
        }
    }

    /// The next trial: where the secant through the ends crosses zero
    /// (`None` where it is not finite).
    pub fn trial(&self) -> Option<f64> {
        let s = (self.lo * self.fhi - self.hi * self.flo) / (self.fhi - self.flo);
        s.is_finite().then_some(s)
    }

    /// The test value `f` at the trial `s` replaces the end of its sign.
    pub fn narrow(&mut self, s: f64, f: f64) {
        if (f < 0.0) == (self.flo < 0.0) {
            (self.lo, self.flo) = (s, f);
            if self.side == -1 {
                self.fhi *= 0.5;
            }
            self.side = -1;
        } else {
            (self.hi, self.fhi) = (s, f);
            if self.side == 1 {
                self.flo *= 0.5;
            }
            self.side = 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bracket_finds_a_root_of_a_curved_function() {
        // f(s) = s³ − 2 on [0, 2]: the root is the cube root of 2
        let f = |s: f64| s.powi(3) - 2.0;
        let mut b = Bracket::new((0.0, f(0.0)), (2.0, f(2.0)));
        let mut s = 0.0;
        for _ in 0..40 {
            s = b.trial().unwrap();
            b.narrow(s, f(s));
        }
        assert!((s - 2f64.cbrt()).abs() < 1e-12, "{s}");
    }
}
