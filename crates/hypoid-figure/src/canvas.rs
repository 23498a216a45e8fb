//! Where a figure is drawn: an SVG string, an RGB buffer encoded as PNG
//! (with its resolution recorded), or a PDF page; chosen by the file's
//! extension or `--format`, then written atomically. Bitmap text is set in
//! the embedded DejaVu Sans (`assets/fonts`, Bitstream Vera licence) by
//! `glyphs`, PDF text in the standard Helvetica, so no system font library
//! is needed, as compute hosts have none.

use super::error::Painted;
use super::glyphs::Glyphs;
use super::pdf::Pdf;
use super::style::{BASE_DPI, Style};
use hypoid_core::map::BadValue;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

pub use super::font::{FAMILY, FONT};

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        for style in [
            FontStyle::Normal,
            FontStyle::Bold,
            FontStyle::Italic,
            FontStyle::Oblique,
        ] {
            // the bytes are a valid font, checked by the tests
            let _ = plotters::style::register_font(FAMILY, style, FONT);
        }
    });
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Svg,
    Png,
    Pdf,
}

impl Kind {
    pub const NAMES: &'static str = "svg, png, pdf";

    pub fn parse(s: &str) -> Result<Kind, BadValue> {
        match s {
            "svg" => Ok(Kind::Svg),
            "png" => Ok(Kind::Png),
            "pdf" => Ok(Kind::Pdf),
            _ => Err(BadValue(format!("`{s}`: expected {}", Kind::NAMES))),
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Kind::Svg => "svg",
            Kind::Png => "png",
            Kind::Pdf => "pdf",
        }
    }

    /// The kind the file's extension says, if it says one.
    pub fn by_extension(path: &Path) -> Option<Kind> {
        let e = path.extension()?.to_str()?.to_ascii_lowercase();
        Kind::parse(&e).ok()
    }
}

/// A tick label: up to six decimals, no trailing zeros (14000, not 14000.0).
pub fn tick(v: f64) -> String {
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// A figure: what it draws on any backend, and the data it draws.
pub trait Painter {
    fn paint<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, style: &Style) -> Painted;
    /// What `--data` writes: the series as drawn, and how to draw them again.
    fn sketch(&self) -> super::data::Sketch;
}

/// Paints `p` on a `w`×`h` canvas of `kind` in the default style; the file's bytes.
pub fn render<P: Painter>(kind: Kind, size: (u32, u32), p: &P) -> Painted<Vec<u8>> {
    render_with(kind, size, &Style::default(), p)
}

/// Paints `p` on a `w`×`h` canvas (in figure pixels: a PNG has `style.scale`
/// times as many) of `kind`; the file's bytes.
pub fn render_with<P: Painter>(
    kind: Kind,
    (w, h): (u32, u32),
    style: &Style,
    p: &P,
) -> Painted<Vec<u8>> {
    register_font();
    match kind {
        Kind::Svg => {
            let style = Style {
                scale: 1.0,
                ..*style
            };
            let mut text = String::new();
            {
                let root = SVGBackend::with_string(&mut text, (w, h)).into_drawing_area();
                root.fill(&WHITE)?;
                p.paint(&root, &style)?;
                root.present()?;
            }
            Ok(text.into_bytes())
        }
        Kind::Pdf => {
            let style = Style {
                scale: 1.0,
                ..*style
            };
            let mut pdf = Pdf::new((w, h));
            {
                let root = (&mut pdf).into_drawing_area();
                root.fill(&WHITE)?;
                p.paint(&root, &style)?;
                root.present()?;
            }
            Ok(pdf.finish())
        }
        Kind::Png => {
            let (w, h) = (
                (f64::from(w) * style.scale).round() as u32,
                (f64::from(h) * style.scale).round() as u32,
            );
            let mut rgb = vec![255u8; (w as usize) * (h as usize) * 3];
            {
                let inner = BitMapBackend::with_buffer(&mut rgb, (w, h));
                let root = Glyphs::new(inner).into_drawing_area();
                root.fill(&WHITE)?;
                p.paint(&root, style)?;
                root.present()?;
            }
            let dpi = (style.scale * f64::from(BASE_DPI)).round();
            png_bytes(w, h, &rgb, dpi)
        }
    }
}

/// An RGB buffer as PNG, its resolution recorded (pHYs, in pixels a metre).
fn png_bytes(w: u32, h: u32, rgb: &[u8], dpi: f64) -> Painted<Vec<u8>> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let per_metre = (dpi / 0.0254).round() as u32;
        enc.set_pixel_dims(Some(png::PixelDimensions {
            xppu: per_metre,
            yppu: per_metre,
            unit: png::Unit::Meter,
        }));
        let mut wr = enc.write_header()?;
        wr.write_image_data(rgb)?;
    }
    Ok(out)
}
