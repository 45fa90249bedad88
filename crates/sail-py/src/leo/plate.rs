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

impl FlatPlate {
    /// The core plate.
    pub(crate) fn core(&self) -> &l::FlatPlate {
        &self.inner
    }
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
        let n = batch::vectors(normal_tnh, "normal_tnh")?;
        let s = batch::vectors(sun_tnh, "sun_tnh")?;
        let p = &self.inner;
        Ok(batch::rows(&[&n, &s])?
            .run(py, |i| {
                p.srp_acceleration(&n.at(i), &s.at(i)).map_err(rename)
            })?
            .vectors(py))
    }

    /// Aerodynamic acceleration in m/s^2, t,n,h, flow along t (eqs 4-10).
    fn aero_acceleration<'py>(
        &self,
        py: Python<'py>,
        normal_tnh: &Bound<'py, PyAny>,
        density: &Bound<'py, PyAny>,
        speed: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let n = batch::vectors(normal_tnh, "normal_tnh")?;
        let rho = batch::scalars(density, "density")?;
        let v = batch::scalars(speed, "speed")?;
        let p = &self.inner;
        Ok(batch::rows(&[&n, &rho, &v])?
            .run(py, |i| {
                p.aero_acceleration(&n.at(i), rho.at(i), v.at(i))
                    .map_err(rename)
            })?
            .vectors(py))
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
        let n = batch::vectors(normal_tnh, "normal_tnh")?;
        let w = batch::vectors(velocity, "velocity")?;
        let p = &self.inner;
        Ok(batch::rows(&[&n, &w])?
            .run(py, |i| {
                p.aero_acceleration_relative(&n.at(i), density, &w.at(i))
                    .map_err(rename)
            })?
            .vectors(py))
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
        let n = batch::vectors(normal_tnh, "normal_tnh")?;
        let s = batch::vectors(sun_tnh, "sun_tnh")?;
        let p = &self.inner;
        Ok(batch::rows(&[&n, &s])?
            .run(py, |i| {
                p.acceleration(&n.at(i), &s.at(i), density, speed)
                    .map_err(rename)
            })?
            .vectors(py))
    }

    /// Pickle support: the core's JSON document of the plate.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        crate::pickle::reduce(slf.as_any(), slf.get().inner.to_json().py()?)
    }

    /// Rebuilds the plate from the state of `__reduce__`, checked by the core.
    #[staticmethod]
    fn _from_state(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let text = crate::pickle::state_text(state)?;
        Ok(FlatPlate {
            inner: l::FlatPlate::from_json(&text).py()?,
        })
    }

    fn __repr__(&self) -> String {
        let p = &self.inner;
        format!(
            "FlatPlate(a0={}, area_to_mass={}, sigma_n={}, sigma_t={}, vb_over_v={})",
            p.a0, p.area_to_mass, p.gas.sigma_n, p.gas.sigma_t, p.gas.vb_over_v
        )
    }
}

/// The `sign` argument (+1 for the maximum, −1 for the minimum; +1 when left out).
fn extremum(sign: Option<&Bound<'_, PyAny>>) -> PyResult<l::optima::Extremum> {
    let sign = sign.map_or(Ok(1), |s| crate::convert::int_in(s, "sign", -1, 1))?;
    l::optima::Extremum::from_sign("sign", sign).py()
}

/// Unit normal (t,n,h) maximising sign*a_h under SRP alone (eq 24; limits of eq 25 corrected).
#[pyfunction]
#[pyo3(signature = (sun_tnh, sign = None), text_signature = "(sun_tnh, sign=1)")]
pub(super) fn srp_only_optimum<'py>(
    py: Python<'py>,
    sun_tnh: &Bound<'py, PyAny>,
    sign: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let ext = extremum(sign)?;
    let s = batch::vectors(sun_tnh, "sun_tnh")?;
    Ok(batch::rows(&[&s])?
        .run(py, |i| {
            l::optima::srp_only_optimum(&s.at(i), ext).map_err(rename)
        })?
        .vectors(py))
}

/// The no-drag solution: unit normal perpendicular to t maximising sign*a_h (section IV).
#[pyfunction]
#[pyo3(signature = (sun_tnh, sign = None), text_signature = "(sun_tnh, sign=1)")]
pub(super) fn no_drag_solution<'py>(
    py: Python<'py>,
    sun_tnh: &Bound<'py, PyAny>,
    sign: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let ext = extremum(sign)?;
    let s = batch::vectors(sun_tnh, "sun_tnh")?;
    Ok(batch::rows(&[&s])?
        .run(py, |i| {
            l::optima::no_drag_solution(&s.at(i), ext).map_err(rename)
        })?
        .vectors(py))
}

/// (alpha_n, beta_n) [rad] maximising sign*a_h under the atmosphere alone (eqs 30, 51; chi by atan2).
#[pyfunction]
#[pyo3(
    signature = (sigma_n = 0.8, sigma_t = 0.8, vb_over_v = 0.05, sign = None),
    text_signature = "(sigma_n=0.8, sigma_t=0.8, vb_over_v=0.05, sign=1)"
)]
pub(super) fn aero_only_optimum(
    sigma_n: f64,
    sigma_t: f64,
    vb_over_v: f64,
    sign: Option<&Bound<'_, PyAny>>,
) -> PyResult<(f64, f64)> {
    let ext = extremum(sign)?;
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
    let a = batch::scalars(alpha, "alpha")?;
    let b = batch::scalars(beta, "beta")?;
    Ok(batch::rows(&[&a, &b])?
        .run(py, |i| {
            core::orbit::frames::unit_from_angles(a.at(i), b.at(i))
        })?
        .vectors(py))
}

/// (alpha, beta) [rad] of unit vector(s) in t,n,h (inverse of eq 3; alpha in [0, 2 pi)).
#[pyfunction]
pub(super) fn angles_from_normal<'py>(
    py: Python<'py>,
    v: &Bound<'py, PyAny>,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    let u = batch::vectors(v, "v")?;
    let out = batch::rows(&[&u])?.run(py, |i| core::orbit::frames::angles_from_unit(&u.at(i)))?;
    let (alpha, beta) = out.split();
    Ok((alpha.scalars(py), beta.scalars(py)))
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
    let w = batch::vectors(velocity, "velocity")?;
    let rho = batch::scalars(density, "density")?;
    let t = &tensors.inner;
    let out = batch::rows(&[&w, &rho])?.costly().run(py, |i| {
        model
            .force_moment(t, &w.at(i), rho.at(i), pol)
            .map(|x| (x.force, x.moment))
    })?;
    let (f, m) = out.split();
    Ok((f.vectors(py), m.vectors(py)))
}
