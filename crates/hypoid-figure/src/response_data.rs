//! A response panel's data for `--data`: every series the panel draws, as
//! it draws it (the same thinned markers, the same branch runs).

use super::data::{Axes, Look, Series, num};
use super::letters;
use super::response::{BRANCH, DASHED, DOTTED, DOWN, GREY, Panel, UP};
use hypoid_core::names::Named;
use hypoid_core::{Direction, Impact};
use plotters::style::colors::BLACK;

impl Panel {
    /// The panel's data for `--data`, its files named after `prefix`.
    pub(super) fn data(&self, prefix: &str) -> Axes {
        let d = self.drawn();
        let (y_desc, x_desc) = self.descs();
        let (xh, yh) = match &self.units {
            None => ("omega", self.metric.name()),
            Some(_) => ("pinion_rpm", self.metric.si_name()),
        };
        let n = |s: &str| format!("{prefix}{s}");
        let mut series = vec![
            Series::xy(
                &n("up"),
                Some("increasing ω"),
                Look::Line(UP, 2.0, None),
                [xh, yh],
                &d.up,
            ),
            Series::xy(
                &n("down"),
                Some("decreasing ω"),
                Look::Line(DOWN, 2.0, Some(DASHED)),
                [xh, yh],
                &d.down,
            ),
        ];
        if !d.ltv.is_empty() {
            series.push(Series::xy(
                &n("ltv"),
                Some("LTV counterpart"),
                Look::Line(GREY, 1.0, Some((3.0, 3.0))),
                [xh, yh],
                &d.ltv,
            ));
        }
        for (stable, name, label, dash) in [
            (true, "branches-stable", "stable branch", None),
            (false, "branches-unstable", "unstable branch", Some(DOTTED)),
        ] {
            let rows: Vec<Vec<String>> = d
                .runs
                .iter()
                .enumerate()
                .filter(|r| r.1.0 == stable)
                .flat_map(|(i, r)| {
                    r.1.iter()
                        .map(move |&(x, y)| vec![i.to_string(), num(x), num(y)])
                })
                .collect();
            if !rows.is_empty() {
                series.push(Series {
                    name: n(name),
                    label: Some(label.into()),
                    look: Look::Line(BRANCH, 1.0, dash),
                    header: vec!["run".into(), xh.into(), yh.into()],
                    rows,
                });
            }
        }
        for (dir, class, at) in d.marks.iter().filter(|m| !m.2.is_empty()) {
            let (color, filled, sweep) = match dir {
                Direction::Up => (UP, true, "up"),
                Direction::Down => (DOWN, false, "down"),
            };
            let m = if *class == Impact::Double { '^' } else { 'o' };
            let label = (*dir == Direction::Up).then(|| format!("{} impact", class.name()));
            let name = n(&format!("{sweep}-{}", class.name()));
            series.push(Series::xy(
                &name,
                label.as_deref(),
                Look::Dots(color, m, filled),
                [xh, yh],
                at,
            ));
        }
        if !d.unsettled.is_empty() {
            series.push(Series::xy(
                &n("unsettled"),
                Some("unsettled (transient)"),
                Look::Dots(BLACK, 'o', false),
                [xh, yh],
                &d.unsettled,
            ));
        }
        if !d.events.is_empty() {
            series.push(Series {
                name: n("events"),
                label: None,
                look: Look::Letters,
                header: vec![xh.into(), yh.into(), "event".into()],
                rows: d
                    .events
                    .iter()
                    .filter_map(|(e, (x, y))| {
                        Some(vec![num(*x), num(*y), letters::letter(*e)?.into()])
                    })
                    .collect(),
            });
        }
        Axes {
            title: self.title.clone(),
            x: x_desc.into(),
            y: y_desc,
            series,
        }
    }
}
