//! The chart's data as polylines and marks: each sweep's solved points,
//! its impact classes thinned to symbols, points near a bifurcation, and
//! continued branches cut by stability.

use hypoid_core::{Branch, Direction, Event, Impact, Metric, Status, SweepPoint};

pub const CLASSES: [Impact; 3] = [Impact::None, Impact::Single, Impact::Double];

/// The mark drawn on points close to a bifurcation (fold, period
/// doubling): the branch may end nearby.
pub const BIFURCATION_GLYPH: char = '!';

/// (ω, value) of the points of one sweep close to a bifurcation.
pub fn near_bifurcation(points: &[SweepPoint], metric: Metric) -> Vec<(f64, f64)> {
    points
        .iter()
        .filter(|p| p.status == Status::Ok)
        .filter(|p| p.floquet.is_some_and(|f| f.near_bifurcation()))
        .map(|p| (p.omega, metric.of(&p.metrics)))
        .filter(|(_, y)| y.is_finite())
        .collect()
}

/// (ω, value) of the solved points of one sweep, in sweep order.
pub fn line(points: &[SweepPoint], metric: Metric) -> Vec<(f64, f64)> {
    points
        .iter()
        .filter(|p| p.status == Status::Ok)
        .map(|p| (p.omega, metric.of(&p.metrics)))
        .filter(|(_, y)| y.is_finite())
        .collect()
}

/// Points of one impact class, thinned so that symbols do not fill every
/// cell and hide the line; a point where the class changes is always kept.
/// The two sweeps are thinned out of phase, so that where they coincide the
/// symbols of both show.
pub fn class_points(
    points: &[SweepPoint],
    metric: Metric,
    class: Impact,
    (stride, n): (usize, usize),
) -> Vec<(f64, f64)> {
    let phase = |p: &SweepPoint| match p.direction {
        Direction::Up => 0,
        Direction::Down => stride / 2,
    };
    let mut out = Vec::new();
    let mut prev: Option<Impact> = None;
    for p in points {
        if p.status != Status::Ok {
            prev = None;
            continue;
        }
        let boundary = prev != Some(p.impact);
        prev = Some(p.impact);
        let grid_index = p.direction.grid_index(p.index, n).unwrap_or(0);
        let shown = boundary || grid_index % stride == phase(p);
        let y = metric.of(&p.metrics);
        if y.is_finite() && p.impact == class && shown {
            out.push((p.omega, y));
        }
    }
    out
}

/// Dashes of `dash` segments with gaps twice as long, as dots in one list:
/// each "on" segment sampled at 16 points, close enough that braille draws
/// them as a line (dots spill into the gaps' cells, hence the longer gaps).
pub fn dash_dots(pts: &[(f64, f64)], dash: usize) -> Vec<(f64, f64)> {
    const PER_SEGMENT: usize = 16;
    pts.windows(2)
        .enumerate()
        .filter(|(i, _)| i % (3 * dash) < dash)
        .flat_map(|(_, w)| {
            let (a, b) = (w[0], w[1]);
            (0..=PER_SEGMENT).map(move |k| {
                let f = k as f64 / PER_SEGMENT as f64;
                (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1))
            })
        })
        .collect()
}

/// The letter drawn at an event of a continued branch.
pub fn event_glyph(e: Event) -> char {
    match e {
        Event::Fold => 'F',
        Event::PeriodDoubling => 'D',
        Event::NeimarkSacker => 'N',
        Event::Grazing => 'G',
        Event::BranchPoint => 'B',
        Event::End => '|',
    }
}

/// A branch as polylines of one stability each (neighbours share their
/// boundary point, so the curve stays connected), stable first.
pub fn runs(b: &Branch, metric: Metric) -> Vec<(bool, Vec<(f64, f64)>)> {
    let mut out: Vec<(bool, Vec<(f64, f64)>)> = Vec::new();
    for p in &b.points {
        let xy = (p.mu, metric.of(&p.metrics));
        match out.last_mut() {
            Some((stable, run)) if *stable == p.stable() => run.push(xy),
            Some((_, run)) => {
                let last = *run.last().unwrap_or(&xy);
                out.push((p.stable(), vec![last, xy]));
            }
            None => out.push((p.stable(), vec![xy])),
        }
    }
    out
}

/// (ω, value) of a branch's events but its end, by kind.
pub fn events(b: &Branch, metric: Metric) -> Vec<(Event, (f64, f64))> {
    b.events
        .iter()
        .filter(|e| e.event != Event::End)
        .filter_map(|e| Some((e.event, (e.mu, metric.of(&b.points.get(e.index)?.metrics)))))
        .collect()
}
