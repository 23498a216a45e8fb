//! The map view (`M`): the chart becomes a map of the selected parameter
//! (y) against ω, one row per y value, each an up and a down sweep. The
//! worker fills it coarse rows first; the boundary curves follow. Moving
//! the crosshair along y makes that row the current value, so the response
//! chart of that row is `M` away. Only a change of anything but y solves
//! the map again.

use super::{App, Effect};
use crate::tui::rows::{self, MapRange, Row};
use crate::worker::{Failure, Lane, MapJob};
use hypoid_core::map::Map;
use hypoid_core::{Boundary, Direction, Params, SweepPoint, SweepSettings};

/// A solved row: both sweeps, each in its own order.
#[derive(Clone, Debug, PartialEq)]
pub struct MapRow {
    pub up: Vec<SweepPoint>,
    pub down: Vec<SweepPoint>,
}

impl MapRow {
    /// The point of sweep `dir` at grid index `i` (counted upwards).
    pub fn at(&self, dir: Direction, i: usize) -> Option<&SweepPoint> {
        let n = self.up.len();
        match dir {
            Direction::Up => self.up.get(i),
            Direction::Down => n.checked_sub(i + 1).and_then(|j| self.down.get(j)),
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct MapView {
    /// What was solved: the setup with y left out (see [`key`]).
    pub map: Map,
    pub rows: Vec<Option<MapRow>>,
    /// Milliseconds to the coarse pass and to the whole map.
    pub coarse_ms: Option<u64>,
    pub done_ms: Option<u64>,
    pub boundaries: Option<Result<Vec<Boundary>, Failure>>,
}

/// The rows in the order they are solved: every 8th (and the last) first,
/// then every 4th, 2nd, all. The first pass is the coarse one.
pub fn fill_order(n: usize) -> (Vec<usize>, usize) {
    let mut seen = vec![false; n];
    let mut order = Vec::with_capacity(n);
    let mut coarse = 0;
    for stride in [8, 4, 2, 1] {
        let pass = (0..n).step_by(stride).chain(n.checked_sub(1));
        for r in pass {
            if !seen[r] {
                seen[r] = true;
                order.push(r);
            }
        }
        if stride == 8 {
            coarse = order.len();
        }
    }
    (order, coarse)
}

/// The map of a setup: its parameters with y at a fixed value, so that
/// moving along y leaves it the same.
fn key(params: &Params, settings: &SweepSettings, range: MapRange, title: &str) -> Map {
    let mut params = params.clone();
    params.set(range.param, range.from);
    Map {
        title: title.into(),
        params,
        settings: settings.clone(),
        y: range.axis(),
        units: None,
    }
}

impl App {
    pub fn map_shown(&self) -> bool {
        self.setup.map.is_some()
    }

    pub(super) fn toggle_map(&mut self) -> Vec<Effect> {
        if self.map_shown() {
            self.setup.map = None;
            self.results.map_view = None;
            self.edit.rows = rows::all(self.setup.gear.is_some());
            self.edit.selected = self.edit.selected.min(self.edit.rows.len() - 1);
            self.info("frequency response");
            return Vec::new();
        }
        let Row::Param(param) = self.row() else {
            self.error("select a parameter (↑/↓) to map it against ω");
            return Vec::new();
        };
        let mut next = self.setup.clone();
        // as many rows as the chart's panel shows half-block cells
        let cells = self.hits.chart.get().map(|(r, _)| 2 * r.height as usize);
        next.map = Some(MapRange::around(param, self.setup.params.get(param)).fitted(cells));
        if let Err(e) = rows::check(&next) {
            self.error(format!("no map of {}: {e}", param.spec().label));
            return Vec::new();
        }
        self.setup = next;
        self.edit.rows = rows::with_map(self.setup.gear.is_some());
        self.edit
            .steps
            .resize(self.edit.rows.len(), Row::MapFrom.default_step());
        self.info(format!(
            "{0}×ω map: ↑/↓ on the chart (Tab) move along {0}; M goes back",
            param.spec().label
        ));
        self.map_job().into_iter().collect()
    }

    /// A new map job when the map shown is not of the current setup.
    pub(super) fn map_job(&mut self) -> Option<Effect> {
        let range = self.setup.map?;
        let map = key(
            &self.setup.params,
            &self.setup.settings,
            range,
            &self.case.preset.title,
        );
        if self.results.map_view.as_ref().is_some_and(|v| v.map == map) {
            return None;
        }
        let generation = self.jobs.tickets.issue(Lane::Map);
        self.jobs.began.map = Some(std::time::Instant::now());
        let n = map.y.len();
        let (order, coarse) = fill_order(n);
        self.results.map_view = Some(MapView {
            map: map.clone(),
            rows: vec![None; n],
            coarse_ms: None,
            done_ms: None,
            boundaries: None,
        });
        Some(Effect::Map(MapJob {
            generation,
            map,
            order,
            coarse,
        }))
    }

    /// The row the current value of y is nearest to.
    pub fn map_cursor(&self) -> Option<usize> {
        let v = self.results.map_view.as_ref()?;
        Some(v.map.y.nearest_row(self.setup.params.get(v.map.y.param)))
    }

    /// ↑/↓ on the map: the next row's value becomes the parameter's.
    pub(super) fn move_map_cursor(&mut self, dir: i32) -> Vec<Effect> {
        let (Some(v), Some(i)) = (&self.results.map_view, self.map_cursor()) else {
            return Vec::new();
        };
        let last = v.map.y.len() as i64 - 1;
        let j = (i as i64 + i64::from(dir)).clamp(0, last) as usize;
        let (param, value) = (v.map.y.param, v.map.y.value(j));
        let mut next = self.setup.clone();
        next.params.set(param, value);
        self.info(format!("{} = {}", param.spec().label, rows::num(value)));
        self.apply(Row::Param(param), next)
    }

    // (the view of a current ticket is the one it was issued with: a new
    // view is a new ticket)
    pub(super) fn on_map_row(&mut self, row: usize, solved: MapRow) -> bool {
        match self.results.map_view.as_mut() {
            Some(v) if row < v.rows.len() => {
                v.rows[row] = Some(solved);
                true
            }
            _ => false,
        }
    }

    pub(super) fn on_map_done(&mut self, coarse_ms: u64, done_ms: u64) -> bool {
        match self.results.map_view.as_mut() {
            Some(v) => {
                v.coarse_ms = Some(coarse_ms);
                v.done_ms = Some(done_ms);
                self.jobs.began.boundaries = Some(std::time::Instant::now());
                true
            }
            _ => false,
        }
    }

    pub(super) fn on_map_boundaries(&mut self, result: Result<Vec<Boundary>, Failure>) -> bool {
        match self.results.map_view.as_mut() {
            Some(v) => {
                v.boundaries = Some(result);
                true
            }
            _ => false,
        }
    }

    /// `e` in map view: the solved rows as the CSV `hypoid map` writes.
    pub(super) fn export_map(&mut self) {
        let Some(v) = &self.results.map_view else {
            return;
        };
        let solved: Vec<(usize, &MapRow)> = v
            .rows
            .iter()
            .enumerate()
            .filter_map(|(r, m)| m.as_ref().map(|m| (r, m)))
            .collect();
        if solved.len() < v.rows.len() {
            return self.error(format!(
                "the map is not done yet ({} of {} rows)",
                solved.len(),
                v.rows.len()
            ));
        }
        let map = &v.map;
        let mut text: String = map
            .meta(hypoid_core::map::Shard::WHOLE)
            .iter()
            .map(|l| format!("{l}\n"))
            .collect();
        text += &hypoid_core::map::header(map);
        for (r, m) in solved {
            text += &hypoid_core::map::row_csv(map, r, &m.up, &m.down);
        }
        let done = format!("exported the {}-row map to", v.rows.len());
        let file = crate::tui::files::export_map(&self.out_dir, &self.case.name, map, text);
        self.ask(file, done);
    }
}
