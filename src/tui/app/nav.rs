//! Getting around: the frequency cursor, Home/End/PgUp/PgDn in the
//! parameter list and on the chart, the preset's frequencies of interest,
//! and the plotted metric.

use super::{App, Effect, Focus};
use crate::tui::rows::{self, Row};

/// How far PgUp/PgDn move: rows of the list, or a tenth of the grid.
const PAGE_ROWS: usize = 10;

/// Where a jump goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Jump {
    First,
    Last,
    PageBack,
    PageOn,
}

impl App {
    pub(super) fn move_cursor(&mut self, by: i64) -> Vec<Effect> {
        let last = self.grid_len().saturating_sub(1) as i64;
        let next = (self.chart.cursor as i64 + by).clamp(0, last) as usize;
        if next == self.chart.cursor {
            return Vec::new();
        }
        self.chart.cursor = next;
        self.follow_cursor();
        self.request_trace().into_iter().collect()
    }

    /// Home, End, PgUp or PgDn: in the focused list or on the chart.
    pub(super) fn jump(&mut self, to: Jump) -> Vec<Effect> {
        match self.edit.focus {
            Focus::Params => {
                let last = self.edit.rows.len() - 1;
                self.edit.selected = match to {
                    Jump::First => 0,
                    Jump::Last => last,
                    Jump::PageBack => self.edit.selected.saturating_sub(PAGE_ROWS),
                    Jump::PageOn => (self.edit.selected + PAGE_ROWS).min(last),
                };
                Vec::new()
            }
            Focus::Chart => {
                let n = self.grid_len() as i64;
                let page = (n / 10).max(1);
                let by = match to {
                    Jump::First => -n,
                    Jump::Last => n,
                    Jump::PageBack => -page,
                    Jump::PageOn => page,
                };
                self.move_cursor(by)
            }
        }
    }

    /// The cursor to the next of the preset's frequencies of interest (the
    /// time histories the paper shows), round again after the last.
    pub(super) fn next_trace_omega(&mut self) -> Vec<Effect> {
        // (in ω order: presets list them in the paper's order)
        let mut omegas = self.case.preset.trace_omegas.clone();
        omegas.sort_by(f64::total_cmp);
        if omegas.is_empty() {
            self.error("this preset names no frequencies of interest (trace_omegas)");
            return Vec::new();
        }
        let here = self.cursor_omega();
        let k = omegas.iter().position(|&w| w > here + 1e-9).unwrap_or(0);
        let grid = self.setup.settings.grid;
        let target = super::nearest_index(&grid, omegas[k]);
        self.info(format!(
            "ω = {}: frequency of interest {} of {}",
            rows::num(omegas[k]),
            k + 1,
            omegas.len()
        ));
        self.move_cursor(target as i64 - self.chart.cursor as i64)
    }

    /// The next metric on the chart's y axis, as the `plot` row's → does.
    pub(super) fn next_metric(&mut self) -> Vec<Effect> {
        self.nudge_row(Row::Metric, 1, 1.0)
    }

    pub(super) fn nudge(&mut self, dir: i32) -> Vec<Effect> {
        self.nudge_row(self.row(), dir, self.step())
    }

    /// `row` moved by `dir` steps of `step`, said and applied, or refused.
    pub(super) fn nudge_row(&mut self, row: Row, dir: i32, step: f64) -> Vec<Effect> {
        match row.nudge(&self.setup, dir, step) {
            Ok(next) => {
                self.info(row.message(&next));
                self.apply(row, next)
            }
            Err(e) => {
                self.error(format!("refused: {e}"));
                Vec::new()
            }
        }
    }
}
