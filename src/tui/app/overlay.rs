//! What covers the screen over the chart, one at a time: the help, the
//! messages, the pin list, the file-name prompt or the preset picker. One
//! `Option<Overlay>`, so two cannot be open at once, and the mode the keys
//! are read in follows from it by a `match`.

use super::{App, Prompt};
use crate::tui::keys::{Action, Mode};
use crate::tui::picker::Picker;

#[derive(Clone, Debug)]
pub enum Overlay {
    /// The key help (`?`), at this page when it needs more than one.
    Help { page: usize },
    /// Every message of the session (`m`).
    Messages,
    /// The pin list (`P`), at this pin.
    Pins { selected: usize },
    /// Asking for a file name (`s`, `e`, `f`).
    Prompt(Prompt),
    /// The preset picker (`o`).
    Picker(Picker),
}

impl App {
    pub fn mode(&self) -> Mode {
        match &self.overlay {
            Some(Overlay::Help { .. }) => Mode::Help,
            Some(Overlay::Messages) => Mode::Messages,
            Some(Overlay::Pins { .. }) => Mode::Pins,
            Some(Overlay::Prompt(_)) => Mode::Prompt,
            Some(Overlay::Picker(p)) if p.filtering => Mode::Filter,
            Some(Overlay::Picker(_)) => Mode::Picker,
            None if self.edit.editor.is_some() => Mode::Edit,
            None => Mode::Normal,
        }
    }

    pub fn overlay(&self) -> Option<&Overlay> {
        self.overlay.as_ref()
    }

    /// Opens `overlay` in place of whatever was open.
    pub fn open(&mut self, overlay: Overlay) {
        self.overlay = Some(overlay);
    }

    pub fn prompt(&self) -> Option<&Prompt> {
        match &self.overlay {
            Some(Overlay::Prompt(p)) => Some(p),
            _ => None,
        }
    }

    pub(super) fn prompt_mut(&mut self) -> Option<&mut Prompt> {
        match &mut self.overlay {
            Some(Overlay::Prompt(p)) => Some(p),
            _ => None,
        }
    }

    /// The prompt, closed.
    pub(super) fn take_prompt(&mut self) -> Option<Prompt> {
        match self.overlay.take() {
            Some(Overlay::Prompt(p)) => Some(p),
            other => {
                self.overlay = other;
                None
            }
        }
    }

    pub fn picker(&self) -> Option<&Picker> {
        match &self.overlay {
            Some(Overlay::Picker(p)) => Some(p),
            _ => None,
        }
    }

    pub fn picker_mut(&mut self) -> Option<&mut Picker> {
        match &mut self.overlay {
            Some(Overlay::Picker(p)) => Some(p),
            _ => None,
        }
    }

    /// Closes the picker, if it is what is open.
    pub(super) fn close_picker(&mut self) {
        if self.picker().is_some() {
            self.overlay = None;
        }
    }

    /// Keys while the help is open: pages, and closing.
    pub(super) fn update_help(&mut self, action: Action) {
        let Some(Overlay::Help { page }) = &mut self.overlay else {
            return;
        };
        match action {
            Action::Close | Action::Help => self.overlay = None,
            Action::Right | Action::Down => *page += 1,
            Action::Left | Action::Up => *page = page.saturating_sub(1),
            _ => {}
        }
    }
}
