//! A steady state's figure: the time history p(t) between the contact
//! surfaces ±d, beside its phase portrait (p, p').

use super::canvas::{FAMILY, Painter, err};
use super::response::UP;
use hypoid_core::Trace;
use plotters::coord::Shift;
use plotters::prelude::*;

pub struct History {
    pub title: String,
    pub trace: Trace,
}

fn range(xs: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    });
    if lo < hi {
        let pad = 0.06 * (hi - lo);
        (lo - pad, hi + pad)
    } else {
        (lo - 1.0, hi + 1.0)
    }
}

impl Painter for History {
    fn paint<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let tr = &self.trace;
        let area = area.titled(&self.title, (FAMILY, 17)).map_err(err)?;
        let (w, _) = area.dim_in_pixel();
        let (left, right) = area.split_horizontally(w * 3 / 5);
        let period = 2.0 * std::f64::consts::PI / tr.omega;
        let t: Vec<f64> = tr.t.iter().map(|t| (t - tr.t[0]) / period).collect();
        // the surfaces in view, and always the drive flank's +d
        let (mut p0, mut p1) = range(tr.p.iter().copied());
        for s in tr.surfaces() {
            if s >= p0 - 0.5 * (p1 - p0) && s <= p1 + 0.5 * (p1 - p0) {
                (p0, p1) = (p0.min(s - 0.05), p1.max(s + 0.05));
            }
        }
        let t1 = t.last().copied().unwrap_or(1.0).max(1e-9);
        let mut c = ChartBuilder::on(&left)
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(0.0..t1, p0..p1)
            .map_err(err)?;
        c.configure_mesh()
            .disable_mesh()
            .x_desc("t / T")
            .y_desc("p (units of b)")
            .label_style((FAMILY, 13))
            .axis_desc_style((FAMILY, 15))
            .draw()
            .map_err(err)?;
        for s in tr.surfaces().filter(|s| (p0..=p1).contains(s)) {
            c.draw_series(DashedLineSeries::new(
                vec![(0.0, s), (t1, s)],
                5,
                4,
                RGBColor(120, 120, 120).stroke_width(1),
            ))
            .map_err(err)?
            .label(if s > 0.0 {
                "+d (drive flank)"
            } else {
                "−d (coast flank)"
            })
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], RGBColor(120, 120, 120))
            });
        }
        c.draw_series(LineSeries::new(
            t.iter().copied().zip(tr.p.iter().copied()),
            UP.stroke_width(2),
        ))
        .map_err(err)?
        .label("p(t)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], UP.stroke_width(2)));
        c.configure_series_labels()
            .label_font((FAMILY, 12))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
        let (v0, v1) = range(tr.v.iter().copied());
        let (q0, q1) = range(tr.p.iter().copied());
        let mut c = ChartBuilder::on(&right)
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(q0..q1, v0..v1)
            .map_err(err)?;
        c.configure_mesh()
            .disable_mesh()
            .x_desc("p")
            .y_desc("p′ = dp/dt")
            .label_style((FAMILY, 13))
            .axis_desc_style((FAMILY, 15))
            .draw()
            .map_err(err)?;
        c.draw_series(LineSeries::new(
            tr.p.iter().copied().zip(tr.v.iter().copied()),
            UP.stroke_width(1),
        ))
        .map_err(err)?;
        Ok(())
    }
}
