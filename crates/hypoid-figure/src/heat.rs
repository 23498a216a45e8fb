//! A map's figure: a heat map of the impact class of the increasing sweep
//! over (ω, y), the cells where the two sweeps differ crossed; its key is
//! always beside the map.

use super::axes;
use super::canvas::Painter;
use super::data::{Axes, Look, Series, Sketch, num};
use super::error::Painted;
use super::style::Style;
use hypoid_core::map::{Map, differ};
use hypoid_core::palette::Class;
use hypoid_core::{Impact, SweepPoint};
use plotters::coord::Shift;
use plotters::prelude::*;

pub struct Heat {
    pub map: Map,
    /// Every row's up and down sweep, in row order.
    pub rows: Vec<(Vec<SweepPoint>, Vec<SweepPoint>)>,
}

fn rgb(c: Class) -> RGBColor {
    let (r, g, b) = c.rgb();
    RGBColor(r, g, b)
}

/// The width of the key beside the map, in figure pixels.
pub const KEY: u32 = 190;

impl Heat {
    fn title(&self) -> String {
        let label = self.map.y.param.spec().label;
        format!(
            "{}: impact classes over (ω, {label})",
            super::short_title(&self.map.title)
        )
    }

    /// Every cell: (ω, y), its class, whether the sweeps differ there.
    fn cells(&self) -> Vec<((f64, f64), Class, bool)> {
        let y = self.map.y;
        let mut out = Vec::new();
        for (r, (up, down)) in self.rows.iter().enumerate() {
            let yv = y.value(r);
            let n = up.len();
            for (i, p) in up.iter().enumerate() {
                let d = down.get(n - 1 - i).and_then(|d| differ(p, d)) == Some(true);
                out.push(((p.omega, yv), Class::of(p), d));
            }
        }
        out
    }
}

impl Painter for Heat {
    fn paint<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, style: &Style) -> Painted {
        let (g, y) = (self.map.settings.grid, self.map.y);
        let (hx, hy) = (g.step / 2.0, y.step / 2.0);
        let label = y.param.spec().label;
        let (w, _) = area.dim_in_pixel();
        let area = area.titled(&self.title(), style.title())?;
        let (area, key) =
            area.split_horizontally(w.saturating_sub(style.em(f64::from(KEY)) as u32));
        let mut chart = axes::build(&area, g.from - hx..g.to + hx, y.from - hy..y.to + hy, style)?;
        axes::mesh(&mut chart, "ω", label, style)?;
        let cells = self.cells();
        chart.draw_series(cells.iter().map(|&((x, yv), c, _)| {
            Rectangle::new([(x - hx, yv - hy), (x + hx, yv + hy)], rgb(c).filled())
        }))?;
        chart.draw_series(
            cells
                .iter()
                .filter(|c| c.2)
                .map(|&(at, _, _)| Cross::new(at, style.px(3.0), style.stroke(BLACK, 1.0))),
        )?;
        // the key, beside the map
        let font = style.ticks().color(&BLACK);
        let (row, sw) = (style.em(22.0), style.em(8.0));
        let (x0, tx) = (style.em(10.0), style.em(34.0));
        let mut at = style.em(60.0);
        for c in [
            Class::Impact(Impact::None),
            Class::Impact(Impact::Single),
            Class::Impact(Impact::Double),
            Class::NoPeriod,
            Class::Failed,
        ] {
            key.draw(&Rectangle::new(
                [(x0, at - sw * 3 / 4), (x0 + 2 * sw, at + sw * 3 / 4)],
                rgb(c).filled(),
            ))?;
            key.draw(&Text::new(c.name(), (tx, at - sw), font.clone()))?;
            at += row;
        }
        key.draw(&Cross::new(
            (x0 + sw, at),
            style.px(5.0),
            style.stroke(BLACK, 1.0),
        ))?;
        key.draw(&Text::new("up ≠ down", (tx, at - sw), font.clone()))?;
        key.draw(&Text::new(
            "(colour: increasing sweep)",
            (x0, at + row),
            font,
        ))?;
        Ok(())
    }

    fn sketch(&self) -> Sketch {
        let label = self.map.y.param.spec().label;
        let name = self.map.y.param.name();
        let cells = self.cells();
        let rows = cells
            .iter()
            .map(|&((x, y), c, _)| {
                let k = rgb(c);
                vec![
                    num(x),
                    num(y),
                    format!("#{:02x}{:02x}{:02x}", k.0, k.1, k.2),
                    c.name().into(),
                ]
            })
            .collect();
        let differ: Vec<(f64, f64)> = cells.iter().filter(|c| c.2).map(|c| c.0).collect();
        let mut series = vec![Series {
            name: "cells".into(),
            label: None,
            look: Look::Cells,
            header: vec!["omega".into(), name.into(), "colour".into(), "class".into()],
            rows,
        }];
        if !differ.is_empty() {
            series.push(Series::xy(
                "differ",
                Some("up ≠ down"),
                Look::Dots(BLACK, 'x', true),
                ["omega", name],
                &differ,
            ));
        }
        Sketch {
            title: None,
            cols: 1,
            axes: vec![Axes {
                title: self.title(),
                x: "ω".into(),
                y: label.into(),
                series,
            }],
        }
    }
}
