//! Generalized centres of pressure (paper 000 §II): the moment from the force tensors and
//! three vectors, R_L, R_K2, R_K3, fitted by minimum-norm least squares (eqs 30–32, 55–57).
//!
//! Corrections to the print, each checked in `tests/centres.rs`:
//! - eqs 27, 30, 35: L = J1⊗R_L (L_ij = J1_i R_L,j), so R_L,j = J1_i L_ij / |J1|² (the print's
//!   `L·J1` contracts the wrong index);
//! - eqs 41 and 55 (block indices, rows 7–9) are replaced by building the design matrix
//!   directly from K2_ij = ε_iab R_a J2_bj and K3_ijk = ε_iab R_a J3_bjk;
//! - eqs 63/122: about the corner of a flat square, L_31 = L_32 = l³/2, so R_L = (l/2, l/2, 0);
//! - eqs 66, 68, 72: signs (see the tests for the closed forms).
//!
//! The isotropic part λI of L produces no moment ((r̂·λI) × r̂ = 0), so the reduced model fits
//! L ≈ J1⊗R + λI, which is exact for the circular and four-quadrant sails; the paper's R_L
//! (eq 35, no λ) is reported too.

use crate::error::{Result, SailError};
use crate::math::{skew, Mat3, Vec3};
use crate::tensors::SailTensors;
use faer::Mat;

/// Singular values below this fraction of the largest are treated as zero.
const RANK_TOLERANCE: f64 = 1e-10;

/// The generalized centres of pressure of a set of tensors, in body coordinates, with the
/// quality of each fit. Residuals are relative Frobenius norms ‖T − fit‖/‖T‖ (0 when T = 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CentresOfPressure {
    /// R_L of eq 35 (corrected): least squares of L ≈ J1⊗(R_L − R₀).
    pub r_l: Vec3,
    /// Residual of that fit.
    pub residual_l: f64,
    /// R_L of the moment-exact fit L ≈ J1⊗(R − R₀) + λI.
    pub r_l_iso: Vec3,
    /// The isotropic coefficient λ of that fit, m³.
    pub lambda_l: f64,
    /// Residual of the fit with λ.
    pub residual_l_iso: f64,
    /// R_K2: least squares of K2 ≈ (R_K2 − R₀)~·J2 (eq 31).
    pub r_k2: Vec3,
    /// Residual of that fit.
    pub residual_k2: f64,
    /// Numerical rank of the K2 design matrix (3 unless J2 is singular, e.g. a flat plate).
    pub rank_k2: usize,
    /// R_K3: least squares of K3 ≈ (R_K3 − R₀)~·J3 (eq 32).
    pub r_k3: Vec3,
    /// Residual of that fit.
    pub residual_k3: f64,
    /// Numerical rank of the K3 design matrix.
    pub rank_k3: usize,
}

/// Minimum-norm least squares by thin SVD: returns (x, relative residual, rank).
fn lstsq(a: &Mat<f64>, y: &[f64]) -> Result<(Vec<f64>, f64, usize)> {
    let svd = a.thin_svd().map_err(|_| SailError::Numerical {
        what: "SVD of a centre-of-pressure fit".into(),
    })?;
    let (u, s, v) = (svd.U(), svd.S().column_vector(), svd.V());
    let smax = (0..s.nrows()).map(|i| s[i]).fold(0.0_f64, f64::max);
    let mut x = vec![0.0; a.ncols()];
    let mut rank = 0;
    for k in 0..s.nrows() {
        if s[k] > RANK_TOLERANCE * smax && s[k] > 0.0 {
            rank += 1;
            let c: f64 = (0..a.nrows()).map(|i| u[(i, k)] * y[i]).sum::<f64>() / s[k];
            for (j, xj) in x.iter_mut().enumerate() {
                *xj += c * v[(j, k)];
            }
        }
    }
    let ynorm = y.iter().map(|v| v * v).sum::<f64>().sqrt();
    let rnorm = (0..a.nrows())
        .map(|i| {
            let ax: f64 = (0..a.ncols()).map(|j| a[(i, j)] * x[j]).sum();
            (y[i] - ax).powi(2)
        })
        .sum::<f64>()
        .sqrt();
    Ok((x, if ynorm > 0.0 { rnorm / ynorm } else { 0.0 }, rank))
}

