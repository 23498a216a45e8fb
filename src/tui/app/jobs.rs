//! The explorer's side of the worker: the jobs a change sends, the tickets
//! they are issued with, and the reports that come back, dropped in one
//! place when their ticket is not the newest of its lane.

use super::{App, Effect, TraceState};
use super::{TRACE_PERIODS, TRACE_SAMPLES};
use crate::tui::sweeps::Sweeps;
use crate::tui::sweeps::{Board, RunState};
use crate::worker::{Curve, Lane, Output, Report, SweepJob, Ticket, TraceJob};
use hypoid_core::names::Named;
use hypoid_core::{Direction, Status};
use std::time::Instant;

impl App {
    /// A new generation of every curve: the running jobs are abandoned.
    pub fn restart(&mut self) -> Vec<Effect> {
        self.submit(true)
    }

    pub(super) fn submit(&mut self, rerun_main: bool) -> Vec<Effect> {
        let sweep = self.sweep_job(rerun_main, false);
        // (the branches and the orbit diagram follow the main curve only)
        let branches = if rerun_main {
            if self.orbits_shown() {
                self.results.orbits = super::Orbits::Pending;
            }
            self.continuation_job()
        } else {
            None
        };
        let (map, basins, stability) = if rerun_main {
            (self.map_job(), self.basin_job(), self.stability_job())
        } else {
            (None, None, None)
        };
        std::iter::once(sweep)
            .chain(branches)
            .chain(map)
            .chain(basins)
            .chain(stability)
            .collect()
    }

    /// The sweeps of a new generation (the main curve's if `rerun_main`,
    /// the LTV curve's where shown and not complete), sampled while the
    /// waterfall or the spectrum is shown. With `keep` the points stay
    /// and are refilled in place, the same values with their spectra.
    fn sweep_job(&mut self, rerun_main: bool, keep: bool) -> Effect {
        let generation = self.jobs.tickets.issue(Lane::Solve);
        let total = self.grid_len();
        let mut curves = Vec::new();
        let start = |app: &mut App, curve: Curve| {
            if !keep {
                *app.sweeps_mut(curve) = Sweeps::default();
            }
            app.jobs.progress.start(curve, total);
        };
        if rerun_main {
            start(self, Curve::Main);
            curves.push((Curve::Main, self.setup.params.clone()));
            self.jobs.trace_key = None;
        }
        if self.chart.show_ltv {
            if rerun_main || !self.jobs.progress.complete(Curve::Ltv) {
                start(self, Curve::Ltv);
                curves.push((Curve::Ltv, self.setup.params.ltv_counterpart()));
            }
        } else {
            self.results.ltv = Sweeps::default();
            self.jobs.progress.clear(Curve::Ltv);
        }
        let sampled = self.wants_spectra();
        self.jobs.sampling = sampled;
        Effect::Sweep(SweepJob {
            generation,
            settings: self.setup.settings.clone(),
            curves,
            sampled,
        })
    }

    /// Whether the shown views need each point's spectra.
    fn wants_spectra(&self) -> bool {
        self.waterfall_shown() || self.chart.spectrum.is_some()
    }

    /// The sweeps again, with their spectra, unless they are being taken:
    /// what `W` and `F` ask for when turned on.
    pub(super) fn spectra_needed(&mut self) -> Vec<Effect> {
        let have = self.jobs.progress.complete(Curve::Main) && !self.results.main.lacks_spectra();
        if self.jobs.sampling || have {
            Vec::new()
        } else {
            vec![self.sweep_job(true, true)]
        }
    }

