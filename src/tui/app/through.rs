//! Continuing from here (`T`): the branch through the orbit at the cursor
//! (the nearest solved periodic point of the sweep the trace follows), in ω
//! over the grid, or, with a parameter's row selected, in that parameter
//! at the cursor's ω over the map's range of it. A branch in ω is drawn as
//! the `C` overlay's branches are; one in a parameter, which the ω chart
//! cannot show, is told in the status line.

use super::{App, Continuation, Effect};
use crate::tui::rows::{MapRange, Row};
use crate::worker::{ContinuationJob, Lane, Through};
use hypoid_core::names::Named;
use hypoid_core::{Branch, ContParam, Seed, seeds_of, short};

impl App {
    pub(super) fn continue_here(&mut self) -> Vec<Effect> {
        let w = self.cursor_omega();
        let dir = self.chart.branch;
        let Some(seed) = seeds_of(self.results.main.get(dir))
            .into_iter()
            .min_by(|a, b| (a.mu - w).abs().total_cmp(&(b.mu - w).abs()))
        else {
            self.error(format!(
                "no periodic orbit of the {} sweep solved yet: nothing to continue",
                dir.name()
            ));
            return Vec::new();
        };
        let Seed { x, mu: omega, m } = seed;
        let grid = self.setup.settings.grid;
        let (param, mu, from, to) = match self.row() {
            Row::Param(id) => {
                let v = self.setup.params.get(id);
                let r = self
                    .setup
                    .map
                    .filter(|r| r.param == id && r.from.min(r.to) <= v && v <= r.from.max(r.to))
                    .unwrap_or_else(|| MapRange::around(id, v));
                (ContParam::Param(id), v, r.from.min(r.to), r.from.max(r.to))
            }
            _ => (ContParam::Omega, omega, grid.from, grid.to),
        };
        self.info(format!(
            "continuing the branch through ω = {} (period {m}) in {} from {} to {}",
            short(omega),
            param.name(),
            short(from),
            short(to)
        ));
        self.results.continuation = Continuation::Pending;
        self.jobs.began.branches = Some(std::time::Instant::now());
        vec![Effect::Continuation(ContinuationJob {
            generation: self.jobs.tickets.current(Lane::Solve).generation,
            params: self.setup.params.clone(),
            settings: self.setup.settings.clone(),
            through: Some(Through {
                param,
                seed: Seed { x, mu, m },
                omega,
                from,
                to,
            }),
        })]
    }

    /// A branch in a parameter, told: its points, range, end and events.
    /// `true` if `branches` were such and are told rather than drawn.
    pub(super) fn tell_parameter_branches(&mut self, branches: &[Branch]) -> bool {
        let [b] = branches else {
            return false;
        };
        if b.param == ContParam::Omega {
            return false;
        }
        let name = b.param.name();
        let (lo, hi) = b
            .points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
                (l.min(p.mu), h.max(p.mu))
            });
        let events: Vec<String> = b
            .events
            .iter()
            .map(|e| format!("{} at {name} = {}", e.event.name(), short(e.mu)))
            .collect();
        let text = if b.points.is_empty() {
            format!("no branch in {name}: it ended at once ({})", b.end.name())
        } else {
            format!(
                "branch in {name}: {} points, {name} {} to {}, ended: {}; {}",
                b.points.len(),
                short(lo),
                short(hi),
                b.end.name(),
                if events.is_empty() {
                    "no events".to_string()
                } else {
                    events.join(", ")
                }
            )
        };
        self.info(text);
        self.results.continuation = Continuation::Hidden;
        true
    }
}
