//! A case: a preset and its parameters, as the CLI's `--preset` and
//! `--set` make it, checked the same way and refused with the same words.

use crate::columns::Table;
use crate::run::interruptible;
use hypoid_core::MAX_TRACE_SAMPLES;
use hypoid_core::export::Meta;
use hypoid_core::names::Named;
use hypoid_core::short;
use hypoid_core::spectrum::Signal;
use hypoid_core::units::Scales;
use hypoid_core::waterfall::{MAX_ORDER, waterfall_until};
use hypoid_core::{Direction, Grid, Method, ParamId, Preset, SweepSettings, Until, Violation};
use pyo3::exceptions::PyRuntimeError;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyInt};

#[pyclass(frozen, module = "hypoid")]
#[derive(Clone)]
pub struct Case {
    pub(crate) name: String,
    pub(crate) preset: Preset,
}

pub(crate) fn invalid(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

impl Case {
    /// The CLI's `meta` of an output made with `settings`.
    pub(crate) fn meta(&self, settings: &SweepSettings) -> Meta {
        Meta::new(
            &self.name,
            &self.preset.title,
            &self.preset.params,
            settings,
        )
    }

    /// The SI scales `units` asks for: `"model"` (none) or `"si"` (the
    /// preset's gear section's), as `--units` takes them.
    pub(crate) fn scales(&self, units: &str) -> PyResult<Option<Scales>> {
        let si = match units {
            "model" => false,
            "si" => true,
            _ => return Err(invalid(format!("units={units}: expected model or si"))),
        };
        self.preset
            .scales(si)
            .map_err(|why| invalid(format!("units=si: {why}")))
    }

    pub fn load(name_or_path: &str) -> PyResult<Case> {
        let (name, preset) = Preset::load(name_or_path).map_err(invalid)?;
        Ok(Case { name, preset })
    }

    /// The sweep settings the CLI's defaults give, on `omega`'s grid or the
    /// preset's, with `settings` (`rtol=1e-10`, `settle="auto"`, …: the
    /// CLI's solver flags by their names) applied.
    pub(crate) fn settings(
        &self,
        omega: Option<(f64, f64, f64)>,
        settings: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<SweepSettings> {
        self.settings_of(omega, &setting_texts(settings)?)
    }

    /// [`Case::settings`] with the settings as text already (what a call
    /// that solves off the GIL holds).
    pub(crate) fn settings_of(
        &self,
        omega: Option<(f64, f64, f64)>,
        settings: &[(String, String)],
    ) -> PyResult<SweepSettings> {
        let grid = match omega {
            Some((from, to, step)) => Grid { from, to, step },
            None => self.preset.grid,
        };
        let mut s = SweepSettings {
            grid,
            ..SweepSettings::default()
        };
        for (key, value) in settings {
            s.assign(key, value)
                .map_err(|e| invalid(format!("{key}={value}: {e}")))?;
        }
        s.validate()
            .map_err(|e| invalid(format!("invalid settings: {}", Violation::joined(&e))))?;
        Ok(s)
    }
}

/// Keyword settings as (name, text) pairs, the values as `--flag` takes
/// them.
pub(crate) fn setting_texts(d: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<(String, String)>> {
    d.into_iter()
        .flat_map(|d| d.iter())
        .map(|(k, v)| Ok((k.extract()?, as_text(&v)?)))
        .collect()
}

/// The sweep directions a `direction` names.
pub(crate) fn directions(direction: &str) -> PyResult<&'static [Direction]> {
    match direction {
        "up" => Ok(&[Direction::Up]),
        "down" => Ok(&[Direction::Down]),
        "both" => Ok(&[Direction::Up, Direction::Down]),
        _ => Err(invalid(format!(
            "direction `{direction}`: expected up, down or both"
        ))),
    }
}

/// A value as `--set` would take it: numbers in their shortest round-trip
/// form, so the parameter is the very f64 given.
fn as_text(v: &Bound<'_, PyAny>) -> PyResult<String> {
    if v.is_instance_of::<PyBool>() {
        return Err(invalid("a value is a number or a name, not a bool"));
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(v.extract::<i128>()?.to_string());
    }
    if let Ok(x) = v.extract::<f64>() {
        return Ok(format!("{x:?}"));
    }
    v.extract::<String>()
}

#[pymethods]
impl Case {
    /// The preset's name or path, as loaded.
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    #[getter]
    fn title(&self) -> &str {
        &self.preset.title
    }

    /// The model's parameters: `model` (its variant's name) and every
    /// numeric parameter by name.
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let p = &self.preset.params;
        d.set_item("model", p.model.name())?;
        for &id in ParamId::ALL {
            d.set_item(id.name(), p.get(id))?;
        }
        Ok(d)
    }

    /// A copy with parameters changed, e.g. `case.with_(rk=1.5,
    /// model="ltv")`; a bad name or value raises ValueError, in the CLI's
    /// words.
    #[pyo3(signature = (**changes))]
    fn with_(&self, changes: Option<&Bound<'_, PyDict>>) -> PyResult<Case> {
        let mut out = self.clone();
        for (k, v) in changes.into_iter().flat_map(|d| d.iter()) {
            let key: String = k.extract()?;
            let kv = format!("{key}={}", as_text(&v)?);
            let at = |e: &dyn std::fmt::Display| invalid(format!("{kv}: {e}"));
            let id = out.preset.params.assign(&kv).map_err(|e| at(&e))?;
            if let Some(id) = id {
                out.preset.settable(id).map_err(|e| at(&e.message))?;
            }
        }
        out.preset
            .params
            .validate()
            .map_err(|e| invalid(format!("invalid parameters: {}", Violation::joined(&e))))?;
        Ok(out)
    }

    /// Both sweeps (or one: `direction="up"` / `"down"`) over `omega` =
    /// (from, to, step), the preset's grid by default. The result's columns
    /// are `hypoid sweep`'s CSV columns, up sweep first. `settings` are the
    /// CLI's solver flags by their names (`rtol=1e-10`, `settle=40`,
    /// `down_start="up-end"`, `max_evals=…`). The GIL is released while it
    /// runs; `progress=True` draws a bar on standard error (tqdm's where
    /// installed).
    #[pyo3(signature = (omega=None, direction="both", method="shoot", progress=false, units="model", **settings))]
    fn sweep(
        &self,
        py: Python<'_>,
        omega: Option<(f64, f64, f64)>,
        direction: &str,
        method: &str,
        progress: bool,
        units: &str,
        settings: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Table> {
        let scales = self.scales(units)?;
        let mut s = self.settings(omega, settings)?;
        s.method = Method::parse(method)
            .ok_or_else(|| invalid(format!("method `{method}`: expected {}", Method::choices())))?;
        let dirs = directions(direction)?;
        let params = &self.preset.params;
        let points = interruptible(py, progress.then_some("sweep"), |w| {
            w.total((s.grid.len() * dirs.len()) as u64);
            let until = Until {
                cancel: &|| w.stopped(),
                seen: &|| w.tick(),
            };
            hypoid_core::collect_in(params, &s, dirs, until)
        })?;
        let cols = hypoid_core::export::sweep_columns(&points, scales.as_ref()).map_err(invalid)?;
        Ok(Table::new(py, cols)?.with_meta(&self.meta(&s)))
    }

    /// The time history at `omega` from rest: `periods` excitation periods
    /// of its steady state, `samples` a period (and every contact switch),
    /// as `hypoid trace` gives them: columns t, p, v, f.
    #[pyo3(signature = (omega, periods=3, samples=200, progress=false, units="model", **settings))]
    fn trace(
        &self,
        py: Python<'_>,
        omega: f64,
        periods: u32,
        samples: u32,
        progress: bool,
        units: &str,
        settings: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Table> {
        let scales = self.scales(units)?;
        if !(omega.is_finite() && omega > 0.0) {
            return Err(invalid(format!("omega {}: must be > 0", short(omega))));
        }
        if periods == 0 || samples == 0 {
            return Err(invalid("periods and samples: each at least 1"));
        }
        let total = u64::from(periods) * u64::from(samples);
        if total > MAX_TRACE_SAMPLES {
            return Err(invalid(format!(
                "periods={periods} × samples={samples} = {total} samples, more than the limit of {MAX_TRACE_SAMPLES}"
            )));
        }
        let s = self.settings(None, settings)?;
        let params = &self.preset.params;
        let per = samples as usize;
        let traced = interruptible(py, progress.then_some("trace"), |w| {
            hypoid_core::trace(params, &s, omega, None, periods, per, &|| w.stopped())
        })?;
        let (_, tr) = traced.map_err(|st| {
            PyRuntimeError::new_err(format!(
                "ω = {}: the solution failed ({})",
                short(omega),
                st.name()
            ))
        })?;
        let cols = hypoid_core::export::trace_columns(&tr, scales.as_ref()).map_err(invalid)?;
        let mut meta = self.meta(&s);
        meta.extra = Some(serde_json::json!({
            "omega": omega, "periods": periods, "samples": samples, "branch": None::<&str>,
        }));
        Ok(Table::new(py, cols)?.with_meta(&meta))
    }

    /// The order waterfall: every order of the mesh frequency up to
    /// `orders` at every point of the sweeps, of the mesh force (`"f"`) or
    /// the displacement (`"p"`), as `hypoid waterfall` gives it.
    #[pyo3(signature = (omega=None, direction="both", signal="f", orders=6.0, progress=false, units="model", **settings))]
    fn waterfall(
        &self,
        py: Python<'_>,
        omega: Option<(f64, f64, f64)>,
        direction: &str,
        signal: &str,
        orders: f64,
        progress: bool,
        units: &str,
        settings: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Table> {
        let scales = self.scales(units)?;
        let s = self.settings(omega, settings)?;
        let dirs = directions(direction)?;
        let name = signal;
        let signal = match signal {
            "f" => Signal::Force,
            "p" => Signal::Displacement,
            _ => return Err(invalid(format!("signal `{signal}`: expected f or p"))),
        };
        if !(1.0..=MAX_ORDER).contains(&orders) {
            return Err(invalid(format!(
                "orders {}: the top order must be from 1 to {MAX_ORDER}",
                short(orders)
            )));
        }
        let params = &self.preset.params;
        let lines = interruptible(py, progress.then_some("waterfall"), |w| {
            w.total((s.grid.len() * dirs.len()) as u64);
            let until = Until {
                cancel: &|| w.stopped(),
                seen: &|| w.tick(),
            };
            waterfall_until(params, &s, dirs, (signal, orders), until)
        })?;
        let cols = hypoid_core::export::waterfall_columns(&lines, signal, scales.as_ref())
            .map_err(invalid)?;
        let mut meta = self.meta(&s);
        meta.extra = Some(serde_json::json!({ "signal": name, "orders": orders }));
        Ok(Table::new(py, cols)?.with_meta(&meta))
    }

    fn __repr__(&self) -> String {
        format!("<hypoid.Case {}: {}>", self.name, self.preset.title)
    }
}
