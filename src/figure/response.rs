//! The frequency response as the paper draws it: the metric against ω, the
//! increasing sweep solid, the decreasing one dashed, every point marked by
//! its impact class; optionally the continued branches (stable solid,
//! unstable dotted) with their events. Panels of one paper figure share a
//! grid.

use super::canvas::{FAMILY, Painter, err};
use hypoid_core::names::Named;
use hypoid_core::{Branch, Direction, Event, Impact, Metric, Status, SweepPoint};
use plotters::coord::Shift;
use plotters::prelude::*;

/// The sweeps' colours: also what the tests look for in the SVG.
pub const UP: RGBColor = RGBColor(31, 119, 180);
pub const DOWN: RGBColor = RGBColor(214, 39, 40);
const BRANCH: RGBColor = RGBColor(60, 60, 60);

/// One panel: a case's two sweeps and, if asked, its branches.
#[derive(Clone)]
pub struct Panel {
    pub title: String,
    pub up: Vec<SweepPoint>,
    pub down: Vec<SweepPoint>,
    pub branches: Vec<Branch>,
    pub metric: Metric,
    /// The linear time-varying counterpart's sweep, where it is drawn beside
    /// the case (Fig. 12); empty otherwise.
    pub ltv: Vec<SweepPoint>,
    /// With a gear section: axes in pinion rpm and N (or µm).
    pub units: Option<hypoid_core::units::Scales>,
}

/// Panels in a grid of `cols` columns.
pub struct Response {
    pub panels: Vec<Panel>,
    pub cols: usize,
}

impl Painter for Response {
    fn paint<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let cols = self.cols.clamp(1, self.panels.len().max(1));
        let rows = self.panels.len().div_ceil(cols);
        let cells = area.split_evenly((rows, cols));
        for (panel, cell) in self.panels.iter().zip(&cells) {
            panel.paint(cell)?;
        }
        Ok(())
    }
}

fn ok(p: &SweepPoint) -> bool {
    p.status == Status::Ok && p.metrics.f_rms.is_finite()
}

impl Panel {
    /// A point (ω, value) on the axes: in SI where the panel has units.
    fn xy(&self, omega: f64, v: f64) -> (f64, f64) {
        match &self.units {
            None => (omega, v),
            Some(u) => {
                let y = if self.metric.is_force() {
                    u.newtons(v)
                } else {
                    u.micrometres(v)
                };
                (u.pinion_rpm(omega), y)
            }
        }
    }

    fn series(&self, dir: Direction) -> Vec<(f64, f64)> {
        let pts = match dir {
            Direction::Up => &self.up,
            Direction::Down => &self.down,
        };
        let mut xy: Vec<(f64, f64)> = pts
            .iter()
            .filter(|p| ok(p))
            .map(|p| self.xy(p.omega, self.metric.of(&p.metrics)))
            .collect();
        xy.sort_by(|a, b| a.0.total_cmp(&b.0));
        xy
    }

