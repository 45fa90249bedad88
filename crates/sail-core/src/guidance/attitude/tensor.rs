//! The global driver for the tensor sail's attitude problem ([`super::tensor_model`]): the
//! local SQP method of `tensor_sqp` on each flow regime from a deterministic lattice
//! over the attitudes and from the flat plate's analytic candidates for the sail's cone axis,
//! keeping the best feasible point.
//!
//! Starts: for [`Dof::Axis`], a Fibonacci lattice of [`TENSOR_LATTICE_POINTS`] axes; for
//! [`Dof::Full`], each of those axes with [`ROLL_STARTS`] rolls about it. Every start is
//! scored by objective − 10·violation on the regime it lies in, and the
//! [`TENSOR_SCREENED_STARTS`] best of each regime are solved. Seeds: the plate of the same
//! area, mass and gas ([`crate::leo::FlatPlate`], a0 = 2PA/m) gives its analytic candidates
//! (no-drag solution, SRP-only and atmosphere-only optima) and its own optimum
//! ([`super::solve_attitude`]), each solved on the regime it lies in, and the no-drag
//! solutions and [`EDGE_STARTS`] edge-on axes on the band. The band is solved only where it
//! can be evaluated: for a flat sail (the seam) or a sail whose parts keep facets (the facet
//! sum); a curved sail of closed-form tensors is held to the one-sided regimes. When nothing
//! is feasible, the plate's no-drag solution is returned, flagged, with its violation.

use super::problem::AttitudeProblem;
use super::solve::{analytic_seeds, lattice, nds, solve_attitude, SolveStatus};
use super::tensor_model::{axis_rotation, Dof, FlowRegime, TensorAttitudeProblem};
use super::tensor_sqp::{solve_local, Local};
use super::Workspace;
use crate::check;
use crate::error::Result;
use crate::leo::FlatPlate;
use crate::{Mat3, Vec3};

/// Largest constraint violation (normalised) of a point called feasible.
pub const TENSOR_FEASIBILITY_TOL: f64 = 1e-10;
/// KKT residual (normalised) below which a solution is [`SolveStatus::Optimal`].
pub const TENSOR_OPTIMALITY_TOL: f64 = 1e-6;
/// Subproblems per local solve.
pub const TENSOR_LOCAL_ITERATIONS: usize = 40;
/// Subproblems of the final polish of a best start that stopped short.
pub const TENSOR_POLISH_ITERATIONS: usize = 200;
/// Relative loss of objective (normalised) to rounding up to which the polish of a best start
/// that stopped short replaces it.
pub const POLISH_SLACK: f64 = 1e-12;
/// Axes of the Fibonacci lattice screened for starts.
pub const TENSOR_LATTICE_POINTS: usize = 200;
/// Rolls per lattice axis for [`Dof::Full`].
pub const ROLL_STARTS: usize = 4;
/// Lattice starts kept per flow regime.
pub const TENSOR_SCREENED_STARTS: usize = 3;
/// Evenly spaced lit edge-on axes started on the band.
pub const EDGE_STARTS: usize = 4;

/// The attitude found for a tensor sail.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TensorAttitudeSolution {
    /// The rotation body → t,n,h.
    pub rotation: Mat3,
    /// The body +z axis in t,n,h (R ẑ).
    pub axis_tnh: Vec3,
    /// The acceleration (SRP + aerodynamic), t,n,h, m/s².
    pub a_tnh: Vec3,
    /// The objective Σ wₖ rateₖ at `a_tnh` (units of the rates).
    pub objective: f64,
    /// How the solve ended ([`SolveStatus::Optimal`] at a KKT residual ≤
    /// [`TENSOR_OPTIMALITY_TOL`]).
    pub status: SolveStatus,
    /// `true` when nothing feasible was found and the plate's no-drag solution is returned.
    pub fallback: bool,
    /// The flow regime of the solution.
    pub regime: FlowRegime,
    /// KKT residual on the regime at the solution (normalised units); for a fallback, which
    /// has no multipliers, its largest constraint violation.
    pub kkt_residual: f64,
    /// The largest constraint violation (normalised units; ≤ [`TENSOR_FEASIBILITY_TOL`] unless
    /// the solution is a fallback).
    pub max_violation: f64,
    /// Subproblems (Clarabel solves) over all starts.
    pub iterations: usize,
}

fn better(a: &Local, b: &Local) -> bool {
    super::solve::ranks_above(
        (a.violation, a.objective),
        (b.violation, b.objective),
        TENSOR_FEASIBILITY_TOL,
    )
}

/// Whether the band regime can be evaluated: a flat sail (the seam) or one whose parts keep
/// facets (the facet sum).
fn band_admissible(pb: &TensorAttitudeProblem) -> bool {
    pb.sin_half_angle == 0.0 || pb.has_facets
}

/// The attitude pointing the body +z axis along `n` (roll 0).
fn attitude(n: &Vec3) -> Mat3 {
    axis_rotation(&(n / n.norm()))
}

