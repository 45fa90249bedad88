//! Frames, elements, Gauss' equations and J2.

#[allow(unused_imports)]
use super::*;

/// (3, 3) matrix with columns t, n, h (inertial components) of the state (r, v).
#[pyfunction]
pub(super) fn tnh_frame<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let f = l::Tnh::from_state(&vector(r, "r")?, &vector(v, "v")?).py()?;
    Ok(mat_cols(py, [f.t, f.n, f.h]))
}

/// (3, 3) matrix with columns r, theta, h (inertial components) of the state (r, v).
#[pyfunction]
pub(super) fn rth_frame<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let f = l::Rth::from_state(&vector(r, "r")?, &vector(v, "v")?).py()?;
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
    let s = l::frames::sun_tnh(
        &vector(r, "r")?,
        &vector(v, "v")?,
        &vector(sun_position, "sun_position")?,
    )
    .py()?;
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
    let w = l::frames::relative_velocity(&vector(r, "r")?, &vector(v, "v")?, omega).py()?;
    Ok(vec_out(py, &w))
}

pub(super) fn kep_dict<'py>(py: Python<'py>, k: &l::Keplerian) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("a", k.a)?;
    d.set_item("e", k.e)?;
    d.set_item("i", k.i)?;
    d.set_item("raan", k.raan)?;
    d.set_item("argp", k.argp)?;
    d.set_item("true_anomaly", k.true_anomaly)?;
    d.set_item("argument_of_latitude", k.argument_of_latitude())?;
    d.set_item("mean_anomaly", k.mean_anomaly())?;
    Ok(d)
}

/// Keplerian elements of the state: dict a [m], e, i, raan, argp, true_anomaly,
/// argument_of_latitude, mean_anomaly [rad] (argp = 0 if circular, raan = 0 if equatorial).
#[pyfunction]
#[pyo3(signature = (r, v, mu = l::MU_EARTH))]
pub(super) fn keplerian_from_state<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    mu: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let k = l::Keplerian::from_state(&vector(r, "r")?, &vector(v, "v")?, mu).py()?;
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
    let (r, v) = l::Keplerian::new(a, e, i, raan, argp, true_anomaly)
        .py()?
        .to_state(mu)
        .py()?;
    Ok((vec_out(py, &r), vec_out(py, &v)))
}

/// Modified equinoctial elements of the state: dict p [m], f, g, h, k, l [rad].
#[pyfunction]
#[pyo3(signature = (r, v, mu = l::MU_EARTH))]
pub(super) fn equinoctial_from_state<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    mu: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let q = l::Equinoctial::from_state(&vector(r, "r")?, &vector(v, "v")?, mu).py()?;
    let d = PyDict::new(py);
    for (k, x) in [
        ("p", q.p),
        ("f", q.f),
        ("g", q.g),
        ("h", q.h),
        ("k", q.k),
        ("l", q.l),
    ] {
        d.set_item(k, x)?;
    }
    Ok(d)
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
    let (r, v) = l::Equinoctial { p, f, g, h, k, l }.to_state(mu).py()?;
    Ok((vec_out(py, &r), vec_out(py, &v)))
}

/// The acceleration in r,theta,h for `frame` "tnh" or "rth" on the state.
pub(super) fn accel_rth(r: &Vec3, v: &Vec3, acc: &Vec3, frame: &str) -> PyResult<Vec3> {
    match frame {
        "rth" => Ok(*acc),
        "tnh" => Ok(l::frames::tnh_to_rth(r, v).py()? * acc),
        _ => Err(invalid("frame", "\"tnh\" or \"rth\"", frame)),
    }
}

/// Gauss' rates of the Keplerian elements (dict; per second, a in m/s; None where undefined)
/// for an acceleration (m/s^2) in t,n,h or r,theta,h, plus "perigee_radius" = d(a(1-e))/dt.
#[pyfunction]
#[pyo3(signature = (r, v, acceleration, frame = "tnh", mu = l::MU_EARTH))]
pub(super) fn keplerian_rates<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    acceleration: &Bound<'py, PyAny>,
    frame: &str,
    mu: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let (r, v) = (vector(r, "r")?, vector(v, "v")?);
    let a = accel_rth(&r, &v, &vector(acceleration, "acceleration")?, frame)?;
    let k = l::Keplerian::from_state(&r, &v, mu).py()?;
    let x = l::gauss::keplerian_rates_rth(&k, mu, &a).py()?;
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
        l::gauss::perigee_radius_rate(&k, mu, &a).py()?,
    )?;
    Ok(d)
}

/// Gauss' rates of the modified equinoctial elements (dict p, f, g, h, k, l) for an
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
) -> PyResult<Bound<'py, PyDict>> {
    let (r, v) = (vector(r, "r")?, vector(v, "v")?);
    let a = accel_rth(&r, &v, &vector(acceleration, "acceleration")?, frame)?;
    let q = l::Equinoctial::from_state(&r, &v, mu).py()?;
    let x = l::gauss::equinoctial_rates(&q, mu, &a).py()?;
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
    Ok(d)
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
    let (rs, single) = vectors(r, "r")?;
    let out = rs
        .iter()
        .enumerate()
        .map(|(i, x)| {
            l::j2::j2_acceleration(x, mu, radius_m, j2).map_err(|e| row_error(e, i, single))
        })
        .collect::<core::Result<Vec<_>>>()
        .py()?;
    Ok(vecs_out(py, &out, single))
}
