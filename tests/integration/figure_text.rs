//! Text in a PNG figure is set as the font says: between the ink of two
//! neighbouring glyphs lies the gap the font's advances, kerning and side
//! bearings make, within a pixel of anti-aliasing (plotters' own path drew
//! "tim e histories").

use ab_glyph::{Font, FontRef, PxScale, ScaleFont};
use hypoid::figure::data::Sketch;
use hypoid::figure::{FONT, Kind, Painted, Painter, Style, render_with};
use plotters::coord::Shift;
use plotters::prelude::*;

const SIZE: f64 = 48.0;

struct Words(&'static str);

impl Painter for Words {
    fn paint<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, _: &Style) -> Painted {
        let font = ("sans-serif", SIZE).into_font().color(&BLACK);
        Ok(area.draw(&Text::new(self.0, (20, 20), font))?)
    }
    fn sketch(&self) -> Sketch {
        Sketch::default()
    }
}

/// The columns with ink, in runs: each run's first and last column.
fn ink_runs(img: &image::RgbImage) -> Vec<(u32, u32)> {
    let inked = |x: u32| (0..img.height()).any(|y| img.get_pixel(x, y).0[0] < 200);
    let mut runs: Vec<(u32, u32)> = Vec::new();
    for x in 0..img.width() {
        if inked(x) {
            match runs.last_mut() {
                Some(r) if r.1 + 1 == x => r.1 = x,
                _ => runs.push((x, x)),
            }
        }
    }
    runs
}

/// The gaps between the ink of neighbouring glyphs (spaces skipped) as the
/// font's metrics give them: the next glyph's pen minus this one's, less
/// this one's ink right of its pen, plus the next one's ink left of its pen.
fn font_gaps(text: &str) -> Vec<f32> {
    let inked = font_ink(text);
    inked
        .windows(2)
        .map(|w| (w[1].0 + w[1].1) - (w[0].0 + w[0].2))
        .collect()
}

/// Each inked glyph's pen position, its ink's left and right of the pen.
fn font_ink(text: &str) -> Vec<(f32, f32, f32)> {
    let font = FontRef::try_from_slice(FONT).unwrap();
    let f = font.as_scaled(PxScale::from(SIZE as f32));
    let scale = f.h_scale_factor();
    let mut pen = 0.0f32;
    let mut prev = None;
    let mut inked: Vec<(f32, f32, f32)> = Vec::new(); // pen, ink left, ink right
    for c in text.chars() {
        let id = font.glyph_id(c);
        if let Some(p) = prev {
            pen += f.kern(p, id);
        }
        if let Some(o) = font.outline(id) {
            inked.push((pen, o.bounds.min.x * scale, o.bounds.max.x * scale));
        }
        pen += f.h_advance(id);
        prev = Some(id);
    }
    inked
}

fn draw(text: &'static str) -> image::RgbImage {
    let png = render_with(Kind::Png, (700, 100), &Style::default(), &Words(text)).unwrap();
    image::load_from_memory(&png).unwrap().to_rgb8()
}

#[test]
fn glyphs_are_spaced_by_the_fonts_advances_and_kerning() {
    for text in ["time histories", "F rms [k·b]", "p max"] {
        let runs = ink_runs(&draw(text));
        let want = font_gaps(text);
        assert_eq!(
            runs.len(),
            want.len() + 1,
            "{text}: one run of ink per glyph: {runs:?}"
        );
        for (i, (w, g)) in runs.windows(2).zip(&want).enumerate() {
            // the blank columns between two glyphs' ink
            let gap = (w[1].0 - w[0].1 - 1) as f32;
            assert!(
                (gap - g).abs() <= 1.5,
                "{text}: glyphs {i} and {}: {gap} px apart, the font says {g:.2}",
                i + 1
            );
        }
    }
}

#[test]
fn kerned_pairs_close_up_as_the_fonts_kerning_table_says() {
    // A–V and T–o kern in DejaVu Sans: their ink overlaps in columns, so
    // the whole line's ink is measured, first glyph's left to last's right
    for text in ["AVAVAV", "To To To"] {
        let runs = ink_runs(&draw(text));
        let (l, r) = (runs[0].0, runs.last().unwrap().1);
        let ink = font_ink(text);
        let (first, last) = (ink[0], ink[ink.len() - 1]);
        let want = (last.0 + last.2) - (first.0 + first.1);
        let got = (r - l + 1) as f32;
        assert!(
            (got - want).abs() <= 1.5,
            "{text}: {got} px of ink, the font says {want:.2}"
        );
    }
}
