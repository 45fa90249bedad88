//! Partial derivatives of force and moment (paper 000 §III, eqs 73–101), in closed form.
//! Each is checked in `tests/partials.rs` against central differences and against dual
//! numbers through [`crate::evaluation`].
//!
//! Corrections to the print:
//! - eq 75, second line: the a3 term is a3 (r̂⊗J1 + (J1·r̂)U), i.e. ∂[(J1·r̂) r̂]/∂r̂ has
//!   entries r_i J1_k, not J1_i r_k;
//! - eq 77: the two K3 terms together are −4ρs (K3·r̂) (K3 is symmetric in its last two
//!   indices); with full tensors ∂M/∂r̂ = P[a2 K2 − 4ρs K3·r̂ + a3 r̃Lᵀ − a3 (r̂·L)~]·U_rr;
//! - eq 83 is the J3 partial (labelled J2): ∂F_i/∂J3_klm = −2ρs P δ_ik r_l r_m;
//! - eq 85: the last term is +s (J1·r̂) r̂ (∂a3/∂ρ = −s);
//! - eq 95 is the ε_b partial (labelled ε_f);
//! - eqs 96–101: the four B/ε partials are all ∝ J2·r̂; with ∂F/∂B_f as the basis,
//!   ∂F/∂B_b = c1 ∂F/∂B_f with c1 as printed in eq 99, ∂F/∂ε_f = c2 ∂F/∂B_f with
//!   c2 = +(B_f + B_b)/(ε_f + ε_b)·(1−ρ)/((1−s)ρ(ε_f+ε_b)/ε_b + (1−ρ)ε_f/ε_b) and
//!   ∂F/∂ε_b = c3 ∂F/∂B_f with c3 = −(ε_f/ε_b) c2 (the print swaps the sides and the signs
//!   of c2 and c3).

use crate::error::{Result, SailError};
use crate::math::{skew, Mat3, Vec3};
use crate::optics::Optics;
use crate::sail::{Sail, Validity};
use crate::tensors::SailTensors;
use nalgebra::SMatrix;

/// 3×6 Jacobian of a vector with respect to (ρ, s, B_f, B_b, ε_f, ε_b).
pub type OpticsJacobian = SMatrix<f64, 3, 6>;

pub use crate::angles::{sun_direction, sun_direction_partials};

/// Unprojected ∂F/∂r̂ and ∂M/∂r̂ of one part for unit pressure (r̂ treated as a free vector).
fn direction_jacobians_raw(t: &SailTensors, o: &Optics, r: &Vec3) -> (Mat3, Mat3) {
    let (a2, a3, c3) = (o.a2(), o.a3(), o.two_rho_s());
    let j3r = t.j3.dot_last(r);
    let k3r = t.k3.dot_last(r);
    let df =
        a2 * t.j2 - 2.0 * c3 * j3r - a3 * (r * t.j1.transpose() + t.j1.dot(r) * Mat3::identity());
    let u = t.l.transpose() * r;
    let dm = a2 * t.k2 - 2.0 * c3 * k3r + a3 * skew(r) * t.l.transpose() - a3 * skew(&u);
    (df, dm)
}

