//! The legend: an entry for every series and marker a chart draws, placed
//! where it covers nothing. `Place::Auto` tries the four corners of the
//! axes and takes the first that no line, marker or letter crosses; where
//! every corner is covered the legend goes beside the axes. Positions are
//! the backend's pixels, as `ChartContext::backend_coord` gives them.

use super::error::{DrawError, Painted};
use super::style::{Place, Style};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

pub use super::rect::Rect;

/// What an entry shows before its label.
#[derive(Clone, Debug)]
pub enum Swatch {
    /// A line of this width, dashed (dash, gap) or solid.
    Line(RGBColor, f64, Option<(f64, f64)>),
    /// A circle of this radius, filled or outlined.
    Dot(RGBColor, f64, bool),
    /// A triangle, filled or outlined.
    Triangle(RGBColor, bool),
    /// An event letter on its dot.
    Letter(&'static str),
}

#[derive(Clone, Debug)]
pub struct Entry {
    pub swatch: Swatch,
    pub label: String,
}

impl Entry {
    pub fn new(swatch: Swatch, label: impl Into<String>) -> Entry {
        Entry {
            swatch,
            label: label.into(),
        }
    }
}

/// What a chart has drawn, in backend pixels: the legend must miss it.
#[derive(Default)]
pub struct Ink {
    pub lines: Vec<Vec<(i32, i32)>>,
    pub dots: Vec<(i32, i32)>,
    pub boxes: Vec<Rect>,
}

impl Ink {
    /// How many pieces of ink the box `r` covers.
    pub fn covered(&self, r: &Rect) -> usize {
        let r = r.grown(3);
        let lines = self
            .lines
            .iter()
            .flat_map(|l| l.windows(2))
            .filter(|w| r.crossed(w[0], w[1]))
            .count();
        let singles = self
            .lines
            .iter()
            .filter(|l| l.len() == 1 && r.contains(l[0]))
            .count();
        let dots = self.dots.iter().filter(|&&d| r.contains(d)).count();
        let boxes = self.boxes.iter().filter(|b| r.overlaps(b)).count();
        lines + singles + dots + boxes
    }
}

/// The legend's pieces and sizes.
pub struct Key<'e> {
    pub entries: &'e [Entry],
    row: i32,
    swatch: i32,
    pad: i32,
    pub size: (i32, i32),
}

impl<'e> Key<'e> {
    pub fn new<DB: DrawingBackend>(
        area: &DrawingArea<DB, Shift>,
        entries: &'e [Entry],
        style: &Style,
    ) -> Painted<Key<'e>> {
        let font = style.key();
        let mut text_w = 0;
        for e in entries {
            let (w, _) = area.estimate_text_size(&e.label, &font.clone().into())?;
            text_w = text_w.max(w as i32);
        }
        let (row, swatch, pad) = (style.em(18.0), style.em(30.0), style.em(8.0));
        let n = entries.len() as i32;
        Ok(Key {
            entries,
            row,
            swatch,
            pad,
            size: (swatch + text_w + 2 * pad, n * row + pad),
        })
    }

    /// The box at `place`'s corner of the plotting area `plot`.
    fn at(&self, plot: &Rect, place: Place, inset: i32) -> Rect {
        let (w, h) = self.size;
        let (l, t) = match place {
            Place::TopLeft => (plot.0 + inset, plot.1 + inset),
            Place::BottomRight => (plot.2 - inset - w, plot.3 - inset - h),
            Place::BottomLeft => (plot.0 + inset, plot.3 - inset - h),
            _ => (plot.2 - inset - w, plot.1 + inset),
        };
        Rect(l, t, l + w, t + h)
    }

    /// The width the legend takes beside the axes.
    pub fn beside(&self) -> u32 {
        (self.size.0 + 2 * self.pad) as u32
    }

    /// Where the legend goes on a plotting area `plot` with `ink` drawn:
    /// a box in it, or `None` for beside it (or, with `Place::None`, nowhere).
    pub fn inside(&self, plot: &Rect, ink: &Ink, place: Place, style: &Style) -> Option<Rect> {
        let inset = style.em(6.0);
        let fits = |r: &Rect| r.0 >= plot.0 && r.2 <= plot.2 && r.1 >= plot.1 && r.3 <= plot.3;
        match place {
            Place::None | Place::Outside => None,
            Place::Auto => Place::CORNERS
                .iter()
                .map(|&c| self.at(plot, c, inset))
                .find(|r| fits(r) && ink.covered(r) == 0),
            corner => Some(self.at(plot, corner, inset)),
        }
    }

    /// The box beside the axes: right of `plot`, at its top.
    pub fn outside(&self, plot: &Rect) -> Rect {
        let l = plot.2 + self.pad * 2;
        Rect(l, plot.1, l + self.size.0, plot.1 + self.size.1)
    }

    /// Draws the legend in the box `r` (backend pixels) on `area`.
    pub fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        r: Rect,
        style: &Style,
    ) -> Painted {
        let (bx, by) = area.get_base_pixel();
        let (l, t) = (r.0 - bx, r.1 - by);
        let (w, h) = self.size;
        area.draw(&Rectangle::new([(l, t), (l + w, t + h)], WHITE.filled()))?;
        area.draw(&Rectangle::new(
            [(l, t), (l + w, t + h)],
            style.stroke(BLACK, 1.0),
        ))?;
        let font = style.key().color(&BLACK);
        let text_font = font.pos(Pos::new(HPos::Left, VPos::Center));
        for (i, e) in self.entries.iter().enumerate() {
            let y = t + self.pad + self.row * i as i32 + self.row / 2 - self.pad / 2;
            let (x0, x1) = (l + self.pad, l + self.swatch);
            swatch(area, &e.swatch, (x0, x1 - self.pad / 2), y, style)?;
            area.draw(&Text::new(e.label.as_str(), (x1, y), text_font.clone()))?;
        }
        Ok(())
    }
}

