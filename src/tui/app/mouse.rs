//! The mouse, with `--mouse`: a click selects a parameter row or puts the
//! frequency cursor where it falls on the chart; the wheel changes the value
//! of the row under it, or moves the cursor over the chart. Where things are
//! is what the last frame drew ([`Hits`]).

use super::{App, Effect, Focus};
use crate::tui::keys::{Action, Mode};
use ratatui::crossterm::event::{MouseButton, MouseEvent, MouseEventKind};
use ratatui::layout::{Position, Rect};
use std::cell::Cell;

/// Where the last frame drew what a click can hit.
#[derive(Debug, Default)]
pub struct Hits {
    /// The parameter panel, and the first row it showed.
    pub params: Cell<Option<(Rect, usize)>>,
    /// The response chart's data cells, and the ω range they span.
    pub chart: Cell<Option<(Rect, (f64, f64))>>,
}

impl App {
    pub fn on_mouse(&mut self, ev: &MouseEvent) -> Vec<Effect> {
        if self.mode() != Mode::Normal {
            return Vec::new();
        }
        let at = Position::new(ev.column, ev.row);
        let on_params = self.hits.params.get().filter(|(r, _)| r.contains(at));
        let on_chart = self.hits.chart.get().filter(|(r, _)| r.contains(at));
        match ev.kind {
            MouseEventKind::Down(MouseButton::Left) => {
                if let Some((r, offset)) = on_params {
                    let row = offset + (at.y.saturating_sub(r.y + 1)) as usize;
                    if at.y > r.y && row < self.edit.rows.len() {
                        self.edit.focus = Focus::Params;
                        self.edit.selected = row;
                    }
                } else if let Some((r, (lo, hi))) = on_chart {
                    self.edit.focus = Focus::Chart;
                    let frac = f64::from(at.x - r.x) / f64::from(r.width.max(2) - 1);
                    let omega = lo + frac * (hi - lo);
                    let i = super::nearest_index(&self.setup.settings.grid, omega);
                    return self.move_cursor(i as i64 - self.chart.cursor as i64);
                }
                Vec::new()
            }
            MouseEventKind::ScrollUp | MouseEventKind::ScrollDown => {
                let up = ev.kind == MouseEventKind::ScrollUp;
                let over_chart =
                    on_chart.is_some() || (on_params.is_none() && self.edit.focus == Focus::Chart);
                match (over_chart, up) {
                    (true, true) => self.move_cursor(1),
                    (true, false) => self.move_cursor(-1),
                    (false, _) => self.update(if up { Action::Right } else { Action::Left }),
                }
            }
            _ => Vec::new(),
        }
    }
}
