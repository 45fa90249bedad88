//! Newton's method on the KKT conditions of one smooth branch with a guessed active set: the
//! first try of a warm solve, and the polish of a stalled SQP solve.
//!
//! Next to a previous optimum the active set rarely changes, and with it known the problem
//! on the sphere is a smooth system of at most two equations in the two tangent coordinates:
//! - no active constraint: the Riemannian Newton step H s = −∇f;
//! - one, c = 0: the Newton step of the Lagrangian, [H_L ∇c; ∇cᵀ 0] (s, λ) = (−∇f, −c) with
//!   H_L = H_f + λ H_c;
//! - two: the vertex, [∇c₁ᵀ; ∇c₂ᵀ] s = −(c₁, c₂).
//!
//! (gradients and Hessians of f ∘ retraction, [`super::model::pull_back`]). The point it
//! converges to is accepted only as a certified local maximum: every constraint holds to
//! [`FEASIBILITY_TOL`], every multiplier of ∇f + Σ λᵢ∇cᵢ = 0 is ≥ 0, and the Hessian of the
//! Lagrangian is negative definite on the tangent directions the active constraints leave
//! free. A negative multiplier drops its constraint and a violated one joins the set (violated
//! where the steps converged, or where they gave up: a start whose maximum lies on a
//! constraint overshoots across it), for a few rounds. An unconstrained stationary point that
//! is no maximum is left once to both sides along its direction of largest curvature, with
//! steps of the Hessian shifted negative definite. Otherwise the caller goes on with the SQP
//! method on Clarabel. Where one solve polishes from several starts in turn, what the earlier
//! ones found ([`Earlier`]: the certified maximum in hand, and the points where a constraint
//! left the set) stops the steps of the later ones that head there.

use super::model::{retract, tangent_basis, Model, TangentJet};
use super::problem::AttitudeProblem;
use super::solve::FEASIBILITY_TOL;
use super::sqp::{constraint_tangent_jet, constraint_values, Branch, Local};
use crate::Vec3;

/// Slack (normalised units) below which a constraint at the start joins the active set.
const START_ACTIVE: f64 = 1e-6;
/// Newton iterations per active set.
const MAX_NEWTON: usize = 12;
/// Rounds of the active set.
const MAX_ROUNDS: usize = 4;
/// The largest tangent step (rad): a warm start farther away is left to the SQP method.
const MAX_STEP: f64 = 0.05;

/// The certified local maximum of `p` on `branch` (front or back) reached from `start` by
/// the method of the module docs, or `None`; `values` is a buffer for the constraints' values
/// (the workspace's: a polish does not allocate).
pub(crate) fn newton_polish(
    model: &Model,
    p: &AttitudeProblem,
    branch: Branch,
    start: &Vec3,
    values: &mut Vec<f64>,
) -> Option<Local> {
    newton_polish_within(
        model,
        p,
        branch,
        start,
        MAX_STEP,
        &mut Earlier::default(),
        values,
    )
}

/// Distance (rad) from a saddle at which the ascents after it start.
const SADDLE_EXIT: f64 = 1e-2;

/// Distance (rad) from a known maximum within which Newton's method from another start
/// stops ([`newton_polish_within`]): it would converge to that maximum.
pub(crate) const KNOWN_RADIUS: f64 = 1e-3;

/// Distance (rad) from a known maximum within which an iterate that a Newton step brought
/// to [`KNOWN_CONTRACTION`] of the step's length from it stops too
/// ([`newton_polish_within`]). Starts a lattice cell (about 0.1 rad) from the maximum land
/// there 1.8e-3 to 7.6e-3 from it after one step (the warm solve of the benchmark): the
/// error fell by a factor 21 to 54 in that step, as it falls only where Newton's method
/// converges quadratically, to the point it is heading for.
const KNOWN_BASIN: f64 = 2e-2;

/// The fraction of the last step's length within which an iterate must lie from the known
/// maximum to stop inside [`KNOWN_BASIN`].
const KNOWN_CONTRACTION: f64 = 0.1;

/// What the earlier starts of one solve found, which stops a later start's steps early:
/// - `known`, a certified maximum: a start whose steps head there would only return to it
///   (the steps stop, the start gives nothing new);
/// - dead ends, where the rounds converged with a set of active constraints whose smallest
///   multiplier was negative (that constraint then left the set): a later start whose steps
///   with the same set head there drops that constraint at once, as it would after
///   converging there. Two front lattice starts of the benchmark's warm solve converge to one
///   such point on the seam in five steps each.
///
/// "Heading there": within [`KNOWN_RADIUS`], or within [`KNOWN_BASIN`] and
/// [`KNOWN_CONTRACTION`] of the step that came.
#[derive(Debug, Default, Clone)]
pub(crate) struct Earlier {
    /// A certified maximum found before (on the branch of the start).
    pub known: Option<Vec3>,
    ends: [DeadEnd; DEAD_ENDS],
    len: usize,
}

