//! Solar radiation pressure of a flat plate in Earth orbit (paper 001 eqs 11–14).

use crate::check;
use crate::error::Result;
use crate::Vec3;

/// The acceleration a = −a0 (r̂_s⊙·N̂)² N̂ (eq 12) of a flat plate with characteristic
/// acceleration `a0` (m/s², eq 13), unit normal `normal` and unit spacecraft-to-Sun direction
/// `sun` (both in the same frame; normalised here).
///
/// Eq 12 holds under the sun-facing convention r̂_s⊙·N̂ ≥ 0 (eq 11). The two faces of the plate
/// are alike, so a normal with r̂_s⊙·N̂ < 0 is the same plate with the sun-facing normal −N̂:
/// this function returns −a0 (r̂_s⊙·N̂)|r̂_s⊙·N̂| N̂, equal to eq 12 where eq 11 holds and the
/// same for N̂ and −N̂.
///
/// # Errors
/// [`crate::SailError::InvalidArgument`] naming `a0` (not finite, < 0), `normal` or `sun` (zero, not
/// finite).
pub fn flat_plate_srp(a0: f64, normal: &Vec3, sun: &Vec3) -> Result<Vec3> {
    check::non_negative("a0", a0, "m/s²")?;
    let n = check::unit("normal", normal)?;
    let s = check::unit("sun", sun)?;
    let c = s.dot(&n);
    Ok(-a0 * c * c.abs() * n)
}

/// The characteristic acceleration a0 = 2ηPA/m (eq 13), m/s², for efficiency `eta` ∈ (0, 1],
/// pressure `p_n_m2` (N/m², 4.56e-6 at 1 AU) and `area_to_mass` (m²/kg).
///
/// # Errors
/// [`crate::SailError::InvalidArgument`] naming an argument that is not finite and > 0 (or `eta` > 1).
pub fn characteristic_acceleration(eta: f64, p_n_m2: f64, area_to_mass: f64) -> Result<f64> {
    check::in_range("eta", eta, f64::MIN_POSITIVE, 1.0)?;
    check::positive("p_n_m2", p_n_m2, "")?;
    check::positive("area_to_mass", area_to_mass, "")?;
    Ok(2.0 * eta * p_n_m2 * area_to_mass)
}

/// The area-to-mass ratio A/m = a0 / (2ηP) (eq 13 solved), m²/kg.
///
/// # Errors
/// [`crate::SailError::InvalidArgument`] naming an argument that is not finite and > 0 (or `eta` > 1).
pub fn area_to_mass_from_a0(a0: f64, eta: f64, p_n_m2: f64) -> Result<f64> {
    check::positive("a0", a0, "")?;
    check::in_range("eta", eta, f64::MIN_POSITIVE, 1.0)?;
    check::positive("p_n_m2", p_n_m2, "")?;
    Ok(a0 / (2.0 * eta * p_n_m2))
}
