//! Autoscaled axes with round tick values. ratatui spreads an axis's labels
//! evenly from one bound to the other, so the bounds are made the outer
//! ticks and every label then sits at its value.

use ratatui::style::Style;
use ratatui::text::Line;
use ratatui::widgets::Axis;

/// Round ticks covering `[lo, hi]`, at most `max_ticks` of them (≥ 3: a
/// range across zero needs two intervals).
pub fn ticks(lo: f64, hi: f64, max_ticks: usize) -> Vec<f64> {
    let (mut lo, mut hi) = if lo.is_finite() && hi.is_finite() {
        (lo.min(hi), lo.max(hi))
    } else {
        (0.0, 1.0)
    };
    if hi - lo < 1e-12 * (1.0 + lo.abs()) {
        let pad = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
        lo -= pad;
        hi += pad;
    }
    let intervals = max_ticks.max(3) - 1;
    let raw = (hi - lo) / intervals as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| ((hi / s).ceil() - (lo / s).floor()) as usize <= intervals)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).floor() as i64;
    let last = (hi / step).ceil() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// Shortest label that tells the ticks apart.
fn label(v: f64, step: f64) -> String {
    let decimals = (0..=6)
        .find(|d| {
            let scaled = step * 10f64.powi(*d);
            (scaled - scaled.round()).abs() < 1e-6 * scaled.max(1.0)
        })
        .unwrap_or(6) as usize;
    let s = format!("{v:.decimals$}");
    if s.starts_with('-') && s.trim_start_matches(['-', '0', '.']).is_empty() {
        s[1..].to_string()
    } else {
        s
    }
}

/// The round ticks covering `[lo, hi]` with their labels.
fn labelled(lo: f64, hi: f64, max_ticks: usize) -> Vec<(f64, String)> {
    let t = ticks(lo, hi, max_ticks);
    let step = if t.len() > 1 { t[1] - t[0] } else { 1.0 };
    t.iter().map(|&v| (v, label(v, step))).collect()
}

/// Whether a tick lies on the axis `[lo, hi]` (to rounding).
fn within(v: f64, lo: f64, hi: f64) -> bool {
    v >= lo - 1e-9 && v <= hi + 1e-9
}

/// The widest label of those ticks, in characters.
fn widest(labels: &[(f64, String)]) -> usize {
    labels
        .iter()
        .map(|(_, l)| l.chars().count())
        .max()
        .unwrap_or(1)
}

/// An axis from the data range, with `max_ticks` labels at most.
pub fn axis(title: &str, lo: f64, hi: f64, max_ticks: usize, style: Style) -> Axis<'_> {
    let l = labelled(lo, hi, max_ticks);
    let bounds = [l[0].0, l[l.len() - 1].0];
    let mut labels: Vec<Line> = l.into_iter().map(|(_, t)| Line::from(t)).collect();
    // no room for the inner ones: the two ends only
    if max_ticks <= 2 && labels.len() > 2 {
        let last = labels.pop();
        labels.truncate(1);
        labels.extend(last);
    }
    Axis::default()
        .title(title)
        .style(style)
        .bounds(bounds)
        .labels(labels)
}

/// The most ticks whose labels fit along `width` cells of an x axis, each
/// with a blank between it and the next (at most `cap`): wide labels
/// (−25000) get fewer ticks rather than running into each other.
pub fn fit_x(lo: f64, hi: f64, width: u16, cap: usize) -> usize {
    let width = width as usize;
    for n in (3..=cap.max(3)).rev() {
        let l = labelled(lo, hi, n);
        if (l.len() - 1) * (widest(&l) + 1) <= width {
            return n;
        }
    }
    2
}

/// The most ticks of a y axis of `height` rows, one label every other row
/// at most, so that no two labels touch.
pub fn fit_y(height: u16, cap: usize) -> usize {
    ((height as usize).div_ceil(2)).clamp(2, cap.max(2))
}

/// Where the chart drew its axes' corner └ on its last row: the column of
/// the y axis and the row of the x axis.
fn corner(buf: &ratatui::buffer::Buffer, chart: ratatui::layout::Rect) -> Option<(u16, u16)> {
    let axis_y = chart.y + chart.height.checked_sub(1)?;
    let x = (chart.x..chart.x + chart.width).find(|&x| buf[(x, axis_y)].symbol() == "└")?;
    Some((x, axis_y))
}

