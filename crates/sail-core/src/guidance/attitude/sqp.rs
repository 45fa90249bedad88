//! The trust-region SQP method on one smooth branch (front σ = +1, back σ = −1, or the seam
//! t̂·N̂ = 0), with the unit norm kept by retraction onto the sphere.
//!
//! At N̂ₖ, in a basis (u1, u2) of the tangent plane, the subproblem (module `qp`) uses the
//! pulled-back gradients of the objective and constraints and the Riemannian Hessian of the
//! Lagrangian L = −F − Σλⱼgⱼ (multipliers of the previous subproblem), projected onto the
//! positive semidefinite cone (eigenvalues clamped at [`HESSIAN_FLOOR`]). Steps are accepted on
//! the ratio of actual to predicted decrease of the ℓ∞ merit −F + μ max(0, −gⱼ, |c|); the trust
//! radius doubles after a good step that reached it and shrinks to a quarter of a rejected
//! step. Converged when the step is below [`STEP_TOL`] or the KKT residual below [`KKT_TOL`].

use super::model::{pull_back, retract, tangent_basis, Jet, Model, TangentJet};
use super::problem::AttitudeProblem;
use super::qp::{Qp, QpData};
use super::screening::Screen;
use super::solve::SEAM_TOL;
use crate::Vec3;

/// Smallest eigenvalue of the model Hessian.
pub const HESSIAN_FLOOR: f64 = 1e-10;
/// Step length below which the method stops.
pub const STEP_TOL: f64 = 1e-11;
/// KKT residual (normalised units) below which the method stops.
pub const KKT_TOL: f64 = 1e-11;
/// Largest trust radius (rad).
const MAX_RADIUS: f64 = 1.0;

/// A smooth branch of the aerodynamic force.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Branch {
    /// t̂·N̂ ≥ 0.
    Front,
    /// t̂·N̂ ≤ 0.
    Back,
    /// t̂·N̂ = 0 (no drag, no lift).
    Seam,
}

impl Branch {
    pub fn sigma(self) -> f64 {
        match self {
            Branch::Back => -1.0,
            _ => 1.0,
        }
    }
}

/// The reusable state of the local solver: the Clarabel solvers (one per structure) and
/// buffers, so that repeated solves do not allocate.
#[derive(Debug, Default)]
pub struct Workspace {
    qps: Vec<Qp>,
    jets: Vec<Jet>,
    values: Vec<f64>,
    ineq: Vec<(f64, [f64; 2])>,
    hess: Vec<[[f64; 2]; 2]>,
    lambda: Vec<f64>,
    lambda_new: Vec<f64>,
    screen: Option<Box<Screen>>,
}

/// The end of one local solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Local {
    pub branch: Branch,
    pub n: Vec3,
    pub objective: f64,
    pub violation: f64,
    pub kkt: f64,
    pub iterations: usize,
    pub converged: bool,
}

impl Local {
    /// A front or back solve that stopped, not converged, on the seam ([`solve_branch`]).
    pub fn stopped_on_seam(&self) -> bool {
        !self.converged && self.branch != Branch::Seam && self.n.x.abs() <= SEAM_TOL
    }
}

/// The constraint jets of `branch` at `n`: the problem's inequalities, the sun-facing
/// condition, and the branch sign (inequalities); the seam equality is returned apart.
pub(crate) fn constraints(
    model: &Model,
    p: &AttitudeProblem,
    branch: Branch,
    n: &Vec3,
    out: &mut Vec<Jet>,
) -> Option<Jet> {
    out.clear();
    let sg = branch.sigma();
    for (c, b) in &p.inequalities {
        out.push(model.functional(c, *b, sg, n));
    }
    out.push(Jet::linear(&model.sun, 0.0, n));
    match branch {
        Branch::Front => {
            out.push(Jet::linear(&Vec3::x(), 0.0, n));
            None
        }
        Branch::Back => {
            out.push(Jet::linear(&(-Vec3::x()), 0.0, n));
            None
        }
        Branch::Seam => Some(Jet::linear(&Vec3::x(), 0.0, n)),
    }
}

