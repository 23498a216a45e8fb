//! The frequency response as the paper draws it: the metric against ω, the
//! increasing sweep solid, the decreasing one dashed, every point marked by
//! its impact class, an unsettled one (a transient) by an open ring instead;
//! optionally the continued branches (stable solid,
//! unstable dotted) with their events lettered. Panels of one paper figure
//! share a grid; each panel's legend names everything it draws.

use super::axes;
use super::canvas::Painter;
use super::data::Sketch;
use super::error::Painted;
use super::legend::{Entry, Ink, Key, Swatch};
use super::letters;
use super::style::Style;
use hypoid_core::names::Named;
use hypoid_core::{Branch, Direction, DownStart, Event, Impact, Metric, Status, SweepPoint};
use plotters::coord::Shift;
use plotters::prelude::*;

/// The sweeps' colours: also what the tests look for in the SVG.
pub const UP: RGBColor = RGBColor(31, 119, 180);
pub const DOWN: RGBColor = RGBColor(214, 39, 40);
pub const BRANCH: RGBColor = RGBColor(60, 60, 60);
pub(super) const GREY: RGBColor = RGBColor(110, 110, 110);
/// The down sweep's dashes and the unstable branches' dots (on, off).
pub(super) const DASHED: (f64, f64) = (7.0, 5.0);
pub(super) const DOTTED: (f64, f64) = (2.0, 3.0);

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
    /// Where its down sweep started: the legend says so when chained.
    pub down_start: DownStart,
}

/// Panels in a grid of `cols` columns.
pub struct Response {
    pub panels: Vec<Panel>,
    pub cols: usize,
}

impl Painter for Response {
    fn paint<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, style: &Style) -> Painted {
        let cols = self.cols.clamp(1, self.panels.len().max(1));
        let rows = self.panels.len().div_ceil(cols);
        let cells = area.split_evenly((rows, cols));
        for (panel, cell) in self.panels.iter().zip(&cells) {
            panel.paint(cell, style)?;
        }
        Ok(())
    }

    fn sketch(&self) -> Sketch {
        let many = self.panels.len() > 1;
        let axes = self
            .panels
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let prefix = if many {
                    format!("{}-", (b'a' + (i % 26) as u8) as char)
                } else {
                    String::new()
                };
                p.data(&prefix)
            })
            .collect();
        Sketch {
            title: None,
            cols: self.cols,
            axes,
        }
    }
}

fn ok(p: &SweepPoint) -> bool {
    p.status == Status::Ok && p.metrics.f_rms.is_finite()
}

/// The open ring around an unsettled point, in pixels: wider than the
/// impact circles (2) so that it reads as a ring, not as the down sweep's
/// hollow single-sided mark.
pub(super) const UNSETTLED_RING: f64 = 4.5;

/// An unsettled point's metrics are a transient's: no impact class is drawn
/// for it, and no steady-state reading uses it.
fn settled(p: &SweepPoint) -> bool {
    p.kind.settled()
}

/// The classes marked, and how: single-sided circles, double-sided triangles.
const MARKED: [Impact; 2] = [Impact::Single, Impact::Double];

/// One sweep's markers of one class: the sweep, the class, where.
pub(super) type Marks = (Direction, Impact, Vec<(f64, f64)>);

/// Everything a panel draws, in axis coordinates.
pub(super) struct Drawn {
    pub(super) up: Vec<(f64, f64)>,
    pub(super) down: Vec<(f64, f64)>,
    pub(super) ltv: Vec<(f64, f64)>,
    /// Runs of one stability: stable or not, the run.
    pub(super) runs: Vec<(bool, Vec<(f64, f64)>)>,
    /// Markers: sweep, class, where.
    pub(super) marks: Vec<Marks>,
    /// The unsettled points of both sweeps: open rings.
    pub(super) unsettled: Vec<(f64, f64)>,
    pub(super) unmarked: bool,
    pub(super) events: Vec<(Event, (f64, f64))>,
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

    fn points(&self, dir: Direction) -> &[SweepPoint] {
        match dir {
            Direction::Up => &self.up,
            Direction::Down => &self.down,
        }
    }

    fn line(&self, pts: &[SweepPoint]) -> Vec<(f64, f64)> {
        let mut xy: Vec<(f64, f64)> = pts
            .iter()
            .filter(|p| ok(p))
            .map(|p| self.xy(p.omega, self.metric.of(&p.metrics)))
            .collect();
        xy.sort_by(|a, b| a.0.total_cmp(&b.0));
        xy
    }

