//! LEO missions (paper 001 §V): `Mission.leo_inclination(...)`, `Mission.run()` and its
//! `MissionResult`. Conversions only; the run is `sail_core::mission::LeoMission::run`,
//! with the GIL released and the progress callback called with it re-acquired.

use crate::errors::{invalid, IntoPy};
use numpy::ndarray::{Array1, Array2};
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sail_core::mission::{self as ms, DAY_S};
use sail_core::SailError;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::Duration;

/// A LEO mission (the paper's study conventions unless changed).
#[pyclass(module = "solarsail._native", name = "Mission", frozen)]
pub struct Mission {
    inner: ms::LeoMission,
    /// The arguments it was built from (each run gets a law of its own from them; its pickled
    /// state, rebuilt through the same checks).
    arguments: ms::MissionArguments,
}

#[pymethods]
impl Mission {
    /// The paper's study from a circular equatorial orbit at `altitude_m` with characteristic
    /// acceleration `a0` (m/s²) for `days`, steered by `law`: "paper" (maximum di/dt with
    /// da/dt ≥ 0 and a sun-facing plate, §III-C, solved at every evaluation), "paper_perigee"
    /// (the same with d(a(1 − e))/dt ≥ 0, the variant §V suggests), "srp_only" or "no_drag"
    /// (the analytic optima of §IV). Keywords: `mode` "full" or "averaged"; `attitude`
    /// "recomputed" or "held" (for `hold_s`); `shadow` "off", "cylindrical" or "conical"; `j2`;
    /// `atmosphere` "exponential" (the study's table), "nrlmsise00" (with constant `f107`,
    /// `f107_average` and `ap`, at the epoch where the real Sun is at the study Sun's start)
    /// or "none"; `floor_altitude_m`; `sample_days`; `rtol` (the full mode's) and `averaged_rtol`
    /// (the averaged mode's); `sun_longitude_deg`, the study
    /// Sun's ecliptic longitude at t = 0 (the paper: 0).
    #[staticmethod]
    #[pyo3(signature = (
        altitude_m = 700e3,
        a0 = 2e-4,
        days = 365.25,
        law = "paper",
        *,
        mode = "full",
        attitude = "recomputed",
        hold_s = 60.0,
        shadow = "off",
        j2 = false,
        atmosphere = "exponential",
        floor_altitude_m = 0.0,
        sample_days = 1.0,
        rtol = 1e-9,
        averaged_rtol = 1e-6,
        sun_longitude_deg = 0.0,
        f107 = 150.0,
        f107_average = 150.0,
        ap = 15.0,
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
        averaged_rtol: f64,
        sun_longitude_deg: f64,
        f107: f64,
        f107_average: f64,
        ap: f64,
    ) -> PyResult<Self> {
        let arguments = ms::MissionArguments {
            altitude_m,
            a0,
            days,
            law: law.to_string(),
            mode: mode.to_string(),
            attitude: attitude.to_string(),
            hold_s,
            shadow: shadow.to_string(),
            j2,
            atmosphere: atmosphere.to_string(),
            floor_altitude_m,
            sample_days,
            rtol,
            averaged_rtol,
            sun_longitude_deg,
            f107,
            f107_average,
            ap,
        };
        let inner = arguments.build().py()?;
        Ok(Mission { inner, arguments })
    }

    /// The mission of the text of a TOML mission file (`sail_core::mission::file`'s schema):
    /// `Mission.from_toml` reads the file and calls this.
    ///
    /// # Errors
    /// `InvalidInputError` naming `path` (not a TOML document: the line and column), or the
    /// dotted key (`orbit.altitude_m`) of a key not in the schema, of the wrong kind or out of
    /// its range.
    #[staticmethod]
    fn _from_toml_text(text: &str) -> PyResult<Self> {
        let arguments = ms::MissionArguments::from_toml(text)
            .map_err(|e| crate::errors::python_names(e, &[("document", "path")]))
            .py()?;
        let inner = arguments.build_by_key().py()?;
        Ok(Mission { inner, arguments })
    }

    /// The mission file's keys: (section, key, argument of `leo_inclination`, kind), kind
    /// "number", "string" or "boolean".
    #[staticmethod]
    fn _file_schema() -> Vec<(&'static str, &'static str, &'static str, &'static str)> {
        ms::file::SCHEMA
            .iter()
            .map(|k| {
                let kind = k.kind.describe().trim_start_matches("a ");
                (k.section, k.key, k.argument, kind)
            })
            .collect()
    }

    /// The mission of a dict of the mission file's shape (sections of keys, as
    /// `Mission.from_toml` reads them).
    ///
    /// # Errors
    /// `InvalidInputError` naming `d` (not a dict), a section or dotted key (not in the schema,
    /// a value of the wrong kind or out of its range, an integer too large for a float).
    #[staticmethod]
    fn from_dict(d: &Bound<'_, PyAny>) -> PyResult<Self> {
        let want = "a dict of sections";
        let d = d
            .cast::<PyDict>()
            .map_err(|_| invalid("d", want, type_name(d)))?;
        let table = table_of(d, "")?;
        let arguments = ms::MissionArguments::from_table(&table).py()?;
        let inner = arguments.build_by_key().py()?;
        Ok(Mission { inner, arguments })
    }

    /// Pickling: `(Mission._from_state, (json,))`, the JSON document
    /// `{"schema_version": 1, "type": "mission", "data": {arguments of leo_inclination}}`,
    /// read back through `leo_inclination` and so through the same checks.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        let py = slf.py();
        let doc = PyDict::new(py);
        doc.set_item("schema_version", 1)?;
        doc.set_item("type", "mission")?;
        doc.set_item("data", arguments_dict(py, &slf.get().arguments)?)?;
        let json: String = py
            .import("json")?
            .call_method1("dumps", (doc,))?
            .extract()?;
        crate::pickle::reduce(slf.as_any(), json)
    }

    /// The mission of a pickled state (see `__reduce__`).
    #[staticmethod]
    fn _from_state(py: Python<'_>, state: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let text = crate::pickle::state_text(state)?;
        let want = "a JSON document {\"schema_version\": 1, \"type\": \"mission\", \"data\": {…}}";
        let doc = py
            .import("json")?
            .call_method1("loads", (text,))
            .map_err(|e| invalid("state", want, e))?;
        let doc = doc
            .cast_into::<PyDict>()
            .map_err(|_| invalid("state", want, "another JSON value"))?;
        let version = doc.get_item("schema_version")?;
        let kind = doc.get_item("type")?;
        let ok = version.is_some_and(|v| v.extract::<i64>().ok() == Some(1))
            && kind.is_some_and(|k| k.extract::<String>().ok().as_deref() == Some("mission"));
        if !ok {
            return Err(invalid("state", want, "another schema version or type"));
        }
        let data = doc
            .get_item("data")?
            .and_then(|d| d.cast_into::<PyDict>().ok())
            .ok_or_else(|| invalid("state.data", "the arguments of leo_inclination", "none"))?;
        let cls = py.get_type::<Mission>();
        cls.getattr("leo_inclination")?
            .call((), Some(&data))
            .map(Bound::unbind)
            .map_err(|e| {
                // a JSON integer too large for a float is the state's fault, not a type error
                if e.is_instance_of::<pyo3::exceptions::PyOverflowError>(py) {
                    invalid("state.data", "numbers that fit a float", e)
                } else {
                    e
                }
            })
    }

    /// Runs the mission with the GIL released. `progress(t_days)` is called about once per
    /// simulated day (every ten days in the averaged mode), and in the full mode at least twice
    /// a second of wall time; it returns False to stop. A
    /// KeyboardInterrupt stops the run too; either way the result holds what was run, with
    /// `summary["end"] == "interrupted"`.
    #[pyo3(signature = (progress = None))]
    fn run<'py>(
        &self,
        py: Python<'py>,
        progress: Option<Py<PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let mut failure: Option<PyErr> = None;
        let inner = &self.fresh()?;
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
        result(py, &run.py()?)
    }

    fn __repr__(&self) -> String {
        format!("{:?}", self.inner)
    }
}