    fn paint<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let (up, down) = (self.series(Direction::Up), self.series(Direction::Down));
        let ltv: Vec<(f64, f64)> = self
            .ltv
            .iter()
            .filter(|p| ok(p))
            .map(|p| self.xy(p.omega, self.metric.of(&p.metrics)))
            .collect();
        let all = up.iter().chain(&down).chain(&ltv);
        let (mut x0, mut x1, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
        for &(x, y) in all {
            (x0, x1, y1) = (x0.min(x), x1.max(x), y1.max(y));
        }
        let y0 = up
            .iter()
            .chain(&down)
            .chain(&ltv)
            .map(|p| p.1)
            .fold(0.0f64, f64::min);
        if x0.partial_cmp(&x1) != Some(std::cmp::Ordering::Less) {
            (x0, x1) = (0.0, 1.0);
        }
        let y1 = if y1 > y0 { y1 * 1.08 } else { y0 + 1.0 };
        let mut chart = ChartBuilder::on(area)
            .caption(&self.title, (FAMILY, 17))
            .margin(12)
            .x_label_area_size(42)
            .y_label_area_size(58)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        let (x_desc, unit) = match (&self.units, self.metric.is_force()) {
            (None, _) => ("ω (excitation / natural frequency)", self.metric.unit()),
            (Some(_), true) => ("pinion speed [rpm]", "N"),
            (Some(_), false) => ("pinion speed [rpm]", "µm"),
        };
        let y_desc = format!("{} [{}]", self.metric.label(), unit);
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(x_desc)
            .x_label_formatter(&|v| super::canvas::tick(*v))
            .y_label_formatter(&|v| super::canvas::tick(*v))
            .y_desc(y_desc)
            .label_style((FAMILY, 13))
            .axis_desc_style((FAMILY, 15))
            .draw()
            .map_err(err)?;
        for (stable, run) in self.branch_runs() {
            let style = BRANCH.stroke_width(1);
            if stable {
                chart
                    .draw_series(LineSeries::new(run, style))
                    .map_err(err)?;
            } else {
                chart
                    .draw_series(DashedLineSeries::new(run, 2, 3, style))
                    .map_err(err)?;
            }
        }
        if !ltv.is_empty() {
            let grey = RGBColor(110, 110, 110);
            chart
                .draw_series(DashedLineSeries::new(ltv, 3, 3, grey.stroke_width(1)))
                .map_err(err)?
                .label("LTV counterpart")
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 6, y)], grey));
        }
        chart
            .draw_series(LineSeries::new(up.clone(), UP.stroke_width(2)))
            .map_err(err)?
            .label("increasing ω")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], UP.stroke_width(2)));
        chart
            .draw_series(DashedLineSeries::new(
                down.clone(),
                7,
                5,
                DOWN.stroke_width(2),
            ))
            .map_err(err)?
            .label("decreasing ω (dashed)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 10, y)], DOWN.stroke_width(2)));
        for (dir, color) in [(Direction::Up, UP), (Direction::Down, DOWN)] {
            let pts = match dir {
                Direction::Up => &self.up,
                Direction::Down => &self.down,
            };
            for class in [Impact::Single, Impact::Double] {
                let all: Vec<(f64, f64)> = pts
                    .iter()
                    .filter(|p| ok(p) && p.impact == class)
                    .map(|p| self.xy(p.omega, self.metric.of(&p.metrics)))
                    .collect();
                // at most about 60 markers a series, so that dense grids stay legible
                let every = all.len().div_ceil(60).max(1);
                let at: Vec<(f64, f64)> = all.into_iter().step_by(every).collect();
                let filled = dir == Direction::Up;
                let style = if filled {
                    color.filled()
                } else {
                    color.stroke_width(1)
                };
                let series = chart
                    .draw_series(at.iter().map(|&c| marker(class, c, style)))
                    .map_err(err)?;
                if dir == Direction::Up {
                    series
                        .label(format!("{} impact", class.name()))
                        .legend(move |(x, y)| marker_at(class, (x + 12, y), BLACK.filled()));
                }
            }
        }
        // the unmarked class, named in the legend
        chart
            .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
            .map_err(err)?
            .label("unmarked: no impact")
            .legend(|(x, y)| Circle::new((x + 12, y), 0, WHITE.filled()));
        let mut events = Vec::new();
        for b in &self.branches {
            for e in &b.events {
                if let Some(p) = b.points.get(e.index) {
                    events.push((e.event, self.xy(e.mu, self.metric.of(&p.metrics))));
                }
            }
        }
        chart
            .draw_series(events.iter().map(|(k, c)| {
                Text::new(event_letter(*k), *c, (FAMILY, 14).into_font().color(&BLACK))
            }))
            .map_err(err)?;
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font((FAMILY, 12))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(err)?;
        Ok(())
    }
}

/// The paper's event letters: F fold, D period doubling, G grazing.
fn event_letter(e: Event) -> &'static str {
    match e {
        Event::Fold => "F",
        Event::PeriodDoubling => "D",
        Event::Grazing => "G",
        _ => "·",
    }
}

/// Single-sided impacts are circles, double-sided triangles.
fn marker<'a, DB: DrawingBackend>(
    class: Impact,
    c: (f64, f64),
    style: ShapeStyle,
) -> DynElement<'a, DB, (f64, f64)> {
    match class {
        Impact::Double => TriangleMarker::new(c, 5, style).into_dyn(),
        _ => Circle::new(c, 2, style).into_dyn(),
    }
}

fn marker_at<'a, DB: DrawingBackend>(
    class: Impact,
    c: (i32, i32),
    style: ShapeStyle,
) -> DynElement<'a, DB, (i32, i32)> {
    match class {
        Impact::Double => TriangleMarker::new(c, 5, style).into_dyn(),
        _ => Circle::new(c, 3, style).into_dyn(),
    }
}

impl Panel {
    /// The branches cut into runs of one stability.
    fn branch_runs(&self) -> Vec<(bool, Vec<(f64, f64)>)> {
        let mut runs: Vec<(bool, Vec<(f64, f64)>)> = Vec::new();
        for b in &self.branches {
            let mut last: Option<bool> = None;
            for p in &b.points {
                let xy = self.xy(p.mu, self.metric.of(&p.metrics));
                match runs.last_mut() {
                    Some((s, r)) if last == Some(p.stable()) && *s == p.stable() => r.push(xy),
                    _ => runs.push((p.stable(), vec![xy])),
                }
                last = Some(p.stable());
            }
        }
        runs
    }
}
