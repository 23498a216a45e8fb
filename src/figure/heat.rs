//! A map's figure: a heat map of the impact class of the increasing sweep
//! over (ω, y), the cells where the two sweeps differ crossed.

use super::canvas::{FAMILY, Painter, err};
use crate::tui::ui::map::Class;
use hypoid_core::map::{Map, differ};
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

impl Painter for Heat {
    fn paint<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let (g, y) = (self.map.settings.grid, self.map.y);
        let (hx, hy) = (g.step / 2.0, y.step / 2.0);
        let label = y.param.spec().label;
        let (w, _) = area.dim_in_pixel();
        let (area, key) = area.split_horizontally(w.saturating_sub(190));
        let mut chart = ChartBuilder::on(&area)
            .caption(
                format!(
                    "{}: impact classes over (ω, {label})",
                    super::short_title(&self.map.title)
                ),
                (FAMILY, 17),
            )
            .margin(12)
            .x_label_area_size(42)
            .y_label_area_size(58)
            .build_cartesian_2d(g.from - hx..g.to + hx, y.from - hy..y.to + hy)
            .map_err(err)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("ω")
            .y_desc(label)
            .label_style((FAMILY, 13))
            .axis_desc_style((FAMILY, 15))
            .draw()
            .map_err(err)?;
        let mut crosses = Vec::new();
        for (r, (up, down)) in self.rows.iter().enumerate() {
            let yv = y.value(r);
            let n = up.len();
            chart
                .draw_series(up.iter().enumerate().map(|(i, p)| {
                    if down.get(n - 1 - i).and_then(|d| differ(p, d)) == Some(true) {
                        crosses.push((p.omega, yv));
                    }
                    let c = rgb(Class::of(p));
                    Rectangle::new(
                        [(p.omega - hx, yv - hy), (p.omega + hx, yv + hy)],
                        c.filled(),
                    )
                }))
                .map_err(err)?;
        }
        chart
            .draw_series(
                crosses
                    .iter()
                    .map(|&c| Cross::new(c, 3, BLACK.stroke_width(1))),
            )
            .map_err(err)?;
        // the key, beside the map
        let font = (FAMILY, 13).into_font().color(&BLACK);
        let mut at = 60;
        for c in [
            Class::Impact(Impact::None),
            Class::Impact(Impact::Single),
            Class::Impact(Impact::Double),
            Class::NoPeriod,
            Class::Failed,
        ] {
            key.draw(&Rectangle::new(
                [(10, at - 6), (26, at + 6)],
                rgb(c).filled(),
            ))
            .map_err(err)?;
            key.draw(&Text::new(c.name(), (34, at - 7), font.clone()))
                .map_err(err)?;
            at += 22;
        }
        key.draw(&Cross::new((18, at), 5, BLACK.stroke_width(1)))
            .map_err(err)?;
        key.draw(&Text::new("up ≠ down", (34, at - 7), font.clone()))
            .map_err(err)?;
        key.draw(&Text::new(
            "(colour: increasing sweep)",
            (10, at + 18),
            font,
        ))
        .map_err(err)?;
        Ok(())
    }
}
