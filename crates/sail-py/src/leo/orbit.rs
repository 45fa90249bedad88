//! Frames, elements, Gauss' equations and J2.

#[allow(unused_imports)]
use super::*;
use sail_core::orbit as o;

/// The state from the Python arguments `r` and `v`.
fn state(r: &Bound<'_, PyAny>, v: &Bound<'_, PyAny>) -> PyResult<o::OrbitState> {
    Ok(o::OrbitState::new(vector(r, "r")?, vector(v, "v")?))
}

/// Core field names of the elements and the Python argument names they arrive as.
const KEPLERIAN_NAMES: &[(&str, &str)] = &[
    ("a_m", "a"),
    ("i_rad", "i"),
    ("raan_rad", "raan"),
    ("argp_rad", "argp"),
    ("true_anomaly_rad", "true_anomaly"),
    ("mu_m3_s2", "mu"),
];
/// Core names in the errors of functions of a state (r, v) and μ, and the Python names: the
/// elements a rate function rejects come from the state.
const STATE_NAMES: &[(&str, &str)] = &[
    ("mu_m3_s2", "mu"),
    ("a_rth", "acceleration"),
    ("a_tnh", "acceleration"),
    ("e", "r, v"),
    ("p_m", "r, v"),
];

/// `r` as the Python names of [`STATE_NAMES`].
fn named<T>(r: sail_core::Result<T>) -> PyResult<T> {
    r.map_err(|e| crate::errors::python_names(e, STATE_NAMES))
        .py()
}
const EQUINOCTIAL_NAMES: &[(&str, &str)] = &[("p_m", "p"), ("l_rad", "l"), ("mu_m3_s2", "mu")];

/// (3, 3) matrix with columns t, n, h (inertial components) of the state (r, v).
#[pyfunction]
pub(super) fn tnh_frame<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let f = o::Tnh::from_state(&state(r, v)?).py()?;
    Ok(mat_cols(py, [f.t, f.n, f.h]))
}

/// (3, 3) matrix with columns r, theta, h (inertial components) of the state (r, v).
#[pyfunction]
pub(super) fn rth_frame<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let f = o::Rth::from_state(&state(r, v)?).py()?;
    Ok(mat_cols(py, [f.r, f.theta, f.h]))
}

/// Unit spacecraft-to-Sun vector in t,n,h from the Sun's geocentric position (m).
#[pyfunction]
pub(super) fn sun_tnh<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    sun_position: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let s = o::frames::sun_tnh(&state(r, v)?, &vector(sun_position, "sun_position")?).py()?;
    Ok(vec_out(py, &s))
}

/// Velocity relative to an atmosphere co-rotating at omega (rad/s) about inertial z, m/s.
#[pyfunction]
#[pyo3(signature = (r, v, omega = l::OMEGA_EARTH_RAD_S))]
pub(super) fn relative_velocity<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    omega: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let w = o::frames::relative_velocity(&state(r, v)?, omega).py()?;
    Ok(vec_out(py, &w))
}

pub(super) fn kep_dict<'py>(py: Python<'py>, k: &o::Keplerian) -> PyResult<Bound<'py, PyAny>> {
    let d = PyDict::new(py);
    d.set_item("a", k.a_m)?;
    d.set_item("e", k.e)?;
    d.set_item("i", k.i_rad)?;
    d.set_item("raan", k.raan_rad)?;
    d.set_item("argp", k.argp_rad)?;
    d.set_item("true_anomaly", k.true_anomaly_rad)?;
    d.set_item("argument_of_latitude", k.argument_of_latitude_rad())?;
    d.set_item("mean_anomaly", k.mean_anomaly_rad())?;
    crate::results::record(py, "KeplerianElements", &d)
}

/// Keplerian elements of the state: KeplerianElements a [m], e, i, raan, argp, true_anomaly,
/// argument_of_latitude, mean_anomaly [rad] (argp = 0 if circular, raan = 0 if equatorial).
#[pyfunction]
#[pyo3(signature = (r, v, mu = l::MU_EARTH))]
pub(super) fn keplerian_from_state<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    mu: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let k = named(o::Keplerian::from_state(&state(r, v)?, mu))?;
    kep_dict(py, &k)
}

/// State (r [m], v [m/s]) of Keplerian elements.
#[pyfunction]
#[pyo3(signature = (a, e, i, raan, argp, true_anomaly, mu = l::MU_EARTH))]
#[allow(clippy::too_many_arguments)]
pub(super) fn state_from_keplerian<'py>(
    py: Python<'py>,
    a: f64,
    e: f64,
    i: f64,
    raan: f64,
    argp: f64,
    true_anomaly: f64,
    mu: f64,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    let s = o::Keplerian::new(a, e, i, raan, argp, true_anomaly)
        .and_then(|k| k.to_state(mu))
        .map_err(|e| crate::errors::python_names(e, KEPLERIAN_NAMES))
        .py()?;
    Ok((vec_out(py, &s.r_m), vec_out(py, &s.v_m_s)))
}

