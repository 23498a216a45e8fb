//! The map view: y (the mapped parameter) against ω, each cell the impact
//! class of the followed sweep (`b` switches), hysteresis (up ≠ down)
//! marked, cells without a period apart. Colour draws two rows per
//! character (half blocks); without colour each cell is a glyph of the
//! code in the legend. Rows not solved yet show their nearest solved row,
//! so the coarse pass already covers the map. The boundary curves and a
//! crosshair at the current (ω, y) go over it.

use super::super::app::{App, Focus, MapView};
use super::super::theme::{Theme, arrow};
use crate::tui::rows::num;
use hypoid_core::map::differ;
use hypoid_core::{Direction, Event, Impact};
use ratatui::Frame;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Block;

pub use crate::palette::{Class, Tint};

/// The class and hysteresis of row `r` at grid index `i`, on sweep `dir`.
fn cell(v: &MapView, r: usize, i: usize, dir: Direction) -> (Class, bool) {
    let Some(row) = v.rows.get(r).and_then(|x| x.as_ref()) else {
        return (Class::Pending, false);
    };
    match (
        row.at(dir, i),
        row.at(Direction::Up, i),
        row.at(Direction::Down, i),
    ) {
        (Some(p), Some(u), Some(d)) => (Class::of(p), differ(u, d) == Some(true)),
        _ => (Class::Pending, false),
    }
}

/// Where data lands on screen: columns for ω, sub-rows (two per character
/// row in colour) for y, increasing upwards.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometry {
    pub plot: Rect,
    pub sub: u16,
    pub omega: (f64, f64),
    pub y: (f64, f64),
}

impl Geometry {
    /// The ω at the centre of column `cx` (from the plot's left).
    pub fn omega_at(&self, cx: u16) -> f64 {
        let (a, b) = self.omega;
        a + (f64::from(cx) + 0.5) / f64::from(self.plot.width) * (b - a)
    }

    /// The column ω falls in.
    pub fn column(&self, w: f64) -> u16 {
        let (a, b) = self.omega;
        let c = ((w - a) / (b - a) * f64::from(self.plot.width)).floor();
        c.clamp(0.0, f64::from(self.plot.width) - 1.0) as u16
    }

    fn sub_rows(&self) -> f64 {
        f64::from(self.plot.height * self.sub)
    }

    /// The y at the centre of sub-row `vy` (from the top).
    pub fn y_at_sub(&self, vy: u16) -> f64 {
        let (a, b) = self.y;
        b - (f64::from(vy) + 0.5) / self.sub_rows() * (b - a)
    }

    /// The y at the centre of character row `cy`.
    pub fn y_at_row(&self, cy: u16) -> f64 {
        let (a, b) = self.y;
        b - (f64::from(cy) + 0.5) / f64::from(self.plot.height) * (b - a)
    }

    /// The character row y falls in.
    pub fn row(&self, y: f64) -> u16 {
        let (a, b) = self.y;
        let r = ((b - y) / (b - a) * f64::from(self.plot.height)).floor();
        r.clamp(0.0, f64::from(self.plot.height) - 1.0) as u16
    }
}

/// Width of the y labels.
const LABEL_WIDTH: u16 = 7;

pub fn geometry(inner: Rect, v: &MapView, mono: bool) -> Geometry {
    let plot = Rect::new(
        inner.x + LABEL_WIDTH,
        inner.y,
        inner.width.saturating_sub(LABEL_WIDTH).max(1),
        inner.height.saturating_sub(1).max(1),
    );
    let g = v.map.settings.grid;
    Geometry {
        plot,
        sub: if mono { 1 } else { 2 },
        omega: (g.from, g.to),
        y: (v.map.y.from, v.map.y.to),
    }
}

/// For each row, the nearest solved row (itself once solved).
fn nearest_solved(v: &MapView) -> Vec<Option<usize>> {
    let solved: Vec<usize> = (0..v.rows.len()).filter(|&r| v.rows[r].is_some()).collect();
    (0..v.rows.len())
        .map(|r| solved.iter().copied().min_by_key(|&s| s.abs_diff(r)))
        .collect()
}

