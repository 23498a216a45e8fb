//! The frequency grid of a sweep.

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
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    Up,
    Down,
}

impl Direction {
    pub fn name(self) -> &'static str {
        match self {
            Direction::Up => "up",
            Direction::Down => "down",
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

    /// The i-th frequency going up; computed, not accumulated, so that both
    /// directions visit bit-identical frequencies.
    pub fn omega(&self, i: usize) -> f64 {
        self.from + i as f64 * self.step
    }

    /// The frequencies in sweep order.
    pub fn omegas(&self, dir: Direction) -> Vec<f64> {
        let n = self.len();
        match dir {
            Direction::Up => (0..n).map(|i| self.omega(i)).collect(),
            Direction::Down => (0..n).rev().map(|i| self.omega(i)).collect(),
        }
    }

    /// Every violated constraint, one message each.
    pub fn validate(&self) -> Result<(), Vec<String>> {
        let mut errs = Vec::new();
        for (name, v) in [("from", self.from), ("to", self.to), ("step", self.step)] {
            if !v.is_finite() {
                errs.push(format!("grid {name} = {v}: must be a finite number"));
            }
        }
        if !errs.is_empty() {
            return Err(errs);
        }
        if self.from <= 0.0 {
            errs.push(format!("grid from = {}: ω must be > 0", self.from));
        }
        if self.from >= self.to {
            errs.push(format!(
                "grid from = {} must be below to = {}",
                self.from, self.to
            ));
        }
        if self.step <= 0.0 {
            errs.push(format!("grid step = {}: must be > 0", self.step));
        } else if self.from < self.to {
            let n = (self.to - self.from) / self.step;
            if n + 1.0 > MAX_POINTS as f64 {
                errs.push(format!(
                    "grid has {:.0} points, more than the limit of {MAX_POINTS} (raise step)",
                    n + 1.0
                ));
            }
        }
        if errs.is_empty() { Ok(()) } else { Err(errs) }
    }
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
        assert!(errs.iter().any(|e| e.contains("below")), "{errs:?}");
        assert!(errs.iter().any(|e| e.contains("step")), "{errs:?}");
        let huge = Grid {
            from: 0.1,
            to: 2.0,
            step: 1e-7,
        };
        assert!(huge.validate().unwrap_err()[0].contains("limit"));
        let zero = Grid {
            from: 0.0,
            ..Grid::default()
        };
        assert!(zero.validate().is_err());
    }
}
