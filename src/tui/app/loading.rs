//! Loading a preset into the explorer: at start-up and from the picker.

use super::jobs::Jobs;
use super::undo::Changes;
use super::{App, Case, ChartView, Editing, Effect, Focus, Hits, Messages, Results, TraceState};
use crate::tui::keymap::Keymap;
use crate::tui::keys::Action;
use crate::tui::picker::Picked;
use crate::tui::rows::{self, Setup};
use crate::tui::sweeps::Sweeps;
use crate::tui::theme::MarkerKind;
use hypoid_core::preset::{PresetError, Warning};
use hypoid_core::{Direction, DownStart, Grid, Metric, Preset, SweepSettings};
use std::path::PathBuf;

fn setup_of(preset: &Preset) -> Setup {
    Setup {
        params: preset.params.clone(),
        settings: SweepSettings {
            grid: preset.grid,
            ..SweepSettings::default()
        },
        metric: Metric::FRms,
        map: None,
        gear: preset.gear.clone(),
    }
}

impl App {
    /// An explorer on a preset (embedded name or RON path); call
    /// [`App::restart`] to get its first sweep.
    pub fn load(source: &str) -> Result<App, PresetError> {
        let loaded = Preset::load_with_warnings(source)?;
        let preset = loaded.preset;
        let rows = rows::all(preset.gear.is_some());
        let steps = rows.iter().map(|r| r.default_step()).collect();
        let mut app = App {
            case: Case {
                name: String::new(),
                original: setup_of(&preset),
                preset: preset.clone(),
            },
            setup: setup_of(&preset),
            edit: Editing {
                rows,
                steps,
                selected: 0,
                focus: Focus::Params,
                editor: None,
            },
            overlay: None,
            chart: ChartView {
                cursor: 0,
                branch: Direction::Up,
                si: preset.gear.is_some(),
                zoom: None,
                log_y: false,
                spectrum: None,
                waterfall: None,
                show_ltv: false,
                marker: MarkerKind::Braille,
            },
            results: Results {
                main: Sweeps::default(),
                ltv: Sweeps::default(),
                pins: Vec::new(),
                continuation: super::Continuation::Hidden,
                orbits: super::Orbits::Hidden,
                map_view: None,
                basins: None,
                stability: None,
                trace: TraceState::Empty,
            },
            messages: Messages::default(),
            hits: Hits::default(),
            quit: false,
            suspend: false,
            out_dir: PathBuf::from("."),
            keys: Keymap::default(),
            changes: Changes::default(),
            jobs: Jobs::default(),
        };
        app.adopt(loaded.name, preset);
        app.warn(&loaded.warnings);
        Ok(app)
    }

    /// What the preset gives that its model does not read, as messages
    /// (the last on the status line, every one under `m`).
    fn warn(&mut self, warnings: &[Warning]) {
        for w in warnings {
            self.error(format!("warning: {w}"));
        }
    }

    /// Where the down sweep starts, for this case and every one opened
    /// after it (call [`App::restart`] to sweep again).
    pub fn set_down_start(&mut self, d: DownStart) {
        self.case.original.settings.down_start = d;
        self.setup.settings.down_start = d;
    }

    /// Takes a freshly loaded preset over (keeps steps, focus, pins, and
    /// where the down sweep starts).
    fn adopt(&mut self, name: String, preset: Preset) {
        self.case.name = name;
        // (the changes were of the old case)
        self.changes.clear();
        let down_start = self.setup.settings.down_start;
        self.case.original = setup_of(&preset);
        self.setup = self.case.original.clone();
        self.set_down_start(down_start);
        // (the map, if shown, is of the old case)
        self.results.map_view = None;
        self.edit.rows = rows::all(self.setup.gear.is_some());
        self.edit.steps = self.edit.rows.iter().map(|r| r.default_step()).collect();
        self.edit.selected = self.edit.selected.min(self.edit.rows.len() - 1);
        self.chart.show_ltv = preset.compare_ltv;
        self.chart.si = preset.gear.is_some();
        let grid = self.setup.settings.grid;
        let focus_omega = preset.trace_omegas.first().copied().unwrap_or(1.0);
        self.chart.cursor = nearest_index(&grid, focus_omega);
        self.chart.zoom = None;
        self.case.preset = preset;
        self.results.trace = TraceState::Empty;
    }

    pub(super) fn update_picker(&mut self, action: Action) -> Vec<Effect> {
        let Some(p) = self.picker_mut() else {
            return Vec::new();
        };
        match p.update(action) {
            Picked::Stay => Vec::new(),
            Picked::Close => {
                self.close_picker();
                Vec::new()
            }
            Picked::Load(source) => self.load_preset(&source),
        }
    }

    /// Loads a preset and starts its sweep; on failure the picker stays open.
    pub fn load_preset(&mut self, source: &str) -> Vec<Effect> {
        match Preset::load_with_warnings(source) {
            Ok(loaded) => {
                self.close_picker();
                self.adopt(loaded.name, loaded.preset);
                self.info(format!("loaded {}", self.case.name));
                self.warn(&loaded.warnings);
                self.restart()
            }
            Err(e) => {
                self.error(e.to_string());
                Vec::new()
            }
        }
    }
}

/// Grid index nearest to `omega`.
pub(crate) fn nearest_index(grid: &Grid, omega: f64) -> usize {
    let i = ((omega - grid.from) / grid.step).round();
    (i.max(0.0) as usize).min(grid.len().saturating_sub(1))
}
