//! Whether a line of a map file belongs to it: the map knows its columns,
//! its y axis and its ω grid, so a row's line has the header's columns, a
//! y value of the axis, the ω and direction its place in the row gives, and
//! in every other cell a value of that column's type. What `merge` and
//! `--resume` check before they keep a line.

use super::{Axis, ReadError};
use crate::names::Named;
use crate::sweep::{Direction, Grid, Impact, Kind, SolvedBy, Status};

/// What a cell of a column may hold.
#[derive(Clone, Copy)]
enum Cell {
    Number,
    Flag,
    Name(fn(&str) -> bool, fn() -> String),
    /// Checked against the line's place in its row.
    Omega,
    Direction,
}

fn named<T: Named>() -> Cell {
    Cell::Name(|s| T::parse(s).is_some(), T::choices)
}

fn cell_of(column: &str) -> Cell {
    match column {
        "omega" => Cell::Omega,
        "direction" => Cell::Direction,
        "impact" => named::<Impact>(),
        "status" => named::<Status>(),
        "solved_by" => named::<SolvedBy>(),
        "kind" => named::<Kind>(),
        "stable" | "hysteresis" => Cell::Flag,
        _ => Cell::Number,
    }
}

/// The checks of one map's lines.
pub struct RowCheck {
    columns: Vec<(String, Cell)>,
    axis: Axis,
    up: Vec<f64>,
    down: Vec<f64>,
}

impl RowCheck {
    /// From the map's column names (its header line) and axes.
    pub fn new(header: &str, axis: Axis, grid: &Grid) -> RowCheck {
        let columns = header
            .trim_end_matches(['\n', '\r'])
            .split(',')
            .enumerate()
            // the first column is the y parameter's value
            .map(|(i, c)| {
                (
                    c.to_string(),
                    if i == 0 { Cell::Number } else { cell_of(c) },
                )
            })
            .collect();
        RowCheck {
            columns,
            axis,
            up: grid.omegas(Direction::Up),
            down: grid.omegas(Direction::Down),
        }
    }

    /// Lines in a whole row: the up sweep, then the down sweep.
    pub fn per_row(&self) -> usize {
        self.up.len() + self.down.len()
    }

    /// Line `k` (0-based) of a row: `Ok` if it belongs there, else what is
    /// wrong with it.
    pub fn check(&self, line: &str, k: usize) -> Result<(), ReadError> {
        let cells: Vec<&str> = line.trim_end_matches(['\n', '\r']).split(',').collect();
        if cells.len() != self.columns.len() {
            return Err(ReadError::new(format!(
                "{} cells where the map has {} columns",
                cells.len(),
                self.columns.len()
            )));
        }
        let y = cells[0].parse::<f64>().ok().filter(|y| y.is_finite());
        if y.and_then(|y| self.axis.row_of(y)).is_none() {
            return Err(ReadError::new(format!(
                "`{}` is not a value of the map's axis {}",
                cells[0],
                self.axis.spec()
            )));
        }
        let n = self.up.len();
        let (dir, omega) = if k < n {
            (Direction::Up, self.up[k])
        } else {
            (Direction::Down, self.down[k - n])
        };
        for ((name, cell), text) in self.columns.iter().zip(&cells).skip(1) {
            let ok = match cell {
                Cell::Number => text.is_empty() || text.parse::<f64>().is_ok(),
                Cell::Flag => matches!(*text, "" | "true" | "false"),
                Cell::Name(valid, _) => valid(text),
                Cell::Omega => text.parse::<f64>().ok() == Some(omega),
                Cell::Direction => *text == dir.name(),
            };
            if !ok {
                let expected = match cell {
                    Cell::Number => "a number".to_string(),
                    Cell::Flag => "true, false or nothing".to_string(),
                    Cell::Name(_, choices) => choices(),
                    Cell::Omega => format!("{omega}, line {} of the row's", k + 1),
                    Cell::Direction => format!("{}, line {} of the row's", dir.name(), k + 1),
                };
                return Err(ReadError::new(format!(
                    "{name} `{}` where {expected} belongs",
                    show(text)
                )));
            }
        }
        Ok(())
    }
}

/// A cell as it may be shown: control characters escaped, long ones cut.
fn show(text: &str) -> String {
    let mut s: String = text.chars().take(40).flat_map(char::escape_debug).collect();
    if text.chars().count() > 40 {
        s.push('…');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::param::ParamId;

    fn check() -> RowCheck {
        let axis = Axis {
            param: ParamId::Rk,
            from: 0.5,
            to: 0.6,
            step: 0.1,
        };
        let grid = Grid {
            from: 1.0,
            to: 1.01,
            step: 0.01,
        };
        RowCheck::new(
            "rk,omega,direction,f_rms,impact,status,stable,hysteresis\n",
            axis,
            &grid,
        )
    }

    #[test]
    fn a_line_in_its_place_passes_and_each_wrong_cell_is_named() {
        let c = check();
        assert_eq!(c.per_row(), 4);
        // the up sweep in ascending ω, then the down sweep in descending ω
        c.check("0.6,1.0,up,0.78,single,ok,true,false\n", 0)
            .unwrap();
        c.check("0.5,1.0,down,NaN,none,diverged,,\n", 3).unwrap();
        for (line, k, names) in [
            ("0.6,1.0,up,0.78,single,ok,true,false,7", 0, "cells"),
            ("0.6,1.01,up,0.78,single,ok,true,false", 0, "omega `1.01`"),
            (
                "0.6,1.0,down,0.78,single,ok,true,false",
                0,
                "direction `down`",
            ),
            ("0.6,1.0,up,0.78,single,NaN,true,false", 0, "status `NaN`"),
            (
                "0.6,1.0,up,0.78,single,bogus,true,false",
                0,
                "status `bogus`",
            ),
            ("0.6,1.0,up,x,single,ok,true,false", 0, "f_rms `x`"),
            ("0.6,1.0,up,0.78,single,ok,yes,false", 0, "stable `yes`"),
            (
                "0.7,1.0,up,0.78,single,ok,true,false",
                0,
                "`0.7` is not a value",
            ),
            ("0.6,1.0,up,0.78,si\0,ok,true,false", 0, "impact `si\\0`"),
        ] {
            let e = c.check(line, k).unwrap_err().to_string();
            assert!(e.contains(names), "{line}: {e}");
        }
    }
}
