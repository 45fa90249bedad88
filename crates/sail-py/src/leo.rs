//! LEO dynamics (issue 4): flat plate SRP and free-molecular aerodynamics in t,n,h, tensor-sail
//! aerodynamics, analytic optima, frames and elements, Gauss' equations, atmosphere, Sun,
//! shadow and J2. Conversions only; the computation is in `sail_core::leo`.

use crate::convert::{f64_array, scalars_out, vec_out, vecs_out, vector, vectors};
use crate::errors::{invalid, row_error, IntoPy};
use crate::tensors::SailTensors;
use numpy::ndarray::Array2;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sail_core as core;
use sail_core::leo as l;
use sail_core::{SailError, Vec3};

/// Vectors (3,) or (N, 3) from several arguments broadcast to a common length.
fn broadcast_vectors(
    args: &[(&Bound<'_, PyAny>, &str)],
) -> PyResult<(Vec<Vec<Vec3>>, usize, bool)> {
    let parsed = args
        .iter()
        .map(|(o, n)| vectors(o, n))
        .collect::<PyResult<Vec<_>>>()?;
    let n = parsed
        .iter()
        .filter(|(_, s)| !*s)
        .map(|(v, _)| v.len())
        .max()
        .unwrap_or(1);
    let single = parsed.iter().all(|(_, s)| *s);
    let mut out = Vec::new();
    for ((v, s), (_, name)) in parsed.into_iter().zip(args) {
        if s {
            out.push(vec![v[0]; n]);
        } else if v.len() == n {
            out.push(v);
        } else {
            return Err(invalid(
                name,
                &format!("shape (3,) or ({n}, 3) to match the other arguments"),
                format!("({}, 3)", v.len()),
            ));
        }
    }
    Ok((out, n, single))
}

/// Scalars (a number or a length-`n` array, or any length when `n` is free).
fn scalars(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<(Vec<f64>, bool)> {
    let a = f64_array(obj, name)?;
    match a.ndim() {
        0 => Ok((vec![a.iter().copied().next().unwrap_or(f64::NAN)], true)),
        1 => Ok((a.iter().copied().collect(), false)),
        _ => Err(invalid(
            name,
            "a number or a 1-d array",
            format!("shape {:?}", a.shape()),
        )),
    }
}

fn fit(v: Vec<f64>, single: bool, n: usize, name: &str) -> PyResult<Vec<f64>> {
    if single {
        Ok(vec![v[0]; n])
    } else if v.len() == n {
        Ok(v)
    } else {
        Err(invalid(
            name,
            &format!("a number or an array of length {n}"),
            format!("length {}", v.len()),
        ))
    }
}

fn gas(sigma_n: f64, sigma_t: f64, vb_over_v: f64) -> PyResult<l::FreeMolecular> {
    l::FreeMolecular::new(sigma_n, sigma_t, vb_over_v).py()
}

/// The paper's spacecraft: a flat plate under SRP (eqs 11-14) and free-molecular flow (eqs 4-10).
#[pyclass(
    module = "solarsail._native",
    name = "FlatPlate",
    frozen,
    from_py_object
)]
#[derive(Clone)]
pub struct FlatPlate {
    inner: l::FlatPlate,
}

#[pymethods]
impl FlatPlate {
    #[new]
    #[pyo3(signature = (a0, area_to_mass, sigma_n = 0.8, sigma_t = 0.8, vb_over_v = 0.05))]
    fn new(
        a0: f64,
        area_to_mass: f64,
        sigma_n: f64,
        sigma_t: f64,
        vb_over_v: f64,
    ) -> PyResult<Self> {
        Ok(FlatPlate {
            inner: l::FlatPlate::new(a0, area_to_mass, gas(sigma_n, sigma_t, vb_over_v)?).py()?,
        })
    }

    /// A/m = a0 / (2 eta P) (eq 13 solved), m^2/kg.
    #[staticmethod]
    #[pyo3(signature = (a0, eta = l::ETA_PAPER, p_n_m2 = core::P_1AU_N_M2))]
    fn area_to_mass_from_a0(a0: f64, eta: f64, p_n_m2: f64) -> PyResult<f64> {
        l::srp::area_to_mass_from_a0(a0, eta, p_n_m2).py()
    }

    #[getter]
    fn a0(&self) -> f64 {
        self.inner.a0
    }
    #[getter]
    fn area_to_mass(&self) -> f64 {
        self.inner.area_to_mass
    }
    #[getter]
    fn sigma_n(&self) -> f64 {
        self.inner.gas.sigma_n
    }
    #[getter]
    fn sigma_t(&self) -> f64 {
        self.inner.gas.sigma_t
    }
    #[getter]
    fn vb_over_v(&self) -> f64 {
        self.inner.gas.vb_over_v
    }

    /// SRP acceleration in m/s^2, t,n,h (eq 12; N and -N are the same plate).
    fn srp_acceleration<'py>(
        &self,
        py: Python<'py>,
        normal_tnh: &Bound<'py, PyAny>,
        sun_tnh: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (v, n, single) =
            broadcast_vectors(&[(normal_tnh, "normal_tnh"), (sun_tnh, "sun_tnh")])?;
        let out = (0..n)
            .map(|i| {
                self.inner
                    .srp_acceleration(&v[0][i], &v[1][i])
                    .map_err(|e| rename(row_error(e, i, single)))
            })
            .collect::<core::Result<Vec<_>>>()
            .py()?;
        Ok(vecs_out(py, &out, single))
    }

    /// Aerodynamic acceleration in m/s^2, t,n,h, flow along t (eqs 4-10).
    fn aero_acceleration<'py>(
        &self,
        py: Python<'py>,
        normal_tnh: &Bound<'py, PyAny>,
        density: &Bound<'py, PyAny>,
        speed: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (ns, s1) = vectors(normal_tnh, "normal_tnh")?;
        let (rho, s2) = scalars(density, "density")?;
        let (sp, s3) = scalars(speed, "speed")?;
        let single = s1 && s2 && s3;
        let n = [
            (!s1).then_some(ns.len()),
            (!s2).then_some(rho.len()),
            (!s3).then_some(sp.len()),
        ]
        .into_iter()
        .flatten()
        .max()
        .unwrap_or(1);
        let ns = if s1 { vec![ns[0]; n] } else { ns };
        if ns.len() != n {
            return Err(invalid(
                "normal_tnh",
                &format!("shape (3,) or ({n}, 3)"),
                ns.len(),
            ));
        }
        let rho = fit(rho, s2, n, "density")?;
        let sp = fit(sp, s3, n, "speed")?;
        let out = (0..n)
            .map(|i| {
                self.inner
                    .aero_acceleration(&ns[i], rho[i], sp[i])
                    .map_err(|e| rename(row_error(e, i, single)))
            })
            .collect::<core::Result<Vec<_>>>()
            .py()?;
        Ok(vecs_out(py, &out, single))
    }

    /// Aerodynamic acceleration for a velocity relative to the atmosphere (m/s, same frame as
    /// the normal): the flow is along that velocity instead of t.
    fn aero_acceleration_relative<'py>(
        &self,
        py: Python<'py>,
        normal_tnh: &Bound<'py, PyAny>,
        density: f64,
        velocity: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (v, n, single) =
            broadcast_vectors(&[(normal_tnh, "normal_tnh"), (velocity, "velocity")])?;
        let out = (0..n)
            .map(|i| {
                self.inner
                    .aero_acceleration_relative(&v[0][i], density, &v[1][i])
                    .map_err(|e| rename(row_error(e, i, single)))
            })
            .collect::<core::Result<Vec<_>>>()
            .py()?;
        Ok(vecs_out(py, &out, single))
    }

    /// The total a_aero + a_SRP (eq 2), m/s^2, t,n,h.
    fn acceleration<'py>(
        &self,
        py: Python<'py>,
        normal_tnh: &Bound<'py, PyAny>,
        sun_tnh: &Bound<'py, PyAny>,
        density: f64,
        speed: f64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (v, n, single) =
            broadcast_vectors(&[(normal_tnh, "normal_tnh"), (sun_tnh, "sun_tnh")])?;
        let out = (0..n)
            .map(|i| {
                self.inner
                    .acceleration(&v[0][i], &v[1][i], density, speed)
                    .map_err(|e| rename(row_error(e, i, single)))
            })
            .collect::<core::Result<Vec<_>>>()
            .py()?;
        Ok(vecs_out(py, &out, single))
    }

    fn __repr__(&self) -> String {
        let p = &self.inner;
        format!(
            "FlatPlate(a0={}, area_to_mass={}, sigma_n={}, sigma_t={}, vb_over_v={})",
            p.a0, p.area_to_mass, p.gas.sigma_n, p.gas.sigma_t, p.gas.vb_over_v
        )
    }
}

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

