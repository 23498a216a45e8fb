//! The chart's first steps, pure: gather the curves from the explorer as
//! plain points, put them in the view's units (log10 where asked), and the
//! y range that follows the data in the ω window.

use super::super::layers::{
    CLASSES, class_points, events, line, near_bifurcation, runs, unsettled,
};
use super::super::view::View;
use crate::tui::app::{App, DIRECTIONS};
use crate::worker::Curve;
use hypoid_core::{Direction, Event, Impact, Metric};

pub type Points = Vec<(f64, f64)>;

/// Everything the chart draws, as points.
#[derive(Debug, Default, PartialEq)]
pub struct Curves {
    pub main: Vec<(Direction, Points)>,
    /// The LTV counterpart's two sweeps, when shown.
    pub ltv: Vec<Points>,
    /// Each pin's two sweeps (by pin index), already in the view's units.
    pub pins: Vec<(usize, Points)>,
    /// The points near a bifurcation, one list a sweep.
    pub near: Vec<Points>,
    /// The impact symbols, one list a sweep and class.
    pub markers: Vec<(Direction, Impact, Points)>,
    /// The unsettled points (hollow marks), one list a sweep.
    pub unsettled: Vec<(Direction, Points)>,
    /// The continued branches' runs, stable or not.
    pub branch_runs: Vec<(bool, Points)>,
    pub branch_events: Vec<(Event, (f64, f64))>,
}

/// The curves of `app` for `metric`: the sweeps in model units, the pins in
/// `view`'s; an impact symbol every `stride` points of the `n`.
pub fn gather(app: &App, metric: Metric, view: &View, (stride, n): (usize, usize)) -> Curves {
    let main = &app.results.main;
    let ltv = if app.chart.show_ltv {
        DIRECTIONS
            .iter()
            .map(|&d| line(app.sweeps(Curve::Ltv).get(d), metric))
            .collect()
    } else {
        Vec::new()
    };
    // each pin in its own case's units (none in SI without a gear section)
    let pins = app
        .results
        .pins
        .iter()
        .enumerate()
        .filter_map(|(k, p)| Some((k, p, View::of_pin(view, p, metric)?)))
        .flat_map(|(k, p, own)| {
            DIRECTIONS.map(|d| {
                let mut l = line(p.sweeps.get(d), metric);
                own.scale(&mut l);
                y_axis(&mut l, app.chart.log_y);
                (k, l)
            })
        })
        .collect();
    Curves {
        main: DIRECTIONS
            .iter()
            .map(|&d| (d, line(main.get(d), metric)))
            .collect(),
        ltv,
        pins,
        near: DIRECTIONS
            .iter()
            .map(|&d| near_bifurcation(main.get(d), metric))
            .collect(),
        markers: DIRECTIONS
            .iter()
            .flat_map(|&d| {
                CLASSES.map(|c| (d, c, class_points(main.get(d), metric, c, (stride, n))))
            })
            .collect(),
        unsettled: DIRECTIONS
            .iter()
            .map(|&d| (d, unsettled(main.get(d), metric)))
            .collect(),
        branch_runs: app
            .branches()
            .iter()
            .flat_map(|b| runs(b, metric))
            .collect(),
        branch_events: app
            .branches()
            .iter()
            .flat_map(|b| events(b, metric))
            .collect(),
    }
}

impl Curves {
    /// In `view`'s units and log10 where asked (the pins are already).
    pub fn scaled(mut self, view: &View, log: bool) -> Curves {
        let lists = self
            .main
            .iter_mut()
            .map(|(_, l)| l)
            .chain(self.ltv.iter_mut())
            .chain(self.near.iter_mut())
            .chain(self.markers.iter_mut().map(|(_, _, l)| l))
            .chain(self.unsettled.iter_mut().map(|(_, l)| l))
            .chain(self.branch_runs.iter_mut().map(|(_, r)| r));
        for l in lists {
            view.scale(l);
            y_axis(l, log);
        }
        for (_, xy) in &mut self.branch_events {
            view.scale(std::slice::from_mut(xy));
        }
        if log {
            self.branch_events.retain(|(_, xy)| xy.1 > 0.0);
            for (_, xy) in &mut self.branch_events {
                xy.1 = xy.1.log10();
            }
        }
        self
    }

    /// The y range of the curves (not the symbols) with x in `[lo, hi]`.
    pub fn y_range(&self, (lo, hi): (f64, f64)) -> Option<(f64, f64)> {
        let in_window = |p: &&(f64, f64)| p.0 >= lo - 1e-12 && p.0 <= hi + 1e-12;
        let all_y = self
            .main
            .iter()
            .flat_map(|(_, l)| l)
            .chain(self.ltv.iter().flatten())
            .chain(self.pins.iter().flat_map(|(_, l)| l))
            .chain(self.branch_runs.iter().flat_map(|(_, r)| r))
            .filter(in_window)
            .map(|p| p.1);
        super::super::axis::range(all_y)
    }
}

/// y as the axis draws it: log10 where asked (values ≤ 0 dropped).
pub fn y_axis(pts: &mut Points, log: bool) {
    if log {
        pts.retain(|p| p.1 > 0.0);
        for p in pts.iter_mut() {
            p.1 = p.1.log10();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_log_axis_is_in_decades_and_drops_what_has_no_log() {
        let mut pts = vec![(1.0, 0.01), (2.0, -1.0), (3.0, 0.0), (4.0, 1000.0)];
        y_axis(&mut pts, true);
        assert_eq!(pts, vec![(1.0, -2.0), (4.0, 3.0)]);
        let mut linear = vec![(1.0, -1.0)];
        y_axis(&mut linear, false);
        assert_eq!(linear, vec![(1.0, -1.0)]);
    }

    #[test]
    fn the_y_range_spans_the_curves_in_the_window_only() {
        let c = Curves {
            main: vec![(Direction::Up, vec![(0.0, 1.0), (1.0, 5.0), (2.0, 100.0)])],
            ltv: vec![vec![(1.2, -2.0)]],
            pins: vec![(0, vec![(0.9, 3.0), (3.0, -50.0)])],
            branch_runs: vec![(true, vec![(1.5, 7.0)])],
            // symbols follow the curves: they never widen the range
            markers: vec![(Direction::Up, Impact::None, vec![(1.0, 1e6)])],
            near: vec![vec![(1.0, -1e6)]],
            ..Curves::default()
        };
        assert_eq!(c.y_range((0.5, 1.5)), Some((-2.0, 7.0)));
        assert_eq!(c.y_range((10.0, 11.0)), None);
    }

    #[test]
    fn scaling_puts_every_curve_but_the_pins_in_the_views_units() {
        let view = View {
            sx: 60.0,
            sy: 2.0,
            x_name: "rpm",
            y_unit: "N".into(),
        };
        let c = Curves {
            main: vec![(Direction::Down, vec![(1.0, 5.0), (2.0, 50.0)])],
            pins: vec![(0, vec![(1.0, 1.0)])],
            branch_events: vec![(Event::Fold, (0.5, 0.0)), (Event::Fold, (1.0, 5.0))],
            ..Curves::default()
        }
        .scaled(&view, true);
        assert_eq!(
            c.main,
            vec![(Direction::Down, vec![(60.0, 1.0), (120.0, 2.0)])]
        );
        assert_eq!(c.pins, vec![(0, vec![(1.0, 1.0)])]);
        assert_eq!(c.branch_events, vec![(Event::Fold, (60.0, 1.0))]);
    }
}
