//! Drawing: one module per screen region, all reading the [`App`] state.
//!
//! ```text
//! ┌params─┐┌chart (metric vs ω)──────────┐
//! │       ││                             │
//! │       │└─────────────────────────────┘
//! │       │┌p(t)──────────────┐┌p' vs p──┐
//! └───────┘└──────────────────┘└─────────┘
//! status: preset, progress, solver, message / key hints
//! ```

pub mod ascii;
mod axis;
pub mod basin;
mod chart;
mod help;
mod layers;
pub mod map;
mod messages;
mod orbits;
mod params;
mod picker;
mod pins;
mod prompt;
mod spectrum;
mod stability;
mod status;
mod trace;
mod view;
pub mod waterfall;

use super::app::{App, Overlay};
use super::theme::Theme;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Style};
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Wrap};

/// Smallest terminal the layout works in.
pub const MIN_WIDTH: u16 = 60;
pub const MIN_HEIGHT: u16 = 18;
/// Width of the parameter panel.
const PARAMS_WIDTH: u16 = 29;

pub fn draw(frame: &mut Frame, app: &App, theme: &Theme) {
    let area = frame.area();
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        too_small(frame, area);
    } else {
        let [body, status_area] =
            Layout::vertical([Constraint::Fill(1), Constraint::Length(2)]).areas(area);
        let [params_area, right] =
            Layout::horizontal([Constraint::Length(PARAMS_WIDTH), Constraint::Fill(1)]).areas(body);
        let [chart_area, trace_area] =
            Layout::vertical([Constraint::Percentage(60), Constraint::Fill(1)]).areas(right);
        // the stability strip under the chart, when shown and there is room
        let (chart_area, strip_area) =
            if app.stability_shown() && chart_area.height >= stability::HEIGHT + 6 {
                let [c, s] =
                    Layout::vertical([Constraint::Fill(1), Constraint::Length(stability::HEIGHT)])
                        .areas(chart_area);
                (c, Some(s))
            } else {
                (chart_area, None)
            };
        params::render(frame, params_area, app, theme);
        if app.basins_shown() {
            basin::render(frame, chart_area, app, theme);
        } else if app.waterfall_shown() {
            waterfall::render(frame, chart_area, app, theme);
        } else if app.map_shown() {
            map::render(frame, chart_area, app, theme);
        } else if app.orbits_shown() {
            orbits::render(frame, chart_area, app, theme);
        } else {
            chart::render(frame, chart_area, app, theme);
        }
        if let Some(s) = strip_area {
            stability::render(frame, s, app, theme);
        }
        trace::render(frame, trace_area, app, theme);
        status::render(frame, status_area, app, theme);
        match app.overlay() {
            Some(Overlay::Picker(_)) => picker::render(frame, body, app, theme),
            Some(Overlay::Help { .. }) => help::render(frame, body, app, theme),
            Some(Overlay::Messages) => messages::render(frame, body, app, theme),
            Some(Overlay::Pins { .. }) => pins::render(frame, body, app, theme),
            Some(Overlay::Prompt(_)) => prompt::render(frame, body, app, theme),
            None => {}
        }
    }
    if theme.mono {
        strip_colors(frame);
    }
    if theme.ascii {
        ascii::transliterate(frame.buffer_mut());
    }
}

fn too_small(frame: &mut Frame, area: Rect) {
    let text = vec![
        Line::from("Terminal too small"),
        Line::from(format!(
            "{}x{} here, {MIN_WIDTH}x{MIN_HEIGHT} needed",
            area.width, area.height
        )),
        Line::from("enlarge it, or press q to quit"),
    ];
    frame.render_widget(Paragraph::new(text).wrap(Wrap { trim: true }), area);
}

/// Under NO_COLOR no cell may carry a colour: crossterm would turn the colour
/// change into a bare reset that also clears bold and reversed.
fn strip_colors(frame: &mut Frame) {
    for cell in &mut frame.buffer_mut().content {
        cell.set_style(Style::new().fg(Color::Reset).bg(Color::Reset));
    }
}

/// A rectangle of at most `w`×`h` centred in `area`.
fn centered(area: Rect, w: u16, h: u16) -> Rect {
    let w = w.min(area.width);
    let h = h.min(area.height);
    Rect::new(
        area.x + (area.width - w) / 2,
        area.y + (area.height - h) / 2,
        w,
        h,
    )
}
