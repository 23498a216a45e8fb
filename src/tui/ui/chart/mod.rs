//! The response chart: the chosen metric against ω for both sweeps, the
//! paper's impact symbols on the points, the LTV counterpart dashed, a pinned
//! curve faint, and the frequency cursor with its readout. Drawn in pure
//! steps: [`curves::gather`] from the explorer, [`curves::Curves::scaled`]
//! into the view's units, its y range in the ω window, then
//! [`sets::datasets`]; `render` adds the title, legend, readout and axes.

mod curves;
mod sets;

use super::super::app::{App, DIRECTIONS, Focus};
use super::super::theme::{Series, Theme, arrow, impact_glyph};
use super::axis;
use super::layers::{CLASSES, UNSETTLED_GLYPH, event_glyph};
use super::pins::{emptier_corner, pin_values};
use super::view::View;
use hypoid_core::names::Named;
use hypoid_core::{Direction, Metric, Status};
use ratatui::Frame;
use ratatui::layout::Constraint;
use ratatui::layout::Rect;
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Chart};

fn value_span(
    app: &App,
    dir: Direction,
    theme: &Theme,
    (metric, view): (Metric, &View),
    with_multiplier: bool,
) -> Vec<Span<'static>> {
    let arrow = arrow(dir);
    let p = app.results.main.at(dir, app.chart.cursor, app.grid_len());
    match p {
        Some(p) if p.status == Status::Ok => {
            let v = metric.of(&p.metrics);
            let mut spans = vec![
                Span::styled(format!(" {arrow}{} ", view.y_text(v)), theme.sweep(dir)),
                Span::styled(
                    format!("{} {}", impact_glyph(dir, p.impact), p.impact.name()),
                    theme.impact(dir, p.impact),
                ),
            ];
            // a transient's value: marked as the chart marks it
            if !p.kind.settled() {
                spans.push(Span::styled(format!(" {UNSETTLED_GLYPH}"), theme.dim));
            }
            if with_multiplier && let Some(f) = p.floquet {
                let near = f.near_bifurcation();
                spans.push(Span::styled(
                    format!(" |μ|{:.3}", f.max_modulus()),
                    if near { theme.error } else { theme.dim },
                ));
            }
            spans
        }
        Some(p) => vec![Span::styled(
            format!(" {arrow}{}", p.status.name()),
            theme.error,
        )],
        None => vec![Span::styled(format!(" {arrow}…"), theme.dim)],
    }
}

fn legend(theme: &Theme, show_ltv: bool, branches: bool) -> Line<'static> {
    let mut spans = Vec::new();
    for (dir, series) in [(Direction::Up, Series::Up), (Direction::Down, Series::Down)] {
        let glyphs: String = CLASSES.iter().map(|c| impact_glyph(dir, *c)).collect();
        spans.push(Span::styled(
            format!(" {}{} ", theme.sign(series), dir.name()),
            theme.sweep(dir),
        ));
        spans.push(Span::styled(glyphs, theme.sweep(dir)));
    }
    let mut sign = |series: Series, name: &str| {
        spans.push(Span::styled(
            format!(" {}{name}", theme.sign(series)),
            theme.series(series),
        ));
    };
    if show_ltv {
        sign(Series::Ltv, "LTV");
    }
    if branches {
        sign(Series::Branch, "branch");
        sign(Series::Unstable, "unstable");
    }
    spans.push(Span::raw(" "));
    Line::from(spans).right_aligned()
}

