//! The order waterfall of one sweep: speed across, order of the mesh
//! frequency up, each line of each point's spectrum a cell coloured by its
//! level in dB below the figure's largest line, the colour bar beside.
//!
//! A cell is one ω step wide and as tall as its point's order resolution
//! (1/m for period m, 1/32 for a 32-period window) up to [`Waterfall::cap`]:
//! a period-1 ridge is a thin line, half orders are lines between them, and
//! a chaotic point's every-1/32 lines join into a floor. A solved point's
//! column is painted the scale's bottom colour first, so "no line" and
//! "below the range" read alike (both are nothing above the floor) and the
//! lines stand out as light on dark; a failed point's column stays white,
//! a gap.

use super::axes;
use super::canvas::Painter;
use super::colour_scale::{ColourBar, ColourScale};
use super::data::Sketch;
use super::error::Painted;
use super::style::Style;
use hypoid_core::spectrum::Signal;
use hypoid_core::units::Scales;
use hypoid_core::waterfall::OrderLine;
use hypoid_core::{Grid, Metric, short};
use plotters::coord::Shift;
use plotters::prelude::*;

/// The levels the colours span, in dB below the largest line.
pub const FLOOR_DB: f64 = -80.0;
/// The colour bar's ticks, in dB.
const TICKS: [f64; 5] = [-80.0, -60.0, -40.0, -20.0, 0.0];
/// The width of the colour bar beside the axes, in figure pixels.
pub const KEY: u32 = 120;
/// The y axis's name.
pub(super) const Y_DESC: &str = "order of the mesh frequency";

pub struct Waterfall {
    pub title: String,
    pub signal: Signal,
    /// Pinion rpm across and the max in N or µm, where given.
    pub units: Option<Scales>,
    /// The sweep's grid: a column each ω.
    pub grid: Grid,
    /// The top order.
    pub top: f64,
    /// One sweep's lines, a point's together (as the core gives them).
    pub lines: Vec<OrderLine>,
}

/// One painted line: where, how loud, which colour.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    pub omega: f64,
    pub order: f64,
    pub amplitude: f64,
    /// 20·log10(amplitude / the largest line's).
    pub db: f64,
    /// Its x span (ω or rpm) and its order span.
    pub x: (f64, f64),
    pub y: (f64, f64),
    pub colour: RGBColor,
}

impl Waterfall {
    pub fn scale() -> ColourScale {
        ColourScale {
            lo: FLOOR_DB,
            hi: 0.0,
        }
    }

    /// The tallest a cell is, in orders: at most a quarter order, and at
    /// most a 40th of the axis, so that a period-1 ridge stays a line.
    pub fn cap(&self) -> f64 {
        (self.top / 40.0).min(0.25)
    }

    /// The largest line's amplitude (0 dB); `None` if no line is above 0.
    pub fn max(&self) -> Option<f64> {
        let m = self
            .lines
            .iter()
            .map(|l| l.amplitude)
            .filter(|a| a.is_finite())
            .fold(0.0, f64::max);
        (m > 0.0).then_some(m)
    }

    /// ω on the x axis: itself, or pinion rpm.
    pub(super) fn x_of(&self, omega: f64) -> f64 {
        self.units.as_ref().map_or(omega, |u| u.pinion_rpm(omega))
    }

    /// The x span of the column at ω: one grid step wide.
    fn column(&self, omega: f64) -> (f64, f64) {
        let h = self.grid.step / 2.0;
        (self.x_of(omega - h), self.x_of(omega + h))
    }

    /// Each point's lines (consecutive lines of one ω).
    fn points(&self) -> impl Iterator<Item = &[OrderLine]> {
        self.lines.chunk_by(|a, b| a.omega == b.omega)
    }

    /// The x spans of the solved points' columns.
    pub fn columns(&self) -> Vec<(f64, f64)> {
        self.points().map(|p| self.column(p[0].omega)).collect()
    }

    /// Every line above the floor as a cell, quietest first (so that a
    /// loud line is never painted over).
    pub fn cells(&self) -> Vec<Cell> {
        let (Some(max), scale) = (self.max(), Self::scale()) else {
            return Vec::new();
        };
        let mut out = Vec::new();
        for p in self.points() {
            // the spectrum's bins are k × its resolution: the first is it
            let res = p[0].order;
            let half = res.min(self.cap()) / 2.0;
            let x = self.column(p[0].omega);
            for l in p {
                let db = 20.0 * (l.amplitude / max).log10();
                // (NaN, from a NaN amplitude, is under the floor too)
                if db.is_nan() || db <= FLOOR_DB {
                    continue;
                }
                out.push(Cell {
                    omega: l.omega,
                    order: l.order,
                    amplitude: l.amplitude,
                    db,
                    x,
                    y: ((l.order - half).max(0.0), (l.order + half).min(self.top)),
                    colour: scale.colour(db),
                });
            }
        }
        out.sort_by(|a, b| a.db.total_cmp(&b.db));
        out
    }

