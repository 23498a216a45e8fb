//! The chart's data as polylines and marks: each sweep's solved points,
//! its impact classes thinned to symbols, its unsettled points (hollow),
//! points near a bifurcation, and continued branches cut by stability.

use super::super::theme::Stroke;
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

/// The hollow mark of a point that did not settle within its budget: a
/// dotted ring, one cell, apart from the impact symbols (`○` is the down
/// sweep's single-sided impact); its metrics are a transient's.
pub const UNSETTLED_GLYPH: char = '◌';

/// (ω, value) of the solved points of one sweep that are unsettled.
pub fn unsettled(points: &[SweepPoint], metric: Metric) -> Vec<(f64, f64)> {
    points
        .iter()
        .filter(|p| p.status == Status::Ok && !p.kind.settled())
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
/// Unsettled points carry the hollow mark instead: a transient's class is
/// no steady state's.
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
        if p.status != Status::Ok || !p.kind.settled() {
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

/// Dashes of `on` segments and gaps of `off`, as dots in one list: each
/// drawn segment sampled at 16 points, close enough that braille draws them
/// as a line (dots spill into the gaps' cells, hence long gaps). The
/// segments beside the highest and the lowest point are always drawn: a
/// sharp peak must not fall into a gap.
pub fn dashes(pts: &[(f64, f64)], on: usize, off: usize) -> Vec<(f64, f64)> {
    const PER_SEGMENT: usize = 16;
    let period = (on + off).max(1);
    let by_y = |a: &&(usize, &(f64, f64)), b: &&(usize, &(f64, f64))| a.1.1.total_cmp(&b.1.1);
    let indexed: Vec<(usize, &(f64, f64))> = pts.iter().enumerate().collect();
    let top = indexed.iter().max_by(by_y).map(|p| p.0);
    let bottom = indexed.iter().min_by(by_y).map(|p| p.0);
    let beside = |i: usize| {
        [top, bottom]
            .iter()
            .flatten()
            .any(|&k| k == i || k == i + 1)
    };
    pts.windows(2)
        .enumerate()
        .filter(|(i, _)| i % period < on || beside(*i))
        .flat_map(|(_, w)| {
            let (a, b) = (w[0], w[1]);
            (0..=PER_SEGMENT).map(move |k| {
                let f = k as f64 / PER_SEGMENT as f64;
                (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1))
            })
        })
        .collect()
}

/// The dots that draw `pts` with `stroke`; `None`: draw it as a line.
pub fn stroked(pts: &[(f64, f64)], stroke: Stroke) -> Option<Vec<(f64, f64)>> {
    match stroke {
        Stroke::Solid => None,
        Stroke::Dashes { on, off } => Some(dashes(pts, on, off)),
        Stroke::Dots => Some(pts.iter().copied().step_by(2).collect()),
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_peak_in_a_gap_of_the_dashes_is_still_drawn() {
        // a sharp peak at point 4: with 2 on and 4 off, segments 3 and 4
        // (beside it) would both fall in a gap
        let pts: Vec<(f64, f64)> = (0..20)
            .map(|i| (f64::from(i), if i == 4 { 10.0 } else { 1.0 }))
            .collect();
        let drawn = dashes(&pts, 2, 4);
        let top = drawn.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        assert_eq!(top, 10.0);
        // and the gaps are still there
        assert!(!drawn.iter().any(|p| (p.0 - 2.5).abs() < 1e-9), "{drawn:?}");
    }
}
