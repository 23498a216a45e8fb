//! Continuation from Python: `case.branches()` as `hypoid continue`,
//! `case.boundaries()` as `hypoid boundaries`. The requests are checked and
//! made into runs by the core (`hypoid_core::request`), as the CLI's are;
//! a refusal names the keyword (`max_step=-1: …`).

use crate::case::{Case, invalid};
use crate::columns::Table;
use crate::run::interruptible;
use hypoid_core::export;
use hypoid_core::names::Named;
use hypoid_core::request::{
    BOUNDARY_KINDS, BoundariesRequest, ContinueRequest, Field, Refusal, RequestError,
};
use hypoid_core::{ContParam, ContinuationSettings, Event, MAX_EVALS, SweepSettings};
use hypoid_core::{Tolerances, Work};
use pyo3::exceptions::PyUserWarning;
use pyo3::prelude::*;
use std::ffi::CString;

/// A request's field as its keyword, with its value as given: `max_step=0.1`
/// (`lo`/`hi` for the range: `from` is a Python keyword).
fn keyword(field: Field, value: Option<&str>) -> String {
    let name = match field {
        Field::From => "lo",
        Field::To => "hi",
        f => f.name(),
    };
    value.map_or_else(|| name.to_string(), |v| format!("{name}={v}"))
}

fn refused(e: &RequestError) -> PyErr {
    invalid(e.words(&keyword))
}

/// `warnings.warn(message)`, at the caller's line.
fn warn(py: Python<'_>, message: &str) -> PyResult<()> {
    let text = CString::new(message).map_err(invalid)?;
    PyErr::warn(py, &py.get_type::<PyUserWarning>(), &text, 1)
}

fn param(name: &str) -> PyResult<ContParam> {
    ContParam::parse(name)
        .ok_or_else(|| invalid(format!("param={name}: expected {}", ContParam::choices())))
}

/// The warnings a run leaves: what the request found worth one, then why
/// it stopped short (its budget) or else found nothing, one of the two as
/// the CLI's exit says one.
fn warn_all(
    py: Python<'_>,
    found: &[Refusal],
    over: Option<String>,
    nothing: Option<String>,
) -> PyResult<()> {
    for r in found {
        warn(py, &r.words(&keyword))?;
    }
    if let Some(m) = over.or(nothing) {
        warn(py, &m)?;
    }
    Ok(())
}

/// Ticks the progress and asks the stop flag, at every continued point.
fn ticked(w: &crate::run::Watch) -> impl Fn() -> bool + '_ {
    move || {
        w.tick();
        w.stopped()
    }
}

#[pymethods]
impl Case {
    /// Every branch of periodic orbits through `param`'s range `lo`..`hi`,
    /// stable or not, as `hypoid continue` gives them: its CSV's columns,
    /// one row per point and per event; `.events` is its `--events` CSV's
    /// columns; `.meta` its JSON meta. For ω the range defaults to the
    /// preset's grid; a model parameter needs `lo` and `hi`, and is
    /// continued at the fixed frequency `omega` (default 1).
    ///
    /// Bad input raises ValueError naming the keyword. Nothing to continue
    /// (no periodic orbit to start from; the CLI exits 1) returns the empty
    /// table, its columns named, and warns (UserWarning) why. A run that
    /// reaches `max_evals` returns what was traced and warns so.
    #[pyo3(signature = (
        param="omega", lo=None, hi=None, omega=None, max_step=None, ends_only=false,
        max_points=ContinuationSettings::default().max_points,
        rtol=Tolerances::default().rtol, max_evals=MAX_EVALS, progress=false, units="model",
    ))]
    #[allow(clippy::too_many_arguments)]
    fn branches(
        &self,
        py: Python<'_>,
        param: &str,
        lo: Option<f64>,
        hi: Option<f64>,
        omega: Option<f64>,
        max_step: Option<f64>,
        ends_only: bool,
        max_points: usize,
        rtol: f64,
        max_evals: u64,
        progress: bool,
        units: &str,
    ) -> PyResult<Table> {
        let scales = self.scales(units)?;
        let request = ContinueRequest {
            param: self::param(param)?,
            from: lo,
            to: hi,
            omega,
            max_step,
            ends_only,
            max_points,
            rtol,
            max_evals,
        };
        let mut found = Vec::new();
        let run = request
            .resolve(&self.preset, &mut |r| found.push(r))
            .map_err(|e| refused(&e))?;
        let params = &self.preset.params;
        let (branches, work): (_, Work) = interruptible(py, progress.then_some("branches"), |w| {
            run.run(params, &ticked(w))
        })?;
        let cols =
            export::branches_columns(run.param, &branches, scales.as_ref()).map_err(invalid)?;
        let events = export::events_columns(run.param, run.omega, &branches).map_err(invalid)?;
        let mut meta = self.meta(&run.sweep);
        meta.extra = Some(run.extra());
        let over = run.over_budget(&work, "max_evals");
        warn_all(py, &found, over, run.nothing(&branches))?;
        let events = Table::new(py, events)?;
        Table::new(py, cols)?
            .with_meta(&meta)
            .with_part(py, "events", events)
    }

    /// The folds, period doublings and grazings of the ω-branches (over the
    /// preset's grid) continued in the model parameter `param` from `lo` to
    /// `hi`, as `hypoid boundaries` gives them: its CSV's columns, one row
    /// per curve point; `.events` is its `--events` CSV's columns (the
    /// codimension-2 points and the curves' ends); `.meta` its JSON meta.
    ///
    /// Bad input raises ValueError naming the keyword. No event to continue
    /// (the CLI exits 1) returns the empty table, its columns named, and
    /// warns (UserWarning) why; a run that reaches `max_evals` returns what
    /// was traced and warns so.
    #[pyo3(signature = (
        param, lo, hi, kinds=BOUNDARY_KINDS.iter().map(|k| k.name().to_string()).collect(),
        max_step=None, max_evals=MAX_EVALS, progress=false,
    ))]
    #[allow(clippy::too_many_arguments)]
    fn boundaries(
        &self,
        py: Python<'_>,
        param: &str,
        lo: f64,
        hi: f64,
        kinds: Vec<String>,
        max_step: Option<f64>,
        max_evals: u64,
        progress: bool,
    ) -> PyResult<Table> {
        let kinds = kinds
            .iter()
            .map(|k| {
                Event::parse(k)
                    .ok_or_else(|| invalid(format!("kinds={k}: expected {}", Event::choices())))
            })
            .collect::<PyResult<Vec<Event>>>()?;
        let request = BoundariesRequest {
            kinds,
            max_step,
            max_evals,
            ..BoundariesRequest::new(self::param(param)?, lo, hi)
        };
        let mut found = Vec::new();
        let run = request
            .resolve(&self.preset, &mut |r| found.push(r))
            .map_err(|e| refused(&e))?;
        let params = &self.preset.params;
        let (curves, work): (_, Work) = interruptible(py, progress.then_some("boundaries"), |w| {
            run.run(params, &ticked(w))
        })?;
        let cols = export::boundaries_columns(run.param, &curves).map_err(invalid)?;
        let events = export::boundary_events_columns(run.param, &curves).map_err(invalid)?;
        let mut meta = self.meta(&SweepSettings::default());
        meta.extra = Some(run.extra());
        let over = run.over_budget(&work, "max_evals");
        warn_all(py, &found, over, run.nothing(&curves))?;
        let events = Table::new(py, events)?;
        Table::new(py, cols)?
            .with_meta(&meta)
            .with_part(py, "events", events)
    }
}
