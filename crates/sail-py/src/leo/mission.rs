//! LEO missions (paper 001 §V): `Mission.leo_inclination(...)`, `Mission.run()` and its
//! `MissionResult`. Conversions only; the run is `sail_core::mission::LeoMission::run`,
//! with the GIL released and the progress callback called with it re-acquired.

use crate::errors::{invalid, IntoPy};
use numpy::ndarray::{Array1, Array2};
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sail_core::mission::{self as ms, AttitudeMode, LeoAtmosphere, Propagation, Shadow, DAY_S};
use sail_core::steering::{InclinationGoal, InclinationOptimum, PlateSteering};
use std::sync::Arc;

/// The law names `leo_inclination` accepts.
const LAWS: &str = "\"srp_only\" or \"no_drag\"";

fn law(name: &str) -> PyResult<Arc<dyn PlateSteering>> {
    Ok(match name {
        "srp_only" => Arc::new(InclinationOptimum::srp_only(InclinationGoal::Raise)),
        "no_drag" => Arc::new(InclinationOptimum::no_drag(InclinationGoal::Raise)),
        other => return Err(invalid("law", LAWS, format!("{other:?}"))),
    })
}

/// A LEO mission (the paper's study conventions unless changed).
#[pyclass(module = "solarsail._native", name = "Mission", frozen)]
pub struct Mission {
    inner: ms::LeoMission,
}

#[pymethods]
impl Mission {
    /// The paper's study from a circular equatorial orbit at `altitude_m` with characteristic
    /// acceleration `a0` (m/s²) for `days`, steered by `law`.
    #[staticmethod]
    #[pyo3(signature = (
        altitude_m = 700e3,
        a0 = 2e-4,
        days = 365.25,
        law = "srp_only",
        *,
        mode = "full",
        attitude = "recomputed",
        hold_s = 60.0,
        shadow = "off",
        j2 = false,
        atmosphere = "exponential",
        floor_altitude_m = 0.0,
        sample_days = 1.0,
        rtol = 1e-10,
    ))]
    #[allow(clippy::too_many_arguments)]
    fn leo_inclination(
        altitude_m: f64,
        a0: f64,
        days: f64,
        law: &str,
        mode: &str,
        attitude: &str,
        hold_s: f64,
        shadow: &str,
        j2: bool,
        atmosphere: &str,
        floor_altitude_m: f64,
        sample_days: f64,
        rtol: f64,
    ) -> PyResult<Self> {
        let law = self::law(law)?;
        let duration = if days.is_finite() && days > 0.0 {
            days * DAY_S
        } else {
            return Err(invalid("days", "a finite duration > 0 days", days));
        };
        let mut m = ms::LeoMission::paper(altitude_m, a0, duration, law).py()?;
        m.propagation = match mode {
            "full" => Propagation::Full,
            "averaged" => Propagation::Averaged,
            o => {
                return Err(invalid(
                    "mode",
                    "\"full\" or \"averaged\"",
                    format!("{o:?}"),
                ))
            }
        };
        m.attitude = match attitude {
            "recomputed" => AttitudeMode::Recomputed,
            "held" => AttitudeMode::Held { interval_s: hold_s },
            o => {
                let want = "\"recomputed\" or \"held\"";
                return Err(invalid("attitude", want, format!("{o:?}")));
            }
        };
        m.shadow = match shadow {
            "off" => Shadow::Off,
            "cylindrical" => Shadow::Cylindrical,
            "conical" => Shadow::Conical,
            o => {
                let want = "\"off\", \"cylindrical\" or \"conical\"";
                return Err(invalid("shadow", want, format!("{o:?}")));
            }
        };
        m.atmosphere = match atmosphere {
            "exponential" => LeoAtmosphere::Exponential,
            "none" => LeoAtmosphere::None,
            o => {
                let want = "\"exponential\" or \"none\"";
                return Err(invalid("atmosphere", want, format!("{o:?}")));
            }
        };
        m.j2 = j2;
        m.floor_altitude_m = floor_altitude_m;
        m.sample_step_s = sample_days * DAY_S;
        m.rtol = rtol;
        m.validate()
            .map_err(|e| {
                crate::errors::python_names(
                    e,
                    &[
                        ("sample_step_s", "sample_days"),
                        ("attitude.interval_s", "hold_s"),
                        ("initial", "floor_altitude_m"),
                    ],
                )
            })
            .py()?;
        Ok(Mission { inner: m })
    }

    /// Runs the mission with the GIL released. `progress(t_days)` is called about once per
    /// simulated day (every ten days in the averaged mode); it returns False to stop. A
    /// KeyboardInterrupt stops the run too; either way the result holds what was run, with
    /// `summary["end"] == "interrupted"`.
    #[pyo3(signature = (progress = None))]
    fn run(&self, py: Python<'_>, progress: Option<Py<PyAny>>) -> PyResult<MissionResult> {
        let mut failure: Option<PyErr> = None;
        let inner = &self.inner;
        let run = py.detach(|| {
            let mut cb = |t: f64| -> bool {
                Python::attach(|py| {
                    if let Err(e) = py.check_signals() {
                        failure = Some(e);
                        return false;
                    }
                    let Some(p) = &progress else { return true };
                    match p.call1(py, (t / DAY_S,)).and_then(|v| v.is_truthy(py)) {
                        Ok(go) => go,
                        Err(e) => {
                            failure = Some(e);
                            false
                        }
                    }
                })
            };
            inner.run(Some(&mut cb))
        });
        if let Some(e) = failure {
            if !e.is_instance_of::<pyo3::exceptions::PyKeyboardInterrupt>(py) {
                return Err(e);
            }
        }
        Ok(MissionResult { inner: run.py()? })
    }

    fn __repr__(&self) -> String {
        format!("{:?}", self.inner)
    }
}

