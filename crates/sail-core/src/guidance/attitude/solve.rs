//! The global driver: the SQP method of [`super::sqp`] on each smooth branch from analytic and
//! deterministic seeds, keeping the best feasible point.

use super::model::Model;
use super::newton::{newton_polish, newton_polish_within, Earlier};
use super::problem::AttitudeProblem;
use super::screening::{row_values, Screen};
use super::seam::solve_seam;
use super::sqp::{solve_branch, Branch, Local, Workspace};
use crate::error::Result;
use crate::leo::optima::{self, Extremum};
use crate::orbit::frames::unit_from_angles;
use crate::Vec3;

/// Largest constraint violation (normalised: rows of unit length, accelerations in units of
/// the problem's scale) of a point called feasible.
pub const FEASIBILITY_TOL: f64 = 1e-11;
/// KKT residual (normalised) below which a solution is [`SolveStatus::Optimal`].
pub const OPTIMALITY_TOL: f64 = 1e-7;
/// |t̂·N̂| at or below which a solution is on the seam ([`SolutionBranch::NoDrag`]).
pub const SEAM_TOL: f64 = 1e-9;
/// Slack (normalised) at or below which a rate constraint is active.
pub const ACTIVE_TOL: f64 = 1e-8;
/// Subproblems per local solve.
pub const MAX_LOCAL_ITERATIONS: usize = 30;
/// Subproblems of the final polish of a best start that stopped short.
pub const POLISH_ITERATIONS: usize = 400;
/// Points of the Fibonacci lattice over the sphere screened for the starts of a cold solve.
pub const LATTICE_POINTS: usize = 256;
/// Lattice starts per side of t̂·N̂ = 0 kept by the screening.
pub const SCREENED_STARTS: usize = 4;

/// How a solve ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SolveStatus {
    /// Feasible, with KKT residual ≤ [`OPTIMALITY_TOL`] on its branch.
    Optimal,
    /// Feasible, but the local method stopped (iteration limit or no further progress) with a
    /// larger KKT residual.
    Stalled,
    /// No feasible point was found: the returned attitude is the no-drag solution
    /// ([`AttitudeSolution::fallback`] is set and [`AttitudeSolution::max_violation`] says by how
    /// much it misses the constraints, 0 when only the other constraints were infeasible).
    Infeasible,
}

/// Which region of the paper's Fig 12 a solution lies in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SolutionBranch {
    /// On the seam |t̂·N̂| ≤ [`SEAM_TOL`]: no drag, no lift, a_t = 0 — the no-drag solution
    /// (NDS, §IV) or, for other objectives, the best edge-on attitude.
    NoDrag,
    /// Off the seam with at least one rate constraint active (slack ≤ [`ACTIVE_TOL`]): the
    /// "full" solution of §IV, a compromise between the NDS and the SRP optimum on the
    /// boundary (e.g. a_t = 0).
    Full,
    /// Off the seam with no rate constraint active: a stationary point of the combined
    /// acceleration, the SRP-only optimum (eq 24) where drag vanishes — the SRP-dominated
    /// region of Fig 12.
    SrpDominated,
}

/// The attitude found for one problem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AttitudeSolution {
    /// Unit plate normal in t,n,h, sun-facing (r̂_s⊙·N̂ ≥ 0).
    pub normal_tnh: Vec3,
    /// The acceleration (SRP + aerodynamic), t,n,h, m/s².
    pub a_tnh: Vec3,
    /// The objective Σ wₖ rateₖ at `a_tnh` (units of the rates).
    pub objective: f64,
    /// How the solve ended.
    pub status: SolveStatus,
    /// `true` when nothing feasible was found and the NDS is returned instead.
    pub fallback: bool,
    /// The region of the solution.
    pub branch: SolutionBranch,
    /// KKT residual of the branch problem at the solution (normalised units).
    pub kkt_residual: f64,
    /// The largest constraint violation (normalised units; ≤ [`FEASIBILITY_TOL`] unless
    /// [`SolveStatus::Infeasible`]).
    pub max_violation: f64,
    /// Subproblems (Clarabel solves) over all starts, plus closed-form candidates evaluated.
    pub iterations: usize,
}

/// Points along the seam t̂·N̂ = 0 at which [`beaten_from`] checks a warm solve's result.
const SEAM_SAMPLES: usize = 64;

/// The [`SEAM_SAMPLES`] points (0, cos φ, sin φ), φ = 2πk/[`SEAM_SAMPLES`], computed once.
fn seam_ring() -> &'static [Vec3; SEAM_SAMPLES] {
    static RING: std::sync::OnceLock<[Vec3; SEAM_SAMPLES]> = std::sync::OnceLock::new();
    RING.get_or_init(|| {
        std::array::from_fn(|k| {
            let (sin, cos) = (std::f64::consts::TAU * k as f64 / SEAM_SAMPLES as f64).sin_cos();
            Vec3::new(0.0, cos, sin)
        })
    })
}