fn swatch<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    s: &Swatch,
    (x0, x1): (i32, i32),
    y: i32,
    style: &Style,
) -> Painted {
    let mid = i32::midpoint(x0, x1);
    match *s {
        Swatch::Line(c, width, None) => area
            .draw(&PathElement::new(
                vec![(x0, y), (x1, y)],
                style.stroke(c, width),
            ))
            .map_err(DrawError::from),
        Swatch::Line(c, width, Some((dash, gap))) => {
            let (d, g) = (style.px(dash), style.px(gap));
            let mut x = x0;
            while x < x1 {
                let end = (x + d).min(x1);
                area.draw(&PathElement::new(
                    vec![(x, y), (end, y)],
                    style.stroke(c, width),
                ))?;
                x = end + g;
            }
            Ok(())
        }
        Swatch::Dot(c, r, filled) => {
            let st = if filled {
                c.filled()
            } else {
                style.stroke(c, 1.0)
            };
            area.draw(&Circle::new((mid, y), style.px(r), st))
                .map_err(DrawError::from)
        }
        Swatch::Triangle(c, filled) => {
            let st = if filled {
                c.filled()
            } else {
                style.stroke(c, 1.0)
            };
            area.draw(&TriangleMarker::new((mid, y), style.px(5.0), st))
                .map_err(DrawError::from)
        }
        Swatch::Letter(l) => super::letters::draw_one(area, l, (mid, y), style),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_segment_through_a_box_covers_it_though_both_ends_lie_outside() {
        let r = Rect(10, 10, 20, 20);
        assert!(r.crossed((0, 15), (30, 15)), "straight through");
        assert!(r.crossed((0, 0), (30, 30)), "corner to corner");
        assert!(!r.crossed((0, 0), (30, 0)), "above it");
        assert!(!r.crossed((0, 30), (5, 40)), "below and left");
        let ink = Ink {
            lines: vec![vec![(0, 15), (100, 15)], vec![(50, 50)]],
            dots: vec![(60, 60)],
            boxes: vec![Rect(70, 70, 80, 80)],
        };
        assert_eq!(ink.covered(&Rect(40, 5, 60, 25)), 1, "the line");
        assert_eq!(
            ink.covered(&Rect(45, 45, 65, 65)),
            2,
            "a one-point line and a dot"
        );
        assert_eq!(ink.covered(&Rect(75, 75, 90, 90)), 1, "a letter's box");
        assert_eq!(ink.covered(&Rect(200, 200, 210, 210)), 0);
    }
}