/// The values alone of the jets of [`constraints`] (equal to the bit), into `out`.
pub(crate) fn constraint_values(
    model: &Model,
    p: &AttitudeProblem,
    branch: Branch,
    n: &Vec3,
    out: &mut Vec<f64>,
) {
    out.clear();
    let sg = branch.sigma();
    for (c, b) in &p.inequalities {
        out.push(model.value(c, *b, sg, n));
    }
    out.push(Jet::linear_value(&model.sun, 0.0, n));
    match branch {
        Branch::Front => out.push(Jet::linear_value(&Vec3::x(), 0.0, n)),
        Branch::Back => out.push(Jet::linear_value(&(-Vec3::x()), 0.0, n)),
        // the seam's equality is no entry of the list
        Branch::Seam => {}
    }
}

/// Jet `i` of the list [`constraints`] builds at `n`, alone (the inequalities, then
/// sun-facing, then the side of the front or back branch).
pub(crate) fn constraint_jet(
    model: &Model,
    p: &AttitudeProblem,
    branch: Branch,
    i: usize,
    n: &Vec3,
) -> Jet {
    let m = p.inequalities.len();
    if let Some((c, b)) = p.inequalities.get(i) {
        model.functional(c, *b, branch.sigma(), n)
    } else if i == m {
        Jet::linear(&model.sun, 0.0, n)
    } else if branch == Branch::Back {
        Jet::linear(&(-Vec3::x()), 0.0, n)
    } else {
        Jet::linear(&Vec3::x(), 0.0, n)
    }
}

/// [`constraint_jet`] pulled back to the tangent plane at `n` in the basis `basis`
/// ([`Model::tangent_functional`] for an inequality).
pub(crate) fn constraint_tangent_jet(
    model: &Model,
    p: &AttitudeProblem,
    branch: Branch,
    i: usize,
    n: &Vec3,
    basis: &(Vec3, Vec3),
) -> TangentJet {
    match p.inequalities.get(i) {
        Some((c, b)) => model.tangent_functional(c, *b, branch.sigma(), n, basis),
        None => TangentJet::of(&constraint_jet(model, p, branch, i, n), n, basis),
    }
}

fn violation(cons: &[Jet], seam: &Option<Jet>) -> f64 {
    let v = cons.iter().fold(0.0_f64, |a, j| a.max(-j.v));
    seam.map_or(v, |s| v.max(s.v.abs()))
}

/// Projects a symmetric 2 × 2 matrix onto {H ⪰ floor·I}.
fn psd(h: [[f64; 2]; 2]) -> [[f64; 2]; 2] {
    let (a, b, d) = (h[0][0], h[0][1], h[1][1]);
    let mean = 0.5 * (a + d);
    let r = (0.25 * (a - d) * (a - d) + b * b).sqrt();
    let (l1, l2) = (mean + r, mean - r);
    if l2 >= HESSIAN_FLOOR {
        return h;
    }
    // eigenvector of l1
    let (vx, vy) = if b.abs() > 0.0 {
        let v = (l1 - d, b);
        let nv = (v.0 * v.0 + v.1 * v.1).sqrt();
        (v.0 / nv, v.1 / nv)
    } else if a >= d {
        (1.0, 0.0)
    } else {
        (0.0, 1.0)
    };
    let (m1, m2) = (l1.max(HESSIAN_FLOOR), l2.max(HESSIAN_FLOOR));
    // H = m1 v vᵀ + m2 w wᵀ with w ⊥ v
    let (wx, wy) = (-vy, vx);
    [
        [m1 * vx * vx + m2 * wx * wx, m1 * vx * vy + m2 * wx * wy],
        [m1 * vx * vy + m2 * wx * wy, m1 * vy * vy + m2 * wy * wy],
    ]
}

impl Workspace {
    /// An empty workspace.
    pub fn new() -> Workspace {
        Workspace::default()
    }

    /// The constraints' values (a buffer of the Newton polish).
    pub(crate) fn values(&mut self) -> &mut Vec<f64> {
        &mut self.values
    }