/// Points on the sphere: a Fibonacci lattice of `k` points.
pub(crate) fn lattice(k: usize) -> impl Iterator<Item = Vec3> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..k).map(move |i| {
        let z = 1.0 - (2.0 * i as f64 + 1.0) / k as f64;
        let r = (1.0 - z * z).sqrt();
        let phi = golden * i as f64;
        Vec3::new(r * phi.cos(), r * phi.sin(), z)
    })
}

/// The [`LATTICE_POINTS`] points of [`lattice`], computed once.
fn lattice_points() -> &'static [Vec3] {
    static POINTS: std::sync::OnceLock<Vec<Vec3>> = std::sync::OnceLock::new();
    POINTS.get_or_init(|| lattice(LATTICE_POINTS).collect())
}

/// The analytic candidates of the paper: the NDS (both extrema, moved 1e-3 rad to either side
/// of the seam), the SRP-only optimum (both extrema), the atmosphere-only optimum (both
/// extrema, both plate orientations).
pub(crate) fn analytic_seeds(p: &AttitudeProblem, out: &mut Vec<Vec3>) -> Result<()> {
    let s = p.conditions.sun_tnh;
    // the minimum of the atmosphere-only optimum is the maximum's β_N negated (one root of
    // its cubic for both)
    let aero = optima::aero_only_optimum(&p.plate.gas, Extremum::Max).ok();
    for e in [Extremum::Max, Extremum::Min] {
        let nds = optima::no_drag_solution(&s, e)?;
        // the NDS lies on the seam: start both smooth branches just beside it
        for side in [1e-3, -1e-3] {
            let m = nds + side * Vec3::x();
            out.push(m / m.norm());
        }
        out.push(optima::srp_only_optimum(&s, e)?);
        if let Some((a, b)) = aero {
            let b = match e {
                Extremum::Max => b,
                Extremum::Min => -b,
            };
            out.push(unit_from_angles(a, b)?);
            out.push(unit_from_angles(a + std::f64::consts::PI, -b)?);
        }
    }
    Ok(())
}

/// The no-drag solution for the objective: the NDS of the extremum of a_h the objective
/// favours (maximum when its ĥ weight is ≥ 0).
pub(crate) fn nds(p: &AttitudeProblem) -> Result<Vec3> {
    let e = if p.objective.z >= 0.0 {
        Extremum::Max
    } else {
        Extremum::Min
    };
    optima::no_drag_solution(&p.conditions.sun_tnh, e)
}

fn sun_side(n: Vec3, s: &Vec3) -> Vec3 {
    if s.dot(&n) < 0.0 {
        -n
    } else {
        n
    }
}

/// The solution record for the unit normal `n` of `p`.
pub(crate) fn finish(
    p: &AttitudeProblem,
    n: &Vec3,
    kkt: f64,
    iterations: usize,
    fallback: bool,
    converged: bool,
) -> Result<AttitudeSolution> {
    let model = Model::of(p);
    let c = &p.conditions;
    let a = p.plate.acceleration(n, &c.sun_tnh, c.density, c.speed)?;
    let an = model.accel(n);
    let mut viol = (-c.sun_tnh.dot(n)).max(0.0);
    let mut active = false;
    for (row, b) in &p.inequalities {
        let g = row.dot(&an) - b;
        viol = viol.max(-g);
        active |= g <= ACTIVE_TOL;
    }
    let branch = if n.x.abs() <= SEAM_TOL {
        SolutionBranch::NoDrag
    } else if active {
        SolutionBranch::Full
    } else {
        SolutionBranch::SrpDominated
    };
    let status = if fallback {
        SolveStatus::Infeasible
    } else if converged && kkt <= OPTIMALITY_TOL {
        SolveStatus::Optimal
    } else {
        SolveStatus::Stalled
    };
    Ok(AttitudeSolution {
        normal_tnh: *n,
        a_tnh: a,
        objective: p.objective_norm * p.objective.dot(&a),
        status,
        fallback,
        branch,
        kkt_residual: kkt,
        max_violation: viol,
        iterations,
    })
}

/// The better of two local results: feasible first, then the larger objective.
fn better(a: &Local, b: &Local) -> bool {
    ranks_above(
        (a.violation, a.objective),
        (b.violation, b.objective),
        FEASIBILITY_TOL,
    )
}

/// Relative objective difference within which two feasible local results tie: their
/// objectives agree to rounding (one maximum certified from 8 starts spread over 2.6e-12 of
/// the objective), and a result whose KKT conditions are certified ranks above
/// one that is not. Relative, not absolute: a small optimum (1e-6 of the scale) must keep its
/// own digits (an absolute 1e-12 cost one such case 3.6e-8 of its value against the grid).
const OBJECTIVE_TIE: f64 = 1e-12;

/// [`better`], with a result certified (converged, KKT residual ≤ [`OPTIMALITY_TOL`]) above
/// an uncertified one within [`OBJECTIVE_TIE`] of it: the SQP method from a start beside an
/// active constraint can stop 2e-7 from the maximum, 3e-13 of the objective above it by a
/// violation of 4e-19, where other starts certify the maximum itself.
fn preferred(a: &Local, b: &Local) -> bool {
    let certified = |l: &Local| l.converged && l.kkt <= OPTIMALITY_TOL;
    let feasible = a.violation <= FEASIBILITY_TOL && b.violation <= FEASIBILITY_TOL;
    if feasible
        && certified(a) != certified(b)
        && (a.objective - b.objective).abs()
            <= OBJECTIVE_TIE * a.objective.abs().max(b.objective.abs())
    {
        return certified(a);
    }
    better(a, b)
}