/// What `Mission.run` returns: the time series (SI units: s, m, rad) and a summary dict.
#[pyclass(module = "solarsail._native", name = "MissionResult", frozen)]
pub struct MissionResult {
    inner: ms::LeoRun,
}

impl MissionResult {
    fn column<'py>(&self, py: Python<'py>, f: impl Fn(&ms::LeoSample) -> f64) -> Bound<'py, PyAny> {
        Array1::from_iter(self.inner.samples.iter().map(f))
            .into_pyarray(py)
            .into_any()
    }
}

#[pymethods]
impl MissionResult {
    /// Sample times, s.
    #[getter]
    fn t<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.column(py, |s| s.t_s)
    }
    /// Semi-major axis, m.
    #[getter]
    fn a<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.column(py, |s| s.a_m)
    }
    /// Eccentricity.
    #[getter]
    fn e<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.column(py, |s| s.e)
    }
    /// Inclination, rad.
    #[getter]
    fn i<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.column(py, |s| s.i_rad)
    }
    /// Right ascension of the ascending node, rad.
    #[getter]
    fn raan<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.column(py, |s| s.raan_rad)
    }
    /// Argument of perigee, rad.
    #[getter]
    fn argp<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.column(py, |s| s.argp_rad)
    }
    /// Perigee altitude, m.
    #[getter]
    fn perigee_altitude<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.column(py, |s| s.perigee_altitude_m)
    }
    /// SRP + aerodynamic acceleration in t,n,h, (n, 3), m/s²; None in the averaged mode.
    #[getter]
    fn acceleration_tnh<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyAny>> {
        let rows: Option<Vec<_>> = self.inner.samples.iter().map(|s| s.attitude).collect();
        let rows = rows?;
        let arr = Array2::from_shape_fn((rows.len(), 3), |(k, j)| rows[k].acceleration_tnh[j]);
        Some(arr.into_pyarray(py).into_any())
    }
    /// The summary: law, end ("completed", "impact", "interrupted", "step_budget"),
    /// final_t_s, delta_i_rad, delta_a_m, final_e, min_perigee_altitude_m, min_perigee_t_s,
    /// impact_t_s (None without impact), switches, evaluations, steps.
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = &self.inner.summary;
        let d = PyDict::new(py);
        d.set_item("law", &s.law)?;
        d.set_item("end", s.end.as_str())?;
        d.set_item("final_t_s", s.final_t_s)?;
        d.set_item("delta_i_rad", s.delta_i_rad)?;
        d.set_item("delta_a_m", s.delta_a_m)?;
        d.set_item("final_e", s.final_e)?;
        d.set_item("min_perigee_altitude_m", s.min_perigee_altitude_m)?;
        d.set_item("min_perigee_t_s", s.min_perigee_t_s)?;
        d.set_item("impact_t_s", s.impact_t_s)?;
        d.set_item("switches", s.switches)?;
        d.set_item("evaluations", s.evaluations)?;
        d.set_item("steps", s.steps)?;
        Ok(d)
    }
    fn __len__(&self) -> usize {
        self.inner.samples.len()
    }
}

/// Adds `Mission` and `MissionResult`.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Mission>()?;
    m.add_class::<MissionResult>()?;
    Ok(())
}
