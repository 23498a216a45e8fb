//! What the status line says, and the history `m` lists.

use super::{App, Message};

impl App {
    pub(super) fn info(&mut self, text: impl Into<String>) {
        self.say(text.into(), false);
    }

    pub(super) fn error(&mut self, text: impl Into<String>) {
        self.say(text.into(), true);
    }

    /// The status line's message, kept in the history too.
    fn say(&mut self, text: String, error: bool) {
        let m = Message { text, error };
        if self.messages.history.len() >= 100 {
            self.messages.history.remove(0);
        }
        self.messages.history.push(m.clone());
        self.messages.last = Some(m);
    }
}
