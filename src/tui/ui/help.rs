//! The help overlay: every binding of the key table, grouped by mode, in two
//! columns the lines flow through, so that it fits an 80×24 terminal.

use super::super::app::{App, Overlay};
use super::super::keymap::Bound;
use super::super::keys::{Action, Mode};
use super::super::theme::{Theme, impact_glyph};
use super::centered;
use hypoid_core::names::Named;
use hypoid_core::{Direction, Impact};
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph};

/// A binding's line: its keys, what it does.
fn binding_line(b: &Bound, theme: &Theme) -> Line<'static> {
    Line::from(vec![
        Span::styled(format!(" {:<9} ", theme.spell(&b.label)), theme.key),
        Span::raw(theme.spell(b.what)),
    ])
}

fn section(app: &App, mode: Mode, theme: &Theme) -> Vec<Line<'static>> {
    let mut lines = vec![Line::styled(mode.title(), theme.title)];
    // the overlays' own Ctrl-C bindings are one footer line
    // the overlays' Ctrl-C and the Ctrl-Z binding are footer lines
    let shown = |b: &&Bound| {
        b.mode == mode
            && (mode == Mode::Normal || b.action != Action::Quit)
            && b.action != Action::Suspend
    };
    for b in app.keys.bindings().iter().filter(shown) {
        lines.push(binding_line(b, theme));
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
        Span::styled(
            format!(" {}", super::layers::BIFURCATION_GLYPH),
            theme.error,
        ),
        Span::raw(format!(
            " near a bifurcation: |μ| > {}",
            hypoid_core::NEAR_BIFURCATION
        )),
    ]));
    lines
}

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let mut sections: Vec<Vec<Line<'static>>> = [
        Mode::Normal,
        Mode::Edit,
        Mode::Prompt,
        Mode::Picker,
        Mode::Filter,
        Mode::Help,
        Mode::Messages,
        Mode::Pins,
    ]
    .into_iter()
    .map(|m| section(app, m, theme))
    .collect();
    sections.push(symbols(theme));
    let mut footer = vec![Line::styled("Ctrl-C quits from anywhere", theme.dim)];
    for b in app
        .keys
        .bindings()
        .iter()
        .filter(|b| b.action == Action::Suspend)
    {
        footer.push(binding_line(b, theme));
    }
    sections.push(footer);
    // two columns, the lines flowing from the left one into the right one;
    // blank lines between the sections where there is room for them
    let rows = area.height.saturating_sub(2) as usize;
    let total: usize = sections.iter().map(Vec::len).sum();
    let blanks = total + sections.len() - 1 <= 2 * rows;
    let mut lines = Vec::new();
    for (i, s) in sections.into_iter().enumerate() {
        if i > 0 && blanks {
            lines.push(Line::raw(""));
        }
        lines.extend(s);
    }
    // pages of two columns; the last page shown if asked beyond it
    let per_page = 2 * rows.max(1);
    let pages = lines.len().div_ceil(per_page).max(1);
    let page = match app.overlay() {
        Some(Overlay::Help { page }) => *page,
        _ => 0,
    };
    let page = page.min(pages - 1);
    let mut lines: Vec<Line> = lines
        .into_iter()
        .skip(page * per_page)
        .take(per_page)
        .collect();
    let per_column = lines.len().div_ceil(2).max(lines.len().min(rows));
    let right = lines.split_off(per_column.min(lines.len()));
    let left = lines;
    let title = if pages > 1 {
        theme.spell(&format!(
            " Help, page {}/{pages} (→ ← pages, Esc closes) ",
            page + 1
        ))
    } else {
        " Help (Esc closes) ".to_string()
    };
    // every page as tall as the first
    let height = if pages > 1 {
        rows
    } else {
        left.len().max(right.len())
    } as u16
        + 2;
    let rect = centered(area, 78, height);
    let block = Block::bordered()
        .border_style(theme.focus_border)
        .title(Line::styled(title, theme.title));
    let inner = block.inner(rect);
    let [l, r] = Layout::horizontal([Constraint::Percentage(50), Constraint::Fill(1)]).areas(inner);
    frame.render_widget(Clear, rect);
    frame.render_widget(block, rect);
    frame.render_widget(Paragraph::new(left), l);
    frame.render_widget(Paragraph::new(right), r);
}
