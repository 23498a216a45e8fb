//! The basin map (`B`): the chart becomes the basins of attraction at the
//! cursor's ω, on a box around the motions the sweeps found there and a
//! grid sized to the chart. The worker sends snapshots coarse to fine; a
//! change that re-solves sends a new job on the same box, which makes the
//! running one stale. The crosshair moves over the cells (arrows, chart
//! focused); `e` exports the cells as CSV.

use super::{App, Effect};
use crate::worker::{BASIN_THREADS, BasinJob, Failure, Lane};
use hypoid_core::basin::{BasinSettings, Basins, default_box};
use hypoid_core::{Direction, Grid, Metrics, Status};

/// The mantissas of a basin grid's step.
const STEPS: [f64; 10] = [1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0];

/// Rows of the chart the basin view keeps for its legend.
pub const LEGEND_ROWS: u16 = 3;

#[derive(Clone, Debug, PartialEq)]
pub struct BasinView {
    pub omega: f64,
    /// The box of initial states (p, v); `None` until the sweeps reach ω.
    pub grids: Option<(Grid, Grid)>,
    /// Nodes wanted across (p) and up (v): the chart's cells.
    pub size: (usize, usize),
    /// The newest snapshot.
    pub basins: Option<Basins>,
    pub done: bool,
    /// Milliseconds to the first snapshot and to the last.
    pub first_ms: Option<u64>,
    pub elapsed_ms: Option<u64>,
    pub failed: Option<Failure>,
    /// The crosshair's node: (p index, v index).
    pub cell: (usize, usize),
}

/// A grid over `a..b` of at most `n` nodes, in a short decimal step (one
/// of [`STEPS`] times a power of ten) with its ends on multiples of it, so
/// the cells' values print as the decimals they are, and the grid has
/// nearly as many nodes as the chart has cells.
pub fn fitted(a: f64, b: f64, n: usize) -> Grid {
    let n = n.max(2);
    let raw = (b - a) / (n - 1) as f64;
    let pow = 10f64.powf(raw.log10().floor());
    let mut k = STEPS
        .into_iter()
        .chain(STEPS.map(|s| 10.0 * s))
        .map(|k| k * pow)
        .filter(|s| *s >= raw);
    loop {
        let step = k.next().unwrap_or(raw);
        let from = (a / step).floor() * step;
        let to = (b / step).ceil() * step;
        let g = Grid { from, to, step };
        if g.len() <= n || step == raw {
            return g;
        }
    }
}

impl App {
    pub fn basins_shown(&self) -> bool {
        self.results.basins.is_some()
    }

    pub(super) fn toggle_basins(&mut self) -> Vec<Effect> {
        if self.results.basins.take().is_some() {
            self.info("frequency response");
            return Vec::new();
        }
        if self.map_shown() {
            self.error("basins: leave the map view first (M)");
            return Vec::new();
        }
        // as many nodes as the chart has cells: two per character up
        let (w, h) = self.hits.chart.get().map_or((80, 14), |(r, _)| {
            (r.width, r.height.saturating_sub(LEGEND_ROWS + 1))
        });
        self.results.basins = Some(BasinView {
            omega: self.cursor_omega(),
            grids: None,
            size: (usize::from(w.max(8)), 2 * usize::from(h.max(4))),
            basins: None,
            done: false,
            first_ms: None,
            elapsed_ms: None,
            failed: None,
            cell: (0, 0),
        });
        self.info(format!(
            "basins at ω {}: Tab then arrows read the cells; e exports, B or Esc goes back",
            crate::tui::rows::num(self.cursor_omega())
        ));
        self.basin_job().into_iter().collect()
    }

    /// The motions the sweeps found at and next to the view's ω; `None`
    /// while a sweep has not reached it.
    fn metrics_near(&self, omega: f64) -> Option<Vec<Metrics>> {
        let g = self.setup.settings.grid;
        let n = g.len();
        let i = super::nearest_index(&g, omega);
        let mut out = Vec::new();
        for dir in [Direction::Up, Direction::Down] {
            self.results.main.at(dir, i, n)?;
            for j in i.saturating_sub(1)..=(i + 1).min(n - 1) {
                let p = self.results.main.at(dir, j, n);
                out.extend(p.filter(|p| p.status == Status::Ok).map(|p| p.metrics));
            }
        }
        Some(out)
    }

    /// A new basin job for the current setup, when the view is shown and
    /// its box is known (else it waits for the sweeps to reach ω).
    pub(super) fn basin_job(&mut self) -> Option<Effect> {
        let omega = self.results.basins.as_ref()?.omega;
        let grids = match self.results.basins.as_ref()?.grids {
            Some(g) => g,
            None => {
                let metrics = self.metrics_near(omega)?;
                let (p, v) = default_box(&metrics, omega);
                let (np, nv) = self.results.basins.as_ref()?.size;
                let g = (fitted(p.from, p.to, np), fitted(v.from, v.to, nv));
                let view = self.results.basins.as_mut()?;
                view.grids = Some(g);
                view.cell = (g.0.len() / 2, g.1.len() / 2);
                g
            }
        };
        let branches = self.branches().to_vec();
        let view = self.results.basins.as_mut()?;
        (view.basins, view.done, view.failed) = (None, false, None);
        (view.first_ms, view.elapsed_ms) = (None, None);
        self.jobs.began.basins = Some(std::time::Instant::now());
        Some(Effect::Basin(BasinJob {
            generation: self.jobs.tickets.issue(Lane::Basin),
            params: self.setup.params.clone(),
            settings: BasinSettings {
                sweep: self.setup.settings.clone(),
                threads: BASIN_THREADS,
                ..BasinSettings::default()
            },
            omega,
            p: grids.0,
            v: grids.1,
            branches,
        }))
    }

