//! The response chart: the chosen metric against ω for both sweeps, the
//! paper's impact symbols on the points, the LTV counterpart dashed, a pinned
//! curve faint, and the frequency cursor with its readout.

use super::super::app::{App, DIRECTIONS, Focus};
use super::super::theme::{Series, Stroke, Theme, arrow, impact_glyph};
use super::axis;
use super::layers::{
    BIFURCATION_GLYPH, CLASSES, class_points, event_glyph, events, line, near_bifurcation, runs,
    stroked,
};
use super::pins::{emptier_corner, pin_digit, pin_values};
use super::view::View;
use crate::worker::Curve;
use hypoid_core::names::Named;
use hypoid_core::{Direction, Event, Metric, Status};
use ratatui::Frame;
use ratatui::layout::Constraint;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Chart, Dataset, GraphType};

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
        ))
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

/// y as the axis draws it: log10 where asked (values ≤ 0 dropped).
fn y_axis(pts: &mut Vec<(f64, f64)>, log: bool) {
    if log {
        pts.retain(|p| p.1 > 0.0);
        for p in pts.iter_mut() {
            p.1 = p.1.log10();
        }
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
        .border_style(if focused {
            theme.focus_border
        } else {
            theme.dim
        })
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

    let main: Vec<_> = DIRECTIONS
        .iter()
        .map(|&d| (d, line(app.results.main.get(d), metric)))
        .collect();
    let ltv: Vec<_> = if app.chart.show_ltv {
        DIRECTIONS
            .iter()
            .map(|&d| line(app.sweeps(Curve::Ltv).get(d), metric))
            .collect()
    } else {
        Vec::new()
    };
    // each pin in its own case's units (none in SI without a gear section)
    let pins: Vec<(usize, Vec<(f64, f64)>)> = app
        .results
        .pins
        .iter()
        .enumerate()
        .filter_map(|(k, p)| Some((k, p, View::of_pin(&view, p, metric)?)))
        .flat_map(|(k, p, own)| {
            DIRECTIONS.map(|d| {
                let mut l = line(p.sweeps.get(d), metric);
                own.scale(&mut l);
                y_axis(&mut l, app.chart.log_y);
                (k, l)
            })
        })
        .collect();
    let near: Vec<_> = DIRECTIONS
        .iter()
        .map(|&d| near_bifurcation(app.results.main.get(d), metric))
        .collect();
    let markers: Vec<_> = DIRECTIONS
        .iter()
        .flat_map(|&d| {
            CLASSES.map(|c| {
                (
                    d,
                    c,
                    class_points(app.results.main.get(d), metric, c, (stride, n)),
                )
            })
        })
        .collect();
    let branch_runs: Vec<_> = app
        .branches()
        .iter()
        .flat_map(|b| runs(b, metric))
        .collect();
    let branch_events: Vec<_> = app
        .branches()
        .iter()
        .flat_map(|b| events(b, metric))
        .collect();

    // in the view's units, and log10 where asked, from here on
    let (mut main, mut ltv, mut near, mut markers) = (main, ltv, near, markers);
    let (mut branch_runs, mut branch_events) = (branch_runs, branch_events);
    let lists = main
        .iter_mut()
        .map(|(_, l)| l)
        .chain(ltv.iter_mut())
        .chain(near.iter_mut())
        .chain(markers.iter_mut().map(|(_, _, l)| l))
        .chain(branch_runs.iter_mut().map(|(_, r)| r));
    for l in lists {
        view.scale(l);
        y_axis(l, app.chart.log_y);
    }
    for (_, xy) in &mut branch_events {
        view.scale(std::slice::from_mut(xy));
    }
    if app.chart.log_y {
        branch_events.retain(|(_, xy)| xy.1 > 0.0);
        for (_, xy) in &mut branch_events {
            xy.1 = xy.1.log10();
        }
    }
    // dashed curves as one scatter of dots each: a dataset per dash would
    // cost a canvas layer each, up to 10× the frame (BENCHMARKS.md)
    let stroke = |series| theme.stroke(series, stride);
    let ltv_dashes: Vec<_> = ltv
        .iter()
        .filter_map(|l| stroked(l, stroke(Series::Ltv)))
        .collect();
    let branch_dashes: Vec<_> = branch_runs
        .iter()
        .filter_map(|(stable, r)| {
            let series = if *stable {
                Series::Branch
            } else {
                Series::Unstable
            };
            Some((series, stroked(r, stroke(series))?))
        })
        .collect();
    // each pin's digit along its curve, about every twelfth cell
    let pin_marks: Vec<(usize, Vec<(f64, f64)>)> = pins
        .iter()
        .map(|(k, l)| {
            (
                *k,
                l.iter()
                    .copied()
                    .skip(k * stride)
                    .step_by(3 * stride)
                    .collect(),
            )
        })
        .collect();

    // the y axis follows the data in the ω window
    let (x_lo, x_hi) = app.omega_window();
    let (x_lo, x_hi) = (x_lo * view.sx, x_hi * view.sx);
    let in_window = |p: &&(f64, f64)| p.0 >= x_lo - 1e-12 && p.0 <= x_hi + 1e-12;
    let all_y = main
        .iter()
        .flat_map(|(_, l)| l)
        .chain(ltv.iter().flatten())
        .chain(pins.iter().flat_map(|(_, l)| l))
        .chain(branch_runs.iter().flat_map(|(_, r)| r))
        .filter(in_window)
        .map(|p| p.1);
    let (ylo, yhi) = axis::range(all_y).unwrap_or((0.0, 1.0));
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

    let line_set = |data, style: Style| {
        Dataset::default()
            .data(data)
            .graph_type(GraphType::Line)
            .marker(marker)
            .style(style)
    };
    let dots = |data, style: Style| {
        Dataset::default()
            .data(data)
            .graph_type(GraphType::Scatter)
            .marker(marker)
            .style(style)
    };
    let scatter = |data, glyph: char, style: Style| {
        Dataset::default()
            .data(data)
            .graph_type(GraphType::Scatter)
            .marker(Marker::Custom(glyph))
            .style(style)
    };
    let cursor_style = if focused { theme.cursor } else { theme.dim };
    let mut sets = vec![line_set(&cursor[..], cursor_style)];
    // the first line of each pin is named: the chart's legend lists those
    sets.extend(pins.iter().enumerate().map(|(i, (k, l))| {
        let set = line_set(l, theme.pin(*k));
        if i % 2 == 0 {
            set.name(format!("{} {}", pin_digit(*k), app.results.pins[*k].label))
        } else {
            set
        }
    }));
    sets.extend(ltv_dashes.iter().map(|l| dots(l, theme.ltv)));
    sets.extend(
        branch_dashes
            .iter()
            .map(|(series, l)| dots(l, theme.series(*series))),
    );
    sets.extend(
        branch_runs
            .iter()
            .filter(|(stable, _)| stroke(Series::Branch) == Stroke::Solid && *stable)
            .map(|(_, r)| line_set(r, theme.branch)),
    );
    // without colour the down sweep is dashed, so the two stay apart
    let sweep_series = |d: Direction| match d {
        Direction::Up => Series::Up,
        Direction::Down => Series::Down,
    };
    let sweep_dashes: Vec<_> = main
        .iter()
        .filter_map(|(d, l)| Some((*d, stroked(l, stroke(sweep_series(*d)))?)))
        .collect();
    sets.extend(
        main.iter()
            .filter(|(d, _)| stroke(sweep_series(*d)) == Stroke::Solid)
            .map(|(d, l)| line_set(l, theme.sweep(*d))),
    );
    sets.extend(sweep_dashes.iter().map(|(d, l)| dots(l, theme.sweep(*d))));
    sets.extend(
        pin_marks
            .iter()
            .map(|(k, pts)| scatter(pts, pin_digit(*k), theme.pin(*k))),
    );
    sets.extend(
        markers
            .iter()
            .map(|(d, c, pts)| scatter(pts, impact_glyph(*d, *c), theme.impact(*d, *c))),
    );
    sets.extend(
        near.iter()
            .map(|pts| scatter(pts, BIFURCATION_GLYPH, theme.error)),
    );
    let event_points: Vec<(Event, [(f64, f64); 1])> =
        branch_events.iter().map(|(e, xy)| (*e, [*xy])).collect();
    sets.extend(
        event_points
            .iter()
            .map(|(e, xy)| scatter(xy, event_glyph(*e), theme.event)),
    );
    let corner = emptier_corner(
        main.iter()
            .map(|(_, l)| l)
            .chain(pins.iter().map(|(_, l)| l)),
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
