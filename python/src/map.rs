//! A map over ω and a second parameter, as `hypoid map` gives it: the same
//! request resolved by the core (`Map::resolve`), the same pool of rows,
//! the same lines, in the CLI's order; Ctrl-C stops the pool.

use crate::basins::threads;
use crate::case::{Case, invalid, setting_texts};
use crate::columns::Table;
use crate::run::interruptible;
use hypoid_core::map::{self, Axis, Map, MapError, pool};
use hypoid_core::{Grid, Violation, short};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::ops::ControlFlow;

/// `y`: `"rk=0.25:2:0.05"` or `("rk", 0.25, 2.0, 0.05)`, read as the
/// CLI's `--y` (the tuple's numbers written in their round-trip form).
fn axis(y: &Bound<'_, PyAny>) -> PyResult<Axis> {
    let spec = match y.extract::<String>() {
        Ok(spec) => spec,
        Err(_) => {
            let (name, from, to, step): (String, f64, f64, f64) = y.extract().map_err(|_| {
                invalid("y: expected \"NAME=FROM:TO:STEP\" or (name, from, to, step)")
            })?;
            format!("{name}={from:?}:{to:?}:{step:?}")
        }
    };
    Axis::parse(&spec).map_err(|e| invalid(format!("y={spec}: {e}")))
}

impl Case {
    /// The map of `y` over `x` (the preset's grid by default), checked as
    /// `hypoid map` checks it, each refusal naming its keyword.
    fn map_of(
        &self,
        y: Axis,
        x: Option<(f64, f64, f64)>,
        (units, settings): (&str, &[(String, String)]),
    ) -> PyResult<Map> {
        // (checked here first, so that the message names x)
        if let Some((from, to, step)) = x {
            Grid { from, to, step }.validate().map_err(|e| {
                let (a, b, c) = (short(from), short(to), short(step));
                invalid(format!("x=({a}, {b}, {c}): {}", Violation::joined(&e)))
            })?;
        }
        let scales = self.scales(units)?;
        let settings = |_: &hypoid_core::Preset| Ok((self.settings_of(x, settings)?, scales));
        Map::resolve(&self.name, self.preset.clone(), y, settings).map_err(|e| match e {
            MapError::Unsettable(e) => invalid(format!("y={}=…: {e}", y.param.name())),
            MapError::Settings(e) => e,
            MapError::Axis(e) => invalid(format!("y={}", Violation::joined(&e))),
            MapError::Map(e) => invalid(format!("y × x: {}", Violation::joined(&e))),
        })
    }
}

#[pymethods]
impl Case {
    /// Both sweeps at every value of the parameter `y` (`"rk=0.25:2:0.05"`
    /// or `("rk", 0.25, 2.0, 0.05)`) over `x` = (from, to, step) of ω:
    /// the rows of `hypoid map`, y first, then the sweep's columns, then
    /// hysteresis. Ctrl-C stops it (KeyboardInterrupt).
    #[pyo3(signature = (y, x=None, threads=None, progress=false, units="model", **settings))]
    fn map(
        &self,
        py: Python<'_>,
        y: &Bound<'_, PyAny>,
        x: Option<(f64, f64, f64)>,
        threads: Option<u32>,
        progress: bool,
        units: &str,
        settings: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Table> {
        let texts = setting_texts(settings)?;
        let m = self.map_of(axis(y)?, x, (units, &texts))?;
        let threads = self::threads(threads)?;
        let rows: Vec<usize> = (0..m.y.len()).collect();
        let solved = interruptible(py, progress.then_some("map"), |w| {
            w.total(rows.len() as u64);
            let mut solved = Vec::with_capacity(rows.len());
            let cancel = || w.stopped();
            pool::solve_rows(
                &m,
                &rows,
                threads,
                "hypoid-map",
                &cancel,
                &mut |r, (up, down)| {
                    solved.push((r, up, down));
                    w.tick();
                    ControlFlow::Continue(())
                },
            );
            solved
        })?;
        let cols = map::rows_columns(&m, &solved).map_err(invalid)?;
        Ok(Table::new(py, cols)?.with_json_meta(&map::json_meta(&m)))
    }
}
