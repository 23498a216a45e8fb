//! The help overlay: every binding of the key table, grouped by mode, in two
//! columns so that it fits an 80×24 terminal.

use super::super::app::App;
use super::super::keys::{Action, BINDINGS, Binding, Mode};
use super::super::theme::{Theme, impact_glyph};
use super::centered;
use hypoid_core::names::Named;
use hypoid_core::{Direction, Impact};
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph};

fn section(mode: Mode, theme: &Theme) -> Vec<Line<'static>> {
    let mut lines = vec![Line::styled(mode.title(), theme.title)];
    // the overlays' own Ctrl-C bindings are one footer line
    // the overlays' Ctrl-C and the Ctrl-Z binding are footer lines
    let shown = |b: &&Binding| {
        b.mode == mode
            && (mode == Mode::Normal || b.action != Action::Quit)
            && b.action != Action::Suspend
    };
    for b in BINDINGS.iter().filter(shown) {
        lines.push(Line::from(vec![
            Span::styled(format!(" {:<9} ", b.label), theme.key),
            Span::raw(b.what),
        ]));
    }
    lines
}

fn symbols(theme: &Theme) -> Vec<Line<'static>> {
    let mut lines = vec![Line::styled("Impact symbols", theme.title)];
    for dir in [Direction::Up, Direction::Down] {
        let mut spans = vec![Span::raw(format!(" {:<5}", dir.name()))];
        for c in [Impact::None, Impact::Single, Impact::Double] {
            spans.push(Span::styled(
                format!(" {} {}", impact_glyph(dir, c), c.name()),
                theme.impact(dir, c),
            ));
        }
        lines.push(Line::from(spans));
    }
    lines.push(Line::from(vec![
        Span::styled(format!(" {}", super::chart::BIFURCATION_GLYPH), theme.error),
        Span::raw(format!(
            " near a bifurcation: |μ| > {}",
            hypoid_core::NEAR_BIFURCATION
        )),
    ]));
    lines
}

pub fn render(frame: &mut Frame, area: Rect, _app: &App, theme: &Theme) {
    let left = section(Mode::Normal, theme);
    let mut right = Vec::new();
    for mode in [Mode::Edit, Mode::Picker] {
        right.extend(section(mode, theme));
        right.push(Line::raw(""));
    }
    // (no blank line before the symbols: the help fits 80×24)
    right.extend(section(Mode::Help, theme));
    right.extend(symbols(theme));
    right.push(Line::styled("Ctrl-C quits from anywhere", theme.dim));
    for b in BINDINGS.iter().filter(|b| b.action == Action::Suspend) {
        right.push(Line::from(vec![
            Span::styled(format!(" {:<9} ", b.label), theme.key),
            Span::raw(b.what),
        ]));
    }
    let height = left.len().max(right.len()) as u16 + 2;
    let rect = centered(area, 78, height);
    let block = Block::bordered()
        .border_style(theme.focus_border)
        .title(Line::styled(" Help (Esc closes) ", theme.title));
    let inner = block.inner(rect);
    let [l, r] = Layout::horizontal([Constraint::Percentage(50), Constraint::Fill(1)]).areas(inner);
    frame.render_widget(Clear, rect);
    frame.render_widget(block, rect);
    frame.render_widget(Paragraph::new(left), l);
    frame.render_widget(Paragraph::new(right), r);
}
