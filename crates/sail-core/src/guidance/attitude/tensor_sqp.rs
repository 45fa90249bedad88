//! The local method for the tensor sail's attitude problem ([`super::tensor_model`]): a
//! trust-region SQP method on the attitude manifold (the sphere of axes for [`Dof::Axis`],
//! SO(3) for [`Dof::Full`]), with derivatives by central finite differences of the
//! acceleration in the local parameters of a retraction, the Lagrangian's Hessian shifted to
//! PSD, and subproblems solved by Clarabel:
//!
//! minimize ½pᵀHp − ∇fᵀp + μτ over (p, τ) subject to g_j + ∇g_jᵀp + τ ≥ 0, τ ≥ 0, ‖p‖ ≤ Δ
//! (the trust region as a second-order cone; the elastic τ keeps it feasible).
//!
//! Accepted points are restored onto the constraints they cross (a least-norm tangent step
//! on the violated linearizations), so that final points are feasible to rounding.
//!
//! The KKT residual of a point is the smallest over the multiplier estimates it has seen
//! (those of the subproblem that led to it and of each subproblem solved there). The method
//! stops at a residual below [`KKT_TOL`], or below [`STATIONARY_KKT`] once the step falls
//! under [`STATIONARY_STEP`]: on an active constraint (e.g. the lit margin) the subproblem's
//! step is then Clarabel's tolerance and its predicted decrease has either sign, so the trust
//! region would otherwise shrink to nothing and report a converged point as stalled.

use super::model::tangent_basis;
use super::tensor_model::{axis_rotation, Dof, FlowRegime, TensorAttitudeProblem};
use crate::{Mat3, Vec3};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use nalgebra::{DMatrix, DVector};

/// Step of the central differences of the gradient, rad.
pub const GRADIENT_STEP: f64 = 1e-6;
/// Step of the central differences of the Hessian, rad.
pub const HESSIAN_STEP: f64 = 1e-4;
/// Smallest eigenvalue of the model Hessian.
pub const HESSIAN_FLOOR: f64 = 1e-8;
/// Steps (rad) below which the method stops.
pub const STEP_TOL: f64 = 1e-12;
/// KKT residual (normalised) below which the method stops.
pub const KKT_TOL: f64 = 1e-11;
/// Steps (rad) below which a point whose KKT residual is below [`STATIONARY_KKT`] is taken
/// as stationary: on an active constraint the subproblem's step is Clarabel's tolerance, and
/// its predicted decrease may have either sign.
pub const STATIONARY_STEP: f64 = 1e-8;
/// KKT residual (normalised) of a stationary point where the method stops short of
/// [`KKT_TOL`]: the central differences of the gradient carry rounding errors of about
/// 1e-16/[`GRADIENT_STEP`].
pub const STATIONARY_KKT: f64 = 1e-8;
/// Largest trust radius, rad.
pub const MAX_RADIUS: f64 = 1.0;

/// The result of one local solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Local {
    pub regime: FlowRegime,
    pub r: Mat3,
    pub objective: f64,
    pub violation: f64,
    pub kkt: f64,
    pub iterations: usize,
    pub converged: bool,
}

/// Values, gradients (rows: parameters) and Hessians of the five values of
/// [`TensorAttitudeProblem::values`] in the local parameters at one point.
struct Jets {
    v: [f64; 5],
    g: DMatrix<f64>,
    h: Vec<DMatrix<f64>>,
}

/// The attitude moved by the local parameters `p` (retraction at `r`).
pub(crate) fn retract(dof: Dof, r: &Mat3, p: &[f64]) -> Mat3 {
    match dof {
        Dof::Axis => {
            let n = r * Vec3::z();
            let b = tangent_basis(&n);
            let x = n + p[0] * b.0 + p[1] * b.1;
            axis_rotation(&(x / x.norm()))
        }
        Dof::Full => {
            let w = Vec3::new(p[0], p[1], p[2]);
            nalgebra::Rotation3::new(w).matrix() * r
        }
    }
}

