//! LEO dynamics (paper 001): flat plate SRP and free-molecular aerodynamics in t,n,h, tensor-sail
//! aerodynamics, analytic optima, frames and elements, Gauss' equations, atmosphere, Sun,
//! shadow and J2. Conversions only; the computation is in `sail_core::leo`.

mod attitude;
mod environment;
mod mission;
mod orbit;
mod plate;

use crate::batch;
use crate::convert::{f64_array, vec_out, vector};
use crate::errors::{invalid, IntoPy};
use crate::tensors::SailTensors;
use numpy::ndarray::Array2;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sail_core as core;
use sail_core::leo as l;
use sail_core::{SailError, Vec3};

/// Core argument names `normal`/`sun` are the Python `normal_tnh`/`sun_tnh`.
fn rename(e: SailError) -> SailError {
    match e {
        SailError::InvalidArgument {
            name,
            expected,
            got,
        } => {
            let name = if let Some(rest) = name.strip_prefix("normal") {
                format!("normal_tnh{rest}")
            } else if let Some(rest) = name.strip_prefix("sun") {
                format!("sun_tnh{rest}")
            } else {
                name
            };
            SailError::InvalidArgument {
                name,
                expected,
                got,
            }
        }
        other => other,
    }
}

fn mat_cols<'py>(py: Python<'py>, cols: [Vec3; 3]) -> Bound<'py, PyAny> {
    Array2::from_shape_fn((3, 3), |(i, j)| cols[j][i])
        .into_pyarray(py)
        .into_any()
}

/// Registers the LEO classes, functions and constants.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<plate::FlatPlate>()?;
    m.add_class::<environment::ExponentialAtmosphere>()?;
    m.add_class::<environment::Nrlmsise00>()?;
    m.add_function(wrap_pyfunction!(plate::srp_only_optimum, m)?)?;
    m.add_function(wrap_pyfunction!(plate::no_drag_solution, m)?)?;
    m.add_function(wrap_pyfunction!(plate::aero_only_optimum, m)?)?;
    m.add_function(wrap_pyfunction!(plate::normal_from_angles, m)?)?;
    m.add_function(wrap_pyfunction!(plate::angles_from_normal, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::tnh_frame, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::rth_frame, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::sun_tnh, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::relative_velocity, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::keplerian_from_state, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::state_from_keplerian, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::equinoctial_from_state, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::state_from_equinoctial, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::keplerian_rates, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::equinoctial_rates, m)?)?;
    m.add_function(wrap_pyfunction!(plate::aero_force_moment, m)?)?;
    m.add_function(wrap_pyfunction!(environment::paper_sun_direction, m)?)?;
    m.add_function(wrap_pyfunction!(environment::low_precision_sun, m)?)?;
    m.add_function(wrap_pyfunction!(environment::julian_date, m)?)?;
    m.add_function(wrap_pyfunction!(environment::shadow_cylindrical, m)?)?;
    m.add_function(wrap_pyfunction!(environment::shadow_conical, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::j2_acceleration, m)?)?;
    m.add("MU_EARTH", l::MU_EARTH)?;
    m.add("MU_EARTH_PAPER", l::MU_EARTH_PAPER)?;
    m.add("R_EARTH_M", l::R_EARTH_M)?;
    m.add("R_EARTH_PAPER_M", l::R_EARTH_PAPER_M)?;
    m.add("OMEGA_EARTH_RAD_S", l::OMEGA_EARTH_RAD_S)?;
    m.add("ETA_PAPER", l::ETA_PAPER)?;
    m.add("J2_EARTH", l::j2::J2_EARTH)?;
    m.add("OBLIQUITY_PAPER_RAD", l::sun::OBLIQUITY_PAPER_RAD)?;
    m.add("TROPICAL_YEAR_S", l::sun::TROPICAL_YEAR_S)?;
    m.add_function(wrap_pyfunction!(attitude::optimal_attitude, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::optimal_attitudes, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::optimal_attitude_tensor, m)?)?;
    m.add_function(wrap_pyfunction!(attitude::optimal_attitudes_tensor, m)?)?;
    mission::register(m)?;
    Ok(())
}