    pub(super) fn x_desc(&self) -> &'static str {
        if self.units.is_some() {
            "pinion speed [rpm]"
        } else {
            "ω (excitation / natural frequency)"
        }
    }

    /// What 0 dB is: the largest line, with its unit.
    pub fn reference(&self) -> Option<String> {
        let max = self.max()?;
        let (v, unit) = match (&self.units, self.signal) {
            (None, Signal::Force) => (max, Metric::FRms.unit()),
            (None, Signal::Displacement) => (max, Metric::PRms.unit()),
            (Some(u), Signal::Force) => (u.newtons(max), "N"),
            (Some(u), Signal::Displacement) => (u.micrometres(max), "µm"),
        };
        Some(format!("{} {unit}", sig(v)))
    }

    /// The colour bar's name: dB, and what 0 dB is.
    pub(super) fn bar_name(&self) -> String {
        match self.reference() {
            Some(r) => format!("dB re max ({r})"),
            None => "dB re max".into(),
        }
    }

    fn x_range(&self) -> std::ops::Range<f64> {
        let (g, h) = (self.grid, self.grid.step / 2.0);
        self.x_of(g.from - h)..self.x_of(g.to + h)
    }
}

/// Four significant digits.
fn sig(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return short(v);
    }
    let digits = (3 - v.abs().log10().floor() as i32).max(0) as usize;
    format!("{v:.digits$}")
}

fn db_label(v: f64) -> String {
    format!("{v:.0}")
}

