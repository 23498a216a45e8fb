//! The preset picker: every embedded preset and `./presets` file with its
//! title (or why it does not load).

use super::super::app::App;
use super::super::theme::Theme;
use super::centered;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, List, ListItem, ListState};

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let Some(picker) = &app.picker else {
        return;
    };
    let rect = centered(area, area.width.saturating_sub(4).max(40), area.height);
    let shown = picker.visible();
    let items: Vec<ListItem> = shown
        .iter()
        .map(|&i| &picker.entries[i])
        .map(|e| {
            let title = match &e.title {
                Ok(t) => Span::raw(t.clone()),
                Err(err) => Span::styled(err.clone(), theme.error),
            };
            ListItem::new(Line::from(vec![
                Span::styled(format!("{:<13} ", e.name), theme.key),
                title,
            ]))
        })
        .collect();
    let block = Block::bordered()
        .border_style(theme.focus_border)
        .title(Line::styled(
            match (picker.filtering, picker.filter.is_empty()) {
                (false, true) => format!(
                    " Presets ({}) — Enter loads, / filters, Esc closes ",
                    picker.entries.len()
                ),
                (typing, _) => format!(
                    " Presets ({} of {}) /{}{} ",
                    shown.len(),
                    picker.entries.len(),
                    picker.filter,
                    if typing { "▏" } else { "" }
                ),
            },
            theme.title,
        ));
    let list = List::new(items)
        .block(block)
        .highlight_style(theme.selected);
    let selected = (!shown.is_empty()).then_some(picker.selected);
    let mut state = ListState::default().with_selected(selected);
    frame.render_widget(Clear, rect);
    frame.render_stateful_widget(list, rect, &mut state);
}