/// The legend as much as fits beside the title in `room` cells: whole,
/// then without the impact glyphs, then none; the title is never cut.
fn fitted_legend(full: Line<'static>, room: usize) -> Line<'static> {
    if full.width() <= room {
        return full;
    }
    // (spans alternate stroke+name, glyphs for the sweeps; others follow)
    let spans: Vec<Span<'static>> = full
        .spans
        .iter()
        .enumerate()
        .filter(|(i, _)| !(*i < 4 && i % 2 == 1))
        .map(|(_, s)| s.clone())
        .collect();
    let compact = Line::from(spans).right_aligned();
    if compact.width() <= room {
        compact
    } else {
        Line::default()
    }
}

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let metric = app.setup.metric;
    let label = metric.label();
    let marker = app.chart.marker.marker();
    let focused = app.edit.focus == Focus::Chart;
    let omega = app.cursor_omega();

    let view = View::of(app, metric);
    let mut readout = vec![Span::styled(
        format!(" {}", view.x_text(omega)),
        theme.cursor,
    )];
    // the multipliers' moduli fit beside the values on a wide chart; the
    // trace panel shows the multipliers of the traced branch in full
    let with_multiplier = area.width >= 72 && app.results.pins.is_empty();
    for dir in DIRECTIONS {
        readout.extend(value_span(
            app,
            dir,
            theme,
            (metric, &view),
            with_multiplier,
        ));
    }
    readout.extend(pin_values(app, theme, &view));
    // the events nearest the cursor: two on a wide chart, one otherwise
    let events_shown = match (area.width >= 110, app.results.pins.is_empty()) {
        (true, true) => 2,
        (_, true) | (true, false) => 1,
        _ => 0,
    };
    for e in app.nearest_events(events_shown) {
        readout.push(Span::styled(
            format!(" {} {} ω {:.4}", event_glyph(e.event), e.event.name(), e.mu),
            theme.event,
        ));
    }
    readout.push(Span::raw(" "));
    let zoomed = if app.chart.zoom.is_some() {
        " (zoomed)"
    } else {
        ""
    };
    let log = if app.chart.log_y { "log10 " } else { "" };
    let title = format!(" {log}{label} vs {}{zoomed} ", view.x_name);
    let block = Block::bordered()
        .border_style(theme.border(focused))
        .title(Line::styled(title.clone(), theme.title))
        .title(fitted_legend(
            legend(theme, app.chart.show_ltv, !app.branches().is_empty()),
            (area.width as usize).saturating_sub(title.chars().count() + 2),
        ))
        .title_bottom(Line::from(readout));

    let inner = block.inner(area);
    let plot_width = inner.width.saturating_sub(8).max(1) as usize;
    let window = app.window();
    let n = app.grid_len().max(1);
    let shown = window.hi - window.lo + 1;
    // one symbol of each sweep about every fourth cell
    let stride = (4 * shown).div_ceil(plot_width).max(1);

    // gather → the view's units → the window → the datasets
    let curves = curves::gather(app, metric, &view, (stride, n)).scaled(&view, app.chart.log_y);
    let (x_lo, x_hi) = app.omega_window();
    let (x_lo, x_hi) = (x_lo * view.sx, x_hi * view.sx);
    // the y axis follows the data in the ω window
    let (ylo, yhi) = curves.y_range((x_lo, x_hi)).unwrap_or((0.0, 1.0));
    let y_max = axis::fit_y(
        inner.height.saturating_sub(2),
        (inner.height / 3).max(2) as usize,
    );
    let x_ticks = axis::fit_x(
        x_lo,
        x_hi,
        inner.width.saturating_sub(8),
        (inner.width / 9).max(2) as usize,
    );
    let y_ticks = axis::ticks(ylo, yhi, y_max);
    let cursor = [
        (omega * view.sx, y_ticks[0]),
        (omega * view.sx, *y_ticks.last().unwrap_or(&1.0)),
    ];
    let cursor_style = if focused { theme.cursor } else { theme.dim };
    let dashes = sets::dashes(&curves, theme, stride);
    let pin_labels: Vec<String> = app.results.pins.iter().map(|p| p.label.clone()).collect();
    let look = sets::Look {
        theme,
        marker,
        cursor: cursor_style,
        stride,
        pin_labels: &pin_labels,
    };
    let sets = sets::datasets(&curves, &dashes, &cursor, &look);
    let corner = emptier_corner(
        curves
            .main
            .iter()
            .map(|(_, l)| l)
            .chain(curves.pins.iter().map(|(_, l)| l)),
        (x_lo, x_hi),
        (ylo, yhi),
    );
    let chart = Chart::new(sets)
        .legend_position(Some(corner))
        .hidden_legend_constraints((Constraint::Percentage(70), Constraint::Percentage(60)));
    let y_title = if app.chart.log_y {
        format!("log {}", view.y_unit)
    } else {
        view.y_unit.clone()
    };
    let x = axis::Scale {
        title: view.x_name,
        lo: x_lo,
        hi: x_hi,
        ticks: x_ticks,
    };
    let y = axis::Scale {
        title: &y_title,
        lo: ylo,
        hi: yhi,
        ticks: y_max,
    };
    let data = axis::render_chart(frame, area, (block, chart), (x, y), marker, theme.axis);
    // the cursor's mark on the x axis too: the line is beneath the curves,
    // so where one crosses it the mark still tells where the cursor is
    if let Some((r, bounds)) = data {
        let dots = if marker == Marker::Braille { 2 } else { 1 };
        let col = r.x + axis::column_of(omega * view.sx, bounds, r.width, dots) as u16;
        if col < r.right() && (bounds.0..=bounds.1).contains(&(omega * view.sx)) {
            frame.buffer_mut()[(col, r.bottom())]
                .set_char('┴')
                .set_style(cursor_style);
        }
    }
    // (for the mouse: where a click falls, in ω)
    app.hits
        .chart
        .set(data.map(|(r, (lo, hi))| (r, (lo / view.sx, hi / view.sx))));
}
