//! Locally optimal attitudes for the inclination change (paper 001 §III–IV): the plate normal
//! maximising `extremum`·a_h under SRP only (eqs 19–28), under the atmosphere only (eqs 29–34,
//! 46–52), and the no-drag solution (NDS, §IV). All normals are unit vectors in t,n,h with
//! the sun-facing convention r̂_s⊙·N̂ ≥ 0 (eq 11) where the Sun matters.

use super::aero::FreeMolecular;
use crate::check;
use crate::error::{Result, SailError};
use crate::Vec3;

/// Which extremum of a_h an optimum seeks: the largest (`Max`, a_h > 0, raising the
/// inclination where cos θ > 0) or the smallest (`Min`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Extremum {
    /// Maximise a_h.
    Max,
    /// Minimise a_h.
    Min,
}

impl Extremum {
    /// +1 for [`Extremum::Max`], −1 for [`Extremum::Min`].
    pub fn sign(self) -> f64 {
        match self {
            Extremum::Max => 1.0,
            Extremum::Min => -1.0,
        }
    }

    /// The extremum whose sign is `sign` (+1 or −1), for callers that pass a sign.
    ///
    /// # Errors
    /// [`SailError::InvalidArgument`] naming `name` unless `sign` is ±1.
    pub fn from_sign(name: &str, sign: i64) -> Result<Self> {
        match sign {
            1 => Ok(Extremum::Max),
            -1 => Ok(Extremum::Min),
            _ => Err(SailError::invalid(name, "+1 or -1", sign)),
        }
    }

    /// The other extremum.
    pub fn opposite(self) -> Self {
        match self {
            Extremum::Max => Extremum::Min,
            Extremum::Min => Extremum::Max,
        }
    }
}

/// The optimum of −sign·N_h (s·N)² over unit N in the plane spanned by the unit in-plane
/// direction `u` (⊥ ĥ) and ĥ, for a Sun whose component along `u` is `c` ≥ 0 and along ĥ is `s`.
/// Eq 23 with tan β_N written as sin β_N : cos β_N = (3S − sign·√(9S² + 8C²)) : 4C for
/// sign = +1, evaluated without cancellation (for S·sign ≥ 0 the root form
/// −8C²/(3S + √(9S² + 8C²)) is used and the common factor C dropped).
fn plane_optimum(u: &Vec3, c: f64, s: f64, sign: f64) -> Vec3 {
    // The optimum depends on c : s only: scale them to order one, so that components of the
    // Sun near the smallest normal numbers neither underflow nor divide 0 by 0. With c = s = 0
    // (the Sun along t̂) every normal of the plane gives a_h = 0: u is returned.
    let m = c.abs().max(s.abs());
    if m == 0.0 {
        return *u;
    }
    let (c, s) = (c / m, s / m);
    // maximise sign·a_h; mirror h for sign = −1: min a_h(s) = −max a_h(−s) with N_h flipped.
    let sm = sign * s;
    let root = (9.0 * sm * sm + 8.0 * c * c).sqrt();
    let (cb, sb) = if sm >= 0.0 {
        // (4C, 3S − R) / C = (4, −8C/(3S + R)); 3S + R > 0 unless C = S = 0.
        let den = 3.0 * sm + root;
        if den > 0.0 {
            (4.0, -8.0 * c / den)
        } else {
            (1.0, 0.0)
        }
    } else {
        (4.0 * c, 3.0 * sm - root)
    };
    let n = cb * u + sign * sb * Vec3::z();
    n / n.norm()
}

/// The unit normal (t,n,h) maximising `extremum`·a_h of the SRP acceleration (eq 19) for the unit
/// spacecraft-to-Sun vector `sun` (t,n,h): α_N = α⊙ and tan β_N = (3 tan β⊙ ∓ √(9 tan²β⊙ + 8))/4
/// (eq 24; "−" is the maximum, a_h > 0, for [`Extremum::Max`]; "+" the minimum for [`Extremum::Min`]).
///
/// Limits (eq 25 is garbled in print; these are the grid-checked values): for β⊙ = +π/2 the
/// maximum is a_h = 0 at β_N = 0 and the minimum a_h = −a0 at β_N = π/2; for β⊙ = −π/2 the
/// maximum is a_h = a0 at β_N = −π/2 and the minimum a_h = 0 at β_N = 0. Where the optimum is
/// edge-on to a Sun on ±ĥ (α_N undefined), N̂ = n̂ is returned (no drag either).
///
/// The tangential acceleration at this optimum is a_t = −a0 cos α⊙ cos β_N (·)² (eq 26): it is
/// ≥ 0 (eq 18 satisfied) only when the Sun is behind, π/2 ≤ α⊙ ≤ 3π/2 — not "0 < α⊙ < π/2"
/// as §IV prints. Eq 21b also omits α_N = α⊙ + π, the same plate flipped.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `sun` (zero, not finite).
pub fn srp_only_optimum(sun: &Vec3, extremum: Extremum) -> Result<Vec3> {
    let sg = extremum.sign();
    let s = check::unit("sun", sun)?;
    let c = s.x.hypot(s.y);
    let u = if c > 0.0 {
        Vec3::new(s.x / c, s.y / c, 0.0)
    } else {
        Vec3::y()
    };
    Ok(plane_optimum(&u, c, s.z, sg))
}

