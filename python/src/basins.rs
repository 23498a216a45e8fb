//! Attractors, basins and basin stability of a case, as `hypoid
//! attractors`, `basins` and `stability` give them: the same census, box,
//! settings and rows (the core's), each refusal naming the keyword.

use crate::case::{Case, invalid};
use crate::columns::Table;
use crate::run::interruptible;
use hypoid_core::basin::{self, BasinSettings, Basins, Census, Progress};
use hypoid_core::export;
use hypoid_core::{Direction, Grid, short};
use pyo3::prelude::*;
use std::ops::{ControlFlow, RangeInclusive};

/// `(from, to, step)`, as Python gives a span.
type Span = (f64, f64, f64);

/// A span of initial states given as `name=(from, to, step)`, checked.
pub(crate) fn span(name: &str, given: Option<Span>) -> PyResult<Option<Grid>> {
    given
        .map(|(from, to, step)| {
            basin::check_span(Grid { from, to, step }).map_err(|why| {
                let (a, b, c) = (short(from), short(to), short(step));
                invalid(format!("{name}=({a}, {b}, {c}): {why}"))
            })
        })
        .transpose()
}

/// A count keyword within its range (the core's, which the CLI's flag
/// takes too).
pub(crate) fn count<T: Into<u64> + Copy>(
    name: &str,
    n: T,
    range: RangeInclusive<u64>,
) -> PyResult<T> {
    let v = n.into();
    if range.contains(&v) {
        Ok(n)
    } else {
        let (lo, hi) = (range.start(), range.end());
        Err(invalid(format!("{name}={v}: must be from {lo} to {hi}")))
    }
}

/// The threads asked for (as `--threads`), or every core.
pub(crate) fn threads(given: Option<u32>) -> PyResult<usize> {
    match given {
        Some(n) => Ok(count("threads", n, basin::THREADS)? as usize),
        None => Ok(std::thread::available_parallelism().map_or(1, std::num::NonZero::get)),
    }
}

fn check_omega(omega: f64) -> PyResult<()> {
    basin::check_omega(omega).map_err(|why| invalid(format!("omega={}: {why}", short(omega))))
}

impl Case {
    /// The settings of a basin request, as the CLI's box flags give them.
    fn basin_settings(
        &self,
        follow_periods: u32,
        threads_: Option<u32>,
    ) -> PyResult<BasinSettings> {
        let follow = count("follow_periods", follow_periods, basin::FOLLOW_PERIODS)?;
        let sweep = basin::sweep_of(&self.preset);
        Ok(BasinSettings::of(&sweep, follow, threads(threads_)?))
    }

    /// The attractors (and cells) at `omega`, as `hypoid attractors` and
    /// `hypoid basins` find them, and the box they were found in.
    fn found(
        &self,
        py: Python<'_>,
        (omega, given): (f64, (Option<Grid>, Option<Grid>)),
        draw: Option<(u64, u64)>,
        s: &BasinSettings,
        label: Option<&str>,
    ) -> PyResult<(Basins, (Grid, Grid))> {
        let params = &self.preset.params;
        interruptible(py, label, |w| {
            let census = Census::around(params, &s.sweep, (omega, omega), &|| w.stopped());
            let orbits = census.orbits_at(omega);
            let boxes = census.box_for(omega, given, &orbits);
            let (p, v) = boxes;
            w.total(draw.map_or(p.len() * v.len(), |d| d.0 as usize) as u64);
            let mut on_batch = |b: &Basins| {
                w.done(b.done as u64);
                ControlFlow::Continue(())
            };
            let mut watch = Progress {
                cancel: &|| w.stopped(),
                on_batch: &mut on_batch,
            };
            let drawn = draw.map(|(n, seed)| (n as usize, seed));
            let found = census.basins_among(s, (omega, boxes), &orbits, drawn, &mut watch);
            (found, boxes)
        })
    }
}

