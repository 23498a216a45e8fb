//! The messages overlay (`m`): what the status line said this session,
//! newest first, errors marked, each message whole (wrapped).

use super::super::app::App;
use super::super::theme::Theme;
use super::centered;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, Paragraph, Wrap};

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let rect = centered(
        area,
        area.width.saturating_sub(4).max(20),
        area.height.saturating_sub(2).max(5),
    );
    let lines: Vec<Line> = if app.messages.history.is_empty() {
        vec![Line::styled("no messages yet", theme.dim)]
    } else {
        app.messages
            .history
            .iter()
            .rev()
            .map(|m| {
                let (mark, style) = if m.error {
                    ("! ", theme.error)
                } else {
                    ("  ", ratatui::style::Style::new())
                };
                Line::from(vec![
                    Span::styled(mark, theme.error),
                    Span::styled(m.text.clone(), style),
                ])
            })
            .collect()
    };
    let block = Block::bordered()
        .border_style(theme.focus_border)
        .title(Line::styled(
            format!(
                " Messages, newest first ({}; Esc closes) ",
                app.messages.history.len()
            ),
            theme.title,
        ));
    frame.render_widget(Clear, rect);
    frame.render_widget(
        Paragraph::new(lines)
            .wrap(Wrap { trim: false })
            .block(block),
        rect,
    );
}
