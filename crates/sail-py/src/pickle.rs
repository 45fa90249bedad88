//! Pickling: every class reduces to `(Class._from_state, (json,))`, the JSON document of the
//! core (`sail_core::state`), and is rebuilt by reading it back through the core's checks.

use crate::errors::invalid;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyString};

/// The text of a pickled state: a `str` (or UTF-8 `bytes`).
pub fn state_text(state: &Bound<'_, PyAny>) -> PyResult<String> {
    if state.cast::<PyString>().is_ok() {
        return state.extract::<String>();
    }
    if let Ok(b) = state.cast::<PyBytes>() {
        return String::from_utf8(b.as_bytes().to_vec())
            .map_err(|e| invalid("state", "a JSON state (str or UTF-8 bytes)", e));
    }
    let ty = state
        .get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".to_string());
    Err(invalid(
        "state",
        "a JSON state (str or UTF-8 bytes) from pickling",
        format!("a {ty}"),
    ))
}

/// `(Class._from_state, (json,))` for an instance `obj` whose state is the core's `json`.
pub fn reduce<'py>(
    obj: &Bound<'py, PyAny>,
    json: String,
) -> PyResult<(Bound<'py, PyAny>, (String,))> {
    Ok((obj.get_type().getattr("_from_state")?, (json,)))
}