/// The flat plate of the sail's area, mass and gas (a0 = 2PA/m), and its problem.
fn plate_problem(pb: &TensorAttitudeProblem) -> Option<AttitudeProblem> {
    let area: f64 = pb.sail.parts().iter().map(|p| p.tensors.area_m2()).sum();
    let am = area / pb.mass_kg;
    let plate = FlatPlate::new(2.0 * pb.pressure * am, am, pb.aero.gas).ok()?;
    // the rows are already normalised: rebuild the problem with the plate's scale
    let mut p = AttitudeProblem {
        plate,
        conditions: pb.conditions,
        q: 0.5 * pb.conditions.density * pb.conditions.speed.powi(2) * am,
        scale: 0.0,
        objective: pb.objective,
        objective_norm: pb.objective_norm,
        inequalities: Vec::new(),
    };
    let g = plate.gas;
    p.scale = plate.a0 + 2.0 * p.q * (g.sigma_t + g.eps1() + g.eps2());
    let ratio = if p.scale > 0.0 {
        pb.scale / p.scale
    } else {
        0.0
    };
    p.inequalities = pb
        .inequalities
        .iter()
        .map(|(row, b)| (*row, b * ratio))
        .collect();
    Some(p)
}

/// Sun-facing edge-on axes (t̂·N̂ = 0), centred on the Sun's projection.
fn edge_axes(s: &Vec3) -> Vec<Vec3> {
    let proj = Vec3::new(0.0, s.y, s.z);
    let centre = if proj.norm() > 1e-12 {
        proj / proj.norm()
    } else {
        Vec3::y()
    };
    let side = Vec3::x().cross(&centre);
    (0..EDGE_STARTS)
        .map(|k| {
            let ang = std::f64::consts::PI * ((k as f64 + 0.5) / EDGE_STARTS as f64 - 0.5);
            ang.cos() * centre + ang.sin() * side
        })
        .collect()
}

/// The screened lattice starts (module docs), as (regime, attitude).
fn screened(pb: &TensorAttitudeProblem, dof: Dof, out: &mut Vec<(FlowRegime, Mat3)>) {
    let mut g = Vec::new();
    let mut scored: Vec<(f64, FlowRegime, Mat3)> = Vec::new();
    for r in lattice_attitudes(dof) {
        let regime = pb.regime(&r);
        let v = pb.values(&r, regime);
        pb.constraints(&v, regime, &mut g);
        let viol = g.iter().fold(0.0_f64, |a, x| a.max(-x));
        scored.push((pb.objective_value(&v) - 10.0 * viol, regime, r));
    }
    scored.sort_by(|a, b| b.0.total_cmp(&a.0));
    for regime in [FlowRegime::Front, FlowRegime::Back, FlowRegime::Band] {
        out.extend(
            scored
                .iter()
                .filter(|(_, g, _)| *g == regime)
                .take(TENSOR_SCREENED_STARTS)
                .map(|(_, g, r)| (*g, *r)),
        );
    }
}

/// The best feasible attitude of `dof` for `pb` (a cold, global solve; module docs).
///
/// # Errors
/// None for a validated problem (the plate's candidates are skipped where the plate of the
/// sail's area is outside [`FlatPlate::new`]'s range).
pub fn solve_tensor_attitude(
    pb: &TensorAttitudeProblem,
    dof: Dof,
) -> Result<TensorAttitudeSolution> {
    solve_from(pb, dof, None)
}

/// The global solve from the cold starts, after `first` if given.
fn solve_from(
    pb: &TensorAttitudeProblem,
    dof: Dof,
    first: Option<Mat3>,
) -> Result<TensorAttitudeSolution> {
    let mut starts: Vec<(FlowRegime, Mat3)> = Vec::new();
    if let Some(r) = first {
        starts.push((pb.regime(&r), r));
    }
    let s = pb.conditions.sun_tnh;
    if let Some(pp) = plate_problem(pb) {
        let mut seeds = Vec::new();
        analytic_seeds(&pp, &mut seeds)?;
        if let Ok(sol) = solve_attitude(&pp, None, &mut Workspace::new()) {
            seeds.push(sol.normal_tnh);
        }
        for n in seeds {
            let r = attitude(&n);
            starts.push((pb.regime(&r), r));
        }
        starts.push((FlowRegime::Band, attitude(&nds(&pp)?)));
    }
    for n in edge_axes(&s) {
        starts.push((FlowRegime::Band, attitude(&n)));
    }
    screened(pb, dof, &mut starts);
    let mut iterations = 0;
    let mut best: Option<Local> = None;
    let mut done: Vec<(FlowRegime, Mat3)> = Vec::new();
    for (regime, r) in starts {
        if regime == FlowRegime::Band && !band_admissible(pb) {
            continue;
        }
        if done
            .iter()
            .any(|(g, m)| *g == regime && (m - r).norm() < 1e-9)
        {
            continue;
        }
        done.push((regime, r));
        let l = solve_local(pb, dof, regime, &r, TENSOR_LOCAL_ITERATIONS);
        iterations += l.iterations;
        if best.as_ref().is_none_or(|b| better(&l, b)) {
            best = Some(l);
        }
    }
    if let Some(b) = best.filter(|b| !b.converged) {
        let l = solve_local(pb, dof, b.regime, &b.r, TENSOR_POLISH_ITERATIONS);
        iterations += l.iterations;
        // the polish starts at the best point: a feasible end as good (to rounding) replaces
        // it, with the polish's smaller KKT residual and convergence
        let as_good = l.violation <= TENSOR_FEASIBILITY_TOL
            && l.objective >= b.objective - POLISH_SLACK * b.objective.abs().max(1.0);
        if better(&l, &b) || as_good {
            best = Some(l);
        }
    }
    conclude(pb, best, iterations)
}