/// The no-drag solution (§IV): the unit normal ⊥ t̂ (α_N = π/2 or 3π/2, so a_aero = 0 and
/// a_t = 0, always feasible) maximising `extremum`·a_h of the SRP acceleration: eq 23 with
/// cos(α⊙ − α_N) = ±sin α⊙, i.e. the SRP-only optimum in the n–h plane, where the Sun's
/// in-plane component is its n component. When that component and the optimum are both zero
/// (the Sun in the t–h plane with no useful SRP), N̂ = n̂ is returned.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `sun` (zero, not finite).
pub fn no_drag_solution(sun: &Vec3, extremum: Extremum) -> Result<Vec3> {
    let sg = extremum.sign();
    let s = check::unit("sun", sun)?;
    let u = if s.y >= 0.0 { Vec3::y() } else { -Vec3::y() };
    Ok(plane_optimum(&u, s.y.abs(), s.z, sg))
}

/// The attitude (α_N, β_N) (rad) maximising `extremum`·a_h of the aerodynamic acceleration alone
/// (eq 29): α_N = 0 (eq 30a; α_N = π with −β_N is the same plate) and cos β_N from eq 51,
/// the root in (0, 1) of 3ε2 x³ + 2ε1 x² − 2ε2 x − ε1 = 0 (eq 47b at α_N = 0), with β_N < 0
/// for the maximum. With the paper's σ_n = σ_t = 0.8, v_b/v = 0.05, |β_N| = 36.03°: the
/// angle of attack 90° − |β_N| = 53.97° is the "about ±54°" of §III-B.
///
/// Correction: χ of eqs 31 and 52 must be the two-argument arctangent
/// atan2(9ε2√(288ε2⁴ − 33ε2²ε1² + 96ε1⁴), 135ε2²ε1 − 16ε1³) ∈ (0, π); the printed arctan puts
/// χ in the wrong quadrant, and gives cos β_N > 1, whenever 16ε1² > 135ε2². For ε2 = 0 (full
/// accommodation) the root is x = 1/√2.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming a gas parameter out of range, or
/// `vb_over_v` when ε1 = ε2 = 0 (no lift at any attitude, so no optimum).
pub fn aero_only_optimum(gas: &FreeMolecular, extremum: Extremum) -> Result<(f64, f64)> {
    let sg = extremum.sign();
    let gas = FreeMolecular::new(gas.sigma_n, gas.sigma_t, gas.vb_over_v)?;
    let (e1, e2) = (gas.eps1(), gas.eps2());
    let x = aero_only_cos_beta(e1, e2).ok_or_else(|| {
        SailError::invalid(
            "vb_over_v",
            "> 0 when sigma_n = sigma_t = 1 (otherwise the plate has no lift)",
            gas.vb_over_v,
        )
    })?;
    Ok((0.0, -sg * x.clamp(-1.0, 1.0).acos()))
}

/// cos β_N of the aerodynamic optimum (eq 51 with the two-argument χ), polished by Newton
/// steps on the cubic; `None` when ε1 = ε2 = 0.
pub fn aero_only_cos_beta(e1: f64, e2: f64) -> Option<f64> {
    if e2 <= 0.0 {
        return (e1 > 0.0).then_some(std::f64::consts::FRAC_1_SQRT_2);
    }
    let num = 9.0 * e2 * (288.0 * e2.powi(4) - 33.0 * e2 * e2 * e1 * e1 + 96.0 * e1.powi(4)).sqrt();
    let den = 135.0 * e2 * e2 * e1 - 16.0 * e1.powi(3);
    let chi = num.atan2(den);
    let mut x = 2.0 / (9.0 * e2)
        * (-e1 + (2.0 * (9.0 * e2 * e2 + 2.0 * e1 * e1)).sqrt() * (chi / 3.0).cos());
    for _ in 0..3 {
        let f = ((3.0 * e2 * x + 2.0 * e1) * x - 2.0 * e2) * x - e1;
        let df = (9.0 * e2 * x + 4.0 * e1) * x - 2.0 * e2;
        if df != 0.0 {
            x -= f / df;
        }
    }
    Some(x)
}