    /// A trace at the cursor on the chosen branch, once its point is solved.
    pub(super) fn request_trace(&mut self) -> Option<Effect> {
        let n = self.grid_len();
        let point = *self
            .results
            .main
            .at(self.chart.branch, self.chart.cursor, n)?;
        let key = (
            self.jobs.tickets.current(Lane::Solve),
            self.chart.branch,
            self.chart.cursor,
        );
        if point.status != Status::Ok || self.jobs.trace_key == Some(key) {
            return None;
        }
        self.jobs.trace_key = Some(key);
        self.jobs.began.trace = Some(Instant::now());
        self.results.trace = TraceState::Pending {
            omega: point.omega,
            direction: self.chart.branch,
        };
        Some(Effect::Trace(TraceJob {
            generation: self.jobs.tickets.issue(Lane::Trace),
            params: self.setup.params.clone(),
            settings: self.setup.settings.clone(),
            omega: point.omega,
            direction: self.chart.branch,
            start: point.end,
            periods: TRACE_PERIODS,
            per_period: TRACE_SAMPLES,
        }))
    }

    /// Takes a worker report; returns the follow-up jobs and whether the
    /// screen changed. A report whose ticket is not the newest of its lane
    /// is stale: it changes nothing.
    pub fn on_report(&mut self, report: Report) -> (Vec<Effect>, bool) {
        if !self.jobs.tickets.is_current(report.ticket) {
            return (Vec::new(), false);
        }
        let changed = match report.output {
            Output::MapRow { row, up, down } => self.on_map_row(row, super::MapRow { up, down }),
            Output::MapDone { coarse_ms, done_ms } => self.on_map_done(coarse_ms, done_ms),
            Output::MapBoundaries { result } => self.on_map_boundaries(result),
            Output::Strobe { result } => self.on_strobe(result),
            Output::Basins {
                basins,
                done,
                elapsed_ms,
            } => self.on_basins(basins, done, elapsed_ms),
            Output::BasinsFailed(f) => self.on_basins_failed(f),
            Output::StabilityAt { omega, attractors } => self.on_stability_at(omega, attractors),
            Output::StabilityDone { result } => self.on_stability_done(result),
            Output::Continuation { result, elapsed_ms } => self.on_continuation(result, elapsed_ms),
            Output::Point {
                curve,
                point,
                spectra,
            } => {
                let dir = point.direction;
                self.sweeps_mut(curve).push(point, spectra);
                self.jobs.progress.get_mut(curve, dir).done += 1;
                let basins = self.waiting_basin_job();
                return (
                    self.request_trace().into_iter().chain(basins).collect(),
                    true,
                );
            }
            Output::Finished {
                curve,
                direction,
                elapsed_ms,
                ..
            } => {
                self.jobs.progress.get_mut(curve, direction).state = RunState::Done { elapsed_ms };
                // the orbit diagram and the stability strip wait for both sweeps
                let strobe = self.strobe_job();
                let strip = self.waiting_stability_job();
                return (strobe.into_iter().chain(strip).collect(), true);
            }
            Output::Failed {
                curve,
                direction,
                message,
            } => {
                self.error(format!("{} sweep: {message}", direction.name()));
                self.jobs.progress.get_mut(curve, direction).state = RunState::Failed(message);
                true
            }
            Output::Trace {
                direction, result, ..
            } => {
                self.results.trace = match result {
                    Ok(trace) => TraceState::Ready { direction, trace },
                    Err(e) => TraceState::Failed(e),
                };
                true
            }
        };
        (Vec::new(), changed)
    }
}

/// The explorer's bookkeeping of its jobs: the newest tickets, how far the
/// sweeps are, when the others began, and which trace was asked for last.
#[derive(Debug, Default)]
pub(super) struct Jobs {
    pub tickets: Tickets,
    pub progress: Board,
    pub began: Began,
    /// (sweep ticket, branch, cursor) of the last trace asked for.
    pub trace_key: Option<(Ticket, Direction, usize)>,
    /// Whether the newest sweeps carry their spectra.
    pub sampling: bool,
}

/// The newest generation of each lane: a report is taken only while its
/// ticket is one of these.
#[derive(Clone, Debug, Default)]
pub struct Tickets {
    solve: u64,
    trace: u64,
    map: u64,
    basin: u64,
    stability: u64,
}

impl Tickets {
    // (matches, not an index: the compiler names a new lane here)
    pub fn current(&self, lane: Lane) -> Ticket {
        let generation = match lane {
            Lane::Solve => self.solve,
            Lane::Trace => self.trace,
            Lane::Map => self.map,
            Lane::Basin => self.basin,
            Lane::Stability => self.stability,
        };
        Ticket { lane, generation }
    }

