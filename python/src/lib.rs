//! `hypoid` for Python: the core crate itself, never the CLI. A case is a
//! preset with its parameters; a sweep's columns are the CSV's columns
//! (`hypoid_core::export::sweep_columns`), moved into numpy arrays.

mod arrow;
mod basins;
mod branches;
mod case;
mod columns;
mod figure;
mod map;
mod run;
mod to_arrow;

use pyo3::prelude::*;

/// The presets shipped in the program, by name.
#[pyfunction]
fn presets() -> Vec<&'static str> {
    hypoid_core::preset::embedded()
        .iter()
        .map(|p| p.0)
        .collect()
}

/// A preset by name (`hypoid.presets()`) or a RON file's path.
#[pyfunction]
fn load(name_or_path: &str) -> PyResult<case::Case> {
    case::Case::load(name_or_path)
}

#[pymodule]
fn _hypoid(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(presets, m)?)?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(figure::figure, m)?)?;
    m.add_class::<case::Case>()?;
    m.add_class::<columns::Table>()?;
    m.add_class::<to_arrow::ArrowTable>()?;
    Ok(())
}