/// A solve along a trajectory: the cold solve's starts ([`solve_tensor_attitude`]) and,
/// first, `previous` (the optimum of a nearby instant, body → t,n,h), so that the optimum
/// tracked from one instant to the next is never lost where the lattice does not resolve it;
/// the result is the best of all, never worse than the cold solve's. (A local solve from
/// `previous` alone, kept where no screening point beats it, misses jumps: along a 700 km
/// revolution in 12 rows it stopped at 0.9591e-8 rad/s against the cold 0.9932e-8 on the
/// first row.)
///
/// # Errors
/// [`crate::SailError::InvalidArgument`] naming `previous` when it is not a rotation; as
/// [`solve_tensor_attitude`].
pub fn solve_tensor_attitude_tracking(
    pb: &TensorAttitudeProblem,
    dof: Dof,
    previous: &Mat3,
) -> Result<TensorAttitudeSolution> {
    let mut r = check::rotation("previous", previous)?;
    if dof == Dof::Axis {
        r = attitude(&(r * Vec3::z()));
    }
    solve_from(pb, dof, Some(r))
}

/// The attitudes of the screening lattice: [`TENSOR_LATTICE_POINTS`] axes, each with
/// [`ROLL_STARTS`] rolls for [`Dof::Full`].
fn lattice_attitudes(dof: Dof) -> Vec<Mat3> {
    let rolls = match dof {
        Dof::Axis => 1,
        Dof::Full => ROLL_STARTS,
    };
    let mut out = Vec::with_capacity(TENSOR_LATTICE_POINTS * rolls);
    for n in lattice(TENSOR_LATTICE_POINTS) {
        let base = attitude(&n);
        for k in 0..rolls {
            let psi = std::f64::consts::TAU * k as f64 / rolls as f64;
            out.push(base * nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), psi).matrix());
        }
    }
    out
}

/// The local SQP method of `dof` from the attitude `start` (body → t,n,h) on the flow regime
/// it lies in: a warm solve along a trajectory, or the polish of a given attitude.
///
/// # Errors
/// [`crate::SailError::InvalidArgument`] naming `start` when it is not a rotation.
pub fn polish_tensor_attitude(
    pb: &TensorAttitudeProblem,
    dof: Dof,
    start: &Mat3,
) -> Result<TensorAttitudeSolution> {
    let mut r = check::rotation("start", start)?;
    if dof == Dof::Axis {
        r = attitude(&(r * Vec3::z()));
    }
    let l = solve_local(pb, dof, pb.regime(&r), &r, TENSOR_POLISH_ITERATIONS);
    let it = l.iterations;
    conclude(pb, Some(l), it)
}

fn conclude(
    pb: &TensorAttitudeProblem,
    best: Option<Local>,
    iterations: usize,
) -> Result<TensorAttitudeSolution> {
    let (r, regime, kkt, status, fallback) = match best {
        Some(b) if b.violation <= TENSOR_FEASIBILITY_TOL => {
            let status = if b.kkt <= TENSOR_OPTIMALITY_TOL {
                SolveStatus::Optimal
            } else {
                SolveStatus::Stalled
            };
            (b.r, b.regime, b.kkt, status, false)
        }
        _ => {
            let n = match plate_problem(pb) {
                Some(pp) => nds(&pp)?,
                None => pb.conditions.sun_tnh,
            };
            let r = attitude(&n);
            let mut regime = pb.regime(&r);
            if regime == FlowRegime::Band && !band_admissible(pb) {
                // a curved sail without facets has no facet sum: the nearer one-sided regime
                regime = if (r * pb.cone_axis).x >= 0.0 {
                    FlowRegime::Front
                } else {
                    FlowRegime::Back
                };
            }
            (r, regime, 0.0, SolveStatus::Infeasible, true)
        }
    };
    let v = pb.values(&r, regime);
    let mut g = Vec::new();
    pb.constraints(&v, regime, &mut g);
    let a = pb.scale * Vec3::new(v[0], v[1], v[2]);
    let max_violation = g.iter().fold(0.0_f64, |a, x| a.max(-x));
    // a fallback has no multipliers: its residual is the feasibility term, its violation
    let kkt = if fallback { max_violation } else { kkt };
    Ok(TensorAttitudeSolution {
        rotation: r,
        axis_tnh: r * Vec3::z(),
        a_tnh: a,
        objective: pb.objective_norm * pb.objective.dot(&a),
        status,
        fallback,
        regime,
        kkt_residual: kkt,
        max_violation,
        iterations,
    })
}