/// Modified equinoctial elements of the state: EquinoctialElements p [m], f, g, h, k, l [rad].
#[pyfunction]
#[pyo3(signature = (r, v, mu = l::MU_EARTH))]
pub(super) fn equinoctial_from_state<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    mu: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let q = named(o::Equinoctial::from_state(&state(r, v)?, mu))?;
    let d = PyDict::new(py);
    for (k, x) in [
        ("p", q.p_m),
        ("f", q.f),
        ("g", q.g),
        ("h", q.h),
        ("k", q.k),
        ("l", q.l_rad),
    ] {
        d.set_item(k, x)?;
    }
    crate::results::record(py, "EquinoctialElements", &d)
}

/// State (r, v) of modified equinoctial elements.
#[pyfunction]
#[pyo3(signature = (p, f, g, h, k, l, mu = l::MU_EARTH))]
#[allow(clippy::too_many_arguments)]
pub(super) fn state_from_equinoctial<'py>(
    py: Python<'py>,
    p: f64,
    f: f64,
    g: f64,
    h: f64,
    k: f64,
    l: f64,
    mu: f64,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    let s = o::Equinoctial {
        p_m: p,
        f,
        g,
        h,
        k,
        l_rad: l,
    }
    .to_state(mu)
    .map_err(|e| crate::errors::python_names(e, EQUINOCTIAL_NAMES))
    .py()?;
    Ok((vec_out(py, &s.r_m), vec_out(py, &s.v_m_s)))
}

/// The acceleration in r,theta,h for `frame` "tnh" or "rth" on the state.
pub(super) fn accel_rth(s: &o::OrbitState, acc: &Vec3, frame: &str) -> PyResult<Vec3> {
    match frame {
        "rth" => Ok(*acc),
        "tnh" => Ok(o::frames::tnh_to_rth_matrix(s).py()? * acc),
        _ => Err(invalid("frame", "\"tnh\" or \"rth\"", frame)),
    }
}

/// Gauss' rates of the Keplerian elements (KeplerianRates; per second, a in m/s; None where
/// undefined) for an acceleration (m/s^2) in t,n,h or r,theta,h, plus "perigee_radius" =
/// d(a(1-e))/dt.
#[pyfunction]
#[pyo3(signature = (r, v, acceleration, frame = "tnh", mu = l::MU_EARTH))]
pub(super) fn keplerian_rates<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    acceleration: &Bound<'py, PyAny>,
    frame: &str,
    mu: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let s = state(r, v)?;
    let a = accel_rth(&s, &vector(acceleration, "acceleration")?, frame)?;
    let k = named(o::Keplerian::from_state(&s, mu))?;
    let x = named(o::gauss::keplerian_rates_rth(&k, mu, &a))?;
    let d = PyDict::new(py);
    d.set_item("a", x.a)?;
    d.set_item("e", x.e)?;
    d.set_item("i", x.i)?;
    d.set_item("raan", x.raan)?;
    d.set_item("argp", x.argp)?;
    d.set_item("true_anomaly", x.true_anomaly)?;
    d.set_item("mean_anomaly", x.mean_anomaly)?;
    d.set_item("argument_of_latitude", x.argument_of_latitude)?;
    d.set_item(
        "perigee_radius",
        named(o::gauss::perigee_radius_rate(&k, mu, &a))?,
    )?;
    crate::results::record(py, "KeplerianRates", &d)
}

/// Gauss' rates of the modified equinoctial elements (EquinoctialRates p, f, g, h, k, l) for an
/// acceleration in t,n,h or r,theta,h.
#[pyfunction]
#[pyo3(signature = (r, v, acceleration, frame = "tnh", mu = l::MU_EARTH))]
pub(super) fn equinoctial_rates<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    acceleration: &Bound<'py, PyAny>,
    frame: &str,
    mu: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let s = state(r, v)?;
    let a = accel_rth(&s, &vector(acceleration, "acceleration")?, frame)?;
    let q = named(o::Equinoctial::from_state(&s, mu))?;
    let x = named(o::gauss::equinoctial_rates(&q, mu, &a))?;
    let d = PyDict::new(py);
    for (k, y) in [
        ("p", x.p),
        ("f", x.f),
        ("g", x.g),
        ("h", x.h),
        ("k", x.k),
        ("l", x.l),
    ] {
        d.set_item(k, y)?;
    }
    crate::results::record(py, "EquinoctialRates", &d)
}

/// J2 acceleration (m/s^2) at r (3,) or (N, 3), z along the polar axis.
#[pyfunction]
#[pyo3(signature = (r, mu = l::MU_EARTH, radius_m = l::R_EARTH_M, j2 = l::j2::J2_EARTH))]
pub(super) fn j2_acceleration<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    mu: f64,
    radius_m: f64,
    j2: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let r = batch::vectors(r, "r")?;
    Ok(batch::rows(&[&r])?
        .run(py, |i| l::j2::j2_acceleration(&r.at(i), mu, radius_m, j2))?
        .vectors(py))
}
