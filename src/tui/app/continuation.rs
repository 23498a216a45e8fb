//! The continued branches over the chart (`C`): every branch through the
//! grid's range, stable or not, with its events, recomputed by the worker on
//! every change while shown.

use super::{App, Effect};
use crate::worker::{ContinuationJob, Failure, Lane};
use hypoid_core::{Branch, EventAt};

/// The overlay's state.
#[derive(Clone, Debug, PartialEq)]
pub enum Continuation {
    Hidden,
    Pending,
    Ready {
        branches: Vec<Branch>,
        elapsed_ms: u64,
    },
    Failed(Failure),
}

impl App {
    /// The job for the current setup, when the overlay is shown.
    pub(super) fn continuation_job(&mut self) -> Option<Effect> {
        if self.results.continuation == Continuation::Hidden {
            return None;
        }
        self.results.continuation = Continuation::Pending;
        self.jobs.began.branches = Some(std::time::Instant::now());
        Some(Effect::Continuation(ContinuationJob {
            generation: self.jobs.tickets.current(Lane::Solve).generation,
            params: self.setup.params.clone(),
            settings: self.setup.settings.clone(),
            through: None,
        }))
    }

    pub(super) fn toggle_continuation(&mut self) -> Vec<Effect> {
        if self.results.continuation == Continuation::Hidden {
            self.info("continuing every branch (C hides them)");
            self.results.continuation = Continuation::Pending;
            self.continuation_job().into_iter().collect()
        } else {
            self.info("continued branches hidden");
            self.results.continuation = Continuation::Hidden;
            Vec::new()
        }
    }

    /// A worker's current result; `false` if it was not asked for.
    pub(super) fn on_continuation(
        &mut self,
        result: Result<Vec<Branch>, Failure>,
        elapsed_ms: u64,
    ) -> bool {
        if self.results.continuation == Continuation::Hidden {
            return false;
        }
        if let Ok(b) = &result
            && self.tell_parameter_branches(b)
        {
            return true;
        }
        self.results.continuation = match result {
            Ok(branches) => Continuation::Ready {
                branches,
                elapsed_ms,
            },
            Err(e) => Continuation::Failed(e),
        };
        true
    }

    /// The continued branches, once computed.
    pub fn branches(&self) -> &[Branch] {
        match &self.results.continuation {
            Continuation::Ready { branches, .. } => branches,
            _ => &[],
        }
    }

    /// The `n` events nearest to the cursor's frequency, nearest first.
    pub fn nearest_events(&self, n: usize) -> Vec<EventAt> {
        let w = self.cursor_omega();
        let mut all: Vec<EventAt> = self
            .branches()
            .iter()
            .flat_map(|b| b.events.iter().copied())
            .collect();
        all.sort_by(|a, b| (a.mu - w).abs().total_cmp(&(b.mu - w).abs()));
        all.truncate(n);
        all
    }
}