/// Partials of a part's tensor coefficients (force and moment are linear in them, so these
/// depend only on the optics, the pressure and r̂). Entry forms treat every tensor entry as
/// independent; unique forms differentiate with respect to the independent components of the
/// symmetric tensors (each unique component stands for all entries equal to it).
#[derive(Debug, Clone, PartialEq)]
pub struct TensorPartials {
    /// ∂F_i/∂J1_k, `[i][k]`.
    pub d_j1: [[f64; 3]; 3],
    /// ∂F_i/∂J2_kl per entry, `[i][k][l]` (eq 82).
    pub d_j2: [[[f64; 3]; 3]; 3],
    /// ∂F_i/∂J3_klm per entry, `[i][k][l][m]` (eq 83, corrected).
    pub d_j3: [[[[f64; 3]; 3]; 3]; 3],
    /// ∂F_i with respect to the 6 unique J2 components (11, 12, 13, 22, 23, 33).
    pub d_j2_unique: [[f64; 6]; 3],
    /// ∂F_i with respect to the 10 unique J3 components (111, 112, 113, 122, 123, 133, 222,
    /// 223, 233, 333).
    pub d_j3_unique: [[f64; 10]; 3],
    /// ∂M_i/∂K2_kl, `[i][k][l]`.
    pub d_k2: [[[f64; 3]; 3]; 3],
    /// ∂M_i/∂K3_klm per entry, `[i][k][l][m]`.
    pub d_k3: [[[[f64; 3]; 3]; 3]; 3],
    /// ∂M_i with respect to the 18 unique K3 components: k major, then (l ≤ m) in the order
    /// (11, 12, 13, 22, 23, 33).
    pub d_k3_unique: [[f64; 18]; 3],
    /// ∂M_i/∂L_kl, `[i][k][l]`.
    pub d_l: [[[f64; 3]; 3]; 3],
}

/// Index pairs (l ≤ m) and triples (k ≤ l ≤ m) in the documented order.
pub const PAIRS: [(usize, usize); 6] = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];
/// See [`PAIRS`].
pub const TRIPLES: [(usize, usize, usize); 10] = [
    (0, 0, 0),
    (0, 0, 1),
    (0, 0, 2),
    (0, 1, 1),
    (0, 1, 2),
    (0, 2, 2),
    (1, 1, 1),
    (1, 1, 2),
    (1, 2, 2),
    (2, 2, 2),
];

fn permutations(k: usize, l: usize, m: usize) -> Vec<(usize, usize, usize)> {
    let mut v = vec![
        (k, l, m),
        (k, m, l),
        (l, k, m),
        (l, m, k),
        (m, k, l),
        (m, l, k),
    ];
    v.sort_unstable();
    v.dedup();
    v
}

/// Tensor-coefficient partials for optics `o`, pressure `p` (N/m²) and unit `r`.
pub fn tensor_partials(o: &Optics, p: f64, r: &Vec3) -> TensorPartials {
    let (a2, a3, c3) = (p * o.a2(), p * o.a3(), p * o.two_rho_s());
    let d = |i: usize, k: usize| f64::from(u8::from(i == k));
    let eps = |i: usize, a: usize, b: usize| match (i, a, b) {
        (0, 1, 2) | (1, 2, 0) | (2, 0, 1) => 1.0,
        (0, 2, 1) | (2, 1, 0) | (1, 0, 2) => -1.0,
        _ => 0.0,
    };
    let mut tp = TensorPartials {
        d_j1: [[0.0; 3]; 3],
        d_j2: [[[0.0; 3]; 3]; 3],
        d_j3: [[[[0.0; 3]; 3]; 3]; 3],
        d_j2_unique: [[0.0; 6]; 3],
        d_j3_unique: [[0.0; 10]; 3],
        d_k2: [[[0.0; 3]; 3]; 3],
        d_k3: [[[[0.0; 3]; 3]; 3]; 3],
        d_k3_unique: [[0.0; 18]; 3],
        d_l: [[[0.0; 3]; 3]; 3],
    };
    for i in 0..3 {
        for k in 0..3 {
            tp.d_j1[i][k] = -a3 * r[k] * r[i]; // eq 81
            for l in 0..3 {
                tp.d_j2[i][k][l] = a2 * d(i, k) * r[l]; // eq 82
                tp.d_k2[i][k][l] = a2 * d(i, k) * r[l];
                // M_i = −a3 ε_ijm (r_k L_kj) r_m  ⇒  ∂M_i/∂L_kl = −a3 ε_ilm r_k r_m
                tp.d_l[i][k][l] = -a3 * r[k] * (0..3).map(|m| eps(i, l, m) * r[m]).sum::<f64>();
                for m in 0..3 {
                    tp.d_j3[i][k][l][m] = -c3 * d(i, k) * r[l] * r[m];
                    tp.d_k3[i][k][l][m] = -c3 * d(i, k) * r[l] * r[m];
                }
            }
        }
        for (u, &(k, l)) in PAIRS.iter().enumerate() {
            tp.d_j2_unique[i][u] = if k == l {
                tp.d_j2[i][k][l]
            } else {
                tp.d_j2[i][k][l] + tp.d_j2[i][l][k]
            };
            for kk in 0..3 {
                tp.d_k3_unique[i][6 * kk + u] = if k == l {
                    tp.d_k3[i][kk][k][l]
                } else {
                    tp.d_k3[i][kk][k][l] + tp.d_k3[i][kk][l][k]
                };
            }
        }
        for (u, &(k, l, m)) in TRIPLES.iter().enumerate() {
            tp.d_j3_unique[i][u] = permutations(k, l, m)
                .iter()
                .map(|&(a, b, c)| tp.d_j3[i][a][b][c])
                .sum();
        }
    }
    tp
}