/// Dead ends remembered per solve.
const DEAD_ENDS: usize = 4;

#[derive(Debug, Default, Clone, Copy)]
struct DeadEnd {
    n: Vec3,
    branch: Option<Branch>,
    active: Active,
    /// The constraint that left the set there.
    dropped: usize,
}

impl Earlier {
    fn remember(&mut self, n: Vec3, branch: Branch, active: Active, dropped: usize) {
        if self.len < DEAD_ENDS {
            self.ends[self.len] = DeadEnd {
                n,
                branch: Some(branch),
                active,
                dropped,
            };
            self.len += 1;
        }
    }

    /// The constraint to drop when the steps on `branch` with the set `active` reached `n`
    /// with a step of length `len`, heading for a dead end.
    fn ahead(&self, n: &Vec3, len: f64, branch: Branch, active: &[usize]) -> Option<usize> {
        self.ends[..self.len]
            .iter()
            .find(|e| {
                e.branch == Some(branch)
                    && e.active.as_slice() == active
                    && heading_for(n, &e.n, len)
            })
            .map(|e| e.dropped)
    }
}

/// Whether an iterate `n` that a step of length `len` brought there is heading for the point
/// `k` it is near ([`KNOWN_RADIUS`], [`KNOWN_BASIN`] and [`KNOWN_CONTRACTION`]).
fn heading_for(n: &Vec3, k: &Vec3, len: f64) -> bool {
    let d = (n - k).norm();
    d < KNOWN_RADIUS || (d < KNOWN_BASIN && d < KNOWN_CONTRACTION * len)
}

/// [`newton_polish`] with steps of at most `max_step` (rad); `None` too as soon as the steps
/// head for `earlier.known` (a certified maximum found before: Newton's method, quadratically
/// convergent there, would only return to it); the dead ends met are remembered in `earlier`
/// and the constraints of those it heads for dropped at once ([`Earlier`]).
pub(crate) fn newton_polish_within(
    model: &Model,
    p: &AttitudeProblem,
    branch: Branch,
    start: &Vec3,
    max_step: f64,
    earlier: &mut Earlier,
    values: &mut Vec<f64>,
) -> Option<Local> {
    if branch == Branch::Seam {
        return None;
    }
    let steps = Steps {
        max_step,
        ascend: false,
    };
    match rounds(model, p, branch, start, steps, earlier, values) {
        Rounds::Maximum(l) => Some(l),
        Rounds::Failed => None,
        Rounds::Saddle(exits, iterations) => {
            // an unconstrained stationary point that is no maximum (Newton's method finds
            // saddles as readily, as from a lattice start between a maximum on the seam and
            // one on a rate constraint): leave it to both sides along its direction of largest
            // curvature, with steps that ascend; the better maximum reached
            let ascent = Steps {
                ascend: true,
                ..steps
            };
            let mut best: Option<Local> = None;
            for exit in &exits {
                if let Rounds::Maximum(l) = rounds(model, p, branch, exit, ascent, earlier, values)
                {
                    if best.as_ref().is_none_or(|b| l.objective > b.objective) {
                        best = Some(l);
                    }
                }
            }
            best.map(|l| Local {
                iterations: l.iterations + iterations,
                ..l
            })
        }
    }
}

/// How the rounds of [`rounds`] ended.
enum Rounds {
    /// A certified local maximum.
    Maximum(Local),
    /// An unconstrained stationary point that is no maximum: the points [`SADDLE_EXIT`] from
    /// it to either side along the Hessian's eigenvector of the largest eigenvalue, and the
    /// iterations spent.
    Saddle([Vec3; 2], usize),
    /// Anything else.
    Failed,
}

/// How [`newton`] steps: at most `max_step` (rad) long, with the steps of [`ascent_step`]
/// when `ascend` (after a saddle).
#[derive(Clone, Copy)]
struct Steps {
    max_step: f64,
    ascend: bool,
}

