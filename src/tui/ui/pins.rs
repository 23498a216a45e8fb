//! The pin list (`P`): each pinned curve with its digit, style and label;
//! `d` removes the selected one.

use super::super::app::{App, MAX_PINS};
use super::super::theme::Theme;
use super::centered;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, List, ListItem, ListState};

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let widest = app.pins.iter().map(|p| p.label.chars().count()).max();
    let w = (widest.unwrap_or(20) as u16 + 10).clamp(40, area.width.saturating_sub(4).max(20));
    let rect = centered(area, w, (app.pins.len() as u16 + 2).max(3));
    let items: Vec<ListItem> = if app.pins.is_empty() {
        vec![ListItem::new(Line::styled(
            "no pins: c pins the curve",
            theme.dim,
        ))]
    } else {
        app.pins
            .iter()
            .enumerate()
            .map(|(k, p)| {
                ListItem::new(Line::from(vec![
                    Span::styled(format!(" {} ━ ", k + 1), theme.pin(k)),
                    Span::raw(p.label.clone()),
                ]))
            })
            .collect()
    };
    let block = Block::bordered()
        .border_style(theme.focus_border)
        .title(Line::styled(
            format!(
                " Pins ({} of {MAX_PINS}; d removes, Esc closes) ",
                app.pins.len()
            ),
            theme.title,
        ));
    frame.render_widget(Clear, rect);
    let list = List::new(items)
        .block(block)
        .highlight_style(theme.selected);
    let selected = (!app.pins.is_empty()).then_some(app.pin_selected);
    let mut state = ListState::default().with_selected(selected);
    frame.render_stateful_widget(list, rect, &mut state);
}
