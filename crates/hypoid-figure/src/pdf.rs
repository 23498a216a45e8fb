//! A PDF page as a plotters backend: one page of vector paths and text in
//! the standard Helvetica and Symbol fonts (see `pdf_font`), written with
//! `pdf-writer`. A figure pixel is 0.72 pt (100 to the inch, as
//! `style::BASE_DPI`); colours with alpha are mixed onto white, which is
//! what a figure's translucent boxes sit on.

use super::pdf_font::{Face, runs};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
    text_anchor::{HPos, VPos},
};
use std::convert::Infallible;

const PT: f32 = 72.0 / super::style::BASE_DPI as f32;
/// Helvetica's em per plotters font size (the size is DejaVu's line height).
const EM: f64 = 0.86;
/// The baseline below the top of a line, in ems.
const ASCENT: f64 = 0.93;

pub struct Pdf {
    size: (u32, u32),
    content: pdf_writer::Content,
}

impl Pdf {
    pub fn new(size: (u32, u32)) -> Pdf {
        Pdf {
            size,
            content: pdf_writer::Content::new(),
        }
    }

    fn at(&self, (x, y): (f64, f64)) -> (f32, f32) {
        (x as f32 * PT, (f64::from(self.size.1) - y) as f32 * PT)
    }

    fn fill(&mut self, c: BackendColor) {
        let (r, g, b) = mixed(c);
        self.content.set_fill_rgb(r, g, b);
    }

    fn stroke<S: BackendStyle>(&mut self, s: &S) {
        let (r, g, b) = mixed(s.color());
        self.content
            .set_stroke_rgb(r, g, b)
            .set_line_width(s.stroke_width() as f32 * PT);
    }

    fn path(&mut self, pts: impl IntoIterator<Item = BackendCoord>) {
        for (i, (x, y)) in pts.into_iter().enumerate() {
            let (x, y) = self.at((f64::from(x), f64::from(y)));
            if i == 0 {
                self.content.move_to(x, y);
            } else {
                self.content.line_to(x, y);
            }
        }
    }

    /// The document: catalog, one page, the two fonts, the content.
    pub fn finish(self) -> Vec<u8> {
        use pdf_writer::{Name, Rect, Ref};
        let (catalog, tree, page, helv, sym, content) = (
            Ref::new(1),
            Ref::new(2),
            Ref::new(3),
            Ref::new(4),
            Ref::new(5),
            Ref::new(6),
        );
        let mut pdf = pdf_writer::Pdf::new();
        pdf.catalog(catalog).pages(tree);
        pdf.pages(tree).kids([page]).count(1);
        let (w, h) = (self.size.0 as f32 * PT, self.size.1 as f32 * PT);
        let mut p = pdf.page(page);
        p.parent(tree)
            .media_box(Rect::new(0.0, 0.0, w, h))
            .contents(content);
        p.resources()
            .fonts()
            .pair(Name(b"F1"), helv)
            .pair(Name(b"F2"), sym);
        drop(p);
        pdf.type1_font(helv)
            .base_font(Name(b"Helvetica"))
            .encoding_predefined(Name(b"WinAnsiEncoding"));
        pdf.type1_font(sym).base_font(Name(b"Symbol"));
        let data = self.content.finish();
        pdf.stream(content, &data);
        pdf.finish()
    }
}

/// A colour with alpha, mixed onto white.
fn mixed(c: BackendColor) -> (f32, f32, f32) {
    let a = c.alpha.clamp(0.0, 1.0);
    let m = |v: u8| ((a * f64::from(v) + (1.0 - a) * 255.0) / 255.0) as f32;
    (m(c.rgb.0), m(c.rgb.1), m(c.rgb.2))
}

/// The line box of `text` at plotters font size `size`, in figure pixels.
pub fn measure(size: f64, text: &str) -> (u32, u32) {
    let (_, ems) = runs(text);
    ((ems * size * EM).ceil() as u32, size.ceil() as u32)
}

impl DrawingBackend for &mut Pdf {
    type ErrorType = Infallible;

    fn get_size(&self) -> (u32, u32) {
        self.size
    }
    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Infallible>> {
        Ok(())
    }
    fn present(&mut self) -> Result<(), DrawingErrorKind<Infallible>> {
        Ok(())
    }

