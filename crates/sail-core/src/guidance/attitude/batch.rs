//! Many attitude problems at once, on rayon's global pool (its size follows
//! `RAYON_NUM_THREADS`): one plate, objective and constraint set, and per row the Sun, the
//! flow and the point of a circular orbit.
//!
//! - [`BatchMode::Independent`]: every row is solved as [`solve_cold`] solves it alone (the
//!   fast path of the paper's law where it applies, else the global SQP solve), each row by
//!   the same code whichever thread runs it, so the rows are bit-identical to single solves.
//! - [`BatchMode::Trajectory`]: the rows are consecutive instants. They are split into one
//!   contiguous chunk per thread; the first row of a chunk is solved cold and each later row
//!   from the previous row's normal ([`solve_attitude_tracking`]: local solves on both sides
//!   of the seam and on it, a global solve when the best is not optimal or is beaten by a
//!   sampled point). The paper's law keeps its fast path (it needs no start and is faster
//!   than any warm solve). Its starts include the analytic candidates, as the cold solve's
//!   do, so it saves less than a warm solve would: on one 700 km revolution in 360 rows,
//!   maximizing −de/dt under d(a(1 − e))/dt ≥ 0, 182 subproblems a row against 228 cold
//!   (32 against 41 ms a row, two threads on a loaded machine), the same optima to 2.8e-13
//!   relative. Without the lattice starts it can miss an optimum that appears between rows
//!   in a region thinner than the evaluated lattice resolves.
//!
//! Every row is validated before any is solved; the error reported is the first failing
//! row's, its argument named `name[i]`.

use super::fast::solve_paper_law;
use super::problem::{AttitudeProblem, Conditions, GaussRows, Objective, RateBound};
use super::solve::{solve_attitude, solve_attitude_tracking, AttitudeSolution};
use super::sqp::Workspace;
use crate::error::{Result, SailError};
use crate::leo::FlatPlate;
use crate::Vec3;
use rayon::prelude::*;

/// Most rows of one batch: 2²² (4 194 304), the bound of the quadrature nodes and mesh cells
/// of [`crate::check`].
pub const MAX_ROWS: usize = 1 << 22;

/// How the rows of a batch relate (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BatchMode {
    /// Unrelated rows, each solved cold.
    Independent,
    /// Consecutive instants of one trajectory: each row warm-started from the previous one.
    Trajectory,
}

/// The inputs of one row: the Sun (unit vector, t,n,h), the air density (kg/m³), the speed
/// along t̂ (m/s), the radius of the circular orbit (m) and cos θ of the argument of latitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CircularRow {
    /// Unit vector from the spacecraft to the Sun, t,n,h.
    pub sun_tnh: Vec3,
    /// Air density, kg/m³.
    pub density: f64,
    /// Speed relative to the atmosphere (along t̂), m/s.
    pub speed: f64,
    /// Orbit radius, m.
    pub radius_m: f64,
    /// cos θ, θ the argument of latitude.
    pub cos_theta: f64,
}

/// The problems of one batch: what is shared by every row.
#[derive(Debug, Clone, PartialEq)]
pub struct AttitudeBatch {
    /// The plate.
    pub plate: FlatPlate,
    /// What to maximize.
    pub objective: Objective,
    /// The rate bounds.
    pub bounds: Vec<RateBound>,
    /// Gravitational parameter of the body, m³/s².
    pub mu: f64,
}

/// One problem solved as `ss.optimal_attitude` solves it: the fast path of the paper's law
/// ([`solve_paper_law`]) where it applies, else the cold global solve ([`solve_attitude`]).
///
/// # Errors
/// As [`solve_attitude`] (none for a validated problem).
pub fn solve_cold(p: &AttitudeProblem, ws: &mut Workspace) -> Result<AttitudeSolution> {
    match solve_paper_law(p)? {
        Some(s) => Ok(s),
        None => solve_attitude(p, None, ws),
    }
}

/// The error of row `i`: an invalid argument named `name[i]`, any other error said to be in
/// row `i`.
pub(crate) fn in_row(e: SailError, i: usize) -> SailError {
    match e {
        SailError::InvalidArgument { .. } => e.renamed(|name| format!("{name}[{i}]")),
        other => SailError::During {
            context: format!("in row {i}"),
            source: Box::new(other),
        },
    }
}

