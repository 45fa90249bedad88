//! Many tensor-sail attitude problems at once ([`super::tensor`]), on rayon's global pool:
//! one sail, mass, gas, objective, constraint set and degrees of freedom, and per row the
//! Sun, the flow and the point of a circular orbit ([`CircularRow`]), as
//! [`super::batch`] does for the flat plate.
//!
//! - [`BatchMode::Independent`]: every row solved cold ([`solve_tensor_attitude`]), by the
//!   same code whichever thread runs it: the rows are bit-identical to single solves.
//! - [`BatchMode::Trajectory`]: consecutive instants, one contiguous chunk per thread; the
//!   first row of a chunk cold, each later one from the cold starts and the previous row's
//!   rotation ([`solve_tensor_attitude_tracking`]): never worse than the cold solve, and the
//!   optimum tracked along the rows is kept where the lattice does not resolve it. It costs
//!   what the cold solve costs (one local solve more).
//!
//! Every row is validated before any is solved; the error reported is the first failing
//! row's, its argument named `name[i]`.

use super::batch::{in_row, BatchMode, CircularRow, MAX_ROWS};
use super::problem::{Conditions, GaussRows, Objective, RateBound};
use super::tensor::{
    solve_tensor_attitude, solve_tensor_attitude_tracking, TensorAttitudeSolution,
};
use super::tensor_model::{Dof, TensorAttitudeProblem};
use crate::error::{Result, SailError};
use crate::leo::FreeMolecular;
use crate::sail::Sail;
use crate::Mat3;
use rayon::prelude::*;

/// The problems of one tensor-sail batch: what every row shares.
#[derive(Debug, Clone)]
pub struct TensorAttitudeBatch {
    /// The sail.
    pub sail: Sail,
    /// The gas of the free-molecular model.
    pub gas: FreeMolecular,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Distance from the Sun, m.
    pub sun_distance_m: f64,
    /// What to maximize.
    pub objective: Objective,
    /// The rate bounds.
    pub bounds: Vec<RateBound>,
    /// Gravitational parameter of the body, m³/s².
    pub mu: f64,
    /// The attitude's degrees of freedom.
    pub dof: Dof,
}

impl TensorAttitudeBatch {
    /// Row `row`'s problem.
    ///
    /// # Errors
    /// As [`GaussRows::circular`] and [`TensorAttitudeProblem::new`].
    pub fn problem(&self, row: &CircularRow) -> Result<TensorAttitudeProblem> {
        let rows = GaussRows::circular(row.radius_m, self.mu, row.cos_theta)?;
        let cond = Conditions {
            sun_tnh: row.sun_tnh,
            density: row.density,
            speed: row.speed,
        };
        TensorAttitudeProblem::new(
            &self.sail,
            &self.gas,
            self.mass_kg,
            &cond,
            self.sun_distance_m,
            &rows,
            &self.objective,
            &self.bounds,
        )
    }

    /// Solves rows `0..n` (`row(i)` gives row `i`) in `mode`, in parallel.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `rows` for `n` above [`MAX_ROWS`]; the first
    /// invalid row's error from [`TensorAttitudeBatch::problem`], its argument named
    /// `name[i]` (e.g. `sun_tnh[3]`), before any row is solved.
    pub fn solve<F>(&self, n: usize, row: F, mode: BatchMode) -> Result<Vec<TensorAttitudeSolution>>
    where
        F: Fn(usize) -> CircularRow + Sync,
    {
        if n > MAX_ROWS {
            return Err(SailError::invalid(
                "rows",
                format!("at most {MAX_ROWS} rows"),
                n,
            ));
        }
        let first_bad = (0..n)
            .into_par_iter()
            .find_map_first(|i| self.problem(&row(i)).err().map(|e| (i, e)));
        if let Some((i, e)) = first_bad {
            return Err(in_row(e, i));
        }
        let solved: Vec<Result<TensorAttitudeSolution>> = match mode {
            BatchMode::Independent => (0..n)
                .into_par_iter()
                .with_max_len(1)
                .map(|i| {
                    let p = self.problem(&row(i))?;
                    solve_tensor_attitude(&p, self.dof).map_err(|e| in_row(e, i))
                })
                .collect(),
            BatchMode::Trajectory => {
                let chunks = rayon::current_num_threads().clamp(1, n.max(1));
                let len = n.div_ceil(chunks).max(1);
                let starts: Vec<usize> = (0..n).step_by(len).collect();
                let parts: Vec<Vec<Result<TensorAttitudeSolution>>> = starts
                    .into_par_iter()
                    .with_max_len(1)
                    .map(|start| self.trajectory(start, (start + len).min(n), &row))
                    .collect();
                parts.into_iter().flatten().collect()
            }
        };
        solved.into_iter().collect()
    }

    /// Rows `start..end` of a trajectory, the first cold and each later one also started from
    /// the previous rotation.
    fn trajectory<F>(
        &self,
        start: usize,
        end: usize,
        row: &F,
    ) -> Vec<Result<TensorAttitudeSolution>>
    where
        F: Fn(usize) -> CircularRow + Sync,
    {
        let mut out = Vec::with_capacity(end - start);
        let mut previous: Option<Mat3> = None;
        for i in start..end {
            let r = self.problem(&row(i)).and_then(|p| match previous {
                Some(r) => solve_tensor_attitude_tracking(&p, self.dof, &r),
                None => solve_tensor_attitude(&p, self.dof),
            });
            let r = r.map_err(|e| in_row(e, i));
            previous = r.as_ref().ok().map(|s| s.rotation);
            let failed = r.is_err();
            out.push(r);
            if failed {
                break;
            }
        }
        out
    }
}
