//! The orbit diagram's figure: the stroboscopic points p(kT) of every steady
//! state of both sweeps against ω (a line where period 1, a fork where 2, a
//! cloud in a chaotic band).

use super::canvas::{FAMILY, Painter, err};
use super::response::{DOWN, UP};
use hypoid_core::Direction;
use plotters::coord::Shift;
use plotters::prelude::*;

pub struct Orbits {
    pub title: String,
    /// Each steady state: its sweep, its ω, its p(kT).
    pub dots: Vec<(Direction, f64, Vec<f64>)>,
}

impl Painter for Orbits {
    fn paint<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let all = || {
            self.dots
                .iter()
                .flat_map(|(_, w, ps)| ps.iter().map(move |p| (*w, *p)))
        };
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for (w, p) in all() {
            (x0, x1, y0, y1) = (x0.min(w), x1.max(w), y0.min(p), y1.max(p));
        }
        if x0 >= x1 || y0 >= y1 {
            (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
        }
        let pad = 0.05 * (y1 - y0);
        let mut chart = ChartBuilder::on(area)
            .caption(&self.title, (FAMILY, 17))
            .margin(12)
            .x_label_area_size(42)
            .y_label_area_size(58)
            .build_cartesian_2d(x0..x1, y0 - pad..y1 + pad)
            .map_err(err)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("ω")
            .y_desc("p(kT) (units of b)")
            .x_label_formatter(&|v| super::canvas::tick(*v))
            .y_label_formatter(&|v| super::canvas::tick(*v))
            .label_style((FAMILY, 13))
            .axis_desc_style((FAMILY, 15))
            .draw()
            .map_err(err)?;
        for (dir, color, label) in [
            (Direction::Up, UP, "increasing ω"),
            (Direction::Down, DOWN, "decreasing ω"),
        ] {
            let pts: Vec<(f64, f64)> = self
                .dots
                .iter()
                .filter(|d| d.0 == dir)
                .flat_map(|(_, w, ps)| ps.iter().map(move |p| (*w, *p)))
                .collect();
            let style = if dir == Direction::Up {
                color.filled()
            } else {
                color.stroke_width(1)
            };
            chart
                .draw_series(pts.iter().map(|&c| Circle::new(c, 1, style)))
                .map_err(err)?
                .label(label)
                .legend(move |(x, y)| Circle::new((x + 10, y), 3, style));
        }
        chart
            .configure_series_labels()
            .label_font((FAMILY, 12))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
        Ok(())
    }
}
