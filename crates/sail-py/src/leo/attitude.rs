//! The constrained flat-plate attitude of paper 001 §III-C: `optimal_attitude`,
//! `optimal_attitudes` (batched) and their results; the tensor sail's (paper 000's sail under
//! the same law): `optimal_attitude_tensor` and `optimal_attitudes_tensor` (batched).
//! Conversions only; the solver is `sail_core::guidance::attitude`.

use super::plate::FlatPlate;
use crate::batch::{self, Broadcast};
use crate::convert::{array_out, mat_out, vec_out, vector};
use crate::errors::{invalid, IntoPy};
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};
use sail_core::guidance::attitude as att;
use sail_core::leo as l;

fn status_name(s: att::SolveStatus) -> &'static str {
    match s {
        att::SolveStatus::Optimal => "optimal",
        att::SolveStatus::Stalled => "stalled",
        att::SolveStatus::Infeasible => "infeasible",
    }
}

fn branch_name(b: att::SolutionBranch) -> &'static str {
    match b {
        att::SolutionBranch::NoDrag => "nds",
        att::SolutionBranch::Full => "full",
        att::SolutionBranch::SrpDominated => "srp_dominated",
    }
}

/// [`status_name`] as an interned Python string, cached (one lookup per variant and process).
fn status_str<'py>(py: Python<'py>, s: att::SolveStatus) -> &'py Bound<'py, PyString> {
    match s {
        att::SolveStatus::Optimal => pyo3::intern!(py, "optimal"),
        att::SolveStatus::Stalled => pyo3::intern!(py, "stalled"),
        att::SolveStatus::Infeasible => pyo3::intern!(py, "infeasible"),
    }
}

/// [`branch_name`] as an interned Python string, cached.
fn branch_str<'py>(py: Python<'py>, b: att::SolutionBranch) -> &'py Bound<'py, PyString> {
    match b {
        att::SolutionBranch::NoDrag => pyo3::intern!(py, "nds"),
        att::SolutionBranch::Full => pyo3::intern!(py, "full"),
        att::SolutionBranch::SrpDominated => pyo3::intern!(py, "srp_dominated"),
    }
}

/// The core plate of a Python `FlatPlate`.
fn core_plate(plate: &Bound<'_, PyAny>) -> PyResult<l::FlatPlate> {
    match plate.cast::<FlatPlate>() {
        Ok(p) => Ok(*p.get().core()),
        Err(_) => Err(invalid("plate", "a FlatPlate", "another type")),
    }
}

/// The record `AttitudeResult` (`solarsail._results`) of a solution.
fn result<'py>(py: Python<'py>, sol: &att::AttitudeSolution) -> PyResult<Bound<'py, PyAny>> {
    static CLASS: pyo3::sync::PyOnceLock<Py<pyo3::types::PyType>> = pyo3::sync::PyOnceLock::new();
    crate::results::record_of(
        py,
        pyo3::intern!(py, "AttitudeResult"),
        &CLASS,
        [
            (
                pyo3::intern!(py, "normal_tnh"),
                vec_out(py, &sol.normal_tnh),
            ),
            (pyo3::intern!(py, "a_tnh"), vec_out(py, &sol.a_tnh)),
            (
                pyo3::intern!(py, "objective"),
                sol.objective.into_pyobject(py)?.into_any(),
            ),
            (
                pyo3::intern!(py, "status"),
                status_str(py, sol.status).clone().into_any(),
            ),
            (
                pyo3::intern!(py, "fallback"),
                pyo3::types::PyBool::new(py, sol.fallback)
                    .to_owned()
                    .into_any(),
            ),
            (
                pyo3::intern!(py, "branch"),
                branch_str(py, sol.branch).clone().into_any(),
            ),
            (
                pyo3::intern!(py, "iterations"),
                sol.iterations.into_pyobject(py)?.into_any(),
            ),
            (
                pyo3::intern!(py, "kkt_residual"),
                sol.kkt_residual.into_pyobject(py)?.into_any(),
            ),
            (
                pyo3::intern!(py, "max_violation"),
                sol.max_violation.into_pyobject(py)?.into_any(),
            ),
        ],
    )
}

