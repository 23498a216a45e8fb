//! Parameter maps (MODEL.md, "Parameter maps"): at each value of a second
//! parameter y, one row, solved as an up and a down sweep in ω with the very
//! code of `sweep`. Rows are independent, so they spread over threads,
//! processes and cluster nodes; a row is never split, since it is the unit of
//! continuation.
//!
//! A map file is the rows' CSV after a few `#` lines that say what it is a
//! map of (program, axes, parameters, settings, shard): what `--resume`
//! and `merge` check before they trust a file.

mod check;
mod error;
mod file;
mod merge;
pub mod pool;
mod request;

pub use error::{BadValue, ReadError};
pub use file::{Layout, Span, read_layout};
pub use merge::{Piece, plan_merge, resume_point};
pub use request::MapError;

use crate::model::Params;
use crate::param::ParamId;
use crate::sweep::{Direction, Grid, Status, SweepPoint, SweepSettings, run};
use crate::violation::Violation;
use std::ops::ControlFlow;

/// Most rows one map may have.
pub const MAX_ROWS: usize = 10_000;

/// The y axis: a model parameter from `from` to `to` in steps of `step`,
/// both ends included, each value the decimal the axis means (as ω's grid).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Axis {
    pub param: ParamId,
    pub from: f64,
    pub to: f64,
    pub step: f64,
}

/// `name=from:to:step`, split; the numbers parsed.
pub fn parse_range(spec: &str) -> Result<(&str, f64, f64, f64), BadValue> {
    let (name, range) = spec
        .split_once('=')
        .ok_or_else(|| BadValue(format!("`{spec}`: expected NAME=FROM:TO:STEP")))?;
    let parts: Vec<&str> = range.split(':').collect();
    let [from, to, step] = parts[..] else {
        return Err(BadValue(format!("`{spec}`: expected NAME=FROM:TO:STEP")));
    };
    let num = |what: &str, t: &str| {
        t.trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| BadValue(format!("`{spec}`: {what} `{t}` is not a finite number")))
    };
    Ok((
        name.trim(),
        num("from", from)?,
        num("to", to)?,
        num("step", step)?,
    ))
}

impl Axis {
    /// `rk=0.25:2:0.05` (angles in units of π, as everywhere).
    pub fn parse(spec: &str) -> Result<Axis, BadValue> {
        let (name, from, to, step) = parse_range(spec)?;
        let param = ParamId::parse(name).ok_or_else(|| {
            BadValue(format!(
                "`{spec}`: unknown parameter `{name}` (expected one of {})",
                ParamId::names()
            ))
        })?;
        Ok(Axis {
            param,
            from,
            to,
            step,
        })
    }

    /// The same arithmetic as ω's grid: clean decimals, both ends.
    fn grid(&self) -> Grid {
        Grid {
            from: self.from,
            to: self.to,
            step: self.step,
        }
    }

    pub fn len(&self) -> usize {
        self.grid().len()
    }

    pub fn is_empty(&self) -> bool {
        false
    }

    /// The value of row `i`.
    pub fn value(&self, i: usize) -> f64 {
        self.grid().omega(i)
    }

    /// The row whose value is exactly `y`, if any.
    pub fn row_of(&self, y: f64) -> Option<usize> {
        let i = ((y - self.from) / self.step).round();
        (i >= 0.0 && (i as usize) < self.len() && self.value(i as usize) == y).then_some(i as usize)
    }

    /// The row nearest to `y`.
    pub fn nearest_row(&self, y: f64) -> usize {
        let i = ((y - self.from) / self.step).round();
        (i.max(0.0) as usize).min(self.len() - 1)
    }

    /// `rk=0.25:2:0.05`, as it parses back.
    pub fn spec(&self) -> String {
        format!(
            "{}={}:{}:{}",
            self.param.name(),
            self.from,
            self.to,
            self.step
        )
    }

    /// The axis must be increasing, of a parameter the model reads, and
    /// valid for it at both ends: the first violation found, about `y`.
    pub fn validate(&self, params: &Params) -> Result<(), Vec<Violation>> {
        let refuse =
            |why: String| Err(vec![Violation::new("y", format!("{}: {why}", self.spec()))]);
        let name = self.param.name();
        if self.from >= self.to {
            return refuse(format!("from {} must be below to {}", self.from, self.to));
        }
        if self.step <= 0.0 {
            return refuse("step must be > 0".into());
        }
        let rows = (self.to - self.from) / self.step + 1.0;
        if rows > MAX_ROWS as f64 {
            return refuse(format!(
                "{rows:.0} rows, more than the limit of {MAX_ROWS} (raise the step)"
            ));
        }
        if !self.param.used_by(params.model) {
            return refuse(format!(
                "the {} model ignores {name}, so every row would be the same",
                crate::names::Named::name(params.model)
            ));
        }
        for v in [self.from, self.to] {
            let mut p = params.clone();
            p.set(self.param, v);
            if let Err(e) = p.validate() {
                return refuse(Violation::joined(&e));
            }
        }
        Ok(())
    }
}

