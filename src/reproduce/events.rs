//! What the continued branches say: where folds, period doublings and
//! grazings are, and the fold pairs that bound a multi-valued band exactly
//! (the sweeps only see it to a grid step).

use hypoid_core::{Branch, Event};

/// Two folds of one branch joined by its unstable middle: between `lo` and
/// `hi` the branch has three orbits, two of them stable, so the sweeps
/// jump at the folds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FoldPair {
    pub lo: f64,
    pub hi: f64,
    /// Of the branch, in excitation periods.
    pub period: usize,
}

impl FoldPair {
    pub fn width(&self) -> f64 {
        self.hi - self.lo
    }

    /// How much of it overlaps `from..=to` widened by `margin` (a band of
    /// the sweeps ends up to a grid step short of the folds); negative when
    /// apart.
    pub fn overlap(&self, from: f64, to: f64, margin: f64) -> f64 {
        self.hi.min(to + margin) - self.lo.max(from - margin)
    }
}

/// Two values this close are one event found twice (a closed branch is
/// traced round more than once, a start lies on a traced branch).
const SAME: f64 = 1e-5;

/// Every fold pair of the branches, by increasing ω.
pub fn fold_pairs(branches: &[Branch]) -> Vec<FoldPair> {
    let mut out: Vec<FoldPair> = Vec::new();
    for b in branches {
        let folds: Vec<_> = b.events.iter().filter(|e| e.event == Event::Fold).collect();
        for w in folds.windows(2) {
            let (a, c) = (w[0], w[1]);
            let middle = &b.points[a.index.min(c.index)..c.index.max(a.index)];
            // the middle of an S is unstable; the stable top or foot between
            // two folds of different S's is not a band
            let unstable = middle.iter().filter(|p| !p.stable()).count();
            if 2 * unstable < middle.len() {
                continue;
            }
            let pair = FoldPair {
                lo: a.mu.min(c.mu),
                hi: a.mu.max(c.mu),
                period: b.points.get(a.index).map_or(1, |p| p.period),
            };
            // two folds at one place are a cusp of the test function, not a band
            if pair.width() < 10.0 * SAME {
                continue;
            }
            let known = out
                .iter()
                .any(|q| (q.lo - pair.lo).abs() < SAME && (q.hi - pair.hi).abs() < SAME);
            if !known {
                out.push(pair);
            }
        }
    }
    out.sort_by(|x, y| x.lo.total_cmp(&y.lo));
    out
}

/// Where the branches have `event`, by increasing ω, each place once.
pub fn located(branches: &[Branch], event: Event) -> Vec<f64> {
    let mut at: Vec<f64> = branches
        .iter()
        .flat_map(|b| &b.events)
        .filter(|e| e.event == event)
        .map(|e| e.mu)
        .collect();
    at.sort_by(f64::total_cmp);
    at.dedup_by(|a, b| (*a - *b).abs() < SAME);
    at
}