impl Mission {
    /// The core mission with a law of its own: a law with state (the warm start of
    /// `ConstrainedAttitude`) starts afresh, so every run of a mission starts alike and runs
    /// of one mission in parallel share nothing.
    fn fresh(&self) -> PyResult<ms::LeoMission> {
        let mut m = self.inner.clone();
        m.law = self.arguments.steering_law().py()?;
        Ok(m)
    }
}

fn type_name(v: &Bound<'_, PyAny>) -> String {
    v.get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_default()
}

/// The TOML table of a dict of str keys and bool, int, float, str or dict values; `prefix`
/// is the dotted key of `d` ("" at the top) for the errors.
fn table_of(d: &Bound<'_, PyDict>, prefix: &str) -> PyResult<toml::Table> {
    let mut out = toml::Table::new();
    for (k, v) in d.iter() {
        let Ok(k) = k.extract::<String>() else {
            let name = if prefix.is_empty() { "d" } else { prefix };
            return Err(invalid(
                name,
                "str keys",
                format!("a key {}", type_name(&k)),
            ));
        };
        let path = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        let value = if v.is_instance_of::<pyo3::types::PyBool>() {
            toml::Value::Boolean(v.extract()?)
        } else if v.is_instance_of::<pyo3::types::PyInt>() {
            match v.extract::<i64>() {
                Ok(n) => toml::Value::Integer(n),
                Err(_) => match v.extract::<f64>() {
                    Ok(x) if x.is_finite() => toml::Value::Float(x),
                    _ => return Err(invalid(&path, "a number that fits a float", v.repr()?)),
                },
            }
        } else if v.is_instance_of::<pyo3::types::PyFloat>() {
            toml::Value::Float(v.extract()?)
        } else if let Ok(s) = v.cast::<pyo3::types::PyString>() {
            toml::Value::String(s.to_cow()?.into_owned())
        } else if let Ok(t) = v.cast::<PyDict>() {
            toml::Value::Table(table_of(t, &path)?)
        } else {
            let want = "a number, a string, a boolean or a table";
            return Err(invalid(
                &path,
                want,
                format!("{} ({})", v.repr()?, type_name(&v)),
            ));
        };
        out.insert(k, value);
    }
    Ok(out)
}

