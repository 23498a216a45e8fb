//! A case: a preset and its parameters, as the CLI's `--preset` and
//! `--set` make it, checked the same way and refused with the same words.

use crate::columns::Table;
use hypoid_core::names::Named;
use hypoid_core::{Direction, Grid, Method, ParamId, Preset, SweepSettings, Violation};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

#[pyclass(frozen, module = "hypoid")]
#[derive(Clone)]
pub struct Case {
    name: String,
    preset: Preset,
}

fn invalid(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

impl Case {
    pub fn load(name_or_path: &str) -> PyResult<Case> {
        let (name, preset) = Preset::load(name_or_path).map_err(invalid)?;
        Ok(Case { name, preset })
    }

    /// The sweep settings the CLI's defaults give, on `omega`'s grid or the
    /// preset's.
    fn settings(&self, omega: Option<(f64, f64, f64)>, method: &str) -> PyResult<SweepSettings> {
        let method = Method::parse(method)
            .ok_or_else(|| invalid(format!("method `{method}`: expected {}", Method::choices())))?;
        let grid = match omega {
            Some((from, to, step)) => Grid { from, to, step },
            None => self.preset.grid,
        };
        let s = SweepSettings {
            grid,
            method,
            ..SweepSettings::default()
        };
        s.validate()
            .map_err(|e| invalid(format!("invalid settings: {}", Violation::joined(&e))))?;
        Ok(s)
    }
}

/// A value as `--set` would take it: numbers in their shortest round-trip
/// form, so the parameter is the very f64 given.
fn as_text(v: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(x) = v.extract::<f64>() {
        if v.extract::<bool>().is_ok() {
            return Err(invalid(
                "a parameter is a number or a model name, not a bool",
            ));
        }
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
    /// are `hypoid sweep`'s CSV columns, up sweep first. The GIL is released
    /// while it runs.
    #[pyo3(signature = (omega=None, direction="both", method="shoot"))]
    fn sweep(
        &self,
        py: Python<'_>,
        omega: Option<(f64, f64, f64)>,
        direction: &str,
        method: &str,
    ) -> PyResult<Table> {
        let s = self.settings(omega, method)?;
        let params = &self.preset.params;
        let points = match direction {
            "up" | "down" => {
                let dir = if direction == "up" {
                    Direction::Up
                } else {
                    Direction::Down
                };
                py.detach(|| hypoid_core::collect(params, &s, dir))
            }
            "both" => py.detach(|| {
                let (mut up, down) = hypoid_core::collect_both(params, &s);
                up.extend(down);
                up
            }),
            _ => {
                return Err(invalid(format!(
                    "direction `{direction}`: expected up, down or both"
                )));
            }
        };
        let cols = hypoid_core::export::sweep_columns(&points, None).map_err(invalid)?;
        Table::new(py, cols)
    }

    fn __repr__(&self) -> String {
        format!("<hypoid.Case {}: {}>", self.name, self.preset.title)
    }
}