/// Vallado's exponential atmosphere, as the paper uses.
#[pyclass(
    module = "solarsail._native",
    name = "ExponentialAtmosphere",
    frozen,
    from_py_object
)]
#[derive(Clone)]
pub struct ExponentialAtmosphere;

#[pymethods]
impl ExponentialAtmosphere {
    #[new]
    fn new() -> Self {
        ExponentialAtmosphere
    }

    /// Density in kg/m^3 at altitude_m (a number or an array).
    fn density<'py>(
        &self,
        py: Python<'py>,
        altitude_m: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (h, single) = scalars(altitude_m, "altitude_m")?;
        let out = h
            .iter()
            .enumerate()
            .map(|(i, x)| {
                l::ExponentialAtmosphere
                    .density(*x)
                    .map_err(|e| row_error(e, i, single))
            })
            .collect::<core::Result<Vec<_>>>()
            .py()?;
        scalars_out(py, out, single)
    }

    /// Scale height in m of the table row used at altitude_m.
    fn scale_height<'py>(
        &self,
        py: Python<'py>,
        altitude_m: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (h, single) = scalars(altitude_m, "altitude_m")?;
        let out = h
            .iter()
            .enumerate()
            .map(|(i, x)| {
                l::ExponentialAtmosphere
                    .scale_height(*x)
                    .map_err(|e| row_error(e, i, single))
            })
            .collect::<core::Result<Vec<_>>>()
            .py()?;
        scalars_out(py, out, single)
    }

    /// The rows (h0 km, rho0 kg/m^3, H km), shape (28, 3).
    #[staticmethod]
    fn table<'py>(py: Python<'py>) -> Bound<'py, PyAny> {
        let t = l::atmosphere::VALLADO_TABLE;
        Array2::from_shape_fn((t.len(), 3), |(i, j)| [t[i].0, t[i].1, t[i].2][j])
            .into_pyarray(py)
            .into_any()
    }

    fn __repr__(&self) -> String {
        "ExponentialAtmosphere()".to_string()
    }
}

