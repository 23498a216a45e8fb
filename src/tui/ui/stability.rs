//! The basin stability strip (`K`) under the response chart: at every ω
//! column, the attractors' shares of the initial states stacked bottom to
//! top, each coloured by the continuation branch it lies on (so one colour
//! is one response along ω); columns not solved yet show their nearest
//! solved ω. The legend names each branch; the cursor's column is read out.

use super::super::app::{App, STABILITY_SAMPLES, StabilityView};
use super::super::theme::Theme;
use super::basin::{attractor_color, glyph};
use crate::tui::rows::num;
use hypoid_core::Impact;
use hypoid_core::basin::Attractor;
use hypoid_core::names::Named;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::Block;

/// Rows the strip takes, its border included.
pub const HEIGHT: u16 = 6;

/// The colour key of an attractor: its branch and impact class (a branch
/// that folds holds two coexisting stable orbits, told apart by their
/// class); the palette's last colour for one on no traced branch.
fn key(a: &Attractor) -> i32 {
    let class = match a.impact {
        Impact::None => 0,
        Impact::Single => 1,
        Impact::Double => 2,
    };
    a.branch.map_or(7, |b| ((3 * b + class) % 7) as i32)
}

fn key_name(a: &Attractor) -> String {
    match a.branch {
        Some(b) => format!("branch {b} {}", a.impact.name()),
        None => format!("off-branch {}", a.kind.name()),
    }
}

/// For each grid index, the nearest solved one.
fn nearest_solved(v: &StabilityView, i: usize) -> Option<usize> {
    (0..v.at.len())
        .filter(|&k| v.at[k].is_some())
        .min_by_key(|&k| k.abs_diff(i))
}

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let Some(v) = &app.results.stability else {
        return;
    };
    let grid = app.setup.settings.grid;
    let progress = match (&v.done, v.grids) {
        (_, None) => "after the sweeps".to_string(),
        (Some(_), _) => "done".into(),
        (None, _) => format!("{}/{}", v.solved(), v.at.len()),
    };
    let cursor = nearest_solved(v, app.chart.cursor).and_then(|i| v.at[i].as_ref());
    let block = Block::bordered()
        .border_style(theme.dim)
        .title(Line::styled(
            format!(" basin stability, {STABILITY_SAMPLES} states/ω {progress} "),
            theme.title,
        ))
        .title(readout(app, cursor, theme))
        .title_bottom(legend(v, cursor, theme));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    if inner.width < 4 || inner.height < 1 {
        return;
    }
    // the chart's columns when it is drawn above, else the strip's own
    let (x0, w, (lo, hi)) = match app.hits.chart.get() {
        Some((r, range)) if !app.basins_shown() && r.x >= inner.x => {
            (r.x, r.width.min(inner.x + inner.width - r.x), range)
        }
        _ => (inner.x, inner.width, (grid.from, grid.to)),
    };
    let glyphs = theme.mono || theme.ascii;
    let sub = if glyphs { 1 } else { 2 };
    let rows = usize::from(inner.height * sub);
    let buf = frame.buffer_mut();
    for cx in 0..w {
        let omega = lo + (f64::from(cx) + 0.5) / f64::from(w) * (hi - lo);
        let i = super::super::app::nearest_grid_index(&grid, omega);
        let Some(list) = nearest_solved(v, i).and_then(|k| v.at[k].as_ref()) else {
            continue;
        };
        let stack = stacked(list, rows);
        for cy in 0..inner.height {
            // sub-rows counted from the bottom
            let at = |k: u16| {
                let from_bottom = rows - 1 - usize::from(cy * sub + k);
                stack[from_bottom]
            };
            let c = &mut buf[(x0 + cx, inner.y + cy)];
            if glyphs {
                c.set_char(glyph(at(0)));
                if !theme.mono {
                    c.set_fg(attractor_color(at(0), theme.colors256));
                }
            } else {
                c.set_char('▀')
                    .set_fg(attractor_color(at(0), theme.colors256))
                    .set_bg(attractor_color(at(1), theme.colors256));
            }
        }
    }
}

/// The colour key of each of `rows` sub-rows from the bottom: the shares
/// stacked in branch order, each boundary rounded to a sub-row.
fn stacked(list: &[Attractor], rows: usize) -> Vec<Option<i32>> {
    let mut sorted: Vec<&Attractor> = list.iter().collect();
    sorted.sort_by_key(|a| (key(a), a.id));
    let mut out = vec![None; rows];
    let mut cum = 0.0;
    let mut start = 0;
    for a in sorted {
        cum += a.fraction;
        let end = ((cum * rows as f64).round() as usize).min(rows);
        for s in out.iter_mut().take(end).skip(start) {
            *s = Some(key(a));
        }
        start = start.max(end);
    }
    out
}

fn swatch(a: &Attractor, theme: &Theme) -> Span<'static> {
    let c = Some(key(a));
    if theme.mono || theme.ascii {
        Span::raw(format!("{}=", glyph(c)))
    } else {
        Span::styled("■", Style::new().fg(attractor_color(c, theme.colors256)))
    }
}

/// Each branch seen at any ω, named by its impact class and F RMS at the
/// cursor's ω where it is there (else where it was first seen).
fn legend(v: &StabilityView, cursor: Option<&Vec<Attractor>>, theme: &Theme) -> Line<'static> {
    let mut seen: Vec<&Attractor> = Vec::new();
    let all = cursor
        .into_iter()
        .flatten()
        .chain(v.at.iter().flatten().flatten());
    for a in all {
        if !seen.iter().any(|s| key(s) == key(a)) {
            seen.push(a);
        }
    }
    seen.sort_by_key(|a| key(a));
    let mut spans = vec![Span::raw(" ")];
    for a in seen {
        spans.push(swatch(a, theme));
        let f = if a.branch.is_some() {
            format!(" F {:.3}", a.metrics.f_rms)
        } else {
            String::new()
        };
        spans.push(Span::raw(format!("{}{f} ", key_name(a))));
    }
    Line::from(spans)
}

/// The cursor's column: each attractor's share there.
fn readout(app: &App, cursor: Option<&Vec<Attractor>>, theme: &Theme) -> Line<'static> {
    let mut spans = vec![Span::styled(
        format!(" ω {} ", num(app.cursor_omega())),
        theme.cursor,
    )];
    let mut list: Vec<&Attractor> = cursor.into_iter().flatten().collect();
    list.sort_by_key(|a| key(a));
    for a in list {
        spans.push(swatch(a, theme));
        spans.push(Span::raw(format!(
            "{:.0}±{:.0}% ",
            100.0 * a.fraction,
            100.0 * a.fraction_se
        )));
    }
    Line::from(spans).right_aligned()
}
