//! The explorer's state and its transitions. Pure apart from reading presets
//! and writing the files the user asks for: no terminal, no threads. Input
//! becomes an [`Action`], `update` changes the state and returns the
//! [`Effect`]s (jobs) for the worker; worker reports come back through
//! `on_report`, which drops every report whose ticket is not the newest.

mod basin;
mod continuation;
mod editor;
mod figure;
mod jobs;
mod loading;
mod map;
mod messages;
mod mouse;
mod nav;
mod orbits;
mod outputs;
mod overlay;
mod pins;
mod prompt;
mod stability;
mod state;
mod through;
mod undo;
mod waterfall;
mod zoom;

use loading::nearest_index;

use super::keymap::Keymap;
use super::keys::{Action, Mode};
use super::picker::Picker;
use super::rows::{self, Row, Setup};
pub use super::sweeps::{Board, DIRECTIONS, Progress, RunState, Sweeps};
pub use crate::worker::Effect;
use crate::worker::{Curve, Failure, Lane, Ticket};
pub use basin::{BasinView, LEGEND_ROWS, fitted, label_at as basin_label_at};
pub use continuation::Continuation;
pub use editor::Editor;
use hypoid_core::names::Named;
use hypoid_core::{Direction, Trace};
use jobs::Jobs;
pub use jobs::{Began, Job, Tickets};
pub(crate) use loading::nearest_index as nearest_grid_index;
pub use map::{MapRow, MapView, fill_order};
pub use mouse::Hits;
pub use orbits::Orbits;
pub use overlay::Overlay;
pub use pins::{MAX_PINS, Pin};
pub use prompt::Prompt;
use ratatui::crossterm::event::{KeyEvent, KeyModifiers};
pub use stability::{STABILITY_SAMPLES, STABILITY_SEED, StabilityView};
pub use state::{Case, ChartView, Editing, Messages, Results};
use std::path::{Path, PathBuf};
pub use undo::Changes;
pub use waterfall::{amplitude_text, kind_text, signal_name};
pub use zoom::Window;

/// Periods and samples per period of the trace panel.
pub const TRACE_PERIODS: u32 = 4;
pub const TRACE_SAMPLES: usize = 96;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Focus {
    Params,
    Chart,
}

#[derive(Clone, Debug, PartialEq)]
pub enum TraceState {
    Empty,
    Pending { omega: f64, direction: Direction },
    Ready { direction: Direction, trace: Trace },
    Failed(Failure),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    pub text: String,
    pub error: bool,
}

pub struct App {
    pub case: Case,
    pub setup: Setup,
    pub edit: Editing,
    /// What covers the chart, if anything.
    overlay: Option<Overlay>,
    pub chart: ChartView,
    pub results: Results,
    pub messages: Messages,
    /// Where the last frame drew what the mouse can click.
    pub hits: Hits,
    pub quit: bool,
    /// Ctrl-Z was pressed: the event loop suspends the explorer.
    pub suspend: bool,
    /// Where `s` and `e` write.
    pub out_dir: PathBuf,
    /// The key table in effect (the config file may rebind keys).
    pub keys: Keymap,
    /// The parameter changes `z` undoes and `Z` redoes.
    pub changes: Changes,
    /// What was asked of the worker, and how far it is.
    jobs: Jobs,
}

impl App {
    /// The newest ticket of `lane`: its reports are the ones taken.
    pub fn ticket(&self, lane: Lane) -> Ticket {
        self.jobs.tickets.current(lane)
    }

    pub fn progress(&self, curve: Curve, dir: Direction) -> &Progress {
        self.jobs.progress.get(curve, dir)
    }

    pub fn board(&self) -> &Board {
        &self.jobs.progress
    }

    pub fn sweeps(&self, curve: Curve) -> &Sweeps {
        match curve {
            Curve::Main => &self.results.main,
            Curve::Ltv => &self.results.ltv,
        }
    }

    fn sweeps_mut(&mut self, curve: Curve) -> &mut Sweeps {
        match curve {
            Curve::Main => &mut self.results.main,
            Curve::Ltv => &mut self.results.ltv,
        }
    }

    pub fn row(&self) -> Row {
        self.edit.rows[self.edit.selected]
    }

    pub fn step(&self) -> f64 {
        self.edit.steps[self.edit.selected]
    }

    pub fn is_modified(&self) -> bool {
        self.edit
            .rows
            .iter()
            .any(|r| r.changed(&self.setup, &self.case.original))
    }

    pub fn grid_len(&self) -> usize {
        self.setup.settings.grid.len()
    }

