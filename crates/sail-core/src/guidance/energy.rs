//! Maximum energy (paper 000 §IV, eqs 102–105): the planar sun-line angle maximizing the rate
//! of the semi-major axis, da/dt = 2a²(v·F)/(μm), for any tensor sail and optics, and the
//! ideal-optics cubic of eq 105 whose roots give it in closed form.

use super::domain::PlanarRange;
use crate::check;
use crate::error::{Result, SailError};
use crate::math::Vec3;
use crate::sail::{Sail, Validity};
use crate::SailTensors;
use crate::AU_M;

/// The planar sun-line angle (eq 103 frame, δ = 0, body y along −ĥ) maximizing
/// e sin f F_r + (1 + e cos f) F_θ, i.e. F·v̂ (da/dt = 2a²(v·F)/(μm), eqs 102–104), for any
/// tensor sail and optics, searched over the sail's valid planar range.
///
/// `e_sin_f` and `one_plus_e_cos_f` are the weights of the radial and transverse components.
///
/// # Errors
/// [`SailError::InvalidArgument`] for non-finite weights or a sail not valid facing the Sun.
pub fn max_energy_alpha_planar(sail: &Sail, e_sin_f: f64, one_plus_e_cos_f: f64) -> Result<f64> {
    max_energy_alpha_in(sail, &PlanarRange::of(sail)?, e_sin_f, one_plus_e_cos_f)
}

/// [`max_energy_alpha_planar`] with the valid range computed once by the caller: the best of
/// 181 planar angles (under 1° apart), then the root of the analytic derivative beside it by
/// Brent's method, or a range end.
///
/// # Errors
/// [`SailError::InvalidArgument`] for non-finite weights.
pub fn max_energy_alpha_in(
    sail: &Sail,
    range: &PlanarRange,
    e_sin_f: f64,
    one_plus_e_cos_f: f64,
) -> Result<f64> {
    let e = check::finite("e_sin_f", e_sin_f)?;
    let g = check::finite("one_plus_e_cos_f", one_plus_e_cos_f)?;
    // body components → (F_r, F_θ) rows of T(α): r̂_b and q = (cos α, 0, −sin α)
    let frame = |alpha: f64| {
        let (s, c) = alpha.sin_cos();
        (Vec3::new(-s, 0.0, -c), Vec3::new(c, 0.0, -s))
    };
    let force = |r: &Vec3| Ok(sail.evaluate(r, AU_M, Validity::Unchecked)?.force);
    let j = |alpha: f64| -> Result<f64> {
        let (r, q) = frame(alpha);
        let f = force(&r)?;
        Ok(e * f.dot(&r) + g * f.dot(&q))
    };
    // dJ/dα with dr̂/dα = −q, dq/dα = r̂ and dF/dα = (∂F/∂r̂)(−q)
    let dj = |alpha: f64| -> Result<f64> {
        let (r, q) = frame(alpha);
        let f = force(&r)?;
        let jac = sail.direction_jacobians(&r, AU_M, Validity::Unchecked)?;
        let df = jac.force * (-q);
        Ok(e * (df.dot(&r) - f.dot(&q)) + g * (df.dot(&q) + f.dot(&r)))
    };
    range.maximum(j, dj)
}

/// Coefficients of the ideal-optics (ρ = s = 1) planar maximum-energy condition (eq 105) for
/// tensors `t`: 0 = Σₖ (E pₖ + G qₖ) tanᵏα with E = e sin f, G = 1 + e cos f, returned as
/// (p, q) for k = 0..3, normalized by the projected area J1_z (the print's normalization; the
/// force of the ideal sail is −2P J3:r̂r̂).
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `tensors` if J1_z ≤ 0.
pub fn energy_law_cubic(t: &SailTensors) -> Result<([f64; 4], [f64; 4])> {
    if t.j1.z.is_nan() || t.j1.z <= 0.0 {
        return Err(SailError::invalid(
            "tensors",
            "a projected area J1_z > 0",
            t.j1.z,
        ));
    }
    // objective ∝ cos³α [E c(u) + G g(u)], with c(u) = J3(w,w,w), g(u) = −J3(q,w,w),
    // w = (u, 0, 1), q = (1, 0, −u); stationary: c'(1+u²) − 3u c = 0 (and likewise g).
    let j = |a: usize, b: usize, c: usize| t.j3.get(a, b, c);
    let c = [j(2, 2, 2), 3.0 * j(0, 2, 2), 3.0 * j(0, 0, 2), j(0, 0, 0)];
    // J3(q,w,w) = [J3_111 u² + 2J3_113 u + J3_133] − u[J3_311 u² + 2J3_331 u + J3_333]
    let qww = [
        j(0, 2, 2),
        2.0 * j(0, 0, 2) - j(2, 2, 2),
        j(0, 0, 0) - 2.0 * j(0, 2, 2),
        -j(0, 0, 2),
    ];
    let g = qww.map(|v| -v);
    let scale = 2.0 / t.j1.z;
    Ok((
        stationary_condition(c, scale),
        stationary_condition(g, scale),
    ))
}

/// p'(u)(1 + u²) − 3u p(u) for a cubic p (the u⁴ terms cancel), times `scale`.
fn stationary_condition(p: [f64; 4], scale: f64) -> [f64; 4] {
    let dp = [p[1], 2.0 * p[2], 3.0 * p[3], 0.0];
    let mut out = [0.0; 5];
    for k in 0..4 {
        out[k] += dp[k];
        if k + 2 < 5 {
            out[k + 2] += dp[k];
        }
        out[k + 1] -= 3.0 * p[k];
    }
    [
        out[0] * scale,
        out[1] * scale,
        out[2] * scale,
        out[3] * scale,
    ]
}
