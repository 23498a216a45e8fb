//! A continuous colour scale and the colour bar that reads it beside a
//! figure's axes. The colours are viridis (matplotlib's default map, as
//! viridisLite samples it at nine stops, blended linearly between them):
//! its lightness rises steadily, so a level reads the same in colour, in
//! grey print and to the colour-blind.

use super::error::Painted;
use super::rect::Rect;
use super::style::Style;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Viridis at 0, 1/8, …, 1.
const STOPS: [(u8, u8, u8); 9] = [
    (0x44, 0x01, 0x54),
    (0x47, 0x2d, 0x7b),
    (0x3b, 0x52, 0x8b),
    (0x2c, 0x72, 0x8e),
    (0x21, 0x90, 0x8c),
    (0x27, 0xad, 0x81),
    (0x5d, 0xc8, 0x63),
    (0xaa, 0xdc, 0x32),
    (0xfd, 0xe7, 0x25),
];

/// Viridis at `t` in 0 … 1 (clamped; NaN is the bottom).
pub fn viridis(t: f64) -> RGBColor {
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
    let at = t * (STOPS.len() - 1) as f64;
    let i = (at.floor() as usize).min(STOPS.len() - 2);
    let w = at - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let mix = |x: u8, y: u8| (f64::from(x) + w * (f64::from(y) - f64::from(x))).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Values `lo` … `hi` as viridis; below `lo` the bottom colour, above
/// `hi` the top one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColourScale {
    pub lo: f64,
    pub hi: f64,
}

impl ColourScale {
    pub fn colour(&self, v: f64) -> RGBColor {
        viridis((v - self.lo) / (self.hi - self.lo))
    }

    /// The bottom colour: what every value at or below `lo` is.
    pub fn floor(&self) -> RGBColor {
        viridis(0.0)
    }
}

/// A colour bar: the scale as a strip with ticks, its name beside them
/// read upwards, as a y axis's.
pub struct ColourBar<'a> {
    pub scale: ColourScale,
    pub ticks: &'a [f64],
    /// A tick's label.
    pub tick_label: &'a dyn Fn(f64) -> String,
    pub name: &'a str,
}

/// Slices the strip is drawn in: finer than the eye sees the blend.
const SLICES: i32 = 96;

impl ColourBar<'_> {
    /// Draws the bar on `key` (an area beside the axes), level with
    /// `plot`, the axes' plotting area in backend pixels.
    pub fn draw<DB: DrawingBackend>(
        &self,
        key: &DrawingArea<DB, Shift>,
        plot: Rect,
        style: &Style,
    ) -> Painted {
        let (_, by) = key.get_base_pixel();
        let (top, bottom) = (plot.1 - by, plot.3 - by);
        let (x0, x1) = (style.em(14.0), style.em(32.0));
        let s = self.scale;
        let span = f64::from(bottom - top);
        let y_of = |v: f64| bottom - ((v - s.lo) / (s.hi - s.lo) * span).round() as i32;
        for k in 0..SLICES {
            let (a, b) = (f64::from(k), f64::from(k + 1));
            let ya = bottom - (a / f64::from(SLICES) * span).round() as i32;
            let yb = bottom - (b / f64::from(SLICES) * span).round() as i32;
            let v = s.lo + (a + 0.5) / f64::from(SLICES) * (s.hi - s.lo);
            key.draw(&Rectangle::new([(x0, yb), (x1, ya)], s.colour(v).filled()))?;
        }
        key.draw(&Rectangle::new(
            [(x0, top), (x1, bottom)],
            style.stroke(BLACK, 1.0),
        ))?;
        let font = style.ticks().color(&BLACK);
        let half = style.em(6.0);
        for &t in self.ticks {
            let y = y_of(t);
            key.draw(&PathElement::new(
                [(x1, y), (x1 + style.px(5.0), y)],
                style.stroke(BLACK, 1.0),
            ))?;
            let label = (self.tick_label)(t);
            key.draw(&Text::new(
                label,
                (x1 + style.px(8.0), y - half),
                font.clone(),
            ))?;
        }
        let widest = self
            .ticks
            .iter()
            .map(|&t| key.estimate_text_size(&(self.tick_label)(t), &font))
            .try_fold(0, |w, e| e.map(|(tw, _)| w.max(tw)))?;
        let name = style
            .axis()
            .color(&BLACK)
            .transform(FontTransform::Rotate270)
            .pos(Pos::new(HPos::Center, VPos::Top));
        let x = x1 + style.px(8.0) + widest as i32 + style.em(8.0);
        key.draw(&Text::new(
            self.name.to_string(),
            (x, i32::midpoint(top, bottom)),
            name,
        ))?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ends_and_middle_are_viridis_published_colours() {
        // matplotlib's viridis: 0 → #440154, 0.5 → #21908c (viridisLite), 1 → #fde725
        assert_eq!(viridis(0.0), RGBColor(0x44, 0x01, 0x54));
        assert_eq!(viridis(0.5), RGBColor(0x21, 0x90, 0x8c));
        assert_eq!(viridis(1.0), RGBColor(0xfd, 0xe7, 0x25));
        assert_eq!(viridis(-3.0), viridis(0.0));
        assert_eq!(viridis(f64::NAN), viridis(0.0));
        assert_eq!(viridis(7.0), viridis(1.0));
    }

    #[test]
    fn the_scale_brightens_from_lo_to_hi() {
        let s = ColourScale { lo: -80.0, hi: 0.0 };
        let luma =
            |c: RGBColor| 0.3 * f64::from(c.0) + 0.59 * f64::from(c.1) + 0.11 * f64::from(c.2);
        let mut last = -1.0;
        for k in 0..=80 {
            let l = luma(s.colour(-80.0 + f64::from(k)));
            assert!(l > last, "not brighter at {k}: {l} ≤ {last}");
            last = l;
        }
        assert_eq!(s.colour(-200.0), s.floor());
    }
}