#[pymethods]
impl Case {
    /// Every attractor at `omega` in a box of initial states (`p`, `v`:
    /// (from, to, step); None: drawn around the motions known at ω), from
    /// the grid's nodes or `samples` random states, and the unstable
    /// orbits there: the rows of `hypoid attractors`.
    #[pyo3(signature = (omega, p=None, v=None, samples=None, seed=1, follow_periods=120, threads=None, progress=false))]
    #[allow(clippy::too_many_arguments)]
    fn attractors(
        &self,
        py: Python<'_>,
        omega: f64,
        p: Option<Span>,
        v: Option<Span>,
        samples: Option<u64>,
        seed: u64,
        follow_periods: u32,
        threads: Option<u32>,
        progress: bool,
    ) -> PyResult<Table> {
        check_omega(omega)?;
        let given = (span("p", p)?, span("v", v)?);
        if let Some(n) = samples {
            count("samples", n, basin::SAMPLES)?;
        }
        let s = self.basin_settings(follow_periods, threads)?;
        let draw = samples.map(|n| (n, seed));
        let label = progress.then_some("attractors");
        let (found, boxes) = self.found(py, (omega, given), draw, &s, label)?;
        let mut meta = self.meta(&s.sweep);
        meta.extra = Some(basin::attractors_extra(omega, boxes, draw, s.max_periods));
        let cols = export::attractors_columns(&found.attractors).map_err(invalid)?;
        Ok(Table::new(py, cols)?.with_meta(&meta))
    }

    /// Every node of the grid of initial states (`p`, `v` as for
    /// `attractors`) labelled by the attractor it settles on: the cells of
    /// `hypoid basins`, v outer, p inner; `.attractors`: the attractors.
    #[pyo3(signature = (omega, p=None, v=None, follow_periods=120, threads=None, progress=false))]
    #[allow(clippy::too_many_arguments)]
    fn basins(
        &self,
        py: Python<'_>,
        omega: f64,
        p: Option<Span>,
        v: Option<Span>,
        follow_periods: u32,
        threads: Option<u32>,
        progress: bool,
    ) -> PyResult<Table> {
        check_omega(omega)?;
        let given = (span("p", p)?, span("v", v)?);
        if let (Some(p), Some(v)) = given
            && let Some(cells) = basin::too_many_cells(&p, v.len())
        {
            return Err(invalid(format!(
                "p × v: {cells} cells, more than the limit of {}; take coarser steps",
                basin::MAX_CELLS
            )));
        }
        let s = self.basin_settings(follow_periods, threads)?;
        let label = progress.then_some("basins");
        let (found, boxes) = self.found(py, (omega, given), None, &s, label)?;
        let mut meta = self.meta(&s.sweep);
        meta.extra = Some(basin::basins_extra(omega, boxes, s.max_periods));
        let attractors = export::attractors_columns(&found.attractors).map_err(invalid)?;
        let attractors = Table::new(py, attractors)?.with_meta(&meta);
        let cells = export::basins_columns(&found).map_err(invalid)?;
        Table::new(py, cells)?
            .with_meta(&meta)
            .with_part(py, "attractors", attractors)
    }

    /// Basin stability along ω (`omega` = (from, to, step), the preset's
    /// grid by default): each attractor's share of the same `samples`
    /// random states of one box at every ω, as `hypoid stability` gives it.
    #[pyo3(signature = (omega=None, p=None, v=None, samples=1000, seed=1, follow_periods=120, threads=None, progress=false))]
    #[allow(clippy::too_many_arguments)]
    fn stability(
        &self,
        py: Python<'_>,
        omega: Option<Span>,
        p: Option<Span>,
        v: Option<Span>,
        samples: u64,
        seed: u64,
        follow_periods: u32,
        threads: Option<u32>,
        progress: bool,
    ) -> PyResult<Table> {
        let (from, to, step) =
            omega.map_or((None, None, None), |(a, b, c)| (Some(a), Some(b), Some(c)));
        let name = |f: &str| format!("omega {f}");
        let grid = basin::omega_grid(self.preset.grid, (from, to, step), name)
            .map_err(|e| invalid(e.message(name)))?;
        let given = (span("p", p)?, span("v", v)?);
        count("samples", samples, basin::SAMPLES)?;
        let s = self.basin_settings(follow_periods, threads)?;
        let omegas = grid.omegas(Direction::Up);
        let label = progress.then_some("stability");
        let params = &self.preset.params;
        let (rows, boxes) = interruptible(py, label, |w| {
            let census = Census::around(params, &s.sweep, (grid.from, grid.to), &|| w.stopped());
            let boxes = census.box_along(&grid, given);
            w.total(omegas.len() as u64);
            let mut on_omega = |_: &Basins| {
                w.tick();
                ControlFlow::Continue(())
            };
            let draw = (samples as usize, seed);
            let rows = census.stability(&s, (&omegas, boxes), draw, &|| w.stopped(), &mut on_omega);
            (rows, boxes)
        })?;
        let mut meta = self.meta(&s.sweep);
        meta.extra = Some(basin::stability_extra(
            &grid,
            boxes,
            (samples, seed),
            s.max_periods,
        ));
        let cols = export::stability_columns(&rows).map_err(invalid)?;
        Ok(Table::new(py, cols)?.with_meta(&meta))
    }
}
