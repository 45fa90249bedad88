//! Typed result records: the classes are defined in Python (`solarsail._results`, read-only,
//! readable by attribute and by key, picklable); the binding fills their fields as keywords.

use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyModule};

/// An instance of `solarsail._results.<class>` with the entries of `fields` as its fields.
pub fn record<'py>(
    py: Python<'py>,
    class: &str,
    fields: &Bound<'py, PyDict>,
) -> PyResult<Bound<'py, PyAny>> {
    static MODULE: PyOnceLock<Py<PyModule>> = PyOnceLock::new();
    let m = MODULE.get_or_try_init(py, || py.import("solarsail._results").map(Bound::unbind))?;
    m.bind(py).getattr(class)?.call((), Some(fields))
}