/// The rounds of the active set of [`newton_polish_within`] from `start`.
fn rounds(
    model: &Model,
    p: &AttitudeProblem,
    branch: Branch,
    start: &Vec3,
    steps: Steps,
    earlier: &mut Earlier,
    values: &mut Vec<f64>,
) -> Rounds {
    let sg = branch.sigma();
    // the constraints' values decide the active set; the jets of the active ones are
    // evaluated where the steps converge
    constraint_values(model, p, branch, start, values);
    // at most two active constraints are solved for: the set is kept in place
    let mut active = Active::default();
    for i in (0..values.len()).filter(|&i| values[i] <= START_ACTIVE) {
        if !active.push(i) {
            return Rounds::Failed;
        }
    }
    let mut iterations = 0;
    // the constraints dropped for a negative multiplier (bit i for constraint i)
    let mut dropped = 0_u64;
    for _ in 0..MAX_ROUNDS {
        let step = newton(model, p, branch, start, active.as_slice(), steps, earlier);
        let (n, its, converged) = match step {
            Step::Converged(n, its) => (n, its, true),
            Step::GaveUp(n, its) => (n, its, false),
            Step::Known => return Rounds::Failed,
            Step::DeadEnd(i, its) => {
                iterations += its;
                if let Some(k) = active.as_slice().iter().position(|&a| a == i) {
                    if i < 64 {
                        dropped |= 1 << i;
                    }
                    active.remove(k);
                }
                continue;
            }
        };
        iterations += its;
        if !converged && its == 0 {
            // the first step failed: nothing moved, nothing new is known of the constraints
            return Rounds::Failed;
        }
        constraint_values(model, p, branch, &n, values);
        // a violated constraint joins the set: at the converged point, or where the steps gave
        // up after moving (a start whose maximum lies on a constraint overshoots across it
        // without that constraint, to where the unconstrained model is no guide) unless it
        // was dropped before (it would only be dropped again)
        let joins = |i: usize| converged || i >= 64 || dropped & (1 << i) == 0;
        if let Some(worst) = (0..values.len())
            .filter(|i| !active.as_slice().contains(i))
            .filter(|&i| values[i] < -FEASIBILITY_TOL && joins(i))
            .min_by(|&a, &b| values[a].total_cmp(&values[b]))
        {
            if !active.push(worst) {
                return Rounds::Failed;
            }
            continue;
        }
        if !converged {
            return Rounds::Failed;
        }
        let b = tangent_basis(&n);
        let f = model.tangent_functional(&p.objective, 0.0, sg, &n, &b);
        let (gf, hf) = (f.g, f.h);
        // at most two active (checked above): their tangent jets and multipliers in place
        let mut pulled = [([0.0; 2], [[0.0; 2]; 2]); 2];
        for (c, &i) in pulled.iter_mut().zip(active.as_slice()) {
            let j = constraint_tangent_jet(model, p, branch, i, &n, &b);
            *c = (j.g, j.h);
        }
        let cols = &pulled[..active.len()];
        let Some((multiplier, residual)) = multipliers(&gf, cols) else {
            return Rounds::Failed;
        };
        let lambda = &multiplier[..active.len()];
        if let Some(k) = (0..lambda.len()).min_by(|&a, &c| lambda[a].total_cmp(&lambda[c])) {
            if lambda[k] < 0.0 {
                let i = active.as_slice()[k];
                if i < 64 {
                    dropped |= 1 << i;
                }
                earlier.remember(n, branch, active, i);
                active.remove(k);
                continue;
            }
        }
        let mut hl = hf;
        for ((_, h), l) in cols.iter().zip(lambda) {
            for r in 0..2 {
                for c in 0..2 {
                    hl[r][c] += l * h[r][c];
                }
            }
        }
        if !negative_on_free_directions(&hl, cols) {
            return if cols.is_empty() && !steps.ascend {
                Rounds::Saddle(saddle_exits(&n, &b, &hl), iterations)
            } else {
                Rounds::Failed
            };
        }
        let violation = values.iter().fold(0.0_f64, |v, x| v.max(-x));
        return Rounds::Maximum(Local {
            branch,
            n,
            objective: f.v,
            violation,
            kkt: residual,
            iterations,
            converged: true,
        });
    }
    Rounds::Failed
}

/// The active set of [`newton_polish_within`]: at most two constraints.
#[derive(Debug, Default, Clone, Copy)]
struct Active {
    index: [usize; 2],
    len: usize,
}

impl Active {
    /// Adds `i`; false when the set already holds two (the polish then gives up).
    fn push(&mut self, i: usize) -> bool {
        if self.len == 2 {
            return false;
        }
        self.index[self.len] = i;
        self.len += 1;
        true
    }

