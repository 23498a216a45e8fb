//! The one key table: input handling, the help overlay and the status-line
//! hints all read [`BINDINGS`] (through the `Keymap` of `tui::keymap`,
//! which the config file may rebind), so they cannot drift apart.

use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};

/// What a key asks for; what it means may depend on the focused panel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    Quit,
    Help,
    Close,
    Up,
    Down,
    /// Smaller value in the parameter panel, cursor left in the chart.
    Left,
    Right,
    StepShrink,
    StepGrow,
    Edit,
    Confirm,
    Backspace,
    Type(char),
    Restore,
    Focus,
    Branch,
    Picker,
    Save,
    Export,
    Pin,
    Ltv,
    Continuation,
    /// The branch through the orbit at the cursor, in ω or the selected
    /// parameter.
    ContinueHere,
    Orbits,
    /// The map of the selected parameter against ω.
    Map,
    /// The basin map at the cursor's ω.
    Basins,
    /// Basin stability against ω, under the chart.
    Stability,
    /// The order waterfall of the current sweeps in place of the chart.
    Waterfall,
    /// The chart as an SVG figure.
    Figure,
    /// SI units on the chart, or the model's.
    Units,
    /// The recent messages.
    Messages,
    /// Ctrl-Z: give the terminal back and stop until `fg`.
    Suspend,
    /// The first or last row, or ω; a page back or on.
    Home,
    End,
    PageUp,
    PageDown,
    /// The cursor to the preset's next frequency of interest.
    NextTrace,
    /// The next metric on the y axis.
    NextMetric,
    /// The list of pins.
    PinList,
    /// Remove the selected item (a pin).
    Remove,
    /// The chart's ω window: half, double, whole; moved half a window.
    ZoomIn,
    ZoomOut,
    ZoomReset,
    PanLeft,
    PanRight,
    /// The y axis as log10 or linear.
    LogY,
    /// Type a filter for the list (the picker's `/`).
    Filter,
    /// The trace panel's spectrum: of F, of p, or none.
    Spectrum,
    /// Take back the last parameter change, or make it again.
    Undo,
    Redo,
}

impl Action {
    /// The name the config file rebinds it by (`keys: {"save": "S"}`).
    pub fn name(self) -> &'static str {
        match self {
            Action::Quit => "quit",
            Action::Help => "help",
            Action::Close => "close",
            Action::Up => "up",
            Action::Down => "down",
            Action::Left => "left",
            Action::Right => "right",
            Action::StepShrink => "step_shrink",
            Action::StepGrow => "step_grow",
            Action::Edit => "edit",
            Action::Confirm => "confirm",
            Action::Backspace => "backspace",
            Action::Type(_) => "type",
            Action::Restore => "restore",
            Action::Focus => "focus",
            Action::Branch => "branch",
            Action::Picker => "picker",
            Action::Save => "save",
            Action::Export => "export",
            Action::Pin => "pin",
            Action::Ltv => "ltv",
            Action::Continuation => "branches",
            Action::ContinueHere => "continue_here",
            Action::Orbits => "orbits",
            Action::Map => "map",
            Action::Basins => "basins",
            Action::Stability => "stability",
            Action::Waterfall => "waterfall",
            Action::Figure => "figure",
            Action::Units => "units",
            Action::Messages => "messages",
            Action::Suspend => "suspend",
            Action::Home => "home",
            Action::End => "end",
            Action::PageUp => "page_up",
            Action::PageDown => "page_down",
            Action::NextTrace => "next_trace",
            Action::NextMetric => "next_metric",
            Action::PinList => "pin_list",
            Action::Remove => "remove",
            Action::ZoomIn => "zoom_in",
            Action::ZoomOut => "zoom_out",
            Action::ZoomReset => "zoom_reset",
            Action::PanLeft => "pan_left",
            Action::PanRight => "pan_right",
            Action::LogY => "log_y",
            Action::Filter => "filter",
            Action::Spectrum => "spectrum",
            Action::Undo => "undo",
            Action::Redo => "redo",
        }
    }
}

