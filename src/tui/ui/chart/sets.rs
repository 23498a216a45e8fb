//! The chart's last step, pure: the curves (in the view's units) as ratatui
//! datasets, beneath to above: the cursor, the pins, the dashed LTV and
//! branches, the sweeps, then the symbols, the unsettled points' hollow
//! marks over them.

use super::super::layers::{BIFURCATION_GLYPH, UNSETTLED_GLYPH, event_glyph, stroked};
use super::super::pins::pin_digit;
use super::curves::{Curves, Points};
use crate::tui::theme::{Series, Stroke, Theme, impact_glyph};
use hypoid_core::{Direction, Event};
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::widgets::{Dataset, GraphType};

/// The legend box's name of the hollow marks.
pub const UNSETTLED_LEGEND: &str = "◌ unsettled (transient)";

/// What the datasets draw beside the curves: the dashed ones as dots, the
/// pins' digits, the events as one-point lists.
#[derive(Debug, Default, PartialEq)]
pub struct Dashes {
    pub ltv: Vec<Points>,
    pub branches: Vec<(Series, Points)>,
    pub sweeps: Vec<(Direction, Points)>,
    pub pin_marks: Vec<(usize, Points)>,
    pub events: Vec<(Event, [(f64, f64); 1])>,
}

/// The series a sweep is drawn as (without colour the down sweep is
/// dashed, so the two stay apart).
fn sweep_series(d: Direction) -> Series {
    match d {
        Direction::Up => Series::Up,
        Direction::Down => Series::Down,
    }
}

/// The dots of `c`'s dashed curves, with dashes of about `stride` points.
pub fn dashes(c: &Curves, theme: &Theme, stride: usize) -> Dashes {
    // dashed curves as one scatter of dots each: a dataset per dash would
    // cost a canvas layer each, up to 10× the frame (BENCHMARKS.md)
    let stroke = |series| theme.stroke(series, stride);
    Dashes {
        ltv: c
            .ltv
            .iter()
            .filter_map(|l| stroked(l, stroke(Series::Ltv)))
            .collect(),
        branches: c
            .branch_runs
            .iter()
            .filter_map(|(stable, r)| {
                let series = if *stable {
                    Series::Branch
                } else {
                    Series::Unstable
                };
                Some((series, stroked(r, stroke(series))?))
            })
            .collect(),
        sweeps: c
            .main
            .iter()
            .filter_map(|(d, l)| Some((*d, stroked(l, stroke(sweep_series(*d)))?)))
            .collect(),
        // each pin's digit along its curve, about every twelfth cell
        pin_marks: c
            .pins
            .iter()
            .map(|(k, l)| {
                let marks = l.iter().copied().skip(k * stride);
                (*k, marks.step_by(3 * stride).collect())
            })
            .collect(),
        events: c.branch_events.iter().map(|(e, xy)| (*e, [*xy])).collect(),
    }
}

/// How the datasets look: the theme, the marker, the cursor's style, the
/// stride the dashes were cut with, and the pins' labels (by index).
pub struct Look<'a> {
    pub theme: &'a Theme,
    pub marker: Marker,
    pub cursor: Style,
    pub stride: usize,
    pub pin_labels: &'a [String],
}

