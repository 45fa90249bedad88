//! The identities every set of tensors of a real surface satisfies, whatever its shape: with
//! n the unit normal, p the position relative to the reference point, m = p × n and dA > 0,
//!
//! - J2 = ∫ n nᵀ dA is symmetric positive semidefinite with tr J2 = ∫ |n|² dA = A > 0;
//! - J3 = ∫ n⊗n⊗n dA is fully symmetric and J3_ijj = J1_i; |J1| ≤ A, every |J3_ijk| ≤ A;
//! - K3 = ∫ m⊗n⊗n dA is symmetric in its last two indices, and since m·n = 0,
//!   tr K2 = Σ_i K2_ii = 0 and Σ_i K3_iik = 0;
//! - K3_ijj = ∫ m_i dA = ε_ijk L_kj (L = ∫ n pᵀ dA);
//! - the moment tensors are bounded by A times the largest moment arm.
//!
//! Tensors from elsewhere ([`SailTensors::from_arrays`], a pickled state) are held to them, to a
//! relative tolerance [`INVARIANT_TOLERANCE`].

use super::SailTensors;
use crate::check;
use crate::error::{Result, SailError};
use crate::math::Tensor3;

/// Relative tolerance of the identities (of the area for J, of A times the moment arm for K and
/// L): loose enough for tensors summed in double precision over millions of facets.
pub const INVARIANT_TOLERANCE: f64 = 1e-8;

/// The largest moment arm, m (above 2√3·1e7): a body-frame point within ±1e7 m per coordinate
/// ([`check::coordinates`]) about a reference point also within it.
pub const MAX_MOMENT_ARM_M: f64 = 4e7;

fn broken(name: &str, expected: &str, got: impl std::fmt::Display) -> SailError {
    SailError::InvalidArgument {
        name: name.into(),
        expected: expected.into(),
        got: got.to_string(),
    }
}

impl SailTensors {
    /// Checks the identities of the module docs.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming the tensor (`j1`, `j2`, `j3`, `k2`, `k3`, `l`) that
    /// breaks one, or `reference_point` outside [`check::coordinates`].
    pub fn check_invariants(&self) -> Result<()> {
        check::coordinates("reference_point", &self.reference_point)?;
        let area = self.j2.trace();
        check::area("j2", area).map_err(|_| {
            let (lo, hi) = check::AREA_RANGE_M2;
            broken(
                "j2",
                &format!("a trace (the area) in [{lo:e}, {hi:e}] m²"),
                format!("trace {area:e}"),
            )
        })?;
        let tol = INVARIANT_TOLERANCE * area;
        let (j2, j3) = (&self.j2, &self.j3);
        let asym = (j2 - j2.transpose()).abs().max();
        if asym > tol {
            return Err(broken(
                "j2",
                "a symmetric matrix",
                format!("|J2 − J2ᵀ| = {asym:e}"),
            ));
        }
        let low = j2.symmetric_eigenvalues().min();
        if low < -tol {
            return Err(broken(
                "j2",
                "a positive semidefinite matrix",
                format!("an eigenvalue {low:e}"),
            ));
        }
        if self.j1.norm() > area + tol {
            return Err(broken(
                "j1",
                "|J1| ≤ the area tr J2",
                format!("|J1| = {:e} > {area:e}", self.j1.norm()),
            ));
        }
        if j3.max_abs() > area + tol || asymmetry(j3) > tol {
            return Err(broken(
                "j3",
                "a fully symmetric tensor with entries ≤ the area tr J2",
                format!(
                    "asymmetry {:e}, largest entry {:e}",
                    asymmetry(j3),
                    j3.max_abs()
                ),
            ));
        }
        let trace_j3 = (j3.trace_last_two() - self.j1).abs().max();
        if trace_j3 > tol {
            return Err(broken(
                "j3",
                "J3_ijj = J1_i",
                format!("a difference {trace_j3:e}"),
            ));
        }
        self.check_moment_invariants(area)
    }

    fn check_moment_invariants(&self, area: f64) -> Result<()> {
        let arm = area * MAX_MOMENT_ARM_M;
        let (k2, k3, l) = (&self.k2, &self.k3, &self.l);
        for (name, largest) in [
            ("k2", k2.abs().max()),
            ("k3", k3.max_abs()),
            ("l", l.abs().max()),
        ] {
            if largest > arm * (1.0 + INVARIANT_TOLERANCE) {
                return Err(broken(
                    name,
                    "entries ≤ area × the largest moment arm (4e7 m)",
                    format!("{largest:e}"),
                ));
            }
        }
        // the identities of K and L: tolerance relative to the largest moment entry
        let scale = k2.abs().max().max(k3.max_abs()).max(l.abs().max());
        let tol = INVARIANT_TOLERANCE * scale.max(area * 1e-6);
        if k2.trace().abs() > tol {
            return Err(broken(
                "k2",
                "tr K2 = 0 (m·n = 0)",
                format!("{:e}", k2.trace()),
            ));
        }
        let mut worst_sym = 0.0_f64;
        let mut worst_mn = 0.0_f64;
        for i in 0..3 {
            for j in 0..3 {
                for k in 0..3 {
                    worst_sym = worst_sym.max((k3.get(i, j, k) - k3.get(i, k, j)).abs());
                }
            }
        }
        for k in 0..3 {
            worst_mn = worst_mn.max((0..3).map(|i| k3.get(i, i, k)).sum::<f64>().abs());
        }
        if worst_sym > tol || worst_mn > tol {
            return Err(broken(
                "k3",
                "K3_ijk = K3_ikj and Σ_i K3_iik = 0",
                format!("differences {worst_sym:e}, {worst_mn:e}"),
            ));
        }
        Ok(())
    }
}

/// The largest difference between entries of `t` under a permutation of its indices.
fn asymmetry(t: &Tensor3) -> f64 {
    let mut worst = 0.0_f64;
    for i in 0..3 {
        for j in 0..3 {
            for k in 0..3 {
                let x = t.get(i, j, k);
                for y in [t.get(i, k, j), t.get(j, i, k), t.get(k, j, i)] {
                    worst = worst.max((x - y).abs());
                }
            }
        }
    }
    worst
}