impl Painter for Waterfall {
    fn paint<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, style: &Style) -> Painted {
        let area = area.titled(&self.title, style.title())?;
        let (w, _) = area.dim_in_pixel();
        let (plot, key) =
            area.split_horizontally(w.saturating_sub(style.em(f64::from(KEY)) as u32));
        let mut chart = axes::build(&plot, self.x_range(), 0.0..self.top, style)?;
        let floor = Self::scale().floor();
        let top = self.top;
        chart.draw_series(
            self.columns()
                .into_iter()
                .map(|(a, b)| Rectangle::new([(a, 0.0), (b, top)], floor.filled())),
        )?;
        chart.draw_series(
            self.cells()
                .into_iter()
                .map(|c| Rectangle::new([(c.x.0, c.y.0), (c.x.1, c.y.1)], c.colour.filled())),
        )?;
        // the axes over the cells, so that the columns do not hide them
        axes::mesh(&mut chart, self.x_desc(), Y_DESC, style)?;
        let bar = ColourBar {
            scale: Self::scale(),
            ticks: &TICKS,
            tick_label: &db_label,
            name: &self.bar_name(),
        };
        bar.draw(&key, axes::plot_rect(&chart), style)
    }

    fn sketch(&self) -> Sketch {
        super::waterfall_data::sketch(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hypoid_core::{Direction, Kind};

    /// A point's lines: amplitudes at orders k/m, k = 1, 2, ….
    fn point(omega: f64, period: Option<u32>, m: u32, amps: &[f64]) -> Vec<OrderLine> {
        amps.iter()
            .enumerate()
            .map(|(k, &amplitude)| OrderLine {
                omega,
                direction: Direction::Up,
                order: (k + 1) as f64 / f64::from(m),
                amplitude,
                period,
                kind: if period.is_some() {
                    Kind::Periodic
                } else {
                    Kind::Chaotic
                },
            })
            .collect()
    }

    fn figure(lines: Vec<OrderLine>, to: f64) -> Waterfall {
        Waterfall {
            title: String::new(),
            signal: Signal::Force,
            units: None,
            grid: Grid {
                from: 1.0,
                to,
                step: 0.01,
            },
            top: 6.0,
            lines,
        }
    }

    fn close(a: (f64, f64), b: (f64, f64)) -> bool {
        (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12
    }

    #[test]
    fn a_period_one_ridge_is_a_thin_line_and_its_harmonics_fall_by_their_decibels() {
        // 2, 0.02 (−40 dB), 2e-5 (−100 dB: under the floor, no cell)
        let w = figure(point(1.0, Some(1), 1, &[2.0, 0.02, 2e-5]), 1.0);
        let cells = w.cells();
        assert_eq!(cells.len(), 2, "{cells:?}");
        let (quiet, loud) = (cells[0], cells[1]);
        assert_eq!((loud.order, quiet.order), (1.0, 2.0));
        assert!(loud.db.abs() < 1e-12 && (quiet.db + 40.0).abs() < 1e-12);
        // the cap: 6 orders / 40, a line 0.15 order tall, one step wide
        assert!(close(loud.y, (0.925, 1.075)), "{:?}", loud.y);
        assert!(close(loud.x, (0.995, 1.005)), "{:?}", loud.x);
        // viridis's top, and its middle at −40 of −80 … 0 dB
        assert_eq!(loud.colour, RGBColor(0xfd, 0xe7, 0x25));
        assert_eq!(quiet.colour, RGBColor(0x21, 0x90, 0x8c));
    }

    #[test]
    fn half_orders_are_lines_of_their_own_and_a_chaotic_window_fills_its_column() {
        let mut lines = point(1.0, Some(2), 2, &[0.5, 1.0, 0.1, 0.2]);
        lines.extend(point(1.01, None, 32, &[0.01; 6 * 32]));
        let w = figure(lines, 1.01);
        let cells = w.cells();
        let at = |omega: f64| -> Vec<Cell> {
            let mut c: Vec<Cell> = cells.iter().copied().filter(|c| c.omega == omega).collect();
            c.sort_by(|a, b| a.order.total_cmp(&b.order));
            c
        };
        let two = at(1.0);
        let orders: Vec<f64> = two.iter().map(|c| c.order).collect();
        assert_eq!(orders, [0.5, 1.0, 1.5, 2.0]);
        // 0.5 is half of 1: 20·log10(1/2) dB
        assert!((two[0].db - 20.0 * 0.5f64.log10()).abs() < 1e-12);
        // the half-order spacing is over the cap: separate lines
        assert!(two.windows(2).all(|p| p[0].y.1 < p[1].y.0), "{two:?}");
        // 1/32 under the cap: every cell 1/32 tall, each meeting the next
        let floor = at(1.01);
        assert_eq!(floor.len(), 6 * 32);
        assert!(
            floor
                .windows(2)
                .all(|p| (p[0].y.1 - p[1].y.0).abs() < 1e-12)
        );
        assert!(
            close(floor[0].y, (0.5 / 32.0, 1.5 / 32.0)),
            "{:?}",
            floor[0].y
        );
        // the top order's cell stops at the axis's top
        assert_eq!(floor.last().unwrap().y.1, 6.0);
        // painted quietest first: the loud line is on top
        assert!(cells.windows(2).all(|p| p[0].db <= p[1].db));
    }

    #[test]
    fn a_failed_point_leaves_its_column_blank() {
        let mut lines = point(1.0, Some(1), 1, &[1.0]);
        lines.extend(point(1.02, Some(1), 1, &[1.0]));
        let w = figure(lines, 1.02);
        let cols = w.columns();
        assert_eq!(cols.len(), 2);
        assert!(
            cols.iter().all(|&(a, b)| !(a < 1.01 && 1.01 < b)),
            "{cols:?}"
        );
    }

    #[test]
    fn in_si_the_columns_are_in_pinion_rpm_and_0_db_is_named_in_newtons() {
        // ωn = 2π·1100 rad/s, 11 teeth: mesh 1100 Hz at ω = 1, 6000 rpm
        let units = Scales {
            omega_n: 2.0 * std::f64::consts::PI * 1100.0,
            force: 15_000.0,
            length: 50e-6,
            teeth: 11,
        };
        let w = Waterfall {
            units: Some(units),
            ..figure(point(1.0, Some(1), 1, &[0.5]), 1.0)
        };
        let c = w.cells()[0];
        assert!(close(c.x, (0.995 * 6000.0, 1.005 * 6000.0)), "{:?}", c.x);
        assert_eq!(w.reference().as_deref(), Some("7500 N"));
        let p = Waterfall {
            signal: Signal::Displacement,
            ..w
        };
        // 0.5 b = 25 µm
        assert_eq!(p.reference().as_deref(), Some("25.00 µm"));
    }

    #[test]
    fn nothing_solved_paints_nothing() {
        let w = figure(point(1.0, Some(1), 1, &[0.0, 0.0]), 1.0);
        assert_eq!(w.max(), None);
        assert!(w.cells().is_empty());
        assert_eq!(w.reference(), None);
    }
}
