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
    // `object.__new__` and `object.__setattr__`
    static OBJECT: PyOnceLock<(Py<PyAny>, Py<PyAny>)> = PyOnceLock::new();
    let m = MODULE.get_or_try_init(py, || py.import("solarsail._results").map(Bound::unbind))?;
    let cls = m.bind(py).getattr(class)?;
    // the fields straight into the slots (what `_Result.__init__` does once it has checked
    // them: the native module gives every field, by name, once), without its Python-level
    // loop: a third of a small call's time
    let fields_of = cls.getattr("_fields")?;
    if fields_of.len()? == fields.len() {
        let (new, set) = OBJECT.get_or_try_init(py, || -> PyResult<_> {
            let object = py.import("builtins")?.getattr("object")?;
            Ok((
                object.getattr("__new__")?.unbind(),
                object.getattr("__setattr__")?.unbind(),
            ))
        })?;
        let obj = new.bind(py).call1((&cls,))?;
        for (k, v) in fields.iter() {
            set.bind(py).call1((&obj, k, v))?;
        }
        return Ok(obj);
    }
    cls.call((), Some(fields))
}
