//! Heliocentric propagation: `heliocentric_run` and its result, `HeliocentricRun`.

use crate::convert::vector;
use crate::errors::{invalid, IntoPy};
use crate::sail::Sail;
use numpy::ndarray::{Array1, Array2};
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sail_core as core;
use sail_core::mission::{self as prop, DAY_S, MU_SUN_M3_S2};
use sail_core::steering::{Attitudes, FixedSunAngle, FlatSailMaxEnergy, MaxEnergy, SteeringLaw};
use sail_core::Vec3;
use std::sync::Arc;

/// The law names `heliocentric_run` accepts, for the error message.
const LAWS: &str = "\"max_energy\", \"max_energy_3d\", \"flat_sail\" or \"fixed\"";

fn steering_law(
    law: &str,
    alpha: Option<f64>,
    sail: &core::Sail,
) -> PyResult<Arc<dyn SteeringLaw>> {
    if law != "fixed" {
        if let Some(a) = alpha {
            return Err(invalid("alpha", "None unless law=\"fixed\"", a));
        }
    }
    Ok(match law {
        "max_energy" => Arc::new(MaxEnergy::new(sail.clone(), Attitudes::Planar).py()?),
        "max_energy_3d" => Arc::new(MaxEnergy::new(sail.clone(), Attitudes::All).py()?),
        "flat_sail" => Arc::new(FlatSailMaxEnergy),
        "fixed" => match alpha {
            Some(a) if a.is_finite() => Arc::new(FixedSunAngle { alpha: a }),
            Some(a) => return Err(invalid("alpha", "a finite sun-line angle in radians", a)),
            None => {
                return Err(invalid(
                    "alpha",
                    "a sun-line angle in radians with law=\"fixed\"",
                    "None",
                ))
            }
        },
        other => return Err(invalid("law", LAWS, format!("{other:?}"))),
    })
}

/// The result of a heliocentric run: the time series on the output grid and a summary.
#[pyclass(module = "solarsail._native", name = "HeliocentricRun", frozen)]
pub struct HeliocentricRun {
    /// The run with the mass and the days it was asked for (its summary repeats them).
    record: prop::HeliocentricRecord,
}

impl HeliocentricRun {
    fn column<'py>(&self, py: Python<'py>, f: impl Fn(&prop::Sample) -> f64) -> Bound<'py, PyAny> {
        Array1::from_iter(self.record.run.samples.iter().map(f))
            .into_pyarray(py)
            .into_any()
    }

    fn vectors<'py>(
        &self,
        py: Python<'py>,
        f: impl Fn(&prop::Sample) -> Vec3,
    ) -> Bound<'py, PyAny> {
        let s = &self.record.run.samples;
        Array2::from_shape_fn((s.len(), 3), |(i, j)| f(&s[i])[j])
            .into_pyarray(py)
            .into_any()
    }
}

