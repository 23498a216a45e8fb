//! Undo and redo of parameter changes (`z`, `Z`): every change made
//! through `App::apply` keeps the setup before it, so that `z` puts it back
//! and `Z` makes it again; a new change forgets what was undone, and a new
//! preset starts afresh.

use super::{App, Effect};
use crate::tui::keys::Action;
use crate::tui::rows::{Row, Setup};

/// How many changes are kept.
const DEPTH: usize = 100;

/// A change: the row that made it, and the setup on its other side.
#[derive(Clone, Debug, PartialEq)]
struct Change {
    row: Row,
    setup: Setup,
}

/// The changes that can be undone, and those undone that can be redone.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Changes {
    undo: Vec<Change>,
    redo: Vec<Change>,
}

impl Changes {
    /// `row` is about to change the setup from `before`.
    pub(super) fn record(&mut self, row: Row, before: Setup) {
        if self.undo.len() == DEPTH {
            self.undo.remove(0);
        }
        self.undo.push(Change { row, setup: before });
        self.redo.clear();
    }

    pub(super) fn clear(&mut self) {
        *self = Changes::default();
    }

    /// How many changes `z` can take back.
    pub fn undoable(&self) -> usize {
        self.undo.len()
    }
}

impl App {
    /// `z`: the setup before the last change.
    pub(super) fn undo(&mut self) -> Vec<Effect> {
        let Some(c) = self.changes.undo.pop() else {
            self.error("nothing to undo");
            return Vec::new();
        };
        self.changes.redo.push(Change {
            row: c.row,
            setup: self.setup.clone(),
        });
        let redo = self.key_label(Action::Redo);
        self.info(format!(
            "undone: {} back to {} ({redo} redoes)",
            c.row.label(),
            c.row.value(&c.setup)
        ));
        self.restore_change(c)
    }

    /// `Z`: the change `z` took back.
    pub(super) fn redo(&mut self) -> Vec<Effect> {
        let Some(c) = self.changes.redo.pop() else {
            self.error("nothing to redo");
            return Vec::new();
        };
        self.changes.undo.push(Change {
            row: c.row,
            setup: self.setup.clone(),
        });
        let undo = self.key_label(Action::Undo);
        self.info(format!(
            "redone: {} = {} ({undo} undoes)",
            c.row.label(),
            c.row.value(&c.setup)
        ));
        self.restore_change(c)
    }

    fn restore_change(&mut self, c: Change) -> Vec<Effect> {
        let mut next = c.setup;
        // the map stays shown or hidden as it is: its rows go with `M`
        if next.map.is_some() != self.setup.map.is_some() {
            next.map = self.setup.map;
        }
        self.take(c.row, next)
    }

    /// How the explorer's key for `action` is written (it may be rebound).
    pub(super) fn key_label(&self, action: Action) -> String {
        self.keys
            .bindings()
            .iter()
            .find(|b| b.mode == crate::tui::keys::Mode::Normal && b.action == action)
            .map_or_else(String::new, |b| b.label.clone())
    }
}