    pub(super) fn drawn(&self) -> Drawn {
        let mut marks = Vec::new();
        for dir in [Direction::Up, Direction::Down] {
            for class in MARKED {
                let all: Vec<(f64, f64)> = self
                    .points(dir)
                    .iter()
                    .filter(|p| ok(p) && settled(p) && p.impact == class)
                    .map(|p| self.xy(p.omega, self.metric.of(&p.metrics)))
                    .collect();
                // at most about 60 markers a series, so that dense grids stay legible
                let every = all.len().div_ceil(60).max(1);
                marks.push((dir, class, all.into_iter().step_by(every).collect()));
            }
        }
        let mut events = Vec::new();
        for b in &self.branches {
            for e in &b.events {
                if let Some(p) = b.points.get(e.index)
                    && letters::letter(e.event).is_some()
                {
                    events.push((e.event, self.xy(e.mu, self.metric.of(&p.metrics))));
                }
            }
        }
        Drawn {
            up: self.line(&self.up),
            down: self.line(&self.down),
            ltv: self.line(&self.ltv),
            runs: self.branch_runs(),
            marks,
            unsettled: self
                .up
                .iter()
                .chain(&self.down)
                .filter(|p| ok(p) && !settled(p))
                .map(|p| self.xy(p.omega, self.metric.of(&p.metrics)))
                .collect(),
            unmarked: self
                .up
                .iter()
                .chain(&self.down)
                .any(|p| ok(p) && settled(p) && !MARKED.contains(&p.impact)),
            events,
        }
    }

    /// The branches cut into runs of one stability; neighbouring runs share
    /// their boundary point, so that each branch stays one curve.
    fn branch_runs(&self) -> Vec<(bool, Vec<(f64, f64)>)> {
        let mut runs: Vec<(bool, Vec<(f64, f64)>)> = Vec::new();
        for b in &self.branches {
            let mut last: Option<(bool, (f64, f64))> = None;
            for p in &b.points {
                let xy = self.xy(p.mu, self.metric.of(&p.metrics));
                match last {
                    Some((s, _)) if s == p.stable() => {
                        if let Some(r) = runs.last_mut() {
                            r.1.push(xy);
                        }
                    }
                    Some((_, prev)) => runs.push((p.stable(), vec![prev, xy])),
                    None => runs.push((p.stable(), vec![xy])),
                }
                last = Some((p.stable(), xy));
            }
        }
        runs
    }

    /// The legend: one entry for each kind of thing drawn.
    fn entries(&self, d: &Drawn) -> Vec<Entry> {
        let mut e = vec![Entry::new(Swatch::Line(UP, 2.0, None), "increasing ω")];
        // from rest is the default (README): said only when chained
        let down = match self.down_start {
            DownStart::Rest => "decreasing ω (dashed)",
            DownStart::UpEnd => "decreasing ω (dashed), from the up end",
        };
        e.push(Entry::new(Swatch::Line(DOWN, 2.0, Some(DASHED)), down));
        if !d.ltv.is_empty() {
            e.push(Entry::new(
                Swatch::Line(GREY, 1.0, Some((3.0, 3.0))),
                "LTV counterpart",
            ));
        }
        if d.runs.iter().any(|r| r.0) {
            e.push(Entry::new(Swatch::Line(BRANCH, 1.0, None), "stable branch"));
        }
        if d.runs.iter().any(|r| !r.0) {
            e.push(Entry::new(
                Swatch::Line(BRANCH, 1.0, Some(DOTTED)),
                "unstable branch (dotted)",
            ));
        }
        for class in MARKED {
            if d.marks.iter().any(|m| m.1 == class && !m.2.is_empty()) {
                let s = match class {
                    Impact::Double => Swatch::Triangle(BLACK, true),
                    _ => Swatch::Dot(BLACK, 3.0, true),
                };
                e.push(Entry::new(s, format!("{} impact", class.name())));
            }
        }
        if !d.unsettled.is_empty() {
            e.push(Entry::new(
                Swatch::Dot(BLACK, UNSETTLED_RING, false),
                "unsettled (transient)",
            ));
        }
        if d.unmarked {
            e.push(Entry::new(
                Swatch::Dot(WHITE, 1.0, true),
                "unmarked: no impact",
            ));
        }
        for ev in [
            Event::Fold,
            Event::PeriodDoubling,
            Event::NeimarkSacker,
            Event::Grazing,
            Event::BranchPoint,
        ] {
            if let (Some(l), true) = (letters::letter(ev), d.events.iter().any(|x| x.0 == ev)) {
                e.push(Entry::new(Swatch::Letter(l), letters::meaning(ev)));
            }
        }
        e
    }

    /// The y axis's name and the x axis's.
    pub(super) fn descs(&self) -> (String, &'static str) {
        let (x_desc, unit) = match (&self.units, self.metric.is_force()) {
            (None, _) => ("ω (excitation / natural frequency)", self.metric.unit()),
            (Some(_), true) => ("pinion speed [rpm]", "N"),
            (Some(_), false) => ("pinion speed [rpm]", "µm"),
        };
        (format!("{} [{}]", self.metric.label(), unit), x_desc)
    }