    /// A new generation of `lane`: everything issued before is stale.
    pub fn issue(&mut self, lane: Lane) -> u64 {
        let g = match lane {
            Lane::Solve => &mut self.solve,
            Lane::Trace => &mut self.trace,
            Lane::Map => &mut self.map,
            Lane::Basin => &mut self.basin,
            Lane::Stability => &mut self.stability,
        };
        *g += 1;
        *g
    }

    pub fn is_current(&self, ticket: Ticket) -> bool {
        self.current(ticket.lane) == ticket
    }
}

/// When each background job that has no count of its own began, for the
/// elapsed times of the status line.
#[derive(Clone, Debug, Default)]
pub struct Began {
    pub branches: Option<Instant>,
    pub orbits: Option<Instant>,
    pub map: Option<Instant>,
    pub boundaries: Option<Instant>,
    pub trace: Option<Instant>,
    pub basins: Option<Instant>,
    pub stability: Option<Instant>,
}

/// A background job while it runs, as the status line shows it.
#[derive(Clone, Debug, PartialEq)]
pub struct Job {
    pub what: &'static str,
    /// How much of it is done: (done, of).
    pub count: Option<(usize, usize)>,
    /// Seconds since it began; `None`: waiting for the sweeps.
    pub secs: Option<f64>,
}

impl App {
    /// Every job but the sweeps that is running or waiting: the continued
    /// branches, the orbit diagram, the map's rows, its boundary curves and
    /// the trace.
    pub fn background(&self) -> Vec<Job> {
        let secs = |t: Option<Instant>| t.map(|t| t.elapsed().as_secs_f64());
        let mut jobs = Vec::new();
        if self.results.continuation == super::Continuation::Pending {
            jobs.push(Job {
                what: "branches",
                count: None,
                secs: secs(self.jobs.began.branches),
            });
        }
        if self.results.orbits == super::Orbits::Pending {
            let sweeps_done = self.jobs.progress.complete(Curve::Main);
            jobs.push(Job {
                what: "orbits",
                count: None,
                secs: secs(self.jobs.began.orbits.filter(|_| sweeps_done)),
            });
        }
        // (a map that failed has its boundaries, an error, and no end)
        if let Some(v) = self
            .results
            .map_view
            .as_ref()
            .filter(|v| v.boundaries.is_none())
        {
            let solved = v.rows.iter().filter(|r| r.is_some()).count();
            if v.done_ms.is_none() {
                jobs.push(Job {
                    what: "map rows",
                    count: Some((solved, v.rows.len())),
                    secs: secs(self.jobs.began.map),
                });
            } else {
                jobs.push(Job {
                    what: "fold/PD/grazing curves",
                    count: None,
                    secs: secs(self.jobs.began.boundaries),
                });
            }
        }
        if let Some(v) = self
            .results
            .basins
            .as_ref()
            .filter(|v| !v.done && v.failed.is_none())
        {
            let count = v.basins.as_ref().map(|b| (b.done, b.cells.len()));
            jobs.push(Job {
                what: "basin cells",
                count,
                secs: secs(self.jobs.began.basins.filter(|_| v.grids.is_some())),
            });
        }
        if let Some(v) = self.results.stability.as_ref().filter(|v| v.done.is_none()) {
            jobs.push(Job {
                what: "basin stability",
                count: v.grids.map(|_| (v.solved(), v.at.len())),
                secs: secs(self.jobs.began.stability.filter(|_| v.grids.is_some())),
            });
        }
        if matches!(self.results.trace, TraceState::Pending { .. }) {
            jobs.push(Job {
                what: "trace",
                count: None,
                secs: secs(self.jobs.began.trace),
            });
        }
        jobs
    }

    /// Anything at all running: the sweeps or a background job.
    pub fn is_busy(&self) -> bool {
        self.is_solving() || !self.background().is_empty()
    }
}