/// Whether candidate `a` = (violation, objective) ranks above `b`: a feasible one (violation
/// ≤ `tol`) above an infeasible one, the larger objective among feasible ones, the smaller
/// violation among infeasible ones (the flat plate's and the tensor sail's solvers alike).
pub(crate) fn ranks_above(a: (f64, f64), b: (f64, f64), tol: f64) -> bool {
    match (a.0 <= tol, b.0 <= tol) {
        (true, false) => true,
        (false, true) => false,
        (true, true) => a.1 > b.1,
        (false, false) => a.0 < b.0,
    }
}

/// Runs the SQP method on the front and back branches from every seed of `seeds` (each on
/// the branch of its sign of t̂·N̂ once turned sun-facing), and the seam's global search
/// (the `seam` module); the best result.
pub(crate) fn multistart(
    p: &AttitudeProblem,
    seeds: &[Vec3],
    ws: &mut Workspace,
    iterations: &mut usize,
) -> Result<Option<Local>> {
    let model = Model::of(p);
    let s = p.conditions.sun_tnh;
    // the seam, solved globally as the one-dimensional problem it is
    let mut best: Option<Local> = Some(solve_seam(&model, p));
    let mut starts: Vec<(Branch, Vec3)> = Vec::with_capacity(seeds.len());
    for seed in seeds {
        let n = sun_side(*seed, &s);
        if n.x > 0.0 {
            starts.push((Branch::Front, n));
        } else if n.x < 0.0 {
            starts.push((Branch::Back, n));
        }
    }
    let mut done: Vec<(Branch, Vec3)> = Vec::with_capacity(starts.len());
    for (branch, n) in starts {
        if done
            .iter()
            .any(|(b, m)| *b == branch && (m - n).norm() < 1e-9)
        {
            continue;
        }
        done.push((branch, n));
        let r = solve_branch(&model, p, branch, &n, ws, MAX_LOCAL_ITERATIONS);
        *iterations += r.iterations;
        // a start that climbed onto the seam leaves the seam to the seam search (its point
        // on the seam, unrefined, can beat the search's by what the feasibility tolerance
        // allows where a constraint is flat there)
        if r.stopped_on_seam() {
            continue;
        }
        if best.as_ref().is_none_or(|b| preferred(&r, b)) {
            best = Some(r);
        }
    }
    Ok(best)
}

/// The lattice points most promising for `p`: on each side of t̂·N̂ = 0, the
/// [`SCREENED_STARTS`] sun-facing points of a [`LATTICE_POINTS`] lattice with the best
/// penalty value objective − 10·violation (evaluated, not solved).
pub(crate) fn screened_lattice(p: &AttitudeProblem, out: &mut Vec<Vec3>) {
    screened_lattice_scored(p, out, &mut Screen::default());
}

/// [`screened_lattice`] in the buffers `screen`, which keep the objective's values at the
/// lattice points (for [`beaten_from`]).
fn screened_lattice_scored(p: &AttitudeProblem, out: &mut Vec<Vec3>, screen: &mut Screen) {
    let s = p.conditions.sun_tnh;
    screen.fill(&Model::of(p), &p.objective, &p.inequalities);
    // the SCREENED_STARTS best of each side, best first, ties in lattice order (as a stable
    // sort of all the scores would give them), kept in one pass
    let mut best = [Kept::default(); 2];
    for i in 0..LATTICE_POINTS {
        let (c, score) = (screen.side_c[i], screen.penalty[i]);
        let side = if c > 0.0 {
            0
        } else if c < 0.0 {
            1
        } else {
            continue;
        };
        best[side].offer(score, i);
    }
    for kept in &best {
        out.extend(kept.points().map(|i| sun_side(lattice_points()[i], &s)));
    }
}

/// The [`SCREENED_STARTS`] best lattice points of one side of the seam: their scores, best
/// first in the total order of `f64` (NaN last), and indices, ties in the order offered.
#[derive(Clone, Copy)]
struct Kept {
    score: [f64; SCREENED_STARTS],
    index: [usize; SCREENED_STARTS],
    len: usize,
}

impl Default for Kept {
    fn default() -> Self {
        Kept {
            score: [f64::NEG_INFINITY; SCREENED_STARTS],
            index: [0; SCREENED_STARTS],
            len: 0,
        }
    }
}

