//! The explorer's state and its transitions. Pure apart from reading presets
//! and writing the files the user asks for: no terminal, no threads. Input
//! becomes an [`Action`], `update` changes the state and returns the
//! [`Effect`]s (jobs) for the worker; worker reports come back through
//! `on_report`, which drops everything from an older generation.

use super::keys::{self, Action, Mode};
use super::rows::{self, Row, Setup};
use super::theme::MarkerKind;
use crate::export;
use crate::preset::{self, Preset};
use crate::sweep::trace::Trace;
use crate::sweep::{Direction, Status, SweepPoint, SweepSettings};
use crate::worker::{Curve, Report, SweepJob, TraceJob};
use ratatui::crossterm::event::{KeyEvent, MouseEvent, MouseEventKind};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Periods and samples per period of the trace panel.
pub const TRACE_PERIODS: u32 = 4;
pub const TRACE_SAMPLES: usize = 96;

/// Work for the solver threads.
#[derive(Clone, Debug)]
pub enum Effect {
    Sweep(SweepJob),
    Trace(TraceJob),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Focus {
    Params,
    Chart,
}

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

/// Both sweeps of one curve, each in the order it was solved.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Sweeps {
    pub up: Vec<SweepPoint>,
    pub down: Vec<SweepPoint>,
}

impl Sweeps {
    pub fn get(&self, dir: Direction) -> &[SweepPoint] {
        match dir {
            Direction::Up => &self.up,
            Direction::Down => &self.down,
        }
    }
    fn get_mut(&mut self, dir: Direction) -> &mut Vec<SweepPoint> {
        match dir {
            Direction::Up => &mut self.up,
            Direction::Down => &mut self.down,
        }
    }
    pub fn is_empty(&self) -> bool {
        self.up.is_empty() && self.down.is_empty()
    }
    /// The point of a sweep at grid index `i` (counted upwards) of `n`.
    pub fn at(&self, dir: Direction, i: usize, n: usize) -> Option<&SweepPoint> {
        match dir {
            Direction::Up => self.up.get(i),
            Direction::Down => self.down.get(n.checked_sub(i + 1)?),
        }
    }
}

/// A line of the preset picker.
#[derive(Clone, Debug)]
pub struct PickerEntry {
    /// What [`Preset::load`] takes: an embedded name or a file path.
    pub source: String,
    pub name: String,
    /// The title, or why the file does not load.
    pub title: Result<String, String>,
}

#[derive(Clone, Debug)]
pub struct Picker {
    pub entries: Vec<PickerEntry>,
    pub selected: usize,
}

#[derive(Clone, Debug)]
pub struct Editor {
    pub text: String,
    /// The first character typed replaces the proposed text.
    fresh: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub enum TraceState {
    Empty,
    Pending { omega: f64, direction: Direction },
    Ready { direction: Direction, trace: Trace },
    Failed(String),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    pub text: String,
    pub error: bool,
}

pub struct App {
    /// Name of the loaded preset (file stem for a file).
    pub preset_name: String,
    pub preset: Preset,
    /// The preset's setup: what `r` restores and "changed" compares with.
    pub original: Setup,
    pub setup: Setup,
    pub rows: Vec<Row>,
    pub steps: Vec<f64>,
    pub selected: usize,
    pub focus: Focus,
    /// Grid index (counted upwards) of the frequency cursor.
    pub cursor: usize,
    /// Which sweep's branch the trace panel follows.
    pub branch: Direction,
    pub editor: Option<Editor>,
    pub picker: Option<Picker>,
    pub help: bool,
    pub generation: u64,
    pub main: Sweeps,
    pub ltv: Sweeps,
    pub pinned: Option<Sweeps>,
    pub show_ltv: bool,
    progress: [[Progress; 2]; 2],
    pub trace: TraceState,
    pub trace_generation: u64,
    trace_key: Option<(u64, Direction, usize)>,
    pub message: Option<Message>,
    pub quit: bool,
    /// Where `s` and `e` write.
    pub out_dir: PathBuf,
    pub marker: MarkerKind,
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

pub const DIRECTIONS: [Direction; 2] = [Direction::Up, Direction::Down];

fn setup_of(preset: &Preset) -> Setup {
    Setup {
        params: preset.params.clone(),
        settings: SweepSettings {
            grid: preset.grid,
            ..SweepSettings::default()
        },
        metric: 0,
    }
}

impl App {
    /// An explorer on a preset (embedded name or RON path); call
    /// [`App::restart`] to get its first sweep.
    pub fn load(source: &str) -> Result<App, String> {
        let (name, preset) = Preset::load(source).map_err(|e| e.to_string())?;
        let rows = rows::all();
        let steps = rows.iter().map(|r| r.default_step()).collect();
        let mut app = App {
            preset_name: String::new(),
            original: setup_of(&preset),
            setup: setup_of(&preset),
            preset: preset.clone(),
            rows,
            steps,
            selected: 0,
            focus: Focus::Params,
            cursor: 0,
            branch: Direction::Up,
            editor: None,
            picker: None,
            help: false,
            generation: 0,
            main: Sweeps::default(),
            ltv: Sweeps::default(),
            pinned: None,
            show_ltv: false,
            progress: Default::default(),
            trace: TraceState::Empty,
            trace_generation: 0,
            trace_key: None,
            message: None,
            quit: false,
            out_dir: PathBuf::from("."),
            marker: MarkerKind::Braille,
        };
        app.adopt(name, preset);
        Ok(app)
    }