    fn remove(&mut self, k: usize) {
        if k < self.len {
            self.index.copy_within(k + 1..self.len, k);
            self.len -= 1;
        }
    }

    fn len(&self) -> usize {
        self.len
    }

    fn as_slice(&self) -> &[usize] {
        &self.index[..self.len]
    }
}

/// How the steps of [`newton`] ended, with the point reached and the steps taken.
enum Step {
    /// A step of length ≤ 1e-14.
    Converged(Vec3, usize),
    /// No convergence within [`MAX_NEWTON`] steps, a singular system, or a step longer than
    /// allowed: the last point reached.
    GaveUp(Vec3, usize),
    /// An iterate came near the known maximum.
    Known,
    /// An iterate headed for a dead end, where constraint `.0` leaves the set, after `.1`
    /// steps.
    DeadEnd(usize, usize),
}

/// Newton's method on the system of the active set `active` from `start`, stepping as
/// `steps` says (with no constraint active and `steps.ascend`, the steps of [`ascent_step`]),
/// stopped where they head for what `earlier` holds.
fn newton(
    model: &Model,
    p: &AttitudeProblem,
    branch: Branch,
    start: &Vec3,
    active: &[usize],
    steps: Steps,
    earlier: &Earlier,
) -> Step {
    let Steps { max_step, ascend } = steps;
    let sg = branch.sigma();
    let mut n = *start;
    let mut lambda = 0.0;
    for it in 1..=MAX_NEWTON {
        // the active constraints' jets only (the others do not enter the step), all pulled
        // back to the tangent plane
        let b = tangent_basis(&n);
        let jet = |i: usize| constraint_tangent_jet(model, p, branch, i, &n, &b);
        let TangentJet { g, h, .. } = model.tangent_functional(&p.objective, 0.0, sg, &n, &b);
        let step = match *active {
            [] if ascend => ascent_step(h, g, max_step),
            [] => solve2(h, [-g[0], -g[1]]),
            [i] => {
                let ji = jet(i);
                let (gc, hc) = (ji.g, ji.h);
                if it == 1 {
                    let gg = gc[0] * gc[0] + gc[1] * gc[1];
                    lambda = if gg > 0.0 {
                        -(g[0] * gc[0] + g[1] * gc[1]) / gg
                    } else {
                        0.0
                    };
                }
                let hl = [
                    [h[0][0] + lambda * hc[0][0], h[0][1] + lambda * hc[0][1]],
                    [h[1][0] + lambda * hc[1][0], h[1][1] + lambda * hc[1][1]],
                ];
                let m = [
                    [hl[0][0], hl[0][1], gc[0]],
                    [hl[1][0], hl[1][1], gc[1]],
                    [gc[0], gc[1], 0.0],
                ];
                // ∇f + λ∇c + H_L s + ∇c Δλ = 0 and c + ∇c·s = 0, in the unknowns (s, λ_new)
                solve3(m, [-g[0], -g[1], -ji.v]).map(|x| {
                    lambda = x[2];
                    [x[0], x[1]]
                })
            }
            [i, j] => {
                let (ji, jj) = (jet(i), jet(j));
                solve2([ji.g, jj.g], [-ji.v, -jj.v])
            }
            _ => None,
        };
        let Some(step) = step else {
            return Step::GaveUp(n, it - 1);
        };
        let len = (step[0] * step[0] + step[1] * step[1]).sqrt();
        if !len.is_finite() || len > max_step {
            return Step::GaveUp(n, it - 1);
        }
        n = retract(&n, &b, &step);
        if len <= 1e-14 {
            return Step::Converged(n, it);
        }
        if earlier.known.is_some_and(|k| heading_for(&n, &k, len)) {
            return Step::Known;
        }
        if let Some(i) = earlier.ahead(&n, len, branch, active) {
            return Step::DeadEnd(i, it);
        }
    }
    Step::GaveUp(n, MAX_NEWTON)
}

/// The points [`SADDLE_EXIT`] from the saddle `n` (Hessian `hl` in the tangent basis `b`)
/// to either side along the eigenvector of the Hessian's largest eigenvalue.
fn saddle_exits(n: &Vec3, b: &(Vec3, Vec3), hl: &[[f64; 2]; 2]) -> [Vec3; 2] {
    let (sin, cos) = largest_curvature(hl).1.sin_cos();
    [1.0, -1.0].map(|k| retract(n, b, &[k * SADDLE_EXIT * cos, k * SADDLE_EXIT * sin]))
}