/// The plate normal maximizing `objective` (a rate name: a, e, i / inclination, raan, argp,
/// perigee_radius, or "-name" to minimize) under `constraint` ("sma_nondecreasing",
/// "perigee_nondecreasing" or "none") and sun-facing, on a circular orbit of radius `radius`
/// (m) at cos(theta) = `cos_theta`, with the flow `speed` (m/s) along t through `density`
/// (kg/m^3). "inclination" with "sma_nondecreasing" is the paper's law (fast path).
#[pyfunction]
#[pyo3(signature = (plate, sun_tnh, *, density, speed, radius, cos_theta, objective = "inclination", constraint = "sma_nondecreasing"))]
#[allow(clippy::too_many_arguments)]
pub(super) fn optimal_attitude<'py>(
    py: Python<'py>,
    plate: &Bound<'py, PyAny>,
    sun_tnh: &Bound<'py, PyAny>,
    density: f64,
    speed: f64,
    radius: f64,
    cos_theta: f64,
    objective: &str,
    constraint: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let p = core_plate(plate)?;
    let sun = vector(sun_tnh, "sun_tnh")?;
    let obj = att::Objective::from_name(objective).py()?;
    let bounds = att::RateBound::set_from_name(constraint).py()?;
    let rows = att::GaussRows::circular(radius, l::MU_EARTH, cos_theta).py()?;
    let cond = att::Conditions {
        sun_tnh: sun,
        density,
        speed,
    };
    let problem = att::AttitudeProblem::new(&p, &cond, &rows, &obj, &bounds).py()?;
    let solve = || att::solve_cold(&problem, &mut att::Workspace::new());
    // the paper's law takes the fast path (a few µs): releasing the GIL would cost a part of it
    let sol = if att::fast::paper_law_sign(&problem).is_some() {
        solve()
    } else {
        py.detach(solve)
    }
    .py()?;
    result(py, &sol)
}

/// An (N,) numpy array of str from `names`.
fn strings<'py>(py: Python<'py>, names: Vec<&'static str>) -> PyResult<Bound<'py, PyAny>> {
    let list = PyList::new(py, names)?;
    py.import("numpy")?.getattr("array")?.call1((list, "U13"))
}

/// The fields of the rows of a batch as numpy columns, one array a field.
struct Columns<'a, 'py, T> {
    py: Python<'py>,
    rows: &'a [T],
}

impl<'py, T> Columns<'_, 'py, T> {
    /// (N, 3) floats.
    fn vec3(&self, f: impl Fn(&T) -> sail_core::Vec3) -> PyResult<Bound<'py, PyAny>> {
        let data = self.rows.iter().flat_map(|s| {
            let v = f(s);
            [v.x, v.y, v.z]
        });
        array_out(self.py, &[self.rows.len(), 3], data.collect())
    }

    /// (N,) floats.
    fn float(&self, f: impl Fn(&T) -> f64) -> Bound<'py, PyAny> {
        let v: Vec<f64> = self.rows.iter().map(f).collect();
        v.into_pyarray(self.py).into_any()
    }

    /// (N,) bools.
    fn flag(&self, f: impl Fn(&T) -> bool) -> Bound<'py, PyAny> {
        let v: Vec<bool> = self.rows.iter().map(f).collect();
        v.into_pyarray(self.py).into_any()
    }

    /// (N,) ints.
    fn count(&self, f: impl Fn(&T) -> usize) -> Bound<'py, PyAny> {
        let v: Vec<i64> = self.rows.iter().map(|s| f(s) as i64).collect();
        v.into_pyarray(self.py).into_any()
    }

    /// (N,) str.
    fn name(&self, f: impl Fn(&T) -> &'static str) -> PyResult<Bound<'py, PyAny>> {
        strings(self.py, self.rows.iter().map(f).collect())
    }
}

/// The record `AttitudeBatchResult` (`solarsail._results`) of the rows `sols`.
fn batch_result<'py>(
    py: Python<'py>,
    sols: &[att::AttitudeSolution],
) -> PyResult<Bound<'py, PyAny>> {
    let c = Columns { py, rows: sols };
    let d = PyDict::new(py);
    d.set_item("normal_tnh", c.vec3(|s| s.normal_tnh)?)?;
    d.set_item("a_tnh", c.vec3(|s| s.a_tnh)?)?;
    d.set_item("objective", c.float(|s| s.objective))?;
    d.set_item("status", c.name(|s| status_name(s.status))?)?;
    d.set_item("fallback", c.flag(|s| s.fallback))?;
    d.set_item("branch", c.name(|s| branch_name(s.branch))?)?;
    d.set_item("iterations", c.count(|s| s.iterations))?;
    d.set_item("kkt_residual", c.float(|s| s.kkt_residual))?;
    d.set_item("max_violation", c.float(|s| s.max_violation))?;
    crate::results::record(py, "AttitudeBatchResult", &d)
}