impl AttitudeBatch {
    /// The batch maximizing `objective` under `bounds` for `plate` about a body of parameter
    /// `mu` (m³/s²).
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming a plate parameter, or `mu_m3_s2` (see
    /// [`crate::check::mu`]).
    pub fn new(
        plate: FlatPlate,
        objective: Objective,
        bounds: Vec<RateBound>,
        mu: f64,
    ) -> Result<Self> {
        let plate = FlatPlate::new(plate.a0, plate.area_to_mass, plate.gas)?;
        crate::check::mu(mu)?;
        Ok(AttitudeBatch {
            plate,
            objective,
            bounds,
            mu,
        })
    }

    /// The problem of one row.
    ///
    /// # Errors
    /// As [`GaussRows::circular`] (`radius`, `cos_theta`) and [`AttitudeProblem::new`]
    /// (`sun_tnh`, `density`, `speed`, `bounds`, a rate undefined on the orbit).
    pub fn problem(&self, row: &CircularRow) -> Result<AttitudeProblem> {
        let rows = GaussRows::circular(row.radius_m, self.mu, row.cos_theta)?;
        let cond = Conditions {
            sun_tnh: row.sun_tnh,
            density: row.density,
            speed: row.speed,
        };
        AttitudeProblem::new(&self.plate, &cond, &rows, &self.objective, &self.bounds)
    }

    /// Solves rows `0..n` (`row(i)` gives row `i`) in `mode`, in parallel.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `rows` for `n` above [`MAX_ROWS`]; the first
    /// invalid row's error from [`AttitudeBatch::problem`], its argument named `name[i]`
    /// (e.g. `sun_tnh[3]`), before any row is solved.
    pub fn solve<F>(&self, n: usize, row: F, mode: BatchMode) -> Result<Vec<AttitudeSolution>>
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
        // validate every row first (cheap: the rows of Gauss' equations and the checks)
        let first_bad = (0..n)
            .into_par_iter()
            .find_map_first(|i| self.problem(&row(i)).err().map(|e| (i, e)));
        if let Some((i, e)) = first_bad {
            return Err(in_row(e, i));
        }
        let solved: Vec<Result<AttitudeSolution>> = match mode {
            BatchMode::Independent => (0..n)
                .into_par_iter()
                .map_init(Workspace::new, |ws, i| {
                    solve_cold(&self.problem(&row(i))?, ws).map_err(|e| in_row(e, i))
                })
                .collect(),
            BatchMode::Trajectory => {
                let chunks = rayon::current_num_threads().clamp(1, n.max(1));
                let len = n.div_ceil(chunks).max(1);
                let starts: Vec<usize> = (0..n).step_by(len).collect();
                let parts: Vec<Vec<Result<AttitudeSolution>>> = starts
                    .into_par_iter()
                    .with_max_len(1)
                    .map(|start| self.trajectory(start, (start + len).min(n), &row))
                    .collect();
                parts.into_iter().flatten().collect()
            }
        };
        solved.into_iter().collect()
    }

    /// Rows `start..end` of a trajectory, the first cold and each later one warm from the
    /// previous normal.
    fn trajectory<F>(&self, start: usize, end: usize, row: &F) -> Vec<Result<AttitudeSolution>>
    where
        F: Fn(usize) -> CircularRow + Sync,
    {
        let mut ws = Workspace::new();
        let mut out = Vec::with_capacity(end - start);
        let mut previous: Option<Vec3> = None;
        for i in start..end {
            let r = self
                .problem(&row(i))
                .and_then(|p| match (solve_paper_law(&p)?, previous) {
                    (Some(s), _) => Ok(s),
                    (None, Some(n)) => solve_attitude_tracking(&p, &n, &mut ws),
                    (None, None) => solve_attitude(&p, None, &mut ws),
                });
            let r = r.map_err(|e| in_row(e, i));
            previous = r.as_ref().ok().map(|s| s.normal_tnh);
            let failed = r.is_err();
            out.push(r);
            if failed {
                break;
            }
        }
        out
    }
}
