//! The two routes from a surface to its force and moment, side by side:
//!
//! - the **tensor route**, eqs 10 and 17 written once, generic over the scalar ([`f64`] for
//!   production, forward-mode dual numbers `num_dual::Dual64` for exact derivatives through the
//!   same code; the tensors stay `f64`): [`force_moment`] and [`tensor_force_moment`];
//! - the **facet-sum route**, eqs 1–2 and 13 summed facet by facet ([`facet_sum`]): exact for
//!   any lighting, and the reference the tensor route is tested against.

use crate::math::{Scalar, Vec3};
use crate::optics::Optics;
use crate::surface::{FacetSet, LIT_TOLERANCE};
use crate::tensors::SailTensors;

/// Force and moment together, N and N·m (moment about each part's reference point, which the
/// constructors require to be shared).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForceMoment {
    /// Force, N, body frame.
    pub force: Vec3,
    /// Moment about the reference point ([`crate::Sail::reference_point`]), N·m, body frame.
    pub moment: Vec3,
}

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

/// Eqs 10 and 17 for unit pressure: F = a2 J2·r − 2ρs J3:rr − a3 (J1·r) r,
/// M = a2 K2·r − 2ρs K3:rr − a3 (r·L) × r.
///
/// Eq 8 as printed has `+ a3(r̂·n̂) n̂·n̂·r̂`; the correct per-element force is
/// −(a1 − a3)(n̂·r̂)² n̂ + a2 (n̂·r̂) n̂ − a3 (n̂·r̂) r̂, which is what eqs 9–10 integrate.
pub fn tensor_force_moment(t: &SailTensors, o: &Optics, r: &Vec3) -> ForceMoment {
    let (f, m) = force_moment(t, o.a2(), o.a3(), o.two_rho_s(), [r.x, r.y, r.z]);
    ForceMoment {
        force: Vec3::from(f),
        moment: Vec3::from(m),
    }
}

/// The facet-by-facet sum of eqs 1–2 (and 13 for the moment about `about`) for unit pressure.
/// Each facet is lit on the side facing the Sun: a facet with n̂·r̂ > 0 uses −n̂ and the flipped
/// optics. Independent of the tensors: it is the reference the tensor model is tested against.
pub fn facet_sum(f: &FacetSet, o: &Optics, r: &Vec3, about: &Vec3) -> ForceMoment {
    let flipped = o.flipped();
    let mut force = Vec3::zeros();
    let mut moment = Vec3::zeros();
    for ((n0, a), c) in f.normals.iter().zip(&f.areas).zip(&f.centroids) {
        let (n, opt) = if n0.dot(r) > LIT_TOLERANCE {
            (-n0, &flipped)
        } else {
            (*n0, o)
        };
        let cos_a = -n.dot(r); // eq 5
        if cos_a <= 0.0 {
            continue;
        }
        // eq 7: sin α t̂ = −n̂ × (n̂ × r̂)
        let sin_t = -n.cross(&n.cross(r));
        let df =
            -(opt.a1() * cos_a * cos_a + opt.a2() * cos_a) * a * n + opt.a3() * cos_a * a * sin_t;
        force += df;
        moment += (c - about).cross(&df);
    }
    ForceMoment { force, moment }
}
