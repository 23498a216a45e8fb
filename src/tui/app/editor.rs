//! Typing an exact value into the selected row.

use super::{App, Effect};
use crate::tui::keys::Action;

#[derive(Clone, Debug)]
pub struct Editor {
    pub text: String,
    /// The first character typed replaces the proposed text.
    fresh: bool,
}

/// Longest value the editor holds: a number with room to spare.
pub const MAX_TEXT: usize = 64;

impl Editor {
    /// An editor proposing `text`, which the first key typed replaces.
    pub fn new(text: String) -> Editor {
        Editor { text, fresh: true }
    }

    /// Adds pasted text as if typed, up to `MAX_TEXT`; true if it was cut.
    pub fn paste(&mut self, text: &str) -> bool {
        if self.fresh {
            self.text.clear();
        }
        self.fresh = false;
        let room = MAX_TEXT.saturating_sub(self.text.chars().count());
        self.text.extend(text.chars().take(room));
        text.chars().count() > room
    }
}

impl App {
    pub(super) fn update_editor(&mut self, action: Action) -> Vec<Effect> {
        let row = self.row();
        if let Action::Type(c) = action
            && !row.accepts(c)
        {
            self.error(format!(
                "{} takes a number: `{c}` is not part of one (digits . - e, π for angles)",
                row.label()
            ));
            return Vec::new();
        }
        let Some(ed) = self.edit.editor.as_mut() else {
            return Vec::new();
        };
        match action {
            Action::Type(c) => {
                ed.paste(&c.to_string());
            }
            Action::Backspace => {
                ed.fresh = false;
                ed.text.pop();
            }
            Action::Close => self.edit.editor = None,
            Action::Confirm => {
                let text = ed.text.clone();
                match row.parse(&self.setup, &text) {
                    Ok(next) => {
                        self.edit.editor = None;
                        self.info(row.message(&next));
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
}
