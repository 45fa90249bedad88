//! Typed result records: the classes are defined in Python (`solarsail._results`, read-only,
//! readable by attribute and by key, picklable); the binding fills their fields as keywords.

use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyModule, PyString, PyType};

/// `solarsail._results` and `object.__new__`, `object.__setattr__` (for [`record_of`], the
/// module and `__new__`; for [`record`], all three).
fn classes(py: Python<'_>) -> PyResult<&(Py<PyModule>, Py<PyAny>, Py<PyAny>)> {
    static CACHE: PyOnceLock<(Py<PyModule>, Py<PyAny>, Py<PyAny>)> = PyOnceLock::new();
    CACHE.get_or_try_init(py, || -> PyResult<_> {
        let object = py.import("builtins")?.getattr("object")?;
        Ok((
            py.import("solarsail._results")?.unbind(),
            object.getattr("__new__")?.unbind(),
            object.getattr("__setattr__")?.unbind(),
        ))
    })
}

/// An instance of `solarsail._results.<class>` with the `N` (name, value) pairs `fields`,
/// which must be every field of the class, each once (as for [`record`], without the dict:
/// the cheaper route for the small records a single call returns). `cache` holds the class
/// once it has been checked (its `_fields` are `N`, and `object.__new__` makes one: it is
/// no abstract class); later calls allocate the instance as `object.__new__` does, without
/// the call.
pub fn record_of<'py, const N: usize>(
    py: Python<'py>,
    class: &Bound<'py, PyString>,
    cache: &PyOnceLock<Py<PyType>>,
    fields: [(&Bound<'py, PyString>, Bound<'py, PyAny>); N],
) -> PyResult<Bound<'py, PyAny>> {
    let cls = cache.get_or_try_init(py, || -> PyResult<_> {
        let (m, new, _) = classes(py)?;
        let cls = m.bind(py).getattr(class)?.cast_into::<PyType>()?;
        if cls.getattr(pyo3::intern!(py, "_fields"))?.len()? != N {
            return Err(pyo3::exceptions::PyRuntimeError::new_err(format!(
                "solarsail._results.{class}: the native module gives {N} fields, the class has \
                 others"
            )));
        }
        new.bind(py).call1((&cls,))?;
        Ok(cls.unbind())
    })?;
    // SAFETY: `cls` is a live type object held by the cache; PyType_GenericAlloc is the
    // allocation `object.__new__` makes for it (a zeroed instance, tracked by the GC, holding a
    // reference to its heap type), and returns a new reference or NULL with an exception set.
    let obj = unsafe {
        let raw = pyo3::ffi::PyType_GenericAlloc(cls.as_ptr().cast(), 0);
        Bound::from_owned_ptr_or_err(py, raw)?
    };
    for (k, v) in fields {
        // what `object.__setattr__(obj, k, v)` does, without the call: the slot's descriptor
        // stores the value (the class's own `__setattr__` refuses, the records being
        // read-only)
        // SAFETY: the three pointers are live objects held by the GIL-bound references.
        let rc =
            unsafe { pyo3::ffi::PyObject_GenericSetAttr(obj.as_ptr(), k.as_ptr(), v.as_ptr()) };
        if rc != 0 {
            return Err(PyErr::fetch(py));
        }
    }
    Ok(obj)
}

/// An instance of `solarsail._results.<class>` with the entries of `fields` as its fields.
pub fn record<'py>(
    py: Python<'py>,
    class: &str,
    fields: &Bound<'py, PyDict>,
) -> PyResult<Bound<'py, PyAny>> {
    let (m, new, set) = classes(py)?;
    let cls = m.bind(py).getattr(class)?;
    // the fields straight into the slots (what `_Result.__init__` does once it has checked
    // them: the native module gives every field, by name, once), without its Python-level
    // loop: a third of a small call's time
    let fields_of = cls.getattr("_fields")?;
    if fields_of.len()? == fields.len() {
        let obj = new.bind(py).call1((&cls,))?;
        for (k, v) in fields.iter() {
            set.bind(py).call1((&obj, k, v))?;
        }
        return Ok(obj);
    }
    cls.call((), Some(fields))
}