/// Where the canvas draws `v` of `[lo, hi]` across `cells` columns with
/// `dots` dots a column (braille 2, else 1), in columns from the left edge:
/// the middle of the dot it lights (ratatui rounds to the nearest dot).
pub fn column_of(v: f64, (lo, hi): (f64, f64), cells: u16, dots: u16) -> f64 {
    let resolution = f64::from(cells * dots);
    let dot = ((v - lo) / (hi - lo) * (resolution - 1.0)).round();
    (dot + 0.5) / f64::from(dots)
}

/// Draws the x labels of a chart rendered into `chart` (an area whose last
/// row is the axis line), one row below it, each centred within half a
/// column of where its value is drawn: ratatui left-aligns them in equal
/// slots instead, so that "1.75" stood at ω ≈ 1.59. The plot's left edge is
/// the axis corner the chart drew (`corner`); labels may run on to `limit`
/// (the chart leaves room there, so that the last tick keeps its label).
fn x_labels(
    buf: &mut ratatui::buffer::Buffer,
    (chart, (corner, axis_y), limit): (ratatui::layout::Rect, (u16, u16), u16),
    (lo, hi): (f64, f64),
    (ticks_max, dots): (usize, u16),
    style: Style,
) {
    let row_y = axis_y + 1;
    if row_y >= buf.area.y + buf.area.height {
        return;
    }
    let left = corner + 1;
    if chart.right() <= left + 1 || hi <= lo {
        return;
    }
    let cells = chart.right() - left;
    let mut free = chart.x;
    for (v, text) in labelled(lo, hi, ticks_max)
        .iter()
        .filter(|l| within(l.0, lo, hi))
    {
        let n = text.chars().count() as u16;
        let at = f64::from(left) + column_of(*v, (lo, hi), cells, dots);
        let start = (at - f64::from(n) / 2.0).round().max(f64::from(chart.x)) as u16;
        if start < free || start + n > limit {
            continue;
        }
        buf.set_string(start, row_y, text, style);
        free = start + n + 1;
    }
}

/// The y labels to give ratatui: blanks as wide as the real ones, so that
/// it keeps their room; [`y_labels`] draws them where their values are.
fn blank_y_labels(lo: f64, hi: f64, ticks_max: usize) -> Vec<Line<'static>> {
    let w = widest(&labelled(lo, hi, ticks_max));
    vec![Line::from(" ".repeat(w)), Line::from(" ".repeat(w))]
}

/// Draws the y labels of a chart in `chart` (whose last row is the x axis
/// line) right-aligned left of the y axis, each on the row its value is
/// drawn at.
fn y_labels(
    buf: &mut ratatui::buffer::Buffer,
    (chart, (corner, axis_y)): (ratatui::layout::Rect, (u16, u16)),
    (lo, hi): (f64, f64),
    ticks_max: usize,
    style: Style,
) {
    if axis_y <= chart.y || hi <= lo {
        return;
    }
    let rows = f64::from(axis_y - chart.y);
    let mut used: Option<u16> = None;
    for (v, text) in labelled(lo, hi, ticks_max)
        .iter()
        .filter(|l| within(l.0, lo, hi))
    {
        let n = text.chars().count() as u16;
        let row = axis_y - 1 - ((v - lo) / (hi - lo) * (rows - 1.0)).round() as u16;
        if n > corner - chart.x || used.is_some_and(|u| u.abs_diff(row) < 2) {
            continue;
        }
        buf.set_string(corner - n, row, text, style);
        used = Some(row);
    }
}

/// One axis of [`render_chart`]: its title, data range and most ticks.
pub struct Scale<'a> {
    pub title: &'a str,
    pub lo: f64,
    pub hi: f64,
    pub ticks: usize,
}

impl Scale<'_> {
    /// The bounds a y axis gets: its outer ticks.
    pub fn bounds(&self) -> (f64, f64) {
        let t = ticks(self.lo, self.hi, self.ticks);
        (t[0], t[t.len() - 1])
    }

    /// The bounds an x axis gets: the data's own range, so that no width
    /// is spent left of the first point or right of the last.
    pub fn x_bounds(&self) -> (f64, f64) {
        if self.hi > self.lo && self.lo.is_finite() && self.hi.is_finite() {
            (self.lo, self.hi)
        } else {
            self.bounds()
        }
    }
}