    /// Takes a freshly loaded preset over (keeps steps, focus, pins).
    fn adopt(&mut self, name: String, preset: Preset) {
        self.preset_name = name;
        self.original = setup_of(&preset);
        self.setup = self.original.clone();
        self.show_ltv = preset.compare_ltv;
        let grid = self.setup.settings.grid;
        let focus_omega = preset.trace_omegas.first().copied().unwrap_or(1.0);
        self.cursor = nearest_index(&grid, focus_omega);
        self.preset = preset;
        self.trace = TraceState::Empty;
    }

    pub fn mode(&self) -> Mode {
        if self.help {
            Mode::Help
        } else if self.picker.is_some() {
            Mode::Picker
        } else if self.editor.is_some() {
            Mode::Edit
        } else {
            Mode::Normal
        }
    }

    pub fn progress(&self, curve: Curve, dir: Direction) -> &Progress {
        &self.progress[curve_index(curve)][dir_index(dir)]
    }

    fn progress_mut(&mut self, curve: Curve, dir: Direction) -> &mut Progress {
        &mut self.progress[curve_index(curve)][dir_index(dir)]
    }

    pub fn sweeps(&self, curve: Curve) -> &Sweeps {
        match curve {
            Curve::Main => &self.main,
            Curve::Ltv => &self.ltv,
        }
    }

    fn sweeps_mut(&mut self, curve: Curve) -> &mut Sweeps {
        match curve {
            Curve::Main => &mut self.main,
            Curve::Ltv => &mut self.ltv,
        }
    }

    pub fn row(&self) -> Row {
        self.rows[self.selected]
    }

    pub fn step(&self) -> f64 {
        self.steps[self.selected]
    }

    pub fn is_modified(&self) -> bool {
        self.rows
            .iter()
            .any(|r| r.changed(&self.setup, &self.original))
    }

    pub fn grid_len(&self) -> usize {
        self.setup.settings.grid.len()
    }

    pub fn cursor_omega(&self) -> f64 {
        self.setup.settings.grid.omega(self.cursor)
    }

    pub fn is_solving(&self) -> bool {
        self.progress
            .iter()
            .flatten()
            .any(|p| matches!(p.state, RunState::Running(_)))
    }

    fn complete(&self, curve: Curve) -> bool {
        DIRECTIONS
            .iter()
            .all(|&d| matches!(self.progress(curve, d).state, RunState::Done { .. }))
    }

    fn info(&mut self, text: impl Into<String>) {
        self.message = Some(Message {
            text: text.into(),
            error: false,
        });
    }

    fn error(&mut self, text: impl Into<String>) {
        self.message = Some(Message {
            text: text.into(),
            error: true,
        });
    }

    pub fn on_key(&mut self, ev: &KeyEvent) -> Vec<Effect> {
        match keys::action_for(self.mode(), ev) {
            Some(a) => self.update(a),
            None => Vec::new(),
        }
    }

    pub fn on_mouse(&mut self, ev: &MouseEvent) -> Vec<Effect> {
        let action = match (ev.kind, self.focus) {
            (MouseEventKind::ScrollUp, Focus::Params) => Action::Up,
            (MouseEventKind::ScrollDown, Focus::Params) => Action::Down,
            (MouseEventKind::ScrollUp, Focus::Chart) => Action::Right,
            (MouseEventKind::ScrollDown, Focus::Chart) => Action::Left,
            _ => return Vec::new(),
        };
        if self.mode() == Mode::Normal {
            self.update(action)
        } else {
            Vec::new()
        }
    }

