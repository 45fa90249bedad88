//! Python exceptions and the mapping from `SailError`.

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use sail_core::SailError;

pyo3::create_exception!(
    _native,
    InvalidInputError,
    PyValueError,
    "An argument is outside its accepted range; the message names it and the range."
);
pyo3::create_exception!(
    _native,
    ModelValidityError,
    PyValueError,
    "The tensor model is not valid for this Sun direction (a facet is back-lit), or the requested facet-sum fallback is unavailable."
);
pyo3::create_exception!(
    _native,
    MeshFileError,
    PyValueError,
    "A mesh file could not be read or parsed."
);
pyo3::create_exception!(
    _native,
    NumericalError,
    PyRuntimeError,
    "A numerical routine failed."
);

/// Converts a core error into the matching Python exception.
pub fn to_py(e: SailError) -> PyErr {
    let msg = e.to_string();
    match e.root() {
        SailError::InvalidArgument { .. } => InvalidInputError::new_err(msg),
        SailError::NotLit { .. } | SailError::NoFacets { .. } => ModelValidityError::new_err(msg),
        SailError::MeshFile { .. } => MeshFileError::new_err(msg),
        SailError::Numerical { .. } => NumericalError::new_err(msg),
        SailError::During { .. } => NumericalError::new_err(msg), // root() never is
    }
}

/// An `InvalidInputError` naming `name`.
pub fn invalid(name: &str, expected: &str, got: impl std::fmt::Display) -> PyErr {
    InvalidInputError::new_err(format!("invalid `{name}`: expected {expected}, got {got}"))
}

/// Extension to turn `sail_core::Result` into `PyResult`.
pub trait IntoPy<T> {
    /// Maps the error with [`to_py`].
    fn py(self) -> PyResult<T>;
}

impl<T> IntoPy<T> for Result<T, SailError> {
    fn py(self) -> PyResult<T> {
        self.map_err(to_py)
    }
}

/// Appends the batch row to the argument name of an error from row `row` of a batch (a single
/// input keeps the plain name).
pub fn row_error(e: SailError, row: usize, single: bool) -> SailError {
    match e {
        SailError::InvalidArgument {
            name,
            expected,
            got,
        } if !single => SailError::InvalidArgument {
            name: format!("{name}[{row}]"),
            expected,
            got,
        },
        other => other,
    }
}