fn jets(pb: &TensorAttitudeProblem, dof: Dof, regime: FlowRegime, r: &Mat3) -> Jets {
    let d = dof.count();
    let f = |p: &[f64]| pb.values(&retract(dof, r, p), regime);
    let zero = [0.0; 3];
    let v = f(&zero[..d]);
    let mut g = DMatrix::zeros(d, 5);
    let mut h = vec![DMatrix::zeros(d, d); 5];
    let (hg, hh) = (GRADIENT_STEP, HESSIAN_STEP);
    let mut e = [0.0; 3];
    for i in 0..d {
        e[i] = hg;
        let fp = f(&e[..d]);
        e[i] = -hg;
        let fm = f(&e[..d]);
        e[i] = hh;
        let hp = f(&e[..d]);
        e[i] = -hh;
        let hm = f(&e[..d]);
        e[i] = 0.0;
        for k in 0..5 {
            g[(i, k)] = (fp[k] - fm[k]) / (2.0 * hg);
            h[k][(i, i)] = (hp[k] - 2.0 * v[k] + hm[k]) / (hh * hh);
        }
        for j in 0..i {
            let mut q = [[0.0; 5]; 4];
            for (idx, (si, sj)) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)]
                .iter()
                .enumerate()
            {
                e[i] = si * hh;
                e[j] = sj * hh;
                q[idx] = f(&e[..d]);
            }
            e[i] = 0.0;
            e[j] = 0.0;
            for k in 0..5 {
                let x = (q[0][k] - q[1][k] - q[2][k] + q[3][k]) / (4.0 * hh * hh);
                h[k][(i, j)] = x;
                h[k][(j, i)] = x;
            }
        }
    }
    Jets { v, g, h }
}

/// The gradient and Hessian of a linear combination Σ c_k value_k.
fn combine(j: &Jets, c: &[f64; 5]) -> (DVector<f64>, DMatrix<f64>) {
    let d = j.g.nrows();
    let g = &j.g * DVector::from_column_slice(c);
    let mut h = DMatrix::zeros(d, d);
    for (k, ck) in c.iter().enumerate() {
        if *ck != 0.0 {
            h += *ck * &j.h[k];
        }
    }
    (g, h)
}

/// The coefficient vectors over the five values of the objective and of every constraint.
fn rows(pb: &TensorAttitudeProblem, regime: FlowRegime) -> ([f64; 5], Vec<[f64; 5]>) {
    let o = pb.objective;
    let mut cons: Vec<[f64; 5]> = pb
        .inequalities
        .iter()
        .map(|(r, _)| [r.x, r.y, r.z, 0.0, 0.0])
        .collect();
    cons.push([0.0, 0.0, 0.0, 1.0, 0.0]);
    match regime {
        FlowRegime::Front => cons.push([0.0, 0.0, 0.0, 0.0, 1.0]),
        FlowRegime::Back => cons.push([0.0, 0.0, 0.0, 0.0, -1.0]),
        FlowRegime::Band => {
            cons.push([0.0, 0.0, 0.0, 0.0, -1.0]);
            cons.push([0.0, 0.0, 0.0, 0.0, 1.0]);
        }
    }
    ([o.x, o.y, o.z, 0.0, 0.0], cons)
}

fn violation(g: &[f64]) -> f64 {
    g.iter().fold(0.0_f64, |a, v| a.max(-v))
}

/// The symmetric `h` with its eigenvalues raised to at least [`HESSIAN_FLOOR`].
fn psd(h: &DMatrix<f64>) -> DMatrix<f64> {
    let e = nalgebra::SymmetricEigen::new(0.5 * (h + h.transpose()));
    let vals = e.eigenvalues.map(|l| l.max(HESSIAN_FLOOR));
    &e.eigenvectors * DMatrix::from_diagonal(&vals) * e.eigenvectors.transpose()
}

