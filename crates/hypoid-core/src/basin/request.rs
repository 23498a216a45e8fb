//! What a request for basins is checked and completed with, for every
//! caller (the CLI's flags, Python's keywords): the frequency, the ω grid
//! of a stability run, the size of a grid of initial states, the settings,
//! the census around the range and the default box. Each refusal names its
//! field; the caller words it as its flag or keyword.

use super::{BasinSettings, BranchOrbit, Census, default_box};
use crate::model::Params;
use crate::preset::Preset;
use crate::sweep::{Grid, Metrics, SweepSettings};
use crate::violation::short;
use std::ops::RangeInclusive;

/// Most cells of one run of basins (a 2000 × 2000 grid: minutes on a few
/// cores; a typo in a step should not ask for days).
pub const MAX_CELLS: usize = 4_000_000;

/// The counts a basin request takes, as the CLI's flags and Python's
/// keywords take them: worker threads, periods a trajectory is followed,
/// random initial states.
pub const THREADS: RangeInclusive<u64> = 1..=1024;
pub const FOLLOW_PERIODS: RangeInclusive<u64> = 1..=100_000;
pub const SAMPLES: RangeInclusive<u64> = 1..=10_000_000;

/// The sweeps' settings of a basin request on `preset`: its grid, the
/// defaults (identification and the continuation's starts use them).
pub fn sweep_of(preset: &Preset) -> SweepSettings {
    SweepSettings {
        grid: preset.grid,
        ..SweepSettings::default()
    }
}

/// Why an ω is not a frequency, if it is not.
pub fn check_omega(omega: f64) -> Result<(), &'static str> {
    if omega.is_finite() && omega > 0.0 {
        Ok(())
    } else {
        Err("ω must be a finite number > 0")
    }
}

/// A refused field of a request: `field` (from, to, step), its value and
/// why, with the other fields it mentions named by the caller.
#[derive(Clone, Debug, PartialEq)]
pub struct Refused {
    pub field: &'static str,
    pub value: f64,
    pub why: String,
}

impl Refused {
    /// `{name(field)} {value}: {why}`, as the CLI and Python word it.
    pub fn message(&self, name: impl Fn(&str) -> String) -> String {
        format!("{} {}: {}", name(self.field), short(self.value), self.why)
    }
}

/// The ω grid of a stability run: `default`'s fields where not given,
/// checked (`name` words a field in the reasons, e.g. `--from`).
pub fn omega_grid(
    default: Grid,
    (from, to, step): (Option<f64>, Option<f64>, Option<f64>),
    name: impl Fn(&str) -> String,
) -> Result<Grid, Refused> {
    let grid = Grid {
        from: from.unwrap_or(default.from),
        to: to.unwrap_or(default.to),
        step: step.unwrap_or(default.step),
    };
    let bad = |field, value, why: String| Err(Refused { field, value, why });
    if let Err(why) = check_omega(grid.from) {
        return bad("from", grid.from, why.into());
    }
    if !(grid.to.is_finite() && grid.to >= grid.from) {
        let why = format!("must be finite and at least {}", name("from"));
        return bad("to", grid.to, why);
    }
    if !(grid.step.is_finite() && grid.step > 0.0) {
        return bad("step", grid.step, "must be a finite number > 0".into());
    }
    if grid.len() > crate::map::MAX_ROWS {
        let why = format!(
            "{} frequencies: more than {}",
            grid.len(),
            crate::map::MAX_ROWS
        );
        return bad("step", grid.step, why);
    }
    Ok(grid)
}

/// The cells of `rows` rows of `p`, where they are more than
/// [`MAX_CELLS`].
pub fn too_many_cells(p: &Grid, rows: usize) -> Option<usize> {
    let cells = p.len() * rows;
    (cells > MAX_CELLS).then_some(cells)
}

/// The box given, each axis not given drawn around the motions `known`.
pub fn the_box(
    (p, v): (Option<Grid>, Option<Grid>),
    known: &[Metrics],
    omega: f64,
) -> (Grid, Grid) {
    let (dp, dv) = default_box(known, omega);
    (p.unwrap_or(dp), v.unwrap_or(dv))
}

