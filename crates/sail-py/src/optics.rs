//! `Optics` and `SolarPressure`.

use crate::batch;
use crate::errors::IntoPy;
use pyo3::prelude::*;
use sail_core as core;

/// Optical properties of the sail film (McInnes' non-ideal model).
#[pyclass(module = "solarsail._native", name = "Optics", frozen, from_py_object)]
#[derive(Clone)]
pub struct Optics {
    pub inner: core::Optics,
}

#[pymethods]
impl Optics {
    #[new]
    #[pyo3(signature = (rho, s, b_front, b_back, eps_front, eps_back))]
    fn new(
        rho: f64,
        s: f64,
        b_front: f64,
        b_back: f64,
        eps_front: f64,
        eps_back: f64,
    ) -> PyResult<Self> {
        Ok(Optics {
            inner: core::Optics::new(rho, s, b_front, b_back, eps_front, eps_back).py()?,
        })
    }

    /// The ideal sail, rho = s = 1.
    #[staticmethod]
    fn ideal() -> Self {
        Optics {
            inner: core::Optics::ideal(),
        }
    }

    #[getter]
    fn rho(&self) -> f64 {
        self.inner.rho
    }
    #[getter]
    fn s(&self) -> f64 {
        self.inner.s
    }
    #[getter]
    fn b_front(&self) -> f64 {
        self.inner.b_front
    }
    #[getter]
    fn b_back(&self) -> f64 {
        self.inner.b_back
    }
    #[getter]
    fn eps_front(&self) -> f64 {
        self.inner.eps_front
    }
    #[getter]
    fn eps_back(&self) -> f64 {
        self.inner.eps_back
    }
    /// a1 = 1 + rho s.
    #[getter]
    fn a1(&self) -> f64 {
        self.inner.a1()
    }
    /// a2 = B_f (1 - s) rho + (1 - rho)(eps_f B_f - eps_b B_b)/(eps_f + eps_b).
    #[getter]
    fn a2(&self) -> f64 {
        self.inner.a2()
    }
    /// a3 = 1 - rho s.
    #[getter]
    fn a3(&self) -> f64 {
        self.inner.a3()
    }
    /// The same film seen from its back (front/back B and eps swapped).
    fn flipped(&self) -> Self {
        Optics {
            inner: self.inner.flipped(),
        }
    }
    fn __eq__(&self, other: &Optics) -> bool {
        self.inner == other.inner
    }
    /// Pickle support: the core's JSON document of the optics.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        crate::pickle::reduce(slf.as_any(), slf.get().inner.to_json().py()?)
    }

    /// Rebuilds optics from the state of `__reduce__`, checked by the core.
    #[staticmethod]
    fn _from_state(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let text = crate::pickle::state_text(state)?;
        Ok(Optics {
            inner: core::Optics::from_json(&text).py()?,
        })
    }

    fn __repr__(&self) -> String {
        let o = &self.inner;
        format!(
            "Optics(rho={}, s={}, b_front={}, b_back={}, eps_front={}, eps_back={})",
            o.rho, o.s, o.b_front, o.b_back, o.eps_front, o.eps_back
        )
    }
}

/// Solar radiation pressure against distance: point source or finite solar disk (eq 3).
#[pyclass(
    module = "solarsail._native",
    name = "SolarPressure",
    frozen,
    from_py_object
)]
#[derive(Clone)]
pub struct SolarPressure {
    pub inner: core::SolarPressure,
}

#[pymethods]
impl SolarPressure {
    /// P(r) = P1 (AU / r)^2.
    #[staticmethod]
    #[pyo3(signature = (p_1au_n_m2 = core::P_1AU_N_M2))]
    fn point_source(p_1au_n_m2: f64) -> PyResult<Self> {
        Ok(SolarPressure {
            inner: core::SolarPressure::point_source(p_1au_n_m2).py()?,
        })
    }

    /// Eq 3, normalised so that P(1 AU) = P1.
    #[staticmethod]
    #[pyo3(signature = (p_1au_n_m2 = core::P_1AU_N_M2))]
    fn finite_disk(p_1au_n_m2: f64) -> PyResult<Self> {
        Ok(SolarPressure {
            inner: core::SolarPressure::finite_disk(p_1au_n_m2).py()?,
        })
    }

    /// "point_source" or "finite_disk".
    #[getter]
    fn kind(&self) -> &'static str {
        match self.inner {
            core::SolarPressure::PointSource { .. } => "point_source",
            core::SolarPressure::FiniteDisk { .. } => "finite_disk",
        }
    }

    #[getter]
    fn p_1au_n_m2(&self) -> f64 {
        self.inner.p_1au_n_m2()
    }

    /// Pressure in N/m^2 at distance_m (scalar or array).
    fn pressure<'py>(
        &self,
        py: Python<'py>,
        distance_m: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.map(py, distance_m, |r| self.inner.pressure(r))
    }

    /// dP/dr in N/m^3 at distance_m (scalar or array).
    fn derivative<'py>(
        &self,
        py: Python<'py>,
        distance_m: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.map(py, distance_m, |r| self.inner.derivative(r))
    }

    /// Pickle support: the core's JSON document of the pressure model.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        crate::pickle::reduce(slf.as_any(), slf.get().inner.to_json().py()?)
    }

    /// Rebuilds a pressure model from the state of `__reduce__`, checked by the core.
    #[staticmethod]
    fn _from_state(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let text = crate::pickle::state_text(state)?;
        Ok(SolarPressure {
            inner: core::SolarPressure::from_json(&text).py()?,
        })
    }

    fn __repr__(&self) -> String {
        format!(
            "SolarPressure.{}(p_1au_n_m2={})",
            self.kind(),
            self.inner.p_1au_n_m2()
        )
    }
}

impl SolarPressure {
    /// `f(distance)` for every element of `distance_m`, in its shape.
    fn map<'py>(
        &self,
        py: Python<'py>,
        distance_m: &Bound<'py, PyAny>,
        f: impl Fn(f64) -> core::Result<f64> + Sync,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (d, shape) = batch::scalars_any(distance_m, "distance_m")?;
        Ok(batch::rows(&[&d])?
            .run(py, |i| f(d.at(i)))?
            .scalars_shaped(py, &shape))
    }
}
