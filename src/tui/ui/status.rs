//! The status line: preset and whether it is modified, each sweep's
//! progress (and the down sweep's start, when chained to the up sweep's end), every other job while it runs, the solver state and the last
//! message; below it the key hints
//! of the current mode, from the key table.

use super::super::app::{App, DIRECTIONS, RunState};
use super::super::keys::{Action, Mode};
use super::super::theme::{Theme, arrow};
use crate::worker::Curve;
use hypoid_core::{Direction, DownStart};
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

fn progress_spans(app: &App, curve: Curve, theme: &Theme) -> Vec<Span<'static>> {
    let mut spans = Vec::new();
    for dir in DIRECTIONS {
        let p = app.progress(curve, dir);
        if p.state == RunState::Idle {
            continue;
        }
        let arrow = arrow(dir);
        let ms = p
            .elapsed_ms()
            .map(|m| format!(" {m}ms"))
            .unwrap_or_default();
        let style = match p.state {
            RunState::Failed(_) => theme.error,
            _ => theme.sweep(dir),
        };
        spans.push(Span::styled(
            format!("{arrow}{}/{}{ms} ", p.done, p.total),
            style,
        ));
    }
    spans
}

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let mut top = vec![Span::styled(app.case.name.clone(), theme.title)];
    if app.is_modified() {
        top.push(Span::styled(" (modified)", theme.changed));
    }
    top.push(Span::raw("  "));
    top.extend(progress_spans(app, Curve::Main, theme));
    // from rest is the default, and the paper's reading: said only when not
    if app.setup.settings.down_start == DownStart::UpEnd {
        let down = arrow(Direction::Down);
        top.push(Span::styled(
            format!("{down}from the up end "),
            theme.sweep(Direction::Down),
        ));
    }
    if app.chart.show_ltv {
        top.push(Span::styled("LTV ", theme.ltv));
        top.extend(progress_spans(app, Curve::Ltv, theme));
    }
    // the other jobs while they run, as the sweeps show theirs
    let jobs = app.background();
    for job in &jobs {
        let how = match (job.count, job.secs) {
            (Some((done, of)), _) => format!("{done}/{of}"),
            (None, Some(s)) => format!("{s:.0}s"),
            (None, None) => "after the sweeps".into(),
        };
        top.push(Span::styled(format!("{} {how}… ", job.what), theme.changed));
    }
    let (state, style) = if app.board().any_failed() {
        ("solver error", theme.error)
    } else if app.is_solving() || !jobs.is_empty() {
        ("solving…", theme.changed)
    } else {
        ("done", theme.ok)
    };
    top.push(Span::styled(format!("[{state}]"), style));
    // the message: after the state where it fits, else on the line below in
    // place of the hints, cut with … past the width (`m` lists them whole)
    let used: usize = top.iter().map(ratatui::prelude::Span::width).sum();
    let mut below = None;
    if let Some(m) = &app.messages.last {
        let style = if m.error { theme.error } else { theme.dim };
        let said = theme.spell(&m.text);
        let w = area.width as usize;
        if used + 2 + said.chars().count() <= w {
            top.push(Span::styled(format!("  {said}"), style));
        } else {
            let mut text: String = said.chars().take(w.saturating_sub(1)).collect();
            if said.chars().count() > w.saturating_sub(1) {
                text.pop();
                text.push('…');
            }
            below = Some(Line::from(Span::styled(text, style)));
        }
    }

    // whole hints only, in table order, as many as fit
    let mut hints = Vec::new();
    let mut width = 0;
    let chart = app.edit.focus == super::super::app::Focus::Chart;
    // the basin map's or the waterfall's own keys first while it is shown,
    // as they are bound
    let label = |action: Action| {
        app.keys
            .bindings()
            .iter()
            .find(|b| b.mode == Mode::Normal && b.action == action)
            .map_or(String::new(), |b| b.label.clone())
    };
    let basin: Vec<(String, &str)> = if app.basins_shown() && app.mode() == Mode::Normal {
        vec![
            (
                format!("{} {}", label(Action::Basins), label(Action::Close)),
                "back",
            ),
            (format!("{} ←↑↓→", label(Action::Focus)), "cells"),
            (label(Action::Export), "csv"),
        ]
    } else if app.waterfall_shown() && app.mode() == Mode::Normal {
        vec![
            (
                format!("{} {}", label(Action::Waterfall), label(Action::Close)),
                "back",
            ),
            (label(Action::Spectrum), "F/p"),
            (label(Action::Branch), "up/down"),
            (label(Action::Export), "csv"),
        ]
    } else {
        Vec::new()
    };
    let normal = app.keys.hints_for(app.mode(), chart);
    for (key, what) in basin.iter().map(|(k, w)| (k.as_str(), *w)).chain(normal) {
        let key = theme.spell(key);
        let w = key.chars().count() + what.chars().count() + 3;
        if width + w > area.width as usize + 2 {
            break;
        }
        width += w;
        hints.push(Span::styled(key, theme.key));
        hints.push(Span::raw(format!(" {what}  ")));
    }
    let lines = vec![Line::from(top), below.unwrap_or_else(|| Line::from(hints))];
    frame.render_widget(Paragraph::new(lines), area);
}