fn map_sun<'py>(
    py: Python<'py>,
    sun_tnh: &Bound<'py, PyAny>,
    f: impl Fn(&Vec3) -> core::Result<Vec3>,
) -> PyResult<Bound<'py, PyAny>> {
    let (s, single) = vectors(sun_tnh, "sun_tnh")?;
    let out = s
        .iter()
        .enumerate()
        .map(|(i, v)| f(v).map_err(|e| rename(row_error(e, i, single))))
        .collect::<core::Result<Vec<_>>>()
        .py()?;
    Ok(vecs_out(py, &out, single))
}

/// Unit normal (t,n,h) maximising sign*a_h under SRP alone (eq 24; limits of eq 25 corrected).
#[pyfunction]
#[pyo3(signature = (sun_tnh, sign = 1))]
fn srp_only_optimum<'py>(
    py: Python<'py>,
    sun_tnh: &Bound<'py, PyAny>,
    sign: i32,
) -> PyResult<Bound<'py, PyAny>> {
    map_sun(py, sun_tnh, |s| l::optima::srp_only_optimum(s, sign))
}

/// The no-drag solution: unit normal perpendicular to t maximising sign*a_h (section IV).
#[pyfunction]
#[pyo3(signature = (sun_tnh, sign = 1))]
fn no_drag_solution<'py>(
    py: Python<'py>,
    sun_tnh: &Bound<'py, PyAny>,
    sign: i32,
) -> PyResult<Bound<'py, PyAny>> {
    map_sun(py, sun_tnh, |s| l::optima::no_drag_solution(s, sign))
}

