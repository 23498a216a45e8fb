//! The frequency grid of a sweep.

use crate::violation::{self, Violation};
use serde::{Deserialize, Serialize};

/// Most points one sweep may have; beyond it a typo (step 1e-9) is likelier
/// than intent, and the run would take hours.
pub const MAX_POINTS: usize = 100_000;

/// ω from `from` to `to` in steps of `step`, both ends included.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Grid {
    pub from: f64,
    pub to: f64,
    pub step: f64,
}

impl Default for Grid {
    fn default() -> Self {
        Grid {
            from: 0.2,
            to: 2.0,
            step: 0.01,
        }
    }
}

/// Which way a sweep runs through the grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, strum::VariantArray)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    Up,
    Down,
}

impl Direction {
    /// The grid index (counted upwards) of the `k`-th point in this sweep's
    /// order, on a grid of `n` points.
    pub fn grid_index(self, k: usize, n: usize) -> Option<usize> {
        match self {
            Direction::Up => (k < n).then_some(k),
            Direction::Down => n.checked_sub(k + 1),
        }
    }

    /// The other way.
    pub fn reverse(self) -> Direction {
        match self {
            Direction::Up => Direction::Down,
            Direction::Down => Direction::Up,
        }
    }
}

impl Grid {
    /// Number of points (the last one is `to`, within a rounding tolerance).
    pub fn len(&self) -> usize {
        ((self.to - self.from) / self.step + 1e-9).floor() as usize + 1
    }

    pub fn is_empty(&self) -> bool {
        false
    }

    /// The i-th frequency going up: from + i·step as the decimal the grid
    /// means (0.21, not 0.21000000000000002), so that it prints cleanly and
    /// both directions visit bit-identical frequencies.
    pub fn omega(&self, i: usize) -> f64 {
        self.omega_in(self.places(), i)
    }

    /// Decimal places the grid is written with; `None` past what a double holds.
    fn places(&self) -> Option<i32> {
        let p = decimals(self.from).max(decimals(self.step));
        (p <= 15).then_some(p as i32)
    }

    fn omega_in(&self, places: Option<i32>, i: usize) -> f64 {
        let raw = self.from + i as f64 * self.step;
        match places {
            // n / 10^p is one correctly rounded division of exact numbers:
            // the double nearest the decimal n·10^−p
            Some(p) if (raw * 10f64.powi(p)).abs() < 2f64.powi(52) => {
                (raw * 10f64.powi(p)).round() / 10f64.powi(p)
            }
            _ => raw,
        }
    }

    /// The frequencies in sweep order.
    pub fn omegas(&self, dir: Direction) -> Vec<f64> {
        let (n, places) = (self.len(), self.places());
        let at = |i| self.omega_in(places, i);
        match dir {
            Direction::Up => (0..n).map(at).collect(),
            Direction::Down => (0..n).rev().map(at).collect(),
        }
    }

    /// Every violated constraint, each naming the grid field it is about.
    pub fn validate(&self) -> Result<(), Vec<Violation>> {
        let mut errs = Vec::new();
        for (name, v) in [("from", self.from), ("to", self.to), ("step", self.step)] {
            if !v.is_finite() {
                errs.push(Violation::new(
                    name,
                    format!(
                        "grid {name} = {}: must be a finite number",
                        violation::short(v)
                    ),
                ));
            }
        }
        if !errs.is_empty() {
            return Err(errs);
        }
        if self.from <= 0.0 {
            errs.push(Violation::new(
                "from",
                format!("grid from = {}: ω must be > 0", violation::short(self.from)),
            ));
        }
        if self.from >= self.to {
            errs.push(Violation::between(
                &["from", "to"],
                format!(
                    "grid from = {} must be below to = {}",
                    violation::short(self.from),
                    violation::short(self.to)
                ),
            ));
        }
        if self.step <= 0.0 {
            errs.push(Violation::new(
                "step",
                format!("grid step = {}: must be > 0", violation::short(self.step)),
            ));
        } else if self.from < self.to {
            let n = (self.to - self.from) / self.step;
            if n + 1.0 > MAX_POINTS as f64 {
                errs.push(Violation::new(
                    "step",
                    format!(
                        "grid has {:.0} points, more than the limit of {MAX_POINTS} (raise step)",
                        n + 1.0
                    ),
                ));
            }
        }
        violation::result(errs)
    }
}

/// Decimal places of the shortest text that reads back as `x` (Rust prints
/// no exponent: 1e-7 is `0.0000001`).
fn decimals(x: f64) -> usize {
    let s = x.to_string();
    s.split_once('.').map_or(0, |(_, f)| f.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_grid_has_181_points_both_ends_included() {
        let g = Grid::default();
        assert_eq!(g.len(), 181);
        let up = g.omegas(Direction::Up);
        let down = g.omegas(Direction::Down);
        assert!((up[180] - 2.0).abs() < 1e-12);
        assert_eq!(up[37], down[180 - 37]);
    }

    #[test]
    fn rejects_bad_grids_with_a_message_each() {
        let bad = Grid {
            from: 2.0,
            to: 1.0,
            step: -0.1,
        };
        let errs = bad.validate().unwrap_err();
        let said = |w: &str| errs.iter().any(|e| e.message.contains(w));
        assert!(said("below") && said("step"), "{errs:?}");
        assert_eq!(errs[0].fields, ["from", "to"]);
        let huge = Grid {
            from: 0.1,
            to: 2.0,
            step: 1e-7,
        };
        assert!(huge.validate().unwrap_err()[0].message.contains("limit"));
        let zero = Grid {
            from: 0.0,
            ..Grid::default()
        };
        assert!(zero.validate().is_err());
    }

    #[test]
    fn frequencies_are_the_decimals_the_grid_means() {
        let g = Grid::default();
        let text: Vec<String> = (0..4).map(|i| g.omega(i).to_string()).collect();
        assert_eq!(text, ["0.2", "0.21", "0.22", "0.23"]);
        // the nearest double to each decimal, and within an ulp or two of from + i·step
        for i in 0..g.len() {
            let exact = (20 + i) as f64 / 100.0;
            assert_eq!(g.omega(i), exact, "i = {i}");
            assert!((g.omega(i) - (0.2 + i as f64 * 0.01)).abs() < 1e-15);
        }
        let fine = Grid {
            from: 0.2,
            to: 0.3,
            step: 0.005,
        };
        assert_eq!(fine.omega(7).to_string(), "0.235");
        // the double the decimal text reads as, on a grid with many places
        let odd = Grid {
            from: 0.123,
            to: 9.0,
            step: 0.0007,
        };
        for i in (0..odd.len()).step_by(97) {
            let text = format!("{:.4}", 0.123 + i as f64 * 0.0007);
            assert_eq!(odd.omega(i), text.parse::<f64>().unwrap(), "i = {i}");
        }
    }
}
