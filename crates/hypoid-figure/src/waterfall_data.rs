//! `--data` of the waterfall: the solved points' columns, the painted
//! cells (with their line's order, amplitude and level) and the colour
//! scale, each a CSV the script draws as boxes and a colour bar.

use super::data::{Axes, Look, Series, Sketch, num};
use super::waterfall::{Waterfall, Y_DESC};
use hypoid_core::spectrum::Signal;
use plotters::style::RGBColor;

pub(super) fn sketch(w: &Waterfall) -> Sketch {
    let hex = |c: RGBColor| format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2);
    let x = if w.units.is_some() {
        "pinion_rpm"
    } else {
        "omega"
    };
    let amplitude = match (&w.units, w.signal) {
        (None, _) => "amplitude",
        (Some(_), Signal::Force) => "amplitude_n",
        (Some(_), Signal::Displacement) => "amplitude_um",
    };
    let si = |a: f64| match (&w.units, w.signal) {
        (None, _) => a,
        (Some(u), Signal::Force) => u.newtons(a),
        (Some(u), Signal::Displacement) => u.micrometres(a),
    };
    let boxes = |name: &str, head: Vec<&str>, rows: Vec<Vec<String>>| Series {
        name: name.into(),
        label: None,
        look: Look::Boxes,
        header: head.into_iter().map(String::from).collect(),
        rows,
    };
    let floor = hex(Waterfall::scale().floor());
    let columns = w
        .columns()
        .iter()
        .map(|&(a, b)| vec![num(a), num(b), "0".into(), num(w.top), floor.clone()])
        .collect();
    let cells = w
        .cells()
        .iter()
        .map(|c| {
            vec![
                num(w.x_of(c.omega)),
                num(c.order),
                num(si(c.amplitude)),
                num(c.db),
                num(c.x.0),
                num(c.x.1),
                num(c.y.0),
                num(c.y.1),
                hex(c.colour),
            ]
        })
        .collect();
    let s = Waterfall::scale();
    let bar = (0..=80)
        .map(|k| {
            let v = s.lo + f64::from(k) / 80.0 * (s.hi - s.lo);
            vec![num(v), hex(s.colour(v))]
        })
        .collect();
    let series = vec![
        boxes("columns", vec!["x0", "x1", "y0", "y1", "colour"], columns),
        boxes(
            "cells",
            vec![
                x, "order", amplitude, "db", "x0", "x1", "y0", "y1", "colour",
            ],
            cells,
        ),
        Series {
            name: "colour-scale".into(),
            label: None,
            look: Look::ColourBar(w.bar_name()),
            header: vec!["db".into(), "colour".into()],
            rows: bar,
        },
    ];
    Sketch {
        title: None,
        cols: 1,
        axes: vec![Axes {
            title: w.title.clone(),
            x: w.x_desc().into(),
            y: Y_DESC.into(),
            series,
        }],
    }
}