pub fn render(frame: &mut Frame, area: Rect, app: &App, theme: &Theme) {
    let focused = app.edit.focus == Focus::Chart;
    let Some(v) = &app.results.map_view else {
        return;
    };
    let y = v.map.y;
    let label = y.param.spec().label;
    let done = v.rows.iter().filter(|r| r.is_some()).count();
    let progress = match v.done_ms {
        Some(ms) => format!("{ms} ms"),
        None => format!("{done}/{}", v.rows.len()),
    };
    let dir = app.chart.branch;
    let block = Block::bordered()
        .border_style(theme.border(focused))
        .title(Line::styled(
            format!(" {label}×ω map {} {progress} ", arrow(dir)),
            theme.title,
        ))
        .title(readout(app, v, theme))
        .title_bottom(legend(theme, area.width));
    let inner = block.inner(area);
    frame.render_widget(block, area);
    if inner.width <= LABEL_WIDTH + 4 || inner.height < 4 {
        return;
    }
    let geo = geometry(inner, v, glyphs(theme));
    let grid = v.map.settings.grid;
    let near = nearest_solved(v);
    let buf = frame.buffer_mut();
    for cx in 0..geo.plot.width {
        let i = nearest_grid(grid, geo.omega_at(cx));
        for cy in 0..geo.plot.height {
            let at = |k: u16| {
                let r = v.map.y.nearest_row(geo.y_at_sub(cy * geo.sub + k));
                near[r].map_or((Class::Pending, false), |s| cell(v, s, i, dir))
            };
            let c = &mut buf[(geo.plot.x + cx, geo.plot.y + cy)];
            let (top, h_top) = at(0);
            let color = |c: Class| c.color(theme.colors256);
            if glyphs(theme) {
                c.set_char(top.glyph(h_top));
                if !theme.mono {
                    c.set_fg(color(top));
                }
            } else {
                let (bottom, h_bottom) = at(1);
                if h_top || h_bottom {
                    c.set_char('×').set_fg(Color::White).set_bg(color(top));
                } else {
                    c.set_char('▀').set_fg(color(top)).set_bg(color(bottom));
                }
            }
        }
    }
    boundaries(buf, &geo, v, theme);
    crosshair(buf, &geo, app, theme);
    labels(buf, &geo, inner, theme);
}

/// Cells as glyphs, one a character: without colour, or in ASCII (which has
/// no half blocks).
fn glyphs(theme: &Theme) -> bool {
    theme.mono || theme.ascii
}

fn nearest_grid(g: hypoid_core::Grid, w: f64) -> usize {
    let i = ((w - g.from) / g.step).round();
    (i.max(0.0) as usize).min(g.len() - 1)
}

fn boundaries(buf: &mut Buffer, geo: &Geometry, v: &MapView, theme: &Theme) {
    let Some(Ok(curves)) = &v.boundaries else {
        return;
    };
    for c in curves {
        let glyph = match c.kind {
            Event::Fold => '●',
            Event::PeriodDoubling => '◆',
            _ => '•',
        };
        // the codimension-2 points (a cusp, a fold meeting a grazing) last,
        // over the curves
        let points = c.points.iter().map(|p| (p.omega, p.mu, glyph));
        for (omega, mu, glyph) in points.chain(c.codim2.iter().map(|p| (p.omega, p.mu, '✱'))) {
            let inside =
                (geo.omega.0..=geo.omega.1).contains(&omega) && (geo.y.0..=geo.y.1).contains(&mu);
            if inside {
                let (cx, cy) = (geo.column(omega), geo.row(mu));
                let cell = &mut buf[(geo.plot.x + cx, geo.plot.y + cy)];
                cell.set_char(glyph);
                if !theme.mono {
                    cell.set_fg(Color::White);
                }
            }
        }
    }
}

fn crosshair(buf: &mut Buffer, geo: &Geometry, app: &App, theme: &Theme) {
    let Some(v) = &app.results.map_view else {
        return;
    };
    let cx = geo.column(app.cursor_omega());
    let cy = geo.row(app.setup.params.get(v.map.y.param));
    cross(buf, geo.plot, (cx, cy), theme);
}

/// Dotted lines through (`cx`, `cy`) of `plot` and `┼` where they meet:
/// the map's crosshair, and the basin map's.
pub(super) fn cross(buf: &mut Buffer, plot: Rect, (cx, cy): (u16, u16), theme: &Theme) {
    let style = if theme.mono {
        Style::new().add_modifier(Modifier::BOLD)
    } else {
        Style::new().fg(Color::White).add_modifier(Modifier::BOLD)
    };
    for x in (0..plot.width).filter(|x| x % 2 == 0 && *x != cx) {
        buf[(plot.x + x, plot.y + cy)]
            .set_char('─')
            .set_style(style);
    }
    for y in (0..plot.height).filter(|y| y % 2 == 0 && *y != cy) {
        buf[(plot.x + cx, plot.y + y)]
            .set_char('│')
            .set_style(style);
    }
    buf[(plot.x + cx, plot.y + cy)]
        .set_char('┼')
        .set_style(style);
}