/// (alpha_n, beta_n) [rad] maximising sign*a_h under the atmosphere alone (eqs 30, 51; chi by atan2).
#[pyfunction]
#[pyo3(signature = (sigma_n = 0.8, sigma_t = 0.8, vb_over_v = 0.05, sign = 1))]
fn aero_only_optimum(
    sigma_n: f64,
    sigma_t: f64,
    vb_over_v: f64,
    sign: i32,
) -> PyResult<(f64, f64)> {
    l::optima::aero_only_optimum(
        &l::FreeMolecular {
            sigma_n,
            sigma_t,
            vb_over_v,
        },
        sign,
    )
    .py()
}

/// Unit vector(s) from right ascension alpha and declination beta in t,n,h (eq 3).
#[pyfunction]
fn normal_from_angles<'py>(
    py: Python<'py>,
    alpha: &Bound<'py, PyAny>,
    beta: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let (a, s1) = scalars(alpha, "alpha")?;
    let (b, s2) = scalars(beta, "beta")?;
    let single = s1 && s2;
    let n = if s1 { b.len() } else { a.len() };
    let a = fit(a, s1, n, "alpha")?;
    let b = fit(b, s2, n, "beta")?;
    let out = (0..n)
        .map(|i| l::frames::unit_from_angles(a[i], b[i]).map_err(|e| row_error(e, i, single)))
        .collect::<core::Result<Vec<_>>>()
        .py()?;
    Ok(vecs_out(py, &out, single))
}

/// (alpha, beta) [rad] of unit vector(s) in t,n,h (inverse of eq 3; alpha in [0, 2 pi)).
#[pyfunction]
fn angles_from_normal<'py>(
    py: Python<'py>,
    v: &Bound<'py, PyAny>,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    let (vs, single) = vectors(v, "v")?;
    let out = vs
        .iter()
        .enumerate()
        .map(|(i, x)| l::frames::angles_from_unit(x).map_err(|e| row_error(e, i, single)))
        .collect::<core::Result<Vec<_>>>()
        .py()?;
    Ok((
        scalars_out(py, out.iter().map(|x| x.0).collect(), single)?,
        scalars_out(py, out.iter().map(|x| x.1).collect(), single)?,
    ))
}

fn mat_cols<'py>(py: Python<'py>, cols: [Vec3; 3]) -> Bound<'py, PyAny> {
    Array2::from_shape_fn((3, 3), |(i, j)| cols[j][i])
        .into_pyarray(py)
        .into_any()
}

/// (3, 3) matrix with columns t, n, h (inertial components) of the state (r, v).
#[pyfunction]
fn tnh_frame<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let f = l::Tnh::from_state(&vector(r, "r")?, &vector(v, "v")?).py()?;
    Ok(mat_cols(py, [f.t, f.n, f.h]))
}

/// (3, 3) matrix with columns r, theta, h (inertial components) of the state (r, v).
#[pyfunction]
fn rth_frame<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let f = l::Rth::from_state(&vector(r, "r")?, &vector(v, "v")?).py()?;
    Ok(mat_cols(py, [f.r, f.theta, f.h]))
}

