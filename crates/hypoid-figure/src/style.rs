//! How a figure is set, apart from what it shows: the scale of everything
//! drawn (a PNG's `--dpi`), the base font size (`--font-size`) and where
//! the legend goes (`--legend`). Every painter takes its sizes from here, so
//! that a 300 dpi PNG is the 100 dpi one, three times finer.

use hypoid_core::map::BadValue;
use plotters::prelude::*;

/// The resolution a figure's pixel sizes are given at (`--size`, `--font-size`).
pub const BASE_DPI: u32 = 100;

/// Where the legend goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Place {
    /// The corner of the axes where it covers nothing drawn, else outside.
    Auto,
    TopRight,
    TopLeft,
    BottomRight,
    BottomLeft,
    /// Beside the axes, on the right.
    Outside,
    None,
}

impl Place {
    pub const NAMES: &'static str =
        "auto, top-right, top-left, bottom-right, bottom-left, outside, none";

    pub fn parse(s: &str) -> Result<Place, BadValue> {
        Ok(match s {
            "auto" => Place::Auto,
            "top-right" => Place::TopRight,
            "top-left" => Place::TopLeft,
            "bottom-right" => Place::BottomRight,
            "bottom-left" => Place::BottomLeft,
            "outside" => Place::Outside,
            "none" => Place::None,
            _ => return Err(BadValue(format!("`{s}`: expected {}", Place::NAMES))),
        })
    }

    /// The corners, in the order `Auto` tries them.
    pub const CORNERS: [Place; 4] = [
        Place::TopRight,
        Place::TopLeft,
        Place::BottomRight,
        Place::BottomLeft,
    ];
}

/// The base font size in pixels at [`BASE_DPI`]: tick labels; the title,
/// axis names and legend are set relative to it.
pub const FONT: f64 = 13.0;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Style {
    /// Output pixels per figure pixel: dpi / [`BASE_DPI`].
    pub scale: f64,
    /// The base font size, in figure pixels.
    pub font: f64,
    pub legend: Place,
}

impl Default for Style {
    fn default() -> Style {
        Style {
            scale: 1.0,
            font: FONT,
            legend: Place::Auto,
        }
    }
}

impl Style {
    /// A length of `n` figure pixels, in output pixels.
    pub fn px(&self, n: f64) -> i32 {
        (n * self.scale).round().max(1.0) as i32
    }

    /// A length in figure pixels that grows with the font, in output pixels.
    pub fn em(&self, n: f64) -> i32 {
        self.px(n * self.font / FONT)
    }

    /// The font `delta` figure pixels larger than the base one.
    pub fn font(&self, delta: f64) -> FontDesc<'static> {
        (
            super::font::FAMILY,
            (self.font + delta).max(4.0) * self.scale,
        )
            .into_font()
    }

    pub fn title(&self) -> FontDesc<'static> {
        self.font(4.0)
    }
    pub fn axis(&self) -> FontDesc<'static> {
        self.font(2.0)
    }
    pub fn ticks(&self) -> FontDesc<'static> {
        self.font(0.0)
    }
    pub fn key(&self) -> FontDesc<'static> {
        self.font(-1.0)
    }

    /// A stroke of `w` figure pixels.
    pub fn stroke(&self, c: RGBColor, w: f64) -> ShapeStyle {
        c.stroke_width((w * self.scale).round().max(1.0) as u32)
    }
}
