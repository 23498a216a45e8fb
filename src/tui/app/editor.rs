//! Typing an exact value into the selected row.

use super::{App, Effect};
use crate::tui::keys::Action;

#[derive(Clone, Debug)]
pub struct Editor {
    pub text: String,
    /// The first character typed replaces the proposed text.
    fresh: bool,
}

impl Editor {
    /// An editor proposing `text`, which the first key typed replaces.
    pub fn new(text: String) -> Editor {
        Editor { text, fresh: true }
    }
}

impl App {
    pub(super) fn update_editor(&mut self, action: Action) -> Vec<Effect> {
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
