//! A result's columns as numpy arrays: floats and integers moved into
//! arrays without a copy, names and flags as object arrays (None where a
//! value is missing, as the CSV's empty cell). A table carries what made
//! it (`meta`, as the CLI's JSON `meta`) and the tables that come with it
//! (`parts`: a continuation's events, say).

use hypoid_core::export::Meta;
use hypoid_core::export::columns::{Column, Columns};
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// A table of named columns, in the CSV's order, with the CSV's names.
#[pyclass(frozen, module = "hypoid")]
pub struct Table {
    /// name → read-only numpy array
    pub(crate) arrays: Py<PyDict>,
    /// each column's type, in order (numpy's object arrays do not say)
    pub(crate) kinds: Vec<(String, Kind)>,
    pub(crate) rows: usize,
    /// `meta` as JSON, parsed when asked for
    meta: Option<String>,
    /// name → Table
    parts: Py<PyDict>,
}

/// A column's type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Float,
    Int,
    Bool,
    Text,
}

impl Table {
    pub fn new(py: Python<'_>, cols: Columns) -> PyResult<Table> {
        let numpy = py.import("numpy")?;
        let arrays = PyDict::new(py);
        let rows = cols.first().map_or(0, |c| c.1.len());
        let mut kinds = Vec::with_capacity(cols.len());
        for (name, col) in cols {
            kinds.push((
                name.clone(),
                match col {
                    Column::Float(_) => Kind::Float,
                    Column::Int(_) => Kind::Int,
                    Column::Bool(_) => Kind::Bool,
                    Column::Text(_) => Kind::Text,
                },
            ));
            let array = match col {
                Column::Float(v) => v.into_pyarray(py).into_any(),
                Column::Int(v) => v.into_pyarray(py).into_any(),
                Column::Bool(v) => objects(&numpy, PyList::new(py, v)?)?,
                Column::Text(v) => objects(&numpy, PyList::new(py, v)?)?,
            };
            // results are read, not edited in place: a copy is one call away
            array.call_method1("setflags", (false,))?;
            arrays.set_item(name, array)?;
        }
        Ok(Table {
            arrays: arrays.unbind(),
            kinds,
            rows,
            meta: None,
            parts: PyDict::new(py).unbind(),
        })
    }

    /// The table with what made it.
    pub fn with_meta(mut self, meta: &Meta) -> Table {
        self.meta = Some(serde_json::to_string(meta).expect("meta serializes"));
        self
    }

    /// The table with what made it, as a JSON meta of its own (a map's).
    pub fn with_json_meta(mut self, meta: &serde_json::Value) -> Table {
        self.meta = Some(meta.to_string());
        self
    }

    /// The table with another that comes with it, as `table.<name>`.
    pub fn with_part(self, py: Python<'_>, name: &str, part: Table) -> PyResult<Table> {
        self.parts.bind(py).set_item(name, Py::new(py, part)?)?;
        Ok(self)
    }
}

fn objects<'py>(
    numpy: &Bound<'py, PyModule>,
    list: Bound<'py, PyList>,
) -> PyResult<Bound<'py, PyAny>> {
    let kw = PyDict::new(numpy.py());
    kw.set_item("dtype", "object")?;
    numpy.call_method("array", (list,), Some(&kw))
}

#[pymethods]
impl Table {
    /// The columns: a new dict of read-only numpy arrays.
    fn to_numpy<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.arrays.bind(py).copy()
    }

    /// The columns as a pandas DataFrame (pandas is not a dependency:
    /// it is imported here).
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        py.import("pandas")?
            .getattr("DataFrame")?
            .call1((self.to_numpy(py)?,))
    }

    /// The column names, in order.
    #[getter]
    fn columns(&self, py: Python<'_>) -> Vec<String> {
        self.arrays
            .bind(py)
            .keys()
            .iter()
            .map(|k| k.to_string())
            .collect()
    }

    /// What made it, as the CLI's JSON `meta`: program, preset, title,
    /// params, settings and what else was asked (`extra`); None where
    /// nothing is recorded.
    #[getter]
    fn meta<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        match &self.meta {
            Some(json) => py.import("json")?.call_method1("loads", (json,)),
            None => Ok(py.None().into_bound(py)),
        }
    }

    /// The tables that come with this one, by name (also `table.<name>`).
    #[getter]
    fn parts<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.parts.bind(py).copy()
    }

    fn __getattr__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        self.parts.bind(py).get_item(name)?.ok_or_else(|| {
            pyo3::exceptions::PyAttributeError::new_err(format!(
                "'Table' object has no attribute '{name}'"
            ))
        })
    }

    fn __len__(&self) -> usize {
        self.rows
    }

    fn __getitem__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        self.arrays
            .bind(py)
            .get_item(name)?
            .ok_or_else(|| pyo3::exceptions::PyKeyError::new_err(name.to_string()))
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "<hypoid.Table: {} rows × {} columns>",
            self.rows,
            self.arrays.bind(py).len()
        )
    }
}