impl Kept {
    /// Places point `i` of score `score` after every kept score not below it, if that is
    /// among the first [`SCREENED_STARTS`].
    fn offer(&mut self, score: f64, i: usize) {
        let full = self.len == SCREENED_STARTS;
        let last = self.score[SCREENED_STARTS - 1];
        // most points rank below every kept one: a plain comparison tells (a NaN or a tie of
        // signed zeros goes on to the total order)
        if full && score < last {
            return;
        }
        let kept = &self.score[..self.len];
        let at = kept.partition_point(|k| k.total_cmp(&score).is_ge());
        if at == SCREENED_STARTS {
            return;
        }
        let end = (self.len + 1).min(SCREENED_STARTS);
        // shift the ranks below by one (in place: `copy_within` called memmove for these
        // few elements, a sixth of the screening's instructions)
        for k in (at + 1..end).rev() {
            self.score[k] = self.score[k - 1];
            self.index[k] = self.index[k - 1];
        }
        self.score[at] = score;
        self.index[at] = i;
        self.len = end;
    }

    /// The kept indices, best first.
    fn points(&self) -> impl Iterator<Item = usize> + '_ {
        self.index[..self.len].iter().copied()
    }
}

/// The best feasible attitude for `p` (a cold, global solve): the SQP method on the front and
/// back branches from the analytic candidates (NDS, SRP-only and atmosphere-only optima),
/// `previous` (if any) and the screened lattice ([`SCREENED_STARTS`] per side of t̂·N̂ = 0),
/// and the seam's global search (the `seam` module; a start that climbs onto the seam stops
/// there and leaves it to that search). When no start reaches a feasible point the NDS is
/// returned with [`SolveStatus::Infeasible`].
///
/// # Errors
/// None for a validated problem; [`crate::SailError::InvalidArgument`] naming `previous` if
/// it is zero or not finite.
pub fn solve_attitude(
    p: &AttitudeProblem,
    previous: Option<&Vec3>,
    ws: &mut Workspace,
) -> Result<AttitudeSolution> {
    let mut seeds = Vec::with_capacity(2 * SCREENED_STARTS + 9);
    if let Some(prev) = previous {
        seeds.push(crate::check::unit("previous", prev)?);
    }
    analytic_seeds(p, &mut seeds)?;
    screened_lattice(p, &mut seeds);
    let mut iterations = 0;
    let mut best = multistart(p, &seeds, ws, &mut iterations)?;
    if let Some(b) = best.filter(|b| !b.converged) {
        // the best start stopped short: Newton's method on its KKT conditions certifies it
        // (a stall next to an active constraint), else the SQP method with a longer budget
        if let Some(q) = newton_polish(&Model::of(p), p, b.branch, &b.n, ws.values()) {
            if q.objective >= b.objective - 1e-12 * b.objective.abs().max(1.0) {
                let q = Local {
                    iterations: iterations + q.iterations,
                    ..q
                };
                return conclude(p, Some(q), q.iterations);
            }
        }
        let r = solve_branch(&Model::of(p), p, b.branch, &b.n, ws, POLISH_ITERATIONS);
        iterations += r.iterations;
        // (a polish that climbed onto the seam leaves it to the seam search, as in multistart)
        let kept = !r.stopped_on_seam();
        if kept && (better(&r, &b) || r.objective >= b.objective && r.violation <= FEASIBILITY_TOL)
        {
            best = Some(r);
        }
    }
    conclude(p, best, iterations)
}

/// A warm solve: Newton's method on the KKT conditions from `previous` and from the screened
/// lattice starts, else the SQP method from `previous` on its branch, or, when `previous` is
/// edge-on, the seam's global search (the `seam` module) checked for a rise of the objective off
/// the seam to either side; a cold [`solve_attitude`] when that does not end
/// [`SolveStatus::Optimal`], when the objective rises off the seam, or when a
/// feasible point of the analytic candidates or the [`LATTICE_POINTS`] lattice (evaluated,
/// not solved) beats it — the optimum has jumped to another region. Along a trajectory most
/// warm solves need no subproblem at all (Newton's method alone).
///
/// # Errors
/// As [`solve_attitude`].
pub fn solve_attitude_warm(
    p: &AttitudeProblem,
    previous: &Vec3,
    ws: &mut Workspace,
) -> Result<AttitudeSolution> {
    let prev = crate::check::unit("previous", previous)?;
    let prev = sun_side(prev, &p.conditions.sun_tnh);
    let (sol, iterations) = warm_local(p, &prev, ws)?;
    if let Some(sol) = sol {
        return Ok(sol);
    }
    let mut cold = solve_attitude(p, Some(&prev), ws)?;
    cold.iterations += iterations;
    Ok(cold)
}

