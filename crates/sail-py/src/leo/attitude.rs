//! The constrained flat-plate attitude of paper 001 §III-C: `optimal_attitude` and its result.
//! Conversions only; the solver is `sail_core::guidance::attitude`.

use super::plate::FlatPlate;
use crate::convert::{vec_out, vector};
use crate::errors::{invalid, IntoPy};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use sail_core::guidance::attitude as att;
use sail_core::leo as l;

/// The record `AttitudeResult` (`solarsail._results`) of a solution.
fn result<'py>(py: Python<'py>, sol: &att::AttitudeSolution) -> PyResult<Bound<'py, PyAny>> {
    let d = PyDict::new(py);
    d.set_item("normal_tnh", vec_out(py, &sol.normal_tnh))?;
    d.set_item("a_tnh", vec_out(py, &sol.a_tnh))?;
    d.set_item("objective", sol.objective)?;
    d.set_item(
        "status",
        match sol.status {
            att::SolveStatus::Optimal => "optimal",
            att::SolveStatus::Stalled => "stalled",
            att::SolveStatus::Infeasible => "infeasible",
        },
    )?;
    d.set_item("fallback", sol.fallback)?;
    d.set_item(
        "branch",
        match sol.branch {
            att::SolutionBranch::NoDrag => "nds",
            att::SolutionBranch::Full => "full",
            att::SolutionBranch::SrpDominated => "srp_dominated",
        },
    )?;
    d.set_item("iterations", sol.iterations)?;
    d.set_item("kkt_residual", sol.kkt_residual)?;
    d.set_item("max_violation", sol.max_violation)?;
    crate::results::record(py, "AttitudeResult", &d)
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
    if plate.cast::<FlatPlate>().is_err() {
        return Err(invalid("plate", "a FlatPlate", "another type"));
    }
    let get = |name: &str| -> PyResult<f64> { plate.getattr(name)?.extract::<f64>() };
    let gas = l::FreeMolecular::new(get("sigma_n")?, get("sigma_t")?, get("vb_over_v")?).py()?;
    let p = l::FlatPlate::new(get("a0")?, get("area_to_mass")?, gas).py()?;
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
    let sol = py
        .detach(|| match att::solve_paper_law(&problem)? {
            Some(s) => Ok(s),
            None => att::solve_attitude(&problem, None, &mut att::Workspace::new()),
        })
        .py()?;
    result(py, &sol)
}