/// The larger eigenvalue of the symmetric 2 × 2 matrix `h` = [[a, c], [c, d]] and the angle
/// of its eigenvector, ½ atan2(2c, a − d).
fn largest_curvature(h: &[[f64; 2]; 2]) -> (f64, f64) {
    let mean = 0.5 * (h[0][0] + h[1][1]);
    let half = 0.5 * (h[0][0] - h[1][1]);
    let off = 0.5 * (h[0][1] + h[1][0]);
    (mean + half.hypot(off), 0.5 * off.atan2(half))
}

/// The unconstrained step of the ascent after a saddle from a point of gradient `g` and
/// Hessian `h` (tangent coordinates): Newton's, H s = −g, where H is negative definite;
/// elsewhere (where Newton's step heads for a saddle or a minimum) the step of the shifted
/// Hessian H − μI, μ = λ_max(H) + |g|, an ascent step of length at most one; cut to
/// `max_step` (far from the maximum Newton's step may be long).
fn ascent_step(h: [[f64; 2]; 2], g: [f64; 2], max_step: f64) -> Option<[f64; 2]> {
    let largest = largest_curvature(&h).0;
    let s = if largest < 0.0 {
        solve2(h, [-g[0], -g[1]])?
    } else {
        let mu = largest + g[0].hypot(g[1]);
        solve2(
            [[h[0][0] - mu, h[0][1]], [h[1][0], h[1][1] - mu]],
            [-g[0], -g[1]],
        )?
    };
    let len = s[0].hypot(s[1]);
    Some(if len > max_step {
        [s[0] * max_step / len, s[1] * max_step / len]
    } else {
        s
    })
}

/// Least-squares multipliers of ∇f + Σ λᵢ∇cᵢ = 0 (tangent coordinates; the first
/// `cols.len()` entries, at most two) and the residual.
fn multipliers(gf: &[f64; 2], cols: &[([f64; 2], [[f64; 2]; 2])]) -> Option<([f64; 2], f64)> {
    let lambda = match cols {
        [] => [0.0; 2],
        [(c, _)] => {
            let cc = c[0] * c[0] + c[1] * c[1];
            if cc == 0.0 {
                return None;
            }
            [-(gf[0] * c[0] + gf[1] * c[1]) / cc, 0.0]
        }
        [(a, _), (b, _)] => solve2([[a[0], b[0]], [a[1], b[1]]], [-gf[0], -gf[1]])?,
        _ => return None,
    };
    let mut r = *gf;
    for ((c, _), l) in cols.iter().zip(&lambda) {
        r[0] += l * c[0];
        r[1] += l * c[1];
    }
    // tangent-plane components of order one or less: no overflow in the squares
    Some((lambda, (r[0] * r[0] + r[1] * r[1]).sqrt()))
}

/// Whether the 2 × 2 Hessian of the Lagrangian is negative definite on the tangent
/// directions orthogonal to every active gradient (all of the plane with none active, the
/// line along the constraint with one, nothing to check at a vertex of two).
fn negative_on_free_directions(hl: &[[f64; 2]; 2], cols: &[([f64; 2], [[f64; 2]; 2])]) -> bool {
    match cols {
        [] => hl[0][0] < 0.0 && hl[0][0] * hl[1][1] - hl[0][1] * hl[1][0] > 0.0,
        [(c, _)] => {
            let d = [-c[1], c[0]];
            let q = d[0] * (hl[0][0] * d[0] + hl[0][1] * d[1])
                + d[1] * (hl[1][0] * d[0] + hl[1][1] * d[1]);
            q < 0.0
        }
        _ => true,
    }
}

/// The solution of the 2 × 2 system m x = r (None if singular to rounding).
fn solve2(m: [[f64; 2]; 2], r: [f64; 2]) -> Option<[f64; 2]> {
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let scale = m.iter().flatten().fold(0.0_f64, |a, x| a.max(x.abs()));
    if det.abs() <= 1e-14 * scale * scale || !det.is_finite() {
        return None;
    }
    Some([
        (r[0] * m[1][1] - m[0][1] * r[1]) / det,
        (m[0][0] * r[1] - m[1][0] * r[0]) / det,
    ])
}

