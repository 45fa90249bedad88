//! Solar radiation pressure of a flat plate in Earth orbit (paper 001 eqs 11–14).

use super::plate::{MAX_A0_M_S2, MAX_AREA_TO_MASS_M2_KG};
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
/// [`crate::SailError::InvalidArgument`] naming `eta` or `p_n_m2` outside [`check_eta_p`], or
/// `area_to_mass` outside (0, [`MAX_AREA_TO_MASS_M2_KG`]].
pub fn characteristic_acceleration(eta: f64, p_n_m2: f64, area_to_mass: f64) -> Result<f64> {
    check_eta_p(eta, p_n_m2)?;
    check::positive("area_to_mass", area_to_mass, "m²/kg")?;
    check::in_range("area_to_mass", area_to_mass, 0.0, MAX_AREA_TO_MASS_M2_KG)?;
    Ok(2.0 * eta * p_n_m2 * area_to_mass)
}

/// The accepted efficiencies η, [1e-3, 1], and pressures P, [1e-9, 1] N/m² (the Sun's at 20 AU
/// to 2 × 10⁵ times that at 1 AU).
///
/// # Errors
/// [`crate::SailError::InvalidArgument`] naming `eta` or `p_n_m2` outside them.
pub fn check_eta_p(eta: f64, p_n_m2: f64) -> Result<()> {
    check::in_range("eta", eta, 1e-3, 1.0)?;
    check::in_range("p_n_m2", p_n_m2, 1e-9, 1.0)?;
    Ok(())
}

/// The area-to-mass ratio A/m = a0 / (2ηP) (eq 13 solved), m²/kg.
///
/// # Errors
/// [`crate::SailError::InvalidArgument`] naming `a0` outside (0, [`MAX_A0_M_S2`]], or `eta` or
/// `p_n_m2` outside [`check_eta_p`].
pub fn area_to_mass_from_a0(a0: f64, eta: f64, p_n_m2: f64) -> Result<f64> {
    check::positive("a0", a0, "m/s²")?;
    check::in_range("a0", a0, 0.0, MAX_A0_M_S2)?;
    check_eta_p(eta, p_n_m2)?;
    Ok(a0 / (2.0 * eta * p_n_m2))
}