/// The subproblem's step p, τ and multipliers (module docs); `None` when Clarabel fails.
fn subproblem(
    h: &DMatrix<f64>,
    gf: &DVector<f64>,
    cons: &[(f64, DVector<f64>)],
    delta: f64,
    mu: f64,
) -> Option<(DVector<f64>, f64, Vec<f64>)> {
    let d = gf.len();
    let m = cons.len();
    let n = d + 1;
    // P: upper triangle of the d × d block
    let (mut pc, mut pr, mut pv) = (vec![0], vec![], vec![]);
    for c in 0..n {
        for r in 0..=c.min(d.saturating_sub(1)) {
            if c < d {
                pr.push(r);
                pv.push(h[(r, c)]);
            }
        }
        pc.push(pr.len());
    }
    let p = CscMatrix::new(n, n, pc, pr, pv);
    let mut q: Vec<f64> = gf.iter().map(|v| -v).collect();
    q.push(mu);
    // rows: m constraints, τ ≥ 0, then the cone (Δ; p)
    let rows = m + 1 + 1 + d;
    let (mut ac, mut ar, mut av) = (vec![0], vec![], vec![]);
    for col in 0..d {
        for (j, (_, g)) in cons.iter().enumerate() {
            ar.push(j);
            av.push(-g[col]);
        }
        ar.push(m + 2 + col);
        av.push(-1.0);
        ac.push(ar.len());
    }
    for j in 0..=m {
        ar.push(j);
        av.push(-1.0);
    }
    ac.push(ar.len());
    let a = CscMatrix::new(rows, n, ac, ar, av);
    let mut b: Vec<f64> = cons.iter().map(|(v, _)| *v).collect();
    b.push(0.0);
    b.push(delta);
    b.extend(std::iter::repeat_n(0.0, d));
    let cones = [
        SupportedConeT::NonnegativeConeT(m + 1),
        SupportedConeT::SecondOrderConeT(d + 1),
    ];
    let settings = DefaultSettings {
        verbose: false,
        tol_gap_abs: 1e-12,
        tol_gap_rel: 1e-12,
        tol_feas: 1e-12,
        max_iter: 80,
        ..DefaultSettings::default()
    };
    let mut s = DefaultSolver::new(&p, &q, &a, &b, &cones, settings).ok()?;
    s.solve();
    let sol = &s.solution;
    if !matches!(
        sol.status,
        SolverStatus::Solved | SolverStatus::AlmostSolved
    ) || !sol.x.iter().all(|v| v.is_finite())
    {
        return None;
    }
    let step = DVector::from_column_slice(&sol.x[..d]);
    let lambda = sol.z[..m].iter().map(|z| z.max(0.0)).collect();
    Some((step, sol.x[d].max(0.0), lambda))
}

/// Moves `r` by the least-norm step zeroing the linearizations of the violated constraints
/// (up to `dof` of the most violated), three times at most; only small violations (≤ 1e-2).
fn restore(pb: &TensorAttitudeProblem, dof: Dof, regime: FlowRegime, r: &Mat3) -> Mat3 {
    let (_, crow) = rows(pb, regime);
    let d = dof.count();
    let mut r = *r;
    let mut g = Vec::new();
    for _ in 0..3 {
        let v = pb.values(&r, regime);
        pb.constraints(&v, regime, &mut g);
        let viol = violation(&g);
        if viol == 0.0 || viol > 1e-2 {
            break;
        }
        let mut bad: Vec<usize> = (0..g.len()).filter(|&j| g[j] < 0.0).collect();
        bad.sort_by(|&a, &b| g[a].total_cmp(&g[b]));
        bad.truncate(d);
        let j = jets_gradient(pb, dof, regime, &r);
        let mut jm = DMatrix::zeros(bad.len(), d);
        let mut rhs = DVector::zeros(bad.len());
        for (row, &k) in bad.iter().enumerate() {
            let gk = &j * DVector::from_column_slice(&crow[k]);
            for c in 0..d {
                jm[(row, c)] = gk[c];
            }
            rhs[row] = -g[k];
        }
        let jjt = &jm * jm.transpose();
        let Some(inv) = jjt.try_inverse() else { break };
        let step = jm.transpose() * inv * rhs;
        r = retract(dof, &r, step.as_slice());
    }
    r
}

/// The gradients (rows: parameters) of the five values at `r`.
fn jets_gradient(
    pb: &TensorAttitudeProblem,
    dof: Dof,
    regime: FlowRegime,
    r: &Mat3,
) -> DMatrix<f64> {
    let d = dof.count();
    let mut g = DMatrix::zeros(d, 5);
    let mut e = [0.0; 3];
    for i in 0..d {
        e[i] = GRADIENT_STEP;
        let fp = pb.values(&retract(dof, r, &e[..d]), regime);
        e[i] = -GRADIENT_STEP;
        let fm = pb.values(&retract(dof, r, &e[..d]), regime);
        e[i] = 0.0;
        for k in 0..5 {
            g[(i, k)] = (fp[k] - fm[k]) / (2.0 * GRADIENT_STEP);
        }
    }
    g
}

/// The KKT residual: tangential stationarity ‖∇f + Σλ∇g‖, violation and complementarity.
fn kkt(gf: &DVector<f64>, cons: &[(f64, DVector<f64>)], lambda: &[f64]) -> f64 {
    let mut s = gf.clone();
    let mut comp = 0.0;
    let mut viol = 0.0_f64;
    for ((v, g), l) in cons.iter().zip(lambda) {
        s += *l * g;
        comp += (l * v).abs();
        viol = viol.max(-v);
    }
    s.norm() + viol + comp
}