/// Columns ∂(a2, a3, 2ρs)/∂(ρ, s, B_f, B_b, ε_f, ε_b).
fn coefficient_partials(o: &Optics) -> [[f64; 6]; 3] {
    let sum = o.eps_front + o.eps_back;
    let q = (o.eps_front * o.b_front - o.eps_back * o.b_back) / sum;
    let da2 = [
        o.b_front * (1.0 - o.s) - q,
        -o.b_front * o.rho,
        (1.0 - o.s) * o.rho + (1.0 - o.rho) * o.eps_front / sum,
        -(1.0 - o.rho) * o.eps_back / sum,
        (1.0 - o.rho) * o.eps_back * (o.b_front + o.b_back) / (sum * sum),
        -(1.0 - o.rho) * o.eps_front * (o.b_front + o.b_back) / (sum * sum),
    ];
    let da3 = [-o.s, -o.rho, 0.0, 0.0, 0.0, 0.0];
    let dc3 = [2.0 * o.s, 2.0 * o.rho, 0.0, 0.0, 0.0, 0.0];
    [da2, da3, dc3]
}

/// (∂F, ∂M)/∂(ρ, s, B_f, B_b, ε_f, ε_b) of one part for pressure `p` and unit `r` (eqs 85–95).
#[allow(clippy::needless_range_loop)] // c indexes the inner arrays of dc, not dc
pub fn optics_jacobians(
    t: &SailTensors,
    o: &Optics,
    p: f64,
    r: &Vec3,
) -> (OpticsJacobian, OpticsJacobian) {
    // F = a2 A − c3 B − a3 C with A = J2·r, B = J3:rr, C = (J1·r) r; likewise M.
    let (fa, fb, fc) = (t.j2 * r, t.j3.dot_last_two(r), t.j1.dot(r) * r);
    let (ma, mb, mc) = (
        t.k2 * r,
        t.k3.dot_last_two(r),
        (t.l.transpose() * r).cross(r),
    );
    let dc = coefficient_partials(o);
    let mut jf = OpticsJacobian::zeros();
    let mut jm = OpticsJacobian::zeros();
    for c in 0..6 {
        jf.set_column(c, &(p * (dc[0][c] * fa - dc[2][c] * fb - dc[1][c] * fc)));
        jm.set_column(c, &(p * (dc[0][c] * ma - dc[2][c] * mb - dc[1][c] * mc)));
    }
    (jf, jm)
}

/// The linear dependences of eqs 96–101: the B_f, B_b, ε_f, ε_b partials are all multiples of
/// J2·r̂, so with ∂/∂B_f as the basis ∂/∂B_b = c_b_back ∂/∂B_f, ∂/∂ε_f = c_eps_front ∂/∂B_f,
/// ∂/∂ε_b = c_eps_back ∂/∂B_f, for force and moment alike and for every r̂.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OpticsDependences {
    /// c1 (eq 99, as printed).
    pub c_b_back: f64,
    /// c2 (eq 100 with the sign corrected).
    pub c_eps_front: f64,
    /// c3 (eq 101 corrected: −(ε_f/ε_b) c2).
    pub c_eps_back: f64,
}

