//! The preset picker: every embedded preset and `./presets` file with its
//! title (or why it does not load).

use super::super::app::App;
use super::super::theme::Theme;
use super::centered;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, List, ListItem, ListState};

/// The widest the name column gets; longer names are cut with ….
const MAX_NAME: usize = 24;

/// `text` in at most `width` characters: cut with … where it is longer.
pub fn cut(text: &str, width: usize) -> String {
    if text.chars().count() <= width {
        return text.to_string();
    }
    let mut s: String = text.chars().take(width.saturating_sub(1)).collect();
    if width > 0 {
        s.push('…');
    }
    s
}

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let Some(picker) = app.picker() else {
        return;
    };
    let rect = centered(area, area.width.saturating_sub(4).max(40), area.height);
    let shown = picker.visible();
    // the name column as wide as the longest name; titles cut with … to the
    // room that is left (inside the borders)
    let name_w = picker
        .entries
        .iter()
        .map(|e| e.name.chars().count())
        .max()
        .unwrap_or(0)
        .min(MAX_NAME);
    let room = (rect.width as usize).saturating_sub(2 + name_w + 1);
    let items: Vec<ListItem> = shown
        .iter()
        .map(|&i| &picker.entries[i])
        .map(|e| {
            let title = match &e.title {
                Ok(t) => Span::raw(cut(t, room)),
                Err(err) => Span::styled(cut(&err.to_string(), room), theme.error),
            };
            ListItem::new(Line::from(vec![
                Span::styled(format!("{:<name_w$} ", cut(&e.name, name_w)), theme.key),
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