    /// The SI scales the chart is drawn with (`u` on, a gear section), if
    /// it is.
    pub fn si_scales(&self) -> Option<hypoid_core::units::Scales> {
        let gear = self.setup.gear.as_ref().filter(|_| self.chart.si);
        gear.map(hypoid_core::units::GearData::scales)
    }

    pub fn cursor_omega(&self) -> f64 {
        self.setup.settings.grid.omega(self.chart.cursor)
    }

    pub fn is_solving(&self) -> bool {
        self.jobs.progress.is_solving()
    }

    pub fn on_key(&mut self, ev: &KeyEvent) -> Vec<Effect> {
        // Esc then a key, sent fast (as SSH does), reads as Alt+key: that is
        // Esc (closing the editor or an overlay), then the key on its own,
        // never a typed letter
        if ev.modifiers.contains(KeyModifiers::ALT) {
            if self.mode() != Mode::Normal {
                self.update(Action::Close);
            }
            let plain = KeyEvent::new(ev.code, ev.modifiers - KeyModifiers::ALT);
            return self.on_key(&plain);
        }
        match self.keys.action_for(self.mode(), ev) {
            Some(a) => self.update(a),
            None => Vec::new(),
        }
    }

    /// Pasted text (bracketed paste): into the value being typed, capped; in
    /// any other mode it is ignored, with a hint, so that a stray paste does
    /// not run as keys.
    pub fn on_paste(&mut self, text: &str) {
        let Some(ed) = self.edit.editor.as_mut() else {
            self.info("paste ignored: press Enter on a row to type a value");
            return;
        };
        let clean: String = text.chars().filter(|c| !c.is_control()).collect();
        let cut = ed.paste(&clean);
        if cut {
            self.error(format!("paste cut to {} characters", editor::MAX_TEXT));
        }
    }

    pub fn update(&mut self, action: Action) -> Vec<Effect> {
        if action == Action::Quit {
            self.quit = true;
            return Vec::new();
        }
        match self.mode() {
            Mode::Help => {
                self.update_help(action);
                Vec::new()
            }
            Mode::Picker | Mode::Filter => self.update_picker(action),
            Mode::Prompt => self.update_prompt(action),
            Mode::Messages => {
                if action == Action::Close {
                    self.overlay = None;
                }
                Vec::new()
            }
            Mode::Pins => {
                self.update_pins(action);
                Vec::new()
            }
            Mode::Edit => self.update_editor(action),
            Mode::Normal => self.update_normal(action),
        }
    }

