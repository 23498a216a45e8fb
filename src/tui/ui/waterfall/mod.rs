//! The order waterfall (`W`): ω across on the chart's axis (its range and
//! zoom), the mesh order 0 … 6 up, each cell the largest line of the
//! cursor branch's spectrum in its order band, coloured by its level in dB
//! below the view's largest line, two cells a character (half blocks), or
//! one shade glyph a character without colour. The cursor's column is
//! marked above and below the plot; its row is read out under the key.

mod scale;

use super::super::app::{App, Focus, signal_name};
use super::super::theme::{Theme, arrow};
use super::map::Geometry;
use hypoid_core::spectrum::{Signal, Spectrum};
use hypoid_core::waterfall::TOP_ORDER;
use ratatui::Frame;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::text::Line;
use ratatui::widgets::{Block, Paragraph};
pub use scale::{LEVELS, STEP_DB, level};

/// Width of the order labels (as the map's).
const LABEL_WIDTH: u16 = 7;
/// Rows under the plot: its ω labels, the key, the readout.
const BELOW: u16 = 3;

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let Some(signal) = app.chart.waterfall else {
        return;
    };
    let dir = app.chart.branch;
    let (lo, hi) = (app.window().lo, app.window().hi);
    let solved = (lo..=hi)
        .filter(|&i| app.spectrum_at(dir, i, signal).is_some())
        .count();
    let title = Line::styled(
        format!(
            " waterfall |{}| by order vs ω {} {solved}/{} ",
            signal_name(signal),
            arrow(dir),
            hi - lo + 1
        ),
        theme.title,
    );
    let focused = app.edit.focus == Focus::Chart;
    let block = Block::bordered()
        .border_style(theme.border(focused))
        .title(title);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    if inner.width <= LABEL_WIDTH + 4 || inner.height < BELOW + 4 {
        return;
    }
    let glyphs = theme.mono || theme.ascii;
    let sx = super::view::View::of(app, app.setup.metric).sx;
    let (a, b) = app.omega_window();
    let geo = Geometry {
        plot: Rect::new(
            inner.x + LABEL_WIDTH,
            inner.y,
            inner.width - LABEL_WIDTH,
            inner.height - BELOW,
        ),
        sub: if glyphs { 1 } else { 2 },
        omega: (a * sx, b * sx),
        y: (0.0, TOP_ORDER),
    };
    let columns = columns(app, &geo, signal, sx);
    let max = columns
        .iter()
        .flatten()
        .flat_map(|s| s.amplitude.iter().copied())
        .fold(0.0, f64::max);
    let buf = frame.buffer_mut();
    cells(buf, &geo, (&columns, max), theme, glyphs);
    super::map::labels(buf, &geo, inner, theme);
    marker(buf, &geo, geo.column(app.cursor_omega() * sx), theme);
    let (factor, unit) = app.amplitude_scale(signal);
    let key = scale::key(theme, (signal_name(signal), max * factor, unit), glyphs);
    let readout = Line::styled(
        format!(" {}", app.waterfall_readout().unwrap_or_default()),
        theme.cursor,
    );
    let under = Rect::new(inner.x, inner.y + inner.height - 2, inner.width, 2);
    frame.render_widget(Paragraph::new(vec![key, readout]), under);
}

/// Each column's spectrum: the point nearest the column's centre, the
/// cursor's own in the cursor's column; `None` while it is not solved.
fn columns<'a>(app: &'a App, geo: &Geometry, signal: Signal, sx: f64) -> Vec<Option<&'a Spectrum>> {
    let g = app.setup.settings.grid;
    let w = app.window();
    let cursor_column = geo.column(app.cursor_omega() * sx);
    (0..geo.plot.width)
        .map(|cx| {
            let i = if cx == cursor_column {
                app.chart.cursor
            } else {
                crate::tui::app::nearest_grid_index(&g, geo.omega_at(cx) / sx).clamp(w.lo, w.hi)
            };
            app.spectrum_at(app.chart.branch, i, signal)
        })
        .collect()
}

/// The largest amplitude of `s` in each of `rows` order bands from 0 to
/// the top order, the lowest band first; 0 where it has no line.
fn bands(s: &Spectrum, rows: usize) -> Vec<f64> {
    let mut out = vec![0.0; rows];
    for (&o, &a) in s.order.iter().zip(&s.amplitude) {
        let k = ((o / TOP_ORDER * rows as f64).floor() as usize).min(rows - 1);
        out[k] = f64::max(out[k], a);
    }
    out
}

fn cells(
    buf: &mut Buffer,
    geo: &Geometry,
    (columns, max): (&[Option<&Spectrum>], f64),
    theme: &Theme,
    glyphs: bool,
) {
    let rows = usize::from(geo.plot.height * geo.sub);
    for (cx, s) in columns.iter().enumerate() {
        let Some(s) = s else {
            continue;
        };
        let b = bands(s, rows);
        // sub-row `vy` from the top is band `rows - 1 - vy`
        let at = |vy: u16| Some(level(b[rows - 1 - usize::from(vy)], max));
        for cy in 0..geo.plot.height {
            let c = &mut buf[(geo.plot.x + cx as u16, geo.plot.y + cy)];
            let top = at(cy * geo.sub);
            if glyphs {
                c.set_char(scale::glyph(top));
                if !theme.mono {
                    c.set_fg(scale::color(top, theme.colors256));
                }
            } else {
                let bottom = at(cy * geo.sub + 1);
                c.set_char('▀')
                    .set_fg(scale::color(top, theme.colors256))
                    .set_bg(scale::color(bottom, theme.colors256));
            }
        }
    }
}

/// The cursor's column: `▼` in the border above the plot, `▲` on its ω
/// labels' row below, leaving its cells to be read.
fn marker(buf: &mut Buffer, geo: &Geometry, cx: u16, theme: &Theme) {
    let style = theme.cursor.add_modifier(Modifier::BOLD);
    let x = geo.plot.x + cx;
    buf[(x, geo.plot.y - 1)].set_char('▼').set_style(style);
    buf[(x, geo.plot.y + geo.plot.height)]
        .set_char('▲')
        .set_style(Style::default().patch(style));
}