/// The local part of a warm solve from the sun-facing unit `prev` (see
/// [`solve_attitude_warm`]): the solution when it is accepted, and the iterations spent.
fn warm_local(
    p: &AttitudeProblem,
    prev: &Vec3,
    ws: &mut Workspace,
) -> Result<(Option<AttitudeSolution>, usize)> {
    let branch = if prev.x.abs() <= SEAM_TOL {
        Branch::Seam
    } else if prev.x > 0.0 {
        Branch::Front
    } else {
        Branch::Back
    };
    let model = Model::of(p);
    let mut r = if branch == Branch::Seam {
        solve_seam(&model, p)
    } else {
        // Newton on the KKT conditions with the active set of `previous` first; the SQP method
        // on Clarabel when that is not a certified maximum, polished by Newton if it stalls
        newton_polish(&model, p, branch, prev, ws.values()).unwrap_or_else(|| {
            let r = solve_branch(&model, p, branch, prev, ws, MAX_LOCAL_ITERATIONS);
            match newton_polish(&model, p, branch, &r.n, ws.values()) {
                Some(q)
                    if !r.converged
                        && q.objective >= r.objective - 1e-12 * r.objective.abs().max(1.0) =>
                {
                    Local {
                        iterations: q.iterations + r.iterations,
                        ..q
                    }
                }
                _ => r,
            }
        })
    };
    // the optimum may have jumped to another local maximum between two calls (along a
    // revolution in 24 rows the second row's optimum lies across the seam, 16 % above the one
    // beside `previous`; in 360 rows one row's lies 1.2 % above): Newton from the screened
    // lattice starts too, the best certified point winning
    let mut seeds = Vec::with_capacity(2 * SCREENED_STARTS);
    let (screen, values) = ws.screen_and_values();
    screened_lattice_scored(p, &mut seeds, screen);
    let objective = &screen.objective;
    let mut iterations = r.iterations;
    // the dead ends met by the starts before, for those after
    let mut earlier = Earlier::default();
    for m in &seeds {
        let b = if m.x > 0.0 {
            Branch::Front
        } else {
            Branch::Back
        };
        // a start heading into the certified maximum in hand is stopped there
        earlier.known = (r.converged && r.branch == b).then_some(r.n);
        if let Some(q) = newton_polish_within(&model, p, b, m, 0.3, &mut earlier, values) {
            iterations += q.iterations;
            if better(&q, &r) {
                r = q;
            }
        }
    }
    // a seam point (searched on the seam) stands only where the objective does not rise off
    // it, which `conclude` checks with the seam's own KKT estimate
    let sol = conclude(p, Some(r), iterations)?;
    let accepted =
        sol.status == SolveStatus::Optimal && !beaten_from(p, &sol.normal_tnh, objective)?;
    Ok((accepted.then_some(sol), iterations))
}

/// A solve along a trajectory (the batched trajectory mode): the local stage of
/// [`solve_attitude_warm`] (Newton's method from `previous` and from the screened lattice
/// starts) when it is accepted; else the SQP method on both sides of
/// the seam t̂·N̂ = 0 from `previous` and its mirror image t̂·N̂ → −t̂·N̂ (each at least 1e-3 off
/// the seam) and from the analytic candidates, and on the seam as in [`solve_attitude`]
/// — the cold solve without its screened lattice starts; that cold solve, seeded with
/// `previous`, when the best does not end [`SolveStatus::Optimal`] or a feasible analytic
/// candidate or lattice point (evaluated) beats it.
///
/// # Errors
/// As [`solve_attitude`].
pub fn solve_attitude_tracking(
    p: &AttitudeProblem,
    previous: &Vec3,
    ws: &mut Workspace,
) -> Result<AttitudeSolution> {
    let prev = crate::check::unit("previous", previous)?;
    let s = p.conditions.sun_tnh;
    let prev = sun_side(prev, &s);
    let (local, mut iterations) = warm_local(p, &prev, ws)?;
    if let Some(sol) = local {
        return Ok(sol);
    }
    let off = prev.x.abs().max(1e-3);
    let mut seeds: Vec<Vec3> = Vec::with_capacity(16);
    for side in [off, -off] {
        let m = Vec3::new(side, prev.y, prev.z);
        seeds.push(m / m.norm());
    }
    analytic_seeds(p, &mut seeds)?;
    let best = multistart(p, &seeds, ws, &mut iterations)?;
    let sol = conclude(p, best, iterations)?;
    if sol.status == SolveStatus::Optimal && !beaten(p, &sol.normal_tnh)? {
        return Ok(sol);
    }
    let mut cold = solve_attitude(p, Some(&prev), ws)?;
    cold.iterations += iterations;
    Ok(cold)
}

/// Whether the objective rises off the seam point `n` to either side (t̂·N̂ ≷ 0) along a
/// direction that keeps every active constraint (slack ≤ [`ACTIVE_TOL`]) to first order: the
/// seam's optimum is then not the problem's. Each side's direction is t̂ projected on the
/// sphere's tangent plane, bent along the active constraints' tangent gradients where it
/// would cross them.
fn leaves_seam(model: &Model, p: &AttitudeProblem, n: &Vec3) -> bool {
    let tang = |g: Vec3| g - g.dot(n) * n;
    let s = p.conditions.sun_tnh;
    [1.0, -1.0].iter().any(|&sg| {
        let mut d = tang(sg * Vec3::x());
        let mut active: Vec<Vec3> = p
            .inequalities
            .iter()
            .filter_map(|(c, b)| {
                let j = model.functional(c, *b, sg, n);
                (j.v.abs() <= ACTIVE_TOL).then(|| tang(j.g))
            })
            .collect();
        if s.dot(n).abs() <= ACTIVE_TOL {
            active.push(tang(s));
        }
        for g in &active {
            let gd = g.dot(&d);
            if gd < 0.0 {
                // slide along this constraint's level set, keeping the move off the seam
                let gg = g.norm_squared();
                if gg > 0.0 {
                    d -= gd / gg * g;
                }
            }
        }
        if d.x * sg <= 1e-9 || active.iter().any(|g| g.dot(&d) < -1e-12) {
            return false;
        }
        let f = model.functional(&p.objective, 0.0, sg, n);
        f.g.dot(&d) > 1e-12 * d.norm()
    })
}