/// Unit spacecraft-to-Sun vector in t,n,h from the Sun's geocentric position (m).
#[pyfunction]
fn sun_tnh<'py>(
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
fn relative_velocity<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
    omega: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let w = l::frames::relative_velocity(&vector(r, "r")?, &vector(v, "v")?, omega).py()?;
    Ok(vec_out(py, &w))
}

fn kep_dict<'py>(py: Python<'py>, k: &l::Keplerian) -> PyResult<Bound<'py, PyDict>> {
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
fn keplerian_from_state<'py>(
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
fn state_from_keplerian<'py>(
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
fn equinoctial_from_state<'py>(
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
fn state_from_equinoctial<'py>(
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
fn accel_rth(r: &Vec3, v: &Vec3, acc: &Vec3, frame: &str) -> PyResult<Vec3> {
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
fn keplerian_rates<'py>(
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
fn equinoctial_rates<'py>(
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

/// Free-molecular (force N, moment N m about the reference point) of a tensor sail moving at
/// `velocity` (m/s, body frame, relative to the gas) through `density` (kg/m^3).
#[pyfunction]
#[pyo3(signature = (tensors, velocity, density, sigma_n = 0.8, sigma_t = 0.8, vb_over_v = 0.05, validity = "error"))]
#[allow(clippy::too_many_arguments)]
fn aero_force_moment<'py>(
    py: Python<'py>,
    tensors: &SailTensors,
    velocity: &Bound<'py, PyAny>,
    density: &Bound<'py, PyAny>,
    sigma_n: f64,
    sigma_t: f64,
    vb_over_v: f64,
    validity: &str,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    let model = l::TensorAero::new(gas(sigma_n, sigma_t, vb_over_v)?);
    let pol = crate::convert::validity(validity)?;
    let (vs, single) = vectors(velocity, "velocity")?;
    let (rho, s2) = scalars(density, "density")?;
    let rho = fit(rho, s2, vs.len(), "density")?;
    let t = &tensors.inner;
    let out = py
        .detach(|| {
            vs.iter()
                .zip(&rho)
                .enumerate()
                .map(|(i, (v, d))| {
                    model
                        .force_moment(t, v, *d, pol)
                        .map_err(|e| row_error(e, i, single))
                })
                .collect::<core::Result<Vec<_>>>()
        })
        .py()?;
    let f: Vec<Vec3> = out.iter().map(|x| x.force).collect();
    let m: Vec<Vec3> = out.iter().map(|x| x.moment).collect();
    Ok((vecs_out(py, &f, single), vecs_out(py, &m, single)))
}

/// The paper's Sun: unit Earth-to-Sun direction(s) at t_s seconds (circular on the ecliptic).
#[pyfunction]
#[pyo3(signature = (t_s, lambda0 = 0.0, period_s = l::sun::TROPICAL_YEAR_S, obliquity = l::sun::OBLIQUITY_PAPER_RAD))]
fn paper_sun_direction<'py>(
    py: Python<'py>,
    t_s: &Bound<'py, PyAny>,
    lambda0: f64,
    period_s: f64,
    obliquity: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let (t, single) = scalars(t_s, "t_s")?;
    let out = t
        .iter()
        .enumerate()
        .map(|(i, x)| {
            l::sun::paper_sun_direction(*x, lambda0, period_s, obliquity)
                .map_err(|e| row_error(e, i, single))
        })
        .collect::<core::Result<Vec<_>>>()
        .py()?;
    Ok(vecs_out(py, &out, single))
}

/// Low-precision solar position (Astronomical Almanac, ~0.01 deg): (unit direction, distance m),
/// equator and equinox of date, at Julian date jd.
#[pyfunction]
fn low_precision_sun<'py>(py: Python<'py>, jd: f64) -> PyResult<(Bound<'py, PyAny>, f64)> {
    let (u, d) = l::sun::low_precision_sun(jd).py()?;
    Ok((vec_out(py, &u), d))
}