/// `optimal_attitude` for N rows at once: `sun_tnh` of shape (N, 3), `density`, `speed`,
/// `radius` and `cos_theta` numbers or arrays of length N. Solved on rayon's pool with the
/// GIL released; rows independent (each as `optimal_attitude` solves it), or with
/// `trajectory=True` consecutive instants, each started from the previous row (one
/// contiguous chunk per thread; the paper's law keeps its fast path, which needs no start).
/// At most 2^22 rows.
#[pyfunction]
#[pyo3(signature = (plate, sun_tnh, *, density, speed, radius, cos_theta, objective = "inclination", constraint = "sma_nondecreasing", trajectory = false))]
#[allow(clippy::too_many_arguments)]
pub(super) fn optimal_attitudes<'py>(
    py: Python<'py>,
    plate: &Bound<'py, PyAny>,
    sun_tnh: &Bound<'py, PyAny>,
    density: &Bound<'py, PyAny>,
    speed: &Bound<'py, PyAny>,
    radius: &Bound<'py, PyAny>,
    cos_theta: &Bound<'py, PyAny>,
    objective: &str,
    constraint: &str,
    trajectory: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let p = core_plate(plate)?;
    let s = batch::vectors(sun_tnh, "sun_tnh")?;
    if Broadcast::len(&s).is_none() {
        return Err(invalid("sun_tnh", "an array of shape (N, 3)", "shape (3,)"));
    }
    let rho = batch::scalars(density, "density")?;
    let v = batch::scalars(speed, "speed")?;
    let r = batch::scalars(radius, "radius")?;
    let c = batch::scalars(cos_theta, "cos_theta")?;
    batch::rows(&[&s, &rho, &v, &r, &c])?;
    let n = Broadcast::len(&s).unwrap_or(1);
    if n > att::batch::MAX_ROWS {
        return Err(invalid(
            "sun_tnh",
            &format!("at most {} rows", att::batch::MAX_ROWS),
            format!("{n} rows"),
        ));
    }
    // a number given for every row is checked once, under its own name
    use sail_core::check;
    if rho.len().is_none() {
        check::density("density", rho.at(0)).py()?;
    }
    if v.len().is_none() {
        check::speed("speed", v.at(0)).py()?;
    }
    if r.len().is_none() {
        check::distance("radius", r.at(0)).py()?;
    }
    if c.len().is_none() {
        check::in_range("cos_theta", c.at(0), -1.0, 1.0).py()?;
    }
    let obj = att::Objective::from_name(objective).py()?;
    let bounds = att::RateBound::set_from_name(constraint).py()?;
    let b = att::AttitudeBatch::new(p, obj, bounds, l::MU_EARTH).py()?;
    let mode = if trajectory {
        att::BatchMode::Trajectory
    } else {
        att::BatchMode::Independent
    };
    let row = |i: usize| att::CircularRow {
        sun_tnh: s.at(i),
        density: rho.at(i),
        speed: v.at(i),
        radius_m: r.at(i),
        cos_theta: c.at(i),
    };
    let sols = py.detach(|| b.solve(n, row, mode)).py()?;
    batch_result(py, &sols)
}

fn regime_name(r: att::FlowRegime) -> &'static str {
    match r {
        att::FlowRegime::Front => "front",
        att::FlowRegime::Back => "back",
        att::FlowRegime::Band => "band",
    }
}