/// Round ticks, each label on the row or centred on the column its value
/// falls in.
pub(super) fn labels(buf: &mut Buffer, geo: &Geometry, inner: Rect, theme: &Theme) {
    let plot = geo.plot;
    let within = |(a, b): (f64, f64), t: f64| t >= a.min(b) - 1e-9 && t <= a.max(b) + 1e-9;
    let y_ticks = super::axis::ticks(geo.y.0, geo.y.1, (plot.height / 3).max(2) as usize);
    for t in y_ticks.into_iter().filter(|&t| within(geo.y, t)) {
        let text = short(t, LABEL_WIDTH as usize - 1);
        buf.set_string(
            inner.x,
            plot.y + geo.row(t),
            format!("{text:>6}"),
            theme.axis,
        );
    }
    let bottom = plot.y + plot.height;
    let x_ticks = super::axis::ticks(geo.omega.0, geo.omega.1, (plot.width / 8).max(2) as usize);
    let mut next_free = plot.x;
    for t in x_ticks.into_iter().filter(|&t| within(geo.omega, t)) {
        let text = short(t, 5);
        let half = (text.chars().count() as u16).saturating_sub(1) / 2;
        // only where the label can be centred on its column
        let Some(start) = geo.column(t).checked_sub(half).map(|c| plot.x + c) else {
            continue;
        };
        if start >= next_free && start + text.chars().count() as u16 <= plot.x + plot.width {
            buf.set_string(start, bottom, &text, theme.axis);
            next_free = start + text.chars().count() as u16 + 1;
        }
    }
}

fn short(v: f64, width: usize) -> String {
    let mut t = num(v);
    for d in (0..=4).rev() {
        if t.len() <= width {
            break;
        }
        t = num((v * 10f64.powi(d)).round() / 10f64.powi(d));
    }
    t
}

/// The key to the cells, as much of it as fits in `width`.
fn legend(theme: &Theme, width: u16) -> Line<'static> {
    let key = |c: Class| -> Vec<Span<'static>> {
        let fg = Style::new().fg(c.color(theme.colors256));
        match (theme.mono, glyphs(theme)) {
            (true, _) => vec![Span::raw(format!("{}={} ", c.glyph(false), c.name()))],
            (false, true) => vec![
                Span::styled(c.glyph(false).to_string(), fg),
                Span::raw(format!("={} ", c.name())),
            ],
            (false, false) => vec![Span::styled("■", fg), Span::raw(format!("{} ", c.name()))],
        }
    };
    let hyst = if glyphs(theme) {
        // (the no-impact class has no capital: its hysteresis glyph is `:`)
        "CAPS :=up≠down "
    } else {
        "×up≠down "
    };
    // most telling first: what is cut at a narrow width is the least
    let mut parts: Vec<Vec<Span<'static>>> = [Impact::None, Impact::Single, Impact::Double]
        .map(|i| key(Class::Impact(i)))
        .into_iter()
        .collect();
    parts.push(vec![Span::raw(hyst)]);
    parts.push(key(Class::NoPeriod));
    parts.push(key(Class::Failed));
    for (g, what) in [
        ('●', "fold "),
        ('◆', "PD "),
        ('•', "grazing "),
        ('✱', "cusp/codim-2 "),
    ] {
        parts.push(vec![Span::raw(format!("{g}{what}"))]);
    }
    let mut spans = vec![Span::raw(" ")];
    let mut used = 3;
    for p in parts {
        let w: usize = p.iter().map(ratatui::prelude::Span::width).sum();
        if used + w > width as usize {
            break;
        }
        used += w;
        spans.extend(p);
    }
    Line::from(spans)
}

/// The cell under the crosshair, for the top border's right end.
fn readout(app: &App, v: &MapView, theme: &Theme) -> Line<'static> {
    let Some(r) = app.map_cursor() else {
        return Line::default();
    };
    let mut spans = vec![Span::styled(
        format!(
            " ω {} {} {} ",
            num(app.cursor_omega()),
            v.map.y.param.spec().label,
            num(app.setup.params.get(v.map.y.param))
        ),
        theme.cursor,
    )];
    for d in [Direction::Up, Direction::Down] {
        let (c, _) = cell(v, r, app.chart.cursor, d);
        spans.push(Span::styled(
            format!("{}{} ", arrow(d), c.name()),
            theme.sweep(d),
        ));
    }
    Line::from(spans).right_aligned()
}