/// Julian date of a Gregorian calendar date (day may be fractional).
#[pyfunction]
fn julian_date(year: i32, month: u32, day: f64) -> PyResult<f64> {
    l::sun::julian_date(year, month, day).py()
}

fn per_position<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    f: impl Fn(&Vec3) -> core::Result<f64>,
) -> PyResult<Bound<'py, PyAny>> {
    let (rs, single) = vectors(r, "r")?;
    let out = rs
        .iter()
        .enumerate()
        .map(|(i, x)| f(x).map_err(|e| row_error(e, i, single)))
        .collect::<core::Result<Vec<_>>>()
        .py()?;
    scalars_out(py, out, single)
}

/// Cylindrical Earth shadow: 0 in shadow, 1 in sunlight, for r (3,) or (N, 3) in m.
#[pyfunction]
#[pyo3(signature = (r, sun_direction, body_radius_m = l::R_EARTH_M))]
fn shadow_cylindrical<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    sun_direction: &Bound<'py, PyAny>,
    body_radius_m: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let s = vector(sun_direction, "sun_direction")?;
    per_position(py, r, |x| l::shadow::cylindrical(x, &s, body_radius_m))
}

/// Conical Earth shadow with penumbra: the visible fraction of the solar disk (0 to 1).
#[pyfunction]
#[pyo3(signature = (r, sun_position, body_radius_m = l::R_EARTH_M, sun_radius_m = core::R_SUN_M))]
fn shadow_conical<'py>(
    py: Python<'py>,
    r: &Bound<'py, PyAny>,
    sun_position: &Bound<'py, PyAny>,
    body_radius_m: f64,
    sun_radius_m: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let s = vector(sun_position, "sun_position")?;
    per_position(py, r, |x| {
        l::shadow::conical(x, &s, body_radius_m, sun_radius_m)
    })
}

/// J2 acceleration (m/s^2) at r (3,) or (N, 3), z along the polar axis.
#[pyfunction]
#[pyo3(signature = (r, mu = l::MU_EARTH, radius_m = l::R_EARTH_M, j2 = l::j2::J2_EARTH))]
fn j2_acceleration<'py>(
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

/// NRLMSISE-00 (through the `nrlmsise00` crate), SI units, local solar time from UT and longitude.
#[pyclass(module = "solarsail._native", name = "Nrlmsise00", frozen)]
pub struct Nrlmsise00 {
    inner: l::msis::Nrlmsise00,
}

impl Nrlmsise00 {
    /// Evaluates the model at every row of the broadcast position/time arguments.
    #[allow(clippy::too_many_arguments)]
    fn rows(
        &self,
        day_of_year: u32,
        seconds_ut: &Bound<'_, PyAny>,
        altitude_m: &Bound<'_, PyAny>,
        latitude_rad: &Bound<'_, PyAny>,
        longitude_rad: &Bound<'_, PyAny>,
        f107_average: f64,
        f107_previous_day: f64,
        ap: &Bound<'_, PyAny>,
        local_solar_time_h: Option<f64>,
    ) -> PyResult<(Vec<l::msis::MsisOutput>, bool)> {
        let args = [
            scalars(seconds_ut, "seconds_ut")?,
            scalars(altitude_m, "altitude_m")?,
            scalars(latitude_rad, "latitude_rad")?,
            scalars(longitude_rad, "longitude_rad")?,
        ];
        let names = ["seconds_ut", "altitude_m", "latitude_rad", "longitude_rad"];
        let single = args.iter().all(|a| a.1);
        let n = args
            .iter()
            .filter(|a| !a.1)
            .map(|a| a.0.len())
            .max()
            .unwrap_or(1);
        let cols = args
            .into_iter()
            .zip(names)
            .map(|((v, s), name)| fit(v, s, n, name))
            .collect::<PyResult<Vec<_>>>()?;
        let apv = f64_array(ap, "ap")?;
        let ap = match apv.shape() {
            [] => l::msis::Ap::Daily(apv.iter().copied().next().unwrap_or(f64::NAN)),
            [7] => {
                let mut h = [0.0; 7];
                for (k, x) in apv.iter().enumerate() {
                    h[k] = *x;
                }
                l::msis::Ap::History(h)
            }
            s => {
                return Err(invalid(
                    "ap",
                    "a daily Ap (number) or the 7-element ap history",
                    format!("shape {s:?}"),
                ))
            }
        };
        let out = (0..n)
            .map(|i| {
                self.inner
                    .evaluate(&l::msis::MsisInput {
                        day_of_year,
                        seconds_ut: cols[0][i],
                        altitude_m: cols[1][i],
                        latitude_rad: cols[2][i],
                        longitude_rad: cols[3][i],
                        f107_average,
                        f107_previous_day,
                        ap,
                        local_solar_time_h,
                    })
                    .map_err(|e| row_error(e, i, single))
            })
            .collect::<core::Result<Vec<_>>>()
            .py()?;
        Ok((out, single))
    }
}

