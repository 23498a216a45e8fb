//! The basin map (`B`): the initial states (p0 across, p0' up) at the
//! cursor's ω, each cell coloured by the attractor its trajectory settles
//! on, two cells per character (half blocks), or one glyph per character
//! without colour. Cells not done yet show the label of their nearest done
//! coarser node, so the first coarse snapshot already covers the map. The
//! legend names each attractor; the crosshair's cell is read out.

mod legend;

pub use legend::{attractor_color, glyph};

use super::super::app::{App, BasinView, Focus, LEGEND_ROWS};
use super::super::theme::Theme;
use crate::tui::app::basin_label_at;
use crate::tui::rows::num;
use hypoid_core::Grid;
use ratatui::Frame;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Block, Paragraph};

/// Width of the v labels.
const LABEL_WIDTH: u16 = 7;

/// Where the cells land: columns for p, sub-rows (two per character in
/// colour) for v, increasing upwards.
struct Geometry {
    plot: Rect,
    sub: u16,
    p: Grid,
    v: Grid,
}

impl Geometry {
    /// The node nearest the centre of column `cx`.
    fn node_p(&self, cx: u16) -> usize {
        let x = self.p.from + (f64::from(cx) + 0.5) / f64::from(self.plot.width) * span(self.p);
        nearest(self.p, x)
    }

    /// The node nearest the centre of sub-row `sy` (from the top).
    fn node_v(&self, sy: u16) -> usize {
        let rows = f64::from(self.plot.height * self.sub);
        let y = self.v.to - (f64::from(sy) + 0.5) / rows * span(self.v);
        nearest(self.v, y)
    }

    fn column(&self, i: usize) -> u16 {
        let x = (self.p.omega(i) - self.p.from) / span(self.p) * f64::from(self.plot.width);
        (x.floor().max(0.0) as u16).min(self.plot.width - 1)
    }

    fn row(&self, j: usize) -> u16 {
        let y = (self.v.to - self.v.omega(j)) / span(self.v) * f64::from(self.plot.height);
        (y.floor().max(0.0) as u16).min(self.plot.height - 1)
    }
}

fn span(g: Grid) -> f64 {
    (g.to - g.from).max(f64::MIN_POSITIVE)
}

fn nearest(g: Grid, x: f64) -> usize {
    let i = ((x - g.from) / g.step).round().max(0.0) as usize;
    i.min(g.len() - 1)
}

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let Some(v) = &app.results.basins else {
        return;
    };
    let focused = app.edit.focus == Focus::Chart;
    let progress = match (&v.basins, v.elapsed_ms) {
        (_, Some(ms)) => format!("{ms} ms"),
        (Some(b), None) => format!("{}/{}", b.done, b.cells.len()),
        (None, None) => "…".into(),
    };
    let title = Line::styled(
        format!(" basins at ω {} (p0 × p0') {progress} ", num(v.omega)),
        theme.title,
    );
    // the cell's readout where it fits beside the title (the status line
    // has it too)
    let readout = readout(app, theme);
    let fits = title.width() + readout.width() + 4 <= usize::from(area.width);
    let block = Block::bordered()
        .border_style(theme.border(focused))
        .title(title);
    let block = if fits { block.title(readout) } else { block };
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let Some((p, vg)) = v.grids else {
        let text = "waiting for the sweeps to reach this ω…";
        frame.render_widget(Paragraph::new(text).style(theme.dim), inner);
        return;
    };
    if inner.width <= LABEL_WIDTH + 4 || inner.height < LEGEND_ROWS + 4 {
        return;
    }
    let glyphs = theme.mono || theme.ascii;
    let geo = Geometry {
        plot: Rect::new(
            inner.x + LABEL_WIDTH,
            inner.y,
            inner.width - LABEL_WIDTH,
            inner.height - LEGEND_ROWS - 1,
        ),
        sub: if glyphs { 1 } else { 2 },
        p,
        v: vg,
    };
    let buf = frame.buffer_mut();
    cells(buf, &geo, v, theme, glyphs);
    crosshair(buf, &geo, v.cell, theme);
    labels(buf, &geo, inner, theme);
    let legend_area = Rect::new(
        inner.x,
        geo.plot.y + geo.plot.height + 1,
        inner.width,
        LEGEND_ROWS,
    );
    if let Some(b) = &v.basins {
        let lines = legend::lines(b, theme, inner.width as usize);
        frame.render_widget(Paragraph::new(lines), legend_area);
    }
    if let Some(f) = &v.failed {
        let text = Line::styled(f.to_string(), theme.error);
        frame.render_widget(Paragraph::new(text), legend_area);
    }
}

