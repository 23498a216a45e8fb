//! The response chart: the chosen metric against ω for both sweeps, the
//! paper's impact symbols on the points, the LTV counterpart dashed, a pinned
//! curve faint, and the frequency cursor with its readout.

use super::super::app::{App, DIRECTIONS, Focus, Sweeps};
use super::super::theme::{Theme, arrow, impact_glyph};
use super::axis;
use super::view::View;
use crate::worker::Curve;
use hypoid_core::names::Named;
use hypoid_core::{Branch, Direction, Event, Impact, Metric, Status, SweepPoint};
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Chart, Dataset, GraphType};

const CLASSES: [Impact; 3] = [Impact::None, Impact::Single, Impact::Double];

/// The mark drawn on points close to a bifurcation (fold, period
/// doubling): the branch may end nearby.
pub const BIFURCATION_GLYPH: char = '!';

/// (ω, value) of the points of one sweep close to a bifurcation.
fn near_bifurcation(points: &[SweepPoint], metric: Metric) -> Vec<(f64, f64)> {
    points
        .iter()
        .filter(|p| p.status == Status::Ok)
        .filter(|p| p.floquet.is_some_and(|f| f.near_bifurcation()))
        .map(|p| (p.omega, metric.of(&p.metrics)))
        .filter(|(_, y)| y.is_finite())
        .collect()
}

/// (ω, value) of the solved points of one sweep, in sweep order.
fn line(points: &[SweepPoint], metric: Metric) -> Vec<(f64, f64)> {
    points
        .iter()
        .filter(|p| p.status == Status::Ok)
        .map(|p| (p.omega, metric.of(&p.metrics)))
        .filter(|(_, y)| y.is_finite())
        .collect()
}

/// Points of one impact class, thinned so that symbols do not fill every
/// cell and hide the line; a point where the class changes is always kept.
/// The two sweeps are thinned out of phase, so that where they coincide the
/// symbols of both show.
fn class_points(
    points: &[SweepPoint],
    metric: Metric,
    class: Impact,
    (stride, n): (usize, usize),
) -> Vec<(f64, f64)> {
    let phase = |p: &SweepPoint| match p.direction {
        Direction::Up => 0,
        Direction::Down => stride / 2,
    };
    let mut out = Vec::new();
    let mut prev: Option<Impact> = None;
    for p in points {
        if p.status != Status::Ok {
            prev = None;
            continue;
        }
        let boundary = prev != Some(p.impact);
        prev = Some(p.impact);
        let grid_index = p.direction.grid_index(p.index, n).unwrap_or(0);
        let shown = boundary || grid_index % stride == phase(p);
        let y = metric.of(&p.metrics);
        if y.is_finite() && p.impact == class && shown {
            out.push((p.omega, y));
        }
    }
    out
}

/// A polyline cut into dashes of `dash` points with gaps as long.
fn dashes(pts: &[(f64, f64)], dash: usize) -> Vec<Vec<(f64, f64)>> {
    pts.windows(2)
        .enumerate()
        .filter(|(i, _)| (i / dash).is_multiple_of(2))
        .map(|(_, w)| w.to_vec())
        .collect()
}

fn value_span(
    app: &App,
    dir: Direction,
    theme: &Theme,
    (metric, view): (Metric, &View),
    with_multiplier: bool,
) -> Vec<Span<'static>> {
    let arrow = arrow(dir);
    let p = app.main.at(dir, app.cursor, app.grid_len());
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

/// The letter drawn at an event of a continued branch.
pub fn event_glyph(e: Event) -> char {
    match e {
        Event::Fold => 'F',
        Event::PeriodDoubling => 'D',
        Event::NeimarkSacker => 'N',
        Event::Grazing => 'G',
        Event::BranchPoint => 'B',
        Event::End => '|',
    }
}

/// A branch as polylines of one stability each (neighbours share their
/// boundary point, so the curve stays connected), stable first.
fn runs(b: &Branch, metric: Metric) -> Vec<(bool, Vec<(f64, f64)>)> {
    let mut out: Vec<(bool, Vec<(f64, f64)>)> = Vec::new();
    for p in &b.points {
        let xy = (p.mu, metric.of(&p.metrics));
        match out.last_mut() {
            Some((stable, run)) if *stable == p.stable() => run.push(xy),
            Some((_, run)) => {
                let last = *run.last().unwrap_or(&xy);
                out.push((p.stable(), vec![last, xy]));
            }
            None => out.push((p.stable(), vec![xy])),
        }
    }
    out
}

