//! Python exceptions and the mapping from `SailError`.
//!
//! The classes are defined in `solarsail._errors` (each has two or three bases: the common
//! `SolarsailError` and the fitting built-ins, e.g. `MeshFileError` is also a `ValueError` and
//! an `OSError`) and imported here.

use pyo3::prelude::*;
use sail_core::SailError;

pyo3::import_exception!(solarsail._errors, SolarsailError);
pyo3::import_exception!(solarsail._errors, InvalidInputError);
pyo3::import_exception!(solarsail._errors, ModelValidityError);
pyo3::import_exception!(solarsail._errors, MeshFileError);
pyo3::import_exception!(solarsail._errors, NumericalError);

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
    if single {
        e
    } else {
        e.renamed(|name| format!("{name}[{row}]"))
    }
}

/// The error with a core argument name replaced by the Python name it came from.
pub fn python_names(e: SailError, names: &[(&str, &str)]) -> SailError {
    e.renamed(|name| {
        names
            .iter()
            .find(|(core, _)| *core == name)
            .map_or(name, |(_, py)| py.to_string())
    })
}