    /// The lattice screening's buffers and the constraints' values, together (a warm solve
    /// screens once and polishes from the screened starts with the screen's values in hand).
    pub(crate) fn screen_and_values(&mut self) -> (&mut Screen, &mut Vec<f64>) {
        (
            self.screen.get_or_insert_with(Box::default),
            &mut self.values,
        )
    }

    fn qp(&mut self, m: usize, seam: bool) -> &mut Qp {
        let i = match self.qps.iter().position(|q| q.fits(m, seam)) {
            Some(i) => i,
            None => {
                self.qps.push(Qp::new(m, seam));
                self.qps.len() - 1
            }
        };
        &mut self.qps[i]
    }
}

/// The KKT residual at `n`: stationarity of the Lagrangian on the sphere, violation, and
/// complementarity, with multipliers `lambda` (inequalities) and `ls` (seam).
fn kkt(f: &Jet, cons: &[Jet], seam: &Option<Jet>, lambda: &[f64], ls: f64, n: &Vec3) -> f64 {
    let mut g = -f.g;
    let mut comp = 0.0;
    for (j, l) in cons.iter().zip(lambda) {
        g -= *l * j.g;
        comp += (l * j.v).abs();
    }
    if let Some(s) = seam {
        g -= ls * s.g;
    }
    let tangential = g - g.dot(n) * n;
    tangential.norm() + violation(cons, seam) + comp
}

/// The second-order correction: moves `n` by the least-norm tangent step that zeroes the
/// linearization of every violated constraint (and the seam), up to three times, so that an
/// accepted point lies on the curved boundary it reached (no Maratos effect) and final
/// points are feasible to rounding. Only small violations (≤ 1e-2) are corrected.
fn restore(
    model: &Model,
    p: &AttitudeProblem,
    branch: Branch,
    n: &Vec3,
    buf: &mut Vec<Jet>,
) -> Vec3 {
    let mut n = *n;
    for _ in 0..3 {
        let seam = constraints(model, p, branch, &n, buf);
        let v = violation(buf, &seam);
        if v == 0.0 || v > 1e-2 {
            break;
        }
        let tang = |g: &Vec3| g - g.dot(&n) * n;
        // at most two rows in the 2-D tangent plane: the two most violated
        let mut rows: [(f64, Vec3); 2] = [(0.0, Vec3::zeros()); 2];
        let mut k = 0;
        let mut consider = |val: f64, g: Vec3| {
            if k < 2 {
                rows[k] = (val, g);
                k += 1;
            } else if val.abs() > rows[1].0.abs() {
                rows[1] = (val, g);
            }
        };
        if let Some(s) = seam {
            if s.v != 0.0 {
                consider(s.v, tang(&s.g));
            }
        }
        for j in buf.iter().filter(|j| j.v < 0.0) {
            consider(j.v, tang(&j.g));
        }
        let d = match k {
            0 => break,
            1 => {
                let (val, g) = rows[0];
                let gg = g.norm_squared();
                if gg == 0.0 {
                    break;
                }
                -val / gg * g
            }
            _ => {
                let (a, b) = (rows[0].1, rows[1].1);
                let m = nalgebra::Matrix2::new(a.dot(&a), a.dot(&b), a.dot(&b), b.dot(&b));
                let Some(inv) = m.try_inverse() else { break };
                let y = inv * nalgebra::Vector2::new(-rows[0].0, -rows[1].0);
                y[0] * a + y[1] * b
            }
        };
        let x = n + d;
        n = x / x.norm();
        if let Branch::Seam = branch {
            n.x = 0.0;
            n /= n.norm();
        }
    }
    n
}

/// Accepted steps on the seam after which the SQP method on a front or back branch stops.
const SEAM_STEPS: usize = 2;