/// Runs the SQP method from `start` on `regime` for at most `max_iter` subproblems.
pub(crate) fn solve_local(
    pb: &TensorAttitudeProblem,
    dof: Dof,
    regime: FlowRegime,
    start: &Mat3,
    max_iter: usize,
) -> Local {
    let (orow, crow) = rows(pb, regime);
    let mut r = *start;
    let mut delta: f64 = 0.3;
    let mut mu: f64 = 10.0;
    let mut lambda = vec![0.0; crow.len()];
    let mut iterations = 0;
    let mut converged = false;
    let mut gbuf = Vec::new();
    let mut j = jets(pb, dof, regime, &r);
    let mut residual = f64::INFINITY;
    let linear = |j: &Jets| {
        let gf = combine(j, &orow);
        let mut cg = Vec::new();
        pb.constraints(&j.v, regime, &mut cg);
        let cons: Vec<(f64, DVector<f64>, DMatrix<f64>)> = crow
            .iter()
            .zip(&cg)
            .map(|(c, v)| {
                let (g, h) = combine(j, c);
                (*v, g, h)
            })
            .collect();
        (gf, cons)
    };
    while iterations < max_iter {
        let ((gf, hf), cons) = linear(&j);
        let lin: Vec<(f64, DVector<f64>)> = cons.iter().map(|(v, g, _)| (*v, g.clone())).collect();
        // the smallest residual over the multiplier estimates at this point
        residual = residual.min(kkt(&gf, &lin, &lambda));
        if residual < KKT_TOL {
            converged = true;
            break;
        }
        let mut hl = -&hf;
        for ((_, _, h), l) in cons.iter().zip(&lambda) {
            hl -= *l * h;
        }
        let h = psd(&hl);
        iterations += 1;
        let Some((p, tau, lam_new)) = subproblem(&h, &gf, &lin, delta, mu) else {
            delta *= 0.25;
            if delta < STEP_TOL {
                break;
            }
            continue;
        };
        mu = mu.max(2.0 * lam_new.iter().sum::<f64>() + 1.0);
        if tau > 1e-13 && mu < 1e10 {
            mu *= 10.0;
        }
        let plen = p.norm();
        let v0 = violation(&lin.iter().map(|(v, _)| *v).collect::<Vec<_>>());
        let vm = lin
            .iter()
            .fold(0.0_f64, |a, (v, g)| a.max(-(v + g.dot(&p))));
        let pred = gf.dot(&p) - 0.5 * p.dot(&(&h * &p)) + mu * (v0 - vm);
        // the subproblem's multipliers are an estimate at the current point too: the
        // residual is the smaller of the two
        residual = residual.min(kkt(&gf, &lin, &lam_new));
        if plen < STEP_TOL
            || (pred.abs() < 1e-20 && plen < 1e-7)
            || (plen < STATIONARY_STEP && residual < STATIONARY_KKT)
        {
            converged = residual < STATIONARY_KKT;
            break;
        }
        let r_new = restore(pb, dof, regime, &retract(dof, &r, p.as_slice()));
        let v_new = pb.values(&r_new, regime);
        pb.constraints(&v_new, regime, &mut gbuf);
        let f0 = pb.objective_value(&j.v);
        let ared = (pb.objective_value(&v_new) - f0) + mu * (v0 - violation(&gbuf));
        let ratio = if pred > 0.0 { ared / pred } else { -1.0 };
        if ratio > 0.1 || (pred <= 1e-15 && ared >= 0.0) {
            r = r_new;
            j = jets(pb, dof, regime, &r);
            lambda = lam_new;
            residual = f64::INFINITY;
            if ratio > 0.75 && plen > 0.8 * delta {
                delta = (2.0 * delta).min(MAX_RADIUS);
            }
        } else {
            delta = 0.25 * plen;
            if delta < STEP_TOL {
                converged = residual < STATIONARY_KKT;
                break;
            }
        }
    }
    if !residual.is_finite() {
        // the iteration limit came right after an accepted step
        let ((gf, _), cons) = linear(&j);
        let lin: Vec<(f64, DVector<f64>)> = cons.into_iter().map(|(v, g, _)| (v, g)).collect();
        residual = kkt(&gf, &lin, &lambda);
    }
    pb.constraints(&j.v, regime, &mut gbuf);
    Local {
        regime,
        r,
        objective: pb.objective_value(&j.v),
        violation: violation(&gbuf),
        kkt: residual,
        iterations,
        converged,
    }
}