/// The record `TensorAttitudeResult` (`solarsail._results`) of a tensor sail's solution.
fn tensor_result<'py>(
    py: Python<'py>,
    sol: &att::TensorAttitudeSolution,
) -> PyResult<Bound<'py, PyAny>> {
    let d = PyDict::new(py);
    d.set_item("rotation", mat_out(py, &sol.rotation))?;
    d.set_item("axis_tnh", vec_out(py, &sol.axis_tnh))?;
    d.set_item("a_tnh", vec_out(py, &sol.a_tnh))?;
    d.set_item("objective", sol.objective)?;
    d.set_item("status", status_name(sol.status))?;
    d.set_item("fallback", sol.fallback)?;
    d.set_item("regime", regime_name(sol.regime))?;
    d.set_item("iterations", sol.iterations)?;
    d.set_item("kkt_residual", sol.kkt_residual)?;
    d.set_item("max_violation", sol.max_violation)?;
    crate::results::record(py, "TensorAttitudeResult", &d)
}

/// The attitude (rotation body -> t,n,h) of a tensor `sail` of `mass_kg` maximizing
/// `objective` under `constraint` (as `optimal_attitude`), with SRP from the sail's tensors
/// and optics at 1 AU (the sail's pressure model) and free-molecular aerodynamics (gas
/// `sigma_n`, `sigma_t`, `vb_over_v`) from the same tensors, every facet lit and the flow on
/// one side of every facet (or the facet sum where it meets both). `dof`: "axis" (the body
/// +z axis, roll fixed by the minimal rotation from the identity: enough for an axially
/// symmetric sail) or "full" (the whole rotation). Solved with the GIL released.
#[pyfunction]
#[pyo3(signature = (sail, mass_kg, sun_tnh, *, density, speed, radius, cos_theta, objective = "inclination", constraint = "sma_nondecreasing", dof = "axis", sigma_n = 0.8, sigma_t = 0.8, vb_over_v = 0.05))]
#[allow(clippy::too_many_arguments)]
pub(super) fn optimal_attitude_tensor<'py>(
    py: Python<'py>,
    sail: &Bound<'py, PyAny>,
    mass_kg: f64,
    sun_tnh: &Bound<'py, PyAny>,
    density: f64,
    speed: f64,
    radius: f64,
    cos_theta: f64,
    objective: &str,
    constraint: &str,
    dof: &str,
    sigma_n: f64,
    sigma_t: f64,
    vb_over_v: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let sail = match sail.cast::<crate::sail::Sail>() {
        Ok(s) => s.get().inner.clone(),
        Err(_) => return Err(invalid("sail", "a Sail", "another type")),
    };
    let sun = vector(sun_tnh, "sun_tnh")?;
    let dof = match dof {
        "axis" => att::Dof::Axis,
        "full" => att::Dof::Full,
        other => return Err(invalid("dof", "\"axis\" or \"full\"", format!("{other:?}"))),
    };
    let gas = super::plate::gas(sigma_n, sigma_t, vb_over_v)?;
    let obj = att::Objective::from_name(objective).py()?;
    let bounds = att::RateBound::set_from_name(constraint).py()?;
    let rows = att::GaussRows::circular(radius, l::MU_EARTH, cos_theta).py()?;
    let cond = att::Conditions {
        sun_tnh: sun,
        density,
        speed,
    };
    let problem = att::TensorAttitudeProblem::new(
        &sail,
        &gas,
        mass_kg,
        &cond,
        sail_core::AU_M,
        &rows,
        &obj,
        &bounds,
    )
    .py()?;
    let sol = py
        .detach(|| att::solve_tensor_attitude(&problem, dof))
        .py()?;
    tensor_result(py, &sol)
}

/// The record `TensorAttitudeBatchResult` (`solarsail._results`) of the rows `sols`.
fn tensor_batch_result<'py>(
    py: Python<'py>,
    sols: &[att::TensorAttitudeSolution],
) -> PyResult<Bound<'py, PyAny>> {
    let c = Columns { py, rows: sols };
    let rotations = sols
        .iter()
        .flat_map(|s| (0..9).map(move |k| s.rotation[(k / 3, k % 3)]))
        .collect();
    let d = PyDict::new(py);
    d.set_item("rotation", array_out(py, &[sols.len(), 3, 3], rotations)?)?;
    d.set_item("axis_tnh", c.vec3(|s| s.axis_tnh)?)?;
    d.set_item("a_tnh", c.vec3(|s| s.a_tnh)?)?;
    d.set_item("objective", c.float(|s| s.objective))?;
    d.set_item("status", c.name(|s| status_name(s.status))?)?;
    d.set_item("fallback", c.flag(|s| s.fallback))?;
    d.set_item("regime", c.name(|s| regime_name(s.regime))?)?;
    d.set_item("iterations", c.count(|s| s.iterations))?;
    d.set_item("kkt_residual", c.float(|s| s.kkt_residual))?;
    d.set_item("max_violation", c.float(|s| s.max_violation))?;
    crate::results::record(py, "TensorAttitudeBatchResult", &d)
}

