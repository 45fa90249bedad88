//! The flat plate of paper 001 (SRP and free-molecular flow), its analytic optima, and
//! tensor-sail aerodynamics.

#[allow(unused_imports)]
use super::*;

pub(super) fn gas(sigma_n: f64, sigma_t: f64, vb_over_v: f64) -> PyResult<l::FreeMolecular> {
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

/// Unit normal (t,n,h) maximising sign*a_h under SRP alone (eq 24; limits of eq 25 corrected).
#[pyfunction]
#[pyo3(signature = (sun_tnh, sign = 1))]
pub(super) fn srp_only_optimum<'py>(
    py: Python<'py>,
    sun_tnh: &Bound<'py, PyAny>,
    sign: i64,
) -> PyResult<Bound<'py, PyAny>> {
    let ext = l::optima::Extremum::from_sign("sign", sign).py()?;
    map_sun(py, sun_tnh, |s| l::optima::srp_only_optimum(s, ext))
}

/// The no-drag solution: unit normal perpendicular to t maximising sign*a_h (section IV).
#[pyfunction]
#[pyo3(signature = (sun_tnh, sign = 1))]
pub(super) fn no_drag_solution<'py>(
    py: Python<'py>,
    sun_tnh: &Bound<'py, PyAny>,
    sign: i64,
) -> PyResult<Bound<'py, PyAny>> {
    let ext = l::optima::Extremum::from_sign("sign", sign).py()?;
    map_sun(py, sun_tnh, |s| l::optima::no_drag_solution(s, ext))
}

/// (alpha_n, beta_n) [rad] maximising sign*a_h under the atmosphere alone (eqs 30, 51; chi by atan2).
#[pyfunction]
#[pyo3(signature = (sigma_n = 0.8, sigma_t = 0.8, vb_over_v = 0.05, sign = 1))]
pub(super) fn aero_only_optimum(
    sigma_n: f64,
    sigma_t: f64,
    vb_over_v: f64,
    sign: i64,
) -> PyResult<(f64, f64)> {
    let ext = l::optima::Extremum::from_sign("sign", sign).py()?;
    l::optima::aero_only_optimum(
        &l::FreeMolecular {
            sigma_n,
            sigma_t,
            vb_over_v,
        },
        ext,
    )
    .py()
}

/// Unit vector(s) from right ascension alpha and declination beta in t,n,h (eq 3).
#[pyfunction]
pub(super) fn normal_from_angles<'py>(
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
        .map(|i| {
            core::orbit::frames::unit_from_angles(a[i], b[i]).map_err(|e| row_error(e, i, single))
        })
        .collect::<core::Result<Vec<_>>>()
        .py()?;
    Ok(vecs_out(py, &out, single))
}

/// (alpha, beta) [rad] of unit vector(s) in t,n,h (inverse of eq 3; alpha in [0, 2 pi)).
#[pyfunction]
pub(super) fn angles_from_normal<'py>(
    py: Python<'py>,
    v: &Bound<'py, PyAny>,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    let (vs, single) = vectors(v, "v")?;
    let out = vs
        .iter()
        .enumerate()
        .map(|(i, x)| core::orbit::frames::angles_from_unit(x).map_err(|e| row_error(e, i, single)))
        .collect::<core::Result<Vec<_>>>()
        .py()?;
    Ok((
        scalars_out(py, out.iter().map(|x| x.0).collect(), single)?,
        scalars_out(py, out.iter().map(|x| x.1).collect(), single)?,
    ))
}

/// Free-molecular (force N, moment N m about the reference point) of a tensor sail moving at
/// `velocity` (m/s, body frame, relative to the gas) through `density` (kg/m^3).
#[pyfunction]
#[pyo3(signature = (tensors, velocity, density, sigma_n = 0.8, sigma_t = 0.8, vb_over_v = 0.05, validity = "error"))]
#[allow(clippy::too_many_arguments)]
pub(super) fn aero_force_moment<'py>(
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
