//! The orbit diagram: the stroboscopic points p(kT) of every steady state
//! against ω, for both sweeps (a line where period 1, a fork where period
//! 2, a cloud in a chaotic band), with the continued branches' p(0) over it.

use super::super::app::{App, Focus, Orbits};
use super::super::sweeps::DIRECTIONS;
use super::super::theme::{Theme, arrow};
use super::axis;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Chart, Dataset, GraphType, Paragraph};

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let focused = app.edit.focus == Focus::Chart;
    let block = Block::bordered()
        .border_style(theme.border(focused))
        .title(Line::styled(" p(kT) vs ω: orbit diagram ", theme.title));
    let dots = match &app.results.orbits {
        Orbits::Ready(d) => d,
        other => {
            let (text, style) = match other {
                Orbits::Failed(e) => (format!("orbit diagram failed: {e}"), theme.error),
                _ => (
                    "the orbit diagram follows once both sweeps are done…".into(),
                    theme.dim,
                ),
            };
            frame.render_widget(Paragraph::new(Line::styled(text, style)).block(block), area);
            return;
        }
    };
    let omega = app.cursor_omega();
    let per_dir: Vec<Vec<(f64, f64)>> = DIRECTIONS
        .iter()
        .map(|&d| {
            dots.iter()
                .filter(|s| s.0 == d)
                .flat_map(|(_, w, ps)| ps.iter().map(move |p| (*w, *p)))
                .collect()
        })
        .collect();
    // the branches' orbits at phase 0, stable and not
    let branch: Vec<(bool, Vec<(f64, f64)>)> = app
        .branches()
        .iter()
        .flat_map(|b| {
            let mut runs: Vec<(bool, Vec<(f64, f64)>)> = Vec::new();
            for p in &b.points {
                let xy = (p.mu, p.x[0]);
                match runs.last_mut() {
                    Some((s, r)) if *s == p.stable() => r.push(xy),
                    _ => runs.push((p.stable(), vec![xy])),
                }
            }
            runs
        })
        .collect();
    let all = per_dir
        .iter()
        .flatten()
        .chain(branch.iter().flat_map(|(_, r)| r))
        .map(|p| p.1);
    let (lo, hi) = axis::range(all).unwrap_or((-1.0, 1.0));
    let inner = block.inner(area);
    let grid = app.setup.settings.grid;
    let x_ticks = axis::fit_x(
        grid.from,
        grid.to,
        inner.width.saturating_sub(8),
        (inner.width / 9).max(2) as usize,
    );
    let y_ticks = axis::fit_y(
        inner.height.saturating_sub(2),
        (inner.height / 3).max(2) as usize,
    );
    let t = axis::ticks(lo, hi, y_ticks);
    let cursor = [(omega, t[0]), (omega, *t.last().unwrap_or(&1.0))];
    let marker = app.chart.marker.marker();
    let mut sets = vec![
        Dataset::default()
            .data(&cursor)
            .graph_type(GraphType::Line)
            .marker(marker)
            .style(if focused { theme.cursor } else { theme.dim }),
    ];
    sets.extend(branch.iter().map(|(stable, r)| {
        Dataset::default()
            .data(r)
            .graph_type(GraphType::Line)
            .marker(marker)
            .style(if *stable {
                theme.branch
            } else {
                theme.branch_unstable
            })
    }));
    sets.extend(DIRECTIONS.iter().zip(&per_dir).map(|(&d, pts)| {
        Dataset::default()
            .data(pts)
            .graph_type(GraphType::Scatter)
            .marker(marker)
            .style(theme.sweep(d))
    }));
    // how many distinct dots each sweep has at the cursor: its period
    let mut readout = vec![Span::styled(format!(" ω {omega:.3}"), theme.cursor)];
    for d in DIRECTIONS {
        let at = dots
            .iter()
            .find(|s| s.0 == d && (s.1 - omega).abs() < 0.5 * grid.step);
        let what = match at {
            Some((_, _, ps)) if ps.len() >= crate::worker::STROBE_POINTS => "no period".into(),
            Some((_, _, ps)) => {
                format!("{} point{}", ps.len(), if ps.len() == 1 { "" } else { "s" })
            }
            None => "…".into(),
        };
        readout.push(Span::styled(format!(" {}{what}", arrow(d)), theme.sweep(d)));
    }
    readout.push(Span::raw(" "));
    let chart = Chart::new(sets).legend_position(None);
    let x = axis::Scale {
        title: "ω",
        lo: grid.from,
        hi: grid.to,
        ticks: x_ticks,
    };
    let y = axis::Scale {
        title: "p",
        lo,
        hi,
        ticks: y_ticks,
    };
    axis::render_chart(
        frame,
        area,
        (block.title_bottom(Line::from(readout)), chart),
        (x, y),
        app.chart.marker.marker(),
        theme.axis,
    );
}
