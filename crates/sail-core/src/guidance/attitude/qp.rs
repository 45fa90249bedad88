//! The trust-region subproblem of the SQP method, solved by Clarabel:
//!
//! minimize ½pᵀHp − g_fᵀp + μτ over (p1, p2, τ)
//! subject to g_j + ∇g_jᵀp + τ ≥ 0 (every inequality), τ ≥ 0, [c + ∇cᵀp = 0 on the seam],
//! ‖p‖ ≤ Δ (a second-order cone).
//!
//! The elastic τ keeps every subproblem feasible (an ℓ∞ penalty). The sparsity is fixed by
//! the number of inequalities and whether the seam row is present: the solver is built once
//! for a structure and each iteration overwrites P, q, A and b in place
//! (`presolve_enable = false`, `input_sparse_dropzeros = false`).

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};

/// The data of one subproblem.
#[derive(Debug, Clone, Copy)]
pub(crate) struct QpData<'a> {
    /// PSD model Hessian (2 × 2, symmetric).
    pub h: [[f64; 2]; 2],
    /// Gradient of the objective being maximized.
    pub g_obj: [f64; 2],
    /// Values and gradients of the inequalities g_j ≥ 0.
    pub ineq: &'a [(f64, [f64; 2])],
    /// Value and gradient of the seam equality, if any.
    pub seam: Option<(f64, [f64; 2])>,
    /// Trust radius.
    pub delta: f64,
    /// Penalty weight of τ.
    pub mu: f64,
}

/// The solution of one subproblem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct QpStep {
    pub p: [f64; 2],
    pub tau: f64,
}

/// A Clarabel solver for one structure, with its data buffers.
pub(crate) struct Qp {
    m: usize,
    seam: bool,
    solver: Option<DefaultSolver<f64>>,
    pv: Vec<f64>,
    q: Vec<f64>,
    av: Vec<f64>,
    b: Vec<f64>,
}

impl std::fmt::Debug for Qp {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Qp")
            .field("m", &self.m)
            .field("seam", &self.seam)
            .finish()
    }
}

fn settings() -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        presolve_enable: false,
        input_sparse_dropzeros: false,
        // the data are normalised; a scaling fixed at the first build would make every later
        // solve depend on the first problem this solver saw
        equilibrate_enable: false,
        tol_gap_abs: 1e-11,
        tol_gap_rel: 1e-11,
        tol_feas: 1e-11,
        max_iter: 60,
        ..DefaultSettings::default()
    }
}

impl Qp {
    /// An empty solver for `m` inequalities, with or without the seam row.
    pub fn new(m: usize, seam: bool) -> Qp {
        let z = usize::from(seam);
        Qp {
            m,
            seam,
            solver: None,
            pv: vec![0.0; 3],
            q: vec![0.0; 3],
            av: vec![0.0; 2 * (m + z + 1) + m + 1],
            b: vec![0.0; m + 1 + z + 3],
        }
    }

    /// Whether this solver serves `m` inequalities and `seam`.
    pub fn fits(&self, m: usize, seam: bool) -> bool {
        self.m == m && self.seam == seam
    }

    fn fill(&mut self, d: &QpData) {
        let m = self.m;
        self.pv.copy_from_slice(&[d.h[0][0], d.h[0][1], d.h[1][1]]);
        self.q.copy_from_slice(&[-d.g_obj[0], -d.g_obj[1], d.mu]);
        // A in CSC order: columns p1, p2 (inequalities, seam, cone), then τ.
        let mut k = 0;
        for col in 0..2 {
            for (_, g) in d.ineq {
                self.av[k] = -g[col];
                k += 1;
            }
            if let Some((_, g)) = d.seam {
                self.av[k] = -g[col];
                k += 1;
            }
            self.av[k] = -1.0;
            k += 1;
        }
        for _ in 0..=m {
            self.av[k] = -1.0;
            k += 1;
        }
        for (j, (v, _)) in d.ineq.iter().enumerate() {
            self.b[j] = *v;
        }
        self.b[m] = 0.0;
        let mut r = m + 1;
        if let Some((v, _)) = d.seam {
            self.b[r] = v;
            r += 1;
        }
        self.b[r] = d.delta;
        self.b[r + 1] = 0.0;
        self.b[r + 2] = 0.0;
    }

    fn build(&self) -> Option<DefaultSolver<f64>> {
        let (m, z) = (self.m, usize::from(self.seam));
        let rows = m + 1 + z + 3;
        let p = CscMatrix::new(3, 3, vec![0, 1, 3, 3], vec![0, 0, 1], self.pv.clone());
        let mut rowval = Vec::with_capacity(self.av.len());
        let mut colptr = vec![0];
        for col in 0..2 {
            rowval.extend(0..m);
            if self.seam {
                rowval.push(m + 1);
            }
            rowval.push(m + 1 + z + 1 + col);
            colptr.push(rowval.len());
        }
        rowval.extend(0..=m);
        colptr.push(rowval.len());
        let a = CscMatrix::new(rows, 3, colptr, rowval, self.av.clone());
        let mut cones = vec![SupportedConeT::NonnegativeConeT(m + 1)];
        if self.seam {
            cones.push(SupportedConeT::ZeroConeT(1));
        }
        cones.push(SupportedConeT::SecondOrderConeT(3));
        DefaultSolver::new(&p, &self.q, &a, &self.b, &cones, settings()).ok()
    }

    /// Solves the subproblem `d` (whose inequality count and seam must fit this solver);
    /// writes the multipliers of the inequalities into `lambda` (and the seam's into
    /// `lambda_seam`). `None` when Clarabel does not reach a solution.
    pub fn solve(
        &mut self,
        d: &QpData,
        lambda: &mut [f64],
        lambda_seam: &mut f64,
    ) -> Option<QpStep> {
        self.fill(d);
        match self.solver.as_mut() {
            None => self.solver = Some(self.build()?),
            Some(s) => {
                s.update_P(&self.pv).ok()?;
                s.update_q(&self.q).ok()?;
                s.update_A(&self.av).ok()?;
                s.update_b(&self.b).ok()?;
            }
        }
        let s = self.solver.as_mut()?;
        s.solve();
        let sol = &s.solution;
        if !matches!(
            sol.status,
            SolverStatus::Solved | SolverStatus::AlmostSolved
        ) {
            return None;
        }
        let x = &sol.x;
        if !x.iter().all(|v| v.is_finite()) {
            return None;
        }
        for (l, z) in lambda.iter_mut().zip(&sol.z) {
            *l = z.max(0.0);
        }
        *lambda_seam = if self.seam { sol.z[self.m + 1] } else { 0.0 };
        Some(QpStep {
            p: [x[0], x[1]],
            tau: x[2].max(0.0),
        })
    }
}
