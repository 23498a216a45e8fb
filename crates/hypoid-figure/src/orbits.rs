//! The orbit diagram's figure: the stroboscopic points p(kT) of every steady
//! state of both sweeps against ω (a line where period 1, a fork where 2, a
//! cloud in a chaotic band).

use super::axes;
use super::canvas::Painter;
use super::data::{Axes, Look, Series, Sketch};
use super::error::Painted;
use super::legend::{Entry, Ink, Key, Swatch};
use super::response::{DOWN, UP};
use super::style::Style;
use hypoid_core::Direction;
use plotters::coord::Shift;
use plotters::prelude::*;

pub struct Orbits {
    pub title: String,
    /// Each steady state: its sweep, its ω, its p(kT).
    pub dots: Vec<(Direction, f64, Vec<f64>)>,
}

const SWEEPS: [(Direction, RGBColor, &str, bool); 2] = [
    (Direction::Up, UP, "increasing ω", true),
    (Direction::Down, DOWN, "decreasing ω", false),
];

impl Orbits {
    fn of(&self, dir: Direction) -> Vec<(f64, f64)> {
        self.dots
            .iter()
            .filter(|d| d.0 == dir)
            .flat_map(|(_, w, ps)| ps.iter().map(move |p| (*w, *p)))
            .collect()
    }
}

impl Painter for Orbits {
    fn paint<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, style: &Style) -> Painted {
        let sweeps: Vec<Vec<(f64, f64)>> = SWEEPS.iter().map(|s| self.of(s.0)).collect();
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for &(w, p) in sweeps.iter().flatten() {
            (x0, x1, y0, y1) = (x0.min(w), x1.max(w), y0.min(p), y1.max(p));
        }
        if x0 >= x1 || y0 >= y1 {
            (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
        }
        let pad = 0.05 * (y1 - y0);
        let (x, y) = (x0..x1, y0 - pad..y1 + pad);
        let area = area.titled(&self.title, style.title())?;
        let entries: Vec<Entry> = SWEEPS
            .iter()
            .map(|&(_, c, label, filled)| Entry::new(Swatch::Dot(c, 3.0, filled), label))
            .collect();
        let key = Key::new(&area, &entries, style)?;
        let ink = |c: &axes::Chart<'_, DB>| Ink {
            dots: sweeps.iter().flatten().map(|&p| axes::px(c, p)).collect(),
            ..Ink::default()
        };
        let (plot_area, spot) = axes::layout(&area, &key, (x.clone(), y.clone()), style, ink)?;
        let mut chart = axes::build(&plot_area, x, y, style)?;
        axes::mesh(&mut chart, "ω", "p(kT) (units of b)", style)?;
        for (&(_, color, _, filled), pts) in SWEEPS.iter().zip(&sweeps) {
            let s = if filled {
                color.filled()
            } else {
                style.stroke(color, 1.0)
            };
            chart.draw_series(pts.iter().map(|&c| Circle::new(c, style.px(1.0), s)))?;
        }
        axes::legend(&area, &key, &spot, &chart, style)
    }

    fn sketch(&self) -> Sketch {
        let series = SWEEPS
            .iter()
            .map(|&(dir, c, label, filled)| {
                let name = if dir == Direction::Up { "up" } else { "down" };
                Series::xy(
                    name,
                    Some(label),
                    Look::Dots(c, 'o', filled),
                    ["omega", "p_kT"],
                    &self.of(dir),
                )
            })
            .collect();
        Sketch {
            title: None,
            cols: 1,
            axes: vec![Axes {
                title: self.title.clone(),
                x: "ω".into(),
                y: "p(kT) (units of b)".into(),
                series,
            }],
        }
    }
}
