//! Where a figure is drawn: an SVG string or an RGB buffer encoded as PNG,
//! chosen by the file's extension, then written atomically. Text is set in
//! the embedded DejaVu Sans (`assets/fonts`, Bitstream Vera licence), so no
//! system font library is needed, as compute hosts have none.

use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// The family every text of a figure is set in.
pub const FAMILY: &str = "sans-serif";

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
}

impl Kind {
    pub fn of(path: &Path) -> Result<Kind, String> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
        {
            Some(e) if e == "svg" => Ok(Kind::Svg),
            Some(e) if e == "png" => Ok(Kind::Png),
            _ => Err(format!(
                "{}: a figure is .svg or .png (the extension says which)",
                path.display()
            )),
        }
    }
}

/// A tick label: up to six decimals, no trailing zeros (14000, not 14000.0).
pub fn tick(v: f64) -> String {
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// A drawing error as text.
pub fn err<E: std::fmt::Debug>(e: E) -> String {
    format!("drawing failed: {e:?}")
}

/// A figure: what it draws on any backend.
pub trait Painter {
    fn paint<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<(), String>;
}

/// Paints `p` on a `w`×`h` canvas of `kind`; the file's bytes.
pub fn render<P: Painter>(kind: Kind, (w, h): (u32, u32), p: &P) -> Result<Vec<u8>, String> {
    register_font();
    match kind {
        Kind::Svg => {
            let mut text = String::new();
            {
                let root = SVGBackend::with_string(&mut text, (w, h)).into_drawing_area();
                root.fill(&WHITE).map_err(err)?;
                p.paint(&root)?;
                root.present().map_err(err)?;
            }
            Ok(text.into_bytes())
        }
        Kind::Png => {
            let mut rgb = vec![255u8; (w * h * 3) as usize];
            {
                let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
                root.fill(&WHITE).map_err(err)?;
                p.paint(&root)?;
                root.present().map_err(err)?;
            }
            let img =
                image::RgbImage::from_raw(w, h, rgb).ok_or("the bitmap has the wrong size")?;
            let mut png = std::io::Cursor::new(Vec::new());
            img.write_to(&mut png, image::ImageOutputFormat::Png)
                .map_err(|e| format!("cannot encode the PNG: {e}"))?;
            Ok(png.into_inner())
        }
    }
}