    fn paint<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, style: &Style) -> Painted {
        let d = self.drawn();
        let (x, y) = bounds(&d);
        let area = area.titled(&self.title, style.title())?;
        let entries = self.entries(&d);
        let key = Key::new(&area, &entries, style)?;
        let cell = letters::cell(&area, style)?;
        let lettered = |c: &axes::Chart<'_, DB>| {
            let at: Vec<_> = d
                .events
                .iter()
                .filter_map(|(e, p)| Some((letters::letter(*e)?, axes::px(c, *p))))
                .collect();
            letters::place(&at, cell)
        };
        let ink = |c: &axes::Chart<'_, DB>| {
            let line = |pts: &[(f64, f64)]| pts.iter().map(|&p| axes::px(c, p)).collect();
            let curves = [&d.up, &d.down, &d.ltv].into_iter();
            Ink {
                lines: curves
                    .chain(d.runs.iter().map(|r| &r.1))
                    .map(|l| line(l))
                    .collect(),
                dots: d
                    .marks
                    .iter()
                    .flat_map(|m| m.2.iter())
                    .chain(&d.unsettled)
                    .map(|&p| axes::px(c, p))
                    .collect(),
                boxes: lettered(c).iter().map(|p| p.cell).collect(),
            }
        };
        let (plot_area, spot) = axes::layout(&area, &key, (x.clone(), y.clone()), style, ink)?;
        let mut chart = axes::build(&plot_area, x, y, style)?;
        let (y_desc, x_desc) = self.descs();
        axes::mesh(&mut chart, x_desc, &y_desc, style)?;
        for (stable, run) in &d.runs {
            let s = style.stroke(BRANCH, 1.0);
            if *stable {
                chart.draw_series(LineSeries::new(run.clone(), s))?;
            } else {
                let (on, off) = (style.px(DOTTED.0) as u32, style.px(DOTTED.1) as u32);
                chart.draw_series(DashedLineSeries::new(run.clone(), on, off, s))?;
            }
        }
        if !d.ltv.is_empty() {
            let (on, off) = (style.px(3.0) as u32, style.px(3.0) as u32);
            let s = style.stroke(GREY, 1.0);
            chart.draw_series(DashedLineSeries::new(d.ltv.clone(), on, off, s))?;
        }
        chart.draw_series(LineSeries::new(d.up.clone(), style.stroke(UP, 2.0)))?;
        let (on, off) = (style.px(DASHED.0) as u32, style.px(DASHED.1) as u32);
        chart.draw_series(DashedLineSeries::new(
            d.down.clone(),
            on,
            off,
            style.stroke(DOWN, 2.0),
        ))?;
        for (dir, class, at) in &d.marks {
            let (color, filled) = match dir {
                Direction::Up => (UP, true),
                Direction::Down => (DOWN, false),
            };
            let s = if filled {
                color.filled()
            } else {
                style.stroke(color, 1.0)
            };
            chart.draw_series(at.iter().map(|&c| marker(*class, c, s, style)))?;
        }
        let ring = style.stroke(BLACK, 1.0);
        chart.draw_series(
            d.unsettled
                .iter()
                .map(|&c| Circle::new(c, style.px(UNSETTLED_RING), ring)),
        )?;
        letters::draw(&area, &lettered(&chart), style)?;
        axes::legend(&area, &key, &spot, &chart, style)
    }
}

/// The axes' ranges: every curve in view, y from 0 (or below, if a metric is).
fn bounds(d: &Drawn) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
    let all = || d.up.iter().chain(&d.down).chain(&d.ltv);
    let (mut x0, mut x1, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
    for &(x, y) in all() {
        (x0, x1, y1) = (x0.min(x), x1.max(x), y1.max(y));
    }
    let y0 = all().map(|p| p.1).fold(0.0f64, f64::min);
    if x0.partial_cmp(&x1) != Some(std::cmp::Ordering::Less) {
        (x0, x1) = (0.0, 1.0);
    }
    let y1 = if y1 > y0 {
        y1 + 0.08 * (y1 - y0)
    } else {
        y0 + 1.0
    };
    (x0..x1, y0..y1)
}

/// Single-sided impacts are circles, double-sided triangles.
fn marker<'a, DB: DrawingBackend>(
    class: Impact,
    c: (f64, f64),
    s: ShapeStyle,
    style: &Style,
) -> DynElement<'a, DB, (f64, f64)> {
    match class {
        Impact::Double => TriangleMarker::new(c, style.px(5.0), s).into_dyn(),
        _ => Circle::new(c, style.px(2.0), s).into_dyn(),
    }
}