impl BasinSettings {
    /// The settings of a request: the case's sweep settings, the periods a
    /// trajectory is followed, the threads; early termination on.
    pub fn of(sweep: &SweepSettings, max_periods: u32, threads: usize) -> BasinSettings {
        BasinSettings {
            sweep: sweep.clone(),
            max_periods,
            threads,
            early: true,
        }
    }
}

impl Census {
    /// The census over `s`'s grid widened to hold `lo..=hi`: what the
    /// orbits at ω, the attractors' branches and the default box of a
    /// request over that range come from.
    pub fn around(
        params: &Params,
        s: &SweepSettings,
        (lo, hi): (f64, f64),
        cancel: &(dyn Fn() -> bool + Sync),
    ) -> Census {
        let g = s.grid;
        let sweep = SweepSettings {
            grid: Grid {
                from: g.from.min(lo),
                to: g.to.max(hi),
                step: g.step,
            },
            ..s.clone()
        };
        Census::new(params, &sweep, cancel)
    }
}

impl Census {
    /// The box of a request at `omega`: the axes `given`, the others drawn
    /// around the motions known there (the sweeps' and `orbits`).
    pub fn box_for(
        &self,
        omega: f64,
        given: (Option<Grid>, Option<Grid>),
        orbits: &[BranchOrbit],
    ) -> (Grid, Grid) {
        match given {
            (Some(p), Some(v)) => (p, v),
            _ => the_box(given, &self.known((omega, omega), orbits), omega),
        }
    }

    /// The box of a stability run over `grid`: one box for the whole range
    /// (the same initial states at every ω), around every motion known
    /// over it, its speeds those at the top.
    pub fn box_along(&self, grid: &Grid, given: (Option<Grid>, Option<Grid>)) -> (Grid, Grid) {
        the_box(given, &self.known((grid.from, grid.to), &[]), grid.to)
    }
}

/// `FROM:TO:STEP (N nodes)`, as the flags take a span and the files say it.
pub fn span_text(g: &Grid) -> String {
    format!("{}:{}:{} ({} nodes)", g.from, g.to, g.step, g.len())
}

/// What a run of attractors was (the `extra` of its meta): ω, the box,
/// the random states `draw = Some((n, seed))` if drawn, the periods.
pub fn attractors_extra(
    omega: f64,
    (p, v): (Grid, Grid),
    draw: Option<(u64, u64)>,
    follow_periods: u32,
) -> serde_json::Value {
    serde_json::json!({
        "omega": omega, "p": span_text(&p), "v": span_text(&v),
        "samples": draw.map(|d| d.0), "seed": draw.map(|d| d.1),
        "follow_periods": follow_periods,
    })
}

/// What a run of basins was (the `extra` of its meta).
pub fn basins_extra(omega: f64, (p, v): (Grid, Grid), follow_periods: u32) -> serde_json::Value {
    serde_json::json!({
        "omega": omega, "p": span_text(&p), "v": span_text(&v), "follow_periods": follow_periods,
    })
}

/// What a stability run was (the `extra` of its meta).
pub fn stability_extra(
    grid: &Grid,
    (p, v): (Grid, Grid),
    (samples, seed): (u64, u64),
    follow_periods: u32,
) -> serde_json::Value {
    serde_json::json!({
        "omega": format!("{}:{}:{}", grid.from, grid.to, grid.step),
        "p": span_text(&p), "v": span_text(&v), "samples": samples, "seed": seed,
        "follow_periods": follow_periods,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_omega_grid_is_refused_by_the_field_at_fault() {
        let d = Grid::default();
        let flag = |f: &str| format!("--{f}");
        let e = omega_grid(d, (Some(1.0), Some(0.5), None), flag).unwrap_err();
        assert_eq!(
            e.message(flag),
            "--to 0.5: must be finite and at least --from"
        );
        let e = omega_grid(d, (None, None, Some(1e-9)), flag).unwrap_err();
        assert_eq!(e.field, "step");
        assert!(e.why.contains("frequencies: more than"), "{e:?}");
        let g = omega_grid(d, (Some(0.6), None, None), flag).unwrap();
        assert_eq!((g.from, g.to, g.step), (0.6, d.to, d.step));
        assert_eq!(check_omega(0.0), Err("ω must be a finite number > 0"));
        assert!(check_omega(f64::NAN).is_err() && check_omega(0.85).is_ok());
    }
}
