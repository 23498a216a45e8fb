//! The explorer's sweep storage: both sweeps of each curve as their points
//! arrive, and each sweep's progress for the status line.

use crate::worker::{Curve, Spectra};
use hypoid_core::{Direction, Status, SweepPoint};
use std::sync::Arc;
use std::time::Instant;

/// Both directions, in the order the status line and the chart list them.
pub const DIRECTIONS: [Direction; 2] = [Direction::Up, Direction::Down];

#[derive(Clone, Debug, PartialEq)]
pub enum RunState {
    Idle,
    Running(Instant),
    Done { elapsed_ms: u64 },
    Failed(String),
}

/// One sweep's progress, as the status line shows it.
#[derive(Clone, Debug, PartialEq)]
pub struct Progress {
    pub done: usize,
    pub total: usize,
    pub state: RunState,
}

impl Default for Progress {
    fn default() -> Self {
        Progress {
            done: 0,
            total: 0,
            state: RunState::Idle,
        }
    }
}

impl Progress {
    pub fn elapsed_ms(&self) -> Option<u64> {
        match self.state {
            RunState::Running(t) => Some(t.elapsed().as_millis() as u64),
            RunState::Done { elapsed_ms } => Some(elapsed_ms),
            _ => None,
        }
    }
}

/// Both sweeps of one curve, each in the order it was solved, and beside
/// each point its spectra (`up_spectra[k]` is `up[k]`'s).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Sweeps {
    pub up: Vec<SweepPoint>,
    pub down: Vec<SweepPoint>,
    up_spectra: Vec<Option<Arc<Spectra>>>,
    down_spectra: Vec<Option<Arc<Spectra>>>,
}

impl Sweeps {
    /// A point as it arrives, with its spectra, at the end of its sweep.
    pub fn push(&mut self, point: SweepPoint, spectra: Option<Arc<Spectra>>) {
        let (points, all) = match point.direction {
            Direction::Up => (&mut self.up, &mut self.up_spectra),
            Direction::Down => (&mut self.down, &mut self.down_spectra),
        };
        // (a point put in place by hand has none: kept aligned)
        all.resize(points.len(), None);
        // a sweep run again for its spectra refills the points it has
        if let Some(at) = points.get_mut(point.index) {
            *at = point;
            all[point.index] = spectra;
            return;
        }
        points.push(point);
        all.push(spectra);
    }

    /// Whether a solved point has no spectra (its sweep took no samples).
    pub fn lacks_spectra(&self) -> bool {
        let lacks = |points: &[SweepPoint], all: &[Option<Arc<Spectra>>]| {
            points
                .iter()
                .enumerate()
                .any(|(i, p)| p.status == Status::Ok && all.get(i).is_none_or(Option::is_none))
        };
        lacks(&self.up, &self.up_spectra) || lacks(&self.down, &self.down_spectra)
    }

    /// The spectra of the point at grid index `i` of `n`, as [`Sweeps::at`].
    pub fn spectra_at(&self, dir: Direction, i: usize, n: usize) -> Option<&Spectra> {
        let all = match dir {
            Direction::Up => &self.up_spectra,
            Direction::Down => &self.down_spectra,
        };
        all.get(dir.grid_index(i, n)?)?.as_deref()
    }

    pub fn get(&self, dir: Direction) -> &[SweepPoint] {
        match dir {
            Direction::Up => &self.up,
            Direction::Down => &self.down,
        }
    }

    pub fn is_empty(&self) -> bool {
        self.up.is_empty() && self.down.is_empty()
    }

    /// The point of a sweep at grid index `i` (counted upwards) of `n`.
    pub fn at(&self, dir: Direction, i: usize, n: usize) -> Option<&SweepPoint> {
        // the grid index is an involution between sweep order and grid order
        self.get(dir).get(dir.grid_index(i, n)?)
    }

    /// Every point, the up sweep first.
    pub fn points(&self) -> Vec<SweepPoint> {
        self.up.iter().chain(&self.down).copied().collect()
    }
}

fn curve_index(c: Curve) -> usize {
    match c {
        Curve::Main => 0,
        Curve::Ltv => 1,
    }
}

fn dir_index(d: Direction) -> usize {
    match d {
        Direction::Up => 0,
        Direction::Down => 1,
    }
}

/// The progress of every sweep of every curve.
#[derive(Clone, Debug, Default)]
pub struct Board([[Progress; 2]; 2]);

impl Board {
    pub fn get(&self, curve: Curve, dir: Direction) -> &Progress {
        &self.0[curve_index(curve)][dir_index(dir)]
    }

    pub fn get_mut(&mut self, curve: Curve, dir: Direction) -> &mut Progress {
        &mut self.0[curve_index(curve)][dir_index(dir)]
    }

    /// Both sweeps of a curve started afresh on `total` points.
    pub fn start(&mut self, curve: Curve, total: usize) {
        for d in DIRECTIONS {
            *self.get_mut(curve, d) = Progress {
                done: 0,
                total,
                state: RunState::Running(Instant::now()),
            };
        }
    }

    pub fn clear(&mut self, curve: Curve) {
        self.0[curve_index(curve)] = Default::default();
    }

    pub fn is_solving(&self) -> bool {
        self.0
            .iter()
            .flatten()
            .any(|p| matches!(p.state, RunState::Running(_)))
    }

    pub fn complete(&self, curve: Curve) -> bool {
        DIRECTIONS
            .iter()
            .all(|&d| matches!(self.get(curve, d).state, RunState::Done { .. }))
    }

    pub fn any_failed(&self) -> bool {
        self.0
            .iter()
            .flatten()
            .any(|p| matches!(p.state, RunState::Failed(_)))
    }
}