fn cells(buf: &mut Buffer, geo: &Geometry, v: &BasinView, theme: &Theme, glyphs: bool) {
    let label = |i: usize, j: usize| v.basins.as_ref().and_then(|b| basin_label_at(b, i, j));
    for cx in 0..geo.plot.width {
        let i = geo.node_p(cx);
        for cy in 0..geo.plot.height {
            let top = label(i, geo.node_v(cy * geo.sub));
            let c = &mut buf[(geo.plot.x + cx, geo.plot.y + cy)];
            if glyphs {
                c.set_char(glyph(top));
                if !theme.mono {
                    c.set_fg(attractor_color(top, theme.colors256));
                }
            } else {
                let bottom = label(i, geo.node_v(cy * geo.sub + 1));
                c.set_char('▀')
                    .set_fg(attractor_color(top, theme.colors256))
                    .set_bg(attractor_color(bottom, theme.colors256));
            }
        }
    }
}

fn crosshair(buf: &mut Buffer, geo: &Geometry, (i, j): (usize, usize), theme: &Theme) {
    super::map::cross(buf, geo.plot, (geo.column(i), geo.row(j)), theme);
}

/// Round ticks of p0 under the plot and of p0' left of it.
fn labels(buf: &mut Buffer, geo: &Geometry, inner: Rect, theme: &Theme) {
    let plot = geo.plot;
    let (p, v) = (geo.p, geo.v);
    let row_of = |t: f64| {
        let y = (v.to - t) / span(v) * f64::from(plot.height);
        (y.floor().max(0.0) as u16).min(plot.height - 1)
    };
    for t in super::axis::ticks(v.from, v.to, (plot.height / 3).max(2) as usize) {
        if t >= v.from - 1e-9 && t <= v.to + 1e-9 {
            buf.set_string(
                inner.x,
                plot.y + row_of(t),
                format!("{:>6}", short(t)),
                theme.axis,
            );
        }
    }
    let bottom = plot.y + plot.height;
    let mut next_free = plot.x;
    for t in super::axis::ticks(p.from, p.to, (plot.width / 8).max(2) as usize) {
        if t < p.from - 1e-9 || t > p.to + 1e-9 {
            continue;
        }
        let text = short(t);
        let w = text.chars().count() as u16;
        let x = ((t - p.from) / span(p) * f64::from(plot.width)).floor() as u16;
        let Some(start) = (plot.x + x).checked_sub(w.saturating_sub(1) / 2) else {
            continue;
        };
        if start >= next_free && start + w <= plot.x + plot.width {
            buf.set_string(start, bottom, &text, theme.axis);
            next_free = start + w + 1;
        }
    }
    let name = "p0'";
    buf.set_string(inner.x, plot.y, name, theme.axis);
}

fn short(v: f64) -> String {
    let t = num((v * 1e3).round() / 1e3);
    t.chars().take(6).collect()
}

/// The crosshair's cell, for the top border's right end.
fn readout(app: &App, theme: &Theme) -> Line<'static> {
    let text = app.basin_cell_text().unwrap_or_default();
    Line::styled(format!(" {text} "), theme.cursor).right_aligned()
}