/// Whether a feasible analytic candidate or lattice point has a larger objective than `n`.
fn beaten(p: &AttitudeProblem, n: &Vec3) -> Result<bool> {
    let mut objective = [0.0; LATTICE_POINTS];
    row_values(&Model::of(p), &p.objective, &mut objective);
    beaten_from(p, n, &objective)
}

/// [`beaten`] given the objective's values at the lattice points.
fn beaten_from(p: &AttitudeProblem, n: &Vec3, objective: &[f64; LATTICE_POINTS]) -> Result<bool> {
    let model = Model::of(p);
    let s = p.conditions.sun_tnh;
    let v0 = p.objective.dot(&model.accel(n));
    // the objective first: most points are below it, and their constraints are not needed
    let beats = |m: &Vec3| {
        let a = model.accel(&sun_side(*m, &s));
        p.objective.dot(&a) > v0 + 1e-12 && p.inequalities.iter().all(|(row, b)| row.dot(&a) >= *b)
    };
    // an attitude of no force (edge-on to the flow and to the Sun: one exists for any Sun)
    // gives every rate exactly zero, which the acceleration at it gives only to rounding, of
    // either sign: it beats a negative optimum wherever zero rates are feasible
    if 0.0 > v0 + 1e-12 && p.inequalities.iter().all(|(_, b)| *b <= 0.0) {
        return Ok(true);
    }
    let mut seeds = Vec::with_capacity(12);
    analytic_seeds(p, &mut seeds)?;
    // and the seam itself (t̂·N̂ = 0, no drag): a warm solve that reaches it from one branch
    // finds a point where the objective does not rise off it, not the seam's best, which the
    // cold solve searches for. The NDS: the seeds lie 1e-3 off the seam, where the drag can
    // make both infeasible under da/dt ≥ 0 while the NDS, exactly edge-on, is not (a warm
    // solve kept a seam point of no force at all, a_h = 0, beside an NDS of a_h =
    // 2.2e-5 m/s²); and a ring of SEAM_SAMPLES points along the seam.
    for e in [Extremum::Max, Extremum::Min] {
        seeds.push(optima::no_drag_solution(&s, e)?);
    }
    if seeds.iter().any(beats) {
        return Ok(true);
    }
    // on the seam the drag vanishes and a(N̂) = −k0 u|u| N̂ (u = r̂_s⊙·N̂), the same for ±N̂:
    // the objective from two dot products, the constraints only where it is above
    let on_seam = |m: &Vec3| {
        let u = s.dot(m);
        -model.k0 * u * u.abs() * p.objective.dot(m)
    };
    if seam_ring()
        .iter()
        .any(|m| on_seam(m) > v0 + 1e-12 && beats(m))
    {
        return Ok(true);
    }
    // the lattice: the objective at every point, the constraints where it is above (most
    // often at none: a count without branches tells first)
    let bar = v0 + 1e-12;
    if objective.iter().filter(|&&v| v > bar).count() == 0 {
        return Ok(false);
    }
    Ok(lattice_points()
        .iter()
        .zip(objective)
        .any(|(m, &v)| v > bar && beats(m)))
}

fn conclude(
    p: &AttitudeProblem,
    best: Option<Local>,
    iterations: usize,
) -> Result<AttitudeSolution> {
    match best {
        Some(b) if b.violation <= FEASIBILITY_TOL => {
            let mut n = b.n;
            if n.x.abs() > SEAM_TOL {
                let kkt = kkt_estimate(p, &n, b.branch).min(b.kkt);
                let certified = b.converged || kkt <= OPTIMALITY_TOL;
                return finish(p, &n, kkt, iterations, false, certified);
            }
            // on the seam (reached on it, or from either side): exactly edge-on to the flow,
            // a maximum where it is one along the seam and the objective does not rise off it
            // to either side (a one-sided KKT estimate of the branch it came from says nothing
            // of the other side)
            n.x = 0.0;
            n /= n.norm();
            let mut kkt = kkt_estimate(p, &n, Branch::Seam);
            if b.branch == Branch::Seam {
                kkt = kkt.min(b.kkt);
            }
            let stays = !leaves_seam(&Model::of(p), p, &n);
            let certified =
                stays && (b.converged && b.branch == Branch::Seam || kkt <= OPTIMALITY_TOL);
            finish(p, &n, kkt, iterations, false, certified)
        }
        _ => finish(p, &nds(p)?, f64::INFINITY, iterations, true, false),
    }
}