#[pymethods]
impl Nrlmsise00 {
    #[new]
    fn new() -> Self {
        Nrlmsise00 {
            inner: l::msis::Nrlmsise00::new(),
        }
    }

    /// Total mass density for drag (with anomalous oxygen), kg/m^3. Position and time arguments
    /// are numbers or 1-d arrays of one length; ap is the daily Ap or the 7-element history.
    #[pyo3(signature = (day_of_year, seconds_ut, altitude_m, latitude_rad, longitude_rad, f107_average, f107_previous_day, ap, local_solar_time_h = None))]
    #[allow(clippy::too_many_arguments)]
    fn density<'py>(
        &self,
        py: Python<'py>,
        day_of_year: u32,
        seconds_ut: &Bound<'py, PyAny>,
        altitude_m: &Bound<'py, PyAny>,
        latitude_rad: &Bound<'py, PyAny>,
        longitude_rad: &Bound<'py, PyAny>,
        f107_average: f64,
        f107_previous_day: f64,
        ap: &Bound<'py, PyAny>,
        local_solar_time_h: Option<f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (out, single) = self.rows(
            day_of_year,
            seconds_ut,
            altitude_m,
            latitude_rad,
            longitude_rad,
            f107_average,
            f107_previous_day,
            ap,
            local_solar_time_h,
        )?;
        scalars_out(py, out.iter().map(|o| o.density).collect(), single)
    }

    /// Everything the model returns, as a dict of numbers or arrays: density,
    /// density_without_anomalous_oxygen [kg/m^3], temperature, exospheric_temperature [K],
    /// number_densities [m^-3] ((8,) or (N, 8): He, O, N2, O2, Ar, H, N, anomalous O).
    #[pyo3(signature = (day_of_year, seconds_ut, altitude_m, latitude_rad, longitude_rad, f107_average, f107_previous_day, ap, local_solar_time_h = None))]
    #[allow(clippy::too_many_arguments)]
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        day_of_year: u32,
        seconds_ut: &Bound<'py, PyAny>,
        altitude_m: &Bound<'py, PyAny>,
        latitude_rad: &Bound<'py, PyAny>,
        longitude_rad: &Bound<'py, PyAny>,
        f107_average: f64,
        f107_previous_day: f64,
        ap: &Bound<'py, PyAny>,
        local_solar_time_h: Option<f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let (out, single) = self.rows(
            day_of_year,
            seconds_ut,
            altitude_m,
            latitude_rad,
            longitude_rad,
            f107_average,
            f107_previous_day,
            ap,
            local_solar_time_h,
        )?;
        let d = PyDict::new(py);
        d.set_item(
            "density",
            scalars_out(py, out.iter().map(|o| o.density).collect(), single)?,
        )?;
        d.set_item(
            "density_without_anomalous_oxygen",
            scalars_out(
                py,
                out.iter()
                    .map(|o| o.density_without_anomalous_oxygen)
                    .collect(),
                single,
            )?,
        )?;
        d.set_item(
            "temperature",
            scalars_out(py, out.iter().map(|o| o.temperature).collect(), single)?,
        )?;
        d.set_item(
            "exospheric_temperature",
            scalars_out(
                py,
                out.iter().map(|o| o.exospheric_temperature).collect(),
                single,
            )?,
        )?;
        let nd = Array2::from_shape_fn((out.len(), 8), |(i, j)| out[i].number_densities[j]);
        if single {
            d.set_item("number_densities", nd.row(0).to_owned().into_pyarray(py))?;
        } else {
            d.set_item("number_densities", nd.into_pyarray(py))?;
        }
        Ok(d)
    }

    fn __repr__(&self) -> String {
        "Nrlmsise00()".to_string()
    }
}