/// Which keys are live: the overlays take the keyboard while open.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Normal,
    Edit,
    Picker,
    Help,
    /// The recent messages, newest first.
    Messages,
    /// Asking for a file name.
    Prompt,
    /// The pinned curves.
    Pins,
    /// Typing the picker's filter.
    Filter,
}

impl Mode {
    pub fn title(self) -> &'static str {
        match self {
            Mode::Normal => "Explorer",
            Mode::Edit => "Typing a value",
            Mode::Picker => "Preset picker",
            Mode::Help => "Help",
            Mode::Messages => "Messages",
            Mode::Prompt => "Writing a file",
            Mode::Pins => "Pinned curves",
            Mode::Filter => "Filtering presets",
        }
    }

    /// The prefix of its bindings' names in the config file (`picker.close`);
    /// `None` for the explorer's own, which go by the action's name alone.
    pub fn prefix(self) -> Option<&'static str> {
        match self {
            Mode::Normal => None,
            Mode::Edit => Some("edit"),
            Mode::Picker => Some("picker"),
            Mode::Help => Some("help"),
            Mode::Messages => Some("messages"),
            Mode::Prompt => Some("prompt"),
            Mode::Pins => Some("pins"),
            Mode::Filter => Some("filter"),
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    Code(KeyCode),
    Char(char),
    Ctrl(char),
    /// Any printable character, handed on as [`Action::Type`].
    Printable,
}

pub struct Binding {
    pub mode: Mode,
    pub keys: &'static [Key],
    /// How the keys are written in help and hints.
    pub label: &'static str,
    pub action: Action,
    pub what: &'static str,
    /// The status line's short name; `None`: only in the help overlay.
    pub hint: Option<&'static str>,
}

use Key::{Char, Code, Ctrl};

const fn b(
    mode: Mode,
    keys: &'static [Key],
    label: &'static str,
    action: Action,
    what: &'static str,
    hint: Option<&'static str>,
) -> Binding {
    Binding {
        mode,
        keys,
        label,
        action,
        what,
        hint,
    }
}

