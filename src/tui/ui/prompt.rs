//! The file prompt: the name being typed, or the question before a file is
//! replaced.

use super::super::app::App;
use super::super::theme::Theme;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph};

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let Some(p) = app.prompt() else { return };
    let w = area.width.saturating_sub(4).clamp(20, 90);
    let rect = Rect::new(
        area.x + (area.width.saturating_sub(w)) / 2,
        area.y + area.height.saturating_sub(4),
        w,
        3.min(area.height),
    );
    // the end being typed stays in view
    let room = w.saturating_sub(14) as usize;
    let n = p.text.chars().count();
    let shown: String = if n > room {
        std::iter::once('…')
            .chain(p.text.chars().skip(n + 1 - room))
            .collect()
    } else {
        p.text.clone()
    };
    let line = if p.replacing {
        Line::from(vec![
            Span::raw(format!(" {shown} ")),
            Span::styled("exists: replace it? y / n", theme.error),
        ])
    } else {
        Line::from(vec![
            Span::styled(" file: ", theme.title),
            Span::raw(format!("{shown}▏")),
        ])
    };
    let block = Block::bordered()
        .border_style(theme.focus_border)
        .title(Line::styled(" Write (Enter), Esc cancels ", theme.title));
    frame.render_widget(Clear, rect);
    frame.render_widget(Paragraph::new(line).block(block), rect);
}
