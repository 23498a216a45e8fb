//! Higher mesh harmonics (the paper's Eqs. 7–11): λp, λg, e, k1 and k2 as
//! Fourier series in jω. The single-harmonic parameters are j = 1; the
//! lists here hold j = 2, 3, …, each an (amplitude, phase in units of π).
//! The equation evaluates them from the one sin_cos of ωt by angle
//! addition, so a step still takes one sin_cos.

use crate::violation::{self, Violation};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Highest harmonic j.
pub const MAX_HARMONIC: usize = 16;

/// Higher harmonics j = 2 … of each mesh parameter; empty: one harmonic.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Harmonics {
    /// Pinion rotation radius, relative to λpm.
    pub lambda_p: Vec<(f64, f64)>,
    /// Gear rotation radius, relative to λgm.
    pub lambda_g: Vec<(f64, f64)>,
    /// Transmission error, in units of b.
    pub e: Vec<(f64, f64)>,
    /// Drive-side stiffness, relative to k1m.
    pub k1: Vec<(f64, f64)>,
    /// Coast-side stiffness, relative to k2m.
    pub k2: Vec<(f64, f64)>,
}

impl Harmonics {
    pub fn is_empty(&self) -> bool {
        self.series().iter().all(|(_, s)| s.is_empty())
    }

    fn series(&self) -> [(&'static str, &Vec<(f64, f64)>); 5] {
        [
            ("lambda_p", &self.lambda_p),
            ("lambda_g", &self.lambda_g),
            ("e", &self.e),
            ("k1", &self.k1),
            ("k2", &self.k2),
        ]
    }

    /// Finite numbers, at most up to j = [`MAX_HARMONIC`]; `first` gives each
    /// series' j = 1 amplitude, so that a stiffness or a radius (1 plus the
    /// series) stays positive: the amplitudes may sum to less than 1.
    pub fn validate(&self, first: [f64; 5]) -> Result<(), Vec<Violation>> {
        let mut errs = Vec::new();
        for ((name, s), a1) in self.series().into_iter().zip(first) {
            if s.len() > MAX_HARMONIC - 1 {
                errs.push(Violation::new(
                    "harmonics",
                    format!(
                        "harmonics {name}: {} entries, more than j = 2 … {MAX_HARMONIC}",
                        s.len()
                    ),
                ));
            }
            if s.iter().any(|(a, p)| !(a.is_finite() && p.is_finite())) {
                errs.push(Violation::new(
                    "harmonics",
                    format!("harmonics {name}: every amplitude and phase must be a finite number"),
                ));
                continue;
            }
            // (j = 1 alone is the parameter's own bound)
            let sum: f64 = a1.abs() + s.iter().map(|(a, _)| a.abs()).sum::<f64>();
            if name != "e" && !s.is_empty() && sum >= 1.0 {
                errs.push(Violation::new(
                    "harmonics",
                    format!(
                        "harmonics {name}: the amplitudes with j = 1 sum to {}, which can make it ≤ 0 (keep the sum below 1)",
                        violation::short(sum)
                    ),
                ));
            }
        }
        violation::result(errs)
    }
}

/// `a·cos(jωt + φ)` kept as `a·cosφ` and `−a·sinφ`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Term {
    pub c: f64,
    pub s: f64,
}

impl Term {
    pub fn new(amp: f64, phase_pi: f64) -> Term {
        let (s, c) = (phase_pi * PI).sin_cos();
        Term {
            c: amp * c,
            s: -amp * s,
        }
    }

    /// Its value where cos jωt = `cos` and sin jωt = `sin`.
    #[inline(always)]
    pub fn at(self, sin: f64, cos: f64) -> f64 {
        self.c * cos + self.s * sin
    }
}

/// The higher terms of every series, ready for the equation: fixed-size, so
/// that the equation stays `Copy`; `n` is the highest j − 1 of any series.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Higher {
    pub n: usize,
    pub lp: [Term; MAX_HARMONIC - 1],
    pub lg: [Term; MAX_HARMONIC - 1],
    pub e: [Term; MAX_HARMONIC - 1],
    pub k1: [Term; MAX_HARMONIC - 1],
    pub k2: [Term; MAX_HARMONIC - 1],
}

/// The sums of the higher terms at one phase.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Sums {
    pub lp: f64,
    pub lg: f64,
    pub e: f64,
    pub k1: f64,
    pub k2: f64,
}

impl Higher {
    /// `e` is scaled by (jω)², as the forcing −ẽ'' takes it; `k2` is the
    /// coast series the variant keeps (k1's where k2 = k1).
    pub fn new(h: &Harmonics, omega: f64, k2: &[(f64, f64)]) -> Higher {
        let fill = |s: &[(f64, f64)], scale: &dyn Fn(usize) -> f64| {
            let mut out = [Term::default(); MAX_HARMONIC - 1];
            for (i, (a, p)) in s.iter().take(MAX_HARMONIC - 1).enumerate() {
                out[i] = Term::new(a * scale(i + 2), *p);
            }
            out
        };
        let one = |_| 1.0;
        let n = [&h.lambda_p, &h.lambda_g, &h.e, &h.k1, &k2.to_vec()]
            .iter()
            .map(|s| s.len().min(MAX_HARMONIC - 1))
            .max()
            .unwrap_or(0);
        Higher {
            n,
            lp: fill(&h.lambda_p, &one),
            lg: fill(&h.lambda_g, &one),
            e: fill(&h.e, &|j| (j as f64 * omega).powi(2)),
            k1: fill(&h.k1, &one),
            k2: fill(k2, &one),
        }
    }

    /// The sums at sin ωt, cos ωt: cos jωt and sin jωt by angle addition.
    #[inline(always)]
    pub fn sums(&self, s1: f64, c1: f64) -> Sums {
        let mut out = Sums::default();
        let (mut s, mut c) = (s1, c1);
        for i in 0..self.n {
            (s, c) = (s * c1 + c * s1, c * c1 - s * s1);
            out.lp += self.lp[i].at(s, c);
            out.lg += self.lg[i].at(s, c);
            out.e += self.e[i].at(s, c);
            out.k1 += self.k1[i].at(s, c);
            out.k2 += self.k2[i].at(s, c);
        }
        out
    }
}