    fn draw_pixel(
        &mut self,
        (x, y): BackendCoord,
        c: BackendColor,
    ) -> Result<(), DrawingErrorKind<Infallible>> {
        if c.alpha > 0.0 {
            self.fill(c);
            let (px, py) = self.at((f64::from(x), f64::from(y + 1)));
            self.content.rect(px, py, PT, PT).fill_nonzero();
        }
        Ok(())
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        a: BackendCoord,
        b: BackendCoord,
        s: &S,
    ) -> Result<(), DrawingErrorKind<Infallible>> {
        self.draw_path([a, b], s)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        a: BackendCoord,
        b: BackendCoord,
        s: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Infallible>> {
        if s.color().alpha == 0.0 {
            return Ok(());
        }
        let (x0, y0) = self.at((f64::from(a.0.min(b.0)), f64::from(a.1.max(b.1))));
        let (x1, y1) = self.at((f64::from(a.0.max(b.0)), f64::from(a.1.min(b.1))));
        if fill {
            self.fill(s.color());
            self.content.rect(x0, y0, x1 - x0, y1 - y0).fill_nonzero();
        } else {
            self.stroke(s);
            self.content.rect(x0, y0, x1 - x0, y1 - y0).stroke();
        }
        Ok(())
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        s: &S,
    ) -> Result<(), DrawingErrorKind<Infallible>> {
        if s.color().alpha == 0.0 {
            return Ok(());
        }
        self.stroke(s);
        self.path(path);
        self.content.stroke();
        Ok(())
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        (cx, cy): BackendCoord,
        r: u32,
        s: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Infallible>> {
        if s.color().alpha == 0.0 {
            return Ok(());
        }
        // four cubic Béziers; k the usual quarter-circle handle length
        let (x, y) = self.at((f64::from(cx), f64::from(cy)));
        let r = r.max(1) as f32 * PT;
        let k = 0.552_284_8 * r;
        let c = &mut self.content;
        c.move_to(x + r, y);
        c.cubic_to(x + r, y + k, x + k, y + r, x, y + r);
        c.cubic_to(x - k, y + r, x - r, y + k, x - r, y);
        c.cubic_to(x - r, y - k, x - k, y - r, x, y - r);
        c.cubic_to(x + k, y - r, x + r, y - k, x + r, y);
        c.close_path();
        if fill {
            self.fill(s.color());
            self.content.fill_nonzero();
        } else {
            self.stroke(s);
            self.content.stroke();
        }
        Ok(())
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        s: &S,
    ) -> Result<(), DrawingErrorKind<Infallible>> {
        if s.color().alpha == 0.0 {
            return Ok(());
        }
        self.fill(s.color());
        self.path(vert);
        self.content.close_path().fill_nonzero();
        Ok(())
    }

    fn estimate_text_size<TStyle: BackendTextStyle>(
        &self,
        text: &str,
        style: &TStyle,
    ) -> Result<(u32, u32), DrawingErrorKind<Infallible>> {
        let (w, h) = measure(style.size(), text);
        let (w, h) = style.transform().transform(w as i32, h as i32);
        Ok((w.unsigned_abs(), h.unsigned_abs()))
    }

    fn draw_text<TStyle: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &TStyle,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<Infallible>> {
        use pdf_writer::{Name, Str};
        let size = style.size();
        let (w, h) = measure(size, text);
        let (w, h) = (f64::from(w), f64::from(h));
        let dx = match style.anchor().h_pos {
            HPos::Left => 0.0,
            HPos::Right => -w,
            HPos::Center => -w / 2.0,
        };
        let dy = match style.anchor().v_pos {
            VPos::Top => 0.0,
            VPos::Center => -h / 2.0,
            VPos::Bottom => -h,
        };
        let em = size * EM;
        // the baseline's start in the text's frame, then turned as the text is
        let (bx, by) = (dx, dy + em * ASCENT);
        let t = style.transform();
        let (ox, oy) = t.transform(bx.round() as i32, by.round() as i32);
        let (x, y) = self.at((f64::from(pos.0 + ox), f64::from(pos.1 + oy)));
        // the text's x direction on the page (y up)
        let (ux, uy) = t.transform(1, 0);
        let (a, b) = (ux as f32, -uy as f32);
        self.fill(style.color());
        let c = &mut self.content;
        c.begin_text();
        c.set_text_matrix([a, b, -b, a, x, y]);
        for (face, bytes) in runs(text).0 {
            let name = match face {
                Face::Helvetica => Name(b"F1"),
                Face::Symbol => Name(b"F2"),
            };
            c.set_font(name, (em as f32) * PT);
            c.show(Str(&bytes));
        }
        c.end_text();
        Ok(())
    }
}