/// The coefficients of [`OpticsDependences`].
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `optics` when ∂a2/∂B_f = 0 (ρ = 1 with s = 1, or
/// ρ = 1 … then a2 does not depend on B_f and there is no basis).
pub fn optics_dependences(o: &Optics) -> Result<OpticsDependences> {
    let d = coefficient_partials(o)[0];
    if d[2] == 0.0 {
        return Err(SailError::invalid(
            "optics",
            "∂a2/∂B_f ≠ 0 (not both ρ = 1 and s = 1)",
            [o.rho, o.s],
        ));
    }
    Ok(OpticsDependences {
        c_b_back: d[3] / d[2],
        c_eps_front: d[4] / d[2],
        c_eps_back: d[5] / d[2],
    })
}

/// Numerical rank of a 3×6 optics Jacobian (singular values above 1e-10 of the largest):
/// how many combinations of the optical parameters a force measurement at this r̂ can tell
/// apart. It is at most 2: the force depends on the optics only through a2 and ρs
/// (a3 = 1 − ρs, 2ρs), so the B_f, B_b, ε_f, ε_b columns are parallel (all ∝ J2·r̂) and the ρ
/// and s columns differ from each other only along J2·r̂; it drops to 1 when J2·r̂,
/// J3:r̂r̂ and r̂ are parallel (eqs 89–91; a flat sail facing the Sun).
pub fn optics_rank(j: &OpticsJacobian) -> usize {
    let sv = j.transpose().singular_values();
    let max = sv.max();
    sv.iter().filter(|&&s| s > 1e-10 * max && s > 0.0).count()
}

/// Partials of the reduced moment (eq 33) of one part with respect to the generalized centres
/// of pressure, for pressure `p` and unit `r`: (∂M/∂R_K2, ∂M/∂R_K3, ∂M/∂R_L), each 3×3
/// (R_L as in the moment-exact fit with λ, which does not enter).
pub fn centre_partials(t: &SailTensors, o: &Optics, p: f64, r: &Vec3) -> (Mat3, Mat3, Mat3) {
    // M = a2 R_K2 × (J2 r) − c3 R_K3 × (J3:rr) + a3 (J1·r) r × R_L (relative to R0)
    let (a2, a3, c3) = (p * o.a2(), p * o.a3(), p * o.two_rho_s());
    (
        -a2 * skew(&(t.j2 * r)),
        c3 * skew(&t.j3.dot_last_two(r)),
        a3 * t.j1.dot(r) * skew(r),
    )
}

/// Jacobians of a whole sail at one Sun direction and distance.
#[derive(Debug, Clone, PartialEq)]
pub struct DirectionJacobians {
    /// ∂F/∂r̂ projected by U − r̂r̂ (eq 75, corrected), N.
    pub force: Mat3,
    /// ∂M/∂r̂ projected (eq 77, corrected), N·m.
    pub moment: Mat3,
}

impl Sail {
    /// ∂F/∂r̂ and ∂M/∂r̂, each projected onto the plane normal to r̂ (eq 74), at `distance_m`.
    ///
    /// # Errors
    /// As [`Sail::evaluate`] with the same validity policy (the Jacobian of the facet sum is not
    /// offered: [`Validity::FacetSum`] is treated as [`Validity::Error`]).
    pub fn direction_jacobians(
        &self,
        r_hat: &Vec3,
        distance_m: f64,
        validity: Validity,
    ) -> Result<DirectionJacobians> {
        let r = self.checked_direction(r_hat, validity)?;
        let p = self.pressure().pressure(distance_m)?;
        let proj = Mat3::identity() - r * r.transpose();
        let (mut jf, mut jm) = (Mat3::zeros(), Mat3::zeros());
        for part in self.parts() {
            let (f, m) = direction_jacobians_raw(&part.tensors, &part.optics, &r);
            jf += f;
            jm += m;
        }
        Ok(DirectionJacobians {
            force: p * jf * proj,
            moment: p * jm * proj,
        })
    }

    /// (∂F/∂α, ∂F/∂δ, ∂M/∂α, ∂M/∂δ) at the attitude angles of eq 73 (eqs 78–79).
    ///
    /// # Errors
    /// As [`Sail::direction_jacobians`]; [`SailError::InvalidArgument`] for non-finite angles.
    pub fn angle_partials(
        &self,
        alpha: f64,
        delta: f64,
        distance_m: f64,
        validity: Validity,
    ) -> Result<[Vec3; 4]> {
        crate::check::finite("alpha", alpha)?;
        crate::check::finite("delta", delta)?;
        let r = sun_direction(alpha, delta);
        let j = self
            .direction_jacobians(&r, distance_m, validity)
            .map_err(|e| match e {
                e @ SailError::NotLit { .. } => SailError::During {
                    context: format!("at `alpha` = {alpha}, `delta` = {delta}"),
                    source: Box::new(e),
                },
                e => e,
            })?;
        let (da, dd) = sun_direction_partials(alpha, delta);
        Ok([j.force * da, j.force * dd, j.moment * da, j.moment * dd])
    }

    /// (∂F/∂r, ∂M/∂r) with respect to the Sun distance (eq 84 for the disk; the point source
    /// likewise with its dP/dr).
    ///
    /// # Errors
    /// As [`Sail::evaluate`].
    pub fn distance_partials(
        &self,
        r_hat: &Vec3,
        distance_m: f64,
        validity: Validity,
    ) -> Result<(Vec3, Vec3)> {
        let fm = self.evaluate(r_hat, distance_m, validity)?;
        let p = self.pressure().pressure(distance_m)?;
        let dp = self.pressure().derivative(distance_m)?;
        Ok((fm.force * (dp / p), fm.moment * (dp / p)))
    }

    /// Optics Jacobians (∂F, ∂M)/∂(ρ, s, B_f, B_b, ε_f, ε_b) of part `part`.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `part` if out of range; as [`Sail::evaluate`].
    pub fn optics_jacobians(
        &self,
        r_hat: &Vec3,
        distance_m: f64,
        part: usize,
        validity: Validity,
    ) -> Result<(OpticsJacobian, OpticsJacobian)> {
        let pt = self.part(part)?;
        let r = self.checked_direction(r_hat, validity)?;
        let p = self.pressure().pressure(distance_m)?;
        Ok(optics_jacobians(&pt.tensors, &pt.optics, p, &r))
    }

    /// Tensor-coefficient partials of part `part` at r̂ and distance.
    ///
    /// # Errors
    /// As [`Sail::optics_jacobians`].
    pub fn tensor_partials(
        &self,
        r_hat: &Vec3,
        distance_m: f64,
        part: usize,
        validity: Validity,
    ) -> Result<TensorPartials> {
        let pt = self.part(part)?;
        let r = self.checked_direction(r_hat, validity)?;
        let p = self.pressure().pressure(distance_m)?;
        Ok(tensor_partials(&pt.optics, p, &r))
    }

    /// Partials of part `part`'s reduced moment with respect to its centres of pressure.
    ///
    /// # Errors
    /// As [`Sail::optics_jacobians`].
    pub fn centre_partials(
        &self,
        r_hat: &Vec3,
        distance_m: f64,
        part: usize,
        validity: Validity,
    ) -> Result<(Mat3, Mat3, Mat3)> {
        let pt = self.part(part)?;
        let r = self.checked_direction(r_hat, validity)?;
        let p = self.pressure().pressure(distance_m)?;
        Ok(centre_partials(&pt.tensors, &pt.optics, p, &r))
    }

    fn part(&self, part: usize) -> Result<&crate::sail::SailPart> {
        let n = self.parts().len();
        self.parts()
            .get(part)
            .ok_or_else(|| SailError::invalid("part", format!("a part index in [0, {n})"), part))
    }

    /// Unit r̂, checked for validity unless `Unchecked`.
    fn checked_direction(&self, r_hat: &Vec3, validity: Validity) -> Result<Vec3> {
        let r = crate::check::unit("r_hat", r_hat)?;
        if validity != Validity::Unchecked {
            self.ensure_lit(&r)?;
        }
        Ok(r)
    }
}