#[rustfmt::skip]
pub const BINDINGS: &[Binding] = &[
    // normal
    b(Mode::Normal, &[Char('q'), Ctrl('c')], "q", Action::Quit, "quit (also Ctrl-C)", Some("quit")),
    b(Mode::Normal, &[Char('?')], "?", Action::Help, "this help", Some("help")),
    b(Mode::Normal, &[Code(KeyCode::Tab), Code(KeyCode::BackTab)], "Tab", Action::Focus, "focus parameters / chart", Some("focus")),
    b(Mode::Normal, &[Code(KeyCode::Up), Char('k')], "↑ k", Action::Up, "previous parameter", None),
    b(Mode::Normal, &[Code(KeyCode::Down), Char('j')], "↓ j", Action::Down, "next parameter", None),
    b(Mode::Normal, &[Code(KeyCode::Left), Char('h')], "← h", Action::Left, "value down / cursor left", None),
    b(Mode::Normal, &[Code(KeyCode::Right), Char('l')], "→ l", Action::Right, "value up / cursor right", Some("change")),
    b(Mode::Normal, &[Char('[')], "[", Action::StepShrink, "shrink the step (÷10)", None),
    b(Mode::Normal, &[Char(']')], "]", Action::StepGrow, "grow the step (×10)", Some("step")),
    b(Mode::Normal, &[Code(KeyCode::Enter)], "Enter", Action::Edit, "type an exact value", Some("type")),
    b(Mode::Normal, &[Char('r')], "r", Action::Restore, "restore the preset's value", Some("reset")),
    b(Mode::Normal, &[Char('z')], "z", Action::Undo, "undo the last change", Some("undo")),
    b(Mode::Normal, &[Char('Z')], "Z", Action::Redo, "redo what z undid", None),
    b(Mode::Normal, &[Char('b')], "b", Action::Branch, "trace the up / down branch", None),
    b(Mode::Normal, &[Char('p')], "p", Action::Picker, "pick a preset", Some("presets")),
    b(Mode::Normal, &[Char('s')], "s", Action::Save, "save as a RON preset", Some("save")),
    b(Mode::Normal, &[Char('e')], "e", Action::Export, "export the view as CSV", Some("csv")),
    b(Mode::Normal, &[Char('c')], "c", Action::Pin, "pin the curve (up to 4)", Some("pin")),
    b(Mode::Normal, &[Char('P')], "P", Action::PinList, "list the pins, remove them", None),
    b(Mode::Normal, &[Char('L')], "L", Action::Ltv, "show / hide the LTV curve", Some("LTV")),
    b(Mode::Normal, &[Char('C')], "C", Action::Continuation, "show / hide all branches", Some("branches")),
    b(Mode::Normal, &[Char('T')], "T", Action::ContinueHere, "continue through the cursor", None),
    b(Mode::Normal, &[Char('O')], "O", Action::Orbits, "orbit diagram / response", Some("orbits")),
    b(Mode::Normal, &[Char('M')], "M", Action::Map, "map of the parameter vs ω", Some("map")),
    b(Mode::Normal, &[Char('B')], "B", Action::Basins, "basin map at the cursor ω", Some("basins")),
    b(Mode::Normal, &[Char('K')], "K", Action::Stability, "basin stability vs ω", None),
    b(Mode::Normal, &[Char('W')], "W", Action::Waterfall, "order waterfall / chart", Some("waterfall")),
    b(Mode::Normal, &[Code(KeyCode::Esc)], "Esc", Action::Close, "leave basins / waterfall", None),
    b(Mode::Normal, &[Char('f')], "f", Action::Figure, "the chart as an SVG figure", None),
    b(Mode::Normal, &[Char('u')], "u", Action::Units, "SI units / the model's", None),
    b(Mode::Normal, &[Char('m')], "m", Action::Messages, "the recent messages", Some("messages")),
    b(Mode::Normal, &[Char('y')], "y", Action::NextMetric, "plot the next metric", Some("metric")),
    b(Mode::Normal, &[Char('t')], "t", Action::NextTrace, "next ω of interest", None),
    b(Mode::Normal, &[Code(KeyCode::Home), Char('g')], "Home g", Action::Home, "first row / lowest ω", None),
    b(Mode::Normal, &[Code(KeyCode::End), Char('G')], "End G", Action::End, "last row / highest ω", None),
    b(Mode::Normal, &[Code(KeyCode::PageUp)], "PgUp", Action::PageUp, "page up: 10 rows, ω 1/10", None),
    b(Mode::Normal, &[Code(KeyCode::PageDown)], "PgDn", Action::PageDown, "page down: 10 rows, ω 1/10", None),
    b(Mode::Normal, &[Char('+'), Char('=')], "+", Action::ZoomIn, "zoom in around the cursor", Some("zoom")),
    b(Mode::Normal, &[Char('-')], "-", Action::ZoomOut, "zoom out", None),
    b(Mode::Normal, &[Char('0')], "0", Action::ZoomReset, "the whole ω range", None),
    b(Mode::Normal, &[Char('<'), Char(',')], "< ,", Action::PanLeft, "pan the zoom left", None),
    b(Mode::Normal, &[Char('>'), Char('.')], "> .", Action::PanRight, "pan the zoom right", None),
    b(Mode::Normal, &[Char('Y')], "Y", Action::LogY, "log10 / linear y axis", None),
    b(Mode::Normal, &[Char('F')], "F", Action::Spectrum, "spectrum of F / p / off", None),
    b(Mode::Messages, &[Code(KeyCode::Esc), Char('m'), Char('q')], "Esc m", Action::Close, "close the messages", Some("close")),
    // typing a value
    b(Mode::Edit, &[Code(KeyCode::Enter)], "Enter", Action::Confirm, "accept the value", Some("accept")),
    b(Mode::Edit, &[Code(KeyCode::Esc)], "Esc", Action::Close, "cancel", Some("cancel")),
    b(Mode::Edit, &[Code(KeyCode::Backspace)], "⌫", Action::Backspace, "delete a character", Some("delete")),
    b(Mode::Edit, &[Key::Printable], "0-9 . - e", Action::Type(' '), "type (π optional)", None),
    // preset picker
    b(Mode::Picker, &[Code(KeyCode::Up), Char('k')], "↑ k", Action::Up, "previous preset", Some("previous")),
    b(Mode::Picker, &[Code(KeyCode::Down), Char('j')], "↓ j", Action::Down, "next preset", Some("next")),
    b(Mode::Picker, &[Code(KeyCode::Enter)], "Enter", Action::Confirm, "load it and sweep", Some("load")),
    b(Mode::Picker, &[Char('/')], "/", Action::Filter, "filter by name or title", Some("filter")),
    b(Mode::Picker, &[Code(KeyCode::Home)], "Home", Action::Home, "first preset", None),
    b(Mode::Picker, &[Code(KeyCode::End)], "End", Action::End, "last preset", None),
    b(Mode::Picker, &[Code(KeyCode::PageUp)], "PgUp", Action::PageUp, "10 presets up", None),
    b(Mode::Picker, &[Code(KeyCode::PageDown)], "PgDn", Action::PageDown, "10 presets down", None),
    b(Mode::Picker, &[Code(KeyCode::Esc), Char('q'), Char('p')], "Esc", Action::Close, "close the picker", Some("close")),
    // typing the picker's filter
    b(Mode::Filter, &[Code(KeyCode::Up)], "↑", Action::Up, "previous match", Some("previous")),
    b(Mode::Filter, &[Code(KeyCode::Down)], "↓", Action::Down, "next match", Some("next")),
    b(Mode::Filter, &[Code(KeyCode::Enter)], "Enter", Action::Confirm, "load the selected match", Some("load")),
    b(Mode::Filter, &[Code(KeyCode::Esc)], "Esc", Action::Close, "clear the filter", Some("clear")),
    b(Mode::Filter, &[Code(KeyCode::Backspace)], "⌫", Action::Backspace, "delete a character", Some("delete")),
    b(Mode::Filter, &[Key::Printable], "a-z …", Action::Type(' '), "type the filter", None),
    b(Mode::Filter, &[Ctrl('c')], "Ctrl-C", Action::Quit, "quit", None),
    // help
    b(Mode::Help, &[Code(KeyCode::Esc), Char('?'), Char('q')], "Esc ?", Action::Close, "close the help", Some("close")),
    b(Mode::Help, &[Code(KeyCode::Right), Code(KeyCode::PageDown), Char('l')], "→ PgDn", Action::Right, "next page", Some("next page")),
    b(Mode::Help, &[Code(KeyCode::Left), Code(KeyCode::PageUp), Char('h')], "← PgUp", Action::Left, "previous page", None),
    b(Mode::Normal, &[Ctrl('z')], "Ctrl-Z", Action::Suspend, "suspend (fg resumes)", None),
    // Ctrl-C quits from anywhere
    b(Mode::Edit, &[Ctrl('c')], "Ctrl-C", Action::Quit, "quit", None),
    b(Mode::Picker, &[Ctrl('c')], "Ctrl-C", Action::Quit, "quit", None),
    b(Mode::Help, &[Ctrl('c')], "Ctrl-C", Action::Quit, "quit", None),
    b(Mode::Messages, &[Ctrl('c')], "Ctrl-C", Action::Quit, "quit", None),
    b(Mode::Pins, &[Code(KeyCode::Up), Char('k')], "↑ k", Action::Up, "previous pin", Some("previous")),
    b(Mode::Pins, &[Code(KeyCode::Down), Char('j')], "↓ j", Action::Down, "next pin", Some("next")),
    b(Mode::Pins, &[Char('d'), Code(KeyCode::Delete), Code(KeyCode::Backspace)], "d Del", Action::Remove, "remove the pin", Some("remove")),
    b(Mode::Pins, &[Code(KeyCode::Esc), Char('P'), Char('q')], "Esc P", Action::Close, "close the list", Some("close")),
    b(Mode::Pins, &[Ctrl('c')], "Ctrl-C", Action::Quit, "quit", None),
    b(Mode::Prompt, &[Code(KeyCode::Enter)], "Enter", Action::Confirm, "write (y: replace)", Some("write")),
    b(Mode::Prompt, &[Code(KeyCode::Esc)], "Esc", Action::Close, "write nothing", Some("cancel")),
    b(Mode::Prompt, &[Code(KeyCode::Backspace)], "⌫", Action::Backspace, "delete a character", Some("delete")),
    b(Mode::Prompt, &[Key::Printable], "a-z …", Action::Type(' '), "type the file's name", None),
    b(Mode::Prompt, &[Ctrl('c')], "Ctrl-C", Action::Quit, "quit", None),
];