/// Shard `k` of `n`: rows k, k + n, k + 2n, ….
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    pub k: usize,
    pub n: usize,
}

impl Shard {
    pub const WHOLE: Shard = Shard { k: 0, n: 1 };

    /// `K/N`, with 0 ≤ K < N.
    pub fn parse(s: &str) -> Result<Shard, BadValue> {
        let bad = || {
            BadValue(format!(
                "--shard {s}: expected K/N with 0 <= K < N (e.g. 0/16)"
            ))
        };
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let (k, n) = (
            k.trim().parse::<usize>().map_err(|_| bad())?,
            n.trim().parse::<usize>().map_err(|_| bad())?,
        );
        if n == 0 || k >= n {
            return Err(bad());
        }
        Ok(Shard { k, n })
    }

    /// The rows of a map of `rows` rows that this shard computes, in order.
    pub fn rows(self, rows: usize) -> Vec<usize> {
        (self.k..rows).step_by(self.n).collect()
    }
}

/// What a map is of: everything its rows depend on.
#[derive(Clone, Debug, PartialEq)]
pub struct Map {
    /// The preset's title, for the file's first line.
    pub title: String,
    pub params: Params,
    /// The sweep of every row; its grid is the ω axis.
    pub settings: SweepSettings,
    pub y: Axis,
    /// With a gear section: the SI columns follow every line's own.
    pub units: Option<crate::units::Scales>,
}

/// The first line of every map file.
pub fn program_line() -> String {
    format!("# hypoid {} map", env!("CARGO_PKG_VERSION"))
}

/// The prefix of the shard line, the one `#` line that differs between the
/// shards of one map.
pub const SHARD_LINE: &str = "# shard: ";

impl Map {
    /// The parameters of row `r`.
    pub fn row_params(&self, r: usize) -> Params {
        let mut p = self.params.clone();
        p.set(self.y.param, self.y.value(r));
        p
    }

    /// Lines in one row: both sweeps.
    pub fn lines_per_row(&self) -> usize {
        2 * self.settings.grid.len()
    }

    /// One sweep of row `r`; `None` when cancelled.
    pub fn solve(
        &self,
        r: usize,
        dir: Direction,
        cancel: &dyn Fn() -> bool,
    ) -> Option<Vec<SweepPoint>> {
        let params = self.row_params(r);
        let mut pts = Vec::with_capacity(self.settings.grid.len());
        run(&params, &self.settings, dir, cancel, &mut |p| {
            pts.push(p);
            ControlFlow::Continue(())
        });
        let whole = pts.len() == self.settings.grid.len()
            && pts.iter().all(|p| p.status != Status::Cancelled);
        whole.then_some(pts)
    }

    /// The `#` lines a map file starts with, without line ends; the shard
    /// line only for a part of a sharded map.
    pub fn meta(&self, shard: Shard) -> Vec<String> {
        let one_line = |s: &str| s.replace(|c: char| c.is_control(), " ");
        let g = self.settings.grid;
        let mut lines = vec![
            program_line(),
            format!("# title: {}", one_line(&self.title)),
            format!("# y: {} ({} rows)", self.y.spec(), self.y.len()),
            format!(
                "# x: omega={}:{}:{} ({} points)",
                g.from,
                g.to,
                g.step,
                g.len()
            ),
            format!(
                "# params: {}",
                serde_json::to_string(&self.params).expect("parameters serialize")
            ),
            format!(
                "# settings: {}",
                serde_json::to_string(&self.settings).expect("settings serialize")
            ),
        ];
        if let Some(u) = &self.units {
            lines.push(format!(
                "# units: si (ωn = {} rad/s, k1m·b = {} N, b = {} m, {} pinion teeth)",
                u.omega_n, u.force, u.length, u.teeth
            ));
        }
        if shard.n > 1 {
            lines.push(format!("{SHARD_LINE}{}/{}", shard.k, shard.n));
        }
        lines
    }

    /// The first violated constraint of the ω grid and the settings (one
    /// violation, "invalid settings: …"), the y axis, or the map's size.
    pub fn validate(&self) -> Result<(), Vec<Violation>> {
        if let Err(e) = self.settings.validate() {
            let message = format!("invalid settings: {}", Violation::joined(&e));
            return Err(vec![Violation::between(&e[0].fields, message)]);
        }
        self.y.validate(&self.params)?;
        let cells = self.y.len() as f64 * self.settings.grid.len() as f64;
        if cells > MAX_CELLS as f64 {
            return Err(vec![Violation::between(
                &["y", "grid"],
                format!(
                    "{} rows × {} frequencies: more than the limit of {MAX_CELLS} cells",
                    self.y.len(),
                    self.settings.grid.len()
                ),
            )]);
        }
        Ok(())
    }
}

/// Most cells of one map (a 1000 × 1000 map streams to its file in a few
/// hours on one core; a typo in a step should not ask for days).
pub const MAX_CELLS: usize = 10_000_000;

/// (defined with the columns it fills, in `export`: the table's `<>` too)
pub use crate::export::differ;

pub use file::{header, json_head, json_meta, row_csv, row_json, rows_columns};

#[cfg(test)]
mod tests;