/// The keyword arguments of `leo_inclination` that build `a`.
fn arguments_dict<'py>(py: Python<'py>, a: &ms::MissionArguments) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for k in ms::file::SCHEMA {
        match a.value(k.argument) {
            Some(toml::Value::Float(x)) => d.set_item(k.argument, x)?,
            Some(toml::Value::String(s)) => d.set_item(k.argument, s)?,
            Some(toml::Value::Boolean(b)) => d.set_item(k.argument, b)?,
            other => {
                let msg = format!("mission argument {} has the value {other:?}", k.argument);
                return Err(pyo3::exceptions::PyRuntimeError::new_err(msg));
            }
        }
    }
    Ok(d)
}

/// `_run_missions(missions, progress=None)`: the runs of a list of `Mission`s, in order,
/// each bit-identical to `m.run()`: `sail_core::mission::run_missions` on rayon's global
/// pool with the GIL released. `progress(done, total)` is called on the calling thread
/// after each mission finishes; an exception it raises, or a KeyboardInterrupt, stops the
/// runs under way and is raised.
///
/// # Errors
/// `InvalidInputError` naming `missions` (not a list) or `missions[k]` (not a `Mission`)
/// before anything runs; the exception of `progress` or a KeyboardInterrupt; the error of the
/// first run that failed (in list order), its argument name prefixed with `missions[k].`
/// (other errors say `missions[k]: ...`).
#[pyfunction]
#[pyo3(signature = (missions, progress = None))]
pub fn _run_missions<'py>(
    py: Python<'py>,
    missions: &Bound<'py, PyAny>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Vec<Bound<'py, PyAny>>> {
    let want = "a list of Mission";
    let items = missions.cast::<pyo3::types::PyList>().map_err(|_| {
        let ty = missions.get_type().name().map(|n| n.to_string());
        invalid("missions", want, ty.unwrap_or_default())
    })?;
    let mut list = Vec::with_capacity(items.len());
    for (k, item) in items.iter().enumerate() {
        let m = item.cast::<Mission>().map_err(|_| {
            let ty = item.get_type().name().map(|n| n.to_string());
            invalid(
                &format!("missions[{k}]"),
                "a Mission",
                ty.unwrap_or_default(),
            )
        })?;
        list.push(m.get().fresh()?);
    }
    let total = list.len();
    let stop = AtomicBool::new(false);
    let mut failure: Option<PyErr> = None;
    let runs = py.detach(|| {
        let (tx, rx) = mpsc::channel::<usize>();
        std::thread::scope(|scope| {
            let (list, stop) = (&list, &stop);
            let worker = scope.spawn(move || {
                ms::run_missions(list, stop, &|k| {
                    let _ = tx.send(k);
                })
            });
            let mut finished = 0usize;
            loop {
                let event = rx.recv_timeout(Duration::from_millis(100));
                if matches!(event, Err(mpsc::RecvTimeoutError::Disconnected)) {
                    break;
                }
                if failure.is_some() {
                    continue; // stopping: wait for the runs under way
                }
                finished += usize::from(event.is_ok());
                let outcome = Python::attach(|py| -> PyResult<()> {
                    py.check_signals()?;
                    if let (Ok(_), Some(p)) = (event, &progress) {
                        p.call1(py, (finished, total))?;
                    }
                    Ok(())
                });
                if let Err(e) = outcome {
                    failure = Some(e);
                    stop.store(true, Ordering::Relaxed);
                }
            }
            worker
                .join()
                .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
        })
    });
    if let Some(e) = failure {
        return Err(e);
    }
    let mut out = Vec::with_capacity(total);
    for (k, run) in runs.into_iter().enumerate() {
        let run = run.ok_or_else(|| invalid("missions", "runs not stopped", "a stopped run"))?;
        let run = run
            .map_err(|e| match e {
                SailError::InvalidArgument { .. } => {
                    e.renamed(|name| format!("missions[{k}].{name}"))
                }
                other => SailError::During {
                    context: format!("missions[{k}]"),
                    source: Box::new(other),
                },
            })
            .py()?;
        out.push(result(py, &run)?);
    }
    Ok(out)
}