    fn update_normal(&mut self, action: Action) -> Vec<Effect> {
        let n_rows = self.edit.rows.len();
        match action {
            Action::Quit => self.quit = true,
            Action::Help => self.open(Overlay::Help { page: 0 }),
            Action::Up | Action::Down | Action::Left | Action::Right
                if self.edit.focus == Focus::Chart && self.basins_shown() =>
            {
                let (dp, dv) = match action {
                    Action::Left => (-1, 0),
                    Action::Right => (1, 0),
                    Action::Up => (0, 1),
                    _ => (0, -1),
                };
                self.move_basin_cell(dp, dv);
            }
            Action::Up | Action::Down if self.edit.focus == Focus::Chart && self.map_shown() => {
                return self.move_map_cursor(if action == Action::Up { 1 } else { -1 });
            }
            Action::Up => self.edit.selected = (self.edit.selected + n_rows - 1) % n_rows,
            Action::Down => self.edit.selected = (self.edit.selected + 1) % n_rows,
            Action::Left | Action::Right => {
                let dir = if action == Action::Left { -1 } else { 1 };
                return match self.edit.focus {
                    Focus::Params => self.nudge(dir),
                    Focus::Chart => self.move_cursor(i64::from(dir)),
                };
            }
            Action::StepShrink | Action::StepGrow => {
                let row = self.row();
                if row.is_choice() {
                    self.info(format!("{} is a choice: ←/→ go through it", row.label()));
                } else {
                    let s = row.rescale_step(self.step(), action == Action::StepGrow);
                    self.edit.steps[self.edit.selected] = s;
                    self.info(format!("{} step {}", row.label(), rows::num(s)));
                }
            }
            Action::Edit => self.edit.editor = Some(Editor::new(self.row().edit_text(&self.setup))),
            Action::Restore => {
                let row = self.row();
                // the step goes back to the row's own too
                self.edit.steps[self.edit.selected] = row.default_step();
                let restored = row.restore(&self.setup, &self.case.original);
                self.info(format!(
                    "{} restored to {}",
                    row.label(),
                    row.value(&restored)
                ));
                return self.apply(row, restored);
            }
            Action::Focus => {
                self.edit.focus = match self.edit.focus {
                    Focus::Params => Focus::Chart,
                    Focus::Chart => Focus::Params,
                }
            }
            Action::Branch => {
                self.chart.branch = self.chart.branch.reverse();
                self.info(format!(
                    "trace follows the {} sweep",
                    self.chart.branch.name()
                ));
                return self.request_trace().into_iter().collect();
            }
            Action::Picker => {
                let dirs = [Path::new("presets"), self.out_dir.as_path()];
                self.open(Overlay::Picker(Picker::open(&dirs, &self.case.name)));
            }
            Action::Save => self.save(),
            Action::Export if self.basins_shown() => self.export_basins(),
            Action::Export if self.map_shown() => self.export_map(),
            Action::Export if self.waterfall_shown() => self.export_waterfall(),
            Action::Export => self.export(),
            Action::Pin => self.pin(),
            Action::PinList => self.open(Overlay::Pins { selected: 0 }),
            Action::Continuation => return self.toggle_continuation(),
            Action::ContinueHere => return self.continue_here(),
            Action::Orbits => return self.toggle_orbits(),
            Action::Map if self.waterfall_shown() => {
                self.error("map: leave the waterfall first (W)");
            }
            Action::Map => return self.toggle_map(),
            Action::Basins => return self.toggle_basins(),
            Action::Close if self.basins_shown() => return self.toggle_basins(),
            Action::Waterfall => return self.toggle_waterfall(),
            Action::Close if self.waterfall_shown() => return self.toggle_waterfall(),
            Action::Spectrum if self.waterfall_shown() => self.switch_waterfall_signal(),
            Action::Figure if self.waterfall_shown() && !self.basins_shown() => {
                self.info("the waterfall as a figure: use `hypoid figure --waterfall`");
            }
            Action::Stability => return self.toggle_stability(),
            Action::Figure => self.figure(),
            Action::Messages => self.open(Overlay::Messages),
            Action::Units => match &self.setup.gear {
                None => self.error("no gear section in this preset: the model's units only"),
                Some(_) => {
                    self.chart.si = !self.chart.si;
                    let which = if self.chart.si {
                        "SI: pinion rpm, N, µm"
                    } else {
                        "the model's"
                    };
                    self.info(format!("units: {which}"));
                }
            },
            Action::Suspend => self.suspend = true,
            Action::Home => return self.jump(nav::Jump::First),
            Action::End => return self.jump(nav::Jump::Last),
            Action::PageUp => return self.jump(nav::Jump::PageBack),
            Action::PageDown => return self.jump(nav::Jump::PageOn),
            Action::NextTrace => return self.next_trace_omega(),
            Action::NextMetric => return self.next_metric(),
            Action::ZoomIn => self.zoom_by(true),
            Action::ZoomOut => self.zoom_by(false),
            Action::ZoomReset => self.zoom_reset(),
            Action::PanLeft => self.pan(-1),
            Action::PanRight => self.pan(1),
            Action::LogY => self.toggle_log_y(),
            Action::Spectrum => return self.cycle_spectrum(),
            Action::Undo => return self.undo(),
            Action::Redo => return self.redo(),
            Action::Remove | Action::Filter => {}
            Action::Ltv => {
                self.chart.show_ltv = !self.chart.show_ltv;
                let on = if self.chart.show_ltv {
                    "shown"
                } else {
                    "hidden"
                };
                self.info(format!("LTV counterpart {on}"));
                let rerun_main = !self.jobs.progress.complete(Curve::Main);
                return self.submit(rerun_main);
            }
            Action::Close | Action::Confirm | Action::Backspace | Action::Type(_) => {}
        }
        Vec::new()
    }

    /// Takes an accepted setup, undoably; a change that affects the solution
    /// resweeps.
    fn apply(&mut self, row: Row, next: Setup) -> Vec<Effect> {
        if next == self.setup {
            return Vec::new();
        }
        self.changes.record(row, self.setup.clone());
        self.take(row, next)
    }

    /// Takes a setup that `row` changed, as `apply` does, but not undoably.
    fn take(&mut self, row: Row, next: Setup) -> Vec<Effect> {
        let omega = self.cursor_omega();
        let grid_changed = next.settings.grid != self.setup.settings.grid;
        self.setup = next;
        if grid_changed {
            self.chart.cursor = nearest_index(&self.setup.settings.grid, omega);
            self.chart.zoom = None;
        }
        if row.ignored(&self.setup) {
            self.info(format!(
                "{} = {}: the {} model ignores it, nothing to re-solve",
                row.label(),
                row.value(&self.setup),
                self.setup.params.model.name()
            ));
        }
        if matches!(row, Row::MapFrom | Row::MapTo) {
            self.map_job().into_iter().collect()
        } else if row.resweeps(&self.setup) {
            self.restart()
        } else {
            Vec::new()
        }
    }
}
