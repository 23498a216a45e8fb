//! What a sweep point's steady state is: periodic, chaotic, quasi-periodic,
//! or not settled within its budget, and its Lyapunov exponents.
//!
//! A transient reported as a steady state misleads every reading built on
//! it (jumps, bands, maps), so a point says what it is; readers exclude
//! `Unsettled` points from jumps and bands.

use super::Floquet;
use serde::{Deserialize, Serialize};
use strum::VariantArray;

/// The kind of a point's steady state.
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, VariantArray, Default,
)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    /// A periodic orbit: Newton converged (or the strobe map did), with its
    /// least period.
    Periodic,
    /// Its largest Lyapunov exponent is positive beyond its error.
    Chaotic,
    /// Not periodic, largest exponent zero within its error, the second
    /// negative: a torus.
    QuasiPeriodic,
    /// Over its work budget before it was classified: a transient, whose
    /// metrics are no steady state's.
    #[default]
    Unsettled,
}

impl Kind {
    /// Whether the point is a steady state that readings (jumps, up ≠ down
    /// bands, map cells) may use.
    pub fn settled(self) -> bool {
        self != Kind::Unsettled
    }
}

/// The two Lyapunov exponents of a point, per unit of dimensionless time,
/// largest first, with the error of the largest.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Lyapunov {
    pub largest: f64,
    pub second: f64,
    /// Estimated error of `largest` (0 when read off Floquet multipliers).
    pub error: f64,
}

impl Lyapunov {
    /// Of a period-m orbit of excitation period `t`: ln|μ|/(m·t) for each
    /// multiplier of its m-period map. Exact, and free.
    pub fn of_orbit(floquet: &Floquet, m: u32, t: f64) -> Lyapunov {
        let mut l = floquet
            .multipliers
            .map(|(re, im)| re.hypot(im).ln() / (f64::from(m) * t));
        l.sort_by(|a, b| b.total_cmp(a));
        Lyapunov {
            largest: l[0],
            second: l[1],
            error: 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orbit_exponents_are_the_log_multipliers_over_the_orbit_time() {
        // μ = 0.5 and −0.25 over a period-2 orbit of period 3: ln|μ|/6.
        let f = Floquet {
            multipliers: [(-0.25, 0.0), (0.5, 0.0)],
        };
        let l = Lyapunov::of_orbit(&f, 2, 3.0);
        assert!((l.largest - 0.5f64.ln() / 6.0).abs() < 1e-15);
        assert!((l.second - 0.25f64.ln() / 6.0).abs() < 1e-15);
        assert!(l.largest > l.second);
        // Liouville for the map: ln|det| = sum of both.
        assert!(((l.largest + l.second) * 6.0 - (0.125f64).ln()).abs() < 1e-14);
    }
}
