//! Basin stability against ω (`K`): a strip under the response chart with
//! each attractor's share of a few random initial states at every ω of the
//! sweep's grid, attractors matched across ω by their continuation branch.
//! Solved coarse first by the worker; a change that re-solves sends a new
//! job on the same box, which makes the running one stale.

use super::{App, Effect, fill_order};
use crate::worker::{BASIN_THREADS, Curve, Failure, Lane, StabilityJob};
use hypoid_core::basin::{Attractor, BasinSettings, default_box};
use hypoid_core::{Grid, Status};

/// Random initial states per ω: enough for a fraction to ±5 %.
pub const STABILITY_SAMPLES: usize = 128;
/// Their seed (the same states at every ω, so the curves are smooth).
pub const STABILITY_SEED: u64 = 1;

#[derive(Clone, Debug, PartialEq)]
pub struct StabilityView {
    /// The box of initial states; `None` until the sweeps are complete.
    pub grids: Option<(Grid, Grid)>,
    /// The attractors at each ω of the sweep's grid (counted upwards), once
    /// done.
    pub at: Vec<Option<Vec<Attractor>>>,
    /// `Some` once the job ended: how.
    pub done: Option<Result<(), Failure>>,
}

impl StabilityView {
    pub fn solved(&self) -> usize {
        self.at.iter().filter(|a| a.is_some()).count()
    }
}

impl App {
    pub fn stability_shown(&self) -> bool {
        self.results.stability.is_some()
    }

    pub(super) fn toggle_stability(&mut self) -> Vec<Effect> {
        if self.results.stability.take().is_some() {
            self.info("basin stability hidden");
            return Vec::new();
        }
        self.results.stability = Some(StabilityView {
            grids: None,
            at: Vec::new(),
            done: None,
        });
        self.info(format!(
            "basin stability: each attractor's share of {STABILITY_SAMPLES} initial states at every ω (K hides it)"
        ));
        self.stability_job().into_iter().collect()
    }

    /// A new job for the current setup, when the strip is shown and its box
    /// is known (else it waits for both sweeps to be complete).
    pub(super) fn stability_job(&mut self) -> Option<Effect> {
        let grid = self.setup.settings.grid;
        let grids = match self.results.stability.as_ref()?.grids {
            Some(g) => g,
            None => {
                if !self.jobs.progress.complete(Curve::Main) {
                    return None;
                }
                let metrics: Vec<_> = self
                    .results
                    .main
                    .points()
                    .iter()
                    .filter(|p| p.status == Status::Ok)
                    .map(|p| p.metrics)
                    .collect();
                // (the speeds scale with ω: the top of the grid's box holds them all)
                let g = default_box(&metrics, grid.to);
                self.results.stability.as_mut()?.grids = Some(g);
                g
            }
        };
        let n = grid.len();
        let view = self.results.stability.as_mut()?;
        (view.at, view.done) = (vec![None; n], None);
        self.jobs.began.stability = Some(std::time::Instant::now());
        let (order, _) = fill_order(n);
        Some(Effect::Stability(StabilityJob {
            generation: self.jobs.tickets.issue(Lane::Stability),
            params: self.setup.params.clone(),
            settings: self.setup.settings.clone(),
            basin: BasinSettings {
                sweep: self.setup.settings.clone(),
                threads: BASIN_THREADS,
                ..BasinSettings::default()
            },
            omegas: order.into_iter().map(|i| grid.omega(i)).collect(),
            p: grids.0,
            v: grids.1,
            samples: STABILITY_SAMPLES,
            seed: STABILITY_SEED,
        }))
    }

    /// The job a waiting strip asks for once the sweeps are complete.
    pub(super) fn waiting_stability_job(&mut self) -> Option<Effect> {
        let waiting = self.results.stability.as_ref()?.grids.is_none();
        if waiting { self.stability_job() } else { None }
    }

    pub(super) fn on_stability_at(&mut self, omega: f64, attractors: Vec<Attractor>) -> bool {
        let i = super::nearest_index(&self.setup.settings.grid, omega);
        match self.results.stability.as_mut() {
            Some(v) if i < v.at.len() => {
                v.at[i] = Some(attractors);
                true
            }
            _ => false,
        }
    }

    pub(super) fn on_stability_done(&mut self, result: Result<(), Failure>) -> bool {
        if let Err(e) = &result {
            self.error(format!("basin stability: {e}"));
        }
        match self.results.stability.as_mut() {
            Some(v) => {
                v.done = Some(result);
                true
            }
            None => false,
        }
    }
}
