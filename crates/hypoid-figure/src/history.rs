//! A steady state's figure: the time history p(t) between the contact
//! surfaces ±d, beside its phase portrait (p, p').

use super::axes;
use super::canvas::Painter;
use super::data::{Axes, Look, Series, Sketch};
use super::error::Painted;
use super::legend::{Entry, Ink, Key, Swatch};
use super::response::UP;
use super::style::Style;
use hypoid_core::Trace;
use plotters::coord::Shift;
use plotters::prelude::*;

pub struct History {
    pub title: String,
    pub trace: Trace,
}

const SURFACE: RGBColor = RGBColor(120, 120, 120);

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

fn surface_label(s: f64) -> &'static str {
    if s > 0.0 {
        "+d (drive flank)"
    } else {
        "−d (coast flank)"
    }
}

impl History {
    /// t / T from the trace's start, and p.
    fn history(&self) -> Vec<(f64, f64)> {
        let tr = &self.trace;
        let period = 2.0 * std::f64::consts::PI / tr.omega;
        let t0 = tr.t.first().copied().unwrap_or(0.0);
        tr.t.iter()
            .map(|t| (t - t0) / period)
            .zip(tr.p.iter().copied())
            .collect()
    }

    /// The p range shown: the surfaces in view, and always the drive flank's +d.
    fn p_range(&self) -> (f64, f64) {
        let tr = &self.trace;
        let (mut p0, mut p1) = range(tr.p.iter().copied());
        for s in tr.surfaces() {
            if s >= p0 - 0.5 * (p1 - p0) && s <= p1 + 0.5 * (p1 - p0) {
                (p0, p1) = (p0.min(s - 0.05), p1.max(s + 0.05));
            }
        }
        (p0, p1)
    }

    fn surfaces(&self) -> Vec<f64> {
        let (p0, p1) = self.p_range();
        self.trace
            .surfaces()
            .filter(|s| (p0..=p1).contains(s))
            .collect()
    }
}

impl Painter for History {
    fn paint<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, style: &Style) -> Painted {
        let tr = &self.trace;
        let area = area.titled(&self.title, style.title())?;
        let (w, _) = area.dim_in_pixel();
        let (left, right) = area.split_horizontally(w * 3 / 5);
        let hist = self.history();
        let t1 = hist.last().map_or(1.0, |p| p.0).max(1e-9);
        let (p0, p1) = self.p_range();
        let surfaces = self.surfaces();
        let dash = Some((5.0, 4.0));
        let mut entries: Vec<Entry> = surfaces
            .iter()
            .map(|&s| Entry::new(Swatch::Line(SURFACE, 1.0, dash), surface_label(s)))
            .collect();
        entries.push(Entry::new(Swatch::Line(UP, 2.0, None), "p(t)"));
        let key = Key::new(&left, &entries, style)?;
        let ink = |c: &axes::Chart<'_, DB>| Ink {
            lines: std::iter::once(hist.iter().map(|&p| axes::px(c, p)).collect())
                .chain(
                    surfaces
                        .iter()
                        .map(|&s| vec![axes::px(c, (0.0, s)), axes::px(c, (t1, s))]),
                )
                .collect(),
            ..Ink::default()
        };
        let (plot_area, spot) = axes::layout(&left, &key, (0.0..t1, p0..p1), style, ink)?;
        let mut c = axes::build(&plot_area, 0.0..t1, p0..p1, style)?;
        axes::mesh(&mut c, "t / T", "p (units of b)", style)?;
        for &s in &surfaces {
            let (on, off) = (style.px(5.0) as u32, style.px(4.0) as u32);
            c.draw_series(DashedLineSeries::new(
                vec![(0.0, s), (t1, s)],
                on,
                off,
                style.stroke(SURFACE, 1.0),
            ))?;
        }
        c.draw_series(LineSeries::new(hist.clone(), style.stroke(UP, 2.0)))?;
        axes::legend(&left, &key, &spot, &c, style)?;
        let (v0, v1) = range(tr.v.iter().copied());
        let (q0, q1) = range(tr.p.iter().copied());
        let mut c = axes::build(&right, q0..q1, v0..v1, style)?;
        axes::mesh(&mut c, "p", "p′ = dp/dt", style)?;
        c.draw_series(LineSeries::new(
            tr.p.iter().copied().zip(tr.v.iter().copied()),
            style.stroke(UP, 1.0),
        ))?;
        Ok(())
    }

    fn sketch(&self) -> Sketch {
        let tr = &self.trace;
        let t1 = self.history().last().map_or(1.0, |p| p.0);
        let mut series: Vec<Series> = self
            .surfaces()
            .iter()
            .map(|&s| {
                let name = if s > 0.0 {
                    "surface-drive"
                } else {
                    "surface-coast"
                };
                let look = Look::Line(SURFACE, 1.0, Some((5.0, 4.0)));
                Series::xy(
                    name,
                    Some(surface_label(s)),
                    look,
                    ["t_over_T", "p"],
                    &[(0.0, s), (t1, s)],
                )
            })
            .collect();
        series.push(Series::xy(
            "history",
            Some("p(t)"),
            Look::Line(UP, 2.0, None),
            ["t_over_T", "p"],
            &self.history(),
        ));
        let phase: Vec<(f64, f64)> = tr.p.iter().copied().zip(tr.v.iter().copied()).collect();
        Sketch {
            title: Some(self.title.clone()),
            cols: 2,
            axes: vec![
                Axes {
                    title: "time history".into(),
                    x: "t / T".into(),
                    y: "p (units of b)".into(),
                    series,
                },
                Axes {
                    title: "phase portrait".into(),
                    x: "p".into(),
                    y: "p′ = dp/dt".into(),
                    series: vec![Series::xy(
                        "phase",
                        None,
                        Look::Line(UP, 1.0, None),
                        ["p", "v"],
                        &phase,
                    )],
                },
            ],
        }
    }
}
