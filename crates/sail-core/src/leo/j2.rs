//! The Earth's oblateness (J2) perturbation, off by default (the paper uses a point mass).

use crate::check;
use crate::error::{Result, SailError};
use crate::Vec3;

/// J2 of the Earth (EGM96, unnormalised: −√5 C̄20).
pub const J2_EARTH: f64 = 1.082_626_68e-3;

/// The J2 acceleration (m/s², same frame as `r`, whose z axis must be the body's polar axis) at
/// `r` (m): −(3/2) J2 μ R² / r⁵ [x(1 − 5z²/r²), y(1 − 5z²/r²), z(3 − 5z²/r²)], the gradient of
/// −(μ/r) J2 (R/r)² P2(z/r).
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `r` (not finite, beyond [`check::position`], or inside
/// the body: |r| < `radius_m`, where the expansion does not hold), `mu` (outside
/// [`check::mu`]), `radius_m` (outside [`check::DISTANCE_RANGE_M`]) or `j2` (outside
/// [`J2_RANGE`]).
pub fn j2_acceleration(r: &Vec3, mu: f64, radius_m: f64, j2: f64) -> Result<Vec3> {
    check_body(mu, radius_m, j2)?;
    check::position("r", r)?;
    let rn = r.norm();
    if rn.is_nan() || rn < radius_m {
        return Err(SailError::invalid(
            "r",
            format!("a position outside the body (|r| ≥ radius_m = {radius_m} m)"),
            rn,
        ));
    }
    let z2 = (r.z / rn).powi(2);
    let k = -1.5 * j2 * mu * radius_m * radius_m / rn.powi(5);
    Ok(Vec3::new(
        k * r.x * (1.0 - 5.0 * z2),
        k * r.y * (1.0 - 5.0 * z2),
        k * r.z * (3.0 - 5.0 * z2),
    ))
}

/// The accepted J2 coefficients (every planet's is below 0.02 in magnitude).
pub const J2_RANGE: (f64, f64) = (-1.0, 1.0);

/// The body's μ (named `mu`), reference radius and J2.
pub(crate) fn check_body(mu: f64, radius_m: f64, j2: f64) -> Result<()> {
    check::mu(mu).map_err(|e| e.renamed(|_| "mu".into()))?;
    check::distance("radius_m", radius_m)?;
    check::in_range("j2", j2, J2_RANGE.0, J2_RANGE.1)?;
    Ok(())
}

/// The secular drift of the node from J2, dΩ/dt = −(3/2) n J2 (R/p)² cos i (rad/s), for
/// semi-major axis `a`, eccentricity `e` and inclination `i`.
///
/// # Errors
/// [`SailError::InvalidArgument`] naming `a` (outside [`check::DISTANCE_RANGE_M`]), `e`
/// (outside [0, 1)), `i` (not finite), or `mu`, `radius_m`, `j2` as [`j2_acceleration`].
pub fn j2_node_rate(a: f64, e: f64, i: f64, mu: f64, radius_m: f64, j2: f64) -> Result<f64> {
    check_body(mu, radius_m, j2)?;
    check::distance("a", a)?;
    check::finite("i", i)?;
    if !(e.is_finite() && (0.0..1.0).contains(&e)) {
        return Err(SailError::invalid("e", "a number in [0, 1)", e));
    }
    let p = a * (1.0 - e * e);
    let n = (mu / a.powi(3)).sqrt();
    Ok(-1.5 * n * j2 * (radius_m / p).powi(2) * i.cos())
}