/// The KKT residual at `n` of the problem on `branch`, with least-squares multipliers of the
/// active constraints (slack ≤ 1e-9, the seam equality on [`Branch::Seam`]); a negative
/// multiplier of an inequality counts in the residual.
pub(crate) fn kkt_estimate(p: &AttitudeProblem, n: &Vec3, branch: Branch) -> f64 {
    let model = Model::of(p);
    let sg = branch.sigma();
    let tang = |g: Vec3| g - g.dot(n) * n;
    let f = tang(model.gradient(&p.objective, sg, n));
    let mut cols: Vec<(Vec3, bool)> = Vec::new();
    let mut viol: f64 = 0.0;
    for (c, b) in &p.inequalities {
        let (v, g) = model.value_and_gradient(c, *b, sg, n);
        viol = viol.max(-v);
        if v.abs() <= 1e-9 {
            cols.push((tang(g), true));
        }
    }
    let u = p.conditions.sun_tnh.dot(n);
    viol = viol.max(-u);
    if u.abs() <= 1e-9 {
        cols.push((tang(p.conditions.sun_tnh), true));
    }
    match branch {
        Branch::Seam => {
            // on the seam the gradient of a_t (and of any rate of a_t alone) is along t̂: the
            // seam equality's column already spans it, and the two collinear columns would
            // share its multiplier by least squares, giving the inequality a sign at random
            let x = tang(Vec3::x());
            let xx = x.norm_squared();
            cols.retain(|(g, _)| xx == 0.0 || (g - g.dot(&x) / xx * x).norm() > 1e-9 * g.norm());
            cols.push((x, false));
        }
        _ if n.x.abs() <= 1e-9 => cols.push((tang(sg * Vec3::x()), true)),
        _ => {}
    }
    let (neg, res) = match cols.as_slice() {
        [] => return f.norm() + viol,
        [(a, ineq)] => {
            let (lam, res) = one_column_least_squares(a, &f);
            (if *ineq && lam < 0.0 { -lam } else { 0.0 }, res)
        }
        _ => {
            let Some((lam, res)) = svd_least_squares(&cols, &f) else {
                return f.norm() + viol;
            };
            let neg: f64 = cols
                .iter()
                .zip(lam.iter())
                .filter(|((_, ineq), l)| *ineq && **l < 0.0)
                .map(|(_, l)| -l)
                .sum();
            (neg, res)
        }
    };
    res + neg + viol
}

/// Singular values at or below this are taken as zero by the multipliers' least squares.
const KKT_SINGULAR: f64 = 1e-14;

/// The least-squares λ of a λ = −f and its residual |a λ + f| for one column `a`: what the
/// SVD route gives (σ = |a|, λ = −a·f/|a|², none where σ ≤ [`KKT_SINGULAR`]) to rounding,
/// in closed form (the seam's and the boundary's case: one active constraint).
fn one_column_least_squares(a: &Vec3, f: &Vec3) -> (f64, f64) {
    let aa = a.norm_squared();
    let lam = if aa.sqrt() > KKT_SINGULAR {
        -a.dot(f) / aa
    } else {
        0.0
    };
    (lam, (a * lam + f).norm())
}

/// The least-squares multipliers of the columns `cols` for −`f` by the SVD (singular values
/// at or below [`KKT_SINGULAR`] dropped) and the residual; `None` if the SVD fails.
fn svd_least_squares(cols: &[(Vec3, bool)], f: &Vec3) -> Option<(nalgebra::DVector<f64>, f64)> {
    let a = nalgebra::DMatrix::from_fn(3, cols.len(), |r, k| cols[k].0[r]);
    let rhs = nalgebra::DVector::from_column_slice(&[-f.x, -f.y, -f.z]);
    let lam = a.clone().svd(true, true).solve(&rhs, KKT_SINGULAR).ok()?;
    let res = (&a * &lam - &rhs).norm();
    Some((lam, res))
}

#[cfg(test)]
mod tests {
    use super::super::problem::Conditions;
    use super::*;
    use crate::leo::{FlatPlate, FreeMolecular};

    /// The screened starts as a stable sort of every score gives them.
    fn screened_by_sorting(p: &AttitudeProblem) -> Vec<Vec3> {
        let model = Model::of(p);
        let s = p.conditions.sun_tnh;
        let mut scored: Vec<(f64, Vec3)> = lattice_points()
            .iter()
            .map(|&n| {
                let n = sun_side(n, &s);
                let a = model.accel(&n);
                let viol = p
                    .inequalities
                    .iter()
                    .fold(0.0_f64, |v, (row, b)| v.max(b - row.dot(&a)));
                (p.objective.dot(&a) - 10.0 * viol, n)
            })
            .collect();
        scored.sort_by(|a, b| b.0.total_cmp(&a.0));
        let mut out = Vec::new();
        for side in [1.0, -1.0] {
            out.extend(
                scored
                    .iter()
                    .filter(|(_, n)| side * n.x > 0.0)
                    .take(SCREENED_STARTS)
                    .map(|(_, n)| *n),
            );
        }
        out
    }