    pub fn update(&mut self, action: Action) -> Vec<Effect> {
        if action == Action::Quit {
            self.quit = true;
            return Vec::new();
        }
        match self.mode() {
            Mode::Help => {
                if matches!(action, Action::Close | Action::Help) {
                    self.help = false;
                }
                Vec::new()
            }
            Mode::Picker => self.update_picker(action),
            Mode::Edit => self.update_editor(action),
            Mode::Normal => self.update_normal(action),
        }
    }

    fn update_normal(&mut self, action: Action) -> Vec<Effect> {
        let n_rows = self.rows.len();
        match action {
            Action::Quit => self.quit = true,
            Action::Help => self.help = true,
            Action::Up => self.selected = (self.selected + n_rows - 1) % n_rows,
            Action::Down => self.selected = (self.selected + 1) % n_rows,
            Action::Left | Action::Right => {
                let dir = if action == Action::Left { -1 } else { 1 };
                return match self.focus {
                    Focus::Params => self.nudge(dir),
                    Focus::Chart => self.move_cursor(dir),
                };
            }
            Action::StepShrink | Action::StepGrow => {
                let row = self.row();
                if row.is_choice() {
                    self.info(format!("{} is a choice: ←/→ go through it", row.label()));
                } else {
                    let s = row.rescale_step(self.step(), action == Action::StepGrow);
                    self.steps[self.selected] = s;
                    self.info(format!("{} step {}", row.label(), rows::num(s)));
                }
            }
            Action::Edit => {
                self.editor = Some(Editor {
                    text: self.row().edit_text(&self.setup),
                    fresh: true,
                })
            }
            Action::Restore => {
                let row = self.row();
                let restored = row.restore(&self.setup, &self.original);
                self.info(format!(
                    "{} restored to {}",
                    row.label(),
                    row.value(&restored)
                ));
                return self.apply(row, restored);
            }
            Action::Focus => {
                self.focus = match self.focus {
                    Focus::Params => Focus::Chart,
                    Focus::Chart => Focus::Params,
                }
            }
            Action::Branch => {
                self.branch = match self.branch {
                    Direction::Up => Direction::Down,
                    Direction::Down => Direction::Up,
                };
                self.info(format!("trace follows the {} sweep", self.branch.name()));
                return self.request_trace().into_iter().collect();
            }
            Action::Picker => self.open_picker(),
            Action::Save => self.save(),
            Action::Export => self.export(),
            Action::Pin => {
                if self.pinned.take().is_some() {
                    self.info("overlay removed");
                } else if self.main.is_empty() {
                    self.error("nothing to pin yet");
                } else {
                    self.pinned = Some(self.main.clone());
                    self.info("curve pinned as an overlay (c again removes it)");
                }
            }
            Action::Ltv => {
                self.show_ltv = !self.show_ltv;
                let on = if self.show_ltv { "shown" } else { "hidden" };
                self.info(format!("LTV counterpart {on}"));
                let rerun_main = !self.complete(Curve::Main);
                return self.submit(rerun_main);
            }
            Action::Close | Action::Confirm | Action::Backspace | Action::Type(_) => {}
        }
        Vec::new()
    }

    fn update_editor(&mut self, action: Action) -> Vec<Effect> {
        let Some(ed) = self.editor.as_mut() else {
            return Vec::new();
        };
        match action {
            Action::Type(c) => {
                if ed.fresh {
                    ed.text.clear();
                }
                ed.fresh = false;
                ed.text.push(c);
            }
            Action::Backspace => {
                ed.fresh = false;
                ed.text.pop();
            }
            Action::Close => self.editor = None,
            Action::Confirm => {
                let text = ed.text.clone();
                let row = self.row();
                match row.parse(&self.setup, &text) {
                    Ok(next) => {
                        self.editor = None;
                        self.info(format!("{} = {}", row.label(), row.value(&next)));
                        return self.apply(row, next);
                    }
                    // the editor stays open with the text, to fix or Esc
                    Err(e) => self.error(format!("refused: {e}")),
                }
            }
            _ => {}
        }
        Vec::new()
    }