/// Registers the LEO classes, functions and constants.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<FlatPlate>()?;
    m.add_class::<ExponentialAtmosphere>()?;
    m.add_class::<Nrlmsise00>()?;
    m.add_function(wrap_pyfunction!(srp_only_optimum, m)?)?;
    m.add_function(wrap_pyfunction!(no_drag_solution, m)?)?;
    m.add_function(wrap_pyfunction!(aero_only_optimum, m)?)?;
    m.add_function(wrap_pyfunction!(normal_from_angles, m)?)?;
    m.add_function(wrap_pyfunction!(angles_from_normal, m)?)?;
    m.add_function(wrap_pyfunction!(tnh_frame, m)?)?;
    m.add_function(wrap_pyfunction!(rth_frame, m)?)?;
    m.add_function(wrap_pyfunction!(sun_tnh, m)?)?;
    m.add_function(wrap_pyfunction!(relative_velocity, m)?)?;
    m.add_function(wrap_pyfunction!(keplerian_from_state, m)?)?;
    m.add_function(wrap_pyfunction!(state_from_keplerian, m)?)?;
    m.add_function(wrap_pyfunction!(equinoctial_from_state, m)?)?;
    m.add_function(wrap_pyfunction!(state_from_equinoctial, m)?)?;
    m.add_function(wrap_pyfunction!(keplerian_rates, m)?)?;
    m.add_function(wrap_pyfunction!(equinoctial_rates, m)?)?;
    m.add_function(wrap_pyfunction!(aero_force_moment, m)?)?;
    m.add_function(wrap_pyfunction!(paper_sun_direction, m)?)?;
    m.add_function(wrap_pyfunction!(low_precision_sun, m)?)?;
    m.add_function(wrap_pyfunction!(julian_date, m)?)?;
    m.add_function(wrap_pyfunction!(shadow_cylindrical, m)?)?;
    m.add_function(wrap_pyfunction!(shadow_conical, m)?)?;
    m.add_function(wrap_pyfunction!(j2_acceleration, m)?)?;
    m.add("MU_EARTH", l::MU_EARTH)?;
    m.add("MU_EARTH_PAPER", l::MU_EARTH_PAPER)?;
    m.add("R_EARTH_M", l::R_EARTH_M)?;
    m.add("R_EARTH_PAPER_M", l::R_EARTH_PAPER_M)?;
    m.add("OMEGA_EARTH_RAD_S", l::OMEGA_EARTH_RAD_S)?;
    m.add("ETA_PAPER", l::ETA_PAPER)?;
    m.add("J2_EARTH", l::j2::J2_EARTH)?;
    m.add("OBLIQUITY_PAPER_RAD", l::sun::OBLIQUITY_PAPER_RAD)?;
    m.add("TROPICAL_YEAR_S", l::sun::TROPICAL_YEAR_S)?;
    Ok(())
}