/// The datasets, beneath to above; the first line of each pin is named:
/// the chart's legend lists those.
pub fn datasets<'a>(
    c: &'a Curves,
    d: &'a Dashes,
    cursor: &'a [(f64, f64)],
    look: &Look,
) -> Vec<Dataset<'a>> {
    let (theme, marker) = (look.theme, look.marker);
    let stroke = |series| theme.stroke(series, look.stride);
    let set = |data, kind, style: Style| {
        Dataset::default()
            .data(data)
            .graph_type(kind)
            .marker(marker)
            .style(style)
    };
    let scatter = |data, glyph: char, style: Style| {
        Dataset::default()
            .data(data)
            .graph_type(GraphType::Scatter)
            .marker(Marker::Custom(glyph))
            .style(style)
    };
    let (line, dots) = (GraphType::Line, GraphType::Scatter);
    let mut sets = vec![set(cursor, line, look.cursor)];
    sets.extend(c.pins.iter().enumerate().map(|(i, (k, l))| {
        let s = set(l, line, theme.pin(*k));
        match look.pin_labels.get(*k) {
            Some(label) if i % 2 == 0 => s.name(format!("{} {label}", pin_digit(*k))),
            _ => s,
        }
    }));
    sets.extend(d.ltv.iter().map(|l| set(l, dots, theme.ltv)));
    sets.extend(
        d.branches
            .iter()
            .map(|(series, l)| set(l, dots, theme.series(*series))),
    );
    sets.extend(
        c.branch_runs
            .iter()
            .filter(|(stable, _)| stroke(Series::Branch) == Stroke::Solid && *stable)
            .map(|(_, r)| set(r, line, theme.branch)),
    );
    sets.extend(
        c.main
            .iter()
            .filter(|(d, _)| stroke(sweep_series(*d)) == Stroke::Solid)
            .map(|(d, l)| set(l, line, theme.sweep(*d))),
    );
    sets.extend(d.sweeps.iter().map(|(d, l)| set(l, dots, theme.sweep(*d))));
    sets.extend(
        d.pin_marks
            .iter()
            .map(|(k, pts)| scatter(pts, pin_digit(*k), theme.pin(*k))),
    );
    sets.extend(
        c.markers
            .iter()
            .map(|(d, i, pts)| scatter(pts, impact_glyph(*d, *i), theme.impact(*d, *i))),
    );
    // the first sweep with unsettled points names them in the legend box
    let named = c.unsettled.iter().position(|(_, pts)| !pts.is_empty());
    sets.extend(
        c.unsettled
            .iter()
            .enumerate()
            .filter(|(_, (_, pts))| !pts.is_empty())
            .map(|(i, (d, pts))| {
                let s = scatter(pts, UNSETTLED_GLYPH, theme.sweep(*d));
                if Some(i) == named {
                    s.name(UNSETTLED_LEGEND)
                } else {
                    s
                }
            }),
    );
    sets.extend(
        c.near
            .iter()
            .map(|pts| scatter(pts, BIFURCATION_GLYPH, theme.error)),
    );
    sets.extend(
        d.events
            .iter()
            .map(|(e, xy)| scatter(xy, event_glyph(*e), theme.event)),
    );
    sets
}

#[cfg(test)]
mod tests {
    use super::*;
    use hypoid_core::Impact;

    fn curves(pins: usize) -> Curves {
        let l = vec![(0.0, 1.0), (1.0, 2.0), (2.0, 3.0), (3.0, 4.0)];
        Curves {
            main: vec![(Direction::Up, l.clone()), (Direction::Down, l.clone())],
            pins: (0..pins)
                .flat_map(|k| [(k, l.clone()), (k, l.clone())])
                .collect(),
            markers: vec![(Direction::Up, Impact::Single, vec![(1.0, 2.0)])],
            branch_runs: vec![(true, l.clone()), (false, l.clone())],
            branch_events: vec![(Event::Fold, (1.0, 2.0))],
            ..Curves::default()
        }
    }

    fn count(c: &Curves, theme: &Theme) -> usize {
        let d = dashes(c, theme, 1);
        let labels = vec!["p".to_string(); 4];
        let look = Look {
            theme,
            marker: Marker::Braille,
            cursor: Style::default(),
            stride: 1,
            pin_labels: &labels,
        };
        datasets(c, &d, &[(0.0, 0.0)], &look).len()
    }

    #[test]
    fn each_pin_adds_its_two_lines_and_two_rows_of_digits() {
        let theme = Theme::color();
        let base = count(&curves(0), &theme);
        for n in 1..=3 {
            assert_eq!(count(&curves(n), &theme), base + 4 * n, "{n} pins");
        }
    }

    #[test]
    fn every_curve_and_symbol_list_is_one_dataset_whatever_its_stroke() {
        // the cursor, 2 sweeps, 2 branch runs, 1 marker list, 1 event
        for theme in [Theme::color(), Theme::mono()] {
            assert_eq!(count(&curves(0), &theme), 7);
        }
    }

    #[test]
    fn unsettled_points_are_one_named_dataset_a_sweep_over_the_symbols() {
        let theme = Theme::color();
        let base = count(&curves(0), &theme);
        let mut c = curves(0);
        c.unsettled = vec![
            (Direction::Up, vec![(1.0, 2.0)]),
            (Direction::Down, vec![(2.0, 3.0), (3.0, 4.0)]),
        ];
        assert_eq!(count(&c, &theme), base + 2);
        // none unsettled: no dataset, so no legend entry
        c.unsettled = vec![(Direction::Up, Vec::new()), (Direction::Down, Vec::new())];
        assert_eq!(count(&c, &theme), base);
    }

    #[test]
    fn the_pins_digits_start_a_stride_apart_and_fall_every_third() {
        let c = curves(2);
        let d = dashes(&c, &Theme::color(), 1);
        let xs = |k: usize| -> Vec<f64> {
            let (_, pts) = d.pin_marks.iter().find(|(j, _)| *j == k).unwrap();
            pts.iter().map(|p| p.0).collect()
        };
        assert_eq!(xs(0), vec![0.0, 3.0]);
        assert_eq!(xs(1), vec![1.0]);
    }
}