/// Whether the key press `ev` is `key`.
pub fn matches(key: Key, ev: &KeyEvent) -> bool {
    let ctrl = ev.modifiers.contains(KeyModifiers::CONTROL);
    match key {
        Code(c) => ev.code == c && !ctrl,
        Char(c) => ev.code == KeyCode::Char(c) && !ctrl,
        Ctrl(c) => ev.code == KeyCode::Char(c) && ctrl,
        Key::Printable => matches!(ev.code, KeyCode::Char(_)) && !ctrl,
    }
}

/// The status-line hints of a mode, as (keys, short name).
pub fn hints(mode: Mode) -> impl Iterator<Item = (&'static str, &'static str)> {
    hints_for(mode, false)
}

/// The hints as they read with the chart focused or not: ←/→ then move the
/// frequency cursor, not the value.
pub fn hints_for(mode: Mode, chart: bool) -> impl Iterator<Item = (&'static str, &'static str)> {
    BINDINGS
        .iter()
        .filter(move |b| b.mode == mode)
        .filter_map(move |b| match (b.action, chart) {
            (Action::Right, true) => Some((b.label, "cursor")),
            _ => Some((b.label, b.hint?)),
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The default key table's answer (the one in effect is `Keymap`'s).
    fn action_for(mode: Mode, ev: &KeyEvent) -> Option<Action> {
        crate::tui::keymap::Keymap::default().action_for(mode, ev)
    }

    fn key(c: KeyCode) -> KeyEvent {
        KeyEvent::new(c, KeyModifiers::NONE)
    }

    #[test]
    fn ctrl_c_quits_and_typing_is_only_in_edit_mode() {
        let ctrl_c = KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL);
        assert_eq!(action_for(Mode::Normal, &ctrl_c), Some(Action::Quit));
        assert_eq!(
            action_for(Mode::Normal, &key(KeyCode::Char('c'))),
            Some(Action::Pin)
        );
        assert_eq!(
            action_for(Mode::Edit, &key(KeyCode::Char('q'))),
            Some(Action::Type('q'))
        );
        assert_eq!(action_for(Mode::Normal, &key(KeyCode::Char('X'))), None);
        for mode in [Mode::Edit, Mode::Picker, Mode::Help] {
            assert_eq!(action_for(mode, &ctrl_c), Some(Action::Quit), "{mode:?}");
        }
    }

    #[test]
    fn every_binding_has_a_key_and_a_description() {
        for b in BINDINGS {
            assert!(!b.keys.is_empty() && !b.label.is_empty() && !b.what.is_empty());
        }
        assert!(hints(Mode::Normal).any(|(k, _)| k == "?"));
    }
}
