//! `Sail`: force, moment, moment about a point, centre-of-pressure line, batches.

use crate::batch::{self, Out};
use crate::convert::{array_out, mat_out, vec_out, vector};
use crate::errors::IntoPy;
use crate::optics::{Optics, SolarPressure};
use crate::tensors::SailTensors;
use pyo3::prelude::*;
use sail_core as core;
use sail_core::Vec3;

/// Four arrays returned together.
type Four<'py> = (
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
);

/// A sail: parts (tensors with their optics) and a solar pressure model.
#[pyclass(module = "solarsail._native", name = "Sail", frozen, from_py_object)]
#[derive(Clone)]
pub struct Sail {
    pub inner: core::Sail,
}

impl Sail {
    /// The `part` argument: an index from 0 to the number of parts − 1 (0 when left out).
    fn part(&self, part: Option<&Bound<'_, PyAny>>) -> PyResult<usize> {
        let last = self.inner.parts().len().saturating_sub(1);
        part.map_or(Ok(0), |p| crate::convert::usize_in(p, "part", 0, last))
    }

    /// `f(sail, r_hat, distance)` for every row of the broadcast (r_hat, distance_m).
    fn batch<R: batch::Row>(
        &self,
        py: Python<'_>,
        r_hat: &Bound<'_, PyAny>,
        distance_m: &Bound<'_, PyAny>,
        f: impl Fn(&core::Sail, &Vec3, f64) -> core::Result<R> + Sync,
    ) -> PyResult<Out<R::Store>> {
        let r = batch::vectors(r_hat, "r_hat")?;
        let d = batch::scalars(distance_m, "distance_m")?;
        let sail = &self.inner;
        batch::rows(&[&r, &d])?
            .costly()
            .run(py, |i| f(sail, &r.at(i), d.at(i)))
    }
}

/// The parts of `Sail.from_parts`: an iterable of (SailTensors, Optics) pairs; a pair of
/// another length is an `InvalidInputError`, another type a `TypeError`, each naming `parts[i]`.
fn sail_parts(parts: &Bound<'_, PyAny>) -> PyResult<Vec<core::SailPart>> {
    use pyo3::exceptions::PyTypeError;
    let items = parts.try_iter().map_err(|_| {
        PyTypeError::new_err("`parts` must be an iterable of (SailTensors, Optics) pairs")
    })?;
    let mut out = Vec::new();
    for (i, item) in items.enumerate() {
        let item = item?;
        let wrong_type = || {
            PyTypeError::new_err(format!(
                "`parts[{i}]` must be a (SailTensors, Optics) pair, got {}",
                item.get_type()
                    .name()
                    .map_or_else(|_| "?".to_string(), |n| n.to_string())
            ))
        };
        let n = item.len().map_err(|_| wrong_type())?;
        if n != 2 {
            return Err(crate::errors::invalid(
                &format!("parts[{i}]"),
                "a (SailTensors, Optics) pair",
                format!("a sequence of length {n}"),
            ));
        }
        let t: PyRef<'_, SailTensors> = item.get_item(0)?.extract().map_err(|_| wrong_type())?;
        let o: PyRef<'_, Optics> = item.get_item(1)?.extract().map_err(|_| wrong_type())?;
        out.push(core::SailPart {
            tensors: t.inner.clone(),
            optics: o.inner,
        });
    }
    Ok(out)
}

#[pymethods]
impl Sail {
    /// A one-part sail; pressure defaults to the point source (4.56e-6 N/m^2 at 1 AU).
    #[new]
    #[pyo3(signature = (tensors, optics, pressure = None))]
    fn new(
        tensors: &SailTensors,
        optics: &Optics,
        pressure: Option<&SolarPressure>,
    ) -> PyResult<Self> {
        let s = core::Sail::new(tensors.inner.clone(), optics.inner).py()?;
        Ok(Sail {
            inner: match pressure {
                Some(p) => s.with_pressure(p.inner),
                None => s,
            },
        })
    }

    /// A sail of several parts: a list of (SailTensors, Optics) pairs (optics groups).
    #[staticmethod]
    #[pyo3(signature = (parts, pressure = None))]
    fn from_parts(parts: &Bound<'_, PyAny>, pressure: Option<&SolarPressure>) -> PyResult<Self> {
        let parts = sail_parts(parts)?;
        let p = pressure.map_or_else(core::SolarPressure::default, |p| p.inner);
        Ok(Sail {
            inner: core::Sail::from_parts(parts, p).py()?,
        })
    }

