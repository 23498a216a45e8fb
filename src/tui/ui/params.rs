//! The parameter panel: every row with its value, changed rows marked, the
//! selected row's step in the bottom border, the editor in place.

use super::super::app::{App, Focus};
use super::super::theme::Theme;
use crate::tui::rows::{self, Row};
use hypoid_core::names::Named;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, List, ListItem, ListState};

const LABEL_WIDTH: usize = 9;

/// The text with the cursor, its last `width` characters where longer.
fn tail(text: &str, width: usize) -> String {
    let n = text.chars().count() + 1;
    if n <= width {
        return format!("{text}▏");
    }
    let skip = n + 1 - width;
    format!("…{}▏", text.chars().skip(skip).collect::<String>())
}

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let focused = app.edit.focus == Focus::Params;
    let border = theme.border(focused);
    let row = app.row();
    let step = if row.decided(&app.setup) {
        "from the gear rows".to_string()
    } else if row.ignored(&app.setup) {
        format!("ignored by {}", app.setup.params.model.name())
    } else if row.is_choice() {
        theme.spell("←/→ choose")
    } else {
        format!("step {}", rows::num(app.step()))
    };
    let block = Block::bordered()
        .border_style(border)
        .title(Line::styled(" Parameters ", theme.title))
        .title_bottom(Line::styled(format!(" {step} "), theme.dim).right_aligned());
    let value_width = (area.width as usize).saturating_sub(LABEL_WIDTH + 5);
    let items: Vec<ListItem> = app
        .edit
        .rows
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let changed = r.changed(&app.setup, &app.case.original);
            // a parameter the model does not read is greyed out
            let ignored = r.ignored(&app.setup) || r.decided(&app.setup);
            let mark = if changed { "•" } else { " " };
            let editing = app.edit.editor.as_ref().filter(|_| i == app.edit.selected);
            let value = match editing {
                // the end being typed stays in view: a long text shows its tail
                Some(ed) => Span::styled(
                    format!("{:>w$}", tail(&ed.text, value_width), w = value_width),
                    theme.changed.add_modifier(Modifier::UNDERLINED),
                ),
                None => Span::styled(
                    format!("{:>w$}", shown(theme, r.value(&app.setup)), w = value_width),
                    if ignored {
                        theme.dim
                    } else if changed {
                        theme.changed
                    } else {
                        ratatui::style::Style::new()
                    },
                ),
            };
            ListItem::new(Line::from(vec![
                Span::styled(mark, theme.changed),
                Span::styled(
                    format!("{:<LABEL_WIDTH$} ", label(theme, *r)),
                    if ignored {
                        theme.dim
                    } else {
                        ratatui::style::Style::new()
                    },
                ),
                value,
            ]))
        })
        .collect();
    let highlight = if focused {
        theme.selected
    } else {
        theme
            .selected
            .remove_modifier(Modifier::REVERSED)
            .add_modifier(Modifier::BOLD)
    };
    let total = items.len();
    let list = List::new(items).block(block).highlight_style(highlight);
    let mut state = ListState::default().with_selected(Some(app.edit.selected));
    frame.render_stateful_widget(list, area, &mut state);
    scroll_marks(frame, area, (state.offset(), total), theme);
    app.hits.params.set(Some((area, state.offset())));
}

/// "↑ N more" on the top border and "↓ N more" on the bottom one, where
/// rows are scrolled out of the panel.
fn scroll_marks(frame: &mut Frame, area: Rect, (offset, total): (usize, usize), theme: &Theme) {
    let shown = area.height.saturating_sub(2) as usize;
    let below = total.saturating_sub(offset + shown);
    let marks = [
        (offset, "↑", area.y),
        (below, "↓", area.bottom().saturating_sub(1)),
    ];
    for (n, arrow, y) in marks {
        if n > 0 && area.width > 14 {
            let text = format!(" {arrow} {n} more ");
            let x = if arrow == "↑" {
                area.right() - 2 - text.chars().count() as u16
            } else {
                area.x + 1
            };
            frame.buffer_mut().set_string(x, y, text, theme.key);
        }
    }
}

/// A row's name: in ASCII a parameter goes by its field name, which `--set`
/// and preset files use too.
fn label(theme: &Theme, r: Row) -> &'static str {
    match r {
        Row::Param(p) if theme.ascii => p.name(),
        _ => r.label(),
    }
}

/// A value as shown: angles end in "pi" in ASCII, where π cannot be drawn.
fn shown(theme: &Theme, v: String) -> String {
    if theme.ascii {
        v.replace('π', "pi")
    } else {
        v
    }
}
