//! The map's y axis in the panel: which parameter, over what range.

use super::tidy;
use hypoid_core::map::Axis;
use hypoid_core::{Bound, ParamId};

/// Rows of the explorer's map: at least these, more where its panel has
/// the cells to show them (two half-block cells a character row).
pub const MAP_ROWS: usize = 32;
/// The most rows a map gets from a large panel.
pub const MAP_ROWS_MAX: usize = 128;

/// The y axis of the explorer's map: a parameter over a range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapRange {
    pub param: ParamId,
    pub from: f64,
    pub to: f64,
    /// How many values of the parameter, both ends included.
    pub rows: usize,
}

impl MapRange {
    /// The default: the parameter's valid range around its value `v`.
    pub fn around(param: ParamId, v: f64) -> MapRange {
        let spec = param.spec();
        let (from, to) = match spec.bound {
            Bound::Above(b) | Bound::AtLeast(b) => {
                let span = (v - b).abs().max(20.0 * spec.step);
                (b + span / 4.0, b + 2.0 * span)
            }
            Bound::AbsBelow(b) => ((v - 0.2 * b).max(-0.9 * b), (v + 0.2 * b).min(0.9 * b)),
            Bound::Finite => (v - 0.5, v + 0.5),
        };
        MapRange {
            param,
            from: tidy(from),
            to: tidy(to),
            rows: MAP_ROWS,
        }
    }

    /// As many rows as `cells` half-block cells show, within the bounds.
    pub fn fitted(self, cells: Option<usize>) -> MapRange {
        let rows = cells.map_or(MAP_ROWS, |c| c.clamp(MAP_ROWS, MAP_ROWS_MAX));
        MapRange { rows, ..self }
    }

    /// The rows' values: `rows` of them, both ends included.
    pub fn axis(&self) -> Axis {
        Axis {
            param: self.param,
            from: self.from,
            to: self.to,
            step: (self.to - self.from) / (self.rows.max(2) - 1) as f64,
        }
    }
}
