//! Pins: the list (`P`), each pinned curve with its digit, style and label
//! (`d` removes the selected one); and how they show on the chart: their
//! digits, their values at the cursor, where their legend goes.

use super::super::app::{App, MAX_PINS, Overlay};
use super::super::theme::Theme;
use super::centered;
use super::view::View;
use hypoid_core::Direction;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Clear, LegendPosition, List, ListItem, ListState};

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let widest = app
        .results
        .pins
        .iter()
        .map(|p| p.label.chars().count() + 37)
        .max();
    let w = (widest.unwrap_or(20) as u16 + 10).clamp(40, area.width.saturating_sub(4).max(20));
    let rect = centered(area, w, (app.results.pins.len() as u16 + 2).max(3));
    let items: Vec<ListItem> = if app.results.pins.is_empty() {
        vec![ListItem::new(Line::styled(
            "no pins: c pins the curve",
            theme.dim,
        ))]
    } else {
        app.results
            .pins
            .iter()
            .enumerate()
            .map(|(k, p)| {
                let units = match p.scales {
                    None => " (no gear section: model units only)",
                    Some(_) => "",
                };
                ListItem::new(Line::from(vec![
                    Span::styled(format!(" {} ━ ", k + 1), theme.pin(k)),
                    Span::raw(theme.spell(&p.label)),
                    Span::styled(units, theme.dim),
                ]))
            })
            .collect()
    };
    let block = Block::bordered()
        .border_style(theme.focus_border)
        .title(Line::styled(
            format!(
                " Pins ({} of {MAX_PINS}; d removes, Esc closes) ",
                app.results.pins.len()
            ),
            theme.title,
        ));
    frame.render_widget(Clear, rect);
    let list = List::new(items)
        .block(block)
        .highlight_style(theme.selected);
    let selected = match app.overlay() {
        Some(Overlay::Pins { selected }) if !app.results.pins.is_empty() => Some(*selected),
        _ => None,
    };
    let mut state = ListState::default().with_selected(selected);
    frame.render_stateful_widget(list, rect, &mut state);
}

/// The digit drawn along pin k's curve, and beside its label.
pub(super) fn pin_digit(k: usize) -> char {
    char::from_digit(k as u32 + 1, 10).unwrap_or('#')
}

/// Every pin's value at the cursor, for the readout: " 1:3.052 2:2.871",
/// each in its own case's units (at the cursor's rpm in SI); a pin without
/// a gear section says that it has no SI.
pub(super) fn pin_values(app: &App, theme: &Theme, view: &View) -> Vec<Span<'static>> {
    let (omega, metric) = (app.cursor_omega(), app.setup.metric);
    app.results
        .pins
        .iter()
        .enumerate()
        .map(|(k, pin)| {
            let Some(own) = View::of_pin(view, pin, metric) else {
                return Span::styled(format!(" {}:model units only", pin_digit(k)), theme.pin(k));
            };
            let omega = omega * view.sx / own.sx;
            let up = pin.value_at(Direction::Up, omega, metric);
            let down = pin.value_at(Direction::Down, omega, metric);
            let text = match (up, down) {
                (Some(u), Some(d)) if (u - d).abs() > 1e-3 * u.abs().max(1e-12) => {
                    format!("{}/{}", own.y_text(u), own.y_text(d))
                }
                (Some(v), _) | (None, Some(v)) => own.y_text(v),
                (None, None) => "…".into(),
            };
            Span::styled(format!(" {}:{text}", pin_digit(k)), theme.pin(k))
        })
        .collect()
}

/// The top corner where fewer points of `lines` fall (the third of the x
/// range and the upper half of y there): the pins' legend covers less.
pub(super) fn emptier_corner<'a>(
    lines: impl Iterator<Item = &'a Vec<(f64, f64)>>,
    (x_lo, x_hi): (f64, f64),
    (y_lo, y_hi): (f64, f64),
) -> LegendPosition {
    let (third, mid) = ((x_hi - x_lo) / 3.0, f64::midpoint(y_lo, y_hi));
    let (mut left, mut right) = (0, 0);
    for &(x, _) in lines.flatten().filter(|p| p.1 >= mid) {
        if (x_lo..x_lo + third).contains(&x) {
            left += 1;
        } else if (x_hi - third..=x_hi).contains(&x) {
            right += 1;
        }
    }
    if right < left {
        LegendPosition::TopRight
    } else {
        LegendPosition::TopLeft
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_legend_goes_to_the_top_corner_with_fewer_points() {
        let rising: Vec<(f64, f64)> = (0..=20)
            .map(|i| (f64::from(i) / 10.0, f64::from(i)))
            .collect();
        let falling: Vec<(f64, f64)> = rising.iter().map(|&(x, y)| (x, 20.0 - y)).collect();
        let at = |l: &Vec<(f64, f64)>| emptier_corner(std::iter::once(l), (0.0, 2.0), (0.0, 20.0));
        assert_eq!(at(&rising), LegendPosition::TopLeft);
        assert_eq!(at(&falling), LegendPosition::TopRight);
    }
}