#[pymethods]
impl HeliocentricRun {
    /// Sample times since the start, s, shape (N,).
    #[getter]
    fn t_s<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.column(py, |s| s.t_s)
    }

    /// Positions relative to the Sun, m, shape (N, 3) (ecliptic frame: x-y the ecliptic).
    #[getter]
    fn r_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.vectors(py, |s| s.r_m)
    }

    /// Velocities, m/s, shape (N, 3).
    #[getter]
    fn v_m_s<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.vectors(py, |s| s.v_m_s)
    }

    /// Osculating semi-major axis, m, shape (N,) (negative once hyperbolic).
    #[getter]
    fn a_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.column(py, |s| s.a_m)
    }

    /// Osculating eccentricity, shape (N,).
    #[getter]
    fn e<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.column(py, |s| s.e)
    }

    /// Specific orbital energy v^2/2 - mu/r, J/kg, shape (N,).
    #[getter]
    fn energy_j_kg<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.column(py, |s| s.energy_j_kg)
    }

    /// The steering law's name.
    #[getter]
    fn law(&self) -> String {
        self.record.run.summary.law.clone()
    }

    /// RunSummary: final_a_au, final_e, final_energy_km2_s2, initial_energy_km2_s2, final_r_au,
    /// final_t_s, law, mass_kg, days, steps_accepted, steps_rejected, rhs_evaluations, stop
    /// ("completed", or "step_budget" when the step budget ran out first).
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let s = &self.record.run.summary;
        let d = PyDict::new(py);
        d.set_item("final_a_au", s.final_a_au)?;
        d.set_item("final_e", s.final_e)?;
        d.set_item("final_energy_km2_s2", s.final_energy_km2_s2)?;
        d.set_item("initial_energy_km2_s2", s.initial_energy_km2_s2)?;
        d.set_item("final_r_au", s.final_r_au)?;
        d.set_item("final_t_s", s.final_t_s)?;
        d.set_item("law", &s.law)?;
        d.set_item("mass_kg", self.record.mass_kg)?;
        d.set_item("days", self.record.days)?;
        d.set_item("steps_accepted", s.stats.accepted)?;
        d.set_item("steps_rejected", s.stats.rejected)?;
        d.set_item("rhs_evaluations", s.stats.evaluations)?;
        d.set_item(
            "stop",
            match s.stop {
                sail_core::propagation::Stop::Completed => "completed",
                sail_core::propagation::Stop::StepBudget => "step_budget",
                sail_core::propagation::Stop::Observer => "observer",
                sail_core::propagation::Stop::Event(_) => "event",
            },
        )?;
        crate::results::record(py, "RunSummary", &d)
    }

    /// Pickle support: the core's JSON document of the run (samples, summary, mass and days).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        crate::pickle::reduce(slf.as_any(), slf.get().record.to_json().py()?)
    }

    /// Rebuilds the run (samples, summary, mass and days) from the state of `__reduce__`, checked by the core.
    #[staticmethod]
    fn _from_state(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        let text = crate::pickle::state_text(state)?;
        Ok(HeliocentricRun {
            record: prop::HeliocentricRecord::from_json(&text).py()?,
        })
    }

    fn __len__(&self) -> usize {
        self.record.run.samples.len()
    }

    fn __repr__(&self) -> String {
        let s = &self.record.run.summary;
        format!(
            "HeliocentricRun(law={:?}, samples={}, final_a_au={:.6}, final_e={:.6}, \
             final_energy_km2_s2={:.6})",
            s.law,
            self.record.run.samples.len(),
            s.final_a_au,
            s.final_e,
            s.final_energy_km2_s2
        )
    }
}

/// Propagates `sail` about the Sun for `days` under a steering law (Sun-centred two-body plus
/// the sail's force; DOP853 at `rtol`; one sample every `sample_days` and at the end).
#[pyfunction]
#[pyo3(signature = (
    sail,
    *,
    mass_kg,
    days,
    law,
    alpha = None,
    rtol = 1e-10,
    mu_m3_s2 = MU_SUN_M3_S2,
    r0_m = None,
    v0_m_s = None,
    sample_days = 1.0,
    validity = "error",
))]
#[allow(clippy::too_many_arguments)]
fn heliocentric_run(
    py: Python<'_>,
    sail: &Sail,
    mass_kg: f64,
    days: f64,
    law: &str,
    alpha: Option<f64>,
    rtol: f64,
    mu_m3_s2: f64,
    r0_m: Option<&Bound<'_, PyAny>>,
    v0_m_s: Option<&Bound<'_, PyAny>>,
    sample_days: f64,
    validity: &str,
) -> PyResult<HeliocentricRun> {
    let validity = crate::convert::validity(validity)?;
    let initial = match (r0_m, v0_m_s) {
        (None, None) => None,
        (Some(r), Some(v)) => Some(core::orbit::OrbitState::new(
            vector(r, "r0_m")?,
            vector(v, "v0_m_s")?,
        )),
        (Some(_), None) => return Err(invalid("v0_m_s", "a (3,) velocity with r0_m", "None")),
        (None, Some(_)) => return Err(invalid("r0_m", "a (3,) position with v0_m_s", "None")),
    };
    let law = steering_law(law, alpha, &sail.inner)?;
    let mut cfg = prop::HeliocentricConfig::new(mass_kg, days * DAY_S);
    cfg.mu_m3_s2 = mu_m3_s2;
    cfg.initial = initial;
    cfg.rtol = rtol;
    cfg.sample_step_s = sample_days * DAY_S;
    cfg.validity = validity;
    let inner = &sail.inner;
    let run = py
        .detach(|| prop::heliocentric_run(inner, law, &cfg))
        .map_err(|e| {
            crate::errors::python_names(
                e,
                &[
                    ("duration_s", "days"),
                    ("sample_step_s", "sample_days"),
                    ("initial.r_m", "r0_m"),
                    ("initial.v_m_s", "v0_m_s"),
                ],
            )
        })
        .py()?;
    Ok(HeliocentricRun {
        record: prop::HeliocentricRecord { run, mass_kg, days },
    })
}

/// Adds the propagation classes, functions and constants to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<HeliocentricRun>()?;
    m.add_function(wrap_pyfunction!(heliocentric_run, m)?)?;
    m.add("MU_SUN_M3_S2", MU_SUN_M3_S2)?;
    Ok(())
}