    /// The job a waiting view asks for once the sweeps reach its ω.
    pub(super) fn waiting_basin_job(&mut self) -> Option<Effect> {
        let waiting = self.results.basins.as_ref()?.grids.is_none();
        if waiting { self.basin_job() } else { None }
    }

    pub(super) fn on_basins(&mut self, basins: Basins, done: bool, elapsed_ms: u64) -> bool {
        let Some(v) = self.results.basins.as_mut() else {
            return false;
        };
        let any = basins.attractors.iter().any(|a| a.kind.attracts());
        if any && v.first_ms.is_none() {
            v.first_ms = Some(elapsed_ms);
        }
        v.basins = Some(basins);
        v.done = done;
        if done {
            v.elapsed_ms = Some(elapsed_ms);
        }
        true
    }

    pub(super) fn on_basins_failed(&mut self, f: Failure) -> bool {
        if !self.basins_shown() {
            return false;
        }
        self.error(format!("basins: {f}"));
        if let Some(v) = self.results.basins.as_mut() {
            v.failed = Some(f);
        }
        true
    }

    /// Arrows over the basin map: the crosshair one node along p or v.
    pub(super) fn move_basin_cell(&mut self, dp: i64, dv: i64) {
        let Some(v) = self.results.basins.as_mut() else {
            return;
        };
        let Some((p, vg)) = v.grids else {
            return;
        };
        let step = |i: usize, d: i64, n: usize| (i as i64 + d).clamp(0, n as i64 - 1) as usize;
        v.cell = (step(v.cell.0, dp, p.len()), step(v.cell.1, dv, vg.len()));
        if let Some(text) = self.basin_cell_text() {
            self.info(text);
        }
    }

    /// The crosshair's cell: its initial state, the attractor it settles on
    /// and that one's F RMS (the nearest done coarser node's while the cell
    /// is not done).
    pub fn basin_cell_text(&self) -> Option<String> {
        let v = self.results.basins.as_ref()?;
        let (p, vg) = v.grids?;
        let (i, j) = v.cell;
        let (p0, v0) = (p.omega(i), vg.omega(j));
        let num = crate::tui::rows::num;
        let at = format!("p0 {} v0 {}", num(p0), num(v0));
        let Some(b) = &v.basins else {
            return Some(format!("{at}: not solved yet"));
        };
        let label = label_at(b, i, j);
        let what = match label {
            None => "not solved yet".into(),
            Some(hypoid_core::basin::NO_ATTRACTOR) => "no attractor within the budget".into(),
            Some(hypoid_core::basin::DIVERGED) => "diverged".into(),
            Some(l) => match b.attractor(l) {
                Some(a) => format!(
                    "attractor {l}, F RMS {:.6} ({})",
                    a.metrics.f_rms,
                    hypoid_core::names::Named::name(a.impact)
                ),
                None => format!("attractor {l}"),
            },
        };
        Some(format!("{at}: {what}"))
    }

    /// `e` in the basin view: the cells as `hypoid basins` writes them,
    /// after the `#` lines saying what made them.
    pub(super) fn export_basins(&mut self) {
        let Some(v) = &self.results.basins else {
            return;
        };
        let Some(b) = v.basins.as_ref().filter(|_| v.done) else {
            return self.error("the basins are not done yet: e exports them once they are");
        };
        let mut meta = hypoid_core::export::Meta::new(
            &self.case.name,
            &self.case.preset.title,
            &self.setup.params,
            &self.setup.settings,
        );
        meta.extra = Some(serde_json::json!({
            "omega": b.omega,
            "p": format!("{}:{}:{}", b.p.from, b.p.to, b.p.step),
            "v": format!("{}:{}:{}", b.v.from, b.v.to, b.v.step),
        }));
        let text = meta.csv_lines() + &hypoid_core::export::basins_csv(b);
        let file = crate::tui::files::export_basins(&self.out_dir, &self.case.name, b.omega, text);
        let done = format!("exported the {} basin cells to", b.cells.len());
        self.ask(file, done);
    }
}

/// The label drawn at node (i, j): its own once done, else that of the
/// nearest done node of a coarser level (strides of powers of two, as the
/// core orders them); `None` while none is.
pub fn label_at(b: &Basins, i: usize, j: usize) -> Option<i32> {
    let (np, nv) = (b.p.len(), b.v.len());
    let mut s = 1;
    while s <= np.max(nv) {
        let (ci, cj) = (i / s * s, j / s * s);
        // the nearer of the coarse node below and the one above
        let ci = if i - ci > s / 2 && ci + s < np {
            ci + s
        } else {
            ci
        };
        let cj = if j - cj > s / 2 && cj + s < nv {
            cj + s
        } else {
            cj
        };
        if let Some(c) = b.cells.get(cj * np + ci).filter(|c| c.is_done()) {
            return Some(c.attractor);
        }
        s *= 2;
    }
    None
}