/// Runs the SQP method from `start` (unit) on `branch` for at most `max_iter` subproblems.
///
/// A front or back branch whose maximum lies beyond the seam t̂·N̂ = 0 ends on it: there the
/// side condition's gradient t̂ and that of a rate vanishing on the seam (a_t = sin ξ·G, the
/// module docs) are parallel, the multipliers undetermined, and the KKT residual does not
/// fall (five of the eighteen starts of the benchmark's cold solve ran to the iteration limit
/// on the seam at residuals of 1e-3 to 1e2). After [`SEAM_STEPS`] accepted steps with
/// |t̂·N̂| ≤ [`SEAM_TOL`] the method stops, not converged, its point on the seam
/// ([`Local::stopped_on_seam`]): the seam is the seam search's.
pub(crate) fn solve_branch(
    model: &Model,
    p: &AttitudeProblem,
    branch: Branch,
    start: &Vec3,
    ws: &mut Workspace,
    max_iter: usize,
) -> Local {
    let sg = branch.sigma();
    let mut n = *start / start.norm();
    let mut f = model.functional(&p.objective, 0.0, sg, &n);
    let mut jets = std::mem::take(&mut ws.jets);
    let mut seam = constraints(model, p, branch, &n, &mut jets);
    let m = jets.len();
    let mut lambda = std::mem::take(&mut ws.lambda);
    lambda.clear();
    lambda.resize(m + 1, 0.0);
    let mut lambda_new = std::mem::take(&mut ws.lambda_new);
    lambda_new.clear();
    lambda_new.resize(m + 1, 0.0);
    let mut ls = 0.0;
    let mut ineq = std::mem::take(&mut ws.ineq);
    let mut hess = std::mem::take(&mut ws.hess);
    let mut trial = Vec::with_capacity(m);
    let mut delta = 0.5;
    let mut mu = 10.0;
    let mut iterations = 0;
    let mut converged = false;
    let mut residual = kkt(&f, &jets, &seam, &lambda, ls, &n);
    let mut on_seam = 0;
    while iterations < max_iter {
        let basis = tangent_basis(&n);
        let (gf, hf) = pull_back(&f, &n, &basis);
        ineq.clear();
        hess.clear();
        for j in &jets {
            let (g, h) = pull_back(j, &n, &basis);
            ineq.push((j.v, g));
            hess.push(h);
        }
        let seam_row = seam.map(|s| (s.v, pull_back(&s, &n, &basis)));
        let mut hl = [[-hf[0][0], -hf[0][1]], [-hf[1][0], -hf[1][1]]];
        for (h, l) in hess.iter().zip(&lambda) {
            for r in 0..2 {
                for c in 0..2 {
                    hl[r][c] -= l * h[r][c];
                }
            }
        }
        if let Some((_, (_, h))) = seam_row {
            for r in 0..2 {
                for c in 0..2 {
                    hl[r][c] -= ls * h[r][c];
                }
            }
        }
        let h = psd(hl);
        let data = QpData {
            h,
            g_obj: gf,
            ineq: &ineq,
            seam: seam_row.map(|(v, (g, _))| (v, g)),
            delta,
            mu,
        };
        iterations += 1;
        let mut ls_new = 0.0;
        let Some(step) = ws
            .qp(m, seam.is_some())
            .solve(&data, &mut lambda_new, &mut ls_new)
        else {
            delta *= 0.25;
            if delta < STEP_TOL {
                break;
            }
            continue;
        };
        let sum_l: f64 = lambda_new[..m].iter().sum::<f64>() + ls_new.abs();
        mu = mu.max(2.0 * sum_l + 1.0);
        if step.tau > 1e-13 && mu < 1e10 {
            // the subproblem chose to stay infeasible: the penalty is below the multipliers
            mu *= 10.0;
        }
        let pp = step.p;
        let plen = (pp[0] * pp[0] + pp[1] * pp[1]).sqrt();
        // predicted decrease of the merit model
        let lin = |v: f64, g: &[f64; 2]| v + g[0] * pp[0] + g[1] * pp[1];
        let mut viol_model = ineq.iter().fold(0.0_f64, |a, (v, g)| a.max(-lin(*v, g)));
        if let Some((v, g)) = data.seam {
            viol_model = viol_model.max(lin(v, &g).abs());
        }
        let quad = 0.5
            * (h[0][0] * pp[0] * pp[0] + 2.0 * h[0][1] * pp[0] * pp[1] + h[1][1] * pp[1] * pp[1]);
        let v0 = violation(&jets, &seam);
        let pred = (gf[0] * pp[0] + gf[1] * pp[1]) - quad + mu * (v0 - viol_model);
        if plen < STEP_TOL || (pred.abs() < 1e-20 && plen < 1e-6) {
            lambda[..=m].copy_from_slice(&lambda_new[..=m]);
            ls = ls_new;
            residual = kkt(&f, &jets, &seam, &lambda, ls, &n);
            converged = true;
            break;
        }
        let n_new = restore(model, p, branch, &retract(&n, &basis, &pp), &mut trial);
        let f_new = model.functional(&p.objective, 0.0, sg, &n_new);
        let seam_new = constraints(model, p, branch, &n_new, &mut trial);
        let ared = (f_new.v - f.v) + mu * (v0 - violation(&trial, &seam_new));
        let ratio = if pred > 0.0 { ared / pred } else { -1.0 };
        if ratio > 0.1 || (pred <= 1e-15 && ared >= 0.0) {
            n = n_new;
            f = f_new;
            std::mem::swap(&mut jets, &mut trial);
            seam = seam_new;
            lambda[..=m].copy_from_slice(&lambda_new[..=m]);
            ls = ls_new;
            if ratio > 0.75 && plen > 0.8 * delta {
                delta = (2.0 * delta).min(MAX_RADIUS);
            }
            residual = kkt(&f, &jets, &seam, &lambda, ls, &n);
            if residual < KKT_TOL {
                converged = true;
                break;
            }
            on_seam = if branch != Branch::Seam && n.x.abs() <= SEAM_TOL {
                on_seam + 1
            } else {
                0
            };
            if on_seam >= SEAM_STEPS {
                break;
            }
        } else {
            delta = 0.25 * plen;
            if delta < STEP_TOL {
                residual = kkt(&f, &jets, &seam, &lambda_new, ls_new, &n);
                converged = residual < 1e-8;
                break;
            }
        }
    }
    let out = Local {
        branch,
        n,
        objective: f.v,
        violation: violation(&jets, &seam),
        kkt: residual,
        iterations,
        converged,
    };
    ws.jets = jets;
    ws.lambda = lambda;
    ws.lambda_new = lambda_new;
    ws.ineq = ineq;
    ws.hess = hess;
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::guidance::attitude::problem::Conditions;
    use crate::guidance::attitude::solve::{screened_lattice, MAX_LOCAL_ITERATIONS};
    use crate::leo::{ExponentialAtmosphere, FlatPlate, FreeMolecular, MU_EARTH, R_EARTH_M};
    use crate::orbit::frames::unit_from_angles;

    /// The benchmark's cold solve (700 km, the Sun behind and below the orbit plane, da/dt ≥
    /// 0): its front lattice starts climb onto the seam, where a_t ≥ 0 and the side condition
    /// meet, and stop there after two steps (they ran to the limit of 30 subproblems).
    #[test]
    fn a_front_start_that_climbs_onto_the_seam_stops_there() {
        let plate = FlatPlate::new(2e-4, 25.7998, FreeMolecular::default()).unwrap();
        let r = R_EARTH_M + 700e3;
        let cond = Conditions {
            sun_tnh: unit_from_angles(3.6 + 0.5f64.to_radians(), -0.3).unwrap(),
            density: ExponentialAtmosphere.density(700e3).unwrap(),
            speed: (MU_EARTH / r).sqrt(),
        };
        let p = AttitudeProblem::inclination(&plate, &cond, r, 0.7, "sma_nondecreasing").unwrap();
        let model = Model::of(&p);
        let mut starts = Vec::new();
        screened_lattice(&p, &mut starts);
        let mut ws = Workspace::new();
        let mut stopped = 0;
        for start in starts.iter().filter(|s| s.x > 0.0) {
            let l = solve_branch(
                &model,
                &p,
                Branch::Front,
                start,
                &mut ws,
                MAX_LOCAL_ITERATIONS,
            );
            if l.n.x.abs() <= SEAM_TOL {
                assert!(l.stopped_on_seam(), "{l:?}");
                assert!(l.iterations < MAX_LOCAL_ITERATIONS, "{l:?}");
                stopped += 1;
            } else {
                assert!(!l.stopped_on_seam(), "{l:?}");
            }
        }
        assert!(stopped >= 3, "{stopped} stopped on the seam");
    }
}
