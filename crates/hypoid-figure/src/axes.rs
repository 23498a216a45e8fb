//! One pair of axes as every figure draws them, and where its legend goes:
//! the chart is built once to see what it would cover, then again on the
//! area left beside the legend if no corner is free.

use super::canvas::tick;
use super::error::{DrawError, Painted};
use super::legend::{Ink, Key, Rect};
use super::style::{Place, Style};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::ops::Range;

pub type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// Axes over `x` × `y` on `area`, room left for the tick labels and names.
pub fn build<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    x: Range<f64>,
    y: Range<f64>,
    style: &Style,
) -> Painted<Chart<'a, DB>> {
    ChartBuilder::on(area)
        .margin(style.px(12.0))
        .x_label_area_size(style.em(42.0))
        .y_label_area_size(style.em(58.0))
        .build_cartesian_2d(x, y)
        .map_err(DrawError::from)
}

/// The axes' lines, ticks and names.
pub fn mesh<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    x_desc: &str,
    y_desc: &str,
    style: &Style,
) -> Painted {
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .label_style(style.ticks())
        .axis_desc_style(style.axis())
        .set_all_tick_mark_size(style.px(5.0))
        .axis_style(style.stroke(BLACK, 1.0))
        .draw()
        .map_err(DrawError::from)
}

/// The plotting area of a chart, in backend pixels.
pub fn plot_rect<DB: DrawingBackend>(chart: &Chart<'_, DB>) -> Rect {
    let (x, y) = chart.plotting_area().get_pixel_range();
    Rect(x.start, y.start, x.end, y.end)
}

/// A point of the chart in backend pixels.
pub fn px<DB: DrawingBackend>(chart: &Chart<'_, DB>, p: (f64, f64)) -> (i32, i32) {
    chart.backend_coord(&p)
}

/// Where the legend goes, once the chart is drawn.
pub enum Spot {
    Inside(Rect),
    Beside,
    Nowhere,
}

/// The area the axes go on and where the legend goes: `ink` says what a
/// chart on the whole area would cover.
pub fn layout<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    key: &Key<'_>,
    (x, y): (Range<f64>, Range<f64>),
    style: &Style,
    ink: impl Fn(&Chart<'_, DB>) -> Ink,
) -> Painted<(DrawingArea<DB, Shift>, Spot)> {
    let beside = |area: &DrawingArea<DB, Shift>| {
        let (w, _) = area.dim_in_pixel();
        let keep = w.saturating_sub(key.beside()).max(w / 2);
        (area.split_horizontally(keep).0, Spot::Beside)
    };
    if key.entries.is_empty() || style.legend == Place::None {
        return Ok((area.clone(), Spot::Nowhere));
    }
    if style.legend == Place::Outside {
        return Ok(beside(area));
    }
    let probe = build(area, x, y, style)?;
    let at = key.inside(&plot_rect(&probe), &ink(&probe), style.legend, style);
    drop(probe);
    Ok(match at {
        Some(r) => (area.clone(), Spot::Inside(r)),
        None => beside(area),
    })
}

/// Draws the legend where `layout` put it.
pub fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    key: &Key<'_>,
    spot: &Spot,
    chart: &Chart<'_, DB>,
    style: &Style,
) -> Painted {
    match spot {
        Spot::Inside(r) => key.draw(area, *r, style),
        Spot::Beside => key.draw(area, key.outside(&plot_rect(chart)), style),
        Spot::Nowhere => Ok(()),
    }
}
