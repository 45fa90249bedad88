//! `solarsail._native`: the Python binding of `sail-core`. It only converts between numpy and
//! the core types and maps errors; all computation is in `sail-core`.

mod batch;
mod convert;
mod errors;
mod guidance;
mod leo;
mod optics;
mod pickle;
mod propagation;
mod results;
mod sail;
mod tensors;

use pyo3::prelude::*;

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<optics::Optics>()?;
    m.add_class::<optics::SolarPressure>()?;
    m.add_class::<tensors::SailTensors>()?;
    m.add_class::<tensors::CentresOfPressure>()?;
    m.add_class::<sail::Sail>()?;
    guidance::register(m)?;
    propagation::register(m)?;
    leo::register(m)?;
    m.add("SolarsailError", py.get_type::<errors::SolarsailError>())?;
    m.add(
        "InvalidInputError",
        py.get_type::<errors::InvalidInputError>(),
    )?;
    m.add(
        "ModelValidityError",
        py.get_type::<errors::ModelValidityError>(),
    )?;
    m.add("MeshFileError", py.get_type::<errors::MeshFileError>())?;
    m.add("NumericalError", py.get_type::<errors::NumericalError>())?;
    m.add("AU_M", sail_core::AU_M)?;
    m.add("R_SUN_M", sail_core::R_SUN_M)?;
    m.add("P_1AU_N_M2", sail_core::P_1AU_N_M2)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    // batches of this many rows or more run in parallel (read by the tests; not in __all__)
    m.setattr("_PARALLEL_ROWS", batch::PARALLEL_ROWS)?;
    // the node counts of the pure-Python `parametric_tensors`, through the binding's one
    // checked integer path and the core's bounds (private: not in __all__)
    m.setattr(
        "_quadrature_nodes",
        wrap_pyfunction!(tensors::quadrature_nodes, m)?,
    )?;
    Ok(())
}
