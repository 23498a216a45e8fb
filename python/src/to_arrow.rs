//! A table to Arrow and polars: `to_arrow()` gives an object with the Arrow
//! PyCapsule protocol (`pyarrow.table(x)`, `polars.DataFrame(x)`,
//! `duckdb.arrow(x)` read it), and the table itself has the protocol too.

use crate::arrow::{self, Values};
use crate::columns::{Kind, Table};
use arrow_array::RecordBatch;
use numpy::PyReadonlyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyCapsule;

/// A table's columns in Arrow's layout, exported again at every request.
#[pyclass(frozen, module = "hypoid")]
pub struct ArrowTable {
    batch: RecordBatch,
}

fn arrow_error(e: arrow_schema::ArrowError) -> PyErr {
    PyValueError::new_err(format!("arrow: {e}"))
}

impl Table {
    /// The columns read out of their numpy arrays.
    fn batch(&self, py: Python<'_>) -> PyResult<RecordBatch> {
        let arrays = self.arrays.bind(py);
        let mut columns = Vec::with_capacity(self.kinds.len());
        for (name, kind) in &self.kinds {
            let a = arrays
                .get_item(name)?
                .ok_or_else(|| pyo3::exceptions::PyKeyError::new_err(name.clone()))?;
            let values = match kind {
                Kind::Float => {
                    Values::Float(a.extract::<PyReadonlyArray1<f64>>()?.as_slice()?.to_vec())
                }
                Kind::Int => {
                    Values::Int(a.extract::<PyReadonlyArray1<i64>>()?.as_slice()?.to_vec())
                }
                Kind::Bool => Values::Bool(a.call_method0("tolist")?.extract()?),
                Kind::Text => Values::Text(a.call_method0("tolist")?.extract()?),
            };
            columns.push((name.clone(), values));
        }
        arrow::batch(columns).map_err(arrow_error)
    }
}

fn schema_capsule<'py>(py: Python<'py>, b: &RecordBatch) -> PyResult<Bound<'py, PyCapsule>> {
    let schema = arrow::schema(b).map_err(arrow_error)?;
    PyCapsule::new_with_value(py, schema, arrow::SCHEMA)
}

#[pymethods]
impl ArrowTable {
    fn __arrow_c_schema__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyCapsule>> {
        schema_capsule(py, &self.batch)
    }

    #[pyo3(signature = (requested_schema=None))]
    fn __arrow_c_array__<'py>(
        &self,
        py: Python<'py>,
        requested_schema: Option<Bound<'py, PyAny>>,
    ) -> PyResult<(Bound<'py, PyCapsule>, Bound<'py, PyCapsule>)> {
        // (the protocol lets a producer keep its own schema)
        let _ = requested_schema;
        let (array, schema) = arrow::struct_array(self.batch.clone()).map_err(arrow_error)?;
        Ok((
            PyCapsule::new_with_value(py, schema, arrow::SCHEMA)?,
            PyCapsule::new_with_value(py, array, arrow::ARRAY)?,
        ))
    }

    #[pyo3(signature = (requested_schema=None))]
    fn __arrow_c_stream__<'py>(
        &self,
        py: Python<'py>,
        requested_schema: Option<Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyCapsule>> {
        let _ = requested_schema;
        PyCapsule::new_with_value(py, arrow::stream(self.batch.clone()), arrow::STREAM)
    }

    fn __len__(&self) -> usize {
        self.batch.num_rows()
    }

    fn __repr__(&self) -> String {
        format!(
            "<hypoid.ArrowTable: {} rows × {} columns>",
            self.batch.num_rows(),
            self.batch.num_columns()
        )
    }
}

#[pymethods]
impl Table {
    /// The columns in Arrow's layout: an object with the Arrow PyCapsule
    /// protocol, which pyarrow, polars and duckdb read (none of them a
    /// dependency). Floats and integers are copied once, into it.
    fn to_arrow(&self, py: Python<'_>) -> PyResult<ArrowTable> {
        Ok(ArrowTable {
            batch: self.batch(py)?,
        })
    }

    /// The columns as a polars DataFrame (polars is not a dependency: it is
    /// imported here), read through Arrow.
    fn to_polars<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let table = Py::new(py, self.to_arrow(py)?)?;
        py.import("polars")?.getattr("DataFrame")?.call1((table,))
    }

    #[pyo3(signature = (requested_schema=None))]
    fn __arrow_c_stream__<'py>(
        &self,
        py: Python<'py>,
        requested_schema: Option<Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyCapsule>> {
        self.to_arrow(py)?.__arrow_c_stream__(py, requested_schema)
    }
}