fn levi(i: usize, a: usize, b: usize) -> f64 {
    match (i, a, b) {
        (0, 1, 2) | (1, 2, 0) | (2, 0, 1) => 1.0,
        (0, 2, 1) | (2, 1, 0) | (1, 0, 2) => -1.0,
        _ => 0.0,
    }
}

impl SailTensors {
    /// Fits the generalized centres of pressure.
    ///
    /// # Errors
    /// [`SailError::Numerical`] if an SVD fails (not expected for finite tensors).
    ///
    /// # Examples
    /// ```
    /// let c = sail_core::shapes::four_quadrant(100.0, 0.04)?.centres_of_pressure()?;
    /// assert!((c.r_k2.z + 88.54).abs() < 0.005);     // eq 70
    /// assert!((c.r_l.z + 1.7801).abs() < 5e-5);     // eq 71
    /// assert!(c.residual_l_iso < 1e-12);            // exact with the isotropic term
    /// # Ok::<(), sail_core::SailError>(())
    /// ```
    pub fn centres_of_pressure(&self) -> Result<CentresOfPressure> {
        let r0 = self.reference_point;
        // L ≈ J1 ⊗ R (+ λ I): rows (i, j) = 3i + j.
        let l_y: Vec<f64> = (0..9).map(|m| self.l[(m / 3, m % 3)]).collect();
        let a_l = Mat::from_fn(9, 3, |m, c| if m % 3 == c { self.j1[m / 3] } else { 0.0 });
        let (x_l, res_l, _) = lstsq(&a_l, &l_y)?;
        let a_li = Mat::from_fn(9, 4, |m, c| match c {
            3 => f64::from(m / 3 == m % 3),
            _ if m % 3 == c => self.j1[m / 3],
            _ => 0.0,
        });
        let (x_li, res_li, _) = lstsq(&a_li, &l_y)?;
        // K2_ij = ε_iab R_a J2_bj.
        let k2_y: Vec<f64> = (0..9).map(|m| self.k2[(m / 3, m % 3)]).collect();
        let a_k2 = Mat::from_fn(9, 3, |m, a| {
            (0..3)
                .map(|b| levi(m / 3, a, b) * self.j2[(b, m % 3)])
                .sum()
        });
        let (x_k2, res_k2, rank_k2) = lstsq(&a_k2, &k2_y)?;
        // K3_ijk = ε_iab R_a J3_bjk: rows (i, j, k) = 9i + 3j + k.
        let k3_y: Vec<f64> = self.k3.to_flat().to_vec();
        let a_k3 = Mat::from_fn(27, 3, |m, a| {
            let (i, j, k) = (m / 9, (m / 3) % 3, m % 3);
            (0..3).map(|b| levi(i, a, b) * self.j3.get(b, j, k)).sum()
        });
        let (x_k3, res_k3, rank_k3) = lstsq(&a_k3, &k3_y)?;
        let v = |x: &[f64]| r0 + Vec3::new(x[0], x[1], x[2]);
        Ok(CentresOfPressure {
            r_l: v(&x_l),
            residual_l: res_l,
            r_l_iso: v(&x_li),
            lambda_l: x_li[3],
            residual_l_iso: res_li,
            r_k2: v(&x_k2),
            residual_k2: res_k2,
            rank_k2,
            r_k3: v(&x_k3),
            residual_k3: res_k3,
            rank_k3,
        })
    }

    /// The reduced-moment tensors (eq 33): K2, K3, L replaced by their fits from `c`
    /// (L from the moment-exact fit with λ). Force tensors and regions are unchanged, so
    /// comparing a sail built from these with the original gives the reduction's moment error.
    pub fn reduced(&self, c: &CentresOfPressure) -> SailTensors {
        let r0 = self.reference_point;
        let (s2, s3) = (skew(&(c.r_k2 - r0)), skew(&(c.r_k3 - r0)));
        let l = self.j1 * (c.r_l_iso - r0).transpose() + c.lambda_l * Mat3::identity();
        let mut t = self.clone();
        t.k2 = s2 * self.j2;
        t.k3 = self.j3.left_mul(&s3);
        t.l = l;
        t
    }
}
