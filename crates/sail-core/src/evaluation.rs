//! Eqs 10 and 17 written once, generic over the scalar: `f64` for production and forward-mode
//! dual numbers (`num_dual::Dual64`) for exact derivatives through the same code. The tensors
//! stay `f64`; the Sun direction, the optical coefficients and the pressure may carry
//! derivatives.

use crate::tensors::SailTensors;
use num_dual::DualNum;

/// Scalar types the model can be evaluated in: `f64`, `Dual64`, …
pub trait Scalar: DualNum<Primitive = f64> + Copy {}
impl<T: DualNum<Primitive = f64> + Copy> Scalar for T {}

/// The optical coefficients (a2, a3, 2ρs) from (ρ, s, B_f, B_b, ε_f, ε_b) (eqs 1–2).
pub fn coefficients<T: Scalar>(rho: T, s: T, b_f: T, b_b: T, e_f: T, e_b: T) -> (T, T, T) {
    let one = T::one();
    let a2 = b_f * (one - s) * rho + (one - rho) * (e_f * b_f - e_b * b_b) / (e_f + e_b);
    let rs = rho * s;
    (a2, one - rs, rs + rs)
}

/// Force and moment for unit pressure: F = a2 J2·r − c3 J3:rr − a3 (J1·r) r,
/// M = a2 K2·r − c3 K3:rr − a3 (r·L) × r, with c3 = 2ρs.
pub fn force_moment<T: Scalar>(
    t: &SailTensors,
    a2: T,
    a3: T,
    c3: T,
    r: [T; 3],
) -> ([T; 3], [T; 3]) {
    let zero = T::zero();
    let mut f = [zero; 3];
    let mut m = [zero; 3];
    let j1r = r[0] * t.j1[0] + r[1] * t.j1[1] + r[2] * t.j1[2];
    // u = r·L (u_j = r_i L_ij)
    let mut u = [zero; 3];
    for (j, uj) in u.iter_mut().enumerate() {
        *uj = r[0] * t.l[(0, j)] + r[1] * t.l[(1, j)] + r[2] * t.l[(2, j)];
    }
    let uxr = [
        u[1] * r[2] - u[2] * r[1],
        u[2] * r[0] - u[0] * r[2],
        u[0] * r[1] - u[1] * r[0],
    ];
    for i in 0..3 {
        let (mut j2r, mut j3rr, mut k2r, mut k3rr) = (zero, zero, zero, zero);
        for j in 0..3 {
            j2r += r[j] * t.j2[(i, j)];
            k2r += r[j] * t.k2[(i, j)];
            let (mut a, mut b) = (zero, zero);
            for (k, rk) in r.iter().enumerate() {
                a += *rk * t.j3.data[i][j][k];
                b += *rk * t.k3.data[i][j][k];
            }
            j3rr += a * r[j];
            k3rr += b * r[j];
        }
        f[i] = a2 * j2r - c3 * j3rr - a3 * j1r * r[i];
        m[i] = a2 * k2r - c3 * k3rr - a3 * uxr[i];
    }
    (f, m)
}
