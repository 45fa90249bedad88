//! The constrained flat-plate attitude of paper 001 §III-C: `optimal_attitude` and its result.
//! Conversions only; the solver is `sail_core::guidance::attitude`.

use super::plate::FlatPlate;
use crate::convert::{vec_out, vector};
use crate::errors::{invalid, IntoPy};
use pyo3::prelude::*;
use sail_core::guidance::attitude as att;
use sail_core::leo as l;

/// The attitude found by `optimal_attitude`.
#[pyclass(module = "solarsail._native", name = "AttitudeResult", frozen)]
pub struct AttitudeResult {
    inner: att::AttitudeSolution,
}

#[pymethods]
impl AttitudeResult {
    /// Unit plate normal, t,n,h (sun-facing).
    #[getter]
    fn normal_tnh<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        vec_out(py, &self.inner.normal_tnh)
    }
    /// SRP + aerodynamic acceleration, t,n,h, m/s^2.
    #[getter]
    fn a_tnh<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        vec_out(py, &self.inner.a_tnh)
    }
    /// The objective (units of the rate: rad/s for "inclination").
    #[getter]
    fn objective(&self) -> f64 {
        self.inner.objective
    }
    /// "optimal", "stalled" or "infeasible" (the NDS returned as a fallback).
    #[getter]
    fn status(&self) -> &'static str {
        match self.inner.status {
            att::SolveStatus::Optimal => "optimal",
            att::SolveStatus::Stalled => "stalled",
            att::SolveStatus::Infeasible => "infeasible",
        }
    }
    /// True when nothing feasible was found and the no-drag solution is returned.
    #[getter]
    fn fallback(&self) -> bool {
        self.inner.fallback
    }
    /// The region of Fig 12: "nds", "full" or "srp_dominated".
    #[getter]
    fn branch(&self) -> &'static str {
        match self.inner.branch {
            att::SolutionBranch::NoDrag => "nds",
            att::SolutionBranch::Full => "full",
            att::SolutionBranch::SrpDominated => "srp_dominated",
        }
    }
    /// Subproblems solved (or closed-form candidates evaluated on the fast path).
    #[getter]
    fn iterations(&self) -> usize {
        self.inner.iterations
    }
    /// KKT residual at the solution (normalised units).
    #[getter]
    fn kkt_residual(&self) -> f64 {
        self.inner.kkt_residual
    }
    /// Largest constraint violation (normalised units).
    #[getter]
    fn max_violation(&self) -> f64 {
        self.inner.max_violation
    }
    fn __repr__(&self) -> String {
        let n = self.inner.normal_tnh;
        format!(
            "AttitudeResult(normal_tnh=[{}, {}, {}], status='{}', branch='{}', fallback={}, iterations={})",
            n.x,
            n.y,
            n.z,
            self.status(),
            self.branch(),
            self.inner.fallback,
            self.inner.iterations
        )
    }
}

/// The plate normal maximizing `objective` (a rate name: a, e, i / inclination, raan, argp,
/// perigee_radius, or "-name" to minimize) under `constraint` ("sma_nondecreasing",
/// "perigee_nondecreasing" or "none") and sun-facing, on a circular orbit of radius `radius`
/// (m) at cos(theta) = `cos_theta`, with the flow `speed` (m/s) along t through `density`
/// (kg/m^3). "inclination" with "sma_nondecreasing" is the paper's law (fast path).
#[pyfunction]
#[pyo3(signature = (plate, sun_tnh, *, density, speed, radius, cos_theta, objective = "inclination", constraint = "sma_nondecreasing"))]
#[allow(clippy::too_many_arguments)]
pub(super) fn optimal_attitude(
    py: Python<'_>,
    plate: &Bound<'_, PyAny>,
    sun_tnh: &Bound<'_, PyAny>,
    density: f64,
    speed: f64,
    radius: f64,
    cos_theta: f64,
    objective: &str,
    constraint: &str,
) -> PyResult<AttitudeResult> {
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
    Ok(AttitudeResult { inner: sol })
}