    /// The same sail with another pressure model.
    fn with_pressure(&self, pressure: &SolarPressure) -> Self {
        Sail {
            inner: self.inner.clone().with_pressure(pressure.inner),
        }
    }

    #[getter]
    fn pressure(&self) -> SolarPressure {
        SolarPressure {
            inner: self.inner.pressure(),
        }
    }

    /// The moment reference point shared by all parts, shape (3,), m.
    #[getter]
    fn reference_point<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        crate::convert::vec_out(py, &self.inner.reference_point())
    }

    /// The parts as (SailTensors, Optics) pairs.
    #[getter]
    fn parts(&self) -> Vec<(SailTensors, Optics)> {
        self.inner
            .parts()
            .iter()
            .map(|p| {
                (
                    SailTensors {
                        inner: p.tensors.clone(),
                    },
                    Optics { inner: p.optics },
                )
            })
            .collect()
    }

    /// Force in N (eq 10); r_hat (3,) or (N, 3) from the Sun to the sail, body frame.
    #[pyo3(signature = (r_hat, distance_m, validity = "error"))]
    fn force<'py>(
        &self,
        py: Python<'py>,
        r_hat: &Bound<'py, PyAny>,
        distance_m: &Bound<'py, PyAny>,
        validity: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let v = crate::convert::validity(validity)?;
        let out = self.batch(py, r_hat, distance_m, |s, r, d| {
            Ok(s.evaluate(r, d, v)?.force)
        })?;
        Ok(out.vectors(py))
    }

    /// Moment in N m about the reference point (eq 17).
    #[pyo3(signature = (r_hat, distance_m, validity = "error"))]
    fn moment<'py>(
        &self,
        py: Python<'py>,
        r_hat: &Bound<'py, PyAny>,
        distance_m: &Bound<'py, PyAny>,
        validity: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let v = crate::convert::validity(validity)?;
        let out = self.batch(py, r_hat, distance_m, |s, r, d| {
            Ok(s.evaluate(r, d, v)?.moment)
        })?;
        Ok(out.vectors(py))
    }

    /// (force, moment) in one evaluation.
    #[pyo3(signature = (r_hat, distance_m, validity = "error"))]
    fn force_and_moment<'py>(
        &self,
        py: Python<'py>,
        r_hat: &Bound<'py, PyAny>,
        distance_m: &Bound<'py, PyAny>,
        validity: &str,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let v = crate::convert::validity(validity)?;
        let out = self.batch(py, r_hat, distance_m, |s, r, d| {
            s.evaluate(r, d, v).map(|x| (x.force, x.moment))
        })?;
        let (f, m) = out.split();
        Ok((f.vectors(py), m.vectors(py)))
    }

    /// Moment about `point` (body frame): M - (point - R0) x F (eq 24).
    #[pyo3(signature = (r_hat, distance_m, point, validity = "error"))]
    fn moment_about<'py>(
        &self,
        py: Python<'py>,
        r_hat: &Bound<'py, PyAny>,
        distance_m: &Bound<'py, PyAny>,
        point: &Bound<'py, PyAny>,
        validity: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let v = crate::convert::validity(validity)?;
        let p = vector(point, "point")?;
        let out = self.batch(py, r_hat, distance_m, |s, r, d| s.moment_about(r, d, &p, v))?;
        Ok(out.vectors(py))
    }

    /// The centre-of-pressure line (eq 26): (point, unit direction), each (3,) or (N, 3).
    #[pyo3(signature = (r_hat, distance_m, validity = "error"))]
    fn centre_of_pressure_line<'py>(
        &self,
        py: Python<'py>,
        r_hat: &Bound<'py, PyAny>,
        distance_m: &Bound<'py, PyAny>,
        validity: &str,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let v = crate::convert::validity(validity)?;
        let out = self.batch(py, r_hat, distance_m, |s, r, d| {
            s.centre_of_pressure_line(r, d, v)
        })?;
        let (a, b) = out.split();
        Ok((a.vectors(py), b.vectors(py)))
    }

    /// dF/dr_hat in N, projected by (I - r r^T) (eq 75, corrected): (3, 3) or (N, 3, 3).
    #[pyo3(signature = (r_hat, distance_m, validity = "error"))]
    fn force_jacobian<'py>(
        &self,
        py: Python<'py>,
        r_hat: &Bound<'py, PyAny>,
        distance_m: &Bound<'py, PyAny>,
        validity: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let v = crate::convert::validity(validity)?;
        let out = self.batch(py, r_hat, distance_m, |s, r, d| {
            Ok(mat_rows(&s.direction_jacobians(r, d, v)?.force))
        })?;
        Ok(out.arrays(py, &[3, 3]))
    }

    /// dM/dr_hat in N m, projected (eq 77, corrected): (3, 3) or (N, 3, 3).
    #[pyo3(signature = (r_hat, distance_m, validity = "error"))]
    fn moment_jacobian<'py>(
        &self,
        py: Python<'py>,
        r_hat: &Bound<'py, PyAny>,
        distance_m: &Bound<'py, PyAny>,
        validity: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let v = crate::convert::validity(validity)?;
        let out = self.batch(py, r_hat, distance_m, |s, r, d| {
            Ok(mat_rows(&s.direction_jacobians(r, d, v)?.moment))
        })?;
        Ok(out.arrays(py, &[3, 3]))
    }

    /// dF/d(rho, s, b_front, b_back, eps_front, eps_back) of part `part`: (3, 6) or (N, 3, 6).
    #[pyo3(
        signature = (r_hat, distance_m, part = None, validity = "error"),
        text_signature = "($self, r_hat, distance_m, part=0, validity='error')"
    )]
    fn force_optics_jacobian<'py>(
        &self,
        py: Python<'py>,
        r_hat: &Bound<'py, PyAny>,
        distance_m: &Bound<'py, PyAny>,
        part: Option<&Bound<'py, PyAny>>,
        validity: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let v = crate::convert::validity(validity)?;
        let part = self.part(part)?;
        let out = self.batch(py, r_hat, distance_m, |s, r, d| {
            Ok(rows36(&s.optics_jacobians(r, d, part, v)?.0))
        })?;
        Ok(out.arrays(py, &[3, 6]))
    }

    /// dM/d(rho, s, b_front, b_back, eps_front, eps_back) of part `part`: (3, 6) or (N, 3, 6).
    #[pyo3(
        signature = (r_hat, distance_m, part = None, validity = "error"),
        text_signature = "($self, r_hat, distance_m, part=0, validity='error')"
    )]
    fn moment_optics_jacobian<'py>(
        &self,
        py: Python<'py>,
        r_hat: &Bound<'py, PyAny>,
        distance_m: &Bound<'py, PyAny>,
        part: Option<&Bound<'py, PyAny>>,
        validity: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let v = crate::convert::validity(validity)?;
        let part = self.part(part)?;
        let out = self.batch(py, r_hat, distance_m, |s, r, d| {
            Ok(rows36(&s.optics_jacobians(r, d, part, v)?.1))
        })?;
        Ok(out.arrays(py, &[3, 6]))
    }

    /// (dF/dalpha, dF/ddelta, dM/dalpha, dM/ddelta), each (3,), at the eq 73 angles.
    #[pyo3(signature = (alpha, delta, distance_m, validity = "error"))]
    fn angle_partials<'py>(
        &self,
        py: Python<'py>,
        alpha: f64,
        delta: f64,
        distance_m: f64,
        validity: &str,
    ) -> PyResult<Four<'py>> {
        let p = self
            .inner
            .angle_partials(
                alpha,
                delta,
                distance_m,
                crate::convert::validity(validity)?,
            )
            .py()?;
        Ok((
            vec_out(py, &p[0]),
            vec_out(py, &p[1]),
            vec_out(py, &p[2]),
            vec_out(py, &p[3]),
        ))
    }

    /// (dF/dr, dM/dr) with respect to the Sun distance (eq 84), each (3,) or (N, 3).
    #[pyo3(signature = (r_hat, distance_m, validity = "error"))]
    fn distance_partials<'py>(
        &self,
        py: Python<'py>,
        r_hat: &Bound<'py, PyAny>,
        distance_m: &Bound<'py, PyAny>,
        validity: &str,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let v = crate::convert::validity(validity)?;
        let out = self.batch(py, r_hat, distance_m, |s, r, d| {
            s.distance_partials(r, d, v)
        })?;
        let (a, b) = out.split();
        Ok((a.vectors(py), b.vectors(py)))
    }

    /// Tensor-coefficient partials of part `part` (eqs 81-83): a TensorPartials of arrays d_j1
    /// (3, 3), d_j2 (3, 3, 3), d_j3 (3, 3, 3, 3), d_j2_unique (3, 6), d_j3_unique (3, 10), d_k2,
    /// d_k3, d_k3_unique (3, 18), d_l; first axis the force/moment component.
    #[pyo3(
        signature = (r_hat, distance_m, part = None, validity = "error"),
        text_signature = "($self, r_hat, distance_m, part=0, validity='error')"
    )]
    fn tensor_partials<'py>(
        &self,
        py: Python<'py>,
        r_hat: &Bound<'py, PyAny>,
        distance_m: f64,
        part: Option<&Bound<'py, PyAny>>,
        validity: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let part = self.part(part)?;
        let tp = self
            .inner
            .tensor_partials(
                &vector(r_hat, "r_hat")?,
                distance_m,
                part,
                crate::convert::validity(validity)?,
            )
            .py()?;
        let d = pyo3::types::PyDict::new(py);
        let flat2 = |a: &[[f64; 3]; 3]| a.iter().flatten().copied().collect::<Vec<f64>>();
        let flat3 =
            |a: &[[[f64; 3]; 3]; 3]| a.iter().flatten().flatten().copied().collect::<Vec<f64>>();
        let flat4 = |a: &[[[[f64; 3]; 3]; 3]; 3]| {
            a.iter()
                .flatten()
                .flatten()
                .flatten()
                .copied()
                .collect::<Vec<f64>>()
        };
        d.set_item("d_j1", array_out(py, &[3, 3], flat2(&tp.d_j1))?)?;
        d.set_item("d_j2", array_out(py, &[3, 3, 3], flat3(&tp.d_j2))?)?;
        d.set_item("d_j3", array_out(py, &[3, 3, 3, 3], flat4(&tp.d_j3))?)?;
        d.set_item(
            "d_j2_unique",
            array_out(
                py,
                &[3, 6],
                tp.d_j2_unique.iter().flatten().copied().collect(),
            )?,
        )?;
        d.set_item(
            "d_j3_unique",
            array_out(
                py,
                &[3, 10],
                tp.d_j3_unique.iter().flatten().copied().collect(),
            )?,
        )?;
        d.set_item("d_k2", array_out(py, &[3, 3, 3], flat3(&tp.d_k2))?)?;
        d.set_item("d_k3", array_out(py, &[3, 3, 3, 3], flat4(&tp.d_k3))?)?;
        d.set_item(
            "d_k3_unique",
            array_out(
                py,
                &[3, 18],
                tp.d_k3_unique.iter().flatten().copied().collect(),
            )?,
        )?;
        d.set_item("d_l", array_out(py, &[3, 3, 3], flat3(&tp.d_l))?)?;
        crate::results::record(py, "TensorPartials", &d)
    }

    /// (dM/dR_K2, dM/dR_K3, dM/dR_L) of part `part`'s reduced moment (eq 33), each (3, 3).
    #[pyo3(
        signature = (r_hat, distance_m, part = None, validity = "error"),
        text_signature = "($self, r_hat, distance_m, part=0, validity='error')"
    )]
    fn centre_partials<'py>(
        &self,
        py: Python<'py>,
        r_hat: &Bound<'py, PyAny>,
        distance_m: f64,
        part: Option<&Bound<'py, PyAny>>,
        validity: &str,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let part = self.part(part)?;
        let (a, b, c) = self
            .inner
            .centre_partials(
                &vector(r_hat, "r_hat")?,
                distance_m,
                part,
                crate::convert::validity(validity)?,
            )
            .py()?;
        Ok((mat_out(py, &a), mat_out(py, &b), mat_out(py, &c)))
    }

    /// The sail with every part's moment tensors replaced by the reduced model (eq 33).
    fn reduced(&self) -> PyResult<Self> {
        Ok(Sail {
            inner: self.inner.reduced().py()?,
        })
    }

    /// Pickle support: the core's JSON document of the sail (parts and pressure model).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        crate::pickle::reduce(slf.as_any(), slf.get().inner.to_json().py()?)
    }

    /// Rebuilds a sail from the state of `__reduce__`, checked by the core.
    #[staticmethod]
    fn _from_state(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let text = crate::pickle::state_text(state)?;
        Ok(Sail {
            inner: core::Sail::from_json(&text).py()?,
        })
    }

    fn __repr__(&self) -> String {
        format!(
            "Sail(parts={}, area_m2={:.6}, pressure={:?})",
            self.inner.parts().len(),
            self.inner
                .parts()
                .iter()
                .map(|p| p.tensors.area_m2())
                .sum::<f64>(),
            self.inner.pressure()
        )
    }
}

/// A 3×3 matrix, row-major.
fn mat_rows(m: &sail_core::Mat3) -> [f64; 9] {
    std::array::from_fn(|k| m[(k / 3, k % 3)])
}

/// A 3×6 optics Jacobian, row-major.
fn rows36(m: &sail_core::partials::OpticsJacobian) -> [f64; 18] {
    std::array::from_fn(|k| m[(k / 6, k % 6)])
}