    fn update_picker(&mut self, action: Action) -> Vec<Effect> {
        let Some(p) = self.picker.as_mut() else {
            return Vec::new();
        };
        let n = p.entries.len().max(1);
        match action {
            Action::Up => p.selected = (p.selected + n - 1) % n,
            Action::Down => p.selected = (p.selected + 1) % n,
            Action::Close => self.picker = None,
            Action::Confirm => {
                let Some(entry) = p.entries.get(p.selected).cloned() else {
                    return Vec::new();
                };
                return self.load_preset(&entry.source);
            }
            _ => {}
        }
        Vec::new()
    }

    fn open_picker(&mut self) {
        let entries = picker_entries(Path::new("presets"));
        let selected = entries
            .iter()
            .position(|e| e.name == self.preset_name)
            .unwrap_or(0);
        self.picker = Some(Picker { entries, selected });
    }

    /// Loads a preset and starts its sweep; on failure the picker stays open.
    pub fn load_preset(&mut self, source: &str) -> Vec<Effect> {
        match Preset::load(source) {
            Ok((name, preset)) => {
                self.picker = None;
                self.adopt(name, preset);
                self.info(format!("loaded {}", self.preset_name));
                self.restart()
            }
            Err(e) => {
                self.error(e.to_string());
                Vec::new()
            }
        }
    }

    fn nudge(&mut self, dir: i32) -> Vec<Effect> {
        let row = self.row();
        match row.nudge(&self.setup, dir, self.step()) {
            Ok(next) => {
                self.info(format!("{} = {}", row.label(), row.value(&next)));
                self.apply(row, next)
            }
            Err(e) => {
                self.error(format!("refused: {e}"));
                Vec::new()
            }
        }
    }

    /// Takes an accepted setup; a change that affects the solution resweeps.
    fn apply(&mut self, row: Row, next: Setup) -> Vec<Effect> {
        if next == self.setup {
            return Vec::new();
        }
        let omega = self.cursor_omega();
        let grid_changed = next.settings.grid != self.setup.settings.grid;
        self.setup = next;
        if grid_changed {
            self.cursor = nearest_index(&self.setup.settings.grid, omega);
        }
        if row.resweeps() {
            self.restart()
        } else {
            Vec::new()
        }
    }

    fn move_cursor(&mut self, dir: i32) -> Vec<Effect> {
        let last = self.grid_len().saturating_sub(1) as i64;
        self.cursor = (self.cursor as i64 + dir as i64).clamp(0, last) as usize;
        self.request_trace().into_iter().collect()
    }

    /// A new generation of every curve: the running jobs are abandoned.
    pub fn restart(&mut self) -> Vec<Effect> {
        self.submit(true)
    }

    fn submit(&mut self, rerun_main: bool) -> Vec<Effect> {
        self.generation += 1;
        let total = self.grid_len();
        let mut curves = Vec::new();
        let start = |app: &mut App, curve: Curve| {
            *app.sweeps_mut(curve) = Sweeps::default();
            for d in DIRECTIONS {
                *app.progress_mut(curve, d) = Progress {
                    done: 0,
                    total,
                    state: RunState::Running(Instant::now()),
                };
            }
        };
        if rerun_main {
            start(self, Curve::Main);
            curves.push((Curve::Main, self.setup.params.clone()));
            self.trace_key = None;
        }
        if self.show_ltv {
            if rerun_main || !self.complete(Curve::Ltv) {
                start(self, Curve::Ltv);
                curves.push((Curve::Ltv, self.setup.params.ltv_counterpart()));
            }
        } else {
            self.ltv = Sweeps::default();
            self.progress[curve_index(Curve::Ltv)] = Default::default();
        }
        vec![Effect::Sweep(SweepJob {
            generation: self.generation,
            settings: self.setup.settings.clone(),
            curves,
        })]
    }

    /// A trace at the cursor on the chosen branch, once its point is solved.
    fn request_trace(&mut self) -> Option<Effect> {
        let n = self.grid_len();
        let point = *self.main.at(self.branch, self.cursor, n)?;
        let key = (self.generation, self.branch, self.cursor);
        if point.status != Status::Ok || self.trace_key == Some(key) {
            return None;
        }
        self.trace_key = Some(key);
        self.trace_generation += 1;
        self.trace = TraceState::Pending {
            omega: point.omega,
            direction: self.branch,
        };
        Some(Effect::Trace(TraceJob {
            generation: self.trace_generation,
            params: self.setup.params.clone(),
            settings: self.setup.settings.clone(),
            omega: point.omega,
            direction: self.branch,
            start: point.end,
            periods: TRACE_PERIODS,
            per_period: TRACE_SAMPLES,
        }))
    }

