//! Guidance functions: maximum force, maximum F·d, maximum energy; optics identifiability.

use crate::convert::{mat_out, vec_out, vector};
use crate::errors::{invalid, IntoPy};
use crate::optics::Optics;
use crate::results::record;
use crate::sail::Sail;
use crate::tensors::SailTensors;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sail_core::guidance as g;

/// (alpha, delta) [rad] of maximum |F| (eq 108; eq 73 angles, alpha >= 0). planar: delta in
/// {0, pi}; otherwise over every valid Sun direction.
#[pyfunction]
#[pyo3(signature = (sail, planar = true))]
fn max_force_attitude(py: Python<'_>, sail: &Sail, planar: bool) -> PyResult<(f64, f64)> {
    let s = &sail.inner;
    py.detach(|| {
        if planar {
            g::max_force_attitude_planar(s)
        } else {
            g::max_force_attitude(s)
        }
    })
    .py()
}

/// Every stationary point of |F| in the valid range: planar attitudes (delta in {0, pi}) or
/// all Sun directions; a list of StationaryPoint with alpha, delta [rad], value (|F| at 1 AU,
/// N) and kind ("maximum", "minimum" or "saddle").
#[pyfunction]
#[pyo3(signature = (sail, planar = true))]
fn max_force_stationary_points<'py>(
    py: Python<'py>,
    sail: &Sail,
    planar: bool,
) -> PyResult<Vec<Bound<'py, PyAny>>> {
    let s = &sail.inner;
    let pts = py
        .detach(|| {
            if planar {
                g::max_force_stationary_planar(s)
            } else {
                g::max_force_stationary_points(s)
            }
        })
        .py()?;
    pts.iter()
        .map(|p| {
            let d = PyDict::new(py);
            d.set_item("alpha", p.alpha)?;
            d.set_item("delta", p.delta)?;
            d.set_item("value", p.value)?;
            d.set_item(
                "kind",
                match p.kind {
                    g::StationaryKind::Maximum => "maximum",
                    g::StationaryKind::Minimum => "minimum",
                    g::StationaryKind::Saddle => "saddle",
                },
            )?;
            record(py, "StationaryPoint", &d)
        })
        .collect()
}

/// The attitude maximizing F.d: MaxDotAttitude with r_hat_body (3,), body_to_frame (3, 3) and
/// value_n, for d and sun_to_sail in any common frame.
#[pyfunction]
#[pyo3(signature = (sail, d, sun_to_sail, distance_m = sail_core::AU_M))]
fn max_dot_attitude<'py>(
    py: Python<'py>,
    sail: &Sail,
    d: &Bound<'py, PyAny>,
    sun_to_sail: &Bound<'py, PyAny>,
    distance_m: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let (dv, sv) = (vector(d, "d")?, vector(sun_to_sail, "sun_to_sail")?);
    let s = &sail.inner;
    let a = py
        .detach(|| g::max_dot_attitude(s, &dv, &sv, distance_m))
        .py()?;
    let out = PyDict::new(py);
    out.set_item("r_hat_body", vec_out(py, &a.r_hat_body))?;
    out.set_item("body_to_frame", mat_out(py, &a.body_to_frame))?;
    out.set_item("value_n", a.value_n)?;
    record(py, "MaxDotAttitude", &out)
}

/// The planar sun-line angle [rad] maximizing e sin f F_r + (1 + e cos f) F_theta (eqs 102-104)
/// for any tensor sail and optics.
#[pyfunction]
fn max_energy_alpha(
    py: Python<'_>,
    sail: &Sail,
    e_sin_f: f64,
    one_plus_e_cos_f: f64,
) -> PyResult<f64> {
    let s = &sail.inner;
    py.detach(|| g::max_energy_alpha_planar(s, e_sin_f, one_plus_e_cos_f))
        .py()
}

/// The ideal-optics planar energy condition (eq 105): (p, q) with
/// 0 = sum_k (e sin f p_k + (1 + e cos f) q_k) tan^k(alpha), normalized by J1_z.
#[pyfunction]
fn energy_law_cubic(tensors: &SailTensors) -> PyResult<(Vec<f64>, Vec<f64>)> {
    let (p, q) = g::energy_law_cubic(&tensors.inner).py()?;
    Ok((p.to_vec(), q.to_vec()))
}

/// The linear dependences of eqs 96-101: OpticsDependences c_b_back, c_eps_front, c_eps_back
/// with dF/dB_b = c_b_back dF/dB_f etc.
#[pyfunction]
fn optics_dependences<'py>(py: Python<'py>, optics: &Optics) -> PyResult<Bound<'py, PyAny>> {
    let c = sail_core::partials::optics_dependences(&optics.inner).py()?;
    let d = PyDict::new(py);
    d.set_item("c_b_back", c.c_b_back)?;
    d.set_item("c_eps_front", c.c_eps_front)?;
    d.set_item("c_eps_back", c.c_eps_back)?;
    record(py, "OpticsDependences", &d)
}

/// Numerical rank of a (3, 6) optics Jacobian (at most 2: F depends on a2 and rho*s only).
#[pyfunction]
fn optics_rank(jacobian: &Bound<'_, PyAny>) -> PyResult<usize> {
    let a = crate::convert::f64_array(jacobian, "jacobian")?;
    if a.shape() != [3, 6] || !a.iter().all(|v| v.is_finite()) {
        return Err(invalid(
            "jacobian",
            "a finite array of shape (3, 6)",
            format!("shape {:?}", a.shape()),
        ));
    }
    let m = sail_core::partials::OpticsJacobian::from_fn(|i, j| a[[i, j]]);
    Ok(sail_core::partials::optics_rank(&m))
}

/// Body-to-inertial rotation of the planar attitude alpha in the orbit frame (eq 103).
#[pyfunction]
fn planar_attitude<'py>(
    py: Python<'py>,
    r_hat: &Bound<'py, PyAny>,
    theta_hat: &Bound<'py, PyAny>,
    h_hat: &Bound<'py, PyAny>,
    alpha: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let (r, t, h) = (
        vector(r_hat, "r_hat")?,
        vector(theta_hat, "theta_hat")?,
        vector(h_hat, "h_hat")?,
    );
    Ok(mat_out(
        py,
        &sail_core::steering::planar_attitude(&r, &t, &h, alpha).py()?,
    ))
}

/// Registers the guidance functions.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(max_force_attitude, m)?)?;
    m.add_function(wrap_pyfunction!(max_force_stationary_points, m)?)?;
    m.add_function(wrap_pyfunction!(max_dot_attitude, m)?)?;
    m.add_function(wrap_pyfunction!(max_energy_alpha, m)?)?;
    m.add_function(wrap_pyfunction!(energy_law_cubic, m)?)?;
    m.add_function(wrap_pyfunction!(optics_dependences, m)?)?;
    m.add_function(wrap_pyfunction!(optics_rank, m)?)?;
    m.add_function(wrap_pyfunction!(planar_attitude, m)?)?;
    Ok(())
}