/// `optimal_attitude_tensor` for N rows at once: `sun_tnh` of shape (N, 3), `density`,
/// `speed`, `radius` and `cos_theta` numbers or arrays of length N. Solved on rayon's pool
/// with the GIL released; rows independent (each as `optimal_attitude_tensor` solves it), or
/// with `trajectory=True` consecutive instants, each row also started from the previous
/// row's optimum (never worse than the independent solve; as costly). At most 2^22 rows.
#[pyfunction]
#[pyo3(signature = (sail, mass_kg, sun_tnh, *, density, speed, radius, cos_theta, objective = "inclination", constraint = "sma_nondecreasing", dof = "axis", sigma_n = 0.8, sigma_t = 0.8, vb_over_v = 0.05, trajectory = false))]
#[allow(clippy::too_many_arguments)]
pub(super) fn optimal_attitudes_tensor<'py>(
    py: Python<'py>,
    sail: &Bound<'py, PyAny>,
    mass_kg: f64,
    sun_tnh: &Bound<'py, PyAny>,
    density: &Bound<'py, PyAny>,
    speed: &Bound<'py, PyAny>,
    radius: &Bound<'py, PyAny>,
    cos_theta: &Bound<'py, PyAny>,
    objective: &str,
    constraint: &str,
    dof: &str,
    sigma_n: f64,
    sigma_t: f64,
    vb_over_v: f64,
    trajectory: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let sail = match sail.cast::<crate::sail::Sail>() {
        Ok(s) => s.get().inner.clone(),
        Err(_) => return Err(invalid("sail", "a Sail", "another type")),
    };
    let s = batch::vectors(sun_tnh, "sun_tnh")?;
    if Broadcast::len(&s).is_none() {
        return Err(invalid("sun_tnh", "an array of shape (N, 3)", "shape (3,)"));
    }
    let rho = batch::scalars(density, "density")?;
    let v = batch::scalars(speed, "speed")?;
    let r = batch::scalars(radius, "radius")?;
    let c = batch::scalars(cos_theta, "cos_theta")?;
    batch::rows(&[&s, &rho, &v, &r, &c])?;
    let n = Broadcast::len(&s).unwrap_or(1);
    if n > att::batch::MAX_ROWS {
        return Err(invalid(
            "sun_tnh",
            &format!("at most {} rows", att::batch::MAX_ROWS),
            format!("{n} rows"),
        ));
    }
    // what every row shares is checked once, under its own name
    use sail_core::check;
    check::mass("mass_kg", mass_kg).py()?;
    if rho.len().is_none() {
        check::density("density", rho.at(0)).py()?;
    }
    if v.len().is_none() {
        check::speed("speed", v.at(0)).py()?;
    }
    if r.len().is_none() {
        check::distance("radius", r.at(0)).py()?;
    }
    if c.len().is_none() {
        check::in_range("cos_theta", c.at(0), -1.0, 1.0).py()?;
    }
    let dof = match dof {
        "axis" => att::Dof::Axis,
        "full" => att::Dof::Full,
        other => return Err(invalid("dof", "\"axis\" or \"full\"", format!("{other:?}"))),
    };
    let b = att::TensorAttitudeBatch {
        sail,
        gas: super::plate::gas(sigma_n, sigma_t, vb_over_v)?,
        mass_kg,
        sun_distance_m: sail_core::AU_M,
        objective: att::Objective::from_name(objective).py()?,
        bounds: att::RateBound::set_from_name(constraint).py()?,
        mu: l::MU_EARTH,
        dof,
    };
    let mode = if trajectory {
        att::BatchMode::Trajectory
    } else {
        att::BatchMode::Independent
    };
    let row = |i: usize| att::CircularRow {
        sun_tnh: s.at(i),
        density: rho.at(i),
        speed: v.at(i),
        radius_m: r.at(i),
        cos_theta: c.at(i),
    };
    let sols = py.detach(|| b.solve(n, row, mode)).py()?;
    tensor_batch_result(py, &sols)
}