    #[test]
    fn the_atmosphere_only_seeds_are_both_extrema_of_the_optimum() {
        for gas in [
            FreeMolecular::default(),
            FreeMolecular::new(0.3, 0.9, 0.2).unwrap(),
            FreeMolecular::new(1.0, 0.0, 0.0).unwrap(),
        ] {
            let plate = FlatPlate::new(2e-4, 25.8, gas).unwrap();
            let cond = Conditions {
                sun_tnh: Vec3::new(0.3, -0.5, 0.8).normalize(),
                density: 1e-13,
                speed: 7.5e3,
            };
            let p = AttitudeProblem::inclination(&plate, &cond, 7.07e6, 0.6, "none").unwrap();
            let mut seeds = Vec::new();
            analytic_seeds(&p, &mut seeds).unwrap();
            let mut want = Vec::new();
            for e in [Extremum::Max, Extremum::Min] {
                if let Ok((a, b)) = optima::aero_only_optimum(&gas, e) {
                    want.push(unit_from_angles(a, b).unwrap());
                    want.push(unit_from_angles(a + std::f64::consts::PI, -b).unwrap());
                }
            }
            // after each extremum's NDS pair and SRP-only optimum
            let got: Vec<Vec3> = seeds
                .chunks(seeds.len() / 2)
                .flat_map(|c| c[3..].to_vec())
                .collect();
            assert_eq!(got, want, "{gas:?}");
        }
    }

    #[test]
    fn the_screened_starts_are_those_of_a_sort() {
        let plate = FlatPlate::new(2e-4, 25.8, FreeMolecular::default()).unwrap();
        for k in 0..60 {
            let x = k as f64;
            let sun =
                Vec3::new((1.3 * x).sin(), (0.7 * x).cos(), (0.4 * x + 0.3).sin()).normalize();
            let cond = Conditions {
                sun_tnh: sun,
                density: 1e-14 * (1.0 + (k % 7) as f64 * 100.0),
                speed: 7.5e3,
            };
            let constraint = ["sma_nondecreasing", "perigee_nondecreasing", "none"][k % 3];
            let ct = if k % 2 == 0 { 0.6 } else { -0.4 };
            let p = AttitudeProblem::inclination(&plate, &cond, 7.07e6, ct, constraint).unwrap();
            let mut got = Vec::new();
            screened_lattice(&p, &mut got);
            assert_eq!(got, screened_by_sorting(&p), "case {k}");
            assert_eq!(got.len(), 2 * SCREENED_STARTS);
        }
    }

    /// The kept points are the first SCREENED_STARTS of a stable sort of the scores in the
    /// total order of f64, best first, on scores made of ties, signed zeros, infinities and
    /// NaNs.
    #[test]
    fn kept_starts_are_the_first_of_a_stable_sort() {
        let mut rng = crate::math::test_rng::Lcg::new(11);
        let values = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            -f64::NAN,
            1e-300,
        ];
        for round in 0..3000 {
            let n = 1 + (rng.uniform() * 40.0) as usize;
            let scores: Vec<f64> = (0..n)
                .map(|_| {
                    if round % 2 == 0 {
                        values[(rng.uniform() * values.len() as f64) as usize]
                    } else {
                        (rng.uniform() * 8.0).floor() - 4.0
                    }
                })
                .collect();
            let mut kept = Kept::default();
            for (i, &v) in scores.iter().enumerate() {
                kept.offer(v, i);
            }
            let mut order: Vec<usize> = (0..n).collect();
            order.sort_by(|&a, &b| scores[b].total_cmp(&scores[a]));
            order.truncate(SCREENED_STARTS);
            assert_eq!(kept.points().collect::<Vec<_>>(), order, "{scores:?}");
        }
    }

    /// The closed form of one column gives the SVD route's multiplier and residual to
    /// rounding, and drops a column the SVD would drop (|a| ≤ KKT_SINGULAR).
    #[test]
    fn one_column_least_squares_is_the_svd_s() {
        let mut rng = crate::math::test_rng::Lcg::new(17);
        let mut rnd = || 2.0 * rng.uniform() - 1.0;
        let mut worst = (0.0f64, 0.0f64);
        for k in 0..20_000 {
            let scale = [1.0, 1e-3, 1e-10, 2e-14, 5e-15][k % 5];
            let a = Vec3::new(rnd(), rnd(), rnd()) * scale;
            let f = Vec3::new(rnd(), rnd(), rnd()) * [1.0, 1e-9][k % 2];
            let (lam, res) = one_column_least_squares(&a, &f);
            let (want, want_res) = svd_least_squares(&[(a, true)], &f).unwrap();
            if a.norm() <= KKT_SINGULAR {
                assert_eq!(lam, 0.0, "case {k}");
            }
            // (λ's scale is |f|/|a|: a·f can cancel, to rounding of that size)
            let dl = (lam - want[0]).abs() * a.norm() / f.norm();
            let dr = (res - want_res).abs() / f.norm();
            worst = (worst.0.max(dl), worst.1.max(dr));
            assert!(
                dl <= 1e-14 && dr <= 1e-14,
                "case {k}: {lam} vs {}, {res} vs {want_res}",
                want[0]
            );
        }
        eprintln!(
            "worst relative differences: multiplier {:e}, residual {:e}",
            worst.0, worst.1
        );
    }
}