/// (ω, value) of a branch's events but its end, by kind.
fn events(b: &Branch, metric: Metric) -> Vec<(Event, (f64, f64))> {
    b.events
        .iter()
        .filter(|e| e.event != Event::End)
        .filter_map(|e| Some((e.event, (e.mu, metric.of(&b.points.get(e.index)?.metrics)))))
        .collect()
}

fn legend(theme: &Theme, show_ltv: bool, pinned: bool, branches: bool) -> Line<'static> {
    let mut spans = Vec::new();
    for dir in DIRECTIONS {
        let glyphs: String = CLASSES.iter().map(|c| impact_glyph(dir, *c)).collect();
        let stroke = if theme.mono && dir == Direction::Down {
            '╌'
        } else {
            '━'
        };
        spans.push(Span::styled(
            format!(" {stroke}{} ", dir.name()),
            theme.sweep(dir),
        ));
        spans.push(Span::styled(glyphs, theme.sweep(dir)));
    }
    if show_ltv {
        spans.push(Span::styled(" ╌LTV", theme.ltv));
    }
    if pinned {
        spans.push(Span::styled(" ─pin", theme.pinned));
    }
    if branches {
        spans.push(Span::styled(" ━branch", theme.branch));
        spans.push(Span::styled(" ╌unstable", theme.branch_unstable));
    }
    spans.push(Span::raw(" "));
    Line::from(spans).right_aligned()
}

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let metric = app.setup.metric;
    let label = metric.label();
    let marker = app.marker.marker();
    let focused = app.focus == Focus::Chart;
    let omega = app.cursor_omega();

    let view = View::of(app, metric);
    let mut readout = vec![Span::styled(
        format!(" {}", view.x_text(omega)),
        theme.cursor,
    )];
    // the multipliers' moduli fit beside the values on a wide chart; the
    // trace panel shows the multipliers of the traced branch in full
    let with_multiplier = area.width >= 72;
    for dir in DIRECTIONS {
        readout.extend(value_span(
            app,
            dir,
            theme,
            (metric, &view),
            with_multiplier,
        ));
    }
    // the events nearest the cursor: two on a wide chart, one otherwise
    for e in app.nearest_events(if area.width >= 110 { 2 } else { 1 }) {
        readout.push(Span::styled(
            format!(" {} {} ω {:.4}", event_glyph(e.event), e.event.name(), e.mu),
            theme.event,
        ));
    }
    readout.push(Span::raw(" "));
    let block = Block::bordered()
        .border_style(if focused {
            theme.focus_border
        } else {
            theme.dim
        })
        .title(Line::styled(
            format!(" {label} vs {} ", view.x_name),
            theme.title,
        ))
        .title(legend(
            theme,
            app.show_ltv,
            app.pinned.is_some(),
            !app.branches().is_empty(),
        ))
        .title_bottom(Line::from(readout));

    let inner = block.inner(area);
    let plot_width = inner.width.saturating_sub(8).max(1) as usize;
    let n = app.grid_len().max(1);
    // one symbol of each sweep about every fourth cell
    let stride = (4 * n).div_ceil(plot_width).max(1);

    let main: Vec<_> = DIRECTIONS
        .iter()
        .map(|&d| (d, line(app.main.get(d), metric)))
        .collect();
    let ltv: Vec<_> = if app.show_ltv {
        DIRECTIONS
            .iter()
            .map(|&d| line(app.sweeps(Curve::Ltv).get(d), metric))
            .collect()
    } else {
        Vec::new()
    };
    let ltv_dashes: Vec<_> = ltv.iter().flat_map(|l| dashes(l, stride.max(2))).collect();
    let pinned: Vec<_> = app
        .pinned
        .iter()
        .flat_map(|s: &Sweeps| DIRECTIONS.map(|d| line(s.get(d), metric)))
        .collect();
    let near: Vec<_> = DIRECTIONS
        .iter()
        .map(|&d| near_bifurcation(app.main.get(d), metric))
        .collect();
    let markers: Vec<_> = DIRECTIONS
        .iter()
        .flat_map(|&d| {
            CLASSES.map(|c| (d, c, class_points(app.main.get(d), metric, c, (stride, n))))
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
    let unstable_dashes: Vec<_> = branch_runs
        .iter()
        .filter(|(stable, _)| !stable)
        .flat_map(|(_, r)| dashes(r, 2))
        .collect();
    // in the view's units from here on
    let (mut main, mut ltv, mut ltv_dashes, mut pinned, mut near, mut markers) =
        (main, ltv, ltv_dashes, pinned, near, markers);
    let (mut branch_runs, mut branch_events, mut unstable_dashes) =
        (branch_runs, branch_events, unstable_dashes);
    let lists = main
        .iter_mut()
        .map(|(_, l)| l)
        .chain(ltv.iter_mut())
        .chain(ltv_dashes.iter_mut())
        .chain(pinned.iter_mut())
        .chain(near.iter_mut())
        .chain(markers.iter_mut().map(|(_, _, l)| l))
        .chain(branch_runs.iter_mut().map(|(_, r)| r))
        .chain(unstable_dashes.iter_mut());
    for l in lists {
        view.scale(l);
    }
    for (_, xy) in &mut branch_events {
        view.scale(std::slice::from_mut(xy));
    }
    let all_y = main
        .iter()
        .flat_map(|(_, l)| l)
        .chain(ltv.iter().flatten())
        .chain(pinned.iter().flatten())
        .chain(branch_runs.iter().flat_map(|(_, r)| r))
        .map(|p| p.1);
    let (ylo, yhi) = axis::range(all_y).unwrap_or((0.0, 1.0));
    let y_max = axis::fit_y(
        inner.height.saturating_sub(2),
        (inner.height / 3).max(2) as usize,
    );
    let grid = app.setup.settings.grid;
    let x_ticks = axis::fit_x(
        grid.from * view.sx,
        grid.to * view.sx,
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
    let cursor_style = if focused { theme.cursor } else { theme.dim };
    let mut sets = vec![line_set(&cursor[..], cursor_style)];
    sets.extend(pinned.iter().map(|l| line_set(l, theme.pinned)));
    sets.extend(ltv_dashes.iter().map(|l| line_set(l, theme.ltv)));
    sets.extend(
        unstable_dashes
            .iter()
            .map(|l| line_set(l, theme.branch_unstable)),
    );
    sets.extend(
        branch_runs
            .iter()
            .filter(|(stable, _)| *stable)
            .map(|(_, r)| line_set(r, theme.branch)),
    );
    // without colour the down sweep is dashed, so the two stay apart
    let down_dashes: Vec<_> = main
        .iter()
        .filter(|(d, _)| theme.mono && *d == Direction::Down)
        .flat_map(|(_, l)| dashes(l, stride.max(2)))
        .collect();
    sets.extend(
        main.iter()
            .filter(|(d, _)| !(theme.mono && *d == Direction::Down))
            .map(|(d, l)| line_set(l, theme.sweep(*d))),
    );
    sets.extend(down_dashes.iter().map(|l| line_set(l, theme.down)));
    sets.extend(markers.iter().map(|(d, c, pts)| {
        Dataset::default()
            .data(pts)
            .graph_type(GraphType::Scatter)
            .marker(Marker::Custom(impact_glyph(*d, *c)))
            .style(theme.impact(*d, *c))
    }));
    sets.extend(near.iter().map(|pts| {
        Dataset::default()
            .data(pts)
            .graph_type(GraphType::Scatter)
            .marker(Marker::Custom(BIFURCATION_GLYPH))
            .style(theme.error)
    }));

    let event_points: Vec<(Event, [(f64, f64); 1])> =
        branch_events.iter().map(|(e, xy)| (*e, [*xy])).collect();
    sets.extend(event_points.iter().map(|(e, xy)| {
        Dataset::default()
            .data(xy)
            .graph_type(GraphType::Scatter)
            .marker(Marker::Custom(event_glyph(*e)))
            .style(theme.event)
    }));
    let chart = Chart::new(sets).legend_position(None);
    let x = axis::Scale {
        title: view.x_name,
        lo: grid.from * view.sx,
        hi: grid.to * view.sx,
        ticks: x_ticks,
    };
    let y = axis::Scale {
        title: &view.y_unit,
        lo: ylo,
        hi: yhi,
        ticks: y_max,
    };
    axis::render_chart(frame, area, block, chart, (x, y), theme.axis);
}
