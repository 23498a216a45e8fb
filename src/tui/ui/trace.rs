//! The trace panel: p(t) at the cursor frequency over a few periods with the
//! contact surfaces p = ±d (the paper's Fig. 3 b–d), and the phase portrait
//! p' against p.

use super::super::app::{App, TraceState};
use super::super::theme::Theme;
use super::axis;
use crate::sweep::trace::Trace;
use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Style;
use ratatui::text::Line;
use ratatui::widgets::{Block, Chart, Dataset, GraphType, Paragraph};

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let [time_area, phase_area] =
        Layout::horizontal([Constraint::Percentage(60), Constraint::Fill(1)]).areas(area);
    let trace = match &app.trace {
        TraceState::Ready { direction, trace } => {
            let arrow = if *direction == crate::sweep::Direction::Up {
                "↑"
            } else {
                "↓"
            };
            let title = format!(" p(t) ω {:.3}{arrow} ", trace.omega);
            Some((trace, title))
        }
        _ => None,
    };
    let Some((tr, title)) = trace else {
        let text = match &app.trace {
            TraceState::Pending { omega, direction } => {
                format!("tracing ω {omega:.3} on the {} branch…", direction.name())
            }
            TraceState::Failed(e) => format!("trace failed: {e}"),
            _ => "the trace at the cursor appears once its point is solved".into(),
        };
        let style = if matches!(app.trace, TraceState::Failed(_)) {
            theme.error
        } else {
            theme.dim
        };
        let block = Block::bordered()
            .border_style(theme.dim)
            .title(Line::styled(" Time history ", theme.title));
        frame.render_widget(Paragraph::new(Line::styled(text, style)).block(block), area);
        return;
    };
    let marker = app.marker.marker();
    render_time(frame, time_area, tr, &title, marker, theme);
    render_phase(frame, phase_area, tr, marker, theme);
}

fn line_set(data: &[(f64, f64)], marker: ratatui::symbols::Marker, style: Style) -> Dataset<'_> {
    Dataset::default()
        .data(data)
        .graph_type(GraphType::Line)
        .marker(marker)
        .style(style)
}

/// The contact surfaces p = ±d (p = 0 once without backlash).
fn surfaces(d: f64) -> Vec<f64> {
    if d > 0.0 { vec![d, -d] } else { vec![0.0] }
}

fn render_time(
    frame: &mut Frame,
    area: Rect,
    tr: &Trace,
    title: &str,
    marker: ratatui::symbols::Marker,
    theme: &Theme,
) {
    let period = 2.0 * std::f64::consts::PI / tr.omega;
    let pts: Vec<(f64, f64)> =
        tr.t.iter()
            .zip(&tr.p)
            .map(|(t, p)| (t / period, *p))
            .collect();
    let t_end = pts.last().map_or(1.0, |p| p.0);
    let (lo, hi) = axis::range(tr.p.iter().copied().chain([tr.d, -tr.d])).unwrap_or((-1.0, 1.0));
    let inner_h = area.height.saturating_sub(2);
    let y = axis::axis("p", lo, hi, (inner_h * 2 / 3).max(3) as usize, theme.axis);
    let x = axis::axis(
        "t/T",
        0.0,
        t_end,
        (area.width / 10).max(2) as usize,
        theme.axis,
    );
    let walls: Vec<[(f64, f64); 2]> = surfaces(tr.d)
        .into_iter()
        .map(|p| [(0.0, p), (t_end, p)])
        .collect();
    let mut sets: Vec<_> = walls
        .iter()
        .map(|w| line_set(w, marker, theme.contact))
        .collect();
    sets.push(line_set(&pts, marker, theme.trace));
    let block = Block::bordered()
        .border_style(theme.dim)
        .title(Line::styled(title.to_string(), theme.title))
        .title(Line::styled(" ─±d ", theme.contact).right_aligned());
    let chart = Chart::new(sets)
        .block(block)
        .x_axis(x)
        .y_axis(y)
        .legend_position(None);
    frame.render_widget(chart, area);
}

fn render_phase(
    frame: &mut Frame,
    area: Rect,
    tr: &Trace,
    marker: ratatui::symbols::Marker,
    theme: &Theme,
) {
    let pts: Vec<(f64, f64)> = tr.p.iter().zip(&tr.v).map(|(p, v)| (*p, *v)).collect();
    let (plo, phi) = axis::range(tr.p.iter().copied().chain([tr.d, -tr.d])).unwrap_or((-1.0, 1.0));
    let (vlo, vhi) = axis::range(tr.v.iter().copied()).unwrap_or((-1.0, 1.0));
    let inner_h = area.height.saturating_sub(2);
    let x = axis::axis("p", plo, phi, (area.width / 6).max(3) as usize, theme.axis);
    let v_ticks_max = (inner_h * 2 / 3).max(3) as usize;
    let y = axis::axis("p'", vlo, vhi, v_ticks_max, theme.axis);
    let v_ticks = axis::ticks(vlo, vhi, v_ticks_max);
    let (v0, v1) = (v_ticks[0], *v_ticks.last().unwrap_or(&1.0));
    let walls: Vec<[(f64, f64); 2]> = surfaces(tr.d)
        .into_iter()
        .map(|p| [(p, v0), (p, v1)])
        .collect();
    let mut sets: Vec<_> = walls
        .iter()
        .map(|w| line_set(w, marker, theme.contact))
        .collect();
    sets.push(line_set(&pts, marker, theme.trace));
    let block = Block::bordered()
        .border_style(theme.dim)
        .title(Line::styled(" p' vs p ", theme.title));
    let chart = Chart::new(sets)
        .block(block)
        .x_axis(x)
        .y_axis(y)
        .legend_position(None);
    frame.render_widget(chart, area);
}