/// The solution of the 3 × 3 system m x = r by Cramer's rule (None if singular to rounding).
fn solve3(m: [[f64; 3]; 3], r: [f64; 3]) -> Option<[f64; 3]> {
    let det3 = |a: &[[f64; 3]; 3]| {
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
            - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
            + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
    };
    let det = det3(&m);
    let scale = m.iter().flatten().fold(0.0_f64, |a, x| a.max(x.abs()));
    if det.abs() <= 1e-14 * scale.powi(3) || !det.is_finite() {
        return None;
    }
    let mut x = [0.0; 3];
    for (k, xk) in x.iter_mut().enumerate() {
        let mut a = m;
        for (row, rv) in a.iter_mut().zip(&r) {
            row[k] = *rv;
        }
        *xk = det3(&a) / det;
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::super::sqp::{constraint_jet, constraints};
    use super::*;
    use crate::guidance::attitude::problem::Conditions;
    use crate::guidance::attitude::solve::{solve_attitude, AttitudeSolution, SolveStatus};
    use crate::guidance::attitude::sqp::Workspace;
    use crate::leo::{FlatPlate, FreeMolecular};

    #[test]
    fn small_systems_solve_and_singular_ones_are_refused() {
        let x = solve3(
            [[2.0, 1.0, 0.0], [1.0, 3.0, 1.0], [0.0, 1.0, 4.0]],
            [3.0, 5.0, 5.0],
        );
        let x = x.unwrap();
        for (got, want) in x.iter().zip([1.0, 1.0, 1.0]) {
            assert!((got - want).abs() < 1e-14, "{x:?}");
        }
        assert!(solve3(
            [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 1.0, 1.0]],
            [1.0; 3]
        )
        .is_none());
        assert_eq!(
            solve2([[2.0, 0.0], [0.0, 4.0]], [2.0, 2.0]),
            Some([1.0, 0.5])
        );
        assert!(solve2([[1.0, 2.0], [2.0, 4.0]], [1.0, 1.0]).is_none());
    }

    #[test]
    fn one_constraint_jet_and_the_values_are_those_entries_of_the_list() {
        let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default()).unwrap();
        let cond = Conditions {
            sun_tnh: Vec3::new(-0.5, 0.7, -0.3).normalize(),
            density: 1e-13,
            speed: 7500.0,
        };
        let n = Vec3::new(-0.2, 0.6, 0.7).normalize();
        for set in ["sma_nondecreasing", "perigee_nondecreasing"] {
            let p = AttitudeProblem::inclination(&plate, &cond, 7.078e6, 0.7, set).unwrap();
            let m = Model::of(&p);
            for branch in [Branch::Front, Branch::Back] {
                let mut all = Vec::new();
                constraints(&m, &p, branch, &n, &mut all);
                assert_eq!(all.len(), p.inequalities.len() + 2);
                let mut values = Vec::new();
                constraint_values(&m, &p, branch, &n, &mut values);
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                let want: Vec<f64> = all.iter().map(|j| j.v).collect();
                assert_eq!(bits(&values), bits(&want), "{set} {branch:?}");
                let b = tangent_basis(&n);
                for (i, j) in all.iter().enumerate() {
                    assert_eq!(
                        constraint_jet(&m, &p, branch, i, &n),
                        *j,
                        "{set} {branch:?} {i}"
                    );
                    // and pulled back to the tangent plane: the same value, the same
                    // gradient and Hessian to rounding
                    let t = constraint_tangent_jet(&m, &p, branch, i, &n, &b);
                    let want = TangentJet::of(j, &n, &b);
                    assert_eq!(t.v.to_bits(), want.v.to_bits(), "{set} {branch:?} {i}");
                    let d = (0..2)
                        .map(|r| {
                            (t.g[r] - want.g[r])
                                .abs()
                                .max((t.h[r][0] - want.h[r][0]).abs())
                                .max((t.h[r][1] - want.h[r][1]).abs())
                        })
                        .fold(0.0f64, f64::max);
                    assert!(d <= 1e-15, "{set} {branch:?} {i}: {d:e}");
                }
            }
        }
    }

    /// The paper's sail at eight Sun directions around the orbit, below its plane, under
    /// each constraint set in turn: each problem with its cold global solve.
    fn solved_around_the_orbit() -> Vec<(f64, AttitudeProblem, AttitudeSolution)> {
        let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default()).unwrap();
        let mut ws = Workspace::new();
        [0.3_f64, 1.1, 2.0, 2.9, 3.6, 4.4, 5.2, 6.0]
            .iter()
            .enumerate()
            .map(|(k, &alpha)| {
                let (sa, ca) = alpha.sin_cos();
                let cond = Conditions {
                    sun_tnh: Vec3::new(ca * 0.9, sa * 0.9, -0.4358898943540674),
                    density: 1e-13,
                    speed: 7500.0,
                };
                let set = ["sma_nondecreasing", "perigee_nondecreasing"][k % 2];
                let p = AttitudeProblem::inclination(&plate, &cond, 7.078e6, 0.7, set).unwrap();
                let sol = solve_attitude(&p, None, &mut ws).unwrap();
                (alpha, p, sol)
            })
            .collect()
    }

    #[test]
    fn a_start_a_lattice_cell_away_stops_at_the_known_maximum_and_only_there() {
        let values = &mut Vec::new();
        let mut checked = 0;
        for (alpha, p, sol) in solved_around_the_orbit() {
            let n = sol.normal_tnh;
            if sol.status != SolveStatus::Optimal || n.x.abs() < 0.2 {
                continue; // the seam is not Newton's, nor a start across it
            }
            let branch = if n.x > 0.0 {
                Branch::Front
            } else {
                Branch::Back
            };
            let m = Model::of(&p);
            let b = tangent_basis(&n);
            for dir in [[0.07, 0.07], [-0.09, 0.03], [0.02, -0.1]] {
                let start = retract(&n, &b, &dir);
                // only where Newton's method from there, told of nothing, reaches this maximum
                let Some(r) = newton_polish_within(
                    &m,
                    &p,
                    branch,
                    &start,
                    0.3,
                    &mut Earlier::default(),
                    values,
                ) else {
                    continue;
                };
                if (r.n - n).norm() > 1e-7 {
                    continue;
                }
                let known = &mut Earlier {
                    known: Some(n),
                    ..Earlier::default()
                };
                assert!(newton_polish_within(&m, &p, branch, &start, 0.3, known, values).is_none());
                // a point just outside the basin radius does not stop it, however close to
                // it the steps come
                let decoy = retract(&n, &b, &[1.3 * KNOWN_BASIN, 0.0]);
                assert!(((decoy - n).norm() - 1.3 * KNOWN_BASIN).abs() < 1e-4);
                let got = newton_polish_within(
                    &m,
                    &p,
                    branch,
                    &start,
                    0.3,
                    &mut Earlier {
                        known: Some(decoy),
                        ..Earlier::default()
                    },
                    values,
                );
                assert_eq!(got, Some(r), "{alpha} {dir:?}");
                checked += 1;
            }
        }
        assert!(checked >= 6, "only {checked} starts");
    }

    #[test]
    fn from_a_perturbed_optimum_newton_returns_to_it() {
        let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default()).unwrap();
        let mut checked = 0;
        for (alpha, p, sol) in solved_around_the_orbit() {
            if sol.status != SolveStatus::Optimal || sol.normal_tnh.x.abs() < 1e-6 {
                continue; // the seam is not Newton's
            }
            let branch = if sol.normal_tnh.x > 0.0 {
                Branch::Front
            } else {
                Branch::Back
            };
            let start = (sol.normal_tnh + Vec3::new(0.0, 1e-4, -1e-4)).normalize();
            let values = &mut Vec::new();
            let r = newton_polish(&Model::of(&p), &p, branch, &start, values).expect("certified");
            // told of that maximum, it stops on reaching it; told of another point, it does not
            let m = Model::of(&p);
            let told = |k: Vec3| Earlier {
                known: Some(k),
                ..Earlier::default()
            };
            let near = &mut told(sol.normal_tnh);
            assert!(newton_polish_within(&m, &p, branch, &start, MAX_STEP, near, values).is_none());
            let far = &mut told(-sol.normal_tnh);
            let again = newton_polish_within(&m, &p, branch, &start, MAX_STEP, far, values);
            assert_eq!(again, Some(r));
            // the same maximum: the cold solve's point is certified to a KKT residual of
            // ~1e-8 (normals ~1e-8 apart), Newton's to rounding
            assert!(
                (r.n - sol.normal_tnh).norm() < 1e-7,
                "{alpha}: {:?} vs {:?}",
                r.n,
                sol
            );
            let at = |n: &Vec3| p.objective.dot(&Model::of(&p).accel(n));
            assert!(r.objective >= at(&sol.normal_tnh) - 1e-15, "{alpha}");
            assert!(r.iterations <= 2 * MAX_NEWTON && r.converged && r.kkt < 1e-12);
            checked += 1;
        }
        assert!(checked >= 4, "only {checked} off-seam optima");
        let p = AttitudeProblem::inclination(
            &plate,
            &Conditions {
                sun_tnh: Vec3::x(),
                density: 1e-13,
                speed: 7500.0,
            },
            7.078e6,
            0.7,
            "sma_nondecreasing",
        )
        .unwrap();
        let seam = newton_polish(
            &Model::of(&p),
            &p,
            Branch::Seam,
            &Vec3::y(),
            &mut Vec::new(),
        );
        assert!(seam.is_none());
    }

    #[test]
    fn the_ascent_after_a_saddle_climbs_and_leaves_along_the_rising_curvature() {
        // negative definite: Newton's step; otherwise an ascent step no longer than allowed
        let h = [[-2.0, 0.5], [0.5, -1.0]];
        let g = [0.3, -0.2];
        let s = ascent_step(h, g, 10.0).unwrap();
        assert_eq!(s, solve2(h, [-g[0], -g[1]]).unwrap());
        for (h, g) in [
            ([[1.0, 0.0], [0.0, -1.0]], [0.2, 0.1]),
            ([[0.5, 2.0], [2.0, 0.5]], [-1e-3, 3e-3]),
            ([[3.0, 0.0], [0.0, 1.0]], [5.0, -2.0]),
        ] {
            let s = ascent_step(h, g, 0.05).unwrap();
            assert!(s[0] * g[0] + s[1] * g[1] > 0.0, "{h:?} {g:?}");
            assert!(s[0].hypot(s[1]) <= 0.05 * (1.0 + 1e-15), "{h:?} {g:?}");
        }
        // the exits of a saddle of curvature +1 along u1 and −1 along u2 lie along ±u1
        let n = Vec3::new(0.3, -0.5, 0.6).normalize();
        let b = tangent_basis(&n);
        for hl in [[[1.0, 0.0], [0.0, -1.0]], [[-1.0, 0.0], [0.0, 1.0]]] {
            let along = if hl[0][0] > 0.0 { b.0 } else { b.1 };
            for e in saddle_exits(&n, &b, &hl) {
                let d = e - n;
                assert!((d.norm() - SADDLE_EXIT).abs() < 1e-4, "{d:?}");
                assert!((d.dot(&along).abs() - d.norm()).abs() < 1e-4 * d.norm());
            }
        }
    }

    /// Over Sun directions around the sphere under both constraint sets, the screened
    /// lattice starts polished in turn with the dead ends of the earlier starts remembered
    /// end where they end without them, in fewer steps.
    #[test]
    fn a_start_heading_for_a_dead_end_ends_where_it_would_without_the_memory() {
        use crate::guidance::attitude::solve::screened_lattice;
        let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default()).unwrap();
        let values = &mut Vec::new();
        let (mut with, mut without, mut hits) = (0, 0, 0);
        for k in 0..240 {
            let x = k as f64;
            let sun =
                Vec3::new((1.3 * x).sin(), (0.7 * x).cos(), (0.4 * x + 0.3).sin()).normalize();
            let cond = Conditions {
                sun_tnh: sun,
                density: 1e-13 * (0.2 + (k % 5) as f64),
                speed: 7500.0,
            };
            let set = ["sma_nondecreasing", "perigee_nondecreasing"][k % 2];
            let ct = if k % 4 < 2 { 0.7 } else { -0.7 };
            let p = AttitudeProblem::inclination(&plate, &cond, 7.078e6, ct, set).unwrap();
            let m = Model::of(&p);
            let mut starts = Vec::new();
            screened_lattice(&p, &mut starts);
            let mut dead = Earlier::default();
            for start in &starts {
                let b = if start.x > 0.0 {
                    Branch::Front
                } else {
                    Branch::Back
                };
                let before = dead.len;
                let fresh = &mut Earlier::default();
                let alone = newton_polish_within(&m, &p, b, start, 0.3, fresh, values);
                let shared = newton_polish_within(&m, &p, b, start, 0.3, &mut dead, values);
                let key = |l: &Option<Local>| l.map(|l| (l.n, l.objective.to_bits()));
                assert_eq!(key(&shared), key(&alone), "case {k} start {start:?}");
                let its = |l: &Option<Local>| l.map_or(0, |l| l.iterations);
                assert!(its(&shared) <= its(&alone), "case {k}");
                (with, without) = (with + its(&shared), without + its(&alone));
                // alone it meets a dead end, which it did not add to a memory with room
                hits += usize::from(
                    before > 0 && before < DEAD_ENDS && dead.len == before && fresh.len > 0,
                );
            }
        }
        assert!(hits > 0, "no start headed for a dead end");
        assert!(with < without, "{with} {without}");
    }
}