/// Renders `chart` in `block` on `area` with these axes, drawn with
/// `marker`, and every tick label on the row or column its value is drawn
/// at. Returns where the data went: the cells inside the axes, and the x
/// range they span.
pub fn render_chart(
    frame: &mut ratatui::Frame,
    area: ratatui::layout::Rect,
    (block, chart): (ratatui::widgets::Block, ratatui::widgets::Chart),
    (x, y): (Scale, Scale),
    marker: ratatui::symbols::Marker,
    style: Style,
) -> Option<(ratatui::layout::Rect, (f64, f64))> {
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let (x_lo, x_hi) = x.x_bounds();
    let x_axis = axis(x.title, x.lo, x.hi, x.ticks, style)
        .bounds([x_lo, x_hi])
        .labels(vec![Line::from(""), Line::from("")]);
    // (room for the labels that y_labels draws: those of the bounds)
    let (y_lo, y_hi) = y.bounds();
    let y_axis =
        axis(y.title, y.lo, y.hi, y.ticks, style).labels(blank_y_labels(y_lo, y_hi, y.ticks));
    // half the widest x label of room right of the plot: the last tick's
    // label centred on its column
    let pad = (widest(&labelled(x_lo, x_hi, x.ticks)) as u16).div_ceil(2);
    let drawn = ratatui::layout::Rect {
        width: inner.width.saturating_sub(pad).max(1),
        ..inner
    };
    frame.render_widget(chart.x_axis(x_axis).y_axis(y_axis), drawn);
    // (the chart above its label row)
    let plot = ratatui::layout::Rect::new(
        drawn.x,
        drawn.y,
        drawn.width,
        drawn.height.saturating_sub(1),
    );
    // (the corner the chart drew places both axes' labels and the data)
    let (cx, cy) = corner(frame.buffer_mut(), plot)?;
    let dots = match marker {
        ratatui::symbols::Marker::Braille => 2,
        _ => 1,
    };
    x_labels(
        frame.buffer_mut(),
        (plot, (cx, cy), inner.right()),
        (x_lo, x_hi),
        (x.ticks, dots),
        style,
    );
    y_labels(
        frame.buffer_mut(),
        (plot, (cx, cy)),
        (y_lo, y_hi),
        y.ticks,
        style,
    );
    let data = ratatui::layout::Rect::new(
        cx + 1,
        plot.y,
        (plot.right()).checked_sub(cx + 1)?,
        cy - plot.y,
    );
    Some((data, (x_lo, x_hi)))
}

/// Min and max of finite values, if there are any.
pub fn range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((a, b)) => Some((a.min(v), b.max(v))),
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_cover_the_range() {
        let t = ticks(0.2, 2.0, 6);
        assert_eq!(t.first(), Some(&0.0));
        assert_eq!(t.last(), Some(&2.0));
        assert!(t.len() <= 6, "{t:?}");
        let t = ticks(0.013, 0.087, 5);
        assert!(t[0] <= 0.013 && *t.last().unwrap() >= 0.087, "{t:?}");
        assert!(ticks(1.0, 1.0, 4).len() >= 2);
        assert_eq!(label(0.25, 0.25), "0.25");
        assert_eq!(label(-0.0, 0.5), "0.0");
    }

    #[test]
    fn labels_that_would_run_into_each_other_get_fewer_ticks() {
        // −25000 … 25000 on 30 cells: 6-character labels, a blank each
        let n = fit_x(-25000.0, 25000.0, 30, 10);
        let t = ticks(-25000.0, 25000.0, n);
        let step = t[1] - t[0];
        let widest = t.iter().map(|v| label(*v, step).len()).max().unwrap();
        assert!((t.len() - 1) * (widest + 1) <= 30, "{t:?}");
        assert!(t.len() >= 2);
        // a short axis: labels every other row at most
        assert_eq!(fit_y(5, 10), 3);
        assert_eq!(fit_y(40, 6), 6);
    }
}