    /// Takes a worker report; returns the follow-up jobs and whether the
    /// screen changed (stale reports change nothing).
    pub fn on_report(&mut self, report: Report) -> (Vec<Effect>, bool) {
        match report {
            Report::Point {
                generation,
                curve,
                point,
            } => {
                if generation != self.generation {
                    return (Vec::new(), false);
                }
                let dir = point.direction;
                self.sweeps_mut(curve).get_mut(dir).push(point);
                self.progress_mut(curve, dir).done += 1;
                (self.request_trace().into_iter().collect(), true)
            }
            Report::Finished {
                generation,
                curve,
                direction,
                elapsed_ms,
                ..
            } => {
                if generation != self.generation {
                    return (Vec::new(), false);
                }
                self.progress_mut(curve, direction).state = RunState::Done { elapsed_ms };
                (Vec::new(), true)
            }
            Report::Failed {
                generation,
                curve,
                direction,
                message,
            } => {
                if generation != self.generation {
                    return (Vec::new(), false);
                }
                self.error(format!("{} sweep: {message}", direction.name()));
                self.progress_mut(curve, direction).state = RunState::Failed(message);
                (Vec::new(), true)
            }
            Report::Trace {
                generation,
                direction,
                result,
                ..
            } => {
                if generation != self.trace_generation {
                    return (Vec::new(), false);
                }
                self.trace = match result {
                    Ok(trace) => TraceState::Ready { direction, trace },
                    Err(e) => TraceState::Failed(e),
                };
                (Vec::new(), true)
            }
        }
    }

    fn file_stem(&self) -> &str {
        self.preset_name
            .strip_suffix("-modified")
            .unwrap_or(&self.preset_name)
    }

    fn save(&mut self) {
        let path = self
            .out_dir
            .join(format!("{}-modified.ron", self.file_stem()));
        let title = self.preset.title.trim_end_matches(" (modified)");
        let preset = Preset {
            title: format!("{title} (modified)"),
            params: self.setup.params.clone(),
            grid: self.setup.settings.grid,
            trace_omegas: self.preset.trace_omegas.clone(),
            compare_ltv: self.show_ltv,
        };
        match export::atomic_write(&path, preset.to_ron().as_bytes()) {
            Ok(()) => self.info(format!("saved {}", path.display())),
            Err(e) => self.error(format!("cannot save {}: {e}", path.display())),
        }
    }

    fn export(&mut self) {
        if self.main.is_empty() {
            return self.error("nothing to export yet");
        }
        let path = self.out_dir.join(format!("{}-sweep.csv", self.file_stem()));
        let points: Vec<SweepPoint> = self
            .main
            .up
            .iter()
            .chain(&self.main.down)
            .copied()
            .collect();
        match export::atomic_write(&path, export::csv(&points).as_bytes()) {
            Ok(()) => self.info(format!(
                "exported {} points to {}",
                points.len(),
                path.display()
            )),
            Err(e) => self.error(format!("cannot export {}: {e}", path.display())),
        }
    }
}

/// Grid index nearest to `omega`.
fn nearest_index(grid: &crate::sweep::Grid, omega: f64) -> usize {
    let i = ((omega - grid.from) / grid.step).round();
    (i.max(0.0) as usize).min(grid.len().saturating_sub(1))
}

/// Every embedded preset, then the RON files of `dir` that are not just a
/// copy of an embedded one.
pub fn picker_entries(dir: &Path) -> Vec<PickerEntry> {
    let mut entries: Vec<PickerEntry> = preset::embedded()
        .iter()
        .map(|(name, text)| PickerEntry {
            source: name.to_string(),
            name: name.to_string(),
            title: Preset::parse(text, name)
                .map(|p| p.title)
                .map_err(|e| e.to_string()),
        })
        .collect();
    for (name, loaded) in preset::files_in(dir) {
        let same_as_embedded = preset::embedded().iter().any(|(n, text)| {
            *n == name && loaded.as_ref().ok() == Preset::parse(text, n).ok().as_ref()
        });
        if !same_as_embedded {
            entries.push(PickerEntry {
                source: dir.join(format!("{name}.ron")).display().to_string(),
                name,
                title: loaded.map(|p| p.title).map_err(|e| e.to_string()),
            });
        }
    }
    entries
}