/// The record `MissionResult` (`solarsail._results`) of a run: the time series (SI units: s,
/// m, rad) as numpy arrays and the summary as a dict.
fn result<'py>(py: Python<'py>, run: &ms::LeoRun) -> PyResult<Bound<'py, PyAny>> {
    let column = |f: &dyn Fn(&ms::LeoSample) -> f64| {
        Array1::from_iter(run.samples.iter().map(f))
            .into_pyarray(py)
            .into_any()
    };
    let d = PyDict::new(py);
    d.set_item("t", column(&|s| s.t_s))?;
    d.set_item("a", column(&|s| s.a_m))?;
    d.set_item("e", column(&|s| s.e))?;
    d.set_item("i", column(&|s| s.i_rad))?;
    d.set_item("raan", column(&|s| s.raan_rad))?;
    d.set_item("argp", column(&|s| s.argp_rad))?;
    d.set_item("perigee_altitude", column(&|s| s.perigee_altitude_m))?;
    let rows: Option<Vec<_>> = run.samples.iter().map(|s| s.attitude).collect();
    let accel = rows.as_ref().map(|rows| {
        Array2::from_shape_fn((rows.len(), 3), |(k, j)| rows[k].acceleration_tnh[j])
            .into_pyarray(py)
            .into_any()
    });
    d.set_item("acceleration_tnh", accel)?;
    let angle = |f: &dyn Fn(&ms::SampleAttitude) -> f64| {
        rows.as_ref().map(|rows| {
            Array1::from_iter(rows.iter().map(f))
                .into_pyarray(py)
                .into_any()
        })
    };
    d.set_item("normal_alpha", angle(&|a| a.normal_alpha_rad))?;
    d.set_item("normal_beta", angle(&|a| a.normal_beta_rad))?;
    let regions: Option<Vec<&str>> = rows
        .as_ref()
        .map(|rows| rows.iter().map(|a| a.region.unwrap_or("")).collect());
    let regions = match regions {
        Some(names) => Some(py.import("numpy")?.call_method1("array", (names, "U"))?),
        None => None,
    };
    d.set_item("region", regions)?;
    let s = &run.summary;
    let sd = PyDict::new(py);
    sd.set_item("law", &s.law)?;
    sd.set_item("end", s.end.as_str())?;
    sd.set_item("final_t_s", s.final_t_s)?;
    sd.set_item("delta_i_rad", s.delta_i_rad)?;
    sd.set_item("delta_a_m", s.delta_a_m)?;
    sd.set_item("final_e", s.final_e)?;
    sd.set_item("min_perigee_altitude_m", s.min_perigee_altitude_m)?;
    sd.set_item("min_perigee_t_s", s.min_perigee_t_s)?;
    sd.set_item("impact_t_s", s.impact_t_s)?;
    sd.set_item("switches", s.switches)?;
    sd.set_item("evaluations", s.evaluations)?;
    sd.set_item("steps", s.steps)?;
    sd.set_item("rejected_steps", s.rejected_steps)?;
    let shares = PyDict::new(py);
    for (name, share) in &s.region_shares {
        shares.set_item(name, share)?;
    }
    sd.set_item("region_shares", shares)?;
    d.set_item("summary", sd)?;
    crate::results::record(py, "MissionResult", &d)
}

/// Table 1 of paper 001 as printed: a list of dicts `altitude_km`, `a0_mm_s2`, `di_deg`,
/// `da_km`, `impact` (the values marked as at Earth impact), by altitude then a0.
#[pyfunction]
fn _paper_table1(py: Python<'_>) -> PyResult<Vec<Bound<'_, PyDict>>> {
    ms::PRINTED_TABLE1
        .iter()
        .map(|c| {
            let d = PyDict::new(py);
            d.set_item("altitude_km", c.altitude_km)?;
            d.set_item("a0_mm_s2", c.a0_mm_s2)?;
            d.set_item("di_deg", c.di_deg)?;
            d.set_item("da_km", c.da_km)?;
            d.set_item("impact", c.impact)?;
            Ok(d)
        })
        .collect()
}

/// Adds `Mission` (its `MissionResult` is a record of `solarsail._results`) and the printed
/// Table 1.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Mission>()?;
    // private (not in __all__): read by `solarsail.table1`
    m.setattr("_paper_table1", wrap_pyfunction!(_paper_table1, m)?)?;
    // the native path of `solarsail.sweep` (private: not in __all__)
    m.setattr("_run_missions", wrap_pyfunction!(_run_missions, m)?)?;
    Ok(())
}
