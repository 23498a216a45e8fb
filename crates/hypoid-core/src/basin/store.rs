//! The labelled cells: the plane cut into cells of the grid's steps (or
//! finer, [`CELLS`] across the box at least), a node at the centre of its
//! cell. A cell is labelled by the first
//! trajectory that passes through it; cells outside the grid's box are
//! kept too (an attractor may lie outside the box of initial states).

use crate::sweep::Grid;
use std::collections::HashMap;

pub(super) type Key = (i64, i64);

/// Cells across the box at least, whatever the grid's step: a trajectory
/// that enters a cell takes the label of another state up to a cell away,
/// so coarse cells blur the basins' boundaries. Labels equal to those of
/// every node solved alone, fig03 at ω = 0.85 on 0.25 steps: 97.1 % with
/// the grid's cells, 99.5 % with 100 across, 100 % with 200; fig03 at 0.7
/// on 0.5 steps: 96.9 % with 100, 99.6 % with 200. (100 across would
/// follow 1,000 random samples for 0.6 times the periods.)
const CELLS: f64 = 200.0;

#[derive(Clone, Debug)]
pub(super) struct Store {
    origin: [f64; 2],
    size: [f64; 2],
    labels: HashMap<Key, i32>,
}

impl Store {
    pub fn new(p: &Grid, v: &Grid) -> Store {
        Store {
            origin: [p.from, v.from],
            size: [p, v].map(|g| g.step.min((g.to - g.from).abs() / CELLS)),
            labels: HashMap::new(),
        }
    }

    /// The cell a state lies in; `None` far out (beyond what an index holds).
    pub fn key(&self, x: [f64; 2]) -> Option<Key> {
        let k = |i: usize| ((x[i] - self.origin[i]) / self.size[i]).round();
        let (a, b) = (k(0), k(1));
        (a.abs() < 1e15 && b.abs() < 1e15).then_some((a as i64, b as i64))
    }

    pub fn get(&self, key: Key) -> Option<i32> {
        self.labels.get(&key).copied()
    }

    /// Labels a cell unless it has a label already (the first one stays:
    /// levels are merged in a fixed order).
    pub fn label(&mut self, key: Key, label: i32) {
        self.labels.entry(key).or_insert(label);
    }
}
