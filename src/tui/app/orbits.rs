//! The orbit diagram (`O`): the stroboscopic points p(kT) of every steady
//! state of the main curve against ω, asked of the worker once both sweeps
//! are complete, so chaotic bands show as clouds and period doublings as
//! forks.

use super::{App, Effect};
use crate::worker::{Curve, Failure, Lane, Strobe, StrobeJob};

#[derive(Clone, Debug, PartialEq)]
pub enum Orbits {
    Hidden,
    /// Shown, waiting for the sweeps or the worker.
    Pending,
    Ready(Vec<Strobe>),
    Failed(Failure),
}

impl App {
    pub fn orbits_shown(&self) -> bool {
        self.results.orbits != Orbits::Hidden
    }

    pub(super) fn toggle_orbits(&mut self) -> Vec<Effect> {
        if self.orbits_shown() {
            self.results.orbits = Orbits::Hidden;
            self.info("frequency response");
            return Vec::new();
        }
        self.results.orbits = Orbits::Pending;
        self.info("orbit diagram: p(kT) of every steady state (O goes back)");
        self.strobe_job().into_iter().collect()
    }

    /// The job, once the main curve is complete and the diagram is shown.
    pub(super) fn strobe_job(&mut self) -> Option<Effect> {
        if self.results.orbits != Orbits::Pending || !self.jobs.progress.complete(Curve::Main) {
            return None;
        }
        self.jobs.began.orbits = Some(std::time::Instant::now());
        Some(Effect::Strobe(StrobeJob {
            generation: self.jobs.tickets.current(Lane::Solve).generation,
            params: self.setup.params.clone(),
            settings: self.setup.settings.clone(),
            points: self.results.main.points(),
        }))
    }

    /// A worker's current result; `false` if it was not asked for.
    pub(super) fn on_strobe(&mut self, result: Result<Vec<Strobe>, Failure>) -> bool {
        if !self.orbits_shown() {
            return false;
        }
        self.results.orbits = match result {
            Ok(dots) => Orbits::Ready(dots),
            Err(e) => Orbits::Failed(e),
        };
        true
    }
}
