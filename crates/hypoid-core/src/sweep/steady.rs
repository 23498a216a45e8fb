//! Uniform samples of F and p over a point's measured window, taken by the
//! measurement itself: the order waterfall's input, at no second run.
//!
//! Every period is integrated from t = 0 (see `period.rs`), so sample j of
//! a period sits at t = j·T/n of it and a new period shows as a piece
//! starting before the last one ended.

use crate::integrate::dopri5::Dense;
use crate::spectrum::{Signal, Spectrum, uniform_spectrum};

/// Samples of a point's steady state: `per_period` a mesh period at
/// t = j·T/per_period, over its last whole cycle (m periods for period m)
/// or over the measured window where no period was found.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Steady {
    pub per_period: usize,
    pub f: Vec<f64>,
    pub p: Vec<f64>,
}

impl Steady {
    /// Whole mesh periods held.
    pub fn periods(&self) -> usize {
        self.f.len().checked_div(self.per_period).unwrap_or(0)
    }

    /// The one-sided spectrum of `signal` by order, up to `top`.
    pub fn spectrum(&self, signal: Signal, top: f64) -> Option<Spectrum> {
        let ys = match signal {
            Signal::Force => &self.f,
            Signal::Displacement => &self.p,
        };
        uniform_spectrum(ys, self.per_period, top, signal)
    }

    /// Only the last `periods` mesh periods (a period-m orbit measured over
    /// several cycles keeps one).
    pub(super) fn keep_last(&mut self, periods: usize) {
        let n = periods * self.per_period;
        if self.f.len() > n {
            self.f.drain(..self.f.len() - n);
            self.p.drain(..self.p.len() - n);
        }
    }
}

/// The sampler a [`super::measure::Measure`] carries when asked to.
#[derive(Clone, Debug)]
pub(super) struct Uniform {
    dt: f64,
    /// Index of the next sample within the current period.
    next: usize,
    /// End time of the last piece, to see a new period begin.
    last_end: f64,
    pub steady: Steady,
}

impl Uniform {
    pub fn new(period: f64, per_period: usize) -> Uniform {
        Uniform {
            dt: period / per_period as f64,
            next: 0,
            last_end: 0.0,
            steady: Steady {
                per_period,
                ..Steady::default()
            },
        }
    }

    /// The samples within one piece; `at(th)` is (F, p) on it.
    pub fn piece<const N: usize>(
        &mut self,
        dense: &Dense<N>,
        th_end: f64,
        at: impl Fn(f64) -> (f64, f64),
    ) {
        let end = dense.time(th_end);
        if dense.t0 < 0.5 * self.last_end {
            // (a period ends on the next one's sample 0)
            self.next = 0;
        }
        self.last_end = end;
        let per = self.steady.per_period;
        // half a sample's slack: the period's end is the next one's start
        while self.next < per && (self.next as f64) * self.dt < end - 0.5e-9 * self.dt {
            let th = ((self.next as f64 * self.dt - dense.t0) / dense.h).clamp(0.0, th_end);
            let (f, p) = at(th);
            self.steady.f.push(f);
            self.steady.p.push(p);
            self.next += 1;
        }
    }
}
